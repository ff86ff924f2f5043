// Shapes.hpp -- polytopes the kernel tests build again and again (test helpers only).
#pragma once

#include <spheropoly/kernel/Polytope.hpp>

#include <cmath>

namespace spheropoly_test {

using Poly = spheropoly::Polytope<double>;

// A box of sides a, b, c centred at the origin, faces outward.
inline Poly box(double a, double b, double c, double R)
{
	const double x = a / 2, y = b / 2, z = c / 2;
	return Poly::build(
	        { { -x, -y, -z }, { x, -y, -z }, { x, y, -z }, { -x, y, -z }, { -x, -y, z }, { x, -y, z }, { x, y, z }, { -x, y, z } },
	        {},
	        { { 0, 3, 2, 1 }, { 4, 5, 6, 7 }, { 0, 1, 5, 4 }, { 1, 2, 6, 5 }, { 2, 3, 7, 6 }, { 3, 0, 4, 7 } },
	        R);
}

// A regular tetrahedron of the given edge, centred at the origin.
inline Poly tetra(double edge, double R)
{
	const double a = edge / (2 * std::sqrt(2.0));
	return Poly::build({ { a, a, a }, { a, -a, -a }, { -a, a, -a }, { -a, -a, a } }, {}, { { 0, 1, 2 }, { 0, 3, 1 }, { 0, 2, 3 }, { 1, 3, 2 } }, R);
}

// A rectangular plate a x b in the plane z = 0 (one face, normal +z).
inline Poly plate(double a, double b, double R)
{
	return Poly::build({ { -a / 2, -b / 2, 0 }, { a / 2, -b / 2, 0 }, { a / 2, b / 2, 0 }, { -a / 2, b / 2, 0 } }, {}, { { 0, 1, 2, 3 } }, R);
}
// A rice: a segment of the given length along x.
inline Poly rice(double l, double R) { return Poly::build({ { -l / 2, 0, 0 }, { l / 2, 0, 0 } }, { { 0, 1 } }, {}, R); }
// A sphere: one vertex.
inline Poly point(double R) { return Poly::build({ Eigen::Vector3d::Zero() }, {}, {}, R); }
// A yermis: six segments of length l/2 from the centre along the axes.
inline Poly yermis(double l, double R)
{
	const double h = l / 2;
	return Poly::build(
	        { { 0, 0, 0 }, { h, 0, 0 }, { -h, 0, 0 }, { 0, h, 0 }, { 0, -h, 0 }, { 0, 0, h }, { 0, 0, -h } },
	        { { 0, 1 }, { 0, 2 }, { 0, 3 }, { 0, 4 }, { 0, 5 }, { 0, 6 } },
	        {},
	        R);
}

} // namespace spheropoly_test
