// TextbookDistances.hpp -- the straightforward routines the kernel is measured against (benchmarks
// and the error comparison in test_dist_exact.cpp only; never used by the kernel).
//   * point-segment: t = clamp((p - p0).d / d.d), in global coordinates;
//   * segment-segment: the plain clamp-and-resolve scheme as described by Ericson, Real-Time
//     Collision Detection §5.1.9: solve the 2x2 system for s (s = 0 when the determinant is exactly
//     zero), clamp, compute t from s, clamp t and recompute s when t was clamped. Global
//     coordinates, exact-zero degeneracy tests;
//   * point-polygon: project on the plane, inside when the angles subtended by the edges sum to 2 pi
//     (acos of normalised vectors), else the minimum point-edge distance.
#pragma once

#include <spheropoly/kernel/Features.hpp>

#include <algorithm>
#include <cmath>

namespace spheropoly::textbook {

template <class Real> Real clamp01(Real u) { return std::min(std::max(u, Real(0)), Real(1)); }

template <class Real> Real pointSegment(const Vec3<Real>& p, const Vec3<Real>& p0, const Vec3<Real>& p1)
{
	const Vec3<Real> d  = p1 - p0;
	const Real       dd = d.squaredNorm();
	const Real       t  = dd > Real(0) ? clamp01((p - p0).dot(d) / dd) : Real(0);
	return (p - (p0 + t * d)).squaredNorm();
}

template <class Real> Real segmentSegment(const Vec3<Real>& a0, const Vec3<Real>& a1, const Vec3<Real>& b0, const Vec3<Real>& b1, Real& s, Real& t)
{
	const Vec3<Real> d1 = a1 - a0, d2 = b1 - b0, r = a0 - b0;
	const Real       a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
	if (a == Real(0) && e == Real(0)) {
		s = t = Real(0);
	} else if (a == Real(0)) {
		s = Real(0);
		t = clamp01(f / e);
	} else {
		const Real c = d1.dot(r);
		if (e == Real(0)) {
			t = Real(0);
			s = clamp01(-c / a);
		} else {
			const Real b     = d1.dot(d2);
			const Real denom = a * e - b * b;
			s                = denom != Real(0) ? clamp01((b * f - c * e) / denom) : Real(0);
			t                = (b * s + f) / e;
			if (t < Real(0)) {
				t = Real(0);
				s = clamp01(-c / a);
			} else if (t > Real(1)) {
				t = Real(1);
				s = clamp01((b - c) / a);
			}
		}
	}
	return ((a0 + s * d1) - (b0 + t * d2)).squaredNorm();
}

template <class Real> Real pointPolygon(const Vec3<Real>& p, const Vec3<Real>* vertices, const int* loop, int n, const Vec3<Real>& unitNormal)
{
	const Real       height   = (p - vertices[loop[0]]).dot(unitNormal);
	const Vec3<Real> q        = p - height * unitNormal;
	Real             angleSum = 0;
	for (int k = 0; k < n; ++k) {
		const Vec3<Real> u = (vertices[loop[k]] - q).normalized();
		const Vec3<Real> v = (vertices[loop[(k + 1) % n]] - q).normalized();
		angleSum += std::acos(std::min(Real(1), std::max(Real(-1), u.dot(v))));
	}
	if (std::abs(angleSum - Real(2 * M_PI)) < Real(1e-6)) return height * height;
	Real best = pointSegment(p, vertices[loop[0]], vertices[loop[1 % n]]);
	for (int k = 1; k < n; ++k)
		best = std::min(best, pointSegment(p, vertices[loop[k]], vertices[loop[(k + 1) % n]]));
	return best;
}

} // namespace spheropoly::textbook
