// InteractionBalancer: reorders YADE's interaction container so that the narrow phase's work is
// spread evenly along it, for InteractionLoop's OpenMP loop.
//
// InteractionLoop runs `omp parallel for schedule(guided)` over the container in its own order. A
// guided schedule hands the first thread ceil(n / threads) interactions at once, so the first half
// of the container goes to one thread on two. YADE appends interactions as the collider finds them
// and fills an erased one's slot with the last, so the pairs that touched first stay at the front:
// in the forming cube pile the first half holds 92 % of the contacts at step 2000, and a second
// thread gains little (doc/benchmarks.md, section 5, "Container order"). Reordering them every
// few hundred steps, with an estimate of each pair's cost, gives both threads equal shares. The
// engine does nothing on one thread (no work, and the order of the sums, so the results, stay
// those of a run without it).
#pragma once

#include <pkg/common/PeriodicEngines.hpp>

namespace yade {

class InteractionBalancer : public PeriodicEngine {
public:
	// The estimated cost of one interaction's pass through the loop, in units of a SpheroPolyGeom
	// pair that replays no kept feature pair (see the .cpp).
	static Real cost(const Interaction& I);
	bool        isActivated() override;
	void        action() override; // reorders the scene it runs in
	// From Python: reorder the current scene now (also on one thread), whatever the period. (The
	// engine's own scene pointer is only set while it runs in O.engines.)
	void balance();
	void postLoad(InteractionBalancer&);

private:
	void reorder(Scene& sc);
	int  lastBlocks = 32; // the last valid `blocks`

public:
	// clang-format off
	YADE_CLASS_BASE_DOC_ATTRS_CTOR_PY(InteractionBalancer,PeriodicEngine,
		"Reorders the interaction container (every :yref:`iterPeriod<PeriodicEngine.iterPeriod>` steps, 200 by default) so that the estimated work of the interactions is spread evenly along it, for the OpenMP loop of :yref:`InteractionLoop`. "
		"That loop's guided schedule gives the first thread the first 1/N of the container at once; YADE keeps the interactions in the order the collider found them, so the pairs in contact gather at the front and a second thread is left the cheap ones. "
		"The engine sorts the interactions by an estimated cost (a :yref:`SpheroPolyGeom`: 1 + its kept feature pairs / 2 + 2 per contact; another geometry: 1; none yet: 0.1), deals them, most costly first, into :yref:`blocks<InteractionBalancer.blocks>` equal slices of the container of at least 4 interactions (each to the slice of least cost so far; ties to the slices in bit-reversed order, so that a few costly pairs spread over the whole container), and keeps the container's order within each slice. "
		"It is inactive on one thread (nothing to balance; the order of the force sums, so the results, stay those of a run without it). "
		":func:`yade.spheropoly.engines` puts one between InteractionLoop and NewtonIntegrator; ``balance()`` reorders the current scene at once. See doc/benchmarks.md, section 5, 'Threads' and 'Container order'.",
		((int,blocks,32,Attr::triggerPostLoad,"Number of equal slices of the container that get equal estimated costs (>= 1; 32 balances up to about 8 threads)."))
		((long,reorders,0,(Attr::readonly | Attr::noSave),"How many times the container was reordered."))
		((Real,firstHalfBefore,0,(Attr::readonly | Attr::noSave),"Share of the estimated cost in the first half of the container, before the last reorder (0.5: even)."))
		((Real,firstHalfAfter,0,(Attr::readonly | Attr::noSave),"The same after the last reorder."))
		((Real,peakBefore,0,(Attr::readonly | Attr::noSave),"Largest slice's estimated cost over the mean slice's, before the last reorder (1: even)."))
		((Real,peakAfter,0,(Attr::readonly | Attr::noSave),"The same after the last reorder.")),
		/*ctor*/ iterPeriod = 200;,
		/*py*/ .def("balance",&InteractionBalancer::balance,"Reorder the container now (also on one thread).")
	);
	// clang-format on
};
REGISTER_SERIALIZABLE(InteractionBalancer);

} // namespace yade
