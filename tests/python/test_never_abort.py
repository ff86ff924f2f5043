"""Never abort, never accept silently (issue 23, item 1): no functor throws inside YADE's parallel
loops (an exception leaving an OpenMP loop aborts the process). For each state that used to throw
there -- a SpheroPoly made with SpheroPoly() and no keywords, a Facet of zero area, a Wall in a
sheared periodic cell -- spheropoly.engines() and the first step refuse it serially with a
ValueError naming the body and the rule, leaving the scene as it was; under an engine list without
those checks (YADE's own collider and loop) the functors skip it, count it, and the other bodies
move exactly as in a run without the bad body."""
import unittest

from common import O, reset, spheropoly, Vector3, Matrix3
from yade import utils
from yade.wrapper import (Body, Facet, FrictMat, SpheroPoly, ForceResetter, InsertionSortCollider, InteractionLoop, NewtonIntegrator, Bo1_SpheroPoly_Aabb,
                          Bo1_Facet_Aabb, Bo1_Wall_PeriodicAabb, Ig2_SpheroPoly_SpheroPoly_SpheroPolyGeom, Ig2_Facet_SpheroPoly_SpheroPolyGeom,
                          Ig2_Wall_SpheroPoly_SpheroPolyGeom, Ip2_FrictMat_FrictMat_SpheroPolyPhys, Law2_SpheroPolyGeom_SpheroPolyPhys_CundallStrack,
                          SpheroPolyInteractionLoop)

STEPS = 3000  # 0.6 s at O.dt = 2e-4: the cubes land (or meet) and bounce


def shapeless(pos):
    """A dynamic body holding SpheroPoly() made with no keywords (no geometry)."""
    b = Body()
    b.shape = SpheroPoly()
    b.state.pos = pos
    b.state.mass = 1.0
    b.state.inertia = Vector3(1, 1, 1)
    b.mat = O.materials[0]
    return b


def flatFacet():
    """A fixed Facet of zero area (three collinear points), lying across the cube's landing place.
    (Made by hand: utils.facet places a facet at its inscribed circle's centre, which such a
    facet has not.)"""
    b = Body()
    b.shape = Facet(vertices=[Vector3(-0.6, 0, 0), Vector3(0, 0, 0), Vector3(0.6, 0, 0)])
    b.state.pos = Vector3(0, 0, 0)
    b.dynamic = False
    b.mat = O.materials[0]
    return b


def facetFloor():
    return [utils.facet([(-2, -2, 0), (2, -2, 0), (2, 2, 0)], fixed=True), utils.facet([(-2, -2, 0), (2, 2, 0), (-2, 2, 0)], fixed=True)]


def plainEngines(bo1s, ig2s, gravity=(0, 0, -9.81)):
    """YADE's own collider and loop with the plugin's functors: no serial check of the bodies."""
    return [
        ForceResetter(),
        InsertionSortCollider(bo1s, verletDist=0.01),
        InteractionLoop(ig2s, [Ip2_FrictMat_FrictMat_SpheroPolyPhys(kn=1e5, en=0.5)], [Law2_SpheroPolyGeom_SpheroPolyPhys_CundallStrack()]),
        NewtonIntegrator(gravity=gravity, exactAsphericalRot=True),
    ]


def trajectory(ids, steps=STEPS, every=50):
    out = []
    for k in range(steps):
        O.step()
        if k % every == 0:
            out.append([tuple(O.bodies[i].state.pos) + tuple(O.bodies[i].state.angVel) for i in ids])
    return out


class Base(unittest.TestCase):

    def setUp(self):
        reset()
        O.materials.append(FrictMat(density=1000, frictionAngle=0.4))

    def refused(self, fn, *words):
        """fn() raises ValueError naming every word; the scene is as before."""
        before = (O.iter, len(O.bodies), [tuple(b.state.pos) for b in O.bodies])
        with self.assertRaises(ValueError) as cm:
            fn()
        msg = str(cm.exception)
        for w in words:
            self.assertIn(w, msg)
        self.assertEqual(before, (O.iter, len(O.bodies), [tuple(b.state.pos) for b in O.bodies]))
        return msg

    def skippedRun(self, scene, engines, ids):
        """Run the scene without the bad body and with it (scene(bad)), under engines() = (the
        engine list, the functor that must skip the bad body): the functor counts only with it, and
        bodies `ids` move the same in both. Leaves the run with the bad body in O."""
        runs = {}
        for bad in (False, True):
            reset()
            O.materials.append(FrictMat(density=1000, frictionAngle=0.4))
            scene(bad)
            O.engines, functor = engines()
            O.dt = 2e-4
            runs[bad] = trajectory(ids)
            self.assertEqual(functor.skipped > 0, bad)
        self.assertSameTrajectory(runs[True], runs[False])

    def assertSameTrajectory(self, a, b):
        self.assertEqual(len(a), len(b))
        for k, (x, y) in enumerate(zip(a, b)):
            for u, v in zip(x, y):
                for p, q in zip(u, v):
                    self.assertAlmostEqual(p, q, delta=1e-12 * (1 + abs(q)), msg='sample %d' % k)


class TestShapeWithoutGeometry(Base):

    def scene(self, bad):
        O.bodies.append(spheropoly.polygon([(-2, -2, 0), (2, -2, 0), (2, 2, 0), (-2, 2, 0)], 0.05, fixed=True))
        O.bodies.append(spheropoly.cube(edge=0.5, radius=0.05, center=(0, 0, 0.6)))
        if bad:
            return O.bodies.append(shapeless((0, 0, 0.3)))  # where the cube lands

    def test_engines_refuses(self):
        bad = self.scene(True)
        self.refused(spheropoly.engines, 'body %d' % bad, 'no geometry', 'SpheroPoly()')

    def test_first_step_refuses(self):
        for spinSteps in (50, None):  # SpheroPolyCollider checks; under YADE's collider the loop does
            with self.subTest(spinSteps=spinSteps):
                reset()
                O.materials.append(FrictMat(density=1000, frictionAngle=0.4))
                self.scene(False)
                O.engines = spheropoly.engines(kn=1e5, en=0.5, spinSteps=spinSteps)
                O.dt = spheropoly.timeStep()
                O.step()
                bad = O.bodies.append(shapeless((0, 0, 0.3)))
                self.refused(O.step, 'body %d' % bad, 'no geometry')
                O.bodies.erase(bad)
                O.step()  # the run goes on once the body is gone

    def test_skipped_inside_the_loop(self):

        def engines():
            bo1 = Bo1_SpheroPoly_Aabb()
            return plainEngines([bo1], [Ig2_SpheroPoly_SpheroPoly_SpheroPolyGeom()]), bo1

        self.skippedRun(self.scene, engines, [0, 1])
        self.assertLess(O.bodies[1].state.pos[2], 0.6 - 0.01)  # the cube fell...
        self.assertGreater(O.bodies[1].state.pos[2], 0.0)  # ...onto the plate, through the bad body

    def test_shape_replaced_during_the_run(self):
        """A body's shape replaced by SpheroPoly() mid-run: the Ig2 of its existing contact skips
        the pair (counted), and the step after, the loop refuses the body."""
        self.scene(False)
        O.bodies[1].state.pos = Vector3(0, 0, 0.3499)  # just on the plate
        O.engines = spheropoly.engines(kn=1e5, en=0.5)
        O.dt = spheropoly.timeStep()
        for _ in range(5):
            O.step()
        self.assertTrue(O.interactions.has(0, 1) and O.interactions[0, 1].isReal)
        O.bodies[1].shape = SpheroPoly()
        ig2 = O.engines[2].geomDispatcher.functors[0]
        try:
            O.step()  # the collider need not run: the loop's Ig2 meets the shape and skips the pair
            self.assertGreater(ig2.skipped, 0)
        except ValueError as e:  # (or the collider did run, and refused it)
            self.assertIn('body 1', str(e))
        self.refused(O.step, 'body 1', 'no geometry')


class TestZeroAreaFacet(Base):

    def scene(self, bad):
        # One facet under the whole cube: each body's force comes from one interaction, so that
        # the runs with and without the bad facet sum it alike, to the last bit, on any thread.
        O.bodies.append(utils.facet([(-3, -2, 0), (3, -2, 0), (0, 4, 0)], fixed=True))
        O.bodies.append(spheropoly.cube(edge=0.5, radius=0.05, center=(0.1, 0.05, 0.4)))
        if bad:
            return O.bodies.append(flatFacet())

    def test_engines_refuses(self):
        bad = self.scene(True)
        self.refused(spheropoly.engines, 'body %d' % bad, 'Facet', 'zero area')

    def test_first_step_refuses(self):
        self.scene(False)
        O.engines = spheropoly.engines(kn=1e5, en=0.5)
        O.dt = spheropoly.timeStep()
        O.step()
        bad = O.bodies.append(flatFacet())
        self.refused(O.step, 'body %d' % bad, 'zero area')

    def test_skipped_inside_the_loop(self):

        def engines():
            ig2 = Ig2_Facet_SpheroPoly_SpheroPolyGeom()
            return plainEngines([Bo1_SpheroPoly_Aabb(), Bo1_Facet_Aabb()], [ig2]), ig2

        self.skippedRun(self.scene, engines, [1])
        self.assertGreater(O.bodies[1].state.pos[2], 0.0)  # on the floor
        self.assertLess(O.bodies[1].state.pos[2], 0.4 - 0.01)


class TestWallInShearedCell(Base):
    SHEARED = Matrix3(4, 1, 0, 0, 4, 0, 0, 0, 4)

    def scene(self, wall, sheared=True):
        O.periodic = True
        O.cell.hSize = self.SHEARED if sheared else Matrix3(4, 0, 0, 0, 4, 0, 0, 0, 4)
        for x, v in ((1.0, 1.0), (2.5, -1.0)):  # two cubes meeting head on
            b = O.bodies.append(spheropoly.cube(edge=0.5, radius=0.05, center=(x, 2, 2)))
            O.bodies[b].state.vel = Vector3(v, 0.1 * v, 0)
        if wall:
            return O.bodies.append(utils.wall(0.5, axis=2))

    def test_engines_refuses(self):
        bad = self.scene(True)
        self.refused(lambda: spheropoly.engines(gravity=(0, 0, 0)), 'body %d' % bad, 'Wall', 'sheared')

    def test_first_step_refuses(self):
        bad = self.scene(True, sheared=False)
        O.engines = spheropoly.engines(gravity=(0, 0, 0), kn=1e5)
        O.labeledEngine('collider').allowBiggerThanPeriod = True  # the wall's bound spans the periods
        O.dt = spheropoly.timeStep()
        O.step()
        O.cell.hSize = self.SHEARED
        self.refused(O.step, 'body %d' % bad, 'sheared')

    def test_skipped_inside_the_loop(self):

        def engines():
            bo1 = Bo1_Wall_PeriodicAabb()
            return plainEngines([Bo1_SpheroPoly_Aabb(), bo1],
                                [Ig2_SpheroPoly_SpheroPoly_SpheroPolyGeom(), Ig2_Wall_SpheroPoly_SpheroPolyGeom()], gravity=(0, 0, 0)), bo1

        self.skippedRun(self.scene, engines, [0, 1])
        self.assertLess(O.bodies[0].state.vel[0], 0.0)  # the cubes met and rebounded


class TestCheckBodies(Base):

    def test_names_the_first_and_counts_the_others(self):
        O.bodies.append(spheropoly.cube(edge=0.5, radius=0.05))
        a = O.bodies.append(shapeless((3, 0, 0)))
        O.bodies.append(shapeless((6, 0, 0)))
        msg = self.refused(lambda: SpheroPolyInteractionLoop.checkBodies('here'), 'here: body %d' % a, 'and 1 other')
        self.assertNotIn('bodies)', msg)

    def test_valid_scene_passes(self):
        O.bodies.append(spheropoly.cube(edge=0.5, radius=0.05))
        O.bodies.append(utils.sphere((3, 0, 0), 0.2))
        for f in facetFloor():
            O.bodies.append(f)
        SpheroPolyInteractionLoop.checkBodies('here')


if __name__ == '__main__':
    unittest.main()
