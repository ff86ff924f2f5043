// ContactForce.hpp -- the damper and the Coulomb friction of one physical contact.
//
// A pure function: no world, no YADE. A physical contact is one or more feature terms of the
// contact set (in the default set, the terms the inclusion-exclusion links together, see
// FeatureContact::component). Their elastic forces w k_n delta n are the gradient of the pair's
// potential and are applied term by term by the caller; what a contact adds on top of them is one
// thing for the whole contact, whatever the number and the signs of the weights of its terms:
//
//   * a normal dashpot, -gamma_n v_n along the contact's normal n (the direction of its elastic
//     force), clamped (unless attraction is allowed) so that the contact's total normal force
//     N = |F_e| - gamma_n v_n never pulls: N >= 0;
//   * a Cundall spring xi in the tangent plane, rotated with the contact frame as YADE's ScGeom
//     rotates its shear force (to first order in the normal's turn per step; what that leaves
//     along the new normal is taken off), xi += v_t dt, and a tangential dashpot -gamma_t v_t;
//     their sum is capped by Coulomb, |F_t| <= mu N, both scaled by the same factor when it slides.
//
// What each part of the force did over the step is returned for the energy books: the dampers'
// dissipation (what the clamped normal dashpot really did) and the slip's.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>

namespace spheropoly {

template <class Real> struct ContactLaw {
	Real kn = 0, ks = 0, mu = 0, gammaN = 0, gammaT = 0;
	bool allowAttraction = false;
};

template <class Real> struct ContactResponse {
	using Vec3       = Eigen::Matrix<Real, 3, 1>;
	Vec3 normal      = Vec3::Zero(); // the contact's unit normal (from body 1 to body 2)
	Real load        = 0;            // N: elastic plus damper, along normal (>= 0 unless attraction is allowed)
	Vec3 damper      = Vec3::Zero(); // the normal dashpot's force on body 2 (the elastic part is the terms')
	Vec3 shear       = Vec3::Zero(); // F_t: spring plus tangential dashpot, |shear| <= mu load
	Real viscous     = 0;            // energy the two dashpots dissipated over the step (>= 0 where the elastic load pushes)
	Real slip        = 0;            // energy the Coulomb slider dissipated over the step (>= 0)
	Real shearEnergy = 0;            // the spring's elastic energy |k_s xi|^2 / (2 k_s)
	bool sliding     = false;        // the Coulomb limit was reached
};

// The contact's response, and its spring updated in place.
//   elastic:   sum of its terms' elastic forces on body 2 (w k_n delta n)
//   pushDir:   a direction the contact pushes along (the weighted normals of its terms of positive
//              weight): the normal is elastic's direction, unless elastic does not push along
//              pushDir (a contact whose net elastic force would pull), then pushDir itself
//   vRel:      velocity of body 2 relative to body 1 at the contact point
//   spring:    last step's spring; oldNormal: last step's normal; twist: (omega1 + omega2) . oldNormal
//   fresh:     the spring is new or handed over (put into the tangent plane, length kept) rather
//              than carried (rotated with the frame)
template <class Real>
ContactResponse<Real> contactResponse(
        const ContactLaw<Real>&          law,
        const Eigen::Matrix<Real, 3, 1>& elastic,
        const Eigen::Matrix<Real, 3, 1>& pushDir,
        const Eigen::Matrix<Real, 3, 1>& vRel,
        Eigen::Matrix<Real, 3, 1>&       spring,
        const Eigen::Matrix<Real, 3, 1>& oldNormal,
        Real                             twist,
        bool                             fresh,
        Real                             dt)
{
	using Vec3 = Eigen::Matrix<Real, 3, 1>;
	ContactResponse<Real> r;
	const Real            e  = elastic.norm();
	const Real            ep = elastic.dot(pushDir);
	Real                  ne; // the elastic load along the normal
	if (ep > 0) {
		r.normal = elastic / e;
		ne       = e;
	} else { // no net push (or a pull) along the terms' own normals
		const Real p = pushDir.norm();
		r.normal     = p > 0 ? Vec3(pushDir / p) : (e > 0 ? Vec3(elastic / e) : Vec3(0, 0, 1));
		ne           = elastic.dot(r.normal);
	}
	const Vec3& n = r.normal;
	// The spring in the new tangent plane.
	if (fresh) {
		const Real len = spring.norm();
		const Vec3 t   = spring - spring.dot(n) * n;
		const Real tl  = t.norm();
		spring         = tl > 0 ? Vec3(t * (len / tl)) : Vec3::Zero();
	} else {
		spring -= spring.cross(oldNormal.cross(n));
		spring -= spring.cross((dt * Real(0.5) * twist) * oldNormal);
		// The rotation is first order in the normal's turn per step: what it leaves along the new
		// normal (second order) is taken off, so that F_t is tangential and Coulomb holds exactly.
		spring -= spring.dot(n) * n;
	}
	const Real vn = n.dot(vRel);
	const Vec3 vt = vRel - vn * n;
	// Normal dashpot, clamped so that the load never pulls.
	Real fd = -law.gammaN * vn;
	// (Where the terms' net elastic force itself pulls, ne < 0, the clamp cancels it: a contact
	// never pulls. That case does work the books count as the dashpot's, of either sign.)
	if (!law.allowAttraction && ne + fd < 0) fd = -ne;
	r.load   = ne + fd;
	r.damper = fd * n;
	// Tangential spring and dashpot, capped together by Coulomb.
	spring += vt * dt;
	Vec3       fs    = -law.ks * spring;
	Vec3       fv    = -law.gammaT * vt;
	const Vec3 trial = fs + fv;
	const Real cap   = law.mu * (r.load > 0 ? r.load : Real(0));
	if (trial.squaredNorm() > cap * cap) {
		const Real c = trial.norm() > 0 ? cap / trial.norm() : Real(0);
		// The slider's work: the spring force times the slip it takes off the spring.
		if (law.ks > 0) r.slip = (1 - c) * c * fs.squaredNorm() / law.ks;
		fs *= c;
		fv *= c;
		spring *= c;
		r.sliding = true;
	}
	r.shear       = fs + fv;
	r.viscous     = -(fd * vn + fv.dot(vt)) * dt;
	r.shearEnergy = law.ks > 0 ? fs.squaredNorm() / (2 * law.ks) : Real(0);
	return r;
}

} // namespace spheropoly
