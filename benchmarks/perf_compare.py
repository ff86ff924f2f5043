# encoding: utf-8
"""Time a scene with several builds of the plugin and thread counts, interleaved in one run, so that
the ratios share the machine's load. Run with /usr/bin/python3 (Debian's, with matplotlib).

    /usr/bin/python3 benchmarks/perf_compare.py LABEL=YADE [LABEL=YADE ...] [--threads=1,2] [--reps=2]
                                       [--scene=cubes|spheres] [--window=2000:3000]
                                       [--bodies=125,1000] [--steps=20000,4000] [--out=benchmarks/results]

Each YADE is a launcher (e.g. build/bin/yade of a work tree, or of a second tree checked out at
the commit before a change). For every repetition, every thread count and every launcher:
  * --scene=cubes (default): `YADE -jN -n -x benchmarks/peers/cubes.py --skip-lammps --window=...`
    once (wall and CPU time per step of the window, contacts); writes perf_cubes.csv/json
    with one row per run and, per label and thread count, the median time per step and its ratio
    to the first label;
  * --scene=spheres: `YADE -jN -n -x benchmarks/contact_cost.py --spheres-only --bodies=B --steps=S`
    for every B of --bodies (YADE spheres and one-vertex bodies on the same packing, in the same
    process; S from --steps, one per body count); writes perf_spheres.csv/json/png with one
    row per run (both times and their ratio, also from CPU time) and, per label, thread count and
    body count, the medians, the median ratio to YADE spheres and the speed-up of the one-vertex
    bodies over the first label.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time


def args():
    ap = argparse.ArgumentParser()
    ap.add_argument('builds', nargs='+', help='LABEL=path of a yade launcher; the first is the reference')
    ap.add_argument('--threads', default='1,2')
    ap.add_argument('--reps', type=int, default=2)
    ap.add_argument('--scene', default='cubes', choices=('cubes', 'spheres'))
    ap.add_argument('--window', default='2000:3000', help='cubes: the timed window')
    ap.add_argument('--bodies', default='125,1000', help='spheres: body counts')
    ap.add_argument('--steps', default='20000,4000', help='spheres: timed steps after settling, one for every body count (or one for all)')
    ap.add_argument('--out', default=os.path.join('benchmarks', 'results'))
    a = ap.parse_args()
    a.labels = []
    for b in a.builds:
        if '=' not in b:
            raise ValueError('builds must be LABEL=path (got %r)' % b)
        label, path = b.split('=', 1)
        if not os.access(path, os.X_OK):
            raise ValueError('%s: %s is not an executable yade launcher' % (label, path))
        a.labels.append((label, path))
    a.threadList = [int(t) for t in a.threads.split(',')]
    if a.reps < 1 or any(t < 1 for t in a.threadList):
        raise ValueError('--reps and --threads must be >= 1')
    try:
        a.bodyList = [int(b) for b in a.bodies.split(',')]
    except ValueError:
        raise ValueError('--bodies must be comma-separated integers (got %r)' % a.bodies)
    try:
        a.stepList = [int(b) for b in a.steps.split(',')]
    except ValueError:
        raise ValueError('--steps must be comma-separated integers (got %r)' % a.steps)
    if len(a.stepList) == 1:
        a.stepList *= len(a.bodyList)
    if len(a.stepList) != len(a.bodyList):
        raise ValueError('--steps: one count for every body count of --bodies, or one for all (got %r for %r)' % (a.steps, a.bodies))
    if any(b < 1 for b in a.bodyList + a.stepList):
        raise ValueError('--bodies and --steps must be >= 1')
    return a


def run(yade, threads, script, options, work):
    """One run of a benchmark script (beside this one) with this launcher: the rows of its JSON."""
    out = tempfile.mkdtemp(dir=work)
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), script)
    p = subprocess.run([yade, '-j%d' % threads, '-n', '-x', path] + options + ['--out=' + out], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       universal_newlines=True)
    if p.returncode != 0:
        raise RuntimeError('%s failed:\n%s' % (yade, p.stdout[-3000:]))
    name = next(f for f in os.listdir(out) if f.endswith('.json'))
    return json.load(open(os.path.join(out, name)))['rows']


def writeCsv(path, keys, rows):
    with open(path, 'w') as f:
        f.write(','.join(keys) + '\n')
        for r in rows:
            f.write(','.join(str(r[k]) for k in keys) + '\n')


def cubes(a, work):
    rows = []
    for rep in range(a.reps):
        for threads in a.threadList:
            for label, yade in a.labels:
                r = run(yade, threads, os.path.join('peers', 'cubes.py'), ['--skip-lammps', '--window=' + a.window], work)[-1]
                row = dict(label=label, threads=threads, rep=rep, window=a.window, secondsPerStep=r['secondsPerStep'], cpuPercent=r['cpuPercent'],
                           contacts=r['contacts'], contactsStart=r['contactsStart'], contactsEnd=r['contactsEnd'], interactions=r['interactions'],
                           stable=r['stable'], kineticEnd=r['kineticEnd'], zmin=r['zmin'])
                rows.append(row)
                print('%-10s -j%d rep %d: %.3f ms/step (%.0f %% CPU), %.0f contacts, kinetic %.9g' %
                      (label, threads, rep, 1e3 * row['secondsPerStep'], row['cpuPercent'], row['contacts'], row['kineticEnd']))
                sys.stdout.flush()
    summary = []
    ref = a.labels[0][0]
    for threads in a.threadList:
        med = {}
        for label, _ in a.labels:
            med[label] = statistics.median(r['secondsPerStep'] for r in rows if r['label'] == label and r['threads'] == threads)
        for label, _ in a.labels:
            one = [r['secondsPerStep'] for r in rows if r['label'] == label and r['threads'] == 1]
            summary.append(
                dict(label=label, threads=threads, medianSecondsPerStep=med[label], speedupOverReference=med[ref] / med[label],
                     speedupOverOneThread=(statistics.median(one) / med[label]) if one else None))
    for s in summary:
        print('%-10s -j%d median %.3f ms/step, x%.2f against %s%s' %
              (s['label'], s['threads'], 1e3 * s['medianSecondsPerStep'], s['speedupOverReference'], ref,
               ', x%.2f against 1 thread' % s['speedupOverOneThread'] if s['speedupOverOneThread'] else ''))
    keys = [
        'label', 'threads', 'rep', 'window', 'secondsPerStep', 'cpuPercent', 'contacts', 'contactsStart', 'contactsEnd', 'interactions', 'stable', 'kineticEnd',
        'zmin'
    ]
    return rows, summary, keys


def spheres(a, work):
    rows = []
    for rep in range(a.reps):
        for threads in a.threadList:
            for bodies, steps in zip(a.bodyList, a.stepList):
                for label, yade in a.labels:
                    got = {r['scene']: r for r in run(yade, threads, 'contact_cost.py', ['--spheres-only', '--bodies=%d' % bodies, '--steps=%d' % steps], work)}
                    sp, ov = got['yade-sphere'], got['one-vertex']
                    row = dict(label=label, threads=threads, bodies=bodies, rep=rep, steps=steps, contacts=ov['contacts'], sphereContacts=sp['contacts'],
                               sphereSecondsPerStep=sp['secondsPerStep'], oneVertexSecondsPerStep=ov['secondsPerStep'],
                               ratioToYadeSpheres=ov['ratioToYadeSpheres'], sphereCpuSecondsPerStep=sp['cpuSecondsPerStep'],
                               oneVertexCpuSecondsPerStep=ov['cpuSecondsPerStep'], cpuRatioToYadeSpheres=ov['cpuRatioToYadeSpheres'])
                    rows.append(row)
                    print('%-10s -j%d N=%-5d rep %d: spheres %.1f us/step, one-vertex %.1f us/step, x%.2f of YADE spheres (CPU time: x%.2f)' %
                          (label, threads, bodies, rep, 1e6 * sp['secondsPerStep'], 1e6 * ov['secondsPerStep'], row['ratioToYadeSpheres'],
                           row['cpuRatioToYadeSpheres']))
                    sys.stdout.flush()
    summary = []
    ref = a.labels[0][0]
    for threads in a.threadList:
        for bodies in a.bodyList:
            mine = lambda label: [r for r in rows if r['label'] == label and r['threads'] == threads and r['bodies'] == bodies]
            refTime = statistics.median(r['oneVertexSecondsPerStep'] for r in mine(ref))
            for label, _ in a.labels:
                m = mine(label)
                ov = statistics.median(r['oneVertexSecondsPerStep'] for r in m)
                summary.append(
                    dict(label=label, threads=threads, bodies=bodies, medianSphereSecondsPerStep=statistics.median(r['sphereSecondsPerStep'] for r in m),
                         medianOneVertexSecondsPerStep=ov, medianRatioToYadeSpheres=statistics.median(r['ratioToYadeSpheres'] for r in m),
                         minRatio=min(r['ratioToYadeSpheres'] for r in m), maxRatio=max(r['ratioToYadeSpheres'] for r in m),
                         medianCpuRatioToYadeSpheres=statistics.median(r['cpuRatioToYadeSpheres'] for r in m), speedupOverReference=refTime / ov))
    for s in summary:
        print('%-10s -j%d N=%-5d median: spheres %.1f, one-vertex %.1f us/step, x%.2f of YADE spheres (%.2f-%.2f; CPU time x%.2f), '
              'one-vertex x%.2f against %s' %
              (s['label'], s['threads'], s['bodies'], 1e6 * s['medianSphereSecondsPerStep'], 1e6 * s['medianOneVertexSecondsPerStep'],
               s['medianRatioToYadeSpheres'], s['minRatio'], s['maxRatio'], s['medianCpuRatioToYadeSpheres'], s['speedupOverReference'], ref))
    keys = [
        'label', 'threads', 'bodies', 'rep', 'steps', 'contacts', 'sphereContacts', 'sphereSecondsPerStep', 'oneVertexSecondsPerStep', 'ratioToYadeSpheres',
        'sphereCpuSecondsPerStep', 'oneVertexCpuSecondsPerStep', 'cpuRatioToYadeSpheres'
    ]
    return rows, summary, keys


def plotSpheres(summary, base):
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    groups = sorted({(s['threads'], s['bodies']) for s in summary})
    labels = list(dict.fromkeys(s['label'] for s in summary))
    fig, ax = plt.subplots(figsize=(6, 3.6))
    width = 0.8 / len(labels)
    for k, label in enumerate(labels):
        ss = [next(s for s in summary if s['label'] == label and (s['threads'], s['bodies']) == g) for g in groups]
        x = [i + (k - (len(labels) - 1) / 2) * width for i in range(len(groups))]
        med = [s['medianRatioToYadeSpheres'] for s in ss]
        err = [[m - s['minRatio'] for m, s in zip(med, ss)], [s['maxRatio'] - m for m, s in zip(med, ss)]]
        ax.bar(x, med, width, yerr=err, capsize=3, label=label)
        for xi, m in zip(x, med):
            ax.annotate('x%.2f' % m, (xi, m), ha='center', va='bottom', fontsize=8)
    ax.axhline(1.5, color='k', ls='--', lw=0.8, label='target 1.5')
    ax.axhline(1.0, color='grey', lw=0.8)
    ax.set_xticks(range(len(groups)))
    ax.set_xticklabels(['%d bodies, -j%d' % (b, t) for t, b in groups])
    ax.set_ylabel('one-vertex / YADE spheres (time per step)')
    ax.set_title('same packing, same run; median of the runs, bars: min-max', fontsize=9)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(base + '.png', dpi=110)
    print('wrote', base + '.png')


def main():
    a = args()
    os.makedirs(a.out, exist_ok=True)
    work = tempfile.mkdtemp(prefix='perf_compare_')
    rows, summary, keys = (cubes if a.scene == 'cubes' else spheres)(a, work)
    stamp = time.strftime('%Y-%m-%d')
    base = os.path.join(a.out, 'perf_%s' % a.scene)  # a rerun replaces it; the date is in the .json
    with open(base + '.json', 'w') as f:
        json.dump(dict(date=stamp, command=' '.join(sys.argv), builds=dict(a.labels), rows=rows, summary=summary), f, indent=1)
    writeCsv(base + '.csv', keys, rows)
    print('wrote', base + '.csv')
    if a.scene == 'spheres':
        plotSpheres(summary, base)


main()
