"""The dilated-surface meshes of spheropoly.surface (numpy only): area against the exact area of
rounded convex cores within the stated bound, orientation, normals, bad arguments.

Runs inside YADE (tests/python/run.py) and with plain Python: ``python3 tests/python/test_surface.py``."""
import math
import os
import sys
import unittest

import numpy as np

# The tree's module, imported by file (it needs no YADE).
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', 'py', 'spheropoly'))
import surface  # noqa: E402

TETRA = ([(1, 1, 1), (1, -1, -1), (-1, 1, -1), (-1, -1, 1)], [(0, 1, 2), (0, 3, 1), (0, 2, 3), (1, 3, 2)])


def relDeficit(V, E, F, R, n):
    P, N, T = surface.dilatedSurface(V, E, F, R, n)
    exact = surface.roundedArea(V, E, F, R)
    return (exact - surface.meshArea(P, T)) / exact, surface.areaErrorBound(V, E, F, R, n) / exact


class TestArea(unittest.TestCase):

    def test_cube_exact_area(self):
        V, F = surface.cube(2.0)
        R = 0.3
        self.assertAlmostEqual(surface.roundedArea(V, (), F, R), 6 * 4 + 6 * math.pi * 2 * R + 4 * math.pi * R * R, places=12)

    def test_within_bound(self):
        cases = dict(cube=surface.cube(1.0) + (0.1, ), cubeFat=surface.cube(1.0) + (1.0, ), tetra=TETRA + (0.2, ))
        for name, (V, F, R) in cases.items():
            for n in (8, 12, 16, 32, 64):
                err, bound = relDeficit(V, (), F, R, n)
                self.assertGreaterEqual(err, -1e-12, '%s at %d: the mesh is inscribed' % (name, n))
                self.assertLessEqual(err, bound, '%s at %d segments' % (name, n))
        for V, E in (([(0, 0, 0)], ()), ([(0, 0, 0), (1, 0, 0)], [(0, 1)])):
            for n in (8, 16, 64):
                err, bound = relDeficit(V, E, (), 0.5, n)
                self.assertTrue(0 <= err <= bound, (V, n, err, bound))

    def test_stated_cube_figures(self):
        """The module docstring's figures: cube a = 1, R = 0.1."""
        V, F = surface.cube(1.0)
        for n, stated in ((12, 0.0031), (16, 0.0017), (32, 0.00043)):
            err, _ = relDeficit(V, (), F, 0.1, n)
            self.assertAlmostEqual(err, stated, delta=0.05 * stated)

    def test_second_order(self):
        V, F = surface.cube(1.0)
        e16, _ = relDeficit(V, (), F, 0.1, 16)
        e32, _ = relDeficit(V, (), F, 0.1, 32)
        self.assertAlmostEqual(e16 / e32, 4.0, delta=0.3)

    def test_flat_polygon(self):
        V = [(-1, -1, 0), (1, -1, 0), (1, 1, 0), (-1, 1, 0)]
        err, bound = relDeficit(V, (), [(0, 1, 2, 3)], 0.1, 16)
        self.assertTrue(0 <= err <= bound)

    def test_nonconvex_refused(self):
        with self.assertRaises(ValueError):
            surface.roundedArea([(0, 0, 0), (1, 0, 0), (1, 1, 0)], [(0, 1), (1, 2)], (), 0.1)


class TestMesh(unittest.TestCase):

    def test_orientation_and_normals(self):
        V, F = surface.cube(1.0)
        P, N, T = surface.dilatedSurface(V, (), F, 0.2, 12)
        np.testing.assert_allclose(np.linalg.norm(N, axis=1), 1, atol=1e-12)
        g = np.cross(P[T[:, 1]] - P[T[:, 0]], P[T[:, 2]] - P[T[:, 0]])
        self.assertTrue(np.all(np.einsum('ij,ij->i', g, P[T].mean(axis=1)) > 0), 'triangles face outwards')
        # every point is on the exact surface: at distance R from the cube
        d = np.linalg.norm(np.maximum(np.abs(P) - 0.5, 0), axis=1)
        np.testing.assert_allclose(d, 0.2, atol=1e-12)

    def test_convex_mesh_is_closed(self):
        """Every edge of the mesh of a convex core is shared by exactly two triangles, in opposite
        directions (a closed, consistently oriented surface: Euler characteristic 2)."""
        for V, F in (surface.cube(1.0), TETRA):
            for n in (8, 13, 32):
                P, N, T = surface.dilatedSurface(V, (), F, 0.15, n)
                directed = {}
                for t in T:
                    for a, b in ((t[0], t[1]), (t[1], t[2]), (t[2], t[0])):
                        directed[(a, b)] = directed.get((a, b), 0) + 1
                self.assertTrue(all(c == 1 and directed.get((b, a)) == 1 for (a, b), c in directed.items()), n)
                self.assertEqual(len(P) - len(directed) // 2 + len(T), 2)

    def test_yermis_pieces(self):
        """A yermis: six whole cylinders and six end hemispheres; the centre's cone is empty."""
        yv = [(0, 0, 0)] + [tuple(x) for x in np.vstack([np.eye(3), -np.eye(3)])]
        P, N, T = surface.dilatedSurface(yv, [(0, i) for i in range(1, 7)], (), 0.2, 12)
        cylinders, spheres = 6 * 2 * math.pi * 0.2, 6 * 2 * math.pi * 0.2**2
        delta = 2 * math.pi / 12
        deficit = cylinders + spheres - surface.meshArea(P, T)
        self.assertTrue(0 <= deficit <= delta**2 * (cylinders / 24 + spheres / 4), deficit)

    def test_sharp(self):
        V, F = surface.cube(1.0)
        P, N, T = surface.dilatedSurface(V, (), F, 0.0)
        self.assertEqual(len(T), 12)
        self.assertAlmostEqual(surface.meshArea(P, T), 6.0, places=12)

    def test_bad_arguments(self):
        V, F = surface.cube(1.0)
        for kw in (dict(radius=-1), dict(radius=float('nan')), dict(segments=2), dict(segments=4.5)):
            with self.assertRaises(ValueError):
                surface.dilatedSurface(V, (), F, **dict(dict(radius=0.1), **kw))
        with self.assertRaises(ValueError):
            surface.dilatedSurface(V, (), [(0, 1, 99)], 0.1)
        with self.assertRaises(ValueError):
            surface.dilatedSurface([], (), (), 0.1)


if __name__ == '__main__':
    unittest.main()
