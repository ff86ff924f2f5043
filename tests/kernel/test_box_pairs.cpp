// BoxPairGrid (kernel/BoxPairs.hpp): its test is the distance of the boxes; the pairs it finds are
// exactly those of a nested loop with that test, in the same order, for boxes of every kind of
// layout; and it looks at far fewer than all pairs when the boxes are small and spread.
#include <spheropoly/kernel/BoxPairs.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <utility>
#include <vector>

using namespace spheropoly;
using V3 = Eigen::Vector3d;

namespace {

struct Boxes {
	std::vector<V3> lo, hi;
	void            add(const V3& l, const V3& h)
	{
		lo.push_back(l);
		hi.push_back(h);
	}
	int size() const { return int(lo.size()); }
};

// The nested loop with BoxPairGrid's test.
std::vector<std::pair<int, int>> everyPair(const Boxes& o, const Boxes& i, double pad)
{
	std::vector<std::pair<int, int>> out;
	for (int a = 0; a < o.size(); ++a)
		for (int b = 0; b < i.size(); ++b)
			if (BoxPairGrid<double>::near(o.lo[a], o.hi[a], i.lo[b], i.hi[b], pad)) out.emplace_back(a, b);
	return out;
}

std::vector<std::pair<int, int>> gridPairs(BoxPairGrid<double>& g, const Boxes& o, const Boxes& i, double pad)
{
	return g.pairs(
	        o.size(),
	        [&](int k, int d) { return o.lo[k][d]; },
	        [&](int k, int d) { return o.hi[k][d]; },
	        i.size(),
	        [&](int k, int d) { return i.lo[k][d]; },
	        [&](int k, int d) { return i.hi[k][d]; },
	        pad);
}

// n boxes: corner uniform in [c - s, c + s]^3 (per axis s), sizes uniform in [0, size] (0: points).
Boxes randomBoxes(std::mt19937& rng, int n, const V3& c, const V3& s, double size)
{
	std::uniform_real_distribution<double> u(-1, 1), w(0, 1);
	Boxes                                  b;
	for (int k = 0; k < n; ++k) {
		const V3 l = c + V3(s[0] * u(rng), s[1] * u(rng), s[2] * u(rng));
		b.add(l, l + size * V3(w(rng), w(rng), w(rng)));
	}
	return b;
}

} // namespace

// near(): the boxes' distance against pad, away from ties, computed here in another way (the
// closest points of the two boxes).
TEST(BoxPairs, NearIsTheBoxDistance)
{
	std::mt19937 rng(3);
	const Boxes  o = randomBoxes(rng, 300, V3::Zero(), V3(1, 1, 1), 0.3), i = randomBoxes(rng, 300, V3::Zero(), V3(1, 1, 1), 0.3);
	long         nearPairs = 0, farPairs = 0;
	for (int a = 0; a < o.size(); ++a)
		for (int b = 0; b < i.size(); ++b) {
			// closest point of box b to box a, per axis, then the distance between them
			V3 p, q;
			for (int d = 0; d < 3; ++d) {
				p[d] = std::min(std::max(i.lo[b][d], o.lo[a][d]), o.hi[a][d]);
				q[d] = std::min(std::max(p[d], i.lo[b][d]), i.hi[b][d]);
			}
			const double dist = (p - q).norm(), pad = 0.25;
			if (std::abs(dist - pad) < 1e-9) continue;
			EXPECT_EQ(BoxPairGrid<double>::near(o.lo[a], o.hi[a], i.lo[b], i.hi[b], pad), dist < pad) << a << " " << b << " distance " << dist;
			(dist < pad ? nearPairs : farPairs) += 1;
		}
	EXPECT_GT(nearPairs, 1000);
	EXPECT_GT(farPairs, 1000);
}

TEST(BoxPairs, SameAsEveryPair)
{
	std::mt19937 rng(5);
	struct Case {
		std::string name;
		Boxes       o, i;
		double      pad;
	};
	std::vector<Case> cases;
	// Two rough plates: thin tall boxes spread over a plane (the asperities of doc/benchmarks.md).
	cases.push_back({ "plates",
	                  randomBoxes(rng, 400, V3(0, 0, 0.1), V3(1.5, 1.5, 0.002), 0.03),
	                  randomBoxes(rng, 560, V3(0.6, 0, 0.05), V3(2.1, 1.5, 0.002), 0.03),
	                  0.1 });
	cases.push_back({ "points", randomBoxes(rng, 300, V3::Zero(), V3(1, 1, 1), 0), randomBoxes(rng, 300, V3::Zero(), V3(1, 1, 1), 0), 0.05 });
	cases.push_back({ "one cluster",
	                  randomBoxes(rng, 200, V3::Zero(), V3(1e-6, 1e-6, 1e-6), 1e-7),
	                  randomBoxes(rng, 200, V3::Zero(), V3(1e-6, 1e-6, 1e-6), 0),
	                  2e-7 });
	cases.push_back({ "far from the origin",
	                  randomBoxes(rng, 250, V3(1e6, -2e6, 3e5), V3(1, 1, 0), 0.1),
	                  randomBoxes(rng, 250, V3(1e6, -2e6, 3e5), V3(1, 1, 0), 0.1),
	                  0.02 });
	cases.push_back({ "disjoint", randomBoxes(rng, 100, V3::Zero(), V3(1, 1, 1), 0.1), randomBoxes(rng, 100, V3(5, 0, 0), V3(1, 1, 1), 0.1), 0.5 });
	cases.push_back({ "one inner", randomBoxes(rng, 500, V3::Zero(), V3(1, 1, 1), 0.05), randomBoxes(rng, 1, V3::Zero(), V3(0.2, 0.2, 0.2), 0.3), 0.01 });
	{ // a few huge boxes among small ones, in both lists (a face's box among edges)
		Case c {
			"huge among small", randomBoxes(rng, 300, V3::Zero(), V3(2, 2, 0.1), 0.05), randomBoxes(rng, 300, V3::Zero(), V3(2, 2, 0.1), 0.05), 0.05
		};
		c.o.add(V3(-2, -2, -0.1), V3(2, 2, 0.1));
		c.i.add(V3(-1, -3, 0), V3(0.5, 3, 0));
		cases.push_back(c);
	}
	{ // integer lattices: many pairs exactly at the pad (hi + pad == lo), the cell borders' worst case
		Case c { "ties at the pad", {}, {}, 1 };
		for (int x = 0; x < 12; ++x)
			for (int y = 0; y < 12; ++y) {
				c.o.add(V3(2 * x, 2 * y, 0), V3(2 * x, 2 * y + 1, 0));
				c.i.add(V3(2 * x + 1, 2 * y - 2, 0), V3(2 * x + 1, 2 * y - 1, 0));
			}
		cases.push_back(c);
	}
	BoxPairGrid<double> g; // one workspace for every case: reuse must not leak a case into the next
	long                total = 0;
	for (const Case& c : cases)
		for (bool swap : { false, true }) {
			const Boxes& o      = swap ? c.i : c.o;
			const Boxes& i      = swap ? c.o : c.i;
			const auto   expect = everyPair(o, i, c.pad);
			const auto   got    = gridPairs(g, o, i, c.pad);
			ASSERT_EQ(got, expect) << c.name << (swap ? " (swapped)" : "") << ": " << got.size() << " pairs found, " << expect.size()
			                       << " expected";
			total += long(expect.size());
			if (c.name == "disjoint") {
				EXPECT_TRUE(expect.empty());
			}
			if (c.name == "ties at the pad" || c.name == "one cluster") { // the boundary cases are there
				EXPECT_GT(expect.size(), 100u) << c.name;
			}
		}
	EXPECT_GT(total, 3000);
}

// The cost property: boxes small against their spread are looked at in few pairs, not all.
TEST(BoxPairs, LooksAtFewPairs)
{
	std::mt19937        rng(9);
	const Boxes         o = randomBoxes(rng, 2000, V3::Zero(), V3(3, 3, 0.01), 0.03), i = randomBoxes(rng, 2000, V3::Zero(), V3(3, 3, 0.01), 0.03);
	BoxPairGrid<double> g;
	const auto          got = gridPairs(g, o, i, 0.05);
	ASSERT_EQ(got, everyPair(o, i, 0.05));
	EXPECT_LT(g.looked(), 20 * long(got.size()) + 4000) << g.cells() << " cells";
	EXPECT_LT(g.looked(), 2000L * 2000 / 100);
	EXPECT_LE(g.cells(), 2 * 2000 + 8);
}
