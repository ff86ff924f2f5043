# Where the count-once contact set switches at a finite depth: the 27-body frictionless box of
# stress/run.py, with every feature contact born or vanished deeper than 5 % of R1 + R2 counted
# by family (V vertex, E edge, F face; first letter body 1) and tagged "handover" when the same
# body pair lost (or gained) a contact of about the same depth (within 10 %) in the same step.
#
#   build/bin/yade -j1 -n -x stress/switch_events.py [--steps=30000] [--set=unique|paper|voronoi] [--offsets=on|off]
#
# Prints the energy change and a table; --offsets sets Law2.offsetDeepBirths (default: off, as the
# library's default).
import collections
import importlib.util
import os
import sys

here = os.path.dirname(os.path.abspath(sys.argv[0]))
sys.path.insert(0, os.path.join(here, '..', 'tests', 'python'))
_spec = importlib.util.spec_from_file_location('stress_run', os.path.join(here, 'run.py'))
stress = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(stress)

args = dict(steps='30000', set='unique', offsets='off')
for a in sys.argv[1:]:
    if a.startswith('--') and '=' in a and a[2:].split('=')[0] in args:
        k, v = a[2:].split('=', 1)
        args[k] = v
    else:
        raise SystemExit('switch_events.py: unknown argument %r (known: --steps=N, --set=unique|paper|voronoi, --offsets=on|off)' % a)
if args['offsets'] not in ('on', 'off') or args['set'] not in ('unique', 'paper', 'voronoi'):
    raise SystemExit('switch_events.py: --set must be unique, paper or voronoi, --offsets on or off')
offsets = args['offsets'] == 'on'

stress.elasticBoxScene(27, 0.2)
for e in O.engines:
    for f in getattr(getattr(e, 'geomDispatcher', None), 'functors', []):
        if hasattr(f, 'contactSet'):
            f.contactSet = args['set']
    for f in getattr(getattr(e, 'lawDispatcher', None), 'functors', []):
        f.offsetDeepBirths = offsets
kn = 2e5
family = {0: 'V', 1: 'E', 2: 'F'}


def kind(a, b):
    return family[a >> 29] + family[b >> 29]


E0 = stress.kinetic() + stress.elastic()
prev, count, energy = {}, collections.Counter(), collections.Counter()
for step in range(int(args['steps'])):
    O.step()
    cur = {}
    for i in O.interactions:
        if i.isReal:
            reach = O.bodies[i.id1].shape.radius + O.bodies[i.id2].shape.radius
            for k, d in zip(i.geom.keys, i.geom.depths):
                cur[(i.id1, i.id2, k[0], k[1])] = (d, reach)
    born = [(k, v) for k, v in cur.items() if k not in prev and v[0] > 0.05 * v[1]]
    died = [(k, v) for k, v in prev.items() if k not in cur and v[0] > 0.05 * v[1]]
    for what, mine, theirs in (('born', born, died), ('died', died, born)):
        for k, v in mine:
            handover = any(k2[:2] == k[:2] and abs(v2[0] - v[0]) < 0.1 * v[0] for k2, v2 in theirs)
            tag = '%s %s%s' % (what, kind(k[2], k[3]), ' handover' if handover else '')
            count[tag] += 1
            energy[tag] += 0.5 * kn * v[0]**2 / E0
    prev = cur
print('contact set %s, offsets %s, %s steps: (E - E0)/E0 = %+.4f' % (args['set'], offsets, args['steps'], (stress.kinetic() + stress.elastic()) / E0 - 1))
print('%-20s %6s %12s' % ('event', 'count', 'k d^2/2 / E0'))
for t in sorted(count):
    print('%-20s %6d %12.3f' % (t, count[t], energy[t]))
