"""YADE's own boundaries and spheres against spheropolytopes, springs that follow a contact across
feature pairs, the deep-overlap report, and the paper's contact set in the engine loop."""
import math
import unittest

from common import O, reset, spheropoly, utils, Vector3, Quaternion, plate, faceDown
from yade import geom
from yade.wrapper import FrictMat

G = 10.0


def restOn(boundary, body, kn=1e4, duration=1.0, contactSet='unique'):
    """Make the boundary and the body (callables, so that they take this scene's material) and let
    the body settle on the boundary under gravity."""
    reset()
    O.materials.append(FrictMat(density=1.0, frictionAngle=0.5))
    O.bodies.append(boundary())
    O.bodies.append(body())
    O.engines = spheropoly.engines(gravity=(0, 0, -G), kn=kn, en=0.05, damping=0.3, contactSet=contactSet)
    O.dt = spheropoly.timeStep(safety=0.1)
    O.run(int(duration / O.dt), True)


class TestBoundaries(unittest.TestCase):

    def checkRest(self, n, boundaryId=0, bodyId=1):
        b = O.bodies[bodyId]
        i = O.interactions[boundaryId, bodyId]
        self.assertEqual(i.geom.nContacts, n)
        w = b.state.mass * G
        self.assertAlmostEqual(O.forces.f(bodyId)[2] / w, 1.0, delta=1e-4)  # contact forces carry the weight (gravity is not in O.forces)
        self.assertAlmostEqual(abs(i.phys.normalForce[2]) / w, 1.0, delta=1e-4)
        for d in i.geom.depths:
            self.assertAlmostEqual(d / (w / (n * 1e4)), 1.0, delta=0.02)

    def test_cube_on_yade_wall(self):

        def cube():
            c = spheropoly.cube(edge=0.8, radius=0.1, center=(0.3, 0.2, 0.6))
            c.state.ori = faceDown(c)
            return c

        restOn(lambda: utils.wall(0.0, axis=2, sense=1), cube)
        self.checkRest(4)
        self.assertAlmostEqual(O.bodies[1].state.pos[2], 0.5, delta=1e-3)  # core half-edge 0.4 + radius 0.1

    def test_tetra_on_yade_facets(self):
        # A facet box's floor (two triangles); the tetra rests away from their shared diagonal
        # (across a seam each facet would count a vertex near it: see doc/contact-model.md).
        reset()
        O.materials.append(FrictMat(density=1.0, frictionAngle=0.5))
        t = spheropoly.tetra(edge=1.0, radius=0.1, center=(1.5, -1.0, 0.6))
        t.state.ori = faceDown(t)
        facets = geom.facetBox((0, 0, 1), (3, 3, 1), wallMask=16)  # the floor only (z = 0)
        ids = O.bodies.append(facets)
        tid = O.bodies.append(t)
        O.engines = spheropoly.engines(gravity=(0, 0, -G), kn=1e4, en=0.05, damping=0.3)
        O.dt = spheropoly.timeStep(safety=0.1)
        O.run(int(1.0 / O.dt), True)
        total = sum(O.interactions[f, tid].geom.nContacts for f in ids if O.interactions.has(f, tid) and O.interactions[f, tid].isReal)
        self.assertEqual(total, 3)
        fz = sum(O.interactions[f, tid].phys.normalForce[2] for f in ids if O.interactions.has(f, tid) and O.interactions[f, tid].isReal)
        self.assertAlmostEqual(abs(fz) / (t.state.mass * G), 1.0, delta=1e-4)

    def test_yade_sphere_on_spheropoly_plate(self):
        restOn(lambda: plate(size=4, radius=0.05), lambda: utils.sphere((0.1, 0.2, 0.5), 0.3))
        self.checkRest(1)

    def test_paper_set_in_the_engine_loop(self):
        # The published sum counts a cube resting on a face by its 4 vertex-face terms too, but a
        # vertex over the face's edge region is counted by several terms: both sets carry the weight.
        def cube():
            c = spheropoly.cube(edge=0.8, radius=0.1, center=(0, 0, 0.6))
            c.state.ori = faceDown(c)
            return c

        for cs in ('paper', 'unique'):
            restOn(lambda: plate(size=10, radius=0.05), cube, contactSet=cs)
            c = O.bodies[1]
            i = O.interactions[0, 1]
            self.assertAlmostEqual(i.phys.normalForce[2] / (c.state.mass * G), 1.0, delta=1e-4)
            self.assertEqual(i.geom.nContacts, 4)


class TestSpringFollowsContact(unittest.TestCase):
    """A sphere dragged with friction over a cube's convex edge, from the top face onto the side:
    the contact's key changes (face, edge, face) and the spring is carried over, never reset."""

    def test_spring_carried_across_edge(self):
        reset(1e-5)
        O.materials.append(FrictMat(density=1.0, frictionAngle=math.atan(10.0)))  # sticking friction
        cube = spheropoly.cube(edge=1.0, radius=0.05, center=(0, 0, 0), fixed=True)
        probe = spheropoly.sphere(0.1, center=(0.45, 0, 0.5 + 0.15 - 2e-3), fixed=True)  # kinematic: moved by its velocity
        O.bodies.append([cube, probe])
        O.engines = spheropoly.engines(gravity=(0, 0, 0), kn=1e4, ks=5e3, verletDist=0.01)
        # Move along x slowly while keeping the overlap: tangential displacement builds up in the spring.
        keys, xis = [], []
        probe.state.vel = Vector3(2.0, 0, 0)  # from x = 0.45 over the edge at 0.5, until it loses contact
        for k in range(4000):
            O.step()
            if O.interactions.has(0, 1) and O.interactions[0, 1].isReal:
                i = O.interactions[0, 1]
                if i.geom.nContacts == 1:
                    keys.append(tuple(i.geom.keys[0]))
                    xis.append(i.phys.springs[0].norm())
        kinds = [k[0] >> 29 for k in keys]  # feature type on the cube: 2 face, 1 edge
        self.assertIn(2, kinds)
        self.assertIn(1, kinds)
        # Where the key changes, the spring length does not collapse (it would restart from 0).
        changes = [j for j in range(1, len(keys)) if keys[j] != keys[j - 1]]
        self.assertGreater(len(changes), 0)
        for j in changes:
            self.assertGreater(xis[j], 0.5 * xis[j - 1], (j, keys[j - 1], keys[j], xis[j - 1], xis[j]))


class TestDeepOverlap(unittest.TestCase):

    def test_counter_and_geom_flag(self):
        reset(1e-3)  # far too large: the sphere sinks through its spheroradius in one step
        O.materials.append(FrictMat(density=1.0, frictionAngle=0.5))
        O.bodies.append(plate(size=4, radius=0.05))
        ball = spheropoly.sphere(0.1, center=(0, 0, 0.16))
        ball.state.vel = Vector3(0, 0, -200)
        O.bodies.append(ball)
        O.engines = spheropoly.engines(gravity=(0, 0, 0), kn=1e2)
        ig2 = O.engines[2].geomDispatcher.functors[0]
        ig2.warnDeep = False
        ig2.resetDeepOverlaps()
        O.run(3, True)
        self.assertGreater(ig2.deepOverlaps, 0)


if __name__ == '__main__':
    unittest.main()


class TestStaleSprings(unittest.TestCase):
    """resetSprings: Cundall resets the spring of a contact that separates; the authors' code keeps
    it per feature pair and reuses it, stale, when the pair touches again."""

    def springsAfterLiftOff(self, reset_):
        reset(1e-4)
        O.materials.append(FrictMat(density=1.0, frictionAngle=math.atan(10.0)))
        O.bodies.append(plate(size=6, radius=0.05))
        c = spheropoly.cube(edge=0.8, radius=0.05, center=(0, 0, 0.5 - 1e-3), fixed=True)  # kinematic
        O.bodies.append(c)
        O.engines = spheropoly.engines(gravity=(0, 0, 0), kn=1e4, verletDist=0.02, resetSprings=reset_)
        c.state.vel = Vector3(0.1, 0, 0)  # drag: all four springs grow
        O.run(20, True)
        c.state.vel = Vector3(0, 0, 0)
        keys0 = [tuple(k) for k in O.interactions[0, 1].geom.keys]
        self.assertEqual(len(keys0), 4)
        q0 = Quaternion(c.state.ori)
        c.state.ori = Quaternion(Vector3(0, 1, 0), 0.01) * q0  # tilt: two vertices lift off
        O.run(5, True)
        self.assertEqual(O.interactions[0, 1].geom.nContacts, 2)
        c.state.ori = q0  # back down: the two touch again
        O.step()
        ph = O.interactions[0, 1].phys
        return [ph.springs[j].norm() for j in range(len(ph.springKeys)) if tuple(ph.springKeys[j]) in keys0]

    def test_reset_and_stale(self):
        cundall = self.springsAfterLiftOff(True)
        paper = self.springsAfterLiftOff(False)
        self.assertEqual(len(cundall), 4)
        self.assertEqual(len(paper), 4)
        # Drag 0.1 m/s x 20 steps x 1e-4 s = 2e-4 of spring. Cundall: the two that separated restart
        # from (almost) nothing; paper: all four keep theirs.
        self.assertEqual(sum(1 for x in cundall if x < 1e-4), 2, cundall)
        self.assertTrue(all(x > 1.5e-4 for x in paper), paper)


class TestShapeSharedAcrossScenes(unittest.TestCase):
    """The factories share one SpheroPoly per geometry across scenes, and YADE caches the bound
    functor in the shape: the Bo1 of a scene that O.reset() destroyed is called again. Its box must
    follow the current scene (here a sheared periodic cell after an aperiodic one), not the
    destroyed scene it was made for."""

    def test_bound_follows_current_scene(self):

        def oneCube(periodic):
            reset()
            O.materials.append(FrictMat(density=1.0, frictionAngle=0))
            if periodic:
                O.periodic = True
                O.cell.hSize = ((6, 2, 0), (0, 6, 0), (0, 0, 6))  # sheared in xy
            O.bodies.append(spheropoly.cube(edge=1.0, radius=0.1, center=(3, 3, 3)))
            # (YADE's collider: the bounding sphere's box, whose width is known in every orientation)
            O.engines = spheropoly.engines(gravity=(0, 0, 0), kn=1e3, verletDist=0, spinSteps=None)
            O.dt = 1e-4
            O.step()
            b = O.bodies[0].bound
            return Vector3(b.max - b.min)

        aperiodic = oneCube(False)
        sheared = oneCube(True)
        r = O.bodies[0].shape.boundingRadius
        self.assertAlmostEqual(aperiodic[2], 2 * r, delta=1e-12)
        # A sheared cell widens the box in the sheared directions (as Bo1_Sphere_Aabb does).
        self.assertGreater(sheared[1] - aperiodic[1], 1e-3 * r, (aperiodic, sheared))
