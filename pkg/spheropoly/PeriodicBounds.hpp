// Bounds of bodies bigger than the period of a periodic cell (floors, walls), in the form that
// YADE's InsertionSortCollider (allowBiggerThanPeriod) handles; see doc/peers.md.
#pragma once
#include <core/Dispatching.hpp>
#include <core/Scene.hpp>
#include <core/Shape.hpp>
#include <pkg/common/Wall.hpp>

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
	void go(const shared_ptr<Shape>& shape, shared_ptr<Bound>& bound, const Se3r& se3, const Body*) override;
	FUNCTOR1D(Wall);
	// clang-format off
	YADE_CLASS_BASE_DOC(Bo1_Wall_PeriodicAabb,BoundFunctor,"Creates/updates the :yref:`Aabb` of a :yref:`Wall`: infinite as :yref:`Bo1_Wall_Aabb` in an aperiodic scene; in a periodic cell, finite and covering every period along the wall's plane, as YADE's periodic :yref:`InsertionSortCollider` needs (with :yref:`allowBiggerThanPeriod<InsertionSortCollider.allowBiggerThanPeriod>`; on :yref:`Bo1_Wall_Aabb`'s infinite bounds it never returns). Not in a sheared cell.");
	// clang-format on
};
REGISTER_SERIALIZABLE(Bo1_Wall_PeriodicAabb);

} // namespace yade
