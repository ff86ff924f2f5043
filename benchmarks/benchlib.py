# encoding: utf-8
"""Shared parts of the benchmarks: the cube-pile scene (the one of benchmarks/peers/cubes.py, see
doc/peers.md), window timing, and the CSV/JSON/PNG output. Imported by the scripts under
benchmarks/ after they put this folder on sys.path (under ``yade -x``, ``__file__`` is YADE's
launcher, so the scripts use sys.argv[0]).

The pile: NX x NY x NZ bodies (core edge 1, spheroradius 0.25, density 1) on a grid of spacing 2.3
with seeded uniform random orientations, gravity 1 along -z, a fixed plate floor with its top at
z = 0, periodic in x and y (NX x NY x 2.3 wide), kn = 1000 per feature contact, no friction.
"""
import csv
import json
import math
import os
import random
import subprocess
import sys
import tempfile
import time

from yade import utils
from yade.wrapper import (Omega, FrictMat, ForceResetter, InsertionSortCollider, InteractionLoop, NewtonIntegrator, Bo1_Sphere_Aabb, Bo1_Wall_Aabb,
                          Ig2_Sphere_Sphere_ScGeom, Ig2_Wall_Sphere_ScGeom, Ip2_FrictMat_FrictMat_FrictPhys, Law2_ScGeom_FrictPhys_CundallStrack)
from yade.minieigenHP import Quaternion

O = Omega()

NX, NY, NZ, SPACING = 8, 8, 5, 2.3
EDGE, RADIUS, DENSITY, KN = 1.0, 0.25, 1.0, 1000.0
YERMIS_ASPECT = 0.3  # the paper's non-convex grain, reaching EDGE/2 + RADIUS from its centre as the cube does
Z0 = 1.5  # centre height of the lowest layer (bounding radius 1.12: no contact at start)
H = 40.0  # cell height in z
SEED = 20091
HERE = os.path.dirname(os.path.abspath(__file__))
RESULTS = os.path.join('benchmarks', 'results')


def options(ap):
    """Parse only the ``--`` arguments (YADE passes its own before the script's)."""
    return ap.parse_args([x for x in sys.argv[1:] if x.startswith('--')])


def window(text):
    """'A:B' -> (A, B) with 0 <= A < B."""
    try:
        w0, w1 = (int(s) for s in text.split(':'))
    except ValueError:
        raise ValueError('window must be START:END, two integers (got %r)' % (text, ))
    if not 0 <= w0 < w1:
        raise ValueError('window must be START:END with 0 <= START < END (got %r)' % (text, ))
    return w0, w1


def intList(text, name, minimum=1):
    try:
        v = [int(float(s)) for s in text.split(',') if s.strip()]
    except ValueError:
        raise ValueError('%s must be comma-separated integers (got %r)' % (name, text))
    if not v or min(v) < minimum:
        raise ValueError('%s must be comma-separated integers >= %d (got %r)' % (name, minimum, text))
    return v


def randomQuaternion(rng):
    """Uniform random rotation (Shoemake), as (w, x, y, z)."""
    u1, u2, u3 = rng.random(), rng.random(), rng.random()
    a, b = math.sqrt(1 - u1), math.sqrt(u1)
    return (a * math.sin(2 * math.pi * u2), a * math.cos(2 * math.pi * u2), b * math.sin(2 * math.pi * u3), b * math.cos(2 * math.pi * u3))


def layout(nx=NX, ny=NY, nz=NZ):
    """Centres and orientations (w, x, y, z) of the pile, the same for every code."""
    rng = random.Random(SEED)
    out = []
    for k in range(nz):
        for j in range(ny):
            for i in range(nx):
                c = ((i + 0.5) * SPACING, (j + 0.5) * SPACING, Z0 + k * SPACING)
                out.append((c, randomQuaternion(rng)))
    return out


def quaternion(q):
    ori = Quaternion(q[0], q[1], q[2], q[3])
    ori.normalize()
    return ori


def spheropolyModule():
    """Our plugin, imported where a scene needs it: the scripts of benchmarks/peers/ that run under
    a YADE without it (Debian's /usr/bin/yade: levelset.py, potential.py) use only the layout, the
    timing and the output of this module."""
    from yade import spheropoly
    return spheropoly


def yermisDims(aspect=YERMIS_ASPECT, reach=EDGE / 2 + RADIUS):
    """(radius, half length of an arm) of the yermis of aspect R / (R + l/2) whose tips lie at `reach`."""
    radius = aspect * reach
    return radius, reach - radius


def makeBody(shape, center, q):
    spheropoly = spheropolyModule()
    if shape == 'yermis':
        radius, half = yermisDims()
        return spheropoly.yermis(length=2 * half, radius=radius, center=center, orientation=quaternion(q))
    if shape == 'cube':
        return spheropoly.cube(edge=EDGE, radius=RADIUS, center=center, orientation=quaternion(q))
    if shape == 'tetra':
        return spheropoly.tetra(edge=EDGE, radius=RADIUS, center=center, orientation=quaternion(q))
    raise ValueError("shape must be 'cube', 'tetra' or 'yermis' (got %r)" % (shape, ))


def periodicFloor(nx=NX, ny=NY, material=None):
    """Reset, define the material (default: frictionless FrictMat of density 1) and the periodic
    cell; returns (Lx, Ly)."""
    O.reset()
    O.materials.append(material if material is not None else FrictMat(density=DENSITY, frictionAngle=0))
    O.periodic = True
    Lx, Ly = nx * SPACING, ny * SPACING
    O.cell.setBox(Lx, Ly, H)
    return Lx, Ly


def floorHalfWidth(Lx, Ly):
    """Half width of the floor: five periods wide, so that the one periodic image the collider pairs
    with a body always lies under all of it."""
    return 2.5 * max(Lx, Ly)


def buildPile(shape='cube', dt=1e-3, gamma=20.0, verlet=None, bodies=None, nx=NX, ny=NY, nz=NZ, contactSet='unique', balancePeriod=200):
    """The pile in YADE with our bodies; bodies: list of (centre, quaternion) (default: the seeded layout);
    verlet: the collider's verletDist (default: spheropoly.engines' own, 0.1 x the spheroradius);
    balancePeriod: spheropoly.engines' InteractionBalancer period (0: none; it acts on threads only)."""
    spheropoly = spheropolyModule()
    Lx, Ly = periodicFloor(nx, ny)
    # Floor: a fixed plate (spheroradius RADIUS, top face at z = 0). YADE's infinite utils.wall hangs
    # the periodic collider here (doc/peers.md).
    W = floorHalfWidth(Lx, Ly)
    O.bodies.append(spheropoly.polygon([(-W, -W, 0), (W, -W, 0), (W, W, 0), (-W, W, 0)], radius=RADIUS, center=(Lx / 2, Ly / 2, -RADIUS), fixed=True))
    for c, q in (bodies if bodies is not None else layout(nx, ny, nz)):
        O.bodies.append(makeBody(shape, c, q))
    O.engines = spheropoly.engines(gravity=(0, 0, -1), kn=KN, mu=0, gammaN=gamma, verletDist=verlet, withSpheres=False, contactSet=contactSet,
                                   balancePeriod=balancePeriod)
    # The floor is larger than the period: the periodic collider must be told that this is intended.
    O.engines[1].allowBiggerThanPeriod = True
    O.dt = dt


def buildBox(kind, n, cull=True, margin=1.0):
    """The scene of benchmarks/contact_cost.py: N = side^3 bodies (kind 'yade-sphere': YADE spheres of
    radius 0.4 with YADE's own engines; 'one-vertex': our one-vertex bodies of that radius; else
    rounded cubes, core edge 0.5, spheroradius 0.15, with culling `cull` and candidate margin
    `margin`) on a grid of spacing 1 (1.05 in z) in a box of walls, gravity 10, damping 0.3, dt 2e-4."""
    spheropoly = spheropolyModule()
    O.reset()
    O.materials.append(FrictMat(density=1.0, young=1e6, poisson=0.3, frictionAngle=0.4))
    side = int(round(n**(1.0 / 3.0)))
    L = side * 1.0
    for axis in range(3):
        O.bodies.append(utils.wall(0, axis=axis, sense=1))
        if axis < 2:
            O.bodies.append(utils.wall(L, axis=axis, sense=-1))
    k = 0
    for i in range(side):
        for j in range(side):
            for l in range(side):
                c = (0.5 + i, 0.5 + j, 0.5 + 1.05 * l)
                if kind == 'yade-sphere':
                    O.bodies.append(utils.sphere(c, 0.4))
                elif kind == 'one-vertex':
                    O.bodies.append(spheropoly.sphere(0.4, center=c))
                else:
                    O.bodies.append(spheropoly.cube(0.5, 0.15, center=c))
                k += 1
    if kind == 'yade-sphere':
        O.engines = [
            ForceResetter(),
            InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Wall_Aabb()], verletDist=0.04),
            InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), Ig2_Wall_Sphere_ScGeom()], [Ip2_FrictMat_FrictMat_FrictPhys()],
                            [Law2_ScGeom_FrictPhys_CundallStrack()]),
            NewtonIntegrator(gravity=(0, 0, -10), damping=0.3)
        ]
    else:
        O.engines = spheropoly.engines(gravity=(0, 0, -10), damping=0.3, verletDist=0.04, withSpheres=False)
        # All pairs here are small: the threshold would switch the cache off, so force it as asked.
        for f in O.engines[2].geomDispatcher.functors:
            f.cacheMinFeatures = 0
        for f in O.engines[2].geomDispatcher.functors:
            f.cullFeatures = cull
            f.candidateMargin = margin
    O.dt = 2e-4


def contacts():
    """Feature contacts: sum of SpheroPolyGeom.nContacts over real interactions (1 per other real one)."""
    return sum((i.geom.nContacts if hasattr(i.geom, 'nContacts') else 1) for i in O.interactions if i.isReal)


def touchingPairs():
    """Real interactions with at least one contact."""
    return sum(1 for i in O.interactions if i.isReal and (not hasattr(i.geom, 'nContacts') or i.geom.nContacts > 0))


def dynamicBodies():
    return [b for b in O.bodies if b is not None and b.dynamic]


def runTimed(n):
    """Run n steps; returns (wall seconds, CPU seconds of the process) from the start of the first
    step to the end of the last, read inside the simulation thread by two PyRunners (the first
    engine at the first step, the last engine at the last step), while this thread waits in
    O.run(n, True), which sleeps in 40 ms ticks and takes no CPU to speak of. (A thread polling
    O.running instead would take CPU from the OpenMP team when it has every core.)"""
    import __main__
    from yade.wrapper import PyRunner
    if n < 1:
        raise ValueError('runTimed: n must be >= 1 (got %r)' % (n, ))
    marks = []
    __main__._runTimedMark = lambda: marks.append((time.perf_counter(), time.process_time()))
    first, last = O.iter, O.iter + n - 1
    # A PeriodicEngine runs at firstIterRun only if that is > 0; else at its first call (initRun).
    start = PyRunner(command='_runTimedMark()', iterPeriod=1, nDo=1, **(dict(firstIterRun=first) if first > 0 else dict(initRun=True)))
    end = PyRunner(command='_runTimedMark()', iterPeriod=1, nDo=1, **(dict(firstIterRun=last) if last > 0 else dict(initRun=True)))
    engines = list(O.engines)
    O.engines = [start] + engines + [end]
    try:
        O.run(n, True)
    finally:
        O.engines = engines
        del __main__._runTimedMark
    if len(marks) != 2:
        raise RuntimeError('runTimed: the timing marks ran %d times in %d steps, not twice' % (len(marks), n))
    return marks[1][0] - marks[0][0], marks[1][1] - marks[0][1]


def timeWindow(w0, w1, count=contacts):
    """Run to step w0, time the steps w0..w1 (runTimed); returns a dict
    with secondsPerStep, cpuPercent and count() at both ends (mean in 'contacts'; count may return a
    tuple of numbers, averaged item by item)."""
    if O.iter < w0:
        O.run(w0 - O.iter, True)
    c0 = count()
    sec, cpu = runTimed(w1 - w0)
    c1 = count()
    mean = tuple(0.5 * (x + y) for x, y in zip(c0, c1)) if isinstance(c0, tuple) else 0.5 * (c0 + c1)
    return dict(steps=w1 - w0, secondsPerStep=sec / (w1 - w0), cpuPercent=100 * cpu / sec, contactsStart=c0, contactsEnd=c1, contacts=mean)


def stamp():
    """Today's date, recorded inside the JSON (the file names carry no date: a rerun replaces them)."""
    return time.strftime('%Y-%m-%d')


def write(out, name, rows, keys, **meta):
    """rows (list of dicts) into out/name.json (with meta and the command) and out/name.csv (keys);
    returns the path stem."""
    os.makedirs(out, exist_ok=True)
    stem = os.path.join(out, name)
    meta = dict(date=stamp(), command=' '.join(sys.argv), threads=os.environ.get('OMP_NUM_THREADS', ''), **meta)
    with open(stem + '.json', 'w') as f:
        json.dump(dict(meta, rows=rows), f, indent=1)
    with open(stem + '.csv', 'w', newline='') as f:
        w = csv.writer(f, lineterminator='\n')
        w.writerow(keys)
        for r in rows:
            w.writerow([r.get(k, '') for k in keys])
    print('wrote', stem + '.csv', stem + '.json')
    return stem


def pyplot():
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    return plt


def savefig(fig, stem):
    fig.tight_layout()
    fig.savefig(stem + '.png', dpi=110)
    print('wrote', stem + '.png')


def slope(xs, ys):
    """Least-squares slope of log(y) against log(x) (points with x, y > 0)."""
    p = [(math.log(x), math.log(y)) for x, y in zip(xs, ys) if x > 0 and y > 0]
    if len(p) < 2:
        return float('nan')
    mx = sum(a for a, _ in p) / len(p)
    my = sum(b for _, b in p) / len(p)
    den = sum((a - mx)**2 for a, _ in p)
    return sum((a - mx) * (b - my) for a, b in p) / den if den > 0 else float('nan')


def yadeCommand():
    """The YADE launcher that runs this script (build/bin/yade of this tree by default), for child runs."""
    return os.environ.get('SPHEROPOLY_YADE', os.path.join(os.path.dirname(HERE), 'build', 'bin', 'yade'))


def runChild(threads, args):
    """Run this script again in a child `yade -j<threads> -n -x <script> <args> --child-json=PATH`
    (the child writes its result as JSON into PATH); returns the parsed result."""
    with tempfile.NamedTemporaryFile(suffix='.json', delete=False) as tmp:
        path = tmp.name
    cmd = [yadeCommand(), '-j%d' % threads, '-n', '-x', os.path.abspath(sys.argv[0])] + list(args) + ['--child-json=' + path]
    try:
        p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True)
        if p.returncode != 0:
            raise RuntimeError('child %s failed:\n%s' % (' '.join(cmd), p.stdout[-2000:]))
        with open(path) as f:
            return json.load(f)
    finally:
        os.unlink(path)


# ---------------------------------------------------------------- YADE's own peers (benchmarks/peers/levelset.py, potential.py)
def peerArguments(ap, window='2000:2200'):
    """The options the peer scripts share: the timed window, the time steps, the peer's verletDist, the
    pile's size, the resting check's steps, the output folder."""
    ap.add_argument('--window', default=window)
    ap.add_argument('--dt', type=float, default=1e-3)
    ap.add_argument('--stability', default='2e-3', help='comma-separated further time steps, each run and timed the same way')
    ap.add_argument('--verlet', type=float, default=0.05)
    ap.add_argument('--nx', type=int, default=NX)
    ap.add_argument('--ny', type=int, default=NY)
    ap.add_argument('--nz', type=int, default=NZ)
    ap.add_argument('--rest-steps', type=int, default=3000, help='steps of the resting check (0: none)')
    ap.add_argument('--skip-pile', action='store_true')
    ap.add_argument('--out', default=RESULTS)


def peerTimeSteps(a):
    """Set a.w0, a.w1 and a.dts (--dt first, then --stability's) from the parsed options."""
    a.w0, a.w1 = window(a.window)
    a.dts = [a.dt] + [float(s) for s in a.stability.split(',') if s.strip() and float(s) != a.dt]
    return a


def scGeomDepth(i):
    return i.geom.penetrationDepth


def spheroPolyDepth(i):
    """The deepest feature contact of one of our interactions (0 if it has none)."""
    return max(list(i.geom.depths) + [0.0])


def mechanicalEnergy():
    """Kinetic (translation and rotation) plus gravitational (gravity 1 along -z) energy of the dynamic bodies."""
    e = 0.0
    for b in dynamicBodies():
        if b.isClumpMember:
            continue
        st = b.state
        w = st.ori.conjugate() * st.angVel  # in the body's principal frame
        e += 0.5 * st.mass * st.vel.squaredNorm() + 0.5 * sum(st.inertia[k] * w[k]**2 for k in range(3)) + st.mass * st.pos[2]
    return e


def peerStability(energy0, depth=scGeomDepth, energyTolerance=0.01):
    """The peers' stability criterion at the end of a run: every dynamic body's centre finite, above the
    floor's top (z > 0) and below the cell's top, and the mechanical energy (mechanicalEnergy: no friction,
    no damping, so it may only pass into the springs) not above energy0, its value at the start, by more than
    energyTolerance of it. Also records the deepest overlap, depth(i) over the real interactions: in the
    undamped pile it is the depth of the impacts (ours reach 0.18 = 0.73 R by t = 4.4 at dt 1e-3 as at 2e-3,
    the vertex contacts' k_n 1000 against 3 m/s), so it is no criterion."""
    dyn = dynamicBodies()
    zs = [b.state.pos[2] for b in dyn]
    finite = all(math.isfinite(b.state.pos[j]) for b in dyn for j in range(3))
    deepest = max([depth(i) for i in O.interactions if i.isReal] + [0.0])
    drift = mechanicalEnergy() / energy0 - 1 if finite else float('inf')
    return dict(stable=bool(finite and min(zs) > 0 and max(zs) < H and drift < energyTolerance), bodies=len(zs), zmin=min(zs), zmax=max(zs), maxOverlap=deepest,
                energyGain=drift)


PEER_REST_KEYS = [
    'steps', 'force', 'forceSwing', 'weight', 'forceError', 'height', 'heightSwing', 'overlapLaw', 'heightOwnPredicted', 'heightErrorOwn',
    'heightExactPredicted', 'heightErrorExact', 'tiltDegrees', 'contacts', 'speed'
]  # the columns of peerRest's record


def peerRest(bid, kn, lowest, steps, count, members=None):
    """The resting check's run and record: run `steps` steps, the last fifth one at a time, reading the
    force body bid carries (the z component of the contact forces on it, or on its `members` for a clump:
    O.forces after the step; gravity is not in them) and its centre's height
    at each; their means (and the largest departure from the mean) against its weight (gravity 1) and against
    the linear law's height for its own surface (lowest: the depth of its surface below its centre; the floor
    top at z = 0) and for the exact rounded cube (EDGE/2 + RADIUS), less the overlap m g / kn."""
    from yade.minieigenHP import Vector3
    tail = max(1, steps // 5)
    b = O.bodies[bid]
    ori0 = Quaternion(b.state.ori)  # the tilt is measured from it (a clump's frame is its principal axes', not the cube's)
    if steps > tail:
        O.run(steps - tail, True)
    ids = list(members) if members is not None else [bid]
    fs, zs = [], []
    for _ in range(tail):
        O.step()
        fs.append(sum(O.forces.f(j)[2] for j in ids))
        zs.append(b.state.pos[2])
    force, z = sum(fs) / tail, sum(zs) / tail
    weight = b.state.mass * 1.0
    delta = weight / kn
    reach = EDGE / 2 + RADIUS
    return dict(steps=steps, averagedSteps=tail, mass=b.state.mass, force=force, forceSwing=max(abs(f - force) for f in fs) / weight, weight=weight,
                forceError=force / weight - 1, height=z, heightSwing=max(abs(x - z) for x in zs), overlapLaw=delta, heightOwnPredicted=lowest - delta,
                heightErrorOwn=z - (lowest - delta), heightExactPredicted=reach - delta, heightErrorExact=z - (reach - delta),
                tiltDegrees=math.degrees(math.acos(max(-1.0, min(1.0, (b.state.ori * ori0.conjugate() * Vector3(0, 0, 1))[2])))), contacts=count(),
                speed=b.state.vel.norm())
