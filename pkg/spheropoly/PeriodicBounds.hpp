// Bounds of bodies bigger than the period of a periodic cell (floors, walls), in the form that
// YADE's InsertionSortCollider (allowBiggerThanPeriod) handles; see doc/peers.md.
#pragma once
#include <core/Dispatching.hpp>
#include <core/Scene.hpp>
#include <core/Shape.hpp>
#include <pkg/common/Wall.hpp>
#include <pkg/spheropoly/BodyChecks.hpp>

namespace yade {

/*! In a periodic cell, on each axis along which [lo, hi] (unsheared coordinates) is at least one
    period long, replace it by an interval that the collider's initial sweep sees as covering the
    whole period: its two ends wrap into the cell a gap of a 1e-9 of the period apart, after the
    BoundDispatcher widens them by the sweep length (at most the collider's sweep distance).
    The interval stays longer than the period, so that the collider treats the body as bigger
    than the period (cellDist 0 on that axis) whichever of the pair it is. Why: the collider's
    initial sweep runs from a body's wrapped lower bound to its wrapped upper bound; for a body
    several periods long that is only the remainder of its length modulo the period, and the
    pairs it misses are never found again while they stay overlapping on the other axes. */
void spanWholePeriods(const Scene& scene, Vector3r& lo, Vector3r& hi);

/*! The Aabb of a Wall, as Bo1_Wall_Aabb, but finite in a periodic cell (spanWholePeriods):
    YADE's periodic collider loops forever on the infinite bounds of Bo1_Wall_Aabb. */
class Bo1_Wall_PeriodicAabb : public BoundFunctor {
public:
	void        go(const shared_ptr<Shape>& shape, shared_ptr<Bound>& bound, const Se3r& se3, const Body*) override;
	SkipCounter skips; // walls met in a sheared cell
	long        getSkipped() const { return skips.get(); }
	FUNCTOR1D(Wall);
	// clang-format off
	YADE_CLASS_BASE_DOC_ATTRS_CTOR_PY(Bo1_Wall_PeriodicAabb,BoundFunctor,"Creates/updates the :yref:`Aabb` of a :yref:`Wall`: infinite as :yref:`Bo1_Wall_Aabb` in an aperiodic scene; in a periodic cell, finite and covering every period along the wall's plane, as YADE's periodic :yref:`InsertionSortCollider` needs (with :yref:`allowBiggerThanPeriod<InsertionSortCollider.allowBiggerThanPeriod>`; on :yref:`Bo1_Wall_Aabb`'s infinite bounds it never returns). "
		"Not in a sheared cell: :yref:`SpheroPolyCollider` and :yref:`SpheroPolyInteractionLoop` refuse a wall there before the loop (ValueError naming the body); under another collider the wall gets no bound (it touches nothing), the first case is logged and :yref:`skipped<Bo1_Wall_PeriodicAabb.skipped>` counts them.",
		/*attrs*/,
		/*ctor*/,
		/*py*/ .add_property("skipped",&Bo1_Wall_PeriodicAabb::getSkipped,"Calls that met a wall in a sheared periodic cell: it got no bound, the first one was logged as a warning, and the run went on.")
	);
	// clang-format on
	DECLARE_LOGGER;
};
REGISTER_SERIALIZABLE(Bo1_Wall_PeriodicAabb);

} // namespace yade
