"""Every paper shape as a body, with mass properties computed by the library: closed forms,
aspect-ratio factories at constant volume, principal frame, mesh splitting, convex hulls."""
import math
import random
import time
import unittest

from common import O, reset, spheropoly, Vector3, Quaternion, Matrix3
from yade.wrapper import FrictMat, SpheroPoly

PI = math.pi


def capsule(l, R, rho=1.0):
    mc, mh = rho * PI * R * R * l, rho * 2.0 / 3.0 * PI * R**3
    axial = mc * R * R / 2 + 2 * mh * 2 * R * R / 5
    perp = mc * (l * l / 12 + R * R / 4) + 2 * mh * (2 * R * R / 5 + l * l / 4 + 3 * l * R / 8)
    return mc + 2 * mh, axial, perp


def yermisVolume(l, R):
    """Three orthogonal capsules of length l through one centre (valid for l/2 >= R):
    inclusion-exclusion with the Steinmetz bicylinder 16/3 R^3 and tricylinder 8(2-sqrt 2) R^3."""
    return 3 * (PI * R * R * l + 4.0 / 3.0 * PI * R**3) - 3 * 16.0 / 3.0 * R**3 + 8 * (2 - math.sqrt(2)) * R**3


class TestMass(unittest.TestCase):

    def setUp(self):
        reset()
        O.materials.append(FrictMat(density=1.0))

    def assertRel(self, a, b, tol=1e-6):
        self.assertLess(abs(a - b), tol * abs(b), '%r vs %r' % (a, b))

    def test_sphere(self):
        b = spheropoly.sphere(0.7)
        m = 4.0 / 3.0 * PI * 0.7**3
        self.assertRel(b.state.mass, m, 1e-12)
        for k in range(3):
            self.assertRel(b.state.inertia[k], 0.4 * m * 0.49, 1e-12)

    def test_rice_closed_form(self):
        for l, R in ((1.0, 0.1), (0.3, 0.5), (2.0, 0.05)):
            b = spheropoly.rice(length=l, radius=R)
            m, axial, perp = capsule(l, R)
            self.assertRel(b.state.mass, m, 1e-12)
            I = list(b.state.inertia)
            self.assertEqual(sum(1 for x in I if abs(x - axial) < 1e-10 * axial), 1, (I, axial))
            self.assertEqual(sum(1 for x in I if abs(x - perp) < 1e-10 * perp), 2, (I, perp))

    def test_rounded_box_steiner(self):
        a, b_, c, R = 1.0, 0.6, 0.3, 0.1
        body = spheropoly.box((a, b_, c), R)
        V = a * b_ * c + 2 * R * (a * b_ + b_ * c + c * a) + PI * R * R * (a + b_ + c) + 4.0 / 3.0 * PI * R**3
        self.assertRel(body.state.mass, V, 1e-12)
        self.assertTrue(body.state.inertia[0] <= body.state.inertia[1] <= body.state.inertia[2])

    def test_limits(self):
        # R -> 0: the polytope's own mass and inertia (cube: m a^2 / 6).
        c = spheropoly.cube(edge=2.0, radius=1e-9)
        self.assertRel(c.state.mass, 8.0, 1e-7)
        self.assertRel(c.state.inertia[0], 8.0 * 4 / 6, 1e-7)

    def test_yermis_against_inclusion_exclusion(self):
        for alpha in (0.2, 0.3, 0.45):
            R = 0.1
            l = 2 * R * (1 - alpha) / alpha
            b = spheropoly.yermis(length=l, radius=R)
            self.assertRel(b.state.mass, yermisVolume(l, R), 1e-6)
            I = b.state.inertia
            self.assertRel(I[0], I[2], 1e-6)  # cubic symmetry: isotropic inertia

    def test_aspect_factories_keep_volume(self):
        for alpha in (0.15, 0.27, 0.4, 0.6):
            y = spheropoly.yermisFromAspect(alpha, volume=0.3)
            self.assertRel(y.state.mass, 0.3, 2e-6)
            L = (y.shape.vertices[1] - y.shape.vertices[2]).norm()  # tip to tip of one arm pair
            self.assertAlmostEqual(spheropoly.aspectRatio(L, y.shape.radius), alpha, 12)
            r = spheropoly.riceFromAspect(alpha, volume=0.3)
            self.assertRel(r.state.mass, 0.3, 1e-12)
            L = (r.shape.vertices[1] - r.shape.vertices[0]).norm()
            self.assertAlmostEqual(spheropoly.aspectRatio(L, r.shape.radius), alpha, 12)

    def test_principal_frame_and_invariance(self):
        rnd = random.Random(5)
        pts = [Vector3(rnd.uniform(-1, 1), rnd.uniform(-1, 0.5), rnd.uniform(-0.3, 1)) for _ in range(12)]
        b1 = spheropoly.convexHull(pts, 0.1)
        q = Quaternion(Vector3(1, 2, 3).normalized(), 0.8)
        b2 = spheropoly.convexHull([q * p + Vector3(5, -2, 1) for p in pts], 0.1)
        self.assertRel(b1.state.mass, b2.state.mass, 1e-12)
        for k in range(3):
            self.assertRel(b1.state.inertia[k], b2.state.inertia[k], 1e-10)
        mp = b1.shape.massProperties()
        self.assertLess(mp['centroid'].norm(), 1e-12)  # stored about the centroid
        I = mp['inertia']
        off = max(abs(I[i, j]) for i in range(3) for j in range(3) if i != j)
        self.assertLess(off, 1e-12 * max(b1.state.inertia))  # and on the principal axes

    def test_convex_hull_merges_coplanar_faces(self):
        corners = [Vector3(x, y, z) for x in (0, 1) for y in (0, 2) for z in (0, 3)]
        b = spheropoly.convexHull(corners + [Vector3(0.5, 1, 1.5)], 0.1)  # an interior point is dropped
        self.assertEqual(len(b.shape.faces), 6)
        self.assertTrue(all(len(f) == 4 for f in b.shape.faces))
        self.assertEqual(len(b.shape.vertices), 8)
        V = 6 + 2 * 0.1 * (2 + 6 + 3) + PI * 0.01 * 6 + 4.0 / 3.0 * PI * 0.001
        self.assertRel(b.state.mass, V, 1e-12)

    def test_polyhedron_splits_nonconvex_faces(self):
        # An L-shaped prism given with its two L-shaped (non-convex) caps as single faces.
        L = [(0, 0, 0), (2, 0, 0), (2, 1, 0), (1, 1, 0), (1, 2, 0), (0, 2, 0)]
        v = [Vector3(*p) for p in L] + [Vector3(p[0], p[1], 1) for p in L]
        faces = [[5, 4, 3, 2, 1, 0], [6, 7, 8, 9, 10, 11]] + [[k, (k + 1) % 6, (k + 1) % 6 + 6, k + 6] for k in range(6)]
        b = spheropoly.polyhedron(v, faces, 1e-6)
        self.assertRel(b.state.mass, 3.0, 1e-4)
        self.assertGreater(len(b.shape.faces), 8)
        with self.assertRaises(ValueError):
            spheropoly.polyhedron(v, [[0, 1, 99]], 0.1)

    def test_polyline_and_polygon(self):
        p = spheropoly.polyline([(0, 0, 0), (1, 0, 0), (1, 1, 0)], 0.1)
        # Two capsules at a right-angle joint: V = pi R^2 (a+b) + 5/3 pi R^3 - 4/3 R^3 (overlap at the joint)
        R = 0.1
        self.assertRel(p.state.mass, PI * R * R * 2 + 5.0 / 3.0 * PI * R**3 - 4.0 / 3.0 * R**3, 1e-6)
        g = spheropoly.polygon([(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)], 0.1)
        V = 1 * 0.2 + PI * 0.01 / 2 * 4 + 4.0 / 3.0 * PI * 0.001
        self.assertRel(g.state.mass, V, 1e-12)

    def test_shared_shapes_and_timing(self):
        a = spheropoly.tetra(edge=1.0, radius=0.1)
        b = spheropoly.tetra(edge=1.0, radius=0.1, center=(3, 0, 0))
        self.assertEqual(repr(a.shape), repr(b.shape))  # one C++ object (the repr shows its address)
        # Timing of each factory (reported, not asserted: speed is measured in benchmarks).
        rnd = random.Random(1)
        sphere = [Vector3(rnd.gauss(0, 1), rnd.gauss(0, 1), rnd.gauss(0, 1)).normalized() for _ in range(160)]
        times = {}
        for name, fn in (('sphere', lambda: spheropoly.sphere(0.3 + rnd.random())), ('rice', lambda: spheropoly.rice(1 + rnd.random(), 0.1)),
                         ('tetra', lambda: spheropoly.tetra(1 + rnd.random(), 0.1)), ('cube', lambda: spheropoly.cube(1 + rnd.random(), 0.1)),
                         ('yermis', lambda: spheropoly.yermis(1 + rnd.random(), 0.15)),
                         ('convexHull-160pts', lambda: spheropoly.convexHull(sphere, 0.05 + 0.01 * rnd.random()))):
            t0 = time.time()
            body = fn()
            times[name] = time.time() - t0
        faces = len(body.shape.faces)
        self.assertGreater(faces, 250)
        print('\n  factory times [s]: ' + ', '.join('%s %.4f' % kv for kv in times.items()) + ' (hull: %d faces)' % faces)


if __name__ == '__main__':
    unittest.main()
