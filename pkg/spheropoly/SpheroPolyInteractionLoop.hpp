// SpheroPolyInteractionLoop: YADE's InteractionLoop, with the multi-contact law's forces summed in
// per-thread arrays of the loop's own and handed to O.forces once per body after the loop.
//
// Why: YADE's ForceContainer::addForce and addTorque (core/ForceContainerParallel.cpp) store the
// container's `synced` flag and the calling thread's `_maxId` entry at every call, on cache lines
// that every thread stores; and NewtonIntegrator then syncs the per-thread arrays of every body.
// Here the law (Law2_SpheroPolyGeom_SpheroPolyPhys_CundallStrack) adds into its thread's row of
// ThreadForces, one cache line per body and no store shared with another thread. After YADE's loop
// the rows are summed per body (in parallel: each body's sum is written by one thread) into the
// container's totals with ForceContainer::addForceUnsynced, the path NewtonIntegrator itself takes
// for clumps. Whatever else added forces through the container (other laws, engines before the
// loop) is synced first, so that after the loop O.forces holds every force, synced, as YADE's loop
// leaves it before NewtonIntegrator, whose own sync then has nothing to do.
//
// Measured (doc/benchmarks.md, section 5, "Threads"): on two threads the 320-cube pile takes
// 266.6 us/step with these sums and 270.4 us/step with the law adding to O.forces at every pair
// (threadForces off), a difference within this machine's noise; the shared stores cost YADE's
// loop less than bench_threads' model predicts. On one thread the same time.
//
// The sums are the same: on one thread bit for bit (each body's contributions are added in the
// same order, starting from the same zero), on several in another order, as YADE's dynamic
// schedule already makes it from step to step.
#pragma once

#include <core/InteractionLoop.hpp>
#include <pkg/spheropoly/BodyChecks.hpp>

#include <vector>

namespace yade {

class ForceContainer;

// Per-thread force and torque sums of the bodies, one row per thread.
class ThreadForces {
public:
	// A body's sums in one row; they count only if `round` is the current round (so that the
	// flush, which reads every row, never writes another thread's: the owner's next add would
	// have to fetch the line back).
	struct alignas(64) Record {
		Vector3r force  = Vector3r::Zero();
		Vector3r torque = Vector3r::Zero();
		long     round  = -1;
	};
	// Rows for `threads` threads and the ids [0, bodies); new records are empty.
	void prepare(int threads, Body::id_t bodies);
	// Add to body `id`'s record in row `thread` (the calling thread's own row).
	void add(int thread, Body::id_t id, const Vector3r& f, const Vector3r& t)
	{
		Record& r = rows[std::size_t(thread)][std::size_t(id)];
		if (r.round != round) { // the first add of this round: 0 + f is f, bit for bit
			r.force  = f;
			r.torque = t;
			r.round  = round;
			return;
		}
		r.force += f;
		r.torque += t;
	}
	// Sum every body's records of this round into the container's totals; the next round starts.
	void flush(ForceContainer& forces);
	// Drop this round's sums (the loop was left by an exception).
	void discard() { ++round; }

private:
	std::vector<std::vector<Record>> rows;
	Body::id_t                       bodies = 0;
	long                             round  = 0;
};

class SpheroPolyInteractionLoop : public InteractionLoop {
public:
	void action() override;
	// spheropoly.engines() checks the scene it is given (BodyChecks.hpp); `who` starts the message.
	static void pyCheckBodies(const std::string& who);

private:
	ThreadForces      sums;
	BodyCheckSchedule checks; // when the bodies are checked again (checkBodies)

public:
	// clang-format off
	YADE_CLASS_BASE_DOC_ATTRS_CTOR_PY(SpheroPolyInteractionLoop,InteractionLoop,
		":yref:`InteractionLoop` in which :yref:`Law2_SpheroPolyGeom_SpheroPolyPhys_CundallStrack` adds its forces and torques into per-thread sums of the loop's own instead of calling ``O.forces.addF``/``addT`` for every pair; "
		"after the loop each body's sums go into ``O.forces`` (which is synced then, as NewtonIntegrator would sync it). "
		"YADE's container stores a flag and a per-thread maximum that all threads share at every call, and NewtonIntegrator's sync sums every body's per-thread arrays; here NewtonIntegrator finds the container synced (on two threads the 320-cube pile's step takes 266.6 us against 270.4 us with :yref:`threadForces<SpheroPolyInteractionLoop.threadForces>` off). "
		"The results are those of :yref:`InteractionLoop`, bit for bit on one thread. "
		"Before YADE's parallel loop, at the first step and whenever the number of bodies or the cell's shear changed or one of the scene's spheropolytope functors skipped something, it checks the bodies serially (:yref:`checkBodies<SpheroPolyInteractionLoop.checkBodies>`) and stops the step with a ValueError naming an invalid body. "
		"Constructed like InteractionLoop, from the lists of Ig2, Ip2 and Law2 functors; :func:`yade.spheropoly.engines` uses it. Other laws in the loop add through ``O.forces`` as usual. "
		"See doc/benchmarks.md, section 5, 'Threads'.",
		((bool,threadForces,true,,"Sum the multi-contact law's forces per thread (False: the law calls ``O.forces`` at every pair, as under :yref:`InteractionLoop`; for comparisons)."))
		((long,flushes,0,(Attr::readonly | Attr::noSave),"Steps whose per-thread sums went into ``O.forces``.")),
		/*ctor*/,
		/*py*/ .def("checkBodies",&SpheroPolyInteractionLoop::pyCheckBodies,(boost::python::arg("who")="checkBodies"),"Raise ValueError naming the first body of ``O.bodies`` that the spheropolytope functors cannot handle and the rule it breaks (a :yref:`SpheroPoly` without geometry, a :yref:`Facet` of zero area, a :yref:`Sphere` whose radius is not finite and > 0, a :yref:`Wall` in a sheared periodic cell); ``who`` starts the message. The loop (and :yref:`SpheroPolyCollider`) makes the same check, serially, before YADE's parallel loops, at the first step and whenever the number of bodies or the cell's shear changed or a functor skipped a pair or a bound. A static method.").staticmethod("checkBodies")
	);
	// clang-format on
	DECLARE_LOGGER;
};
REGISTER_SERIALIZABLE(SpheroPolyInteractionLoop);

} // namespace yade
