// Gl1_SpheroPoly and Gl1_SpheroPolyGeom: drawing spheropolytopes and their feature contacts in
// YADE's 3-D view (only in a YADE built with its GUI, YADE_OPENGL). The surface is the kernel's
// view mesh (kernel/ViewMesh.hpp), compiled once into an OpenGL display list per core and GL
// context, so bodies that share a core share the list and a body costs one glCallList.
#pragma once
#ifdef YADE_OPENGL

#include <pkg/common/GLDrawFunctors.hpp>
#include <pkg/spheropoly/SpheroPoly.hpp>
#include <pkg/spheropoly/SpheroPolyGeom.hpp>

namespace yade {

class Gl1_SpheroPoly : public GlShapeFunctor {
public:
	void go(const shared_ptr<Shape>&, const shared_ptr<State>&, bool, const GLViewInfo&) override;
	// Segments per full turn of the mesh's arcs: 12 x quality, at least the kernel's minimum.
	static int segments();
	// Segments of the coarse mesh, for bodies whose spheroradius is smaller on screen than lodPixels.
	static constexpr int lodSegments = 6;
	RENDERS(SpheroPoly);
	// clang-format off
	YADE_CLASS_BASE_DOC_STATICATTRS(Gl1_SpheroPoly,GlShapeFunctor,
		"Renders :yref:`SpheroPoly` bodies: the dilated surface (vertex spheres, edge cylinders and offset faces, each cut to the part that can be on the surface; kernel/ViewMesh.hpp), in the shape's :yref:`colour<Shape.color>`. "
		"The mesh is inscribed in the exact surface and within $R(1-\\cos\\Delta)$ of it, $\\Delta = 2\\pi/(12\\,$quality$)$; "
		"it is compiled once per shared core into a display list, so 10 000 bodies of one geometry draw as 10 000 calls of one list; "
		"a body whose spheroradius $R$ is smaller on screen than :yref:`lodPixels<Gl1_SpheroPoly.lodPixels>` takes a second, coarse list (6 segments per turn: an error below 0.27 $R$, so at most 0.27 lodPixels pixels, about one pixel at the default). "
		"In wire mode (this functor's, the view's or the shape's :yref:`wire<Shape.wire>`) the core is drawn instead: its edges as lines, isolated vertices as points.",
		((Real,quality,1.0,,"Arc resolution: 12 x quality segments per full turn (at least 4). Changing it rebuilds the lists at the next frame."))
		((bool,wire,false,,"Draw the core's edges only, for every body."))
		((Real,lineWidth,1.0,,"Width of the core's edges in wire mode [pixels]."))
		((Real,lodPixels,4,,"Bodies whose spheroradius on screen is below this many pixels are drawn with the coarse list (6 segments per turn); 0: always the fine one."))
		((int,lists,0,(Attr::readonly | Attr::noSave),"Display lists held after the last body drawn: one per core and GL context (bodies sharing a core share one); lists of cores that are gone are freed as the view draws on."))
		((int,triangles,0,(Attr::readonly | Attr::noSave),"Triangles in the lists held (each drawn once per body that uses it)."))
	);
	// clang-format on
};
REGISTER_SERIALIZABLE(Gl1_SpheroPoly);

class Gl1_SpheroPolyGeom : public GlIGeomFunctor {
public:
	void go(const shared_ptr<IGeom>&, const shared_ptr<Interaction>&, const shared_ptr<Body>&, const shared_ptr<Body>&, bool) override;
	RENDERS(SpheroPolyGeom);
	// clang-format off
	YADE_CLASS_BASE_DOC_STATICATTRS(Gl1_SpheroPolyGeom,GlIGeomFunctor,
		"Renders the feature contacts of a :yref:`SpheroPolyGeom` (enable with ``yade.qt.Renderer().intrGeom=True``), over the bodies (a contact lies inside both bodies' surfaces): each contact point as a dot, its normal (body 1 to body 2) as a line, "
		"and, with a :yref:`SpheroPolyPhys`, each physical contact's force on body 2 (normal load along its normal plus the tangential force) as a red line from its point. "
		"Forces are scaled so that the largest one drawn so far, :yref:`maxForce<Gl1_SpheroPolyGeom.maxForce>`, is :yref:`forceLength<Gl1_SpheroPolyGeom.forceLength>` long (or by :yref:`forceScale<Gl1_SpheroPolyGeom.forceScale>` if it is positive). "
		"Contacts of negative weight (the inclusion-exclusion's corrections) are drawn in grey. In periodic scenes the points are drawn where the contact is, which may be outside the cell the bodies are drawn in.",
		((Real,normalLength,0,,"Length of the normals [m]; 0: the smaller spheroradius of the pair (a sphere's radius)."))
		((Real,forceLength,0,,"Length of a force of maxForce [m]; 0: 4 x the pair's normal length."))
		((Real,forceScale,0,,"Length per newton of the forces [m/N]; 0: scaled by the largest force (see forceLength)."))
		((bool,forces,true,,"Draw the physical contacts' forces (needs a :yref:`SpheroPolyPhys`)."))
		((Real,pointSize,5.0,,"Size of the contact points [pixels]."))
		((Real,maxForce,0,,"The largest force drawn so far [N]: raised automatically, never lowered (set it to 0 to rescale), as :yref:`Gl1_NormPhys.maxFn`."))
	);
	// clang-format on
};
REGISTER_SERIALIZABLE(Gl1_SpheroPolyGeom);

} // namespace yade

#endif // YADE_OPENGL
