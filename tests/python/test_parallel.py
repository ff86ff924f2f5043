"""Periodic cells (shift2, bounds across the boundary) and 1 against 2 OpenMP threads."""
import os
import subprocess
import sys
import threading
import time
import unittest

from common import O, reset, tmpfile, spheropoly, utils, Vector3, Quaternion, Matrix3
from yade.wrapper import FrictMat, InteractionBalancer, InteractionLoop, PyRunner, SpheroPolyInteractionLoop

HERE = os.path.dirname(os.path.abspath(__file__))
YADE = os.path.join(HERE, '..', '..', 'build', 'bin', 'yade')


def pair(periodic, dx):
    reset(1e-4)
    O.materials.append(FrictMat(density=1.0, frictionAngle=0.3))
    if periodic:
        O.periodic = True
        O.cell.setBox(4, 4, 4)
    a = spheropoly.cube(edge=0.6, radius=0.1, center=(0.3, 2, 2))
    b = spheropoly.tetra(edge=0.8, radius=0.1, center=(0.3 + dx, 2.1, 2.05))
    a.state.ori = Quaternion(Vector3(1, 1, 0).normalized(), 0.3)
    b.state.ori = Quaternion(Vector3(0, 1, 1).normalized(), 0.7)
    a.state.vel, b.state.vel = Vector3(-0.2, 0, 0), Vector3(0.2, 0.05, 0)  # B is on the -x side of A: they approach
    O.bodies.append([a, b])
    O.engines = spheropoly.engines(gravity=(0, 0, 0), kn=1e4, verletDist=0.05)
    return a, b


class TestPeriodic(unittest.TestCase):

    def test_contact_across_the_boundary(self):
        # B sits across the cell boundary from A (its image at dx - 4 touches A): the same
        # history as the non-periodic pair at dx - 4.
        sep = -0.775  # just apart: they touch within a few steps and collide
        hist = []
        for periodic, dx in ((True, sep + 4.0), (False, sep)):
            a, b = pair(periodic, dx)
            h = []
            for _ in range(400):
                O.step()
                h.append((Vector3(O.forces.f(a.id)), Vector3(O.forces.t(a.id)), Vector3(O.forces.t(b.id))))
            hist.append(h)
            if periodic:
                self.assertGreater(max(f.norm() for f, t, u in h), 0)
        for (f1, t1, u1), (f2, t2, u2) in zip(*hist):
            self.assertLess((f1 - f2).norm(), 1e-9 * (1 + f2.norm()))
            self.assertLess((t1 - t2).norm(), 1e-9 * (1 + t2.norm()))
            self.assertLess((u1 - u2).norm(), 1e-9 * (1 + u2.norm()))

    def test_images(self):
        """The periodic cell (plain and sheared) against the same bodies surrounded by their
        images in an aperiodic scene: the same forces, torques and positions at every step."""
        for shear in (0.0, 0.1):
            hist = []
            for periodic in (True, False):
                ids, images = imagesScene(periodic, shear)
                h = []
                for _ in range(1500):
                    mirror(images)
                    O.step()
                    h.append([(Vector3(O.forces.f(i)), Vector3(O.forces.t(i)), Vector3(O.bodies[i].state.pos)) for i in ids])
                hist.append(h)
            with self.subTest(shear=shear):
                for i in range(4):  # every body collides across a boundary
                    self.assertGreater(max(row[i][0].norm() for row in hist[0]), 0, 'body %d never touched' % i)
                worst = 0
                for r1, r2 in zip(*hist):
                    for (f1, t1, x1), (f2, t2, x2) in zip(r1, r2):
                        worst = max(worst, (f1 - f2).norm() / (1 + f2.norm()), (t1 - t2).norm() / (1 + t2.norm()), (x1 - x2).norm())
                print('\n  shear %g: periodic against images, max difference %.3g' % (shear, worst))
                self.assertLess(worst, 1e-9)

    def test_bounds_after_reset(self):
        """The factories share one Shape per core, and YADE caches the bound functor on the Shape:
        after O.reset() a body's Bo1 may be a functor of an earlier scene. It must still bound the
        body for the scene it is in, not the earlier, freed one (read from there, an aperiodic
        scene first, then a periodic one, would leave the plate's bound unwidened, doc/peers.md)."""
        L = 9.2
        for periodic in (False, True, False, True):
            reset(1e-3)
            O.materials.append(FrictMat(density=1.0, frictionAngle=0.3))
            if periodic:
                O.periodic = True
                O.cell.setBox(L, L, 40)
            W = 2.5 * L
            O.bodies.append(spheropoly.polygon([(-W, -W, 0), (W, -W, 0), (W, W, 0), (-W, W, 0)], radius=0.25, center=(L / 2, L / 2, -0.25), fixed=True))
            O.bodies.append(spheropoly.cube(edge=1.0, radius=0.25, center=(1.15, 1.15, 1.5)))
            O.engines = spheropoly.engines(gravity=(0, 0, -1), kn=1000, verletDist=0.2, withSpheres=False)
            O.engines[1].allowBiggerThanPeriod = periodic
            O.step()
            width = O.bodies[0].bound.max[0] - O.bodies[0].bound.min[0]
            with self.subTest(periodic=periodic):
                # with the sweep (0.2 each side) added by YADE: periodic, 2 periods less 1e-9 of a period; else 2W + 2R + 2 sweep
                self.assertAlmostEqual(width, 2 * L - 1e-9 * L if periodic else 2 * W + 0.5 + 0.4, delta=1e-9)


def imagesScene(periodic, shear):
    """Four bodies colliding across the cell's x and y boundaries in a cell of size 2.4 (sheared:
    the y base vector leans by `shear` along x). Aperiodic: the same four surrounded by their 26
    images, non-dynamic copies that mirror them (a whole number of cell vectors away)."""
    reset(1e-4)
    O.materials.append(FrictMat(density=1.0, frictionAngle=0.4))
    L = 2.4
    H = Matrix3(L, shear * L, 0, 0, L, 0, 0, 0, L)
    if periodic:
        O.periodic = True
        O.cell.hSize = H

    def four(offset):
        return [
            spheropoly.cube(0.4, 0.05, center=offset + Vector3(0.35, 1.2, 1.2)),
            spheropoly.tetra(0.55, 0.05, center=offset + Vector3(2.17, 1.22, 1.15)),
            spheropoly.rice(0.5, 0.08, center=offset + Vector3(1.2, 0.32, 1.2)),
            spheropoly.cube(0.4, 0.05, center=offset + Vector3(1.2 + shear * L, 2.22, 1.25))
        ]

    bodies = four(Vector3(0, 0, 0))
    for k, (b, v) in enumerate(zip(bodies, ((-1, 0, 0), (1, 0.05, 0.1), (0.02, -1, 0), (0, 1, -0.05)))):
        b.state.ori = Quaternion(Vector3(1, k + 1, 2 - k).normalized(), 0.4 * k + 0.2)
        b.state.vel = Vector3(*v)
        b.state.angVel = Vector3(0.3 * k, -0.2, 0.1)
    ids = O.bodies.append(bodies)
    images = []
    if not periodic:
        for i in (-1, 0, 1):
            for j in (-1, 0, 1):
                for k in (-1, 0, 1):
                    if (i, j, k) != (0, 0, 0):
                        shift = H * Vector3(i, j, k)
                        for b, img in zip(bodies, four(shift)):
                            img.dynamic = False
                            O.bodies.append(img)
                            images.append((b.id, img, shift))
    O.engines = spheropoly.engines(gravity=(0, 0, 0), kn=2e4, verletDist=0.02)
    O.dt = 0.2 * spheropoly.timeStep(safety=1)
    return ids, images


def mirror(images):
    for src, img, shift in images:
        s = O.bodies[src].state
        img.state.pos, img.state.ori, img.state.vel, img.state.angVel = s.pos + shift, s.ori, s.vel, s.angVel


def runFloor(floor, verletDist, steps, collider):
    """scenes/periodic_floor.py in its own YADE (a hang fails the test by its timeout)."""
    out = tmpfile('.txt')
    subprocess.run(
        [YADE, '-j1', '-n', '-x',
         os.path.join(HERE, 'scenes', 'periodic_floor.py'), out, floor,
         repr(verletDist), str(steps), collider], check=True, timeout=120, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    with open(out) as f:
        rows = [line.split() for line in f]
    return {r[0]: (int(r[1]), int(r[2]), [float(z) for z in r[3:]]) for r in rows}


class TestPeriodicFloor(unittest.TestCase):
    """A floor bigger than the period (allowBiggerThanPeriod): 16 cubes overlapping it in their
    bounds from the first step must all be found by the collider, and bounce on it as they do
    without the periodic cell. With bounds as YADE makes them, its initial sweep finds only the
    cubes within the plate's length modulo the period (8 of 16), and those overlapping from the
    start are never found later: at verletDist >= 0.24 half the cubes fall through (doc/peers.md)."""

    def check(self, floor, verletDist, steps=1800):
        # YADE's collider (the bounding spheres' boxes: every cube's overlaps the floor's from the
        # first step at these verletDist, the case YADE's bounds miss) and SpheroPolyCollider (the cubes'
        # own boxes: found later, as they fall).
        for collider in ('isc', 'spin'):
            res = runFloor(floor, verletDist, steps, collider)
            nCubes = len(res['aperiodic'][2])
            for case in ('periodic', 'aperiodic'):
                first, landed, zs = res[case]
                with self.subTest(collider=collider, case=case):
                    self.assertEqual(landed, nCubes, 'cubes that touched the %s' % floor)
                    self.assertGreater(min(zs), 0.6)  # lowest centre over the run; falling through: below 0.4
            if collider == 'isc' and verletDist >= 0.2:  # every cube's bound overlaps the floor's from the first step
                self.assertEqual(res['periodic'][0], nCubes)
            worst = max(abs(a - b) for a, b in zip(res['periodic'][2], res['aperiodic'][2]))
            print('\n  %s, verletDist %g, %s: periodic against aperiodic heights: max difference %.3g' % (floor, verletDist, collider, worst))
            self.assertLess(worst, 1e-9)

    def test_plate_bigger_than_the_period(self):
        for vd in (0.3, ):
            with self.subTest(verletDist=vd):
                self.check('plate', vd)

    def test_wall(self):
        self.check('wall', 0.25)


def runPile(threads, steps, balancePeriod=200, reorders=False, loop='sums'):
    """scenes/pile.py in a child `yade -jN`: the final poses (and the balancer's reorders); loop:
    sums, calls or yade (see pile.py)."""
    out = tmpfile('.txt')
    subprocess.run([YADE, '-j%d' % threads, '-n', '-x',
                    os.path.join(HERE, 'scenes', 'pile.py'), out,
                    str(steps), str(balancePeriod), loop], check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    with open(out) as f:
        lines = f.read().splitlines()
    poses = [[float(x) for x in line.split()] for line in lines[:-1]]
    return (poses, int(lines[-1].split()[1])) if reorders else poses


class TestThreads(unittest.TestCase):

    def test_one_and_two_threads(self):
        # Forces are summed per thread, then across threads: with 2 threads the order of the sums
        # changes, so results agree to rounding that the dynamics then amplifies. Documented
        # tolerance: 1e-8 (positions, lengths ~1) after 600 steps of a 27-body pile.
        one, two = runPile(1, 600), runPile(2, 600)
        self.assertEqual(len(one), len(two))
        worst = max(abs(x - y) for r1, r2 in zip(one, two) for x, y in zip(r1, r2))
        print('\n  1 vs 2 threads, 600 steps: max difference %.3g' % worst)
        self.assertLess(worst, 1e-8)


def mixedScene(threadForces):
    """A cube on a plate, a YADE sphere on the cube and a second sphere against the first: the
    first sphere gets forces from the multi-contact law (the cube) and from YADE's sphere law (the
    other sphere), which adds through O.forces."""
    reset(1e-4)
    O.materials.append(FrictMat(density=1.0, frictionAngle=0.4))
    O.bodies.append(spheropoly.polygon([(-2, -2, 0), (2, -2, 0), (2, 2, 0), (-2, 2, 0)], 0.05, fixed=True))
    cube = spheropoly.cube(0.5, 0.08, center=(0, 0, 0.37))
    cube.state.ori = Quaternion(Vector3(1, 2, 0).normalized(), 0.1)
    O.bodies.append(cube)
    a = utils.sphere((0.05, 0.02, 0.84), 0.15)
    b = utils.sphere((0.33, 0.02, 0.86), 0.15)
    a.state.vel, b.state.vel = Vector3(0.1, 0, -0.2), Vector3(-0.3, 0.05, 0)
    O.bodies.append([a, b])
    O.engines = spheropoly.engines(gravity=(0, 0, -10), kn=1e4, verletDist=0.02)
    O.engines[2].threadForces = threadForces
    O.dt = 2e-5
    return [cube.id, a.id, b.id]


def forcesRun(threadForces, steps=300):
    """mixedScene run for `steps`: the forces and torques of its bodies read by a PyRunner between
    the interaction loop and NewtonIntegrator (O.forces.f without sync), at every step. Forces also
    come from outside the loop: a PyRunner before it adds one to the cube at every step, the second
    sphere has a permanent force, and at step 150 a new cube (a larger id than any before) is put
    onto the plate, touching it."""
    ids = mixedScene(threadForces)
    O.forces.setPermF(ids[2], Vector3(0, 0, 0.002))
    seen = []

    def push():
        O.forces.addF(ids[0], Vector3(0.01, 0, 0))
        O.forces.addT(ids[0], Vector3(0, 0.001, 0))
        if O.iter == 150:
            c = spheropoly.cube(0.4, 0.08, center=(1.2, 0.3, 0.32))  # half-height 0.28: 0.01 into the plate (top at 0.05)
            ids.append(O.bodies.append(c))

    def read():
        seen.append([tuple(O.forces.f(i)) + tuple(O.forces.t(i))
                     for i in ids[:3]] + [tuple(O.forces.f(ids[3])) + tuple(O.forces.t(ids[3])) if len(ids) > 3 else (0.0, ) * 6])

    import __main__
    __main__.readForces, __main__.pushForces = read, push
    e = list(O.engines)
    O.engines = e[:2] + [PyRunner(iterPeriod=1, command='pushForces()')] + e[2:3] + [PyRunner(iterPeriod=1, command='readForces()')] + e[3:]
    O.run(steps, True)
    return seen


class TestThreadForces(unittest.TestCase):
    """SpheroPolyInteractionLoop: the multi-contact law's forces summed per thread, then into O.forces."""

    def test_one_thread_bit_for_bit(self):
        # One thread: each body's contributions are added in the same order from the same zero, so
        # the sums, and the whole trajectory, are YADE's InteractionLoop's to the last bit.
        sums, calls, yade = (runPile(1, 400, loop=k) for k in ('sums', 'calls', 'yade'))
        self.assertEqual(sums, yade)
        self.assertEqual(calls, yade)

    def test_two_threads(self):
        # Two threads: the rows of both threads reach O.forces (a lost row, or a race on one,
        # would move the pile far more than the 2-thread rounding: test_one_and_two_threads).
        one, two = runPile(1, 400, loop='yade'), runPile(2, 400, loop='sums')
        worst = max(abs(x - y) for r1, r2 in zip(one, two) for x, y in zip(r1, r2))
        print('\n  YADE loop on 1 thread vs the sums on 2 threads, 400 steps: max difference %.3g' % worst)
        self.assertLess(worst, 1e-8)

    def test_forces_seen_after_the_loop(self):
        # Between the loop and the integrator, O.forces holds every force (the law's sums and YADE's
        # sphere law's adds), as with the law adding at every call.
        sums, calls = forcesRun(True), forcesRun(False)
        self.assertEqual(O.engines[3].flushes, 0)
        touched = [k for k in range(4) if any(max(abs(x) for x in step[k][:3]) > 0 for step in calls)]
        self.assertEqual(touched, [0, 1, 2, 3])  # every body is pushed in this run, the new cube too
        self.assertGreater(calls[160][3][2], 0)  # the plate pushes the new cube up
        both = [n for n, step in enumerate(calls) if abs(step[1][0]) > 0 and abs(step[2][0]) > 0]
        self.assertGreater(len(both), 10)  # the first sphere under both laws at once
        worst = max(abs(x - y) / (1 + abs(y)) for s1, s2 in zip(sums, calls) for r1, r2 in zip(s1, s2) for x, y in zip(r1, r2))
        self.assertLess(worst, 1e-12)  # (the same terms summed in another order)

    def test_flushes_and_law_released(self):
        # The law sums per thread only while this loop runs: the same law object under YADE's
        # InteractionLoop afterwards must add to O.forces again.
        mixedScene(True)
        O.run(50, True)
        loop = O.engines[2]
        self.assertIsInstance(loop, SpheroPolyInteractionLoop)
        self.assertEqual(loop.flushes, 50)
        fz = O.forces.f(1)[2]
        self.assertGreater(fz, 0)  # the plate pushes the cube up
        plain = InteractionLoop(loop.geomDispatcher.functors, loop.physDispatcher.functors, loop.lawDispatcher.functors)
        O.engines = O.engines[:2] + [plain] + O.engines[3:]
        O.run(1, True)
        self.assertGreater(O.forces.f(1)[2], 0.5 * fz)
        self.assertEqual(loop.flushes, 50)


def pairsScene(balancePeriod, fresh=True):
    """Twelve cube pairs that touch, found by the collider first, then twelve pairs within its reach
    that do not touch: YADE's container holds the touching pairs in its first half. fresh=False
    builds them in the current scene without resetting it first."""
    if fresh:
        reset(1e-4)
    O.dt = 1e-4
    O.materials.append(FrictMat(density=1.0, frictionAngle=0.3))
    # (YADE's collider: the bounding spheres' boxes, so that the pairs 0.05 apart have interactions)
    O.engines = spheropoly.engines(gravity=(0, 0, 0), kn=1e4, verletDist=0.1, balancePeriod=balancePeriod, spinSteps=None)

    def row(y, gap):
        for k in range(12):
            a = spheropoly.cube(edge=1.0, radius=0.1, center=(4.0 * k, y, 0))
            b = spheropoly.cube(edge=1.0, radius=0.1, center=(4.0 * k + 1.2 + gap, y + 0.03 * k, 0.02 * k))
            b.state.vel = Vector3(-0.05 * (k % 3), 0.01, 0.002 * k)  # some approach, some slide
            O.bodies.append([a, b])

    row(0.0, -0.05)  # cores 1.15 apart: overlap 0.05
    O.step()
    row(10.0, 0.05)  # 0.05 apart, within twice the verletDist: found by the collider, not touching
    O.step()


def inOrder():
    """The interactions in the container's order (the order InteractionLoop visits them)."""
    return O.interactions.all(False)


def frontShare():
    """Share of the real interactions in the first half of the container."""
    real = [i.isReal for i in inOrder()]
    return sum(real[:len(real) // 2]) / float(sum(real))


class TestBalancer(unittest.TestCase):
    """InteractionBalancer: the container reordered so that InteractionLoop's guided schedule gives
    every thread an equal share of the pairs in contact (doc/benchmarks.md, 'Threads')."""

    def test_spreads_the_touching_pairs(self):
        pairsScene(0)
        pairs = sorted((i.id1, i.id2) for i in inOrder())
        self.assertEqual((len(pairs), sum(i.isReal for i in inOrder())), (24, 12))
        self.assertEqual(frontShare(), 1.0)  # YADE's own order: what the balancer is for
        bal = InteractionBalancer()
        bal.balance()
        self.assertEqual(bal.reorders, 1)
        # Balanced by the estimated costs (the pairs apart keep feature pairs too): within one pair of half.
        self.assertLessEqual(abs(frontShare() - 0.5), 1 / 12.0 + 1e-12)
        self.assertGreater(bal.firstHalfBefore, 0.8)
        self.assertAlmostEqual(bal.firstHalfAfter, 0.5, delta=0.02)
        self.assertLess(bal.peakAfter, bal.peakBefore)
        # The container is whole and finds every interaction from its bodies.
        self.assertEqual(sorted((i.id1, i.id2) for i in inOrder()), pairs)
        for id1, id2 in pairs:
            I = O.interactions[id1, id2]
            self.assertEqual((I.id1, I.id2), (id1, id2))
        # Erasing a body erases its interactions through their slots (InteractionContainer keeps
        # each one's index and moves the last one into the hole): those pairs leave, all the others
        # stay. A stale index would drop another pair and keep the erased one.
        order = inOrder()
        gone = [order[k].id2 for k in (0, 5, 11, len(order) // 2, len(order) - 1)]
        for b in gone:
            O.bodies.erase(b)
        self.assertEqual(sorted((i.id1, i.id2) for i in inOrder()), sorted(p for p in pairs if p[1] not in gone))
        O.step()  # and the loop runs on it

    def test_balance_reorders_the_current_scene(self):
        # An engine keeps the scene it was made in until it runs in O.engines; balance() from
        # Python must reorder the scene that is current, not that one.
        reset()
        bal = InteractionBalancer()  # made in scene 0, left empty
        try:
            O.switchToScene(O.addScene())
            pairsScene(0, fresh=False)
            self.assertEqual(frontShare(), 1.0)
            bal.balance()
            self.assertLessEqual(abs(frontShare() - 0.5), 1 / 12.0 + 1e-12)
        finally:
            O.switchToScene(0)
            O.resetAllScenes()

    def test_same_trajectories(self):
        # Every body has one interaction: its force is one term whatever the order or the thread,
        # so reordering at every step must leave the trajectories bit for bit.
        runs = []
        for period in (1, 0):
            pairsScene(period)
            O.run(300, True)
            runs.append([list(b.state.pos) + list(b.state.vel) for b in O.bodies])
            if period:
                bal = next(e for e in O.engines if isinstance(e, InteractionBalancer))
                if O.numThreads < 2:
                    self.skipTest('one OpenMP thread: the balancer is inactive (run the tests with yade -j2)')
                self.assertEqual(bal.reorders, O.iter - 1)  # every step but the first (a PeriodicEngine's first period ends at step 1)
        self.assertEqual(runs[0], runs[1])

    def test_python_reads_the_container_during_a_background_run(self):
        # YADE's Python access to O.interactions takes no lock: the reorder builds the new order
        # from copies and rewrites the slots one by one, so that a script (or the GUI) reading the
        # container while O.run() goes on in the background never meets an empty slot; and it
        # takes no GIL, so that O.reset() right after O.pause() (the simulation thread may still
        # be in its step) does not deadlock: a watchdog ends the process if it does. The bodies
        # hold still (all their degrees of freedom blocked): the pairs stay, only their order moves.
        if O.numThreads < 2:
            self.skipTest('one OpenMP thread: the balancer is inactive (run the tests with yade -j2)')
        pairsScene(1)
        for b in O.bodies:
            b.state.vel = b.state.angVel = Vector3(0, 0, 0)
            b.state.blockedDOFs = 'xyzXYZ'
        bal = next(e for e in O.engines if isinstance(e, InteractionBalancer))
        pairs = sorted((i.id1, i.id2) for i in inOrder())
        self.assertEqual(len(pairs), 24)
        reorders, reads, empty, miscounted = bal.reorders, 0, 0, 0
        O.run()  # in the background
        try:
            start = time.time()
            while time.time() - start < 3 and bal.reorders - reorders < 300:
                slots = inOrder()
                empty += sum(1 for I in slots if I is None)
                miscounted += len(slots) != 24 or len(O.interactions) != 24
                reads += 1
        finally:
            O.pause()
        print('\n  %d reads of O.interactions during %d reorders: %d empty slots, %d wrong counts' % (reads, bal.reorders - reorders, empty, miscounted))
        self.assertGreater(bal.reorders - reorders, 20)
        self.assertGreater(reads, 20)
        self.assertEqual((empty, miscounted), (0, 0))
        self.assertEqual(sorted((i.id1, i.id2) for i in inOrder()), pairs)
        for _ in range(5):  # reset while the simulation thread may still be in a step
            O.run()
            time.sleep(0.05)
            O.pause()
            watchdog = threading.Timer(60, lambda: (sys.stderr.write('O.reset() after O.pause() hung: deadlock\n'), os._exit(3)))
            watchdog.start()
            O.reset()
            watchdog.cancel()
            pairsScene(1)

    def test_threads_only(self):
        # One thread: the balancer does nothing, and the run is the run without it, bit for bit.
        # Two threads, reordering at every step: the 2-thread rounding of the sums only (the
        # tolerance of test_one_and_two_threads).
        one, n1 = runPile(1, 400, balancePeriod=1, reorders=True)
        plain, n0 = runPile(1, 400, balancePeriod=0, reorders=True)
        two, n2 = runPile(2, 400, balancePeriod=1, reorders=True)
        self.assertEqual((n1, n0, n2), (0, 0, 399))  # a PeriodicEngine's first period ends at step 1
        self.assertEqual(one, plain)
        worst = max(abs(x - y) for r1, r2 in zip(one, two) for x, y in zip(r1, r2))
        print('\n  1 thread vs 2 threads reordered at every step, 400 steps: max difference %.3g' % worst)
        self.assertLess(worst, 1e-8)


if __name__ == '__main__':
    unittest.main()
