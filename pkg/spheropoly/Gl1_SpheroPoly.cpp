// The 3-D view's functors for spheropolytopes (see Gl1_SpheroPoly.hpp).
#ifdef YADE_OPENGL

#include <lib/opengl/OpenGLWrapper.hpp>
#include <pkg/spheropoly/Gl1_SpheroPoly.hpp>
#include <pkg/spheropoly/SpheroPolyPhys.hpp>

#include <spheropoly/kernel/ViewMesh.hpp>

#include <GL/glx.h>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <tuple>
#include <utility>

namespace yade {

YADE_PLUGIN((Gl1_SpheroPoly)(Gl1_SpheroPolyGeom));

Real Gl1_SpheroPoly::quality   = 1.0;
bool Gl1_SpheroPoly::wire      = false;
Real Gl1_SpheroPoly::lineWidth = 1.0;
int  Gl1_SpheroPoly::lists     = 0;
int  Gl1_SpheroPoly::triangles = 0;
Real Gl1_SpheroPoly::lodPixels = 4;

Real Gl1_SpheroPolyGeom::normalLength = 0;
Real Gl1_SpheroPolyGeom::forceLength  = 0;
Real Gl1_SpheroPolyGeom::forceScale   = 0;
bool Gl1_SpheroPolyGeom::forces       = true;
Real Gl1_SpheroPolyGeom::pointSize    = 5.0;
Real Gl1_SpheroPolyGeom::maxForce     = 0;

namespace {
	// One display list per (GL context, core, coarse or fine). The weak pointer tells whether the core is still
	// alive (an address can be reused by a new core); the segment count whether quality changed.
	struct ListEntry {
		std::weak_ptr<const SpheroPoly::Core> core;
		int                                   segments  = 0;
		GLuint                                list      = 0;
		int                                   triangles = 0;
	};
	using ListKey = std::tuple<const void*, const void*, bool>; // (context, core, coarse)
	// Used from the GL thread only (YADE draws every view there).
	std::map<ListKey, ListEntry> displayLists;
	std::size_t                  sweepAt       = 64; // drop the entries of dead cores when the map reaches this
	long                         heldTriangles = 0;  // in the lists of displayLists

	int compileList(const SpheroPoly::Core& core, int segments, GLuint& list)
	{
		const auto mesh = spheropoly::viewMesh(core, segments);
		list            = glGenLists(1);
		glNewList(list, GL_COMPILE)
			;
			glBegin(GL_TRIANGLES)
				;
				for (const auto& t : mesh.triangles)
					for (int k : t) {
						glNormal3v(mesh.normals[std::size_t(k)]);
						glVertex3v(mesh.points[std::size_t(k)]);
					}
			glEnd();
		glEndList();
		return int(mesh.triangles.size());
	}

	void sweepDeadCores(const void* context)
	{
		for (auto it = displayLists.begin(); it != displayLists.end();) {
			if (it->second.core.expired()) {
				if (std::get<0>(it->first) == context) glDeleteLists(it->second.list, 1); // other contexts' lists go with them
				heldTriangles -= it->second.triangles;
				it = displayLists.erase(it);
			} else
				++it;
		}
		sweepAt = std::max<std::size_t>(64, 2 * displayLists.size());
	}

	GLuint listFor(const std::shared_ptr<const SpheroPoly::Core>& core, int segments, bool coarse)
	{
		const void* context = reinterpret_cast<const void*>(glXGetCurrentContext());
		ListEntry&  e       = displayLists[ListKey(context, core.get(), coarse)];
		const bool  stale   = e.list == 0 || e.core.lock() != core || e.segments != segments || !glIsList(e.list);
		if (stale) {
			if (e.list != 0 && glIsList(e.list)) glDeleteLists(e.list, 1);
			heldTriangles -= e.triangles;
			e.core      = core;
			e.segments  = segments;
			e.triangles = compileList(*core, segments, e.list);
			heldTriangles += e.triangles;
		}
		if (displayLists.size() >= sweepAt) sweepDeadCores(context);
		return e.list;
	}

	// The radius in pixels of a sphere of radius r about the current modelview's origin (the
	// body's centre: the renderer has moved there), from the projection and the viewport.
	Real projectedPixels(Real r)
	{
		GLdouble mv[16], pr[16];
		GLint    vp[4];
		glGetDoublev(GL_MODELVIEW_MATRIX, mv);
		glGetDoublev(GL_PROJECTION_MATRIX, pr);
		glGetIntegerv(GL_VIEWPORT, vp);
		const Real zEye = Real(mv[14]);
		const Real w    = Real(pr[11]) * zEye + Real(pr[15]); // clip w of the centre: -z for perspective, 1 for ortho
		if (!(w > 0)) return 0;                               // at or behind the eye
		return r * Real(pr[5]) * Real(vp[3]) / (2 * w);
	}

	// The rounding radius of a body's shape (roundingRadius, SpheroPoly.hpp); NaN for others.
	Real bodyRadius(const shared_ptr<Body>& b) { return b ? roundingRadius(b->shape.get(), NaN) : NaN; }
} // namespace

int Gl1_SpheroPoly::segments()
{
	const Real s = std::round(12 * quality);
	return std::isfinite(s) ? std::max(spheropoly::viewMeshMinSegments, int(std::min<Real>(s, 1024))) : 12;
}

void Gl1_SpheroPoly::go(const shared_ptr<Shape>& shape, const shared_ptr<State>&, bool wire2, const GLViewInfo&)
{
	const auto* sp = static_cast<const SpheroPoly*>(shape.get());
	if (!sp->core) return; // a shape without geometry: nothing to draw (BodyChecks.hpp)
	const SpheroPoly::Core& core = *sp->core;
	glColor3v(shape->color);
	glMaterialv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, shape->color);
	if (wire || wire2) {
		glDisable(GL_LIGHTING);
		glLineWidth(GLfloat(lineWidth));
		glBegin(GL_LINES)
			;
			for (const auto& e : core.edges) {
				glVertex3v(core.vertices[std::size_t(e[0])]);
				glVertex3v(core.vertices[std::size_t(e[1])]);
			}
		glEnd();
		glPointSize(GLfloat(std::max<Real>(3, 2 * lineWidth)));
		glBegin(GL_POINTS)
			;
			for (int v : core.isolatedVertices)
				glVertex3v(core.vertices[std::size_t(v)]);
		glEnd();
		glLineWidth(GLfloat(1));
		return;
	}
	glEnable(GL_LIGHTING);
	const int  fine   = segments();
	const bool coarse = fine > lodSegments && projectedPixels(core.radius) < lodPixels;
	glCallList(listFor(sp->core, coarse ? lodSegments : fine, coarse));
	lists     = int(displayLists.size());
	triangles = int(std::min<long>(heldTriangles, std::numeric_limits<int>::max()));
}

void Gl1_SpheroPolyGeom::go(const shared_ptr<IGeom>& ig, const shared_ptr<Interaction>& I, const shared_ptr<Body>& b1, const shared_ptr<Body>& b2, bool)
{
	const auto* g = static_cast<const SpheroPolyGeom*>(ig.get());
	if (g->size() == 0) return;
	Real L = normalLength;
	if (!(L > 0)) {
		const Real r1 = bodyRadius(b1), r2 = bodyRadius(b2);
		L = std::isfinite(r1) && std::isfinite(r2) ? std::min(r1, r2) : (std::isfinite(r1) ? r1 : r2);
		if (!(L > 0)) return; // no length to draw with
	}
	// Over the bodies: a contact lies in the overlap of two bodies, inside both surfaces.
	glDisable(GL_LIGHTING);
	glDisable(GL_DEPTH_TEST);
	auto colour = [&](int i) {
		if (g->weight(i) < 0) glColor3(0.6, 0.6, 0.6);
		else
			glColor3(1.0, 0.85, 0.1);
	};
	glPointSize(GLfloat(pointSize));
	glBegin(GL_POINTS)
		;
		for (int i = 0; i < g->size(); ++i) {
			colour(i);
			glVertex3v(g->points[std::size_t(i)]);
		}
	glEnd();
	glBegin(GL_LINES)
		;
		for (int i = 0; i < g->size(); ++i) {
			colour(i);
			glVertex3v(g->points[std::size_t(i)]);
			glVertex3v(Vector3r(g->points[std::size_t(i)] + L * g->normals[std::size_t(i)]));
		}
	glEnd();
	if (const auto* phys = forces ? dynamic_cast<const SpheroPolyPhys*>(I->phys.get()) : nullptr) {
		const std::size_t n = std::min({ phys->loads.size(), phys->shears.size(), phys->springNormals.size(), phys->springPoints.size() });
		glColor3(0.9, 0.1, 0.1);
		glBegin(GL_LINES)
			;
			for (std::size_t k = 0; k < n; ++k) {
				const Vector3r F = phys->loads[k] * phys->springNormals[k] + phys->shears[k];
				const Real     f = F.norm();
				if (!std::isfinite(f) || f == 0) continue;
				maxForce         = std::max(maxForce, f);
				const Real scale = forceScale > 0 ? forceScale : (forceLength > 0 ? forceLength : 4 * L) / maxForce;
				glVertex3v(phys->springPoints[k]);
				glVertex3v(Vector3r(phys->springPoints[k] + scale * F));
			}
		glEnd();
	}
	glEnable(GL_DEPTH_TEST);
}

} // namespace yade

#endif // YADE_OPENGL
