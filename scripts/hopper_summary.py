# encoding: utf-8
"""Flow rate against the yermis aspect ratio (Fig. 3, right) from the runs of a hopper sweep.

    yade-batch -j2 scripts/hopper_sweep.table scripts/hopper.py
    yade -n -x scripts/hopper_summary.py --dir=out/hopper-sweep

Reads every hopper_*_summary.csv under --dir (one per run of scripts/hopper.py), writes
<dir>/hopper_sweep.csv (aspect, flow rate, discharged fraction, jammed) and <dir>/hopper_sweep.png,
and prints the critical aspect ratio: the midpoint between the largest jammed aspect ratio below
the smallest flowing one and that flowing one, with half the gap as uncertainty.
"""
import argparse
import glob
import os
import sys

from yade import spheropoly


def experiments():
    src = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(sys.argv[0])), '..', 'py', 'spheropoly'))
    if os.path.isdir(os.path.join(src, 'experiments')) and src not in spheropoly.__path__:
        spheropoly.__path__.insert(0, src)
    from yade.spheropoly import experiments as e
    return e


ex = experiments()


def main():
    ap = argparse.ArgumentParser(description=__doc__.strip().splitlines()[0])
    ap.add_argument('--dir', default='out/hopper-sweep', help='folder holding the runs (searched recursively)')
    ap.add_argument('--shape', default='yermis', help='shape whose runs are collected')
    a = ap.parse_args([x for x in sys.argv[1:] if x.startswith('--')])
    files = sorted(glob.glob(os.path.join(a.dir, '**', 'hopper_%s*_summary.csv' % a.shape), recursive=True))
    if not files:
        print('hopper_summary: no hopper_%s*_summary.csv under %s' % (a.shape, a.dir))
        sys.exit(1)
    runs = []
    for f in files:
        c = ex.common.readCSV(f)
        for k in range(len(c['aspect'])):
            runs.append(dict(aspect=c['aspect'][k], flowRate=c['flowRate'][k], dischargedFraction=c['dischargedFraction'][k],
                             jammed=str(c['jammed'][k]) == 'True', n=c['n'][k], openingOverSpan=c['openingOverSpan'][k], file=f))
    runs.sort(key=lambda r: r['aspect'])
    ex.common.writeCSV(os.path.join(a.dir, 'hopper_sweep.csv'), ['aspect', 'flowRate', 'dischargedFraction', 'jammed', 'openingOverSpan', 'n'],
                       [[r['aspect'], r['flowRate'], r['dischargedFraction'], r['jammed'], r['openingOverSpan'], int(r['n'])] for r in runs])
    crit, half = ex.hopper.criticalAspect([r['aspect'] for r in runs], [r['jammed'] for r in runs])
    for r in runs:
        print('hopper_summary: aspect %.3f: flow rate %.4g, discharged %.1f %%, %s' %
              (r['aspect'], r['flowRate'], 100 * r['dischargedFraction'], 'JAMMED' if r['jammed'] else 'flowing'))
    if crit is None:
        print('hopper_summary: the runs do not bracket a jamming transition (all %s)' % ('jammed' if runs[0]['jammed'] else 'flowing'))
    else:
        print('hopper_summary: critical aspect ratio %.3f +- %.3f' % (crit, half))
    plt = ex.common.pyplot()
    fig, ax = plt.subplots(figsize=(6, 4.2))
    fl = [r for r in runs if not r['jammed']]
    jm = [r for r in runs if r['jammed']]
    ax.plot([r['aspect'] for r in fl], [r['flowRate'] for r in fl], 'o-', label='flowing (steady rate)')
    ax.plot([r['aspect'] for r in jm], [0.0 for r in jm], 'x', ms=9, mew=2, color='C3', label='jammed')
    if crit is not None:
        ax.axvspan(crit - half, crit + half, color='C3', alpha=0.15, label='critical %.3f $\\pm$ %.3f' % (crit, half))
    ax.set_xlabel('yermis aspect ratio $\\alpha = R/(R + l/2)$')
    ax.set_ylabel('steady flow rate [mass/s]')
    ax.set_title('hopper flow of yermis, constant grain volume, $\\mu$ = 0')
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(a.dir, 'hopper_sweep.png'), dpi=100)
    print('hopper_summary: %s, %s' % (os.path.join(a.dir, 'hopper_sweep.csv'), os.path.join(a.dir, 'hopper_sweep.png')))


main()
