# encoding: utf-8
"""Friction and dilatancy angles of a set of true triaxial tests against the sample size, the
aspect ratio and the strain rate, from the runs of scripts/triaxial.py (typically a yade-batch
sweep).

    yade-batch -j2 --log='out/triaxial-size/@.log' scripts/triaxial_size.table scripts/triaxial.py
    yade -n -x scripts/triaxial_summary.py --dir=out/triaxial-size

Reads every triaxial_summary.csv under --dir (one line per test) and writes into --dir:

* triaxial_runs.csv: every test (path, aspect, grains, seed, pressure, inertial number, time-step safety, angles,
  the share of its states with every wall loaded, bodies, steps, wall time, ms/step);
* triaxial_groups.csv: per path, aspect ratio, grain count, inertial number and time-step safety the runs (seeds and
  pressures) and the mean, standard deviation, min and max of phi (peak), phi at the critical
  state and psi (:func:`yade.spheropoly.experiments.triaxial.groupRuns`);
* triaxial_size.png: those angles against the grain count at --aspect, error bars min..max;
* triaxial_fig4.png: the layout of the paper's Fig. 4 for the largest grain count present (curves
  at --aspect, angles against the aspect ratio with the pressures' and seeds' spread).
"""
import argparse
import math
import os
import sys

from yade import spheropoly

# This tree's experiments (they may be newer than the installed copy).
ex = spheropoly.experimentsFromTree(os.path.join(os.path.dirname(os.path.abspath(sys.argv[0])), '..'))

RUN = ('path', 'aspect', 'n', 'seed', 'pressure', 'inertialNumber', 'safety', 'strainRate', 'phi', 'phiCritical', 'psi', 'peakEta', 'criticalEta',
       'loadedShare', 'minWallStress', 'meanServoError', 'porosity0', 'bodies', 'steps', 'wallTime', 'msPerStep')


def main():
    ap = argparse.ArgumentParser(description=__doc__.strip().splitlines()[0])
    ap.add_argument('--dir', default='out/triaxial-size', help='folder holding the runs (searched recursively)')
    ap.add_argument('--aspect', type=float, default=0.3, help='aspect ratio of the size figure and of the curves')
    a = ap.parse_args([x for x in sys.argv[1:] if x.startswith('--')])
    rows = ex.common.readSummaries(a.dir, 'triaxial_summary.csv', RUN, who='triaxial_summary')
    for r in rows:
        r['n'], r['seed'] = int(r['n']), int(r['seed'])
    rows.sort(key=lambda r: (r['path'], r['aspect'], r['n'], r['inertialNumber'], r['safety'], r['pressure'], r['seed']))
    ex.common.writeCSV(os.path.join(a.dir, 'triaxial_runs.csv'), RUN, [[r[k] for k in RUN] for r in rows])
    for r in rows:
        print(
            'triaxial_summary: %-18s a=%.2f n=%4d seed %d p=%g I=%.1e safety %g: phi %.1f, phi_cs %.1f, psi %.1f deg; walls loaded %.0f %%; %d steps, %.0f s, '
            '%.2f ms/step' % (r['path'], r['aspect'], r['n'], r['seed'], r['pressure'], r['inertialNumber'], r['safety'], r['phi'], r['phiCritical'], r['psi'],
                              100 * r['loadedShare'], r['steps'], r['wallTime'], r['msPerStep']))
    groups = ex.triaxial.groupRuns(rows)
    cols = list(groups[0])
    ex.common.writeCSV(os.path.join(a.dir, 'triaxial_groups.csv'), cols, [[g[k] for k in cols] for g in groups])
    for g in groups:
        print('triaxial_summary: %-18s a=%.2f n=%4d I=%.1e safety %g (%d runs): phi %.1f +- %.1f, phi_cs %.1f +- %.1f, psi %.1f +- %.1f deg' %
              (g['path'], g['aspect'], g['n'], g['inertialNumber'], g['safety'], g['runs'], g['phi'], g['phi_sd'], g['phiCritical'], g['phiCritical_sd'],
               g['psi'], g['psi_sd']))
    plt = ex.common.pyplot()
    fig, ax = plt.subplots(1, 3, figsize=(14, 4.2))
    for path, marker in (('compression', 'o-'), ('extension', 's--'), ('extensionUnloading', '^:')):
        for rate, safety in sorted(set((g['inertialNumber'], g['safety']) for g in groups)):
            sel = sorted(
                (g for g in groups if g['path'] == path and abs(g['aspect'] - a.aspect) < 1e-9 and (g['inertialNumber'], g['safety']) == (rate, safety)),
                key=lambda g: g['n'])
            if not sel:
                continue
            for k, (key, name) in enumerate(
                (('phi', 'peak friction angle $\\phi$'), ('phiCritical', 'critical-state friction angle'), ('psi', 'dilatancy angle $\\psi$'))):
                y = [g[key] for g in sel]
                ax[k].errorbar([g['n'] for g in sel], y, yerr=[[m - g[key + '_min'] for m, g in zip(y, sel)], [g[key + '_max'] - m for m, g in zip(y, sel)]],
                               fmt=marker, capsize=3, label='%s, I = %.1g, dt safety %g' % (path, rate, safety))
                ax[k].set_ylabel(name + ' [deg]')
    sizes = sorted(set(g['n'] for g in groups))
    for x in ax:
        x.set_xscale('log')
        x.set_xticks(sizes)
        x.set_xticklabels([str(n) for n in sizes])
        x.minorticks_off()
        x.set_xlabel('grains')
        x.grid(alpha=0.3)
        x.legend(fontsize=7)
    ax[1].set_title('yermis, aspect ratio %.2f: angles against the sample size (bars: min..max over seeds and pressures)' % a.aspect, fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(a.dir, 'triaxial_size.png'), dpi=100)
    plt.close(fig)
    nMax = max(r['n'] for r in rows)
    big = [r for r in rows if r['n'] == nMax]
    runs = []
    for r in big:
        csvPath = os.path.join(r['folder'], 'triaxial_%s.csv' % ex.triaxial.runTag(r['path'], r['aspect'], r['pressure'], r['n'], r['seed']))
        if os.path.exists(csvPath):
            runs.append((r, ex.triaxial.readRun(csvPath)))
    aspect = a.aspect if any(abs(r['aspect'] - a.aspect) < 1e-9 for r in big) else big[0]['aspect']
    ex.triaxial.plotFigure4(runs, [r for r in big if not math.isnan(r['phi'])], os.path.join(a.dir, 'triaxial_fig4.png'), aspect=aspect)
    print('triaxial_summary: %s' %
          ', '.join(os.path.join(a.dir, n) for n in ('triaxial_runs.csv', 'triaxial_groups.csv', 'triaxial_size.png', 'triaxial_fig4.png')))


main()
