// Closed-form volume, first and second moments of the pieces that make up a convex
// spheropolytope P ⊕ B_R (Steiner decomposition): polytope tetrahedra, face prisms, edge
// cylinder wedges and vertex sphere sectors.
//
// Every piece is returned as raw moments about the origin of the frame it is expressed in:
//   m0 = ∫ dV,  m1 = ∫ x dV,  m2 = ∫ x xᵀ dV   (per unit density).
// Pieces are built in a local frame and moved with Moments::rotated / Moments::translated, so
// each formula below is written once, in its simplest frame. The derivations are in
// doc/mass-properties.md §2.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <vector>

namespace spheropoly {
namespace mass_detail {

	template <class Real> using Vec3 = Eigen::Matrix<Real, 3, 1>;
	template <class Real> using Mat3 = Eigen::Matrix<Real, 3, 3>;

	template <class Real> inline Real pi() { return Real(3.141592653589793238462643383279502884L); }

	/// Raw moments m0, m1, m2 of a body of unit density about the frame origin.
	template <class Real> struct Moments {
		Real       m0 { 0 };
		Vec3<Real> m1 { Vec3<Real>::Zero() };
		Mat3<Real> m2 { Mat3<Real>::Zero() };

		Moments& operator+=(const Moments& other)
		{
			m0 += other.m0;
			m1 += other.m1;
			m2 += other.m2;
			return *this;
		}

		/// Moments of the same body after the rigid translation x → x + shift.
		Moments translated(const Vec3<Real>& shift) const
		{
			Moments out;
			out.m0 = m0;
			out.m1 = m1 + m0 * shift;
			out.m2 = m2 + m1 * shift.transpose() + shift * m1.transpose() + m0 * shift * shift.transpose();
			return out;
		}

		/// Moments of the same body after the rotation x → Q x about the origin.
		Moments rotated(const Mat3<Real>& Q) const
		{
			Moments out;
			out.m0 = m0;
			out.m1 = Q * m1;
			out.m2 = Q * m2 * Q.transpose();
			return out;
		}
	};

	/// Tetrahedron (0, a, b, c), signed: positive when a·(b×c) > 0.
	/// ∫ x xᵀ over a tetrahedron = V/20 (Σ vᵢvᵢᵀ + s sᵀ), s = Σ vᵢ (the vertex at 0 adds nothing).
	template <class Real> Moments<Real> tetrahedronFromOrigin(const Vec3<Real>& a, const Vec3<Real>& b, const Vec3<Real>& c)
	{
		Moments<Real>    out;
		const Real       volume = a.dot(b.cross(c)) / Real(6);
		const Vec3<Real> s      = a + b + c;
		out.m0                  = volume;
		out.m1                  = volume * s / Real(4);
		out.m2                  = (volume / Real(20)) * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
		return out;
	}

	/// Area moments of a planar convex polygon (fan of triangles from its first vertex):
	/// m0 = area, m1 = ∫ x dA, m2 = ∫ x xᵀ dA. Triangle: ∫ x xᵀ dA = A/12 (Σ vᵢvᵢᵀ + s sᵀ).
	/// `normal` is the unit normal the loop turns counter-clockwise about.
	template <class Real> Moments<Real> polygonAreaMoments(const std::vector<Vec3<Real>>& loop, const Vec3<Real>& normal)
	{
		Moments<Real>     out;
		const Vec3<Real>& a = loop[0];
		for (std::size_t i = 1; i + 1 < loop.size(); ++i) {
			const Vec3<Real>& b    = loop[i];
			const Vec3<Real>& c    = loop[i + 1];
			const Real        area = ((b - a).cross(c - a)).dot(normal) / Real(2);
			const Vec3<Real>  s    = a + b + c;
			out.m0 += area;
			out.m1 += area * s / Real(3);
			out.m2 += (area / Real(12)) * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
		}
		return out;
	}

	/// Right prism {x + t n : x ∈ F, t ∈ [0, R]} over a planar face F with area moments `face`
	/// and unit normal n: ∫ f = ∫_F ∫_0^R f(x + t n) dt dA, term by term in t.
	template <class Real> Moments<Real> facePrism(const Moments<Real>& face, const Vec3<Real>& n, Real R)
	{
		Moments<Real> out;
		const Real    A = face.m0;
		out.m0          = A * R;
		out.m1          = R * face.m1 + (R * R / Real(2)) * A * n;
		out.m2 = R * face.m2 + (R * R / Real(2)) * (face.m1 * n.transpose() + n * face.m1.transpose()) + (R * R * R / Real(3)) * A * n * n.transpose();
		return out;
	}

	/// Cylinder wedge in its local frame: axis e_x from 0 to L, radius R, opening angle β measured
	/// from e_y towards e_z: {(s, r cos φ, r sin φ) : s ∈ [0,L], r ∈ [0,R], φ ∈ [0,β]}, β ∈ [0, 2π].
	/// β = 2π is a full cylinder, β = π a half cylinder (the edge of a plate).
	template <class Real> Moments<Real> cylinderWedgeLocal(Real L, Real R, Real beta)
	{
		Moments<Real> out;
		const Real    sinB        = std::sin(beta);
		const Real    halfSin     = std::sin(beta / Real(2));
		const Real    oneMinusCos = Real(2) * halfSin * halfSin; // 1 − cos β without cancellation
		const Real    sin2B       = std::sin(Real(2) * beta);
		const Real    sectorArea  = R * R * beta / Real(2);
		const Real    R3          = R * R * R;
		const Real    R4          = R3 * R;
		out.m0                    = L * sectorArea;
		out.m1 << L * L / Real(2) * sectorArea, L * R3 / Real(3) * sinB, L * R3 / Real(3) * oneMinusCos;
		out.m2(0, 0) = L * L * L / Real(3) * sectorArea;
		out.m2(0, 1) = L * L / Real(2) * R3 / Real(3) * sinB;
		out.m2(0, 2) = L * L / Real(2) * R3 / Real(3) * oneMinusCos;
		out.m2(1, 1) = L * R4 / Real(4) * (beta / Real(2) + sin2B / Real(4));
		out.m2(2, 2) = L * R4 / Real(4) * (beta / Real(2) - sin2B / Real(4));
		out.m2(1, 2) = L * R4 / Real(8) * sinB * sinB;
		out.m2(1, 0) = out.m2(0, 1);
		out.m2(2, 0) = out.m2(0, 2);
		out.m2(2, 1) = out.m2(1, 2);
		return out;
	}

	/// Integrals over a spherical polygon Ω ⊂ S²: solid angle |Ω|, ∫ u dΩ and ∫ u uᵀ dΩ.
	template <class Real> struct SphericalPolygonIntegrals {
		Real       solidAngle { 0 };
		Vec3<Real> first { Vec3<Real>::Zero() };
		Mat3<Real> second { Mat3<Real>::Zero() };
	};

	/// Spherical polygon given by its vertices aₖ (unit), the unit normal mₖ of the great circle of
	/// arc aₖ → aₖ₊₁ pointing into the polygon, and the arc lengths θₖ ∈ [0, π]. The polygon is
	/// traversed counter-clockwise seen from outside, so mₖ ∝ aₖ × aₖ₊₁ when θₖ ∈ (0, π). It must be
	/// convex (every turning angle in [0, π]), as the normal cone of a convex polytope's vertex is.
	/// Passing mₖ explicitly keeps arcs of length 0 (flat edges) and π (plate vertices) well defined.
	///  * Gauss–Bonnet: |Ω| = 2π − Σ ψₖ, ψₖ the turning angle at aₖ between mₖ₋₁ and mₖ (atan2).
	///  * Divergence theorem on the unit cone C over Ω, with ∇·(constant) = 0 and ∇xᵢ = eᵢ:
	///      ∫ u dΩ = Σ (θₖ/2) mₖ,
	///      ∫ u uᵀ dΩ = (|Ω|/3) I + (1/3) Σ 2 sin(θₖ/2) mₖ bₖᵀ,  bₖ the midpoint of arc k,
	///    the flat sides of C being circular sectors whose first moment is (2/3) sin(θ/2) bₖ.
	template <class Real>
	SphericalPolygonIntegrals<Real> sphericalPolygon(const std::vector<Vec3<Real>>& a, const std::vector<Vec3<Real>>& m, const std::vector<Real>& theta)
	{
		SphericalPolygonIntegrals<Real> out;
		const std::size_t               K       = a.size();
		Real                            turning = 0;
		for (std::size_t k = 0; k < K; ++k) {
			const Vec3<Real>& mPrev = m[(k + K - 1) % K];
			Real              psi   = std::atan2(mPrev.cross(m[k]).dot(a[k]), mPrev.dot(m[k]));
			// The polygons here are convex (normal cones), so ψ ∈ [0, π]: a value near −π is a
			// turn of π whose sine rounded (or was a signed zero) below 0, e.g. a lune of angle 0.
			if (psi < -pi<Real>() / Real(2)) psi += Real(2) * pi<Real>();
			turning += psi;
		}
		out.solidAngle   = Real(2) * pi<Real>() - turning;
		Mat3<Real> sides = Mat3<Real>::Zero();
		for (std::size_t k = 0; k < K; ++k) {
			const Real       half    = theta[k] / Real(2);
			const Vec3<Real> tangent = m[k].cross(a[k]);
			const Vec3<Real> mid     = std::cos(half) * a[k] + std::sin(half) * tangent;
			out.first += half * m[k];
			sides += (Real(2) * std::sin(half)) * m[k] * mid.transpose();
		}
		const Mat3<Real> second = (out.solidAngle / Real(3)) * Mat3<Real>::Identity() + sides / Real(3);
		out.second              = (second + second.transpose()) / Real(2);
		return out;
	}

	/// Sphere sector {r u : r ∈ [0,R], u ∈ Ω} about its apex: m0 = R³|Ω|/3, m1 = R⁴/4 ∫u,
	/// m2 = R⁵/5 ∫u uᵀ (dV = r² dr dΩ).
	template <class Real> Moments<Real> sphereSector(const SphericalPolygonIntegrals<Real>& omega, Real R)
	{
		Moments<Real> out;
		const Real    R3 = R * R * R;
		out.m0           = R3 / Real(3) * omega.solidAngle;
		out.m1           = R3 * R / Real(4) * omega.first;
		out.m2           = R3 * R * R / Real(5) * omega.second;
		return out;
	}

	/// Hemisphere of radius R about its centre, on the side of the unit vector `pole`: the spherical
	/// polygon is four quarter arcs of the equator, each with inward normal `pole`.
	template <class Real> Moments<Real> hemisphere(const Vec3<Real>& pole, Real R)
	{
		const Vec3<Real>              e1 = pole.unitOrthogonal();
		const Vec3<Real>              e2 = pole.cross(e1);
		const std::vector<Vec3<Real>> a { e1, e2, -e1, -e2 };
		const std::vector<Vec3<Real>> m(4, pole);
		const std::vector<Real>       theta(4, pi<Real>() / Real(2));
		return sphereSector(sphericalPolygon(a, m, theta), R);
	}

	/// Full ball of radius R about its centre: V = 4πR³/3, ∫ x xᵀ = (4π/15) R⁵ I.
	template <class Real> Moments<Real> ball(Real R)
	{
		Moments<Real> out;
		const Real    R3 = R * R * R;
		out.m0           = Real(4) / Real(3) * pi<Real>() * R3;
		out.m2           = Real(4) / Real(15) * pi<Real>() * R3 * R * R * Mat3<Real>::Identity();
		return out;
	}

} // namespace mass_detail
} // namespace spheropoly
