"""Friction and damping on the physical contact: Coulomb's limit on each physical contact at every
step through the poses where the default set's weights turn negative, sliding friction of
edge-on-edge, corner-on-edge and corner-on-face contacts on an incline, restitution with the
default (no-attraction) settings against the closed form, energy books that close with damping
and friction, and a time step that counts k_s and the dashpots."""
import math
import unittest

from common import O, reset, spheropoly, Vector3, Quaternion, plate
from yade.wrapper import FrictMat

G = 10.0


def clampedRestitution(en, contacts=1):
    """Restitution of ``contacts`` identical linear spring-dashpot contacts landing together, each
    with the damping ratio that gives ``en`` to one contact, when the load may not pull (the
    contact ends where k u + gamma u' = 0): the exact solution u = exp(-zeta t) sin(wd t) / wd of
    the damped oscillator (w = 1), its end found by bisection."""
    le = math.log(en)
    zeta = -le / math.sqrt(math.pi**2 + le * le) * math.sqrt(contacts)  # N contacts: N k, N gamma on one mass
    wd = math.sqrt(1 - zeta * zeta)

    def u(t):
        return math.exp(-zeta * t) * math.sin(wd * t) / wd

    def du(t):
        return math.exp(-zeta * t) * (math.cos(wd * t) - zeta / wd * math.sin(wd * t))

    def force(t):
        return u(t) + 2 * zeta * du(t)

    lo, hi = 0.5 * math.pi / wd, math.pi / wd
    if force(lo) < 0:
        lo = 1e-12
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if force(mid) > 0:
            lo = mid
        else:
            hi = mid
    return -du(0.5 * (lo + hi))


class TestCoulombPerContact(unittest.TestCase):
    """A cube driven kinematically over a fixed cube's edge, corner first and face first, bobbing
    up and down (so that the dashpots clamp while it lifts off), with friction: at every step each
    physical contact carries |F_t| <= mu N with N >= 0. Where a pair has one physical contact the
    check is also made from outside the law: the total force on the moving body, split along the
    net elastic force of the pair's terms (from the geometry alone)."""

    mu = 0.6

    def drive(self, ori, start, vel, steps, bob=0.03):
        reset()
        O.materials.append(FrictMat(density=1.0, frictionAngle=math.atan(self.mu)))
        a = spheropoly.cube(edge=1.0, radius=0.1, center=(0, 0, 0))
        b = spheropoly.cube(edge=1.0, radius=0.1, center=start)
        b.state.ori = ori * b.state.ori
        for x in (a, b):
            x.state.blockedDOFs = 'xyzXYZ'
        O.bodies.append([a, b])
        # (Two bodies of blocked DOFs count as infinitely heavy: no reduced mass for en, so gammaN
        # is given: zeta = 0.36, en = 0.3 for a reduced mass of 0.85, the two cubes'.)
        O.engines = spheropoly.engines(gravity=(0, 0, 0), kn=1e4, ks=5e3, gammaN=66.0)
        O.dt = 2e-4
        w = 2 * math.pi / (steps * O.dt / 6)  # six bobs along the path
        base = Vector3(vel)
        stats = dict(steps=0, negative=0, sliding=0, clamped=0, multi=0, outside=0)
        for _ in range(steps):
            b.state.vel = base + Vector3(0, 0, bob * w * math.cos(w * O.time))  # (its DOFs are blocked: it keeps it)
            O.step()
            if not O.interactions.has(0, 1) or not O.interactions[0, 1].isReal:
                continue
            i = O.interactions[0, 1]
            g, p = i.geom, i.phys
            if g.nContacts == 0:
                continue
            stats['steps'] += 1
            stats['negative'] += any(wt < 0 for wt in g.weights)
            labels = list(g.components)
            nc = max(labels) + 1
            self.assertEqual(len(p.loads), nc)
            scale = max([max(p.loads)] + [f.norm() for f in p.forces]) + 1e-300  # the forces that are summed: rounding's scale
            for c in range(nc):
                N, T = p.loads[c], p.shears[c].norm()
                self.assertGreaterEqual(N, 0.0)
                self.assertLessEqual(T, self.mu * N * (1 + 1e-9) + 1e-12 * scale, (c, N, T, list(g.weights)))
                stats['sliding'] += N > 0 and T > 0.999 * self.mu * N
                stats['clamped'] += N == 0
            stats['multi'] += any(labels.count(c) > 1 for c in range(nc))
            if nc == 1:
                # From outside the law: the force on body 2 along the terms' net elastic force.
                n = Vector3.Zero
                for k in range(g.nContacts):
                    n += g.weights[k] * g.depths[k] * g.normals[k]
                n = n / n.norm()
                f2 = O.forces.f(i.id2)
                Fn = f2.dot(n)
                Ft = (f2 - Fn * n).norm()
                self.assertGreaterEqual(Fn, -1e-9 * scale)
                self.assertLessEqual(Ft, self.mu * max(Fn, 0) * (1 + 1e-9) + 1e-9 * scale)
                stats['outside'] += 1
        return stats

    def sweep(self, oris, x0, vel, dy):
        """drive() for each orientation, the moving cube's lowest corner starting 0.02 deep
        (1 + 2 R - 0.02 above the fixed cube's centre) at x0, offset by dy per run; the summed
        statistics."""
        total = dict(steps=0, negative=0, sliding=0, clamped=0, multi=0, outside=0)
        for k, ori in enumerate(oris):
            c = spheropoly.cube(1.0, 0.1)
            low = min((ori * c.state.ori * v)[2] for v in c.shape.vertices)
            s = self.drive(ori, Vector3(x0, dy * k, 0.5 + 0.2 - 0.02 - low), vel=vel, steps=10000)
            for key in total:
                total[key] += s[key]
        return total

    def test_corner_over_edge(self):
        oris = [Quaternion(axis.normalized(), 0.9 + 0.2 * k) for k, axis in enumerate((Vector3(1, 1, 0), Vector3(1, -1, 0.3), Vector3(0.2, 1, 1)))]
        total = self.sweep(oris, 0.3, (0.2, 0.02, 0), 0.05)
        self.assertGreater(total['steps'], 10000)
        self.assertGreater(total['negative'], 100, total)  # the poses of the issue are reached
        self.assertGreater(total['sliding'], 1000, total)
        self.assertGreater(total['clamped'], 10, total)
        self.assertGreater(total['outside'], 1000, total)

    def test_cube_over_cube_edge(self):
        oris = [Quaternion(Vector3(0.3 * k, 1, 0.1).normalized(), tilt) for k, tilt in enumerate((0.03, 0.1, 0.25))]
        total = self.sweep(oris, 0.2, (0.25, 0, 0), 0.1)
        self.assertGreater(total['steps'], 5000)
        self.assertGreater(total['negative'], 20, total)
        self.assertGreater(total['sliding'], 1000, total)
        self.assertGreater(total['multi'], 100, total)


class TestInclinePoses(unittest.TestCase):
    """A cube held in one pose (rotations and the lateral motion blocked) on an inclined rod or
    plate: corner on a face (one vertex-face term), edge on an edge (a cube edge across the rod:
    edge-edge), corner on an edge (vertex-edge). Below atan(mu) it sticks; above it slides with
    a = g (sin theta - mu cos theta): the friction is mu times the load, once."""

    mu = 0.5

    def slide(self, theta, pose):
        reset()
        O.materials.append(FrictMat(density=1.0, frictionAngle=math.atan(self.mu)))
        q = Quaternion(Vector3(0, 1, 0), theta)  # the slope descends towards +x
        if pose == 'corner-face':
            base = plate(size=20, radius=0.05)
            ori = Quaternion(Vector3(1, -1, 0).normalized(), math.atan(math.sqrt(2)))  # a body diagonal vertical
        else:
            base = spheropoly.rice(length=20, radius=0.05, center=(0, 0, 0), fixed=True)
            # edge-edge: a cube edge along y, across the rod; corner-edge: a body diagonal vertical.
            ori = Quaternion(Vector3(0, 1, 0), math.pi / 4) if pose == 'edge-edge' else Quaternion(Vector3(1, -1, 0).normalized(), math.atan(math.sqrt(2)))
        base.state.ori = q * base.state.ori
        O.bodies.append(base)
        b = spheropoly.cube(edge=0.5, radius=0.05, center=(0, 0, 0))
        b.state.ori = q * ori * b.state.ori
        low = min((b.state.ori * v).dot(q * Vector3(0, 0, 1)) for v in b.shape.vertices)
        load = b.state.mass * G * math.cos(theta)
        kn = 1e5
        b.state.pos = q * Vector3(0, 0, 0.05 + 0.05 - load / kn) - low * (q * Vector3(0, 0, 1))
        # No rotation (it keeps its pose), no lateral motion (off the rod's crest it would slip around it).
        b.state.blockedDOFs = 'yXYZ'
        O.bodies.append(b)
        O.engines = spheropoly.engines(gravity=(0, 0, -G), kn=kn, en=0.3)
        O.dt = spheropoly.timeStep(safety=0.1)
        O.run(200, True)
        i = O.interactions[0, 1]
        kinds = sorted({(k[0] >> 29, k[1] >> 29) for k in i.geom.keys})
        x0, t0 = Vector3(b.state.pos), O.time
        O.run(int(0.6 / O.dt), True)
        return (b.state.pos - x0).dot(q * Vector3(1, 0, 0)), O.time - t0, kinds, b.state.vel.dot(q * Vector3(1, 0, 0)), x0

    def check(self, pose, kinds):
        stick, _, k1, _, _ = self.slide(math.atan(self.mu) - 0.1, pose)
        self.assertLess(abs(stick), 1e-3, pose)
        th = math.atan(self.mu) + 0.1
        d, t, k2, v, _ = self.slide(th, pose)
        self.assertIn(kinds, (k1, k2))
        a = G * (math.sin(th) - self.mu * math.cos(th))
        # Sliding from (nearly) rest when the window opens: d = v0 t + a t^2 / 2, v = v0 + a t.
        v0 = v - a * t
        self.assertAlmostEqual((d - v0 * t) / (0.5 * a * t * t), 1.0, delta=0.03, msg=(pose, d, v0, t))

    def test_corner_on_face(self):
        self.check('corner-face', [(2, 0)])  # keys: (body 1's feature, body 2's): the plate's face, the cube's vertex

    def test_edge_on_edge(self):
        self.check('edge-edge', [(1, 1)])

    def test_corner_on_edge(self):
        self.check('corner-edge', [(1, 0)])


class TestRestitutionDefaults(unittest.TestCase):
    """The restitution with the default settings (no attraction): a sphere on a plate (one
    contact) and a cube landing flat (four contacts at once) against the clamped closed form."""

    def bounce(self, body, en):
        reset()
        O.materials.append(FrictMat(density=1.0, frictionAngle=0))
        O.bodies.append(plate(size=4, radius=0.05))
        O.bodies.append(body)
        body.state.vel = Vector3(0, 0, -1)
        O.engines = spheropoly.engines(gravity=(0, 0, 0), kn=1e4, en=en)
        O.dt = spheropoly.timeStep(safety=0.02)
        O.run(int(0.5 / O.dt), True)
        self.assertEqual(len([i for i in O.interactions if i.isReal]), 0)
        return body.state.vel[2]

    def test_one_contact(self):
        for en in (0.9, 0.5, 0.2):
            e = self.bounce(spheropoly.sphere(0.2, center=(0, 0, 0.3)), en)
            print('restitution, one contact: en %.2f, measured %.4f, closed form (clamped) %.4f' % (en, e, clampedRestitution(en)))
            self.assertAlmostEqual(e / clampedRestitution(en), 1.0, delta=5e-3, msg=en)

    def test_face_landing_flat(self):
        for en in (0.9, 0.7):
            e = self.bounce(spheropoly.cube(edge=0.5, radius=0.05, center=(0, 0, 0.36)), en)
            print('restitution, cube landing flat: en %.2f, measured %.4f, closed form (4 contacts, clamped) %.4f' %
                  (en, e, clampedRestitution(en, contacts=4)))
            self.assertAlmostEqual(e / clampedRestitution(en, contacts=4), 1.0, delta=5e-3, msg=en)


class TestEnergyBooks(unittest.TestCase):
    """A damped (en 0.5), frictional (mu 0.5) pile of cubes and tetrahedra settling under gravity in
    a box: kinetic + elastic + gravitational work + dissipated (dashpots, sliding, contact ends)
    constant to 1e-3 of the initial potential energy over the whole settle."""

    def test_settling_pile_books_close(self):
        reset()
        O.materials.append(FrictMat(density=1.0, frictionAngle=math.atan(0.5)))
        O.bodies.append(plate(size=3, radius=0.05))
        for k in range(12):
            c = (0.7 * (k % 3) - 0.7, 0.7 * ((k // 3) % 2) - 0.35, 0.6 + 0.55 * (k // 6) + 0.05 * k)
            b = spheropoly.cube(edge=0.4, radius=0.05, center=c) if k % 2 else spheropoly.tetra(edge=0.6, radius=0.05, center=c)
            b.state.ori = Quaternion(Vector3(1, k, 2).normalized(), 0.3 * k)
            O.bodies.append(b)
        O.engines = spheropoly.engines(gravity=(0, 0, -G), kn=2e4, en=0.5)
        O.dt = spheropoly.timeStep(safety=0.1)
        O.trackEnergy = True
        potential0 = sum(b.state.mass * G * (b.state.pos[2] - 0.05) for b in O.bodies if b.dynamic)
        O.step()
        total0 = O.energy.total()
        worst = 0.0
        for _ in range(int(2.5 / O.dt / 50)):
            O.run(50, True)
            worst = max(worst, abs(O.energy.total() - total0))
        e = dict(O.energy.items())
        print('energy books of the settling pile: largest |total - total0| / initial potential %.2e; %s' %
              (worst / potential0, ', '.join('%s %.4g' % (k, v / potential0) for k, v in sorted(e.items()))))
        self.assertLess(O.energy['kinetic'], 0.01 * potential0)  # settled
        self.assertGreater(e.get('viscDamp', 0), 0.1 * potential0)  # the dashpots took a good share
        self.assertGreater(e.get('plastDissip', 0), 0.01 * potential0)  # and friction some
        self.assertLess(worst / potential0, 1e-3, (worst / potential0, e))


class TestTimeStepCountsShearAndDamping(unittest.TestCase):
    """timeStep counts k_s (the tangential springs stiffen a body's sliding and rotation as much as
    the normal ones) and the dashpots (the damped leap-frog's bound is (sqrt(1 + zeta^2) - zeta) 2
    / omega). At the estimate from k_n alone without damping (the largest of the translational and
    rotational frequencies) the motion grows; at timeStep(safety=1) it does not."""

    @staticmethod
    def knOnlyEstimate(b, kn, N):
        """k_n alone, no damping, at safety 1: min(sqrt(m / (N kn)), sqrt(I_i / (N kn r_i^2))) (the paper's rule with N and rotation)."""
        old = math.sqrt(b.state.mass / (N * kn))
        verts = list(b.shape.vertices)
        for axis in range(3):
            j, k = (axis + 1) % 3, (axis + 2) % 3
            r = max(math.hypot(v[j], v[k]) for v in verts) + b.shape.radius
            old = min(old, math.sqrt(b.state.inertia[axis] / (N * kn * r * r)))
        return old

    def twist(self, dt=None):
        """A cube stuck by friction (mu = 14) face down on a plate, k_s = 16 k_n, twisted: the
        amplification of its angular velocity over 3000 steps."""
        reset()
        O.materials.append(FrictMat(density=1.0, frictionAngle=1.5))
        O.bodies.append(plate(size=6, radius=0.05))
        b = spheropoly.cube(edge=0.5, radius=0.05, center=(0, 0, 0.35 - 1e-4))
        O.bodies.append(b)
        O.engines = spheropoly.engines(gravity=(0, 0, -G), kn=1e4, ks=16e4, en=1.0)
        old = self.knOnlyEstimate(b, 1e4, 4)
        O.dt = dt if dt is not None else old
        O.run(20, True)
        w0 = 1e-2
        b.state.angVel = Vector3(0, 0, w0)
        peak = 0
        for _ in range(30):
            O.run(100, True)
            peak = max(peak, b.state.angVel.norm())
        return peak / w0, old

    def test_stiff_shear(self):
        grown, old = self.twist()
        self.assertGreater(grown, 20)  # unstable at the k_n-only estimate
        new = spheropoly.timeStep(safety=1)
        self.assertLess(new, old / 3)
        calm, _ = self.twist(dt=new)
        self.assertLess(calm, 1.5)

    def bob(self, dt=None):
        """A sphere resting on a plate with an overdamped contact (zeta = 2, attraction allowed:
        the linear oscillator), kicked down: the amplification of its speed over 3000 steps."""
        reset()
        O.materials.append(FrictMat(density=1.0, frictionAngle=0))
        O.bodies.append(plate(size=2, radius=0.05))
        b = spheropoly.sphere(0.2, center=(0, 0, 0.25))
        O.bodies.append(b)
        kn = 1e4
        gamma = 2 * 2 * math.sqrt(kn * b.state.mass)  # zeta = 2 against the fixed plate
        O.engines = spheropoly.engines(gravity=(0, 0, -G), kn=kn, gammaN=gamma)
        O.labeledEngine('spheroPolyLaw').allowAttraction = True
        b.state.pos = Vector3(0, 0, 0.25 - b.state.mass * G / kn)  # at rest under its weight
        old = self.knOnlyEstimate(b, kn, 1)
        O.dt = dt if dt is not None else old
        O.run(20, True)
        v0 = 1e-3
        b.state.vel = Vector3(0, 0, -v0)
        peak = 0
        for _ in range(30):
            O.run(100, True)
            peak = max(peak, abs(b.state.vel[2]))
        return peak / v0, old

    def test_heavy_damping(self):
        grown, old = self.bob()
        self.assertGreater(grown, 20)
        new = spheropoly.timeStep(safety=1)
        self.assertLess(new, old)
        calm, _ = self.bob(dt=new)
        self.assertLess(calm, 1.5)


if __name__ == '__main__':
    unittest.main()
