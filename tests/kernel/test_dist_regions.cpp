// Hand-derived region cases for the three distance queries, in float, double and long double.
// Every expected value below is derived by hand in the comment next to it. Distances are compared
// within kTol eps L (L = the case's size, about 1 to 4 here): the inputs are small integers or halves,
// exact in every type, so only the query's own rounding (a few eps L) separates it from the answer;
// parameters within the same tolerance; feature codes exactly.
#include <spheropoly/kernel/DistPointPolygon.hpp>
#include <spheropoly/kernel/DistPointSegment.hpp>
#include <spheropoly/kernel/DistSegmentSegment.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace spheropoly;

namespace {

template <class Real> class DistRegions : public ::testing::Test {
protected:
	using V = Vec3<Real>;
	static V v(double x, double y, double z) { return V(Real(x), Real(y), Real(z)); }
	// 64 eps: 16 eps L with L = 4, a few roundings of the inputs' size
	static Real tol() { return Real(64) * std::numeric_limits<Real>::epsilon(); }
};
using RealTypes = ::testing::Types<float, double, long double>;
TYPED_TEST_SUITE(DistRegions, RealTypes);

// compared in long double, so that the long double tolerance is not lost to a cast
#define EXPECT_CLOSE(a, b)                                                                                                                                     \
	EXPECT_LE(std::abs(static_cast<long double>(a) - static_cast<long double>(b)), static_cast<long double>(this->tol())) << (a) << " vs " << (b)

// ---- point-segment: p0 = (0,0,0), p1 = (2,0,0) ----------------------------------------------------
TYPED_TEST(DistRegions, PointSegmentRegions)
{
	using R       = TypeParam;
	const auto p0 = this->v(0, 0, 0), p1 = this->v(2, 0, 0);
	struct Case {
		double  x, y, z, sqr, t;
		Feature f;
	};
	const Case cases[] = {
		{ -1, 1, 0, 2, 0, Feature::vertex(0) },   // before p0: |(-1,1,0)|^2 = 2
		{ 3, 0, 1, 2, 1, Feature::vertex(1) },    // after p1: |(1,0,1)|^2 = 2
		{ 0.5, 1, 1, 2, 0.25, Feature::edge(0) }, // interior: foot (0.5,0,0), t = 0.25
		{ 0, 0, 0, 0, 0, Feature::vertex(0) },    // exactly on p0
		{ 2, 0, 0, 0, 1, Feature::vertex(1) },    // exactly on p1
		{ 1, 0, 0, 0, 0.5, Feature::edge(0) },    // exactly on the interior
		{ 0, 3, 0, 9, 0, Feature::vertex(0) },    // foot exactly at p0: Vertex, not Edge with t = 0
		{ 2, -1, 2, 5, 1, Feature::vertex(1) },   // foot exactly at p1
	};
	for (const Case& c : cases) {
		const auto r = distPointSegment(this->v(c.x, c.y, c.z), p0, p1);
		EXPECT_EQ(r.feature, c.f) << c.x << " " << c.y << " " << c.z;
		EXPECT_CLOSE(r.sqrDistance, c.sqr);
		EXPECT_CLOSE(r.t, c.t);
		EXPECT_CLOSE((r.closest - (p0 + r.t * (p1 - p0))).norm(), 0);
	}
	// foot one rounding away from p1 still snaps to Vertex 1, and the closest point is p1 exactly
	const R    nearTwo = R(2) * (R(1) - std::numeric_limits<R>::epsilon());
	const auto snapped = distPointSegment(Vec3<R>(nearTwo, R(1), R(0)), p0, p1);
	EXPECT_EQ(snapped.feature, Feature::vertex(1));
	EXPECT_EQ(snapped.closest, p1);
	// but a foot 1e-3 of the length inside stays on the edge
	EXPECT_EQ(distPointSegment(this->v(0.002, 1, 0), p0, p1).feature, Feature::edge(0));
	// zero-length segment: the point, no division
	const auto point = distPointSegment(this->v(1, 2, 2), p1, p1);
	EXPECT_EQ(point.feature, Feature::vertex(0));
	EXPECT_CLOSE(point.sqrDistance, 9); // |(1,2,2) - (2,0,0)|^2 = 1 + 4 + 4
	EXPECT_EQ(point.t, R(0));
}

// ---- segment-segment ----------------------------------------------------------------------------------
// A = [(0,0,0),(2,0,0)] on the x axis; B = [(xB,y0,1),(xB,y1,1)] parallel to y at height 1. Then
// |B(t) - A(s)|^2 = (xB - 2s)^2 + y(t)^2 + 1 separates: s = clamp(xB/2), t minimises |y(t)|.
// xB = -1, 1, 3 gives A's Vertex 0, Edge, Vertex 1; [y0,y1] = [0.5,2], [-1,1], [-2,-0.5] gives B's
// Vertex 0 (y = 0.5), Edge (t = 0.5, y = 0), Vertex 1 (y = -0.5). All 9 combinations:
TYPED_TEST(DistRegions, SegmentSegmentNineFeatureCombinations)
{
	const auto    a0 = this->v(0, 0, 0), a1 = this->v(2, 0, 0);
	const double  xs[3] = { -1, 1, 3 }, sExp[3] = { 0, 0.5, 1 }, dx[3] = { 1, 0, 1 };
	const Feature fa[3]    = { Feature::vertex(0), Feature::edge(0), Feature::vertex(1) };
	const double  ys[3][2] = { { 0.5, 2 }, { -1, 1 }, { -2, -0.5 } }, tExp[3] = { 0, 0.5, 1 }, dy[3] = { 0.5, 0, 0.5 };
	const Feature fb[3] = { Feature::vertex(0), Feature::edge(0), Feature::vertex(1) };
	for (int i = 0; i < 3; ++i) {
		for (int j = 0; j < 3; ++j) {
			const auto r = distSegmentSegment(a0, a1, this->v(xs[i], ys[j][0], 1), this->v(xs[i], ys[j][1], 1));
			EXPECT_EQ(r.featureA, fa[i]) << i << j;
			EXPECT_EQ(r.featureB, fb[j]) << i << j;
			EXPECT_CLOSE(r.s, sExp[i]);
			EXPECT_CLOSE(r.t, tExp[j]);
			EXPECT_CLOSE(r.sqrDistance, 1 + dx[i] * dx[i] + dy[j] * dy[j]);
			EXPECT_CLOSE((r.closestB - r.closestA).squaredNorm(), r.sqrDistance);
			EXPECT_FALSE(r.parallel);
			EXPECT_FALSE(r.overlap);
			EXPECT_EQ(r.sLo, r.s);
			EXPECT_EQ(r.sHi, r.s);
		}
	}
}

TYPED_TEST(DistRegions, SegmentSegmentSpecialConfigurations)
{
	const auto a0 = this->v(0, 0, 0), a1 = this->v(2, 0, 0);
	auto       run = [&](const Vec3<TypeParam>& b0, const Vec3<TypeParam>& b1) { return distSegmentSegment(a0, a1, b0, b1); };
	{ // crossing: B = [(1,-1,0),(1,1,0)] meets A at (1,0,0)
		const auto r = run(this->v(1, -1, 0), this->v(1, 1, 0));
		EXPECT_CLOSE(r.sqrDistance, 0);
		EXPECT_CLOSE(r.s, 0.5);
		EXPECT_CLOSE(r.t, 0.5);
		EXPECT_EQ(r.featureA, Feature::edge(0));
		EXPECT_EQ(r.featureB, Feature::edge(0));
	}
	{ // skew, not perpendicular: B(t) = (2t, 2t-1, 1); F = (2t-2s)^2 + (2t-1)^2 + 1 -> s = t = 1/2, d^2 = 1
		const auto r = run(this->v(0, -1, 1), this->v(2, 1, 1));
		EXPECT_CLOSE(r.sqrDistance, 1);
		EXPECT_CLOSE(r.s, 0.5);
		EXPECT_CLOSE(r.t, 0.5);
		EXPECT_FALSE(r.parallel);
	}
	{ // T junction: B starts on A's interior: Edge of A, Vertex 0 of B, distance 0
		const auto r = run(this->v(1, 0, 0), this->v(1, 0, 1));
		EXPECT_CLOSE(r.sqrDistance, 0);
		EXPECT_EQ(r.featureA, Feature::edge(0));
		EXPECT_EQ(r.featureB, Feature::vertex(0));
		EXPECT_EQ(r.closestB, this->v(1, 0, 0));
	}
	{ // end to end: a1 = b0 exactly
		const auto r = run(this->v(2, 0, 0), this->v(2, 1, 0));
		EXPECT_EQ(r.sqrDistance, 0);
		EXPECT_EQ(r.featureA, Feature::vertex(1));
		EXPECT_EQ(r.featureB, Feature::vertex(0));
	}
	{ // parallel disjoint: B = [(3,0,1),(5,0,1)]: a1 to b0, d^2 = 1 + 1
		const auto r = run(this->v(3, 0, 1), this->v(5, 0, 1));
		EXPECT_TRUE(r.parallel);
		EXPECT_FALSE(r.overlap);
		EXPECT_CLOSE(r.sqrDistance, 2);
		EXPECT_EQ(r.featureA, Feature::vertex(1));
		EXPECT_EQ(r.featureB, Feature::vertex(0));
		// anti-parallel: the facing end of B is b1
		const auto q = run(this->v(5, 0, 1), this->v(3, 0, 1));
		EXPECT_EQ(q.featureB, Feature::vertex(1));
		EXPECT_CLOSE(q.sqrDistance, 2);
	}
	{ // parallel overlapping: B = [(1,0,1),(4,0,1)] overlaps A on s in [0.5, 1]; midpoint s = 0.75,
		// A(0.75) = (1.5,0,0) projects on B at t = (1.5 - 1)/3 = 1/6; d^2 = 1
		const auto r = run(this->v(1, 0, 1), this->v(4, 0, 1));
		EXPECT_TRUE(r.parallel);
		EXPECT_TRUE(r.overlap);
		EXPECT_CLOSE(r.sLo, 0.5);
		EXPECT_CLOSE(r.sHi, 1);
		EXPECT_CLOSE(r.s, 0.75);
		EXPECT_CLOSE(r.t, TypeParam(1) / 6);
		EXPECT_CLOSE(r.sqrDistance, 1);
		EXPECT_EQ(r.featureA, Feature::edge(0));
		EXPECT_EQ(r.featureB, Feature::edge(0));
		// B inside A: [(0.5,0,1),(1,0,1)] -> overlap [0.25, 0.5], s = 0.375, t = 0.5
		const auto in = run(this->v(0.5, 0, 1), this->v(1, 0, 1));
		EXPECT_TRUE(in.overlap);
		EXPECT_CLOSE(in.s, 0.375);
		EXPECT_CLOSE(in.t, 0.5);
	}
	{ // collinear overlapping: B = [(1,0,0),(3,0,0)] -> overlap [0.5,1], s = 0.75, t = 0.25, d = 0
		const auto r = run(this->v(1, 0, 0), this->v(3, 0, 0));
		EXPECT_TRUE(r.overlap);
		EXPECT_CLOSE(r.s, 0.75);
		EXPECT_CLOSE(r.t, 0.25);
		EXPECT_CLOSE(r.sqrDistance, 0);
		// collinear touching at one point: a1 = b0, no positive-length overlap
		const auto touch = run(this->v(2, 0, 0), this->v(3, 0, 0));
		EXPECT_TRUE(touch.parallel);
		EXPECT_FALSE(touch.overlap);
		EXPECT_EQ(touch.featureA, Feature::vertex(1));
		EXPECT_EQ(touch.featureB, Feature::vertex(0));
		EXPECT_EQ(touch.sqrDistance, 0);
	}
	{ // both degenerate: two points (1,1,0) and (1,1,2): d^2 = 4
		const auto p = this->v(1, 1, 0), q = this->v(1, 1, 2);
		const auto r = distSegmentSegment(p, p, q, q);
		EXPECT_EQ(r.sqrDistance, 4);
		EXPECT_TRUE(r.parallel);
		EXPECT_EQ(r.featureA, Feature::vertex(0));
		EXPECT_EQ(r.featureB, Feature::vertex(0));
	}
	{ // A degenerate: the point (1,1,0) against B = the x axis segment: t = 0.5, d^2 = 1
		const auto p = this->v(1, 1, 0);
		const auto r = distSegmentSegment(p, p, a0, a1);
		EXPECT_TRUE(r.parallel);
		EXPECT_EQ(r.featureA, Feature::vertex(0));
		EXPECT_EQ(r.featureB, Feature::edge(0));
		EXPECT_CLOSE(r.t, 0.5);
		EXPECT_CLOSE(r.sqrDistance, 1);
		// B degenerate, the mirror case
		const auto m = distSegmentSegment(a0, a1, p, p);
		EXPECT_EQ(m.featureA, Feature::edge(0));
		EXPECT_EQ(m.featureB, Feature::vertex(0));
		EXPECT_CLOSE(m.s, 0.5);
		EXPECT_CLOSE(m.sqrDistance, 1);
	}
}

// The overlap-midpoint representative moves continuously as B slides along A (and past its end).
TYPED_TEST(DistRegions, SegmentSegmentMidpointSlidesContinuously)
{
	const auto a0 = this->v(0, 0, 0), a1 = this->v(2, 0, 0);
	double     previous = -1;
	for (int i = 0; i <= 64; ++i) {
		const double x = -1.5 + 4.0 * i / 64; // B = [x, x+1] at height 1
		const auto   r = distSegmentSegment(a0, a1, this->v(x, 0, 1), this->v(x + 1, 0, 1));
		// overlap on A: [max(0, x/2), min(1, (x+1)/2)]; s = its midpoint clamped to [0,1]
		const double lo = std::max(0.0, x / 2), hi = std::min(1.0, (x + 1) / 2);
		EXPECT_CLOSE(r.s, std::min(1.0, std::max(0.0, 0.5 * (lo + hi))));
		if (previous >= 0) {
			EXPECT_LE(std::abs(static_cast<double>(r.s) - previous), 0.5 * 4.0 / 64 + 1e-6);
		}
		previous = static_cast<double>(r.s);
	}
}

// ---- point-polygon --------------------------------------------------------------------------------
// Triangle v0 = (0,0,0), v1 = (2,0,0), v2 = (0,2,0), normal +z. Edge 0: y = 0; edge 1: x + y = 2
// (v1 -> v2); edge 2: x = 0 (v2 -> v0).
TYPED_TEST(DistRegions, PointTriangleRegions)
{
	const std::vector<Vec3<TypeParam>> verts   = { this->v(0, 0, 0), this->v(2, 0, 0), this->v(0, 2, 0) };
	const int                          loop[3] = { 0, 1, 2 };
	const auto                         normal  = this->v(0, 0, 1);
	struct Case {
		double  x, y, z, sqr, param;
		Feature f;
	};
	const Case cases[] = {
		{ 0.5, 0.5, 1, 1, 0, Feature::face(0) },     // interior, above
		{ 0.5, 0.5, -2, 4, 0, Feature::face(0) },    // interior, below
		{ 1, -1, 1, 2, 0.5, Feature::edge(0) },      // edge 0 region: foot (1,0,0)
		{ 1.5, 1.5, 0, 0.5, 0.5, Feature::edge(1) }, // edge 1 region: foot (1,1,0), t = 0.5
		{ -1, 1, 0, 1, 0.5, Feature::edge(2) },      // edge 2 region: foot (0,1,0), t = 0.5 along v2 -> v0
		{ -1, -1, 1, 3, 0, Feature::vertex(0) },     // vertex 0 region
		{ 3, -0.5, 0, 1.25, 0, Feature::vertex(1) }, // vertex 1 region: |(1,-0.5,0)|^2
		{ -0.5, 3, 0, 1.25, 0, Feature::vertex(2) }, // vertex 2 region
		{ 1, 0, 0.5, 0.25, 0.5, Feature::edge(0) },  // exactly above edge 0
		{ 1, 1, 0, 0, 0.5, Feature::edge(1) },       // exactly on edge 1, in the plane
		{ 2, 0, 0, 0, 0, Feature::vertex(1) },       // exactly on vertex 1
		{ 0, 2, 3, 9, 0, Feature::vertex(2) },       // exactly above vertex 2
	};
	for (const Case& c : cases) {
		const auto p = this->v(c.x, c.y, c.z);
		const auto r = distPointPolygon(p, verts.data(), loop, 3, normal);
		EXPECT_EQ(r.feature, c.f) << c.x << " " << c.y << " " << c.z;
		EXPECT_CLOSE(r.sqrDistance, c.sqr);
		EXPECT_CLOSE(r.edgeParam, c.param);
		EXPECT_CLOSE(r.height, c.z);
		EXPECT_CLOSE((p - r.closest).squaredNorm(), r.sqrDistance);
	}
}

// Regular hexagon of circumradius 1 centred at the origin, plane z = 0. Apothem sqrt(3)/2.
TYPED_TEST(DistRegions, PointHexagonRegions)
{
	using R = TypeParam;
	std::vector<Vec3<R>> verts;
	const R              pi = std::acos(R(-1));
	for (int k = 0; k < 6; ++k)
		verts.push_back(Vec3<R>(std::cos(R(k) * pi / 3), std::sin(R(k) * pi / 3), R(0)));
	const int  loop[6] = { 0, 1, 2, 3, 4, 5 };
	const auto normal  = this->v(0, 0, 1);
	const auto centre  = distPointPolygon(this->v(0.1, -0.2, 1.5), verts.data(), loop, 6, normal);
	EXPECT_EQ(centre.feature, Feature::face(0));
	EXPECT_CLOSE(centre.sqrDistance, 2.25);
	for (int k = 0; k < 6; ++k) {
		// edge k region: 2 units out along the edge's mid-direction; closest = the edge midpoint
		const R       ang = (R(k) + R(0.5)) * pi / 3;
		const Vec3<R> pe(2 * std::cos(ang), 2 * std::sin(ang), R(0));
		const auto    re = distPointPolygon(pe, verts.data(), loop, 6, normal);
		EXPECT_EQ(re.feature, Feature::edge(k));
		EXPECT_CLOSE(re.edgeParam, 0.5);
		const R gap = R(2) - std::sqrt(R(3)) / 2;
		EXPECT_CLOSE(re.sqrDistance, gap * gap);
		// vertex k region: twice the vertex, distance 1
		const auto rv = distPointPolygon(Vec3<R>(2 * verts[k]), verts.data(), loop, 6, normal);
		EXPECT_EQ(rv.feature, Feature::vertex(k));
		EXPECT_CLOSE(rv.sqrDistance, 1);
		// exactly above vertex k
		const Vec3<R> above = verts[k] + Vec3<R>(R(0), R(0), R(0.5));
		EXPECT_EQ(distPointPolygon(above, verts.data(), loop, 6, normal).feature, Feature::vertex(k));
	}
}

TYPED_TEST(DistRegions, PointPolygonDegenerateLoops)
{
	const auto normal = this->v(0, 0, 1);
	{ // sliver: the apex is far below featureRel L off the base: the distance to its edges
		const std::vector<Vec3<TypeParam>> sliver  = { this->v(0, 0, 0), this->v(2, 0, 0), this->v(1, 1e-30, 0) };
		const int                          loop[3] = { 0, 1, 2 };
		const auto                         above   = distPointPolygon(this->v(1, 0, 1), sliver.data(), loop, 3, normal);
		EXPECT_CLOSE(above.sqrDistance, 1);
		EXPECT_EQ(above.feature.type, FeatureType::Edge);
		const auto beyond = distPointPolygon(this->v(3, 0, 0), sliver.data(), loop, 3, normal);
		EXPECT_EQ(beyond.feature, Feature::vertex(1));
		EXPECT_CLOSE(beyond.sqrDistance, 1);
		const auto side = distPointPolygon(this->v(1, -1, 0), sliver.data(), loop, 3, normal);
		EXPECT_EQ(side.feature, Feature::edge(0));
		EXPECT_CLOSE(side.sqrDistance, 1);
	}
	{ // collinear loop (0,0,0), (1,0,0), (2,0,0): the polygon is the segment [0,2] on the x axis
		const std::vector<Vec3<TypeParam>> line    = { this->v(0, 0, 0), this->v(1, 0, 0), this->v(2, 0, 0) };
		const int                          loop[3] = { 0, 1, 2 };
		const auto                         end     = distPointPolygon(this->v(3, 0, 1), line.data(), loop, 3, normal);
		EXPECT_EQ(end.feature, Feature::vertex(2));
		EXPECT_CLOSE(end.sqrDistance, 2);
		EXPECT_CLOSE(distPointPolygon(this->v(1, 1, 0), line.data(), loop, 3, normal).sqrDistance, 1);
		EXPECT_CLOSE(distPointPolygon(this->v(0.5, 0, 0), line.data(), loop, 3, normal).sqrDistance, 0);
		EXPECT_EQ(distPointPolygon(this->v(-1, 0, 0), line.data(), loop, 3, normal).feature, Feature::vertex(0));
	}
	{ // a repeated vertex (zero-length edge 1) must not hide the face
		const std::vector<Vec3<TypeParam>> verts   = { this->v(0, 0, 0), this->v(2, 0, 0), this->v(0, 2, 0) };
		const int                          loop[4] = { 0, 1, 1, 2 };
		const auto                         r       = distPointPolygon(this->v(0.5, 0.5, 1), verts.data(), loop, 4, normal);
		EXPECT_EQ(r.feature, Feature::face(0));
		EXPECT_CLOSE(r.sqrDistance, 1);
		const auto v = distPointPolygon(this->v(3, -1, 0), verts.data(), loop, 4, normal);
		EXPECT_EQ(v.feature.type, FeatureType::Vertex); // vertex 1 (loop slot 1 or 2: the same point)
		EXPECT_CLOSE(v.sqrDistance, 2);
	}
	{ // every vertex the same point: the polygon is that point
		const std::vector<Vec3<TypeParam>> verts   = { this->v(1, 1, 1) };
		const int                          loop[3] = { 0, 0, 0 };
		const auto                         r       = distPointPolygon(this->v(1, 1, 4), verts.data(), loop, 3, normal);
		EXPECT_EQ(r.feature, Feature::vertex(0));
		EXPECT_CLOSE(r.sqrDistance, 9);
	}
}

} // namespace
