// Kernel distances against an exact rational reference (tools/ExactDistances.hpp).
//
// Inputs are random doubles, hence exact rationals; the reference is exact, the kernel runs in double
// and in long double on the same input. Assertions, per case:
//   * no NaN; every parameter in [0,1];
//   * |d - d_exact| <= C eps L, d = sqrt(sqrDistance), L = the case's diameter (largest distance
//     between two input points), eps of the Real under test. C is argued per query below; it is an
//     upper bound, the measured maxima (RecordProperty, see doc/kernel.md) are far below it;
//   * feature codes equal the exact ones where the exact answer is well away from a tie, and the
//     parallel-overlap midpoint rule on exactly parallel input.
// Far-from-origin inputs are included (offsets up to 1e3 L): the local-origin shift must keep the
// error relative to L, not to the coordinates.
#include <spheropoly/kernel/DistPointPolygon.hpp>
#include <spheropoly/kernel/DistPointSegment.hpp>
#include <spheropoly/kernel/DistSegmentSegment.hpp>

#include "tools/ExactDistances.hpp"
#include "tools/TextbookDistances.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

using namespace spheropoly;
using exact::Q;
using exact::Q3;
using V = Vec3<double>;

namespace {

// ---- error bounds (multiples of eps L) ----------------------------------------------------------
// Kernel scales vs the case diameter L: point-segment L_k^2 = |w|^2 + |d|^2 <= 2 L^2;
// segment-segment L_k^2 = |d1|^2 + |d2|^2 + |r|^2 <= 3 L^2; polygon edges as point-segment.
// Point-segment: vertex snap <= featureRel L_k = 8 sqrt2 eps L = 11.3 eps L, plus about 3 eps L of
// rounding (shift, dot, division, norm, sqrt) -> 16.
constexpr double kPointSegmentC = 16;
// Segment-segment: parallel branch <= parallelRel L_k = 16 sqrt3 = 27.7, or vertex snaps of both
// parameters <= 2 * 8 sqrt3 = 27.7, plus about 6 eps L of rounding in h, t, s and the final norm -> 34;
// the generic branch's near-parallel valley error is bounded by a few eps L (header comment). -> 40.
constexpr double kSegmentSegmentC = 40;
// Point-polygon: as point-segment (16) plus the Face -> Edge switch within featureRel L_k of an edge
// (<= 11.3) and the rounding of the unit normal (about 2 eps |p - v0|) -> 32.
constexpr double kPointPolygonC = 32;
// Feature codes are compared only where the exact parameter is at least this far from 0 and 1 (and
// the projection this far from every edge line, in units of L): closer, a rounding-sized change of
// the input may legitimately change the code.
constexpr double kTieMargin = 1e-6;

struct Rng {
	std::mt19937_64 gen;
	explicit Rng(std::uint64_t seed)
	        : gen(seed)
	{
	}
	double uni(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(gen); }
	int    integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(gen); }
	double logUni(double lo, double hi) { return std::pow(10.0, uni(std::log10(lo), std::log10(hi))); }
	V      box(double h) { return V(uni(-h, h), uni(-h, h), uni(-h, h)); }
	V      unit()
	{
		for (;;) {
			const V      v = box(1);
			const double n = v.norm();
			if (n > 0.1 && n <= 1) return v / n;
		}
	}
	V unitPerp(const V& u) { return u.cross(unit()).normalized(); }
	// A random scale and centre: half of the cases far from the origin.
	double scale() { return logUni(1e-3, 1e3); }
	V      centre(double s) { return integer(0, 1) ? box(s) : box(1e3 * s); }
};

double diameter(std::initializer_list<V> pts)
{
	double best = 0;
	for (const V& x : pts)
		for (const V& y : pts)
			best = std::max(best, (x - y).norm());
	return best;
}

template <class Real> Vec3<Real> cast(const V& v) { return v.cast<Real>(); }

template <class Real> double errorInEpsL(Real sqrDistance, const Q& exactSqr, double L)
{
	const exact::Big d   = exact::Big(std::sqrt(sqrDistance));
	const exact::Big err = abs(d - exact::sqrtBig(exactSqr));
	return static_cast<double>(err) / (static_cast<double>(std::numeric_limits<Real>::epsilon()) * L);
}

template <class Real> bool finite3(const Vec3<Real>& v) { return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()); }

std::string fmt(double x)
{
	char buf[32];
	std::snprintf(buf, sizeof buf, "%.3g", x);
	return buf;
}

bool awayFromTie(const Q& u) { return u == 0 || u == 1 || (u > Q(kTieMargin) && u < Q(1 - kTieMargin)); }

// ---- segment-segment cases ------------------------------------------------------------------------
struct SegCase {
	V                     a0, a1, b0, b1;
	double                L;
	exact::SegmentSegment ref;
	double                sinAngle; // of the input directions (0 when degenerate)
	bool                  checkParallelRule;
	Q                     overlapLo, overlapHi; // exact overlap of B's projection on A (exactly parallel set)
};

enum SegSet { Generic, NearParallel, ExactParallel, Degenerate, kSegSets };
const char* kSegSetNames[kSegSets] = { "generic", "near_parallel", "parallel_collinear", "zero_length" };

SegCase makeSegCase(const V& a0, const V& a1, const V& b0, const V& b1)
{
	SegCase c { a0, a1, b0, b1, diameter({ a0, a1, b0, b1 }), {}, 0.0, false, Q(0), Q(0) };
	c.ref      = exact::segmentSegment(exact::toQ(a0), exact::toQ(a1), exact::toQ(b0), exact::toQ(b1));
	const V d1 = a1 - a0, d2 = b1 - b0;
	if (d1.norm() > 0 && d2.norm() > 0) c.sinAngle = d1.cross(d2).norm() / (d1.norm() * d2.norm());
	return c;
}

std::vector<SegCase> makeSegCases(SegSet set, int count, std::uint64_t seed)
{
	Rng                  rng(seed);
	std::vector<SegCase> cases;
	cases.reserve(count);
	while (static_cast<int>(cases.size()) < count) {
		const double sc = rng.scale();
		const V      c  = rng.centre(sc);
		switch (set) {
			case Generic: cases.push_back(makeSegCase(c + rng.box(sc), c + rng.box(sc), c + rng.box(sc), c + rng.box(sc))); break;
			case NearParallel: {
				// B is A's direction turned by theta in [1e-12, 1e-4] rad, crossing A's line (a third),
				// or offset from it, overlapping or not, parallel or anti-parallel.
				const V      u = rng.unit(), w = rng.unitPerp(u), offDir = rng.unitPerp(u);
				const double theta = rng.logUni(1e-12, 1e-4);
				const V      v     = std::cos(theta) * u + std::sin(theta) * w;
				const double la = sc * rng.uni(0.5, 2), lb = sc * rng.uni(0.5, 2);
				const double off = rng.integer(0, 2) == 0 ? 0.0 : sc * rng.logUni(1e-10, 1);
				const V      bc  = c + rng.uni(-1.2, 1.2) * la * u + off * offDir;
				const V      b0 = bc - 0.5 * lb * v, b1 = bc + 0.5 * lb * v;
				const bool   flip = rng.integer(0, 1) == 1;
				cases.push_back(makeSegCase(c - 0.5 * la * u, c + 0.5 * la * u, flip ? b1 : b0, flip ? b0 : b1));
				break;
			}
			case ExactParallel: {
				// Exactly parallel in double: integer direction, dyadic multiples, grid points, so
				// every sum below is exact. Collinear for half of them.
				const V dir(rng.integer(-5, 5), rng.integer(-5, 5), rng.integer(-5, 5));
				if (dir.squaredNorm() == 0) break;
				auto grid = [&](double h) {
					return V(
					        std::ldexp(rng.integer(-(1 << 20), 1 << 20), -20) * h,
					        std::ldexp(rng.integer(-(1 << 20), 1 << 20), -20) * h,
					        std::ldexp(rng.integer(-(1 << 20), 1 << 20), -20) * h);
				};
				auto         multiple = [&]() { return std::ldexp(rng.integer(-256, 256), -6); };
				const V      a0       = grid(64);
				const double ka       = multiple();
				if (ka == 0) break;
				const V      a1 = a0 + ka * dir;
				const V      b0 = a0 + multiple() * dir + (rng.integer(0, 1) ? V::Zero().eval() : grid(rng.integer(0, 1) ? 1.0 / 1024 : 4));
				const double kb = multiple();
				if (kb == 0) break;
				SegCase sc2 = makeSegCase(a0, a1, b0, b0 + kb * dir);
				if (!(sc2.ref.parallel)) break; // guard: must be exactly parallel
				// exact overlap of B's projection on A
				const Q3 qa0 = exact::toQ(a0), qd1 = exact::toQ(V(a1 - a0));
				const Q  aa           = exact::dot(qd1, qd1);
				const Q  u0           = exact::dot(exact::toQ(sc2.b0) - qa0, qd1) / aa;
				const Q  u1           = exact::dot(exact::toQ(sc2.b1) - qa0, qd1) / aa;
				sc2.overlapLo         = std::max(Q(0), std::min(u0, u1));
				sc2.overlapHi         = std::min(Q(1), std::max(u0, u1));
				sc2.checkParallelRule = true;
				cases.push_back(sc2);
				break;
			}
			case Degenerate: {
				const V p = c + rng.box(sc), q = c + rng.box(sc), x = c + rng.box(sc);
				const V shortEnd = p + rng.logUni(1e-15, 1e-8) * sc * rng.unit();
				switch (rng.integer(0, 4)) {
					case 0: cases.push_back(makeSegCase(p, p, q, x)); break;
					case 1: cases.push_back(makeSegCase(q, x, p, p)); break;
					case 2: cases.push_back(makeSegCase(p, p, q, q)); break;
					case 3: cases.push_back(makeSegCase(p, shortEnd, q, x)); break;
					default: cases.push_back(makeSegCase(q, x, shortEnd, p)); break;
				}
				break;
			}
			default: break;
		}
	}
	return cases;
}

// 100 000 segment-segment cases: a third near-parallel.
constexpr std::array<int, kSegSets> kSegCounts = { 36000, 34000, 15000, 15000 };

const std::vector<SegCase>& segCases(SegSet set)
{
	static std::array<std::vector<SegCase>, kSegSets> cache;
	if (cache[set].empty()) cache[set] = makeSegCases(set, kSegCounts[set], 1000 + set);
	return cache[set];
}

template <class Real> void checkSegmentSegment(SegSet set)
{
	double maxErr = 0, maxPointErr = 0;
	int    featureChecks = 0;
	for (const SegCase& c : segCases(set)) {
		const auto res = distSegmentSegment(cast<Real>(c.a0), cast<Real>(c.a1), cast<Real>(c.b0), cast<Real>(c.b1));
		ASSERT_TRUE(std::isfinite(res.sqrDistance) && std::isfinite(res.s) && std::isfinite(res.t) && finite3(res.closestA) && finite3(res.closestB));
		ASSERT_TRUE(res.s >= 0 && res.s <= 1 && res.t >= 0 && res.t <= 1 && res.sLo >= 0 && res.sHi <= 1 && res.sLo <= res.s && res.s <= res.sHi);
		const double err = errorInEpsL(res.sqrDistance, c.ref.sqrDistance, c.L);
		maxErr           = std::max(maxErr, err);
		ASSERT_LE(err, kSegmentSegmentC) << kSegSetNames[set] << " a0=" << c.a0.transpose() << " a1=" << c.a1.transpose() << " b0=" << c.b0.transpose()
		                                 << " b1=" << c.b1.transpose();
		// The returned closest points realise the distance (up to rounding of the global coordinates).
		const double coord
		        = std::max({ c.a0.cwiseAbs().maxCoeff(), c.b0.cwiseAbs().maxCoeff(), c.a1.cwiseAbs().maxCoeff(), c.b1.cwiseAbs().maxCoeff() });
		const Real   pointDist = (res.closestA - res.closestB).norm();
		const double pointErr  = errorInEpsL(pointDist * pointDist, c.ref.sqrDistance, c.L + coord);
		maxPointErr            = std::max(maxPointErr, pointErr);
		ASSERT_LE(pointErr, kSegmentSegmentC);
		if (set == Generic && c.sinAngle > 1e-2 && awayFromTie(c.ref.s) && awayFromTie(c.ref.t)) {
			++featureChecks;
			ASSERT_EQ(res.featureA, c.ref.featureA);
			ASSERT_EQ(res.featureB, c.ref.featureB);
			ASSERT_NEAR(static_cast<double>(res.s), static_cast<double>(c.ref.s), 1e-9);
			ASSERT_NEAR(static_cast<double>(res.t), static_cast<double>(c.ref.t), 1e-9);
		}
		if (set == Degenerate && (c.a0 == c.a1 || c.b0 == c.b1)) {
			ASSERT_TRUE(res.parallel);
		}
		if (c.checkParallelRule) {
			ASSERT_TRUE(res.parallel);
			const double lo = static_cast<double>(c.overlapLo), hi = static_cast<double>(c.overlapHi);
			if (hi - lo > 1e-9) {
				++featureChecks;
				ASSERT_TRUE(res.overlap);
				ASSERT_NEAR(static_cast<double>(res.sLo), lo, 1e-12);
				ASSERT_NEAR(static_cast<double>(res.sHi), hi, 1e-12);
				ASSERT_NEAR(static_cast<double>(res.s), 0.5 * (lo + hi), 1e-12);
			} else if (hi < lo) {
				ASSERT_FALSE(res.overlap);
			}
		}
	}
	if (set == Generic || set == ExactParallel) {
		EXPECT_GT(featureChecks, kSegCounts[set] / 4);
	}
	const std::string tag = std::string("segseg_") + kSegSetNames[set] + (sizeof(Real) == sizeof(double) ? "_double" : "_longdouble");
	::testing::Test::RecordProperty(tag + "_max_err_epsL", fmt(maxErr));
	::testing::Test::RecordProperty(tag + "_max_point_err_epsL", fmt(maxPointErr));
}

// One test per set, both types: the exact reference of a set is computed once per process.
TEST(DistExactSegmentSegment, Generic)
{
	checkSegmentSegment<double>(Generic);
	checkSegmentSegment<long double>(Generic);
}
TEST(DistExactSegmentSegment, ParallelCollinear)
{
	checkSegmentSegment<double>(ExactParallel);
	checkSegmentSegment<long double>(ExactParallel);
}
TEST(DistExactSegmentSegment, ZeroLength)
{
	checkSegmentSegment<double>(Degenerate);
	checkSegmentSegment<long double>(Degenerate);
}

// The near-parallel set, and on it the textbook clamp-and-resolve routine: its error is recorded (for
// doc/kernel.md), and it must exceed the robust routine's bound there -- otherwise the set would not
// exercise what it is meant to.
TEST(DistExactSegmentSegment, NearParallelAndTextbook)
{
	checkSegmentSegment<double>(NearParallel);
	checkSegmentSegment<long double>(NearParallel);
	double maxRel = 0;
	for (const SegCase& c : segCases(NearParallel)) {
		double       s = 0, t = 0;
		const double d2 = textbook::segmentSegment(c.a0, c.a1, c.b0, c.b1, s, t);
		maxRel          = std::max(maxRel, errorInEpsL(d2, c.ref.sqrDistance, c.L) * std::numeric_limits<double>::epsilon());
	}
	RecordProperty("textbook_near_parallel_max_err_over_L", fmt(maxRel));
	EXPECT_GT(maxRel, kSegmentSegmentC * std::numeric_limits<double>::epsilon());
}

// ---- point-segment --------------------------------------------------------------------------------
template <class Real> void checkPointSegment()
{
	Rng           rng(77);
	double        maxErr        = 0;
	int           featureChecks = 0;
	constexpr int kCount        = 20000;
	for (int i = 0; i < kCount; ++i) {
		const double sc = rng.scale();
		const V      c  = rng.centre(sc);
		const V      p0 = c + rng.box(sc);
		// a sixth of the segments zero-length, a sixth very short
		const int                 kind = rng.integer(0, 5);
		const V                   p1   = kind == 0 ? p0 : (kind == 1 ? V(p0 + rng.logUni(1e-15, 1e-8) * sc * rng.unit()) : V(c + rng.box(sc)));
		const V                   p    = c + rng.box(2 * sc);
		const double              L    = diameter({ p, p0, p1 });
		const exact::PointSegment ref  = exact::pointSegment(exact::toQ(p), exact::toQ(p0), exact::toQ(p1));
		const auto                res  = distPointSegment(cast<Real>(p), cast<Real>(p0), cast<Real>(p1));
		ASSERT_TRUE(std::isfinite(res.sqrDistance) && std::isfinite(res.t) && finite3(res.closest));
		ASSERT_TRUE(res.t >= 0 && res.t <= 1);
		const double err = errorInEpsL(res.sqrDistance, ref.sqrDistance, L);
		maxErr           = std::max(maxErr, err);
		ASSERT_LE(err, kPointSegmentC) << "p=" << p.transpose() << " p0=" << p0.transpose() << " p1=" << p1.transpose();
		if (kind >= 2 && awayFromTie(ref.t)) {
			++featureChecks;
			ASSERT_EQ(res.feature, ref.feature);
			ASSERT_NEAR(static_cast<double>(res.t), static_cast<double>(ref.t), 1e-9);
		}
		if (kind == 0) {
			ASSERT_EQ(res.feature, Feature::vertex(0));
		}
	}
	EXPECT_GT(featureChecks, kCount / 2);
	::testing::Test::RecordProperty(std::string("pointseg_") + (sizeof(Real) == sizeof(double) ? "double" : "longdouble") + "_max_err_epsL", fmt(maxErr));
}

TEST(DistExactPointSegment, Double) { checkPointSegment<double>(); }
TEST(DistExactPointSegment, LongDouble) { checkPointSegment<long double>(); }

// ---- point-polygon --------------------------------------------------------------------------------
// Polygons lie exactly in the plane z = alpha x + beta y + gamma (dyadic coefficients with few bits,
// vertices on a 2^-20 grid, so z is exact in double); the exact normal is m = (-alpha, -beta, 1).
// Triangles, quadrilaterals and hexagons: convex, counter-clockwise seen from +m.
template <class Real> void checkPointPolygon()
{
	Rng           rng(4242);
	double        maxErr        = 0;
	int           featureChecks = 0, faces = 0, edges = 0, verts = 0;
	constexpr int kCount = 20000;
	for (int i = 0; i < kCount; ++i) {
		const int      n     = i % 3 == 0 ? 3 : (i % 3 == 1 ? 4 : 6);
		const double   alpha = std::ldexp(rng.integer(-32, 32), -4), beta = std::ldexp(rng.integer(-32, 32), -4);
		const double   h  = std::ldexp(1.0, rng.integer(-8, 8)); // polygon size, a power of two
		const double   gx = std::ldexp(rng.integer(-1024, 1024), -4) * h * (rng.integer(0, 1) ? 1 : 64);
		const double   gy = std::ldexp(rng.integer(-1024, 1024), -4) * h;
		std::vector<V> v(n);
		// vertices at jittered, increasing angles on an ellipse, snapped to the grid h 2^-20
		const double rx = rng.uni(0.3, 1), ry = rng.uni(0.3, 1), phase = rng.uni(0, 2 * M_PI);
		for (int k = 0; k < n; ++k) {
			const double ang = phase + 2 * M_PI * (k + rng.uni(-0.3, 0.3)) / n;
			const double x   = gx + std::ldexp(std::round(std::ldexp(rx * std::cos(ang), 20)), -20) * h;
			const double y   = gy + std::ldexp(std::round(std::ldexp(ry * std::sin(ang), 20)), -20) * h;
			v[k]             = V(x, y, alpha * x + beta * y);
		}
		bool convex = true; // strictly convex and counter-clockwise in (x,y); exact in double here
		for (int k = 0; k < n; ++k) {
			const V e0 = v[(k + 1) % n] - v[k], e1 = v[(k + 2) % n] - v[(k + 1) % n];
			if (e0.x() * e1.y() - e0.y() * e1.x() <= 0) convex = false;
		}
		if (!convex) continue;
		const V mD(-alpha, -beta, 1);
		const V centroid = [&] {
			V s = V::Zero();
			for (const V& x : v)
				s += x;
			return V(s / n);
		}();
		// the point: anywhere around, at heights from 0 to about the polygon's size, either side
		const double     height = rng.integer(0, 4) == 0 ? 0.0 : rng.uni(-2, 2) * h;
		const V          p      = centroid + V(rng.uni(-1.6, 1.6) * h, rng.uni(-1.6, 1.6) * h, 0) + height * mD.normalized();
		std::vector<int> loop(n);
		for (int k = 0; k < n; ++k)
			loop[k] = k;
		std::vector<Q3> vq(n);
		for (int k = 0; k < n; ++k)
			vq[k] = exact::toQ(v[k]);
		double L = 0; // the case's diameter
		for (const V& x : v) {
			L = std::max(L, (x - p).norm());
			for (const V& y : v)
				L = std::max(L, (x - y).norm());
		}
		const Q3                  mq { Q(-alpha), Q(-beta), Q(1) };
		const exact::PointPolygon ref = exact::pointPolygon(exact::toQ(p), vq, mq, L);
		std::vector<Vec3<Real>>   vr(n);
		for (int k = 0; k < n; ++k)
			vr[k] = cast<Real>(v[k]);
		const Vec3<Real> normal = Vec3<Real>(Real(-alpha), Real(-beta), Real(1)).normalized();
		const auto       res    = distPointPolygon(cast<Real>(p), vr.data(), loop.data(), n, normal);
		ASSERT_TRUE(std::isfinite(res.sqrDistance) && std::isfinite(res.height) && finite3(res.closest) && std::isfinite(res.edgeParam));
		ASSERT_TRUE(res.edgeParam >= 0 && res.edgeParam <= 1);
		const double err = errorInEpsL(res.sqrDistance, ref.sqrDistance, L);
		maxErr           = std::max(maxErr, err);
		ASSERT_LE(err, kPointPolygonC) << "case " << i;
		if (ref.minEdgeClearance > kTieMargin && awayFromTie(ref.edgeParam)) {
			++featureChecks;
			ASSERT_EQ(res.feature, ref.feature) << "case " << i;
			if (ref.feature.type == FeatureType::Edge) {
				ASSERT_NEAR(static_cast<double>(res.edgeParam), static_cast<double>(ref.edgeParam), 1e-9);
			}
			faces += ref.feature.type == FeatureType::Face;
			edges += ref.feature.type == FeatureType::Edge;
			verts += ref.feature.type == FeatureType::Vertex;
		}
	}
	// every region is exercised
	EXPECT_GT(faces, 1000);
	EXPECT_GT(edges, 1000);
	EXPECT_GT(verts, 1000);
	EXPECT_GT(featureChecks, kCount / 2);
	::testing::Test::RecordProperty(std::string("pointpoly_") + (sizeof(Real) == sizeof(double) ? "double" : "longdouble") + "_max_err_epsL", fmt(maxErr));
}

TEST(DistExactPointPolygon, Double) { checkPointPolygon<double>(); }
TEST(DistExactPointPolygon, LongDouble) { checkPointPolygon<long double>(); }

} // namespace
