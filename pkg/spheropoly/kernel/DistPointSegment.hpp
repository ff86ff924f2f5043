// DistPointSegment.hpp -- squared distance from a point to a segment.
//
// Parameterisation: X(t) = p0 + t d, d = p1 - p0, t in [0,1]. The minimiser of |p - X(t)|^2 is the
// projection t* = (w . d) / (d . d), w = p - p0, clamped to [0,1] (Ericson, Real-Time Collision
// Detection, 2005, §5.1.2). Everything is computed relative to the local origin p0, so the result
// does not lose digits when the segment is far from the global origin.
//
// Length scale: L^2 = |p - p0|^2 + |p1 - p0|^2 (bounds every coordinate difference of the query).
// Tie rules (Tolerances.hpp):
//   * zero-length segment, |d| <= degenerateRel L: it is the point p0 -> Vertex 0, t = 0;
//   * t* |d| <= featureRel L (including t* <= 0): Vertex 0, snapped to t = 0, closest = p0 exactly;
//   * (1 - t*) |d| <= featureRel L (including t* >= 1): Vertex 1, snapped to t = 1, closest = p1;
//   * otherwise Edge 0 with the unclamped projection.
// The vertex tests compare (w.d)^2 <= featureRel^2 L^2 (d.d), so no division happens before the
// interior branch, where d.d > degenerateRel^2 L^2 > 0. No sqrt.
#pragma once

#include "Features.hpp"
#include "Tolerances.hpp"

namespace spheropoly {

template <class Real> struct PointSegmentResult {
	Real       sqrDistance; ///< |p - closest|^2
	Real       t;           ///< closest = p0 + t (p1 - p0), t in [0,1]
	Vec3<Real> closest;     ///< on the segment
	Feature    feature;     ///< Vertex 0, Vertex 1 or Edge 0
};

template <class Real> PointSegmentResult<Real> distPointSegment(const Vec3<Real>& p, const Vec3<Real>& p0, const Vec3<Real>& p1)
{
	using Tol                = Tolerances<Real>;
	const Vec3<Real> d       = p1 - p0;
	const Vec3<Real> w       = p - p0;
	const Real       dd      = d.squaredNorm();
	const Real       ww      = w.squaredNorm();
	const Real       scaleSq = dd + ww;

	// Zero-length segment: it is the point p0; no division by dd.
	if (dd <= Tol::degenerateSq(scaleSq)) return { ww, Real(0), p0, Feature::vertex(0) };

	const Real snapSq = Tol::featureSq(scaleSq) * dd; // (featureRel L |d|)^2
	const Real wd     = w.dot(d);                     // t* dd
	// Before p0, or within featureRel L of it along the segment: the vertex p0.
	if (wd <= Real(0) || wd * wd <= snapSq) return { ww, Real(0), p0, Feature::vertex(0) };
	const Real wdEnd = dd - wd; // (1 - t*) dd
	// After p1, or within featureRel L of it: the vertex p1.
	if (wdEnd <= Real(0) || wdEnd * wdEnd <= snapSq) return { (p - p1).squaredNorm(), Real(1), p1, Feature::vertex(1) };
	// Interior: the projection.
	const Real t = wd / dd;
	return { (w - t * d).squaredNorm(), t, p0 + t * d, Feature::edge(0) };
}

} // namespace spheropoly
