#!/usr/bin/env python3
"""Run every benchmark at its small default, one after the other (doc/benchmarks.md):

    python3 benchmarks/run.py [--only=NAME,...] [--skip=NAME,...] [--yade=build/bin/yade] [--out=out/benchmarks] [--list]

Each benchmark is `yade -j1 -n -x benchmarks/<script> ... --out=OUT` (the threads part of scaling.py
starts its own -j1 and -j2 children) and writes CSV/JSON/PNG into OUT, by default out/benchmarks/
(not committed): these short windows are a smoke run of every benchmark, and the figures of
benchmarks/results/ come from the commands of doc/benchmarks.md, which write there. The LAMMPS peer
runs only when /usr/bin/lmp exists (`apt-get install -y lammps`, the optional benchmark dependency
of scripts/install-deps.sh), the LevelSet and PotentialParticle peers (shapes.py) only when Debian's
/usr/bin/yade does (`apt-get install -y --no-install-recommends yade`, the other one). Stops at the first failure; prints the wall time of each.
"""
import argparse
import os
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
BENCHMARKS = [  # name, script, arguments
    ('contact_cost', 'contact_cost.py', ['--bodies=125', '--steps=300']),  # the command of doc/measurements.md
    ('floor', 'contact_cost.py', ['--spheres-only', '--bodies=1000', '--steps=500']),
    ('polyhedra', 'peers/polyhedra.py', []),
    ('clumps', 'peers/clumps.py', []),
    ('scaling', 'scaling.py', []),
    ('memory', 'memory.py', []),
    ('convergence', 'convergence.py', []),
    ('triaxial_cost', 'triaxial_cost.py', ['--ns=27']),
    ('view', 'view_frames.py', ['--counts=1000', '--frames=3']),  # YADE's 3-D view, under xvfb-run
    ('lammps', 'peers/cubes.py', ['--window=2000:3000', '--dt=1e-3', '--lmp-skin=0.5']),
    ('shapes', 'peers/shapes.py',
     ['--ls-resolutions=0.1:300', '--ls-yermis-resolutions=0.1:300', '--ks=0.2', '--clump-resolutions=2', '--window=100:120',
      '--rest-steps=300']),  # LevelSet and PotentialParticle under Debian's /usr/bin/yade
]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--only', default='')
    ap.add_argument('--skip', default='')
    ap.add_argument('--yade', default=os.path.join(ROOT, 'build', 'bin', 'yade'))
    ap.add_argument('--out', default=os.path.join('out', 'benchmarks'), help='where the results go (default out/benchmarks; relative to the repository)')
    ap.add_argument('--list', action='store_true')
    a = ap.parse_args()
    names = [b[0] for b in BENCHMARKS]
    only = [s for s in a.only.split(',') if s]
    skip = [s for s in a.skip.split(',') if s]
    bad = [s for s in only + skip if s not in names]
    if bad:
        sys.exit('run.py: unknown benchmark(s) %s (known: %s)' % (', '.join(bad), ', '.join(names)))
    if a.list:
        print('\n'.join(names))
        return
    if not os.path.exists(a.yade):
        sys.exit('run.py: %s not found: build first (bash scripts/setup.sh --no-demo)' % a.yade)
    env = dict(os.environ, SPHEROPOLY_YADE=os.path.abspath(a.yade))
    total = time.time()
    for name, script, extra in BENCHMARKS:
        if (only and name not in only) or name in skip:
            continue
        if name == 'lammps' and not os.path.exists('/usr/bin/lmp'):
            print('== %s: skipped (/usr/bin/lmp not installed: apt-get install -y lammps)' % name)
            continue
        if name == 'shapes' and not os.path.exists('/usr/bin/yade'):
            print('== %s: skipped (/usr/bin/yade not installed: apt-get install -y --no-install-recommends yade)' % name)
            continue
        cmd = [a.yade, '-j1', '-n', '-x', os.path.join('benchmarks', script)] + extra + ['--out=' + a.out]
        if name == 'view':
            if not shutil.which('xvfb-run'):
                print('== %s: skipped (xvfb-run not installed: apt-get install -y xvfb xauth)' % name)
                continue
            cmd = ['xvfb-run', '-a', '-s', '-screen 0 1280x1024x24'] + [c for c in cmd if c != '-n']
        print('== %s: %s' % (name, ' '.join(cmd)))
        sys.stdout.flush()
        t0 = time.time()
        rc = subprocess.call(cmd, cwd=ROOT, env=env)
        print('== %s: %.0f s, exit %d' % (name, time.time() - t0, rc))
        sys.stdout.flush()
        if rc != 0:
            sys.exit(rc)
    print('== all: %.0f s' % (time.time() - total))


main()
