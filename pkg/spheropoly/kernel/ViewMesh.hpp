// ViewMesh.hpp -- a triangle mesh that draws a spheropolytope P + B_R in a depth-buffered view.
//
// The dilated body is the union of its features' dilations: a ball at every vertex, a cylinder
// about every edge, a slab about every face. The mesh is the union of those pieces' tessellated
// surfaces, each piece cut to the part that can be on the body's surface (the rest is inside and
// dropped), and the depth buffer keeps the outermost one. Every triangle lies inside the body
// (its corners on a piece's exact surface, its interior a chord), so the picture never grows the
// body: it is inscribed.
//
//   * vertex v: the sphere of radius R, triangulated in rings about the centre of v's Voronoi cone
//     (the directions u with u . (w - v) <= 0 for every core neighbour w); a triangle is dropped
//     when one neighbour's half-space u . (w - v) > 0 holds at its three corners (then it holds on
//     the whole spherical triangle, whose every point is then within R of the edge v w: inside).
//     Vertices inside a planar face given in pieces (every edge flat) get none.
//   * edge e: the cylinder of radius R, cut into `segments` sectors; a sector is dropped when, for
//     one bordering face, both its sides point into the face (u . inward > 0). Reflex and flat
//     edges get none (their cylinders are inside the offset faces).
//   * face f: the face offset by R along its normal, as a fan (faces are convex); the opposite
//     side too when the core is not closed (a plate, an open surface).
//
// Error: with Delta = 2 pi / segments, every point of the exact surface lies within
// R (1 - cos Delta) (about R Delta^2 / 2) of the mesh; faces are exact. Held by
// tests/kernel/test_view_mesh.cpp (measured there: below R Delta^2 / 4).
// Cost: a cube at 12 segments is about 400 triangles (the corner patches dominate).
// Pure function of the core; no allocation beyond the result.
#pragma once

#include "Polytope.hpp"

#include <array>
#include <cmath>
#include <vector>

namespace spheropoly {

template <class Real> struct ViewMesh {
	using Vec3 = Eigen::Matrix<Real, 3, 1>;
	std::vector<Vec3>               points;
	std::vector<Vec3>               normals;   // the exact outward normal of the piece at each point
	std::vector<std::array<int, 3>> triangles; // counter-clockwise seen from outside
};

namespace viewmesh_detail {
	template <class Real> using V3 = Eigen::Matrix<Real, 3, 1>;

	// A unit vector perpendicular to the unit d, and the third axis of the right-handed frame.
	template <class Real> void frameAbout(const V3<Real>& d, V3<Real>& a, V3<Real>& b)
	{
		V3<Real> t = V3<Real>::Zero();
		int      k = 0;
		for (int i = 1; i < 3; ++i)
			if (std::abs(d[i]) < std::abs(d[k])) k = i;
		t[k] = 1;
		a    = (t - d * d.dot(t)).normalized();
		b    = d.cross(a);
	}

	// Whether one of the half-spaces u . d > 0 (d in `beyond`) holds every corner direction: then
	// it holds on the whole spherical triangle or arc between them, whose points are all closer
	// to the body than R (inside it), so the piece can be dropped.
	template <class Real, std::size_t N> bool insideOne(const std::vector<V3<Real>>& beyond, const std::array<const V3<Real>*, N>& corners)
	{
		for (const V3<Real>& d : beyond) {
			bool all = true;
			for (const V3<Real>* u : corners)
				all = all && u->dot(d) > 0;
			if (all) return true;
		}
		return false;
	}

	template <class Real> int addPoint(ViewMesh<Real>& m, const V3<Real>& p, const V3<Real>& n)
	{
		m.points.push_back(p);
		m.normals.push_back(n);
		return int(m.points.size()) - 1;
	}
} // namespace viewmesh_detail

// The smallest segment count the mesh accepts (fewer would leave a cylinder a flat ribbon).
constexpr int viewMeshMinSegments = 4;

// The stated distance bound of the exact surface to the mesh (see the top of this file).
template <class Real> Real viewMeshErrorBound(Real radius, int segments)
{
	const Real delta = Real(2 * M_PI) / Real(segments < viewMeshMinSegments ? viewMeshMinSegments : segments);
	return radius * (1 - std::cos(delta));
}

template <class Real> ViewMesh<Real> viewMesh(const Polytope<Real>& P, int segments)
{
	using V = viewmesh_detail::V3<Real>;
	ViewMesh<Real> m;
	if (segments < viewMeshMinSegments) segments = viewMeshMinSegments;
	const Real R     = P.radius;
	const Real delta = Real(2 * M_PI) / Real(segments);

	// ---- vertices: sphere patches ----
	for (int v = 0; v < int(P.vertices.size()); ++v) {
		if (!P.vertexEdges[v].empty() && P.vertexIsFlat(v)) continue;
		const V&       c0 = P.vertices[v];
		std::vector<V> away; // unit directions to the neighbours
		V              sum = V::Zero();
		for (int e : P.vertexEdges[v]) {
			const V d = (P.vertices[P.otherEnd(e, v)] - c0).normalized();
			away.push_back(d);
			sum += d;
		}
		// pole: the centre of the Voronoi cone, away from the neighbours (any direction for an
		// isolated vertex, one across the line for a vertex between two opposite neighbours)
		V pole(0, 0, 1);
		if (sum.norm() > Real(1e-6)) pole = -sum.normalized();
		else if (!away.empty()) {
			V b;
			viewmesh_detail::frameAbout<Real>(away[0], pole, b);
		}
		V a, b;
		viewmesh_detail::frameAbout<Real>(pole, a, b);
		const int rings = (segments + 1) / 2; // polar steps of pi / rings <= delta
		// grid of directions: ring i in 0..rings (0 the pole, rings the antipode), slice j
		std::vector<V> dir;
		dir.reserve(std::size_t((rings + 1) * segments));
		for (int i = 0; i <= rings; ++i) {
			const Real th = Real(M_PI) * Real(i) / Real(rings);
			for (int j = 0; j < segments; ++j) {
				const Real ph = delta * Real(j);
				dir.push_back(std::cos(th) * pole + std::sin(th) * (std::cos(ph) * a + std::sin(ph) * b));
			}
		}
		std::vector<int> index(dir.size(), -1);
		auto             at = [&](int i, int j) {
                        const std::size_t k = std::size_t(i * segments + (j % segments));
                        if (index[k] < 0) index[k] = viewmesh_detail::addPoint(m, V(c0 + R * dir[k]), dir[k]);
                        return index[k];
		};
		auto tri = [&](int i0, int j0, int i1, int j1, int i2, int j2) {
			const V& x = dir[std::size_t(i0 * segments + j0 % segments)];
			const V& y = dir[std::size_t(i1 * segments + j1 % segments)];
			const V& z = dir[std::size_t(i2 * segments + j2 % segments)];
			if (viewmesh_detail::insideOne<Real, 3>(away, { &x, &y, &z })) return;
			m.triangles.push_back({ at(i0, j0), at(i1, j1), at(i2, j2) });
		};
		for (int i = 0; i < rings; ++i)
			for (int j = 0; j < segments; ++j) {
				// quad (i, j) (i, j+1) (i+1, j+1) (i+1, j), outward counter-clockwise: the frame
				// (a, b, pole) is right-handed, so increasing phi turns counter-clockwise about pole
				// (the band next to the pole and the one next to the antipode are fans)
				if (i > 0) tri(i, j, i + 1, j, i, j + 1);
				if (i + 1 < rings) tri(i, j + 1, i + 1, j, i + 1, j + 1);
			}
	}

	// ---- edges: cylinder sectors ----
	for (int e = 0; e < int(P.edges.size()); ++e) {
		const EdgeKind kind = P.edgeKinds[e];
		if (kind == EdgeKind::Reflex || kind == EdgeKind::Flat) continue;
		const V& p0 = P.vertices[P.edges[e][0]];
		const V& p1 = P.vertices[P.edges[e][1]];
		const V  t  = (p1 - p0).normalized();
		V        a, b;
		viewmesh_detail::frameAbout<Real>(t, a, b);
		std::vector<V> inward; // into each bordering face, perpendicular to the edge
		for (int f : P.edgeFaces[e])
			if (f >= 0) {
				const std::vector<int>& fe = P.faceEdges[f];
				for (std::size_t k = 0; k < fe.size(); ++k)
					if (fe[k] == e) inward.push_back(P.faceInward[f][k]);
			}
		std::vector<V> dir(static_cast<std::size_t>(segments));
		for (int j = 0; j < segments; ++j)
			dir[std::size_t(j)] = std::cos(delta * Real(j)) * a + std::sin(delta * Real(j)) * b;
		std::vector<std::array<int, 2>> index(std::size_t(segments), { -1, -1 });
		auto                            at = [&](int j, int end) {
                        auto& slot = index[std::size_t(j % segments)][std::size_t(end)];
                        if (slot < 0)
                                slot = viewmesh_detail::addPoint(m, V((end ? p1 : p0) + R * dir[std::size_t(j % segments)]), dir[std::size_t(j % segments)]);
                        return slot;
		};
		for (int j = 0; j < segments; ++j) {
			const V& x = dir[std::size_t(j)];
			const V& y = dir[std::size_t((j + 1) % segments)];
			if (viewmesh_detail::insideOne<Real, 2>(inward, { &x, &y })) continue;
			// (a, b, t) right-handed: counter-clockwise about t seen from outside the cylinder
			m.triangles.push_back({ at(j, 0), at(j + 1, 0), at(j + 1, 1) });
			m.triangles.push_back({ at(j, 0), at(j + 1, 1), at(j, 1) });
		}
	}

	// ---- faces: offset polygons ----
	for (int f = 0; f < int(P.faces.size()); ++f) {
		const std::vector<int>& loop = P.faces[f];
		const V&                n    = P.faceNormals[f];
		for (int side = 0; side < (P.closed ? 1 : 2); ++side) {
			const V          ns = side ? V(-n) : n;
			std::vector<int> ids;
			for (int k : loop)
				ids.push_back(viewmesh_detail::addPoint(m, V(P.vertices[std::size_t(k)] + R * ns), ns));
			for (std::size_t k = 1; k + 1 < ids.size(); ++k) {
				if (side == 0) m.triangles.push_back({ ids[0], ids[k], ids[k + 1] });
				else
					m.triangles.push_back({ ids[0], ids[k + 1], ids[k] });
			}
		}
	}
	return m;
}

} // namespace spheropoly
