// SpheroPoly.convexHull: the convex hull of a point cloud (CGAL's convex_hull_3 on exact
// predicates), with coplanar hull triangles merged into convex polygon faces, so that a box's
// hull has six quadrilateral faces rather than twelve triangles.
#include <pkg/spheropoly/SpheroPoly.hpp>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

#include <boost/python.hpp>

#include <map>
#include <numeric>

namespace yade {

namespace {
	using K    = CGAL::Exact_predicates_inexact_constructions_kernel;
	using Mesh = CGAL::Surface_mesh<K::Point_3>;
	int root(std::vector<int>& parent, int i)
	{
		while (parent[i] != i)
			i = parent[i] = parent[parent[i]];
		return i;
	}
}

boost::python::tuple SpheroPoly::pyConvexHull(const vector<Vector3r>& points)
{
	if (points.size() < 4) throw std::invalid_argument("SpheroPoly.convexHull: needs at least 4 points");
	std::vector<K::Point_3> pts;
	Vector3r                lo = points[0], hi = points[0];
	for (const Vector3r& p : points) {
		for (int c = 0; c < 3; ++c)
			if (!std::isfinite(double(p[c]))) throw std::invalid_argument("SpheroPoly.convexHull: a point has a non-finite coordinate");
		pts.emplace_back(double(p[0]), double(p[1]), double(p[2]));
		lo = lo.cwiseMin(p);
		hi = hi.cwiseMax(p);
	}
	const Real scale = (hi - lo).norm();
	Mesh       mesh;
	CGAL::convex_hull_3(pts.begin(), pts.end(), mesh);
	if (mesh.number_of_faces() < 4) throw std::invalid_argument("SpheroPoly.convexHull: the points are coplanar (the hull has no volume)");

	// Vertices and triangles of the hull.
	std::map<Mesh::Vertex_index, int> vid;
	vector<Vector3r>                  verts;
	for (auto v : mesh.vertices()) {
		const auto& p = mesh.point(v);
		vid[v]        = int(verts.size());
		verts.emplace_back(p.x(), p.y(), p.z());
	}
	std::vector<std::array<int, 3>> tris;
	std::vector<Vector3r>           normals;
	std::map<Mesh::Face_index, int> fid;
	for (auto f : mesh.faces()) {
		std::array<int, 3> t {};
		int                k = 0;
		for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
			t[k++] = vid[v];
		fid[f] = int(tris.size());
		tris.push_back(t);
		normals.push_back((verts[t[1]] - verts[t[0]]).cross(verts[t[2]] - verts[t[0]]).normalized());
	}
	// Merge neighbouring triangles that lie in one plane (normals equal within 1e-9 rad, and the
	// neighbour's far vertex within 1e-9 of the scale from the plane).
	std::vector<int> parent(tris.size());
	std::iota(parent.begin(), parent.end(), 0);
	for (auto h : mesh.halfedges()) {
		if (mesh.is_border(h) || mesh.is_border(mesh.opposite(h))) continue;
		const int a = fid[mesh.face(h)], b = fid[mesh.face(mesh.opposite(h))];
		if (normals[a].dot(normals[b]) < 1 - 1e-12) continue;
		bool coplanar = true;
		for (int v : tris[b])
			coplanar = coplanar && std::abs((verts[v] - verts[tris[a][0]]).dot(normals[a])) <= 1e-9 * scale;
		if (coplanar) parent[root(parent, a)] = root(parent, b);
	}
	std::map<int, std::vector<int>> groups;
	for (int t = 0; t < int(tris.size()); ++t)
		groups[root(parent, t)].push_back(t);
	boost::python::list faces;
	for (const auto& g : groups) {
		// The group is a convex polygon: order its distinct vertices by angle about its centre.
		std::vector<int> ids;
		for (int t : g.second)
			for (int v : tris[t])
				if (std::find(ids.begin(), ids.end(), v) == ids.end()) ids.push_back(v);
		const Vector3r n = normals[g.second[0]];
		Vector3r       c = Vector3r::Zero();
		for (int v : ids)
			c += verts[v];
		c /= Real(ids.size());
		const Vector3r e1 = (verts[ids[0]] - c).normalized();
		const Vector3r e2 = n.cross(e1);
		std::sort(ids.begin(), ids.end(), [&](int x, int y) {
			const Vector3r dx = verts[x] - c, dy = verts[y] - c;
			return std::atan2(dx.dot(e2), dx.dot(e1)) < std::atan2(dy.dot(e2), dy.dot(e1));
		});
		boost::python::list loop;
		for (int v : ids)
			loop.append(v);
		faces.append(loop);
	}
	boost::python::list vs;
	for (const auto& v : verts)
		vs.append(v);
	return boost::python::make_tuple(vs, faces);
}

} // namespace yade
