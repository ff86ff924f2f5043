// DistPointPolygon.hpp -- squared distance from a point to a convex planar polygon.
//
// Input: a loop of n indices into a vertex array, v[k] = vertices[loop[k]], and the polygon's unit
// normal N, right-handed with the loop order (the loop turns counter-clockwise seen from +N).
// Precondition: the loop is convex and planar (within rounding); n >= 1 (n >= 3 for a real face).
//
// Method (Ericson, Real-Time Collision Detection, 2005, §5.1.5 and §5.1.2, for a general convex
// polygon instead of a triangle). For edge k, e = v[k+1] - v[k], w = p - v[k], the inward edge normal
// in the plane is N x e, and sigma_k = (N x e) . w = |e| times the signed in-plane distance of p's
// projection to the edge's line (the normal component of w drops out, so p is never projected
// explicitly). Per-edge length scale L_k^2 = |w|^2 + |e|^2.
//   * sigma_k > featureRel L_k |e| for every edge: the projection is strictly inside -> Face 0,
//     closest = p - height N, sqrDistance = height^2.
//   * otherwise the closest point lies on an edge that p does not see strictly from the inside: for a
//     convex polygon the nearest point of the boundary lies on an edge whose outward side contains p
//     (its normal cone is spanned by those edges' outward normals), so the minimum of distPointSegment
//     over the edges with sigma_k <= featureRel L_k |e| is the answer. This also gives the tie rules:
//     a projection within featureRel L_k of edge k's line is reported as Edge k (edgeParam = t along
//     v[k] -> v[k+1]), and one within featureRel L_k of a vertex as that Vertex (distPointSegment
//     snaps it), whatever the side.
// Degeneracies:
//   * zero-length edge (|e| <= degenerateRel L_k): skipped; it bounds nothing and its vertex is an end
//     of the neighbouring edges. If every edge is degenerate the polygon is the point v[0].
//   * collinear loop or sliver narrower than about featureRel L: no projection is strictly inside all
//     edges, so the second rule returns the distance to the polygon's edges, as it should.
// Ties between equal candidates keep the first edge in loop order. Height is (p - v[0]) . N, signed.
// Local origins: each edge works relative to its own v[k]. No sqrt, no heap; cost linear in n.
#pragma once

#include "DistPointSegment.hpp"
#include "Features.hpp"
#include "Tolerances.hpp"

namespace spheropoly {

template <class Real> struct PointPolygonResult {
	Real       sqrDistance;
	Vec3<Real> closest;   ///< on the polygon
	Real       height;    ///< (p - v[0]) . normal, signed
	Feature    feature;   ///< Face 0, Edge k (edgeParam = t along v[k] -> v[k+1]) or Vertex k
	Real       edgeParam; ///< t along edge k when feature is Edge k; 0 otherwise
};

template <class Real>
PointPolygonResult<Real> distPointPolygon(const Vec3<Real>& p, const Vec3<Real>* vertices, const int* loop, int n, const Vec3<Real>& unitNormal)
{
	using Tol = Tolerances<Real>;
	PointPolygonResult<Real> res;
	res.height          = (p - vertices[loop[0]]).dot(unitNormal);
	bool strictlyInside = true;
	bool anyEdge        = false;
	bool haveCandidate  = false;
	for (int k = 0; k < n; ++k) {
		const int         next    = k + 1 == n ? 0 : k + 1;
		const Vec3<Real>& vk      = vertices[loop[k]];
		const Vec3<Real>& vNext   = vertices[loop[next]];
		const Vec3<Real>  e       = vNext - vk;
		const Vec3<Real>  w       = p - vk;
		const Real        ee      = e.squaredNorm();
		const Real        scaleSq = ee + w.squaredNorm();
		// Zero-length edge: bounds nothing (see header).
		if (ee <= Tol::degenerateSq(scaleSq)) continue;
		anyEdge          = true;
		const Real sigma = unitNormal.cross(e).dot(w);
		// Strictly on the inner side of this edge's line: this edge cannot hold the closest point.
		if (sigma > Real(0) && sigma * sigma > Tol::featureSq(scaleSq) * ee) continue;
		strictlyInside                    = false;
		const PointSegmentResult<Real> ps = distPointSegment(p, vk, vNext);
		if (haveCandidate && !(ps.sqrDistance < res.sqrDistance)) continue;
		haveCandidate   = true;
		res.sqrDistance = ps.sqrDistance;
		res.closest     = ps.closest;
		if (ps.feature.type == FeatureType::Edge) {
			res.feature   = Feature::edge(k);
			res.edgeParam = ps.t;
		} else {
			res.feature   = Feature::vertex(ps.feature.index == 0 ? k : next);
			res.edgeParam = Real(0);
		}
	}
	// Every edge degenerate: the polygon is the point v[0].
	if (!anyEdge) {
		res.closest     = vertices[loop[0]];
		res.sqrDistance = (p - res.closest).squaredNorm();
		res.feature     = Feature::vertex(0);
		res.edgeParam   = Real(0);
		return res;
	}
	// Projection strictly inside: the plane distance.
	if (strictlyInside) {
		res.sqrDistance = res.height * res.height;
		res.closest     = p - res.height * unitNormal;
		res.feature     = Feature::face(0);
		res.edgeParam   = Real(0);
	}
	return res;
}

} // namespace spheropoly
