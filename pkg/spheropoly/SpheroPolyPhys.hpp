// SpheroPolyPhys: the physics of a multi-contact interaction (stiffnesses, friction, damping,
// and one tangential spring per feature contact), and its Ip2 from two FrictMat materials.
#pragma once

#include <core/Dispatching.hpp>
#include <pkg/common/ElastMat.hpp>
#include <pkg/dem/FrictPhys.hpp>

namespace yade {

class SpheroPolyPhys : public FrictPhys {
public:
	virtual ~SpheroPolyPhys();
	// clang-format off
	YADE_CLASS_BASE_DOC_ATTRS_CTOR(SpheroPolyPhys,FrictPhys,
		"Physics of a spheropolytope interaction. Every feature contact (term) of the :yref:`SpheroPolyGeom` is a linear normal spring of stiffness :yref:`kn<NormPhys.kn>` (its force $w k_n\\delta\\vec n$, the gradient of the pair's potential); "
		"every physical contact (:yref:`SpheroPolyGeom.components`: in the default set the terms the inclusion-exclusion links, elsewhere each term) adds one normal dashpot :yref:`gammaN<SpheroPolyPhys.gammaN>` along its normal, clamped so that the contact never pulls, "
		"and one Cundall tangential spring of stiffness :yref:`ks<NormShearPhys.ks>` with the dashpot :yref:`gammaT<SpheroPolyPhys.gammaT>`, together capped by Coulomb's limit $|\\vec F_t|\\le\\mu N$ on that contact's normal load $N$, "
		"$\\mu$ = :yref:`tangensOfFrictionAngle<FrictPhys.tangensOfFrictionAngle>`. "
		":yref:`normalForce<NormPhys.normalForce>` and :yref:`shearForce<NormShearPhys.shearForce>` hold the sums over the physical contacts (force on body 2). "
		"The spring lists hold one entry per physical contact, in the order of the contact labels (then, with ``resetSprings=False``, the stale springs).",
		((Real,gammaN,0,,"Normal viscous damping coefficient per physical contact [N s/m]."))
		((Real,gammaT,0,,"Tangential viscous damping coefficient per physical contact [N s/m]."))
		((vector<Vector3r>,springs,,Attr::readonly,"Tangential spring elongation $\\xi$ of each physical contact [m]."))
		((vector<Vector2i>,springKeys,,Attr::readonly,"Key of each spring: the feature-pair key (:yref:`SpheroPolyGeom.keys`) of its contact's term of largest $|w|\\delta$, by which the spring is found again next step (with stale springs kept, also keys not touching now)."))
		((vector<Vector3r>,springNormals,,(Attr::readonly),"Normal of each spring's contact at the last step (the direction of its elastic force), to rotate the spring with the contact frame."))
		((vector<Vector3r>,springPoints,,(Attr::readonly),"Point of each spring's contact at the last step (its terms' points weighted by $w\\delta$), where its dashpots and friction act, and to follow a contact across feature pairs."))
		((vector<Real>,springDepths,,(Attr::readonly),"Depth of each spring's contact at the last step [m]: that of one term of the contact's weight and share of the potential, $\\sqrt{\\sum w\\delta^2/\\sum w}$ (a term's own depth for a contact of one term; 0 for a stale spring kept by resetSprings=False)."))
		((vector<Real>,springWeights,,(Attr::readonly),"Weight of each spring's contact at the last step, the sum of its terms' :yref:`SpheroPolyGeom.weights`, for the energy of a contact that vanishes."))
		((vector<Real>,depthOffsets,,(Attr::readonly),"Depth offset $\\delta_0$ of each physical contact [m]: its normal spring acts on $\\delta-\\delta_0$. Non-zero only for a contact of one term that appeared at a finite depth (a switch of the Voronoi contact set), see :yref:`Law2_SpheroPolyGeom_SpheroPolyPhys_CundallStrack.offsetDeepBirths`."))
		((vector<Real>,loads,,Attr::readonly,"Normal load $N\\ge 0$ of each physical contact at the last step [N]: its terms' elastic forces along its normal plus its dashpot (with attraction allowed, of either sign)."))
		((vector<Vector3r>,shears,,Attr::readonly,"Tangential force $\\vec F_t$ of each physical contact on body 2 at the last step [N] (spring plus dashpot, $|\\vec F_t|\\le\\mu N$)."))
		((vector<Vector3r>,forces,,Attr::readonly,"Elastic force $w k_n(\\delta-\\delta_0)\\vec n$ on body 2 of each feature contact (term) at the last step [N], in the order of :yref:`SpheroPolyGeom.keys` (the dashpots and friction act per physical contact: :yref:`loads<SpheroPolyPhys.loads>`, :yref:`shears<SpheroPolyPhys.shears>`).")),
		createIndex();
	);
	// clang-format on
	REGISTER_CLASS_INDEX(SpheroPolyPhys, FrictPhys);
};
REGISTER_SERIALIZABLE(SpheroPolyPhys);

class Ip2_FrictMat_FrictMat_SpheroPolyPhys : public IPhysFunctor {
public:
	void go(const shared_ptr<Material>& m1, const shared_ptr<Material>& m2, const shared_ptr<Interaction>& I) override;
	void postLoad(Ip2_FrictMat_FrictMat_SpheroPolyPhys&);
	// The last valid (kn, ks, mu, en, gammaN, gammaT): an invalid assignment from Python restores
	// them, so the functor stays as it was. Starts at the defaults.
	Real lastValid[6] = { NaN, NaN, NaN, NaN, NaN, 0 };
	FUNCTOR2D(FrictMat, FrictMat);
	// clang-format off
	YADE_CLASS_BASE_DOC_ATTRS(Ip2_FrictMat_FrictMat_SpheroPolyPhys,IPhysFunctor,
		"Create a :yref:`SpheroPolyPhys` from two :yref:`FrictMat` materials.\n\n"
		"Stiffness per feature contact: :yref:`kn<Ip2_FrictMat_FrictMat_SpheroPolyPhys.kn>` directly (force per length, as in [GalindoTorres2009]_), or, if it is NaN, from the materials as YADE does for spheres: "
		"$k_n = 2k_1k_2/(k_1+k_2)$ with $k_i = E_i R_i$, $R_i$ the spheroradius (or sphere radius; a Wall or Facet takes the other body's). "
		"Shear: :yref:`ks<Ip2_FrictMat_FrictMat_SpheroPolyPhys.ks>`, or the same rule with $E_i\\nu_i$. "
		"Friction coefficient: :yref:`mu<Ip2_FrictMat_FrictMat_SpheroPolyPhys.mu>`, or $\\tan\\min(\\varphi_1,\\varphi_2)$ of the materials' friction angles. "
		"Damping: :yref:`gammaN<Ip2_FrictMat_FrictMat_SpheroPolyPhys.gammaN>` directly, or from a restitution coefficient :yref:`en<Ip2_FrictMat_FrictMat_SpheroPolyPhys.en>`: "
		"$\\zeta=-\\ln e/\\sqrt{\\pi^2+\\ln^2 e}$, $\\gamma_n = 2\\zeta\\sqrt{k_n m_e}$, $m_e=m_1m_2/(m_1+m_2)$ (a body that is not dynamic counts as infinitely heavy). "
		"$\\gamma_n$ and $\\gamma_t$ act per physical contact. With attraction allowed, one contact rebounds with exactly $e$ (the formula's assumption); with the default no-attraction clamp the contact ends when its load vanishes, before the overlap does, and rebounds a little faster (doc/contact-model.md gives the closed form and the measured values); $N$ contacts landing together (a face landing flat) damp as $\\zeta\\sqrt N$.\n\n"
		"A pair with YADE's sphere geometry (:yref:`ScGeom`: a YADE :yref:`Sphere` against a sphere, a wall, a facet or a box) gets a :yref:`ViscElPhys` instead when it is damped ($\\gamma_n > 0$ or $\\gamma_t > 0$), for YADE's linear spring-dashpot :yref:`Law2_ScGeom_ViscElPhys_Basic`, with the same $k_n$, $k_s$, friction and dashpots ($c_n=\\gamma_n$, $c_s=\\gamma_t$); undamped, a :yref:`SpheroPolyPhys` for :yref:`Law2_ScGeom_FrictPhys_CundallStrack`.",
		((Real,kn,NaN,Attr::triggerPostLoad,"Normal stiffness per feature contact (term) [N/m]; NaN: from the materials."))
		((Real,ks,NaN,Attr::triggerPostLoad,"Tangential stiffness per feature contact [N/m]; NaN: from the materials (or ks/kn = harmonic Poisson ratio when kn is given)."))
		((Real,mu,NaN,Attr::triggerPostLoad,"Friction coefficient; NaN: tan of the smaller friction angle of the materials."))
		((Real,en,NaN,Attr::triggerPostLoad,"Normal restitution coefficient in (0, 1]; NaN: use gammaN."))
		((Real,gammaN,NaN,Attr::triggerPostLoad,"Normal viscous damping coefficient [N s/m]; NaN with en NaN: no damping."))
		((Real,gammaT,0,Attr::triggerPostLoad,"Tangential viscous damping coefficient [N s/m]."))
	);
	// clang-format on
};
REGISTER_SERIALIZABLE(Ip2_FrictMat_FrictMat_SpheroPolyPhys);

} // namespace yade
