# encoding: utf-8
"""Scaling of our engine loop: time per step against body count, against feature count, and one
against two OpenMP threads, in one run.

    build/bin/yade -j1 -n -x benchmarks/scaling.py [--bodies=100,300,1000,3000] [--asperities=50,100,200,400]
                   [--feature-steps=60] [--feature-reps=3]
                   [--threads=1,2] [--thread-reps=1] [--balance-periods=200,0] [--thread-bodies=320] [--loop-forces=sums] [--sphere-bodies=1000]
                   [--sphere-window=10000:13000]
                   [--parts=bodies,features,threads,order] [--term-margins=0.1,0.3] [--order-steps=2000,3000,6000,10000]
                   [--out=benchmarks/results]

* bodies: the cube pile of benchmarks/peers/cubes.py (benchmarks/benchlib.py) at fixed density
  (the same grid spacing, 5 layers, the periodic cell widened: N rounded to nx x ny x 5), timed
  over --window; time per step, per body and per feature contact.
* features: a rough block on a rough base (spheropoly.experiments.roughblock.RoughBlock, the
  paper's plates: asperity edges on a square face; the base has the same asperity density over a
  longer face), settled under its load and pulled at --speed; timed over --feature-reps
  consecutive windows of --feature-steps, the median window reported. The
  cost must follow the touching feature contacts (sum of nContacts), not the product of the two
  bodies' feature counts: the fitted log-log slopes of time per step against each are reported.
* threads: the 320-cube pile (steps --window) and, as the peer, YADE's own spheres (the
  'yade-sphere' scene of benchmarks/contact_cost.py, --sphere-bodies in a box, timed over
  --sphere-window after settling) in child processes `yade -jN` (this script with --parts=pile or
  --parts=spheres), --thread-reps rounds interleaved (1, 2, 1, 2, ...); the pile once for every
  InteractionBalancer period of --balance-periods (0: without the balancer, the container in
  YADE's own order), every body count of --thread-bodies and every way of --loop-forces (sums:
  SpheroPolyInteractionLoop sums the law's forces per thread, the default; calls: its
  threadForces off, the law calls O.forces at every pair as under YADE's InteractionLoop), as
  separate scenes of the same run;
  the speed-up is the median
  time(1 thread) / median time(N threads) of each scene (and the same from the fastest round of
  each count), with each engine's time per step (O.timingEnabled). The machine's 2 cores are
  shared: read the ratio as a bound.

* order (not in the default parts): where the contacts sit in YADE's interaction container, the
  order InteractionLoop's guided schedule deals out (its first thread takes the first 1/N at
  once): the pile's contacts in each eighth of the container at --order-steps, in YADE's own order
  (a run without the balancer), then in a second run after InteractionBalancer.balance() at each
  of those steps.

Writes scaling_bodies, scaling_features, scaling_threads, scaling_order (.csv/.json/.png) into --out
(scaling_margins with --term-margins; scaling_threads_<N>-<M> when --thread-bodies is not 320), so
that a rerun replaces them; the date is inside the .json.
"""
import argparse
import json
import math
import os
import statistics
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(sys.argv[0])))
from benchlib import NZ, buildPile, buildBox, timeWindow, window, intList, options, write, pyplot, savefig, slope, runChild
from yade import spheropoly
from yade.spheropoly.experiments.roughblock import RoughBlock
from yade.wrapper import Omega

O = Omega()


def args():
    ap = argparse.ArgumentParser()
    ap.add_argument('--parts', default='bodies,features,threads')
    ap.add_argument('--bodies', default='100,300,1000,3000')
    ap.add_argument('--window', default='2000:2200')
    ap.add_argument('--asperities', default='50,100,200,400')
    ap.add_argument('--feature-steps', type=int, default=60)
    ap.add_argument('--feature-reps', type=int, default=3, help='consecutive windows of --feature-steps; the median window is reported')
    ap.add_argument('--feature-settle', type=float, default=0.03, help='time under the load before the timed steps (the block touches after about 0.01)')
    ap.add_argument('--speed', type=float, default=0.5, help='spring-tip speed of the rough block')
    ap.add_argument(
        '--term-margins', default='', help="features: instead of the scan, time each asperity count's block at these Ig2.termMargin "
        "values (comma-separated), window by window in turn on the same sliding block; writes scaling_margins")
    ap.add_argument('--threads', default='1,2')
    ap.add_argument('--thread-reps', type=int, default=1, help='rounds of the thread counts (interleaved); the median per count is reported')
    ap.add_argument('--balance-periods', default='200,0', help="threads: the pile with each of these InteractionBalancer periods (0: none), as separate scenes")
    ap.add_argument('--thread-bodies', default='320', help='threads: the pile at each of these body counts (rounded to nx x ny x 5, as --bodies)')
    ap.add_argument('--balance-period', type=int, default=200, help='(internal) the period of a --parts=pile child')
    ap.add_argument('--loop-forces', default='sums',
                    help="threads: the pile with the law's forces summed per thread (sums) and/or added to O.forces at every pair (calls), as separate scenes")
    ap.add_argument('--loop-force', default='sums', help='(internal) the loop forces of a --parts=pile child')
    ap.add_argument('--sphere-bodies', type=int, default=1000, help="YADE spheres of the threads part's peer (contact_cost.py's 'yade-sphere' scene)")
    ap.add_argument('--sphere-window', default='10000:13000', help='steps of the spheres timed (after settling from step 0)')
    ap.add_argument('--order-steps', default='2000,3000,6000,10000', help='order: the steps where the contacts in the container are counted')
    ap.add_argument('--child-json', default='', help='(internal) where a --parts=pile child writes its timing')
    ap.add_argument('--out', default=os.path.join('benchmarks', 'results'))
    a = options(ap)
    a.parts = [p.strip() for p in a.parts.split(',') if p.strip()]
    bad = [p for p in a.parts if p not in ('bodies', 'features', 'threads', 'order', 'pile', 'spheres')]
    if bad:
        raise ValueError('--parts: unknown part(s) %s (known: bodies, features, threads, order)' % bad)
    a.orderSteps = sorted(intList(a.order_steps, '--order-steps'))
    a.w0, a.w1 = window(a.window)
    a.ns = intList(a.bodies, '--bodies', minimum=NZ)
    a.asp = intList(a.asperities, '--asperities', minimum=1)
    a.nthreads = intList(a.threads, '--threads')
    a.s0, a.s1 = window(a.sphere_window)
    a.periods = intList(a.balance_periods, '--balance-periods', minimum=0)
    a.threadBodies = intList(a.thread_bodies, '--thread-bodies', minimum=NZ)
    a.loopForces = [x.strip() for x in a.loop_forces.split(',') if x.strip()]
    if not a.loopForces or any(x not in ('sums', 'calls') for x in a.loopForces + [a.loop_force]):
        raise ValueError("--loop-forces must list sums and/or calls (got %r)" % a.loop_forces)
    if a.balance_period < 0:
        raise ValueError('--balance-period must be >= 0 (got %d)' % a.balance_period)
    if a.thread_reps < 1 or a.sphere_bodies < 1:
        raise ValueError('--thread-reps and --sphere-bodies must be >= 1 (got %d, %d)' % (a.thread_reps, a.sphere_bodies))
    if a.feature_steps < 1 or a.feature_reps < 1 or not a.feature_settle > 0:
        raise ValueError('--feature-steps and --feature-reps must be >= 1 and --feature-settle > 0 (got %d, %d, %r)' %
                         (a.feature_steps, a.feature_reps, a.feature_settle))
    return a


def grid(n):
    """nx, ny with nx x ny x 5 closest to n."""
    layer = max(1, int(round(n / float(NZ))))
    nx = max(1, int(round(layer**0.5)))
    ny = max(1, int(round(layer / float(nx))))
    return nx, ny


ENGINES = (('ForceResetter', 'forces'), (('InsertionSortCollider', 'SpheroPolyCollider'), 'collider'),
           (('InteractionLoop', 'SpheroPolyInteractionLoop'), 'interactions'), ('InteractionBalancer', 'balancer'), ('NewtonIntegrator',
                                                                                                                     'newton'))  # (class name or names, key)


def timedEngines(w0, w1):
    """timeWindow(w0, w1) with O.timingEnabled over the window only: adds each engine's time per step
    (seconds; keys of ENGINES, e.g. 'newtonPerStep')."""
    if O.iter < w0:
        O.run(w0 - O.iter, True)
    O.timingEnabled = True
    for e in O.engines:
        e.execTime = 0
    r = timeWindow(w0, w1)
    O.timingEnabled = False
    for name, key in ENGINES:
        names = name if isinstance(name, tuple) else (name, )
        r[key + 'PerStep'] = sum(e.execTime for e in O.engines if e.__class__.__name__ in names) * 1e-9 / r['steps']
    return r


def pileName(period, bodies=320, forces='sums'):
    name = 'cube pile' if bodies == 320 else '%d-cube pile' % bodies
    name = name if period == 200 else name + ', no balancer' if period == 0 else name + ', balancer %d' % period
    return name if forces == 'sums' else name + ', forces per call'


def pile(a, nx=8, ny=8, engines=False):
    buildPile('cube', 1e-3, nx=nx, ny=ny, balancePeriod=a.balance_period)
    O.engines[2].threadForces = (a.loop_force == 'sums')
    r = (timedEngines if engines else timeWindow)(a.w0, a.w1)
    r.update(scene=pileName(a.balance_period, nx * ny * NZ, a.loop_force), loopForces=a.loop_force, bodies=nx * ny * NZ, nx=nx, ny=ny,
             window='%d:%d' % (a.w0, a.w1), threads=O.numThreads, balancePeriod=a.balance_period)
    r['secondsPerBodyStep'] = r['secondsPerStep'] / r['bodies']
    r['secondsPerContactStep'] = r['secondsPerStep'] / max(r['contacts'], 1)
    return r


def partBodies(a):
    rows = []
    for n in a.ns:
        nx, ny = grid(n)
        r = pile(a, nx, ny)
        rows.append(r)
        print('bodies %5d (%dx%dx%d): %9.1f us/step, %7.0f contacts, %.3f us/body/step, %.3f us/contact/step' %
              (r['bodies'], nx, ny, NZ, 1e6 * r['secondsPerStep'], r['contacts'], 1e6 * r['secondsPerBodyStep'], 1e6 * r['secondsPerContactStep']))
        sys.stdout.flush()
    s = slope([r['bodies'] for r in rows], [r['secondsPerStep'] for r in rows])
    print('fitted slope of log(time per step) against log(bodies): %.2f' % s)
    keys = ['bodies', 'nx', 'ny', 'window', 'steps', 'secondsPerStep', 'contacts', 'secondsPerBodyStep', 'secondsPerContactStep', 'cpuPercent']
    stem = write(a.out, 'scaling_bodies', rows, keys, slopeTimeVsBodies=s)
    plt = pyplot()
    fig, ax = plt.subplots(1, 2, figsize=(8, 3.4))
    N = [r['bodies'] for r in rows]
    ax[0].loglog(N, [1e3 * r['secondsPerStep'] for r in rows], 'o-')
    ax[0].loglog(N, [1e3 * rows[0]['secondsPerStep'] * n / N[0] for n in N], ':', color='gray', label='linear')
    ax[0].set_xlabel('bodies')
    ax[0].set_ylabel('ms per step')
    ax[0].set_title('slope %.2f' % s, fontsize=9)
    ax[0].legend(fontsize=8)
    ax[1].semilogx(N, [1e6 * r['secondsPerBodyStep'] for r in rows], 'o-', label='per body')
    ax[1].semilogx(N, [1e6 * r['secondsPerContactStep'] for r in rows], 's-', label='per feature contact')
    ax[1].set_xlabel('bodies')
    ax[1].set_ylabel('µs per step')
    ax[1].set_ylim(bottom=0)
    ax[1].legend(fontsize=8)
    fig.suptitle('cube pile at fixed density, steps %s' % rows[0]['window'], fontsize=10)
    savefig(fig, stem)


def features(body):
    s = body.shape
    return len(s.vertices) + len(s.edges) + len(s.faces)


def settledBlock(a, n):
    rb = RoughBlock(asperities=n, speed=a.speed, travel=1.0, settleTime=a.feature_settle, quiet=True)
    rb.build()
    rb.settle()
    rb.tipStart, rb.recordPeriod = O.time, 10**9
    return rb


def partMargins(a):
    """The kept terms' margin on the rough block: after settling, windows of --feature-steps timed at
    each margin in turn (--feature-reps rounds), so that every margin sees the same sliding."""
    margins = [float(m) for m in a.term_margins.split(',') if m.strip()]
    if not margins or not all(m >= 0 and math.isfinite(m) for m in margins):
        raise ValueError('--term-margins must be comma-separated margins >= 0 (got %r)' % a.term_margins)
    rows = []
    for n in a.asp:
        rb = settledBlock(a, n)
        ig2s = [f for f in O.engines[2].geomDispatcher.functors if hasattr(f, 'termMargin')]
        times = {m: [] for m in margins}
        for k in range(a.feature_reps):
            for m in margins:
                for f in ig2s:
                    f.termMargin = m
                times[m].append(timeWindow(O.iter, O.iter + a.feature_steps)['secondsPerStep'])
        for m in margins:
            t = statistics.median(times[m])
            rows.append(
                dict(asperities=n, termMargin=m, steps=a.feature_steps, rounds=a.feature_reps, secondsPerStep=t,
                     secondsPerStepWindows=' '.join('%.4g' % x for x in times[m])))
            print('asperities %4d, termMargin %.2f: %8.1f us/step (median of %d windows: %s)' %
                  (n, m, 1e6 * t, len(times[m]), rows[-1]['secondsPerStepWindows']))
        sys.stdout.flush()
    write(a.out, 'scaling_margins', rows, ['asperities', 'termMargin', 'steps', 'rounds', 'secondsPerStep', 'secondsPerStepWindows'])


def partFeatures(a):
    rows = []
    for n in a.asp:
        rb = settledBlock(a, n)
        base, block = O.bodies[rb.baseId], O.bodies[rb.blockId]

        def touching():
            i = O.interactions[rb.baseId, rb.blockId] if O.interactions.has(rb.baseId, rb.blockId) else None
            return i.geom.nContacts if i is not None and i.isReal else 0

        windows = [timeWindow(O.iter, O.iter + a.feature_steps, count=touching) for k in range(a.feature_reps)]
        r = sorted(windows, key=lambda w: w['secondsPerStep'])[len(windows) // 2]  # the median window (a shared machine's load comes in bursts)
        r['secondsPerStepWindows'] = ' '.join('%.4g' % w['secondsPerStep'] for w in windows)
        r.update(asperities=n, baseAsperities=rb.nBase, blockFeatures=features(block), baseFeatures=features(base))
        r['featureProduct'] = r['blockFeatures'] * r['baseFeatures']
        r['cpuSecondsPerStep'] = r['secondsPerStep'] * r['cpuPercent'] / 100  # the process's CPU time: robust to a shared machine's load
        r['secondsPerContactStep'] = r['secondsPerStep'] / max(r['contacts'], 1)
        f = O.engines[2].geomDispatcher.functors[0]
        r['cacheMinFeatures'], r['candidateMargin'] = f.cacheMinFeatures, f.candidateMargin
        rows.append(r)
        print('asperities %4d (base %4d): %6d x %6d features, %7.1f touching contacts, %9.1f us/step (CPU %.1f), %.3f us/contact/step' %
              (n, rb.nBase, r['blockFeatures'], r['baseFeatures'], r['contacts'], 1e6 * r['secondsPerStep'], 1e6 * r['cpuSecondsPerStep'],
               1e6 * r['secondsPerContactStep']))
        sys.stdout.flush()
    sC = slope([r['contacts'] for r in rows], [r['secondsPerStep'] for r in rows])
    sP = slope([r['featureProduct'] for r in rows], [r['secondsPerStep'] for r in rows])
    sF = slope([r['blockFeatures'] + r['baseFeatures'] for r in rows], [r['secondsPerStep'] for r in rows])
    sU = slope([r['contacts'] for r in rows], [r['cpuSecondsPerStep'] for r in rows])
    print('fitted log-log slopes of time per step: %.2f against touching contacts, %.2f against the product of feature counts, '
          '%.2f against their sum; of CPU time per step: %.2f against touching contacts' % (sC, sP, sF, sU))
    keys = [
        'asperities', 'baseAsperities', 'blockFeatures', 'baseFeatures', 'featureProduct', 'steps', 'secondsPerStep', 'contacts', 'secondsPerContactStep',
        'cacheMinFeatures', 'candidateMargin', 'cpuPercent', 'cpuSecondsPerStep', 'secondsPerStepWindows'
    ]
    stem = write(a.out, 'scaling_features', rows, keys, slopeVsContacts=sC, slopeVsFeatureProduct=sP, slopeVsFeatureSum=sF, slopeCpuVsContacts=sU,
                 speed=a.speed)
    plt = pyplot()
    fig, ax = plt.subplots(1, 2, figsize=(8, 3.4))
    A = [r['asperities'] for r in rows]
    ax[0].loglog(A, [1e3 * r['secondsPerStep'] for r in rows], 'o-', label='time per step [ms]')
    ax[0].loglog(A, [r['contacts'] for r in rows], 's-', label='touching feature contacts')
    ax[0].loglog(A, [1e3 * rows[0]['secondsPerStep'] * r['featureProduct'] / rows[0]['featureProduct'] for r in rows], ':', color='gray',
                 label='∝ product of feature counts')
    ax[0].set_xlabel('asperities on the block')
    ax[0].legend(fontsize=7)
    ax[0].set_title('slopes: %.2f vs contacts, %.2f vs product' % (sC, sP), fontsize=9)
    ax[1].semilogx(A, [1e6 * r['secondsPerContactStep'] for r in rows], 'o-')
    ax[1].set_xlabel('asperities on the block')
    ax[1].set_ylabel('µs per touching contact per step')
    ax[1].set_ylim(bottom=0)
    fig.suptitle('rough block sliding on a rough base (2 bodies)', fontsize=10)
    savefig(fig, stem)


def spheres(a):
    """The peer of the threads part: YADE's spheres with YADE's engines (contact_cost.py's scene)."""
    buildBox('yade-sphere', a.sphere_bodies)
    r = timedEngines(a.s0, a.s1)
    r.update(scene='YADE spheres', bodies=len(O.bodies) - 5, window='%d:%d' % (a.s0, a.s1), threads=O.numThreads)
    return r


def contactsByEighth():
    """The feature contacts of the interactions in each eighth of the container, in its order."""
    L = O.interactions.all(False)
    c = [i.geom.nContacts if i.isReal and hasattr(i.geom, 'nContacts') else 0 for i in L]
    return len(L), [sum(c[k * len(c) // 8:(k + 1) * len(c) // 8]) for k in range(8)]


def partOrder(a):
    from yade.wrapper import InteractionBalancer
    rows = []
    for balanced in (False, True):
        buildPile('cube', 1e-3, balancePeriod=0)
        for step in a.orderSteps:
            O.run(step - O.iter, True)
            if balanced:
                InteractionBalancer().balance()
            n, eighths = contactsByEighth()
            total = max(sum(eighths), 1)
            rows.append(
                dict(order='balanced' if balanced else "YADE's", step=step, interactions=n, contacts=sum(eighths), firstHalf=sum(eighths[:4]) / float(total),
                     **{'eighth%d' % (k + 1): eighths[k]
                        for k in range(8)}))
            print('%-9s step %5d: %4d interactions, contacts by eighth of the container %s, %.0f %% in the first half' %
                  (rows[-1]['order'], step, n, eighths, 100 * rows[-1]['firstHalf']))
            sys.stdout.flush()
    keys = ['order', 'step', 'interactions', 'contacts', 'firstHalf'] + ['eighth%d' % (k + 1) for k in range(8)]
    stem = write(a.out, 'scaling_order', rows, keys)
    plt = pyplot()
    fig, ax = plt.subplots(1, 2, figsize=(9, 3.4), sharey=True)
    for k, order in enumerate(("YADE's", 'balanced')):
        for r in (r for r in rows if r['order'] == order):
            total = max(r['contacts'], 1)
            ax[k].plot(range(1, 9), [100.0 * r['eighth%d' % (j + 1)] / total for j in range(8)], 'o-', label='step %d' % r['step'])
        ax[k].axhline(12.5, color='gray', lw=0.8)
        ax[k].axvline(4.5, color='gray', lw=0.8, ls=':')
        ax[k].set_xlabel('eighth of the interaction container')
        ax[k].set_title("YADE's own order" if k == 0 else 'after InteractionBalancer.balance()', fontsize=9)
    ax[0].set_ylabel('% of the contacts')
    ax[1].legend(fontsize=7)
    fig.suptitle('cube pile: where the contacts sit in the order InteractionLoop deals out (guided: the first half to one thread of two)', fontsize=9)
    savefig(fig, stem)


def partThreads(a):
    children = []
    for n in a.threadBodies:
        nx, ny = grid(n)
        children += [(pileName(p, nx * ny * NZ,
                               f), ['--parts=pile',
                                    '--window=%d:%d' % (a.w0, a.w1),
                                    '--balance-period=%d' % p,
                                    '--thread-bodies=%d' % n, '--loop-force=' + f]) for p in a.periods for f in a.loopForces]
    children.append(('YADE spheres', ['--parts=spheres', '--sphere-bodies=%d' % a.sphere_bodies, '--sphere-window=%d:%d' % (a.s0, a.s1)]))
    rows = []
    for rep in range(a.thread_reps):
        for n in a.nthreads:
            for scene, extra in children:
                r = runChild(n, extra)
                r['rep'] = rep
                rows.append(r)
                print(
                    '%-22s threads %d (round %d): %9.1f us/step (interactions %.1f, newton %.1f, collider %.1f, balancer %.1f), %7.0f contacts (cpu %.0f %%)' %
                    (scene, r['threads'], rep, 1e6 * r['secondsPerStep'], 1e6 * r['interactionsPerStep'], 1e6 * r['newtonPerStep'], 1e6 * r['colliderPerStep'],
                     1e6 * r['balancerPerStep'], r['contacts'], r['cpuPercent']))
                sys.stdout.flush()
    engineKeys = [key + 'PerStep' for _, key in ENGINES]
    summary = []
    for scene, _ in children:
        byN = {n: [r for r in rows if r['scene'] == scene and r['threads'] == n] for n in a.nthreads}
        med = {n: {k: statistics.median([r[k] for r in byN[n]]) for k in ['secondsPerStep', 'contacts', 'cpuPercent'] + engineKeys} for n in a.nthreads}
        ref = med[a.nthreads[0]]
        for n in a.nthreads:
            m = dict(med[n], scene=scene, threads=n, bodies=byN[n][0]['bodies'], window=byN[n][0]['window'], runs=len(byN[n]))
            m['speedup'] = ref['secondsPerStep'] / m['secondsPerStep']
            # The fastest round of each count: the least disturbed by other jobs on a shared machine.
            m['secondsPerStepBest'] = min(r['secondsPerStep'] for r in byN[n])
            m['speedupBest'] = min(r['secondsPerStep'] for r in byN[a.nthreads[0]]) / m['secondsPerStepBest']
            for k in engineKeys:
                m[k.replace('PerStep', 'Speedup')] = ref[k] / m[k] if m[k] > 0 else float('nan')
            summary.append(m)
            print('%-22s threads %d: median %9.1f us/step, speed-up x%.2f (interactions x%.2f, newton x%.2f); fastest round %.1f us/step, x%.2f' %
                  (scene, n, 1e6 * m['secondsPerStep'], m['speedup'], m['interactionsSpeedup'], m['newtonSpeedup'], 1e6 * m['secondsPerStepBest'],
                   m['speedupBest']))
    # Paired by round (the runs of one round are seconds apart, so share more of the machine's
    # load): each round's 1-thread / N-thread time of a scene, and the balancer's gain, the pile
    # without the balancer over the pile with it at the same thread count; medians over the rounds.
    def perRound(scene, n):
        return {r['rep']: r['secondsPerStep'] for r in rows if r['scene'] == scene and r['threads'] == n}

    plain = 0 in a.periods
    for m in summary:
        ref1, mine = perRound(m['scene'], a.nthreads[0]), perRound(m['scene'], m['threads'])
        m['speedupPaired'] = statistics.median([ref1[k] / mine[k] for k in mine if k in ref1])
        plainHere = m['scene'].split(', ')[0] + ', no balancer' if plain else None
        if plain and 'cube pile' in m['scene'] and m['scene'] != plainHere:
            other = perRound(plainHere, m['threads'])
            m['balancerGainPaired'] = statistics.median([other[k] / mine[k] for k in mine if k in other])
            print('%-22s threads %d: x%.2f per round against 1 thread, x%.2f per round against the pile without the balancer' %
                  (m['scene'], m['threads'], m['speedupPaired'], m['balancerGainPaired']))
    keys = [
        'scene', 'threads', 'bodies', 'window', 'runs', 'secondsPerStep', 'speedup', 'speedupPaired', 'balancerGainPaired', 'secondsPerStepBest', 'speedupBest',
        'contacts', 'cpuPercent'
    ] + engineKeys + [k.replace('PerStep', 'Speedup') for k in engineKeys]
    stem = write(a.out, 'scaling_threads' + ('' if a.threadBodies == [320] else '_' + '-'.join(str(n) for n in a.threadBodies)), summary, keys, runs=rows,
                 threadReps=a.thread_reps)
    plt = pyplot()
    fig, ax = plt.subplots(1, 2, figsize=(9, 3.6))
    scenes = [c[0] for c in children]
    width = 0.8 / len(a.nthreads)
    for k, n in enumerate(a.nthreads):
        ms = [next(m for m in summary if m['scene'] == sc and m['threads'] == n) for sc in scenes]
        xs = [i + (k - (len(a.nthreads) - 1) / 2.0) * width for i in range(len(scenes))]
        ax[0].bar(xs, [m['speedupPaired'] for m in ms], width, label='%d thread%s' % (n, 's' if n > 1 else ''))
        for x, m in zip(xs, ms):
            ax[0].annotate('×%.2f' % m['speedupPaired'], (x, m['speedupPaired']), ha='center', va='bottom', fontsize=8)
    ax[0].axhline(1, color='gray', lw=0.8)
    ax[0].set_xticks(range(len(scenes)))
    ax[0].set_xticklabels(['%s\nsteps %s' % (sc.replace(', ', ',\n'), next(m['window'] for m in summary if m['scene'] == sc)) for sc in scenes], fontsize=7)
    ax[0].set_ylabel('speed-up against %d thread\n(median of the rounds\' ratios)' % a.nthreads[0])
    ax[0].legend(fontsize=8)
    labels = []
    for sc in scenes:
        for n in a.nthreads:
            labels.append('%s\n-j%d' % (sc.replace('cube pile', 'pile').replace(', ', '\n').replace('YADE spheres', 'YADE\nspheres'), n))
    bottom = [0.0] * len(labels)
    for _, key in ENGINES:
        vals = [1e6 * next(m for m in summary if m['scene'] == sc and m['threads'] == n)[key + 'PerStep'] for sc in scenes for n in a.nthreads]
        ax[1].bar(range(len(labels)), vals, 0.6, bottom=bottom, label=key)
        bottom = [b + v for b, v in zip(bottom, vals)]
    ax[1].set_xticks(range(len(labels)))
    ax[1].set_xticklabels(labels, fontsize=7)
    ax[1].set_ylabel('µs per step (O.timingEnabled)')
    ax[1].legend(fontsize=7)
    fig.suptitle('OpenMP threads: our cube pile against YADE spheres (median of %d round%s)' % (a.thread_reps, 's' if a.thread_reps > 1 else ''), fontsize=10)
    savefig(fig, stem)


def main():
    a = args()
    if 'pile' in a.parts or 'spheres' in a.parts:  # a child of the threads part
        r = pile(a, *grid(a.threadBodies[0]), engines=True) if 'pile' in a.parts else spheres(a)
        with open(a.child_json, 'w') as f:
            json.dump(r, f)
        return
    if 'bodies' in a.parts:
        partBodies(a)
    if 'features' in a.parts:
        partMargins(a) if a.term_margins else partFeatures(a)
    if 'threads' in a.parts:
        partThreads(a)
    if 'order' in a.parts:
        partOrder(a)


main()
