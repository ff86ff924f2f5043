#include <pkg/spheropoly/PeriodicBounds.hpp>

#include <core/Aabb.hpp>
#include <core/Cell.hpp>
#include <pkg/common/InsertionSortCollider.hpp>

#include <limits>

namespace yade {

YADE_PLUGIN((Bo1_Wall_PeriodicAabb));
CREATE_LOGGER(Bo1_Wall_PeriodicAabb);

void spanWholePeriods(const Scene& scene, Vector3r& lo, Vector3r& hi)
{
	if (!scene.isPeriodic) return;
	const Vector3r& size  = scene.cell->getSize();
	Real            sweep = -1; // the collider's sweep distance, looked up once a body needs it
	for (int ax = 0; ax < 3; ++ax) {
		const Real L = size[ax];
		if (!(hi[ax] - lo[ax] >= L)) continue;
		if (sweep < 0) {
			sweep = 0;
			for (const auto& e : scene.engines)
				if (const auto* c = dynamic_cast<const InsertionSortCollider*>(e.get()))
					if (c->boundDispatcher) sweep = math::max(sweep, c->boundDispatcher->sweepDist);
		}
		const Real gap = 2 * sweep + 1e-9 * L;
		if (!(gap < L / 2)) continue; // a sweep of a quarter period: nothing sensible to do, keep the bound
		const Real mid = (lo[ax] + hi[ax]) / 2, half = L - gap / 2;
		lo[ax] = mid - half;
		hi[ax] = mid + half;
	}
}

void Bo1_Wall_PeriodicAabb::go(const shared_ptr<Shape>& shape, shared_ptr<Bound>& bound, const Se3r& se3, const Body* body)
{
	const Wall& w = static_cast<const Wall&>(*shape);
	if (!bound) bound = shared_ptr<Bound>(new Aabb);
	Aabb&      box  = static_cast<Aabb&>(*bound);
	const Real inf  = std::numeric_limits<Real>::infinity();
	box.min         = Vector3r::Constant(-inf);
	box.max         = Vector3r::Constant(inf);
	box.min[w.axis] = box.max[w.axis] = se3.position[w.axis];
	if (!scene->isPeriodic) return;
	if (scene->cell->hasShear()) { // (inside YADE's parallel loop: no exception may leave it)
		bound.reset();
		if (skips.add())
			LOG_WARN(unboundWarning("Bo1_Wall_PeriodicAabb", body, "is a Wall in a sheared periodic cell, which this functor does not support"));
		return;
	}
	// Centred on the cell, one and a bit periods wide along the wall's plane.
	const Vector3r size = scene->cell->getSize();
	for (int ax = 0; ax < 3; ++ax) {
		if (ax == w.axis) continue;
		box.min[ax] = -size[ax] / 2;
		box.max[ax] = 1.5 * size[ax];
	}
	spanWholePeriods(*scene, box.min, box.max);
}

} // namespace yade
