// Mass properties (volume, centroid, inertia tensor, principal frame) of a spheropolytope
// P ⊕ B_R = {x : dist(x, P) ≤ R}, per unit density.
//
// The core P is given as vertices, edges (vertex pairs) and faces (planar convex vertex loops,
// counter-clockwise seen from outside for closed meshes). P is the union of all of them plus,
// for every closed oriented component of the face mesh, the solid it bounds.
//
// Two methods (doc/mass-properties.md):
//  * Convex P — a point, a segment, a plate (one face covering every vertex) or a closed
//    2-manifold whose vertices all lie behind every face plane — is done EXACTLY by the Steiner
//    decomposition: core + face prisms + edge cylinder wedges + vertex sphere sectors
//    (MassMoments.hpp). relError = 0, exact = true.
//  * Anything else goes to the nested adaptive line integration of MassAdaptive.hpp, whose
//    error estimate is returned in relError and held below relTol.
#pragma once

#include "spheropoly/kernel/MassAdaptive.hpp"
#include "spheropoly/kernel/MassMoments.hpp"
#include "spheropoly/kernel/Polytope.hpp"

#include <Eigen/Eigenvalues>

#include <array>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace spheropoly {

template <class Real> struct MassProperties {
	Real                      volume;           // of P ⊕ B_R
	Eigen::Matrix<Real, 3, 1> centroid;         // in the input frame
	Eigen::Matrix<Real, 3, 3> inertia;          // about the centroid, per unit density, input axes
	Eigen::Matrix<Real, 3, 1> principalMoments; // ascending
	Eigen::Matrix<Real, 3, 3> principalAxes;    // columns = principal directions, det = +1
	Real                      relError;         // estimated relative error bound of volume and inertia (0 when exact)
	bool                      exact;            // true when computed by a closed-form decomposition
	int                       evaluations;      // line evaluations of the adaptive method (0 when exact)
};

/// Which method a core is routed to (see classifyCore / massProperties).
enum class MassMethod { Auto, Adaptive };

namespace mass_detail {

	/// Validated core, shifted to a local origin (the centre of the vertices' bounding box).
	template <class Real> struct Core {
		Vec3<Real>                      origin;
		std::vector<Vec3<Real>>         p;     // vertices relative to origin
		std::vector<std::array<int, 2>> edges; // user edges ∪ face edges, distinct, a < b
		std::vector<std::vector<int>>   faces;
		std::vector<Vec3<Real>>         normals; // unit Newell normals of the faces
		Real                            size;    // bounding-box diagonal, or R for a point core
		Real                            tol;     // geometric tolerance of the classification
		Real                            R;
	};

	[[noreturn]] inline void fail(const std::string& what) { throw std::invalid_argument("massProperties: " + what); }

	template <class Real> Vec3<Real> newellNormal(const std::vector<Vec3<Real>>& p, const std::vector<int>& loop)
	{
		Vec3<Real>        n    = Vec3<Real>::Zero();
		const Vec3<Real>& base = p[loop[0]];
		for (std::size_t i = 1; i + 1 < loop.size(); ++i)
			n += (p[loop[i]] - base).cross(p[loop[i + 1]] - base);
		return n; // twice the vector area
	}

	template <class Real>
	Core<Real> prepareCore(
	        const std::vector<Vec3<Real>>&         vertices,
	        const std::vector<std::array<int, 2>>& edges,
	        const std::vector<std::vector<int>>&   faces,
	        Real                                   radius,
	        Real                                   relTol)
	{
		if (!(radius > 0) || !std::isfinite(radius)) fail("radius must be positive and finite");
		if (!(relTol > 0) || !std::isfinite(relTol)) fail("relTol must be positive and finite");
		if (vertices.empty()) fail("the core has no vertices");
		const int  nv = static_cast<int>(vertices.size());
		Vec3<Real> lo = vertices[0], hi = vertices[0];
		for (std::size_t i = 0; i < vertices.size(); ++i) {
			if (!vertices[i].allFinite()) fail("vertex " + std::to_string(i) + " is not finite");
			lo = lo.cwiseMin(vertices[i]);
			hi = hi.cwiseMax(vertices[i]);
		}
		Core<Real> core;
		core.R      = radius;
		core.origin = (lo + hi) / Real(2);
		for (const auto& v : vertices)
			core.p.push_back(v - core.origin);
		core.size = std::max((hi - lo).norm(), radius);
		core.tol  = Real(1e-10) * core.size;

		std::map<std::pair<int, int>, int> seen;
		auto                               addEdge = [&](int a, int b) {
                        if (a == b) return; // a zero-length edge is its vertex
                        const std::pair<int, int> key(std::min(a, b), std::max(a, b));
                        if (seen.emplace(key, 0).second) core.edges.push_back({ key.first, key.second });
		};
		for (std::size_t e = 0; e < edges.size(); ++e) {
			for (int v : edges[e])
				if (v < 0 || v >= nv) fail("edge " + std::to_string(e) + " has a vertex index out of range");
			addEdge(edges[e][0], edges[e][1]);
		}
		const Real L = coreLengthScale(vertices, radius);
		for (std::size_t f = 0; f < faces.size(); ++f) {
			const std::vector<int>& loop = faces[f];
			// The shape's own face check (Polytope.hpp), on the same (unshifted) vertices with the
			// same length scale, so that a face SpheroPoly accepts is accepted here, bit for bit.
			Vec3<Real>        n;
			const std::string why = faceProblem(vertices, loop, L, &n);
			if (!why.empty()) fail("face " + std::to_string(f) + " " + why);
			core.faces.push_back(loop);
			core.normals.push_back(n);
			for (std::size_t i = 0; i < loop.size(); ++i)
				addEdge(loop[i], loop[(i + 1) % loop.size()]);
		}
		return core;
	}

	/// Turn raw moments about `origin` into the public result.
	template <class Real> MassProperties<Real> finish(const Moments<Real>& raw, const Vec3<Real>& origin, Real relError, bool exact, int evaluations)
	{
		MassProperties<Real> out;
		out.volume               = raw.m0;
		const Vec3<Real> c       = raw.m1 / raw.m0;
		out.centroid             = origin + c;
		const Mat3<Real> central = raw.m2 - raw.m0 * c * c.transpose();
		Mat3<Real>       inertia = central.trace() * Mat3<Real>::Identity() - central;
		inertia                  = (inertia + inertia.transpose()) / Real(2);
		out.inertia              = inertia;
		Eigen::SelfAdjointEigenSolver<Mat3<Real>> solver(inertia);
		out.principalMoments = solver.eigenvalues();
		out.principalAxes    = solver.eigenvectors();
		const Real spread    = out.principalMoments[2] - out.principalMoments[0];
		if (spread <= Real(64) * std::numeric_limits<Real>::epsilon() * std::abs(out.principalMoments[2])) {
			out.principalAxes = Mat3<Real>::Identity(); // isotropic: every frame is principal; keep the input one
		} else if (out.principalAxes.determinant() < 0) {
			out.principalAxes.col(2) = -out.principalAxes.col(2);
		}
		out.relError    = relError;
		out.exact       = exact;
		out.evaluations = evaluations;
		return out;
	}

	/// Directed-edge → face map of a face set; false if some directed edge occurs twice.
	inline bool directedEdges(const std::vector<std::vector<int>>& faces, std::map<std::pair<int, int>, int>& owner)
	{
		owner.clear();
		for (std::size_t f = 0; f < faces.size(); ++f) {
			const auto& loop = faces[f];
			for (std::size_t i = 0; i < loop.size(); ++i) {
				const std::pair<int, int> key(loop[i], loop[(i + 1) % loop.size()]);
				if (!owner.emplace(key, static_cast<int>(f)).second) return false;
			}
		}
		return true;
	}

	/// One face corner at a vertex: the face and the loop neighbours before and after the vertex.
	struct Corner {
		int face, prev, next;
	};

	/// Faces around each vertex in counter-clockwise order seen from outside (one cycle per vertex),
	/// for a closed oriented 2-manifold. Walking from face F to the face holding the directed edge
	/// v → prev_F turns counter-clockwise. Returns false if some vertex link is not one cycle.
	inline bool vertexFans(const std::vector<std::vector<int>>& faces, int nVertices, std::vector<std::vector<Corner>>& fans)
	{
		std::vector<std::vector<Corner>> corners(nVertices);
		for (std::size_t f = 0; f < faces.size(); ++f) {
			const auto&       loop = faces[f];
			const std::size_t k    = loop.size();
			for (std::size_t i = 0; i < k; ++i)
				corners[loop[i]].push_back(Corner { static_cast<int>(f), loop[(i + k - 1) % k], loop[(i + 1) % k] });
		}
		fans.assign(nVertices, {});
		for (int v = 0; v < nVertices; ++v) {
			const auto& cs = corners[v];
			if (cs.empty()) continue;
			std::vector<Corner> fan { cs[0] };
			while (fan.size() <= cs.size()) {
				const int wanted = fan.back().prev;
				int       found  = -1;
				for (std::size_t j = 0; j < cs.size(); ++j)
					if (cs[j].next == wanted) found = static_cast<int>(j);
				if (found < 0) return false;
				if (found == 0) break;
				fan.push_back(cs[found]);
			}
			if (fan.size() != cs.size()) return false;
			fans[v] = fan;
		}
		return true;
	}

	template <class Real> Real signedVolume(const std::vector<Vec3<Real>>& p, const std::vector<std::vector<int>>& faces)
	{
		Real v = 0;
		for (const auto& loop : faces)
			for (std::size_t i = 1; i + 1 < loop.size(); ++i)
				v += tetrahedronFromOrigin(p[loop[0]], p[loop[i]], p[loop[i + 1]]).m0;
		return v;
	}

	inline std::vector<int> reversed(const std::vector<int>& loop) { return { loop.rbegin(), loop.rend() }; }

	/// Exact moments of P ⊕ B_R for a convex closed oriented 2-manifold P (a two-sided plate
	/// {F, reverse F} included): tetrahedra from the origin, a prism per face, a wedge of angle
	/// β = angle(n₁, n₂) = π − θ per edge, a sphere sector per vertex over its normal cone.
	template <class Real>
	Moments<Real>
	convexPolyhedronMoments(const std::vector<Vec3<Real>>& p, const std::vector<std::vector<int>>& faces, const std::vector<Vec3<Real>>& normals, Real R)
	{
		Moments<Real>           total;
		std::vector<Vec3<Real>> faceCentre(faces.size());
		for (std::size_t f = 0; f < faces.size(); ++f) {
			const auto&             loop = faces[f];
			std::vector<Vec3<Real>> pts;
			for (int v : loop)
				pts.push_back(p[v]);
			for (std::size_t i = 1; i + 1 < loop.size(); ++i)
				total += tetrahedronFromOrigin(pts[0], pts[i], pts[i + 1]);
			const Moments<Real> area = polygonAreaMoments(pts, normals[f]);
			faceCentre[f]            = area.m1 / area.m0;
			total += facePrism(area, normals[f], R);
		}
		std::map<std::pair<int, int>, int> owner;
		directedEdges(faces, owner);
		auto angleBetween = [](const Vec3<Real>& a, const Vec3<Real>& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); };
		for (const auto& entry : owner) {
			const int a = entry.first.first, b = entry.first.second;
			if (a > b) continue; // each undirected edge once
			const int        f1 = entry.second, f2 = owner.at({ b, a });
			const Vec3<Real> axis = p[b] - p[a];
			const Real       L    = axis.norm();
			if (!(L > 0)) continue;
			const Vec3<Real>  d  = axis / L;
			const Vec3<Real>& n1 = normals[f1];
			const Vec3<Real>  e1 = (n1 - n1.dot(d) * d).normalized();
			Vec3<Real>        e2 = d.cross(e1);
			if (e2.dot(faceCentre[f1] - p[a]) > 0) e2 = -e2; // sweep away from face f1, outwards
			Mat3<Real> Q;
			Q << d, e1, e2;
			total += cylinderWedgeLocal(L, R, angleBetween(n1, normals[f2])).rotated(Q).translated(p[a]);
		}
		std::vector<std::vector<Corner>> fans;
		vertexFans(faces, static_cast<int>(p.size()), fans);
		for (std::size_t v = 0; v < fans.size(); ++v) {
			const auto& fan = fans[v];
			if (fan.empty()) continue;
			std::vector<Vec3<Real>> a, m;
			std::vector<Real>       theta;
			for (std::size_t k = 0; k < fan.size(); ++k) {
				const Corner& here  = fan[k];
				const Corner& there = fan[(k + 1) % fan.size()];
				a.push_back(normals[here.face]);
				m.push_back((p[v] - p[here.prev]).normalized()); // arc k is normal to edge (v, prev)
				theta.push_back(angleBetween(normals[here.face], normals[there.face]));
			}
			total += sphereSector(sphericalPolygon(a, m, theta), R).translated(p[v]);
		}
		return total;
	}

	/// Capsule over the segment a → b: a full cylinder and a hemisphere at each end.
	template <class Real> Moments<Real> capsuleMoments(const Vec3<Real>& a, const Vec3<Real>& b, Real R)
	{
		const Vec3<Real> axis = b - a;
		const Real       L    = axis.norm();
		if (!(L > 0)) return ball(R).translated(a);
		const Vec3<Real> d  = axis / L;
		const Vec3<Real> e1 = d.unitOrthogonal();
		Mat3<Real>       Q;
		Q << d, e1, d.cross(e1);
		Moments<Real> total = cylinderWedgeLocal(L, R, Real(2) * pi<Real>()).rotated(Q).translated(a);
		total += hemisphere(Vec3<Real>(-d), R).translated(a);
		total += hemisphere(d, R).translated(b);
		return total;
	}

	/// Kind of core found by classifyCore.
	enum class CoreShape { Point, Segment, Plate, ConvexPolyhedron, General };

	/// Convexity and dimension of the core: decides whether the exact decomposition applies.
	template <class Real> struct Classification {
		CoreShape                     shape { CoreShape::General };
		std::array<int, 2>            segment { { 0, 0 } }; // Segment: end vertices of the hull
		std::vector<std::vector<int>> faces;                // Plate / ConvexPolyhedron: outward faces
		std::vector<Vec3<Real>>       normals;
	};

	/// Faces of closed oriented components (each directed edge matched by its reverse within the
	/// component); components wound inwards are reversed in `faces`/`normals`.
	template <class Real>
	std::vector<int> closedComponents(const std::vector<Vec3<Real>>& p, std::vector<std::vector<int>>& faces, std::vector<Vec3<Real>>& normals)
	{
		const int                                       nf = static_cast<int>(faces.size());
		std::map<std::pair<int, int>, std::vector<int>> undirected;
		for (int f = 0; f < nf; ++f)
			for (std::size_t i = 0; i < faces[f].size(); ++i) {
				const int a = faces[f][i], b = faces[f][(i + 1) % faces[f].size()];
				undirected[{ std::min(a, b), std::max(a, b) }].push_back(f);
			}
		std::vector<int> component(nf, -1);
		std::vector<int> out;
		for (int seed = 0; seed < nf; ++seed) {
			if (component[seed] >= 0) continue;
			std::vector<int> members { seed };
			component[seed] = seed;
			for (std::size_t k = 0; k < members.size(); ++k) {
				const auto& loop = faces[members[k]];
				for (std::size_t i = 0; i < loop.size(); ++i) {
					const int a = loop[i], b = loop[(i + 1) % loop.size()];
					for (int g : undirected[{ std::min(a, b), std::max(a, b) }])
						if (component[g] < 0) {
							component[g] = seed;
							members.push_back(g);
						}
				}
			}
			std::vector<std::vector<int>> loops;
			for (int f : members)
				loops.push_back(faces[f]);
			std::map<std::pair<int, int>, int> owner;
			bool                               closed = directedEdges(loops, owner);
			for (const auto& entry : owner)
				if (closed && !owner.count({ entry.first.second, entry.first.first })) closed = false;
			if (!closed) continue;
			if (signedVolume(p, loops) < 0)
				for (int f : members) {
					faces[f]   = reversed(faces[f]);
					normals[f] = -normals[f];
				}
			out.insert(out.end(), members.begin(), members.end());
		}
		return out;
	}

	template <class Real> Classification<Real> classifyCore(const Core<Real>& core)
	{
		Classification<Real> out;
		const auto&          p  = core.p;
		const int            nv = static_cast<int>(p.size());
		// Dimension: farthest vertex from vertex 0, then farthest from that line.
		int far = 0;
		for (int i = 0; i < nv; ++i)
			if ((p[i] - p[0]).squaredNorm() > (p[far] - p[0]).squaredNorm()) far = i;
		if ((p[far] - p[0]).norm() <= core.tol) {
			out.shape = CoreShape::Point;
			return out;
		}
		const Vec3<Real> d       = (p[far] - p[0]).normalized();
		Real             offLine = 0;
		for (int i = 0; i < nv; ++i) {
			const Vec3<Real> w = p[i] - p[0];
			offLine            = std::max(offLine, (w - w.dot(d) * d).norm());
		}
		if (offLine <= core.tol) {
			// Collinear: convex iff the edges cover the hull segment without a gap.
			int lo = 0, hi = 0;
			for (int i = 0; i < nv; ++i) {
				if ((p[i] - p[0]).dot(d) < (p[lo] - p[0]).dot(d)) lo = i;
				if ((p[i] - p[0]).dot(d) > (p[hi] - p[0]).dot(d)) hi = i;
			}
			std::vector<std::pair<Real, Real>> spans;
			for (const auto& e : core.edges) {
				Real s0 = (p[e[0]] - p[lo]).dot(d), s1 = (p[e[1]] - p[lo]).dot(d);
				if (s0 > s1) std::swap(s0, s1);
				spans.emplace_back(s0, s1);
			}
			std::sort(spans.begin(), spans.end());
			Real reach = 0;
			for (const auto& s : spans) {
				if (s.first > reach + core.tol) break;
				reach = std::max(reach, s.second);
			}
			if (reach >= (p[hi] - p[lo]).dot(d) - core.tol) {
				out.shape   = CoreShape::Segment;
				out.segment = { lo, hi };
			}
			return out;
		}

		std::vector<std::vector<int>> faces      = core.faces;
		std::vector<Vec3<Real>>       normals    = core.normals;
		const std::vector<int>        solidFaces = closedComponents(p, faces, normals);
		auto                          behindAll  = [&](const std::vector<std::vector<int>>& fs, const std::vector<Vec3<Real>>& ns) {
                        for (std::size_t f = 0; f < fs.size(); ++f)
                                for (int i = 0; i < nv; ++i)
                                        if (ns[f].dot(p[i] - p[fs[f][0]]) > core.tol) return false;
                        return true;
		};
		// Convex polyhedron: one closed component holding every face, every vertex behind every face.
		if (!faces.empty() && solidFaces.size() == faces.size()) {
			std::vector<std::vector<Corner>> fans;
			if (vertexFans(faces, nv, fans) && behindAll(faces, normals)) {
				out.shape   = CoreShape::ConvexPolyhedron;
				out.faces   = faces;
				out.normals = normals;
				return out;
			}
		}
		// Plate: every vertex lies in the (closed, convex) polygon of one face.
		for (std::size_t f = 0; f < faces.size(); ++f) {
			const auto&       loop   = faces[f];
			const Vec3<Real>& n      = normals[f];
			bool              covers = true;
			for (int i = 0; i < nv && covers; ++i) {
				if (std::abs(n.dot(p[i] - p[loop[0]])) > core.tol) covers = false;
				for (std::size_t k = 0; k < loop.size() && covers; ++k) {
					const Vec3<Real> edge = p[loop[(k + 1) % loop.size()]] - p[loop[k]];
					const Vec3<Real> side = edge.cross(n);
					if (side.dot(p[i] - p[loop[k]]) > core.tol * side.norm()) covers = false;
				}
			}
			if (covers) {
				out.shape   = CoreShape::Plate;
				out.faces   = { loop, reversed(loop) };
				out.normals = { n, -n };
				return out;
			}
		}
		return out;
	}

	/// Relative error bound of volume and inertia from the componentwise bound of the ten raw
	/// moments (first order in the errors): δC = δM2 − δM1 cᵀ − c δM1ᵀ + c cᵀ δM0, I = tr C − C.
	template <class Real> Real propagatedRelError(const MomentVector<Real>& value, const MomentVector<Real>& error)
	{
		const Moments<Real> m                  = momentsFromVector(value);
		const Moments<Real> e                  = momentsFromVector(error);
		const Vec3<Real>    c                  = (m.m1 / m.m0).cwiseAbs();
		const Mat3<Real>    dC                 = e.m2 + e.m1 * c.transpose() + c * e.m1.transpose() + e.m0 * c * c.transpose();
		const Mat3<Real>    dI                 = dC.trace() * Mat3<Real>::Identity() + dC;
		const Mat3<Real>    central            = m.m2 - m.m1 * m.m1.transpose() / m.m0;
		const Real          largestMomentBound = central.trace() - central.diagonal().minCoeff(); // ≤ λ_max(I)
		const Real          relVolume          = e.m0 / std::abs(m.m0);
		const Real          relInertia         = dI.maxCoeff() / largestMomentBound;
		return std::max(relVolume, relInertia);
	}

	template <class Real> MassProperties<Real> adaptiveMass(const Core<Real>& core, Real relTol)
	{
		std::vector<std::vector<int>> faces   = core.faces;
		std::vector<Vec3<Real>>       normals = core.normals;
		const std::vector<int>        solid   = closedComponents(core.p, faces, normals);
		const DilatedUnion<Real>      body(core.p, core.edges, faces, normals, solid, core.R);
		const Real                    gap         = Real(1e-12) * core.size;
		const int                     maxPanels   = 20000;
		long long                     evaluations = 0;
		// Pass 1: 8 × 8 equal K15 panels, for the magnitudes that scale the error norm.
		MomentVector<Real>       weight = MomentVector<Real>::Ones();
		const NestedResult<Real> coarse = integrateNested(body, weight, std::numeric_limits<Real>::infinity(), gap, 0, 0, 8);
		evaluations += coarse.evaluations;
		const Moments<Real> m        = momentsFromVector(coarse.value);
		const Real          volume   = std::max(m.m0, Real(4) / Real(3) * pi<Real>() * core.R * core.R * core.R);
		const Mat3<Real>    central  = m.m2 - m.m1 * m.m1.transpose() / m.m0;
		const Real          gyration = std::sqrt(std::max(central.trace() / m.m0, core.R * core.R * Real(0.6)));
		const Real          s0       = Real(0.5) * volume; // a margin for the coarse estimate
		weight << 1 / s0, 1 / (s0 * gyration), 1 / (s0 * gyration), 1 / (s0 * gyration), 1 / (s0 * gyration * gyration), 1 / (s0 * gyration * gyration),
		        1 / (s0 * gyration * gyration), 1 / (s0 * gyration * gyration), 1 / (s0 * gyration * gyration), 1 / (s0 * gyration * gyration);
		// Pass 2: refine; tighten and repeat if the propagated bound still exceeds relTol.
		Real               target = relTol / Real(4);
		NestedResult<Real> fine;
		Real               relError = std::numeric_limits<Real>::infinity();
		for (int attempt = 0; attempt < 4 && relError > relTol; ++attempt, target /= Real(4)) {
			fine = integrateNested(body, weight, target, gap, maxPanels, maxPanels);
			evaluations += fine.evaluations;
			relError = propagatedRelError(fine.value, fine.error);
		}
		const int evals = evaluations > std::numeric_limits<int>::max() ? std::numeric_limits<int>::max() : static_cast<int>(evaluations);
		return finish(momentsFromVector(fine.value), core.origin, relError, false, evals);
	}

} // namespace mass_detail

/// Mass properties of P ⊕ B_R per unit density. Convex cores are exact; others adaptive
/// (`relError` ≤ `relTol` unless the panel cap is hit, which `relError` then shows).
/// `method = MassMethod::Adaptive` forces the adaptive method (for cross-checks and benchmarks).
/// Throws std::invalid_argument naming the problem for bad input.
template <class Real>
MassProperties<Real> massProperties(
        const std::vector<Eigen::Matrix<Real, 3, 1>>& vertices,
        const std::vector<std::array<int, 2>>&        edges,
        const std::vector<std::vector<int>>&          faces,
        Real                                          radius,
        Real                                          relTol = Real(1e-6),
        MassMethod                                    method = MassMethod::Auto)
{
	using namespace mass_detail;
	const Core<Real> core = prepareCore(vertices, edges, faces, radius, relTol);
	if (method == MassMethod::Adaptive) return adaptiveMass(core, relTol);
	const Classification<Real> cls = classifyCore(core);
	switch (cls.shape) {
		case CoreShape::Point: {
			Vec3<Real> mean = Vec3<Real>::Zero();
			for (const auto& v : core.p)
				mean += v;
			mean /= Real(core.p.size());
			return finish(ball(radius).translated(mean), core.origin, Real(0), true, 0);
		}
		case CoreShape::Segment: return finish(capsuleMoments(core.p[cls.segment[0]], core.p[cls.segment[1]], radius), core.origin, Real(0), true, 0);
		case CoreShape::Plate:
		case CoreShape::ConvexPolyhedron: return finish(convexPolyhedronMoments(core.p, cls.faces, cls.normals, radius), core.origin, Real(0), true, 0);
		case CoreShape::General: break;
		default: break; // every enumerator is handled above
	}
	return adaptiveMass(core, relTol);
}

} // namespace spheropoly
