# encoding: utf-8
"""Run time against error for the default contact set's hand-over rounding (Ig2 handoverBlend, eta).

    build/bin/yade -j1 -n -x benchmarks/handover_blend.py [--etas=0,0.05,0.1,0.2] [--dts=4e-4,2e-4,1e-4,5e-5]
                   [--pile-steps=2000:2200] [--out=benchmarks/results]

* error: three elastic, frictionless collisions of a rounded tetrahedron (edge 1, R 0.1) with a
  rounded cube (edge 0.6, R 0.1) at different orientations (the scenes of
  tests/python/test_contacts.py TestConservation; kn = 1e3, no damping, 2 time units, the bodies
  separate again), relative kinetic-energy error after the collision at each dt, and its fitted
  order. The sharp rule (eta = 0) puts a kink into the potential at every hand-over, where the
  leap-frog's error is first order in dt; the rounded one keeps it C1.
* cost: the 320-cube pile of benchmarks/benchlib.py (the LAMMPS peer scene), time per step over
  --pile-steps for each eta, and the mean number of feature terms (the rounding spreads
  near-coincident corners over more terms).

Writes handover_blend.csv/.json/.png into --out.
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(sys.argv[0])))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(sys.argv[0])), '..', 'tests', 'python'))
from benchlib import buildPile, window, write, pyplot, savefig, slope, runTimed, contacts
from yade import spheropoly
from scenes import collisions
from yade.wrapper import Omega

O = Omega()


def floats(text, name):
    try:
        vals = [float(x) for x in text.split(',') if x]
    except ValueError:
        raise SystemExit('handover_blend.py: --%s must be numbers separated by commas (got %r)' % (name, text))
    if not vals:
        raise SystemExit('handover_blend.py: --%s is empty' % name)
    return vals


def setBlend(eta):
    for f in O.engines[2].geomDispatcher.functors:
        if hasattr(f, 'handoverBlend'):
            f.handoverBlend = eta


def collide(k, dt, eta):
    """Relative energy error of collision k at time step dt."""
    a, b = collisions.tetraCube(k, dt)
    setBlend(eta)

    def kinetic():
        e = 0.0
        for x in (a, b):
            w = x.state.ori.conjugate() * x.state.angVel
            I = x.state.inertia
            e += 0.5 * x.state.mass * x.state.vel.squaredNorm() + 0.5 * sum(I[i] * w[i]**2 for i in range(3))
        return e

    E0 = kinetic()
    for _ in range(int(2.0 / dt)):
        O.step()
    if any(i.isReal for i in O.interactions):
        raise RuntimeError('collision %d at dt %g: the bodies did not separate' % (k, dt))
    return abs(kinetic() - E0) / E0


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--etas', default='0,0.05,0.1,0.2')
    ap.add_argument('--dts', default='4e-4,2e-4,1e-4,5e-5')
    ap.add_argument('--pile-steps', default='2000:2200')
    ap.add_argument('--out', default=os.path.join(os.path.dirname(os.path.abspath(sys.argv[0])), 'results'))
    args = ap.parse_args(sys.argv[1:])
    etas, dts = floats(args.etas, 'etas'), floats(args.dts, 'dts')
    if any(not (0 <= e < 1) for e in etas):
        raise SystemExit('handover_blend.py: every --etas value must be in [0, 1)')
    w0, w1 = window(args.pile_steps)
    rows = []
    for eta in etas:
        row = dict(eta=eta)
        worstOrder = None
        for k in range(3):
            errs = [collide(k, dt, eta) for dt in dts]
            for dt, e in zip(dts, errs):
                row['err_c%d_dt%g' % (k, dt)] = e
            order = slope(dts, errs)
            row['order_c%d' % k] = order
            worstOrder = order if worstOrder is None else min(worstOrder, order)
            print('eta %.3g collision %d: errors %s, order %.2f' % (eta, k, ', '.join('%.2g' % e for e in errs), order), flush=True)
        row['worstOrder'] = worstOrder
        row['maxErrLargestDt'] = max(row['err_c%d_dt%g' % (k, dts[0])] for k in range(3))
        O.reset()
        buildPile("cube", dt=1e-3)
        setBlend(eta)
        runTimed(w0)
        n0 = contacts()
        sec, _ = runTimed(w1 - w0)
        row['pileSecondsPerStep'] = sec / (w1 - w0)
        row['pileTerms'] = 0.5 * (n0 + contacts())
        print('eta %.3g pile: %.3f ms/step, %.0f terms' % (eta, 1e3 * row['pileSecondsPerStep'], row['pileTerms']), flush=True)
        rows.append(row)
    ref = rows[0]['pileSecondsPerStep']
    for r in rows:
        r['pileTimeRatio'] = r['pileSecondsPerStep'] / ref
    keys = list(rows[0].keys())
    stem = write(args.out, 'handover_blend', rows, keys, etas=etas, dts=dts, pileWindow=[w0, w1])
    plt = pyplot()
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 4))
    for r in rows:
        for k in range(3):
            ax1.loglog(dts, [r['err_c%d_dt%g' % (k, dt)] for dt in dts], marker='o', ls='-' if k == 0 else ':', label='eta %.3g' % r['eta'] if k == 0 else None,
                       color='C%d' % rows.index(r))
    ax1.set_xlabel('time step')
    ax1.set_ylabel('relative energy error after the collision')
    ax1.set_title('tetra-cube collisions (solid: collision 0)')
    ax1.legend()
    ax2.bar([str(r['eta']) for r in rows], [r['pileTimeRatio'] for r in rows])
    ax2.set_xlabel('handoverBlend eta')
    ax2.set_ylabel('320-cube pile time per step / eta = %g' % rows[0]['eta'])
    ax2.set_title('cost (same run)')
    savefig(fig, stem)


main()
