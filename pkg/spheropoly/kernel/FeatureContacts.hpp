// FeatureContacts.hpp -- every feature contact between two spheropolytopes (the narrow phase).
//
// A pure function of two validated polytopes and the pose of B in A's frame; no world, no YADE.
// Each returned contact is one term of the paper's multi-contact force (Galindo-Torres et al.
// 2009, eq. 1): closest points X_A, X_B of a feature pair of the cores, unit normal n from A to B,
// depth delta = R_A + R_B - |X_B - X_A| > 0, a persistent key naming the feature pair, and an
// weight w: the force of the term is w k delta n, the gradient of the pair's potential
// k/2 Phi (`FeatureContactFinder::potential`; w = 1 and Phi = sum delta^2 but in the Unique set).
//
// Three contact sets:
//  * ContactSet::Paper -- the published sum: every vertex-face pair (both ways; when the
//    projection leaves the face, the closest point on the face's boundary, as the authors' code
//    does), every edge-edge pair, and, for shapes without faces or edges, the vertex-edge and
//    vertex-vertex pairs of isolated vertices. A touching vertex near an edge is counted by up to
//    2 + deg(v) terms, as published. Keys name the queried pair.
//  * ContactSet::Unique (default) -- each physical contact counted once, by inclusion-exclusion
//    over the lattice of closed feature pairs (see `exclude`): the terms are those of every
//    vertex-vertex, vertex-edge, edge-vertex, edge-edge, vertex-face and face-vertex pair, keyed by
//    the queried pair; D(t) = delta_t^2 of a pair t is never less than that of a pair of its
//    boundary features (a closed feature contains its boundary), and the excess
//    X(t) = max(0, D(t) - sum of X over the pairs of boundary features of t) is what t adds.
//    The potential sum_t X(t) is a continuous function of the pose (every term is, and so are
//    max and sums), so no contact is born or dies at a finite depth; where nothing is clamped it
//    telescopes to the top term (a vertex over a face: that one term; a vertex beyond an edge:
//    the vertex-edge term; cube corner on cube corner: the vertex-vertex term). Expanded, it is
//    sum_t w_t D(t) with integer weights w_t; the terms of weight 0 are dropped. The min in X is
//    smoothed near hand-overs (ContactTolerances::exclusionBlend) so that the potential is C1;
//    there the weights are fractional.
//  * ContactSet::Voronoi -- a count-once set, for comparison with the others: closest points
//    reduced to their minimal features and kept when locally closest (Voronoi-region tests):
//      - vertex / face interior: always kept (no edge-face family could take it over);
//      - vertex / edge: kept if the vertex lies in the edge's normal wedge (outside the bordering
//        faces' regions) and no edge at the vertex leads closer (else the edge-edge term has it);
//      - vertex / vertex: kept if no edge at either vertex leads closer;
//      - edge / edge (interiors): kept if n lies in both edges' normal wedges; a parallel
//        overlapping pair is dropped: its overlap ends are vertex terms.
//    Terms with the same minimal key are one contact. Its hard rules drop or add terms at finite
//    depth (doc/contact-model.md, "the Voronoi set"): the potential jumps, and elastic
//    collisions gain energy.
// In every set, a face given in coplanar pieces counts as one face: an edge between coplanar
// faces (EdgeKind::Flat) makes no edge-edge or vertex-edge term, a vertex whose edges are all flat
// makes none, and a vertex-face term whose closest point is on a flat feature is kept only as a
// tie for that feature's first face (doc/kernel.md, "Edge kinds").
#pragma once

#include "BoxPairs.hpp"
#include "DistPointPolygon.hpp"
#include "DistPointSegment.hpp"
#include "DistSegmentSegment.hpp"
#include "Polytope.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

namespace spheropoly {

enum class ContactSet : std::uint8_t { Unique = 0, Paper = 1, Voronoi = 2 };

// A feature of one body, packed in 31 bits (so that it stays a positive int in YADE's Vector2i):
// 2 bits of type (FeatureType) above 29 bits of index.
struct FeatureId {
	static constexpr std::uint32_t pack(FeatureType t, int index) { return (std::uint32_t(t) << 29) | std::uint32_t(index); }
	static constexpr FeatureType   type(std::uint32_t id) { return FeatureType(id >> 29); }
	static constexpr int           index(std::uint32_t id) { return int(id & 0x1fffffffu); }
};

// Which pair of features a contact belongs to: persistent from one step to the next while the
// contact stays on the same features; used to carry the tangential spring.
struct FeatureKey {
	std::uint32_t a = 0, b = 0;
	std::uint64_t packed() const { return (std::uint64_t(a) << 32) | b; }
	bool          operator==(const FeatureKey& o) const { return a == o.a && b == o.b; }
	bool          operator!=(const FeatureKey& o) const { return !(*this == o); }
};

template <class Real> struct FeatureContact {
	using Vec3 = Eigen::Matrix<Real, 3, 1>;
	Vec3       pointA, pointB; // closest points on the cores (A's frame)
	Vec3       normal;         // unit, from A to B
	Real       depth;          // R_A + R_B - |pointB - pointA|
	Real       distance;       // |pointB - pointA|
	FeatureKey key;
	bool       coreContact; // the cores touch (distance ~ 0): normal taken from the features, not the points
	Real       weight
	        = 1; // coefficient of d(delta^2) in the change of the pair's potential / (k/2): the force is weight k delta n (Unique set: any sign, never 0)
	// The physical contact this term belongs to: terms linked through the inclusion-exclusion
	// lattice (a term and the boundary terms its excess is measured over) are one contact, which
	// carries one normal load, one damper and one Coulomb limit. Numbered 0, 1, ... in the order
	// of each contact's first term; in the Paper and Voronoi sets every term is its own contact.
	int component = 0;
};

// Named tolerances of the contact set, relative (dimensionless).
struct ContactTolerances {
	// Voronoi-region tests accept a direction up to this cosine outside the region, so that
	// exactly aligned configurations (a cube resting on a cube) keep their boundary terms
	// against rounding noise.
	static constexpr double voronoiCos = 1e-9;
	// Two terms of the same vertex whose closest points on the other body are closer than this
	// times the distance scale are the same contact (the band where a face-interior and an
	// edge term of the same vertex coexist at a Voronoi boundary).
	static constexpr double mergeDistance = 1e-8;
	// Cores closer than this times the length scale "touch": the closest points give no normal.
	static constexpr double coreTouch = 1e-12;
	// Slack of the support-gap rejection and of the slab culling (see FeatureContactFinder::find),
	// times the length scale of the pair: covers the rounding of the projections, so that a pair
	// or feature that could hold a contact (distance < R_A + R_B) is never rejected.
	static constexpr double cullSlack = 1e-9;
	// Candidate lists whose product of sizes reaches this are paired through a grid (BoxPairGrid),
	// not by nested loops: about where the grid (some 30 ns per box) costs less than the pair
	// tests it saves (a few ns each). A cube pair (at most 12 x 12) stays below.
	static constexpr std::size_t gridPairs = 1024;
	// The grid's pairs are kept (in the candidate cache) and reused while B has moved, relative to
	// A, by less than this times the pair reach R_A + R_B; they are found that much wider.
	static constexpr double pairMargin = 0.25;
	// Defaults of the YADE Ig2's candidate cache (Ig2_SpheroPoly_Base.candidateMargin,
	// .cacheMinFeatures): candidates are selected with a margin of candidateMargin (R_A + R_B) and
	// kept only for pairs of at least cacheMinFeatures features (Polytope::featureCount summed);
	// smaller pairs select them anew at each search, which is cheaper than testing the wider set.
	static constexpr double candidateMargin  = 1.0;
	static constexpr int    cacheMinFeatures = 64;
	// Default margin of the kept terms (CandidateCache::termMargin), times R_A + R_B: the feature
	// pairs closer than R_A + R_B + margin are kept and only they are evaluated until B has moved,
	// relative to A, by the margin. A body falling at speed v for a step dt moves v dt; 0.1 (R_A +
	// R_B) keeps a list for tens of steps in a collision and for thousands in a resting pile. A
	// wider list is searched anew less often but is longer to replay: 0.3 made the forming cube
	// pile 4 % faster and the settled one no faster, but the rough block of 400 asperities 12 %
	// slower (scaling.py --parts=features --term-margins=0.1,0.3; bench_replay --term-margin).
	static constexpr double termMargin = 0.1;
	// How far B has moved since a kept pose (FeatureContactFinder::moved) is over-estimated by this
	// times B's bounding radius, more than the rounding of its rotation part (about 3e-8): a kept
	// selection is dropped a little early rather than a little late.
	static constexpr double movedSlack = 1e-7;
	// The finder poses B in A's frame, and what a pair keeps (candidates, kept terms) holds while
	// B has moved, relative to A, by less than a margin, with B's rotation counted times B's
	// bounding radius. poseInFirst() takes as A a body whose bounding radius is more than this
	// times the other's (a floor, a container): a small body tilting on a large plate then counts
	// its own radius, not the plate's. Otherwise A is the body with more vertices (fewer vertices
	// transformed per call).
	static constexpr double frameRadiusRatio = 2.0;
	// Bodies with more faces than this do not offer their face normals as separating axes.
	static constexpr int axisFaces = 32;
	// Unique set: the excess X = D - (its boundary pairs' excesses) of a term is lowered by
	// 2 delta * this * the length scale of the pair * (1 + its level: 0 vertex-vertex, 1
	// vertex-edge, 2 edge-edge and vertex-face) before it is clamped at 0, so that the
	// rounding of coincident terms (a corner exactly over a corner) does not make several weights
	// for one contact. X stays continuous; the potential differs from the unlowered one by at
	// most 3 k delta * this * length scale per term, relative 3e-9.
	static constexpr double exclusionSlack = 1e-9;
	// Unique set: the excess max(0, D - S) of a term is rounded where 1 - this < S/D < 1
	// (relative, dimensionless): there the term adds less than D - S, by at most 4/27 of this
	// times D; elsewhere (and wherever a boundary pair is as deep as the term) the count is
	// exact. Smaller values sharpen the hand-over, whose force change the integrator must
	// resolve (width ~ exclusionBlend * delta / 2 in position).
	static constexpr double exclusionBlend = 0.05;
};

// Axis-aligned box (in A's frame) of a feature's vertices: the per-pair culling compares boxes,
// whose gap along an axis is a lower bound of the features' distance.
template <class Real> struct FeatureBox {
	Eigen::Matrix<Real, 3, 1> lo, hi;
};

// Candidate features of a body pair, kept between steps (Verlet-style): the features of each body
// within reach + margin of the other's bounding sphere (and of its slab along the pair's best
// separating axis), selected at one relative pose. They stay a superset of the features that can
// touch while every point of B has moved, relative to A, by less than the margin:
// |posB - pose's posB| + (rotation angle) * B.boundingRadius <= margin.
// With keepCandidates false the object is only a workspace: its buffers are reused from one call
// to the next (no allocation once grown), the candidates are selected anew at every call with no
// margin, and the counters are not touched.
// What every call of a pair reads or writes, first in a CandidateCache (its base), in this order,
// on as few cache lines as it takes: a pile's pair caches are read mostly from memory, one miss
// per line; a caller may prefetch sizeof(CandidateCacheHot) bytes of it.
template <class Real> struct CandidateCacheHot {
	// Kept terms (keepTerms): the feature pairs of every family that were closer than R_A + R_B +
	// termSlack at the pose (termRot, termPos), in the order they were visited. While B has moved,
	// relative to A, by at most termSlack since, no other pair can touch (a distance changes by at
	// most the motion), so find() evaluates only these, in that order: the same contacts, in the
	// same order, as a full search. termMargin: the slack asked for (a length; the candidates'
	// margin may allow less when they are kept too). Valid for one pair of polytopes and one set.
	// Each kept pair with its gap at the pose: distance - (R_A + R_B) (negative: touching). It cannot
	// touch while B has moved by less than the gap, and is not evaluated meanwhile. `recent`: a
	// lower bound of that gap at the pose of the last replay (recentRot, recentPos): the distance
	// found there when the pair was evaluated, else the bound carried on by the motion. A pair is
	// evaluated only if neither bound, less B's motion since its pose, leaves it out of touch:
	// a pair found just out of touch is not evaluated again until B has moved that far.
	// Packed (a pair's list is read at every replay, mostly from memory): the family in the top
	// bits of the first feature's index (indices are below 2^29, as in FeatureId).
	struct KeptTerm {
		std::uint32_t familyFirst; // family << 29 | first
		std::int32_t  second;
		Real          gap, recent;
		int           family() const { return int(familyFirst >> 29); }
		int           first() const { return FeatureId::index(familyFirst); }
	};

	bool                      keepTerms      = false;
	bool                      termsValid     = false;
	std::uint8_t              termSet        = 0;
	bool                      recentIsKept   = true;  // the last replay's pose is the kept one (no replay since)
	bool                      valid          = false; // the candidates
	bool                      keepCandidates = true;
	bool                      touching       = false; // the last call found contacts: the axis search is skipped
	Real                      termMargin     = 0;
	Real                      termSlack      = 0;
	Real                      margin         = 0;        // the candidates'
	std::uint64_t             termOwners[2]  = { 0, 0 }; // the polytopes' serials
	Eigen::Matrix<Real, 3, 3> termRot        = Eigen::Matrix<Real, 3, 3>::Identity();
	Eigen::Matrix<Real, 3, 1> termPos        = Eigen::Matrix<Real, 3, 1>::Zero();
	std::vector<KeptTerm>     terms;
	Eigen::Matrix<Real, 3, 3> recentRot = Eigen::Matrix<Real, 3, 3>::Identity();
	Eigen::Matrix<Real, 3, 1> recentPos = Eigen::Matrix<Real, 3, 1>::Zero();
	// Unique set's inclusion-exclusion (FeatureContactFinder::exclude). In the pair's cache: the
	// lattice of the last call's n terms and the keys it was found for (the same keys in the same
	// order reuse it), in one block (read at every call, mostly from memory): the keys (2n words:
	// low, high), the terms' order by level (n), where each term's boundary terms start in what
	// follows (n + 1 offsets, from word 4n + 1), and those terms (indices from the first term).
	// In the workspace: the terms by key, their excesses and weights.
	std::vector<std::uint32_t> exclusionLattice;
	std::size_t                exclusionTerms     = 0;        // n
	std::uint64_t              exclusionOwners[2] = { 0, 0 }; // and the polytopes' serials
	// The last best separating axis (A's frame; zero: none yet), tried first at the next call.
	Eigen::Matrix<Real, 3, 1> axis        = Eigen::Matrix<Real, 3, 1>::Zero();
	std::size_t               pairCall    = 0;                // forPairs calls of the current find()
	long                      termRefresh = 0, termReuse = 0; // how many calls recorded the terms, replayed them
	long                      termEvaluations = 0;            // kept pairs the replays evaluated (the others were left out by their gaps)
	long                      rejected        = 0;            // calls ended by the support-gap test (no contact possible; counted in either mode)
	long                      refresh         = 0;            // how many times the candidates were selected
	long                      reuse           = 0;            // how many times they were reused
};

template <class Real> struct CandidateCache : CandidateCacheHot<Real> {
	// The candidates (keepCandidates) and the pose of B they were selected at.
	std::vector<int>          aVertices, aEdges, aFaces, bVertices, bEdges, bFaces;
	Eigen::Matrix<Real, 3, 3> rotB      = Eigen::Matrix<Real, 3, 3>::Identity();
	Eigen::Matrix<Real, 3, 1> posB      = Eigen::Matrix<Real, 3, 1>::Zero();
	std::uint64_t             owners[2] = { 0, 0 }; // serials of the polytopes the candidates are of
	// Workspace: B's vertices in A's frame, projections on the slab axis.
	std::vector<Eigen::Matrix<Real, 3, 1>> vB, faceCentresB, faceNormalsB; // faces: of B's candidate faces
	std::vector<Real>                      projA, projB;
	std::vector<FeatureBox<Real>>          edgeBoxesA, edgeBoxesB, faceBoxesA, faceBoxesB; // of the candidate edges and faces
	BoxPairGrid<Real>                      pairGrid; // pairing of large candidate sets (FeatureContactFinder::forPairs)
	// The grid's pairs of each forPairs call of a find() (in call order), with what they hold for:
	// the candidate selection (refresh count), the list sizes and the pose of B they were found at.
	struct KeptPairs {
		std::vector<std::pair<int, int>> pairs;
		long                             refresh = -1;
		std::size_t                      nO = 0, nI = 0;
		Real                             width = 0; // the reach they were found within
		Eigen::Matrix<Real, 3, 3>        rotB;
		Eigen::Matrix<Real, 3, 1>        posB;
	};
	std::vector<KeptPairs>                     keptPairs;
	long                                       pairReuse = 0, pairRefresh = 0; // how many times kept pairs were reused, found anew
	std::vector<int>                           freeEdgeList, freeVertexList;   // of the vertex / edge family
	std::vector<std::pair<std::uint64_t, int>> exclusionIndex;                 // the exclusion's workspace (see above)
	std::vector<Real>                          exclusionExcess, exclusionByDepth, exclusionByBoundary, exclusionWeight;
	std::vector<std::uint32_t>                 exclusionRoot; // the union-find of the physical contacts
};

// Which body of a pair the finder takes as A, the frame the other is posed in: true for `first`,
// false for `second` (see ContactTolerances::frameRadiusRatio).
template <class Real> bool poseInFirst(const Polytope<Real>& first, const Polytope<Real>& second)
{
	const Real ratio = Real(ContactTolerances::frameRadiusRatio);
	if (first.boundingRadius > ratio * second.boundingRadius) return true;
	if (second.boundingRadius > ratio * first.boundingRadius) return false;
	return second.vertices.size() <= first.vertices.size();
}

template <class Real> class FeatureContactFinder {
public:
	using Vec3 = Eigen::Matrix<Real, 3, 1>;
	using Mat3 = Eigen::Matrix<Real, 3, 3>;

	// Pose of B in A's frame: x_A = rotB * x_B + posB. With a cache, candidates are reused while
	// the pose stays within cache->margin (the cache's margin widens the selection); a cache with
	// keepCandidates false only lends its buffers.
	//
	// `workspace`: where the buffers of one call live (B's vertices in A's frame, boxes, fresh
	// candidate lists, the exclusion's arrays); default: the cache. A caller that keeps a cache per
	// pair passes one workspace for all pairs (per thread), so that a call touches, besides it, only
	// what the pair keeps (its kept terms and candidates): fewer cache lines per pair.
	FeatureContactFinder(
	        const Polytope<Real>& A,
	        const Polytope<Real>& B,
	        const Mat3&           rotB,
	        const Vec3&           posB,
	        ContactSet            set,
	        CandidateCache<Real>* cache     = nullptr,
	        CandidateCache<Real>* workspace = nullptr)
	        : a(A)
	        , b(B)
	        , set_(set)
	        , rotB_(rotB)
	        , cB(posB)
	        , touchRadius(A.radius + B.radius)
	        , cullSlack(Real(ContactTolerances::cullSlack) * (A.lengthScale + B.lengthScale + posB.norm()))
	        , reach(A.radius + B.radius + (cache && cache->keepCandidates ? cache->margin : Real(0)))
	        , pairReach(std::isinf(double(reach)) ? reach : touchRadius)
	        , cc(cache ? cache : &own_.emplace())
	        , tmp(workspace ? workspace : cc)
	        , aVertices(candidateStore().aVertices)
	        , aEdges(candidateStore().aEdges)
	        , aFaces(candidateStore().aFaces)
	        , bVertices(candidateStore().bVertices)
	        , bEdges(candidateStore().bEdges)
	        , bFaces(candidateStore().bFaces)
	        , vB(tmp->vB)
	        , fcB(tmp->faceCentresB)
	        , nfB(tmp->faceNormalsB)
	{
		vB.resize(B.vertices.size());
		for (std::size_t i = 0; i < B.vertices.size(); ++i)
			vB[i] = rotB * B.vertices[i] + posB;
		cc->pairCall = 0;
	}

	// Append the contacts with depth > 0 to `out`; returns how many were appended.
	int find(std::vector<FeatureContact<Real>>& out)
	{
		const std::size_t start = out.size();
		potential_              = 0;
		const bool persistent   = !own_.has_value();
		const bool keepTerms    = persistent && cc->keepTerms && cc->termMargin > 0 && !std::isinf(double(reach));
		Real       sinceKept    = 0;
		if (keepTerms && termsStillValid(sinceKept)) {
			++cc->termReuse;
			replayTerms(out, sinceKept);
			return finish(out, start);
		}
		if (keepTerms) {
			cc->termsValid = false;
			cc->terms.clear();
		}
		// Candidate features: those within reach of the other body's bounding sphere and of its
		// slab along the best separating axis.
		const bool keep = persistent && cc->keepCandidates;
		if (keepTerms && !keep) reach = touchRadius + cc->termMargin; // candidates for the kept terms' wider reach
		Real candidatesMoved = 0;                                     // how far B has moved since the candidates were selected
		if (!keep || !cacheStillValid(candidatesMoved)) {
			// Cheap rejection: along any unit u, the cores are at least min_B u.x - max_A u.x
			// apart (the vertices' convex hulls contain the cores, convex or not). If some axis
			// shows a gap beyond the reach, no feature pair can touch.
			Vec3       u   = centreNormal();
			Real       loB = -std::numeric_limits<Real>::infinity(), hiA = std::numeric_limits<Real>::infinity();
			const bool cull = !std::isinf(double(reach));
			if (cull) {
				const Real gap = bestAxis(u, hiA, loB);
				if (gap > touchRadius + cullSlack) {
					++cc->rejected;
					cc->touching = false;
					// Kept (no pair): none can touch until B has moved by what the gap leaves (the gap
					// along u falls by at most B's motion), up to the margin.
					if (keepTerms) recordTerms(std::min(cc->termMargin, gap - touchRadius - cullSlack));
					return 0;
				}
				project(u);
			}
			candidates(
			        a,
			        a.vertices.data(),
			        cB,
			        b.boundingRadius,
			        aVertices,
			        aEdges,
			        aFaces,
			        cull ? tmp->projA.data() : nullptr,
			        loB - reach - cullSlack,
			        1);
			candidates(
			        b,
			        vB.data(),
			        Vec3::Zero(),
			        a.boundingRadius,
			        bVertices,
			        bEdges,
			        bFaces,
			        cull ? tmp->projB.data() : nullptr,
			        -(hiA + reach + cullSlack),
			        -1);
			cc->rotB      = rotB_;
			cc->posB      = cB;
			cc->valid     = keep;
			cc->owners[0] = a.serial;
			cc->owners[1] = b.serial;
			if (keep) ++cc->refresh;
			candidatesMoved = 0;
		} else
			++cc->reuse;
		// The kept terms' slack: their margin, or what the kept candidates still cover.
		const Real slack  = !keepTerms ? Real(0) : keep ? std::min(cc->termMargin, cc->margin - candidatesMoved) : cc->termMargin;
		const bool record = keepTerms && slack > 0;
		if (record) {
			pairReach = touchRadius + slack;
			recordSq_ = sqr(touchRadius + slack);
			rec_      = &cc->terms;
		}
		fcB.resize(b.faces.size());
		nfB.resize(b.faces.size());
		for (int f : bFaces) {
			fcB[f] = faceCentre(b, vB.data(), f);
			nfB[f] = rotB_ * b.faceNormals[f];
		}
		boxes(a, a.vertices.data(), aEdges, aFaces, tmp->edgeBoxesA, tmp->faceBoxesA);
		boxes(b, vB.data(), bEdges, bFaces, tmp->edgeBoxesB, tmp->faceBoxesB);
		// Feature pairs: every pair of the candidate lists, or, for large lists, the pairs that a
		// grid leaves (forPairs). Intervals along axis d of a feature id: a vertex's coordinate,
		// an edge's or face's box.
		const auto point = [](const Vec3* x) { return [x](int id, int d) { return x[id][d]; }; };
		const auto boxLo = [](const std::vector<FeatureBox<Real>>& bx) { return [&bx](int id, int d) { return bx[id].lo[d]; }; };
		const auto boxHi = [](const std::vector<FeatureBox<Real>>& bx) { return [&bx](int id, int d) { return bx[id].hi[d]; }; };
		forPairs(
		        bFaces,
		        boxLo(tmp->faceBoxesB),
		        boxHi(tmp->faceBoxesB),
		        aVertices,
		        point(a.vertices.data()),
		        point(a.vertices.data()),
		        [&](int f, int v) { vertexFace(Side::A, v, f, out); });
		forPairs(aFaces, boxLo(tmp->faceBoxesA), boxHi(tmp->faceBoxesA), bVertices, point(vB.data()), point(vB.data()), [&](int f, int v) {
			vertexFace(Side::B, v, f, out);
		});
		forPairs(bEdges, boxLo(tmp->edgeBoxesB), boxHi(tmp->edgeBoxesB), aEdges, boxLo(tmp->edgeBoxesA), boxHi(tmp->edgeBoxesA), [&](int eb, int ea) {
			edgePair(ea, eb, out);
		});
		vertexFreeEdge(Side::A, out);
		vertexFreeEdge(Side::B, out);
		if (set_ == ContactSet::Unique)
			forPairs(
			        bVertices,
			        point(vB.data()),
			        point(vB.data()),
			        aVertices,
			        point(a.vertices.data()),
			        point(a.vertices.data()),
			        [&](int vb, int va) { vertexPair(va, vb, out); });
		else
			isolatedPairs(out);
		if (record) recordTerms(slack);
		rec_ = nullptr;
		return finish(out, start);
	}

	// Unique set: the rounding of the excess (default ContactTolerances::exclusionBlend; 0: the
	// sharp max, exact count-once but a kink at every hand-over). Must be in [0, 1).
	FeatureContactFinder& blend(Real eta)
	{
		blend_ = eta;
		return *this;
	}
	// The potential of the contacts of the last find(), divided by k/2: sum_t X(t) in the Unique
	// set, sum of delta^2 in the others [length^2]. Their forces w k delta n are its gradient.
	Real potential() const { return potential_; }

private:
	// Which body owns the vertex of a vertex-feature term.
	enum class Side { A, B };

	const Polytope<Real>&               a;
	const Polytope<Real>&               b;
	ContactSet                          set_;
	Mat3                                rotB_;
	Vec3                                cB;             // B's frame origin in A's frame
	Real                                touchRadius;    // R_A + R_B: terms closer than this overlap
	Real                                cullSlack;      // rounding slack of the culling tests, a length (see ContactTolerances::cullSlack)
	Real                                reach;          // touchRadius + margin: radius of the candidate selection
	Real                                pairReach;      // radius of the feature-pair culling tests (infinite: no culling)
	std::optional<CandidateCache<Real>> own_;           // made only when the caller keeps no cache
	Real                                potential_ = 0; // see potential()
	Real                                blend_     = Real(ContactTolerances::exclusionBlend);
	CandidateCache<Real>*               cc;
	CandidateCache<Real>*               tmp; // the workspace of this call (see the constructor)
	// Where the candidate lists live: in the cache when it keeps them, else in the workspace.
	CandidateCache<Real>& candidateStore() const { return own_.has_value() || !cc->keepCandidates ? *tmp : *cc; }
	std::vector<int>&     aVertices; // candidate features (in candidateStore())
	std::vector<int>&     aEdges;
	std::vector<int>&     aFaces;
	std::vector<int>&     bVertices;
	std::vector<int>&     bEdges;
	std::vector<int>&     bFaces;
	std::vector<Vec3>&    vB;  // B's vertices in A's frame (in *tmp)
	std::vector<Vec3>&    fcB; // centres of B's candidate faces in A's frame (in *tmp)
	std::vector<Vec3>&    nfB; // normals of B's candidate faces in A's frame (in *tmp)
	// Kept terms: while recording, the pairs closer than sqrt(recordSq_) go to *rec_; while
	// replaying, the pairs are evaluated without their culling tests (whose boxes are not built).
	std::vector<typename CandidateCache<Real>::KeptTerm>* rec_      = nullptr;
	typename CandidateCache<Real>::KeptTerm*              replayed_ = nullptr; // the kept pair a replay evaluates
	Real                                                  recordSq_ = 0;
	bool                                                  replay_   = false;

	// The families of feature pairs (KeptTerm::family): first, second are the pair's features.
	enum Family : std::uint8_t {
		VertexOfAFaceOfB, // vertex of A, face of B
		VertexOfBFaceOfA, // vertex of B, face of A
		EdgeEdge,         // edge of A, edge of B
		VertexOfAEdgeOfB, // vertex of A, edge of B
		VertexOfBEdgeOfA, // vertex of B, edge of A
		VertexVertex,     // vertex of A, vertex of B (the Unique set's vertex-vertex level)
		IsolatedVertices  // isolated vertex of A, isolated vertex of B (the other sets)
	};
	void note(Family f, int first, int second, Real sqrDistance) const
	{
		if (rec_ && sqrDistance < recordSq_) {
			const Real gap = std::sqrt(sqrDistance) - touchRadius;
			rec_->push_back({ std::uint32_t(f) << 29 | std::uint32_t(first), second, gap, gap });
		} else if (replayed_)
			replayed_->recent = std::sqrt(sqrDistance) - touchRadius; // the pair being replayed: its gap here
	}
	// Are the kept terms valid here? `since`: how far B has moved since they were kept.
	bool termsStillValid(Real& since) const
	{
		if (!(cc->termsValid && cc->termSet == std::uint8_t(set_) && cc->termOwners[0] == a.serial && cc->termOwners[1] == b.serial)) return false;
		since = moved(cc->termRot, cc->termPos);
		return since <= cc->termSlack;
	}
	void recordTerms(Real slack)
	{
		cc->termsValid    = true;
		cc->termSlack     = slack;
		cc->termRot       = rotB_;
		cc->termPos       = cB;
		cc->termSet       = std::uint8_t(set_);
		cc->termOwners[0] = a.serial;
		cc->termOwners[1] = b.serial;
		cc->recentIsKept  = true;
		++cc->termRefresh;
	}
	// Evaluate the kept terms (in their order) that B's motion since they were kept (`since`, an
	// upper bound) may have brought within touch: the others are farther than their gap less the
	// motion, which is more than R_A + R_B (cullSlack covers the rounding of the gap).
	void replayTerms(std::vector<FeatureContact<Real>>& out, Real since)
	{
		replay_ = true;
		nfB.resize(b.faces.size());
		const Real sinceRecent = cc->recentIsKept ? since : moved(cc->recentRot, cc->recentPos);
		for (auto& t : cc->terms) {
			// Two lower bounds of the gap here; the pair cannot touch if one exceeds the slack
			// that covers the rounding of the gaps. The better one is carried on.
			t.recent = std::max(t.gap - since, t.recent - sinceRecent);
			if (t.recent > cullSlack) continue;
			replayed_ = &t; // note() writes the gap found here
			++cc->termEvaluations;
			const int first = t.first();
			switch (Family(t.family())) {
				case VertexOfAFaceOfB:
					nfB[t.second] = rotB_ * b.faceNormals[t.second];
					vertexFace(Side::A, first, t.second, out);
					break;
				case VertexOfBFaceOfA: vertexFace(Side::B, first, t.second, out); break;
				case EdgeEdge: edgePair(first, t.second, out); break;
				case VertexOfAEdgeOfB: vertexEdgePair(Side::A, first, t.second, out); break;
				case VertexOfBEdgeOfA: vertexEdgePair(Side::B, first, t.second, out); break;
				case VertexVertex: vertexPair(first, t.second, out); break;
				default: isolatedPair(first, t.second, out); break; // IsolatedVertices
			}
		}
		replayed_        = nullptr;
		replay_          = false;
		cc->recentIsKept = false;
		cc->recentRot    = rotB_;
		cc->recentPos    = cB;
	}
	// After the pairs: the set's rules and the potential.
	int finish(std::vector<FeatureContact<Real>>& out, std::size_t start)
	{
		if (set_ == ContactSet::Unique) exclude(out, start); // adds to potential_
		else {
			if (set_ == ContactSet::Voronoi) deduplicate(out, start);
			for (std::size_t t = start; t < out.size(); ++t) {
				potential_ += sqr(out[t].depth);
				out[t].component = int(t - start);
			}
		}
		cc->touching = out.size() > start;
		return int(out.size() - start);
	}

	// Has every point of B moved, relative to A, by less than the margin since the selection?
	// `since`: how far it has moved (set when the selection is of these polytopes).
	bool cacheStillValid(Real& since) const
	{
		if (!(cc->valid && cc->owners[0] == a.serial && cc->owners[1] == b.serial)) return false;
		since = moved(cc->rotB, cc->posB);
		return since <= cc->margin;
	}
	// How far, at most, has a point of B moved, relative to A, since B's pose (rot, pos)? A point
	// x of B (|x| <= its bounding radius r) moves by |(rotB - rot) x| + |cB - pos|, and
	// |(rotB - rot) x| = |(Q - I) x| <= 2 sin(theta / 2) r = sqrt(3 - trace Q) r for Q = rot^T rotB
	// turning by theta (trace Q = 1 + 2 cos theta). The square root amplifies the trace's rounding
	// (some 1e-15) to about 3e-8 near theta = 0: ContactTolerances::movedSlack r covers it.
	Real moved(const Mat3& rot, const Vec3& pos) const
	{
		const Real t = Real(3) - rot.cwiseProduct(rotB_).sum(); // trace(rot^T rotB), without the product
		return (cB - pos).norm() + (std::sqrt(std::max(Real(0), t)) + Real(ContactTolerances::movedSlack)) * b.boundingRadius;
	}

	static Real             sqr(Real x) { return x * x; }
	const Polytope<Real>&   body(Side s) const { return s == Side::A ? a : b; }
	const Vec3*             verts(Side s) const { return s == Side::A ? a.vertices.data() : vB.data(); }
	const std::vector<int>& candVertices(Side s) const { return s == Side::A ? aVertices : bVertices; }
	const std::vector<int>& candEdges(Side s) const { return s == Side::A ? aEdges : bEdges; }
	static Side             other(Side s) { return s == Side::A ? Side::B : Side::A; }
	// A direction given in A's frame, expressed in the own frame of body s.
	Vec3 own(Side s, const Vec3& d) const { return s == Side::A ? d : Vec3(rotB_.transpose() * d); }
	// Unit vector from A's origin towards B's: the normal of last resort.
	Vec3 centreNormal() const
	{
		const Real l = cB.norm();
		return l > 0 ? Vec3(cB / l) : Vec3(0, 0, 1);
	}

	// Features of p (vertices v) within reach of the sphere (c, r), and, with projections `proj`
	// of the vertices on the slab axis, reaching the other body's slab: sign * proj >= slab at
	// some vertex of the feature (sign 1: A's features against B's lowest projection, -1: B's
	// against A's highest).
	void candidates(
	        const Polytope<Real>& p,
	        const Vec3*           v,
	        const Vec3&           c,
	        Real                  r,
	        std::vector<int>&     vs,
	        std::vector<int>&     es,
	        std::vector<int>&     fs,
	        const Real*           proj,
	        Real                  slab,
	        int                   sign) const
	{
		vs.clear();
		es.clear();
		fs.clear();
		const Real lim    = r + reach;
		const auto inSlab = [&](int i) { return !proj || sign * proj[i] >= slab; };
		for (int i = 0; i < int(p.vertices.size()); ++i)
			if (inSlab(i) && (v[i] - c).squaredNorm() <= sqr(lim)) vs.push_back(i);
		for (int e = 0; e < int(p.edges.size()); ++e)
			if ((inSlab(p.edges[e][0]) || inSlab(p.edges[e][1]))
			    && ((v[p.edges[e][0]] + v[p.edges[e][1]]) / 2 - c).squaredNorm() <= sqr(lim + p.featureRadius[p.edgeSphere(e)]))
				es.push_back(e);
		for (int f = 0; f < int(p.faces.size()); ++f)
			if (std::any_of(p.faces[f].begin(), p.faces[f].end(), inSlab)
			    && (faceCentre(p, v, f) - c).squaredNorm() <= sqr(lim + p.featureRadius[p.faceSphere(f)]))
				fs.push_back(f);
	}
	// Boxes of the candidate edges and faces of p (vertices v).
	static void
	boxes(const Polytope<Real>&          p,
	      const Vec3*                    v,
	      const std::vector<int>&        es,
	      const std::vector<int>&        fs,
	      std::vector<FeatureBox<Real>>& eb,
	      std::vector<FeatureBox<Real>>& fb)
	{
		eb.resize(p.edges.size());
		fb.resize(p.faces.size());
		for (int e : es) {
			const Vec3 &x = v[p.edges[e][0]], &y = v[p.edges[e][1]];
			eb[e] = FeatureBox<Real> { x.cwiseMin(y), x.cwiseMax(y) };
		}
		for (int f : fs) {
			FeatureBox<Real> box { v[p.faces[f][0]], v[p.faces[f][0]] };
			for (int i : p.faces[f]) {
				box.lo = box.lo.cwiseMin(v[i]);
				box.hi = box.hi.cwiseMax(v[i]);
			}
			fb[f] = box;
		}
	}
	// Largest per-axis gap of two boxes (a point is a box of zero size): <= their distance.
	static Real boxGap(const Vec3& lo1, const Vec3& hi1, const Vec3& lo2, const Vec3& hi2)
	{
		return std::max((lo1 - hi2).maxCoeff(), (lo2 - hi1).maxCoeff());
	}
	// Gap of the vertex supports along unit u (A to B): min_B u.x - max_A u.x.
	Real gapAlong(const Vec3& u, Real& hiA, Real& loB) const
	{
		hiA = -std::numeric_limits<Real>::infinity();
		loB = std::numeric_limits<Real>::infinity();
		for (const Vec3& x : a.vertices)
			hiA = std::max(hiA, u.dot(x));
		for (const Vec3& x : vB)
			loB = std::min(loB, u.dot(x));
		return loB - hiA;
	}
	// The largest support gap over the candidate axes (the last call's best, the centre line, the
	// face normals of both bodies), stopping at the first beyond the reach. u: in, the centre
	// line; out, the best axis (also kept in the cache for the next call).
	Real bestAxis(Vec3& u, Real& hiA, Real& loB) const
	{
		const Real beyond  = touchRadius + cullSlack;
		Real       best    = -std::numeric_limits<Real>::infinity();
		const auto tryAxis = [&](const Vec3& w) {
			Real       h, l;
			const Real gap = gapAlong(w, h, l);
			if (gap > best) {
				best = gap;
				u    = w;
				hiA  = h;
				loB  = l;
			}
			return gap > beyond;
		};
		const bool last = cc->axis.squaredNorm() > 0;
		if (last && cc->touching) { // most likely still touching: the last axis, for the slab only
			tryAxis(Vec3(cc->axis));
			return best;
		}
		bool done = (last && tryAxis(Vec3(cc->axis))) || tryAxis(Vec3(u));
		// Outward normals of A and inward ones of B point from A to B; an open mesh (a plate) may
		// face either way, so both signs are tried.
		if (!done && int(a.faces.size()) <= ContactTolerances::axisFaces)
			for (std::size_t f = 0; f < a.faces.size() && !done; ++f)
				done = tryAxis(a.faceNormals[f]) || (!a.closed && tryAxis(Vec3(-a.faceNormals[f])));
		if (!done && int(b.faces.size()) <= ContactTolerances::axisFaces)
			for (std::size_t f = 0; f < b.faces.size() && !done; ++f) {
				const Vec3 n = rotB_ * b.faceNormals[f];
				done         = tryAxis(Vec3(-n)) || (!b.closed && tryAxis(n));
			}
		cc->axis = u;
		return best;
	}
	// Projections of both bodies' vertices on u (into the workspace).
	void project(const Vec3& u)
	{
		tmp->projA.resize(a.vertices.size());
		tmp->projB.resize(vB.size());
		for (std::size_t i = 0; i < a.vertices.size(); ++i)
			tmp->projA[i] = u.dot(a.vertices[i]);
		for (std::size_t i = 0; i < vB.size(); ++i)
			tmp->projB[i] = u.dot(vB[i]);
	}
	static Vec3 faceCentre(const Polytope<Real>& p, const Vec3* v, int f)
	{
		Vec3 m = Vec3::Zero();
		for (int i : p.faces[f])
			m += v[i];
		return m / Real(p.faces[f].size());
	}

	// Build a term from closest points pA (on A) and pB (on B), in place at the end of `out`.
	// `fallbackNormal()` (A to B) gives the normal when the cores touch; it is called only then
	// (most terms never need it, and it costs square roots). False when the term does not overlap.
	template <class Fallback>
	bool push(const Vec3& pA, const Vec3& pB, FeatureKey key, std::vector<FeatureContact<Real>>& out, Fallback fallbackNormal) const
	{
		const Vec3 u = pB - pA;
		const Real d = u.norm();
		if (!(d < touchRadius)) return false;
		FeatureContact<Real>& c = out.emplace_back();
		c.pointA                = pA;
		c.pointB                = pB;
		c.distance              = d;
		c.depth                 = touchRadius - d;
		c.key                   = key;
		const Real touch        = Real(ContactTolerances::coreTouch) * std::max(a.lengthScale, b.lengthScale);
		c.coreContact           = !(d > touch);
		c.normal                = c.coreContact ? Vec3(fallbackNormal()) : Vec3(u / d);
		return true;
	}
	// Push a vertex term: x is the vertex (of body `vs`), y the closest point on the other body;
	// `fromVertex()` the normal of last resort, pointing from the vertex's body to the other.
	template <class Fallback>
	void pushVertexTerm(
	        Side                               vs,
	        const Vec3&                        x,
	        const Vec3&                        y,
	        std::uint32_t                      vertexId,
	        std::uint32_t                      otherId,
	        std::vector<FeatureContact<Real>>& out,
	        Fallback                           fromVertex) const
	{
		if (vs == Side::A) push(x, y, FeatureKey { vertexId, otherId }, out, fromVertex);
		else
			push(y, x, FeatureKey { otherId, vertexId }, out, [&] { return Vec3(-fromVertex()); });
	}

	// ---------------------------------------------------------------- Voronoi tests (Voronoi set)
	// Is `out` (unit, pointing away from body s at edge e, in A's frame) inside the edge's normal
	// wedge: not pointing over any face that borders the edge?
	bool edgeWedgeOk(Side s, int e, const Vec3& out) const
	{
		const Polytope<Real>& p = body(s);
		const Vec3            o = own(s, out);
		for (int k = 0; k < 2; ++k) {
			const int f = p.edgeFaces[e][k];
			if (f < 0) continue;
			int side = 0;
			while (p.faceEdges[f][side] != e)
				++side;
			if (p.faceInward[f][side].dot(o) > Real(ContactTolerances::voronoiCos)) return false;
		}
		return true;
	}
	// Does no edge at vertex v of body s lead towards the other body (along `towards`, unit, A's
	// frame)? If one does, a term of that edge is the closer one and owns the contact.
	bool vertexConeOk(Side s, int v, const Vec3& towards) const
	{
		const Polytope<Real>& p = body(s);
		const Vec3*           x = verts(s);
		for (int e : p.vertexEdges[v])
			if ((x[p.otherEnd(e, v)] - x[v]).normalized().dot(towards) > Real(ContactTolerances::voronoiCos)) return false;
		return true;
	}

	// ---------------------------------------------------------------- families
	// Vertex v of body vs against face f of the other body (vertex-face, or face-vertex).
	void vertexFace(Side vs, int v, int f, std::vector<FeatureContact<Real>>& out) const
	{
		const Side            fs = other(vs);
		const Polytope<Real>& fp = body(fs);
		const Vec3*           fv = verts(fs);
		const Vec3&           x  = verts(vs)[v];
		const Vec3&           nf = fs == Side::A ? fp.faceNormals[f] : nfB[f];
		if (body(vs).vertexIsFlat(v)) return; // inside a planar face: not a feature
		if (!replay_) {
			const Vec3& fc = fs == Side::A ? fp.featureCentre[fp.faceSphere(f)] : fcB[f]; // the mean of the face's vertices
			if ((x - fc).squaredNorm() > sqr(pairReach + fp.featureRadius[fp.faceSphere(f)])) return;
			const FeatureBox<Real>& fb = fs == Side::A ? tmp->faceBoxesA[f] : tmp->faceBoxesB[f];
			if (boxGap(x, x, fb.lo, fb.hi) > pairReach + cullSlack) return;
		}
		const std::vector<int>&        loop = fp.faces[f];
		const PointPolygonResult<Real> r    = distPointPolygon<Real>(x, fv, loop.data(), int(loop.size()), nf);
		note(vs == Side::A ? VertexOfAFaceOfB : VertexOfBFaceOfA, v, f, r.sqrDistance);
		if (!(r.sqrDistance < sqr(touchRadius))) return;
		// Closest on a flat edge or a flat vertex of f: the projection is on a coplanar piece
		// next to f, whose term holds the contact; kept only where it is on that feature (a tie),
		// for the feature's first face.
		if (r.feature.type != FeatureType::Face) {
			const int  k    = r.feature.index;
			const int  n    = int(loop.size());
			const auto side = [&](int s) { // in-plane offset of x along f's inward normal of side s
				const Vec3 in = fs == Side::A ? fp.faceInward[f][s] : Vec3(rotB_ * fp.faceInward[f][s]);
				return (x - r.closest).dot(in);
			};
			if (r.feature.type == FeatureType::Edge && fp.edgeKinds[fp.faceEdges[f][k]] == EdgeKind::Flat) {
				if (!(fp.edgeFaces[fp.faceEdges[f][k]][0] == f && side(k) >= 0)) return;
			} else if (r.feature.type == FeatureType::Vertex && fp.vertexIsFlat(loop[k])) {
				if (!(fp.vertexFaces[loop[k]][0] == f && side(k) >= 0 && side((k + n - 1) % n) >= 0)) return;
			}
		}
		std::uint32_t faceSide    = FeatureId::pack(FeatureType::Face, f);
		const Vec3    towardsVert = r.height >= 0 ? nf : Vec3(-nf); // from the face towards the vertex
		if (set_ == ContactSet::Voronoi && r.feature.type != FeatureType::Face) {
			const int  edge   = r.feature.type == FeatureType::Edge ? fp.faceEdges[f][r.feature.index] : -1;
			const int  vertex = r.feature.type == FeatureType::Vertex ? loop[r.feature.index] : -1;
			const bool convex = edge >= 0 ? fp.edgeKinds[edge] != EdgeKind::Reflex : fp.vertexIsConvex(vertex);
			if (convex) {
				// The contact belongs to the boundary feature: key it and test it by that feature.
				const Vec3 u   = x - r.closest;
				const Real d   = u.norm();
				const Vec3 dir = d > 0 ? Vec3(u / d) : towardsVert;
				if (edge >= 0) {
					if (!edgeWedgeOk(fs, edge, dir)) return;
					faceSide = FeatureId::pack(FeatureType::Edge, edge);
				} else {
					if (!vertexConeOk(fs, vertex, dir)) return;
					faceSide = FeatureId::pack(FeatureType::Vertex, vertex);
				}
				// No edge at v may lead closer: then an edge term owns the contact.
				if (!vertexConeOk(vs, v, Vec3(-dir))) return;
			}
			// At a reflex edge or vertex the boundary fallback stays under the face's key, as in
			// the paper: dropping it would make the force jump there.
		}
		pushVertexTerm(vs, x, r.closest, FeatureId::pack(FeatureType::Vertex, v), faceSide, out, [&] { return Vec3(-towardsVert); });
	}

	// visit(o, i) for the pairs of feature ids of an outer and an inner list that can be within
	// reach, in the order of the nested loop "for o: for i": every pair of small lists; for large
	// lists (product >= ContactTolerances::gridPairs) only the pairs whose boxes lo(id, axis) ..
	// hi(id, axis) a grid finds within reach (BoxPairGrid: the boxes' distance): a superset of the
	// pairs whose features are closer than the reach, so the contacts are the same, and the cost
	// follows the features near each other. Each list holds features of A or of B (in A's frame).
	// With a kept cache the grid's pairs are found wider by ContactTolerances::pairMargin and kept
	// until B has moved that much (every feature of B then is still within the wider reach of the
	// pairs it can touch) or the candidates change. No grid without culling (infinite reach).
	template <class LoO, class HiO, class LoI, class HiI, class Visit>
	void forPairs(const std::vector<int>& outer, LoO loO, HiO hiO, const std::vector<int>& inner, LoI loI, HiI hiI, Visit visit) const
	{
		const std::size_t call = cc->pairCall++;
		if (std::isinf(double(pairReach)) || outer.size() * inner.size() < ContactTolerances::gridPairs) {
			for (int o : outer)
				for (int i : inner)
					visit(o, i);
			return;
		}
		const Real pad  = (pairReach + cullSlack) * Real(1 + 1e-9) + cullSlack; // a little wider than the per-pair tests
		const bool keep = !own_.has_value() && cc->keepCandidates;
		const Real m    = keep ? Real(ContactTolerances::pairMargin) * pairReach : Real(0);
		if (keep && cc->keptPairs.size() <= call) cc->keptPairs.resize(call + 1);
		auto* kept = keep ? &cc->keptPairs[call] : nullptr;
		if (kept && kept->refresh == cc->refresh && kept->nO == outer.size() && kept->nI == inner.size()
		    && pad + moved(kept->rotB, kept->posB) <= kept->width) {
			++cc->pairReuse;
		} else {
			const auto& found = tmp->pairGrid.pairs(
			        int(outer.size()),
			        [&](int k, int d) { return loO(outer[k], d); },
			        [&](int k, int d) { return hiO(outer[k], d); },
			        int(inner.size()),
			        [&](int k, int d) { return loI(inner[k], d); },
			        [&](int k, int d) { return hiI(inner[k], d); },
			        pad + m);
			if (!kept) {
				for (const auto& p : found)
					visit(outer[p.first], inner[p.second]);
				return;
			}
			kept->pairs   = found;
			kept->refresh = cc->refresh;
			kept->nO      = outer.size();
			kept->nI      = inner.size();
			kept->width   = pad + m;
			kept->rotB    = rotB_;
			kept->posB    = cB;
			++cc->pairRefresh;
		}
		for (const auto& p : kept->pairs)
			visit(outer[p.first], inner[p.second]);
	}

	// Edge ea of A against edge eb of B. None for a flat edge (between coplanar faces): it is
	// inside a planar face given in pieces, and the contact across it is the face's (its
	// vertex-face terms), as if the face were one; a pair of it is never evaluated nor kept.
	void edgePair(int ea, int eb, std::vector<FeatureContact<Real>>& out) const
	{
		if (a.edgeKinds[ea] == EdgeKind::Flat || b.edgeKinds[eb] == EdgeKind::Flat) return;
		const Vec3& b0 = vB[b.edges[eb][0]];
		const Vec3& b1 = vB[b.edges[eb][1]];
		if (!replay_) {
			const Vec3 mb = (b0 + b1) / 2;
			const Real rb = b.featureRadius[b.edgeSphere(eb)];
			if ((a.featureCentre[a.edgeSphere(ea)] - mb).squaredNorm() > sqr(pairReach + rb + a.featureRadius[a.edgeSphere(ea)])) return;
			const FeatureBox<Real>& ba = tmp->edgeBoxesA[ea];
			const FeatureBox<Real>& bb = tmp->edgeBoxesB[eb];
			if (boxGap(ba.lo, ba.hi, bb.lo, bb.hi) > pairReach + cullSlack) return;
		}
		const Vec3&                      a0 = a.vertices[a.edges[ea][0]];
		const Vec3&                      a1 = a.vertices[a.edges[ea][1]];
		const SegmentSegmentResult<Real> r  = distSegmentSegment<Real>(a0, a1, b0, b1);
		note(EdgeEdge, ea, eb, r.sqrDistance);
		if (!(r.sqrDistance < sqr(touchRadius))) return;
		FeatureKey key { FeatureId::pack(FeatureType::Edge, ea), FeatureId::pack(FeatureType::Edge, eb) };
		// The normal of last resort: the edges' common perpendicular, pointing from A to B.
		const auto fallback = [&] {
			const Vec3 crossN = (a1 - a0).cross(b1 - b0);
			Vec3       n      = crossN.norm() > 0 ? Vec3(crossN.normalized()) : centreNormal();
			if (n.dot(cB) < 0) n = -n;
			return n;
		};
		if (set_ == ContactSet::Voronoi) {
			const Vec3 u   = r.closestB - r.closestA;
			const Real d   = u.norm();
			const Vec3 dir = d > 0 ? Vec3(u / d) : fallback();
			const int  va  = r.featureA.type == FeatureType::Vertex ? a.edges[ea][r.featureA.index] : -1;
			const int  vb  = r.featureB.type == FeatureType::Vertex ? b.edges[eb][r.featureB.index] : -1;
			if (va < 0 && vb < 0 && r.overlap) return; // parallel overlap: its ends are vertex terms
			// Each side: a vertex must have no edge leading closer; an edge interior must
			// see the other body inside its normal wedge. A vertex term found here carries
			// the same key as the vertex queries give it, and is merged with it.
			if (va >= 0) {
				if (!vertexConeOk(Side::A, va, dir)) return;
				key.a = FeatureId::pack(FeatureType::Vertex, va);
			} else if (!edgeWedgeOk(Side::A, ea, dir))
				return;
			if (vb >= 0) {
				if (!vertexConeOk(Side::B, vb, Vec3(-dir))) return;
				key.b = FeatureId::pack(FeatureType::Vertex, vb);
			} else if (!edgeWedgeOk(Side::B, eb, Vec3(-dir)))
				return;
		}
		push(r.closestA, r.closestB, key, out, fallback);
	}

	// Vertices of body vs against edges of the other. Paper set: isolated vertices against free
	// edges (bordering no face): what shapes without faces need; edges meet edges through the
	// edge-edge family. Voronoi set: every vertex with no face against free edges, so that
	// faceless edges get their end-cap terms. Unique set: every vertex against every edge (the
	// lattice's vertex-edge level, see `exclude`).
	void vertexFreeEdge(Side vs, std::vector<FeatureContact<Real>>& out) const
	{
		const Side            es    = other(vs);
		const Polytope<Real>& vp    = body(vs);
		const Polytope<Real>& ep    = body(es);
		const bool            every = set_ == ContactSet::Unique;
		if (!every && ep.freeEdges.empty()) return;
		// The candidates of each family, in the order of the candidate lists.
		auto& edges    = tmp->freeEdgeList;
		auto& vertices = tmp->freeVertexList;
		edges.clear();
		vertices.clear();
		for (int e : candEdges(es))
			if (every || ep.edgeKinds[e] == EdgeKind::Free) edges.push_back(e);
		for (int v : candVertices(vs))
			if (every || (set_ == ContactSet::Paper ? vp.vertexEdges[v].empty() : vp.vertexFaces[v].empty())) vertices.push_back(v);
		const Vec3* ex = verts(es);
		const Vec3* vx = verts(vs);
		forPairs(
		        edges,
		        [&](int e, int d) { return std::min(ex[ep.edges[e][0]][d], ex[ep.edges[e][1]][d]); },
		        [&](int e, int d) { return std::max(ex[ep.edges[e][0]][d], ex[ep.edges[e][1]][d]); },
		        vertices,
		        [vx](int v, int d) { return vx[v][d]; },
		        [vx](int v, int d) { return vx[v][d]; },
		        [&](int e, int v) { vertexEdgePair(vs, v, e, out); });
	}
	// Vertex v of body vs against edge e of the other.
	void vertexEdgePair(Side vs, int v, int e, std::vector<FeatureContact<Real>>& out) const
	{
		const Side            es = other(vs);
		const Polytope<Real>& ep = body(es);
		const Vec3*           ex = verts(es);
		const Vec3&           x  = verts(vs)[v];
		const Vec3&           e0 = ex[ep.edges[e][0]];
		const Vec3&           e1 = ex[ep.edges[e][1]];
		if (ep.edgeKinds[e] == EdgeKind::Flat || body(vs).vertexIsFlat(v)) return; // inside a planar face
		if (!replay_ && boxGap(x, x, e0.cwiseMin(e1), e0.cwiseMax(e1)) > pairReach + cullSlack) return;
		const PointSegmentResult<Real> r = distPointSegment<Real>(x, e0, e1);
		note(vs == Side::A ? VertexOfAEdgeOfB : VertexOfBEdgeOfA, v, e, r.sqrDistance);
		if (!(r.sqrDistance < sqr(touchRadius))) return;
		std::uint32_t edgeSide = FeatureId::pack(FeatureType::Edge, e);
		// Unit, from the edge towards the vertex (the centre line where they coincide).
		const auto towardsVertex = [&] {
			const Vec3 u = x - r.closest;
			const Real d = u.norm();
			return d > 0 ? Vec3(u / d) : Vec3(vs == Side::A ? Vec3(-centreNormal()) : centreNormal());
		};
		if (set_ == ContactSet::Voronoi) {
			const Vec3 towardsV = towardsVertex();
			if (!vertexConeOk(vs, v, Vec3(-towardsV))) return;
			if (r.feature.type == FeatureType::Vertex) {
				const int ev = ep.edges[e][r.feature.index];
				if (!vertexConeOk(es, ev, towardsV)) return;
				edgeSide = FeatureId::pack(FeatureType::Vertex, ev);
			}
		}
		pushVertexTerm(vs, x, r.closest, FeatureId::pack(FeatureType::Vertex, v), edgeSide, out, [&] { return Vec3(-towardsVertex()); });
	}
	// Vertex va of A against vertex vb of B (Unique set: every pair; the other sets take the
	// isolated ones, `isolatedPairs`).
	void vertexPair(int va, int vb, std::vector<FeatureContact<Real>>& out) const
	{
		if (a.vertexIsFlat(va) || b.vertexIsFlat(vb)) return; // inside a planar face
		note(VertexVertex, va, vb, (vB[vb] - a.vertices[va]).squaredNorm());
		push(a.vertices[va], vB[vb], FeatureKey { FeatureId::pack(FeatureType::Vertex, va), FeatureId::pack(FeatureType::Vertex, vb) }, out, [this] {
			return centreNormal();
		});
	}

	// Isolated vertices (on no edge) of both bodies: sphere against sphere.
	void isolatedPairs(std::vector<FeatureContact<Real>>& out) const
	{
		for (int vb : b.isolatedVertices)
			for (int va : a.isolatedVertices)
				isolatedPair(va, vb, out);
	}
	void isolatedPair(int va, int vb, std::vector<FeatureContact<Real>>& out) const
	{
		note(IsolatedVertices, va, vb, (vB[vb] - a.vertices[va]).squaredNorm());
		push(a.vertices[va], vB[vb], FeatureKey { FeatureId::pack(FeatureType::Vertex, va), FeatureId::pack(FeatureType::Vertex, vb) }, out, [this] {
			return centreNormal();
		});
	}

	// ---------------------------------------------------------------- Unique set: inclusion-exclusion
	// The features a closed feature of body s contains (itself first): a vertex; an edge and its
	// two ends; a face, its edges and its vertices.
	template <class Fn> void closure(Side s, std::uint32_t id, Fn fn) const
	{
		const Polytope<Real>& p = body(s);
		const int             i = FeatureId::index(id);
		fn(id);
		if (FeatureId::type(id) == FeatureType::Edge) {
			fn(FeatureId::pack(FeatureType::Vertex, p.edges[i][0]));
			fn(FeatureId::pack(FeatureType::Vertex, p.edges[i][1]));
		} else if (FeatureId::type(id) == FeatureType::Face) {
			for (int e : p.faceEdges[i])
				fn(FeatureId::pack(FeatureType::Edge, e));
			for (int v : p.faces[i])
				fn(FeatureId::pack(FeatureType::Vertex, v));
		}
	}
	// A feature's dimension is its type's number (vertex 0, edge 1, face 2).
	static_assert(int(FeatureType::Vertex) == 0 && int(FeatureType::Edge) == 1 && int(FeatureType::Face) == 2, "dimension() reads the type's number");
	static int dimension(std::uint32_t id) { return int(FeatureId::type(id)); }
	// Visit the terms (indices into out, from `start`) of the pairs of boundary features of term t:
	// every (x, y) with x in the closure of t's A feature, y in that of its B feature, other than t.
	template <class Fn> void boundaryTerms(const std::vector<FeatureContact<Real>>& out, std::size_t t, Fn fn) const
	{
		const FeatureKey k = out[t].key;
		const auto&      m = tmp->exclusionIndex;
		closure(Side::A, k.a, [&](std::uint32_t x) {
			closure(Side::B, k.b, [&](std::uint32_t y) {
				if (x == k.a && y == k.b) return;
				const std::uint64_t key = FeatureKey { x, y }.packed();
				const auto          it  = std::lower_bound(m.begin(), m.end(), std::make_pair(key, 0));
				if (it != m.end() && it->first == key) fn(std::size_t(it->second));
			});
		});
	}
	// Weights of the Unique set. D(t) = delta_t^2; for the pairs in order of rising dimension
	// (vertex-vertex, vertex-edge, then edge-edge and vertex-face), the excess of t over the sum
	// S(t) of the excesses of its boundary pairs, X(t) = max(0, D(t) - S(t)), with the corner of
	// the max rounded for 1 - ContactTolerances::exclusionBlend < S/D < 1 so that X, and the
	// potential k/2 sum_t X(t), are C1 (a sharp max puts a kink in the potential wherever a term
	// hands over, and the integrator's energy error at a kink is first order in dt). Terms absent
	// from the list have D = 0, and so X = 0: only pairs within touching distance take part.
	// The force is the potential's gradient: expanded from the top down, dPhi = sum_t w_t dD(t),
	// w_t = a_t dX/dD, with a_t = 1 + sum over the pairs u whose boundary holds t of a_u dX_u/dS_u
	// (-1 each where the min is sharp: integer weights). Terms of weight 0 are dropped.
	void exclude(std::vector<FeatureContact<Real>>& out, std::size_t start)
	{
		const std::size_t n = out.size() - start;
		if (n == 0) return;
		const auto level = [&](std::size_t t) { return dimension(out[t].key.a) + dimension(out[t].key.b); };
		auto&      L     = cc->exclusionLattice;
		const auto keyAt = [&](std::size_t t) { return std::uint64_t(L[2 * t]) | std::uint64_t(L[2 * t + 1]) << 32; };
		// The lattice (order, boundary terms) depends on the keys alone: the last call's is reused
		// when the keys are the same, in the same order (a pair whose terms did not change).
		bool same = cc->exclusionTerms == n && cc->exclusionOwners[0] == a.serial && cc->exclusionOwners[1] == b.serial;
		for (std::size_t t = 0; t < n && same; ++t)
			same = keyAt(t) == out[start + t].key.packed();
		if (!same) {
			cc->exclusionOwners[0] = a.serial;
			cc->exclusionOwners[1] = b.serial;
			cc->exclusionTerms     = n;
			L.assign(4 * n + 1, 0);
			for (std::size_t t = 0; t < n; ++t) {
				const std::uint64_t k = out[start + t].key.packed();
				L[2 * t]              = std::uint32_t(k);
				L[2 * t + 1]          = std::uint32_t(k >> 32);
			}
			auto& m = tmp->exclusionIndex;
			m.clear();
			for (std::size_t t = start; t < out.size(); ++t)
				m.emplace_back(out[t].key.packed(), int(t));
			std::sort(m.begin(), m.end());
			// The terms by level (0 vertex-vertex, 1 vertex-edge, 2 edge-edge and vertex-face), in
			// their order within each level.
			std::size_t k = 2 * n;
			for (int l = 0; l <= 2; ++l)
				for (std::size_t t = start; t < out.size(); ++t)
					if (level(t) == l) L[k++] = std::uint32_t(t - start);
			// Each term's boundary terms, found once (from the first term).
			for (std::size_t t = start; t < out.size(); ++t) {
				L[3 * n + (t - start)] = std::uint32_t(L.size() - (4 * n + 1));
				if (n > 1) boundaryTerms(out, t, [&](std::size_t q) { L.push_back(std::uint32_t(q - start)); });
			}
			L[4 * n] = std::uint32_t(L.size() - (4 * n + 1));
		}
		const std::uint32_t* order    = L.data() + 2 * n;
		const std::uint32_t* subStart = L.data() + 3 * n;
		const std::uint32_t* subs     = L.data() + 4 * n + 1;
		// Indices from here on count from the first term (t: out[start + t]).
		auto& x  = tmp->exclusionExcess;
		auto& dD = tmp->exclusionByDepth;    // dX/dD
		auto& dS = tmp->exclusionByBoundary; // dX/dS
		auto& w  = tmp->exclusionWeight;
		x.resize(n); // x, dD, dS: written for each term (in `order`) before any super-term reads them
		dD.resize(n);
		dS.resize(n);
		w.assign(n, 0);
		const Real slack   = Real(2 * ContactTolerances::exclusionSlack) * (a.lengthScale + b.lengthScale + cB.norm());
		const Real eta     = blend_;
		const auto forSubs = [&](std::size_t t, auto fn) {
			for (std::uint32_t k = subStart[t]; k < subStart[t + 1]; ++k)
				fn(std::size_t(subs[k]));
		};
		for (std::size_t j = 0; j < n; ++j) {
			const std::size_t t = order[j];
			// S is raised by the slack times (1 + level): of terms that coincide to rounding (all
			// holding the lowest one in their boundary) only the lowest keeps an excess.
			Real s = Real(1 + level(start + t)) * slack * out[start + t].depth;
			forSubs(t, [&](std::size_t q) { s += x[q]; });
			// X = D f(S / D): f(r) = 1 - r up to 1 - eta, 0 from 1 on (a boundary pair as deep as t
			// takes all of it), between them the cubic eta (1 - u)^2 (1 + u), u = (r - 1 + eta) / eta,
			// which joins both with matching slopes (C1) and never exceeds 1 - r.
			// Compared as S against D, so that only the band divides (a division would be the longest
			// step of this loop, whose terms wait for their boundary terms' excesses).
			const Real D = sqr(out[start + t].depth);
			if (s >= D) { // r >= 1
				x[t]  = 0;
				dD[t] = 0;
				dS[t] = 0;
			} else if (s > (1 - eta) * D) { // the band
				const Real r = s / D, u = (r - 1 + eta) / eta;
				const Real f = eta * sqr(1 - u) * (1 + u), df = (3 * u + 1) * (u - 1);
				x[t]  = D * f;
				dD[t] = f - r * df;
				dS[t] = df;
			} else { // on the line f = 1 - r: exactly 1 and -1 (integer weights stay exact)
				x[t]  = D - s;
				dD[t] = 1;
				dS[t] = -1;
			}
		}
		for (std::size_t j = n; j-- > 0;) {
			const std::size_t t = order[j];
			potential_ += x[t];
			if (!(x[t] > 0)) continue;
			const Real at = 1 + w[t]; // w holds the supers' contributions until here
			w[t]          = at * dD[t];
			const Real to = at * dS[t];
			forSubs(t, [&](std::size_t q) { w[q] += to; });
		}
		// Physical contacts: the kept terms (x > 0, w != 0) joined with the kept terms of their
		// boundary (union-find over the lattice: root[0, n); then each term's label in root[n, 2n),
		// in the order of each contact's first term).
		auto& root = tmp->exclusionRoot;
		root.resize(2 * n);
		for (std::size_t t = 0; t < n; ++t)
			root[t] = std::uint32_t(t);
		const auto kept = [&](std::size_t t) { return x[t] > 0 && w[t] != 0; };
		const auto find = [&](std::uint32_t t) {
			while (root[t] != t)
				t = root[t] = root[root[t]];
			return t;
		};
		for (std::size_t t = 0; t < n; ++t)
			if (kept(t))
				forSubs(t, [&](std::size_t q) {
					if (!kept(q)) return;
					const std::uint32_t r1 = find(std::uint32_t(t)), r2 = find(std::uint32_t(q));
					if (r1 != r2) root[std::max(r1, r2)] = std::min(r1, r2);
				});
		std::size_t   keep       = start;
		std::uint32_t components = 0;
		for (std::size_t t = 0; t < n; ++t) {
			if (!kept(t)) continue;
			const std::uint32_t r = find(std::uint32_t(t)); // the lowest index of t's set: labelled first
			root[n + t]           = r == t ? components++ : root[n + r];
			if (keep != start + t) out[keep] = out[start + t]; // (a contact is 120 bytes: not onto itself)
			out[keep].weight    = w[t];
			out[keep].component = int(root[n + t]);
			++keep;
		}
		out.resize(keep);
	}

	// Voronoi set: one contact per minimal key, and one per vertex where a face-interior term and
	// a boundary term of the same vertex coincide (the Voronoi boundary band).
	void deduplicate(std::vector<FeatureContact<Real>>& out, std::size_t start) const
	{
		const Real  merge = Real(ContactTolerances::mergeDistance) * std::max(a.lengthScale, b.lengthScale);
		std::size_t keep  = start;
		for (std::size_t i = start; i < out.size(); ++i) {
			bool dup = false;
			for (std::size_t j = start; j < keep && !dup; ++j) {
				const bool sameA = out[j].key.a == out[i].key.a && FeatureId::type(out[i].key.a) == FeatureType::Vertex;
				const bool sameB = out[j].key.b == out[i].key.b && FeatureId::type(out[i].key.b) == FeatureType::Vertex;
				dup              = out[j].key == out[i].key || (sameA && (out[j].pointB - out[i].pointB).norm() <= merge)
				        || (sameB && (out[j].pointA - out[i].pointA).norm() <= merge);
				if (dup && out[i].depth > out[j].depth) out[j] = out[i]; // keep the deeper of coincident terms
			}
			if (!dup) out[keep++] = out[i];
		}
		out.resize(keep);
	}
};

// Convenience: all contacts of B (posed by rotB, posB in A's frame) against A.
template <class Real>
std::vector<FeatureContact<Real>> featureContacts(
        const Polytope<Real>&            A,
        const Polytope<Real>&            B,
        const Eigen::Matrix<Real, 3, 3>& rotB,
        const Eigen::Matrix<Real, 3, 1>& posB,
        ContactSet                       set = ContactSet::Unique)
{
	std::vector<FeatureContact<Real>> out;
	FeatureContactFinder<Real>(A, B, rotB, posB, set).find(out);
	return out;
}

} // namespace spheropoly
