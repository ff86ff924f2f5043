// Randomised, seeded run of the distance queries and FeatureContactFinder on random and
// degenerate poses: coincident bodies, cores touching, vertices exactly on edges and faces,
// parallel edges, exact quarter turns, slivers, scales 1e-6..1e6. Every result must be finite,
// depth <= R1 + R2, normals unit, keys naming features that exist. The same file is the driver
// of the sanitizer build (doc/stress.md); FUZZ_SCALE (environment, e.g. 0.1) multiplies the case count.
#include <spheropoly/kernel/FeatureContacts.hpp>

#include "tools/Shapes.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>
#include <sstream>

using namespace spheropoly;
using V3   = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Poly = Polytope<double>;

namespace {

double scaleFactor()
{
	const char*  s = std::getenv("FUZZ_SCALE");
	const double k = s ? std::atof(s) : 1.0;
	return k > 0 ? k : 1.0;
}

using spheropoly_test::box;
using spheropoly_test::plate;
using spheropoly_test::point;
using spheropoly_test::rice;
using spheropoly_test::tetra;
using spheropoly_test::yermis;
// A sliver tetrahedron: one vertex barely above the opposite face.
Poly sliver(double e, double R, double h)
{
	return Poly::build({ { 0, 0, 0 }, { e, 0, 0 }, { 0, e, 0 }, { e / 3, e / 3, h * e } }, {}, { { 0, 2, 1 }, { 0, 1, 3 }, { 1, 2, 3 }, { 0, 3, 2 } }, R);
}

// Every shape at unit size; scaled copies are made per case.
std::vector<Poly> shapesAt(double s)
{
	return { point(0.3 * s),
		 rice(1.0 * s, 0.1 * s),
		 rice(1.0 * s, 1e-3 * s),
		 tetra(1.0 * s, 0.05 * s),
		 box(1.0 * s, 1.0 * s, 1.0 * s, 0.1 * s),
		 box(1.0 * s, 0.5 * s, 1e-3 * s, 0.01 * s),
		 plate(2.0 * s, 2.0 * s, 0.05 * s),
		 yermis(1.0 * s, 0.1 * s),
		 sliver(1.0 * s, 0.02 * s, 1e-6) };
}

Mat3 randomRotation(std::mt19937& rng)
{
	std::normal_distribution<double> g;
	Eigen::Quaterniond               q(g(rng), g(rng), g(rng), g(rng));
	q.normalize();
	return q.toRotationMatrix();
}
Mat3 quarterTurns(std::mt19937& rng)
{
	// An exact signed permutation matrix with determinant +1.
	int perm[3] = { 0, 1, 2 };
	std::shuffle(perm, perm + 3, rng);
	Mat3 M = Mat3::Zero();
	for (int i = 0; i < 3; ++i)
		M(i, perm[i]) = (rng() & 1) ? 1.0 : -1.0;
	if (M.determinant() < 0) M.row(0) *= -1;
	return M;
}

// A point of A's core: a vertex, a point on an edge, or a point inside a face.
V3 corePoint(const Poly& a, std::mt19937& rng, int mode)
{
	std::uniform_real_distribution<double> u(0, 1);
	if (mode == 1 && !a.edges.empty()) {
		const auto&  e = a.edges[rng() % a.edges.size()];
		const double t = (rng() % 3 == 0) ? 0.5 : u(rng);
		return a.vertices[e[0]] + t * (a.vertices[e[1]] - a.vertices[e[0]]);
	}
	if (mode == 2 && !a.faces.empty()) {
		const auto& f = a.faces[rng() % a.faces.size()];
		V3          c = V3::Zero();
		for (int i : f)
			c += a.vertices[i];
		return c / double(f.size());
	}
	return a.vertices[rng() % a.vertices.size()];
}

struct Stats {
	long cases = 0, contacts = 0, coreContacts = 0;
};

::testing::AssertionResult checkContacts(const Poly& A, const Poly& B, const std::vector<FeatureContact<double>>& cs)
{
	const double sumR  = A.radius + B.radius;
	auto         range = [](std::uint32_t id, const Poly& P) {
                const int i = FeatureId::index(id);
                switch (FeatureId::type(id)) {
                        case FeatureType::Vertex: return i >= 0 && i < int(P.vertices.size());
                        case FeatureType::Edge: return i >= 0 && i < int(P.edges.size());
                        case FeatureType::Face: return i >= 0 && i < int(P.faces.size());
                        default: return false;
                }
	};
	for (std::size_t k = 0; k < cs.size(); ++k) {
		const auto&        c = cs[k];
		std::ostringstream why;
		if (!c.pointA.allFinite() || !c.pointB.allFinite() || !c.normal.allFinite() || !std::isfinite(c.depth) || !std::isfinite(c.distance))
			why << "non-finite value";
		else if (!(c.depth > 0))
			why << "depth " << c.depth << " not > 0";
		else if (c.depth > sumR * (1 + 1e-12))
			why << "depth " << c.depth << " > R1+R2 " << sumR;
		else if (std::abs(c.normal.norm() - 1) > 1e-9)
			why << "normal not unit: |n| = " << c.normal.norm();
		else if (!range(c.key.a, A) || !range(c.key.b, B))
			why << "key out of range (" << c.key.a << ", " << c.key.b << ")";
		else if (!std::isfinite(c.weight) || c.weight == 0 || std::abs(c.weight) > 64)
			why << "weight " << c.weight << " not finite, zero, or beyond 64";
		else
			continue;
		return ::testing::AssertionFailure() << "contact " << k << " of " << cs.size() << ": " << why.str();
	}
	return ::testing::AssertionSuccess();
}

void runPair(const Poly& A, const Poly& B, const Mat3& R, const V3& t, Stats& st, const std::string& what)
{
	for (ContactSet set : { ContactSet::Unique, ContactSet::Paper, ContactSet::Voronoi }) {
		std::vector<FeatureContact<double>> cs;
		FeatureContactFinder<double>        finder(A, B, R, t, set);
		finder.find(cs);
		// The pair's potential (/ k/2): finite, >= 0, and 0 without contacts.
		EXPECT_TRUE(std::isfinite(finder.potential()) && finder.potential() >= 0 && (!cs.empty() || finder.potential() == 0))
		        << what << " potential " << finder.potential();
		++st.cases;
		st.contacts += long(cs.size());
		for (const auto& c : cs)
			st.coreContacts += c.coreContact;
		ASSERT_TRUE(checkContacts(A, B, cs)) << what << " set " << int(set) << " t = " << t.transpose() << "\nR =\n" << R;
	}
}

// A pose of B in A's frame of one of 7 kinds (random, coincident, touching cores, parallel
// features, near-identity rotation, at contact distance); returns the kind.
int randomPose(const Poly& A, const Poly& B, double s, std::mt19937& rng, Mat3& R, V3& t)
{
	std::uniform_real_distribution<double> u(-1, 1), u01(0, 1);
	const int                              kind  = int(rng() % 7);
	const double                           reach = A.boundingRadius + B.boundingRadius + A.radius + B.radius;
	switch (kind) {
		case 0: // random pose, near or overlapping
			R = randomRotation(rng);
			t = V3(u(rng), u(rng), u(rng)) * reach * 0.8;
			break;
		case 1: // coincident bodies, same or quarter-turned orientation
			R = (rng() & 1) ? Mat3(Mat3::Identity()) : quarterTurns(rng);
			t = V3::Zero();
			break;
		case 2: { // a vertex / edge point / face centre of B exactly on a core point of A
			R           = (rng() & 1) ? randomRotation(rng) : quarterTurns(rng);
			const V3 pa = corePoint(A, rng, int(rng() % 3));
			const V3 pb = corePoint(B, rng, int(rng() % 3));
			t           = pa - R * pb;
			break;
		}
		case 3: { // cores touching: B's point on A's point offset by a tiny gap along a random direction
			R = randomRotation(rng);
			V3 dir(u(rng), u(rng), u(rng));
			if (dir.norm() == 0) dir = V3::UnitZ();
			dir.normalize();
			const double gap = s * std::pow(10.0, -16 + 14 * u01(rng));
			t                = corePoint(A, rng, int(rng() % 3)) - R * corePoint(B, rng, int(rng() % 3)) + gap * dir;
			break;
		}
		case 4: // parallel edges and faces: axis-aligned, offsets along axes
			R = quarterTurns(rng);
			t = V3(std::round(4 * u(rng)) / 4, std::round(4 * u(rng)) / 4, std::round(4 * u(rng)) / 4) * s;
			break;
		case 5: { // a rotation that is a hair away from the identity
			const double eps = std::pow(10.0, -15 + 10 * u01(rng));
			R                = Eigen::AngleAxisd(eps, V3(u(rng), u(rng), u(rng)).normalized()).toRotationMatrix();
			t                = V3(u(rng), u(rng), u(rng)) * reach * 0.6;
			break;
		}
		default: { // at contact distance: depth near 0 or near R1+R2
			R = randomRotation(rng);
			V3 dir(u(rng), u(rng), u(rng));
			dir.normalize();
			t = dir * reach * u01(rng);
			break;
		}
	}
	return kind;
}

// fn(A, B, R, t, what) on `rounds` random pairs of shapes and poses (randomPose) at each scale;
// stops at a fatal failure.
template <class Fn> void forRandomPoses(std::mt19937& rng, std::initializer_list<double> scales, int rounds, Fn fn)
{
	for (double s : scales) {
		const std::vector<Poly> shapes = shapesAt(s);
		for (int round = 0; round < rounds; ++round) {
			const Poly&        A = shapes[rng() % shapes.size()];
			const Poly&        B = shapes[rng() % shapes.size()];
			Mat3               R;
			V3                 t;
			const int          kind = randomPose(A, B, s, rng, R, t);
			std::ostringstream what;
			what << "scale " << s << " round " << round << " kind " << kind;
			fn(A, B, R, t, what.str());
			if (::testing::Test::HasFatalFailure()) return;
		}
	}
}

} // namespace

TEST(Fuzz, FeatureContactsRandomAndDegeneratePoses)
{
	std::mt19937 rng(20261213);
	Stats        st;
	forRandomPoses(
	        rng,
	        { 1e-6, 1e-3, 1.0, 1e3, 1e6 },
	        int(400000 * scaleFactor()),
	        [&](const Poly& A, const Poly& B, const Mat3& R, const V3& t, const std::string& what) { runPair(A, B, R, t, st, what); });
	if (::testing::Test::HasFatalFailure()) return;
	RecordProperty("cases", int(st.cases));
	std::printf("fuzz contacts: %ld cases, %ld contacts, %ld core contacts\n", st.cases, st.contacts, st.coreContacts);
	EXPECT_GT(st.contacts, st.cases / 2);
	EXPECT_GT(st.coreContacts, 0);
}

// The culling (bounding spheres of features, the slab along the best separating axis, the
// support-gap rejection) and the reused workspace change no contact: on the poses of the fuzz
// test, the finder with culling gives bit-identical contacts to the one that tests every feature
// pair (infinite margin), with a fresh finder and with one workspace reused across all pairs
// (carrying a stale axis from the previous pair, as the Ig2's per-pair workspace does).
TEST(Fuzz, CullingChangesNoContact)
{
	std::mt19937           rng(8);
	long                   contacts = 0, rejected = 0;
	CandidateCache<double> work;
	work.keepCandidates = false;
	forRandomPoses(
	        rng, { 1e-3, 1.0, 1e3 }, int(60000 * scaleFactor()), [&](const Poly& A, const Poly& B, const Mat3& R, const V3& t, const std::string& what) {
		        for (ContactSet set : { ContactSet::Unique, ContactSet::Paper, ContactSet::Voronoi }) {
			        CandidateCache<double> all;
			        all.margin = std::numeric_limits<double>::infinity();
			        std::vector<FeatureContact<double>> culled, reused, every;
			        FeatureContactFinder<double>(A, B, R, t, set).find(culled);
			        const long before = work.rejected;
			        FeatureContactFinder<double>(A, B, R, t, set, &work).find(reused);
			        rejected += work.rejected - before;
			        FeatureContactFinder<double>(A, B, R, t, set, &all).find(every);
			        ASSERT_EQ(all.rejected, 0);
			        for (const auto* cs : { &culled, &reused }) {
				        ASSERT_EQ(cs->size(), every.size()) << what << " set " << int(set);
				        for (std::size_t k = 0; k < every.size(); ++k) {
					        const auto &c = (*cs)[k], &e = every[k];
					        ASSERT_TRUE(
					                c.key == e.key && c.depth == e.depth && c.distance == e.distance && c.pointA == e.pointA
					                && c.pointB == e.pointB && c.normal == e.normal && c.coreContact == e.coreContact)
					                << what << " set " << int(set) << " contact " << k;
				        }
			        }
			        contacts += long(every.size());
		        }
	        });
	std::printf("culling: %ld contacts compared, %ld calls rejected by the support gap\n", contacts, rejected);
	EXPECT_GT(contacts, 10000);
	EXPECT_GT(rejected, 1000); // the rejection is exercised
}

// The distance queries alone, on degenerate segments and polygons (points on lines, parallel
// and collinear segments, zero-length segments, huge and tiny coordinates).
TEST(Fuzz, DistanceQueriesDegenerate)
{
	std::mt19937                           rng(97);
	std::uniform_real_distribution<double> u(-1, 1);
	const int                              n       = int(3000000 * scaleFactor());
	const int                              loop[4] = { 0, 1, 2, 3 };
	for (int k = 0; k < n; ++k) {
		const double s    = std::pow(10.0, -6 + 12 * (u(rng) + 1) / 2);
		const V3     a0   = V3(u(rng), u(rng), u(rng)) * s;
		V3           a1   = a0 + V3(u(rng), u(rng), u(rng)) * s;
		const int    kind = k % 5;
		V3           b0 = V3(u(rng), u(rng), u(rng)) * s, b1 = b0 + V3(u(rng), u(rng), u(rng)) * s;
		if (kind == 0) { // collinear
			b0 = a0 + u(rng) * 2 * (a1 - a0);
			b1 = a0 + u(rng) * 2 * (a1 - a0);
		} else if (kind == 1) { // parallel, offset
			const V3 off = V3(u(rng), u(rng), u(rng)) * s * 1e-3;
			b0           = a0 + off + 0.5 * (a1 - a0);
			b1           = a1 + off + 2.0 * (a1 - a0);
		} else if (kind == 2) { // degenerate segment B
			b1 = b0;
		} else if (kind == 3) { // B's end exactly on A
			b0 = a0 + 0.5 * (a1 - a0);
		}
		const auto ss = distSegmentSegment<double>(a0, a1, b0, b1);
		ASSERT_TRUE(std::isfinite(ss.sqrDistance) && ss.closestA.allFinite() && ss.closestB.allFinite()) << k;
		ASSERT_TRUE(ss.s >= 0 && ss.s <= 1 && ss.t >= 0 && ss.t <= 1) << k << " s " << ss.s << " t " << ss.t;
		ASSERT_GE(ss.sqrDistance, 0) << k;
		// Never farther than the four end-to-end distances.
		const double ends = std::min({ (a0 - b0).squaredNorm(), (a0 - b1).squaredNorm(), (a1 - b0).squaredNorm(), (a1 - b1).squaredNorm() });
		ASSERT_LE(ss.sqrDistance, ends * (1 + 1e-9) + 1e-30 * s * s) << k;

		const auto ps = distPointSegment<double>(b0, a0, a1);
		ASSERT_TRUE(std::isfinite(ps.sqrDistance) && ps.closest.allFinite() && ps.t >= 0 && ps.t <= 1) << k;

		// A square of side s in a random plane; the point on it, on an edge, at a vertex, or off it.
		const Mat3 R     = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized().toRotationMatrix();
		const V3   sq[4] = { R * V3(0, 0, 0) * s, R * V3(s, 0, 0), R * V3(s, s, 0), R * V3(0, s, 0) };
		const V3   nrm   = R * V3::UnitZ();
		V3         p;
		switch (k % 4) {
			case 0: p = sq[1]; break;
			case 1: p = 0.5 * (sq[1] + sq[2]); break;
			case 2: p = 0.25 * (sq[0] + sq[1] + sq[2] + sq[3]) + nrm * u(rng) * s; break;
			default: p = R * V3(2 * u(rng), 2 * u(rng), u(rng)) * s; break;
		}
		const auto pp = distPointPolygon<double>(p, sq, loop, 4, nrm);
		ASSERT_TRUE(std::isfinite(pp.sqrDistance) && pp.closest.allFinite() && std::isfinite(pp.height)) << k;
		ASSERT_LE(pp.sqrDistance, (p - sq[0]).squaredNorm() * (1 + 1e-9) + 1e-28 * s * s) << k;
	}
}
