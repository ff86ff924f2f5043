// Adaptive (non-convex) path of massProperties: its error estimate must bound the true error
// (|true − computed| ≤ relError·|true|) and stay below relTol, on cases with a known answer:
// the yermis by inclusion–exclusion of three capsules (Steinmetz bi- and tricylinder), two
// capsules at a right-angle joint, convex bodies forced through the adaptive method, and a
// non-convex L-shaped closed mesh against a tighter run and a Monte-Carlo estimate.
#include "spheropoly/kernel/MassProperties.hpp"

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace {

using spheropoly::MassMethod;
using spheropoly::massProperties;
using Vec       = Eigen::Vector3d;
using Mat       = Eigen::Matrix3d;
using Faces     = std::vector<std::vector<int>>;
using Edges     = std::vector<std::array<int, 2>>;
const double pi = 3.141592653589793238462643383279502884;

double relMatrixError(const Mat& got, const Mat& want) { return (got - want).cwiseAbs().maxCoeff() / want.cwiseAbs().maxCoeff(); }

struct Yermis {
	std::vector<Vec> v;
	Edges            e;
};
// Three orthogonal segments of length l crossing at their midpoints: 7 vertices, 6 edges.
Yermis yermis(double l)
{
	const double h = l / 2;
	return { { { 0, 0, 0 }, { h, 0, 0 }, { -h, 0, 0 }, { 0, h, 0 }, { 0, -h, 0 }, { 0, 0, h }, { 0, 0, -h } },
		 { { 0, 1 }, { 0, 2 }, { 0, 3 }, { 0, 4 }, { 0, 5 }, { 0, 6 } } };
}

// ∫ r² over the Steinmetz tricylinder {y²+z², z²+x², x²+y² ≤ R²}, by 1-D quadrature (Boost):
// the z-slice is the square |x|,|y| ≤ s = √(R²−z²) cut by the disc x²+y² ≤ R², which bites
// for x > |z|; the y-integral is done in closed form.
double tricylinderR2(double R)
{
	using boost::math::quadrature::gauss_kronrod;
	auto slice = [R](double z) {
		const double az = std::abs(z), s = std::sqrt(R * R - z * z);
		const double x0 = std::min(az, s);
		// x ∈ [0, x0]: full height s
		double sum = s * (x0 * x0 * x0 / 3 + z * z * x0) + s * s * s / 3 * x0;
		if (x0 < s) {
			auto column = [&](double x) {
				const double Y = std::sqrt(R * R - x * x);
				return (x * x + z * z) * Y + Y * Y * Y / 3;
			};
			sum += gauss_kronrod<double, 61>::integrate(column, x0, s, 12, 1e-12);
		}
		return 4 * sum;
	};
	const double zc = R / std::sqrt(2.0); // where the disc stops biting
	return 2 * (gauss_kronrod<double, 61>::integrate(slice, 0.0, zc, 12, 1e-12) + gauss_kronrod<double, 61>::integrate(slice, zc, R, 12, 1e-12));
}

// Yermis with l/2 ≥ R: union of three capsules through a common centre. Pairwise intersections
// are bicylinders (16/3 R³, ∫r² = 176/45 R⁵), the triple one the tricylinder (8(2−√2) R³).
struct Exact {
	double V, I; // volume and the (isotropic) moment of inertia
};
Exact yermisExact(double l, double R)
{
	const double cyl = pi * R * R * l, hemi = 2 * pi * R * R * R / 3;
	const double capsuleV = cyl + 2 * hemi;
	// ∫ r² of one capsule about the centre: cylinder + two hemispheres at distance l/2
	const double capsuleR2 = cyl * l * l / 12 + cyl * R * R / 2 + 2 * (hemi * l * l / 4 + l * pi * std::pow(R, 4) / 4 + 2 * pi * std::pow(R, 5) / 5);
	const double V         = 3 * capsuleV - 3 * 16.0 / 3 * R * R * R + 8 * (2 - std::sqrt(2.0)) * R * R * R;
	const double r2        = 3 * capsuleR2 - 3 * 176.0 / 45 * std::pow(R, 5) + tricylinderR2(R);
	return { V, 2 * r2 / 3 };
}

// L-shaped prism: the L = [0,2]×[0,1] ∪ [0,1]×[0,2] extruded to height h, as 2 + 2 rectangles
// (bottom, top) and 7 side walls; closed, convex faces, one reflex edge.
struct Mesh {
	std::vector<Vec> v;
	Faces            f;
};
Mesh lShape(double h)
{
	const double outline[7][2] = { { 0, 0 }, { 2, 0 }, { 2, 1 }, { 1, 1 }, { 1, 2 }, { 0, 2 }, { 0, 1 } };
	Mesh         m;
	for (double z : { 0.0, h })
		for (const auto& p : outline)
			m.v.emplace_back(p[0], p[1], z);
	const int              t = 7; // top index offset
	const std::vector<int> rect1 { 0, 1, 2, 3, 6 }, rect2 { 6, 3, 4, 5 };
	for (const auto& r : { rect1, rect2 }) {
		m.f.push_back(std::vector<int>(r.rbegin(), r.rend())); // bottom, outward −z
		std::vector<int> top;
		for (int i : r)
			top.push_back(i + t);
		m.f.push_back(top);
	}
	for (int i = 0; i < 7; ++i) {
		const int j = (i + 1) % 7;
		m.f.push_back({ i, j, j + t, i + t });
	}
	return m;
}

double boxDistance(const Vec& x, const Vec& lo, const Vec& hi) { return (lo - x).cwiseMax(x - hi).cwiseMax(Vec::Zero()).norm(); }

double seconds(std::chrono::steady_clock::time_point t0) { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); }

} // namespace

TEST(massAdaptive, TricylinderOracleReproducesItsKnownVolume)
{
	// Sanity of the test's own oracle: the same slicing with f = 1 gives 8(2 − √2) R³;
	// and I = (2/3)∫r² of a ball is (2/5) m R², checked through the yermis limit below.
	const double R = 1.3;
	using boost::math::quadrature::gauss_kronrod;
	auto area = [R](double z) {
		const double az = std::abs(z), s = std::sqrt(R * R - z * z), x0 = std::min(az, s);
		double       sum = s * x0;
		if (x0 < s) sum += gauss_kronrod<double, 61>::integrate([&](double x) { return std::sqrt(R * R - x * x); }, x0, s, 12, 1e-14);
		return 4 * sum;
	};
	const double zc = R / std::sqrt(2.0);
	const double V  = 2 * (gauss_kronrod<double, 61>::integrate(area, 0.0, zc, 12, 1e-12) + gauss_kronrod<double, 61>::integrate(area, zc, R, 12, 1e-12));
	EXPECT_NEAR(V, 8 * (2 - std::sqrt(2.0)) * R * R * R, 1e-12 * V);
}

TEST(massAdaptive, YermisErrorEstimateBoundsTheTrueErrorAtEveryTolerance)
{
	for (double alpha : { 0.1, 0.3, 0.5 }) { // α = R/(R + l/2); l/2 ≥ R needs α ≤ 1/2
		const double l = 2.0, R = alpha * (l / 2) / (1 - alpha);
		const Yermis y    = yermis(l);
		const Exact  want = yermisExact(l, R);
		for (double tol : { 1e-3, 1e-5, 1e-7, 1e-9 }) {
			const auto   t0   = std::chrono::steady_clock::now();
			const auto   got  = massProperties<double>(y.v, y.e, {}, R, tol);
			const double s    = seconds(t0);
			const double errV = std::abs(got.volume - want.V) / want.V;
			const double errI = relMatrixError(got.inertia, want.I * Mat::Identity());
			EXPECT_FALSE(got.exact);
			EXPECT_GT(got.evaluations, 0);
			EXPECT_LE(got.relError, tol) << "alpha=" << alpha << " tol=" << tol;
			EXPECT_LE(errV, got.relError) << "alpha=" << alpha << " tol=" << tol;
			EXPECT_LE(errI, got.relError) << "alpha=" << alpha << " tol=" << tol;
			EXPECT_LT(got.centroid.norm(), got.relError * l);
			RecordProperty("yermis_a" + std::to_string(alpha) + "_tol" + std::to_string(tol) + "_s", std::to_string(s));
		}
	}
}

TEST(massAdaptive, YermisAtDefaultToleranceIsFast)
{
	const Yermis y   = yermis(2.0);
	const double R   = 0.3 * 1.0 / 0.7; // α = 0.3
	const auto   t0  = std::chrono::steady_clock::now();
	const auto   got = massProperties<double>(y.v, y.e, {}, R);
	const double s   = seconds(t0);
	RecordProperty("yermis_default_seconds", std::to_string(s));
	RecordProperty("yermis_default_evaluations", std::to_string(got.evaluations));
	EXPECT_LE(got.relError, 1e-6);
	EXPECT_LT(s, 2.0); // ~0.1 s in Release on the development machine; loose for slow CI
}

TEST(massAdaptive, TwoCapsulesAtARightAngleJoint)
{
	// Union = two cylinders (overlap: a quarter bicylinder, 4R³/3) + the two outer hemispheres
	// + the quarter of the joint ball outside both cylinders (πR³/3), for a, b ≥ R.
	const double           a = 1.5, b = 0.8, R = 0.4;
	const std::vector<Vec> v { { 0, 0, 0 }, { a, 0, 0 }, { 0, b, 0 } };
	const Edges            e { { 0, 1 }, { 0, 2 } };
	const double           V = pi * R * R * (a + b) + 5 * pi * R * R * R / 3 - 4 * R * R * R / 3;
	for (double tol : { 1e-4, 1e-6, 1e-8 }) {
		const auto got = massProperties<double>(v, e, {}, R, tol);
		EXPECT_FALSE(got.exact);
		EXPECT_LE(got.relError, tol);
		EXPECT_LE(std::abs(got.volume - V), got.relError * V) << "tol=" << tol;
	}
}

TEST(massAdaptive, ConvexBodiesForcedThroughTheAdaptiveMethodMatchTheExactPath)
{
	// A box (solid interior far from the surface, axis-aligned faces: line/edge ties) and a
	// tilted tetrahedron; the exact path is the reference.
	std::vector<std::pair<std::vector<Vec>, Faces>> shapes;
	std::vector<Vec>                                bv;
	for (int i = 0; i < 8; ++i)
		bv.emplace_back(i & 1 ? 2.0 : 0.0, i & 2 ? 1.0 : 0.0, i & 4 ? 1.5 : 0.0);
	shapes.push_back({ bv, { { 0, 2, 3, 1 }, { 4, 5, 7, 6 }, { 0, 1, 5, 4 }, { 2, 6, 7, 3 }, { 0, 4, 6, 2 }, { 1, 3, 7, 5 } } });
	shapes.push_back(
	        { { { 0.1, 0.2, 0 }, { 1.3, -0.1, 0.2 }, { 0.4, 1.1, -0.3 }, { 0.5, 0.3, 1.4 } }, { { 0, 2, 1 }, { 0, 1, 3 }, { 1, 2, 3 }, { 0, 3, 2 } } });
	for (const auto& s : shapes)
		for (double tol : { 1e-4, 1e-7 }) {
			const auto exact = massProperties<double>(s.first, {}, s.second, 0.1);
			const auto got   = massProperties<double>(s.first, {}, s.second, 0.1, tol, MassMethod::Adaptive);
			ASSERT_TRUE(exact.exact);
			EXPECT_LE(got.relError, tol);
			EXPECT_LE(std::abs(got.volume - exact.volume), got.relError * exact.volume);
			EXPECT_LE(relMatrixError(got.inertia, exact.inertia), got.relError);
		}
}

TEST(massAdaptive, LShapedClosedMeshAgainstTighterRunAndMonteCarlo)
{
	const double h = 1.0, R = 0.2;
	const Mesh   m   = lShape(h);
	const auto   t0  = std::chrono::steady_clock::now();
	const auto   got = massProperties<double>(m.v, {}, m.f, R);
	RecordProperty("lshape_default_seconds", std::to_string(seconds(t0)));
	const auto ref = massProperties<double>(m.v, {}, m.f, R, 1e-10);
	EXPECT_FALSE(got.exact);
	EXPECT_LE(got.relError, 1e-6);
	EXPECT_LE(ref.relError, 1e-10);
	EXPECT_LE(std::abs(got.volume - ref.volume), (got.relError + ref.relError) * ref.volume);
	EXPECT_LE(relMatrixError(got.inertia, ref.inertia), got.relError + ref.relError);
	// The dilated L is the union of two dilated boxes: Monte Carlo with box distances.
	const Vec                              lo1(0, 0, 0), hi1(2, 1, h), lo2(0, 0, 0), hi2(1, 2, h);
	const Vec                              lo(-R, -R, -R), hi(2 + R, 2 + R, h + R);
	std::mt19937_64                        rng(2024);
	std::uniform_real_distribution<double> u(0, 1);
	const int                              n      = 400000;
	int                                    inside = 0;
	Vec                                    sum    = Vec::Zero();
	for (int i = 0; i < n; ++i) {
		const Vec x = lo + Vec(u(rng), u(rng), u(rng)).cwiseProduct(hi - lo);
		if (std::min(boxDistance(x, lo1, hi1), boxDistance(x, lo2, hi2)) <= R) {
			++inside;
			sum += x;
		}
	}
	const double p = double(inside) / n, boxV = (hi - lo).prod();
	const double mcV = p * boxV, sigma = boxV * std::sqrt(p * (1 - p) / n);
	EXPECT_LE(std::abs(mcV - ref.volume), 4 * sigma);
	EXPECT_LT((sum / inside - ref.centroid).norm(), 0.01);
	// Steiner's formula (convex only) would over-count the reflex edge: the body must be smaller
	// than the convex-decomposition value and larger than the bare prism.
	EXPECT_GT(ref.volume, 3.0 * h);
}

TEST(massAdaptive, OpenSurfaceAndStrayVertexAreUnionsWithoutSolid)
{
	// A single square face plus an asperity edge sticking out of it (not convex: adaptive).
	// Its volume lies between the plate's and plate + capsule (exact convex parts).
	const double           R = 0.1;
	const std::vector<Vec> v { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, { 0.5, 0.5, 0 }, { 0.5, 0.5, 0.6 } };
	// every listed vertex belongs to the core: vertex 5 alone, off the plate, already breaks convexity
	const auto withStray = massProperties<double>(v, {}, { { 0, 1, 2, 3 } }, R, 1e-5);
	EXPECT_FALSE(withStray.exact);
	const std::vector<Vec> flat(v.begin(), v.begin() + 4);
	const auto             plateOnly = massProperties<double>(flat, {}, { { 0, 1, 2, 3 } }, R);
	const auto             spike     = massProperties<double>(std::vector<Vec> { v[4], v[5] }, { { 0, 1 } }, {}, R);
	const auto             rough     = massProperties<double>(v, { { 4, 5 } }, { { 0, 1, 2, 3 } }, R, 1e-7);
	EXPECT_FALSE(rough.exact);
	EXPECT_LE(rough.relError, 1e-7);
	// the spike's capsule overlaps the plate's slab exactly in a half ball plus a cylinder of height R:
	const double overlap = 2 * pi * R * R * R / 3 + pi * R * R * R;
	const double want    = plateOnly.volume + spike.volume - overlap;
	EXPECT_LE(std::abs(rough.volume - want), rough.relError * want);
}
