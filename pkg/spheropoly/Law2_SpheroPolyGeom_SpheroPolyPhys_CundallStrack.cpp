#include <pkg/spheropoly/Law2_SpheroPolyGeom_SpheroPolyPhys_CundallStrack.hpp>
#include <pkg/spheropoly/SpheroPolyInteractionLoop.hpp>

#ifdef YADE_OPENMP
#include <omp.h>
#endif

#include <core/Body.hpp>
#include <core/Interaction.hpp>
#include <core/Scene.hpp>
#include <core/State.hpp>

#include <spheropoly/kernel/ContactForce.hpp>

namespace yade {

YADE_PLUGIN((Law2_SpheroPolyGeom_SpheroPolyPhys_CundallStrack));
CREATE_LOGGER(Law2_SpheroPolyGeom_SpheroPolyPhys_CundallStrack);

namespace {
	// A Wall or Facet does not bound how far a contact is followed: the other body does.
	Real spheroRadius(const Shape* s) { return roundingRadius(s, std::numeric_limits<Real>::infinity()); }
	// Buffers of one call, per thread (the functor is shared by the threads of the interaction
	// loop): reused from call to call, so that a step allocates nothing once they have grown.
	// Per physical contact c: its terms' elastic force, the weighted normals and points of its
	// terms of positive weight, its share of the potential, its weight, its representative term
	// (the one of largest w delta: its key names the contact's spring), its spring and where the
	// spring came from.
	struct Scratch {
		std::vector<Vector3r> elastic, push, point, spring, nOld;
		std::vector<Real>     pointWeight, phi, weight, repForce, offsets;
		std::vector<int>      rep, count, from;
		std::vector<char>     fresh, used;
		std::vector<Vector3r> staleS, staleN, staleP;
		std::vector<Vector2i> staleK;
	};
	Scratch& scratch()
	{
		thread_local Scratch s;
		return s;
	}
	// Depth, offset and weight of last step's contact j (0, 0, 1 when unknown: a stale spring, or
	// a saved state that holds none of them).
	Real lastDepth(const SpheroPolyPhys& ph, std::size_t j) { return j < ph.springDepths.size() ? ph.springDepths[j] : Real(0); }
	Real lastOffset(const SpheroPolyPhys& ph, std::size_t j) { return j < ph.depthOffsets.size() ? ph.depthOffsets[j] : Real(0); }
	Real lastWeight(const SpheroPolyPhys& ph, std::size_t j) { return j < ph.springWeights.size() ? ph.springWeights[j] : Real(1); }
	// Potential of last step's contacts that vanished loaded (all of them, or those not used):
	// each contact's share w kn (delta - offset)^2 / 2 (see springDepths).
	Real vanishedPotential(const SpheroPolyPhys& ph, const std::vector<char>* used)
	{
		Real e = 0;
		for (std::size_t j = 0; j < ph.springKeys.size(); ++j)
			if ((!used || !(*used)[j]) && lastDepth(ph, j) > lastOffset(ph, j))
				e += 0.5 * lastWeight(ph, j) * ph.kn * math::pow(lastDepth(ph, j) - lastOffset(ph, j), 2);
		return e;
	}
	spheropoly::ContactLaw<Real> lawOf(const SpheroPolyPhys& ph, bool allowAttraction)
	{
		spheropoly::ContactLaw<Real> law;
		law.kn              = ph.kn;
		law.ks              = ph.ks;
		law.mu              = ph.tangensOfFrictionAngle;
		law.gammaN          = ph.gammaN;
		law.gammaT          = ph.gammaT;
		law.allowAttraction = allowAttraction;
		return law;
	}
}

void Law2_SpheroPolyGeom_SpheroPolyPhys_CundallStrack::addForces(Body::id_t id1, Body::id_t id2, const Vector3r& f2, const Vector3r& t1, const Vector3r& t2)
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
	SpheroPolyGeom& g        = static_cast<SpheroPolyGeom&>(*ig);
	SpheroPolyPhys& ph       = static_cast<SpheroPolyPhys&>(*ip);
	const Body*     b1       = Body::byId(I->getId1(), scene).get();
	const Body*     b2       = Body::byId(I->getId2(), scene).get();
	const State&    s1       = *b1->state;
	const State&    s2       = *b2->state;
	const Real      dt       = scene->dt;
	const Vector3r  shift2   = scene->isPeriodic ? Vector3r(scene->cell->hSize * I->cellDist.cast<Real>()) : Vector3r::Zero();
	const Vector3r  shiftVel = scene->isPeriodic ? scene->cell->intrShiftVel(I->cellDist) : Vector3r::Zero();
	const Vector3r  x1 = s1.pos, x2 = s2.pos + shift2;
	const int       n = g.size();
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

	// ---- the physical contacts: their terms, and the term whose key names each one's spring ----
	Scratch&   w     = scratch();
	const int  nc    = g.contactCount();
	const auto zero3 = Vector3r::Zero();
	w.elastic.assign(nc, zero3);
	w.push.assign(nc, zero3);
	w.point.assign(nc, zero3);
	w.pointWeight.assign(nc, 0);
	w.phi.assign(nc, 0);
	w.weight.assign(nc, 0);
	w.repForce.assign(nc, -1);
	w.rep.assign(nc, -1);
	w.count.assign(nc, 0);
	for (int i = 0; i < n; ++i) {
		const int  c = g.component(i);
		const Real f = math::abs(g.weight(i)) * g.depths[i];
		++w.count[c];
		if (f > w.repForce[c]) {
			w.repForce[c] = f;
			w.rep[c]      = i;
		}
	}

	// ---- each contact's spring: last step's by key (several merged: their sum), else a vanished
	// contact's nearby (a contact moving across feature pairs), else a new one ----
	w.spring.assign(nc, zero3);
	w.nOld.resize(nc);
	w.fresh.assign(nc, 0);
	w.from.assign(nc, -1);
	w.used.assign(ph.springKeys.size(), 0);
	// Every contact on last step's spring of the same index, and no other spring: in place.
	bool inPlace
	        = fastPaths && ph.springKeys.size() == std::size_t(nc) && ph.springs.size() == std::size_t(nc) && ph.springNormals.size() == std::size_t(nc);
	for (int c = 0; c < nc && inPlace; ++c)
		inPlace = ph.springKeys[c] == g.keys[w.rep[c]] && lastDepth(ph, c) > 0;
	if (inPlace) {
		inPlaceCount += 1;
		for (int c = 0; c < nc; ++c) {
			w.spring[c] = ph.springs[c];
			w.nOld[c]   = ph.springNormals[c];
			w.from[c]   = c;
			w.used[c]   = 1;
		}
	} else {
		for (std::size_t j = 0; j < ph.springKeys.size(); ++j)
			for (int i = 0; i < n; ++i)
				if (ph.springKeys[j] == g.keys[i]) {
					const int c = g.component(i);
					w.used[j]   = 1;
					if (w.from[c] < 0) {
						w.from[c]   = int(j);
						w.spring[c] = ph.springs[j];
						w.nOld[c]   = ph.springNormals[j];
					} else { // contacts that merged: their springs add up (then put into the new plane)
						w.spring[c] += ph.springs[j];
						w.fresh[c] = 1;
					}
					break;
				}
		Real follow = -1; // computed when a contact is left without a spring by key
		for (int c = 0; c < nc; ++c) {
			if (w.from[c] >= 0) continue;
			if (follow < 0) follow = followRadius * math::min(spheroRadius(b1->shape.get()), spheroRadius(b2->shape.get()));
			const int i     = w.rep[c];
			Real      best  = follow;
			int       found = -1;
			for (std::size_t j = 0; j < ph.springKeys.size(); ++j) {
				if (w.used[j] || ph.springNormals[j].dot(g.normals[i]) < 0.5) continue;
				const Real d = (ph.springPoints[j] - g.points[i]).norm();
				if (d <= best) {
					best  = d;
					found = int(j);
				}
			}
			if (found >= 0) {
				w.used[found] = 1;
				w.from[c]     = found;
				w.spring[c]   = ph.springs[found];
				w.nOld[c]     = ph.springNormals[found];
				w.fresh[c]    = 1;
			} else
				w.nOld[c] = g.normals[i];
		}
	}

	// ---- the terms' elastic forces: w kn (delta - offset) n, the gradient of the pair's potential ----
	const bool energy  = scene->trackEnergy;
	Real       elastic = 0, visc = 0, plast = 0, switched = 0;
	// The pair's total force on body 2 and torques on both, added to the ForceContainer once: each
	// add of YADE's parallel container writes a flag and a per-thread maximum that the other threads
	// share, so that on two threads an add per contact costs a cache-line transfer per contact.
	Vector3r force = zero3, torque1 = zero3, torque2 = zero3;
	if (ph.forces.size() != std::size_t(n)) ph.forces.resize(n); // (inline check: resize is a call)
	w.offsets.assign(nc, 0);
	for (int i = 0; i < n; ++i) {
		const Vector3r& nn = g.normals[i];
		const Vector3r& x  = g.points[i];
		const Real      d  = g.depths[i];
		const Real      wt = g.weight(i);
		const int       c  = g.component(i);
		// Normal spring on the effective depth d - offset (see offsetDeepBirths; a contact of one
		// term only). A pair's first contacts (a new interaction: bodies that met, or were created
		// overlapping) are not switches: they push from their first depth, as in YADE's own laws.
		Real off = 0;
		if (offsetDeepBirths && w.count[c] == 1 && !ph.springKeys.empty()) {
			const int      src       = w.from[c];
			const Vector3r vRel      = (s2.vel + s2.angVel.cross(x - x2)) - (s1.vel + s1.angVel.cross(x - x1)) + shiftVel;
			const Real     approach  = birthTolerance * math::max(Real(0), -nn.dot(vRel)) * dt; // deeper than last step by the approach speed
			const bool     continued = src >= 0 && lastDepth(ph, src) > 0;
			if (continued && !w.fresh[c]) off = lastOffset(ph, src); // the same contact
			else if (continued) {
				// Handed over from a vanished neighbour: keep its force, not more.
				const Real before = lastDepth(ph, src) - lastOffset(ph, src);
				off               = math::max(Real(0), d - before - approach);
				if (d < before) switched += 0.5 * ph.kn * (before * before - d * d);
			} else // born: as deep as the approach explains at most
				off = math::max(Real(0), d - approach);
			off          = math::min(off, d);
			w.offsets[c] = off;
		}
		const Real     de = d - off;
		const Vector3r F  = (wt * ph.kn * de) * nn;
		ph.forces[i]      = F;
		force += F;
		torque1 += (x - x1).cross(-F);
		torque2 += (x - x2).cross(F);
		w.elastic[c] += F;
		w.phi[c] += wt * de * de;
		w.weight[c] += wt;
		if (wt > 0) {
			w.push[c] += (wt * d) * nn;
			w.point[c] += (wt * d) * x;
			w.pointWeight[c] += wt * d;
		}
		if (energy) elastic += 0.5 * wt * ph.kn * (de * de - d * d); // what an offset takes off the pair's potential
	}
	if (energy) elastic += 0.5 * ph.kn * g.potential;

	// ---- each physical contact's dashpots and friction (one Coulomb limit per contact) ----
	const spheropoly::ContactLaw<Real> law = lawOf(ph, allowAttraction);
	if (ph.loads.size() != std::size_t(nc)) ph.loads.resize(nc);
	if (ph.shears.size() != std::size_t(nc)) ph.shears.resize(nc);
	Vector3r sumN = zero3, sumS = zero3;
	for (int c = 0; c < nc; ++c) {
		const int r = w.rep[c];
		// The contact's point: its terms' of positive weight, weighted by w delta (a term's own).
		const Vector3r xc   = w.count[c] > 1 && w.pointWeight[c] > 0 ? Vector3r(w.point[c] / w.pointWeight[c]) : Vector3r(g.points[r]);
		const Vector3r vRel = (s2.vel + s2.angVel.cross(xc - x2)) - (s1.vel + s1.angVel.cross(xc - x1)) + shiftVel;
		const Vector3r push = w.pointWeight[c] > 0 ? w.push[c] : Vector3r(g.depths[r] * g.normals[r]);
		const auto     resp = spheropoly::contactResponse(
                        law, w.elastic[c], push, vRel, w.spring[c], w.nOld[c], w.nOld[c].dot(s1.angVel + s2.angVel), bool(w.fresh[c]), dt);
		const Vector3r F = resp.damper + resp.shear;
		force += F;
		torque1 += (xc - x1).cross(-F);
		torque2 += (xc - x2).cross(F);
		sumN += resp.load * resp.normal;
		sumS += resp.shear;
		ph.loads[c]  = resp.load;
		ph.shears[c] = resp.shear;
		w.nOld[c]    = resp.normal; // (kept as the spring's normal below)
		w.point[c]   = xc;
		if (energy) {
			elastic += resp.shearEnergy;
			visc += resp.viscous;
			plast += resp.slip;
		}
	}
	ph.normalForce = sumN;
	ph.shearForce  = sumS;
	addForces(b1->id, b2->id, force, torque1, torque2);

	// Contacts of last step that vanished with their normal spring still loaded: that potential
	// leaves the system (a switch of the Voronoi set, or the last step of a separation).
	if (energy) switched += vanishedPotential(ph, &w.used);

	// ---- keep this step's springs, one per contact (and, for the paper's behaviour, the stale
	// ones after them) ----
	w.staleS.clear();
	w.staleN.clear();
	w.staleP.clear();
	w.staleK.clear();
	if (!resetSprings)
		for (std::size_t j = 0; j < ph.springKeys.size(); ++j)
			if (!w.used[j]) {
				w.staleS.push_back(ph.springs[j]);
				w.staleN.push_back(ph.springNormals[j]);
				w.staleP.push_back(ph.springPoints[j]);
				w.staleK.push_back(ph.springKeys[j]);
			}
	const std::size_t ns = std::size_t(nc) + w.staleK.size();
	ph.springs.resize(ns);
	ph.springNormals.resize(ns);
	ph.springPoints.resize(ns);
	ph.springKeys.resize(ns);
	ph.springDepths.resize(ns);
	ph.depthOffsets.resize(ns);
	ph.springWeights.resize(ns);
	for (int c = 0; c < nc; ++c) {
		ph.springs[c]       = w.spring[c];
		ph.springNormals[c] = w.nOld[c];
		ph.springPoints[c]  = w.point[c];
		ph.springKeys[c]    = g.keys[w.rep[c]];
		// The depth of one term of the contact's weight and share of the potential.
		ph.springWeights[c] = w.weight[c];
		ph.springDepths[c]  = w.weight[c] > 0 && w.phi[c] > 0 ? math::sqrt(w.phi[c] / w.weight[c]) + w.offsets[c] : Real(0);
		ph.depthOffsets[c]  = w.offsets[c];
	}
	for (std::size_t k = 0; k < w.staleK.size(); ++k) { // stale springs touch again as new contacts
		const std::size_t j = std::size_t(nc) + k;
		ph.springs[j]       = w.staleS[k];
		ph.springNormals[j] = w.staleN[k];
		ph.springPoints[j]  = w.staleP[k];
		ph.springKeys[j]    = w.staleK[k];
		ph.springDepths[j]  = 0;
		ph.depthOffsets[j]  = 0;
		ph.springWeights[j] = 1;
	}

	if (energy) {
		scene->energy->add(elastic, "elastPotential", elastPotentialIx, /*reset*/ true);
		if (visc != 0) scene->energy->add(visc, "viscDamp", viscDampIx, /*reset*/ false);
		if (plast > 0) scene->energy->add(plast, "plastDissip", plastDissipIx, /*reset*/ false);
		if (switched > 0) scene->energy->add(switched, "contactSwitch", contactSwitchIx, /*reset*/ false);
	}
	return true;
}

// ---- the fast path of a pair with one contact on an unchanged feature pair ----
// (a sphere on a sphere or a wall, a vertex resting on a face): what the general loop above does
// for a contact that kept its key, without the matching, the scratch buffers and the stale
// springs; the same operations in the same order, so the same numbers.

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
	const Vector3r& nn   = g.normals[0];
	const Vector3r& x    = g.points[0];
	const Real      d    = g.depths[0];
	const Real      wt   = g.weight(0);                                                   // (1)
	const Real      off  = offsetDeepBirths ? math::min(ph.depthOffsets[0], d) : Real(0); // the same contact keeps its offset
	const Real      de   = d - off;
	const Vector3r  Fe   = (wt * ph.kn * de) * nn;
	const Vector3r  vRel = (s2.vel + s2.angVel.cross(x - x2)) - (s1.vel + s1.angVel.cross(x - x1)) + shiftVel;
	Vector3r        s    = ph.springs[0];
	const auto      resp = spheropoly::contactResponse(
                lawOf(ph, allowAttraction),
                Fe,
                Vector3r((wt * d) * nn),
                vRel,
                s,
                ph.springNormals[0],
                ph.springNormals[0].dot(s1.angVel + s2.angVel),
                false,
                scene->dt);
	const Vector3r Fr = resp.damper + resp.shear;
	const Vector3r F  = Fe + Fr;
	if (ph.forces.size() != 1) ph.forces.resize(1);
	if (ph.loads.size() != 1) ph.loads.resize(1);
	if (ph.shears.size() != 1) ph.shears.resize(1);
	ph.forces[0]        = Fe;
	ph.loads[0]         = resp.load;
	ph.shears[0]        = resp.shear;
	ph.normalForce      = resp.load * resp.normal;
	ph.shearForce       = resp.shear;
	ph.springs[0]       = s;
	ph.springNormals[0] = resp.normal;
	ph.springPoints[0]  = x;
	ph.springDepths[0]  = d;
	ph.depthOffsets[0]  = off;
	// (Summed as the general loop sums them: the elastic part, then the contact's.)
	addForces(b1.id, b2.id, F, Vector3r((x - x1).cross(-Fe) + (x - x1).cross(-Fr)), Vector3r((x - x2).cross(Fe) + (x - x2).cross(Fr)));
	if (scene->trackEnergy) { // no contact vanished, none switched
		// The pair's potential, as the general loop books it (less what an offset takes off).
		scene->energy->add(
		        0.5 * wt * ph.kn * (de * de - d * d) + 0.5 * ph.kn * g.potential + resp.shearEnergy,
		        "elastPotential",
		        elastPotentialIx,
		        /*reset*/ true);
		if (resp.viscous != 0) scene->energy->add(resp.viscous, "viscDamp", viscDampIx, /*reset*/ false);
		if (resp.slip > 0) scene->energy->add(resp.slip, "plastDissip", plastDissipIx, /*reset*/ false);
	}
	return true;
}

} // namespace yade
