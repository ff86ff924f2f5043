# encoding: utf-8
"""Time the peer cube scene (benchmarks/peers/cubes.py, our side only) with several builds of the
plugin and thread counts, interleaved in one run, so that the ratios share the machine's load.

    python3 benchmarks/perf_compare.py LABEL=YADE [LABEL=YADE ...] [--threads=1,2] [--reps=2]
                                       [--window=2000:3000] [--out=benchmarks/results]

Each YADE is a launcher (e.g. build/bin/yade of a work tree, or of a second tree checked out at
the commit before a change). For every repetition, every launcher and every thread count runs
`YADE -jN -n -x benchmarks/peers/cubes.py --skip-lammps --window=...` once (wall and CPU time
per step of the window, contacts). Writes perf_cubes_<date>.csv/json into --out, with one row per
run and, per label and thread count, the median time per step and its ratio to the first label.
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
    ap.add_argument('--window', default='2000:3000')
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
    return a


def runOnce(yade, threads, window, work):
    script = os.path.join(os.path.dirname(os.path.abspath(__file__)), 'peers', 'cubes.py')
    out = tempfile.mkdtemp(dir=work)
    p = subprocess.run([yade, '-j%d' % threads, '-n', '-x', script, '--skip-lammps', '--window=' + window, '--out=' + out],
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True)
    if p.returncode != 0:
        raise RuntimeError('%s failed:\n%s' % (yade, p.stdout[-3000:]))
    name = next(f for f in os.listdir(out) if f.endswith('.json'))
    row = json.load(open(os.path.join(out, name)))['rows'][-1]
    return row


def main():
    a = args()
    os.makedirs(a.out, exist_ok=True)
    work = tempfile.mkdtemp(prefix='perf_compare_')
    rows = []
    for rep in range(a.reps):
        for threads in a.threadList:
            for label, yade in a.labels:
                r = runOnce(yade, threads, a.window, work)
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
            summary.append(dict(label=label, threads=threads, medianSecondsPerStep=med[label], speedupOverReference=med[ref] / med[label],
                                speedupOverOneThread=(statistics.median(one) / med[label]) if one else None))
    for s in summary:
        print('%-10s -j%d median %.3f ms/step, x%.2f against %s%s' %
              (s['label'], s['threads'], 1e3 * s['medianSecondsPerStep'], s['speedupOverReference'], ref,
               ', x%.2f against 1 thread' % s['speedupOverOneThread'] if s['speedupOverOneThread'] else ''))
    stamp = time.strftime('%Y-%m-%d')
    base = os.path.join(a.out, 'perf_cubes_%s' % stamp)
    with open(base + '.json', 'w') as f:
        json.dump(dict(date=stamp, command=' '.join(sys.argv), builds=dict(a.labels), rows=rows, summary=summary), f, indent=1)
    keys = ['label', 'threads', 'rep', 'window', 'secondsPerStep', 'cpuPercent', 'contacts', 'contactsStart', 'contactsEnd', 'interactions', 'stable',
            'kineticEnd', 'zmin']
    with open(base + '.csv', 'w') as f:
        f.write(','.join(keys) + '\n')
        for r in rows:
            f.write(','.join(str(r[k]) for k in keys) + '\n')
    print('wrote', base + '.csv')


main()
