// Metamorphic invariants of the distance queries on random input (double and long double), and the
// continuity of segment-segment distance as two overlapping segments become parallel.
//   * rigid motion: the distance is invariant. The moved input is rounded: each point moves by up to
//     about 2 eps |x| (a rotated coordinate is a rounded 3-term dot product plus a translation), so
//     d moves by up to 4 eps X (X = the largest coordinate of either pose), plus the query error of
//     both poses, 2 C eps L' (L' = the case diameter, C = 40 as argued in test_dist_exact.cpp);
//   * argument swap and reversal: the distance is the same function of the same points, so the two
//     results differ only by the query error of each, 2 C eps L; on well-conditioned input the
//     parameters and feature codes swap as well;
//   * scaling by a power of two is exact in floating point, so every result scales exactly
//     (bitwise) and the feature codes do not change: the tolerances are relative; scaling by 3.7 is
//     rounded and agrees within the same bound as a rigid motion.
#include <spheropoly/kernel/DistPointPolygon.hpp>
#include <spheropoly/kernel/DistPointSegment.hpp>
#include <spheropoly/kernel/DistSegmentSegment.hpp>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

using namespace spheropoly;

namespace {

constexpr double kQueryC = 40; // query error bound in eps L (test_dist_exact.cpp)

template <class Real> struct Random {
	using V = Vec3<Real>;
	std::mt19937_64 gen;
	explicit Random(std::uint64_t seed)
	        : gen(seed)
	{
	}
	Real                      uni(double lo, double hi) { return Real(std::uniform_real_distribution<double>(lo, hi)(gen)); }
	V                         box(double h) { return V(uni(-h, h), uni(-h, h), uni(-h, h)); }
	Eigen::Matrix<Real, 3, 3> rotation()
	{
		Eigen::Quaternion<Real> q(uni(-1, 1), uni(-1, 1), uni(-1, 1), uni(-1, 1));
		q.normalize();
		return q.toRotationMatrix();
	}
	// Segment pairs: half generic, half nearly parallel (angle 1e-12 .. 1e-3) and overlapping.
	std::array<V, 4> segmentPair(int i)
	{
		if (i % 2 == 0) return { box(1), box(1), box(1), box(1) };
		const V    a0 = box(1), a1 = box(1), dir = a1 - a0;
		const Real angle  = Real(std::pow(10.0, static_cast<double>(uni(-12, -3))));
		const V    axis   = dir.cross(box(1)).normalized();
		const V    turned = Eigen::AngleAxis<Real>(angle, axis) * dir;
		const V    b0     = a0 + uni(-0.5, 0.5) * dir + uni(-0.1, 0.1) * axis;
		return { a0, a1, b0, V(b0 + uni(0.3, 1.2) * turned) };
	}
};

template <class Real> Real diameter(const std::vector<Vec3<Real>>& pts)
{
	Real best = 0;
	for (const auto& x : pts)
		for (const auto& y : pts)
			best = std::max(best, (x - y).norm());
	return best;
}

template <class Real> Real maxCoord(const std::vector<Vec3<Real>>& pts)
{
	Real best = 0;
	for (const auto& x : pts)
		best = std::max(best, x.cwiseAbs().maxCoeff());
	return best;
}

template <class Real> class DistInvariants : public ::testing::Test {
protected:
	static Real eps() { return std::numeric_limits<Real>::epsilon(); }
};
using RealTypes = ::testing::Types<double, long double>;
TYPED_TEST_SUITE(DistInvariants, RealTypes);

TYPED_TEST(DistInvariants, SegmentSegmentRigidMotionSwapAndScaling)
{
	using R = TypeParam;
	using V = Vec3<R>;
	Random<R> rnd(11);
	for (int i = 0; i < 20000; ++i) {
		const auto [a0, a1, b0, b1] = rnd.segmentPair(i);
		const auto base             = distSegmentSegment(a0, a1, b0, b1);
		const R    d                = std::sqrt(base.sqrDistance);
		const R    L                = diameter<R>({ a0, a1, b0, b1 });
		// rigid motion, translated up to 100 L away
		const auto rot   = rnd.rotation();
		const V    shift = rnd.box(100);
		auto       move  = [&](const V& x) { return V(rot * x + shift); };
		const V    m0 = move(a0), m1 = move(a1), n0 = move(b0), n1 = move(b1);
		const R    moved = std::sqrt(distSegmentSegment(m0, m1, n0, n1).sqrDistance);
		const R    X     = std::max(maxCoord<R>({ a0, a1, b0, b1 }), maxCoord<R>({ m0, m1, n0, n1 }));
		ASSERT_LE(std::abs(moved - d), (2 * kQueryC * L + 4 * X) * this->eps()) << i;
		// swapping the segments, and reversing A
		const auto swapped = distSegmentSegment(b0, b1, a0, a1);
		ASSERT_LE(std::abs(std::sqrt(swapped.sqrDistance) - d), 2 * kQueryC * L * this->eps()) << i;
		const auto reversed = distSegmentSegment(a1, a0, b0, b1);
		ASSERT_LE(std::abs(std::sqrt(reversed.sqrDistance) - d), 2 * kQueryC * L * this->eps()) << i;
		if (i % 2 == 0 && !base.parallel) { // generic: the minimiser is unique and well-conditioned
			const R sinAngle = (a1 - a0).cross(b1 - b0).norm() / ((a1 - a0).norm() * (b1 - b0).norm());
			if (sinAngle > R(1e-2)) {
				ASSERT_NEAR(static_cast<double>(swapped.s), static_cast<double>(base.t), 1e-9) << i;
				ASSERT_NEAR(static_cast<double>(swapped.t), static_cast<double>(base.s), 1e-9) << i;
				ASSERT_EQ(swapped.featureA, base.featureB) << i;
				ASSERT_EQ(swapped.featureB, base.featureA) << i;
				ASSERT_NEAR(static_cast<double>(reversed.s), 1 - static_cast<double>(base.s), 1e-9) << i;
			}
		}
		// exact scaling by 2^k: every result scales exactly
		for (const int k : { -20, 7 }) {
			const R    lambda = std::ldexp(R(1), k);
			const auto scaled = distSegmentSegment(V(lambda * a0), V(lambda * a1), V(lambda * b0), V(lambda * b1));
			ASSERT_EQ(scaled.sqrDistance, lambda * lambda * base.sqrDistance) << i;
			ASSERT_EQ(scaled.s, base.s);
			ASSERT_EQ(scaled.t, base.t);
			ASSERT_EQ(scaled.featureA, base.featureA);
			ASSERT_EQ(scaled.featureB, base.featureB);
			ASSERT_EQ(scaled.parallel, base.parallel);
			ASSERT_EQ(scaled.overlap, base.overlap);
		}
		// rounded scaling by 3.7
		const R mu     = R(3.7);
		const R scaled = std::sqrt(distSegmentSegment(V(mu * a0), V(mu * a1), V(mu * b0), V(mu * b1)).sqrDistance);
		ASSERT_LE(std::abs(scaled - mu * d), (2 * kQueryC + 4) * mu * L * this->eps()) << i;
	}
}

TYPED_TEST(DistInvariants, PointSegmentRigidMotionAndScaling)
{
	using R = TypeParam;
	using V = Vec3<R>;
	Random<R> rnd(12);
	for (int i = 0; i < 20000; ++i) {
		const V    p = rnd.box(2), p0 = rnd.box(1), p1 = rnd.box(1);
		const auto base = distPointSegment(p, p0, p1);
		const R    d = std::sqrt(base.sqrDistance), L = diameter<R>({ p, p0, p1 });
		const auto rot   = rnd.rotation();
		const V    shift = rnd.box(100);
		auto       move  = [&](const V& x) { return V(rot * x + shift); };
		const R    moved = std::sqrt(distPointSegment(move(p), move(p0), move(p1)).sqrDistance);
		const R    X     = std::max(maxCoord<R>({ p, p0, p1 }), maxCoord<R>({ move(p), move(p0), move(p1) }));
		ASSERT_LE(std::abs(moved - d), (2 * kQueryC * L + 4 * X) * this->eps()) << i;
		// reversing the segment: t -> 1 - t, Vertex 0 <-> Vertex 1
		const auto reversed = distPointSegment(p, p1, p0);
		ASSERT_LE(std::abs(std::sqrt(reversed.sqrDistance) - d), 2 * kQueryC * L * this->eps());
		ASSERT_NEAR(static_cast<double>(reversed.t), 1 - static_cast<double>(base.t), 1e-12);
		const R    lambda = std::ldexp(R(1), -9);
		const auto scaled = distPointSegment(V(lambda * p), V(lambda * p0), V(lambda * p1));
		ASSERT_EQ(scaled.sqrDistance, lambda * lambda * base.sqrDistance);
		ASSERT_EQ(scaled.t, base.t);
		ASSERT_EQ(scaled.feature, base.feature);
	}
}

TYPED_TEST(DistInvariants, PointPolygonRigidMotionAndScaling)
{
	using R = TypeParam;
	using V = Vec3<R>;
	Random<R> rnd(13);
	const R   pi = std::acos(R(-1));
	for (int i = 0; i < 10000; ++i) {
		// a convex polygon: 3 to 8 points at increasing angles on an ellipse, in the plane z = 0
		const int      n = 3 + i % 6;
		std::vector<V> verts(n);
		const R        rx = rnd.uni(0.2, 1), ry = rnd.uni(0.2, 1);
		for (int k = 0; k < n; ++k) {
			const R ang = 2 * pi * (R(k) + rnd.uni(-0.25, 0.25)) / R(n);
			verts[k]    = V(rx * std::cos(ang), ry * std::sin(ang), R(0));
		}
		std::vector<int> loop(n);
		for (int k = 0; k < n; ++k)
			loop[k] = k;
		const V        p = rnd.box(1.5);
		const V        normal(0, 0, 1);
		const auto     base = distPointPolygon(p, verts.data(), loop.data(), n, normal);
		std::vector<V> all  = verts;
		all.push_back(p);
		const R d = std::sqrt(base.sqrDistance), L = diameter<R>(all);
		// rigid motion
		const auto     rot   = rnd.rotation();
		const V        shift = rnd.box(100);
		std::vector<V> movedVerts(n);
		for (int k = 0; k < n; ++k)
			movedVerts[k] = rot * verts[k] + shift;
		const V        movedP   = rot * p + shift;
		const auto     moved    = distPointPolygon(movedP, movedVerts.data(), loop.data(), n, V(rot * normal));
		std::vector<V> movedAll = movedVerts;
		movedAll.push_back(movedP);
		const R X = std::max(maxCoord<R>(all), maxCoord<R>(movedAll));
		ASSERT_LE(std::abs(std::sqrt(moved.sqrDistance) - d), (2 * kQueryC * L + 4 * X) * this->eps()) << i;
		ASSERT_LE(std::abs(moved.height - base.height), (2 * kQueryC * L + 4 * X) * this->eps()) << i;
		// starting the loop at another vertex renames the features only
		std::vector<int> rotated(n);
		for (int k = 0; k < n; ++k)
			rotated[k] = (k + 1) % n;
		const auto relabelled = distPointPolygon(p, verts.data(), rotated.data(), n, normal);
		ASSERT_LE(std::abs(std::sqrt(relabelled.sqrDistance) - d), 2 * kQueryC * L * this->eps()) << i;
		// exact scaling
		const R        lambda = std::ldexp(R(1), 5);
		std::vector<V> scaledVerts(n);
		for (int k = 0; k < n; ++k)
			scaledVerts[k] = lambda * verts[k];
		const auto scaled = distPointPolygon(V(lambda * p), scaledVerts.data(), loop.data(), n, normal);
		ASSERT_EQ(scaled.sqrDistance, lambda * lambda * base.sqrDistance) << i;
		ASSERT_EQ(scaled.feature, base.feature) << i;
		ASSERT_EQ(scaled.edgeParam, base.edgeParam) << i;
	}
}

// Two overlapping segments at an angle going 1e-2 -> 1e-14 -> 0. A = [(0,0,0),(1,0,0)]; B turns
// about its end b0 = (0.3, 0.01, 0) towards A: B(u) = b0 + u (cos, -sin, 0), u in [0, 0.6]. For sin(angle) <= 0.01/0.6 B stays on one side of A, so the exact distance is the
// height of B's far end, d = 0.01 - 0.6 sin(angle): continuous, and 0.01 in the parallel limit.
// At every angle the computed distance matches within the query bound, across the switch into the
// parallel branch (which must happen along the way).
TYPED_TEST(DistInvariants, SegmentSegmentContinuityAsAngleVanishes)
{
	using R = TypeParam;
	using V = Vec3<R>;
	const V        a0(0, 0, 0), a1(1, 0, 0), b0(R(0.3), R(0.01), R(0));
	const R        L = 1;
	std::vector<R> angles;
	for (int k = 4; k <= 28; ++k)
		angles.push_back(std::pow(R(10), -R(k) / 2)); // 1e-2 .. 1e-14
	angles.push_back(R(0));
	bool sawGeneric = false, sawParallel = false;
	R    previous = -1, previousAngle = 0;
	for (const R angle : angles) {
		const V    b1       = b0 + R(0.6) * V(std::cos(angle), -std::sin(angle), R(0));
		const auto r        = distSegmentSegment(a0, a1, b0, b1);
		const R    expected = R(0.01) - R(0.6) * std::sin(angle);
		const R    d        = std::sqrt(r.sqrDistance);
		EXPECT_LE(std::abs(d - expected), kQueryC * L * this->eps()) << "angle " << static_cast<double>(angle);
		if (previous >= 0) { // no jump: consecutive values differ by the exact change only
			const R change = R(0.6) * (std::sin(angle) - std::sin(previousAngle));
			EXPECT_LE(std::abs(d - previous + change), 2 * kQueryC * L * this->eps()) << "angle " << static_cast<double>(angle);
		}
		previous                                = d;
		previousAngle                           = angle;
		(r.parallel ? sawParallel : sawGeneric) = true;
	}
	EXPECT_TRUE(sawGeneric);
	EXPECT_TRUE(sawParallel);
	// Crossing variant: B lies in the plane z = 1e-3 above A and crosses it in projection; the exact
	// distance is 1e-3 at every angle, including 0 (then the overlap-midpoint representative).
	for (const R angle : angles) {
		const V    c(R(0.6), R(0), R(1e-3)), dir(std::cos(angle), std::sin(angle), R(0));
		const auto r = distSegmentSegment(a0, a1, V(c - R(0.5) * dir), V(c + R(0.5) * dir));
		EXPECT_LE(std::abs(std::sqrt(r.sqrDistance) - R(1e-3)), kQueryC * L * this->eps()) << static_cast<double>(angle);
	}
}

} // namespace
