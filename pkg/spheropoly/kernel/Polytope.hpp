// Polytope.hpp -- the core polytope of a spheropolytope: validated geometry and its topology.
//
// A spheropolytope is P ⊕ B_R: a core polytope P (vertices, edges, planar convex faces) swept by a
// ball of radius R (the spheroradius). This header turns user input (vertex list, edge index
// pairs, face index loops, radius) into a validated, immutable `Polytope` that the contact code
// reads: face normals, which faces border each edge, which edges meet at each vertex, whether an
// edge is convex, reflex or flat (see EdgeKind), and bounding spheres of every feature for culling.
//
// Contract of `Polytope<Real>::build` (throws std::invalid_argument naming the problem):
//   * at least one vertex; every coordinate finite; radius finite and > 0;
//   * edges: indices in range, two distinct vertices, length > zeroLength L, no
//     duplicates (an edge listed twice, in either direction, is kept once);
//   * faces: >= 3 indices in range, no repeated vertex, planar within `planarity` times the face
//     size, convex (every turn of the loop in the same sense, within `convexity`), area > 0;
//     the edges of every face loop are added to the edge list if missing;
//   * an edge borders at most two faces, and two faces sharing an edge traverse it in opposite
//     directions (consistent orientation); a closed mesh must be oriented outwards (positive
//     signed volume): normals point out of the solid.
// Tolerances are relative (PolytopeTolerances, Tolerances.hpp): a face's by its diameter, an
// edge's by the core's length scale L of validation (coreLengthScale: twice the largest distance
// of a vertex from the vertices' mean, or R for a single vertex), so the same shape validates
// identically in any unit, position and orientation.
#pragma once

#include "Tolerances.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace spheropoly {

// The tolerances of validation: PolytopeTolerances (Tolerances.hpp).

// What the faces at an edge make of it:
//  * Free: no face (a rice, a yermis arm); Boundary: one face (the rim of a plate or open mesh);
//  * Convex / Reflex: two faces meeting at an angle, bending away from / towards the outside;
//  * Flat: two coplanar faces (normals within Tolerances::coplanarRel): the edge is internal to
//    one planar face that was given in pieces (a triangulated quad, a fan). It is no feature of
//    the shape: no edge-edge terms (FeatureContacts.hpp), neither convex nor reflex for a
//    vertex's convexity. Its vertex-edge terms stay: in the Unique set they are the boundary
//    terms through which the terms of a vertex against the two faces count one contact.
// (The values are those of SpheroPoly.topology()'s names; Flat is the last.)
enum class EdgeKind : std::uint8_t { Free = 0, Boundary = 1, Convex = 2, Reflex = 3, Flat = 4 };

// The one check of a face loop, shared by Polytope::build, the mass properties (prepareCore) and,
// through SpheroPoly.faceProblem, the Python factories' decision to keep a face whole: "" when
// `loop` over `vertices` is a valid face of a core of length scale L, else the broken rule (a
// phrase to follow the face's name: "is not planar: ..."). Rules (PolytopeTolerances): at least 3
// indices, in range, none repeated; area above zeroArea D^2 and diameter D above zeroLength L;
// every vertex within planarity D of the plane through the first vertex with Newell's normal
// (from 4 vertices on);
// every turn of the loop in the normal's sense within convexity. On success *normal is the unit
// normal, right-handed with the loop.
template <class Vec3, class Real> std::string faceProblem(const std::vector<Vec3>& vertices, const std::vector<int>& loop, Real L, Vec3* normal = nullptr)
{
	using std::abs;
	using T      = PolytopeTolerances;
	const auto s = [](const auto& x) {
		std::ostringstream o;
		o << x;
		return o.str();
	};
	const int n  = int(loop.size());
	const int nv = int(vertices.size());
	if (n < 3) return "has " + s(n) + " vertices, fewer than 3 (a face needs at least 3)";
	for (int k = 0; k < n; ++k) {
		if (loop[k] < 0 || loop[k] >= nv) return "refers to vertex " + s(loop[k]) + ", out of range 0.." + s(nv - 1);
		for (int j = 0; j < k; ++j)
			if (loop[j] == loop[k]) return "lists vertex " + s(loop[k]) + " twice";
	}
	// Newell's normal: robust for any planar polygon, exact for triangles.
	Vec3 newell = Vec3::Zero();
	Real diam   = 0;
	for (int k = 0; k < n; ++k) {
		const Vec3& a = vertices[loop[k]];
		const Vec3& b = vertices[loop[(k + 1) % n]];
		newell += (a - vertices[loop[0]]).cross(b - vertices[loop[0]]);
		for (int j = 0; j < k; ++j)
			diam = std::max(diam, Real((vertices[loop[j]] - a).norm()));
	}
	const Real area2 = newell.norm();
	if (!(area2 > 2 * T::zeroArea * diam * diam) || !(diam > T::zeroLength * L)) return "is degenerate (zero area)";
	const Vec3 nrm = newell / area2;
	const Vec3 c   = vertices[loop[0]];
	// (A triangle is planar: its computed normal is off by the rounding over its area, and a
	// thin one's vertices would seem off the plane through vertex 0.)
	for (int k = 1; k < n && n > 3; ++k) {
		const Real h = abs((vertices[loop[k]] - c).dot(nrm));
		if (h > T::planarity * diam)
			return "is not planar: vertex " + s(loop[k]) + " is " + s(double(h)) + " off its plane (tolerance " + s(T::planarity * double(diam))
			        + "); split it into planar faces";
	}
	for (int k = 0; k < n; ++k) {
		const Vec3 a    = vertices[loop[(k + 1) % n]] - vertices[loop[k]];
		const Vec3 b    = vertices[loop[(k + 2) % n]] - vertices[loop[(k + 1) % n]];
		const Real turn = a.cross(b).dot(nrm);
		if (turn < -T::convexity * a.norm() * b.norm()) return "is not convex at vertex " + s(loop[(k + 1) % n]) + "; split it into convex faces";
	}
	if (normal) *normal = nrm;
	return "";
}

// The length scale L of validation (zeroLength x L): twice the largest distance of a vertex from
// the vertices' mean, or the radius for a single point (or coincident points). Unlike the box
// diagonal it does not change when the core is turned, so that a core validates alike in every
// frame (the factories validate the design, then the same core turned into its principal frame);
// it equals the box diagonal for a segment, a square or a box.
template <class Vec3, class Real> Real coreLengthScale(const std::vector<Vec3>& vertices, Real radius)
{
	if (vertices.empty()) return radius;
	Vec3 mean = Vec3::Zero();
	for (const Vec3& v : vertices)
		mean += v;
	mean /= Real(vertices.size());
	Real r = 0;
	for (const Vec3& v : vertices)
		r = std::max(r, Real((v - mean).norm()));
	return r > 0 ? 2 * r : radius;
}

template <class Real> struct Polytope {
	using Vec3 = Eigen::Matrix<Real, 3, 1>;

	// ---- input, as validated ----
	std::vector<Vec3>               vertices;
	std::vector<std::array<int, 2>> edges;
	std::vector<std::vector<int>>   faces;
	Real                            radius = 0;

	// ---- derived ----
	std::vector<Vec3>               faceNormals;   // unit, right-handed with the loop
	std::vector<std::vector<int>>   faceEdges;     // faceEdges[f][k]: edge of loop side k -> k+1
	std::vector<std::vector<Vec3>>  faceInward;    // faceInward[f][k]: unit, in plane, perpendicular to side k, into the face
	std::vector<std::array<int, 2>> edgeFaces;     // up to two faces bordering each edge (-1: none)
	std::vector<EdgeKind>           edgeKinds;     // free (no face), boundary (one), convex, reflex or flat (two)
	std::vector<std::vector<int>>   vertexEdges;   // edges meeting at each vertex
	std::vector<std::vector<int>>   vertexFaces;   // faces containing each vertex
	std::vector<Vec3>               featureCentre; // bounding sphere of each edge, then each face (see below)
	std::vector<Real>               featureRadius;
	std::vector<int>                freeEdges;              // edges with no face
	std::vector<int>                isolatedVertices;       // vertices on no edge
	std::vector<std::uint8_t>       flatVertices;           // 1: every edge at the vertex is flat (vertexIsFlat)
	Real                            lengthScale    = 0;     // bounding-box diagonal (R for a point)
	Real                            boundingRadius = 0;     // max |v| about the frame origin (core only)
	bool                            closed         = false; // every edge borders exactly two faces
	// Unique per build() (copies share it): what a per-pair cache keeps is valid for the polytopes
	// of this serial only; an address could be reused by a rebuilt shape.
	std::uint64_t serial = 0;

	int edgeSphere(int e) const { return e; }
	int faceSphere(int f) const { return int(edges.size()) + f; }
	int featureCount() const { return int(vertices.size() + edges.size() + faces.size()); }
	// No reflex edge at v (flat edges do not count: they are inside a planar face).
	bool vertexIsConvex(int v) const
	{
		for (int e : vertexEdges[v])
			if (edgeKinds[e] == EdgeKind::Reflex) return false;
		return true;
	}
	// Inside a planar face given in pieces: every edge at v is flat (a fan's centre).
	bool vertexIsFlat(int v) const { return flatVertices[v] != 0; }
	// The other end of edge e seen from vertex v.
	int otherEnd(int e, int v) const { return edges[e][0] == v ? edges[e][1] : edges[e][0]; }

	// allowZeroRadius: R = 0 is accepted for proxies of YADE boundaries of zero thickness (Facet).
	static Polytope
	build(std::vector<Vec3>               vertices,
	      std::vector<std::array<int, 2>> edges,
	      std::vector<std::vector<int>>   faces,
	      Real                            radius,
	      bool                            allowZeroRadius = false);

private:
	[[noreturn]] static void              fail(const std::string& what) { throw std::invalid_argument("SpheroPoly: " + what); }
	template <class T> static std::string str(const T& x)
	{
		std::ostringstream o;
		o << x;
		return o.str();
	}
};

template <class Real>
Polytope<Real>
Polytope<Real>::build(std::vector<Vec3> vertices, std::vector<std::array<int, 2>> edges, std::vector<std::vector<int>> faces, Real radius, bool allowZeroRadius)
{
	using std::isfinite;
	using T = PolytopeTolerances;
	Polytope p;
	if (!(isfinite(double(radius)) && (radius > 0 || (allowZeroRadius && radius == 0))))
		fail("radius must be finite and > 0 (got " + str(double(radius)) + ")");
	if (vertices.empty()) fail("a spheropolytope needs at least one vertex");
	const int nv = int(vertices.size());
	for (int i = 0; i < nv; ++i)
		for (int c = 0; c < 3; ++c)
			if (!isfinite(double(vertices[i][c]))) fail("vertex " + str(i) + " has a non-finite coordinate");

	Vec3 lo = vertices[0], hi = vertices[0];
	for (const Vec3& v : vertices) {
		lo = lo.cwiseMin(v);
		hi = hi.cwiseMax(v);
	}
	p.lengthScale = (hi - lo).norm();
	if (!(p.lengthScale > 0)) p.lengthScale = radius;
	const Real L = coreLengthScale(vertices, radius); // of validation (turning the core leaves it)

	// ---- faces: indices, planarity, convexity, area (faceProblem) ----
	for (std::size_t f = 0; f < faces.size(); ++f) {
		Vec3              nrm;
		const std::string why = faceProblem(vertices, faces[f], L, &nrm);
		if (!why.empty()) fail("face " + str(f) + " " + why);
		p.faceNormals.push_back(nrm);
	}

	// ---- edges: user list plus face sides, deduplicated ----
	std::map<std::pair<int, int>, int> edgeIndex;
	auto                               addEdge = [&](int a, int b, const std::string& where) -> int {
                const std::pair<int, int> key(std::min(a, b), std::max(a, b));
                auto                      it = edgeIndex.find(key);
                if (it != edgeIndex.end()) return it->second;
                if ((vertices[a] - vertices[b]).norm() <= T::zeroLength * L)
                        fail(where + " (" + str(a) + "," + str(b) + ") has zero length (tolerance " + str(T::zeroLength * double(L)) + ")");
                p.edges.push_back({ a, b });
                edgeIndex.emplace(key, int(p.edges.size()) - 1);
                return int(p.edges.size()) - 1;
	};
	for (std::size_t e = 0; e < edges.size(); ++e) {
		const int a = edges[e][0], b = edges[e][1];
		for (int x : { a, b })
			if (x < 0 || x >= nv) fail("edge " + str(e) + " refers to vertex " + str(x) + ", out of range 0.." + str(nv - 1));
		if (a == b) fail("edge " + str(e) + " joins vertex " + str(a) + " to itself");
		addEdge(a, b, "edge " + str(e));
	}
	p.edgeFaces.assign(p.edges.size(), { -1, -1 });
	std::vector<std::array<int, 2>> edgeDir; // +1 if the face traverses the edge as stored, -1 reversed
	for (std::size_t f = 0; f < faces.size(); ++f) {
		const std::vector<int>& loop = faces[f];
		const int               n    = int(loop.size());
		std::vector<int>        fe(n);
		std::vector<Vec3>       inward(n);
		for (int k = 0; k < n; ++k) {
			const int a = loop[k], b = loop[(k + 1) % n];
			const int e = addEdge(a, b, "side " + str(k) + " of face " + str(f));
			if (std::size_t(e) >= p.edgeFaces.size()) {
				p.edgeFaces.push_back({ -1, -1 });
			}
			if (edgeDir.size() < p.edges.size()) edgeDir.resize(p.edges.size(), { 0, 0 });
			const int dir  = (p.edges[e][0] == a) ? 1 : -1;
			auto&     slot = p.edgeFaces[e];
			if (slot[0] < 0) {
				slot[0]       = int(f);
				edgeDir[e][0] = dir;
			} else if (slot[1] < 0) {
				if (edgeDir[e][0] == dir)
					fail("faces " + str(slot[0]) + " and " + str(f) + " traverse edge (" + str(a) + "," + str(b)
					     + ") in the same direction: orient all faces consistently (counter-clockwise seen from outside)");
				slot[1]       = int(f);
				edgeDir[e][1] = dir;
			} else
				fail("edge (" + str(a) + "," + str(b) + ") borders more than two faces (" + str(slot[0]) + ", " + str(slot[1]) + ", " + str(f)
				     + ")");
			fe[k]     = e;
			inward[k] = p.faceNormals[f].cross(vertices[b] - vertices[a]).normalized();
		}
		p.faceEdges.push_back(fe);
		p.faceInward.push_back(inward);
	}
	p.edgeFaces.resize(p.edges.size(), { -1, -1 });

	// ---- edge kinds ----
	p.closed = !faces.empty();
	p.edgeKinds.resize(p.edges.size());
	for (std::size_t e = 0; e < p.edges.size(); ++e) {
		const auto& ef = p.edgeFaces[e];
		if (ef[0] < 0) {
			p.edgeKinds[e] = EdgeKind::Free;
			p.freeEdges.push_back(int(e));
			p.closed = false;
		} else if (ef[1] < 0) {
			p.edgeKinds[e] = EdgeKind::Boundary;
			p.closed       = false;
		} else if ((p.faceNormals[ef[0]] - p.faceNormals[ef[1]]).norm() <= Tolerances<Real>::coplanarRel()) {
			// Coplanar faces (consistently oriented, so on either side of the edge): one plane.
			p.edgeKinds[e] = EdgeKind::Flat;
		} else {
			// Reflex when face 1 bends towards the outer side of face 0: the inward direction of
			// face 1 at this edge has a positive component along face 0's normal.
			int k1 = 0;
			while (p.faceEdges[ef[1]][k1] != int(e))
				++k1;
			const Real bend = p.faceInward[ef[1]][k1].dot(p.faceNormals[ef[0]]);
			p.edgeKinds[e]  = bend > T::flatDihedral ? EdgeKind::Reflex : EdgeKind::Convex;
		}
	}
	if (p.closed) {
		Real vol6 = 0;
		for (std::size_t f = 0; f < faces.size(); ++f) {
			const auto& loop = faces[f];
			for (std::size_t k = 1; k + 1 < loop.size(); ++k)
				vol6 += vertices[loop[0]].dot(vertices[loop[k]].cross(vertices[loop[k + 1]]));
		}
		if (!(vol6 > 0)) fail("the closed mesh is oriented inwards (negative volume): reverse every face loop so normals point outwards");
	}

	// ---- incidence, feature spheres ----
	p.vertexEdges.assign(nv, {});
	p.vertexFaces.assign(nv, {});
	for (std::size_t e = 0; e < p.edges.size(); ++e) {
		p.vertexEdges[p.edges[e][0]].push_back(int(e));
		p.vertexEdges[p.edges[e][1]].push_back(int(e));
		const Vec3& a = vertices[p.edges[e][0]];
		const Vec3& b = vertices[p.edges[e][1]];
		p.featureCentre.push_back((a + b) / 2);
		p.featureRadius.push_back((b - a).norm() / 2);
	}
	for (std::size_t f = 0; f < faces.size(); ++f) {
		Vec3 c = Vec3::Zero();
		for (int v : faces[f]) {
			c += vertices[v];
			p.vertexFaces[v].push_back(int(f));
		}
		c /= Real(faces[f].size());
		Real r = 0;
		for (int v : faces[f])
			r = std::max(r, (vertices[v] - c).norm());
		p.featureCentre.push_back(c);
		p.featureRadius.push_back(r);
	}
	p.flatVertices.assign(nv, 0);
	for (int v = 0; v < nv; ++v) {
		p.flatVertices[v] = !p.vertexEdges[v].empty()
		        && std::all_of(p.vertexEdges[v].begin(), p.vertexEdges[v].end(), [&](int e) { return p.edgeKinds[e] == EdgeKind::Flat; });
		if (p.vertexEdges[v].empty()) p.isolatedVertices.push_back(v);
		p.boundingRadius = std::max(p.boundingRadius, vertices[v].norm());
	}
	p.vertices = std::move(vertices);
	p.faces    = std::move(faces);
	p.radius   = radius;
	static std::atomic<std::uint64_t> builds { 0 };
	p.serial = ++builds;
	return p;
}

} // namespace spheropoly
