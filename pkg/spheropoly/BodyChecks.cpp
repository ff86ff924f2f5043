#include <pkg/spheropoly/BodyChecks.hpp>
#include <pkg/spheropoly/PeriodicBounds.hpp>
#include <pkg/spheropoly/SpheroPoly.hpp>
#include <pkg/spheropoly/SpheroPolyGeom.hpp>

#include <core/BodyContainer.hpp>
#include <core/Cell.hpp>
#include <core/InteractionLoop.hpp>
#include <pkg/common/Facet.hpp>
#include <pkg/common/InsertionSortCollider.hpp>
#include <pkg/common/Sphere.hpp>
#include <pkg/common/Wall.hpp>

#include <spheropoly/kernel/Polytope.hpp>

#include <sstream>
#include <stdexcept>
#include <typeinfo>

namespace yade {

std::string bodyProblem(const Body& b, const Scene& scene, bool periodicWalls)
{
	const Shape* s = b.shape.get();
	if (!s) return "";
	const std::type_info& t = typeid(*s);
	if (t == typeid(SpheroPoly)) {
		if (!static_cast<const SpheroPoly&>(*s).core)
			return "its SpheroPoly has no geometry (made with SpheroPoly() and no keywords: give vertices and radius, or use a spheropoly factory)";
	} else if (t == typeid(Facet)) {
		const Facet& f = static_cast<const Facet&>(*s);
		if (f.vertices.size() != 3) return "its Facet has " + std::to_string(f.vertices.size()) + " vertices (a facet has 3)";
		const std::vector<Vector3r> v(f.vertices.begin(), f.vertices.end());
		const std::string           why = spheropoly::faceProblem(v, std::vector<int> { 0, 1, 2 }, spheropoly::coreLengthScale(v, Real(0)));
		if (!why.empty()) return "its Facet " + why + " (remove it: STL files often hold such triangles)";
	} else if (t == typeid(Sphere)) {
		const Real r = static_cast<const Sphere&>(*s).radius;
		if (!(r > 0 && math::isfinite(r))) {
			std::ostringstream o;
			o << "its Sphere's radius must be finite and > 0 (got " << r << ")";
			return o.str();
		}
	} else if (t == typeid(Wall)) {
		if (periodicWalls && scene.isPeriodic && scene.cell->hasShear())
			return "a Wall in a sheared periodic cell (Bo1_Wall_PeriodicAabb makes Wall bounds in unsheared cells only)";
	}
	return "";
}

bool periodicWallBounds(const Scene& scene)
{
	for (const auto& e : scene.engines)
		if (const auto* c = dynamic_cast<const InsertionSortCollider*>(e.get()))
			if (c->boundDispatcher)
				for (const auto& f : c->boundDispatcher->functors)
					if (f && typeid(*f) == typeid(Bo1_Wall_PeriodicAabb)) return true;
	return false;
}

std::string unboundWarning(const std::string& functor, const Body* b, const std::string& why)
{
	return functor + ": body " + std::to_string(b ? b->getId() : -1) + " " + why + "; it gets no bound and touches nothing. Further cases are counted in "
	        + functor + ".skipped.";
}

long functorSkips(const Scene& scene)
{
	long n = 0;
	for (const auto& e : scene.engines) {
		if (const auto* c = dynamic_cast<const InsertionSortCollider*>(e.get())) {
			if (c->boundDispatcher)
				for (const auto& f : c->boundDispatcher->functors) {
					if (const auto* bo1 = dynamic_cast<const Bo1_SpheroPoly_Aabb*>(f.get())) n += bo1->getSkipped();
					if (const auto* wall = dynamic_cast<const Bo1_Wall_PeriodicAabb*>(f.get())) n += wall->getSkipped();
				}
		} else if (const auto* loop = dynamic_cast<const InteractionLoop*>(e.get())) {
			for (const auto& f : loop->geomDispatcher->functors)
				if (const auto* ig2 = dynamic_cast<const Ig2_SpheroPoly_Base*>(f.get())) n += ig2->getSkipped();
		}
	}
	return n;
}

BodyCheckSchedule::Key BodyCheckSchedule::key(const Scene& scene)
{
	Key k;
	k.bodies  = long(scene.bodies->size());
	k.skips   = functorSkips(scene);
	k.sheared = scene.isPeriodic && scene.cell->hasShear();
	return k;
}

void checkBodies(const Scene& scene, bool periodicWalls, const std::string& who)
{
	std::string first;
	long        firstId = -1, others = 0;
	for (const auto& b : *scene.bodies) {
		if (!b) continue;
		std::string why = bodyProblem(*b, scene, periodicWalls);
		if (why.empty()) continue;
		if (firstId < 0) {
			firstId = b->getId();
			first   = std::move(why);
		} else
			++others;
	}
	if (firstId < 0) return;
	std::ostringstream o;
	o << who << ": body " << firstId << ": " << first;
	if (others) o << " (and " << others << " other invalid bod" << (others == 1 ? "y" : "ies") << ")";
	throw std::invalid_argument(o.str());
}

} // namespace yade
