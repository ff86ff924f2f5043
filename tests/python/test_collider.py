"""SpheroPolyCollider: boxes of spinning bodies from their rotated vertices, a run of the collider
whenever a body has turned more than its box covers, and the same contacts as YADE's
InsertionSortCollider with the bounding-sphere boxes."""
import math
import random
import unittest

from common import O, reset, spheropoly, Vector3, Quaternion
from yade.wrapper import (FrictMat, InsertionSortCollider, PyRunner, SpheroPolyCollider, SpheroPolyAabb, Bo1_SpheroPoly_Aabb)

NAN, INF = float('nan'), float('inf')


def worldVertices(b):
    R = b.state.ori.toRotationMatrix()
    return [b.state.pos + R * v for v in b.shape.vertices]


def outside(b):
    """How far the body (core + spheroradius) reaches out of its box, along the worst axis (<= 0: inside)."""
    r = b.shape.radius
    worst = -INF
    for x in worldVertices(b):
        for k in range(3):
            worst = max(worst, x[k] + r - b.bound.max[k], b.bound.min[k] - (x[k] - r))
    return worst


def spinners(n=12, seed=3, spin=6.0, speed=0.3):
    """Rods and cubes far apart, spinning fast, drifting slowly (no gravity, no contacts): the
    collider must run for their rotation, not for their translation."""
    reset(1e-3)
    O.materials.append(FrictMat(density=1000))
    rnd = random.Random(seed)
    for i in range(n):
        kind = spheropoly.rice if i % 2 else spheropoly.cube
        size = 2.0 if i % 2 else 1.0
        q = Quaternion(Vector3(rnd.uniform(-1, 1), rnd.uniform(-1, 1), rnd.uniform(-1, 1)).normalized(), rnd.uniform(0, math.pi))
        b = kind(size, 0.1, center=(6.0 * (i % 4), 6.0 * (i // 4), 0), orientation=q)
        b.state.angVel = Vector3(rnd.uniform(-1, 1), rnd.uniform(-1, 1), rnd.uniform(-1, 1)).normalized() * spin * rnd.uniform(0.2, 1)
        b.state.vel = Vector3(rnd.uniform(-1, 1), rnd.uniform(-1, 1), rnd.uniform(-1, 1)) * speed
        O.bodies.append(b)


class TestSpinBoxes(unittest.TestCase):

    def checkEveryStep(self, steps):
        """Run `steps` steps; at each, right after the collider (the poses the loop will see), every
        body within its box. Returns the largest excursion out of a box (<= 0)."""
        worst = [-INF]

        def check():
            worst[0] = max(worst[0], max(outside(b) for b in O.bodies))

        e = list(O.engines)
        O.engines = e[:2] + [PyRunner(iterPeriod=1, command='check()')] + e[2:]
        import __main__
        __main__.check = check
        O.run(steps, True)
        return worst[0]

    def test_boxes_hold_spinning_bodies(self):
        # Each box covers spinSteps = 5 steps of its body's spin: the bodies turn out of them in
        # a few steps, and only the collider's rotation check keeps them inside.
        spinners()
        O.engines = spheropoly.engines(gravity=(0, 0, 0), verletDist=0.05, spinSteps=5)
        col = O.engines[1]
        self.assertIsInstance(col, SpheroPolyCollider)
        worst = self.checkEveryStep(300)
        self.assertLessEqual(worst, 0.0)
        self.assertGreater(col.spinRuns, 20)  # the rotation started most runs
        self.assertEqual(col.tightBoxes, len(O.bodies))
        for b in O.bodies:
            self.assertIsInstance(b.bound, SpheroPolyAabb)
            self.assertGreater(b.bound.spinCos, 0)

    def test_turned_further_than_the_box_covers(self):
        # The boxes are tight: a body turned by hand by three times what its box covers leaves it. The
        # collider sees the turn at the next step (whatever turned the body) and makes the box anew.
        spinners(speed=0)  # no translation: the collider runs for the rotation only
        O.engines = spheropoly.engines(gravity=(0, 0, 0), verletDist=1e-4, spinSteps=5)
        O.run(1, True)
        col = O.engines[1]
        runs, spinRuns = col.numAction, col.spinRuns
        self.assertFalse(col.spun())
        worst = -INF
        for b in O.bodies:
            theta = 2 * math.acos(min(1.0, b.bound.spinCos))
            for axis in (Vector3(1, 0, 0), Vector3(0, 1, 0), Vector3(0, 0, 1), Vector3(1, 1, 1).normalized()):
                saved = Quaternion(b.state.ori)
                b.state.ori = Quaternion(axis, 3 * theta) * saved
                worst = max(worst, outside(b))
                b.state.ori = saved
        self.assertGreater(worst, 0.0)
        b = O.bodies[0]
        theta = 2 * math.acos(min(1.0, b.bound.spinCos))
        b.state.ori = Quaternion(Vector3(0, 0, 1), 2 * theta) * b.state.ori
        self.assertTrue(col.spun())
        b.state.angVel = Vector3(0, 0, 0)
        O.run(1, True)
        self.assertEqual(col.numAction, runs + 1)
        self.assertEqual(col.spinRuns, spinRuns + 1)
        self.assertLessEqual(outside(b), 0.0)

    def test_switch_to_plain_collider_gives_sphere_boxes(self):
        # Under YADE's collider the same functor makes the bounding sphere's boxes (valid in every
        # orientation) from the first run on.
        spinners()
        O.engines = spheropoly.engines(gravity=(0, 0, 0), verletDist=0.05, spinSteps=5)
        O.run(5, True)
        e = list(O.engines)
        O.engines = [e[0], InsertionSortCollider([Bo1_SpheroPoly_Aabb()], verletDist=0.05)] + e[2:]
        worst = self.checkEveryStep(200)
        self.assertLessEqual(worst, 0.0)
        for b in O.bodies:
            self.assertEqual(b.bound.spinCos, -1)
            half = (b.bound.max - b.bound.min) / 2
            # the sphere's box, plus at most the sweep on each side
            for k in range(3):
                self.assertGreaterEqual(half[k], b.shape.boundingRadius - 1e-12)
                self.assertLessEqual(half[k], b.shape.boundingRadius + 0.05 + 1e-12)

    def test_slow_spin_gets_narrow_boxes(self):
        # A cube turning slowly gets its vertices' box, narrower than its sphere's (1.0 + 2 x 0.1
        # wide when axis-aligned, against 2 (sqrt(3)/2 + 0.1)), and no run for its rotation while
        # it has turned less than minSpin.
        reset(1e-3)
        O.materials.append(FrictMat(density=1000))
        b = spheropoly.cube(1.0, 0.1)
        b.state.angVel = Vector3(0, 0, 0.01)  # 1e-5 rad per step
        O.bodies.append(b)
        O.engines = spheropoly.engines(gravity=(0, 0, 0), verletDist=0.05)
        O.run(100, True)
        col = O.engines[1]
        width = b.bound.max - b.bound.min
        theta = col.minSpin  # 50 steps of 1e-5 rad are less
        core = b.shape.boundingRadius - b.shape.radius
        for k in range(3):
            self.assertLess(width[k], 1.0 + 2 * (0.1 + theta * core + 0.05) + 1e-9)
        self.assertLess(width[0], 2 * b.shape.boundingRadius)
        self.assertEqual(col.spinRuns, 0)
        self.assertAlmostEqual(b.bound.spinCos, math.cos(theta / 2 * (1 - 1e-6)), delta=1e-15)


def pile(spinSteps, n=27, seed=5):
    """Cubes and rods thrown together onto a plate, spinning: many contacts start and end."""
    reset()
    O.materials.append(FrictMat(density=1000, frictionAngle=0.4))
    rnd = random.Random(seed)
    floor = spheropoly.box((8, 8, 0.5), 0.1, center=(-0.8, -0.8, -0.35), fixed=True)
    O.bodies.append(floor)
    for i in range(n):
        q = Quaternion(Vector3(rnd.uniform(-1, 1), rnd.uniform(-1, 1), rnd.uniform(-1, 1)).normalized(), rnd.uniform(0, math.pi))
        c = (-2.4 + 1.6 * (i % 3) + rnd.uniform(-.2, .2), -2.4 + 1.6 * ((i // 3) % 3) + rnd.uniform(-.2, .2), 0.8 + 1.4 * (i // 9))
        b = (spheropoly.rice(1.2, 0.15, center=c, orientation=q) if i % 2 else spheropoly.cube(0.9, 0.1, center=c, orientation=q))
        b.state.angVel = Vector3(rnd.uniform(-3, 3), rnd.uniform(-3, 3), rnd.uniform(-3, 3))
        b.state.vel = (Vector3(-0.8, -0.8, 1.6) - Vector3(c)) * 0.7  # towards the cluster's centre
        O.bodies.append(b)
    O.engines = spheropoly.engines(gravity=(0, 0, -9.81), kn=1e6, en=0.5, spinSteps=spinSteps)
    O.dt = 0.3 * spheropoly.timeStep()


class TestSameContacts(unittest.TestCase):

    def trajectory(self, spinSteps, steps):
        pile(spinSteps)
        potential, contacts = 0, 0
        for i in range(steps // 50):
            O.run(50, True)
            potential += len(O.interactions.all(False))
            contacts += sum(i.geom.nContacts for i in O.interactions if i.isReal)
        return [worldVertices(b) for b in O.bodies], potential, contacts

    def test_same_trajectory_as_insertion_sort(self):
        # The contacts do not depend on the boxes (each holds its body): the two runs differ only by
        # the order of the force sums (the interaction container's order), a rounding.
        steps = 2000
        a, potA, contA = self.trajectory(None, steps)
        b, potB, contB = self.trajectory(10, steps)
        self.assertGreater(contA, 100)  # the pile has formed
        self.assertEqual(contA, contB)
        diff = max((xa - xb).norm() for va, vb in zip(a, b) for xa, xb in zip(va, vb))
        self.assertLess(diff, 1e-8)
        self.assertLess(potB, 0.9 * potA)  # fewer pairs of boxes overlap


class TestColliderInput(unittest.TestCase):

    def test_bad_values(self):
        for name, values, good in (('spinSteps', (-1, -1e-300, NAN, INF), 20.0), ('minSpin', (0, -0.1, 2.0, NAN, INF), 0.02)):
            for v in values:
                with self.subTest(name=name, value=v):
                    with self.assertRaises(ValueError) as cm:
                        SpheroPolyCollider(**{name: v})
                    self.assertIn(name, str(cm.exception))
                    c = SpheroPolyCollider(**{name: good})
                    with self.assertRaises(ValueError):
                        setattr(c, name, v)
                    self.assertEqual(getattr(c, name), good)  # the old value kept
        self.assertEqual(SpheroPolyCollider(spinSteps=0).spinSteps, 0)

    def test_engines_option(self):
        reset()
        O.bodies.append(spheropoly.cube(1.0, 0.1))
        self.assertIsInstance(spheropoly.engines()[1], SpheroPolyCollider)
        self.assertEqual(type(spheropoly.engines(spinSteps=None)[1]).__name__, 'InsertionSortCollider')
        self.assertEqual(spheropoly.engines(spinSteps=7)[1].spinSteps, 7)
        with self.assertRaises(ValueError):
            spheropoly.engines(spinSteps=-3)


if __name__ == '__main__':
    unittest.main()
