// The multi-contact law: for every feature contact of a SpheroPolyGeom, a linear normal spring
// with viscous damping and a Cundall tangential spring with Coulomb limit; forces and torques at
// the contact points; energy bookkeeping in O.energy.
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
		"Multi-contact law of [GalindoTorres2009]_ for :yref:`SpheroPolyGeom` + :yref:`SpheroPolyPhys`. For each feature contact (normal $\\vec n$ from body 1 to 2, depth $\\delta$, point $\\vec x_c$), the force on body 2 is\n\n"
		"$\\vec F = w(k_n\\delta - \\gamma_n v_n)\\,\\vec n - w k_s\\vec\\xi - w\\gamma_t\\vec v_t$, with $w$ the contact's weight (:yref:`SpheroPolyGeom.weights`; 1 in the paper set), $v_n$, $\\vec v_t$ the normal and tangential relative velocity of body 2 at $\\vec x_c$, "
		"the normal part clamped at 0 unless :yref:`allowAttraction<Law2_SpheroPolyGeom_SpheroPolyPhys_CundallStrack.allowAttraction>`, "
		"and the spring $\\vec\\xi$ incremented by $\\vec v_t\\,\\Delta t$, rotated with the contact frame (as YADE's ScGeom does), and capped at $|k_s\\vec\\xi|\\le\\mu k_n\\delta$. "
		"A contact of negative weight (a correction of the default set's inclusion-exclusion) has only its elastic part $w k_n\\delta\\,\\vec n$: no damping, no spring. "
		"Body 1 gets $-\\vec F$; both get the torques of $\\pm\\vec F$ at $\\vec x_c$.\n\n"
		"Springs follow their contact: by feature-pair key, and, when the key changes (a vertex moving from a face onto the neighbouring edge), by inheriting the spring of a vanished contact within "
		":yref:`followRadius<Law2_SpheroPolyGeom_SpheroPolyPhys_CundallStrack.followRadius>` (rotated into the new tangent plane). "
		"A contact that separates loses its spring (Cundall), unless :yref:`resetSprings<Law2_SpheroPolyGeom_SpheroPolyPhys_CundallStrack.resetSprings>` is False: the paper's code, whose springs are kept per feature pair and reused stale when it touches again.\n\n"
		"A contact that appears at a finite depth with no predecessor (the former count-once set, ``contactSet='voronoi'``, switches between feature terms at non-zero depths; the default and the paper's sets do not) would create the energy $k_n\\delta^2/2$ from nothing; "
		"with :yref:`offsetDeepBirths<Law2_SpheroPolyGeom_SpheroPolyPhys_CundallStrack.offsetDeepBirths>` its normal spring starts at zero force instead, acting on $\\delta-\\delta_0$ "
		"(:yref:`SpheroPolyPhys.depthOffsets`), with $\\delta_0$ the part of the first depth that the approach speed does not explain (a pair's first contacts, including bodies created overlapping, get none) and $\\delta_0$ lowered to $\\delta$ whenever the contact is shallower: a switch never adds energy "
		"(contacts that vanish at a finite depth still remove theirs, so the Voronoi set then dissipates at its switches; but under load the bodies sink into each other, so it is off by default: see doc/contact-model.md). "
		"Do not use it with the default set: its terms hand over continuously, and the offsets would take force off ordinary hand-overs.\n\n"
		"With ``O.trackEnergy``: ``elastPotential`` (the pairs' $k_n\\Phi/2$, :yref:`SpheroPolyGeom.potential`, less what offsets take off, $+ k_s\\xi^2/2$), ``viscDamp``, ``plastDissip``, and ``contactSwitch``: the potential of contacts that vanished while loaded "
		"(a switch of the contact set, or the last step of an ordinary separation, of order $k_n(v_n\\Delta t)^2$).",
		((bool,resetSprings,true,,"Reset a spring when its contact separates (Cundall). False: keep springs of separated feature pairs and reuse them (the authors' code)."))
		((Real,followRadius,0.5,,"A new contact inherits the spring of a vanished one whose point was within followRadius times the smaller spheroradius (and whose normal is within 60 degrees)."))
		((bool,allowAttraction,false,,"Let the damped normal force become attractive (negative)."))
		((bool,offsetDeepBirths,false,,"A contact born deeper than its approach explains starts at zero normal force (its depth offset, :yref:`SpheroPolyPhys.depthOffsets`): contact-set switches never create energy (for ``contactSet='voronoi'``). False (default): the plain spring on $\\delta$."))
		((Real,birthTolerance,2,,"A new contact's depth up to birthTolerance $\\times$ approach speed $\\times\\,\\Delta t$ is an ordinary first step of contact and gets no offset."))
		((int,contactSwitchIx,-1,(Attr::hidden|Attr::noSave),"Index in O.energy"))
		((int,elastPotentialIx,-1,(Attr::hidden|Attr::noSave),"Index in O.energy"))
		((int,viscDampIx,-1,(Attr::hidden|Attr::noSave),"Index in O.energy"))
		((bool,fastPaths,true,Attr::noSave,"Take the shortcuts of a pair whose contacts all continue on last step's feature pairs, in the same order, none starting to push: with one contact of weight 1 a law of its own; with several, the springs updated where they are, without matching them. The same operations on the same numbers as the general matching: False sends every pair through it (for tests and benchmarks; not saved: a loaded simulation takes them). Counted in :yref:`singlePairs<Law2_SpheroPolyGeom_SpheroPolyPhys_CundallStrack.singlePairs>` and :yref:`inPlacePairs<Law2_SpheroPolyGeom_SpheroPolyPhys_CundallStrack.inPlacePairs>`."))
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
	// The fast paths: every contact is on last step's spring of the same index (continuesAll: in
	// place); the pair's only contact is on last step's only spring's feature pair (goSingle).
	static bool continuesAll(const SpheroPolyGeom& g, const SpheroPolyPhys& ph);
	static bool continuesSingle(const SpheroPolyGeom& g, const SpheroPolyPhys& ph);
	// Force f2 on body 2 and -f2 on body 1, torques t1 and t2, into threadForces or O.forces.
	void        addForces(Body::id_t id1, Body::id_t id2, const Vector3r& f2, const Vector3r& t1, const Vector3r& t2);
	bool        goSingle(const SpheroPolyGeom& g, SpheroPolyPhys& ph, const Body& b1, const Body& b2, const Vector3r& x1, const Vector3r& x2, const Vector3r& shiftVel);
};
REGISTER_SERIALIZABLE(Law2_SpheroPolyGeom_SpheroPolyPhys_CundallStrack);

} // namespace yade
