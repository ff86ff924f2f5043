// BodyChecks: the states of a body that the spheropolytope functors cannot handle, found serially,
// before YADE's parallel loops (an exception that leaves an OpenMP loop aborts the process).
//
// The functors themselves never throw: inside the loops a body or pair in such a state is skipped,
// counted (the functor's `skipped`) and reported once. These checks find the same states where the
// user made them, with an exception naming the body and the rule: spheropoly.engines() checks the
// scene it is given, and SpheroPolyCollider and SpheroPolyInteractionLoop check it, serially, at
// the first step and whenever bodies were added or removed, the cell's shear changed or a functor
// skipped something (BodyCheckSchedule).
#pragma once

#include <core/Body.hpp>
#include <core/Scene.hpp>

#include <atomic>
#include <string>

namespace yade {

// Why body b cannot take part ("" if it can): a SpheroPoly without geometry (SpheroPoly() made
// with no keywords), a Facet of zero area, a Sphere whose radius is not finite and > 0, a Wall in
// a sheared periodic cell (when `periodicWalls`: its bound comes from Bo1_Wall_PeriodicAabb).
std::string bodyProblem(const Body& b, const Scene& scene, bool periodicWalls);
// Whether some collider of the scene makes Wall bounds with Bo1_Wall_PeriodicAabb.
bool periodicWallBounds(const Scene& scene);
// Throw std::invalid_argument (ValueError in Python) naming the first invalid body, its rule, and
// how many others are invalid; `who` starts the message.
void checkBodies(const Scene& scene, bool periodicWalls, const std::string& who);

// When the bodies are due for another check: at the first step, and whenever their number, the
// cell's shear or the count of what the scene's spheropolytope functors skipped has changed since
// the last check that passed (a full check visits every body: not at every step).
class BodyCheckSchedule {
public:
	bool due(const Scene& scene) const { return key(scene) != last; }
	void passed(const Scene& scene) { last = key(scene); }

private:
	struct Key {
		long bodies = -1, skips = -1;
		bool sheared = false;
		bool operator!=(const Key& o) const { return bodies != o.bodies || skips != o.skips || sheared != o.sheared; }
	};
	static Key key(const Scene& scene);
	Key        last;
};
// The sum of what the scene's spheropolytope functors (the bound functors of its colliders, the
// Ig2 of its interaction loops) have skipped.
long functorSkips(const Scene& scene);

// The warning of a bound functor's first skip: body b, in the state `why`, gets no bound.
std::string unboundWarning(const std::string& functor, const Body* b, const std::string& why);

// The calls a functor skipped inside a parallel loop: counted; the first one is reported (by the
// caller: add() is true for it).
struct SkipCounter {
	std::atomic<long> count { 0 };
	std::atomic<bool> warned { false };
	bool              add()
	{
		++count;
		return !warned.exchange(true);
	}
	long get() const { return count.load(); }
};

} // namespace yade
