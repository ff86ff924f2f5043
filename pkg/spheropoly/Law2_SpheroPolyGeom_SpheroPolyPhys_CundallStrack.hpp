// The multi-contact law: for every feature contact (term) of a SpheroPolyGeom a linear normal
// spring, and for every physical contact (the terms that describe one) a normal dashpot that never
// pulls and a Cundall tangential spring with one Coulomb limit; energy bookkeeping in O.energy.
#pragma once

#include <lib/base/openmp-accu.hpp>
#include <core/Dispatching.hpp>
#include <pkg/spheropoly/SpheroPolyGeom.hpp>
#include <pkg/spheropoly/SpheroPolyPhys.hpp>

namespace yade {

class ThreadForces;

class Law2_SpheroPolyGeom_SpheroPolyPhys_CundallStrack : public LawFunctor {
public:
	bool go(shared_ptr<IGeom>& geom, shared_ptr<IPhys>& phys, Interaction* I) override;
	// Pairs that took each shortcut (see fastPaths), summed over the steps.
	OpenMPAccumulator<Real> singleCount, inPlaceCount; // (Real: exact counts up to 2^53)
	long                    getSingle() const { return long(singleCount.get()); }
	long                    getInPlace() const { return long(inPlaceCount.get()); }
	// Set by SpheroPolyInteractionLoop while its loop runs: add the pairs' forces to these
	// per-thread sums instead of O.forces (null: O.forces).
	ThreadForces* threadForces = nullptr;
	// clang-format off
	YADE_CLASS_BASE_DOC_ATTRS_CTOR_PY(Law2_SpheroPolyGeom_SpheroPolyPhys_CundallStrack,LawFunctor,
		"Multi-contact law of [GalindoTorres2009]_ for :yref:`SpheroPolyGeom` + :yref:`SpheroPolyPhys`, with one normal load, one dashpot and one Coulomb limit per physical contact.\n\n"
		"Each feature contact (term $t$: normal $\\vec n_t$ from body 1 to 2, depth $\\delta_t$, point $\\vec x_t$, weight $w_t$, :yref:`SpheroPolyGeom.weights`) pushes body 2 with its elastic force $w_t k_n\\delta_t\\vec n_t$ at $\\vec x_t$: "
		"together the gradient of the pair's potential $k_n\\Phi/2$ (:yref:`SpheroPolyGeom.potential`). "
		"The terms of one physical contact (:yref:`SpheroPolyGeom.components`: in the default set, the terms the inclusion-exclusion links; one term each in the paper and Voronoi sets) act as one contact: "
		"its elastic force $\\vec F_e=\\sum_t w_t k_n\\delta_t\\vec n_t$ defines its normal $\\vec n=\\vec F_e/|\\vec F_e|$, its point $\\vec x_c$ is its positive terms' points weighted by $w_t\\delta_t$, and at $\\vec x_c$ it adds "
		"a normal dashpot $-\\gamma_n v_n\\vec n$, clamped so that its load $N=|\\vec F_e|-\\gamma_n v_n$ never pulls (unless :yref:`allowAttraction<Law2_SpheroPolyGeom_SpheroPolyPhys_CundallStrack.allowAttraction>`), "
		"and a tangential force $\\vec F_t=-k_s\\vec\\xi-\\gamma_t\\vec v_t$ capped by Coulomb, $|\\vec F_t|\\le\\mu N$ (both parts scaled together when it slides), "
		"with $v_n$, $\\vec v_t$ the relative velocity of body 2 at $\\vec x_c$ and the spring $\\vec\\xi$ incremented by $\\vec v_t\\,\\Delta t$ and rotated with the contact frame (as YADE's ScGeom does). "
		"Body 1 gets the opposite forces; both get their torques. The per-contact part is the kernel's ``spheropoly::contactResponse`` (kernel/ContactForce.hpp).\n\n"
		"Each physical contact has one spring, named by the key of its term of largest $|w|\\delta$ (:yref:`SpheroPolyPhys.springKeys`). Next step a contact takes the spring whose key is among its terms' keys (contacts that merged: the sum of their springs, put into the new tangent plane); "
		"a contact without one inherits the spring of a vanished contact within :yref:`followRadius<Law2_SpheroPolyGeom_SpheroPolyPhys_CundallStrack.followRadius>` (rotated into the new tangent plane; a vertex moving from a face onto its edge). "
		"A contact that separates loses its spring (Cundall), unless :yref:`resetSprings<Law2_SpheroPolyGeom_SpheroPolyPhys_CundallStrack.resetSprings>` is False: the paper's code, whose springs are kept per feature pair and reused stale when that pair touches again "
		"(while the two bodies keep touching elsewhere: an interaction whose contacts all separate is erased by YADE, springs and all).\n\n"
		"A contact that appears at a finite depth with no predecessor (the count-once Voronoi set, ``contactSet='voronoi'``, switches between feature terms at non-zero depths; the default and the paper's sets do not) would create the energy $k_n\\delta^2/2$ from nothing; "
		"with :yref:`offsetDeepBirths<Law2_SpheroPolyGeom_SpheroPolyPhys_CundallStrack.offsetDeepBirths>` its normal spring starts at zero force instead, acting on $\\delta-\\delta_0$ "
		"(:yref:`SpheroPolyPhys.depthOffsets`), with $\\delta_0$ the part of the first depth that the approach speed does not explain (a pair's first contacts, including bodies created overlapping, get none) and $\\delta_0$ lowered to $\\delta$ whenever the contact is shallower: a switch never adds energy "
		"(contacts that vanish at a finite depth still remove theirs, so the Voronoi set then dissipates at its switches; but under load the bodies sink into each other, so it is off by default: see doc/contact-model.md). "
		"It acts on contacts of one term only, so do not use it with the default set: its terms hand over continuously, and the offsets would take force off ordinary hand-overs.\n\n"
		"With ``O.trackEnergy``: ``elastPotential`` (the pairs' $k_n\\Phi/2$, less what offsets take off, $+|k_s\\xi|^2/(2k_s)$ per contact), ``viscDamp`` (the work the dashpots took out, as clamped), ``plastDissip`` (the Coulomb sliders'), and ``contactSwitch``: the potential of contacts that vanished while loaded "
		"(a switch of the contact set, or the last step of an ordinary separation, of order $k_n(v_n\\Delta t)^2$).",
		((bool,resetSprings,true,,"Reset a spring when its contact separates (Cundall). False: keep springs of separated feature pairs and reuse them (the authors' code)."))
		((Real,followRadius,0.5,,"A new contact inherits the spring of a vanished one whose point was within followRadius times the smaller spheroradius (and whose normal is within 60 degrees)."))
		((bool,allowAttraction,false,,"Let the damped normal force become attractive (negative)."))
		((bool,offsetDeepBirths,false,,"A contact born deeper than its approach explains starts at zero normal force (its depth offset, :yref:`SpheroPolyPhys.depthOffsets`): contact-set switches never create energy (for ``contactSet='voronoi'``). False (default): the plain spring on $\\delta$."))
		((Real,birthTolerance,2,,"A new contact's depth up to birthTolerance $\\times$ approach speed $\\times\\,\\Delta t$ is an ordinary first step of contact and gets no offset."))
		((int,contactSwitchIx,-1,(Attr::hidden|Attr::noSave),"Index in O.energy"))
		((int,elastPotentialIx,-1,(Attr::hidden|Attr::noSave),"Index in O.energy"))
		((int,viscDampIx,-1,(Attr::hidden|Attr::noSave),"Index in O.energy"))
		((bool,fastPaths,true,Attr::noSave,"Take the shortcuts of a pair whose physical contacts all continue on last step's springs, in the same order: with one term of weight 1 a law of its own; with several, the springs taken where they are, without matching them by key. The same operations on the same numbers as the general matching: False sends every pair through it (for tests and benchmarks; not saved: a loaded simulation takes them). Counted in :yref:`singlePairs<Law2_SpheroPolyGeom_SpheroPolyPhys_CundallStrack.singlePairs>` and :yref:`inPlacePairs<Law2_SpheroPolyGeom_SpheroPolyPhys_CundallStrack.inPlacePairs>`."))
		((int,plastDissipIx,-1,(Attr::hidden|Attr::noSave),"Index in O.energy"))
		,
		/*ctor*/,
		/*py*/ .add_property("singlePairs",&Law2_SpheroPolyGeom_SpheroPolyPhys_CundallStrack::getSingle,"Pair evaluations, summed over steps, that took the one-contact shortcut (see :yref:`fastPaths<Law2_SpheroPolyGeom_SpheroPolyPhys_CundallStrack.fastPaths>`).")
		.add_property("inPlacePairs",&Law2_SpheroPolyGeom_SpheroPolyPhys_CundallStrack::getInPlace,"Pair evaluations, summed over steps, whose springs were updated in place (see :yref:`fastPaths<Law2_SpheroPolyGeom_SpheroPolyPhys_CundallStrack.fastPaths>`).")
	);
	// clang-format on
	FUNCTOR2D(SpheroPolyGeom, SpheroPolyPhys);
	DECLARE_LOGGER;

private:
	// The fast path of a pair whose only term is on last step's only spring's feature pair.
	static bool continuesSingle(const SpheroPolyGeom& g, const SpheroPolyPhys& ph);
	// Force f2 on body 2 and -f2 on body 1, torques t1 and t2, into threadForces or O.forces.
	void addForces(Body::id_t id1, Body::id_t id2, const Vector3r& f2, const Vector3r& t1, const Vector3r& t2);
	bool
	goSingle(const SpheroPolyGeom& g, SpheroPolyPhys& ph, const Body& b1, const Body& b2, const Vector3r& x1, const Vector3r& x2, const Vector3r& shiftVel);
};
REGISTER_SERIALIZABLE(Law2_SpheroPolyGeom_SpheroPolyPhys_CundallStrack);

} // namespace yade
