# encoding: utf-8
"""Cost of a contact in YADE's engine loop, our bodies against YADE spheres side by side in one run.

    build/bin/yade -j1 -n -x benchmarks/contact_cost.py [--bodies=216] [--steps=400] [--settle=10000] [--spheres-only] [--out=benchmarks/results]

Scenes (the same packing of N bodies dropped into a box of walls, measured over a window of steps
after the pile has formed):
  * YADE spheres with YADE's own sphere-sphere contact (the peer, the floor of the engine loop);
  * one-vertex spheropolytopes of the same radius (our code on the same contacts);
  * rounded cubes, with each pruning stage on and off: bounding-sphere/feature culling and the
    candidate cache.
Reports time per step and per feature contact, and the ratio to the peer (from wall time, and
from the process's CPU time); writes contact_cost.csv/json/png (with --spheres-only:
contact_cost_spheres<N>) into --out.
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(sys.argv[0])))
from benchlib import options, write, pyplot, savefig, contacts, runTimed, buildBox
from yade.wrapper import Omega

O = Omega()


def args():
    ap = argparse.ArgumentParser()
    ap.add_argument('--bodies', type=int, default=216)
    ap.add_argument('--steps', type=int, default=400)
    ap.add_argument('--settle', type=int, default=10000)
    ap.add_argument('--spheres-only', action='store_true', help='only the engine-loop floor: YADE spheres against one-vertex bodies '
                    '(written as contact_cost_spheres<N>)')
    ap.add_argument('--out', default=os.path.join('benchmarks', 'results'))
    a = options(ap)
    if a.bodies < 1 or a.steps < 1 or a.settle < 0:
        raise ValueError('--bodies and --steps must be >= 1 and --settle >= 0 (got %d, %d, %d)' % (a.bodies, a.steps, a.settle))
    return a


def measure(kind, a, **kw):
    buildBox(kind, a.bodies, **kw)
    O.run(a.settle, True)
    c0 = contacts()
    wall, cpu = runTimed(a.steps)
    dt = wall / a.steps
    c = 0.5 * (c0 + contacts())
    return dict(scene=kind, bodies=a.bodies, steps=a.steps, secondsPerStep=dt, cpuSecondsPerStep=cpu / a.steps, contacts=c,
                secondsPerContactStep=dt / max(c, 1), **kw)


def main():
    a = args()
    os.makedirs(a.out, exist_ok=True)
    rows = [measure('yade-sphere', a), measure('one-vertex', a)]
    for cull, margin in (() if a.spheres_only else ((True, 1.0), (True, 0.2), (True, 0.0), (False, 0.0))):
        rows.append(measure('cube', a, cull=cull, margin=margin))
    empty = [r['scene'] for r in rows if not r['contacts'] > 0]
    if empty:  # no time per contact to compare (the bodies still fall: a short --settle)
        raise ValueError('no contact in the timed window of %s after --settle=%d steps: settle longer' % (', '.join(empty), a.settle))
    peer = rows[0]['secondsPerContactStep']
    for r in rows:
        r['ratioToYadeSpheres'] = r['secondsPerContactStep'] / peer
        # The same from the process's CPU time (less sensitive to a loaded machine's waits; one thread).
        r['cpuRatioToYadeSpheres'] = r['cpuSecondsPerStep'] / r['contacts'] / (rows[0]['cpuSecondsPerStep'] / rows[0]['contacts'])
        print('%-12s cull=%-5s margin=%-4s %8.2f us/step %7.0f contacts %8.3f us/contact/step  x%.2f of YADE spheres' % (r['scene'], r.get(
            'cull', '-'), r.get('margin', '-'), 1e6 * r['secondsPerStep'], r['contacts'], 1e6 * r['secondsPerContactStep'], r['ratioToYadeSpheres']))
    keys = [
        'scene', 'cull', 'margin', 'bodies', 'steps', 'contacts', 'secondsPerStep', 'secondsPerContactStep', 'ratioToYadeSpheres', 'cpuSecondsPerStep',
        'cpuRatioToYadeSpheres'
    ]
    stem = write(a.out, 'contact_cost' + ('_spheres%d' % a.bodies if a.spheres_only else ''), rows, keys)
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(6, 3.6))
    labels = [r['scene'] + ('' if 'cull' not in r else '\ncull=%s margin=%g' % (r['cull'], r['margin'])) for r in rows]
    ax.bar(range(len(rows)), [1e6 * r['secondsPerContactStep'] for r in rows], color=['C1', 'C0'] + ['C2'] * (len(rows) - 2))
    for k, r in enumerate(rows):
        ax.annotate('x%.2f' % r['ratioToYadeSpheres'], (k, 1e6 * r['secondsPerContactStep']), ha='center', va='bottom', fontsize=8)
    ax.set_xticks(range(len(rows)))
    ax.set_xticklabels(labels, fontsize=6)
    ax.set_ylabel('µs per contact per step')
    ax.set_title('%d bodies in a box, after settling (ratio to YADE spheres)' % a.bodies, fontsize=9)
    savefig(fig, stem)


main()
