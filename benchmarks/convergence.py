# encoding: utf-8
"""Accuracy: time step against energy and trajectory error (with the fitted convergence order),
and the pruning stages of the contact search against the force error they introduce, in one run.

    build/bin/yade -j1 -n -x benchmarks/convergence.py [--dts=4e-4,2e-4,1e-4,5e-5] [--duration=1.0]
                   [--parts=timestep,stages] [--out=benchmarks/results]

* timestep: 8 bodies (4 rounded cubes, 4 rounded tetrahedra; edge 0.6, spheroradius 0.1) with
  seeded random velocities and spins in a periodic cell (2.8 wide, no gravity), elastic and
  frictionless (kn = 1e3, no damping), run for --duration at each time step. Energy error: the
  largest |E(t) - E(0)| / E(0) over the steps where no body touches another (E = kinetic energy of
  translation and rotation), with contactSet='paper' (the published sum) and the default 'unique'
  set (the inclusion-exclusion, doc/contact-model.md). During a contact
  E + O.energy['elastPotential'] is also recorded (energyErrorAll), but there leap-frog's
  velocities lag the positions by dt/2, an O(dt) offset that is not an error of the contact. Trajectory error:
  the largest distance of a body's position at the end from the run at the smallest step / 4.
  The order is the least-squares log-log slope.
* stages: the Ig2's pruning (the bounding-sphere/feature culling ``cullFeatures``, the Verlet-style
  candidate cache ``candidateMargin`` used from ``cacheMinFeatures`` features per pair up, the kept
  feature pairs ``termMargin``, which take effect only with the culling) on and off, on the 320-cube pile (benchmarks/benchlib.py, steps --stage-window) and on the rough block
  of benchmarks/scaling.py (200 asperities, 400 steps); each variant runs the whole history from
  the same start. Force error: the largest difference of any body's force or torque at any step
  of the window from the reference (every feature pair tested, no cache), relative to the
  largest reference force (torque). Target: none (the stages only skip work). The rows also give
  the real interactions' cacheRefreshes, termRefreshes and termReuses summed at the end.

Writes convergence_timestep and convergence_stages (.csv/.json/.png) into --out.
"""
import argparse
import math
import os
import random
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(sys.argv[0])))
from benchlib import buildPile, window, options, write, pyplot, savefig, slope
from yade import spheropoly
from yade.spheropoly.experiments.roughblock import RoughBlock
from yade.wrapper import Omega, FrictMat
from yade.minieigenHP import Vector3, Quaternion

O = Omega()
VARIANTS = (  # name, cullFeatures, candidateMargin, cacheMinFeatures, termMargin
    ('reference: no culling, no cache, no kept terms', False, 0.0, 10**9, 0.0),
    ('culling', True, 0.0, 10**9, 0.0),
    ('culling + cache from 64 features, margin 1', True, 1.0, 64, 0.0),
    ('culling + cache forced, margin 1', True, 1.0, 0, 0.0),
    ('culling + cache forced, margin 0.2', True, 0.2, 0, 0.0),
    ('no culling, cache forced, margin 1', False, 1.0, 0, 0.0),
    ('culling + kept terms 0.1', True, 0.0, 10**9, 0.1),
    ('default: culling + cache from 64 features, margin 1 + kept terms 0.1', True, 1.0, 64, 0.1),
    ('culling + cache forced, margin 1 + kept terms 0.1', True, 1.0, 0, 0.1),
    ('culling + cache forced, margin 0.2 + kept terms 0.1', True, 0.2, 0, 0.1),
)


def args():
    ap = argparse.ArgumentParser()
    ap.add_argument('--parts', default='timestep,stages')
    ap.add_argument('--dts', default='4e-4,2e-4,1e-4,5e-5')
    ap.add_argument('--duration', type=float, default=1.0)
    ap.add_argument('--sets', default='paper,unique')
    ap.add_argument('--stage-window', default='2000:2100')
    ap.add_argument('--out', default=os.path.join('benchmarks', 'results'))
    a = options(ap)
    a.parts = [p.strip() for p in a.parts.split(',') if p.strip()]
    bad = [p for p in a.parts if p not in ('timestep', 'stages')]
    if bad:
        raise ValueError('--parts: unknown part(s) %s (known: timestep, stages)' % bad)
    try:
        a.dtList = sorted((float(s) for s in a.dts.split(',') if s.strip()), reverse=True)
    except ValueError:
        raise ValueError('--dts must be comma-separated numbers (got %r)' % a.dts)
    if len(a.dtList) < 2 or min(a.dtList) <= 0:
        raise ValueError('--dts needs at least two positive time steps (got %r)' % a.dts)
    if not a.duration > 0:
        raise ValueError('--duration must be > 0 (got %r)' % a.duration)
    a.sets = [s.strip() for s in a.sets.split(',') if s.strip()]
    a.w0, a.w1 = window(a.stage_window)
    return a


# ------------------------------------------------------------------ time step
def elasticScene(dt, contactSet):
    O.reset()
    O.materials.append(FrictMat(density=1.0, frictionAngle=0))
    O.periodic = True
    O.cell.setBox(2.8, 2.8, 2.8)
    rng = random.Random(7)
    for k in range(8):
        c = (0.7 + 1.4 * (k % 2), 0.7 + 1.4 * ((k // 2) % 2), 0.7 + 1.4 * (k // 4))
        ori = Quaternion(Vector3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)).normalized(), rng.uniform(0, math.pi))
        b = (spheropoly.cube if k % 2 == 0 else spheropoly.tetra)(0.6, 0.1, center=c, orientation=ori)
        b.state.vel = Vector3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1))
        b.state.angVel = Vector3(rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2))
        O.bodies.append(b)
    O.engines = spheropoly.engines(gravity=(0, 0, 0), kn=1e3, mu=0, gammaN=0, verletDist=0.02, withSpheres=False, contactSet=contactSet)
    O.trackEnergy = True
    O.dt = dt


def kinetic():
    e = 0.0
    for b in O.bodies:
        R = b.state.ori.toRotationMatrix()
        w = R.transpose() * b.state.angVel
        I = b.state.inertia
        e += 0.5 * b.state.mass * b.state.vel.squaredNorm() + 0.5 * (I[0] * w[0]**2 + I[1] * w[1]**2 + I[2] * w[2]**2)
    return e


def energy():
    d = O.energy.items()
    return kinetic() + dict(d).get('elastPotential', 0.0)


def runElastic(dt, contactSet, duration):
    elasticScene(dt, contactSet)
    E0 = energy()
    free, every, contactSteps = 0.0, 0.0, 0
    for _ in range(int(round(duration / dt))):
        O.step()
        e = abs(energy() - E0) / E0
        touching = any(i.isReal and i.geom.nContacts > 0 for i in O.interactions)
        contactSteps += touching
        every = max(every, e)
        if not touching:
            free = max(free, e)
    return dict(energyError=free, energyErrorAll=every, contactSteps=contactSteps, positions=[Vector3(b.state.pos) for b in O.bodies])


def partTimestep(a):
    rows = []
    meta = {}
    for cs in a.sets:
        ref = runElastic(a.dtList[-1] / 4, cs, a.duration)
        res = []
        for dt in a.dtList:
            r = runElastic(dt, cs, a.duration)
            traj = max((p - q).norm() for p, q in zip(r['positions'], ref['positions']))
            row = dict(contactSet=cs, dt=dt, steps=int(round(a.duration / dt)), energyError=r['energyError'], energyErrorAll=r['energyErrorAll'],
                       trajectoryError=traj, contactFraction=r['contactSteps'] / float(int(round(a.duration / dt))), referenceDt=a.dtList[-1] / 4)
            res.append(row)
            print('%-6s dt=%-8g energy error %.3e (%.3e counting steps in contact), trajectory error %.3e (contact in %.0f %% of steps)' %
                  (cs, dt, row['energyError'], row['energyErrorAll'], traj, 100 * row['contactFraction']))
            sys.stdout.flush()
        oe = slope([r['dt'] for r in res], [r['energyError'] for r in res])
        ot = slope([r['dt'] for r in res], [r['trajectoryError'] for r in res])
        for r in res:
            r['energyOrder'], r['trajectoryOrder'] = oe, ot
        meta[cs] = dict(energyOrder=oe, trajectoryOrder=ot)
        print('%-6s fitted order: energy %.2f, trajectory %.2f' % (cs, oe, ot))
        rows += res
    keys = ['contactSet', 'dt', 'steps', 'energyError', 'energyErrorAll', 'trajectoryError', 'energyOrder', 'trajectoryOrder', 'contactFraction', 'referenceDt']
    ig2 = [f for f in O.engines[2].geomDispatcher.functors if hasattr(f, 'termMargin')][0]  # the engines' defaults, as run
    stem = write(
        a.out, 'convergence_timestep', rows, keys, duration=a.duration, orders=meta,
        ig2=dict(cullFeatures=ig2.cullFeatures, candidateMargin=ig2.candidateMargin, cacheMinFeatures=ig2.cacheMinFeatures, termMargin=ig2.termMargin,
                 handoverBlend=ig2.handoverBlend))
    plt = pyplot()
    fig, ax = plt.subplots(1, 2, figsize=(8, 3.4))
    for k, cs in enumerate(a.sets):
        rs = [r for r in rows if r['contactSet'] == cs]
        st = '-' if cs == 'paper' else '--'
        ax[0].loglog([r['dt'] for r in rs], [r['energyError'] for r in rs], 'o' + st, color='C%d' % k, label="%s (order %.2f)" % (cs, meta[cs]['energyOrder']))
        ax[1].loglog([r['dt'] for r in rs], [r['trajectoryError'] for r in rs], 'o' + st, color='C%d' % k,
                     label="%s (order %.2f)" % (cs, meta[cs]['trajectoryOrder']))
    ax[0].set_ylabel('max |E - E0| / E0 (no contact)')
    ax[1].set_ylabel('max position error at t = %g' % a.duration)
    for x in ax:
        x.set_xlabel('time step')
        x.legend(fontsize=7)
    fig.suptitle('8 elastic frictionless bodies (cubes, tetrahedra), periodic cell', fontsize=10)
    savefig(fig, stem)


# ------------------------------------------------------------------ pruning stages
def configure(cull, margin, cacheMin, termMargin):
    for f in O.engines[2].geomDispatcher.functors:
        if hasattr(f, 'cullFeatures'):
            f.cullFeatures, f.candidateMargin, f.cacheMinFeatures, f.termMargin = cull, margin, cacheMin, termMargin


def forces():
    out = []
    for b in O.bodies:
        out.append((Vector3(O.forces.f(b.id)), Vector3(O.forces.t(b.id))))
    return out


def record(w0, w1):
    """Run to step w0, then step to w1 recording every body's force and torque; (records, seconds per step, contacts)."""
    if w0 > O.iter:  # (O.run(0) would run for ever)
        O.run(w0 - O.iter, True)
    rec = []
    t = 0.0
    for _ in range(w1 - w0):
        t0 = time.perf_counter()
        O.step()
        t += time.perf_counter() - t0
        rec.append(forces())
    c = sum(i.geom.nContacts for i in O.interactions if i.isReal)
    return rec, t / (w1 - w0), c


def compare(rec, ref):
    fmax = max(f.norm() for step in ref for f, _ in step) or 1.0
    tmax = max(t.norm() for step in ref for _, t in step) or 1.0
    df = max((f - g).norm() for s, r in zip(rec, ref) for (f, _), (g, _) in zip(s, r))
    dt = max((t - u).norm() for s, r in zip(rec, ref) for (_, t), (_, u) in zip(s, r))
    return df / fmax, dt / tmax


def partStages(a):

    def pileScene():
        buildPile('cube', 1e-3)
        return a.w0, a.w1

    def roughScene():
        rb = RoughBlock(asperities=200, speed=0.5, settleTime=0.2, quiet=True)
        rb.build()
        rb.tipStart, rb.recordPeriod = 0.0, 10**9  # pulled from the start: sliding during the window
        return 0, 400

    rows = []
    for scene, build in (('320-cube pile', pileScene), ('rough block, 200 asperities', roughScene)):
        ref = None
        for name, cull, margin, cacheMin, termMargin in VARIANTS:
            w0, w1 = build()
            configure(cull, margin, cacheMin, termMargin)
            rec, sec, c = record(w0, w1)
            if ref is None:
                ref, refSec = rec, sec
            ef, et = compare(rec, ref)
            real = [i.geom for i in O.interactions if i.isReal]
            counts = {k: sum(getattr(g, k, 0) for g in real) for k in ('cacheRefreshes', 'termRefreshes', 'termReuses')}
            rows.append(
                dict(scene=scene, variant=name, cullFeatures=cull, candidateMargin=margin, cacheMinFeatures=cacheMin, termMargin=termMargin,
                     window='%d:%d' % (w0, w1), forceError=ef, torqueError=et, secondsPerStep=sec, ratioToReference=sec / refSec, contactsEnd=c,
                     cacheRefreshesEnd=counts['cacheRefreshes'], termRefreshesEnd=counts['termRefreshes'], termReusesEnd=counts['termReuses']))
            print('%-28s %-52s force error %.2e, torque error %.2e, %8.1f us/step (x%.2f of the reference), kept terms refreshed %d / replayed %d' %
                  (scene, name, ef, et, 1e6 * sec, sec / refSec, counts['termRefreshes'], counts['termReuses']))
            sys.stdout.flush()
    keys = [
        'scene', 'variant', 'cullFeatures', 'candidateMargin', 'cacheMinFeatures', 'termMargin', 'window', 'forceError', 'torqueError', 'secondsPerStep',
        'ratioToReference', 'contactsEnd', 'cacheRefreshesEnd', 'termRefreshesEnd', 'termReusesEnd'
    ]
    stem = write(a.out, 'convergence_stages', rows, keys)
    plt = pyplot()
    scenes = sorted(set(r['scene'] for r in rows), key=[r['scene'] for r in rows].index)
    fig, ax = plt.subplots(1, len(scenes), figsize=(10, 4.8), sharey=True)
    for x, sc in zip(ax, scenes):
        rs = [r for r in rows if r['scene'] == sc]
        y = range(len(rs))
        x.barh(y, [r['ratioToReference'] for r in rs], color=['C2' if r['forceError'] == 0 and r['torqueError'] == 0 else 'C3' for r in rs])
        for k, r in enumerate(rs):
            x.annotate(' x%.3g, force err %.1e' % (r['ratioToReference'], max(r['forceError'], r['torqueError'])), (r['ratioToReference'], k), va='center',
                       fontsize=7)
        x.set_xscale('log')  # the stages span two to three decades
        x.set_xlim(0.5 * min(r['ratioToReference'] for r in rs), 8 * max(r['ratioToReference'] for r in rs))
        x.set_xlabel('time per step / reference (green: forces identical)', fontsize=8)
        x.set_title(sc, fontsize=9)
    ax[0].set_yticks(list(range(len(VARIANTS))))
    ax[0].set_yticklabels([v[0] for v in VARIANTS], fontsize=7)
    ax[0].invert_yaxis()
    savefig(fig, stem)


def main():
    a = args()
    if 'timestep' in a.parts:
        partTimestep(a)
    if 'stages' in a.parts:
        partStages(a)


main()
