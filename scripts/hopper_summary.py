# encoding: utf-8
"""Flow rate, jamming probability and critical aspect ratio against the yermis aspect ratio (Fig. 3)
from the runs of a hopper sweep.

    yade-batch -j1 --log='out/hopper-sweep/@.log' scripts/hopper_sweep.table scripts/hopper.py
    yade -n -x scripts/hopper_summary.py --dir=out/hopper-sweep

Reads every hopper_<shape>*_summary.csv under --dir (one per run of scripts/hopper.py; several
seeds per aspect ratio allowed) and writes into --dir:

* hopper_sweep.csv: one line per run (aspect, seed, flow rate, discharged fraction, jammed);
* hopper_jamming.csv: per aspect ratio the runs, the jammed runs, the jamming probability and its
  95 % Wilson interval, the mean flow rate of the flowing runs;
* hopper_critical.csv: per hopper opening, the critical aspect ratio and its 95 % interval;
* hopper_sweep.png: flow rate of every run and the jamming probability against the aspect ratio,
  with the critical aspect ratio (the runs of the smallest opening when there are several), and
  the critical aspect ratio against the opening.

Runs of different openings are kept apart: at constant grain volume, α and the opening over the
grain size change together, so α_c against the opening shows whether it is a property of the
hopper's size.

The critical aspect ratio is where the jamming probability (non-increasing least-squares fit)
falls to 1/2, with a 95 % interval from posterior draws of each aspect ratio's probability
(:func:`yade.spheropoly.experiments.hopper.jammingProbability`). A simpler estimate, the midpoint
between the largest jammed and the smallest flowing aspect ratio of seed 1, is printed next to it.
"""
import argparse
import os
import sys

from yade import spheropoly

# This tree's experiments (they may be newer than the installed copy).
ex = spheropoly.experimentsFromTree(os.path.join(os.path.dirname(os.path.abspath(sys.argv[0])), '..'))

RUN = ('aspect', 'seed', 'flowRate', 'dischargedFraction', 'jammed', 'n', 'openingOverSpan', 'opening', 'wallTime')


def main():
    ap = argparse.ArgumentParser(description=__doc__.strip().splitlines()[0])
    ap.add_argument('--dir', default='out/hopper-sweep', help='folder holding the runs (searched recursively)')
    ap.add_argument('--shape', default='yermis', help='shape whose runs are collected')
    a = ap.parse_args([x for x in sys.argv[1:] if x.startswith('--')])
    runs = ex.common.readSummaries(a.dir, 'hopper_%s*_summary.csv' % a.shape, RUN, who='hopper_summary')
    for r in runs:
        r['seed'], r['jammed'] = int(r['seed']), str(r['jammed']) == 'True'
    runs.sort(key=lambda r: (r['opening'], r['aspect'], r['seed']))
    ex.common.writeCSV(
        os.path.join(a.dir, 'hopper_sweep.csv'), ['opening', 'aspect', 'seed', 'flowRate', 'dischargedFraction', 'jammed', 'openingOverSpan', 'n', 'wallTime'],
        [[r['opening'], r['aspect'], r['seed'], r['flowRate'], r['dischargedFraction'], r['jammed'], r['openingOverSpan'],
          int(r['n']), r['wallTime']] for r in runs])
    for r in runs:
        print('hopper_summary: opening %g aspect %.3f seed %d: flow rate %.4g, discharged %.1f %%, %s' %
              (r['opening'], r['aspect'], r['seed'], r['flowRate'], 100 * r['dischargedFraction'], 'JAMMED' if r['jammed'] else 'flowing'))
    openings = sorted(set(r['opening'] for r in runs))
    perOpening = []
    for o in openings:
        sel = [r for r in runs if r['opening'] == o]
        jo = ex.hopper.jammingProbability([r['aspect'] for r in sel], [r['jammed'] for r in sel])
        perOpening.append((o, sel, jo))
        print('hopper_summary: opening %g: %d runs, critical aspect ratio %s (95 %%: %s..%s)' %
              (o, len(sel), '%.3f' % jo['critical'] if jo['critical'] is not None else 'not crossed',
               '%.3f' % jo['low'] if jo['low'] is not None else 'below the range', '%.3f' % jo['high'] if jo['high'] is not None else 'above the range'))
    runs = perOpening[0][1]  # the figure's first panels and the tables below: the smallest opening
    jp = perOpening[0][2]
    rows = []
    for t in jp['table']:
        rates = [r['flowRate'] for r in runs if abs(r['aspect'] - t['aspect']) < 1e-9 and not r['jammed']]
        t['meanFlowRate'] = sum(rates) / len(rates) if rates else float('nan')
        rows.append([t['aspect'], t['runs'], t['jammed'], t['probability'], t['low'], t['high'], t['meanFlowRate']])
        print('hopper_summary: aspect %.3f: %d of %d runs jammed (probability %.2f, 95 %% interval %.2f..%.2f), mean flow rate %.3g' %
              (t['aspect'], t['jammed'], t['runs'], t['probability'], t['low'], t['high'], t['meanFlowRate']))
    ex.common.writeCSV(os.path.join(a.dir, 'hopper_jamming.csv'), ['aspect', 'runs', 'jammed', 'probability', 'low95', 'high95', 'meanFlowRate'], rows)
    seed1 = [r for r in runs if r['seed'] == 1]
    old, half = ex.hopper.criticalAspect([r['aspect'] for r in seed1], [r['jammed'] for r in seed1])
    crit = jp['critical']

    def bound(x, side):
        return ('%.3f' % x) if x is not None else ('below the range' if side < 0 else 'above the range')

    if crit is None:
        print('hopper_summary: the jamming probability does not cross 1/2 in the range sampled')
    else:
        print('hopper_summary: critical aspect ratio (jamming probability 1/2) %.3f, 95 %% interval %s..%s (%.0f %% of the draws crossed)' %
              (crit, bound(jp['low'], -1), bound(jp['high'], 1), 100 * jp['crossingDraws']))
    if old is not None:
        print('hopper_summary: seed 1 alone: between the jammed and the flowing aspect ratio, %.3f +- %.3f' % (old, half))
    nan = float('nan')

    def num(x):
        return x if x is not None else nan

    ex.common.writeCSV(
        os.path.join(a.dir, 'hopper_critical.csv'), ['opening', 'runs', 'critical', 'low95', 'high95', 'crossingDraws'],
        [[o, len(sel), num(jo['critical']), num(jo['low']), num(jo['high']), jo['crossingDraws']] for o, sel, jo in perOpening])
    plt = ex.common.pyplot()
    fig, (ax, bx, cx) = plt.subplots(1, 3, figsize=(16, 4.2))
    known = [(o, jo) for o, sel, jo in perOpening if jo['critical'] is not None]
    cx.errorbar([o for o, jo in known], [jo['critical'] for o, jo in known],
                yerr=[[jo['critical'] - (jo['low'] if jo['low'] is not None else jo['critical']) for o, jo in known],
                      [(jo['high'] if jo['high'] is not None else jo['critical']) - jo['critical'] for o, jo in known]], fmt='o-', capsize=3,
                label='critical $\\alpha$ (95 %; one-sided where the range ends)')
    cx.axhspan(0.25, 0.27, color='grey', alpha=0.2, label='paper: 0.25-0.27')
    cx.set_xlabel('hopper opening')
    cx.set_ylabel('critical aspect ratio')
    cx.set_title('critical aspect ratio against the opening')
    cx.grid(alpha=0.3)
    cx.legend(fontsize=8)
    fl = [r for r in runs if not r['jammed']]
    jm = [r for r in runs if r['jammed']]
    ax.plot([r['aspect'] for r in fl], [r['flowRate'] for r in fl], 'o', label='flowing run (steady rate)')
    tab = [t for t in jp['table'] if t['meanFlowRate'] == t['meanFlowRate']]
    ax.plot([t['aspect'] for t in tab], [t['meanFlowRate'] for t in tab], '-', color='C0', alpha=0.6, label='mean of the flowing runs')
    ax.plot([r['aspect'] for r in jm], [0.0 for r in jm], 'x', ms=9, mew=2, color='C3', label='jammed run')
    bx.errorbar([t['aspect'] for t in jp['table']], [t['probability'] for t in jp['table']], yerr=[[t['probability'] - t['low'] for t in jp['table']],
                                                                                                   [t['high'] - t['probability'] for t in jp['table']]],
                fmt='o-', capsize=3, label='jammed fraction (95 % Wilson)')
    for t in jp['table']:
        bx.annotate('%d/%d' % (t['jammed'], t['runs']), (t['aspect'], t['probability']), textcoords='offset points', xytext=(4, 6), fontsize=8)
    bx.axhline(0.5, color='grey', lw=0.8)
    if crit is not None:
        lo = jp['low'] if jp['low'] is not None else min(r['aspect'] for r in runs)
        hi = jp['high'] if jp['high'] is not None else max(r['aspect'] for r in runs)
        for x in (ax, bx):
            x.axvspan(lo, hi, color='C3', alpha=0.15,
                      label='critical %.3f (95 %%: %s%.3f..%.3f%s)' % (crit, '<' if jp['low'] is None else '', lo, hi, '<' if jp['high'] is None else ''))
            x.axvline(crit, color='C3', lw=1)
    ax.set_xlabel('yermis aspect ratio $\\alpha = R/(R + l/2)$')
    ax.set_ylabel('steady flow rate [mass/s]')
    ax.set_title('hopper flow of yermis, constant grain volume, $\\mu$ = 0')
    bx.set_xlabel('yermis aspect ratio $\\alpha$')
    bx.set_ylabel('jamming probability')
    bx.set_ylim(-0.05, 1.1)
    bx.set_title('runs jammed (seeds of the initial orientations)')
    for x in (ax, bx):
        x.grid(alpha=0.3)
        x.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(a.dir, 'hopper_sweep.png'), dpi=100)
    print('hopper_summary: %s, %s, %s' % tuple(os.path.join(a.dir, n) for n in ('hopper_sweep.csv', 'hopper_jamming.csv', 'hopper_sweep.png')))


main()
