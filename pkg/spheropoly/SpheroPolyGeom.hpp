// SpheroPolyGeom: one IGeom per body pair holding every feature contact of the pair, and the
// Ig2 functors that fill it: spheropolytope against spheropolytope, YADE Sphere, Wall and Facet.
// The geometry is the kernel's (kernel/FeatureContacts.hpp); these classes only pose the bodies,
// call it, and convert to world coordinates.
#pragma once

#include <lib/base/openmp-accu.hpp>
#include <core/Dispatching.hpp>
#include <core/IGeom.hpp>
#include <pkg/common/Facet.hpp>
#include <pkg/common/Sphere.hpp>
#include <pkg/common/Wall.hpp>
#include <pkg/spheropoly/SpheroPoly.hpp>

#include <spheropoly/kernel/FeatureContacts.hpp>

#include <atomic>

namespace yade {

class SpheroPolyGeom : public IGeom {
public:
	virtual ~SpheroPolyGeom();
	int  size() const { return int(depths.size()); }
	void clear()
	{
		points.clear();
		normals.clear();
		depths.clear();
		keys.clear();
		weights.clear();
		components.clear();
		potential = 0;
	}
	// Weight of contact i (1 when the list is absent: a saved state that holds no weights).
	Real weight(int i) const { return i < int(weights.size()) ? weights[i] : Real(1); }
	// Physical contact of term i, and how many there are (each term its own when the list is
	// absent: a saved state that holds no contacts; labels run 0, 1, ... in order of first term).
	int component(int i) const { return i < int(components.size()) ? components[i] : i; }
	int contactCount() const
	{
		int m = components.size() == depths.size() ? 0 : size();
		for (int c : components)
			m = std::max(m, c + 1);
		return m;
	}
	// Proxies of non-SpheroPoly shapes (Sphere, Facet), built once per interaction.
	std::shared_ptr<const SpheroPoly::Core> proxy;
	Real                                    proxyRadius = -1;
	spheropoly::CandidateCache<Real>        cache; // candidate features, reused while the pair moves less than its margin
	long                                    cacheRefreshes() const { return cache.refresh; }
	long                                    cacheReuses() const { return cache.reuse; }
	long                                    gapRejections() const { return cache.rejected; }
	long                                    termRefreshes() const { return cache.termRefresh; }
	long                                    termReuses() const { return cache.termReuse; }

	// clang-format off
	YADE_CLASS_BASE_DOC_ATTRS_CTOR_PY(SpheroPolyGeom,IGeom,
		"All feature contacts between two bodies, at least one a :yref:`SpheroPoly`: one entry per contact in each list. "
		"The normal points from body 1 to body 2; the depth is $\\delta=R_1+R_2-d$ with $d$ the distance of the closest points of the cores; "
		"the point lies on the radical plane of the two spheres centred at the closest points [GalindoTorres2009]_. "
		"Each key names the feature pair: ``(id1, id2)`` with ``id >> 29`` the feature type (0 vertex, 1 edge, 2 face) and ``id & 0x1fffffff`` its index in the shape; "
		"it persists while the contact stays on the same features and carries the tangential spring. "
		"Each contact has a weight $w$: contact $i$ pushes with $w_i k_n\\delta_i$, and these forces are the gradient of the pair's elastic potential $k_n\\Phi/2$ (:yref:`potential<SpheroPolyGeom.potential>`). "
		"In the default count-once set the weights come from an inclusion-exclusion over the feature pairs: integers, fractional where one term hands over to another, negative for a correction where two contacts share a boundary pair; in the paper set they are all 1 and $\\Phi=\\sum_i\\delta_i^2$. See doc/contact-model.md.",
		((vector<Vector3r>,points,,Attr::readonly,"Contact points (world frame) [m]."))
		((vector<Vector3r>,normals,,Attr::readonly,"Unit normals, from body 1 to body 2."))
		((vector<Real>,depths,,Attr::readonly,"Overlap depths $\\delta>0$ [m]."))
		((vector<Vector2i>,keys,,Attr::readonly,"Feature-pair keys (see the class description)."))
		((vector<Real>,weights,,Attr::readonly,"Weight of each contact in the pair's potential (see the class description)."))
		((vector<int>,components,,Attr::readonly,"Physical contact of each feature contact (term): in the default set the terms that the inclusion-exclusion links (a term and the boundary terms its excess is measured over) are one physical contact, with one normal load, one dashpot and one Coulomb limit (:yref:`SpheroPolyPhys.loads`, :yref:`SpheroPolyPhys.shears`); numbered 0, 1, ... in the order of each one's first term. In the paper and Voronoi sets every term is its own."))
		((Real,potential,0,Attr::readonly,"The pair's elastic potential divided by $k_n/2$ [m²]: $\\sum_i\\delta_i^2$ in the paper set, the inclusion-exclusion sum in the default set (see the class description)."))
		((int,deepContacts,0,Attr::readonly,"Contacts of this step whose depth reached the smaller spheroradius (the cores may pass through each other: reduce the time step).")),
		/*ctor*/ createIndex();,
		/*py*/ .add_property("nContacts",&SpheroPolyGeom::size,"Number of feature contacts.")
		.add_property("cacheRefreshes",&SpheroPolyGeom::cacheRefreshes,"How many steps selected the candidate features anew (see :yref:`Ig2_SpheroPoly_Base.candidateMargin`).")
		.add_property("cacheReuses",&SpheroPolyGeom::cacheReuses,"How many steps reused the candidate features.")
		.add_property("termRefreshes",&SpheroPolyGeom::termRefreshes,"How many steps searched the feature pairs and kept those within reach (see :yref:`Ig2_SpheroPoly_Base.termMargin`).")
		.add_property("termReuses",&SpheroPolyGeom::termReuses,"How many steps evaluated only the kept feature pairs.")
		.add_property("gapRejections",&SpheroPolyGeom::gapRejections,"How many steps found no contact possible from the gap of the vertex supports along one axis (last best axis, centre line, face normals), before any feature test.")
	);
	// clang-format on
	REGISTER_CLASS_INDEX(SpheroPolyGeom, IGeom);
};
REGISTER_SERIALIZABLE(SpheroPolyGeom);

// Common part of the Ig2 functors: the contact-set option, the deep-overlap report, and the
// conversion of kernel contacts (in body 1's frame) to the world.
class Ig2_SpheroPoly_Base : public IGeomFunctor {
public:
	spheropoly::ContactSet set() const { return setId; }
	spheropoly::ContactSet setId          = spheropoly::ContactSet::Unique;                // from contactSet
	Real                   lastBlend      = spheropoly::ContactTolerances::exclusionBlend; // the last valid handoverBlend
	Real                   lastTermMargin = spheropoly::ContactTolerances::termMargin;     // the last valid termMargin
	void                   postLoad(Ig2_SpheroPoly_Base&);
	int                    getDeep() const { return deepCount.get(); }
	void                   resetDeep() { deepCount.reset(); }
	OpenMPAccumulator<int> deepCount;
	std::atomic<bool>      warned { false }; // the deep-overlap warning was given
	SkipCounter            skips;            // pairs skipped: a body in a state no functor handles
	long                   getSkipped() const { return skips.get(); }
	// Non-symmetric functors: put the interaction in the functor's order, then dispatch.
	bool goReverse(
	        const shared_ptr<Shape>&       s1,
	        const shared_ptr<Shape>&       s2,
	        const State&                   state1,
	        const State&                   state2,
	        const Vector3r&                shift2,
	        const bool&                    force,
	        const shared_ptr<Interaction>& I) override;

protected:
	// Run the narrow phase of A (pose 1) against B (pose 2) and store world-frame contacts in g.
	// Computes in the frame of the much larger body, or else of the one with more vertices
	// (spheropoly::poseInFirst); the other one is transformed.
	bool
	collide(const SpheroPoly::Core& A,
	        const SpheroPoly::Core& B,
	        const Vector3r&         pos1,
	        const Quaternionr&      ori1,
	        const Vector3r&         pos2,
	        const Quaternionr&      ori2,
	        SpheroPolyGeom&         g,
	        bool                    force,
	        bool                    countDeep,
	        const IPhys*            law = nullptr); // the pair's physics, whose Law2 data is prefetched
	// Count this step's deep contacts of g; warn once per functor.
	void reportDeep(const SpheroPolyGeom& g);
	// Skip the pair of I (no exception may leave YADE's parallel loop): count it, warn for the
	// first one naming the bodies and `why`; returns false (no geometry).
	bool skip(const Interaction& I, const std::string& why);

public:
	// clang-format off
	YADE_CLASS_BASE_DOC_ATTRS_CTOR_PY(Ig2_SpheroPoly_Base,IGeomFunctor,"Common base of the spheropolytope Ig2 functors (not used directly).",
		((string,contactSet,"unique",Attr::triggerPostLoad,"Which feature contacts are summed: ``'unique'`` (default): each physical contact counted once, by inclusion-exclusion over the vertex-vertex, vertex-edge, edge-edge and vertex-face pairs, with a potential that is continuous in the poses (elastic collisions conserve energy) and forces that are its gradient; ``'paper'``: the published sum of every edge-edge, vertex-face and face-vertex pair (with vertex-edge and vertex-vertex pairs for shapes without faces), duplicates included, as in [GalindoTorres2009]_; ``'voronoi'``: a count-once set of hard Voronoi-region rules, for comparison (its terms appear and vanish at finite depth: elastic collisions gain energy). See doc/contact-model.md."))
		((Real,handoverBlend,spheropoly::ContactTolerances::exclusionBlend,Attr::triggerPostLoad,"Default contact set: where one feature term hands over to another (a vertex leaving a face for its edge), the excess of the term is rounded over this relative band, so that the potential is C1 and the integrator's energy error stays second order in the time step; there the term counts up to handoverBlend x 4/27 of its depth squared less. 0: the sharp rule, exactly once but with a kink at each hand-over. In [0, 1)."))
		((bool,paperSet,false,(Attr::readonly | Attr::noSave),"True when :yref:`contactSet<Ig2_SpheroPoly_Base.contactSet>` is ``'paper'``."))
		((bool,warnDeep,true,,"Log a warning (once per functor) when a contact's depth reaches the smaller spheroradius."))
		((Real,candidateMargin,spheropoly::ContactTolerances::candidateMargin,,"Candidate features of a pair are selected with a margin of candidateMargin x (R1 + R2) and reused, Verlet-style, until some point of one body has moved (translation and rotation) by the margin relative to the other. 0 selects them anew at every step."))
		((Real,termMargin,spheropoly::ContactTolerances::termMargin,Attr::triggerPostLoad,"The feature pairs of an interaction closer than (1 + termMargin) x (R1 + R2) are kept, and only they are evaluated, until some point of one body has moved (translation and rotation) by termMargin x (R1 + R2) relative to the other: no other pair can touch meanwhile, so the contacts are those of a full search, found for a fraction of its cost (a resting or slowly moving pair replays a list of a few pairs). 0: search every step. Finite and >= 0."))
		((int,cacheMinFeatures,spheropoly::ContactTolerances::cacheMinFeatures,,"The candidate cache is used when the two bodies have together at least this many features (vertices + edges + faces); smaller pairs select their candidates anew at every step, which is cheaper than testing the wider cached set."))
		((bool,cullFeatures,true,,"Reject features outside the other body's bounding sphere before any distance query (False: test every feature pair; for benchmarks).")),
		/*ctor*/,
		/*py*/ .add_property("deepOverlaps",&Ig2_SpheroPoly_Base::getDeep,"Number of contacts, summed over steps, whose depth reached the smaller spheroradius (risk of tunnelling).")
		.def("resetDeepOverlaps",&Ig2_SpheroPoly_Base::resetDeep,"Set :yref:`deepOverlaps<Ig2_SpheroPoly_Base.deepOverlaps>` to 0.")
		.add_property("skipped",&Ig2_SpheroPoly_Base::getSkipped,"Pairs this functor skipped (made no contact for), one per pair and step: a :yref:`SpheroPoly` without geometry (``SpheroPoly()`` made with no keywords), a :yref:`Facet` of zero area, a :yref:`Sphere` whose radius is not finite and > 0. The first one is logged as a warning naming the bodies; the run goes on. :yref:`SpheroPolyCollider`, :yref:`SpheroPolyInteractionLoop` and :func:`yade.spheropoly.engines` refuse such bodies before the loop (ValueError naming the body); this counts what got past them (another engine list, a shape changed between checks).")
	);
	// clang-format on
	DECLARE_LOGGER;
};
REGISTER_SERIALIZABLE(Ig2_SpheroPoly_Base);

class Ig2_SpheroPoly_SpheroPoly_SpheroPolyGeom : public Ig2_SpheroPoly_Base {
public:
	bool go(const shared_ptr<Shape>&       s1,
	        const shared_ptr<Shape>&       s2,
	        const State&                   state1,
	        const State&                   state2,
	        const Vector3r&                shift2,
	        const bool&                    force,
	        const shared_ptr<Interaction>& I) override;
	// clang-format off
	YADE_CLASS_BASE_DOC(Ig2_SpheroPoly_SpheroPoly_SpheroPolyGeom,Ig2_SpheroPoly_Base,
		"Feature contacts of two :yref:`SpheroPoly` bodies into a :yref:`SpheroPolyGeom`: edge-edge, vertex-face and face-vertex pairs, and the vertex-edge and vertex-vertex pairs that shapes without faces need. "
		"Bounding spheres and per-feature spheres reject far features before any distance query.");
	// clang-format on
	FUNCTOR2D(SpheroPoly, SpheroPoly);
	DEFINE_FUNCTOR_ORDER_2D(SpheroPoly, SpheroPoly);
};
REGISTER_SERIALIZABLE(Ig2_SpheroPoly_SpheroPoly_SpheroPolyGeom);

class Ig2_Sphere_SpheroPoly_SpheroPolyGeom : public Ig2_SpheroPoly_Base {
public:
	bool go(const shared_ptr<Shape>&       s1,
	        const shared_ptr<Shape>&       s2,
	        const State&                   state1,
	        const State&                   state2,
	        const Vector3r&                shift2,
	        const bool&                    force,
	        const shared_ptr<Interaction>& I) override;
	// clang-format off
	YADE_CLASS_BASE_DOC(Ig2_Sphere_SpheroPoly_SpheroPolyGeom,Ig2_SpheroPoly_Base,
		"A YADE :yref:`Sphere` against a :yref:`SpheroPoly`: the sphere is a one-vertex spheropolytope of the same radius.");
	// clang-format on
	FUNCTOR2D(Sphere, SpheroPoly);
	DEFINE_FUNCTOR_ORDER_2D(Sphere, SpheroPoly);
};
REGISTER_SERIALIZABLE(Ig2_Sphere_SpheroPoly_SpheroPolyGeom);

class Ig2_Wall_SpheroPoly_SpheroPolyGeom : public Ig2_SpheroPoly_Base {
public:
	bool go(const shared_ptr<Shape>&       s1,
	        const shared_ptr<Shape>&       s2,
	        const State&                   state1,
	        const State&                   state2,
	        const Vector3r&                shift2,
	        const bool&                    force,
	        const shared_ptr<Interaction>& I) override;
	// clang-format off
	YADE_CLASS_BASE_DOC(Ig2_Wall_SpheroPoly_SpheroPolyGeom,Ig2_SpheroPoly_Base,
		"A YADE :yref:`Wall` (infinite axis-aligned plane, e.g. from ``utils.wall``) against a :yref:`SpheroPoly`: one contact per core vertex within the spheroradius of the plane "
		"(the closest points of a plane and a polytope are always at vertices). For :yref:`Wall.sense` 0 the side is the one of the body's centre.");
	// clang-format on
	FUNCTOR2D(Wall, SpheroPoly);
	DEFINE_FUNCTOR_ORDER_2D(Wall, SpheroPoly);
};
REGISTER_SERIALIZABLE(Ig2_Wall_SpheroPoly_SpheroPolyGeom);

class Ig2_Facet_SpheroPoly_SpheroPolyGeom : public Ig2_SpheroPoly_Base {
public:
	bool go(const shared_ptr<Shape>&       s1,
	        const shared_ptr<Shape>&       s2,
	        const State&                   state1,
	        const State&                   state2,
	        const Vector3r&                shift2,
	        const bool&                    force,
	        const shared_ptr<Interaction>& I) override;
	// clang-format off
	YADE_CLASS_BASE_DOC(Ig2_Facet_SpheroPoly_SpheroPolyGeom,Ig2_SpheroPoly_Base,
		"A YADE :yref:`Facet` (triangle of zero thickness, e.g. from ``geom.facetBox``) against a :yref:`SpheroPoly`: the facet is a one-face polytope of spheroradius 0.");
	// clang-format on
	FUNCTOR2D(Facet, SpheroPoly);
	DEFINE_FUNCTOR_ORDER_2D(Facet, SpheroPoly);
};
REGISTER_SERIALIZABLE(Ig2_Facet_SpheroPoly_SpheroPolyGeom);

} // namespace yade
