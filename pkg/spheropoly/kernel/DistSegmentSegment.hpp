// DistSegmentSegment.hpp -- squared distance between two segments, robust for nearly parallel ones.
//
// Parameterisation: A(s) = a0 + s d1, B(t) = b0 + t d2, d1 = a1 - a0, d2 = b1 - b0, s, t in [0,1].
// Local origin a0: r = b0 - a0, so B(t) - A(s) = r + t d2 - s d1 and every coordinate difference
// is bounded by the length scale L, L^2 = |d1|^2 + |d2|^2 + |r|^2.
//
// Derivation (the idea of Eberly's robust segment distance, Geometric Tools "Robust Computation of
// Distance Between Line Segments", 2015-2020; written independently here). F(s,t) = |B(t)-A(s)|^2
// is convex on the unit square. Its partial minimum g(t) = min_s F(s,t) = distance^2 from B(t) to
// segment A is convex in t, with minimiser s*(t) = clamp(s~(t), 0, 1), s~(t) = d1.(r + t d2)/|d1|^2.
// s~ is linear, so [0,1] splits at the (at most two) t where s~ = 0 or 1 into at most three pieces
// on which s* is 0, 1 or s~; on each piece h(t) = g'(t)/2 is linear and h is nondecreasing:
//   s* = 0:        h = d2.r + t |d2|^2
//   s* = 1:        h = d2.(r - d1) + t |d2|^2
//   s* = s~:       h = d2.P(r + t d2), P = projector orthogonal to d1; written with n = d1 x d2 as
//                  |d1|^2 h = n.(d1 x r) + t |n|^2.
// The minimiser t is where h changes sign: t = 0 if h(0) >= 0, t = 1 if h(1) <= 0; otherwise scan
// the pieces in order; the first piece whose right value is > 0 holds it, found by linear
// interpolation between the piece's end values hL < 0 < hR, t = tL + (tR - tL) (-hL)/(hR - hL).
// The divisor hR - hL > |hL| > 0: no division by a vanishing determinant anywhere, however close to
// parallel the segments are. Then s = s*(t).
// Accuracy: h is evaluated at every break point with the interior formula. Its rounding noise is
// about eps L |d2| sin(angle), the same factor as its slope |n|^2/|d1|^2 = |d2|^2 sin^2(angle), so
// near-parallel input gets t within about eps L / (|d2| sin(angle)) of the minimiser, where g is
// within about (eps L)^2 of its minimum: the distance stays within a few eps L (measured: <= 1.6
// eps L, doc/kernel.md), where the plain clamp-and-resolve routine (Ericson §5.1.9) loses up to
// about sqrt(eps) L. (The clamped formulas' noise, eps L |d2|, would swamp h's tiny value at a break
// point lying in the flat valley of g, which is why they are used only at t = 0 and t = 1.)
//
// Degeneracies, each its own branch below:
//   * both segments of length <= degenerateRel L: two points, s = t = 0;
//   * one of length <= degenerateRel L: a point against a segment (distPointSegment);
//   * parallel, drift |n| / max(|d1|,|d2|) <= parallelRel L: B's end points are projected on A's
//     line, u0 = s~(0), u1 = s~(1); the overlap on A is [sLo, sHi] = [max(0,min u), min(1,max u)].
//     The representative is its midpoint, s = (sLo + sHi)/2 clamped to [0,1], and t = projection of
//     A(s) on B: so the contact point moves continuously as the overlap grows, shrinks or vanishes
//     (when it is empty the clamped midpoint is the end of A facing B, and t the end of B facing A).
//     overlap = the overlap is longer than featureRel L. This branch changes the distance by at most
//     the drift, <= parallelRel L, so the distance is continuous across the switch.
// Tie rules: s |d1| <= featureRel L -> Vertex 0 of A, snapped to s = 0 (likewise 1 - s, and t on B);
// otherwise Edge 0. So a closest point on an end point is always reported as that Vertex.
// No sqrt, no heap, no loop longer than three pieces.
#pragma once

#include "DistPointSegment.hpp"
#include "Features.hpp"
#include "Tolerances.hpp"

#include <algorithm>

namespace spheropoly {

template <class Real> struct SegmentSegmentResult {
	Real       sqrDistance;
	Real       s, t; ///< closestA = a0 + s (a1-a0), closestB = b0 + t (b1-b0), both in [0,1]
	Vec3<Real> closestA, closestB;
	Feature    featureA, featureB; ///< Vertex 0/1 or Edge 0, per segment
	bool       parallel;           ///< directions parallel within Tolerances, or a segment degenerate
	bool       overlap;            ///< parallel AND the projections overlap over more than featureRel L
	Real       sLo, sHi;           ///< overlap interval on A when overlap (s is its midpoint); else s, s
};

namespace detail {

	/// Snap a segment parameter u to a vertex when u |d| (or (1-u) |d|) <= featureRel L; returns the
	/// feature. lenSq = |d|^2, snapSq = featureRel^2 L^2.
	template <class Real> Feature snapSegmentParameter(Real& u, Real lenSq, Real snapSq)
	{
		const Real rest    = Real(1) - u;
		const bool atStart = u * u * lenSq <= snapSq;
		const bool atEnd   = !atStart && rest * rest * lenSq <= snapSq;
		u                  = atStart ? Real(0) : (atEnd ? Real(1) : u);
		return atStart ? Feature::vertex(0) : (atEnd ? Feature::vertex(1) : Feature::edge(0));
	}

	template <class Real> Real clamp01(Real u) { return std::min(std::max(u, Real(0)), Real(1)); }

} // namespace detail

template <class Real> SegmentSegmentResult<Real> distSegmentSegment(const Vec3<Real>& a0, const Vec3<Real>& a1, const Vec3<Real>& b0, const Vec3<Real>& b1)
{
	using Tol = Tolerances<Real>;
	SegmentSegmentResult<Real> res;
	const Vec3<Real>           d1           = a1 - a0;
	const Vec3<Real>           d2           = b1 - b0;
	const Vec3<Real>           r            = b0 - a0;
	const Real                 a            = d1.squaredNorm();
	const Real                 e            = d2.squaredNorm();
	const Real                 scaleSq      = a + e + r.squaredNorm();
	const Real                 degenerateSq = Tol::degenerateSq(scaleSq);

	// Both segments zero-length: two points.
	if (a <= degenerateSq && e <= degenerateSq) {
		res.sqrDistance = r.squaredNorm();
		res.s = res.t = res.sLo = res.sHi = Real(0);
		res.closestA                      = a0;
		res.closestB                      = b0;
		res.featureA = res.featureB = Feature::vertex(0);
		res.parallel                = true;
		res.overlap                 = false;
		return res;
	}
	// A zero-length: the point a0 against segment B.
	if (a <= degenerateSq) {
		const PointSegmentResult<Real> ps = distPointSegment(a0, b0, b1);
		res.sqrDistance                   = ps.sqrDistance;
		res.s = res.sLo = res.sHi = Real(0);
		res.t                     = ps.t;
		res.closestA              = a0;
		res.closestB              = ps.closest;
		res.featureA              = Feature::vertex(0);
		res.featureB              = ps.feature;
		res.parallel              = true;
		res.overlap               = false;
		return res;
	}
	// B zero-length: the point b0 against segment A.
	if (e <= degenerateSq) {
		const PointSegmentResult<Real> ps = distPointSegment(b0, a0, a1);
		res.sqrDistance                   = ps.sqrDistance;
		res.s = res.sLo = res.sHi = ps.t;
		res.t                     = Real(0);
		res.closestA              = ps.closest;
		res.closestB              = b0;
		res.featureA              = ps.feature;
		res.featureB              = Feature::vertex(0);
		res.parallel              = true;
		res.overlap               = false;
		return res;
	}

	const Real       snapSq = Tol::featureSq(scaleSq);
	const Vec3<Real> n      = d1.cross(d2);
	const Real       nn     = n.squaredNorm();
	const Real       c      = d1.dot(r); // a s~(0)
	const Real       b      = d1.dot(d2);
	Real             s, t = Real(0);
	res.parallel = nn <= Tol::parallelSq(scaleSq) * std::max(a, e);
	if (res.parallel) {
		// Parallel (or so nearly parallel that the drift along the overlap is below parallelRel L):
		// the overlap-midpoint rule (see the header comment).
		const Real u0  = c / a;
		const Real u1  = (c + b) / a;
		const Real lo  = std::max(Real(0), std::min(u0, u1));
		const Real hi  = std::min(Real(1), std::max(u0, u1));
		s              = detail::clamp01(Real(0.5) * (lo + hi));
		t              = detail::clamp01(d2.dot(s * d1 - r) / e);
		const Real len = hi - lo;
		res.overlap    = len > Real(0) && len * len * a > snapSq;
		res.sLo        = lo;
		res.sHi        = hi;
	} else {
		// Generic: locate the sign change of h over at most three pieces (header comment). Work with
		// a h (a = |d1|^2 > 0, same signs) and with c(t) = c + t b = a s~(t), so that no division is
		// needed to classify a piece: s* = 0 where c(t) <= 0, s* = 1 where c(t) >= a.
		const Real f       = d2.dot(r);
		const Real f1      = f - b;                             // d2.(r - d1)
		const Real q       = n.dot(d1.cross(r));                // a h(0) on the interior piece
		const Real c1      = c + b;                             // c(1)
		auto       scaledH = [&](Real tau, Real cTau) {         // all three evaluated: a select, not a branch
                        const Real atStart  = a * (f + tau * e);  // s* = 0
                        const Real atEnd    = a * (f1 + tau * e); // s* = 1
                        const Real interior = q + tau * nn;       // s* = s~ (interior of A)
                        return cTau <= Real(0) ? atStart : (cTau >= a ? atEnd : interior);
		};
		const Real hStart = scaledH(Real(0), c);
		const Real hEnd   = scaledH(Real(1), c1);
		if (hStart >= Real(0)) {
			t = Real(0); // g increases from t = 0
		} else if (hEnd <= Real(0)) {
			t = Real(1); // g decreases up to t = 1
		} else {
			// The minimiser is inside (0,1). Break points: where c(t) crosses 0 or a strictly inside
			// (0,1); the divisor b is at least as large as the numerator because the crossing is
			// bracketed.
			Real breaks[4] = { Real(0), Real(1), Real(1), Real(1) }; // piece k = [breaks[k], breaks[k+1]]
			int  count     = 1;                                      // number of pieces
			if (c * c1 < Real(0)) breaks[count++] = -c / b;
			if ((c - a) * (c1 - a) < Real(0)) breaks[count++] = (a - c) / b;
			if (count == 3 && breaks[2] < breaks[1]) std::swap(breaks[1], breaks[2]);
			// h at the piece boundaries. A break point always borders the interior piece, and there
			// h is evaluated with the interior (cross-product) formula: near parallel, h is tiny at a
			// break point (it lies in the flat valley of g) and only that formula resolves its sign;
			// the clamped formulas carry a rounding noise of about eps |d2| L, far larger than the
			// value. The ends t = 0 and t = 1 use the formula of their own piece.
			Real h[4];
			h[0] = hStart;
			for (int k = 1; k < count; ++k)
				h[k] = q + breaks[k] * nn;
			h[count] = hEnd;
			// g' is nondecreasing: the first piece whose right value is > 0 holds the minimiser;
			// h[0] < 0 < h[count], so the loop always finds it.
			for (int k = 0; k < count; ++k) {
				if (h[k + 1] > Real(0)) {
					// h[k] < 0 < h[k+1] (or h[k] >= 0 at a break point: then t = breaks[k]);
					// the divisor exceeds |h[k]|.
					t = h[k] >= Real(0) ? breaks[k] : breaks[k] + (breaks[k + 1] - breaks[k]) * (-h[k] / (h[k + 1] - h[k]));
					break;
				}
			}
		}
		s           = detail::clamp01((c + t * b) / a);
		res.overlap = false;
	}

	// Tie rules: snap to vertices within featureRel L. The midpoint of an overlap of length l lies l/2
	// from A's ends, so it is snapped only if l <= 2 featureRel L (then it moves by <= featureRel L).
	res.featureA = detail::snapSegmentParameter(s, a, snapSq);
	res.featureB = detail::snapSegmentParameter(t, e, snapSq);
	if (res.overlap) {
		// keep sLo <= s <= sHi should the midpoint of a very short overlap have been snapped
		res.sLo = std::min(res.sLo, s);
		res.sHi = std::max(res.sHi, s);
	} else {
		res.sLo = res.sHi = s; // the interval is the representative alone
	}
	res.s = s;
	res.t = t;
	// Residual in local coordinates: s = 0 or 1 gives A's vertex exactly (0 or d1), t = 0 gives b0
	// exactly (r); t = 1 gives r + d2, one rounding (eps L) from b1 - a0.
	res.sqrDistance = (r + t * d2 - s * d1).squaredNorm();
	// Global closest points; a snapped vertex is returned exactly.
	const bool endA = res.featureA == Feature::vertex(1), endB = res.featureB == Feature::vertex(1);
	res.closestA = endA ? a1 : (a0 + s * d1).eval();
	res.closestB = endB ? b1 : (b0 + t * d2).eval();
	return res;
}

} // namespace spheropoly
