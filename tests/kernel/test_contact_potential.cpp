// The potential of a contact set, Phi = FeatureContactFinder::potential() (k = 2; the sum of
// delta^2 in the paper set), along moving poses:
//  * continuity: the count-once (Unique) and the paper sets have no jump; the Voronoi set does
//    (which is why it gains energy in elastic collisions, doc/contact-model.md);
//  * the terms' forces are its gradient: dPhi/ds = -sum_t 2 w_t delta_t n_t . v(X_B) for B
//    moving with velocity v and spin w, wherever Phi is smooth (the energy of a simulation is
//    conserved only if the force is the gradient of the potential it books).
#include <spheropoly/kernel/FeatureContacts.hpp>

#include "tools/Shapes.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

using namespace spheropoly;
using V3   = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Poly = Polytope<double>;

namespace {

using spheropoly_test::box;
using spheropoly_test::plate;
using spheropoly_test::point;
using spheropoly_test::rice;
using spheropoly_test::tetra;
using spheropoly_test::yermis;

std::vector<Poly> shapes()
{
	return { box(1, 1, 1, 0.1), tetra(1.2, 0.1), rice(1, 0.15), yermis(1, 0.1), plate(2, 2, 0.1), box(1, 0.5, 0.05, 0.05), point(0.3) };
}

// B's pose at s along a path: spun about A's origin by |spin| s around spin, moved by v s.
struct Path {
	Mat3 R0;
	V3   t0, v, spin;
	Mat3 rot(double s) const
	{
		const double a = spin.norm();
		return (a > 0 ? Mat3(Eigen::AngleAxisd(a * s, spin / a)) : Mat3(Mat3::Identity())) * R0;
	}
	V3 pos(double s) const { return t0 + v * s; }
};

std::vector<FeatureContact<double>> at(const Poly& A, const Poly& B, const Path& p, double s, ContactSet set)
{
	return featureContacts<double>(A, B, p.rot(s), p.pos(s), set);
}
double potentialAt(const Poly& A, const Poly& B, const Path& p, double s, ContactSet set)
{
	std::vector<FeatureContact<double>> cs;
	FeatureContactFinder<double>        f(A, B, p.rot(s), p.pos(s), set);
	f.find(cs);
	return f.potential();
}
// dPhi/ds from the terms: each term's depth shrinks at the rate n . (velocity of X_B).
double power(const std::vector<FeatureContact<double>>& cs, const Path& p, double s)
{
	double dphi = 0;
	for (const auto& c : cs) {
		const V3 vel = p.v + p.spin.cross(c.pointB - p.pos(s));
		dphi -= 2 * c.weight * c.depth * c.normal.dot(vel);
	}
	return dphi;
}
Path randomPath(const Poly& A, const Poly& B, std::mt19937& rng)
{
	std::normal_distribution<double>       g;
	std::uniform_real_distribution<double> u(-1, 1);
	Eigen::Quaterniond                     q(g(rng), g(rng), g(rng), g(rng));
	q.normalize();
	const double reach = A.boundingRadius + B.boundingRadius + A.radius + B.radius;
	Path         p;
	p.R0   = q.toRotationMatrix();
	p.t0   = 0.9 * reach * V3(u(rng), u(rng), u(rng)).normalized();
	p.v    = -p.t0 * (0.3 + 0.4 * (u(rng) + 1) / 2) + 0.3 * reach * V3(u(rng), u(rng), u(rng));
	p.spin = 1.5 * V3(u(rng), u(rng), u(rng));
	return p;
}

// Jumps of Phi along paths: an interval whose change exceeds 1e-3 of (R_A + R_B)^2 is bisected
// towards the larger change, 45 times; a continuous Phi shrinks below 1e-7 of it, a jump does
// not. (Phi = sum w delta^2 steps by the Unique set's exclusion slack, relative ~1e-8, where a
// term leaves: ContactTolerances::exclusionSlack.)
int countJumps(ContactSet set, int paths, unsigned seed)
{
	std::mt19937 rng(seed);
	const auto   sh    = shapes();
	int          jumps = 0;
	for (int k = 0; k < paths; ++k) {
		const Poly&  A     = sh[rng() % sh.size()];
		const Poly&  B     = sh[rng() % sh.size()];
		const Path   p     = randomPath(A, B, rng);
		const double scale = std::pow(A.radius + B.radius, 2);
		const int    n     = 200;
		double       prev  = potentialAt(A, B, p, 0, set);
		for (int i = 1; i <= n; ++i) {
			const double phi = potentialAt(A, B, p, double(i) / n, set);
			if (std::abs(phi - prev) > 1e-3 * scale) {
				double lo = double(i - 1) / n, hi = double(i) / n, plo = prev, phi_ = phi;
				for (int b = 0; b < 45; ++b) {
					const double mid = (lo + hi) / 2, pm = potentialAt(A, B, p, mid, set);
					if (std::abs(pm - plo) > std::abs(phi_ - pm)) {
						hi   = mid;
						phi_ = pm;
					} else {
						lo  = mid;
						plo = pm;
					}
				}
				if (std::abs(phi_ - plo) > 1e-7 * scale) {
					++jumps;
					if (std::getenv("SHOW_JUMPS")) {
						std::printf(
						        "jump %g (scale %g) shapes %zu %zu at s=%.17g\n",
						        phi_ - plo,
						        scale,
						        A.vertices.size(),
						        B.vertices.size(),
						        lo);
						for (double s2 : { lo, hi })
							for (const auto& c : at(A, B, p, s2, set))
								std::printf(
								        "  s=%.17g key %u:%d %u:%d w %g depth %.12g\n",
								        s2,
								        unsigned(FeatureId::type(c.key.a)),
								        FeatureId::index(c.key.a),
								        unsigned(FeatureId::type(c.key.b)),
								        FeatureId::index(c.key.b),
								        c.weight,
								        c.depth);
					}
				}
			}
			prev = phi;
		}
	}
	return jumps;
}

} // namespace

TEST(ContactPotential, UniqueAndPaperSetsHaveNoJump)
{
	EXPECT_EQ(countJumps(ContactSet::Unique, 300, 11), 0);
	EXPECT_EQ(countJumps(ContactSet::Paper, 300, 11), 0);
}

// The same paths find the Voronoi set's jumps: the test above can fail.
TEST(ContactPotential, VoronoiSetJumps) { EXPECT_GT(countJumps(ContactSet::Voronoi, 300, 11), 0); }

// The weighted forces are the gradient of the potential: central differences of Phi along a
// path against the terms' power, wherever the two one-sided differences agree (no kink).
TEST(ContactPotential, ForcesAreTheGradient)
{
	for (ContactSet set : { ContactSet::Unique, ContactSet::Paper }) {
		std::mt19937 rng(5);
		const auto   sh      = shapes();
		int          checked = 0;
		for (int k = 0; k < 400; ++k) {
			const Poly& A = sh[rng() % sh.size()];
			const Poly& B = sh[rng() % sh.size()];
			const Path  p = randomPath(A, B, rng);
			for (int i = 0; i < 20; ++i) {
				const double s = (i + 0.5) / 20, h = 1e-6;
				const auto   cs = at(A, B, p, s, set);
				if (cs.empty()) continue;
				const double f0 = potentialAt(A, B, p, s, set), fm = potentialAt(A, B, p, s - h, set), fp = potentialAt(A, B, p, s + h, set);
				const double left = (f0 - fm) / h, right = (fp - f0) / h, scale = std::abs(left) + std::abs(right) + 1e-3;
				if (std::abs(left - right) > 1e-3 * scale) continue; // a kink (a clamp or a fallback switching)
				EXPECT_NEAR(power(cs, p, s), (fp - fm) / (2 * h), 1e-4 * scale) << "set " << int(set) << " path " << k << " s " << s;
				++checked;
			}
		}
		EXPECT_GT(checked, 1000);
	}
}
