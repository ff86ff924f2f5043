// One validation: Polytope::build (the shape) and massProperties (the mass) check faces with one
// routine (faceProblem) and one set of tolerances (PolytopeTolerances, Tolerances.hpp), so that the
// mass properties accept every core the shape accepts, and on the face rules refuse what it
// refuses; tested on both sides of each tolerance: faces just off planar, just not convex, of just
// no area, edges just too short, face vertices just coincident (the mass properties take
// zero-length edges and coincident points as the points they are). Each case is generated at
// factors of its threshold.
#include <spheropoly/kernel/MassProperties.hpp>
#include <spheropoly/kernel/Polytope.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

namespace {
using Vec  = Eigen::Vector3d;
using Poly = spheropoly::Polytope<double>;
using T    = spheropoly::PolytopeTolerances;

struct Core {
	std::string                     name;
	std::vector<Vec>                vertices;
	std::vector<std::array<int, 2>> edges;
	std::vector<std::vector<int>>   faces;
};

std::string buildError(const Core& c)
{
	try {
		Poly::build(c.vertices, c.edges, c.faces, 0.1);
		return "";
	} catch (const std::invalid_argument& e) {
		return e.what();
	}
}

std::string massError(const Core& c)
{
	try {
		spheropoly::massProperties<double>(c.vertices, c.edges, c.faces, 0.1);
		return "";
	} catch (const std::invalid_argument& e) {
		return e.what();
	}
}

// factor < 1: inside the tolerance (the core is valid); > 1: outside (broken rule `rule`).
struct Family {
	std::string                        rule;       // words of the message when rejected
	bool                               validBelow; // the core is valid for factors below 1
	std::function<Core(double factor)> make;
};

std::vector<Family> families()
{
	std::vector<Family> f;
	// A twisted unit quad: vertices alternately +h, -h off z = 0. Newell's normal is z (by
	// symmetry), the plane through vertex 0 is z = h, vertex 1 is 2h off it; the diameter is
	// sqrt(2 + 4 h^2): planar while 2h <= planarity * diameter.
	f.push_back({ "not planar", true, [](double k) {
		             const double h = k * T::planarity * std::sqrt(2.0) / 2;
		             return Core { "twisted quad", { { 0, 0, h }, { 1, 0, -h }, { 1, 1, h }, { 0, 1, -h } }, {}, { { 0, 1, 2, 3 } } };
	             } });
	// A polyline whose last edge is k x zeroLength x L long (L, the length scale of validation, of
	// the core with that edge of length 0: it moves by a relative 1e-9 with it).
	f.push_back({ "zero length", false, [](double k) {
		             const double L = spheropoly::coreLengthScale(std::vector<Vec> { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 0, 0 } }, 0.1);
		             const double d = k * T::zeroLength * L;
		             return Core { "short edge", { { 0, 0, 0 }, { 1, 0, 0 }, { 1 + d, 0, 0 } }, { { 0, 1 }, { 1, 2 } }, {} };
	             } });
	// A plate whose vertices 1 and 2 are k x zeroLength x L apart.
	f.push_back({ "zero length", false, [](double k) {
		             const double L = spheropoly::coreLengthScale(std::vector<Vec> { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } }, 0.1);
		             const double d = k * T::zeroLength * L;
		             return Core { "coincident face vertices", { { 0, 0, 0 }, { 1, 0, 0 }, { 1, d, 0 }, { 0, 1, 0 } }, {}, { { 0, 1, 2, 3 } } };
	             } });
	// A sliver triangle of area k x zeroArea x D^2 (D = 1).
	f.push_back({ "zero area", false, [](double k) {
		             const double e = 2 * k * T::zeroArea;
		             return Core { "sliver", { { 0, 0, 0 }, { 1, 0, 0 }, { 0.5, e, 0 } }, {}, { { 0, 1, 2 } } };
	             } });
	// A unit square with a fifth vertex dented in by e at the middle of its top side: the turn
	// there is -e against |a||b| = 1/4 + e^2: convex while e <= convexity / 4 (nearly).
	f.push_back({ "not convex", true, [](double k) {
		             const double e = k * T::convexity / 4;
		             return Core {
			             "dented pentagon", { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0.5, 1 - e, 0 }, { 0, 1, 0 } }, {}, { { 0, 1, 2, 3, 4 } }
		             };
	             } });
	return f;
}
}

TEST(Validation, ShapeAndMassAgreeOnBothSidesOfEveryTolerance)
{
	for (const Family& fam : families())
		for (double k : { 0.25, 0.5, 0.9, 0.99, 1.01, 1.1, 2.0, 4.0 }) {
			const Core        c     = fam.make(k);
			const bool        valid = (k < 1) == fam.validBelow;
			const std::string shape = buildError(c), mass = massError(c);
			SCOPED_TRACE(c.name + " at " + std::to_string(k) + " x its tolerance: shape '" + shape + "', mass '" + mass + "'");
			EXPECT_EQ(shape.empty(), valid);
			if (shape.empty()) { // what the shape accepts, the mass accepts
				EXPECT_TRUE(mass.empty());
			}
			if (fam.rule != "zero length") { // a face rule: the same verdict, the same words
				EXPECT_EQ(mass.empty(), shape.empty());
				if (!valid) {
					EXPECT_NE(shape.find(fam.rule), std::string::npos);
					EXPECT_NE(mass.find(fam.rule), std::string::npos);
					EXPECT_EQ(mass.rfind("massProperties: ", 0), 0u);
				}
			}
		}
}

// A core validates alike when it is turned: the factories validate the design, then the same core
// in its principal frame. (With the box diagonal as the length scale, a square plate with an edge
// 1.1 x zeroLength x L long passed, and failed once turned by 45 degrees: its box grew by sqrt 2.)
TEST(Validation, TurningTheCoreChangesNothing)
{
	std::vector<Core> cores;
	for (const Family& fam : families())
		for (double k : { 0.9, 1.1 })
			cores.push_back(fam.make(k));
	// Between the zero length of the square's box diagonal (sqrt 2) and that of its box turned by
	// 45 degrees about z (2): the case the box diagonal got wrong.
	cores.push_back({ "square with a short side", { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1.7e-9, 0 }, { 0, 1, 0 } }, {}, { { 0, 1, 2, 3 } } });
	const Vec axes[2] = { Vec(0, 0, 1), Vec(0.2, 0.3, 1).normalized() };
	for (const Core& c : cores)
		for (const Vec& axis : axes)
			for (double angle : { 0.3, 0.7853981633974483, 1.2 }) {
				const Eigen::Matrix3d R      = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
				Core                  turned = c;
				for (Vec& v : turned.vertices)
					v = R * v;
				SCOPED_TRACE(c.name + ", turned by " + std::to_string(angle));
				EXPECT_EQ(buildError(turned).empty(), buildError(c).empty());
				EXPECT_EQ(massError(turned).empty(), massError(c).empty());
			}
}

// faceProblem is the face check of build: the same verdict on the face rules, "" for a valid face.
TEST(Validation, FaceProblemIsTheCheckOfBuild)
{
	for (const Family& fam : families())
		for (double k : { 0.5, 2.0 }) {
			const Core c = fam.make(k);
			if (c.faces.empty() || fam.rule == "zero length") continue; // (an edge rule)
			const std::string why = spheropoly::faceProblem(c.vertices, c.faces[0], spheropoly::coreLengthScale(c.vertices, 0.1));
			const std::string all = buildError(c);
			SCOPED_TRACE(c.name + " at " + std::to_string(k));
			EXPECT_EQ(why.empty(), all.empty());
			if (!why.empty()) {
				EXPECT_NE(all.find(why), std::string::npos);
			}
		}
}
