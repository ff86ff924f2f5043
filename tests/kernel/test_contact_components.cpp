// Physical contacts of the default set (FeatureContact::component): the terms the inclusion-
// exclusion links are one contact, whose net elastic force carries its Coulomb limit. Checked on
// random cube-on-cube and corner-over-edge poses (where negative weights appear), on resting
// poses whose contacts are known, and on the labels themselves.
#include <spheropoly/kernel/FeatureContacts.hpp>

#include "tools/Shapes.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <map>
#include <random>

using namespace spheropoly;
using V3   = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Poly = Polytope<double>;

namespace {

Mat3 randomRotation(std::mt19937& rng)
{
	std::normal_distribution<double> g;
	return Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized().toRotationMatrix();
}

struct Contact {
	V3     elastic  = V3::Zero(); // sum of w delta n over its terms
	double positive = 0;          // sum of w delta over its terms of positive weight
	V3     push     = V3::Zero(); // sum of w delta n over its terms of positive weight
	int    terms = 0, negative = 0;
};

std::map<int, Contact> physicalContacts(const std::vector<FeatureContact<double>>& cs)
{
	std::map<int, Contact> m;
	for (const auto& c : cs) {
		Contact& p = m[c.component];
		p.elastic += c.weight * c.depth * c.normal;
		if (c.weight > 0) {
			p.positive += c.weight * c.depth;
			p.push += c.weight * c.depth * c.normal;
		} else
			++p.negative;
		++p.terms;
	}
	return m;
}

} // namespace

TEST(ContactComponents, LabelsRunInOrderOfFirstTerm)
{
	std::mt19937                           rng(3);
	const Poly                             A = spheropoly_test::box(1, 1, 1, 0.1), B = spheropoly_test::box(1, 1, 1, 0.1);
	std::uniform_real_distribution<double> U(-1, 1);
	int                                    seen = 0;
	for (int k = 0; k < 3000; ++k) {
		const Mat3 R   = randomRotation(rng);
		const V3   dir = V3(U(rng), U(rng), U(rng)).normalized();
		// Just touching along dir: scan outwards until the cores are apart by about R1 + R2.
		const auto cs   = featureContacts<double>(A, B, R, dir * (0.9 + 0.9 * (U(rng) + 1) / 2));
		int        next = 0;
		for (const auto& c : cs) {
			ASSERT_LE(c.component, next) << k;
			if (c.component == next) ++next;
		}
		seen += !cs.empty();
	}
	EXPECT_GT(seen, 300);
}

TEST(ContactComponents, EveryNegativeTermBelongsToAContactThatPushes)
{
	// 10 000 random cube-on-cube poses touching with overlaps up to 0.15 (R1 + R2), cores apart.
	std::mt19937                           rng(11);
	std::uniform_real_distribution<double> U(0, 1);
	const double                           R = 0.1;
	const Poly                             A = spheropoly_test::box(1, 1, 1, R), B = spheropoly_test::box(1, 1, 1, R);
	int                                    poses = 0, withNegative = 0, multiTerm = 0;
	double worstTermSumRatio = 0; // sum over w > 0 of w delta / |sum w delta n|, per pair (a Coulomb limit on the terms' summed loads)
	double worstContactRatio = 0; // the same per physical contact
	int    pullingContacts = 0, contacts = 0;
	for (int k = 0; k < 10000; ++k) {
		const Mat3 Rb  = randomRotation(rng);
		const V3   dir = V3(U(rng) - 0.5, U(rng) - 0.5, U(rng) - 0.5).normalized();
		// Bisect the distance along dir at which the cores are R1 + R2 - depth apart.
		const double depth = 0.15 * 2 * R * U(rng);
		double       lo = 0, hi = 4;
		for (int i = 0; i < 40; ++i) {
			const double mid  = 0.5 * (lo + hi);
			const auto   cs   = featureContacts<double>(A, B, Rb, dir * mid);
			double       dmax = 0;
			for (const auto& c : cs)
				dmax = std::max(dmax, c.depth);
			(dmax > depth ? lo : hi) = mid;
		}
		const auto cs = featureContacts<double>(A, B, Rb, dir * hi);
		if (cs.empty()) continue;
		bool   coreTouch = false, negative = false;
		V3     total = V3::Zero();
		double pos   = 0;
		for (const auto& c : cs) {
			coreTouch = coreTouch || c.coreContact;
			negative  = negative || c.weight < 0;
			total += c.weight * c.depth * c.normal;
			if (c.weight > 0) pos += c.weight * c.depth;
		}
		if (coreTouch) continue;
		++poses;
		withNegative += negative;
		if (total.norm() > 0) worstTermSumRatio = std::max(worstTermSumRatio, pos / total.norm());
		for (const auto& [label, p] : physicalContacts(cs)) {
			++contacts;
			multiTerm += p.terms > 1;
			// A negative term is never a contact of its own: it corrects the terms it is shared by.
			EXPECT_LT(p.negative, p.terms) << k;
			if (p.elastic.norm() > 0) worstContactRatio = std::max(worstContactRatio, p.positive / p.elastic.norm());
			pullingContacts += !(p.elastic.dot(p.push) > 0); // the net elastic force pushes along the positive terms' normals
		}
	}
	std::printf(
	        "poses %d, with negative weights %d (%.1f %%), physical contacts %d (%d of several terms), pulling %d;\n"
	        "largest sum_{w>0} w delta / |sum w delta n|: per pair %.2f, per physical contact %.3f\n",
	        poses,
	        withNegative,
	        100.0 * withNegative / poses,
	        contacts,
	        multiTerm,
	        pullingContacts,
	        worstTermSumRatio,
	        worstContactRatio);
	EXPECT_GT(poses, 7500);
	EXPECT_GT(withNegative, poses / 100); // the generator reaches poses with negative weights
	EXPECT_EQ(pullingContacts, 0);
}

TEST(ContactComponents, RestingContactsAreSeparate)
{
	// A cube face down on a plate: four corners, four contacts of one term each; a cube on a cube
	// offset diagonally: four contacts; a rice lying: two.
	const Poly plate = spheropoly_test::plate(10, 10, 0.05);
	const Poly cube  = spheropoly_test::box(1, 1, 1, 0.1);
	const auto count = [](const std::vector<FeatureContact<double>>& cs) { return int(physicalContacts(cs).size()); };
	EXPECT_EQ(count(featureContacts<double>(plate, cube, Mat3::Identity(), V3(0, 0, 0.5 + 0.15 - 0.01))), 4);
	EXPECT_EQ(count(featureContacts<double>(cube, cube, Mat3::Identity(), V3(0.3, 0.2, 1.2 - 0.01))), 4);
	const Poly rice = spheropoly_test::rice(1.0, 0.1);
	EXPECT_EQ(count(featureContacts<double>(plate, rice, Mat3::Identity(), V3(0, 0, 0.15 - 0.01))), 2);
}
