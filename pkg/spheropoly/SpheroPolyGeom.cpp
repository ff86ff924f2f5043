#include <pkg/spheropoly/SpheroPolyGeom.hpp>
#include <pkg/spheropoly/SpheroPolyPhys.hpp>

#include <core/Interaction.hpp>
#include <core/Scene.hpp>
#include <core/State.hpp>

#include <cstdint>

namespace yade {

YADE_PLUGIN((
        SpheroPolyGeom)(Ig2_SpheroPoly_Base)(Ig2_SpheroPoly_SpheroPoly_SpheroPolyGeom)(Ig2_Sphere_SpheroPoly_SpheroPolyGeom)(Ig2_Wall_SpheroPoly_SpheroPolyGeom)(Ig2_Facet_SpheroPoly_SpheroPolyGeom));
CREATE_LOGGER(Ig2_SpheroPoly_Base);

SpheroPolyGeom::~SpheroPolyGeom() { }

void Ig2_SpheroPoly_Base::postLoad(Ig2_SpheroPoly_Base&)
{
	using spheropoly::ContactSet;
	const auto name = [](ContactSet s) { return s == ContactSet::Paper ? "paper" : s == ContactSet::Voronoi ? "voronoi" : "unique"; };
	if (contactSet == "unique") setId = ContactSet::Unique;
	else if (contactSet == "paper")
		setId = ContactSet::Paper;
	else if (contactSet == "voronoi")
		setId = ContactSet::Voronoi;
	else {
		const std::string bad = contactSet;
		contactSet            = name(setId);
		throw std::invalid_argument("Ig2 contactSet must be 'unique', 'paper' or 'voronoi' (got '" + bad + "')");
	}
	paperSet = setId == ContactSet::Paper;
	if (!(handoverBlend >= 0 && handoverBlend < 1)) {
		const Real bad = handoverBlend;
		handoverBlend  = lastBlend;
		throw std::invalid_argument("Ig2 handoverBlend must be in [0, 1) (got " + std::to_string(double(bad)) + ")");
	}
	lastBlend = handoverBlend;
	if (!(termMargin >= 0 && std::isfinite(double(termMargin)))) {
		const Real bad = termMargin;
		termMargin     = lastTermMargin;
		throw std::invalid_argument("Ig2 termMargin must be finite and >= 0 (got " + std::to_string(double(bad)) + ")");
	}
	lastTermMargin = termMargin;
}

bool Ig2_SpheroPoly_Base::goReverse(
        const shared_ptr<Shape>&       s1,
        const shared_ptr<Shape>&       s2,
        const State&                   state1,
        const State&                   state2,
        const Vector3r&                shift2,
        const bool&                    force,
        const shared_ptr<Interaction>& I)
{
	I->swapOrder();
	return go(s2, s1, state2, state1, -shift2, force, I);
}

namespace {
	// The point where the force acts: on the radical plane of the spheres of radii r1, r2
	// centred at the closest points x1, x2 (distance d along n) [GalindoTorres2009], clamped
	// into the lens where both spheres overlap so that it stays finite as d -> 0. A boundary of
	// zero thickness (Facet: r = 0) takes the force on its own surface.
	Vector3r radicalPoint(const Vector3r& x1, const Vector3r& n, Real d, Real r1, Real r2)
	{
		if (r1 == 0) return x1;
		if (r2 == 0) return x1 + n * d;
		Real t = d > 0 ? (r1 * r1 - r2 * r2 + d * d) / (2 * d) : (r1 - r2) / 2;
		t      = math::min(math::max(t, d - r2), r1);
		return x1 + n * t;
	}

	// ---- the fast path of two one-vertex bodies (spheres) ----
	// The finder's vertex-vertex term written straight into g: no bounding-sphere test, no kernel
	// contact, no frame conversion; the same numbers as the general path.

	// A one-vertex body's vertex relative to its position (at the origin, the factories' spheres: no rotation).
	Vector3r vertexOffset(const SpheroPoly::Core& c, const Quaternionr& ori)
	{
		return c.vertices[0].isZero() ? Vector3r::Zero() : Vector3r(ori * c.vertices[0]);
	}

	// The contact of the vertices x1 of A and x2 of B, l the line of the bodies' positions.
	void vertexContact(const SpheroPoly::Core& A, const SpheroPoly::Core& B, const Vector3r& x1, const Vector3r& x2, const Vector3r& l, SpheroPolyGeom& g)
	{
		g.clear();
		g.deepContacts       = 0;
		const Vector3r u     = x2 - x1;
		const Real     d     = u.norm();
		const Real     reach = A.radius + B.radius;
		if (!(d < reach)) return;
		const bool     core = !(d > Real(spheropoly::ContactTolerances::coreTouch) * math::max(A.lengthScale, B.lengthScale));
		const Vector3r n    = core ? (l.norm() > 0 ? Vector3r(l.normalized()) : Vector3r(0, 0, 1)) : Vector3r(u / d);
		g.points.push_back(radicalPoint(x1, n, d, A.radius, B.radius));
		g.normals.push_back(n);
		g.depths.push_back(reach - d);
		g.keys.push_back(Vector2i(0, 0)); // vertex 0 with vertex 0
		g.weights.push_back(1);
		g.components.push_back(0);
		g.potential = (reach - d) * (reach - d);
		if (reach - d >= math::min(A.radius, B.radius) || core) g.deepContacts = 1;
	}
	// Two one-vertex bodies without edges: collide's fast path (vertexContact), which reads no
	// pair cache and none of the Law2's lists ahead.
	bool twoSpheres(const SpheroPoly::Core& A, const SpheroPoly::Core& B)
	{
		return A.vertices.size() == 1 && B.vertices.size() == 1 && A.edges.empty() && B.edges.empty();
	}

	// A settled pile's pair data does not fit the cache: each pair's geometry and physics come from
	// memory, one miss per cache line touched, one after the other as the code reaches them. The
	// Ig2 asks for them ahead: the objects when the pair's call starts, the Law2's per-contact lists
	// once the physics object has arrived, so that the loads overlap the narrow phase. (Prefetches
	// change no result.)
	constexpr std::uintptr_t cacheLine = 64;
	// Every line that holds a byte of [p, p + bytes).
	void prefetchLines(const void* p, std::size_t bytes)
	{
		if (bytes == 0) return;
		const std::uintptr_t last = reinterpret_cast<std::uintptr_t>(p) + bytes - 1;
		for (std::uintptr_t a = reinterpret_cast<std::uintptr_t>(p) & ~(cacheLine - 1); a <= last; a += cacheLine)
			__builtin_prefetch(reinterpret_cast<const void*>(a));
	}
	template <class V> void prefetchData(const V& v)
	{
		if (!v.empty()) prefetchLines(v.data(), std::min<std::size_t>(v.size() * sizeof(v[0]), 128));
	}
	template <class T> void prefetchObject(const T& x) { prefetchLines(&x, sizeof(T)); }
	static_assert(
	        sizeof(spheropoly::CandidateCacheHot<Real>) <= 8 * cacheLine, "CandidateCacheHot outgrew 8 cache lines, all of which prefetchGeom asks for");
	// What a call reads of the geometry: its first line, the cache's per-call fields (its
	// CandidateCacheHot base), the contact lists' headers. (Addresses only: nothing is read here.)
	void prefetchGeom(const SpheroPolyGeom* g)
	{
		__builtin_prefetch(g);
		prefetchObject(static_cast<const spheropoly::CandidateCacheHot<Real>&>(g->cache));
		prefetchObject(g->points);
		prefetchObject(g->normals);
		prefetchObject(g->depths);
		prefetchObject(g->keys);
		prefetchObject(g->weights);
		prefetchObject(g->components);
	}
	void prefetchLawData(const IPhys* ip)
	{
		if (!ip || typeid(*ip) != typeid(SpheroPolyPhys)) return;
		const auto& ph = static_cast<const SpheroPolyPhys&>(*ip);
		prefetchData(ph.springKeys);
		prefetchData(ph.springs);
		prefetchData(ph.springNormals);
		prefetchData(ph.springPoints);
		prefetchData(ph.springDepths);
		prefetchData(ph.depthOffsets);
		prefetchData(ph.springWeights);
		prefetchData(ph.forces);
	}
}

bool Ig2_SpheroPoly_Base::collide(
        const SpheroPoly::Core& A,
        const SpheroPoly::Core& B,
        const Vector3r&         pos1,
        const Quaternionr&      ori1,
        const Vector3r&         pos2,
        const Quaternionr&      ori2,
        SpheroPolyGeom&         g,
        bool                    force,
        bool                    countDeep,
        const IPhys*            law)
{
	if (twoSpheres(A, B)) { // the fast path
		vertexContact(A, B, pos1 + vertexOffset(A, ori1), pos2 + vertexOffset(B, ori2), pos2 - pos1, g);
		if (countDeep) reportDeep(g);
		return force || !g.depths.empty();
	}
	// Bounding-sphere rejection before any feature test.
	const Real reach = A.radius + B.radius;
	if ((pos2 - pos1).norm() > A.boundingRadius + B.boundingRadius + reach) {
		g.clear();
		return force;
	}
	// The contacts, in the frame of P, the much larger body or else the one with more vertices
	// (spheropoly::poseInFirst; the other one, Q, is transformed).
	const bool     swap = !spheropoly::poseInFirst(A, B);
	const auto&    P    = swap ? B : A;
	const auto&    Q    = swap ? A : B;
	const Matrix3r RQ   = (swap ? ori1 : ori2).toRotationMatrix();
	const Vector3r xQ   = swap ? pos1 : pos2;
	const Matrix3r RP   = (swap ? ori2 : ori1).toRotationMatrix();
	const Vector3r xP   = swap ? pos2 : pos1;
	// The cache pays off for bodies with many features (hoppers, rough plates); for small ones
	// selecting the candidates anew is cheaper than testing the wider cached set.
	const bool cached = !cullFeatures || (candidateMargin > 0 && A.featureCount() + B.featureCount() >= cacheMinFeatures);
	g.cache.margin    = cullFeatures ? candidateMargin * reach : std::numeric_limits<Real>::infinity(); // infinite: every feature, selected once
	if (g.cache.keepCandidates != cached) g.cache.valid = false;
	g.cache.keepCandidates = cached; // not cached: the cache only lends its buffers (no allocation per step)
	g.cache.keepTerms      = cullFeatures && termMargin > 0;
	g.cache.termMargin     = termMargin * reach; // (kept terms stay valid for the slack they were kept with)
	// The call's buffers in one workspace per thread (hot in the cache from pair to pair), the
	// kernel's contacts too; the geometry keeps only what the pair carries from step to step.
	struct CallBuffers {
		spheropoly::CandidateCache<Real>              workspace;
		std::vector<spheropoly::FeatureContact<Real>> found;
	};
	thread_local CallBuffers buffers; // (one thread-local lookup per call, not two)
	auto&                    found = buffers.found;
	found.clear();
	prefetchLawData(law);
	spheropoly::FeatureContactFinder<Real> finder(P, Q, RP.transpose() * RQ, RP.transpose() * (xQ - xP), set(), &g.cache, &buffers.workspace);
	finder.blend(handoverBlend).find(found);
	const Real potential = finder.potential(); // of the contacts, / (kn / 2)

	// Sized once and written in place (a push_back per value would be a call of its own, five per contact).
	const std::size_t nc = found.size();
	// (Mostly the size of the last step: checked inline, resize is a call of its own.)
	if (g.points.size() != nc) g.points.resize(nc);
	if (g.normals.size() != nc) g.normals.resize(nc);
	if (g.depths.size() != nc) g.depths.resize(nc);
	if (g.keys.size() != nc) g.keys.resize(nc);
	if (g.weights.size() != nc) g.weights.resize(nc);
	if (g.components.size() != nc) g.components.resize(nc);
	g.potential    = potential;
	g.deepContacts = 0;
	// Deep: the depth reached the smaller spheroradius (a zero-thickness Facet does not count).
	const Real deepFrom = A.radius > 0 && B.radius > 0 ? math::min(A.radius, B.radius) : math::max(A.radius, B.radius);
	for (std::size_t i = 0; i < nc; ++i) {
		const auto& c = found[i];
		// Body 1's closest point and the normal from body 1 to body 2, in the world.
		const Vector3r x1 = xP + RP * (swap ? c.pointB : c.pointA);
		const Vector3r n  = swap ? Vector3r(-(RP * c.normal)) : Vector3r(RP * c.normal);
		g.points[i]       = radicalPoint(x1, n, c.distance, A.radius, B.radius);
		g.normals[i]      = n;
		g.depths[i]       = c.depth;
		g.keys[i]         = swap ? Vector2i(int(c.key.b), int(c.key.a)) : Vector2i(int(c.key.a), int(c.key.b));
		g.weights[i]      = c.weight;
		g.components[i]   = c.component;
		if (c.depth >= deepFrom || c.coreContact) ++g.deepContacts;
	}
	if (countDeep) reportDeep(g);
	return force || !g.depths.empty();
}

void Ig2_SpheroPoly_Base::reportDeep(const SpheroPolyGeom& g)
{
	if (g.deepContacts == 0) return;
	deepCount += g.deepContacts;
	if (warnDeep && !warned.exchange(true)) { // once per functor: the counter keeps the tally
		LOG_WARN(
		        "spheropoly: a contact depth reached the spheroradius (" << g.deepContacts
		                                                                 << " contacts this step): the cores may pass through each other; reduce O.dt. "
		                                                                    "Further cases are counted in Ig2 deepOverlaps.");
	}
}

bool Ig2_SpheroPoly_Base::skip(const Interaction& I, const std::string& why)
{
	if (skips.add())
		LOG_WARN(
		        getClassName() << ": bodies " << I.getId1() << " and " << I.getId2() << ": " << why
		                       << "; the pair is skipped (no contact) and the run goes on. Further cases are counted in " << getClassName()
		                       << ".skipped.");
	return false;
}

namespace {
	const char* const noGeometry = "a SpheroPoly without geometry (SpheroPoly() made with no keywords)";

	// Neither body can move under forces: their overlap cannot grow by integration, so it is no
	// time-step warning (two fixed plates of a container may well overlap by design).
	bool bothFixed(const State& a, const State& b) { return a.blockedDOFs == State::DOF_ALL && b.blockedDOFs == State::DOF_ALL; }

	SpheroPolyGeom& geomOf(const shared_ptr<Interaction>& I)
	{
		if (!I->geom) I->geom = shared_ptr<IGeom>(new SpheroPolyGeom);
		return static_cast<SpheroPolyGeom&>(*I->geom);
	}
}

bool Ig2_SpheroPoly_SpheroPoly_SpheroPolyGeom::go(
        const shared_ptr<Shape>&       s1,
        const shared_ptr<Shape>&       s2,
        const State&                   state1,
        const State&                   state2,
        const Vector3r&                shift2,
        const bool&                    force,
        const shared_ptr<Interaction>& I)
{
	const auto& a = static_cast<const SpheroPoly&>(*s1);
	const auto& b = static_cast<const SpheroPoly&>(*s2);
	if (!a.core || !b.core) return skip(*I, noGeometry);
	const auto& A = *a.core;
	const auto& B = *b.core;
	if (!twoSpheres(A, B)) { // (the fast path reads little: nothing to prefetch)
		if (I->geom) prefetchGeom(static_cast<const SpheroPolyGeom*>(I->geom.get()));
		if (I->phys) prefetchLines(I->phys.get(), sizeof(SpheroPolyPhys));
	}
	const Vector3r pos2 = state2.pos + shift2;
	if (!I->geom && (pos2 - state1.pos).norm() > A.boundingRadius + B.boundingRadius + A.radius + B.radius) return force;
	return collide(
	        A,
	        B,
	        state1.pos,
	        state1.ori,
	        pos2,
	        state2.ori,
	        geomOf(I),
	        force || I->isReal(),
	        !bothFixed(state1, state2),
	        I->phys.get()); // a real interaction is ended by the Law2
}

bool Ig2_Sphere_SpheroPoly_SpheroPolyGeom::go(
        const shared_ptr<Shape>&       s1,
        const shared_ptr<Shape>&       s2,
        const State&                   state1,
        const State&                   state2,
        const Vector3r&                shift2,
        const bool&                    force,
        const shared_ptr<Interaction>& I)
{
	const Real  r = static_cast<const Sphere&>(*s1).radius;
	const auto& b = static_cast<const SpheroPoly&>(*s2);
	if (!b.core) return skip(*I, noGeometry);
	const auto&    B    = *b.core;
	const Vector3r pos2 = state2.pos + shift2;
	if (!(r > 0 && math::isfinite(r))) return skip(*I, "a Sphere whose radius is not finite and > 0");
	if (!I->geom && (pos2 - state1.pos).norm() > r + B.boundingRadius + B.radius) return force;
	SpheroPolyGeom& g = geomOf(I);
	if (!g.proxy || g.proxyRadius != r) {
		g.proxy       = std::make_shared<const SpheroPoly::Core>(SpheroPoly::Core::build({ Vector3r::Zero() }, {}, {}, r)); // (valid: r checked)
		g.proxyRadius = r;
	}
	return collide(
	        *g.proxy,
	        B,
	        state1.pos,
	        state1.ori,
	        pos2,
	        state2.ori,
	        g,
	        force || I->isReal(),
	        !bothFixed(state1, state2)); // a real interaction is ended by the Law2
}

bool Ig2_Wall_SpheroPoly_SpheroPolyGeom::go(
        const shared_ptr<Shape>&       s1,
        const shared_ptr<Shape>&       s2,
        const State&                   state1,
        const State&                   state2,
        const Vector3r&                shift2,
        const bool&                    force,
        const shared_ptr<Interaction>& I)
{
	const Wall& w = static_cast<const Wall&>(*s1);
	const auto& b = static_cast<const SpheroPoly&>(*s2);
	if (!b.core) return skip(*I, noGeometry);
	const auto&    B    = *b.core;
	const int      ax   = w.axis;
	const Vector3r pos2 = state2.pos + shift2;
	const Real     off  = pos2[ax] - state1.pos[ax];
	const Real     side = w.sense != 0 ? Real(w.sense) : (off >= 0 ? Real(1) : Real(-1));
	if (!I->geom && side * off > B.boundingRadius + B.radius) return force;
	SpheroPolyGeom& g = geomOf(I);
	g.clear();
	g.deepContacts   = 0;
	Vector3r n       = Vector3r::Zero();
	n[ax]            = side;
	const Matrix3r R = state2.ori.toRotationMatrix();
	for (int v = 0; v < int(B.vertices.size()); ++v) {
		const Vector3r x     = pos2 + R * B.vertices[v];
		const Real     h     = side * (x[ax] - state1.pos[ax]); // height of the vertex above the plane
		const Real     depth = B.radius - h;
		if (!(depth > 0)) continue;
		Vector3r foot = x;
		foot[ax]      = state1.pos[ax];
		// A plane of zero thickness takes the force on its surface, at the vertex's foot.
		g.points.push_back(foot);
		g.normals.push_back(n);
		g.depths.push_back(depth);
		g.keys.push_back(Vector2i(
		        int(spheropoly::FeatureId::pack(spheropoly::FeatureType::Face, 0)),
		        int(spheropoly::FeatureId::pack(spheropoly::FeatureType::Vertex, v))));
		g.weights.push_back(1); // a plane: each vertex's term is its only one, its own contact
		g.components.push_back(int(g.components.size()));
		g.potential += depth * depth;
		if (depth >= B.radius) ++g.deepContacts;
	}
	if (!bothFixed(state1, state2)) reportDeep(g);
	return force || !g.depths.empty() || I->isReal(); // a real interaction is ended by the Law2
}

bool Ig2_Facet_SpheroPoly_SpheroPolyGeom::go(
        const shared_ptr<Shape>&       s1,
        const shared_ptr<Shape>&       s2,
        const State&                   state1,
        const State&                   state2,
        const Vector3r&                shift2,
        const bool&                    force,
        const shared_ptr<Interaction>& I)
{
	const Facet& f = static_cast<const Facet&>(*s1);
	const auto&  b = static_cast<const SpheroPoly&>(*s2);
	if (!b.core) return skip(*I, noGeometry);
	const auto&    B    = *b.core;
	const Vector3r pos2 = state2.pos + shift2;
	if (!I->geom || !static_cast<const SpheroPolyGeom&>(*I->geom).proxy) {
		// A zero-area facet (STL files hold them) has no proxy: the pair is skipped. The exception
		// of the validation is caught here, inside the loop's body, and never leaves it.
		std::vector<Vector3r> v(f.vertices.begin(), f.vertices.end());
		try {
			auto proxy = std::make_shared<const SpheroPoly::Core>(SpheroPoly::Core::build(v, {}, { { 0, 1, 2 } }, 0, /*allowZeroRadius=*/true));
			geomOf(I).proxy = std::move(proxy);
		} catch (const std::exception& e) {
			const std::string what = e.what(), prefix = "SpheroPoly: ";
			return skip(*I, "the Facet " + (what.compare(0, prefix.size(), prefix) == 0 ? what.substr(prefix.size()) : what));
		}
	}
	SpheroPolyGeom& g = geomOf(I);
	return collide(
	        *g.proxy,
	        B,
	        state1.pos,
	        state1.ori,
	        pos2,
	        state2.ori,
	        g,
	        force || I->isReal(),
	        !bothFixed(state1, state2)); // a real interaction is ended by the Law2
}

} // namespace yade
