// Feature contacts between spheropolytopes (kernel/FeatureContacts.hpp) and polytope validation
// (kernel/Polytope.hpp): contact counts of resting shapes, analytic probes at faces, edges and
// vertices, continuity across a convex edge, degenerate stacks, and capsule distances.
#include <spheropoly/kernel/FeatureContacts.hpp>

#include "tools/Shapes.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <random>
#include <thread>

using namespace spheropoly;
using V3    = Eigen::Vector3d;
using Mat3  = Eigen::Matrix3d;
using Poly  = Polytope<double>;
using Edges = std::vector<std::array<int, 2>>;
using Faces = std::vector<std::vector<int>>;

namespace {

using spheropoly_test::box;
using spheropoly_test::point;
using spheropoly_test::rice;
using spheropoly_test::tetra;
Poly plate(double size, double R) { return spheropoly_test::plate(size, size, R); }

std::vector<FeatureContact<double>> contacts(const Poly& A, const Poly& B, const Mat3& R, const V3& t, ContactSet s = ContactSet::Unique)
{
	return featureContacts<double>(A, B, R, t, s);
}
V3 totalForce(const std::vector<FeatureContact<double>>& cs)
{
	V3 f = V3::Zero();
	for (const auto& c : cs)
		f += c.weight * c.depth * c.normal;
	return f;
}
Mat3 rot(double angle, V3 axis) { return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix(); }

// A 6 x 6 plate with 300 asperities (free edges, 0.2 tall) and 100 small tetrahedra standing on it
// (for the vertex-face and edge-edge families), spheroradius 0.03.
Poly roughPlate(std::mt19937& rng)
{
	std::uniform_real_distribution<double> u(-1, 1);
	std::vector<V3>                        v { { -3, -3, 0 }, { 3, -3, 0 }, { 3, 3, 0 }, { -3, 3, 0 } };
	Edges                                  e;
	Faces                                  f { { 0, 1, 2, 3 } };
	for (int k = 0; k < 300; ++k) {
		const V3 base(2.8 * u(rng), 2.8 * u(rng), 0);
		v.push_back(base);
		v.push_back(base + V3(0.05 * u(rng), 0.05 * u(rng), 0.2));
		e.push_back({ int(v.size()) - 2, int(v.size()) - 1 });
	}
	for (int k = 0; k < 100; ++k) { // tetrahedra standing on the plate
		const V3  c(2.7 * u(rng), 2.7 * u(rng), 0.01);
		const int o = int(v.size());
		v.push_back(c + V3(0.1, 0, 0));
		v.push_back(c + V3(-0.05, 0.087, 0));
		v.push_back(c + V3(-0.05, -0.087, 0));
		v.push_back(c + V3(0, 0, 0.15));
		for (const auto& t : Faces { { o, o + 2, o + 1 }, { o, o + 1, o + 3 }, { o + 1, o + 2, o + 3 }, { o + 2, o, o + 3 } })
			f.push_back(t);
	}
	return Poly::build(v, e, f, 0.03);
}

} // namespace

// ---------------------------------------------------------------- polytope validation
TEST(Polytope, RejectsInvalidInputWithNamedErrors)
{
	auto expectError = [](auto fn, const std::string& words) {
		try {
			fn();
			FAIL() << "no error, expected: " << words;
		} catch (const std::invalid_argument& e) {
			EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
		}
	};
	const std::vector<V3> sq { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 } };
	expectError([&] { Poly::build(sq, {}, { { 0, 1, 5 } }, 0.1); }, "out of range");
	expectError([&] { Poly::build(sq, { { 0, 0 } }, {}, 0.1); }, "itself");
	expectError([&] { Poly::build({ { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0.1 }, { 0, 1, 0 } }, {}, { { 0, 1, 2, 3 } }, 0.1); }, "not planar");
	expectError([&] { Poly::build({ { 0, 0, 0 }, { 2, 0, 0 }, { 1, 0.3, 0 }, { 1, 2, 0 } }, {}, { { 0, 1, 2, 3 } }, 0.1); }, "not convex");
	expectError([&] { Poly::build(sq, {}, {}, 0.0); }, "radius");
	expectError([&] { Poly::build(sq, {}, {}, std::nan("")); }, "radius");
	expectError([&] { Poly::build({ { 0, 0, std::nan("") } }, {}, {}, 0.1); }, "non-finite");
	expectError([&] { Poly::build({ { 0, 0, 0 }, { 0, 0, 0 } }, { { 0, 1 } }, {}, 0.1); }, "zero length");
	expectError([&] { Poly::build(sq, {}, { { 0, 1, 2 }, { 0, 1, 3 } }, 0.1); }, "same direction");
	// A closed mesh oriented inwards.
	expectError(
	        [&] {
		        const double a = 1 / (2 * std::sqrt(2.0));
		        Poly::build(
		                { { a, a, a }, { a, -a, -a }, { -a, a, -a }, { -a, -a, a } }, {}, { { 0, 2, 1 }, { 0, 1, 3 }, { 0, 3, 2 }, { 1, 2, 3 } }, 0.1);
	        },
	        "inwards");
}

TEST(Polytope, TopologyOfStandardShapes)
{
	const Poly c = box(1, 1, 1, 0.1);
	EXPECT_EQ(c.edges.size(), 12u);
	EXPECT_TRUE(c.closed);
	for (auto k : c.edgeKinds)
		EXPECT_EQ(k, EdgeKind::Convex);
	const Poly p = plate(2, 0.1);
	EXPECT_FALSE(p.closed);
	for (auto k : p.edgeKinds)
		EXPECT_EQ(k, EdgeKind::Boundary);
	const Poly r = rice(1, 0.1);
	EXPECT_EQ(r.freeEdges.size(), 1u);
	EXPECT_EQ(point(0.3).isolatedVertices.size(), 1u);
	// Validation is scale-free: the same shape in micrometres validates identically.
	EXPECT_NO_THROW(box(1e-6, 2e-6, 3e-6, 1e-7));
	// A reflex edge: an L-shaped prism (non-convex mesh of convex faces).
	const std::vector<V3> L { { 0, 0, 0 }, { 2, 0, 0 }, { 2, 1, 0 }, { 1, 1, 0 }, { 1, 2, 0 }, { 0, 2, 0 },
		                  { 0, 0, 1 }, { 2, 0, 1 }, { 2, 1, 1 }, { 1, 1, 1 }, { 1, 2, 1 }, { 0, 2, 1 } };
	const Faces           lf { { 0, 3, 2, 1 }, { 0, 5, 4, 3 }, { 6, 7, 8, 9 },  { 6, 9, 10, 11 }, { 0, 1, 7, 6 },
                         { 1, 2, 8, 7 }, { 2, 3, 9, 8 }, { 3, 4, 10, 9 }, { 4, 5, 11, 10 }, { 5, 0, 6, 11 } };
	const Poly            lp     = Poly::build(L, {}, lf, 0.1);
	int                   reflex = 0;
	for (auto k : lp.edgeKinds)
		reflex += k == EdgeKind::Reflex;
	EXPECT_EQ(reflex, 1); // the inner vertical edge (3,9); the bottom/top diagonals (0,3),(6,9) are flat
}

// ---------------------------------------------------------------- resting counts
// A body resting on a large plate with a small overlap: the unique set's contact count is the
// number of core vertices touching (sphere 1, rice lying 2, tetra on a face 3, cube on a face 4),
// in any frame, and the overlap of each is the same.
TEST(Contacts, RestingCountsOnPlate)
{
	const double Rp = 0.05, d = 1e-3;
	const Poly   pl = plate(10, Rp);
	struct Case {
		Poly   body;
		double lowest; // core height of the lowest vertices below the body origin
		int    expected;
	};
	// Tetra resting on its face (1,3,2): rotate so that face normal points down.
	const Poly   t    = tetra(1.0, 0.1);
	const V3     nf   = t.faceNormals[3];
	const Mat3   Rt   = Eigen::Quaterniond::FromTwoVectors(nf, V3(0, 0, -1)).toRotationMatrix();
	const double tLow = -(Rt * t.vertices[1]).z();
	for (const Mat3& spin : { Mat3(Mat3::Identity()), rot(0.7, V3(0, 0, 1)) }) {
		const std::vector<Case> cs { { point(0.2), 0, 1 }, { rice(1.0, 0.1), 0, 2 }, { box(1, 1, 1, 0.1), 0.5, 4 } };
		for (const auto& c : cs) {
			const V3   pos(0.3, -0.2, c.lowest + c.body.radius + Rp - d);
			const auto r = contacts(pl, c.body, spin, pos);
			EXPECT_EQ(int(r.size()), c.expected);
			for (const auto& x : r) {
				EXPECT_NEAR(x.depth, d, 1e-12);
				EXPECT_NEAR(x.normal.z(), 1.0, 1e-12);
			}
			// The paper's sum counts more (vertex-face fallbacks and edge-edge duplicates) or the same.
			EXPECT_GE(int(contacts(pl, c.body, spin, pos, ContactSet::Paper).size()), c.expected);
		}
		const V3   pos(0.1, 0.2, tLow + 0.1 + Rp - d);
		const auto r = contacts(pl, t, spin * Rt, pos);
		EXPECT_EQ(r.size(), 3u);
		EXPECT_NEAR(totalForce(r).z(), 3 * d, 1e-9);
	}
}

// ---------------------------------------------------------------- probes
// A sphere probe at a face, an edge and a vertex of a rounded cube, at gaps above, at and below
// contact, in two frames: depth and normal analytic.
TEST(Contacts, SphereProbeAtFaceEdgeVertex)
{
	const double R = 0.1, r = 0.2;
	const Poly   cube    = box(1, 1, 1, R);
	const Poly   probe   = point(r);
	const V3     dirs[3] = { V3(0, 0, 1), V3(1, 0, 1).normalized(), V3(1, 1, 1).normalized() };
	const V3     feet[3] = { V3(0.1, -0.2, 0.5), V3(0.5, 0.3, 0.5), V3(0.5, 0.5, 0.5) };
	for (const Mat3& frame : { Mat3(Mat3::Identity()), rot(1.1, V3(1, 2, 3)) })
		for (int k = 0; k < 3; ++k)
			for (double gap : { 0.05, 0.0, -0.01, -0.05 }) {
				const V3 local = feet[k] + dirs[k] * (R + r + gap);
				// Probe posed in the cube's frame rotated by `frame` (the cube is A, at the origin).
				const auto cs = contacts(cube, probe, Mat3::Identity(), local);
				if (gap >= 0) {
					EXPECT_TRUE(cs.empty()) << "k=" << k << " gap=" << gap;
					continue;
				}
				ASSERT_EQ(cs.size(), 1u) << "k=" << k << " gap=" << gap;
				EXPECT_NEAR(cs[0].depth, -gap, 1e-12);
				EXPECT_LT((cs[0].normal - dirs[k]).norm(), 1e-12);
				// The same in a rotated frame: the probe is A, the cube B posed by `frame`.
				const auto cs2 = contacts(probe, cube, frame, -frame * local);
				ASSERT_EQ(cs2.size(), 1u);
				EXPECT_NEAR(cs2[0].depth, -gap, 1e-12);
				EXPECT_LT((cs2[0].normal + frame * dirs[k]).norm(), 1e-12);
			}
}

// ---------------------------------------------------------------- continuity
// A vertex slid across a convex edge from one face to the next: the total force (sum of depth x
// normal over contacts) changes continuously in the unique set; the paper's sum is continuous too
// but counts the vertex twice near the edge.
TEST(Contacts, VertexSlidingOverConvexEdgeIsContinuous)
{
	const double R = 0.1, r = 0.1, delta = 0.01;
	const Poly   cube  = box(1, 1, 1, R);
	const Poly   probe = point(r);
	// The largest change of the total force between neighbouring samples of n along the path.
	const auto slide = [&](int n, double eta) {
		V3     last     = V3::Zero();
		double maxJump  = 0;
		int    maxCount = 0;
		for (int i = 0; i < n; ++i) {
			// Angle around the edge x = 0.5, z = 0.5 from the top face (0) to the side face (pi/2),
			// with the probe beyond each face's plane on the far ends.
			const double s = -0.2 + 0.4 * i / (n - 1);
			V3           pos;
			const double h = R + r - delta;
			if (s < 0) pos = V3(0.5 + s, 0, 0.5 + h);
			else if (s > 0.2)
				pos = V3(0.5 + h, 0, 0.5 - (s - 0.2));
			else {
				const double a = (s / 0.2) * M_PI / 2;
				pos            = V3(0.5 + h * std::sin(a), 0, 0.5 + h * std::cos(a));
			}
			std::vector<FeatureContact<double>> cs;
			FeatureContactFinder<double>(cube, probe, Mat3::Identity(), pos, ContactSet::Unique).blend(eta).find(cs);
			const V3 f = totalForce(cs);
			// Exactly one contact of the full force, but where the face term hands over to the
			// edge term (the vertex over the face, within ~0.02 of the edge here) with a rounded
			// excess (ContactTolerances::exclusionBlend): there the force is lower by less than
			// eta / 4, and carried by the two terms.
			if (eta == 0 || s < -0.03 || s >= 0) {
				EXPECT_NEAR(f.norm(), delta, 1e-9) << "s=" << s;
				maxCount = std::max(maxCount, int(cs.size()));
			} else {
				EXPECT_LE(f.norm(), delta * (1 + 1e-9)) << "s=" << s;
				EXPECT_GE(f.norm(), delta * (1 - eta / 4)) << "s=" << s;
				EXPECT_LE(cs.size(), 2u) << "s=" << s;
			}
			if (i > 0) maxJump = std::max(maxJump, (f - last).norm());
			last = f;
		}
		EXPECT_EQ(maxCount, 1);
		return maxJump;
	};
	const int n = 4001;
	// Sharp: between samples the force direction turns by at most (pi/2)/(n/2): no jump beyond that.
	EXPECT_LT(slide(n, 0), delta * M_PI / (n - 1) * 1.5);
	// Rounded (the default): continuous, so the largest change halves with the sample spacing.
	const double coarse = slide(n, ContactTolerances::exclusionBlend), fine = slide(2 * n - 1, ContactTolerances::exclusionBlend);
	EXPECT_LT(fine, 0.6 * coarse);
	EXPECT_LT(coarse, 0.01 * delta);
}

// A cube resting exactly aligned on a cube of the same size, and slightly offset: the contact
// patch is represented by its 4 corners either way.
TEST(Contacts, AlignedFaceOnFaceStack)
{
	const double R = 0.1, d = 1e-3;
	const Poly   c = box(1, 1, 1, R);
	for (const V3& off : { V3(0, 0, 0), V3(1e-3, 0, 0), V3(1e-3, 2e-3, 0), V3(1e-12, 0, 0), V3(0.3, 0.2, 0) }) {
		const V3 pos(off.x(), off.y(), 1 + 2 * R - d);
		// Sharp: the 4 corners, exactly.
		std::vector<FeatureContact<double>> cs;
		FeatureContactFinder<double>(c, c, Mat3::Identity(), pos, ContactSet::Unique).blend(0).find(cs);
		EXPECT_EQ(cs.size(), 4u) << off.transpose();
		EXPECT_NEAR(totalForce(cs).z(), 4 * d, 1e-9) << off.transpose();
		// Rounded (the default): exact when aligned (coincident terms are no hand-over); offset by
		// about the depth, the corners' terms are near hand-overs and share the force, which
		// stays within exclusionBlend / 4 of the sharp one.
		const auto rounded = contacts(c, c, Mat3::Identity(), pos);
		if (off.norm() < 1e-9 || off.norm() > 0.1) {
			EXPECT_EQ(rounded.size(), 4u) << off.transpose();
			EXPECT_NEAR(totalForce(rounded).z(), 4 * d, 1e-9) << off.transpose();
		} else
			EXPECT_NEAR(totalForce(rounded).z(), 4 * d, 4 * d * ContactTolerances::exclusionBlend / 4) << off.transpose();
	}
}

// Two capsules: the single contact's depth is R1 + R2 minus the analytic segment distance.
TEST(Contacts, CapsuleCapsuleMatchesAnalyticDistance)
{
	std::mt19937                           rng(7);
	std::uniform_real_distribution<double> u(-1, 1);
	const Poly                             a = rice(1.0, 0.3), b = rice(0.8, 0.25);
	int                                    checked = 0, single = 0;
	for (int k = 0; k < 2000; ++k) {
		const Mat3                          R = rot(M_PI * u(rng), V3(u(rng), u(rng), u(rng)));
		const V3                            t(0.6 * u(rng), 0.6 * u(rng), 0.6 * u(rng));
		const auto                          paper = contacts(a, b, R, t, ContactSet::Paper);
		std::vector<FeatureContact<double>> unique;
		FeatureContactFinder<double>        finder(a, b, R, t, ContactSet::Unique);
		finder.find(unique);
		// Analytic: minimise |P(s) - Q(t)| over the unit square by dense sampling + refinement.
		const V3 p0 = a.vertices[0], p1 = a.vertices[1], q0 = R * b.vertices[0] + t, q1 = R * b.vertices[1] + t;
		double   best = 1e9;
		for (int i = 0; i <= 200; ++i)
			for (int j = 0; j <= 200; ++j)
				best = std::min(best, ((p0 + (p1 - p0) * (i / 200.0)) - (q0 + (q1 - q0) * (j / 200.0))).norm());
		const double depth = 0.55 - best;
		if (depth > 0.01) {
			// The paper set's single edge-edge term is the capsules' depth.
			ASSERT_EQ(paper.size(), 1u);
			EXPECT_NEAR(paper[0].depth, depth, 2e-3); // the sampled minimum is within ~grid/2 of the true one
			// The count-once set: never less than that one term (its potential is at least the
			// deepest pair's, less the rounding of hand-overs), and that very term when the ends
			// do not touch.
			EXPECT_GE(finder.potential(), paper[0].depth * paper[0].depth * (1 - ContactTolerances::exclusionBlend * 4 / 27 - 1e-8));
			if (unique.size() == 1) {
				EXPECT_EQ(unique[0].weight, 1.0);
				EXPECT_NEAR(unique[0].depth, paper[0].depth, 1e-12);
				++single;
			}
			++checked;
		} else if (depth < -0.01) {
			EXPECT_TRUE(paper.empty());
			EXPECT_TRUE(unique.empty());
		}
	}
	EXPECT_GT(checked, 200);
	EXPECT_GT(single, checked / 4);
}

// The candidate cache (Verlet-style) changes no contact: a cube tumbling over a rough plate gives
// bit-identical contacts with the cache and without it, and the cache is reused most steps.
TEST(Contacts, CandidateCacheChangesNothing)
{
	std::mt19937                           rng(3);
	std::uniform_real_distribution<double> u(-1, 1);
	// A rough plate: one face and 60 asperity edges sticking out of it.
	std::vector<V3> v { { -2, -2, 0 }, { 2, -2, 0 }, { 2, 2, 0 }, { -2, 2, 0 } };
	Edges           e;
	for (int k = 0; k < 60; ++k) {
		const V3 base(1.8 * u(rng), 1.8 * u(rng), 0);
		v.push_back(base);
		v.push_back(base + V3(0.05 * u(rng), 0.05 * u(rng), 0.2));
		e.push_back({ int(v.size()) - 2, int(v.size()) - 1 });
	}
	const Poly             rough = Poly::build(v, e, { { 0, 1, 2, 3 } }, 0.05);
	const Poly             c     = box(0.5, 0.5, 0.5, 0.05);
	CandidateCache<double> cache;
	cache.margin = 0.1;
	V3   pos(-1.5, -1.2, 0.45);
	Mat3 R     = Mat3::Identity();
	int  total = 0;
	for (int step = 0; step < 3000; ++step) {
		pos += V3(0.001, 0.0008, 0.0002 * std::sin(step * 0.01));
		R = rot(0.002, V3(1, 2, 0.5)) * R;
		std::vector<FeatureContact<double>> with, without;
		FeatureContactFinder<double>(rough, c, R, pos, ContactSet::Unique, &cache).find(with);
		FeatureContactFinder<double>(rough, c, R, pos, ContactSet::Unique).find(without);
		ASSERT_EQ(with.size(), without.size()) << step;
		for (std::size_t k = 0; k < with.size(); ++k) {
			EXPECT_EQ(with[k].key, without[k].key);
			EXPECT_EQ(with[k].depth, without[k].depth);
		}
		total += int(with.size());
	}
	EXPECT_GT(total, 100);                     // the cube did touch asperities
	EXPECT_GT(cache.reuse, 5 * cache.refresh); // and the candidates were mostly reused
}

// Large candidate lists are paired through a grid (FeatureContactFinder::forPairs, BoxPairGrid)
// instead of nested loops. Two rough plates (a face with 300 asperities each: free edges, and 100
// small tetrahedra for the vertex-face and edge-edge families) pressed into each other: the
// contacts equal, bit for bit and in order, those of the finder that tests every feature pair.
TEST(Contacts, GridMatchesEveryPair)
{
	std::mt19937                           rng(12);
	std::uniform_real_distribution<double> u(-1, 1);
	const Poly                             A = roughPlate(rng), B = roughPlate(rng);
	long                                   compared = 0;
	for (int pose = 0; pose < 12; ++pose) {
		const Mat3 R = rot(3.141592653589793, V3(1, 0, 0)) * rot(0.3 * u(rng), V3(0, 0, 1)); // B upside down, asperities facing A's
		const V3   t(0.5 * u(rng), 0.5 * u(rng), 0.3 + 0.05 * u(rng));
		for (ContactSet set : { ContactSet::Unique, ContactSet::Paper, ContactSet::Voronoi }) {
			CandidateCache<double> all;
			all.margin = std::numeric_limits<double>::infinity(); // no culling, no grid: every pair
			std::vector<FeatureContact<double>> swept, every;
			FeatureContactFinder<double>(A, B, R, t, set).find(swept);
			FeatureContactFinder<double>(A, B, R, t, set, &all).find(every);
			ASSERT_EQ(swept.size(), every.size()) << "pose " << pose << " set " << int(set);
			for (std::size_t k = 0; k < every.size(); ++k) {
				const auto &c = swept[k], &e = every[k];
				ASSERT_TRUE(c.key == e.key && c.depth == e.depth && c.pointA == e.pointA && c.pointB == e.pointB && c.normal == e.normal)
				        << "pose " << pose << " set " << int(set) << " contact " << k;
			}
			compared += long(every.size());
		}
	}
	EXPECT_GT(compared, 200); // the plates did touch, through many features
}

// With a kept cache the grid's pairs are reused while B moves by less than their margin
// (ContactTolerances::pairMargin): two rough plates sliding and turning against each other over
// 400 steps give, bit for bit and in order, the contacts of a finder without a cache, and the kept
// pairs were reused far more often than found anew.
TEST(Contacts, KeptPairsChangeNothing)
{
	std::mt19937           rng(21);
	const Poly             A = roughPlate(rng), B = roughPlate(rng);
	CandidateCache<double> cache;
	cache.margin = 0.06; // as Ig2 sets it: candidateMargin (1) x (R_A + R_B)
	Mat3 R       = rot(3.141592653589793, V3(1, 0, 0));
	V3   t(-0.3, 0.1, 0.29);
	long compared = 0;
	for (int step = 0; step < 400; ++step) {
		t += V3(0.0005, 0.0002, 0.0001 * std::sin(step * 0.05)); // about 0.001 per step, 0.015 per pair refresh
		R = rot(0.0001, V3(0.2, 0.1, 1)) * R;
		for (ContactSet set : { ContactSet::Unique, ContactSet::Paper }) {
			std::vector<FeatureContact<double>> reused, fresh;
			FeatureContactFinder<double>(A, B, R, t, set, &cache).find(reused);
			FeatureContactFinder<double>(A, B, R, t, set).find(fresh);
			ASSERT_EQ(reused.size(), fresh.size()) << "step " << step;
			for (std::size_t k = 0; k < fresh.size(); ++k) {
				const auto &c = reused[k], &e = fresh[k];
				ASSERT_TRUE(c.key == e.key && c.depth == e.depth && c.pointA == e.pointA && c.pointB == e.pointB && c.normal == e.normal)
				        << "step " << step << " contact " << k;
			}
			compared += long(fresh.size());
		}
	}
	EXPECT_GT(compared, 2000);                         // the plates touched all along
	EXPECT_GT(cache.pairReuse, 5 * cache.pairRefresh); // the kept pairs were mostly reused
	EXPECT_GT(cache.pairRefresh, 2 * cache.refresh);   // and found anew between candidate selections
}

// Kept terms (CandidateCache::keepTerms, ContactTolerances::termMargin): the pairs within reach +
// margin are kept and only they are evaluated while B moves less than the margin. Along paths that
// bring B in, roll it over A and take it away again, for convex and non-convex shapes, shapes
// without faces and every contact set, with the candidates kept or not, the contacts, their
// weights and the pair's potential equal, bit for bit and in order, those of a full search; and
// the kept terms were replayed far more often than searched. With the candidates kept at a
// margin (0.12) just above the terms' (0.1), the terms' slack is what the candidates have left
// (a slack that ignored it missed a floor-cube contact here).
TEST(Contacts, KeptTermsChangeNothing)
{
	std::mt19937 rng(8);
	const Poly   cube = box(1, 1, 1, 0.25), brick = box(1.4, 0.8, 0.5, 0.1), tet = tetra(1.2, 0.2), grain = rice(1.0, 0.2),
	           cross = spheropoly_test::yermis(1.2, 0.15), ball = point(0.4), floor = plate(6, 0.2), rough = roughPlate(rng);
	const struct {
		const Poly* a;
		const Poly* b;
	} pairs[]                       = { { &cube, &cube },   { &brick, &tet },  { &tet, &tet },   { &cube, &grain }, { &cross, &cross }, { &cross, &cube },
		                            { &grain, &grain }, { &floor, &cube }, { &ball, &cube }, { &ball, &ball },  { &floor, &tet },   { &rough, &cube } };
	long                   compared = 0, replays = 0, searches = 0;
	CandidateCache<double> workspace; // the buffers of the calls, shared by all pairs
	for (const auto& p : pairs)
		for (ContactSet set : { ContactSet::Unique, ContactSet::Paper, ContactSet::Voronoi })
			for (double candidateMargin : { 0.0, 1.0, 0.12 }) { // 0: candidates not kept
				const Poly &           A = *p.a, &B = *p.b;
				const double           reach = A.radius + B.radius;
				CandidateCache<double> cache;
				cache.keepCandidates = candidateMargin > 0;
				cache.margin         = (candidateMargin > 0 ? candidateMargin : 1.0) * reach;
				cache.keepTerms      = true;
				cache.termMargin     = ContactTolerances::termMargin * reach;
				// From above, down into contact, rolling across, and back up: a step of about 1 % of the reach.
				const double top = A.boundingRadius + B.boundingRadius + reach;
				Mat3         R   = rot(0.7, V3(1, 2, 3));
				for (int step = 0; step < 600; ++step) {
					const double s = step / 600.0;
					const V3     t(0.4 * std::sin(3 * s), 0.3 * s - 0.15, top * (1 - 0.9 * std::sin(3.141592653589793 * s)));
					R = rot(0.004, V3(std::cos(s), 1, 0.3)) * R;
					std::vector<FeatureContact<double>> kept, full;
					FeatureContactFinder<double>        k(A, B, R, t, set, &cache, &workspace),
					        f(A, B, R, t, set); // one workspace for every pair, as the Ig2 does
					k.find(kept);
					f.find(full);
					ASSERT_EQ(kept.size(), full.size())
					        << "pair " << &p - pairs << " set " << int(set) << " candidate margin " << candidateMargin << " step " << step;
					ASSERT_EQ(k.potential(), f.potential()) << "pair " << &p - pairs << " step " << step;
					for (std::size_t i = 0; i < full.size(); ++i) {
						const auto &c = kept[i], &e = full[i];
						ASSERT_TRUE(
						        c.key == e.key && c.depth == e.depth && c.weight == e.weight && c.pointA == e.pointA
						        && c.pointB == e.pointB && c.normal == e.normal)
						        << "pair " << &p - pairs << " set " << int(set) << " candidate margin " << candidateMargin << " step "
						        << step << " contact " << i;
					}
					compared += long(full.size());
				}
				replays += cache.termReuse;
				searches += cache.termRefresh;
			}
	EXPECT_GT(compared, 20000);       // the paths did make contacts
	EXPECT_GT(replays, 2 * searches); // and the kept terms were mostly replayed
	std::printf("kept terms: %ld contacts compared, %ld replays, %ld searches\n", compared, replays, searches);
}

// A replay evaluates a kept pair only if B's motion may have brought it into touch, counted from
// the last pose where it was evaluated (its gap found there) as well as from the pose where it was
// kept. A cube tilted by 0.04 rad rests with its lowest bottom edge 0.02 deep on another (terms
// kept within 0.05 of touch) and is lifted by 0.002 a step: its other bottom vertices, 0.02 out of
// touch at the kept pose, are evaluated once B has moved that far, and their gap found there then
// leaves them out for the rest of the lift. Counted from the kept pose alone (the pose-only
// rule), they would be evaluated at every replay from then on: the test counts what that rule
// evaluates from the kept gaps and B's displacement. The contacts equal a full search's throughout.
TEST(Contacts, ReplaysSkipPairsFoundOutOfTouch)
{
	const Poly             A = box(1, 1, 1, 0.25), B = box(1, 1, 1, 0.25);
	CandidateCache<double> cache, workspace;
	cache.keepCandidates = false;
	cache.keepTerms      = true;
	cache.termMargin     = 0.05;
	const double theta   = 0.04;
	const Mat3   R       = rot(theta, V3(0, 1, 0));
	const V3     t0(0.2, 0.1, 0.98 + 0.5 * (std::cos(theta) + std::sin(theta))); // lowest core vertex 0.48 above A's core
	long         poseOnly = 0, touched = 0;
	for (int step = 0; step <= 20; ++step) {
		const V3                            t = t0 + V3(0, 0, 0.002 * step);
		std::vector<FeatureContact<double>> kept, full;
		FeatureContactFinder<double>(A, B, R, t, ContactSet::Unique, &cache, &workspace).find(kept);
		FeatureContactFinder<double>(A, B, R, t, ContactSet::Unique).find(full);
		ASSERT_EQ(kept.size(), full.size()) << "step " << step;
		for (std::size_t i = 0; i < full.size(); ++i)
			ASSERT_TRUE(kept[i].key == full[i].key && kept[i].depth == full[i].depth && kept[i].weight == full[i].weight) << "step " << step;
		touched += long(full.size());
		if (step > 0)
			for (const auto& term : cache.terms)
				poseOnly += term.gap <= (t - t0).norm(); // the pose-only rule: kept gap against the motion since
	}
	ASSERT_GT(touched, 0);
	ASSERT_EQ(cache.termRefresh, 1); // one search, then replays only
	ASSERT_EQ(cache.termReuse, 20);
	EXPECT_GT(poseOnly, 60); // the pose-only rule evaluates the lifted vertices' pairs at every replay after step 10
	EXPECT_LT(cache.termEvaluations, poseOnly * 3 / 4) << "the pose-only rule: " << poseOnly;
	std::printf("replayed pairs evaluated: %ld (the pose-only rule: %ld), %zu kept\n", cache.termEvaluations, poseOnly, cache.terms.size());
}

// poseInFirst: a cube tilting on a plate 50 wide keeps its terms when posed in the plate's frame
// (its rotation counts with the cube's bounding radius, 0.87), and loses them at every other step
// the other way round (the plate's, 35: 1e-3 rad per step moves its rim by 0.035, against a margin
// of 0.05). Both give a fresh search's contacts, bit for bit.
TEST(Contacts, SmallBodyOnLargePlateKeepsItsTerms)
{
	const Poly A = plate(50, 0.25), B = box(1, 1, 1, 0.25), T = tetra(1, 0.25);
	ASSERT_TRUE(poseInFirst(A, B));
	ASSERT_FALSE(poseInFirst(B, A));
	ASSERT_TRUE(poseInFirst(B, T)); // alike in size: the one with more vertices
	ASSERT_FALSE(poseInFirst(T, B));
	ASSERT_TRUE(poseInFirst(B, B));
	long refreshes[2] = { 0, 0 }, touched = 0;
	for (int frame = 0; frame < 2; ++frame) {
		CandidateCache<double> cache, workspace;
		cache.keepCandidates = false;
		cache.keepTerms      = true;
		cache.termMargin     = 0.05; // 0.1 (R_A + R_B)
		for (int step = 0; step <= 20; ++step) {
			const double theta = 0.03 + 1e-3 * step; // a slow tilt about y, one edge on the plate
			const Mat3   R     = rot(theta, V3(0, 1, 0));
			const V3     t(3, -2, 0.5 * (std::cos(theta) + std::sin(theta)) + 0.45); // the low edge 0.05 into the plate's reach
			const Mat3   rotB   = frame == 0 ? R : Mat3(R.transpose());
			const V3     posB   = frame == 0 ? t : V3(-(R.transpose() * t));
			const Poly&  first  = frame == 0 ? A : B;
			const Poly&  second = frame == 0 ? B : A;
			std::vector<FeatureContact<double>> kept, full;
			FeatureContactFinder<double>(first, second, rotB, posB, ContactSet::Unique, &cache, &workspace).find(kept);
			FeatureContactFinder<double>(first, second, rotB, posB, ContactSet::Unique).find(full);
			ASSERT_EQ(kept.size(), full.size()) << "frame " << frame << " step " << step;
			for (std::size_t i = 0; i < full.size(); ++i)
				ASSERT_TRUE(kept[i].key == full[i].key && kept[i].depth == full[i].depth && kept[i].weight == full[i].weight)
				        << "frame " << frame << " step " << step;
			touched += long(full.size());
		}
		refreshes[frame] = cache.termRefresh;
	}
	ASSERT_GT(touched, 40); // two contacts (the edge's ends) at every step, in both frames
	EXPECT_LE(refreshes[0], 2) << "posed in the plate's frame";
	EXPECT_GE(refreshes[1], 8) << "posed in the cube's frame";
	std::printf("searches in 21 steps: %ld in the plate's frame, %ld in the cube's\n", refreshes[0], refreshes[1]);
}

// What a pair's cache keeps (candidates, kept terms, the exclusion lattice) belongs to the two
// polytopes it was made for, named by their serial (unique per build), not by their address: a
// shape rebuilt in the same storage (here the same std::optional, as a YADE shape's core can be
// rebuilt where the old one was freed) must be searched anew. A cube is replaced by a tetrahedron
// and by a rice grain at the same address, the pose unchanged; each is compared with a fresh search.
TEST(Contacts, CachesFollowTheShapeNotItsAddress)
{
	const Poly          floor = plate(6, 0.2);
	std::optional<Poly> slot;
	slot.emplace(box(1, 1, 1, 0.25));
	const Poly*            address = &*slot;
	CandidateCache<double> cache, workspace;
	cache.keepTerms  = true;
	cache.termMargin = 0.1 * 0.45;
	cache.margin     = 0.45;
	for (bool keepCandidates : { false, true }) {
		cache.keepCandidates = keepCandidates;
		const Mat3 R         = rot(0.3, V3(1, 1, 0));
		const V3   t(0.1, 0.05, 0.5);
		for (int shape = 0; shape < 3; ++shape) {
			if (shape == 1) slot.emplace(tetra(1.2, 0.25));
			if (shape == 2) slot.emplace(rice(1.0, 0.25));
			ASSERT_EQ(&*slot, address); // the same storage
			for (int call = 0; call < 3; ++call) {
				std::vector<FeatureContact<double>> kept, full;
				FeatureContactFinder<double>        k(floor, *slot, R, t, ContactSet::Unique, &cache, &workspace),
				        f(floor, *slot, R, t, ContactSet::Unique);
				k.find(kept);
				f.find(full);
				ASSERT_EQ(kept.size(), full.size()) << "shape " << shape << " call " << call;
				ASSERT_EQ(k.potential(), f.potential()) << "shape " << shape;
				for (std::size_t i = 0; i < full.size(); ++i)
					ASSERT_TRUE(kept[i].key == full[i].key && kept[i].depth == full[i].depth && kept[i].weight == full[i].weight)
					        << "shape " << shape << " contact " << i;
				ASSERT_GT(full.size(), 0u) << "shape " << shape;
			}
		}
		slot.emplace(box(1, 1, 1, 0.25));
	}
	EXPECT_GT(cache.termReuse, 0); // between rebuilds the kept terms were replayed
}

// The Ig2 calls the finder from YADE's OpenMP threads: each thread has its own workspace
// (thread_local), each interaction its own cache, and under the guided schedule an interaction is
// evaluated by a different thread, hence with a different workspace, from one step to the next.
// The contacts must not depend on that: 48 touching pairs (cubes, tetrahedra, cube on tetrahedron)
// moved along their own paths for 150 steps, once on one thread with one workspace, once on two
// threads whose halves of the pairs swap at every step (each pair alternates between the two
// workspaces); every contact and potential must be bit-identical. It fails when some buffer the
// result depends on is shared between calls of different threads (a race) or is carried in the
// workspace instead of the pair's cache.
TEST(Contacts, TwoThreadsSwappingPairsChangeNothing)
{
	const Poly                             cube = box(1, 1, 1, 0.25), tet = tetra(1, 0.25);
	const Poly*                            shapes[][2] = { { &cube, &cube }, { &tet, &tet }, { &cube, &tet } };
	const int                              nPairs = 48, nSteps = 150;
	std::mt19937                           rng(20);
	std::uniform_real_distribution<double> u(-1, 1);
	struct Pair {
		const Poly *           a, *b;
		Mat3                   r0;
		V3                     dir, spin;
		double                 phase;
		CandidateCache<double> cache;
	};
	std::vector<Pair> start;
	for (int i = 0; i < nPairs; ++i) {
		Pair         p { shapes[i % 3][0],
                         shapes[i % 3][1],
                         rot(3 * u(rng), V3(u(rng), u(rng), 1)),
                         V3(u(rng), u(rng), u(rng) + 2).normalized(),
                         V3(u(rng), 1, u(rng)),
                         3 * u(rng),
                         {} };
		const double reach     = p.a->radius + p.b->radius;
		p.cache.keepCandidates = false; // as the Ig2 for pairs below cacheMinFeatures
		p.cache.keepTerms      = true;
		p.cache.termMargin     = ContactTolerances::termMargin * reach;
		start.push_back(p);
	}
	// Pose of pair i at step s: B rocks and slides about a touching pose (centre distance chosen
	// inside the bounding reach, so most steps touch).
	const auto pose = [&](const Pair& p, int s, Mat3& R, V3& t) {
		const double th = 0.05 * s + p.phase;
		R               = rot(0.2 * std::sin(th), p.spin) * p.r0;
		t = (0.8 * (p.a->boundingRadius + p.b->boundingRadius) + 0.1 * std::cos(th)) * p.dir + 0.1 * std::sin(th) * p.dir.unitOrthogonal();
	};
	using Record        = std::vector<std::vector<FeatureContact<double>>>; // [pair * nSteps + step]
	using Sums          = std::vector<double>;
	const auto evaluate = [&](std::vector<Pair>& pairs, CandidateCache<double>& workspace, int s, int begin, int end, Record& rec, Sums& pot) {
		for (int i = begin; i < end; ++i) {
			Mat3 R;
			V3   t;
			pose(pairs[i], s, R, t);
			FeatureContactFinder<double> f(*pairs[i].a, *pairs[i].b, R, t, ContactSet::Unique, &pairs[i].cache, &workspace);
			f.find(rec[std::size_t(i) * nSteps + s]);
			pot[std::size_t(i) * nSteps + s] = f.potential();
		}
	};
	std::vector<Pair>      one = start, two = start;
	Record                 recOne(std::size_t(nPairs) * nSteps), recTwo(recOne.size());
	Sums                   potOne(recOne.size()), potTwo(recOne.size());
	CandidateCache<double> workspaceOne, workspaces[2];
	for (int s = 0; s < nSteps; ++s) {
		evaluate(one, workspaceOne, s, 0, nPairs, recOne, potOne);
		std::thread other([&, s] {
			const int half = (1 + s) % 2;
			evaluate(two, workspaces[1], s, half * nPairs / 2, (half + 1) * nPairs / 2, recTwo, potTwo);
		});
		const int   half = s % 2;
		evaluate(two, workspaces[0], s, half * nPairs / 2, (half + 1) * nPairs / 2, recTwo, potTwo);
		other.join();
	}
	long touching = 0, replays = 0;
	for (std::size_t k = 0; k < recOne.size(); ++k) {
		ASSERT_EQ(potOne[k], potTwo[k]) << "pair " << k / nSteps << " step " << k % nSteps;
		ASSERT_EQ(recOne[k].size(), recTwo[k].size()) << "pair " << k / nSteps << " step " << k % nSteps;
		for (std::size_t c = 0; c < recOne[k].size(); ++c) {
			const auto &x = recOne[k][c], &y = recTwo[k][c];
			ASSERT_TRUE(
			        x.key == y.key && x.depth == y.depth && x.weight == y.weight && x.pointA == y.pointA && x.pointB == y.pointB
			        && x.normal == y.normal)
			        << "pair " << k / nSteps << " step " << k % nSteps << " contact " << c;
		}
		touching += !recOne[k].empty();
	}
	for (const Pair& p : two)
		replays += p.cache.termReuse;
	EXPECT_GT(touching, long(recOne.size()) / 2); // the paths did touch
	EXPECT_GT(replays, long(recOne.size()) / 2);  // and the kept terms were replayed, from either workspace
	std::printf("two threads: %ld of %zu pair-steps touching, %ld replays\n", touching, recOne.size(), replays);
}
