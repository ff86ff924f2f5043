// The damper and Coulomb friction of one physical contact (kernel/ContactForce.hpp), against
// what physics says: Coulomb's limit on the contact's own load, a load that never pulls, energy
// that the books close, and the restitution of the linear spring-dashpot in closed form, with
// and without the no-attraction clamp.
#include <spheropoly/kernel/ContactForce.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using spheropoly::ContactLaw;
using spheropoly::contactResponse;
using Vec3 = Eigen::Vector3d;

namespace {

ContactLaw<double> law(double gammaN, double mu, bool attraction = false)
{
	ContactLaw<double> l;
	l.kn              = 1e4;
	l.ks              = 5e3;
	l.mu              = mu;
	l.gammaN          = gammaN;
	l.gammaT          = 0.3 * gammaN;
	l.allowAttraction = attraction;
	return l;
}

Vec3 randomUnit(std::mt19937& rng)
{
	std::normal_distribution<double> g;
	Vec3                             v(g(rng), g(rng), g(rng));
	return v.normalized();
}

// A mass m on a spring-dashpot contact with a wall, head on, from speed v0: the restitution the
// leap-frog integration of contactResponse gives (exit speed / entry speed).
double simulatedRestitution(double m, double gammaN, bool attraction, double dt)
{
	const ContactLaw<double> l = law(gammaN, 0.0, attraction);
	const double             R = 0.1;         // spheroradius: contact while the gap x < R
	double                   x = R, v = -1.0; // height above the wall, velocity (leap-frog: v at half steps)
	Vec3                     spring = Vec3::Zero();
	for (int step = 0; step < 1000000; ++step) {
		x += v * dt;
		double f = 0;
		if (x < R) {
			const double delta = R - x;
			const auto   r = contactResponse(l, Vec3(0, 0, l.kn * delta), Vec3(0, 0, delta), Vec3(0, 0, v), spring, Vec3(0, 0, 1), 0.0, false, dt);
			f              = l.kn * delta + r.damper.z();
		} else if (v > 0)
			return v;
		v += f / m * dt;
	}
	return NAN;
}

// The same in closed form: overlap u(t) = (v0 / wd) exp(-zeta w t) sin(wd t). Without the clamp
// the contact ends at u = 0 (t = pi / wd): e = exp(-zeta pi / sqrt(1 - zeta^2)). With the clamp it
// ends where the force k u + gamma u' first vanishes (u > 0, u' < 0), found by bisection; the
// body leaves at the speed it has there.
double exactRestitution(double m, double gammaN, bool clamp)
{
	const double k = 1e4, w = std::sqrt(k / m), zeta = gammaN / (2 * std::sqrt(k * m)), wd = w * std::sqrt(1 - zeta * zeta);
	const auto   u  = [&](double t) { return std::exp(-zeta * w * t) * std::sin(wd * t) / wd; };
	const auto   du = [&](double t) { return std::exp(-zeta * w * t) * (std::cos(wd * t) - zeta * w / wd * std::sin(wd * t)); };
	if (!clamp) return std::exp(-zeta * M_PI / std::sqrt(1 - zeta * zeta));
	double     lo = 0.5 * M_PI / wd, hi = M_PI / wd; // the force is positive at the top (u' = 0 near it) and negative at u = 0
	const auto force = [&](double t) { return k * u(t) + gammaN * du(t); };
	if (force(lo) < 0) lo = 1e-9 / wd; // strong damping: the top is early
	for (int i = 0; i < 200; ++i) {
		const double mid           = 0.5 * (lo + hi);
		(force(mid) > 0 ? lo : hi) = mid;
	}
	return -du(0.5 * (lo + hi));
}

} // namespace

TEST(ContactForce, CoulombOnTheContactsOwnLoadAndNoPull)
{
	std::mt19937                           rng(7);
	std::uniform_real_distribution<double> U(0, 1);
	int                                    slid = 0, clamped = 0;
	for (int k = 0; k < 20000; ++k) {
		const auto l = law(50 * U(rng), U(rng));
		const Vec3 n = randomUnit(rng);
		// The net elastic force of a contact's terms: mostly along the pushing direction, sometimes not.
		const Vec3 elastic = l.kn * 0.01 * U(rng) * (n + 0.8 * U(rng) * randomUnit(rng));
		const Vec3 push    = n * (0.5 + U(rng));
		Vec3       spring  = 1e-3 * U(rng) * randomUnit(rng);
		const Vec3 vRel    = 3 * U(rng) * randomUnit(rng);
		// Last step's normal: turned by up to 0.01.
		const Vec3 nNow  = elastic.dot(push) > 0 ? Vec3(elastic.normalized()) : Vec3(push.normalized()); // the contact's normal
		const Vec3 nOld  = (nNow + 0.01 * U(rng) * randomUnit(rng)).normalized();
		const bool fresh = U(rng) < 0.5;
		if (!fresh) spring -= spring.dot(nOld) * nOld; // a carried spring lies in last step's plane
		const auto r = contactResponse(l, elastic, push, vRel, spring, nOld, U(rng), fresh, 1e-4);
		EXPECT_GE(r.load, 0.0);
		EXPECT_LE(r.shear.norm(), l.mu * r.load * (1 + 1e-12) + 1e-300) << k;
		EXPECT_NEAR(r.shear.dot(r.normal), 0.0, 1e-12 * (1 + r.shear.norm()));
		EXPECT_NEAR((r.normal - nNow).norm(), 0.0, 1e-12);
		EXPECT_NEAR(spring.dot(r.normal), 0.0, 1e-12 * (1e-3 + spring.norm()));
		EXPECT_GE(r.slip, 0.0);
		// The load is the elastic load along the normal plus the dashpot, or zero where the dashpot
		// would make it pull.
		const double ne = elastic.dot(r.normal);
		const double fd = -l.gammaN * r.normal.dot(vRel);
		EXPECT_NEAR(r.load, std::max(0.0, ne + fd), 1e-9 * (std::abs(ne) + std::abs(fd)));
		if (elastic.dot(push) > 0) {
			EXPECT_GE(r.viscous, -1e-15); // the dashpots only take energy out
		}
		slid += r.sliding;
		clamped += ne + fd < 0;
	}
	EXPECT_GT(slid, 1000); // the random inputs reach both regimes
	EXPECT_GT(clamped, 1000);
}

TEST(ContactForce, AttractionAllowedIsTheUnclampedDashpot)
{
	const auto l      = law(30, 0.5, true);
	Vec3       spring = Vec3::Zero();
	const auto r      = contactResponse(l, Vec3(0, 0, 10), Vec3(0, 0, 1), Vec3(0, 0, 2), spring, Vec3(0, 0, 1), 0.0, false, 1e-4);
	EXPECT_DOUBLE_EQ(r.load, 10 - 30 * 2.0);
	EXPECT_DOUBLE_EQ(r.damper.z(), -60.0);
}

TEST(ContactForce, SlidingDissipatesMuTimesLoadTimesDistance)
{
	// A contact under a constant load dragged at constant speed: after the spring has loaded, the
	// friction is mu N against the motion and the slider dissipates mu N per unit of distance.
	ContactLaw<double> l = law(0, 0.4);
	l.gammaT             = 0;
	const double dt = 1e-4, v = 0.5, N = 100;
	Vec3         spring = Vec3::Zero();
	double       slip = 0, distance = 0;
	for (int k = 0; k < 2000; ++k) {
		const auto r = contactResponse(l, Vec3(0, 0, N), Vec3(0, 0, 1), Vec3(v, 0, 0), spring, Vec3(0, 0, 1), 0.0, false, dt);
		if (k >= 1000) { // (loaded after mu N / (ks v) = 0.016 s = 160 steps)
			EXPECT_TRUE(r.sliding);
			EXPECT_NEAR(r.shear.x(), -l.mu * N, 1e-9);
			slip += r.slip;
			distance += v * dt;
		}
	}
	EXPECT_NEAR(slip / (l.mu * N * distance), 1.0, 1e-9);
}

TEST(ContactForce, RestitutionOfOneContactMatchesTheClosedForm)
{
	// Leap-frog error: first order in dt (the contact begins and ends between steps); at
	// dt = T/2000 (T = pi / wd) below 3e-3, and it falls with dt.
	for (double en : { 0.9, 0.5, 0.2 }) {
		const double m = 2.0, k = 1e4, le = std::log(en), zeta = -le / std::sqrt(M_PI * M_PI + le * le), gamma = 2 * zeta * std::sqrt(k * m);
		const double T = M_PI / std::sqrt(k / m);
		EXPECT_NEAR(exactRestitution(m, gamma, false), en, 1e-12);
		const double eFree = simulatedRestitution(m, gamma, true, T / 2000), eClamp = simulatedRestitution(m, gamma, false, T / 2000);
		EXPECT_NEAR(eFree / en, 1.0, 3e-3) << en;
		const double eClampExact = exactRestitution(m, gamma, true);
		EXPECT_GT(eClampExact, en); // the clamp ends the contact early: less of the dashpot's work
		EXPECT_NEAR(eClamp / eClampExact, 1.0, 3e-3) << en;
		const double eCoarse = simulatedRestitution(m, gamma, false, T / 200);
		EXPECT_LT(std::abs(eClamp / eClampExact - 1), std::abs(eCoarse / eClampExact - 1) + 1e-4) << en;
	}
}
