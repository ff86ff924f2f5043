#include <pkg/spheropoly/SpheroPolyInteractionLoop.hpp>
#include <pkg/spheropoly/Law2_SpheroPolyGeom_SpheroPolyPhys_CundallStrack.hpp>
#include <pkg/spheropoly/BodyChecks.hpp>

#include <core/BodyContainer.hpp>
#include <core/ForceContainer.hpp>
#include <core/Omega.hpp>
#include <core/Scene.hpp>

#include <algorithm>
#include <typeinfo>

#ifdef YADE_OPENMP
#include <omp.h>
#endif

namespace yade {

YADE_PLUGIN((SpheroPolyInteractionLoop));
CREATE_LOGGER(SpheroPolyInteractionLoop);

void ThreadForces::prepare(int threads, Body::id_t n)
{
	if (rows.size() < std::size_t(threads)) rows.resize(std::size_t(threads));
	if (n > bodies) bodies = n;
	for (auto& row : rows)
		if (row.size() < std::size_t(bodies)) row.resize(std::size_t(bodies)); // (new records are empty)
}

void ThreadForces::flush(ForceContainer& forces)
{
	if (bodies == 0) return;
#ifdef YADE_OPENMP
	// The container's totals must reach the last id (addForceUnsynced does not grow them), and
	// hold what was added through the container so far, so that after this O.forces is synced.
	forces.addMaxId(bodies - 1);
	if (!forces.synced) forces.sync();
	else
		forces.syncSizesOfContainers();
	const long nRows = long(rows.size());
	const long n     = long(bodies);
	const long now   = round;
#pragma omp parallel for schedule(static)
	for (long id = 0; id < n; ++id) {
		Vector3r f   = Vector3r::Zero();
		Vector3r t   = Vector3r::Zero();
		bool     any = false;
		for (long k = 0; k < nRows; ++k) {
			const Record& r = rows[std::size_t(k)][std::size_t(id)];
			if (r.round != now) continue;
			if (any) {
				f += r.force;
				t += r.torque;
			} else { // (the first row's sums as they are: the sums of one thread stay bit for bit)
				f   = r.force;
				t   = r.torque;
				any = true;
			}
		}
		if (!any) continue;
		forces.addForceUnsynced(Body::id_t(id), f);
		forces.addTorqueUnsynced(Body::id_t(id), t);
	}
#else
	(void)forces;              // a serial YADE: the law never sums here (see SpheroPolyInteractionLoop::action)
#endif
	++round;
}

void SpheroPolyInteractionLoop::pyCheckBodies(const std::string& who) { checkBodies(*Omega::instance().getScene(), true, who); }

void SpheroPolyInteractionLoop::action()
{
	// Serially, before YADE's parallel loop (which no exception may leave): bodies that no functor
	// handles stop the step here with a ValueError naming them. Checked when bodies were added or
	// removed, the cell's shear changed, or a functor skipped something (a shape replaced, a
	// collider that does not check).
	if (checks.due(*scene)) {
		checkBodies(*scene, periodicWallBounds(*scene), "SpheroPolyInteractionLoop");
		checks.passed(*scene);
	}
#ifdef YADE_OPENMP
	if (!threadForces) {
		InteractionLoop::action();
		return;
	}
	using Law2 = Law2_SpheroPolyGeom_SpheroPolyPhys_CundallStrack;
	// The laws of this loop's dispatcher (those that interactions cache come from it; a law cached
	// from another loop keeps calling O.forces, which is just as right).
	std::vector<Law2*> laws;
	for (const auto& f : lawDispatcher->functors)
		if (f && typeid(*f) == typeid(Law2)) {
			auto* law = static_cast<Law2*>(f.get());
			if (std::find(laws.begin(), laws.end(), law) == laws.end()) laws.push_back(law);
		}
	if (laws.empty()) {
		InteractionLoop::action();
		return;
	}
	sums.prepare(omp_get_max_threads(), Body::id_t(scene->bodies->size()));
	// The laws sum into `sums` while this action runs only; if YADE's loop throws, its partial sums
	// are dropped.
	struct Armed {
		std::vector<Law2*>& laws;
		ThreadForces&       sums;
		bool                done = false;
		~Armed()
		{
			for (Law2* law : laws)
				law->threadForces = nullptr;
			if (!done) sums.discard();
		}
	} armed { laws, sums };
	for (Law2* law : laws)
		law->threadForces = &sums;
	InteractionLoop::action();
	sums.flush(scene->forces);
	armed.done = true;
	++flushes;
#else
	InteractionLoop::action(); // a serial container shares no line between threads
#endif
}

} // namespace yade
