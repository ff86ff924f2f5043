# encoding: utf-8
"""The 320-cube pile of benchmarks/peers/cubes.py: our rounded cubes against YADE's own Polyhedra
(Ig2_Polyhedra_Polyhedra_PolyhedraGeom, Law2_PolyhedraGeom_PolyhedraPhys_Volumetric), the same
scene timed in the same windows in one run.

    build/bin/yade -j1 -n -x benchmarks/peers/polyhedra.py [--window=1200:1300] [--dt=1e-3] [--rest-steps=3000] [--out=benchmarks/results]

Polyhedra have no rounding: their cubes have edge 1.5 = core edge 1 + 2 x spheroradius 0.25, so
the outer size matches ours (mass 3.375 against our 3.155: the rounded edges and corners are
missing): its shape error, the Hausdorff distance to the rounded cube, is that of the sharp corner,
sqrt(3)/4 - 1/4 = 0.183 (shapeerror.sharpCubeError, on a grid of its faces). Matched: centres, orientations, periodic cell, gravity, time step, a fixed floor five
periods wide with its top at z = 0 (a flat Polyhedra box), no friction (PolyhedraMat poisson 0:
ks = 0) and no damping in both codes (ours gammaN = 0). Stiffness: the volumetric law's force is
kn x overlap volume; a cube face resting flat gets 4 x 1000 x depth from our 4 vertex contacts and
kn x 2.25 x depth from the peer, so kn = 4000 / 2.25 (PolyhedraMat young = 2 kn: Ip2 takes the
series value young/2).

Contacts: Polyhedra make one contact per touching pair (penetrationVolume > 0); ours are counted
both as touching pairs and as feature contacts (nContacts). Writes
peers_polyhedra.csv/json/png into --out with the ratios (Polyhedra time / ours).

Resting check (--rest-steps > 0; benchlib.peerRest): one Polyhedra cube, a face down, released 0.01
above the floor (aperiodic), settled by NewtonIntegrator's damping 0.3 (the volumetric law has no
dashpot); over the last fifth of the run its mean contact force against its weight and its mean height
against 0.75 - m g / 4000 (the volumetric law's, and the exact cube's, face stiffness 4000).
Writes peers_polyhedra_rest.csv/json.
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(sys.argv[0])), '..'))
sys.path.insert(0, os.path.dirname(os.path.abspath(sys.argv[0])))
from benchlib import (EDGE, RADIUS, DENSITY, KN, layout, quaternion, periodicFloor, floorHalfWidth, buildPile, contacts, touchingPairs, dynamicBodies,
                      timeWindow, window, options, write, pyplot, savefig, peerRest, PEER_REST_KEYS)
from shapeerror import sharpCubeError
from yade import utils
from yade.wrapper import (Omega, PolyhedraMat, ForceResetter, InsertionSortCollider, InteractionLoop, NewtonIntegrator, Bo1_Polyhedra_Aabb,
                          Ig2_Polyhedra_Polyhedra_PolyhedraGeom, Ip2_PolyhedraMat_PolyhedraMat_PolyhedraPhys, Law2_PolyhedraGeom_PolyhedraPhys_Volumetric)
from yade.minieigenHP import Vector3

O = Omega()
SIDE = EDGE + 2 * RADIUS
KN_VOLUME = 4 * KN / SIDE**2


def args():
    ap = argparse.ArgumentParser()
    ap.add_argument('--window', default='1200:1300')
    ap.add_argument('--dt', type=float, default=1e-3)
    ap.add_argument('--verlet', type=float, default=0.2)
    ap.add_argument('--rest-steps', type=int, default=3000, help='steps of the resting check (0: none)')
    ap.add_argument('--out', default=os.path.join('benchmarks', 'results'))
    a = options(ap)
    a.w0, a.w1 = window(a.window)
    return a


def polyhedraMaterial():
    return PolyhedraMat(density=DENSITY, young=2 * KN_VOLUME, poisson=0, frictionAngle=0)


def polyhedraEngines(a, damping=0.0):
    return [
        ForceResetter(),
        InsertionSortCollider([Bo1_Polyhedra_Aabb()], verletDist=a.verlet, allowBiggerThanPeriod=True),
        InteractionLoop([Ig2_Polyhedra_Polyhedra_PolyhedraGeom()], [Ip2_PolyhedraMat_PolyhedraMat_PolyhedraPhys()],
                        [Law2_PolyhedraGeom_PolyhedraPhys_Volumetric()]),
        NewtonIntegrator(gravity=(0, 0, -1), damping=damping, exactAsphericalRot=True)
    ]


def floorVertices(cx, cy, W):
    return [Vector3(cx + sx * W, cy + sy * W, z) for sx in (-1, 1) for sy in (-1, 1) for z in (-2 * RADIUS, 0)]


def cubeVertices(center, q, side):
    ori = quaternion(q)
    h = side / 2
    c = Vector3(*center)
    return [c + ori * Vector3(sx * h, sy * h, sz * h) for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]


def buildPolyhedra(a):
    Lx, Ly = periodicFloor(material=polyhedraMaterial())
    O.bodies.append(utils.polyhedron(floorVertices(Lx / 2, Ly / 2, floorHalfWidth(Lx, Ly)), fixed=True))
    for c, q in layout():
        O.bodies.append(utils.polyhedron(cubeVertices(c, q, SIDE)))
    O.engines = polyhedraEngines(a)
    O.dt = a.dt


def rest(a):
    """One cube a face down on the floor (aperiodic), settled by NewtonIntegrator's damping."""
    O.reset()
    O.materials.append(polyhedraMaterial())
    O.bodies.append(utils.polyhedron(floorVertices(0, 0, 3.0), fixed=True))
    bid = O.bodies.append(utils.polyhedron(cubeVertices((0, 0, SIDE / 2 + 0.01), (1, 0, 0, 0), SIDE)))
    O.engines = polyhedraEngines(a, damping=0.3)
    O.dt = a.dt
    r = peerRest(bid, 4 * KN, SIDE / 2, a.rest_steps, polyhedraContacts)
    r.update(code='polyhedra', shape='cube', shapeError=sharpCubeError(SIDE), kn=4 * KN, damping=0.3)
    return r


def polyhedraContacts():
    return sum(1 for i in O.interactions if i.isReal and i.geom.penetrationVolume > 0)


def summary(code, res):
    zs = [b.state.pos[2] for b in dynamicBodies()]
    res.update(code=code, bodies=len(zs), zmin=min(zs), zmax=max(zs), kineticEnd=sum(0.5 * b.state.mass * b.state.vel.squaredNorm() for b in dynamicBodies()))
    return res


def main():
    a = args()
    base = dict(window='%d:%d' % (a.w0, a.w1), dt=a.dt, verletDist=a.verlet)
    buildPile('cube', a.dt, gamma=0, verlet=a.verlet)
    ours = summary('spheropoly', timeWindow(a.w0, a.w1, count=lambda: (touchingPairs(), contacts())))
    ours['pairs'], ours['featureContacts'] = ours['contacts']
    ours['mass'] = dynamicBodies()[0].state.mass
    buildPolyhedra(a)
    peer = summary('polyhedra', timeWindow(a.w0, a.w1, count=polyhedraContacts))
    peer['pairs'] = peer['contacts']
    peer['mass'] = dynamicBodies()[0].state.mass
    ours['shapeError'], peer['shapeError'] = 0.0, sharpCubeError(SIDE)
    for r in (ours, peer):
        r.update(base)
        r.pop('contactsStart'), r.pop('contactsEnd'), r.pop('contacts')
        r['secondsPerPairStep'] = r['secondsPerStep'] / max(r['pairs'], 1)
    ours['secondsPerFeatureContactStep'] = ours['secondsPerStep'] / max(ours['featureContacts'], 1)
    ours['ratioPeerPerStep'] = peer['secondsPerStep'] / ours['secondsPerStep']
    ours['ratioPeerPerPair'] = peer['secondsPerPairStep'] / ours['secondsPerPairStep']
    for r in (ours, peer):
        print(
            '%-10s window %s: %9.1f us/step, %6.1f touching pairs, %9.2f us/pair/step %s' %
            (r['code'], r['window'], 1e6 * r['secondsPerStep'], r['pairs'], 1e6 * r['secondsPerPairStep'], 'ratio Polyhedra/ours %.1f per step, %.1f per pair' %
             (r['ratioPeerPerStep'], r['ratioPeerPerPair']) if r is ours else ''))
    keys = [
        'code', 'shapeError', 'window', 'dt', 'verletDist', 'bodies', 'mass', 'steps', 'secondsPerStep', 'pairs', 'secondsPerPairStep', 'featureContacts',
        'secondsPerFeatureContactStep', 'ratioPeerPerStep', 'ratioPeerPerPair', 'zmin', 'zmax', 'kineticEnd', 'cpuPercent'
    ]
    stem = write(a.out, 'peers_polyhedra', [ours, peer], keys, polyhedronSide=SIDE, polyhedraKn=KN_VOLUME)
    if a.rest_steps > 0:
        r = rest(a)
        print('polyhedra rest: force/weight - 1 = %.3g, height error %.3g (own law), tilt %.3g deg, speed %.2g' %
              (r['forceError'], r['heightErrorOwn'], r['tiltDegrees'], r['speed']))
        write(a.out, 'peers_polyhedra_rest', [r], ['code', 'shape', 'shapeError', 'mass', 'kn', 'damping'] + PEER_REST_KEYS, polyhedronSide=SIDE,
              polyhedraKn=KN_VOLUME)
    plt = pyplot()
    fig, ax = plt.subplots(1, 2, figsize=(8, 3.4))
    names = ['ours (rounded cube)', 'YADE Polyhedra']
    ax[0].bar(names, [1e3 * ours['secondsPerStep'], 1e3 * peer['secondsPerStep']], color=['C0', 'C1'])
    ax[0].set_ylabel('ms per step')
    ax[0].set_yscale('log')
    ax[0].set_title('per step: Polyhedra/ours = %.1f' % ours['ratioPeerPerStep'], fontsize=9)
    ax[1].bar(names, [1e6 * ours['secondsPerPairStep'], 1e6 * peer['secondsPerPairStep']], color=['C0', 'C1'])
    ax[1].set_ylabel('µs per touching pair per step')
    ax[1].set_yscale('log')
    ax[1].set_title('per pair: Polyhedra/ours = %.1f' % ours['ratioPeerPerPair'], fontsize=9)
    fig.suptitle('320 cubes, steps %s, dt %g (one run)' % (base['window'], a.dt), fontsize=10)
    savefig(fig, stem)


main()
