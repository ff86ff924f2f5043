# encoding: utf-8
"""The small demonstration: the paper's three grains (rice, tetra, yermis) and a cube and a sphere
dropped on a rough-free plate, settling under gravity with damped multi-feature contacts.

    yade scripts/demo.py                 (interactive: the shell stays open)
    yade -n -x scripts/demo.py           (batch)
    yade -n -x scripts/demo.py --time=3 --kn=2e5 --out=out/mydemo

Parameters also come from a yade-batch table (readParamsFromTable): time, kn, en, mu, out.
Writes <out>/demo.csv (time, kinetic energy, heights, contacts), <out>/demo.png (the plots) and
<out>/demo-bodies.png (a picture of the bodies at the end, off-screen with VTK: spheropoly.picture)
and, when YADE's 3-D view can open (GUI, a display: not under -n), <out>/demo-view.png from it,
with the feature contacts (spheropoly.snapshot):

    xvfb-run -a -s '-screen 0 1280x1024x24' yade -x scripts/demo.py
"""
import argparse
import math
import os
import sys
import time

from yade import utils, spheropoly
from yade.wrapper import Omega, FrictMat, PyRunner
from yade.minieigenHP import Quaternion, Vector3

O = Omega()


def params():
    utils.readParamsFromTable(time=2.0, kn=1e5, en=0.3, mu=0.4, out='', noTableOk=True)
    from yade.params import table
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--time', type=float, default=table.time, help='simulated time [s]')
    ap.add_argument('--kn', type=float, default=table.kn, help='normal stiffness per feature contact [N/m]')
    ap.add_argument('--en', type=float, default=table.en, help='restitution coefficient')
    ap.add_argument('--mu', type=float, default=table.mu, help='friction coefficient')
    ap.add_argument('--out', default=table.out, help='output folder (default: out/demo-<date>)')
    a = ap.parse_args([x for x in sys.argv[1:] if x.startswith('--')])
    if not a.out:
        a.out = os.path.join('out', 'demo-' + time.strftime('%Y%m%d-%H%M%S'))
    return a


def build(a):
    O.reset()
    O.materials.append(FrictMat(density=1.0, frictionAngle=math.atan(a.mu), label='grain'))
    O.bodies.append(spheropoly.polygon([(-3, -3, 0), (3, -3, 0), (3, 3, 0), (-3, 3, 0)], 0.05, fixed=True, color=(.6, .6, .6)))
    grains = [
        spheropoly.rice(length=1.0, radius=0.15, center=(-1.5, 0, 1.0)),
        spheropoly.tetra(edge=1.0, radius=0.1, center=(0, 0, 1.2)),
        spheropoly.yermis(length=1.2, radius=0.12, center=(1.5, 0, 1.2)),
        spheropoly.cube(edge=0.8, radius=0.1, center=(0, 1.6, 1.0)),
        spheropoly.sphere(0.3, center=(0, -1.6, 1.0)),
    ]
    ids = O.bodies.append(grains)
    for k, b in enumerate(grains):  # tilt them so that they land on edges and vertices
        b.state.ori = Quaternion(Vector3(1, 0.3 * k, 0.2).normalized(), 0.7 + 0.4 * k)
    O.engines = spheropoly.engines(gravity=(0, 0, -9.81), kn=a.kn, en=a.en) + [PyRunner(iterPeriod=50, command='record()')]
    O.dt = spheropoly.timeStep(safety=0.1)
    return ids


rows = []


def record():
    ids = [b.id for b in O.bodies if b.dynamic]
    ek = sum(0.5 * O.bodies[i].state.mass * O.bodies[i].state.vel.squaredNorm() for i in ids)
    nc = sum(i.geom.nContacts for i in O.interactions if i.isReal)
    rows.append([O.time, ek] + [O.bodies[i].state.pos[2] for i in ids] + [nc])


def main():
    a = params()
    os.makedirs(a.out, exist_ok=True)
    print('demo: writing into %s' % a.out)
    ids = build(a)
    steps = int(a.time / O.dt)
    t0 = time.time()
    chunk = max(1, steps // 10)
    done = 0
    while done < steps:
        n = min(chunk, steps - done)
        O.run(n, True)
        done += n
        print('demo: %3d%%  t=%.2f s  contacts=%d' % (100 * done // steps, O.time, rows[-1][-1] if rows else 0))
    wall = time.time() - t0
    names = ['rice', 'tetra', 'yermis', 'cube', 'sphere']
    with open(os.path.join(a.out, 'demo.csv'), 'w') as f:
        f.write('time,kinetic,' + ','.join('z_' + n for n in names) + ',featureContacts\n')
        for r in rows:
            f.write(','.join('%.9g' % x for x in r) + '\n')
    try:
        import matplotlib
        matplotlib.use('Agg')
        import matplotlib.pyplot as plt
        import numpy as np
        d = np.array(rows)
        fig, ax = plt.subplots(1, 2, figsize=(10, 4))
        for k, n in enumerate(names):
            ax[0].plot(d[:, 0], d[:, 2 + k], label=n)
        ax[0].set_xlabel('time [s]')
        ax[0].set_ylabel('height of centroid [m]')
        ax[0].legend()
        ax[1].semilogy(d[:, 0], np.maximum(d[:, 1], 1e-12))
        ax[1].set_xlabel('time [s]')
        ax[1].set_ylabel('kinetic energy [J]')
        fig.suptitle('spheropolytopes settling on a plate (kn=%g, en=%g, mu=%g)' % (a.kn, a.en, a.mu))
        fig.tight_layout()
        fig.savefig(os.path.join(a.out, 'demo.png'), dpi=100)
    except ImportError:
        print('demo: matplotlib not available, no figure')
    print('demo: %d steps of dt=%.3g s in %.1f s wall; final kinetic energy %.3g J; feature contacts %d' % (steps, O.dt, wall, rows[-1][1], rows[-1][-1]))
    print('demo: data %s, figure %s' % (os.path.join(a.out, 'demo.csv'), os.path.join(a.out, 'demo.png')))
    try:
        png = spheropoly.picture(os.path.join(a.out, 'demo-bodies.png'), size=(720, 400), view=(1, -1.2, 0.7), color='shape', fixedOpacity=1.0, fit='moving',
                                 zoom=0.8, title='rice, tetra, yermis, cube and sphere on a plate')
        print('demo: picture %s' % png)
    except (ImportError, RuntimeError) as e:  # no vtk or no X server: the run itself is complete
        print('demo: no picture (%s)' % e)
    ok, why = spheropoly.view.available()
    if ok:  # YADE's own 3-D view, with the feature contacts
        png = spheropoly.snapshot(os.path.join(a.out, 'demo-view.png'), size=(720, 400), eye=(2.2, -4.6, 2.6), lookAt=(0, 0, 0.2), contacts=True)
        print('demo: 3-D view %s' % png)
    else:
        print('demo: no 3-D view picture (%s)' % why)


main()
