// SpheroPoly: the YADE Shape of a spheropolytope (a core polytope swept by a sphere), and its
// bound functor. A thin adapter over the kernel's Polytope (kernel/Polytope.hpp): the
// serialised attributes are the user's geometry; the validated, derived topology lives in
// `core`, rebuilt after loading and after every change from Python.
#pragma once

#include <core/Dispatching.hpp>
#include <core/Shape.hpp>
#include <core/Aabb.hpp>

#include <pkg/spheropoly/BodyChecks.hpp>
#include <spheropoly/kernel/Polytope.hpp>

#include <memory>

namespace yade {

class SpheroPoly : public Shape {
public:
	using Core = spheropoly::Polytope<Real>;
	// Validated topology and derived data; immutable, shared by every shape of the same geometry
	// (sharedCopy, and rebuild's registry of live cores). Set by postLoad (construction from
	// Python with keywords, loading, every change of an attribute); null for a shape made with
	// SpheroPoly() and no keywords until its attributes are set: the functors then skip the body
	// (BodyChecks.hpp), and poly() throws (for the Python methods).
	std::shared_ptr<const Core> core;

	virtual ~SpheroPoly();
	void postLoad(SpheroPoly&);
	// Set `core` from the attributes: a live core of the same geometry if there is one (no
	// validation: it was validated when built), else a new one, validated and registered. On
	// invalid input restore the last valid attributes and throw std::invalid_argument (ValueError
	// in Python) naming the problem.
	void rebuild();
	// A new shape with this one's attributes and colour, holding the same core (not rebuilt); its
	// colour, wire, highlight and attributes are its own from then on.
	shared_ptr<SpheroPoly>      sharedCopy() const;
	bool                        sharesCore(const SpheroPoly& other) const { return core && core == other.core; }
	std::size_t                 coreId() const { return reinterpret_cast<std::size_t>(core.get()); }
	const Core&                 poly() const;
	Real                        boundingRadius() const { return poly().boundingRadius + radius; }
	boost::python::dict         pyMassProperties(Real density, Real relTol) const;
	boost::python::dict         pyTopology() const;
	static boost::python::tuple pyConvexHull(const vector<Vector3r>& points);
	static std::string          pyFaceProblem(const vector<Vector3r>& vertices, const vector<int>& loop);
	static boost::python::dict  pyTolerances();

	// clang-format off
	YADE_CLASS_BASE_DOC_ATTRS_CTOR_PY(SpheroPoly,Shape,
		"Spheropolytope: a core polytope $P$ (vertices, edges, planar convex faces) swept by a sphere of radius :yref:`radius<SpheroPoly.radius>`, $P\\oplus B_R$ [GalindoTorres2009]_. "
		"One class covers a sphere (one vertex), a spherocylinder (\"rice\": two vertices, one edge), polylines (\"yermis\"), plates (one face) and polyhedra, convex or not.\n\n"
		"Vertices are in the body frame; for a body built by :yref:`yade.spheropoly` factories that frame is the principal frame (but for a fixed body made with ``principalFrame=False``: its design axes), with the body placed at the centroid; a dynamic body made with ``principalFrame=False`` has its principal vertices turned into its design axes by its orientation. "
		"Edges are vertex index pairs, faces vertex index loops (counter-clockwise seen from outside for closed meshes). The sides of every face are added to :yref:`edges<SpheroPoly.edges>` if missing.\n\n"
		"Construction validates: indices in range, no zero-length edge, faces planar and convex within a tolerance scaled by the shape's size, at most two faces per edge, consistent outward orientation, radius > 0, all values finite. "
		"A violation raises ValueError naming the problem, and an existing shape keeps its previous, valid geometry. "
		"``SpheroPoly()`` with no keywords makes a shape without geometry until its attributes are set: a body holding it is refused by :func:`yade.spheropoly.engines`, :yref:`SpheroPolyCollider` and :yref:`SpheroPolyInteractionLoop` (ValueError naming the body) and skipped by the functors. "
		"Each body should own its SpheroPoly (colour, wire, highlight and the attributes are per shape); shapes of the same geometry share one validated, immutable core of derived topology: "
		":yref:`sharedCopy<SpheroPoly.sharedCopy>` makes such a shape (the factories of :yref:`yade.spheropoly` give every body one), and a shape built or loaded with the geometry of a live core takes that core (so a loaded scene shares as the saved one did). "
		"Changing an attribute rebuilds this shape's core only; the body's mass and inertia are not updated (set :yref:`State.mass` and :yref:`State.inertia` from :yref:`massProperties<SpheroPoly.massProperties>`).",
		((vector<Vector3r>,vertices,,Attr::triggerPostLoad,"Core vertices, in the body frame [m]."))
		((vector<Vector2i>,edges,,Attr::triggerPostLoad,"Core edges as pairs of vertex indices. Completed with the sides of :yref:`faces<SpheroPoly.faces>`."))
		((vector<vector<int>>,faces,,Attr::triggerPostLoad,"Core faces as loops of vertex indices; each planar and convex."))
		((Real,radius,NaN,Attr::triggerPostLoad,"Spheroradius $R$ [m]: the radius of the sweeping sphere (> 0).")),
		/*ctor*/ createIndex();,
		/*py*/
		.def("massProperties",&SpheroPoly::pyMassProperties,(boost::python::arg("density")=1.,boost::python::arg("relTol")=1e-6),
			"Mass properties of $P\\oplus B_R$ at the given density: a dict with ``volume``, ``mass``, ``centroid``, ``inertia`` (tensor about the centroid, body axes), "
			"``principalMoments`` (ascending), ``principalAxes`` (columns, right-handed), ``relError`` (estimated relative error; 0 for closed forms), ``exact`` and ``evaluations``. "
			"Convex cores use the closed-form decomposition (core, face prisms, edge wedges, vertex sectors); non-convex cores an adaptive integration held below ``relTol``.")
		.def("topology",&SpheroPoly::pyTopology,"Derived topology as a dict: ``edgeKinds`` (free, boundary, convex, reflex, flat: between coplanar faces, makes no edge-edge contacts), ``edgeFaces``, ``faceNormals``, ``boundingRadius``, ``lengthScale``, ``closed``.")
		.def("convexHull",&SpheroPoly::pyConvexHull,(boost::python::arg("points")),"Convex hull of ``points`` (CGAL): ``(vertices, faces)``, with coplanar hull triangles merged into convex polygon faces (counter-clockwise seen from outside). A static method.").staticmethod("convexHull")
		.def("faceProblem",&SpheroPoly::pyFaceProblem,(boost::python::arg("vertices"),boost::python::arg("loop")),"Why the index loop ``loop`` over ``vertices`` is no valid face (the phrase that follows ``face N`` in the ValueError of construction), or ``''`` if it is one: the check of construction and of :yref:`massProperties<SpheroPoly.massProperties>`, with the length scale of ``vertices`` (the diagonal of their box); the Python factories call it to decide whether a face stays whole. A static method.").staticmethod("faceProblem")
		.def("tolerances",&SpheroPoly::pyTolerances,"The named relative tolerances of validation (kernel/Tolerances.hpp, PolytopeTolerances, and the coplanarity of a flat edge), as a dict: ``zeroLength`` (an edge shorter than this x the shape's length scale, the diagonal of its box), ``planarity`` (a face vertex off the face's plane by more than this x the face's diameter), ``convexity``, ``zeroArea`` (x the face's diameter squared), ``coplanar`` (faces whose unit normals differ by at most this are one plane). A static method.").staticmethod("tolerances")
		.def("sharedCopy",&SpheroPoly::sharedCopy,"A new SpheroPoly with this one's vertices, edges, faces, radius and colour, holding the same core (not validated again): for another body of the same geometry. Its colour and attributes are its own; changing them leaves this shape alone.")
		.def("sharesCore",&SpheroPoly::sharesCore,(boost::python::arg("other")),"Whether ``other`` holds the same core as this shape (False if either has no geometry).")
		.add_property("coreId",&SpheroPoly::coreId,"An integer naming the core: equal for shapes that share it, 0 for a shape without geometry; another core may get the number of one that is gone.")
		.add_property("boundingRadius",&SpheroPoly::boundingRadius,"Radius of the sphere about the body origin containing the whole body (core + spheroradius) [m].")
	);
	// clang-format on
	REGISTER_CLASS_INDEX(SpheroPoly, Shape);
	DECLARE_LOGGER;
};
REGISTER_SERIALIZABLE(SpheroPoly);

// The rounding radius of a shape: a SpheroPoly's spheroradius, a YADE Sphere's radius, and
// `otherwise` for a shape without one (Wall, Facet, Box).
Real roundingRadius(const Shape* s, Real otherwise);

// The box of a SpheroPoly body, with the orientation it was made at and the rotation it covers
// (read by SpheroPolyCollider::isActivated). YADE sees an Aabb (no class index of its own).
class SpheroPolyAabb : public Aabb {
public:
	// clang-format off
	YADE_CLASS_BASE_DOC_ATTRS(SpheroPolyAabb,Aabb,"The :yref:`Aabb` that :yref:`Bo1_SpheroPoly_Aabb` makes: also the orientation it was made at and the cosine of half the rotation it covers (-1: every rotation), for :yref:`SpheroPolyCollider`.",
		((Quaternionr,refOri,Quaternionr::Identity(),(Attr::readonly | Attr::noSave),"The body's orientation when the box was made."))
		((Real,spinCos,-1,(Attr::readonly | Attr::noSave),"$\\cos(\\theta/2)$ of the rotation $\\theta$ from :yref:`refOri<SpheroPolyAabb.refOri>` that the box covers; -1: every rotation (the bounding sphere's box, or a body that cannot rotate)."))
	);
	// clang-format on
};
REGISTER_SERIALIZABLE(SpheroPolyAabb);

class Bo1_SpheroPoly_Aabb : public BoundFunctor {
public:
	void go(const shared_ptr<Shape>& shape, shared_ptr<Bound>& bound, const Se3r& se3, const Body* body) override;
	// Set by SpheroPolyCollider during its run only: the boxes of bodies that can rotate are then
	// their rotated vertices' boxes, covering max(spinSteps |omega| dt, minSpin) of rotation.
	bool spinGuarded = false;
	Real spinSteps = 0, minSpin = 0;
	// A box covering a rotation theta asks for a new run once the body has turned by
	// theta (1 - spinTrigger): a relative margin far above the rounding of the quaternions' product.
	static constexpr double spinTrigger = 1e-6;
	SkipCounter             skips; // bodies whose SpheroPoly had no geometry
	long                    getSkipped() const { return skips.get(); }
	FUNCTOR1D(SpheroPoly);
	// clang-format off
	YADE_CLASS_BASE_DOC_ATTRS_CTOR_PY(Bo1_SpheroPoly_Aabb,BoundFunctor,
		"Axis-aligned bounding box of a :yref:`SpheroPoly` (a :yref:`SpheroPolyAabb`), valid in every orientation the body can reach before the next collision check. "
		"YADE's collider re-runs on translation only, so under it the box of a body that can rotate is the cube around its bounding sphere "
		"(:yref:`SpheroPoly.boundingRadius`); under :yref:`SpheroPolyCollider`, which also re-runs on rotation, it is the box of the rotated vertices widened for the rotation the body may make meanwhile (and never wider than the sphere's). "
		"A body that cannot rotate (not dynamic or with all rotations blocked, and no angular velocity) gets the tight box of its rotated vertices under either collider, "
		"which matters for large static bodies (walls, hoppers, rough plates). In periodic cells the box is widened for the cell's shear, as for spheres.",
		((Real,aabbEnlargeFactor,((void)"deactivated",-1),,"Relative enlargement of the box about its centre; deactivated if negative.")),
		/*ctor*/,
		/*py*/ .add_property("skipped",&Bo1_SpheroPoly_Aabb::getSkipped,"Calls that found a :yref:`SpheroPoly` without geometry (``SpheroPoly()`` made with no keywords): the body got no bound (so no contact), the first one was logged as a warning, and the run went on. :yref:`SpheroPolyCollider` and :yref:`SpheroPolyInteractionLoop` refuse such bodies before the loop (ValueError naming the body); this counts what another collider let through.")
	);
	// clang-format on
	DECLARE_LOGGER;
};
REGISTER_SERIALIZABLE(Bo1_SpheroPoly_Aabb);

} // namespace yade
