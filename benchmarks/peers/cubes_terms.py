# encoding: utf-8
"""What the default contact set's feature terms of the 320-cube pile are, at one step: how many
pairs hold how many terms, and the terms by weight class (1, fractional, negative, above 1) and
feature family (V vertex, E edge, F face; body 1 first). A diagnostic of the set's cost
(doc/peers.md), printed, not stored.

    build/bin/yade -j1 -n -x benchmarks/peers/cubes_terms.py [--step=2500]
"""
import argparse
import collections
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(sys.argv[0])), '..'))
from benchlib import buildPile, runTimed
from yade.wrapper import Omega

O = Omega()


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--step', type=int, default=2500)
    a = ap.parse_args(sys.argv[1:])
    if a.step < 0:
        raise SystemExit('cubes_terms.py: --step must be >= 0')
    buildPile('cube', dt=1e-3)
    runTimed(a.step)
    byClass, perPair = collections.Counter(), collections.Counter()
    for i in O.interactions:
        if not (i.isReal and hasattr(i.geom, 'weights')):
            continue
        perPair[len(i.geom.weights)] += 1
        for w, k in zip(i.geom.weights, i.geom.keys):
            family = 'VEF'[k[0] >> 29] + 'VEF'[k[1] >> 29]
            cls = 'w = 1' if w == 1 else 'w < 0' if w < 0 else '0 < w < 1' if w < 1 else 'w > 1'
            byClass[(cls, family)] += 1
    print('step %d: %d pairs; terms per pair: %s' % (O.iter, sum(perPair.values()), ', '.join('%d: %d' % kv for kv in sorted(perPair.items()))))
    for cls in ('w = 1', '0 < w < 1', 'w < 0', 'w > 1'):
        fam = {f: c for (k, f), c in byClass.items() if k == cls}
        print('%-10s %4d  (%s)' % (cls, sum(fam.values()), ', '.join('%s %d' % kv for kv in sorted(fam.items()))))


main()
