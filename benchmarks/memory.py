# encoding: utf-8
"""Peak memory against body count: our bodies (a shape each, one core shared by all bodies of one
geometry, and the same cubes each with a core of its own) against YADE spheres, in one run.

    build/bin/yade -j1 -n -x benchmarks/memory.py [--counts=1000,10000,100000] [--kinds=yade-sphere,one-vertex,cube,cube-distinct]
                   [--out=benchmarks/results]

Every (kind, count) runs in its own child process (`yade -j1 -n -x` this script with --child), which
builds the bodies on a grid of spacing 3 (no bounds overlap: no interaction), runs 2 steps of the engines (the collider
allocates its bounds) and reports its peak resident set (getrusage ru_maxrss); a child with no
body gives the baseline, subtracted before dividing by the count. Kinds:
  yade-sphere    utils.sphere (the peer) with YADE's sphere engines;
  one-vertex     spheropoly.sphere (a one-vertex spheropolytope);
  cube           rounded cubes of one geometry (spheropoly.convexHull): a SpheroPoly each, one shared core;
  cube-distinct  the same cubes, each with its own core (core vertices scaled by 1 + 1e-9 k).
Sharing is also checked directly: the first and last bodies' shapes share their core (SpheroPoly.sharesCore).
Writes memory.csv/json/png into --out.
"""
import argparse
import json
import os
import resource
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(sys.argv[0])))
from benchlib import intList, options, write, pyplot, savefig, runChild
from yade import utils, spheropoly
from yade.wrapper import (Omega, FrictMat, ForceResetter, InsertionSortCollider, InteractionLoop, NewtonIntegrator, Bo1_Sphere_Aabb, Ig2_Sphere_Sphere_ScGeom,
                          Ip2_FrictMat_FrictMat_FrictPhys, Law2_ScGeom_FrictPhys_CundallStrack)

O = Omega()
KINDS = ('yade-sphere', 'one-vertex', 'cube', 'cube-distinct')
CUBE = [(sx * 0.5, sy * 0.5, sz * 0.5) for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]


def args():
    ap = argparse.ArgumentParser()
    ap.add_argument('--counts', default='1000,10000,100000')
    ap.add_argument('--kinds', default=','.join(KINDS))
    ap.add_argument('--child', default='', help='(internal) KIND:COUNT')
    ap.add_argument('--child-json', default='', help='(internal) where the child writes its result')
    ap.add_argument('--out', default=os.path.join('benchmarks', 'results'))
    a = options(ap)
    a.counts = intList(a.counts, '--counts')
    a.kinds = [k.strip() for k in a.kinds.split(',') if k.strip()]
    bad = [k for k in a.kinds if k not in KINDS]
    if bad:
        raise ValueError('--kinds: unknown kind(s) %s (known: %s)' % (bad, ', '.join(KINDS)))
    return a


def body(kind, k, c):
    if kind == 'yade-sphere':
        return utils.sphere(c, 0.5)
    if kind == 'one-vertex':
        return spheropoly.sphere(0.5, center=c)
    if kind == 'cube':
        return spheropoly.convexHull(CUBE, 0.25, center=c)
    s = 1 + 1e-9 * k  # a different geometry per body: no core to share
    return spheropoly.convexHull([(x * s, y * s, z * s) for x, y, z in CUBE], 0.25, center=c)


def child(kind, n, path):
    O.materials.append(FrictMat(density=1.0, frictionAngle=0))
    side = max(1, int(round(n**(1.0 / 3))) + 1)
    k = 0
    while k < n:
        i, j, l = k % side, (k // side) % side, k // (side * side)
        O.bodies.append(body(kind, k, (3.0 * i, 3.0 * j, 3.0 * l)))
        k += 1
    shared = None
    if n >= 2 and kind != 'yade-sphere':  # the first and last bodies' shapes hold one core
        shared = O.bodies[0].shape.sharesCore(O.bodies[n - 1].shape)
    if kind == 'yade-sphere':
        O.engines = [
            ForceResetter(),
            InsertionSortCollider([Bo1_Sphere_Aabb()], verletDist=0.05),
            InteractionLoop([Ig2_Sphere_Sphere_ScGeom()], [Ip2_FrictMat_FrictMat_FrictPhys()], [Law2_ScGeom_FrictPhys_CundallStrack()]),
            NewtonIntegrator(gravity=(0, 0, 0), damping=0)
        ]
    else:
        O.engines = spheropoly.engines(gravity=(0, 0, 0), kn=1e3, verletDist=0.05, withSpheres=False)
    O.dt = 1e-4
    O.run(2, True)
    rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss  # KiB on Linux
    with open(path, 'w') as f:
        json.dump(dict(kind=kind, count=n, peakRssKiB=rss, sharedCore=shared, bodies=len(O.bodies), interactions=len(O.interactions)), f)


def spawn(kind, n):
    return runChild(1, ['--child=%s:%d' % (kind, n)])


def main():
    a = args()
    if a.child:
        kind, n = a.child.split(':')
        child(kind, int(n), a.child_json)
        return
    rows = []
    base = {}
    for kind in a.kinds:
        base[kind] = spawn(kind, 0)['peakRssKiB']
        for n in a.counts:
            r = spawn(kind, n)
            r['baselineKiB'] = base[kind]
            r['bytesPerBody'] = 1024.0 * (r['peakRssKiB'] - base[kind]) / n
            rows.append(r)
            print('%-13s %7d bodies: peak RSS %8.1f MiB (baseline %.1f), %7.0f bytes per body, core shared: %s' %
                  (kind, n, r['peakRssKiB'] / 1024.0, base[kind] / 1024.0, r['bytesPerBody'], r['sharedCore']))
            sys.stdout.flush()
    peer = {r['count']: r['bytesPerBody'] for r in rows if r['kind'] == 'yade-sphere'}
    for r in rows:
        if r['count'] in peer and peer[r['count']] > 0:
            r['ratioToYadeSpheres'] = r['bytesPerBody'] / peer[r['count']]
    keys = ['kind', 'count', 'peakRssKiB', 'baselineKiB', 'bytesPerBody', 'ratioToYadeSpheres', 'sharedCore', 'interactions']
    stem = write(a.out, 'memory', rows, keys)
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(5.5, 3.8))
    for kind in a.kinds:
        rs = [r for r in rows if r['kind'] == kind]
        ax.semilogx([r['count'] for r in rs], [r['bytesPerBody'] / 1024.0 for r in rs], 'o-', label=kind)
    ax.set_xlabel('bodies')
    ax.set_ylabel('peak RSS per body [KiB] (baseline subtracted)')
    ax.set_ylim(bottom=0)
    ax.legend(fontsize=8)
    ax.set_title('memory per body (after 2 steps, no contact)', fontsize=10)
    savefig(fig, stem)


main()
