// SpheroPolyCollider: YADE's InsertionSortCollider, also run when a spheropolytope has turned
// more than its bound allows, so that a spinning spheropolytope gets the box of its rotated
// vertices (widened for the rotation it may still make) instead of its bounding sphere's.
//
// YADE's collider re-runs when some body has moved by more than its sweep (translation only), so
// Bo1_SpheroPoly_Aabb must otherwise give a body that can rotate a box valid in every orientation:
// the cube about its bounding sphere: 2.23 wide for the benchmark's rounded cubes, whose own box
// is 1.5-2.23 wide. In their pile those boxes overlap in 1.4-2 times as many pairs as the bodies'
// own boxes do, and each such pair costs YADE's loop, and the narrow phase when the bounding
// spheres overlap, at every step (doc/benchmarks.md, section 5, "Broad phase").
//
// Here each bound records the orientation it was made at and the rotation it covers (a
// SpheroPolyAabb); isActivated() also returns true when some body has turned further, and the
// collider's run makes every bound anew. A box is tight only while this collider makes it: another
// collider gets the bounding sphere's boxes from the same Bo1.
#pragma once

#include <pkg/common/InsertionSortCollider.hpp>
#include <pkg/spheropoly/BodyChecks.hpp>

namespace yade {

class SpheroPolyCollider : public InsertionSortCollider {
public:
	bool isActivated() override;
	void action() override;
	void postLoad(SpheroPolyCollider&);
	// Has some body turned more than its bound covers? (Bodies whose bound is no SpheroPolyAabb,
	// or covers every orientation, are not checked.)
	bool spun() const;

private:
	Real              lastSpinSteps = 50, lastMinSpin = 0.01; // the last valid values
	BodyCheckSchedule checks;                                 // when the bodies are checked again

public:
	// clang-format off
	YADE_CLASS_BASE_DOC_ATTRS_CTOR_PY(SpheroPolyCollider,InsertionSortCollider,
		":yref:`InsertionSortCollider` that also runs when a :yref:`SpheroPoly` body has turned more than its bound allows. "
		"While this collider makes the bounds, :yref:`Bo1_SpheroPoly_Aabb` gives a body that can rotate the box of its rotated vertices, widened by $\\theta r$ ($r$ the core's bounding radius) for a rotation $\\theta$ = max(:yref:`spinSteps<SpheroPolyCollider.spinSteps>` $\\times |\\omega| \\Delta t$, :yref:`minSpin<SpheroPolyCollider.minSpin>`), and no wider than its bounding sphere's box along any axis; "
		"the collider runs again as soon as some body has turned by more than its $\\theta$ (besides YADE's own reasons: a body moved by more than its sweep, bodies added...). "
		"Under another collider the same functor gives the bounding sphere's box, valid in every orientation. "
		"The contacts are those of :yref:`InsertionSortCollider` with bounding-sphere boxes (every box holds its body until the next run); fewer pairs of boxes overlap, so YADE's loop and the narrow phase visit fewer pairs. "
		":func:`yade.spheropoly.engines` uses it. See doc/benchmarks.md, section 5, 'Broad phase'.",
		((Real,spinSteps,50,Attr::triggerPostLoad,"A body's box covers the rotation it makes in this many steps at its present angular velocity (at least :yref:`minSpin<SpheroPolyCollider.minSpin>`). Larger: wider boxes, fewer runs. Finite and >= 0."))
		((Real,minSpin,0.01,Attr::triggerPostLoad,"The least rotation a box covers [rad] (a body at rest). In (0, pi/2]."))
		((long,spinRuns,0,(Attr::readonly | Attr::noSave),"How many runs the rotation check started (YADE's own reasons not counted)."))
		((long,tightBoxes,0,(Attr::readonly | Attr::noSave),"How many bodies got a box narrower than their bounding sphere's at the last run.")),
		/*ctor*/,
		/*py*/ .def("spun",&SpheroPolyCollider::spun,"Whether some body has turned more than its bound covers (the collider then runs at the next step).")
	);
	// clang-format on
	DECLARE_LOGGER;
};
REGISTER_SERIALIZABLE(SpheroPolyCollider);

} // namespace yade
