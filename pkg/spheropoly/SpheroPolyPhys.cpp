#include <pkg/spheropoly/SpheroPolyPhys.hpp>

#include <core/Body.hpp>
#include <core/Interaction.hpp>
#include <core/Scene.hpp>
#include <core/State.hpp>
#include <lib/high-precision/Constants.hpp>
#include <pkg/common/Sphere.hpp>
#include <pkg/dem/ScGeom.hpp>
#include <pkg/dem/ViscoelasticPM.hpp>
#include <pkg/spheropoly/SpheroPoly.hpp>


namespace yade {

YADE_PLUGIN((SpheroPolyPhys)(Ip2_FrictMat_FrictMat_SpheroPolyPhys));

SpheroPolyPhys::~SpheroPolyPhys() { }

void Ip2_FrictMat_FrictMat_SpheroPolyPhys::postLoad(Ip2_FrictMat_FrictMat_SpheroPolyPhys&)
{
	Real* const attrs[6] = { &kn, &ks, &mu, &en, &gammaN, &gammaT };
	const bool  ok[6]    = { math::isnan(kn) || (kn > 0 && math::isfinite(kn)),
		                 math::isnan(ks) || (ks >= 0 && math::isfinite(ks)),
		                 math::isnan(mu) || (mu >= 0 && math::isfinite(mu)),
		                 math::isnan(en) || (en > 0 && en <= 1),
		                 math::isnan(gammaN) || (gammaN >= 0 && math::isfinite(gammaN)),
		                 gammaT >= 0 && math::isfinite(gammaT) };
	const char* what[6] = { "kn must be finite and > 0 (or NaN)",          "ks must be finite and >= 0 (or NaN)",     "mu must be finite and >= 0 (or NaN)",
		                "en (restitution) must be in (0, 1] (or NaN)", "gammaN must be finite and >= 0 (or NaN)", "gammaT must be finite and >= 0" };
	std::string bad;
	for (int i = 0; i < 6 && bad.empty(); ++i)
		if (!ok[i]) bad = what[i];
	if (bad.empty() && !math::isnan(en) && !math::isnan(gammaN)) bad = "give en or gammaN, not both";
	if (bad.empty()) {
		for (int i = 0; i < 6; ++i)
			lastValid[i] = *attrs[i];
		return;
	}
	// Leave the functor as it was: every parameter back to its last valid value.
	for (int i = 0; i < 6; ++i)
		*attrs[i] = lastValid[i];
	throw std::invalid_argument("Ip2_FrictMat_FrictMat_SpheroPolyPhys: " + bad);
}

namespace {
	// The length that turns a Young modulus into a contact stiffness: the spheroradius.
	Real stiffnessLength(const Shape* s) { return roundingRadius(s, NaN); } // Wall, Facet: take the other body's
	Real harmonic(Real a, Real b) { return (a > 0 && b > 0) ? 2 * a * b / (a + b) : 0; }
}

void Ip2_FrictMat_FrictMat_SpheroPolyPhys::go(const shared_ptr<Material>& m1, const shared_ptr<Material>& m2, const shared_ptr<Interaction>& I)
{
	if (I->phys) return;
	const FrictMat& a  = static_cast<const FrictMat&>(*m1);
	const FrictMat& b  = static_cast<const FrictMat&>(*m2);
	const Body*     b1 = Body::byId(I->getId1(), scene).get();
	const Body*     b2 = Body::byId(I->getId2(), scene).get();
	Real            l1 = stiffnessLength(b1->shape.get()), l2 = stiffnessLength(b2->shape.get());
	if (math::isnan(l1)) l1 = l2;
	if (math::isnan(l2)) l2 = l1;

	const Real kn1 = a.young * l1, kn2 = b.young * l2;
	const Real k = math::isnan(kn) ? harmonic(kn1, kn2) : kn;
	Real       kt;
	if (!math::isnan(ks)) kt = ks;
	else if (math::isnan(kn))
		kt = harmonic(kn1 * a.poisson, kn2 * b.poisson);
	else
		kt = k * harmonic(a.poisson, b.poisson);
	const Real tanPhi = math::isnan(mu) ? math::tan(math::min(a.frictionAngle, b.frictionAngle)) : mu;
	Real       gamma  = 0;
	if (!math::isnan(gammaN)) gamma = gammaN;
	else if (!math::isnan(en) && en < 1) {
		const Real m1e = b1->isDynamic() ? b1->state->mass : Real(0), m2e = b2->isDynamic() ? b2->state->mass : Real(0);
		const Real me   = (m1e > 0 && m2e > 0) ? m1e * m2e / (m1e + m2e) : math::max(m1e, m2e);
		const Real le   = math::log(en);
		const Real zeta = -le / math::sqrt(Mathr::PI * Mathr::PI + le * le);
		gamma           = 2 * zeta * math::sqrt(k * me);
	}
	// A pair of YADE's sphere geometry (a YADE sphere against a sphere, a wall, a facet, a box)
	// with damping: YADE's linear spring-dashpot, Law2_ScGeom_ViscElPhys_Basic, with the same
	// stiffnesses, friction and dashpots (Law2_ScGeom_FrictPhys_CundallStrack has no dashpot).
	const auto fill = [&](FrictPhys& p) {
		p.kn                     = k;
		p.ks                     = kt;
		p.tangensOfFrictionAngle = tanPhi;
	};
	if ((gamma > 0 || gammaT > 0) && dynamic_cast<const ScGeom*>(I->geom.get())) {
		auto v = shared_ptr<ViscElPhys>(new ViscElPhys);
		fill(*v);
		v->cn   = gamma;
		v->cs   = gammaT;
		I->phys = v;
		return;
	}
	auto phys = shared_ptr<SpheroPolyPhys>(new SpheroPolyPhys);
	fill(*phys);
	phys->gammaT = gammaT;
	phys->gammaN = gamma;
	I->phys      = phys;
}

} // namespace yade
