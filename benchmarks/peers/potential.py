# encoding: utf-8
"""The shared pile (benchmarks/benchlib.py) built with YADE's PotentialParticle bodies (Houlsby's
rounded convex polyhedra, one contact point per pair), at several values of the rounding parameter
k: time per step, contacts, stability at each time step, the shape error against the rounded cube,
and a resting-contact check. Runs under Debian's YADE (2023.02a has POTENTIAL_PARTICLES), not ours:

    /usr/bin/yade -j1 -n -x benchmarks/peers/potential.py [--ks=0.05,0.1,0.2,0.4] [--pp-R=1.2]
                  [--window=2000:2200] [--dt=1e-3] [--stability=2e-3] [--nx=8 --ny=8 --nz=5] [--out=benchmarks/results]

A smoke run (8 grains, the first contacts; seconds to a minute):

    /usr/bin/yade -j1 -n -x benchmarks/peers/potential.py --ks=0.05,0.2 --nx=2 --ny=2 --nz=2 --window=1250:1300 --out=out/peers-smoke

The particle: PotentialParticle with the cube's six planes at d = 0.5 (core edge 1), r = R_sphero =
0.25 and the sphere radius --pp-R; its surface is f = 0 with
f = (1 - k) (sum_i <n_i.x - d_i>^2 / r^2 - 1) + k (|x|^2 / R^2 - 1). At k = 0 this is the exact
rounded cube; YADE asks for 0 < k <= 1 (the sphere term makes f strictly convex for the contact
solver) and k bulges the faces out where |x| < R: k is the resolution here, with its shape error.
Each body has the mass and inertia of its own surface (f < 0 integrated on a grid, density 1).
Its bound (PotentialParticle2AABB, AabbMinMax) is the box of its rotated ``vertices``, here 500 points
of its surface pushed out by 1 %: the 8 corners of its own axis-aligned box, the default, give a
rotated cube a box up to sqrt(3) times wider, whose neighbours at spacing 2.3 already overlap.
PotentialParticle is convex: the yermis (non-convex) cannot be one, so this script has no yermis.

Matched with the other peers: centres and orientations of benchlib.layout, periodic cell, gravity 1,
time step, a fixed floor five periods wide with its top at z = 0 (a boundary PotentialParticle box,
k 0.01, sphere radius 10 x its half width, its normal fixed to +z), no friction, no damping.
Contact: Ig2_PP_PP_ScGeom (calContactArea False: contact area 1, a constant linear stiffness),
Ip2_FrictMat_FrictMat_KnKsPhys (Knormal --kn, default 4000: a face resting flat gets our four vertex
contacts' 4 x 1000; Kshear 0, viscousDamping 0), Law2_SCG_KnKsPhys_KnKsLaw: force Knormal x overlap,
the overlap found by bisection along the normal in steps of 0.001 x min(R).

Shape error: both shapes are convex, so the Hausdorff distance between the solids is the largest
difference of their support functions, max over directions u of |h_PP(u) - h_cube(u)|, with
h_cube(u) = 0.5 |u|_1 + 0.25 and h_PP(u) the largest u.x over points of the PP surface (found by
bisection of f along --samples rays), over --samples directions.

Stable at a time step (benchlib.peerStability): at the end of the run every body's centre is finite,
above the floor's top (z > 0) and below the cell's top, and the kinetic plus gravitational energy has
not grown by more than 1 % of its start (no friction, no damping: it may only pass into the springs).

Resting check (--rest-steps > 0): one particle on the same floor, a face down, released 0.01 above
it, the contact critically damped (viscousDamping 1), for --rest-steps steps; the force it carries
against its weight m g, and its centre's height against the law's prediction, (the PP surface's
depth below the centre) + (the floor top) - m g / Knormal, and against the exact cube's, 0.75 - m g / Knormal.

Writes peers_potential.csv/json and peers_potential_rest.csv/json into --out.
"""
import argparse
import math
import os
import sys
import time

import numpy

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(sys.argv[0])), '..'))
sys.path.insert(0, os.path.dirname(os.path.abspath(sys.argv[0])))
from benchlib import (EDGE, RADIUS, DENSITY, SPACING, H, layout, quaternion, floorHalfWidth, timeWindow, options, write, peerArguments, peerTimeSteps,
                      peerStability, peerRest, PEER_REST_KEYS, mechanicalEnergy)
import shapeerror
from yade import utils
from yade.wrapper import (Omega, Body, FrictMat, PotentialParticle, ForceResetter, InsertionSortCollider, InteractionLoop, NewtonIntegrator,
                          PotentialParticle2AABB, Ig2_PP_PP_ScGeom, Ip2_FrictMat_FrictMat_KnKsPhys, Law2_SCG_KnKsPhys_KnKsLaw)
from yade.minieigenHP import Vector3, Quaternion

O = Omega()
PLANES = ([1, -1, 0, 0, 0, 0], [0, 0, 1, -1, 0, 0], [0, 0, 0, 0, 1, -1])
FLOOR_K, FLOOR_R_FACTOR, FLOOR_r = 0.01, 10.0, 0.05


def args():
    ap = argparse.ArgumentParser()
    peerArguments(ap)
    ap.add_argument('--ks', default='0.05,0.1,0.2,0.4', help="PotentialParticle's k, comma-separated, in (0, 1]")
    ap.add_argument('--pp-R', type=float, default=1.2, help="PotentialParticle's R (larger than the rounded cube's circumradius 1.116)")
    ap.add_argument('--kn', type=float, default=4000.0, help='Knormal (force per overlap, contact area 1)')
    ap.add_argument('--samples', type=int, default=20000, help='rays on the PP surface and directions of the support functions')
    ap.add_argument('--mass-grid', type=int, default=80, help='grid points a side for the mass properties')
    a = peerTimeSteps(options(ap))
    a.kList = [float(s) for s in a.ks.split(',') if s.strip()]
    if not a.kList or not all(0 < k <= 1 for k in a.kList):
        raise ValueError('--ks must be comma-separated values in (0, 1] (got %r)' % (a.ks, ))
    if a.pp_R <= math.sqrt(3) * EDGE / 2 + RADIUS:
        raise ValueError('--pp-R must exceed the circumradius of the rounded cube, %.4f (got %r)' % (math.sqrt(3) * EDGE / 2 + RADIUS, a.pp_R))
    return a


def potential(p, d, r, R, k):
    """YADE's f (Ig2_PP_PP_ScGeom::evaluatePP) at points p (N x 3) of the particle frame; d: 6 plane distances."""
    s = numpy.zeros(len(p))
    for i in range(6):
        n = numpy.array([PLANES[0][i], PLANES[1][i], PLANES[2][i]], dtype=float)
        pl = p.dot(n) - d[i]
        s += numpy.where(pl < 1e-15, 0.0, pl)**2
    return (1 - k) * (s / r**2 - 1) + k * ((p * p).sum(axis=1) / R**2 - 1)


def surfacePoints(u, d, r, R, k, tMax):
    """Points of f = 0 along the rays u (N x 3 unit vectors) from the centre (f < 0 there), by bisection."""
    lo, hi = numpy.zeros(len(u)), numpy.full(len(u), tMax)
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        inside = potential(u * mid[:, None], d, r, R, k) < 0
        lo, hi = numpy.where(inside, mid, lo), numpy.where(inside, hi, mid)
    return u * (0.5 * (lo + hi))[:, None]


def shapeData(a, k):
    d = [EDGE / 2] * 6
    u = shapeerror.fibonacci(a.samples)
    S = surfacePoints(u, d, RADIUS, a.pp_R, k, 2 * a.pp_R)
    hPP = numpy.max(u.dot(S.T), axis=1) if len(u) * len(S) <= 4e8 else numpy.array([numpy.max(S.dot(x)) for x in u])
    hCube = 0.5 * numpy.abs(u).sum(axis=1) + RADIUS
    half = float(numpy.abs(S).max())  # largest extent along an axis (bounding box half width)
    low = float(-surfacePoints(numpy.array([[0.0, 0, -1]]), d, RADIUS, a.pp_R, k, 2 * a.pp_R)[0, 2])
    # mass properties of f < 0 on a grid (cell centres)
    n = a.mass_grid
    L = half * 1.001
    h = 2 * L / n
    ax = -L + h * (numpy.arange(n) + 0.5)
    X, Y, Z = numpy.meshgrid(ax, ax, ax, indexing='ij')
    P = numpy.stack([X.ravel(), Y.ravel(), Z.ravel()], axis=1)
    ins = potential(P, d, RADIUS, a.pp_R, k) < 0
    Q = P[ins]
    vol = ins.sum() * h**3
    Ixx = DENSITY * h**3 * (Q[:, 1]**2 + Q[:, 2]**2).sum()
    Iyy = DENSITY * h**3 * (Q[:, 0]**2 + Q[:, 2]**2).sum()
    Izz = DENSITY * h**3 * (Q[:, 0]**2 + Q[:, 1]**2).sum()
    # bound points: 500 points of the surface pushed out by 1 %: their rotated box bounds the rotated particle
    hull = 1.01 * surfacePoints(shapeerror.fibonacci(500), d, RADIUS, a.pp_R, k, 2 * a.pp_R)
    return dict(shapeError=float(numpy.abs(hPP - hCube).max()), halfWidth=half, lowest=low, volume=float(vol), mass=float(DENSITY * vol),
                inertia=(float(Ixx), float(Iyy), float(Izz)), boundPoints=[Vector3(*x) for x in hull])


def ppShape(d, r, R, k, half, boundary=False, idx=0, boundPoints=None):
    """PotentialParticle2AABB bounds the rotated ``vertices`` (by default the 8 corners of the box
    of half widths ``half``, as YADE's examples do)."""
    e = Vector3(*half) * 1.001
    extra = dict(vertices=boundPoints) if boundPoints else {}
    return PotentialParticle(k=k, r=r, R=R, a=PLANES[0], b=PLANES[1], c=PLANES[2], d=list(d), isBoundary=boundary, fixedNormal=boundary,
                             boundaryNormal=Vector3(0, 0, 1) if boundary else Vector3(0, 0, 0), AabbMinMax=True, minAabb=e, maxAabb=e, minAabbRotated=e,
                             maxAabbRotated=e, id=idx, **extra)


def floorBody(cx, cy, W):
    """A boundary PP box of half widths (W, W, RADIUS) with its top face at z = 0; returns the body and the
    height of its top at its centre (f = 0 along +z) and at (W/2, W/2)."""
    r = FLOOR_r
    ext = (W, W, RADIUS)
    d = [ext[0] - r, ext[0] - r, ext[1] - r, ext[1] - r, ext[2] - r, ext[2] - r]
    R = FLOOR_R_FACTOR * W
    # the top face's height at the centre; the box is shifted so that it is at z = 0
    zTop = float(surfacePoints(numpy.array([[0.0, 0, 1]]), d, r, R, FLOOR_K, 2 * R)[0, 2])
    b = Body()
    b.shape = ppShape(d, r, R, FLOOR_K, ext, boundary=True)
    utils._commonBodySetup(b, 1.0, Vector3(1, 1, 1), material=0, pos=(cx, cy, -zTop), fixed=True)
    # height of the top at the floor's corner region (x = y = W/2): the deviation from flat
    p = numpy.array([[W / 2, W / 2, 0.0]])
    lo, hi = 0.0, 2 * RADIUS
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        p[0, 2] = mid
        if potential(p, d, r, R, FLOOR_K)[0] < 0:
            lo = mid
        else:
            hi = mid
    return b, 0.5 * (lo + hi) - zTop


def material(a):
    return FrictMat(density=DENSITY, young=-1, poisson=-1, frictionAngle=0)


def engines(a, viscous=0.0):
    return [
        ForceResetter(),
        InsertionSortCollider([PotentialParticle2AABB()], verletDist=a.verlet, allowBiggerThanPeriod=True),
        InteractionLoop([Ig2_PP_PP_ScGeom(calContactArea=False, twoDimension=False)],
                        [Ip2_FrictMat_FrictMat_KnKsPhys(Knormal=a.kn, Kshear=0, kn_i=a.kn, ks_i=0, viscousDamping=viscous, useFaceProperties=False)],
                        [Law2_SCG_KnKsPhys_KnKsLaw(neverErase=False, allowViscousAttraction=False)]),
        NewtonIntegrator(gravity=(0, 0, -1), damping=0, exactAsphericalRot=True)
    ]


def addParticle(a, k, sd, center, ori, idx):
    b = Body()
    b.shape = ppShape([EDGE / 2] * 6, RADIUS, a.pp_R, k, [sd['halfWidth']] * 3, idx=idx, boundPoints=sd['boundPoints'])
    utils._commonBodySetup(b, sd['volume'], Vector3(*sd['inertia']), material=0, pos=center, fixed=False)
    b.state.ori = ori
    b.aspherical = True
    return O.bodies.append(b)


def buildPile(a, k, sd, dt):
    O.reset()
    O.materials.append(material(a))
    O.periodic = True
    Lx, Ly = a.nx * SPACING, a.ny * SPACING
    O.cell.setBox(Lx, Ly, H)
    fl, dev = floorBody(Lx / 2, Ly / 2, floorHalfWidth(Lx, Ly))
    O.bodies.append(fl)
    for n, (c, q) in enumerate(layout(a.nx, a.ny, a.nz)):
        addParticle(a, k, sd, c, quaternion(q), n + 1)
    O.engines = engines(a)
    O.dt = dt
    return dev


def ppContacts():
    return sum(1 for i in O.interactions if i.isReal and i.geom.penetrationDepth > 0)


def rest(a, k, sd):
    O.reset()
    O.materials.append(material(a))
    fl, dev = floorBody(0, 0, 3.0)
    O.bodies.append(fl)
    bid = addParticle(a, k, sd, (0, 0, sd['lowest'] + 0.01), Quaternion(1, 0, 0, 0), 1)
    O.engines = engines(a, viscous=1.0)
    O.dt = a.dt
    r = peerRest(bid, a.kn, sd['lowest'], a.rest_steps, ppContacts)
    r['bisectionStep'] = 0.001 * min(a.pp_R, FLOOR_R_FACTOR * 3.0)
    return r


def main():
    a = args()
    rows, restRows = [], []
    for k in a.kList:
        t0 = time.time()
        sd = shapeData(a, k)
        base = dict(code='potential', shape='cube', k=k, ppR=a.pp_R, kn=a.kn, shapeError=sd['shapeError'], halfWidth=sd['halfWidth'], lowest=sd['lowest'],
                    mass=sd['mass'], setupSeconds=time.time() - t0)
        print('potential k %g, R %g: shape error %.4f, half width %.4f, mass %.4f' % (k, a.pp_R, sd['shapeError'], sd['halfWidth'], sd['mass']))
        if a.rest_steps > 0:
            r = rest(a, k, sd)
            r.update(base)
            restRows.append(r)
            print('  rest: force/weight - 1 = %.3g, height %.5f (own prediction %.5f, exact cube %.5f), tilt %.3g deg, speed %.2g' %
                  (r['forceError'], r['height'], r['heightOwnPredicted'], r['heightExactPredicted'], r['tiltDegrees'], r['speed']))
        if a.skip_pile:
            continue
        for dt in a.dts:
            dev = buildPile(a, k, sd, dt)
            e0 = mechanicalEnergy()
            r = timeWindow(a.w0, a.w1, count=ppContacts)
            r.update(base)
            r.update(peerStability(e0))
            r.update(dt=dt, window='%d:%d' % (a.w0, a.w1), grains=a.nx * a.ny * a.nz, floorTopDeviation=dev)
            rows.append(r)
            print('  dt %g: %9.1f us/step, %7.1f contacts, stable %s (energy gain %.2g, zmin %.3f, max overlap %.4f)' %
                  (dt, 1e6 * r['secondsPerStep'], r['contacts'], r['stable'], r['energyGain'], r['zmin'], r['maxOverlap']))
    meta = dict(spheroradius=RADIUS, coreEdge=EDGE, samples=a.samples, yermis='not representable: PotentialParticle is convex')
    keys = [
        'code', 'shape', 'k', 'ppR', 'shapeError', 'halfWidth', 'mass', 'kn', 'grains', 'window', 'dt', 'steps', 'secondsPerStep', 'contacts', 'stable',
        'energyGain', 'zmin', 'zmax', 'maxOverlap', 'floorTopDeviation', 'cpuPercent', 'setupSeconds'
    ]
    if rows:
        write(a.out, 'peers_potential', rows, keys, **meta)
    if restRows:
        rkeys = ['code', 'shape', 'k', 'ppR', 'shapeError', 'mass', 'kn'] + PEER_REST_KEYS + ['bisectionStep']
        write(a.out, 'peers_potential_rest', restRows, rkeys, **meta)
    print('yermis: not run: PotentialParticle is convex (an intersection of half-spaces, rounded) and cannot represent it')


main()
