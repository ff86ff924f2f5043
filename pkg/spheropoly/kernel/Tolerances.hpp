// Tolerances.hpp -- every tolerance of the geometry kernel, in one place.
//
// All tolerances are RELATIVE: a query multiplies them by its own length scale L (stated in each
// query's header; it is the size of the query's input after the shift to the local origin, e.g.
// L^2 = |p - p0|^2 + |p1 - p0|^2 for point-segment). So results do not change when a scene is
// expressed in metres or in millimetres, and nothing depends on an absolute epsilon.
// The queries compare SQUARED quantities (no sqrt), hence the *Sq helpers: threshold^2 = rel^2 L^2.
//
// The values are small multiples of the unit roundoff of Real, chosen just above the rounding
// noise of the quantity tested (argued per function). Consequence, used by the tests: snapping a
// result to a vertex, or treating nearly parallel segments as parallel, moves the reported distance
// by at most featureRel() * L (resp. parallelRel() * L), i.e. by a few ulps of L.
#pragma once

#include <limits>

namespace spheropoly {

template <class Real> struct Tolerances {
	/// Machine epsilon of Real (2^-52 for double, 2^-63 for x87 long double).
	static constexpr Real epsilon() { return std::numeric_limits<Real>::epsilon(); }

	/// "Exactly on a vertex / on an edge": a closest point whose distance (along the segment, or
	/// across an edge's line in a polygon's plane) to a vertex or an edge is <= featureRel() * L.
	/// Value 8 eps: the computed parameter t of a point-segment projection, times |p1 - p0|, carries
	/// a rounding error of about 3 eps * L (one dot product, one division); 8 eps covers it with
	/// margin, so a point given exactly on a vertex or an edge is classified as such, while the
	/// snap it implies moves the distance by at most 8 eps * L. Scales with the query's L.
	static constexpr Real featureRel() { return Real(8) * epsilon(); }

	/// "Zero-length segment / edge": length <= degenerateRel() * L. Such a segment is treated as
	/// its first vertex (no division by its squared length), which moves the distance by at most
	/// its length. Same value as featureRel() so that a segment too short to have an interior
	/// distinct from its vertices is never asked to have one. Scales with the query's L.
	static constexpr Real degenerateRel() { return featureRel(); }

	/// "Parallel segments": the lateral drift of the shorter segment relative to the longer one's
	/// direction, |d1 x d2| / max(|d1|, |d2|) = min(|d1|, |d2|) sin(angle), is <= parallelRel() * L.
	/// Value 16 eps: the rounded cross product of exactly parallel directions is off by up to
	/// about 2 sqrt(3) eps |d1||d2|, plus about eps from rounding d1 = a1 - a0 and d2 = b1 - b0,
	/// i.e. a drift noise of about 5 eps * L; 16 eps flags every exactly parallel input. The test is
	/// on the drift, not on the angle alone, because the drift bounds what the parallel branch
	/// costs: placing the contact at the overlap midpoint instead of the true minimiser changes the
	/// distance by at most the drift, i.e. by <= 16 eps * L. Scales with the query's L.
	static constexpr Real parallelRel() { return Real(16) * epsilon(); }

	/// "Coplanar faces" (a flat edge, Polytope's EdgeKind::Flat): two faces sharing an edge whose
	/// unit outward normals differ by |n0 - n1| = 2 sin(angle / 2) <= coplanarRel(). Such faces are
	/// pieces of one planar face (a triangulated quad, a fan), so the edge between them is no
	/// feature of the shape: it makes no edge-edge terms. Dimensionless: a vertex at distance h
	/// from the edge is off the other face's plane by <= coplanarRel() * h, in any unit.
	/// Value 1e-5: above the normal difference of the pieces of a face that passes the planarity
	/// test (vertices within 1e-6 of its diameter D off its plane, PolytopeTolerances::planarity)
	/// when no piece is thinner than D / 5 (<= 2 * 2e-6 D / h), and above float's rounding of a
	/// mesh's coordinates (6e-8 of L) on pieces thicker than L / 100. What it costs: an edge-edge
	/// term of a crease bent by <= 1e-5 rad is dropped; it was deeper than the faces' vertex terms
	/// by at most l * 1e-5 / 4 (l: the crossing edge's length), far below any overlap that matters.
	static constexpr Real coplanarRel() { return Real(1e-5); }

	/// featureRel()^2 * L^2, for comparisons of squared lengths.
	static constexpr Real featureSq(Real scaleSq) { return featureRel() * featureRel() * scaleSq; }
	/// degenerateRel()^2 * L^2.
	static constexpr Real degenerateSq(Real scaleSq) { return degenerateRel() * degenerateRel() * scaleSq; }
	/// parallelRel()^2 * L^2.
	static constexpr Real parallelSq(Real scaleSq) { return parallelRel() * parallelRel() * scaleSq; }
};

// Named relative tolerances of core validation (Polytope::build, the mass properties'
// prepareCore, and through SpheroPoly.tolerances() the Python factories): one set, each
// multiplying a length of the shape, so that a core validates identically in any unit and by
// every route (a face that SpheroPoly accepts is one the mass properties accept).
struct PolytopeTolerances {
	// An edge shorter than zeroLength * L is degenerate (L: coreLengthScale in Polytope.hpp, twice
	// the largest distance of a vertex from the vertices' mean; the box diagonal of a box).
	static constexpr double zeroLength = 1e-9;
	// A face vertex farther than planarity * (face diameter) from the face plane: non-planar.
	static constexpr double planarity = 1e-6;
	// A face loop turn with sin(turn angle) below -convexity: non-convex (a slightly negative
	// turn from rounding of nearly collinear vertices is accepted).
	static constexpr double convexity = 1e-9;
	// A face whose area is below zeroArea * (face diameter)^2 is degenerate.
	static constexpr double zeroArea = 1e-12;
	// Two faces at an edge that are not coplanar (Tolerances::coplanarRel, EdgeKind::Flat) make a
	// reflex edge when face 1 bends towards face 0's outer side by more than this (the sine of
	// the bend); below it, the faces lie back to back (a knife edge, normals opposite), convex.
	static constexpr double flatDihedral = 1e-9;
};

} // namespace spheropoly
