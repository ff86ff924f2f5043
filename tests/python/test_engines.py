"""spheropoly.engines() covers every pair of the body kinds in the scene, or says which it does not
(issue 23, item 4): YADE's spheres meet each other, walls, facets and boxes, with YADE's damped
linear law when the contacts are damped (en, gammaN), so that a sphere comes to rest on a wall and
on a facet, and two spheres rebound as the closed form of the linear spring-dashpot says; a pair
no functor covers raises ValueError naming it. Every engine it returns, and the law functors,
carry a label (issue 24)."""
import math
import unittest

from common import O, reset, spheropoly, Vector3
from test_friction import clampedRestitution
from yade import utils
from yade.wrapper import FrictMat

G = 9.81
KN = 1e4
R = 0.1


class Base(unittest.TestCase):

    def setUp(self):
        reset()
        O.materials.append(FrictMat(density=1000, frictionAngle=0.5))


class TestSpheresOnBoundaries(Base):

    def rest(self, floor):
        """A YADE sphere dropped from 0.2 above the floor at z = 0 comes to rest on it, pressed in by
        its weight over kn."""
        for b in floor:
            O.bodies.append(b)
        s = O.bodies.append(utils.sphere((0.4, -0.5, R + 0.2), R))  # inside one facet, far from the others' edges
        O.engines = spheropoly.engines(gravity=(0, 0, -G), kn=KN, en=0.5)
        O.dt = spheropoly.timeStep()
        O.run(int(3.0 / O.dt), True)
        b = O.bodies[s]
        self.assertLess(b.state.vel.norm(), 1e-3)
        self.assertAlmostEqual(b.state.pos[2], R - b.state.mass * G / KN, delta=1e-4)
        real = [i for i in O.interactions.all() if i.isReal]
        self.assertEqual([type(i.phys).__name__ for i in real], ['ViscElPhys'])  # YADE's damped law

    def test_on_a_wall(self):
        self.rest([utils.wall(0, axis=2)])

    def test_on_facets(self):
        self.rest([utils.facet([(-1, -1, 0), (1, -1, 0), (1, 1, 0)], fixed=True), utils.facet([(-1, -1, 0), (1, 1, 0), (-1, 1, 0)], fixed=True)])

    def test_on_a_box(self):
        self.rest([utils.box((0, 0, -0.5), (1, 1, 0.5), fixed=True)])


class TestSphereRestitution(Base):

    def restitution(self, en):
        a = O.bodies.append(utils.sphere((0, 0, 0), R))
        b = O.bodies.append(utils.sphere((3 * R, 0, 0), R))
        O.bodies[a].state.vel = Vector3(1, 0, 0)
        O.bodies[b].state.vel = Vector3(-1, 0, 0)
        O.engines = spheropoly.engines(gravity=(0, 0, 0), kn=KN, en=en)
        O.dt = spheropoly.timeStep(0.02)
        O.run(int(0.3 / O.dt), True)
        n = (O.bodies[b].state.pos - O.bodies[a].state.pos).normalized()
        return (O.bodies[b].state.vel - O.bodies[a].state.vel).dot(n) / 2.0

    def test_follows_en(self):
        for en in (0.9, 0.5, 0.2):
            with self.subTest(en=en):
                reset()
                O.materials.append(FrictMat(density=1000, frictionAngle=0.5))
                e = self.restitution(en)
                self.assertAlmostEqual(e / clampedRestitution(en), 1.0, delta=5e-3, msg='measured %.4f' % e)

    def test_undamped_is_elastic(self):
        self.assertAlmostEqual(self.restitution(1.0), 1.0, delta=1e-3)


class TestCoverage(Base):

    def refused(self, words, **kw):
        with self.assertRaises(ValueError) as cm:
            spheropoly.engines(**kw)
        for w in words:
            self.assertIn(w, str(cm.exception))

    def test_box_against_spheropoly(self):
        O.bodies.append(spheropoly.cube(edge=0.5, radius=0.05))
        box = O.bodies.append(utils.box((2, 0, 0), (0.3, 0.3, 0.3)))
        self.refused(['SpheroPoly-Box', 'bodies 0 and %d' % box, 'pass through'])

    def test_spheres_without_their_functors(self):
        O.bodies.append(utils.wall(0, axis=2))
        O.bodies.append(utils.sphere((0, 0, 1), R))
        O.bodies.append(spheropoly.cube(edge=0.5, radius=0.05, center=(2, 0, 1)))
        self.refused(['Sphere-Wall', 'withSpheres=True'], withSpheres=False)
        spheropoly.engines(withSpheres=True)  # covered

    def test_what_is_covered(self):
        for b in (utils.wall(0, axis=2), utils.facet([(-1, -1, 0), (1, -1, 0), (1, 1, 0)], fixed=True), utils.box(
            (0, 0, -1), (1, 1, 0.5), fixed=True), utils.sphere((0, 0, 1), R), utils.sphere((1, 0, 1), R)):
            O.bodies.append(b)
        spheropoly.engines()  # spheres meet everything; static boundaries need no functor between themselves
        cube = O.bodies.append(spheropoly.cube(edge=0.5, radius=0.05, center=(2, 0, 1)))
        self.refused(['SpheroPoly-Box', 'bodies %d and 2' % cube])  # the fixed box would let the cube through


class TestLabels(Base):
    LABELS = ('forceResetter', 'collider', 'interactionLoop', 'balancer', 'newton')

    def test_every_engine_is_labelled(self):
        O.bodies.append(spheropoly.cube(edge=0.5, radius=0.05))
        O.engines = spheropoly.engines()
        self.assertEqual([e.label for e in O.engines], list(self.LABELS))
        for label in self.LABELS:
            self.assertEqual(O.labeledEngine(label).label, label)

    def test_the_functors_by_label(self):
        O.bodies.append(spheropoly.cube(edge=0.5, radius=0.05))
        O.engines = spheropoly.engines()
        loop = O.labeledEngine('interactionLoop')
        self.assertEqual([f.label for f in loop.lawDispatcher.functors], ['spheroPolyLaw', 'sphereLaw', 'sphereDampedLaw'])
        self.assertEqual(loop.physDispatcher.functors[0].label, 'spheroPolyIp2')
        O.labeledEngine('spheroPolyLaw').resetSprings = False  # the law in the loop, reached by its label
        self.assertFalse(loop.lawDispatcher.functors[0].resetSprings)
        O.labeledEngine('spheroPolyIp2').kn = 123.0
        self.assertEqual(loop.physDispatcher.functors[0].kn, 123.0)


if __name__ == '__main__':
    unittest.main()
