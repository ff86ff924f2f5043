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
	return Poly::build({ { -x, -y, -z }, { x, -y, -z }, { x, y, -z }, { -x, y, -z }, { -x, -y, z }, { x, -y, z }, { x, y, z }, { -x, y, z } },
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

} // namespace spheropoly_test
