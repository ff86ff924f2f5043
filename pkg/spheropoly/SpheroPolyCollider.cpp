#include <pkg/spheropoly/SpheroPolyCollider.hpp>
#include <pkg/spheropoly/BodyChecks.hpp>
#include <pkg/spheropoly/SpheroPoly.hpp>

#include <core/Body.hpp>
#include <lib/high-precision/Constants.hpp>
#include <core/BodyContainer.hpp>
#include <core/Scene.hpp>
#include <core/State.hpp>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <typeinfo>

namespace yade {

YADE_PLUGIN((SpheroPolyCollider));
CREATE_LOGGER(SpheroPolyCollider);

void SpheroPolyCollider::postLoad(SpheroPolyCollider&)
{
	if (!(spinSteps >= 0 && std::isfinite(double(spinSteps)))) {
		const Real bad = spinSteps;
		spinSteps      = lastSpinSteps;
		throw std::invalid_argument("SpheroPolyCollider spinSteps must be finite and >= 0 (got " + std::to_string(double(bad)) + ")");
	}
	if (!(minSpin > 0 && minSpin <= Mathr::PI / 2)) {
		const Real bad = minSpin;
		minSpin        = lastMinSpin;
		throw std::invalid_argument("SpheroPolyCollider minSpin must be in (0, pi/2] (got " + std::to_string(double(bad)) + ")");
	}
	lastSpinSteps = spinSteps;
	lastMinSpin   = minSpin;
}

namespace {
	// The body's box if it covers a limited rotation (a SpheroPolyAabb with spinCos >= 0), else null.
	const SpheroPolyAabb* spinBox(const shared_ptr<Body>& b)
	{
		if (!b || !b->bound || typeid(*b->bound) != typeid(SpheroPolyAabb)) return nullptr;
		const auto* box = static_cast<const SpheroPolyAabb*>(b->bound.get());
		return box->spinCos >= 0 ? box : nullptr;
	}
}

bool SpheroPolyCollider::spun() const
{
	if (!scene || tightBoxes == 0) return false; // (spinCos changes only when the collider runs)
	// |q . q0| = cos(phi / 2) for the rotation phi from q0 to q: below the box's spinCos, the body
	// has turned further than its box covers.
	for (const auto& b : *scene->bodies)
		if (const SpheroPolyAabb* box = spinBox(b))
			if (math::abs(box->refOri.dot(b->state->ori)) < box->spinCos) return true;
	return false;
}

bool SpheroPolyCollider::isActivated()
{
	if (InsertionSortCollider::isActivated()) return true;
	if (!spun()) return false;
	++spinRuns;
	return true;
}

void SpheroPolyCollider::action()
{
	// Serially, before the bound dispatcher's parallel loop: a body no functor can handle stops the
	// step here with a ValueError naming it (the functors would skip it: BodyChecks.hpp), checked
	// at the first run and when bodies, the cell's shear or the functors' skips changed.
	if (checks.due(*scene)) {
		checkBodies(*scene, periodicWallBounds(*scene), "SpheroPolyCollider");
		checks.passed(*scene);
	}
	// The spheropolytope functors of this collider make rotation-checked boxes during this run
	// only (another collider calling them later gets the bounding sphere's boxes).
	// Those of its dispatcher, and those cached on the bodies' shapes (YADE's BoundDispatcher calls
	// a shape's cached functor, which may come from another dispatcher: shapes are shared across
	// scenes).
	std::vector<Bo1_SpheroPoly_Aabb*> guarded;
	const auto                        add = [&guarded](BoundFunctor* f) {
                if (!f || typeid(*f) != typeid(Bo1_SpheroPoly_Aabb)) return;
                auto* bo1 = static_cast<Bo1_SpheroPoly_Aabb*>(f);
                if (std::find(guarded.begin(), guarded.end(), bo1) == guarded.end()) guarded.push_back(bo1);
	};
	for (const auto& f : boundDispatcher->functors)
		add(f.get());
	for (const auto& b : *scene->bodies)
		if (b && b->shape) add(b->shape->boundFunctor.get());
	struct Release {
		std::vector<Bo1_SpheroPoly_Aabb*>& fs;
		~Release()
		{
			for (auto* f : fs)
				f->spinGuarded = false;
		}
	} release { guarded };
	for (auto* f : guarded) {
		f->spinGuarded = true;
		f->spinSteps   = spinSteps;
		f->minSpin     = minSpin;
	}
	InsertionSortCollider::action();
	long tight = 0;
	for (const auto& b : *scene->bodies)
		if (spinBox(b)) ++tight;
	tightBoxes = tight;
}

} // namespace yade
