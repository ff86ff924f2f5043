// The view mesh (kernel/ViewMesh.hpp) against the exact dilated surface: every mesh point lies
// inside the body (never outside it), every point of the exact surface lies within the stated
// bound of the mesh, triangles face outward, and the cost stays as stated. Shapes: a cube, a
// tetrahedron, a plate (an open surface), a rice, a sphere, a yermis (free edges meeting at a
// vertex) and an L-shaped prism (a reflex edge, faces given in convex pieces).
#include <spheropoly/kernel/DistPointPolygon.hpp>
#include <spheropoly/kernel/DistPointSegment.hpp>
#include <spheropoly/kernel/ViewMesh.hpp>

#include "tools/Shapes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>

using namespace spheropoly;
using V3   = Eigen::Vector3d;
using Poly = Polytope<double>;

namespace {

// An L-shaped prism of height 1: the outline (0,0) (2,0) (2,1) (1,1) (1,2) (0,2), the bottom and
// top given as two convex quads each (a flat edge between them), a reflex edge at (1,1).
Poly lPrism(double R)
{
	std::vector<V3> v;
	const double    xy[6][2] = { { 0, 0 }, { 2, 0 }, { 2, 1 }, { 1, 1 }, { 1, 2 }, { 0, 2 } };
	for (double z : { 0.0, 1.0 })
		for (const auto& p : xy)
			v.push_back(V3(p[0], p[1], z));
	std::vector<std::vector<int>> f { { 3, 2, 1, 0 }, { 5, 4, 3, 0 }, { 6, 7, 8, 9 }, { 6, 9, 10, 11 } };
	for (int k = 0; k < 6; ++k)
		f.push_back({ k, (k + 1) % 6, (k + 1) % 6 + 6, k + 6 });
	return Poly::build(v, {}, f, R);
}

// Distance from p to the core (its edges, faces and isolated vertices).
double coreDistance(const Poly& P, const V3& p)
{
	double best = HUGE_VAL;
	for (int v : P.isolatedVertices)
		best = std::min(best, (p - P.vertices[std::size_t(v)]).norm());
	for (const auto& e : P.edges)
		best = std::min(best, std::sqrt(distPointSegment<double>(p, P.vertices[std::size_t(e[0])], P.vertices[std::size_t(e[1])]).sqrDistance));
	for (std::size_t f = 0; f < P.faces.size(); ++f)
		best = std::min(
		        best,
		        std::sqrt(distPointPolygon<double>(p, P.vertices.data(), P.faces[f].data(), int(P.faces[f].size()), P.faceNormals[f]).sqrDistance));
	return best;
}

// Distance from p to the nearest triangle of the mesh.
double meshDistance(const ViewMesh<double>& m, const V3& p)
{
	double    best    = HUGE_VAL;
	const int loop[3] = { 0, 1, 2 };
	for (const auto& t : m.triangles) {
		const V3 c[3] = { m.points[std::size_t(t[0])], m.points[std::size_t(t[1])], m.points[std::size_t(t[2])] };
		const V3 n    = (c[1] - c[0]).cross(c[2] - c[0]);
		if (n.norm() == 0) continue;
		best = std::min(best, std::sqrt(distPointPolygon<double>(p, c, loop, 3, n.normalized()).sqrDistance));
	}
	return best;
}

// Whether p is inside a closed core (its winding number: the faces' solid angle seen from p,
// Van Oosterom and Strackee's formula per fan triangle, over 4 pi).
bool insideSolid(const Poly& P, const V3& p)
{
	if (!P.closed) return false;
	double omega = 0;
	for (const auto& loop : P.faces)
		for (std::size_t k = 1; k + 1 < loop.size(); ++k) {
			const V3 a = P.vertices[std::size_t(loop[0])] - p, b = P.vertices[std::size_t(loop[k])] - p,
			         c      = P.vertices[std::size_t(loop[k + 1])] - p;
			const double la = a.norm(), lb = b.norm(), lc = c.norm();
			omega += 2 * std::atan2(a.dot(b.cross(c)), la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la);
		}
	return std::abs(omega) > 2 * M_PI;
}

// Random points of the exact surface: a random point q of a random feature, moved by R along a
// random direction (perpendicular to an edge, along a face's normal), kept when q is then the closest point of the core (the distance is R) and
// the point is not inside a closed core.
std::vector<V3> surfaceSamples(const Poly& P, int wanted, std::mt19937& rng)
{
	std::uniform_real_distribution<double> u01(0, 1);
	std::normal_distribution<double>       g;
	std::vector<V3>                        out;
	const double                           R = P.radius;
	for (int tries = 0; int(out.size()) < wanted && tries < 400 * wanted; ++tries) {
		V3        q;
		const int kinds = 1 + (P.edges.empty() ? 0 : 1) + (P.faces.empty() ? 0 : 1);
		const int kind  = int(u01(rng) * kinds);
		V3        dir(g(rng), g(rng), g(rng));
		dir.normalize();
		if (kind == 0) q = P.vertices[std::size_t(u01(rng) * double(P.vertices.size())) % P.vertices.size()];
		else if (kind == 1 && !P.edges.empty()) {
			const auto&  e = P.edges[std::size_t(u01(rng) * double(P.edges.size())) % P.edges.size()];
			const double t = u01(rng);
			q              = (1 - t) * P.vertices[std::size_t(e[0])] + t * P.vertices[std::size_t(e[1])];
			// perpendicular to the edge (else q is never the closest point)
			const V3 axis = (P.vertices[std::size_t(e[1])] - P.vertices[std::size_t(e[0])]).normalized();
			dir           = (dir - axis * axis.dot(dir)).normalized();
		} else {
			const std::size_t f    = std::size_t(u01(rng) * double(P.faces.size())) % P.faces.size();
			const auto&       loop = P.faces[f];
			// a random convex combination of the loop's corners, and straight off the face
			double wsum = 0;
			q           = V3::Zero();
			for (int k : loop) {
				const double w = u01(rng);
				q += w * P.vertices[std::size_t(k)];
				wsum += w;
			}
			q /= wsum;
			dir = (u01(rng) < 0.5 ? 1.0 : -1.0) * P.faceNormals[f];
		}
		const V3 p = q + R * dir;
		if (std::abs(coreDistance(P, p) - R) <= 1e-12 * (R + P.lengthScale) && !insideSolid(P, p)) out.push_back(p);
	}
	return out;
}

struct Case {
	std::string name;
	Poly        poly;
};

std::vector<Case> cases()
{
	using namespace spheropoly_test;
	return { { "cube", box(1, 1, 1, 0.1) }, { "tetra", tetra(1.2, 0.2) },    { "plate", plate(2, 1, 0.05) }, { "rice", rice(1.0, 0.2) },
		 { "sphere", point(0.5) },      { "yermis", yermis(1.2, 0.15) }, { "L-prism", lPrism(0.1) } };
}

} // namespace

TEST(ViewMesh, ExactSurfaceIsWithinTheStatedBoundOfTheMesh)
{
	std::mt19937 rng(7);
	for (const auto& c : cases())
		for (int segments : { 6, 12, 24 }) {
			const auto   m     = viewMesh(c.poly, segments);
			const double R     = c.poly.radius;
			const double bound = viewMeshErrorBound(R, segments);
			const double delta = 2 * M_PI / segments;
			double       worst = 0;
			const auto   ps    = surfaceSamples(c.poly, 400, rng);
			ASSERT_GE(ps.size(), 400u) << c.name;
			for (const V3& p : ps)
				worst = std::max(worst, meshDistance(m, p));
			EXPECT_LE(worst, bound) << c.name << " at " << segments << " segments";
			std::printf(
			        "%-8s %2d segments: %5zu triangles, worst distance %.3g R Delta^2 (bound %.3g)\n",
			        c.name.c_str(),
			        segments,
			        m.triangles.size(),
			        worst / (R * delta * delta),
			        bound / (R * delta * delta));
		}
}

TEST(ViewMesh, MeshIsInsideTheBodyAndFacesOutward)
{
	for (const auto& c : cases()) {
		const auto   m     = viewMesh(c.poly, 12);
		const double R     = c.poly.radius;
		const double slack = 1e-12 * (R + c.poly.lengthScale);
		ASSERT_FALSE(m.triangles.empty()) << c.name;
		ASSERT_EQ(m.points.size(), m.normals.size());
		for (std::size_t i = 0; i < m.points.size(); ++i) {
			EXPECT_NEAR(m.normals[i].norm(), 1.0, 1e-12) << c.name;
			EXPECT_LE(coreDistance(c.poly, m.points[i]), R + slack) << c.name << " point " << i;
		}
		for (const auto& t : m.triangles) {
			const V3 a = m.points[std::size_t(t[0])], b = m.points[std::size_t(t[1])], d = m.points[std::size_t(t[2])];
			const V3 centroid = (a + b + d) / 3;
			EXPECT_LE(coreDistance(c.poly, centroid), R + slack) << c.name;
			const V3 n = (b - a).cross(d - a);
			if (n.norm() <= 1e-14 * R * R) continue;
			const V3 ns = m.normals[std::size_t(t[0])] + m.normals[std::size_t(t[1])] + m.normals[std::size_t(t[2])];
			EXPECT_GT(n.dot(ns), 0) << c.name << ": a triangle faces inward";
		}
	}
}

TEST(ViewMesh, CostStaysAsStated)
{
	// The header states about 400 triangles for a cube at 12 segments.
	const auto cube = viewMesh(spheropoly_test::box(1, 1, 1, 0.1), 12);
	EXPECT_LE(cube.triangles.size(), 500u);
	EXPECT_GE(cube.triangles.size(), 350u);
	// A reflex edge, flat edges and the vertices inside a face given in pieces add no cylinder or
	// sphere: the L-prism has fewer triangles than 12 cube corners and 18 edges would need.
	const auto l = viewMesh(lPrism(0.1), 12);
	EXPECT_LT(l.triangles.size(), 12 * 40u + 18 * 12u);
	// Fewer segments than the minimum are raised to it.
	EXPECT_EQ(viewMesh(spheropoly_test::point(1), 1).triangles.size(), viewMesh(spheropoly_test::point(1), viewMeshMinSegments).triangles.size());
}
