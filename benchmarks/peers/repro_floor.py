# encoding: utf-8
"""Reproduction (doc/peers.md): in a periodic cell, with the collider's allowBiggerThanPeriod, rounded
cubes resting on a fixed plate larger than the period fall through it when verletDist >= 0.24
(spheroradius 0.25) with bounds as YADE makes them, and YADE's infinite utils.wall hangs the run;
with the plugin's bounds neither happens. The test is tests/python/test_parallel.py,
TestPeriodicFloor.

    build/bin/yade -j1 -n -x benchmarks/peers/repro_floor.py [--wall] [--aperiodic]

Prints, for each verletDist, the lowest centre height after 1500 steps and the number of bodies
touching the floor (a cube resting on a face has its centre at 0.75).
"""
import sys

from yade import utils, spheropoly
from yade.wrapper import Omega, FrictMat

O = Omega()
L = 4 * 2.3
useWall = '--wall' in sys.argv
periodic = '--aperiodic' not in sys.argv
for vd in ((0.2, ) if useWall else (0.1, 0.2, 0.24, 0.25, 0.3)):
    O.reset()
    O.materials.append(FrictMat(density=1, frictionAngle=0))
    if periodic:
        O.periodic = True
        O.cell.setBox(L, L, 40)
    if useWall:
        O.bodies.append(utils.wall(0, axis=2, sense=1))
    else:
        W = 2.5 * L
        O.bodies.append(spheropoly.polygon([(-W, -W, 0), (W, -W, 0), (W, W, 0), (-W, W, 0)], radius=0.25, center=(L / 2, L / 2, -0.25), fixed=True))
    for i in range(4):
        for j in range(4):
            O.bodies.append(spheropoly.cube(edge=1.0, radius=0.25, center=((i + 0.5) * 2.3, (j + 0.5) * 2.3, 1.5)))
    O.engines = spheropoly.engines(gravity=(0, 0, -1), kn=1000, mu=0, gammaN=20, verletDist=vd, withSpheres=False)
    O.engines[1].allowBiggerThanPeriod = periodic
    O.dt = 1e-3
    O.run(1500, True)
    zs = [b.state.pos[2] for b in O.bodies if b.dynamic]
    onFloor = sum(1 for i in O.interactions if i.isReal and 0 in (i.id1, i.id2))
    print('verletDist %.2f: lowest centre %.3f (resting: 0.750), bodies on the floor %d of %d' % (vd, min(zs), onFloor, len(zs)))
