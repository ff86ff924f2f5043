"""Foundation: the plugin is native in YADE, a body falls ballistically, save/load is exact, and
invalid shapes raise clear errors without touching the scene."""
import math
import unittest

from common import O, reset, tmpfile, spheropoly, utils, Vector3, Quaternion
from yade.wrapper import (SpheroPoly, Bo1_SpheroPoly_Aabb, ForceResetter, InsertionSortCollider, InteractionLoop, NewtonIntegrator,
                          Ig2_SpheroPoly_SpheroPoly_SpheroPolyGeom, Ip2_FrictMat_FrictMat_SpheroPolyPhys, Law2_SpheroPolyGeom_SpheroPolyPhys_CundallStrack,
                          FrictMat)


def ballisticScene(dt=1e-3):
    reset(dt)
    O.materials.append(FrictMat(density=1000))
    b = spheropoly.tetra(edge=1.0, radius=0.1, center=(0, 0, 10))
    O.bodies.append(b)
    b.state.vel = Vector3(1.0, -0.5, 2.0)
    b.state.angVel = Vector3(0.3, 1.1, -0.7)
    O.engines = [
        ForceResetter(),
        InsertionSortCollider([Bo1_SpheroPoly_Aabb()], verletDist=0.01),
        InteractionLoop([Ig2_SpheroPoly_SpheroPoly_SpheroPolyGeom()], [Ip2_FrictMat_FrictMat_SpheroPolyPhys()],
                        [Law2_SpheroPolyGeom_SpheroPolyPhys_CundallStrack()]),
        NewtonIntegrator(gravity=(0, 0, -9.81), damping=0, exactAsphericalRot=True),
    ]
    return b


class TestFoundation(unittest.TestCase):

    def test_classes_are_native(self):
        # Dispatch by name and Python wrappers exist exactly like built-in YADE classes.
        for name in ('SpheroPoly', 'Bo1_SpheroPoly_Aabb', 'SpheroPolyGeom', 'SpheroPolyPhys', 'Ig2_SpheroPoly_SpheroPoly_SpheroPolyGeom',
                     'Ig2_Sphere_SpheroPoly_SpheroPolyGeom', 'Ig2_Wall_SpheroPoly_SpheroPolyGeom', 'Ig2_Facet_SpheroPoly_SpheroPolyGeom',
                     'Ip2_FrictMat_FrictMat_SpheroPolyPhys', 'Law2_SpheroPolyGeom_SpheroPolyPhys_CundallStrack', 'SpheroPolyCollider', 'SpheroPolyAabb',
                     'SpheroPolyInteractionLoop'):
            import yade.wrapper
            self.assertTrue(hasattr(yade.wrapper, name), name)
        self.assertIn('Spheropolytope', SpheroPoly.__doc__)
        self.assertTrue(spheropoly.rice.__doc__ and spheropoly.engines.__doc__ and spheropoly.__doc__)

    def test_ballistic_fall(self):
        # Leap-frog with constant gravity is exact for x_n = x0 + n dt v0 + g dt^2 n(n+1)/2 (the
        # velocity is staggered by dt/2); and within g t dt / 2 of the continuous parabola.
        dt, n = 1e-3, 500
        b = ballisticScene(dt)
        x0, v0 = Vector3(b.state.pos), Vector3(b.state.vel)
        g = Vector3(0, 0, -9.81)
        O.run(n, True)
        discrete = x0 + v0 * (n * dt) + g * (dt * dt * n * (n + 1) / 2)
        self.assertLess((b.state.pos - discrete).norm(), 1e-9)
        t = n * dt
        parabola = x0 + v0 * t + g * (t * t / 2)
        self.assertLess((b.state.pos - parabola).norm(), 9.81 * t * dt / 2 * 1.01 + 1e-12)
        self.assertEqual(len(O.interactions), 0)
        # Vertices are stored in the principal frame: moments ascending.
        self.assertTrue(b.state.inertia[0] <= b.state.inertia[1] <= b.state.inertia[2])

    def test_free_rotation_conserves_angular_momentum(self):
        dt = 1e-4
        reset(dt)
        O.materials.append(FrictMat(density=1000))
        b = spheropoly.box(extents=(1.0, 0.6, 0.3), radius=0.05, center=(0, 0, 0))
        O.bodies.append(b)
        b.state.angVel = Vector3(0.2, 3.0, 0.1)  # near the unstable intermediate axis
        O.engines = [ForceResetter(), NewtonIntegrator(gravity=(0, 0, 0), damping=0, exactAsphericalRot=True)]

        def L():
            R = b.state.ori.toRotationMatrix()
            I = b.state.inertia
            w = R.transpose() * b.state.angVel
            return R * Vector3(I[0] * w[0], I[1] * w[1], I[2] * w[2])

        L0 = L()
        O.run(20000, True)
        self.assertLess((L() - L0).norm() / L0.norm(), 1e-3)

    def test_save_load_exact(self):
        b = ballisticScene()
        other = spheropoly.tetra(edge=1.0, radius=0.1, center=(5, 0, 10))  # shares b's core
        O.bodies.append(other)
        self.assertTrue(other.shape.sharesCore(b.shape))
        O.run(100, True)
        path = tmpfile('.yade.gz')
        O.save(path)
        state = [(Vector3(x.state.pos), Quaternion(x.state.ori), Vector3(x.state.vel), Vector3(x.state.angVel)) for x in O.bodies]
        shape = (list(b.shape.vertices), list(b.shape.edges), [list(f) for f in b.shape.faces], b.shape.radius)
        O.run(50, True)
        after = [(Vector3(x.state.pos), Quaternion(x.state.ori)) for x in O.bodies]
        O.load(path)
        for x, (p, q, v, w) in zip(O.bodies, state):
            self.assertEqual(x.state.pos, p)
            self.assertEqual(x.state.vel, v)
            self.assertEqual(x.state.angVel, w)
            self.assertEqual(x.state.ori, q)
        s = O.bodies[0].shape
        self.assertEqual((list(s.vertices), list(s.edges), [list(f) for f in s.faces], s.radius), shape)
        self.assertTrue(O.bodies[0].shape.sharesCore(O.bodies[1].shape))  # still shared after loading
        O.run(50, True)
        for x, (p, q) in zip(O.bodies, after):
            self.assertEqual(x.state.pos, p)
            self.assertEqual(x.state.ori, q)


class TestValidation(unittest.TestCase):

    def assertRaisesNamed(self, words, fn, *args, **kw):
        with self.assertRaises(ValueError) as c:
            fn(*args, **kw)
        for w in words:
            self.assertIn(w, str(c.exception))

    def test_invalid_shapes(self):
        sq = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)]
        self.assertRaisesNamed(['out of range'], SpheroPoly, vertices=sq, faces=[[0, 1, 7]], radius=0.1)
        self.assertRaisesNamed(['edge 0', 'out of range'], SpheroPoly, vertices=sq, edges=[(0, 9)], radius=0.1)
        self.assertRaisesNamed(['not planar'], SpheroPoly, vertices=[(0, 0, 0), (1, 0, 0), (1, 1, 0.2), (0, 1, 0)], faces=[[0, 1, 2, 3]], radius=0.1)
        self.assertRaisesNamed(['not convex'], SpheroPoly, vertices=[(0, 0, 0), (2, 0, 0), (1, 0.2, 0), (1, 2, 0)], faces=[[0, 1, 2, 3]], radius=0.1)
        self.assertRaisesNamed(['radius'], SpheroPoly, vertices=sq, radius=0.0)
        self.assertRaisesNamed(['radius'], SpheroPoly, vertices=sq, radius=-1.0)
        self.assertRaisesNamed(['non-finite'], SpheroPoly, vertices=[(0, 0, float('nan'))], radius=0.1)
        self.assertRaisesNamed(['zero length'], SpheroPoly, vertices=[(0, 0, 0), (0, 0, 0)], edges=[(0, 1)], radius=0.1)
        self.assertRaisesNamed(['itself'], SpheroPoly, vertices=[(0, 0, 0), (1, 0, 0)], edges=[(1, 1)], radius=0.1)

    def test_invalid_change_keeps_shape(self):
        s = SpheroPoly(vertices=[(0, 0, 0), (1, 0, 0)], edges=[(0, 1)], radius=0.1)
        with self.assertRaises(ValueError):
            s.radius = -2.0
        self.assertEqual(s.radius, 0.1)
        with self.assertRaises(ValueError):
            s.vertices = [(0, 0, 0), (float('inf'), 0, 0)]
        self.assertEqual(list(s.vertices), [Vector3(0, 0, 0), Vector3(1, 0, 0)])
        with self.assertRaises(ValueError):
            s.edges = [(0, 5)]
        self.assertEqual(len(s.edges), 1)

    def test_factory_errors_leave_scene(self):
        reset()
        n = len(O.bodies)
        with self.assertRaises(ValueError):
            O.bodies.append(spheropoly.rice(length=-1, radius=0.1))
        with self.assertRaises(ValueError):
            O.bodies.append(spheropoly.cube(edge=1, radius=0))
        with self.assertRaises(ValueError):
            O.bodies.append(spheropoly.sphere(0.1, center=(0, float('nan'), 0)))
        with self.assertRaises(TypeError):
            spheropoly.tetra(edge=1, radius=0.1, centre=(0, 0, 0))  # unknown keyword
        self.assertEqual(len(O.bodies), n)


if __name__ == '__main__':
    unittest.main()
