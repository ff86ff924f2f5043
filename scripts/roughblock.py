# encoding: utf-8
"""A rough block pulled by a spring over a rough base, without microscopic friction
(Galindo-Torres et al. 2009, Fig. 5): stick-slip at low spring speed, smooth sliding at high.

    yade scripts/roughblock.py                    (interactive)
    yade -n -x scripts/roughblock.py              (batch; small default, about 2 minutes)
    yade -n -x scripts/roughblock.py --paper      (the authors' 200 asperities, speeds 1e-4 and 1e-2: very long)
    yade -n -x scripts/roughblock.py --picture    (also a picture of the plates and their contacts at the end)
    yade -n -x scripts/roughblock.py --speeds=0.02,2 --asperities=100 --travel=1.5

Parameters: command line (--name=value; lists comma-separated) or a yade-batch table column;
--help lists them. Writes into the output folder (default out/roughblock-<date>):
roughblock_v<speed>.csv per speed (time, tip, block position and speed, spring force, contacts),
roughblock_summary.csv (stick-slip measures) and roughblock.png (spring force against tip
displacement).
"""
import os
import sys

from yade import spheropoly

# This tree's experiments (they may be newer than the installed copy).
ex = spheropoly.experimentsFromTree(os.path.join(os.path.dirname(os.path.abspath(sys.argv[0])), '..'))
SMALL = dict(speeds=(0.1, 3.0), size=3.0, asperities=200, length=0.2, radius=0.05, tilt=10.0, load=400.0, mass=1.0, k=100.0, travel=2.0, kn=1e4, ks=5e3, mu=0.0,
             en=0.5, dt=1e-3, settleTime=0.5, stuckSpeed=0.1, dropThreshold=0.05, seed=1, contactSet='unique', picture=False)
PAPER = dict(speeds=(1e-4, 1e-2), asperities=200)
HELP = dict(speeds='spring-tip speeds', size='block side', asperities='asperity edges on the block', length='asperity length', radius='spheroradius',
            tilt='largest asperity tilt [deg]', load='normal load', mass='block mass', k='spring stiffness', travel='tip travel',
            kn='normal stiffness per feature contact', ks='tangential stiffness', mu='friction coefficient', en='restitution', dt='time step',
            settleTime='settling under the load before pulling', stuckSpeed='stuck below this x tip speed',
            dropThreshold='force drops counted above this x mean force', seed='random seed', contactSet='unique or paper', paper='paper-sized preset',
            out='output folder (default out/roughblock-<date>)',
            picture='also a PNG of the plates and their contacts at the end, per speed (roughblock_v<speed>_bodies.png)')


def main():
    a = ex.common.scriptParams(__doc__, SMALL, PAPER, help=HELP)
    kw = {k: getattr(a, k) for k in SMALL if k not in ('speeds', 'picture')}
    print('roughblock: speeds %s, %d asperities of length %g on a %g x %g block, load %g, k %g, travel %g%s' %
          (a.speeds, a.asperities, a.length, a.size, a.size, a.load, a.k, a.travel, ' (paper-sized)' if a.paper else ''))
    ex.roughblock.run(out=a.out, speeds=a.speeds, picture=a.picture, **kw)


main()
