# encoding: utf-8
"""True triaxial test of yermis grains between six servo-controlled walls (Galindo-Torres et al.
2009, Fig. 4): consolidation at a confining pressure, then a drained shear path with the top wall
at constant strain rate: compression (lateral stresses held), extension at constant mean stress
(the lateral walls servo-controlled so that p stays constant) or extension by unloading (lateral
stresses held).

    yade scripts/triaxial.py                      (interactive)
    yade -n -x scripts/triaxial.py                (batch; small default: 27 grains, about 4 minutes)
    yade -n -x scripts/triaxial.py --paper        (1000 grains, quasi-static: 4 aspect ratios x 3 pressures)
    yade-batch -j2 scripts/triaxial_size.table scripts/triaxial.py   (the size study; then
    yade -n -x scripts/triaxial_summary.py --dir=out/triaxial-size)
    yade -n -x scripts/triaxial.py --picture      (also a picture of each sample at the end)
    yade -n -x scripts/triaxial.py --aspects=0.3,0.5 --pressures=50,100,200 --paths=compression

Parameters: command line (--name=value; lists comma-separated) or a yade-batch table column;
--help lists them. Writes into the output folder (default out/triaxial-<date>):
triaxial_<path>_a<aspect>_p<pressure>.csv per test (strains, stresses, q/p), triaxial_summary.csv
(peak and critical q/p, friction angle, dilatancy ratio and angle, servo error per test) and
triaxial.png (like Fig. 4).
"""
import os
import sys

from yade import spheropoly

# This tree's experiments (they may be newer than the installed copy).
ex = spheropoly.experimentsFromTree(os.path.join(os.path.dirname(os.path.abspath(sys.argv[0])), '..'))
SMALL = dict(aspects=(0.3, ), pressures=(100.0, ), paths=('compression', 'extension'), n=27, volume=0.3, strainRate=0.1, inertialNumber=0.0, maxStrain=0.1,
             kn=1e4, ks=8e3, kappa=1000.0, mu=0.25, consolidationMu=0.0, en=0.3, density=1.0, damping=0.2, gain=0.5, integralGain=0.05, wallSpeed=0.5,
             consolidationTime=4.0, safety=0.5, dt=0.0, seed=1, contactSet='unique', loadedFraction=0.05, picture=False)
PAPER = dict(aspects=(0.3, 0.4, 0.5, 0.6), pressures=(50.0, 100.0, 200.0), paths=('compression', 'extensionUnloading'), n=1000, inertialNumber=1e-3,
             maxStrain=0.15, consolidationTime=10.0)
HELP = dict(aspects='yermis aspect ratios', pressures='confining pressures', paths='compression and/or extension', n='grains per test', volume='grain volume',
            strainRate='axial strain rate [1/s] (authors: 1e-3)',
            inertialNumber='if > 0: the strain rate from the inertial number I = rate d sqrt(rho/p) (quasi-static: <= 1e-3)',
            loadedFraction='friction angles only from states where every wall carries this fraction of the pressure',
            maxStrain='axial (compression) or deviatoric (extension) strain at the end', kn='normal stiffness', ks='tangential stiffness',
            kappa='stiffness number kn/(p d), d the grain bounding diameter (0: kn, ks as given)', mu='Cundall friction coefficient of the shear',
            consolidationMu='friction during the consolidation', en='restitution', density='grain density', damping='numerical damping', gain='servo gain',
            integralGain='servo integral action during the shear (0: proportional only)', wallSpeed='largest servo wall speed',
            consolidationTime='longest consolidation', safety='time-step safety factor', dt='time step (0: from safety)', seed='random seed',
            contactSet='unique or paper', paper='paper-sized preset',
            picture='also a PNG of each sample at the end of its shear (triaxial_<path>_a<aspect>_p<pressure>_bodies.png)',
            out='output folder (default out/triaxial-<date>)')


def main():
    a = ex.common.scriptParams(__doc__, SMALL, PAPER, help=HELP)
    kw = dict(n=a.n, volume=a.volume, strainRate=a.strainRate, inertialNumber=a.inertialNumber, maxStrain=a.maxStrain, kn=a.kn, ks=a.ks, kappa=a.kappa, mu=a.mu,
              consolidationMu=a.consolidationMu, en=a.en, density=a.density, damping=a.damping, gain=a.gain, integralGain=a.integralGain, wallSpeed=a.wallSpeed,
              consolidationTime=a.consolidationTime, safety=a.safety, dt=a.dt, seed=a.seed, contactSet=a.contactSet, loadedFraction=a.loadedFraction)
    print('triaxial: aspects %s, pressures %s, paths %s; %d grains, %s, mu %g, %s%s' %
          (a.aspects, a.pressures, a.paths, a.n, 'inertial number %g' % a.inertialNumber if a.inertialNumber > 0 else 'strain rate %g' % a.strainRate, a.mu,
           'kn = %g p d' % a.kappa if a.kappa > 0 else 'kn %g' % a.kn, ' (paper-sized)' if a.paper else ''))
    summary = ex.triaxial.run(out=a.out, aspects=a.aspects, pressures=a.pressures, paths=a.paths, picture=a.picture, **kw)
    for path in ex.triaxial.PATHS:
        rows = [r for r in summary if r['path'] == path]
        for al in sorted(set(r['aspect'] for r in rows)):
            phis = [r['phi'] for r in rows if r['aspect'] == al]
            psis = [r['psi'] for r in rows if r['aspect'] == al]
            print('triaxial: %s, aspect %.2f: phi = %.1f deg (%.1f..%.1f over %d pressures), psi = %.1f deg' %
                  (path, al, sum(phis) / len(phis), min(phis), max(phis), len(phis), sum(psis) / len(psis)))


main()
