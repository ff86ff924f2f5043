# encoding: utf-8
"""Rounded cubes (or tetrahedra) falling onto a floor: our spheropolytopes against LAMMPS's BODY
package (body rounded/polyhedron), the same scene built in both codes and timed in one run.

    build/bin/yade -j1 -n -x benchmarks/peers/cubes.py [--window=2000:3000] [--dt=1e-3] [--stability=1e-3,2e-3] [--yade-reps=1]
                   [--shape=cube|tetra] [--verlet=D] [--lmp-skin=0.5] [--gamma=20] [--lmp=/usr/bin/lmp] [--out=benchmarks/results]

Scene: 320 bodies (core edge 1, spheroradius 0.25, density 1) on an 8 x 8 x 5 grid of spacing 2.3
with seeded random orientations, gravity 1 along -z, a plane floor at z = 0, periodic in x and y
(box 18.4 x 18.4), kn = 1000 per feature contact, no friction, viscous normal damping gamma per
feature contact (LAMMPS's c_n), no tangential damping.

For every time step of --stability (the first one is the timed one, --dt) the script
  1. writes a LAMMPS data file and input into --work (default out/peers/, not committed), runs `lmp` as a
     separate process up to the window start, then the window as its own `run` (its "Loop time"
     is LAMMPS's time), then dumps positions and quaternions;
  2. builds the same bodies in YADE, runs up to the window start, times the window
     (benchlib.runTimed: the clocks read inside the simulation thread);
  3. checks stability: LAMMPS's atom count (thermo, lost atoms ignored) and finite thermo; in
     YADE every position finite and inside the cell in z.
Contacts: ours = sum of SpheroPolyGeom.nContacts over real interactions (mean of window start and
end). LAMMPS reports no contact count; its configurations at the window start and end are loaded
into YADE and counted with our definition (same count for both codes' per-contact times).
Writes peers_<shape>s_w<window>[_skin<s>].csv/json into --out (the date inside the .json; a rerun replaces them).
"""
import argparse
import math
import os
import re
import statistics
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(sys.argv[0])), '..'))
from benchlib import (NX, NY, NZ, SPACING, RADIUS, DENSITY, KN, H, layout, makeBody, buildPile, contacts, dynamicBodies, timeWindow, window, options, write)
from yade.wrapper import Omega, FrictMat

O = Omega()


def args():
    ap = argparse.ArgumentParser()
    ap.add_argument('--window', default='2000:3000')
    ap.add_argument('--dt', type=float, default=1e-3)
    ap.add_argument('--stability', default='', help='comma-separated extra time steps run for stability (and timed)')
    ap.add_argument('--shape', default='cube', choices=('cube', 'tetra'))
    ap.add_argument('--verlet', type=float, default=None,
                    help="our collider's verletDist (default: spheropoly.engines' own, 0.1 x the smallest spheroradius = 0.025 here)")
    ap.add_argument(
        '--lmp-skin', type=float, default=None,
        help="LAMMPS's neighbor skin (default: 2R = 0.5, as its examples). Its list cutoff is the two cores' enclosing radii "
        "plus the skin (pair_body_rounded_polyhedron's init_one leaves the rounding out), so a smaller skin leaves pairs in "
        "contact out of the list until the next build: faster, and wrong")
    ap.add_argument('--gamma', type=float, default=20.0, help='normal viscous damping per feature contact (c_n, gammaN)')
    ap.add_argument('--lmp', default='/usr/bin/lmp')
    ap.add_argument('--skip-lammps', action='store_true')
    ap.add_argument(
        '--yade-reps', type=int, default=1, help='time our window this many times (each a fresh run) and report the median: '
        'our time moves by about 10 %% from run to run on a shared machine, LAMMPS\'s by about 3 %%')
    ap.add_argument('--out', default=os.path.join('benchmarks', 'results'))
    ap.add_argument('--work', default=os.path.join('out', 'peers'), help='generated LAMMPS files and logs (not committed)')
    a = options(ap)
    a.w0, a.w1 = window(a.window)
    if a.lmp_skin is None:
        a.lmp_skin = 2 * RADIUS
    a.dts = [a.dt] + [float(s) for s in a.stability.split(',') if s.strip() and float(s) != a.dt]
    if a.yade_reps < 1:
        raise ValueError('--yade-reps must be >= 1 (got %d)' % a.yade_reps)
    return a


def buildYade(a, dt, bodies=None):
    buildPile(a.shape, dt, gamma=a.gamma, verlet=a.verlet, bodies=bodies)


def yadeStable():
    n, bad = 0, 0
    for b in dynamicBodies():
        n += 1
        p = b.state.pos
        if not all(math.isfinite(p[i]) for i in range(3)) or not (-RADIUS < p[2] < H):
            bad += 1
    return n, bad


# ---------------------------------------------------------------- LAMMPS side
def lammpsData(a, path):
    """Data file: the bodies built by our factory, so mass, inertia and vertices are ours
    (vertex displacements from the centroid in the box frame, inertia tensor in the box frame)."""
    O.reset()
    O.materials.append(FrictMat(density=DENSITY, frictionAngle=0))  # else YADE's default material (density 1000)
    rows = []
    for c, q in layout():
        b = makeBody(a.shape, c, q)
        R = b.state.ori.toRotationMatrix()
        I = b.state.inertia
        # box-frame inertia tensor R diag(I) R^T
        T = [[sum(R[r, k] * I[k] * R[s, k] for k in range(3)) for s in range(3)] for r in range(3)]
        verts = [b.state.ori * v for v in b.shape.vertices]
        rows.append((b, T, verts))
    shape = rows[0][0].shape
    edges = [tuple(e) for e in shape.edges]
    faces = [list(f) for f in shape.faces]
    if any(len(f) > 4 for f in faces):
        raise ValueError('LAMMPS rounded/polyhedron allows at most 4 vertices per face')
    nd = 6 + 3 * len(shape.vertices) + 2 * len(edges) + 4 * len(faces) + 1
    L = NX * SPACING
    with open(path, 'w') as f:
        f.write('LAMMPS data: %d rounded %ss (benchmarks/peers/cubes.py)\n\n' % (len(rows), a.shape))
        f.write('%d atoms\n%d bodies\n1 atom types\n\n' % (len(rows), len(rows)))
        f.write('0 %.17g xlo xhi\n0 %.17g ylo yhi\n%.17g %.17g zlo zhi\n\nAtoms\n\n' % (L, NY * SPACING, -1.0, H))
        for n, (b, T, verts) in enumerate(rows):
            p = b.state.pos
            f.write('%d 1 1 %.17g %.17g %.17g %.17g\n' % (n + 1, b.state.mass, p[0], p[1], p[2]))
        f.write('\nBodies\n\n')
        for n, (b, T, verts) in enumerate(rows):
            f.write('%d 3 %d\n%d %d %d\n' % (n + 1, nd, len(verts), len(edges), len(faces)))
            f.write('%.17g %.17g %.17g %.17g %.17g %.17g\n' % (T[0][0], T[1][1], T[2][2], T[0][1], T[0][2], T[1][2]))
            for v in verts:
                f.write('%.17g %.17g %.17g\n' % (v[0], v[1], v[2]))
            for e in edges:
                f.write('%d %d\n' % e)
            for fc in faces:
                f.write(' '.join(str(i) for i in fc + [-1] * (4 - len(fc))) + '\n')
            f.write('%.17g\n' % (2 * RADIUS))  # rounded diameter
    return [r[0].state.ori for r in rows]


LAMMPS_INPUT = """# generated by benchmarks/peers/cubes.py
units        lj
dimension    3
boundary     p p f
atom_style   body rounded/polyhedron 1 8
atom_modify  map array
read_data    {data}

# c_n c_t mu A_ua cut_inner ; k_n k_na (no cohesion: k_na = 0)
pair_style   body/rounded/polyhedron {gamma} 0 0 1 {cutInner}
pair_coeff   * * {kn} 0
comm_modify  vel yes
neighbor     {skin} bin
neigh_modify every 1 delay 0 check yes

timestep     {dt}
fix          1 all nve/body
fix          2 all gravity 1.0 vector 0 0 -1
fix          3 all wall/body/polyhedron {kn} {gamma} 0 zplane 0.0 NULL

compute      zc all property/atom z
compute      zmin all reduce min c_zc
compute      zmax all reduce max c_zc
compute      q all property/atom quatw quati quatj quatk
thermo_style custom step atoms ke pe c_zmin c_zmax
thermo_modify lost ignore norm no flush yes
thermo       100

dump         d0 all custom 1 {work}/lmp_start.dump id x y z c_q[1] c_q[2] c_q[3] c_q[4]
dump_modify  d0 format float %.17g
run          0
undump       d0
run          {w0}
dump         d1 all custom 1 {work}/lmp_w0.dump id x y z c_q[1] c_q[2] c_q[3] c_q[4]
dump_modify  d1 format float %.17g
run          0
undump       d1
print        "WINDOW_BEGIN"
run          {nwin}
print        "WINDOW_END"
dump         d2 all custom 1 {work}/lmp_w1.dump id x y z c_q[1] c_q[2] c_q[3] c_q[4]
dump_modify  d2 format float %.17g
run          0
undump       d2
"""


def readDump(path):
    with open(path) as f:
        lines = f.read().splitlines()
    k = next(i for i, l in enumerate(lines) if l.startswith('ITEM: ATOMS'))
    rows = {}
    for l in lines[k + 1:]:
        v = l.split()
        if len(v) == 8:
            rows[int(v[0])] = [float(x) for x in v[1:]]
    return rows


def qmul(a, b):
    w1, x1, y1, z1 = a
    w2, x2, y2, z2 = b
    return (w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2, w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2, w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
            w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2)


def runLammps(a, dt, work):
    os.makedirs(work, exist_ok=True)
    data = os.path.join(work, 'data.bodies')
    yadeOri = lammpsData(a, data)
    inp = os.path.join(work, 'in.bodies')
    with open(inp, 'w') as f:
        f.write(LAMMPS_INPUT.format(data=data, gamma=a.gamma, kn=KN, cutInner=2 * RADIUS, skin=a.lmp_skin, dt=dt, work=work, w0=a.w0, nwin=a.w1 - a.w0))
    t0 = time.perf_counter()
    p = subprocess.run([a.lmp, '-in', inp, '-log', os.path.join(work, 'log.lammps'), '-screen', 'none'], cwd=work, env=dict(os.environ, OMP_NUM_THREADS='1'),
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True)
    wall = time.perf_counter() - t0
    log = open(os.path.join(work, 'log.lammps')).read()
    res = dict(code='lammps', returncode=p.returncode, wallSeconds=wall)
    # thermo rows: step atoms ke pe zmin zmax
    thermo = []
    for l in log.splitlines():
        v = l.split()
        if len(v) == 6 and re.match(r'^\d+$', v[0]) and re.match(r'^\d+$', v[1]):
            try:
                thermo.append([int(v[0]), int(v[1])] + [float(x) for x in v[2:]])
            except ValueError:
                pass
    res['atomsMin'] = min((t[1] for t in thermo), default=None)
    res['atomsEnd'] = thermo[-1][1] if thermo else None
    res['lastStep'] = thermo[-1][0] if thermo else None
    res['kineticEnd'] = thermo[-1][2] if thermo else None  # translational (thermo ke, norm no)
    res['finite'] = all(all(math.isfinite(x) for x in t[2:]) for t in thermo)
    res['zmin'] = min((t[4] for t in thermo), default=None)
    res['zmax'] = max((t[5] for t in thermo), default=None)
    lost = [t for t in thermo if t[1] < len(yadeOri)]
    res['firstLossStep'] = lost[0][0] if lost else None
    win = log.split('WINDOW_BEGIN', 1)[-1].split('WINDOW_END', 1)[0] if 'WINDOW_BEGIN' in log else ''
    m = re.search(r'Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps', win)
    if m:
        res['loopSeconds'] = float(m.group(1))
        res['steps'] = int(m.group(3))
        res['secondsPerStep'] = res['loopSeconds'] / res['steps']
    m = re.search(r'([0-9.]+)% CPU use', win)
    if m:
        res['cpuPercent'] = float(m.group(1))
    m = re.search(r'Pair\s*\|[^|]*\|[^|]*\|\s*([0-9.eE+-]+)\s*\|', win)
    if m:
        res['pairSeconds'] = float(m.group(1))
    m = re.search(r'Total # of neighbors = (\d+)', win)
    if m:
        res['neighborPairs'] = int(m.group(1))
    res['stable'] = bool(p.returncode == 0 and res['finite'] and res['atomsMin'] == len(yadeOri) and res.get('steps') == a.w1 - a.w0)
    # configurations for the contact count
    confs = []
    try:
        d0 = readDump(os.path.join(work, 'lmp_start.dump'))
        for name in ('lmp_w0.dump', 'lmp_w1.dump'):
            d = readDump(os.path.join(work, name))
            conf = []
            for n in sorted(d):
                x, y, z, qw, qi, qj, qk = d[n]
                q0 = d0[n][3:]
                # world vertex = q(t) q0^-1 (ours at t = 0): the YADE orientation is q(t) q0^-1 q_yade
                qy = yadeOri[n - 1]
                qrel = qmul((qw, qi, qj, qk), (q0[0], -q0[1], -q0[2], -q0[3]))
                conf.append(((x, y, z), qmul(qrel, (qy[3], qy[0], qy[1], qy[2]))))
            confs.append(conf)
    except (OSError, StopIteration, KeyError) as e:
        res['dumpError'] = str(e)
    return res, confs


def countOurs(a, conf):
    """Feature contacts of a configuration (e.g. LAMMPS's) by our definition: one step at dt = 1e-9."""
    buildYade(a, 1e-9, bodies=conf)
    O.run(1, True)
    return contacts()


def runYade(a, dt):
    times = []
    for rep in range(a.yade_reps):  # the same run again: the last one's state is reported, the median time
        buildYade(a, dt)
        res = timeWindow(a.w0, a.w1)
        times.append(res['secondsPerStep'])
    res['secondsPerStepRuns'] = times
    res['secondsPerStep'] = statistics.median(times)
    n, bad = yadeStable()
    zs = [b.state.pos[2] for b in dynamicBodies()]
    ke = sum(0.5 * b.state.mass * b.state.vel.squaredNorm() for b in dynamicBodies())
    res.update(code='yade', kineticEnd=ke, interactions=sum(1 for i in O.interactions if i.isReal), bodies=n, badBodies=bad, zmin=min(zs), zmax=max(zs),
               stable=(bad == 0), deepOverlaps=sum(f.deepOverlaps for f in O.engines[2].geomDispatcher.functors), verletDistUsed=O.engines[1].verletDist)
    return res


def main():
    a = args()
    os.makedirs(a.out, exist_ok=True)
    work = os.path.abspath(a.work)
    rows = []
    for dt in a.dts:
        base = dict(shape=a.shape, bodies=NX * NY * NZ, dt=dt, window='%d:%d' % (a.w0, a.w1), verletDist=a.verlet, lammpsSkin=a.lmp_skin, gamma=a.gamma)
        if not a.skip_lammps:
            lm, confs = runLammps(a, dt, os.path.join(work, '%s_dt%g' % (a.shape, dt)))
            if len(confs) == 2 and lm['stable']:
                lm['contactsStart'] = countOurs(a, confs[0])
                lm['contactsEnd'] = countOurs(a, confs[1])
                lm['contacts'] = 0.5 * (lm['contactsStart'] + lm['contactsEnd'])
            lm.update(base)
            rows.append(lm)
        yd = runYade(a, dt)
        yd.update(base)
        yd['verletDist'] = yd.pop('verletDistUsed')  # the value the collider had (also when the default was taken)
        rows.append(yd)
        if not a.skip_lammps:
            lm = rows[-2]
            for r in (lm, yd):
                if r.get('contacts') and r.get('secondsPerStep'):
                    r['secondsPerContactStep'] = r['secondsPerStep'] / r['contacts']
            if lm.get('secondsPerStep'):
                yd['ratioLammpsPerStep'] = lm['secondsPerStep'] / yd['secondsPerStep']
            if lm.get('secondsPerContactStep') and yd.get('secondsPerContactStep'):
                yd['ratioLammpsPerContact'] = lm['secondsPerContactStep'] / yd['secondsPerContactStep']
        else:
            yd['secondsPerContactStep'] = yd['secondsPerStep'] / max(yd['contacts'], 1)
        for r in rows[-2:] if not a.skip_lammps else rows[-1:]:
            print('%-6s %-5s dt=%-6g window %s: %s us/step, %s contacts, %s us/contact/step, stable=%s %s' %
                  (r['code'], r['shape'], dt, r['window'], '%.1f' %
                   (1e6 * r['secondsPerStep']) if r.get('secondsPerStep') else '-', '%.0f' % r['contacts'] if r.get('contacts') else '-', '%.3f' %
                   (1e6 * r['secondsPerContactStep']) if r.get('secondsPerContactStep') else '-', r['stable'],
                   ('ratio LAMMPS/ours %.1f per step, %.1f per contact' %
                    (r.get('ratioLammpsPerStep', float('nan')), r.get('ratioLammpsPerContact', float('nan'))))
                   if r['code'] == 'yade' and 'ratioLammpsPerStep' in r else ''))
            sys.stdout.flush()
    name = 'peers_%ss_w%d-%d' % (a.shape, a.w0, a.w1) + ('_skin%g' % a.lmp_skin if a.lmp_skin != a.verlet else ''
                                                         )  # (the date is in the .json: a rerun replaces it)
    keys = [
        'code', 'shape', 'bodies', 'dt', 'window', 'verletDist', 'lammpsSkin', 'gamma', 'steps', 'secondsPerStep', 'contacts', 'secondsPerContactStep',
        'ratioLammpsPerStep', 'ratioLammpsPerContact', 'stable', 'atomsMin', 'firstLossStep', 'badBodies', 'zmin', 'zmax', 'kineticEnd', 'neighborPairs',
        'pairSeconds', 'cpuPercent', 'deepOverlaps', 'secondsPerStepRuns'
    ]
    write(a.out, name, rows, keys)


main()
