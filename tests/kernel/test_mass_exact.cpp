// Exact (convex) path of massProperties against closed forms derived independently here:
// sphere, spherocylinder, rounded box and rounded plate by pieces, the Steiner volume formula on
// known and random convex polyhedra, the R → 0 limit, symmetry, positivity, rigid-motion
// invariance and input validation.
#include "spheropoly/kernel/MassProperties.hpp"

#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cmath>
#include <random>
#include <vector>

namespace {

using spheropoly::MassMethod;
using spheropoly::massProperties;
using Vec       = Eigen::Vector3d;
using Mat       = Eigen::Matrix3d;
using Faces     = std::vector<std::vector<int>>;
using Edges     = std::vector<std::array<int, 2>>;
const double pi = 3.141592653589793238462643383279502884;

struct Mesh {
	std::vector<Vec> v;
	Faces            f;
};

// Axis-aligned box [0,a]×[0,b]×[0,c], faces counter-clockwise from outside.
Mesh box(double a, double b, double c)
{
	Mesh m;
	for (int i = 0; i < 8; ++i)
		m.v.emplace_back(i & 1 ? a : 0, i & 2 ? b : 0, i & 4 ? c : 0);
	m.f = { { 0, 2, 3, 1 }, { 4, 5, 7, 6 }, { 0, 1, 5, 4 }, { 2, 6, 7, 3 }, { 0, 4, 6, 2 }, { 1, 3, 7, 5 } };
	return m;
}

// Convex hull of points in general position by brute force over triples; outward triangles.
Faces hullTriangles(const std::vector<Vec>& p)
{
	Faces     out;
	const int n = static_cast<int>(p.size());
	for (int i = 0; i < n; ++i)
		for (int j = i + 1; j < n; ++j)
			for (int k = j + 1; k < n; ++k) {
				const Vec nrm   = (p[j] - p[i]).cross(p[k] - p[i]);
				int       above = 0, below = 0;
				for (int q = 0; q < n; ++q) {
					const double s = nrm.dot(p[q] - p[i]);
					if (s > 1e-12) ++above;
					if (s < -1e-12) ++below;
				}
				if (above == 0) out.push_back({ i, j, k });
				else if (below == 0)
					out.push_back({ i, k, j });
			}
	return out;
}

// Steiner volume V + A R + (R²/2) Σ L (π − θ) + 4πR³/3 from a closed outward triangle-or-polygon mesh;
// π − θ is the angle between the two face normals. Written without the library.
double steinerVolume(const Mesh& m, double R)
{
	double           V = 0, A = 0, edgeSum = 0;
	std::vector<Vec> normals;
	for (const auto& loop : m.f) {
		Vec area = Vec::Zero();
		for (std::size_t i = 1; i + 1 < loop.size(); ++i) {
			const Vec& a = m.v[loop[0]];
			const Vec& b = m.v[loop[i]];
			const Vec& c = m.v[loop[i + 1]];
			V += a.dot(b.cross(c)) / 6;
			area += (b - a).cross(c - a) / 2;
		}
		A += area.norm();
		normals.push_back(area.normalized());
	}
	for (std::size_t f = 0; f < m.f.size(); ++f)
		for (std::size_t i = 0; i < m.f[f].size(); ++i) {
			const int a = m.f[f][i], b = m.f[f][(i + 1) % m.f[f].size()];
			if (a > b) continue;
			for (std::size_t g = 0; g < m.f.size(); ++g)
				for (std::size_t j = 0; j < m.f[g].size(); ++j)
					if (m.f[g][j] == b && m.f[g][(j + 1) % m.f[g].size()] == a)
						edgeSum += (m.v[a] - m.v[b]).norm() * std::acos(std::max(-1.0, std::min(1.0, normals[f].dot(normals[g]))));
		}
	return V + A * R + R * R / 2 * edgeSum + 4 * pi * R * R * R / 3;
}

// Rounded box [−a/2,a/2]×[−b/2,b/2]×[−c/2,c/2] ⊕ B_R by its 27 pieces, each integrated here:
// returns volume and ∫x², ∫y², ∫z² about the centre (products vanish by symmetry).
struct BoxMoments {
	double V;
	Vec    second;
};
BoxMoments roundedBox(double a, double b, double c, double R)
{
	const double h[3] = { a / 2, b / 2, c / 2 };
	BoxMoments   out { 0, Vec::Zero() };
	// Pieces are products over the three axes of: the core interval [−h,h] (kind 0), a rounding
	// interval [h, h+R] on either side (kind 1, only as a slab factor), or a quarter disc / eighth ball.
	auto interval0 = [](double hh, int power) { return power == 0 ? 2 * hh : 2 * hh * hh * hh / 3; };
	auto interval1 = [&](double hh, int power) { return power == 0 ? R : (std::pow(hh + R, 3) - std::pow(hh, 3)) / 3; };
	// core + 6 slabs: each axis either core or one of two rounding intervals
	for (int k0 = 0; k0 < 3; ++k0) // 0 = core, 1/2 = the two sides
		for (int k1 = 0; k1 < 3; ++k1)
			for (int k2 = 0; k2 < 3; ++k2) {
				const int kinds[3] = { k0, k1, k2 };
				int       rounded  = (k0 > 0) + (k1 > 0) + (k2 > 0);
				if (rounded > 1) continue;
				double vol = 1;
				for (int i = 0; i < 3; ++i)
					vol *= kinds[i] ? interval1(h[i], 0) : interval0(h[i], 0);
				out.V += vol;
				for (int i = 0; i < 3; ++i) {
					double term = kinds[i] ? interval1(h[i], 2) : interval0(h[i], 2);
					for (int j = 0; j < 3; ++j)
						if (j != i) term *= kinds[j] ? interval1(h[j], 0) : interval0(h[j], 0);
					out.second[i] += term;
				}
			}
	// 12 quarter cylinders: along axis k, centred at (±h_i, ±h_j) in the other two axes.
	const double qArea = pi * R * R / 4, qFirst = R * R * R / 3, qSecond = pi * R * R * R * R / 16;
	for (int k = 0; k < 3; ++k) {
		const int i = (k + 1) % 3, j = (k + 2) % 3;
		for (int corner = 0; corner < 4; ++corner) {
			const double len = 2 * h[k];
			out.V += qArea * len;
			out.second[k] += qArea * 2 * h[k] * h[k] * h[k] / 3;
			// ∫ (h + u)² over the quarter disc (u, v ≥ 0 outwards) — same for both signs
			out.second[i] += len * (qArea * h[i] * h[i] + 2 * h[i] * qFirst + qSecond);
			out.second[j] += len * (qArea * h[j] * h[j] + 2 * h[j] * qFirst + qSecond);
		}
	}
	// 8 eighth balls at (±h_x, ±h_y, ±h_z)
	const double eVol = pi * R * R * R / 6, eFirst = pi * std::pow(R, 4) / 16, eSecond = pi * std::pow(R, 5) / 30;
	for (int corner = 0; corner < 8; ++corner) {
		out.V += eVol;
		for (int i = 0; i < 3; ++i)
			out.second[i] += eVol * h[i] * h[i] + 2 * h[i] * eFirst + eSecond;
	}
	return out;
}

Mat inertiaFromSecond(const Vec& s) { return Vec(s[1] + s[2], s[0] + s[2], s[0] + s[1]).asDiagonal(); }

double relMatrixError(const Mat& got, const Mat& want) { return (got - want).cwiseAbs().maxCoeff() / want.cwiseAbs().maxCoeff(); }

Mat randomRotation(std::mt19937& rng)
{
	std::normal_distribution<double> g;
	Eigen::Quaterniond               q(g(rng), g(rng), g(rng), g(rng));
	return q.normalized().toRotationMatrix();
}

} // namespace

TEST(massExact, SphereFromOnePointAndFromCoincidentPoints)
{
	const double R = 0.7;
	const Vec    c(1, -2, 3);
	for (const auto& verts : { std::vector<Vec> { c }, std::vector<Vec> { c, c, c } }) {
		const auto   m = massProperties<double>(verts, { { 0, 0 } }, {}, R);
		const double V = 4 * pi * R * R * R / 3;
		EXPECT_TRUE(m.exact);
		EXPECT_EQ(m.relError, 0.0);
		EXPECT_EQ(m.evaluations, 0);
		EXPECT_NEAR(m.volume, V, 1e-14 * V);
		EXPECT_LT((m.centroid - c).norm(), 1e-14);
		EXPECT_LT(relMatrixError(m.inertia, 0.4 * V * R * R * Mat::Identity()), 1e-14);
		EXPECT_LT((m.principalAxes - Mat::Identity()).norm(), 1e-14); // isotropic: keeps input axes
	}
}

TEST(massExact, SpherocylinderClosedForms)
{
	std::mt19937 rng(7);
	for (double l : { 0.01, 1.0, 5.0 })
		for (double R : { 0.05, 0.5, 2.0 }) {
			const Mat    Q = randomRotation(rng);
			const Vec    a(0.3, -0.2, 1.1);
			const Vec    b   = a + Q * Vec(0, 0, l);
			const auto   m   = massProperties<double>({ a, b }, { { 0, 1 } }, {}, R);
			const double cyl = pi * R * R * l, hemi = 2 * pi * R * R * R / 3;
			const double V     = cyl + 2 * hemi;
			const double Iaxis = cyl * R * R / 2 + 2 * hemi * 0.4 * R * R;
			// hemisphere about the capsule centre: (2/5) m R² about its base, shifted from its
			// centroid (3R/8 from the base) out to l/2 + 3R/8
			const double Iperp = cyl * (R * R / 4 + l * l / 12) + 2 * hemi * (0.4 * R * R + l * l / 4 + 3 * R * l / 8);
			EXPECT_TRUE(m.exact);
			EXPECT_NEAR(m.volume, V, 1e-14 * V);
			EXPECT_LT((m.centroid - (a + b) / 2).norm(), 1e-14 * (1 + l));
			const Vec d    = (b - a).normalized();
			const Mat want = Iperp * Mat::Identity() + (Iaxis - Iperp) * d * d.transpose();
			EXPECT_LT(relMatrixError(m.inertia, want), 1e-13) << "l=" << l << " R=" << R;
		}
}

TEST(massExact, RoundedBoxAgainstPieceByPieceClosedForm)
{
	for (const Vec& abc : { Vec(1, 2, 3), Vec(0.1, 5, 0.7), Vec(1, 1, 1) })
		for (double R : { 0.01, 0.3, 4.0 }) {
			Mesh             m    = box(abc[0], abc[1], abc[2]);
			const auto       got  = massProperties<double>(m.v, {}, m.f, R);
			const BoxMoments want = roundedBox(abc[0], abc[1], abc[2], R);
			const double     Vformula
			        = abc.prod() + 2 * R * (abc[0] * abc[1] + abc[1] * abc[2] + abc[2] * abc[0]) + pi * R * R * abc.sum() + 4 * pi * R * R * R / 3;
			EXPECT_NEAR(want.V, Vformula, 1e-13 * Vformula); // the two oracles agree
			EXPECT_TRUE(got.exact);
			EXPECT_NEAR(got.volume, Vformula, 1e-14 * Vformula);
			EXPECT_LT((got.centroid - abc / 2).norm(), 1e-14 * abc.norm());
			EXPECT_LT(relMatrixError(got.inertia, inertiaFromSecond(want.second)), 1e-13);
		}
}

TEST(massExact, PlateOneSidedTwoSidedAndWithEdgesIsARoundedBoxOfZeroThickness)
{
	const double           a = 2, b = 0.5, R = 0.25;
	const std::vector<Vec> v { { 0, 0, 0 }, { a, 0, 0 }, { a, b, 0 }, { 0, b, 0 } };
	const BoxMoments       want = roundedBox(a, b, 0, R);
	const Edges            boundary { { 0, 1 }, { 1, 2 }, { 2, 3 }, { 3, 0 } };
	for (const Faces& f : { Faces { { 0, 1, 2, 3 } }, Faces { { 0, 1, 2, 3 }, { 3, 2, 1, 0 } }, Faces { { 3, 2, 1, 0 } } }) {
		for (const Edges& e : { Edges {}, boundary }) {
			const auto got = massProperties<double>(v, e, f, R);
			EXPECT_TRUE(got.exact);
			EXPECT_NEAR(got.volume, want.V, 1e-14 * want.V);
			EXPECT_LT((got.centroid - Vec(a / 2, b / 2, 0)).norm(), 1e-14);
			EXPECT_LT(relMatrixError(got.inertia, inertiaFromSecond(want.second)), 1e-13);
		}
	}
	// A triangle plate with a vertex in the middle of an edge (a degenerate, straight corner).
	const std::vector<Vec> t { { 0, 0, 0 }, { 1, 0, 0 }, { 2, 0, 0 }, { 0, 1, 0 } };
	const auto             tri       = massProperties<double>(t, {}, { { 0, 1, 2, 3 } }, R);
	const double           perimeter = 2 + 1 + std::sqrt(5.0);
	const double           V         = 2 * R * 1.0 + pi * R * R * perimeter / 2 * 1.0 + 4 * pi * R * R * R / 3;
	// plate Steiner: 2 A R + (R²/2) Σ L π + 4πR³/3, with A = 1
	EXPECT_TRUE(tri.exact);
	EXPECT_NEAR(tri.volume, V, 1e-14 * V);
}

TEST(massExact, SteinerVolumeOnKnownPolyhedra)
{
	std::vector<Mesh> shapes;
	shapes.push_back(box(1, 1, 1));
	shapes.push_back({ { { 1, 1, 1 }, { 1, -1, -1 }, { -1, 1, -1 }, { -1, -1, 1 } }, { { 0, 1, 2 }, { 0, 3, 1 }, { 0, 2, 3 }, { 1, 3, 2 } } });
	shapes.push_back({ { { 1, 0, 0 }, { -1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 }, { 0, 0, 1 }, { 0, 0, -1 } },
	                   { { 0, 2, 4 }, { 2, 1, 4 }, { 1, 3, 4 }, { 3, 0, 4 }, { 2, 0, 5 }, { 1, 2, 5 }, { 3, 1, 5 }, { 0, 3, 5 } } });
	shapes.push_back({ { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 2 }, { 1, 0, 2 }, { 0, 1, 2 } },
	                   { { 0, 2, 1 }, { 3, 4, 5 }, { 0, 1, 4, 3 }, { 1, 2, 5, 4 }, { 2, 0, 3, 5 } } });
	for (const Mesh& m : shapes)
		for (double R : { 0.01, 0.2, 3.0 }) {
			const auto   got  = massProperties<double>(m.v, {}, m.f, R);
			const double want = steinerVolume(m, R);
			EXPECT_TRUE(got.exact);
			EXPECT_NEAR(got.volume, want, 1e-14 * want) << m.v.size() << " vertices, R=" << R;
		}
}

TEST(massExact, SteinerVolumeOnRandomConvexHullsAndInsideVertices)
{
	std::mt19937                           rng(12345);
	std::uniform_real_distribution<double> u(-1, 1);
	for (int trial = 0; trial < 20; ++trial) {
		Mesh m;
		for (int i = 0; i < 10; ++i)
			m.v.emplace_back(u(rng), u(rng), 0.3 * u(rng));
		m.f = hullTriangles(m.v);
		// Points strictly inside the hull are allowed (they are part of P): hull faces index
		// only hull vertices; the interior ones must not change the result.
		const double R    = 0.05 + 0.5 * (u(rng) + 1);
		const auto   got  = massProperties<double>(m.v, {}, m.f, R);
		const double want = steinerVolume(m, R);
		EXPECT_TRUE(got.exact) << "trial " << trial;
		EXPECT_NEAR(got.volume, want, 1e-13 * want) << "trial " << trial;
	}
}

TEST(massExact, ConvexInertiaMatchesTheAdaptiveMethodOnRandomHulls)
{
	std::mt19937                           rng(99);
	std::uniform_real_distribution<double> u(-1, 1);
	for (int trial = 0; trial < 3; ++trial) {
		Mesh m;
		for (int i = 0; i < 9; ++i)
			m.v.emplace_back(u(rng), 0.6 * u(rng), u(rng));
		m.f                   = hullTriangles(m.v);
		const double R        = 0.15;
		const auto   exact    = massProperties<double>(m.v, {}, m.f, R);
		const auto   adaptive = massProperties<double>(m.v, {}, m.f, R, 1e-8, MassMethod::Adaptive);
		ASSERT_TRUE(exact.exact);
		ASSERT_FALSE(adaptive.exact);
		EXPECT_LE(adaptive.relError, 1e-8);
		EXPECT_LE(std::abs(adaptive.volume - exact.volume), adaptive.relError * exact.volume);
		EXPECT_LE(relMatrixError(adaptive.inertia, exact.inertia), adaptive.relError);
		EXPECT_LT((adaptive.centroid - exact.centroid).norm(), 1e-7);
	}
}

TEST(massExact, ZeroRadiusLimitGivesThePolyhedron)
{
	const double s = 1.7, R = 1e-12;
	Mesh         cube = box(s, s, s);
	const auto   c    = massProperties<double>(cube.v, {}, cube.f, R);
	const double V    = s * s * s;
	EXPECT_NEAR(c.volume, V, 1e-10 * V);
	EXPECT_LT(relMatrixError(c.inertia, V * s * s / 6 * Mat::Identity()), 1e-10);
	// regular tetrahedron of edge a: I = m a²/20 about every axis through the centroid
	const std::vector<Vec> t { { 1, 1, 1 }, { 1, -1, -1 }, { -1, 1, -1 }, { -1, -1, 1 } };
	const Faces            tf { { 0, 1, 2 }, { 0, 3, 1 }, { 0, 2, 3 }, { 1, 3, 2 } };
	const auto             tet = massProperties<double>(t, {}, tf, R);
	const double           a = std::sqrt(8.0), Vt = a * a * a / (6 * std::sqrt(2.0));
	EXPECT_NEAR(tet.volume, Vt, 1e-10 * Vt);
	EXPECT_LT(tet.centroid.norm(), 1e-12);
	EXPECT_LT(relMatrixError(tet.inertia, Vt * a * a / 20 * Mat::Identity()), 1e-10);
}

TEST(massExact, InertiaSymmetricPositiveAndPrincipalFrameRightHanded)
{
	std::mt19937                           rng(5);
	std::uniform_real_distribution<double> u(-1, 1);
	for (int trial = 0; trial < 10; ++trial) {
		Mesh m;
		for (int i = 0; i < 8; ++i)
			m.v.emplace_back(2 * u(rng), u(rng), 0.5 * u(rng));
		m.f          = hullTriangles(m.v);
		const auto p = massProperties<double>(m.v, {}, m.f, 0.1);
		EXPECT_LT((p.inertia - p.inertia.transpose()).norm(), 1e-15 * p.inertia.norm());
		EXPECT_GT(p.principalMoments[0], 0);
		EXPECT_LE(p.principalMoments[0], p.principalMoments[1]);
		EXPECT_LE(p.principalMoments[1], p.principalMoments[2]);
		EXPECT_NEAR(p.principalAxes.determinant(), 1.0, 1e-13);
		const Mat back = p.principalAxes * p.principalMoments.asDiagonal() * p.principalAxes.transpose();
		EXPECT_LT(relMatrixError(back, p.inertia), 1e-13);
		// triangle inequality of principal moments of a real body
		EXPECT_LE(p.principalMoments[2], p.principalMoments[0] + p.principalMoments[1]);
	}
	// A cube: equal moments, still an orthonormal right-handed frame.
	Mesh       cube = box(1, 1, 1);
	const auto c    = massProperties<double>(cube.v, {}, cube.f, 0.2);
	EXPECT_NEAR(c.principalAxes.determinant(), 1.0, 1e-13);
	EXPECT_LT((c.principalAxes.transpose() * c.principalAxes - Mat::Identity()).norm(), 1e-13);
}

TEST(massExact, InvariantUnderRigidMotions)
{
	std::mt19937                           rng(31);
	std::uniform_real_distribution<double> u(-1, 1);
	Mesh                                   m;
	for (int i = 0; i < 10; ++i)
		m.v.emplace_back(u(rng), u(rng), u(rng));
	m.f              = hullTriangles(m.v);
	const double R   = 0.2;
	const auto   ref = massProperties<double>(m.v, {}, m.f, R);
	for (int trial = 0; trial < 10; ++trial) {
		const Mat        Q = randomRotation(rng);
		const Vec        t(10 * u(rng), 10 * u(rng), 10 * u(rng));
		std::vector<Vec> moved;
		for (const Vec& v : m.v)
			moved.push_back(Q * v + t);
		const auto got = massProperties<double>(moved, {}, m.f, R);
		EXPECT_NEAR(got.volume, ref.volume, 1e-13 * ref.volume);
		EXPECT_LT((got.principalMoments - ref.principalMoments).norm(), 1e-12 * ref.principalMoments.norm());
		EXPECT_LT((got.centroid - (Q * ref.centroid + t)).norm(), 1e-12 * (1 + t.norm()));
		EXPECT_LT(relMatrixError(got.inertia, Q * ref.inertia * Q.transpose()), 1e-12);
	}
}

TEST(massExact, InwardWoundMeshIsReorientedAndCollinearPolylineIsACapsule)
{
	Mesh m       = box(1, 2, 3);
	Mesh flipped = m;
	for (auto& loop : flipped.f)
		std::reverse(loop.begin(), loop.end());
	const auto a = massProperties<double>(m.v, {}, m.f, 0.3);
	const auto b = massProperties<double>(flipped.v, {}, flipped.f, 0.3);
	EXPECT_TRUE(b.exact);
	EXPECT_NEAR(a.volume, b.volume, 1e-14 * a.volume);
	// three collinear edges, out of order, covering [0, 3]: the capsule of length 3
	const std::vector<Vec> v { { 2, 0, 0 }, { 0, 0, 0 }, { 3, 0, 0 }, { 1, 0, 0 } };
	const auto             cap = massProperties<double>(v, { { 1, 3 }, { 2, 0 }, { 0, 3 } }, {}, 0.5);
	EXPECT_TRUE(cap.exact);
	EXPECT_NEAR(cap.volume, pi * 0.25 * 3 + 4 * pi * 0.125 / 3, 1e-14);
	// a gap in the cover is not convex: adaptive
	const auto gap = massProperties<double>(v, { { 1, 3 }, { 0, 2 } }, {}, 0.2, 1e-4);
	EXPECT_FALSE(gap.exact);
}

TEST(massExact, ConvexPathIsFastOnAFewHundredFaces)
{
	// geodesic-like convex polyhedron: hull of 152 points on an ellipsoid → 300 triangles
	std::mt19937                     rng(2);
	std::normal_distribution<double> g;
	Mesh                             m;
	for (int i = 0; i < 152; ++i) {
		Vec x(g(rng), g(rng), g(rng));
		x.normalize();
		m.v.push_back(Vec(2 * x[0], x[1], 0.7 * x[2]));
	}
	m.f = hullTriangles(m.v);
	ASSERT_EQ(m.f.size(), 300u);
	const auto   t0      = std::chrono::steady_clock::now();
	const auto   p       = massProperties<double>(m.v, {}, m.f, 0.1);
	const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
	EXPECT_TRUE(p.exact);
	EXPECT_NEAR(p.volume, steinerVolume(m, 0.1), 1e-13 * p.volume);
	RecordProperty("convex300_seconds", std::to_string(seconds));
	EXPECT_LT(seconds, 0.5);
}

TEST(massExact, BadInputThrowsNamingTheProblem)
{
	const std::vector<Vec> v { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } };
	auto                   message = [](auto&& call) {
                try {
                        call();
                } catch (const std::invalid_argument& e) {
                        return std::string(e.what());
                }
                return std::string("no throw");
	};
	EXPECT_NE(message([&] { massProperties<double>(v, {}, {}, 0.0); }).find("radius"), std::string::npos);
	EXPECT_NE(message([&] { massProperties<double>(v, {}, {}, -1.0); }).find("radius"), std::string::npos);
	EXPECT_NE(message([&] { massProperties<double>(v, {}, {}, std::nan("")); }).find("radius"), std::string::npos);
	EXPECT_NE(message([&] { massProperties<double>(v, {}, {}, INFINITY); }).find("radius"), std::string::npos);
	EXPECT_NE(message([&] { massProperties<double>({}, {}, {}, 1.0); }).find("no vertices"), std::string::npos);
	EXPECT_NE(message([&] { massProperties<double>(v, { { 0, 3 } }, {}, 1.0); }).find("edge 0"), std::string::npos);
	EXPECT_NE(message([&] { massProperties<double>(v, {}, { { 0, 1, -1 } }, 1.0); }).find("face 0"), std::string::npos);
	EXPECT_NE(message([&] { massProperties<double>(v, {}, { { 0, 1 } }, 1.0); }).find("fewer than 3"), std::string::npos);
	EXPECT_NE(message([&] { massProperties<double>(v, {}, {}, 1.0, 0.0); }).find("relTol"), std::string::npos);
	EXPECT_NE(message([&] { massProperties<double>(v, {}, {}, 1.0, -1e-3); }).find("relTol"), std::string::npos);
	const std::vector<Vec> bent { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0.5 }, { 0, 1, 0 } };
	EXPECT_NE(message([&] { massProperties<double>(bent, {}, { { 0, 1, 2, 3 } }, 1.0); }).find("not planar"), std::string::npos);
	const std::vector<Vec> dart { { 0, 0, 0 }, { 2, 0, 0 }, { 1, 0.3, 0 }, { 1, 2, 0 } };
	EXPECT_NE(message([&] { massProperties<double>(dart, {}, { { 0, 1, 2, 3 } }, 1.0); }).find("not convex"), std::string::npos);
	const std::vector<Vec> line { { 0, 0, 0 }, { 1, 0, 0 }, { 2, 0, 0 } };
	EXPECT_NE(message([&] { massProperties<double>(line, {}, { { 0, 1, 2 } }, 1.0); }).find("zero area"), std::string::npos);
	const std::vector<Vec> nan { { 0, 0, std::nan("") } };
	EXPECT_NE(message([&] { massProperties<double>(nan, {}, {}, 1.0); }).find("vertex 0"), std::string::npos);
}
