# encoding: utf-8
"""Time per step against shape error: our exact grains and every YADE peer on the shared pile
(benchmarks/benchlib.py), in one run, with one figure.

    build/bin/yade -j1 -n -x benchmarks/peers/shapes.py [--peers=levelset-cube,levelset-yermis,potential,polyhedra,clumps]
                   [--ls-resolutions=0.1:500,0.05:2000] [--ls-yermis-resolutions=0.1:500,0.05:2000] [--ks=0.05,0.2,0.4]
                   [--clump-resolutions=2,3,4,6] [--window=2000:2200] [--dt=1e-3] [--stability=2e-3] [--rest-steps=3000]
                   [--debian-yade=/usr/bin/yade] [--plot-only] [--out=benchmarks/results]

A smoke run (seconds to minutes; the figure of a smoke run says little):

    build/bin/yade -j1 -n -x benchmarks/peers/shapes.py --ls-resolutions=0.1:300 --ls-yermis-resolutions=0.1:300 --ks=0.2 --clump-resolutions=2 \\
                   --window=100:120 --rest-steps=300 --out=out/peers-shapes-smoke

In this process (our YADE): ours on the cube pile and on the yermis pile (aspect benchlib.YERMIS_ASPECT,
tips 0.75 from the centre, as the cube's faces), kn 1000 per feature contact, no friction, no damping,
at --dt and each --stability time step: time per step over --window, touching pairs and feature
contacts, stability by the peers' criterion (benchlib.peerStability); and ours resting on a face
(NewtonIntegrator damping 0.3), the force against the weight and the height against 0.75 - m g / 4000.
Then each peer as a child process writing its own files into --out: levelset.py (cube, yermis) and
potential.py under Debian's YADE (--debian-yade), polyhedra.py and clumps.py under ours, all with the
same window, time steps (Polyhedra and clumps: --dt only) and resting steps. --plot-only skips all runs
and reads the files already in --out.

Writes peers_shape_error.csv/json (one row per code, grain, resolution and time step: shape error,
ms/step, its CPU time per step (ms/step x cpuPercent: a run on a shared machine may get less than a
core), contacts, stable, the ratios of both times to ours on the same grain and time step),
peers_shape_error_rest.csv/json (the resting checks of all, one row per code, resolution and floor)
and peers_shape_error.png (CPU time per step at --dt against shape error, the cube and the yermis), and
ours_shapes.csv/json (our own rows).
"""
import argparse
import csv
import json
import math
import os
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(sys.argv[0])), '..'))
from benchlib import (EDGE, RADIUS, KN, buildPile, contacts, touchingPairs, timeWindow, options, write, pyplot, savefig, peerArguments, peerTimeSteps,
                      peerStability, peerRest, spheroPolyDepth, mechanicalEnergy, spheropolyModule, yadeCommand, PEER_REST_KEYS, YERMIS_ASPECT)
from yade.wrapper import Omega, FrictMat

O = Omega()
HERE = os.path.dirname(os.path.abspath(sys.argv[0]))
PEERS = ('levelset-cube', 'levelset-yermis', 'potential', 'polyhedra', 'clumps')
LABELS = dict(spheropoly='ours (exact)', levelset='YADE LevelSet', potential='YADE PotentialParticle', polyhedra='YADE Polyhedra (sharp cube)',
              clump='clumps of YADE spheres')


def args():
    ap = argparse.ArgumentParser()
    peerArguments(ap)
    ap.add_argument('--peers', default=','.join(PEERS))
    ap.add_argument('--ls-resolutions', default='0.1:500,0.05:2000', help="levelset.py's --resolutions for the cube")
    ap.add_argument('--ls-yermis-resolutions', default='0.1:500,0.05:2000', help="levelset.py's --resolutions for the yermis")
    ap.add_argument('--ks', default='0.05,0.2,0.4', help="potential.py's --ks")
    ap.add_argument('--clump-resolutions', default='2,3,4,6', help="clumps.py's --resolutions")
    ap.add_argument('--debian-yade', default='/usr/bin/yade')
    ap.add_argument('--plot-only', action='store_true')
    a = peerTimeSteps(options(ap))
    a.peerList = [s for s in a.peers.split(',') if s]
    bad = [s for s in a.peerList if s not in PEERS]
    if bad:
        raise ValueError('--peers: unknown %s (known: %s)' % (', '.join(bad), ', '.join(PEERS)))
    return a


def ours(a):
    rows = []
    for shape in ('cube', 'yermis'):
        for dt in a.dts:
            buildPile(shape, dt, gamma=0, verlet=a.verlet, nx=a.nx, ny=a.ny, nz=a.nz)
            e0 = mechanicalEnergy()
            r = timeWindow(a.w0, a.w1, count=lambda: (touchingPairs(), contacts()))
            r['pairs'], r['featureContacts'] = r.pop('contacts')
            r.pop('contactsStart'), r.pop('contactsEnd')
            r.update(peerStability(e0, depth=spheroPolyDepth))
            r.update(code='spheropoly', shape=shape, resolution='exact', shapeError=0.0, dt=dt, window='%d:%d' % (a.w0, a.w1), verletDist=a.verlet)
            rows.append(r)
            print('ours %s dt %g: %8.1f us/step, %5.1f pairs, %5.1f feature contacts, stable %s (energy gain %.2g)' %
                  (shape, dt, 1e6 * r['secondsPerStep'], r['pairs'], r['featureContacts'], r['stable'], r['energyGain']))
    return rows


def oursRest(a):
    """Our cube a face down on our plate (aperiodic), released 0.01 above it, settled by NewtonIntegrator's damping."""
    spheropoly = spheropolyModule()
    O.reset()
    O.materials.append(FrictMat(density=1.0, frictionAngle=0))
    W = 3.0
    O.bodies.append(spheropoly.polygon([(-W, -W, 0), (W, -W, 0), (W, W, 0), (-W, W, 0)], radius=RADIUS, center=(0, 0, -RADIUS), fixed=True))
    reach = EDGE / 2 + RADIUS
    bid = O.bodies.append(spheropoly.cube(edge=EDGE, radius=RADIUS, center=(0, 0, reach + 0.01)))
    O.engines = spheropoly.engines(gravity=(0, 0, -1), kn=KN, mu=0, damping=0.3, withSpheres=False)
    O.dt = a.dt
    r = peerRest(bid, 4 * KN, reach, a.rest_steps, contacts)
    r.update(code='spheropoly', shape='cube', resolution='exact', shapeError=0.0, kn=4 * KN, damping=0.3, floor='plate')
    print('ours rest: force/weight - 1 = %.3g, height error %.3g, tilt %.3g deg' % (r['forceError'], r['heightErrorOwn'], r['tiltDegrees']))
    return r


def child(a, yade, script, extra):
    """Run a peer script; Debian's YADE must not see our launcher's YADE_PREFIX (it would look for its libraries there)."""
    env = dict(os.environ)
    if yade == a.debian_yade:
        env.pop('YADE_PREFIX', None)
    cmd = [
        yade, '-j1', '-n', '-x',
        os.path.join(HERE, script),
        '--window=%d:%d' % (a.w0, a.w1),
        '--dt=%g' % a.dt,
        '--rest-steps=%d' % a.rest_steps, '--out=' + a.out
    ] + extra
    print('== ' + ' '.join(cmd))
    sys.stdout.flush()
    t0 = time.time()
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True, env=env)
    lines = [l for l in p.stdout.splitlines() if l.strip() and not l.startswith(('Welcome', 'Using python', 'TCP python', 'XMLRPC', 'Running script'))]
    print('\n'.join(lines[-40:]))
    print('== %s: %.0f s, exit %d' % (script, time.time() - t0, p.returncode))
    if p.returncode != 0:
        raise RuntimeError('%s failed' % ' '.join(cmd))


def runPeers(a):
    stab = ['--stability=' + a.stability, '--verlet=%g' % a.verlet, '--nx=%d' % a.nx, '--ny=%d' % a.ny, '--nz=%d' % a.nz]
    for name in a.peerList:
        if name == 'levelset-cube':
            child(a, a.debian_yade, 'levelset.py', ['--shape=cube', '--resolutions=' + a.ls_resolutions] + stab)
        elif name == 'levelset-yermis':
            child(a, a.debian_yade, 'levelset.py', ['--shape=yermis', '--aspect=%g' % YERMIS_ASPECT, '--resolutions=' + a.ls_yermis_resolutions] + stab)
        elif name == 'potential':
            child(a, a.debian_yade, 'potential.py', ['--ks=' + a.ks] + stab)
        elif name == 'polyhedra':
            child(a, yadeCommand(), 'polyhedra.py', [])
        elif name == 'clumps':
            child(a, yadeCommand(), 'clumps.py', ['--resolutions=' + a.clump_resolutions])


def load(a, name):
    path = os.path.join(a.out, name + '.json')
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return json.load(f)['rows']


def collect(a):
    """The rows of every code in --out, one schema: code, shape, resolution, shapeError, dt, secondsPerStep, contacts
    (pairs with a positive overlap; ours: touching pairs, featureContacts beside), stable (None: not checked)."""
    rows = []
    for r in load(a, 'ours_shapes'):
        rows.append(dict(r, contacts=r['pairs']))
    for shape in ('cube', 'yermis'):
        for r in load(a, 'peers_levelset_%s' % shape):
            rows.append(dict(r, resolution='spacing %g, %d nodes' % (r['spacing'], r['surfNodes'])))
    for r in load(a, 'peers_potential'):
        rows.append(dict(r, resolution='k %g' % r['k']))
    for r in load(a, 'peers_polyhedra'):
        if r['code'] == 'polyhedra':
            rows.append(dict(r, shape='cube', resolution='edge 1.5', contacts=r['pairs'], stable=None))
    for r in load(a, 'peers_clumps'):
        if r['code'] == 'clump':
            rows.append(dict(r, shape='cube', resolution='%d spheres' % r['spheresPerBody'], stable=None))
    for r in rows:
        r['msPerStep'] = 1e3 * r['secondsPerStep']
        r['cpuMsPerStep'] = r['msPerStep'] * r['cpuPercent'] / 100  # the process's CPU time: on a shared machine a run may get less than a core
    mine = {(r['shape'], r['dt']): r for r in rows if r['code'] == 'spheropoly'}
    for r in rows:
        m = mine.get((r['shape'], r['dt']))
        r['ratioToOurs'] = r['msPerStep'] / m['msPerStep'] if m else None
        r['cpuRatioToOurs'] = r['cpuMsPerStep'] / m['cpuMsPerStep'] if m else None
    rest = [dict(r, resolution='exact') for r in load(a, 'ours_shapes_rest')]
    rest += [dict(r, resolution='spacing %g, %d nodes' % (r['spacing'], r['surfNodes'])) for r in load(a, 'peers_levelset_cube_rest')]
    rest += [dict(r, resolution='k %g' % r['k'], floor='pp box') for r in load(a, 'peers_potential_rest')]
    rest += [dict(r, resolution='edge 1.5', floor='polyhedron') for r in load(a, 'peers_polyhedra_rest')]
    rest += [dict(r, resolution='%d spheres' % r['spheresPerBody'], floor='facets') for r in load(a, 'peers_clumps_rest')]
    cost = {(r['code'], r['shape'], r['resolution']): r['cpuMsPerStep'] for r in rows if r['dt'] == a.dt}
    for r in rest:
        r['cpuMsPerStep'] = cost.get((r['code'], r['shape'], r['resolution']))
    return rows, rest


def plot(a, rows, stem):
    plt = pyplot()
    fig, axes = plt.subplots(1, 2, figsize=(10, 5.2), sharex=True, sharey=True)
    marks = dict(levelset='s-', potential='^-', polyhedra='D', clump='o-')
    for ax, shape in zip(axes, ('cube', 'yermis')):
        sel = [r for r in rows if r['shape'] == shape and r['dt'] == a.dt]
        for code in ('levelset', 'potential', 'polyhedra', 'clump'):
            pts = sorted((r['shapeError'], r['cpuMsPerStep'], r['resolution'], r) for r in sel if r['code'] == code)
            if not pts:
                continue
            ax.loglog([p[0] for p in pts], [p[1] for p in pts], marks[code], label=LABELS[code])
            for e, t, _, r in pts:
                ax.annotate(r['resolution'] + ('' if r['stable'] is not False else ', unstable'), (e, t), fontsize=6, xytext=(3, 3), textcoords='offset points')
        for r in sel:
            if r['code'] == 'spheropoly':
                ax.axhline(r['cpuMsPerStep'], color='k', ls='--', lw=1.2, label='%s: %.2f ms/step, shape error 0' % (LABELS['spheropoly'], r['cpuMsPerStep']))
        ax.set_xlabel('shape error (Hausdorff distance to the exact grain)')
        title = 'rounded cube (core edge 1, R 0.25)' if shape == 'cube' else 'yermis, aspect %g (PotentialParticle: convex only)' % YERMIS_ASPECT
        ax.set_title(title, fontsize=9)
        ax.legend(fontsize=7, loc='upper center', bbox_to_anchor=(0.5, -0.16), ncol=2)
        ax.grid(True, which='both', lw=0.3)
    axes[0].set_ylabel('CPU ms per step (one thread)')
    fig.suptitle('320 grains, steps %d-%d, dt %g: time per step against shape error (one run)' % (a.w0, a.w1, a.dt), fontsize=10)
    savefig(fig, stem)


def main():
    a = args()
    if not a.plot_only:
        write(a.out, 'ours_shapes', ours(a), [
            'code', 'shape', 'dt', 'window', 'verletDist', 'steps', 'secondsPerStep', 'pairs', 'featureContacts', 'stable', 'energyGain', 'zmin', 'zmax',
            'maxOverlap', 'cpuPercent'
        ])
        if a.rest_steps > 0:
            write(a.out, 'ours_shapes_rest', [oursRest(a)], ['code', 'shape', 'floor', 'mass', 'kn', 'damping'] + PEER_REST_KEYS)
        runPeers(a)
    rows, rest = collect(a)
    keys = [
        'code', 'shape', 'resolution', 'shapeError', 'dt', 'window', 'msPerStep', 'cpuPercent', 'cpuMsPerStep', 'ratioToOurs', 'cpuRatioToOurs', 'contacts',
        'featureContacts', 'stable', 'energyGain', 'zmin', 'maxOverlap'
    ]
    stem = write(a.out, 'peers_shape_error', rows, keys, debianYade=a.debian_yade)
    write(a.out, 'peers_shape_error_rest', rest, [
        'code', 'shape', 'resolution', 'floor', 'shapeError', 'cpuMsPerStep', 'forceError', 'heightErrorOwn', 'heightErrorExact', 'tiltDegrees', 'speed',
        'contacts'
    ])
    for r in rows:
        print('%-10s %-6s %-22s error %.4f dt %g: %9.2f ms/step, CPU %9.2f ms/step (x%s of ours), %6.1f contacts, stable %s' %
              (r['code'], r['shape'], r['resolution'], r['shapeError'], r['dt'], r['msPerStep'], r['cpuMsPerStep'],
               '%.1f' % r['cpuRatioToOurs'] if r['cpuRatioToOurs'] else '-', r['contacts'], r['stable']))
    plot(a, rows, stem)


main()
