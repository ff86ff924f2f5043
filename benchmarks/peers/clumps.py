# encoding: utf-8
"""The 320-cube pile of benchmarks/peers/cubes.py: our rounded cubes against clumps of YADE spheres
approximating them at several resolutions, time per step against shape error, in one run.

    build/bin/yade -j1 -n -x benchmarks/peers/clumps.py [--resolutions=2,3,4,6] [--window=2000:2200] [--rest-steps=3000] [--out=benchmarks/results]

A clump of resolution n: spheres of the spheroradius R = 0.25 centred on an n x n x n grid over the
surface of the core cube (edge 1): n^3 - (n-2)^3 spheres (8, 26, 56, 152 for n = 2, 3, 4, 6). The
clump lies inside the rounded cube; its shape error is the Hausdorff distance between the two
solids, here the largest distance from a point of the rounded cube's surface to the clump,
measured on points of that surface (a 121 x 121 grid on each flat face, --samples directions
for the rounded edges and corners; the closed form for this family,
sqrt(s^2/2 + R^2) - R with s = 1/(n-1), at the centre of a grid cell of a face, is printed next
to it as a check). Each clump gets our cube's exact mass and inertia.

Matched: centres, orientations, periodic cell, gravity, time step, a floor with its top at z = 0
(two facets five periods wide), no friction and no damping in both codes (ours gammaN = 0).
Stiffness: a face resting flat gets 4 x 1000 from our 4 vertex contacts and n^2 x k from the
clump's sphere contacts, so k = 4000 / n^2 per sphere contact (young = k / R; the floor's young
is half that, as Ig2_Facet_Sphere_ScGeom gives the facet the radius 2R). The clumps use
--peer-verlet (default 0.05 = 0.2 R, YADE's usual choice for spheres), ours 0.2 as in cubes.py.
Writes peers_clumps.csv/json/png into --out (ratio: clump time / ours).

Resting check (--rest-steps > 0; benchlib.peerRest), per resolution: one clump, a face down, released
0.01 above the floor (aperiodic), settled by NewtonIntegrator's damping 0.3 (the linear law has no
dashpot); over the last fifth of the run the mean contact force on its spheres against its weight, and
its mean height against 0.75 - m g / 4000 (its lowest spheres reach 0.75 below its centre, as the
exact cube does; n^2 of them carry k = 4000 / n^2 each). Writes peers_clumps_rest.csv/json.
"""
import argparse
import math
import os
import sys

import numpy

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(sys.argv[0])), '..'))
sys.path.insert(0, os.path.dirname(os.path.abspath(sys.argv[0])))  # shapeerror.py
from benchlib import (EDGE, RADIUS, DENSITY, KN, layout, quaternion, periodicFloor, floorHalfWidth, buildPile, contacts, dynamicBodies, timeWindow, window,
                      intList, options, write, pyplot, savefig, peerRest, PEER_REST_KEYS)
from shapeerror import roundedCubeSurface
from yade import utils
from yade.wrapper import (Omega, FrictMat, ForceResetter, InsertionSortCollider, InteractionLoop, NewtonIntegrator, Bo1_Sphere_Aabb, Bo1_Facet_Aabb,
                          Ig2_Sphere_Sphere_ScGeom, Ig2_Facet_Sphere_ScGeom, Ip2_FrictMat_FrictMat_FrictPhys, Law2_ScGeom_FrictPhys_CundallStrack)
from yade.minieigenHP import Vector3

O = Omega()


def args():
    ap = argparse.ArgumentParser()
    ap.add_argument('--resolutions', default='2,3,4,6', help='spheres per core edge (>= 2)')
    ap.add_argument('--window', default='2000:2200')
    ap.add_argument('--dt', type=float, default=1e-3)
    ap.add_argument('--verlet', type=float, default=0.2)
    ap.add_argument('--peer-verlet', type=float, default=0.05)
    ap.add_argument('--samples', type=int, default=20000)
    ap.add_argument('--rest-steps', type=int, default=3000, help='steps of the resting check (0: none)')
    ap.add_argument('--out', default=os.path.join('benchmarks', 'results'))
    a = options(ap)
    a.w0, a.w1 = window(a.window)
    a.ns = intList(a.resolutions, '--resolutions', minimum=2)
    return a


def clumpCentres(n, edge=EDGE):
    """Sphere centres of resolution n: the n^3 grid over the cube of the given edge, surface points only."""
    g = numpy.linspace(-edge / 2, edge / 2, n)
    pts = [(x, y, z) for x in g for y in g for z in g if max(abs(x), abs(y), abs(z)) > edge / 2 - 1e-12]
    return numpy.array(pts)


def shapeError(centres, samples, radius=RADIUS):
    """Largest distance from a sampled point of the rounded cube's surface to the union of the spheres."""
    p = roundedCubeSurface(samples)
    d2 = (p * p).sum(axis=1)[:, None] + (centres * centres).sum(axis=1)[None, :] - 2 * p.dot(centres.T)
    d = numpy.sqrt(numpy.maximum(d2.min(axis=1), 0)) - radius
    return max(float(d.max()), 0.0)


def closedFormError(n, edge=EDGE, radius=RADIUS):
    s = edge / (n - 1)
    return math.sqrt(s * s / 2 + radius * radius) - radius


def materials(n, poisson=0.0):
    """The spheres' and the floor's materials: k = 4000 / n^2 per sphere contact, ks = poisson x k."""
    kSphere = 4 * KN / n**2
    return (FrictMat(density=DENSITY, young=kSphere / RADIUS, poisson=poisson,
                     frictionAngle=0), FrictMat(density=DENSITY, young=kSphere / RADIUS / 2, poisson=poisson, frictionAngle=0))


def clumpScene(a, floorMaterial, cx, cy, W, damping=0.0):
    """The floor (two facets of half width W centred at (cx, cy), top at z = 0, of floorMaterial) and the
    engines; O.reset, the cell and the materials are the caller's."""
    floorMat = O.materials.append(floorMaterial)
    corners = [Vector3(cx - W, cy - W, 0), Vector3(cx + W, cy - W, 0), Vector3(cx + W, cy + W, 0), Vector3(cx - W, cy + W, 0)]
    O.bodies.append(utils.facet([corners[0], corners[1], corners[2]], fixed=True, material=floorMat))
    O.bodies.append(utils.facet([corners[0], corners[2], corners[3]], fixed=True, material=floorMat))
    O.engines = [
        ForceResetter(),
        InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Facet_Aabb()], verletDist=a.peer_verlet, allowBiggerThanPeriod=True),
        InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), Ig2_Facet_Sphere_ScGeom()], [Ip2_FrictMat_FrictMat_FrictPhys()], [Law2_ScGeom_FrictPhys_CundallStrack()]),
        NewtonIntegrator(gravity=(0, 0, -1), damping=damping, exactAsphericalRot=True)
    ]
    O.dt = a.dt


def addClump(local, c, ori, mass, inertia):
    """A clump of spheres at the local centres, with the given mass and inertia; returns (clump id, member ids)."""
    spheres = [utils.sphere(Vector3(*c) + ori * Vector3(*p), RADIUS, material=0) for p in local]
    cid, members = O.bodies.appendClumped(spheres)
    st = O.bodies[cid].state
    st.mass, st.inertia = mass, inertia
    return cid, members


def buildClumps(a, n, mass, inertia):
    sphereMat, floorMat = materials(n)
    Lx, Ly = periodicFloor(material=sphereMat)
    clumpScene(a, floorMat, Lx / 2, Ly / 2, floorHalfWidth(Lx, Ly))
    local = clumpCentres(n)
    for c, q in layout():
        addClump(local, c, quaternion(q), mass, inertia)
    return len(local)


def rest(a, n, mass, inertia):
    """One clump a face down on the floor (aperiodic), settled by NewtonIntegrator's damping."""
    O.reset()
    # ks = 0.5 k, the shear force capped at 0 all the same (no friction): with ks = 0 this clump's forces turn NaN
    # at its first contact (YADE 2025.2.0, Law2_ScGeom_FrictPhys_CundallStrack on facets)
    sphereMat, floorMat = materials(n, poisson=0.5)
    O.materials.append(sphereMat)
    clumpScene(a, floorMat, 0, 0, 3.0, damping=0.3)
    reach = EDGE / 2 + RADIUS
    # off the diagonal of the floor, where its two facets meet: a sphere above that edge touches both (two contacts)
    cid, members = addClump(clumpCentres(n), (0.1, 0.37, reach + 0.01), quaternion((1, 0, 0, 0)), mass, inertia)
    return peerRest(cid, 4 * KN, reach, a.rest_steps, sphereContacts, members=members)


def sphereContacts():
    return sum(1 for i in O.interactions if i.isReal)


def main():
    a = args()
    base = dict(window='%d:%d' % (a.w0, a.w1), dt=a.dt)
    buildPile('cube', a.dt, gamma=0, verlet=a.verlet)
    b = dynamicBodies()[0]
    mass, inertia = b.state.mass, Vector3(b.state.inertia)
    ours = timeWindow(a.w0, a.w1)
    ours.update(code='spheropoly', resolution='', spheresPerBody=0, shapeError=0.0, verletDist=a.verlet)
    rows, restRows = [ours], []
    for n in a.ns:
        m = buildClumps(a, n, mass, inertia)
        r = timeWindow(a.w0, a.w1, count=sphereContacts)
        r.update(code='clump', resolution=n, spheresPerBody=m, shapeError=shapeError(clumpCentres(n), a.samples), shapeErrorClosedForm=closedFormError(n),
                 verletDist=a.peer_verlet)
        rows.append(r)
        if a.rest_steps > 0:
            rr = rest(a, n, mass, inertia)
            rr.update(code='clump', shape='cube', resolution=n, spheresPerBody=m, shapeError=r['shapeError'], kn=4 * KN, damping=0.3)
            restRows.append(rr)
            print('clump n=%d rest: force/weight - 1 = %.3g, height error %.3g, tilt %.3g deg, speed %.2g' %
                  (n, rr['forceError'], rr['heightErrorOwn'], rr['tiltDegrees'], rr['speed']))
    for r in rows:
        r.update(base)
        r['secondsPerContactStep'] = r['secondsPerStep'] / max(r['contacts'], 1)
        r['ratioToOursPerStep'] = r['secondsPerStep'] / ours['secondsPerStep']
        print('%-10s n=%-3s %4s spheres, shape error %.4f (closed form %s): %9.1f us/step, %7.0f contacts, ratio to ours %.1f per step' %
              (r['code'], r['resolution'], r['spheresPerBody'], r['shapeError'], '%.4f' % r['shapeErrorClosedForm'] if 'shapeErrorClosedForm' in r else '-',
               1e6 * r['secondsPerStep'], r['contacts'], r['ratioToOursPerStep']))
    keys = [
        'code', 'resolution', 'spheresPerBody', 'shapeError', 'shapeErrorClosedForm', 'window', 'dt', 'verletDist', 'steps', 'secondsPerStep', 'contacts',
        'secondsPerContactStep', 'ratioToOursPerStep', 'cpuPercent'
    ]
    stem = write(a.out, 'peers_clumps', rows, keys, spheroradius=RADIUS, coreEdge=EDGE, samples=a.samples)
    if restRows:
        write(a.out, 'peers_clumps_rest', restRows, ['code', 'shape', 'resolution', 'spheresPerBody', 'shapeError', 'mass', 'kn', 'damping'] + PEER_REST_KEYS,
              spheroradius=RADIUS, coreEdge=EDGE)
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(5.5, 3.8))
    cl = rows[1:]
    ax.loglog([r['shapeError'] for r in cl], [1e3 * r['secondsPerStep'] for r in cl], 'o-', color='C1', label='clumps of YADE spheres')
    for r in cl:
        ax.annotate('%d spheres' % r['spheresPerBody'], (r['shapeError'], 1e3 * r['secondsPerStep']), fontsize=8, xytext=(4, 4), textcoords='offset points')
    ax.axhline(1e3 * ours['secondsPerStep'], color='C0', label='ours (exact rounded cube, shape error 0)')
    ax.set_xlabel('shape error (Hausdorff distance to the rounded cube; edge 1.5)')
    ax.set_ylabel('ms per step')
    ax.set_title('320 cubes, steps %s (one run)' % base['window'], fontsize=10)
    ax.legend(fontsize=8)
    savefig(fig, stem)


main()
