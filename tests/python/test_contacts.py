"""Multi-feature contacts in YADE's engine loop: resting counts and forces, equivalence with YADE's
spheres, restitution, energy and momentum, friction on an incline, save/load with friction history."""
import math
import unittest

from common import O, reset, tmpfile, spheropoly, utils, Vector3, Quaternion, plate, faceDown
from scenes import collisions
from yade.wrapper import (FrictMat, ForceResetter, InsertionSortCollider, InteractionLoop, NewtonIntegrator, Bo1_Sphere_Aabb, Ig2_Sphere_Sphere_ScGeom,
                          Ip2_FrictMat_FrictMat_FrictPhys, Law2_ScGeom_FrictPhys_CundallStrack, SpheroPoly)

G = 10.0


def settle(body, kn=1e4, duration=1.5):
    reset()
    O.materials.append(FrictMat(density=1.0, frictionAngle=0.5))
    O.bodies.append(plate(size=10, radius=0.05))
    O.bodies.append(body)
    O.engines = spheropoly.engines(gravity=(0, 0, -G), kn=kn, en=0.05, damping=0.3)
    O.dt = spheropoly.timeStep(safety=0.1)
    O.run(int(duration / O.dt), True)
    return O.interactions[0, 1]


class TestResting(unittest.TestCase):

    def check(self, body, n):
        kn = 1e4
        i = settle(body, kn)
        self.assertEqual(i.geom.nContacts, n)
        w = body.state.mass * G
        self.assertAlmostEqual(O.forces.f(0)[2] / w, -1.0, delta=1e-4)  # total force on the plate = weight
        self.assertAlmostEqual(i.phys.normalForce[2] / w, 1.0, delta=1e-4)
        for d in i.geom.depths:
            self.assertAlmostEqual(d / (w / (n * kn)), 1.0, delta=0.02)  # overlap = mg / (N kn), each
        self.assertLess(body.state.vel.norm(), 1e-3)

    def test_sphere(self):
        self.check(spheropoly.sphere(0.3, center=(0, 0, 0.4)), 1)

    def test_rice_lying(self):
        self.check(spheropoly.rice(length=1.0, radius=0.15, center=(0, 0, 0.3)), 2)

    def test_tetra_on_face(self):
        b = spheropoly.tetra(edge=1.0, radius=0.1, center=(0, 0, 0.5))
        b.state.ori = faceDown(b)
        self.check(b, 3)

    def test_cube_on_face(self):
        b = spheropoly.cube(edge=0.8, radius=0.1, center=(0, 0, 0.6))
        b.state.ori = faceDown(b)
        self.check(b, 4)


class TestYadeSphereTwin(unittest.TestCase):
    """One-vertex spheropolytopes against YADE spheres under the equivalent YADE law
    (Ig2_Sphere_Sphere_ScGeom without ratcheting correction + Law2_ScGeom_FrictPhys_CundallStrack):
    the same force and shear history, step by step. One difference is by design: YADE rotates the
    shear spring with the contact frame to first order and keeps what that leaves along the new
    normal (second order in the normal's turn per step); ours takes it off, so that the friction
    force is tangential and Coulomb holds exactly. Over these 300 steps that differs by 1.0e-9 of
    the peak force: the histories agree to TWIN (1e-8 of it)."""

    TWIN = 1e-8

    def history(self, spheres, energy=False):
        r = 0.1
        O.reset()
        O.trackEnergy = energy
        O.materials.append(FrictMat(density=1000, young=1e7, poisson=0.3, frictionAngle=0.4))
        if spheres:
            a, b = utils.sphere((0, 0, 0), r), utils.sphere((0.195, 0.03, 0.01), r)
            engines = [
                ForceResetter(),
                InsertionSortCollider([Bo1_Sphere_Aabb()], verletDist=0.01),
                InteractionLoop([Ig2_Sphere_Sphere_ScGeom(avoidGranularRatcheting=False)], [Ip2_FrictMat_FrictMat_FrictPhys()],
                                [Law2_ScGeom_FrictPhys_CundallStrack(sphericalBodies=False)]),
                NewtonIntegrator(gravity=(0, 0, 0), damping=0, exactAsphericalRot=True)
            ]
        else:
            a, b = spheropoly.sphere(r, center=(0, 0, 0)), spheropoly.sphere(r, center=(0.195, 0.03, 0.01))
            engines = None
        O.bodies.append([a, b])
        O.engines = engines if spheres else spheropoly.engines(gravity=(0, 0, 0), verletDist=0.01)
        O.dt = 1e-5
        a.state.vel, a.state.angVel = Vector3(0.5, 0.2, -0.1), Vector3(3, -2, 5)
        b.state.vel, b.state.angVel = Vector3(-0.4, 0.3, 0.2), Vector3(-1, 4, 2)
        out = []
        for k in range(300):
            O.step()
            i = O.interactions[0, 1] if O.interactions.has(0, 1) else None
            real = i is not None and i.isReal
            e = dict(O.energy.items())
            out.append((Vector3(O.forces.f(0)), Vector3(O.forces.t(0)), Vector3(i.phys.shearForce) if real else Vector3.Zero,
                        e.get('elastPotential', 0.0) if real else 0.0, e.get('plastDissip', 0.0)))
        return out

    def test_same_force_and_shear_history(self):
        ys, sp = self.history(True), self.history(False)
        scale = max(f.norm() for f, t, s, _, _ in ys)
        self.assertGreater(scale, 0)
        self.assertGreater(max(s.norm() for f, t, s, _, _ in ys), 0.05 * scale)  # friction was active
        for (f1, t1, s1, _, _), (f2, t2, s2, _, _) in zip(ys, sp):
            self.assertLess((f1 - f2).norm(), self.TWIN * scale)
            self.assertLess((s1 - s2).norm(), self.TWIN * scale)
            self.assertLess((t1 - t2).norm(), self.TWIN * scale * 0.1)

    def test_same_energy_history(self):
        """With O.trackEnergy (the law's energy branch, also on the one-contact fast path): the
        same elastic potential and plastic dissipation at every step, and the same forces."""
        ys, sp = self.history(True, energy=True), self.history(False, energy=True)
        scale = max(e for _, _, _, e, _ in ys)
        self.assertGreater(scale, 0)
        self.assertGreater(ys[-1][4], 0.01 * scale)  # the contact slid (dissipated 3 % of the peak potential)
        self.assertGreater(sum(1 for _, _, _, e, _ in ys if e > 0), 100)  # many steps in contact
        for (f1, _, _, e1, p1), (f2, _, _, e2, p2) in zip(ys, sp):
            self.assertLess(abs(e1 - e2), self.TWIN * scale)
            self.assertLess(abs(p1 - p2), self.TWIN * scale)
            self.assertLess((f1 - f2).norm(), self.TWIN * max(f.norm() for f, _, _, _, _ in ys))


class TestRestitution(unittest.TestCase):

    def test_normal_impact(self):
        for en in (0.9, 0.5, 0.2):
            reset()
            O.materials.append(FrictMat(density=1.0, frictionAngle=0))
            O.bodies.append(plate(size=4, radius=0.05))
            ball = spheropoly.sphere(0.2, center=(0, 0, 0.5))
            O.bodies.append(ball)
            v0 = -1.0
            ball.state.vel = Vector3(0, 0, v0)
            O.engines = spheropoly.engines(gravity=(0, 0, 0), kn=1e4, en=en)
            # The formula assumes the damped force may pull at the end of the contact.
            O.labeledEngine('spheroPolyLaw').allowAttraction = True
            O.dt = 0.01 * math.sqrt(ball.state.mass / 1e4)
            O.run(int(0.6 / abs(v0) / O.dt), True)
            self.assertEqual(len([i for i in O.interactions if i.isReal]), 0)
            self.assertAlmostEqual(ball.state.vel[2] / -v0, en, delta=0.01 * en + 2e-3)


class TestConservation(unittest.TestCase):
    """Elastic frictionless collisions of two tetrahedra at several orientations: momentum exact,
    energy error small and shrinking at second order as dt halves."""

    def collide(self, k, dt):
        a, b = collisions.tetraCube(k, dt)
        O.trackEnergy = True

        def state():
            P = a.state.mass * a.state.vel + b.state.mass * b.state.vel
            L = Vector3.Zero
            Ek = 0
            for x in (a, b):
                R = x.state.ori.toRotationMatrix()
                w = R.transpose() * x.state.angVel
                I = x.state.inertia
                Lb = R * Vector3(I[0] * w[0], I[1] * w[1], I[2] * w[2])
                L += Lb + x.state.pos.cross(x.state.mass * x.state.vel)
                Ek += 0.5 * x.state.mass * x.state.vel.squaredNorm() + 0.5 * (I[0] * w[0]**2 + I[1] * w[1]**2 + I[2] * w[2]**2)
            return P, L, Ek

        P0, L0, E0 = state()
        touched = False
        for _ in range(int(2.0 / dt)):
            O.step()
            touched = touched or any(i.isReal for i in O.interactions)
        P1, L1, E1 = state()
        self.assertTrue(touched)
        self.assertEqual(len([i for i in O.interactions if i.isReal]), 0)  # separated again
        # Momenta relative to |P| and to |P| x 1 m (the bodies' size): rounding level expected.
        return (P1 - P0).norm() / P0.norm(), (L1 - L0).norm() / P0.norm(), abs(E1 - E0) / E0, E0

    def test_energy_and_momentum(self):
        dts = (4e-4, 2e-4, 1e-4, 5e-5)
        for k in range(3):
            errs = []
            for dt in dts:
                dP, dL, dE, E0 = self.collide(k, dt)
                self.assertLess(dP, 1e-10)
                self.assertLess(dL, 1e-8)
                errs.append(dE)
            self.assertLess(errs[0], 1e-3, errs)
            self.assertLess(errs[-1], 1e-5, errs)
            # Convergence order: least-squares slope of log(error) against log(dt). Leap-frog is
            # second order for smooth forces; the contact's start and end fall between steps, so
            # single halvings scatter (measured fitted orders 1.2 to 2.4): require more than 1.
            x = [math.log(dt) for dt in dts]
            y = [math.log(max(e, 1e-300)) for e in errs]
            mx, my = sum(x) / len(x), sum(y) / len(y)
            order = sum((a - mx) * (b - my) for a, b in zip(x, y)) / sum((a - mx)**2 for a in x)
            self.assertGreater(order, 1.0, (order, errs))


class TestIncline(unittest.TestCase):

    def slide(self, theta, mu=0.5):
        reset()
        O.materials.append(FrictMat(density=1.0, frictionAngle=math.atan(mu)))
        p = plate(size=20, radius=0.05)
        q = Quaternion(Vector3(0, 1, 0), theta)
        p.state.ori = q
        O.bodies.append(p)
        b = spheropoly.cube(edge=0.5, radius=0.05, center=(0, 0, 0))
        # Start at the static overlap (4 contacts carrying m g cos(theta)), so that it does not hop.
        d0 = b.state.mass * G * math.cos(theta) / (4 * 1e5)
        b.state.pos = q * Vector3(0, 0, 0.25 + 0.1 - d0)
        b.state.ori = q
        O.bodies.append(b)
        O.engines = spheropoly.engines(gravity=(0, 0, -G), kn=1e5, en=0.3)
        O.dt = spheropoly.timeStep(safety=0.1)
        x0 = Vector3(b.state.pos)
        O.run(int(1.0 / O.dt), True)
        return (b.state.pos - x0).norm()

    def test_sticks_below_and_slides_above(self):
        stick = self.slide(math.atan(0.5) - 0.1)
        slide = self.slide(math.atan(0.5) + 0.1)
        self.assertLess(stick, 1e-3)
        # Sliding: a = g (sin - mu cos) along the slope, over 1 s.
        th = math.atan(0.5) + 0.1
        expected = 0.5 * G * (math.sin(th) - 0.5 * math.cos(th))
        self.assertAlmostEqual(slide / expected, 1.0, delta=0.05)


def slidingTetras():
    """A fresh scene: a plate and four tetrahedra thrown onto it sideways (friction 0.6)."""
    reset()
    O.materials.append(FrictMat(density=1.0, frictionAngle=0.6))
    O.bodies.append(plate(size=10, radius=0.05))
    for k in range(4):
        b = spheropoly.tetra(edge=0.8, radius=0.08, center=(0.9 * k - 1.3, 0.1 * k, 0.6 + 0.5 * k))
        b.state.ori = Quaternion(Vector3(1, k, 1).normalized(), 0.5 * k)
        b.state.vel = Vector3(0.6, 0, 0)
        O.bodies.append(b)


def tumblingCubes():
    """Tetrahedra landing and sliding with friction (slidingTetras), three cubes tumbling onto them."""
    slidingTetras()
    for k in range(3):
        b = spheropoly.cube(edge=0.6, radius=0.06, center=(0.9 * k - 0.8, 0.2, 2.2 + 0.4 * k))
        b.state.ori = Quaternion(Vector3(k, 1, 2).normalized(), 0.3 + k)
        b.state.angVel = Vector3(1, -2, 0.5)
        O.bodies.append(b)


def runTumbling(configure):
    """tumblingCubes under our engines, configure(O.engines) applied, for 1.2 time units; returns
    every body's pose."""
    tumblingCubes()
    O.engines = spheropoly.engines(gravity=(0, 0, -G), kn=1e4, en=0.5)
    configure(O.engines)
    O.dt = spheropoly.timeStep(safety=0.1)
    O.run(int(1.2 / O.dt), True)
    return [(Vector3(b.state.pos), Quaternion(b.state.ori)) for b in O.bodies]


def assertSamePoses(test, poses, others):
    for (p, q), (p2, q2) in zip(poses, others):
        test.assertLess((p - p2).norm(), 1e-9)
        test.assertLess(min(max(abs(q[i] - q2[i]) for i in range(4)), max(abs(q[i] + q2[i]) for i in range(4))), 1e-9)  # q and -q: one rotation


class TestKeptTerms(unittest.TestCase):
    """Ig2.termMargin: each pair evaluates only the feature pairs kept within reach + margin while
    the pose moves less than the margin. Tetrahedra landing and sliding with friction, cubes
    tumbling onto them: the same trajectories as searching every pair at every step (to the
    rounding that the two threads' force partition leaves), with the kept lists mostly replayed."""

    def simulate(self, margin):
        poses = runTumbling(lambda engines: setattr(engines[2].geomDispatcher.functors[0], 'termMargin', margin))
        counts = [(i.geom.termReuses, i.geom.termRefreshes) for i in O.interactions if i.isReal and type(i.geom).__name__ == 'SpheroPolyGeom']
        return poses, counts

    def test_same_trajectories(self):
        full, none = self.simulate(0)
        kept, counts = self.simulate(0.1)
        self.assertEqual(sum(r for r, _ in none), 0)  # margin 0: never replayed
        reuses, refreshes = sum(r for r, _ in counts), sum(f for _, f in counts)
        self.assertGreater(len(counts), 3, counts)
        self.assertGreater(reuses, 5 * refreshes, counts)
        assertSamePoses(self, full, kept)

    def test_small_body_on_large_plate_keeps_its_terms(self):
        """A cube spinning flat (0.5 rad/s, no friction) on a floor plate 40 wide: the Ig2 poses the
        pair in the plate's frame (kernel poseInFirst), so the spin counts with the cube's bounding
        radius and one kept list lasts ~100 steps. In the cube's frame the plate's rim (radius 28)
        moves 0.014 per step against the margin of 0.05: a search every ~4 steps."""
        reset()
        O.materials.append(FrictMat(density=1.0, frictionAngle=0))
        O.bodies.append(spheropoly.polygon([(-20, -20, 0), (20, -20, 0), (20, 20, 0), (-20, 20, 0)], radius=0.25, center=(5, -3, -0.25), fixed=True))
        cube = spheropoly.cube(edge=1, radius=0.25, center=(5, -3, 0.7497))
        O.bodies.append(cube)
        cube.state.angVel = Vector3(0, 0, 0.5)
        O.engines = spheropoly.engines(gravity=(0, 0, -1), kn=1000)
        O.dt = 1e-3
        O.run(600, True)
        i = O.interactions[0, 1]
        self.assertTrue(i.isReal)
        self.assertEqual(i.geom.nContacts, 4)  # resting on its face throughout
        self.assertGreater(i.geom.termReuses, 20 * i.geom.termRefreshes, (i.geom.termReuses, i.geom.termRefreshes))


class TestLawShortcuts(unittest.TestCase):
    """Law2.fastPaths: a pair whose contacts all continue on last step's feature pairs takes a
    shortcut (one contact: a law of its own; several: the springs updated in place, unmatched).
    The scene of TestKeptTerms (tetrahedra sliding with friction, cubes tumbling onto them) gives
    the same trajectories with the shortcuts as through the general matching alone, and both
    shortcuts were taken many times."""

    def simulate(self, fast):
        poses = runTumbling(lambda engines: setattr(engines[2].lawDispatcher.functors[0], 'fastPaths', fast))
        law = O.labeledEngine('spheroPolyLaw')
        return poses, (law.singlePairs, law.inPlacePairs)

    def test_same_trajectories(self):
        general, none = self.simulate(False)
        fast, (single, inPlace) = self.simulate(True)
        self.assertEqual(none, (0, 0))
        self.assertGreater(single, 100)
        self.assertGreater(inPlace, 100)
        assertSamePoses(self, general, fast)


class TestSaveLoadHistory(unittest.TestCase):

    def scene(self):
        slidingTetras()
        O.engines = spheropoly.engines(gravity=(0, 0, -G), kn=1e4, en=0.5)
        O.dt = spheropoly.timeStep(safety=0.1)

    def test_continues_exactly(self):
        self.scene()
        n = int(0.6 / O.dt)  # the tetras have landed and slide with friction by then
        O.run(n, True)
        path = tmpfile('.bin.gz')
        O.save(path)
        O.run(n, True)
        ref = [(Vector3(b.state.pos), Quaternion(b.state.ori)) for b in O.bodies]
        springs = sum(len(i.phys.springs) for i in O.interactions if i.isReal)
        self.assertGreater(springs, 0)
        O.load(path)
        O.run(n, True)
        # With one thread the continuation is bit-exact (stress/run.py checks it in a -j1 process).
        # The test suite runs with 2 OpenMP threads: force sums follow the thread partition of the
        # interactions, which the reload may change, so rounding differs: agreement to 1e-9 m.
        for b, (p, q) in zip(O.bodies, ref):
            self.assertLess((b.state.pos - p).norm(), 1e-9)
            o = b.state.ori  # q and -q are the same rotation
            self.assertLess(min(max(abs(o[i] - q[i]) for i in range(4)), max(abs(o[i] + q[i]) for i in range(4))), 1e-9)


if __name__ == '__main__':
    unittest.main()
