# encoding: utf-8
"""The shared pile (benchmarks/benchlib.py) built with YADE's own LevelSet bodies (LS-DEM), at
several resolutions: time per step, contacts, stability at each time step, the shape error against
the exact grain, and a resting-contact check. Runs under Debian's YADE (2023.02a has LS_DEM), not ours:

    /usr/bin/yade -j1 -n -x benchmarks/peers/levelset.py [--resolutions=0.1:500,0.05:2000,0.025:8000] [--shape=cube|yermis]
                  [--window=2000:2200] [--dt=1e-3] [--stability=2e-3] [--nx=8 --ny=8 --nz=5] [--out=benchmarks/results]

A smoke run (8 grains, the first contacts; seconds to a minute):

    /usr/bin/yade -j1 -n -x benchmarks/peers/levelset.py --resolutions=0.1:300,0.05:1000 --nx=2 --ny=2 --nz=2 --window=1250:1300 --out=out/peers-smoke

A resolution SPACING:NODES is the grid spacing of the distance field and the number of surface
nodes (LevelSet.nSurfNodes, nodesPath 2: a Fibonacci spiral of rays). The field is the exact
signed distance to the grain sampled on the grid (no fast marching): for the rounded cube (core
edge 1, R = 0.25) and for the yermis (--shape=yermis: three orthogonal segments crossing at the
centre swept by a sphere, aspect --aspect = R/(R + l/2), default 0.3, tip at --yermis-reach from
the centre, default 0.75 = the cube's half width). One LevelSet shape is shared by all bodies; each
body has the mass and inertia YADE integrates on that grid (density 1).

Matched with the other peers: centres and orientations of benchlib.layout, periodic cell, gravity 1,
time step, a fixed floor five periods wide with its top at z = 0 (a YADE Box, half thickness R),
no friction, no damping. Contact: Ig2_LevelSet_LevelSet_ScGeom and Ig2_Box_LevelSet_ScGeom give one
contact per pair (the deepest surface node of one body in the other's field, or below the floor's
face); the law is Law2_ScGeom_ViscElPhys_Basic with a constant kn (ViscElMat kn = 2 --kn, cn = 0:
Ip2 takes the series value), --kn default 4000 for the cube (a face resting flat gets our four
vertex contacts' 4 x 1000) and 1000 for the yermis (one tip: one vertex contact of ours).

Shape error (benchmarks/peers/shapeerror.py): the two-sided Hausdorff distance, on samples, between
the exact surface and the zero iso-surface of the trilinear field (|field| at points of the exact
surface; the exact signed distance at the surface nodes, which lie on that iso-surface). nodeGap:
the largest distance from a point of the exact surface to the nearest surface node (a node is what
touches the floor and the other bodies' fields).

Stable at a time step (benchlib.peerStability): at the end of the run every body's centre is finite,
above the floor's top (z > 0) and below the cell's top, and the kinetic plus gravitational energy has
not grown by more than 1 % of its start (no friction, no damping: it may only pass into the springs).

Resting check (the cube only, --rest-steps > 0): one cube, a face down, released 0.01 above the
floor, the contact critically damped (cn = 2 sqrt(m kn)), on the pile's Box and on a utils.wall
(aperiodic). Ig2_Wall_LevelSet_ScGeom puts the contact point at the deepest node,
Ig2_Box_LevelSet_ScGeom at the least deep of the nodes below the face, so on a Box the force acts
off the deepest point and rocks the cube. Over the last fifth of --rest-steps: the mean force it
carries against its weight m g, and its centre's mean height against the law's prediction, (depth of
the lowest surface node below the centre) - m g / kn, and against the exact cube's, 0.75 - m g / kn
(benchlib.peerRest).

Writes peers_levelset_<shape>.csv/json and peers_levelset_<shape>_rest.csv/json into --out.
"""
import argparse
import math
import os
import sys
import time

import numpy

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(sys.argv[0])), '..'))
sys.path.insert(0, os.path.dirname(os.path.abspath(sys.argv[0])))
from benchlib import (EDGE, RADIUS, DENSITY, SPACING, H, YERMIS_ASPECT, layout, quaternion, floorHalfWidth, timeWindow, options, write, peerArguments,
                      peerTimeSteps, peerStability, peerRest, yermisDims, PEER_REST_KEYS, mechanicalEnergy)
import shapeerror
from yade import utils
from yade.wrapper import (Omega, Body, ViscElMat, LevelSet, RegularGrid, ForceResetter, InsertionSortCollider, InteractionLoop, NewtonIntegrator,
                          Bo1_LevelSet_Aabb, Bo1_Box_Aabb, Bo1_Wall_Aabb, Ig2_LevelSet_LevelSet_ScGeom, Ig2_Box_LevelSet_ScGeom, Ig2_Wall_LevelSet_ScGeom,
                          Ip2_ViscElMat_ViscElMat_ViscElPhys, Law2_ScGeom_ViscElPhys_Basic)
from yade.minieigenHP import Vector3, Vector3i, Quaternion

O = Omega()


def args():
    ap = argparse.ArgumentParser()
    peerArguments(ap)
    ap.add_argument('--resolutions', default='0.1:500,0.05:2000,0.025:8000', help='SPACING:NODES,... (grid spacing, surface nodes)')
    ap.add_argument('--shape', default='cube', choices=('cube', 'yermis'))
    ap.add_argument('--aspect', type=float, default=YERMIS_ASPECT, help='yermis aspect ratio R/(R + l/2)')
    ap.add_argument('--yermis-reach', type=float, default=EDGE / 2 + RADIUS, help='yermis tip distance from the centre (R + l/2)')
    ap.add_argument('--kn', type=float, default=None, help='normal stiffness per pair (default 4000 for the cube, 1000 for the yermis)')
    ap.add_argument('--samples', type=int, default=20000, help='directions sampled for the rounded parts of the exact surface')
    a = peerTimeSteps(options(ap))
    a.res = []
    for item in a.resolutions.split(','):
        try:
            g, n = item.split(':')
            g, n = float(g), int(n)
        except ValueError:
            raise ValueError('--resolutions: SPACING:NODES,... (got %r)' % (item, ))
        if not (g > 0 and n >= 4):
            raise ValueError('--resolutions: spacing > 0 and nodes >= 4 (got %r)' % (item, ))
        a.res.append((g, n))
    if not 0 < a.aspect < 1:
        raise ValueError('--aspect must be in (0, 1) (got %r)' % (a.aspect, ))
    a.yR, a.yh = yermisDims(a.aspect, a.yermis_reach)
    if a.kn is None:
        a.kn = 4000.0 if a.shape == 'cube' else 1000.0
    return a


def exactDistance(a, p):
    return shapeerror.roundedCubeDistance(p, EDGE, RADIUS) if a.shape == 'cube' else shapeerror.yermisDistance(p, a.yh, a.yR)


def exactSurface(a):
    if a.shape == 'cube':
        return shapeerror.roundedCubeSurface(a.samples, faceGrid=61, edge=EDGE, radius=RADIUS)
    return shapeerror.yermisSurface(a.samples, a.yh, a.yR)


def reach(a):
    return EDGE / 2 + RADIUS if a.shape == 'cube' else a.yermis_reach


def makeShape(a, spacing, nodes):
    """The LevelSet shape: the exact signed distance on a grid covering the grain plus 3 spacings."""
    L = math.sqrt(3) * (EDGE / 2) + RADIUS if a.shape == 'cube' else a.yermis_reach
    n = int(math.ceil(2 * (L + 3 * spacing) / spacing)) + 1
    lo = -(n - 1) * spacing / 2
    axis = lo + spacing * numpy.arange(n)
    X, Y, Z = numpy.meshgrid(axis, axis, axis, indexing='ij')
    field = exactDistance(a, numpy.stack([X.ravel(), Y.ravel(), Z.ravel()], axis=1)).reshape(n, n, n)
    grid = RegularGrid(min=Vector3(lo, lo, lo), nGP=Vector3i(n, n, n), spacing=spacing)
    t0 = time.time()
    b = utils.levelSetBody(grid=grid, distField=field.tolist(), nSurfNodes=nodes, nodesPath=2, material=material(a))
    return b, field, (lo, lo, lo), n, time.time() - t0


def shapeErrors(a, shape, field, lo, spacing):
    E = exactSurface(a)
    nodes = numpy.array([[v[0], v[1], v[2]] for v in shape.surfNodes])
    eToIso = shapeerror.trilinear(field, lo, spacing, E)
    nToExact = exactDistance(a, nodes)
    return dict(shapeError=shapeerror.hausdorff(eToIso,
                                                nToExact), isoErrorExactSide=float(numpy.abs(eToIso).max()), isoErrorNodeSide=float(numpy.abs(nToExact).max()),
                nodeGap=float(shapeerror.nearestDistance(E, nodes).max()), surfNodes=len(nodes), lowestNode=float(-nodes[:, 2].min()))


def material(a, cn=0.0):
    """kn and cn per pair (the Ip2 takes the series value of the two materials' kn, cn: 2 x each)."""
    return ViscElMat(density=DENSITY, kn=2 * a.kn, ks=0, cn=2 * cn, cs=0, frictionAngle=0)


def engines(a):
    return [
        ForceResetter(),
        InsertionSortCollider([Bo1_LevelSet_Aabb(), Bo1_Box_Aabb()], verletDist=a.verlet, allowBiggerThanPeriod=True),
        InteractionLoop([Ig2_LevelSet_LevelSet_ScGeom(), Ig2_Box_LevelSet_ScGeom()], [Ip2_ViscElMat_ViscElMat_ViscElPhys()], [Law2_ScGeom_ViscElPhys_Basic()]),
        NewtonIntegrator(gravity=(0, 0, -1), damping=0, exactAsphericalRot=True)
    ]


def addBody(proto, center, ori):
    b = Body()
    b.shape = proto.shape
    b.material = O.materials[0]
    b.state.mass, b.state.inertia = proto.state.mass, proto.state.inertia
    b.state.pos = b.state.refPos = Vector3(*center)
    b.state.ori = b.state.refOri = ori
    b.aspherical = True
    return O.bodies.append(b)


def buildPile(a, proto, dt):
    O.reset()
    O.materials.append(material(a))
    O.periodic = True
    Lx, Ly = a.nx * SPACING, a.ny * SPACING
    O.cell.setBox(Lx, Ly, H)
    W = floorHalfWidth(Lx, Ly)
    O.bodies.append(utils.box(center=(Lx / 2, Ly / 2, -RADIUS), extents=(W, W, RADIUS), fixed=True, material=0))
    for c, q in layout(a.nx, a.ny, a.nz):
        addBody(proto, c, quaternion(q))
    O.engines = engines(a)
    O.dt = dt


def lsContacts():
    return sum(1 for i in O.interactions if i.isReal and i.geom.penetrationDepth > 0)


def rest(a, proto, floor):
    """One grain at its identity orientation on a floor (box: the pile's; wall: a utils.wall, aperiodic),
    settled by a critically damped contact."""
    O.reset()
    O.materials.append(material(a, cn=2 * math.sqrt(proto.state.mass * a.kn)))
    if floor == 'box':
        O.bodies.append(utils.box(center=(0, 0, -RADIUS), extents=(3, 3, RADIUS), fixed=True, material=0))
    else:
        O.bodies.append(utils.wall(0, axis=2, sense=1, material=0))
    low = -min(v[2] for v in proto.shape.surfNodes)
    bid = addBody(proto, (0, 0, low + 0.01), Quaternion(1, 0, 0, 0))
    O.engines = engines(a)
    if floor == 'wall':
        O.engines[1].boundDispatcher.functors = [Bo1_LevelSet_Aabb(), Bo1_Wall_Aabb()]
        O.engines[2].geomDispatcher.functors = [Ig2_Wall_LevelSet_ScGeom()]
    O.dt = a.dt
    r = peerRest(bid, a.kn, low, a.rest_steps, lsContacts)
    r['floor'] = floor
    return r


def main():
    a = args()
    rows, restRows = [], []
    for g, n in a.res:
        proto, field, lo, nGP, setup = makeShape(a, g, n)
        err = shapeErrors(a, proto.shape, field, lo, g)
        base = dict(code='levelset', shape=a.shape, spacing=g, gridPoints=nGP, nSurfNodesAsked=n, kn=a.kn, mass=proto.state.mass, setupSeconds=setup, **err)
        print('levelset %s spacing %g, %d grid points a side, %d nodes: shape error %.4f (iso %.4f / %.4f, node gap %.4f), mass %.4f' %
              (a.shape, g, nGP, err['surfNodes'], err['shapeError'], err['isoErrorExactSide'], err['isoErrorNodeSide'], err['nodeGap'], proto.state.mass))
        if a.rest_steps > 0 and a.shape == 'cube':
            for floor in ('box', 'wall'):
                r = rest(a, proto, floor)
                r.update(base)
                restRows.append(r)
                print('  rest on a %s: force/weight - 1 = %.3g, height %.5f (own prediction %.5f, exact cube %.5f), tilt %.3g deg, speed %.2g' %
                      (floor, r['forceError'], r['height'], r['heightOwnPredicted'], r['heightExactPredicted'], r['tiltDegrees'], r['speed']))
        if a.skip_pile:
            continue
        for dt in a.dts:
            buildPile(a, proto, dt)
            e0 = mechanicalEnergy()
            r = timeWindow(a.w0, a.w1, count=lsContacts)
            r.update(base)
            r.update(peerStability(e0))
            r.update(dt=dt, window='%d:%d' % (a.w0, a.w1), grains=a.nx * a.ny * a.nz)
            rows.append(r)
            print('  dt %g: %9.1f us/step, %7.1f contacts, stable %s (energy gain %.2g, zmin %.3f, max overlap %.4f)' %
                  (dt, 1e6 * r['secondsPerStep'], r['contacts'], r['stable'], r['energyGain'], r['zmin'], r['maxOverlap']))
    meta = dict(spheroradius=RADIUS, coreEdge=EDGE, yermisRadius=a.yR if a.shape == 'yermis' else None, yermisHalfLength=a.yh if a.shape == 'yermis' else None,
                samples=a.samples)
    keys = [
        'code', 'shape', 'spacing', 'gridPoints', 'surfNodes', 'shapeError', 'isoErrorExactSide', 'isoErrorNodeSide', 'nodeGap', 'mass', 'kn', 'grains',
        'window', 'dt', 'steps', 'secondsPerStep', 'contacts', 'stable', 'energyGain', 'zmin', 'zmax', 'maxOverlap', 'cpuPercent', 'setupSeconds'
    ]
    if rows:
        write(a.out, 'peers_levelset_%s' % a.shape, rows, keys, **meta)
    if restRows:
        rkeys = ['code', 'shape', 'floor', 'spacing', 'surfNodes', 'shapeError', 'mass', 'kn'] + PEER_REST_KEYS
        write(a.out, 'peers_levelset_%s_rest' % a.shape, restRows, rkeys, **meta)


main()
