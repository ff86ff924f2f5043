# Rounded cubes falling on a floor in a periodic cell and, as control, in an aperiodic scene:
#   yade -j1 -n -x periodic_floor.py OUT FLOOR VERLETDIST STEPS COLLIDER   (FLOOR: plate or wall; COLLIDER:
#   isc for YADE's InsertionSortCollider, spin for SpheroPolyCollider)
# The plate is a fixed spheropolygon 5 periods wide (allowBiggerThanPeriod). Writes to OUT one
# line per case ("periodic" or "aperiodic"): the number of cubes with a (potential) interaction
# with the floor after the first step, the number that had a real one at some step (sampled every
# 10 steps), and each cube's lowest height over the run (%.17g). Run in its own process: a case that hangs (utils.wall under YADE's Bo1_Wall_Aabb) fails by the caller's timeout.
import sys
from yade import utils, spheropoly
from yade.wrapper import Omega, FrictMat

O = Omega()
out, floor, vd, steps, collider = sys.argv[1], sys.argv[2], float(sys.argv[3]), int(sys.argv[4]), sys.argv[5]
if collider not in ('isc', 'spin'):
    raise SystemExit('periodic_floor.py: COLLIDER must be isc or spin (got %r)' % collider)
L, n = 4 * 2.3, 4
with open(out, 'w') as f:
    for periodic in (True, False):
        O.reset()
        O.materials.append(FrictMat(density=1, frictionAngle=0))
        if periodic:
            O.periodic = True
            O.cell.setBox(L, L, 40)
        if floor == 'wall':
            O.bodies.append(utils.wall(0, axis=2, sense=1))
        else:
            W = 2.5 * L
            O.bodies.append(spheropoly.polygon([(-W, -W, 0), (W, -W, 0), (W, W, 0), (-W, W, 0)], radius=0.25, center=(L / 2, L / 2, -0.25), fixed=True))
        for i in range(n):
            for j in range(n):
                # the first column straddles the cell's x boundary
                O.bodies.append(spheropoly.cube(edge=1.0, radius=0.25, center=(i * 2.3, (j + 0.5) * 2.3, 1.5)))
        O.engines = spheropoly.engines(gravity=(0, 0, -1), kn=1000, mu=0, gammaN=20, verletDist=vd, withSpheres=False,
                                       spinSteps=None if collider == 'isc' else 50)
        O.engines[1].allowBiggerThanPeriod = periodic
        O.dt = 1e-3

        def touching(onlyReal):
            return set(i.id1 + i.id2 for i in O.interactions.all(onlyReal) if 0 in (i.id1, i.id2))

        O.step()
        first, landed = len(touching(False)), set()
        lowest = [b.state.pos[2] for b in O.bodies if b.dynamic]
        for _ in range((steps - 1) // 10):
            O.run(10, True)
            landed |= touching(True)
            lowest = [min(z, b.state.pos[2]) for z, b in zip(lowest, [b for b in O.bodies if b.dynamic])]
        f.write(' '.join(['periodic' if periodic else 'aperiodic', str(first), str(len(landed))] + ['%.17g' % z for z in lowest]) + '\n')
