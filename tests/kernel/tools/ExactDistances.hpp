// ExactDistances.hpp -- exact rational reference for the kernel's distance queries (tests only).
//
// Every double (and long double) is an exact rational, so a query on floating-point input has an
// exact answer. These routines compute it with boost::multiprecision::cpp_rational, by brute force
// rather than cleverness, so that they share no reasoning with the kernel:
//   * point-segment: t = clamp(w.d / d.d) (d = 0: t = 0);
//   * segment-segment: the minimum of F(s,t) = |r + t d2 - s d1|^2 over the unconstrained stationary
//     point (when det = |d1|^2 |d2|^2 - (d1.d2)^2 != 0 and it lies in the square) and the exact
//     minimisers on the four sides of the square; the first minimum in that order is kept;
//   * point-polygon: the plane is given by an exact (unnormalised) normal m; the projection is tested
//     against every edge; outside, the minimum of the exact point-segment distances.
// Feature codes follow the kernel's convention with zero tolerance.
#pragma once

#include <spheropoly/kernel/Features.hpp>

#include <boost/multiprecision/cpp_bin_float.hpp>
#include <boost/multiprecision/cpp_int.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace spheropoly::exact {

using Q   = boost::multiprecision::cpp_rational;
using Big = boost::multiprecision::cpp_bin_float_50;

struct Q3 {
	Q x, y, z;
};
inline Q3 operator-(const Q3& a, const Q3& b) { return { a.x - b.x, a.y - b.y, a.z - b.z }; }
inline Q3 operator+(const Q3& a, const Q3& b) { return { a.x + b.x, a.y + b.y, a.z + b.z }; }
inline Q3 operator*(const Q& s, const Q3& a) { return { s * a.x, s * a.y, s * a.z }; }
inline Q  dot(const Q3& a, const Q3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Q3 cross(const Q3& a, const Q3& b) { return { a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x }; }

template <class Real> Q3 toQ(const Vec3<Real>& v) { return { Q(v.x()), Q(v.y()), Q(v.z()) }; }

inline Big toBig(const Q& q) { return Big(numerator(q)) / Big(denominator(q)); }
inline Big sqrtBig(const Q& q) { return sqrt(toBig(q)); }

inline Q clamp01(const Q& u) { return u < 0 ? Q(0) : (u > 1 ? Q(1) : u); }

inline Feature segmentFeature(const Q& u) { return u == 0 ? Feature::vertex(0) : (u == 1 ? Feature::vertex(1) : Feature::edge(0)); }

struct PointSegment {
	Q       sqrDistance, t;
	Feature feature;
};

inline PointSegment pointSegment(const Q3& p, const Q3& p0, const Q3& p1)
{
	const Q3 d = p1 - p0, w = p - p0;
	const Q  dd   = dot(d, d);
	const Q  t    = dd == 0 ? Q(0) : clamp01(dot(w, d) / dd);
	const Q3 diff = w - t * d;
	return { dot(diff, diff), t, segmentFeature(t) };
}

struct SegmentSegment {
	Q       sqrDistance, s, t;
	Feature featureA, featureB;
	bool    parallel; ///< det == 0 exactly (parallel or degenerate)
};

inline SegmentSegment segmentSegment(const Q3& a0, const Q3& a1, const Q3& b0, const Q3& b1)
{
	const Q3       d1 = a1 - a0, d2 = b1 - b0, r = b0 - a0;
	const Q        a = dot(d1, d1), e = dot(d2, d2), b = dot(d1, d2), c = dot(d1, r), f = dot(d2, r);
	const Q        det = a * e - b * b;
	SegmentSegment best { Q(0), Q(0), Q(0), Feature::vertex(0), Feature::vertex(0), det == 0 };
	bool           have     = false;
	auto           consider = [&](const Q& s, const Q& t) {
                const Q3 diff  = r + t * d2 - s * d1;
                const Q  value = dot(diff, diff);
                if (!have || value < best.sqrDistance) {
                        have             = true;
                        best.sqrDistance = value;
                        best.s           = s;
                        best.t           = t;
                }
	};
	if (det != 0) {
		const Q s = (c * e - b * f) / det, t = (b * c - a * f) / det;
		if (s >= 0 && s <= 1 && t >= 0 && t <= 1) consider(s, t);
	}
	const Q f1 = f - b; // d2.(r - d1)
	consider(Q(0), e == 0 ? Q(0) : clamp01(-f / e));
	consider(Q(1), e == 0 ? Q(0) : clamp01(-f1 / e));
	consider(a == 0 ? Q(0) : clamp01(c / a), Q(0));
	consider(a == 0 ? Q(0) : clamp01((c + b) / a), Q(1));
	best.featureA = segmentFeature(best.s);
	best.featureB = segmentFeature(best.t);
	return best;
}

struct PointPolygon {
	Q       sqrDistance, edgeParam;
	Feature feature;
	double  minEdgeClearance; ///< min over edges of |signed in-plane distance| / L, for tie detection
};

/// Polygon v[0..n-1] (exact, coplanar), exact normal m (any length, right-handed with the loop).
inline PointPolygon pointPolygon(const Q3& p, const std::vector<Q3>& v, const Q3& m, double lengthScale)
{
	const int    n         = static_cast<int>(v.size());
	const Q      mm        = dot(m, m);
	const Q      h         = dot(p - v[0], m);
	const Q3     q         = p - (h / mm) * m;
	bool         inside    = true;
	double       clearance = 1e300;
	PointPolygon best { Q(0), Q(0), Feature::face(0), 0.0 };
	bool         have = false;
	for (int k = 0; k < n; ++k) {
		const int    next  = (k + 1) % n;
		const Q3     e     = v[next] - v[k];
		const Q      sigma = dot(cross(m, e), q - v[k]);
		const Q      ee    = dot(e, e);
		const double dist  = static_cast<double>(abs(sigma)) / std::sqrt(static_cast<double>(mm) * static_cast<double>(ee)) / lengthScale;
		clearance          = std::min(clearance, dist);
		if (sigma > 0) continue;
		inside                = false;
		const PointSegment ps = pointSegment(p, v[k], v[next]);
		if (have && !(ps.sqrDistance < best.sqrDistance)) continue;
		have             = true;
		best.sqrDistance = ps.sqrDistance;
		best.edgeParam   = ps.feature.type == FeatureType::Edge ? ps.t : Q(0);
		best.feature     = ps.feature.type == FeatureType::Edge ? Feature::edge(k) : Feature::vertex(ps.feature.index == 0 ? k : next);
	}
	if (inside) {
		best.sqrDistance = h * h / mm;
		best.edgeParam   = 0;
		best.feature     = Feature::face(0);
	}
	best.minEdgeClearance = clearance;
	return best;
}

} // namespace spheropoly::exact
