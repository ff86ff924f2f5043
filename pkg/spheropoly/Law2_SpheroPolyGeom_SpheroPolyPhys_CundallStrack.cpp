#include <pkg/spheropoly/Law2_SpheroPolyGeom_SpheroPolyPhys_CundallStrack.hpp>
#include <pkg/spheropoly/SpheroPolyInteractionLoop.hpp>

#ifdef YADE_OPENMP
#include <omp.h>
#endif

#include <core/Body.hpp>
#include <core/Interaction.hpp>
#include <core/Scene.hpp>
#include <core/State.hpp>

namespace yade {

YADE_PLUGIN((Law2_SpheroPolyGeom_SpheroPolyPhys_CundallStrack));
CREATE_LOGGER(Law2_SpheroPolyGeom_SpheroPolyPhys_CundallStrack);

namespace {
	Real spheroRadius(const Shape* s)
	{
		if (const auto* p = dynamic_cast<const SpheroPoly*>(s)) return p->radius;
		if (const auto* q = dynamic_cast<const Sphere*>(s)) return q->radius;
		return std::numeric_limits<Real>::infinity();
	}
	// Buffers of one call, per thread (the functor is shared by the threads of the interaction
	// loop): reused from call to call, so that a step allocates nothing once they have grown.
	struct Scratch {
		std::vector<Vector3r> xi, nOld, staleS, staleN, staleP;
		std::vector<Vector2i> staleK;
		std::vector<Real>     offsets, staleZero, staleOne, weightsNow;
		std::vector<char>     inherited, used;
		std::vector<int>      from;
	};
	Scratch& scratch()
	{
		thread_local Scratch s;
		return s;
	}
	// Depth, offset and weight of last step's contact j (0, 0, 1 when unknown: a stale spring, or
	// a state saved before these were kept).
	Real lastDepth(const SpheroPolyPhys& ph, std::size_t j) { return j < ph.springDepths.size() ? ph.springDepths[j] : Real(0); }
	Real lastOffset(const SpheroPolyPhys& ph, std::size_t j) { return j < ph.depthOffsets.size() ? ph.depthOffsets[j] : Real(0); }
	Real lastWeight(const SpheroPolyPhys& ph, std::size_t j) { return j < ph.springWeights.size() ? ph.springWeights[j] : Real(1); }
	// Potential of last step's normal springs that vanished loaded (all of them, or those not used),
	// each with its weight.
	Real vanishedPotential(const SpheroPolyPhys& ph, const std::vector<char>* used)
	{
		Real e = 0;
		for (std::size_t j = 0; j < ph.springKeys.size(); ++j)
			if ((!used || !(*used)[j]) && lastDepth(ph, j) > lastOffset(ph, j)) e += 0.5 * lastWeight(ph, j) * ph.kn * math::pow(lastDepth(ph, j) - lastOffset(ph, j), 2);
		return e;
	}
	// Match this step's contacts to last step's springs (into w: from, inherited, xi, nOld, used).
	void matchSprings(const SpheroPolyGeom& g, const SpheroPolyPhys& ph, const Shape* s1, const Shape* s2, Real followRadius, Scratch& w)
	{
		const int              n         = g.size();
		std::vector<Vector3r>& xi        = w.xi;
		std::vector<Vector3r>& nOld      = w.nOld;
		std::vector<char>&     inherited = w.inherited;
		std::vector<char>&     used      = w.used;
		std::vector<int>&      from      = w.from;
		xi.assign(n, Vector3r::Zero());
		nOld.assign(g.normals.begin(), g.normals.end());
		inherited.assign(n, 0);
		used.assign(ph.springKeys.size(), 0);
		from.assign(n, -1);
		for (int i = 0; i < n; ++i)
			for (std::size_t j = 0; j < ph.springKeys.size(); ++j)
				if (!used[j] && ph.springKeys[j] == g.keys[i]) {
					from[i] = int(j);
					used[j] = 1;
					break;
				}
		// The spring j nearest to contact i, within followRadius x the smaller spheroradius and with
		// a normal within 60 degrees, among those `eligible(j)` accepts; -1 if none.
		Real       follow  = -1; // computed when a contact is left without a spring by key
		const auto nearest = [&](int i, auto eligible) {
			if (follow < 0) follow = followRadius * math::min(spheroRadius(s1), spheroRadius(s2));
			Real best  = follow;
			int  found = -1;
			for (std::size_t j = 0; j < ph.springKeys.size(); ++j) {
				if (!eligible(j) || ph.springNormals[j].dot(g.normals[i]) < 0.5) continue;
				const Real d = (ph.springPoints[j] - g.points[i]).norm();
				if (d <= best) {
					best  = d;
					found = int(j);
				}
			}
			return found;
		};
		for (int i = 0; i < n; ++i) {
			if (from[i] >= 0) continue;
			// A spring no key matched: its contact vanished this step (or earlier, when stale springs
			// are kept). The nearest one is this contact's.
			from[i] = nearest(i, [&](std::size_t j) { return !used[j]; });
			if (from[i] >= 0) {
				used[from[i]] = 1;
				inherited[i]  = 1;
			}
		}
		for (int i = 0; i < n; ++i)
			if (from[i] >= 0) {
				xi[i]   = ph.springs[from[i]];
				nOld[i] = ph.springNormals[from[i]];
			}
		// A contact that starts to push (new, or of weight <= 0 until now, so with no spring) next to
		// one that pushed last step starts from a copy of that one's spring: the default set hands a
		// contact over gradually, both terms sharing it for a while, and the friction they carry
		// together must not restart from zero.
		for (int i = 0; i < n; ++i) {
			if (!(g.weight(i) > 0) || (from[i] >= 0 && lastWeight(ph, from[i]) > 0)) continue; // has its own, or a vanished neighbour's
			const int src = nearest(i, [&](std::size_t j) { return int(j) != from[i] && lastWeight(ph, j) > 0; });
			if (src >= 0) {
				xi[i]        = ph.springs[src];
				inherited[i] = 1;
			}
		}
		w.offsets.assign(n, 0);
	}
}

void Law2_SpheroPolyGeom_SpheroPolyPhys_CundallStrack::addForces(
        Body::id_t id1, Body::id_t id2, const Vector3r& f2, const Vector3r& t1, const Vector3r& t2)
{
#ifdef YADE_OPENMP
	if (threadForces) {
		const int thread = omp_get_thread_num();
		threadForces->add(thread, id1, -f2, t1);
		threadForces->add(thread, id2, f2, t2);
		return;
	}
#endif
	scene->forces.addForce(id1, -f2);
	scene->forces.addForce(id2, f2);
	scene->forces.addTorque(id1, t1);
	scene->forces.addTorque(id2, t2);
}

bool Law2_SpheroPolyGeom_SpheroPolyPhys_CundallStrack::go(shared_ptr<IGeom>& ig, shared_ptr<IPhys>& ip, Interaction* I)
{
	SpheroPolyGeom& g  = static_cast<SpheroPolyGeom&>(*ig);
	SpheroPolyPhys& ph = static_cast<SpheroPolyPhys&>(*ip);
	const Body*     b1 = Body::byId(I->getId1(), scene).get();
	const Body*     b2 = Body::byId(I->getId2(), scene).get();
	const State&    s1 = *b1->state;
	const State&    s2 = *b2->state;
	const Real      dt = scene->dt;
	const Vector3r  shift2   = scene->isPeriodic ? Vector3r(scene->cell->hSize * I->cellDist.cast<Real>()) : Vector3r::Zero();
	const Vector3r  shiftVel = scene->isPeriodic ? scene->cell->intrShiftVel(I->cellDist) : Vector3r::Zero();
	const Vector3r  x1 = s1.pos, x2 = s2.pos + shift2;
	const int       n  = g.size();
	if (n == 0) { // every contact of the pair has separated: YADE erases the interaction
		if (scene->trackEnergy) {
			const Real switched = vanishedPotential(ph, nullptr);
			if (switched > 0) scene->energy->add(switched, "contactSwitch", contactSwitchIx, /*reset*/ false);
		}
		return false;
	}

	if (fastPaths && continuesSingle(g, ph)) {
		singleCount += 1;
		return goSingle(g, ph, *b1, *b2, x1, x2, shiftVel);
	}
	// Every contact on last step's feature pair, in last step's order, none starting to push: the
	// matching below would pair contact i with spring i and keep no stale spring, so the springs
	// are updated where they are (the same operations on the same numbers, without the buffers).
	const bool inPlace = fastPaths && continuesAll(g, ph);
	if (inPlace) inPlaceCount += 1;

	// ---- match this step's contacts to last step's springs ----
	Scratch&               w         = scratch();
	std::vector<Vector3r>& xi        = w.xi;
	std::vector<Vector3r>& nOld      = w.nOld;
	std::vector<char>&     inherited = w.inherited;
	std::vector<char>&     used      = w.used;
	std::vector<int>&      from      = w.from;
	if (!inPlace) matchSprings(g, ph, b1->shape.get(), b2->shape.get(), followRadius, w);
	std::vector<Real>& offsets = inPlace ? ph.depthOffsets : w.offsets; // in place: read, then written, at contact i only

	// ---- forces ----
	const bool energy = scene->trackEnergy;
	Real       elastic = 0, visc = 0, plast = 0, switched = 0;
	Vector3r   sumN = Vector3r::Zero(), sumS = Vector3r::Zero();
	// The pair's total force on body 2 and torques on both, added to the ForceContainer once: each
	// add of YADE's parallel container writes a flag and a per-thread maximum that the other threads
	// share, so that on two threads an add per contact costs a cache-line transfer per contact.
	Vector3r force = Vector3r::Zero(), torque1 = Vector3r::Zero(), torque2 = Vector3r::Zero();
	if (ph.forces.size() != std::size_t(n)) ph.forces.resize(n); // (inline check: resize is a call)
	for (int i = 0; i < n; ++i) {
		const Vector3r& nn   = g.normals[i];
		const Vector3r& c    = g.points[i];
		const Real      d    = g.depths[i];
		Vector3r&       s    = inPlace ? ph.springs[i] : xi[i];
		const Vector3r& nO   = inPlace ? ph.springNormals[i] : nOld[i];
		const bool      inh  = !inPlace && inherited[i];
		const int       src  = inPlace ? i : from[i];
		if (inh) {
			// A spring handed over from a neighbouring feature pair: put it in the new tangent plane.
			const Real     len = s.norm();
			const Vector3r t   = s - s.dot(nn) * nn;
			s                  = t.norm() > 0 ? Vector3r(t * (len / t.norm())) : Vector3r::Zero();
		} else {
			// Rotate with the contact frame: normal change and twist (as ScGeom::rotate).
			s -= s.cross(nO.cross(nn));
			s -= s.cross((dt * 0.5 * nO.dot(s1.angVel + s2.angVel)) * nO);
		}
		const Vector3r vRel = (s2.vel + s2.angVel.cross(c - x2)) - (s1.vel + s1.angVel.cross(c - x1)) + shiftVel;
		const Real     vn   = nn.dot(vRel);
		const Vector3r vt   = vRel - vn * nn;
		s += vt * dt;
		// Normal spring on the effective depth d - offset (see offsetDeepBirths).
		Real off = 0;
		// A pair's first contacts (a new interaction: bodies that met, or were created overlapping)
		// are not switches: they push from their first depth, as in YADE's own laws.
		if (offsetDeepBirths && !ph.springKeys.empty()) {
			// How much deeper than last step the approach speed explains.
			const Real approach  = birthTolerance * math::max(Real(0), -vn) * dt;
			const bool continued = src >= 0 && lastDepth(ph, src) > 0;
			if (continued && !inh) off = lastOffset(ph, src); // the same contact
			else if (continued) {
				// Handed over from a vanished neighbour: keep its force, not more.
				const Real before = lastDepth(ph, src) - lastOffset(ph, src);
				off               = math::max(Real(0), d - before - approach);
				if (d < before) switched += 0.5 * ph.kn * (before * before - d * d);
			} else // born: as deep as the approach explains at most
				off = math::max(Real(0), d - approach);
			off = math::min(off, d);
		}
		offsets[i]    = off;
		const Real de = d - off;
		// Weight w of the contact in the pair's potential (see SpheroPolyGeom): the elastic force
		// is w kn delta. A contact of w > 0 is damped and carries friction as w contacts; one of
		// w < 0 is a correction of the elastic potential only (no damping: it would feed energy
		// in; no spring: friction acts at the contacts that push).
		const Real wt = g.weight(i);
		Real       fn = wt * ph.kn * de;
		if (wt > 0) {
			fn -= wt * ph.gammaN * vn;
			if (!allowAttraction && fn < 0) fn = 0;
		} else
			s = Vector3r::Zero();
		// Coulomb: |ks xi| <= mu w kn delta.
		const Real fsMax = wt > 0 ? ph.tangensOfFrictionAngle * wt * ph.kn * de : Real(0);
		Vector3r   fs    = -wt * ph.ks * s;
		if (fs.squaredNorm() > fsMax * fsMax) {
			const Real     ratio = fsMax / fs.norm();
			const Vector3r trial = fs;
			fs *= ratio;
			s *= ratio;
			if (energy) plast += math::max(Real(0), ((trial - fs) / (wt * ph.ks)).dot(fs));
		}
		const Real     gt = wt > 0 ? wt * ph.gammaT : Real(0);
		const Vector3r F  = fn * nn + fs - gt * vt;
		ph.forces[i]      = F;
		sumN += fn * nn;
		sumS += fs - gt * vt;
		force += F;
		torque1 += (c - x1).cross(-F);
		torque2 += (c - x2).cross(F);
		if (energy) {
			// The normal springs' potential is the pair's (kn/2 potential, added below), less what
			// an offset takes off this contact's spring.
			elastic += 0.5 * wt * ph.kn * (de * de - d * d) + (ph.ks > 0 && wt > 0 ? 0.5 * fs.squaredNorm() / (wt * ph.ks) : 0);
			if (wt > 0) visc += wt * (ph.gammaN * vn * vn + ph.gammaT * vt.squaredNorm()) * dt;
		}
	}
	ph.normalForce = sumN;
	ph.shearForce  = sumS;
	addForces(b1->id, b2->id, force, torque1, torque2);
	if (energy) elastic += 0.5 * ph.kn * g.potential;

	// Contacts of last step that vanished with their normal spring still loaded: that potential
	// leaves the system (a switch of the count-once set, or the last step of a separation).
	if (energy && !inPlace) switched += vanishedPotential(ph, &used); // (in place, none vanished)
	// ---- keep this step's springs (and, for the paper's behaviour, the stale ones after them) ----
	if (inPlace) { // springs and offsets are already in place; the rest is this step's
		ph.springNormals.assign(g.normals.begin(), g.normals.end());
		ph.springPoints.assign(g.points.begin(), g.points.end());
		ph.springDepths.assign(g.depths.begin(), g.depths.end());
		if (g.weights.empty()) ph.springWeights.assign(n, 1);
		else
			ph.springWeights.assign(g.weights.begin(), g.weights.end());
	} else {
		// Assigned in place: the vectors keep their capacity from step to step.
		w.staleS.clear();
		w.staleN.clear();
		w.staleP.clear();
		w.staleK.clear();
		if (!resetSprings)
			for (std::size_t j = 0; j < ph.springKeys.size(); ++j)
				if (!used[j]) {
					w.staleS.push_back(ph.springs[j]);
					w.staleN.push_back(ph.springNormals[j]);
					w.staleP.push_back(ph.springPoints[j]);
					w.staleK.push_back(ph.springKeys[j]);
				}
		const auto keep = [](auto& dst, const auto& now, const auto& stale) {
			dst.assign(now.begin(), now.end());
			dst.insert(dst.end(), stale.begin(), stale.end());
		};
		keep(ph.springs, xi, w.staleS);
		keep(ph.springNormals, g.normals, w.staleN);
		keep(ph.springPoints, g.points, w.staleP);
		keep(ph.springKeys, g.keys, w.staleK);
		w.staleZero.assign(w.staleK.size(), 0); // stale springs touch again as new contacts
		keep(ph.springDepths, g.depths, w.staleZero);
		keep(ph.depthOffsets, offsets, w.staleZero);
		w.staleOne.assign(w.staleK.size(), 1);
		if (g.weights.empty()) w.weightsNow.assign(n, 1);
		keep(ph.springWeights, g.weights.empty() ? w.weightsNow : g.weights, w.staleOne);
	}

	if (energy) {
		scene->energy->add(elastic, "elastPotential", elastPotentialIx, /*reset*/ true);
		if (visc > 0) scene->energy->add(visc, "viscDamp", viscDampIx, /*reset*/ false);
		if (plast > 0) scene->energy->add(plast, "plastDissip", plastDissipIx, /*reset*/ false);
		if (switched > 0) scene->energy->add(switched, "contactSwitch", contactSwitchIx, /*reset*/ false);
	}
	return true;
}

// ---- the fast path of a pair with one contact on an unchanged feature pair ----
// (a sphere on a sphere or a wall, a vertex resting on a face): what the general loop above does
// for a contact that kept its key, without the matching, the scratch buffers and the stale
// springs; the same operations in the same order, so the same numbers.

bool Law2_SpheroPolyGeom_SpheroPolyPhys_CundallStrack::continuesAll(const SpheroPolyGeom& g, const SpheroPolyPhys& ph)
{
	// (What the general loop's matching would give: contact i takes spring i by key, none is left
	// without one, none starts to push (weight > 0 now, <= 0 last step: it would look for a
	// neighbour's spring), no spring is left over; every spring list of that length.)
	const std::size_t n = g.keys.size();
	if (ph.springKeys.size() != n || ph.springs.size() != n || ph.springNormals.size() != n || ph.springPoints.size() != n || ph.springDepths.size() != n
	    || ph.depthOffsets.size() != n || ph.springWeights.size() != n)
		return false;
	for (std::size_t i = 0; i < n; ++i)
		if (ph.springKeys[i] != g.keys[i] || (g.weight(int(i)) > 0 && !(ph.springWeights[i] > 0))) return false;
	return true;
}

bool Law2_SpheroPolyGeom_SpheroPolyPhys_CundallStrack::continuesSingle(const SpheroPolyGeom& g, const SpheroPolyPhys& ph)
{
	// (A spring of depth 0 is a stale one, touching again: the general loop's birth. A weight
	// other than 1, now or last step, is a hand-over of the default set: the general loop.)
	return g.size() == 1 && ph.springKeys.size() == 1 && ph.springKeys[0] == g.keys[0] && ph.springs.size() == 1 && ph.springNormals.size() == 1
	        && ph.springPoints.size() == 1 && ph.springDepths.size() == 1 && ph.depthOffsets.size() == 1 && ph.springDepths[0] > 0 && g.weight(0) == 1
	        && ph.springWeights.size() == 1 && ph.springWeights[0] == 1;
}

bool Law2_SpheroPolyGeom_SpheroPolyPhys_CundallStrack::goSingle(
        const SpheroPolyGeom& g, SpheroPolyPhys& ph, const Body& b1, const Body& b2, const Vector3r& x1, const Vector3r& x2, const Vector3r& shiftVel)
{
	const State&    s1   = *b1.state;
	const State&    s2   = *b2.state;
	const Real      dt   = scene->dt;
	const Vector3r& nn   = g.normals[0];
	const Vector3r& c    = g.points[0];
	const Real      d    = g.depths[0];
	const Vector3r& nOld = ph.springNormals[0];
	Vector3r        s    = ph.springs[0];
	// Rotate with the contact frame, then the tangential increment.
	s -= s.cross(nOld.cross(nn));
	s -= s.cross((dt * 0.5 * nOld.dot(s1.angVel + s2.angVel)) * nOld);
	const Vector3r vRel = (s2.vel + s2.angVel.cross(c - x2)) - (s1.vel + s1.angVel.cross(c - x1)) + shiftVel;
	const Real     vn   = nn.dot(vRel);
	const Vector3r vt   = vRel - vn * nn;
	s += vt * dt;
	const Real off = offsetDeepBirths ? math::min(ph.depthOffsets[0], d) : Real(0); // the same contact keeps its offset
	const Real de  = d - off;
	Real       fn  = ph.kn * de - ph.gammaN * vn;
	if (!allowAttraction && fn < 0) fn = 0;
	const Real fsMax = ph.tangensOfFrictionAngle * ph.kn * de;
	Vector3r   fs    = -ph.ks * s;
	Real       plast = 0;
	if (fs.squaredNorm() > fsMax * fsMax) {
		const Real     ratio = fsMax / fs.norm();
		const Vector3r trial = fs;
		fs *= ratio;
		s *= ratio;
		plast = math::max(Real(0), ((trial - fs) / ph.ks).dot(fs));
	}
	const Vector3r F = fn * nn + fs - ph.gammaT * vt;
	if (ph.forces.size() != 1) ph.forces.resize(1);
	ph.forces[0]        = F;
	ph.normalForce      = fn * nn;
	ph.shearForce       = fs - ph.gammaT * vt;
	ph.springs[0]       = s;
	ph.springNormals[0] = nn;
	ph.springPoints[0]  = c;
	ph.springDepths[0]  = d;
	ph.depthOffsets[0]  = off;
	addForces(b1.id, b2.id, F, (c - x1).cross(-F), (c - x2).cross(F));
	if (scene->trackEnergy) { // no contact vanished, none switched
		// The pair's potential, as the general loop books it (less what an offset takes off).
		scene->energy->add(0.5 * ph.kn * (g.potential + de * de - d * d) + (ph.ks > 0 ? 0.5 * fs.squaredNorm() / ph.ks : 0), "elastPotential", elastPotentialIx, /*reset*/ true);
		const Real visc = (ph.gammaN * vn * vn + ph.gammaT * vt.squaredNorm()) * dt;
		if (visc > 0) scene->energy->add(visc, "viscDamp", viscDampIx, /*reset*/ false);
		if (plast > 0) scene->energy->add(plast, "plastDissip", plastDissipIx, /*reset*/ false);
	}
	return true;
}

} // namespace yade
