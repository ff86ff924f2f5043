# A small pile for cross-run comparisons (threads, restart): yade -jN -n -x pile.py OUT STEPS [BALANCE_PERIOD [LOOP]]
# Writes the final positions and orientations of all bodies to OUT, one line per body, %.17g, then
# a last line `reorders N`: how often the InteractionBalancer (period BALANCE_PERIOD, default
# spheropoly.engines' 200; 0: none) reordered the interactions. LOOP: sums (spheropoly.engines'
# SpheroPolyInteractionLoop, the default), calls (the same, its threadForces off) or yade (YADE's
# InteractionLoop with the same functors).
import sys
from yade import spheropoly
from yade.wrapper import Omega, FrictMat
from yade.minieigenHP import Quaternion, Vector3

O = Omega()
out, steps = sys.argv[1], int(sys.argv[2])
period = int(sys.argv[3]) if len(sys.argv) > 3 else 200
loop = sys.argv[4] if len(sys.argv) > 4 else 'sums'
if loop not in ('sums', 'calls', 'yade'):
    raise ValueError('pile.py: LOOP must be sums, calls or yade (got %r)' % loop)
O.materials.append(FrictMat(density=1.0, frictionAngle=0.5))
O.bodies.append(spheropoly.polygon([(-2, -2, 0), (2, -2, 0), (2, 2, 0), (-2, 2, 0)], 0.05, fixed=True))
k = 0
for i in range(3):
    for j in range(3):
        for l in range(3):
            maker = (spheropoly.tetra, spheropoly.cube, spheropoly.rice)[k % 3]
            b = maker(0.5, 0.08, center=(0.7 * i - 0.7, 0.7 * j - 0.7, 0.4 + 0.7 * l))
            b.state.ori = Quaternion(Vector3(1, i + 1, j - l).normalized(), 0.3 * k)
            O.bodies.append(b)
            k += 1
O.engines = spheropoly.engines(gravity=(0, 0, -10), kn=1e4, en=0.3, balancePeriod=period)
if loop == 'calls':
    O.engines[2].threadForces = False
elif loop == 'yade':
    from yade.wrapper import InteractionLoop
    old = O.engines[2]
    O.engines = O.engines[:2] + [InteractionLoop(old.geomDispatcher.functors, old.physDispatcher.functors, old.lawDispatcher.functors)] + O.engines[3:]
O.dt = spheropoly.timeStep(safety=0.1)
O.run(steps, True)
with open(out, 'w') as f:
    for b in O.bodies:
        f.write(' '.join('%.17g' % x for x in list(b.state.pos) + [b.state.ori[i] for i in range(4)]) + '\n')
    f.write('reorders %d\n' % sum(e.reorders for e in O.engines if type(e).__name__ == 'InteractionBalancer'))
