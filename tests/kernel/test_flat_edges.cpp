// Flat edges (kernel/Polytope.hpp, EdgeKind::Flat): an edge between two coplanar faces is inside
// one planar face given in pieces, and makes no edge-edge terms (kernel/FeatureContacts.hpp). So a
// body resting on a square plate has the same contacts, force and potential whether the square is
// one quad, two triangles or a fan of six triangles around a centre vertex, in every contact set
// (were the diagonal an edge, a rice across the two triangles would have 3 contacts instead of 2,
// and 1.5 times the force).
#include <spheropoly/kernel/FeatureContacts.hpp>

#include "tools/Shapes.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

using namespace spheropoly;
using V3    = Eigen::Vector3d;
using Mat3  = Eigen::Matrix3d;
using Poly  = Polytope<double>;
using Faces = std::vector<std::vector<int>>;

namespace {

const double R = 0.05; // every spheroradius here

// The square [-1, 1]^2 at z = 0, normal +z: one quad, two triangles (the diagonal (0, 2) flat),
// and a fan of six triangles around the centre vertex 6 (two more rim vertices at (+-1, 0)).
Poly quadPlate(double s = 1) { return Poly::build({ { -s, -s, 0 }, { s, -s, 0 }, { s, s, 0 }, { -s, s, 0 } }, {}, { { 0, 1, 2, 3 } }, R * s); }
Poly twoTrianglePlate(double s = 1) { return Poly::build({ { -s, -s, 0 }, { s, -s, 0 }, { s, s, 0 }, { -s, s, 0 } }, {}, { { 0, 1, 2 }, { 0, 2, 3 } }, R * s); }
Poly fanPlate(double s = 1)
{
	return Poly::build(
	        { { -s, -s, 0 }, { s, -s, 0 }, { s, 0, 0 }, { s, s, 0 }, { -s, s, 0 }, { -s, 0, 0 }, { 0, 0, 0 } },
	        {},
	        { { 0, 1, 6 }, { 1, 2, 6 }, { 2, 3, 6 }, { 3, 4, 6 }, { 4, 5, 6 }, { 5, 0, 6 } },
	        R * s);
}

int countKind(const Poly& p, EdgeKind k)
{
	int n = 0;
	for (EdgeKind e : p.edgeKinds)
		n += e == k;
	return n;
}

Mat3 yaw(double angle) { return Eigen::AngleAxisd(angle, V3::UnitZ()).toRotationMatrix(); }

struct Resting {
	std::string name;
	Poly        body;
	V3          pos; // of the body in the plate's frame
	Mat3        rot;
};
// Bodies resting on the plate with an overlap of 0.01 (0.1 R_A + R_B), each across the two
// triangles' diagonal and the fan's spokes, none over the fan's centre vertex (see the disabled
// test below) or within reach of a flat edge with a vertex.
std::vector<Resting> restingBodies()
{
	const double d = 0.01, a = 0.8 / (2 * std::sqrt(2.0));
	return {
		{ "rice lying across", spheropoly_test::rice(1.0, R), V3(0.2, 0.2, 2 * R - d), Mat3::Identity() },     // crosses y = x and y = -x
		{ "cube resting", spheropoly_test::box(0.6, 0.6, 0.6, R), V3(0.5, 0.45, 0.3 + 2 * R - d), yaw(0.35) }, // its bottom edges cross y = x
		{ "tetra edge-down", spheropoly_test::tetra(0.8, R), V3(0.1, 0.3, a + 2 * R - d), yaw(0.17) },         // its lowest edge crosses y = x
	};
}

struct Outcome {
	std::size_t count;
	V3          force; // sum of weight * depth * normal (the force over k), from the plate to the body
	double      potential;
};
// The contacts of `body` posed (rot, pos) in the plate's frame; plateFirst false: the plate posed
// in the body's frame (the same contacts, seen from the other side: the force is turned back).
Outcome outcome(const Poly& plate, const Poly& body, const Mat3& rot, const V3& pos, ContactSet set, bool plateFirst = true)
{
	std::vector<FeatureContact<double>> out;
	const Mat3                          inv = rot.transpose();
	FeatureContactFinder<double>        f
	        = plateFirst ? FeatureContactFinder<double>(plate, body, rot, pos, set) : FeatureContactFinder<double>(body, plate, inv, -(inv * pos), set);
	f.find(out);
	V3 force = V3::Zero();
	for (const auto& c : out)
		force += c.weight * c.depth * c.normal;
	return { out.size(), plateFirst ? force : V3(-(rot * force)), f.potential() };
}

const ContactSet sets[]     = { ContactSet::Unique, ContactSet::Paper, ContactSet::Voronoi };
const char*      setNames[] = { "unique", "paper", "voronoi" };

} // namespace

// ---------------------------------------------------------------- classification
TEST(FlatEdges, EdgesBetweenCoplanarFacesAreFlat)
{
	const Poly quad = quadPlate(), two = twoTrianglePlate(), fan = fanPlate();
	EXPECT_EQ(countKind(quad, EdgeKind::Boundary), 4);
	EXPECT_EQ(countKind(quad, EdgeKind::Flat), 0);
	EXPECT_EQ(countKind(two, EdgeKind::Boundary), 4);
	EXPECT_EQ(countKind(two, EdgeKind::Flat), 1); // the diagonal
	EXPECT_EQ(countKind(fan, EdgeKind::Boundary), 6);
	EXPECT_EQ(countKind(fan, EdgeKind::Flat), 6); // the spokes
	EXPECT_TRUE(fan.vertexIsConvex(6));           // flat edges are not reflex
	// Scale-free: the same fan in micrometres.
	EXPECT_EQ(countKind(fanPlate(1e-6), EdgeKind::Flat), 6);
	// A closed mesh: a cube whose top face is two triangles, and the L-shaped prism (two convex
	// quads top and bottom): convex edges stay convex, the reflex one reflex, the splits are flat.
	const std::vector<V3> cube { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { 1, 0, 1 }, { 1, 1, 1 }, { 0, 1, 1 } };
	const Poly c = Poly::build(cube, {}, { { 0, 3, 2, 1 }, { 4, 5, 6 }, { 4, 6, 7 }, { 0, 1, 5, 4 }, { 1, 2, 6, 5 }, { 2, 3, 7, 6 }, { 3, 0, 4, 7 } }, R);
	EXPECT_EQ(countKind(c, EdgeKind::Flat), 1);
	EXPECT_EQ(countKind(c, EdgeKind::Convex), 12);
	const std::vector<V3> L { { 0, 0, 0 }, { 2, 0, 0 }, { 2, 1, 0 }, { 1, 1, 0 }, { 1, 2, 0 }, { 0, 2, 0 },
		                  { 0, 0, 1 }, { 2, 0, 1 }, { 2, 1, 1 }, { 1, 1, 1 }, { 1, 2, 1 }, { 0, 2, 1 } };
	const Poly            lp = Poly::build(
                L,
                {},
                { { 0, 3, 2, 1 },
	                     { 0, 5, 4, 3 },
	                     { 6, 7, 8, 9 },
	                     { 6, 9, 10, 11 },
	                     { 0, 1, 7, 6 },
	                     { 1, 2, 8, 7 },
	                     { 2, 3, 9, 8 },
	                     { 3, 4, 10, 9 },
	                     { 4, 5, 11, 10 },
	                     { 5, 0, 6, 11 } },
                R);
	EXPECT_EQ(countKind(lp, EdgeKind::Flat), 2); // the diagonals (0, 3) and (6, 9)
	EXPECT_EQ(countKind(lp, EdgeKind::Reflex), 1);
	EXPECT_EQ(countKind(lp, EdgeKind::Convex), 17);
}

TEST(FlatEdges, BentAndBackToBackFacesAreNotFlat)
{
	// Two triangles on the diagonal (0, 2) of the unit square, vertex 3 raised by h: the bend is
	// about h * sqrt(2) rad. Flat below Tolerances::coplanarRel (1e-5), reflex above it.
	const auto bent = [](double h) {
		return Poly::build({ { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, h } }, {}, { { 0, 1, 2 }, { 0, 2, 3 } }, R).edgeKinds;
	};
	const auto diagonal = [&](double h) {
		for (EdgeKind k : bent(h))
			if (k != EdgeKind::Boundary) return k;
		return EdgeKind::Boundary;
	};
	EXPECT_EQ(diagonal(0), EdgeKind::Flat);
	EXPECT_EQ(diagonal(1e-7), EdgeKind::Flat);
	EXPECT_EQ(diagonal(-1e-7), EdgeKind::Flat);
	EXPECT_EQ(diagonal(1e-4), EdgeKind::Reflex); // bends up, towards the outer side (+z)
	EXPECT_EQ(diagonal(-1e-4), EdgeKind::Convex);
	// Back to back (a knife edge: face 1 folded over face 0, normals opposite): convex.
	const Poly knife = Poly::build({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0.5, 0.2, 0 } }, {}, { { 0, 1, 2 }, { 0, 2, 3 } }, R);
	EXPECT_EQ(countKind(knife, EdgeKind::Flat), 0);
	EXPECT_EQ(countKind(knife, EdgeKind::Convex), 1);
}

// ---------------------------------------------------------------- contacts
TEST(FlatEdges, ContactsDoNotDependOnHowTheFaceIsSplit)
{
	const Poly plates[] = { quadPlate(), twoTrianglePlate(), fanPlate() };
	for (const Resting& b : restingBodies())
		for (int s = 0; s < 3; ++s)
			for (bool plateFirst : { true, false }) {
				SCOPED_TRACE(b.name + ", " + setNames[s] + (plateFirst ? ", plate first" : ", body first"));
				const Outcome one = outcome(plates[0], b.body, b.rot, b.pos, sets[s], plateFirst);
				ASSERT_GT(one.count, 0u);
				EXPECT_GT(one.force.z(), 0);
				for (int p = 1; p < 3; ++p) {
					SCOPED_TRACE(p == 1 ? "two triangles" : "fan of six");
					const Outcome split = outcome(plates[p], b.body, b.rot, b.pos, sets[s], plateFirst);
					EXPECT_EQ(split.count, one.count);
					EXPECT_LT((split.force - one.force).norm(), 1e-12 * one.force.norm());
					EXPECT_NEAR(split.potential, one.potential, 1e-12 * one.potential);
				}
			}
}

// The kept terms (CandidateCache::keepTerms) never hold a pair of a flat edge, and their replays
// give a fresh search's contacts, as a quad's, while the rice slides along the plate.
TEST(FlatEdges, KeptTermsHoldNoFlatEdgePair)
{
	const Poly quad = quadPlate(), fan = fanPlate(), rice = spheropoly_test::rice(1.0, R);
	for (int s = 0; s < 3; ++s) {
		SCOPED_TRACE(setNames[s]);
		CandidateCache<double> cache, workspace;
		cache.keepCandidates = false;
		cache.keepTerms      = true;
		cache.termMargin     = 0.02;
		for (int step = 0; step <= 10; ++step) {
			const V3                            pos(0.2 + 0.001 * step, 0.2, 2 * R - 0.01);
			std::vector<FeatureContact<double>> kept, full, one;
			FeatureContactFinder<double>(fan, rice, Mat3::Identity(), pos, sets[s], &cache, &workspace).find(kept);
			FeatureContactFinder<double>(fan, rice, Mat3::Identity(), pos, sets[s]).find(full);
			FeatureContactFinder<double>(quad, rice, Mat3::Identity(), pos, sets[s]).find(one);
			ASSERT_EQ(kept.size(), full.size()) << "step " << step;
			ASSERT_EQ(full.size(), one.size()) << "step " << step;
			for (std::size_t i = 0; i < full.size(); ++i)
				ASSERT_TRUE(kept[i].key == full[i].key && kept[i].depth == full[i].depth && kept[i].weight == full[i].weight)
				        << "step " << step;
		}
		EXPECT_GT(cache.termReuse, 0);
		ASSERT_GT(cache.terms.size(), 0u);
		for (const auto& t : cache.terms)
			EXPECT_FALSE(
			        t.family() == 2 && fan.edgeKinds[std::size_t(t.first())] == EdgeKind::Flat); // EdgeEdge: an edge of the fan (A), the rice's (B)
	}
}

// The vertex terms of flat features: (1) the fan's centre vertex (all its edges flat: inside the
// planar face) makes no term, so a cube's bottom face over it keeps its 4 contacts and a rice its
// 2; (2) a vertex within reach of a flat edge (closer than sqrt((R_A + R_B)^2 - height^2)) makes
// no term with the neighbouring face through that edge (the Paper set would count it: 1.5 times
// the force of a rice with one end over the diagonal; the Unique set would cancel it only to the
// blend of ContactTolerances::exclusionBlend, up to 0.4 % of the force). vertexFace keeps a term
// whose closest point is on a flat feature only as a tie, for the feature's first face.
TEST(FlatEdges, VertexTermsOfFlatFeatures)
{
	const Poly quad = quadPlate(), two = twoTrianglePlate(), fan = fanPlate();
	const Poly cube = spheropoly_test::box(0.6, 0.6, 0.6, R), rice = spheropoly_test::rice(1.0, R);
	for (int s = 0; s < 3; ++s) {
		SCOPED_TRACE(setNames[s]);
		// (1) over the fan's centre
		const V3   overCentre(0.1, -0.05, 0.3 + 2 * R - 0.01);
		const auto c1 = outcome(quad, cube, yaw(0.35), overCentre, sets[s]), c2 = outcome(fan, cube, yaw(0.35), overCentre, sets[s]);
		EXPECT_EQ(c2.count, c1.count);
		EXPECT_LT((c2.force - c1.force).norm(), 1e-12 * c1.force.norm());
		const V3   riceOverCentre(0.05, 0, 2 * R - 0.01);
		const auto r1 = outcome(quad, rice, yaw(0.5), riceOverCentre, sets[s]), r2 = outcome(fan, rice, yaw(0.5), riceOverCentre, sets[s]);
		EXPECT_EQ(r2.count, r1.count);
		EXPECT_LT((r2.force - r1.force).norm(), 1e-12 * r1.force.norm());
		// (2) a rice end sliding over the diagonal
		for (int k = 0; k <= 40; ++k) {
			const V3   pos(-0.22 + 0.001 * k, 0.3, 2 * R - 0.01); // the end at x = pos.x + 0.5 crosses y = x at x = 0.3
			const auto e1 = outcome(quad, rice, Mat3::Identity(), pos, sets[s]), e2 = outcome(two, rice, Mat3::Identity(), pos, sets[s]);
			EXPECT_EQ(e2.count, e1.count) << "x " << pos.x();
			EXPECT_LT((e2.force - e1.force).norm(), 1e-12 * e1.force.norm()) << "x " << pos.x();
		}
	}
}

// The same at random poses: a rice, a box and a tetrahedron in any orientation over the middle of
// the plate (its centre within 0.4 of the plate's, away from the rim), overlap 0 to 0.02: count,
// force and potential on the two splits equal the quad's. Without the vertex terms of flat
// features skipped (flat edges alone) 260 (Unique), 1291 (Paper) and 2 (Voronoi) of these
// 2 x 3000 comparisons differ (over 2 x 20000 poses: by up to 108 %, 785 % and 50 % of the force).
TEST(FlatEdges, RandomPosesOnSplitPlates)
{
	const Poly   plates[] = { quadPlate(), twoTrianglePlate(), fanPlate() };
	const Poly   bodies[] = { spheropoly_test::rice(0.6, R), spheropoly_test::box(0.4, 0.3, 0.2, R), spheropoly_test::tetra(0.5, R) };
	std::mt19937 rng(7);
	std::uniform_real_distribution<double> u(-1, 1);
	for (int s = 0; s < 3; ++s) {
		SCOPED_TRACE(setNames[s]);
		int differ = 0, touching = 0;
		for (int it = 0; it < 3000; ++it) {
			const Poly&        body = bodies[it % 3];
			Eigen::Quaterniond q(u(rng), u(rng), u(rng), u(rng));
			q.normalize();
			const Mat3 rot  = q.toRotationMatrix();
			double     zLow = 1e9;
			for (const V3& v : body.vertices)
				zLow = std::min(zLow, (rot * v).z());
			const V3      pos(0.4 * u(rng), 0.4 * u(rng), 2 * R - 0.01 * (1 + u(rng)) - zLow);
			const Outcome one = outcome(plates[0], body, rot, pos, sets[s]);
			touching += one.count > 0;
			for (int p = 1; p < 3; ++p) {
				const Outcome split = outcome(plates[p], body, rot, pos, sets[s]);
				differ += split.count != one.count || (split.force - one.force).norm() > 1e-9 * one.force.norm()
				        || std::abs(split.potential - one.potential) > 1e-9 * one.potential;
			}
		}
		EXPECT_GT(touching, 2500);
		EXPECT_EQ(differ, 0);
	}
}
