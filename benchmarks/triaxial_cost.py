# encoding: utf-8
"""Where the time of a quasi-static triaxial test goes: the cost per step of each engine and of the
Python around them, against the grain count.

    build/bin/yade -j1 -n -x benchmarks/triaxial_cost.py [--ns=64,125,250] [--shearStrain=0.002]

Per grain count: a Triaxial test (yermis, aspect 0.3, p = 100, kappa = 1000, I = 1e-3, the
experiment's time step) is consolidated as in the experiment, then sheared in compression to an
axial strain of ``--shearStrain`` with O.timingEnabled. Reported per step of the shear: each
engine's time (collider, interaction loop, integrator, the servo's PyRunner, the rest), the Python
of the shear loop between O.run chunks (progress, overlap sampling) as the wall time not spent in
engines, the interactions and feature contacts, and the steps a full test needs (its
consolidation plus a shear to ``maxStrain`` = 0.15 at this time step). The shares are ratios
measured in one run, so the machine's load moves them less than the times.

Writes benchmarks/results/triaxial_cost.{csv,json,png}.
"""
import argparse
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(sys.argv[0])))
import benchlib  # noqa: E402

from yade import spheropoly  # noqa: E402
from yade.wrapper import Omega  # noqa: E402

O = Omega()
ex = spheropoly.experimentsFromTree(os.path.join(os.path.dirname(os.path.abspath(sys.argv[0])), '..'))

PARTS = (('collider', ('SpheroPolyCollider', 'InsertionSortCollider')), ('interactions', ('SpheroPolyInteractionLoop', 'InteractionLoop')),
         ('newton', ('NewtonIntegrator', )), ('servo', ('PyRunner', )))
MAX_STRAIN = 0.15


def profile(n, shearStrain, safety):
    t = ex.triaxial.Triaxial(aspect=0.3, n=n, pressure=100.0, inertialNumber=1e-3, kappa=1000.0, maxStrain=shearStrain, consolidationTime=10.0, safety=safety,
                             quiet=True)
    t.build()
    t.consolidate()
    O.timingEnabled = True
    for e in O.engines:
        e.execTime = 0
    clock, it0 = time.time(), O.iter
    t.shear()
    wall, steps = time.time() - clock, O.iter - it0
    O.timingEnabled = False
    r = dict(n=n, steps=steps, dt=O.dt, safety=safety, msPerStep=1e3 * wall / steps, consolidationSteps=t.cost['consolidationSteps'])
    engineTime = 0.0
    for key, names in PARTS:
        s = sum(e.execTime for e in O.engines if e.__class__.__name__ in names) * 1e-9
        r[key + 'MsPerStep'] = 1e3 * s / steps
        engineTime += s
    total = sum(e.execTime for e in O.engines) * 1e-9
    r['otherEnginesMsPerStep'] = 1e3 * (total - engineTime) / steps
    r['pythonLoopMsPerStep'] = 1e3 * max(0.0, wall - total) / steps
    real = [i for i in O.interactions if i.isReal]
    r['interactions'] = len(real)
    r['featureContacts'] = sum(i.geom.nContacts for i in real if hasattr(i.geom, 'nContacts'))
    shearSteps = MAX_STRAIN / (t.strainRate * O.dt)
    r['fullTestSteps'] = t.cost['consolidationSteps'] + shearSteps
    r['fullTestHours'] = r['fullTestSteps'] * r['msPerStep'] * 1e-3 / 3600
    return r


def main():
    ap = argparse.ArgumentParser(description=__doc__.strip().splitlines()[0])
    ap.add_argument('--ns', default='64,125,250', help='grain counts')
    ap.add_argument('--shearStrain', type=float, default=0.002, help='axial strain of the timed shear')
    ap.add_argument('--safety', type=float, default=0.5, help='time-step safety factor (the experiment\'s default)')
    ap.add_argument('--out', default=benchlib.RESULTS, help='output folder')
    a = benchlib.options(ap)
    rows = []
    for n in benchlib.intList(a.ns, 'ns', 8):
        r = profile(n, a.shearStrain, a.safety)
        rows.append(r)
        parts = ', '.join('%s %.3f' % (k, r[k + 'MsPerStep']) for k, _ in PARTS + (('otherEngines', ()), ('pythonLoop', ())))
        print('triaxial_cost: %4d grains: %.3f ms/step (%s ms); %d interactions, %d feature contacts; a full test: %.3g steps, %.1f h on one core' %
              (n, r['msPerStep'], parts, r['interactions'], r['featureContacts'], r['fullTestSteps'], r['fullTestHours']))
    base = benchlib.write(a.out, 'triaxial_cost', rows, list(rows[0]), cores=1)
    plt = benchlib.pyplot()
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(11, 4))
    ns = [r['n'] for r in rows]
    bottom = [0.0] * len(rows)
    for key in [k for k, _ in PARTS] + ['otherEngines', 'pythonLoop']:
        v = [r[key + 'MsPerStep'] / r['n'] * 1e3 for r in rows]
        ax.bar([str(x) for x in ns], v, bottom=bottom, label=key)
        bottom = [b + x for b, x in zip(bottom, v)]
    ax.set_xlabel('grains')
    ax.set_ylabel('µs per grain and step')
    ax.set_title('triaxial shear: cost per grain-step by part (one core)')
    ax.legend(fontsize=8)
    bx.loglog(ns, [r['fullTestHours'] for r in rows], 'o-', label='measured sizes')
    k = rows[-1]['fullTestHours'] / rows[-1]['n']
    big = [ns[-1], 1000, 2000]
    bx.loglog(big, [k * x for x in big], '--', label='in proportion to the grains')
    bx.axhline(0.5, color='grey', lw=0.8, label='30 min')
    bx.set_xlabel('grains')
    bx.set_ylabel('hours for one test (consolidation + shear to 0.15)')
    bx.set_title('one quasi-static test (I = 1e-3, kappa = 1000)')
    bx.legend(fontsize=8)
    bx.grid(alpha=0.3, which='both')
    benchlib.savefig(fig, base)


main()
