# Stress suite of the spheropolytope plugin: long elastic runs, high-speed impacts, degenerate
# geometry, a pile under pressure, save/load mid-run.
#
#   build/bin/yade -j1 -n -x stress/run.py [--short] [--out DIR] [--only NAME,...]
#
# Writes DIR/stress.csv (--short: DIR/stress-short.csv; default DIR: stress/results) with one row
# per measured number: scenario, quantity, value, limit, pass, command. Exits non-zero if a row
# fails. tests/python/test_stress.py runs the short version and asserts every row.
import csv
import math
import os
import sys
import time

from yade import spheropoly
from yade.minieigenHP import Vector3, Quaternion
from yade.wrapper import Omega, FrictMat, InteractionLoop, SpheroPolyPhys

O = Omega()
HERE = os.path.dirname(os.path.abspath(sys.argv[0] if sys.argv and sys.argv[0].endswith('run.py') else __file__))


def reset(dt=1e-4):
    O.reset()
    O.dt = dt


def ig2s():
    return [f for e in O.engines if isinstance(e, InteractionLoop) for f in e.geomDispatcher.functors if hasattr(f, 'deepOverlaps')]


def steps(n):
    """n steps in this thread (O.run(n, True) polls with sleeps: slow for small n)."""
    for _ in range(n):
        O.step()


def deepOverlaps():
    return sum(f.deepOverlaps for f in ig2s())


def finite(*vectors):
    return all(math.isfinite(x) for v in vectors for x in v)


def allFinite():
    return all(finite(b.state.pos, b.state.vel, b.state.angVel, b.state.ori) for b in O.bodies)


def kinetic():
    e = 0.0
    for b in O.bodies:
        if not b.dynamic:
            continue
        e += 0.5 * b.state.mass * b.state.vel.squaredNorm()
        w = b.state.ori.conjugate() * b.state.angVel  # body (principal) frame
        e += 0.5 * sum(b.state.inertia[k] * w[k]**2 for k in range(3))
    return e


def elastic():
    """Energy of the normal and tangential springs of every feature contact."""
    e = 0.0
    for i in O.interactions:
        if i.isReal and isinstance(i.phys, SpheroPolyPhys) and (O.bodies[i.id1].dynamic or O.bodies[i.id2].dynamic):
            # The pair's potential kn/2 Phi (SpheroPolyGeom.potential: the inclusion-exclusion sum of
            # the default set), less what offsets take off (a contact born deep, Voronoi set), and
            # the tangential springs, each counted with its contact's weight.
            offs = list(i.phys.depthOffsets)
            wts = list(i.geom.weights) or [1] * len(i.geom.depths)
            e += 0.5 * i.phys.kn * (i.geom.potential + sum(wts[k] * ((d - (offs[k] if k < len(offs) else 0.0))**2 - d * d)
                                                           for k, d in enumerate(i.geom.depths)))
            if i.phys.ks > 0:
                e += 0.5 * i.phys.ks * sum(max(wts[k], 0.0) * s.squaredNorm() for k, s in enumerate(i.phys.springs[:len(wts)]))
    return e


def potential(g):
    return sum(-b.state.mass * g.dot(b.state.pos) for b in O.bodies if b.dynamic)


def box(L, Rp=0.05):
    """Six fixed square plates (one face each) bounding the cube [-L, L]^3 from outside; they do
    not touch each other (corner gaps of 0.8 Rp, too narrow for any body here)."""
    h = L - Rp
    out = []
    for axis in range(3):
        for sign in (-1, 1):
            j, k = (axis + 1) % 3, (axis + 2) % 3
            pts = []
            for a, b in ((-h, -h), (h, -h), (h, h), (-h, h)):
                p = [0.0, 0.0, 0.0]
                p[j], p[k] = a, b
                pts.append(tuple(p))
            c = [0.0, 0.0, 0.0]
            c[axis] = sign * (L + Rp)
            out.append(spheropoly.polygon(pts, Rp, center=tuple(c), fixed=True))
    return out


class Lcg:
    """A tiny deterministic generator (the same numbers in every Python)."""

    def __init__(self, seed):
        self.s = seed

    def __call__(self):
        self.s = (1103515245 * self.s + 12345) % 2**31
        return self.s / 2**31

    def sym(self):
        return 2 * self() - 1


def randomOri(r):
    q = Quaternion(r.sym(), r.sym(), r.sym(), r.sym() + 1e-3)
    q.normalize()
    return q


# ---------------------------------------------------------------- 1. elastic box
def elasticBoxScene(n, safety, L=1.0, contactSet='unique'):
    """n (a cube number) frictionless, undamped bodies with random orientations, velocities and
    spins in a box of plates, no gravity; returns their ids."""
    reset()
    O.materials.append(FrictMat(density=1000, frictionAngle=0, label='m'))
    for p in box(L):
        O.bodies.append(p)
    r = Lcg(11)
    side = round(n**(1 / 3.0))
    makers = (lambda c, q: spheropoly.cube(0.3, 0.05, center=c, orientation=q), lambda c, q: spheropoly.tetra(0.45, 0.05, center=c, orientation=q),
              lambda c, q: spheropoly.rice(0.4, 0.08, center=c, orientation=q), lambda c, q: spheropoly.box((0.4, 0.25, 0.1), 0.04, center=c, orientation=q))
    ids = []
    for i in range(side):
        for j in range(side):
            for k in range(side):
                c = tuple(-L + (2 * L) * (x + 0.5) / side for x in (i, j, k))
                b = makers[len(ids) % 4](c, randomOri(r))
                b.state.vel = Vector3(r.sym(), r.sym(), r.sym()) * 2.0
                b.state.angVel = Vector3(r.sym(), r.sym(), r.sym()) * 3.0
                ids.append(O.bodies.append(b))
    O.engines = spheropoly.engines(gravity=(0, 0, 0), kn=2e5, ks=0, mu=0, contactSet=contactSet)
    O.dt = spheropoly.timeStep(safety=safety, contacts=8)
    return ids


def elasticBox(rows, short):
    """Frictionless, undamped bodies bouncing in a box of plates: energy drift against dt, for the
    default unique set and the paper's (both continuous: the error must be the integrator's and
    shrink with dt), and, for comparison, the Voronoi set (whose switches gain energy)."""
    n = 8 if short else 27
    duration = 4.0 if short else 20.0
    safeties = (0.2, 0.1) if short else (0.4, 0.2, 0.1, 0.05)
    cmd = 'build/bin/yade -j1 -n -x stress/run.py%s --only elasticBox' % (' --short' if short else '')
    drifts = {'paper': [], 'unique': []}
    for safety in safeties:
        for contactSet in ('unique', 'paper', 'voronoi'):
            ids = elasticBoxScene(n, safety, contactSet=contactSet)
            L = 1.0
            E0 = kinetic() + elastic()
            nSteps = int(duration / O.dt)
            chunk = max(1, nSteps // 200)
            worst, gain, done = 0.0, 0.0, 0
            t0 = time.time()
            while done < nSteps:
                steps(min(chunk, nSteps - done))
                done += min(chunk, nSteps - done)
                err = (kinetic() + elastic() - E0) / E0
                worst, gain = max(worst, abs(err)), max(gain, err)
            E1 = kinetic() + elastic()
            inside = all(abs(O.bodies[i].state.pos[a]) < L + 0.1 for i in ids for a in range(3))
            tag = 'elastic box, %d bodies, %s set, safety %g (dt %.3g, %d steps)' % (n, contactSet, safety, O.dt, nSteps)
            limit = 0.02 if safety <= 0.1 else 0.1
            if contactSet in drifts:
                rows.append((tag, 'max |E - E0| / E0', worst, limit, worst <= limit, cmd))
                drifts[contactSet].append((O.dt, worst))
            else:  # the count-once Voronoi set, for comparison (not a default): its gain is recorded, not held
                rows.append((tag, 'max gain (E - E0) / E0 (comparison)', gain, '', True, cmd))
            rows.append((tag, 'final (E - E0) / E0', (E1 - E0) / E0, '', True, cmd))
            rows.append((tag, 'all finite and inside the box', int(allFinite() and inside), 1, allFinite() and inside, cmd))
            held = contactSet in drifts
            rows.append((tag, 'deep overlaps' + ('' if held else ' (comparison)'), deepOverlaps(), 0 if held else '', deepOverlaps() == 0 or not held, cmd))
            rows.append((tag, 'wall time per step [us]', 1e6 * (time.time() - t0) / nSteps, '', True, cmd))
    # Order of each continuous set's error in dt from the two smallest steps.
    for contactSet, d in drifts.items():
        (dtA, eA), (dtB, eB) = d[-2], d[-1]
        order = math.log(eA / eB) / math.log(dtA / dtB) if eA > 0 and eB > 0 else float('nan')
        rows.append(('elastic box, %d bodies, %s set' % (n, contactSet), 'fitted order of max energy error in dt', order, '> 0.5', order > 0.5, cmd))


def elasticLong(rows, short):
    """The elastic box for 10^6 steps (short: 8 bodies, 3e4 steps) with the default unique and the
    paper's contact sets at three time steps (short: two), and the Voronoi set at one for
    comparison: energy drift against dt over long runs. Writes the energy histories
    (elastic_long.csv) and their plot (elastic_long.png) next to the table."""
    n = 8 if short else 27
    nSteps = 30000 if short else 1000000
    safeties = (0.2, 0.1) if short else (0.2, 0.1, 0.05)
    runs = [(cs, sf) for cs in ('unique', 'paper') for sf in safeties] + ([] if short else [('voronoi', 0.1)])
    cmd = 'build/bin/yade -j1 -n -x stress/run.py%s --only elasticLong' % (' --short' if short else '')
    histories, drifts = [], {}
    for contactSet, safety in runs:
        ids = elasticBoxScene(n, safety, contactSet=contactSet)
        E0 = kinetic() + elastic()
        chunk = max(1, nSteps // 400)
        worst, done, t0, hist = 0.0, 0, time.time(), [(0.0, 0.0)]
        while done < nSteps:
            steps(min(chunk, nSteps - done))
            done += min(chunk, nSteps - done)
            err = (kinetic() + elastic() - E0) / E0
            worst = max(worst, abs(err))
            hist.append((O.time, err))
        inside = all(abs(O.bodies[i].state.pos[a]) < 1.1 for i in ids for a in range(3))
        tag = 'elastic box, %d bodies, %s set, safety %g (dt %.3g, %d steps)' % (n, contactSet, safety, O.dt, nSteps)
        limit = 0.02 if safety <= 0.1 else 0.1
        held = contactSet != 'voronoi'  # the Voronoi set is a comparison: recorded, not held
        rows.append((tag, 'max |E - E0| / E0' + ('' if held else ' (comparison)'), worst, limit if held else '', worst <= limit or not held, cmd))
        rows.append((tag, 'final (E - E0) / E0', hist[-1][1], '', True, cmd))
        ok = allFinite() and inside
        rows.append((tag, 'all finite and inside the box', int(ok), 1 if held else '', ok or not held, cmd))
        rows.append((tag, 'wall time per step [us]', 1e6 * (time.time() - t0) / nSteps, '', True, cmd))
        histories.append((contactSet, safety, O.dt, hist))
        if held:
            drifts.setdefault(contactSet, {})[O.dt] = worst
    for contactSet, d in drifts.items():
        dts = sorted(d)
        if len(dts) >= 2 and d[dts[0]] > 0 and d[dts[1]] > 0:
            order = math.log(d[dts[1]] / d[dts[0]]) / math.log(dts[1] / dts[0])
            rows.append(('elastic box, %d bodies, %s set, %d steps' % (n, contactSet, nSteps), 'fitted order of max energy error in dt', order, '> 0.5',
                         order > 0.5, cmd))
    elasticLong.histories = histories


def writeElasticLong(out, short):
    """Energy histories of elasticLong as CSV and PNG (if it ran)."""
    hist = getattr(elasticLong, 'histories', None)
    if not hist:
        return
    stem = os.path.join(out, 'elastic_long' + ('-short' if short else ''))
    with open(stem + '.csv', 'w', newline='') as f:
        w = csv.writer(f)
        w.writerow(('contactSet', 'safety', 'dt', 'time', 'relative energy error'))
        for cs, safety, dt, h in hist:
            for t, e in h:
                w.writerow((cs, safety, '%.6g' % dt, '%.6g' % t, '%.6g' % e))
    try:
        import matplotlib
        matplotlib.use('Agg')
        import matplotlib.pyplot as plt
    except ImportError:
        return
    fig, ax = plt.subplots(figsize=(7, 4))
    for cs, safety, dt, h in hist:
        ax.plot([t for t, _ in h], [e for _, e in h], label='%s set, dt %.3g' % (cs, dt), ls={'unique': '-', 'paper': ':'}.get(cs, '--'))
    ax.set_xlabel('time [s]')
    ax.set_ylabel('(E - E0) / E0')
    ax.set_yscale('symlog', linthresh=1e-4)
    ax.set_title('Frictionless, undamped box: energy over %s steps' % ('3e4' if short else '1e6'))
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(stem + '.png', dpi=110)
    plt.close(fig)


def impacts(rows, short):
    """A cube falling face-, edge- or vertex-first onto a plate at speeds up to (and past) the one
    where the overlap reaches the spheroradius."""
    R, Rp, kn, edge = 0.05, 0.05, 1e5, 0.5
    factors = (0.5, 1.0, 2.0) if short else (0.25, 0.5, 1.0, 1.5, 2.0, 4.0)
    poses = ('face', 'vertex') if short else ('face', 'edge', 'vertex')
    cmd = 'build/bin/yade -j1 -n -x stress/run.py%s --only impacts' % (' --short' if short else '')
    for pose in poses:
        for f in factors:
            reset()
            O.materials.append(FrictMat(density=1000, frictionAngle=0))
            O.bodies.append(spheropoly.polygon([(-3, -3, 0), (3, -3, 0), (3, 3, 0), (-3, 3, 0)], Rp, fixed=True))
            q = {
                'face': Quaternion.Identity,
                'edge': Quaternion(Vector3(1, 0, 0), math.pi / 4),
                'vertex': Quaternion(Vector3(1, -1, 0).normalized(), math.atan(math.sqrt(2)))
            }[pose]
            b = spheropoly.cube(edge, R, orientation=q)
            low = min((q * v)[2] for v in b.shape.vertices)
            b.state.pos = Vector3(0, 0, -low + R + Rp + 0.01)
            O.bodies.append(b)
            N = {'face': 4, 'edge': 2, 'vertex': 1}[pose]
            vR = R * math.sqrt(N * kn / b.state.mass)  # linear spring: peak overlap = v sqrt(m / (N kn))
            b.state.vel = Vector3(0, 0, -f * vR)
            O.engines = spheropoly.engines(gravity=(0, 0, 0), kn=kn, ks=0, mu=0)
            O.dt = spheropoly.timeStep(safety=0.1, contacts=N)
            maxDepth, minZ = 0.0, 1e9
            nSteps = int((0.02 + 4 * math.pi * math.sqrt(b.state.mass / (N * kn))) / O.dt)
            for _ in range(nSteps):
                O.step()
                i = O.interactions[0, 1] if O.interactions.has(0, 1) else None
                if i is not None and i.isReal:
                    maxDepth = max([maxDepth] + list(i.geom.depths))
                minZ = min(minZ, b.state.pos[2] + low)
            v1 = b.state.vel[2]
            through = b.state.pos[2] < 0
            tag = 'cube %s-first onto plate at %.2f x v_R (v = %.3g m/s)' % (pose, f, f * vR)
            rows.append((tag, 'max depth / R', maxDepth / R, '', True, cmd))
            rows.append((tag, 'deep overlaps flagged', deepOverlaps(), '> 0 iff depth >= R', (deepOverlaps() > 0) == (maxDepth >= R)
                         or abs(maxDepth / R - 1) < 0.02, cmd))
            rows.append((tag, 'rebound speed / impact speed', v1 / (f * vR), '', True, cmd))
            if f * R <= R + Rp:
                rows.append((tag, 'finite, not through the plate', int(allFinite() and not through), 1, allFinite() and not through, cmd))
            else:
                # The overlap would exceed R + Rp: the cores cross and the body may pass; it must be flagged.
                rows.append((tag, 'finite; passed through the plate (cores crossed)', int(through), 'flagged by deepOverlaps', allFinite()
                             and (not through or deepOverlaps() > 0), cmd))


# ---------------------------------------------------------------- 3. degenerate geometry
def dropOn(bodies, duration, en=0.3, mu=0.3, kn=1e5, damping=0.0):
    O.materials.append(FrictMat(density=1000, frictionAngle=math.atan(mu)))
    O.bodies.append(spheropoly.polygon([(-3, -3, 0), (3, -3, 0), (3, 3, 0), (-3, 3, 0)], 0.05, fixed=True))
    ids = [O.bodies.append(b) for b in bodies()]
    O.engines = spheropoly.engines(gravity=(0, 0, -9.81), kn=kn, en=en, damping=damping)
    O.dt = spheropoly.timeStep(safety=0.1, contacts=8)
    g = Vector3(0, 0, -9.81)
    E0 = kinetic() + potential(g) + elastic()
    nSteps = int(duration / O.dt)
    chunk = max(1, nSteps // 100)
    gain, done = 0.0, 0
    while done < nSteps:
        steps(min(chunk, nSteps - done))
        done += min(chunk, nSteps - done)
        gain = max(gain, kinetic() + potential(g) + elastic() - E0)
    return ids, gain, abs(E0)


def degenerate(rows, short):
    cmd = 'build/bin/yade -j1 -n -x stress/run.py%s --only degenerate' % (' --short' if short else '')
    s = 1.0 if short else 3.0
    hullN = 520

    def hullPoints(n):
        pts, r = [], Lcg(5)
        ga = math.pi * (3 - math.sqrt(5))
        for k in range(n):
            z = 1 - 2 * (k + 0.5) / n
            rho = math.sqrt(1 - z * z)
            pts.append((0.3 * rho * math.cos(ga * k) * (1 + 1e-3 * r.sym()), 0.3 * rho * math.sin(ga * k), 0.3 * z))
        return pts

    def placed(b, gap=5e-4, x=0.0, y=0.0):
        """Put b so that its lowest surface point is `gap` above the plate (top at 0.05)."""
        low = min((b.state.ori * v)[2] for v in b.shape.vertices) - b.shape.radius
        b.state.pos = Vector3(x, y, 0.05 + gap - low)
        return b

    def tilt(axis, angle):
        return Quaternion(Vector3(*axis).normalized(), angle)

    def ricesOfAspect():
        # Volume 2e-6 m^3: aspect 1e-3 is a needle of radius 0.68 mm and length 1.37 m.
        return [placed(spheropoly.riceFromAspect(a, 2e-6, orientation=tilt((0, 1, 0), 0.02)), y=-1.5 + k) for k, a in enumerate((1e-3, 1e-2, 0.1, 1.0))]

    def vertexOnEdge():
        # A fixed box on its edge (45 degrees about x: the top edge along x at y = 0), a tetra vertex
        # down exactly above that edge; it tips and falls to the plate (stiffer contacts: kn 1e6).
        bx = placed(spheropoly.box((1.0, 1.0, 0.5), 0.05, orientation=tilt((1, 0, 0), math.pi / 4), fixed=True))
        top = max((bx.state.ori * v)[2] for v in bx.shape.vertices) + bx.shape.radius + bx.state.pos[2]
        t = spheropoly.tetra(0.4, 0.05)
        far = max(t.shape.vertices, key=lambda v: v.norm())
        q = Quaternion()
        q.setFromTwoVectors(far, Vector3(0, 0, -1))
        t.state.ori = q
        low = min((q * v)[2] for v in t.shape.vertices) - t.shape.radius
        t.state.pos = Vector3(0, 0, top + 5e-4 - low)
        return [bx, t]

    cases = {
        'aligned face-on-face stack of 4 cubes': (lambda: [spheropoly.cube(0.5, 0.05, center=(0, 0, 0.35 + 0.6 * k)) for k in range(4)], 1e5),
        'parallel rices, one on the other (parallel edges)':
        (lambda: [placed(spheropoly.rice(1.0, 0.1)), spheropoly.rice(1.0, 0.1, center=(0.3, 0, 0.15 + 0.2 + 0.2005))], 1e5),
        'tetra vertex exactly above a box edge': (vertexOnEdge, 1e6),
        'coplanar faces in contact (two boxes side by side, a box across both)': (lambda: [
            placed(spheropoly.box((0.5, 0.5, 0.1), 0.05), x=-0.3),
            placed(spheropoly.box((0.5, 0.5, 0.1), 0.05), x=0.3),
            spheropoly.box((1.0, 0.4, 0.2), 0.05, center=(0, 0, 0.05 + 0.2 + 0.1 + 0.1 + 0.1 + 5e-4))
        ], 1e5),
        'sliver tetrahedron (height 1e-3 of its edge)': (lambda: [
            placed(
                spheropoly.polyhedron([(0, 0, 0), (0.5, 0, 0), (0, 0.5, 0), (0.17, 0.17, 5e-4)], [(0, 2, 1), (0, 1, 3), (1, 2, 3),
                                                                                                  (0, 3, 2)], 0.05, orientation=tilt((1, 1, 0), 0.3)))
        ], 1e5),
        'rices of aspect 1e-3, 1e-2, 0.1, 1 (volume 2e-6 m^3)': (ricesOfAspect, 1e3),
        'plates of thickness ratio 1e-3 and 1e-2': (lambda: [
            placed(spheropoly.box((1.0, 1.0, 1e-3), 1e-3, orientation=tilt((1, 0, 0), 1e-3)), x=-1),
            placed(spheropoly.box((1.0, 1.0, 1e-2), 1e-2, orientation=tilt((0, 1, 0), 1e-3)), x=1)
        ], 1e5),
        'convex hull of %d points on a sphere' % hullN:
        (lambda: [placed(spheropoly.convexHull(hullPoints(hullN), 0.02)),
                  spheropoly.cube(0.3, 0.02, center=(0.1, 0, 0.05 + 0.64 + 0.17 + 0.01))], 1e5),
    }
    for name, (make, kn) in cases.items():
        reset()
        t0 = time.time()
        ids, gain, scale = dropOn(make, s, kn=kn)
        zmin = min(O.bodies[i].state.pos[2] for i in ids)
        vmax = max(O.bodies[i].state.vel.norm() for i in ids)
        extra = ''
        if name.startswith('convex hull'):
            extra = ' (%d faces)' % len(O.bodies[ids[0]].shape.faces)
        tag = name + extra
        ok = allFinite() and zmin > 0
        rows.append((tag, 'finite, above the plate', int(ok), 1, ok, cmd))
        rows.append((tag, 'max energy gain / |E0|', gain / scale, 1e-3, gain / scale <= 1e-3, cmd))
        rows.append((tag, 'deep overlaps', deepOverlaps(), 0, deepOverlaps() == 0, cmd))
        rows.append((tag, 'max speed at the end [m/s]', vmax, '', True, cmd))
        rows.append((tag, 'wall time [s]', time.time() - t0, '', True, cmd))
        if name.startswith('aligned'):
            lateral = max(math.hypot(O.bodies[i].state.pos[0], O.bodies[i].state.pos[1]) for i in ids)
            rows.append((tag, 'lateral drift of the stack [m]', lateral, 1e-9, lateral <= 1e-9, cmd))


# ---------------------------------------------------------------- 4. pile under pressure
def pile(rows, short):
    """A frictional pile of mixed bodies in a box, pressed by a heavy lid, damped, then left alone:
    kinetic energy must not grow back and resting bodies must not drift."""
    cmd = 'build/bin/yade -j1 -n -x stress/run.py%s --only pile' % (' --short' if short else '')
    reset()
    O.materials.append(FrictMat(density=1000, frictionAngle=math.atan(0.5)))
    n = 3 if short else 4
    L = 0.2 * n
    for k, p in enumerate(box(L)):
        if k != 5:  # no top plate
            O.bodies.append(p)
    r = Lcg(3)
    ids = []
    for i in range(n):
        for j in range(n):
            for k in range(n):
                c = (-L + 2 * L * (i + 0.5) / n, -L + 2 * L * (j + 0.5) / n, -L + 0.45 * (k + 0.5))
                b = (spheropoly.cube(0.2, 0.03, center=c, orientation=randomOri(r)) if
                     (i + j + k) % 2 else spheropoly.tetra(0.3, 0.03, center=c, orientation=randomOri(r)))
                ids.append(O.bodies.append(b))
    lidMat = FrictMat(density=2000, frictionAngle=math.atan(0.5))
    O.materials.append(lidMat)
    lid = O.bodies.append(spheropoly.box((2 * L - 0.1, 2 * L - 0.1, 0.1), 0.02, center=(0, 0, -L + 0.45 * n + 0.2), material=lidMat))
    # The lid is lowered at 0.3 m/s until the pile carries half its weight, then released: dropped
    # from its height (2.8 m/s on arrival) onto a single vertex it overlapped by its whole
    # spheroradius (0.02) for kn 2e5, a deep contact the report rightly flagged 1167 times.
    O.bodies[lid].state.blockedDOFs = 'xyzXYZ'
    O.bodies[lid].state.vel = Vector3(0, 0, -0.3)
    ids.append(lid)
    O.engines = spheropoly.engines(gravity=(0, 0, -9.81), kn=2e5, en=0.3, damping=0.2)
    O.dt = spheropoly.timeStep(safety=0.1, contacts=8)
    settle = 3.0 if short else 6.0
    lidWeight = O.bodies[lid].state.mass * 9.81
    for _ in range(int(10.0 / O.dt) // 10):
        steps(10)
        if O.forces.f(lid)[2] > 0.5 * lidWeight:
            O.bodies[lid].state.blockedDOFs = 'xyXYZ'  # released: it now rests on the pile under its weight
            break
    else:
        raise RuntimeError('pile: the lid never reached the pile')
    steps(int(settle / O.dt))  # settled under the lid, with NewtonIntegrator's damping
    # Left alone: no damping from NewtonIntegrator any more, only the contacts' own.
    O.engines[-1].damping = 0.0
    pos0 = [Vector3(O.bodies[i].state.pos) for i in ids]
    k0 = kinetic()
    g = Vector3(0, 0, -9.81)
    e0 = kinetic() + potential(g) + elastic()
    gain = 0.0
    hold = 1.0 if short else 20.0
    nSteps = int(hold / O.dt)
    chunk = max(1, nSteps // 100)
    kmax, done = k0, 0
    while done < nSteps:
        steps(min(chunk, nSteps - done))
        done += min(chunk, nSteps - done)
        kmax = max(kmax, kinetic())
        gain = max(gain, kinetic() + potential(g) + elastic() - e0)
    drift = max((O.bodies[i].state.pos - p).norm() for i, p in zip(ids, pos0))
    weight = sum(O.bodies[i].state.mass for i in ids) * 9.81
    tag = 'pile of %d bodies under a lid of %.0f x a body weight, %g s held (%d steps)' % (len(ids) - 1, O.bodies[lid].state.mass / O.bodies[ids[0]].state.mass,
                                                                                           hold, nSteps)
    # Energy scale: the work of the weight over one spheroradius.
    scale = weight * 0.03
    rows.append((tag, 'max kinetic energy held / weight x R', kmax / scale, 1e-3, kmax / scale <= 1e-3, cmd))
    rows.append((tag, 'kinetic energy at start of hold / weight x R', k0 / scale, '', True, cmd))
    rows.append((tag, 'max gain of total energy held / weight x R', gain / scale, 1e-3, gain / scale <= 1e-3, cmd))
    # Held at rest, nothing dissipates any more (the contacts' damping acts on motion only): the
    # total energy must stay put, to the resolution of the books (springs of weight changing in
    # slow hand-overs, leap-frog's half-step kinetic energy); a pump would show as a steady rise.
    change = (kinetic() + potential(g) + elastic() - e0) / scale
    rows.append((tag, 'change of total energy over the hold / weight x R', change, '<= 1e-5', change <= 1e-5, cmd))
    rows.append((tag, 'max drift while held / R', drift / 0.03, 0.05, drift / 0.03 <= 0.05, cmd))
    ok = allFinite() and all(O.bodies[i].state.pos[2] > -L - 0.05 for i in ids)
    rows.append((tag, 'finite, inside the box', int(ok), 1, ok, cmd))
    rows.append((tag, 'deep overlaps', deepOverlaps(), 0, deepOverlaps() == 0, cmd))


# ---------------------------------------------------------------- 5. save/load mid-run
def saveLoad(rows, short):
    """Frictional sliding and rolling with spring history: run, save (memory and files), run on;
    load and run the same steps again: the states must agree."""
    cmd = 'build/bin/yade -j1 -n -x stress/run.py%s --only saveLoad' % (' --short' if short else '')

    def scene():
        reset()
        O.materials.append(FrictMat(density=1000, frictionAngle=math.atan(0.6)))
        O.bodies.append(spheropoly.polygon([(-3, -3, 0), (3, -3, 0), (3, 3, 0), (-3, 3, 0)], 0.05, fixed=True))
        O.bodies.append(spheropoly.cube(0.5, 0.05, center=(0, 0, 0.349)))
        O.bodies[1].state.vel = Vector3(1.5, 0.4, 0)
        O.bodies.append(spheropoly.tetra(0.5, 0.05, center=(1, 1, 0.5), orientation=Quaternion(Vector3(1, 2, 3).normalized(), 0.4)))
        O.bodies[2].state.angVel = Vector3(0, 5, 0)
        O.bodies.append(spheropoly.rice(0.6, 0.1, center=(-1, 0.5, 0.15)))
        O.bodies[3].state.vel = Vector3(0, -1, 0)
        O.engines = spheropoly.engines(gravity=(0, 0, -9.81), kn=1e5, en=0.5)
        O.dt = spheropoly.timeStep()

    def state():
        return [tuple(b.state.pos) + tuple(b.state.vel) + tuple(b.state.angVel) + tuple(b.state.ori) for b in O.bodies]

    def springs():
        return sum(len(i.phys.springs) for i in O.interactions if i.isReal and isinstance(i.phys, SpheroPolyPhys))

    first = 300 if short else 2000
    then = 300 if short else 5000
    scene()
    steps(first)
    nSprings = springs()
    paths = {'memory (saveTmp)': None}
    for suffix in ('.yade.gz', '.xml'):
        paths['file ' + suffix] = os.path.join('/tmp', 'spheropoly-stress-%d%s' % (os.getpid(), suffix))
    for p in paths.values():
        if p is None:
            O.saveTmp('stress')
        else:
            O.save(p)
    steps(then)
    ref = state()
    for name, p in paths.items():
        if p is None:
            O.loadTmp('stress')
        else:
            O.load(p)
            os.remove(p)
        steps(then)
        got = state()
        diff = max(abs(a - b) for ra, rb in zip(ref, got) for a, b in zip(ra, rb))
        tag = 'save/load after %d steps (%d tangential springs), %d more steps: %s' % (first, nSprings, then, name)
        rows.append((tag, 'max difference of pos, vel, angVel, ori', diff, 1e-12 if 'xml' not in name else 1e-9, diff <=
                     (1e-12 if 'xml' not in name else 1e-9), cmd))
    rows.append(('save/load after %d steps' % first, 'tangential springs carried', nSprings, '> 0', nSprings > 0, cmd))


SCENARIOS = (('elasticBox', elasticBox), ('elasticLong', elasticLong), ('impacts', impacts), ('degenerate', degenerate), ('pile', pile), ('saveLoad', saveLoad))


def run(short=True, only=None):
    rows = []
    for name, fn in SCENARIOS:
        if only and name not in only:
            continue
        t0 = time.time()
        fn(rows, short)
        print('stress: %s done in %.1f s' % (name, time.time() - t0))
        sys.stdout.flush()
    return rows


def write(rows, path):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, 'w', newline='') as f:
        w = csv.writer(f)
        w.writerow(('scenario', 'quantity', 'value', 'limit', 'pass', 'command'))
        for r in rows:
            v = r[2]
            w.writerow((r[0], r[1], ('%.6g' % v) if isinstance(v, float) else v, r[3], 'yes' if r[4] else 'NO', r[5]))


def main(argv):
    short = '--short' in argv
    out = os.path.join(HERE, 'results')
    only = None
    for k, a in enumerate(argv):
        if a == '--out':
            out = argv[k + 1]
        if a == '--only':
            only = argv[k + 1].split(',')
    rows = run(short, only)
    name = 'stress-short.csv' if short else 'stress.csv'
    if only:
        name = name.replace('.csv', '-' + '-'.join(only) + '.csv')
    path = os.path.join(out, name)
    write(rows, path)
    writeElasticLong(out, short)
    bad = [r for r in rows if not r[4]]
    for r in rows:
        print('%-4s %s | %s = %s (limit %s)' % ('ok' if r[4] else 'FAIL', r[0], r[1], r[2], r[3]))
    print('stress: %d rows, %d failed; written to %s' % (len(rows), len(bad), path))
    return 1 if bad else 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
