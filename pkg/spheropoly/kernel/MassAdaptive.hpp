// Volume, first and second moments of a general (non-convex) spheropolytope
// B = {x : dist(x, P) ≤ R} by exact integration along lines and nested adaptive Gauss–Kronrod
// quadrature over the plane of lines.
//
// B is the union of convex primitives — a ball per vertex, a finite cylinder (no caps) per
// edge, a slab prism F × [−R, R] n per face — and, for every closed oriented component of the
// face mesh, the solid it bounds. On the line (x, y, ·) each primitive cuts one interval in
// closed form; the solid cuts intervals found by a consistent crossing count. The merged
// intervals give ∫1, ∫z, ∫z² exactly, hence all ten raw moments as a function of (x, y).
// These are integrated by adaptive G7–K15 in y (inner) for each node x of an adaptive G7–K15
// in x (outer), with one error budget: doc/mass-properties.md §4.
#pragma once

#include "spheropoly/kernel/MassMoments.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

namespace spheropoly {
namespace mass_detail {

	/// The ten raw moments integrated along lines: ∫1, ∫x, ∫y, ∫z, ∫x², ∫y², ∫z², ∫xy, ∫xz, ∫yz.
	template <class Real> using MomentVector = Eigen::Matrix<Real, 10, 1>;

	template <class Real> Moments<Real> momentsFromVector(const MomentVector<Real>& v)
	{
		Moments<Real> out;
		out.m0 = v[0];
		out.m1 << v[1], v[2], v[3];
		out.m2 << v[4], v[7], v[8], //
		        v[7], v[5], v[9],   //
		        v[8], v[9], v[6];
		return out;
	}

	/// Gauss–Kronrod 7/15 abscissae on [−1, 1] (non-negative half, descending) and weights.
	/// Odd indices of the Kronrod abscissae are the Gauss nodes.
	template <class Real> struct GaussKronrod15 {
		static constexpr std::array<long double, 8> node { 0.991455371120812639206854697526329L, 0.949107912342758524526189684047851L,
			                                           0.864864423359769072789712788640926L, 0.741531185599394439863864773280788L,
			                                           0.586087235467691130294144845693013L, 0.405845151377397166906606412076961L,
			                                           0.207784955007898467600689403773245L, 0.0L };
		static constexpr std::array<long double, 8> kronrod { 0.022935322010529224963732008058970L, 0.063092092629978553290700663189204L,
			                                              0.104790010322250183839876322541518L, 0.140653259715525918745189590510238L,
			                                              0.169004726639267902826583426598550L, 0.190350578064785409913256402421014L,
			                                              0.204432940075298892414161999234649L, 0.209482141084727828012999174891714L };
		static constexpr std::array<long double, 4> gauss { 0.129484966168869693270611432679082L,
			                                            0.279705391489276667901467771423780L,
			                                            0.381830050505118944950369775488975L,
			                                            0.417959183673469387755102040816327L };
	};

	/// One integrand evaluation: the value and an error bound carried in from a nested integral.
	template <class Real> struct ValueWithError {
		MomentVector<Real> value { MomentVector<Real>::Zero() };
		MomentVector<Real> error { MomentVector<Real>::Zero() };
	};

	template <class Real> struct Panel {
		Real               a { 0 }, b { 0 };
		MomentVector<Real> value { MomentVector<Real>::Zero() };
		MomentVector<Real> error { MomentVector<Real>::Zero() };
		Real               score { 0 };
	};

	/// K15 on [a, b]; error = |K15 − G7| (componentwise, not rescaled: a deliberately pessimistic
	/// estimate of the K15 error) plus the K15 quadrature of the nested errors.
	template <class Real, class F> Panel<Real> kronrodPanel(F& f, Real a, Real b, const MomentVector<Real>& weight)
	{
		using GK                       = GaussKronrod15<Real>;
		const Real         centre      = (a + b) / Real(2);
		const Real         half        = (b - a) / Real(2);
		MomentVector<Real> kronrodSum  = MomentVector<Real>::Zero();
		MomentVector<Real> gaussSum    = MomentVector<Real>::Zero();
		MomentVector<Real> nestedError = MomentVector<Real>::Zero();
		for (int i = 0; i < 8; ++i) {
			const Real x       = Real(GK::node[i]) * half;
			const Real wk      = Real(GK::kronrod[i]);
			const int  nPoints = (i == 7) ? 1 : 2;
			for (int side = 0; side < nPoints; ++side) {
				const ValueWithError<Real> fx = f(side == 0 ? centre + x : centre - x);
				kronrodSum += wk * fx.value;
				nestedError += wk * fx.error;
				if (i % 2 == 1) gaussSum += Real(GK::gauss[i / 2]) * fx.value;
			}
		}
		Panel<Real> panel;
		panel.a     = a;
		panel.b     = b;
		panel.value = half * kronrodSum;
		panel.error = (half * (kronrodSum - gaussSum)).cwiseAbs() + std::abs(half) * nestedError;
		panel.score = panel.error.cwiseProduct(weight).maxCoeff();
		return panel;
	}

	/// Globally adaptive quadrature of a vector integrand over [breaks.front(), breaks.back()],
	/// starting from one panel per break interval and bisecting the panel with the largest
	/// weighted error until max_k weight_k · Σ error_k ≤ tol or `maxPanels` is reached.
	template <class Real> struct AdaptiveResult {
		MomentVector<Real> value { MomentVector<Real>::Zero() };
		MomentVector<Real> error { MomentVector<Real>::Zero() };
		int                panels { 0 };
	};

	template <class Real, class F>
	AdaptiveResult<Real> adaptiveKronrod(F& f, const std::vector<Real>& breaks, const MomentVector<Real>& weight, Real tol, int maxPanels)
	{
		AdaptiveResult<Real> result;
		auto                 lower = [](const Panel<Real>& p, const Panel<Real>& q) { return p.score < q.score; };
		std::priority_queue<Panel<Real>, std::vector<Panel<Real>>, decltype(lower)> heap(lower);
		MomentVector<Real>                                                          total = MomentVector<Real>::Zero();
		for (std::size_t i = 0; i + 1 < breaks.size(); ++i) {
			if (!(breaks[i + 1] > breaks[i])) continue;
			Panel<Real> p = kronrodPanel(f, breaks[i], breaks[i + 1], weight);
			total += p.error;
			heap.push(p);
		}
		int panels = static_cast<int>(heap.size());
		while (!heap.empty() && total.cwiseProduct(weight).maxCoeff() > tol && panels < maxPanels) {
			const Panel<Real> worst = heap.top();
			const Real        mid   = (worst.a + worst.b) / Real(2);
			if (!(mid > worst.a && mid < worst.b)) break; // cannot bisect further in this precision
			heap.pop();
			Panel<Real> left  = kronrodPanel(f, worst.a, mid, weight);
			Panel<Real> right = kronrodPanel(f, mid, worst.b, weight);
			total += left.error + right.error - worst.error;
			heap.push(left);
			heap.push(right);
			++panels;
		}
		while (!heap.empty()) { // exact sums, free of the running-update drift
			result.value += heap.top().value;
			result.error += heap.top().error;
			heap.pop();
		}
		result.panels = panels;
		return result;
	}

	/// The dilated core as a union of primitives, in a frame where the integration lines run along z.
	template <class Real> class DilatedUnion {
	public:
		/// `points` in the integration frame; `edges` all distinct core edges; `faces` all faces with
		/// their unit normals (counter-clockwise loops); `solidFaces` the faces of closed oriented
		/// components (outward loops), whose interior belongs to the core.
		DilatedUnion(
		        const std::vector<Vec3<Real>>&         points,
		        const std::vector<std::array<int, 2>>& edges,
		        const std::vector<std::vector<int>>&   faces,
		        const std::vector<Vec3<Real>>&         normals,
		        const std::vector<int>&                solidFaces,
		        Real                                   radius)
		        : R_(radius)
		{
			for (const Vec3<Real>& c : points)
				addBall(c);
			for (const auto& e : edges) {
				const Vec3<Real> d = points[e[1]] - points[e[0]];
				const Real       L = d.norm();
				if (L > 0) addCylinder(points[e[0]], d / L, L);
			}
			for (std::size_t f = 0; f < faces.size(); ++f)
				addSlab(points, faces[f], normals[f]);
			for (int f : solidFaces)
				addSolidFace(points, faces[f], normals[f]);
		}

		/// x-extents of every primitive: the outer break points.
		std::vector<Real> xBreaks() const
		{
			std::vector<Real> out;
			for (const Box& b : boxes_) {
				out.push_back(b.xmin);
				out.push_back(b.xmax);
			}
			return out;
		}

		/// Primitives whose x-extent contains x, and their y break points at that x: the exact
		/// end points of each primitive's silhouette slice, so that every primitive's contribution
		/// starts and ends on panel boundaries (a thin sliver inside one panel could otherwise slip
		/// between all its nodes unseen by the error estimate).
		void select(Real x, std::vector<int>& active, std::vector<Real>& yBreaks) const
		{
			active.clear();
			yBreaks.clear();
			for (std::size_t i = 0; i < boxes_.size(); ++i) {
				const Box& b = boxes_[i];
				if (x < b.xmin || x > b.xmax) continue;
				active.push_back(static_cast<int>(i));
				Real lo = std::numeric_limits<Real>::infinity(), hi = -lo;
				switch (b.kind) {
					case Kind::Ball: discSlice(balls_[b.index].c.x(), balls_[b.index].c.y(), x, lo, hi); break;
					case Kind::Cylinder: {
						// the capsule's silhouette: the projected segment ⊕ disc R (a stadium)
						const Cylinder&  c = cylinders_[b.index];
						const Vec3<Real> q = c.p + c.L * c.d;
						discSlice(c.p.x(), c.p.y(), x, lo, hi);
						discSlice(q.x(), q.y(), x, lo, hi);
						const Real ex = q.x() - c.p.x(), ey = q.y() - c.p.y(), el = std::hypot(ex, ey);
						if (el > 0) {
							const Real                nx = -ey / el * R_, ny = ex / el * R_;
							const std::array<Real, 8> corners { c.p.x() + nx, c.p.y() + ny, c.p.x() - nx, c.p.y() - ny,
								                            q.x() + nx,   q.y() + ny,   q.x() - nx,   q.y() - ny };
							hullSlice(corners.data(), 4, x, lo, hi);
						}
						break;
					}
					case Kind::Slab: {
						const auto& pts = slabs_[b.index].projected;
						hullSlice(pts.data(), pts.size() / 2, x, lo, hi);
						break;
					}
					case Kind::SolidFace: {
						const auto& pts = solidFaces_[b.index].projected;
						hullSlice(pts.data(), pts.size() / 2, x, lo, hi);
						break;
					}
					default: break; // every enumerator is handled above
				}
				if (hi >= lo) {
					yBreaks.push_back(lo);
					yBreaks.push_back(hi);
				}
			}
		}

		/// The ten moments of B ∩ {line (x, y, ·)} (∫ over the merged chord intervals).
		MomentVector<Real> line(Real x, Real y, const std::vector<int>& active) const
		{
			intervals_.clear();
			crossings_.clear();
			for (int i : active) {
				const Box& b = boxes_[i];
				if (y < b.ymin || y > b.ymax) continue;
				Real t0 = 0, t1 = 0;
				bool hit = false;
				switch (b.kind) {
					case Kind::Ball: hit = chordBall(balls_[b.index], x, y, t0, t1); break;
					case Kind::Cylinder: hit = chordCylinder(cylinders_[b.index], x, y, t0, t1); break;
					case Kind::Slab: hit = chordSlab(slabs_[b.index], x, y, t0, t1); break;
					case Kind::SolidFace: crossSolidFace(solidFaces_[b.index], x, y); break;
					default: break; // every enumerator is handled above
				}
				if (hit && t1 > t0) intervals_.emplace_back(t0, t1);
			}
			solidIntervals();
			MomentVector<Real> out = MomentVector<Real>::Zero();
			if (intervals_.empty()) return out;
			std::sort(intervals_.begin(), intervals_.end());
			Real L0 = 0, L1 = 0, L2 = 0;
			Real lo = intervals_[0].first, hi = intervals_[0].second;
			auto flush = [&](Real a, Real c) {
				const Real len = c - a;
				L0 += len;
				L1 += len * (a + c) / Real(2);
				L2 += len * (a * a + a * c + c * c) / Real(3);
			};
			for (std::size_t k = 1; k < intervals_.size(); ++k) {
				if (intervals_[k].first > hi) {
					flush(lo, hi);
					lo = intervals_[k].first;
					hi = intervals_[k].second;
				} else {
					hi = std::max(hi, intervals_[k].second);
				}
			}
			flush(lo, hi);
			out << L0, x * L0, y * L0, L1, x * x * L0, y * y * L0, L2, x * y * L0, x * L1, y * L1;
			return out;
		}

		/// Sum of the primitives' own volumes: an upper bound of vol(B), used for scaling only.
		Real primitiveVolumeSum() const { return primitiveVolume_; }

	private:
		enum class Kind { Ball, Cylinder, Slab, SolidFace };
		struct Box {
			Kind kind;
			int  index;
			Real xmin, xmax, ymin, ymax;
		};
		struct Ball {
			Vec3<Real> c;
		};
		struct Cylinder {
			Vec3<Real> p, d;
			Real       L;
		};
		struct Slab { // {x : |n·x − offset| ≤ R, sideᵢ·x ≤ sideOffsetᵢ}
			Vec3<Real>              n;
			Real                    offset;
			std::vector<Vec3<Real>> side;
			std::vector<Real>       sideOffset;
			std::vector<Real>       projected; // x, y of the prism's vertices v ± R n
		};
		struct ProjectedEdge { // canonical end points (lower vertex index first) and direction sign
			Real ax, ay, bx, by;
			int  upward; // +1 when the face loop runs from a to b, −1 when from b to a
		};
		struct SolidFace {
			Vec3<Real>                 n;
			Real                       offset, zmin, zmax;
			std::vector<ProjectedEdge> edges;
			std::vector<Real>          projected; // x, y of the face's vertices
		};

		/// y-range of the disc of radius R about (cx, cy) on the vertical line at x, merged into [lo, hi].
		void discSlice(Real cx, Real cy, Real x, Real& lo, Real& hi) const
		{
			const Real dx = x - cx;
			if (std::abs(dx) > R_) return;
			const Real h = std::sqrt(std::max(Real(0), R_ * R_ - dx * dx));
			lo           = std::min(lo, cy - h);
			hi           = std::max(hi, cy + h);
		}

		/// y-range of the convex hull of n points (x₀,y₀,x₁,y₁,…) on the vertical line at x, merged
		/// into [lo, hi]: the hull's boundary is among the segments between pairs of points.
		static void hullSlice(const Real* pts, std::size_t n, Real x, Real& lo, Real& hi)
		{
			for (std::size_t i = 0; i < n; ++i) {
				const Real xi = pts[2 * i], yi = pts[2 * i + 1];
				if (xi == x) {
					lo = std::min(lo, yi);
					hi = std::max(hi, yi);
				}
				for (std::size_t j = i + 1; j < n; ++j) {
					const Real xj = pts[2 * j], yj = pts[2 * j + 1];
					if ((xi - x) * (xj - x) >= 0) continue; // both on one side (ties handled above)
					const Real y = yi + (x - xi) * (yj - yi) / (xj - xi);
					lo           = std::min(lo, y);
					hi           = std::max(hi, y);
				}
			}
		}

		void addBox(Kind kind, int index, Real xmin, Real xmax, Real ymin, Real ymax) { boxes_.push_back(Box { kind, index, xmin, xmax, ymin, ymax }); }

		void addBall(const Vec3<Real>& c)
		{
			balls_.push_back(Ball { c });
			addBox(Kind::Ball, int(balls_.size()) - 1, c.x() - R_, c.x() + R_, c.y() - R_, c.y() + R_);
			primitiveVolume_ += Real(4) / Real(3) * pi<Real>() * R_ * R_ * R_;
		}

		void addCylinder(const Vec3<Real>& p, const Vec3<Real>& d, Real L)
		{
			cylinders_.push_back(Cylinder { p, d, L });
			// a disc of radius R normal to d spans R·sqrt(1 − d_i²) along axis i
			const Real       rx = R_ * std::sqrt(std::max(Real(0), Real(1) - d.x() * d.x()));
			const Real       ry = R_ * std::sqrt(std::max(Real(0), Real(1) - d.y() * d.y()));
			const Vec3<Real> q  = p + L * d;
			addBox(Kind::Cylinder,
			       int(cylinders_.size()) - 1,
			       std::min(p.x(), q.x()) - rx,
			       std::max(p.x(), q.x()) + rx,
			       std::min(p.y(), q.y()) - ry,
			       std::max(p.y(), q.y()) + ry);
			primitiveVolume_ += pi<Real>() * R_ * R_ * L;
		}

		void addSlab(const std::vector<Vec3<Real>>& points, const std::vector<int>& loop, const Vec3<Real>& n)
		{
			Slab s;
			s.n       = n;
			s.offset  = n.dot(points[loop[0]]);
			Real xmin = std::numeric_limits<Real>::max(), xmax = -xmin, ymin = xmin, ymax = -xmin;
			for (std::size_t i = 0; i < loop.size(); ++i) {
				const Vec3<Real>& a    = points[loop[i]];
				const Vec3<Real>& b    = points[loop[(i + 1) % loop.size()]];
				const Vec3<Real>  side = (b - a).cross(n); // outward in the face plane
				if (side.squaredNorm() > 0) {
					s.side.push_back(side);
					s.sideOffset.push_back(side.dot(a));
				}
				for (Real sign : { Real(-1), Real(1) }) {
					const Vec3<Real> v = a + sign * R_ * n;
					s.projected.push_back(v.x());
					s.projected.push_back(v.y());
					xmin = std::min(xmin, v.x());
					xmax = std::max(xmax, v.x());
					ymin = std::min(ymin, v.y());
					ymax = std::max(ymax, v.y());
				}
			}
			slabs_.push_back(s);
			addBox(Kind::Slab, int(slabs_.size()) - 1, xmin, xmax, ymin, ymax);
			std::vector<Vec3<Real>> loopPoints;
			for (int v : loop)
				loopPoints.push_back(points[v]);
			primitiveVolume_ += Real(2) * R_ * std::abs(polygonAreaMoments(loopPoints, n).m0);
		}

		void addSolidFace(const std::vector<Vec3<Real>>& points, const std::vector<int>& loop, const Vec3<Real>& n)
		{
			SolidFace s;
			s.n       = n;
			s.offset  = n.dot(points[loop[0]]);
			s.zmin    = std::numeric_limits<Real>::max();
			s.zmax    = -s.zmin;
			Real xmin = s.zmin, xmax = -xmin, ymin = xmin, ymax = -xmin;
			for (std::size_t i = 0; i < loop.size(); ++i) {
				const int         ia = loop[i], ib = loop[(i + 1) % loop.size()];
				const Vec3<Real>& lowIndex  = points[std::min(ia, ib)];
				const Vec3<Real>& highIndex = points[std::max(ia, ib)];
				s.edges.push_back(ProjectedEdge { lowIndex.x(), lowIndex.y(), highIndex.x(), highIndex.y(), ia < ib ? 1 : -1 });
				const Vec3<Real>& a = points[ia];
				s.projected.push_back(a.x());
				s.projected.push_back(a.y());
				s.zmin = std::min(s.zmin, a.z());
				s.zmax = std::max(s.zmax, a.z());
				xmin   = std::min(xmin, a.x());
				xmax   = std::max(xmax, a.x());
				ymin   = std::min(ymin, a.y());
				ymax   = std::max(ymax, a.y());
			}
			solidFaces_.push_back(s);
			addBox(Kind::SolidFace, int(solidFaces_.size()) - 1, xmin, xmax, ymin, ymax);
		}

		bool chordBall(const Ball& s, Real x, Real y, Real& t0, Real& t1) const
		{
			const Real dx = x - s.c.x(), dy = y - s.c.y();
			const Real q = R_ * R_ - dx * dx - dy * dy;
			if (q <= 0) return false;
			const Real h = std::sqrt(q);
			t0           = s.c.z() - h;
			t1           = s.c.z() + h;
			return true;
		}

		/// Line o + t e_z against {x : 0 ≤ (x−p)·d ≤ L, |(x−p) − ((x−p)·d) d| ≤ R}.
		/// With w = o − p and w⊥ its part normal to d, the squared distance to the axis is
		/// A t² + 2 B t + C + R² with A = 1 − d_z² = d_x² + d_y², B = w⊥_z, C = |w⊥|² − R².
		bool chordCylinder(const Cylinder& c, Real x, Real y, Real& t0, Real& t1) const
		{
			const Vec3<Real> w(x - c.p.x(), y - c.p.y(), -c.p.z());
			const Real       along = w.dot(c.d);
			const Vec3<Real> perp  = w - along * c.d;
			const Real       A     = c.d.x() * c.d.x() + c.d.y() * c.d.y();
			const Real       B     = perp.z();
			const Real       C     = perp.squaredNorm() - R_ * R_;
			Real             lo = -std::numeric_limits<Real>::infinity(), hi = std::numeric_limits<Real>::infinity();
			if (A > 0) {
				const Real disc = B * B - A * C;
				if (disc <= 0) return false;
				const Real q  = -(B + std::copysign(std::sqrt(disc), B)); // no cancellation
				Real       r1 = q / A, r2 = C / q;
				if (r1 > r2) std::swap(r1, r2);
				lo = r1;
				hi = r2;
			} else if (C >= 0) {
				return false; // axis along z: the distance does not depend on t
			}
			// axial window 0 ≤ along + t d_z ≤ L
			if (c.d.z() != 0) {
				Real s0 = -along / c.d.z(), s1 = (c.L - along) / c.d.z();
				if (s0 > s1) std::swap(s0, s1);
				lo = std::max(lo, s0);
				hi = std::min(hi, s1);
			} else if (along < 0 || along > c.L) {
				return false;
			}
			t0 = lo;
			t1 = hi;
			return hi > lo;
		}

		/// Cyrus–Beck clip of the line o + t e_z against the slab prism's half-spaces.
		bool chordSlab(const Slab& s, Real x, Real y, Real& t0, Real& t1) const
		{
			Real lo = -std::numeric_limits<Real>::infinity(), hi = std::numeric_limits<Real>::infinity();
			auto clip = [&](Real rate, Real value) { // keep t with value + rate t ≤ 0
				if (rate > 0) hi = std::min(hi, -value / rate);
				else if (rate < 0)
					lo = std::max(lo, -value / rate);
				else if (value > 0)
					hi = -std::numeric_limits<Real>::infinity();
			};
			const Real height = s.n.x() * x + s.n.y() * y - s.offset;
			clip(s.n.z(), height - R_);
			clip(-s.n.z(), -height - R_);
			for (std::size_t i = 0; i < s.side.size() && hi > lo; ++i) {
				const Vec3<Real>& m = s.side[i];
				clip(m.z(), m.x() * x + m.y() * y - s.sideOffset[i]);
			}
			t0 = lo;
			t1 = hi;
			return hi > lo;
		}

		/// Winding number of the face's projection about (x, y) by rightward crossings, each edge
		/// tested from its canonical end points: the two faces sharing an edge see bitwise the
		/// same crossing with opposite signs, so the crossings of a closed surface always pair up.
		void crossSolidFace(const SolidFace& s, Real x, Real y) const
		{
			int winding = 0;
			for (const ProjectedEdge& e : s.edges) {
				if ((e.ay > y) == (e.by > y)) continue;
				const Real xc = e.ax + (y - e.ay) * (e.bx - e.ax) / (e.by - e.ay);
				if (xc > x) winding += (e.by > e.ay ? 1 : -1) * e.upward;
			}
			if (winding == 0) return;
			Real z = (s.zmin + s.zmax) / Real(2);
			if (s.n.z() != 0) {
				z = (s.offset - s.n.x() * x - s.n.y() * y) / s.n.z();
				z = std::min(std::max(z, s.zmin), s.zmax);
			}
			crossings_.emplace_back(z, winding);
		}

		/// Inside the solid where the count of crossings above is non-zero.
		void solidIntervals() const
		{
			if (crossings_.empty()) return;
			std::sort(crossings_.begin(), crossings_.end());
			int count = 0; // Σ windings of the faces above the current point, from below all faces
			for (const auto& c : crossings_)
				count += c.second;
			Real start = 0;
			for (const auto& c : crossings_) {
				const int before = count;
				count -= c.second;
				if (before == 0 && count != 0) start = c.first;
				if (before != 0 && count == 0) intervals_.emplace_back(start, c.first);
			}
		}

		Real                                       R_;
		Real                                       primitiveVolume_ { 0 };
		std::vector<Box>                           boxes_;
		std::vector<Ball>                          balls_;
		std::vector<Cylinder>                      cylinders_;
		std::vector<Slab>                          slabs_;
		std::vector<SolidFace>                     solidFaces_;
		mutable std::vector<std::pair<Real, Real>> intervals_;
		mutable std::vector<std::pair<Real, int>>  crossings_;
	};

	/// Break points sorted, with near-duplicates (closer than `gap`) removed.
	template <class Real> std::vector<Real> cleanBreaks(std::vector<Real> b, Real gap)
	{
		std::sort(b.begin(), b.end());
		std::vector<Real> out;
		for (Real v : b) {
			if (out.empty() || v - out.back() > gap) out.push_back(v);
		}
		if (!b.empty() && out.back() < b.back()) out.back() = b.back();
		return out;
	}

	/// Result of the nested integration: raw moments in the integration frame, their
	/// componentwise error bound estimate and the number of line evaluations.
	template <class Real> struct NestedResult {
		MomentVector<Real> value { MomentVector<Real>::Zero() };
		MomentVector<Real> error { MomentVector<Real>::Zero() };
		long long          evaluations { 0 };
	};

	/// Nested adaptive integration of the ten moments of `body`. `weight` scales each component
	/// (1/expected magnitude); the outer loop stops when max weight·error ≤ tol, the inner
	/// integrals are each held to tol·innerShare/(x range) so that they use at most that share.
	/// Break points replaced by `n` equal panels over their range (a cheap magnitude estimate).
	template <class Real> std::vector<Real> uniformBreaks(const std::vector<Real>& b, int n)
	{
		std::vector<Real> out;
		if (b.size() < 2) return out;
		for (int i = 0; i <= n; ++i)
			out.push_back(b.front() + (b.back() - b.front()) * Real(i) / Real(n));
		out.back() = b.back();
		return out;
	}

	/// `uniformPanels` > 0: ignore the break points and use that many equal panels per level,
	/// without refinement (the coarse pass that sets the error scales).
	template <class Real>
	NestedResult<Real> integrateNested(
	        const DilatedUnion<Real>& body,
	        const MomentVector<Real>& weight,
	        Real                      tol,
	        Real                      gap,
	        int                       maxOuterPanels,
	        int                       maxInnerPanels,
	        int                       uniformPanels = 0)
	{
		NestedResult<Real> out;
		std::vector<Real>  xb = cleanBreaks(body.xBreaks(), gap);
		if (uniformPanels > 0) xb = uniformBreaks(xb, uniformPanels);
		if (xb.size() < 2) return out;
		const Real        innerShare = Real(0.25);
		const Real        innerTol   = std::isfinite(tol) ? tol * innerShare / (xb.back() - xb.front()) : std::numeric_limits<Real>::infinity();
		std::vector<int>  active;
		std::vector<Real> yb;
		long long         evaluations = 0;
		auto              outer       = [&](Real x) {
                        ValueWithError<Real> r;
                        body.select(x, active, yb);
                        if (active.empty()) return r;
                        std::vector<Real> ybClean = cleanBreaks(yb, gap);
                        if (uniformPanels > 0) ybClean = uniformBreaks(ybClean, uniformPanels);
                        auto inner = [&](Real y) {
                                ValueWithError<Real> v;
                                v.value = body.line(x, y, active);
                                ++evaluations;
                                return v;
                        };
                        const AdaptiveResult<Real> in = adaptiveKronrod(inner, ybClean, weight, innerTol, maxInnerPanels);
                        r.value                       = in.value;
                        r.error                       = in.error;
                        return r;
		};
		const AdaptiveResult<Real> res = adaptiveKronrod(outer, xb, weight, tol * (Real(1) - innerShare), maxOuterPanels);
		out.value                      = res.value;
		out.error                      = res.error;
		out.evaluations                = evaluations;
		return out;
	}

} // namespace mass_detail
} // namespace spheropoly
