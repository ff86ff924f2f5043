#include <pkg/spheropoly/SpheroPoly.hpp>
#include <pkg/spheropoly/PeriodicBounds.hpp>

#include <core/Body.hpp>
#include <pkg/common/Sphere.hpp>
#include <lib/high-precision/Constants.hpp>
#include <core/Omega.hpp>
#include <core/Scene.hpp>
#include <core/State.hpp>
#include <spheropoly/kernel/MassProperties.hpp>

#include <boost/python.hpp>

#include <functional>
#include <mutex>
#include <unordered_map>

namespace yade {

YADE_PLUGIN((SpheroPoly)(SpheroPolyAabb)(Bo1_SpheroPoly_Aabb));
CREATE_LOGGER(SpheroPoly);
CREATE_LOGGER(Bo1_SpheroPoly_Aabb);

SpheroPoly::~SpheroPoly() { }

Real roundingRadius(const Shape* s, Real otherwise)
{
	if (const auto* p = dynamic_cast<const SpheroPoly*>(s)) return p->radius;
	if (const auto* q = dynamic_cast<const Sphere*>(s)) return q->radius;
	return otherwise;
}

namespace {
	// YADE converts std::vector<std::vector<int>> to Python but not back: register the reverse
	// (any sequence of sequences of ints), so that `SpheroPoly(faces=[[0,1,2],...])` works.
	struct FaceLoopsFromPython {
		FaceLoopsFromPython()
		{
			namespace bp                           = boost::python;
			const bp::type_info                ti  = bp::type_id<std::vector<std::vector<int>>>();
			const bp::converter::registration* reg = bp::converter::registry::query(ti);
			if (reg && reg->rvalue_chain) return; // someone registered it already
			bp::converter::registry::push_back(&convertible, &construct, ti);
		}
		static void* convertible(PyObject* obj)
		{
			if (!PySequence_Check(obj) || PyUnicode_Check(obj)) return nullptr;
			const Py_ssize_t n = PySequence_Size(obj);
			for (Py_ssize_t i = 0; i < n; ++i) {
				boost::python::object item(boost::python::handle<>(PySequence_GetItem(obj, i)));
				if (!PySequence_Check(item.ptr())) return nullptr;
			}
			return obj;
		}
		static void construct(PyObject* obj, boost::python::converter::rvalue_from_python_stage1_data* data)
		{
			namespace bp       = boost::python;
			void*      storage = ((bp::converter::rvalue_from_python_storage<std::vector<std::vector<int>>>*)data)->storage.bytes;
			auto*      loops   = new (storage) std::vector<std::vector<int>>();
			bp::object seq(bp::handle<>(bp::borrowed(obj)));
			const int  n = int(bp::len(seq));
			loops->reserve(n);
			for (int i = 0; i < n; ++i) {
				std::vector<int> loop;
				bp::object       item = seq[i];
				for (int k = 0; k < int(bp::len(item)); ++k)
					loop.push_back(bp::extract<int>(item[k]));
				loops->push_back(std::move(loop));
			}
			data->convertible = storage;
		}
	};
	const FaceLoopsFromPython registerFaceLoops;
}

namespace {
	// The live cores by geometry (weak: a core lives as long as a shape holds it), so that shapes
	// of one geometry built or loaded one by one share one core, as those made by sharedCopy do:
	// a saved scene of 1e5 shared cubes loads into one core, not 1e5.
	class CoreRegistry {
	public:
		using Core = SpheroPoly::Core;
		// The live core whose geometry is exactly (v, e, f, r), or null.
		std::shared_ptr<const Core> find(const vector<Vector3r>& v, const vector<Vector2i>& e, const vector<vector<int>>& f, Real r)
		{
			const std::lock_guard<std::mutex> lock(mutex);
			const auto                        range = cores.equal_range(hash(v, e, f, r));
			for (auto it = range.first; it != range.second; ++it) {
				std::shared_ptr<const Core> c = it->second.lock();
				if (c && same(*c, v, e, f, r)) return c;
			}
			return nullptr;
		}
		// c, or the live core of c's geometry registered before it.
		std::shared_ptr<const Core> intern(std::shared_ptr<const Core> c)
		{
			const std::size_t                 h = hash(c->vertices, c->edges, c->faces, c->radius);
			const std::lock_guard<std::mutex> lock(mutex);
			auto                              range = cores.equal_range(h);
			for (auto it = range.first; it != range.second;) {
				std::shared_ptr<const Core> o = it->second.lock();
				if (!o) {
					it = cores.erase(it);
					continue;
				}
				if (same(*o, c->vertices, c->edges, c->faces, c->radius)) return o;
				++it;
			}
			cores.emplace(h, c);
			if (cores.size() > 2 * swept + 64) { // drop the entries of cores that are gone
				for (auto it = cores.begin(); it != cores.end();)
					it = it->second.expired() ? cores.erase(it) : std::next(it);
				swept = cores.size();
			}
			return c;
		}

	private:
		std::mutex                                                      mutex;
		std::unordered_multimap<std::size_t, std::weak_ptr<const Core>> cores;
		std::size_t                                                     swept = 0;

		static void                                    mix(std::size_t& h, std::size_t x) { h ^= x + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2); }
		static void                                    mix(std::size_t& h, Real x) { mix(h, std::hash<double>()(double(x))); }
		template <class V, class E> static std::size_t hash(const std::vector<V>& v, const std::vector<E>& e, const vector<vector<int>>& f, Real r)
		{
			std::size_t h = v.size();
			mix(h, r);
			for (const auto& x : v)
				for (int k = 0; k < 3; ++k)
					mix(h, Real(x[k]));
			for (const auto& x : e)
				mix(h, std::size_t(x[0]) << 32 | std::size_t(std::uint32_t(x[1])));
			for (const auto& loop : f) {
				mix(h, loop.size());
				for (int i : loop)
					mix(h, std::size_t(i));
			}
			return h;
		}
		template <class V, class E>
		static bool same(const Core& c, const std::vector<V>& v, const std::vector<E>& e, const vector<vector<int>>& f, Real r)
		{
			if (c.radius != r || c.vertices.size() != v.size() || c.edges.size() != e.size() || c.faces != f) return false;
			for (std::size_t i = 0; i < v.size(); ++i)
				if (c.vertices[i] != v[i]) return false;
			for (std::size_t i = 0; i < e.size(); ++i)
				if (c.edges[i][0] != e[i][0] || c.edges[i][1] != e[i][1]) return false;
			return true;
		}
	};
	CoreRegistry& coreRegistry()
	{
		static CoreRegistry r;
		return r;
	}
}

void SpheroPoly::postLoad(SpheroPoly&) { rebuild(); }

shared_ptr<SpheroPoly> SpheroPoly::sharedCopy() const
{
	poly(); // a shape without geometry has nothing to share
	shared_ptr<SpheroPoly> s(new SpheroPoly);
	s->vertices  = vertices;
	s->edges     = edges;
	s->faces     = faces;
	s->radius    = radius;
	s->core      = core;
	s->color     = color;
	s->wire      = wire;
	s->highlight = highlight;
	return s;
}

void SpheroPoly::rebuild()
{
	if (auto live = coreRegistry().find(vertices, edges, faces, radius)) { // this geometry exactly, validated
		core = std::move(live);
		return;
	}
	std::vector<Core::Vec3>         v(vertices.begin(), vertices.end());
	std::vector<std::array<int, 2>> e;
	e.reserve(edges.size());
	for (const Vector2i& x : edges)
		e.push_back({ x[0], x[1] });
	try {
		core = coreRegistry().intern(std::make_shared<const Core>(Core::build(std::move(v), std::move(e), faces, radius)));
	} catch (const std::invalid_argument&) {
		// Leave the shape as it was: restore the last valid geometry, then report.
		if (core) {
			vertices.assign(core->vertices.begin(), core->vertices.end());
			edges.clear();
			for (const auto& x : core->edges)
				edges.push_back(Vector2i(x[0], x[1]));
			faces  = core->faces;
			radius = core->radius;
		}
		throw;
	}
	// Store the completed, deduplicated edge list (face sides added).
	edges.clear();
	for (const auto& x : core->edges)
		edges.push_back(Vector2i(x[0], x[1]));
}

const SpheroPoly::Core& SpheroPoly::poly() const
{
	if (!core) throw std::runtime_error("SpheroPoly: the shape has no valid geometry yet (set vertices and radius)");
	return *core;
}

boost::python::dict SpheroPoly::pyMassProperties(Real density, Real relTol) const
{
	if (!(density > 0) || !std::isfinite(double(density))) throw std::invalid_argument("SpheroPoly.massProperties: density must be finite and > 0");
	const Core&                     p = poly();
	std::vector<std::array<int, 2>> e(p.edges.begin(), p.edges.end());
	const auto                      m = spheropoly::massProperties<Real>(p.vertices, e, p.faces, p.radius, relTol);
	boost::python::dict             d;
	d["volume"]           = m.volume;
	d["mass"]             = m.volume * density;
	d["centroid"]         = Vector3r(m.centroid);
	d["inertia"]          = Matrix3r(m.inertia * density);
	d["principalMoments"] = Vector3r(m.principalMoments * density);
	d["principalAxes"]    = Matrix3r(m.principalAxes);
	d["relError"]         = m.relError;
	d["exact"]            = m.exact;
	d["evaluations"]      = m.evaluations;
	return d;
}

std::string SpheroPoly::pyFaceProblem(const vector<Vector3r>& vertices, const vector<int>& loop)
{
	const std::vector<Vector3r> v(vertices.begin(), vertices.end());
	return spheropoly::faceProblem(v, loop, spheropoly::coreLengthScale(v, Real(0)));
}

boost::python::dict SpheroPoly::pyTolerances()
{
	using T = spheropoly::PolytopeTolerances;
	boost::python::dict d;
	d["zeroLength"] = T::zeroLength;
	d["planarity"]  = T::planarity;
	d["convexity"]  = T::convexity;
	d["zeroArea"]   = T::zeroArea;
	d["coplanar"]   = double(spheropoly::Tolerances<double>::coplanarRel());
	return d;
}

boost::python::dict SpheroPoly::pyTopology() const
{
	const Core&         p = poly();
	boost::python::list kinds, edgeFaces, normals;
	static const char*  names[] = { "free", "boundary", "convex", "reflex", "flat" }; // by EdgeKind value
	for (std::size_t e = 0; e < p.edges.size(); ++e) {
		kinds.append(names[int(p.edgeKinds[e])]);
		edgeFaces.append(Vector2i(p.edgeFaces[e][0], p.edgeFaces[e][1]));
	}
	for (const auto& n : p.faceNormals)
		normals.append(Vector3r(n));
	boost::python::dict d;
	d["edgeKinds"]      = kinds;
	d["edgeFaces"]      = edgeFaces;
	d["faceNormals"]    = normals;
	d["boundingRadius"] = p.boundingRadius;
	d["lengthScale"]    = p.lengthScale;
	d["closed"]         = p.closed;
	return d;
}

void Bo1_SpheroPoly_Aabb::go(const shared_ptr<Shape>& shape, shared_ptr<Bound>& bound, const Se3r& se3, const Body* body)
{
	const SpheroPoly& s = static_cast<const SpheroPoly&>(*shape);
	if (!s.core) { // no geometry yet (SpheroPoly() with no keywords): no bound, so no contact
		bound.reset();
		if (skips.add())
			LOG_WARN(unboundWarning("Bo1_SpheroPoly_Aabb", body, "has a SpheroPoly without geometry (SpheroPoly() made with no keywords)"));
		return;
	}
	const auto& p = *s.core;
	// A bound of another class (none yet, or a plain Aabb of a saved state) is replaced.
	SpheroPolyAabb* sb = bound ? dynamic_cast<SpheroPolyAabb*>(bound.get()) : nullptr;
	if (!sb) bound = shared_ptr<Bound>(sb = new SpheroPolyAabb);
	// Not this->scene: YADE caches the functor on the Shape (Shape::boundFunctor), and a script
	// may give one Shape object to bodies of several scenes, also across O.reset(); a functor
	// cached in an earlier scene keeps that scene's pointer, dangling once it is gone.
	const Scene* sc  = Omega::instance().getScene().get();
	Aabb&        box = *sb;
	sb->refOri       = se3.orientation;
	sb->spinCos      = -1; // every rotation, unless a narrower box is made below

	const State* st         = body ? body->state.get() : nullptr;
	const bool   cannotSpin = st && st->angVel.squaredNorm() == 0 && (!body->isDynamic() || (st->blockedDOFs & State::DOF_RXRYRZ) == State::DOF_RXRYRZ);
	// The core's extent about the origin in every orientation (the bounding sphere's box).
	const Real core = p.boundingRadius;
	Vector3r   lo = Vector3r::Constant(-core), hi = Vector3r::Constant(core);
	if (cannotSpin || (st && spinGuarded)) {
		const Matrix3r R = se3.orientation.toRotationMatrix();
		Vector3r       vlo, vhi;
		vlo = vhi = R * p.vertices[0];
		for (const auto& v : p.vertices) {
			const Vector3r w = R * v;
			vlo              = vlo.cwiseMin(w);
			vhi              = vhi.cwiseMax(w);
		}
		if (cannotSpin) {
			lo = vlo;
			hi = vhi;
		} else {
			// Rotating by theta about the origin moves a vertex by at most theta |v| <= theta core:
			// the vertices' box widened by that holds the core until the body has turned by theta.
			const Real theta = math::max(spinSteps * st->angVel.norm() * sc->dt, minSpin);
			if (theta < Mathr::PI / 2) {
				const Vector3r tlo = (vlo - Vector3r::Constant(theta * core)).cwiseMax(lo);
				const Vector3r thi = (vhi + Vector3r::Constant(theta * core)).cwiseMin(hi);
				if (tlo != lo || thi != hi) { // narrower along some axis: worth a rotation check
					lo          = tlo;
					hi          = thi;
					sb->spinCos = math::cos(theta / 2 * (1 - spinTrigger));
				}
			}
		}
	}
	lo -= Vector3r::Constant(s.radius);
	hi += Vector3r::Constant(s.radius);
	if (aabbEnlargeFactor > 0) {
		const Vector3r mid = (lo + hi) / 2, half = (hi - lo) / 2 * aabbEnlargeFactor;
		lo = mid - half;
		hi = mid + half;
	}
	if (!sc->isPeriodic) {
		box.min = se3.position + lo;
		box.max = se3.position + hi;
		return;
	}
	// Periodic cell: bounds live in the unsheared frame; widen for the shear as Bo1_Sphere_Aabb does.
	Vector3r       half = (hi - lo) / 2;
	const Vector3r mid  = (hi + lo) / 2;
	if (sc->cell->hasShear()) {
		const Vector3r  ref = half;
		const Vector3r& cos = sc->cell->getCos();
		for (int i = 0; i < 3; i++) {
			const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
			half[i1] += .5 * ref[i1] * (1 / cos[i] - 1);
			half[i2] += .5 * ref[i2] * (1 / cos[i] - 1);
		}
	}
	const Vector3r c = sc->cell->unshearPt(se3.position + mid);
	box.min          = c - half;
	box.max          = c + half;
	spanWholePeriods(*sc, box.min, box.max); // a floor bigger than the period
}

} // namespace yade
