# encoding: utf-8
"""The cube scene of cubes.py for profilers: save its state at a step, or load it and run.

    build/bin/yade -j1 -n -x benchmarks/peers/cubes_profile.py --save=out/cubes2000.yade.gz [--step=2000]
    build/bin/yade -j1 -n -x benchmarks/peers/cubes_profile.py --load=out/cubes2000.yade.gz [--steps=100] [--engines] [--collider=isc|spin[:N]] [--loop=yade|sums|calls]
    build/bin/yade -j1 -n -x benchmarks/peers/cubes_profile.py --load=out/cubes2000.yade.gz --steps=1000 --dump=out/cubes2000.poses
    valgrind --tool=callgrind --trace-children=yes build/bin/yade -j1 -n -x benchmarks/peers/cubes_profile.py --load=... --steps=100

--load prints wall and CPU time per step and a fingerprint of the final state (sum of force norms,
sum of heights) that two builds must share to the last digit when the physics is unchanged.

--engines also prints each engine's time per step (O.timingEnabled over the timed steps; run with
-j2 to see the threads' share).

--collider=isc|spin|spin:N replaces the loaded state's collider (same bound functors, verletDist
and allowBiggerThanPeriod) by YADE's InsertionSortCollider (the bounding spheres' boxes) or by
SpheroPolyCollider with spinSteps N (default 50), and runs 200 steps before timing, so that the
collider has made its boxes; it then also prints the interactions, the collider's runs and its
tight boxes. A state holds the collider it was saved with (spheropoly.engines() gives a
SpheroPolyCollider; a state saved with InsertionSortCollider keeps that one).

--loop=yade|sums|calls replaces the loaded state's interaction loop (the same functor objects, so
the interactions keep theirs) by YADE's InteractionLoop (yade), or by SpheroPolyInteractionLoop
with the law's forces summed per thread (sums) or added to O.forces at every pair (calls: its
threadForces off). A state holds the loop it was saved with (spheropoly.engines() gives a
SpheroPolyInteractionLoop).

--dump=PATH then loads the state again and runs the same steps (the same trajectory: -j1 is
deterministic), writing the pose of every body pair whose narrow phase runs at each step (an
interaction with a geometry) into PATH, with the shapes and the timed run's figures, for
benchmarks/kernel/bench_replay (the narrow phase alone on this trajectory). Format in poses.py.
"""
import argparse
import json
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(sys.argv[0])))
import poses

from yade.wrapper import Omega

O = Omega()


def replaceCollider(spinSteps):
    """The loaded scene's collider replaced: InsertionSortCollider (spinSteps None) or SpheroPolyCollider."""
    from yade.wrapper import InsertionSortCollider, SpheroPolyCollider
    old = O.engines[1]
    kw = dict(verletDist=old.verletDist, allowBiggerThanPeriod=old.allowBiggerThanPeriod)
    functors = list(old.boundDispatcher.functors)
    new = InsertionSortCollider(functors, **kw) if spinSteps is None else SpheroPolyCollider(functors, spinSteps=spinSteps, **kw)
    engines = list(O.engines)
    engines[1] = new
    O.engines = engines


def replaceLoop(kind):
    """The loaded scene's interaction loop replaced (kind: yade, sums or calls; see the docstring)."""
    from yade.wrapper import InteractionLoop, SpheroPolyInteractionLoop
    ix = [i for i, e in enumerate(O.engines) if isinstance(e, InteractionLoop)]
    if len(ix) != 1:
        raise ValueError('--loop: the loaded state has %d interaction loops, not one' % len(ix))
    old = O.engines[ix[0]]
    lists = (list(old.geomDispatcher.functors), list(old.physDispatcher.functors), list(old.lawDispatcher.functors))
    new = InteractionLoop(*lists) if kind == 'yade' else SpheroPolyInteractionLoop(*lists, threadForces=(kind == 'sums'))
    engines = list(O.engines)
    engines[ix[0]] = new
    O.engines = engines


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--save')
    ap.add_argument('--load')
    ap.add_argument('--step', type=int, default=2000)
    ap.add_argument('--steps', type=int, default=100)
    ap.add_argument('--dump', help='after timing, run the same steps again and write the narrow-phase poses here')
    ap.add_argument('--engines', action='store_true', help="print each engine's time per step (O.timingEnabled)")
    ap.add_argument('--collider', help='isc, spin or spin:N: replace the loaded state\'s collider (see the docstring)')
    ap.add_argument('--loop', choices=('yade', 'sums', 'calls'), help="replace the loaded state's interaction loop (see the docstring)")
    a = ap.parse_args([x for x in sys.argv[1:] if x.startswith('--')])
    if bool(a.save) == bool(a.load):
        raise ValueError('give exactly one of --save=PATH and --load=PATH')
    if a.dump and not a.load:
        raise ValueError('--dump replays a loaded state: give --load=PATH with it')
    if a.step < 0 or a.steps < 1:
        raise ValueError('--step must be >= 0 and --steps >= 1')
    spinSteps = None
    if a.collider is not None:
        if not a.load or a.dump:
            raise ValueError('--collider replaces the collider of a loaded state: give --load=PATH, and no --dump')
        kind, _, n = a.collider.partition(':')
        if kind not in ('isc', 'spin') or (kind == 'isc' and n):
            raise ValueError('--collider must be isc, spin or spin:N (got %r)' % a.collider)
        spinSteps = float(n) if n else 50.0 if kind == 'spin' else None
    if a.loop is not None and (not a.load or a.dump):
        raise ValueError('--loop replaces the interaction loop of a loaded state: give --load=PATH, and no --dump')
    if a.save:
        here = os.path.dirname(os.path.abspath(sys.argv[0]))
        src = open(os.path.join(here, 'cubes.py')).read().replace('\nmain()\n', '\n')  # the scene's functions, without running it
        saved = sys.argv
        sys.argv = [sys.argv[0], '--skip-lammps']
        g = {'__name__': 'cubes'}
        exec(compile(src, 'cubes.py', 'exec'), g)
        g['buildYade'](g['args'](), 1e-3)
        sys.argv = saved
        O.run(a.step, True)
        O.save(a.save)
        print('saved step %d: %d interactions, %d real' % (O.iter, len(O.interactions.all(False)), sum(1 for i in O.interactions if i.isReal)))
        return
    O.load(a.load)
    if a.collider is not None:
        replaceCollider(spinSteps)
        O.run(200, True)
    if a.loop is not None:
        replaceLoop(a.loop)
    O.run(1, True)
    collider = O.engines[1]
    runs0, spin0 = collider.numAction, getattr(collider, 'spinRuns', 0)
    O.timingEnabled = bool(a.dump or a.engines)
    exec0 = [e.execTime for e in O.engines]
    t0, c0 = time.perf_counter(), time.process_time()
    O.run(a.steps, True)
    wall, cpu = (time.perf_counter() - t0) / a.steps, (time.process_time() - c0) / a.steps
    forces = sum((O.forces.f(b.id).norm() for b in O.bodies), 0.0)
    heights = sum(b.state.pos[2] for b in O.bodies if b.dynamic)
    nsPerStep = [(type(e).__name__, (e.execTime - t) / a.steps) for e, t in zip(O.engines, exec0)]  # each engine's (O.timingEnabled)
    print('wall %.4f ms/step, cpu %.4f ms/step, real %d, sum|F| %.15g, sum z %.15g' %
          (1e3 * wall, 1e3 * cpu, sum(1 for i in O.interactions if i.isReal), forces, heights))
    if a.engines:
        print('threads %d, engines (us/step): %s' % (O.numThreads, ', '.join('%s %.1f' % (name, 1e-3 * ns) for name, ns in nsPerStep)))
    if a.collider is not None:
        print('collider %s: %d interactions, %d runs in %d steps (%d for rotation), %d tight boxes' % (type(collider).__name__, len(
            O.interactions.all(False)), collider.numAction - runs0, a.steps, getattr(collider, 'spinRuns', 0) - spin0, getattr(collider, 'tightBoxes', 0)))
    if a.dump:
        timed = dict(state=a.load, steps=a.steps, secondsPerStep=wall, cpuSecondsPerStep=cpu, loopSecondsPerStep=1e-9 * nsPerStep[2][1], threads=O.numThreads)
        O.load(a.load)
        O.run(1, True)
        n = poses.dump(O, a.steps, a.dump, timed)
        print('wrote %s: %d steps, %d narrow-phase calls (timed run: InteractionLoop %.1f us/step)' % (a.dump, a.steps, n, 1e6 * timed['loopSecondsPerStep']))


main()
