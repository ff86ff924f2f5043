# encoding: utf-8
"""Hopper flow of frictionless rice, tetra and yermis (Galindo-Torres et al. 2009, Figs. 2-3).

    yade scripts/hopper.py                       (interactive: the shell stays open afterwards)
    yade -n -x scripts/hopper.py                 (batch; small default, about 2 minutes)
    yade -n -x scripts/hopper.py --paper         (paper-sized: more grains, a larger hopper)
    yade -n -x scripts/hopper.py --picture       (also a picture of each hopper's final state)
    yade -n -x scripts/hopper.py --shapes=yermis --aspect=0.2 --n=150 --out=out/h
    yade-batch -j1 scripts/hopper_sweep.table scripts/hopper.py   (the yermis aspect-ratio sweep, seeds near the transition)
    yade -n -x scripts/hopper_summary.py --dir=out/hopper-sweep    (flow rate, jamming probability, critical aspect ratio)

Parameters: command line (--name=value) or a yade-batch table column of the same name; --help
lists them. For each shape: fill (grains dropped from a grid onto the closed hopper), then
discharge (the closing plate removed). Writes into the output folder (default
out/hopper-<date>): hopper_<shape>.csv (time, discharged mass, grains left),
hopper_<shape>_summary.csv, hopper_<shape>.png, hopper_all.png, hopper_summary.csv.
"""
import os
import sys

from yade import spheropoly

# This tree's experiments (they may be newer than the installed copy).
ex = spheropoly.experimentsFromTree(os.path.join(os.path.dirname(os.path.abspath(sys.argv[0])), '..'))
SMALL = dict(shapes=('rice', 'tetra', 'yermis'), n=100, aspect=0.2, riceAspect=0.5, volume=0.3, opening=2.5, top=8.0, angle=35.0, kn=1e4, en=0.3, mu=0.0,
             gravity=9.81, fillTime=3.0, maxTime=10.0, jamTime=1.5, safety=0.15, seed=1, contactSet='unique', picture=False)
PAPER = dict(n=500, top=12.0, maxTime=30.0, fillTime=6.0)
HELP = dict(shapes='grain shapes to discharge, of rice, tetra, yermis', n='grains per run', aspect='yermis aspect ratio R/(R+l/2)',
            riceAspect='rice aspect ratio', volume='grain volume', opening='side of the square opening', top='side of the hopper top',
            angle='hopper half-angle from the vertical [deg]', kn='normal stiffness per feature contact', en='restitution', mu='friction coefficient',
            gravity='gravity', fillTime='longest settling time', maxTime='longest discharge', jamTime='no grain out for this long = jammed',
            safety='time-step safety factor', seed='random seed', contactSet='unique or paper', paper='paper-sized preset',
            picture='also a PNG of the grains left in the hopper at the end, per shape (hopper_<shape>_bodies.png)',
            out='output folder (default out/hopper-<date>)')


def main():
    a = ex.common.scriptParams(__doc__, SMALL, PAPER, help=HELP)
    shapes = a.shapes if isinstance(a.shapes, tuple) else tuple(s for s in str(a.shapes).split(',') if s)  # a table gives a string
    print('hopper: %s; n=%d, opening=%g, top=%g, angle=%g, kn=%g, en=%g, mu=%g, seed=%d%s' %
          (','.join(shapes), a.n, a.opening, a.top, a.angle, a.kn, a.en, a.mu, a.seed, ' (paper-sized)' if a.paper else ''))
    ex.hopper.run(out=a.out, shapes=shapes, aspect=a.aspect, riceAspect=a.riceAspect, n=a.n, volume=a.volume, opening=a.opening, top=a.top, angle=a.angle,
                  kn=a.kn, en=a.en, mu=a.mu, gravity=a.gravity, fillTime=a.fillTime, maxTime=a.maxTime, jamTime=a.jamTime, safety=a.safety, seed=a.seed,
                  contactSet=a.contactSet, picture=a.picture)


main()
