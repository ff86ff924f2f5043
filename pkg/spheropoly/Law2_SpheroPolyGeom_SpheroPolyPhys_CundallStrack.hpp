// The multi-contact law: for every feature contact of a SpheroPolyGeom, a linear normal spring
// with viscous damping and a Cundall tangential spring with Coulomb limit; forces and torques at
// the contact points; energy bookkeeping in O.energy.
#pragma once

#include <lib/base/openmp-accu.hpp>
#include <core/Dispatching.hpp>
#include <pkg/spheropoly/SpheroPolyGeom.hpp>
#include <pkg/spheropoly/SpheroPolyPhys.hpp>

namespace yade {

class Law2_SpheroPolyGeom_SpheroPolyPhys_CundallStrack : public LawFunctor {
public:
	bool go(shared_ptr<IGeom>& geom, shared_ptr<IPhys>& phys, Interaction* I) override;
	// clang-format off
	YADE_CLASS_BASE_DOC_ATTRS(Law2_SpheroPolyGeom_SpheroPolyPhys_CundallStrack,LawFunctor,
		"Multi-contact law of [GalindoTorres2009]_ for :yref:`SpheroPolyGeom` + :yref:`SpheroPolyPhys`. For each feature contact (normal $\\vec n$ from body 1 to 2, depth $\\delta$, point $\\vec x_c$), the force on body 2 is\n\n"
		"$\\vec F = (k_n\\delta - \\gamma_n v_n)\\,\\vec n - k_s\\vec\\xi - \\gamma_t\\vec v_t$, with $v_n$, $\\vec v_t$ the normal and tangential relative velocity of body 2 at $\\vec x_c$, "
		"the normal part clamped at 0 unless :yref:`allowAttraction<Law2_SpheroPolyGeom_SpheroPolyPhys_CundallStrack.allowAttraction>`, "
		"and the spring $\\vec\\xi$ incremented by $\\vec v_t\\,\\Delta t$, rotated with the contact frame (as YADE's ScGeom does), and capped at $|k_s\\vec\\xi|\\le\\mu k_n\\delta$. "
		"Body 1 gets $-\\vec F$; both get the torques of $\\pm\\vec F$ at $\\vec x_c$.\n\n"
		"Springs follow their contact: by feature-pair key, and, when the key changes (a vertex moving from a face onto the neighbouring edge), by inheriting the spring of a vanished contact within "
		":yref:`followRadius<Law2_SpheroPolyGeom_SpheroPolyPhys_CundallStrack.followRadius>` (rotated into the new tangent plane). "
		"A contact that separates loses its spring (Cundall), unless :yref:`resetSprings<Law2_SpheroPolyGeom_SpheroPolyPhys_CundallStrack.resetSprings>` is False: the paper's code, whose springs are kept per feature pair and reused stale when it touches again.\n\n"
		"With ``O.trackEnergy``: ``elastPotential`` ($\\sum k_n\\delta^2/2 + k_s\\xi^2/2$), ``viscDamp`` and ``plastDissip``.",
		((bool,resetSprings,true,,"Reset a spring when its contact separates (Cundall). False: keep springs of separated feature pairs and reuse them (the authors' code)."))
		((Real,followRadius,0.5,,"A new contact inherits the spring of a vanished one whose point was within followRadius times the smaller spheroradius (and whose normal is within 60 degrees)."))
		((bool,allowAttraction,false,,"Let the damped normal force become attractive (negative)."))
		((int,elastPotentialIx,-1,(Attr::hidden|Attr::noSave),"Index in O.energy"))
		((int,viscDampIx,-1,(Attr::hidden|Attr::noSave),"Index in O.energy"))
		((int,plastDissipIx,-1,(Attr::hidden|Attr::noSave),"Index in O.energy"))
	);
	// clang-format on
	FUNCTOR2D(SpheroPolyGeom, SpheroPolyPhys);
	DECLARE_LOGGER;
};
REGISTER_SERIALIZABLE(Law2_SpheroPolyGeom_SpheroPolyPhys_CundallStrack);

} // namespace yade
