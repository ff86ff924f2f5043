# encoding: utf-8
"""Apparent friction and stick-slip of the rough block against the asperity density and tilt, from
the runs of a sweep of scripts/roughblock.py.

    yade-batch -j2 --log='out/roughblock-sweep/@.log' scripts/roughblock_sweep.table scripts/roughblock.py
    yade -n -x scripts/roughblock_summary.py --dir=out/roughblock-sweep

Reads every roughblock_summary.csv under --dir (one line per tip speed of a run) and writes into
--dir roughblock_sweep.csv (one line per run: speed, asperities on the block and their density per
unit area, tilt, seed, apparent friction, stuck fraction, force drops, cost) and
roughblock_sweep.png (apparent friction and stuck fraction against the asperity density, one line
per tilt and speed).
"""
import argparse
import os
import sys

from yade import spheropoly

# This tree's experiments (they may be newer than the installed copy).
ex = spheropoly.experimentsFromTree(os.path.join(os.path.dirname(os.path.abspath(sys.argv[0])), '..'))

COLS = ('speed', 'asperities', 'density', 'tilt', 'seed', 'apparentFriction', 'stuckFraction', 'drops', 'relativeDrop', 'meanForce', 'maxForce', 'steps',
        'wallTime', 'msPerStep')


def main():
    ap = argparse.ArgumentParser(description=__doc__.strip().splitlines()[0])
    ap.add_argument('--dir', default='out/roughblock-sweep', help='folder holding the runs (searched recursively)')
    ap.add_argument('--size', type=float, default=3.0, help='block side of the runs (for the asperity density)')
    a = ap.parse_args([x for x in sys.argv[1:] if x.startswith('--')])
    rows = ex.common.readSummaries(a.dir, 'roughblock_summary.csv', ('tilt', 'msPerStep'), who='roughblock_summary')
    for r in rows:
        r['density'] = r['asperities'] / a.size**2
    rows.sort(key=lambda r: (r['speed'], r['tilt'], r['asperities'], r['seed']))
    ex.common.writeCSV(os.path.join(a.dir, 'roughblock_sweep.csv'), COLS, [[r[k] for k in COLS] for r in rows])
    for r in rows:
        print('roughblock_summary: v=%g tilt %4.1f, %4d asperities (%.1f per unit area), seed %d: apparent friction %.3f, stuck %3.0f %%, %d drops '
              '(mean %.0f %% of the mean force); %d steps, %.0f s' % (r['speed'], r['tilt'], r['asperities'], r['density'], r['seed'], r['apparentFriction'],
                                                                      100 * r['stuckFraction'], r['drops'], 100 * r['relativeDrop'], r['steps'], r['wallTime']))
    plt = ex.common.pyplot()
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
    for v in sorted(set(r['speed'] for r in rows)):
        for tilt in sorted(set(r['tilt'] for r in rows if r['speed'] == v)):
            sel = [r for r in rows if r['speed'] == v and r['tilt'] == tilt]
            dens = sorted(set(r['density'] for r in sel))
            mu = [sum(r['apparentFriction'] for r in sel if r['density'] == d) / sum(1 for r in sel if r['density'] == d) for d in dens]
            st = [sum(r['stuckFraction'] for r in sel if r['density'] == d) / sum(1 for r in sel if r['density'] == d) for d in dens]
            line, = ax[0].plot(dens, mu, 'o-', label='tilt up to %g deg, v = %g' % (tilt, v))
            ax[1].plot(dens, st, 'o-', color=line.get_color(), label='tilt up to %g deg, v = %g' % (tilt, v))
            ax[0].plot([r['density'] for r in sel], [r['apparentFriction'] for r in sel], '.', color=line.get_color())
    ax[0].set_ylabel('apparent friction coefficient (mean spring force / load)')
    ax[1].set_ylabel('stuck fraction of the sliding time')
    ax[0].set_title('frictionless asperities ($\\mu$ = 0): friction from their geometry', fontsize=10)
    for x in ax:
        x.set_xlabel('asperities per unit area of the block')
        x.grid(alpha=0.3)
        x.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(a.dir, 'roughblock_sweep.png'), dpi=100)
    print('roughblock_summary: %s, %s' % (os.path.join(a.dir, 'roughblock_sweep.csv'), os.path.join(a.dir, 'roughblock_sweep.png')))


main()
