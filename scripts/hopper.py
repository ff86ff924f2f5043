# encoding: utf-8
"""Hopper flow of frictionless rice, tetra and yermis (Galindo-Torres et al. 2009, Figs. 2-3).

    yade scripts/hopper.py                       (interactive: the shell stays open afterwards)
    yade -n -x scripts/hopper.py                 (batch; small default, about 2 minutes)
    yade -n -x scripts/hopper.py --paper         (paper-sized: more grains, a larger hopper)
    yade -n -x scripts/hopper.py --shapes=yermis --aspect=0.2 --n=150 --out=out/h
    yade-batch -j2 scripts/hopper_sweep.table scripts/hopper.py   (the yermis aspect-ratio sweep)
    yade -n -x scripts/hopper_summary.py --dir=out/hopper-sweep    (its flow-rate curve)

Parameters: command line (--name=value) or a yade-batch table column of the same name; --help
lists them. For each shape: fill (grains dropped from a grid onto the closed hopper), then
discharge (the closing plate removed). Writes into the output folder (default
out/hopper-<date>): hopper_<shape>.csv (time, discharged mass, grains left),
hopper_<shape>_summary.csv, hopper_<shape>.png, hopper_all.png, hopper_summary.csv.
"""
import os
import sys

from yade import spheropoly
from yade.wrapper import Omega

O = Omega()


def experiments():
    """The experiments package, from this source tree when there is one (it may be newer than the
    installed copy)."""
    src = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(sys.argv[0])), '..', 'py', 'spheropoly'))
    if os.path.isdir(os.path.join(src, 'experiments')) and src not in spheropoly.__path__:
        spheropoly.__path__.insert(0, src)
    from yade.spheropoly import experiments as e
    return e


ex = experiments()
SMALL = dict(shapes=('rice', 'tetra', 'yermis'), n=100, aspect=0.2, riceAspect=0.5, volume=0.3, opening=2.5, top=8.0, angle=35.0, kn=1e4, en=0.3,
             mu=0.0, gravity=9.81, fillTime=3.0, maxTime=10.0, jamTime=1.5, safety=0.15, seed=1, contactSet='unique')
PAPER = dict(n=500, top=12.0, maxTime=30.0, fillTime=6.0)
HELP = dict(shapes='grain shapes to discharge, of rice, tetra, yermis', n='grains per run', aspect='yermis aspect ratio R/(R+l/2)',
            riceAspect='rice aspect ratio', volume='grain volume', opening='side of the square opening', top='side of the hopper top',
            angle='hopper half-angle from the vertical [deg]', kn='normal stiffness per feature contact', en='restitution', mu='friction coefficient',
            gravity='gravity', fillTime='longest settling time', maxTime='longest discharge', jamTime='no grain out for this long = jammed',
            safety='time-step safety factor', seed='random seed', contactSet='unique or paper', paper='paper-sized preset',
            out='output folder (default out/hopper-<date>)')


def main():
    a = ex.common.scriptParams(__doc__, SMALL, PAPER, help=HELP)
    shapes = a.shapes if isinstance(a.shapes, tuple) else tuple(s for s in str(a.shapes).split(',') if s)
    for s in shapes:
        ex.common.choice(s, 'shapes', ex.hopper.SHAPES)
    folder = ex.common.outputDir('hopper', a.out)
    print('hopper: %s; n=%d, opening=%g, top=%g, angle=%g, kn=%g, en=%g, mu=%g%s' %
          (','.join(shapes), a.n, a.opening, a.top, a.angle, a.kn, a.en, a.mu, ' (paper-sized)' if a.paper else ''))
    common = dict(n=a.n, volume=a.volume, opening=a.opening, top=a.top, angle=a.angle, kn=a.kn, en=a.en, mu=a.mu, gravity=a.gravity,
                  fillTime=a.fillTime, maxTime=a.maxTime, jamTime=a.jamTime, safety=a.safety, seed=a.seed, contactSet=a.contactSet)
    runs, results = [], []
    for s in shapes:
        aspect = a.aspect if s == 'yermis' else a.riceAspect
        h = ex.Hopper(shape=s, aspect=aspect, **common)
        h.build()
        print('hopper: %s: %d grains of span %.3g (opening / span = %.2f), dt = %.3g s' % (h.tag(), h.n, h.span, h.opening / h.span, O.dt))
        h.fill()
        h.discharge()
        h.write(folder)
        res = h.results()
        results.append(res)
        runs.append((h.tag(), list(h.history), res))
        print('hopper: %s: flow rate %.4g mass/s, discharged %.1f %% in %.2f s, %s, mass balance error %.1e' %
              (h.tag(), res['flowRate'], 100 * res['dischargedFraction'], res['duration'], 'JAMMED' if res['jammed'] else 'not jammed',
               res['massBalance']))
    ex.hopper.plotDischarge(runs, os.path.join(folder, 'hopper_all.png'))
    keys = sorted(results[0])
    ex.common.writeCSV(os.path.join(folder, 'hopper_summary.csv'), keys, [[r[k] for k in keys] for r in results])
    print('hopper: data and figures in %s' % folder)


main()
