"""Periodic cells (shift2, bounds across the boundary) and 1 against 2 OpenMP threads."""
import os
import subprocess
import unittest

from common import O, reset, tmpfile, spheropoly, Vector3, Quaternion
from yade.wrapper import FrictMat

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


def runPile(threads, steps):
    out = tmpfile('.txt')
    subprocess.run([YADE, '-j%d' % threads, '-n', '-x', os.path.join(HERE, 'scenes', 'pile.py'), out, str(steps)], check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    with open(out) as f:
        return [[float(x) for x in line.split()] for line in f]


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


if __name__ == '__main__':
    unittest.main()
