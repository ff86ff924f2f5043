"""The short stress suite (stress/run.py --short) inside the test run: every row must pass, and
the key numbers are asserted here with their own limits. Also the failure modes it exposes
(doc/stress.md, "Failure modes and their guards").

The suite runs in its own YADE process with one thread (build/bin/yade -j1, or $SPHEROPOLY_YADE):
on a loaded 2-core machine two OpenMP threads make these small scenes up to 10 times slower."""
import csv
import importlib.util
import math
import os
import subprocess
import sys
import tempfile
import unittest

from common import O, reset, spheropoly, Vector3
from yade.wrapper import FrictMat

HERE = os.path.dirname(os.path.abspath(__file__))
_spec = importlib.util.spec_from_file_location('stress_run', os.path.join(HERE, '..', '..', 'stress', 'run.py'))
stress = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(stress)


class TestShortStress(unittest.TestCase):
    rows = None

    @classmethod
    def setUpClass(cls):
        yade = os.environ.get('SPHEROPOLY_YADE', os.path.join(HERE, '..', '..', 'build', 'bin', 'yade'))
        out = tempfile.mkdtemp(prefix='spheropoly-stress-')
        p = subprocess.run([yade, '-j1', '-n', '-x', os.path.join(HERE, '..', '..', 'stress', 'run.py'), '--short', '--out', out], stdout=subprocess.PIPE,
                           stderr=subprocess.STDOUT, universal_newlines=True, timeout=600)
        cls.log = p.stdout
        path = os.path.join(out, 'stress-short.csv')
        if not os.path.exists(path):
            sys.stdout.write(p.stdout[-3000:])
            raise RuntimeError('stress/run.py --short wrote no results (exit %d)' % p.returncode)
        with open(path) as f:
            cls.rows = [(r['scenario'], r['quantity'], float(r['value']), r['limit'], r['pass'] == 'yes', r['command']) for r in csv.DictReader(f)]

    def find(self, scenario, quantity):
        got = [r for r in self.rows if scenario in r[0] and r[1] == quantity]
        self.assertTrue(got, 'no row %r / %r' % (scenario, quantity))
        return got

    def test_every_row_passes(self):
        bad = [r for r in self.rows if not r[4]]
        self.assertEqual(bad, [])
        self.assertGreater(len(self.rows), 80)

    def test_elastic_energy(self):
        for r in self.find('elastic box', 'max |E - E0| / E0'):
            self.assertLess(r[2], 0.02 if 'safety 0.1' in r[0] else 0.1, r)
        # The default set is held like the paper's (its inclusion-exclusion potential is
        # continuous); the Voronoi set's rows are a comparison only.
        self.assertEqual(len(self.find('unique set', 'max |E - E0| / E0')), 4)  # two dt in each scenario
        orders = self.find('elastic box', 'fitted order of max energy error in dt')
        self.assertEqual(len(orders), 4)  # elasticBox and elasticLong, of the unique and the paper set
        self.assertEqual(len([r for r in orders if 'unique set' in r[0]]), 2)
        for r in orders:
            self.assertGreater(r[2], 0.5, r)
        for r in self.find('elastic box', 'deep overlaps'):
            self.assertEqual(r[2], 0)

    def test_impacts(self):
        for r in self.find('onto plate', 'finite, not through the plate'):
            self.assertEqual(r[2], 1, r)
        depth = {r[0]: r[2] for r in self.find('onto plate', 'max depth / R')}
        deep = {r[0]: r[2] for r in self.find('onto plate', 'deep overlaps flagged')}
        for tag, d in depth.items():
            # The linear spring's peak overlap is v sqrt(m / (N kn)): f x R at f x v_R.
            f = float(tag.split(' at ')[1].split(' x ')[0])
            self.assertAlmostEqual(d, f, delta=0.01 * f + 1e-3, msg=tag)
            self.assertEqual(deep[tag] > 0, d >= 1.0, tag)
        for r in self.find('onto plate', 'rebound speed / impact speed'):
            self.assertAlmostEqual(r[2], 1.0, delta=2e-3, msg=r[0])  # frictionless, undamped: elastic

    def test_degenerate(self):
        for r in self.find('', 'finite, above the plate'):
            self.assertEqual(r[2], 1, r)
        self.assertEqual(self.find('aligned face-on-face', 'lateral drift of the stack [m]')[0][2], 0.0)
        hull = self.find('convex hull', 'deep overlaps')[0][0]
        self.assertGreater(int(hull.split('(')[1].split()[0]), 1000)  # about 1000 faces

    def test_pile(self):
        self.assertLess(self.find('pile', 'max drift while held / R')[0][2], 0.05)
        self.assertLess(self.find('pile', 'max kinetic energy held / weight x R')[0][2], 1e-3)
        # No energy gain beyond the leap-frog measurement offset (kinetic energy at half steps).
        self.assertLess(self.find('pile', 'max gain of total energy held / weight x R')[0][2], 1e-3)

    def test_save_load_continues_exactly(self):
        rows = self.find('save/load', 'max difference of pos, vel, angVel, ori')
        self.assertEqual(len(rows), 3)
        for r in rows:
            self.assertEqual(r[2], 0.0, r)
        self.assertGreater(self.find('save/load', 'tangential springs carried')[0][2], 0)


class TestRegressions(unittest.TestCase):
    """The failure modes the stress suite exposes, each held by its guard."""

    def test_fixed_pair_counts_no_deep_overlap(self):
        """Two fixed plates whose cores cross (as at the edges of a box of plates) get an
        interaction from YADE's collider (it pairs fixed bodies too); neither body can move, so the
        Ig2 counts none of their contacts in deepOverlaps and logs no 'reduce O.dt'."""
        reset()
        O.materials.append(FrictMat(density=1000))
        # Two fixed plates whose cores cross (depth = R1 + R2), as at the edges of a box of plates.
        h, Rp = 1.1, 0.05
        O.bodies.append(spheropoly.polygon([(0, -h, -h), (0, h, -h), (0, h, h), (0, -h, h)], Rp, center=(1.05, 0, 0), fixed=True))
        O.bodies.append(spheropoly.polygon([(-h, 0, -h), (h, 0, -h), (h, 0, h), (-h, 0, h)], Rp, center=(0, 1.05, 0), fixed=True))
        O.bodies.append(spheropoly.sphere(0.1, center=(0, 0, 0)))
        O.engines = spheropoly.engines(gravity=(0, 0, 0), kn=1e5)
        O.dt = spheropoly.timeStep()
        O.step()
        self.assertEqual(sum(f.deepOverlaps for f in stress.ig2s()), 0)

    def worstStepGain(self, contactSet, steps=1500):
        """The largest one-step energy gain of the full elastic box (27 bodies, safety 0.2, plain
        springs), relative to E0."""
        stress.elasticBoxScene(27, 0.2, contactSet=contactSet)
        law = [f for e in O.engines if hasattr(e, 'lawDispatcher') for f in e.lawDispatcher.functors][0]
        self.assertFalse(law.offsetDeepBirths)  # the default: plain springs
        E0 = stress.kinetic() + stress.elastic()
        E, worst = E0, 0.0
        for _ in range(steps):
            O.step()
            E1 = stress.kinetic() + stress.elastic()
            worst, E = max(worst, E1 - E), E1
        return worst / E0

    def test_no_energy_jump_in_elastic_box(self):
        """Full elastic box: with the count-once Voronoi rules ('voronoi') two flat boxes (ids 9 and
        21, (0.4, 0.25, 0.1), R 0.04) in one edge-edge contact gain a second contact at step 783,
        face 0 of body 9 / vertex 2 of body 21, born at depth 0.0224 (0.56 R): its spring energy
        appears from nothing and the total energy jumps by 3.4 % of E0 in one step; such jumps
        made the box gain 21 % in 20 s. The default set's potential is continuous (inclusion-
        exclusion, kernel FeatureContacts.hpp `exclude`): no step gains more than 0.05 %."""
        self.assertGreater(self.worstStepGain('voronoi'), 0.03)
        self.assertLess(self.worstStepGain('unique'), 5e-4)

    def test_deep_birth_offset_adds_no_energy(self):
        """The same scene with the count-once Voronoi rules ('voronoi') and Law2.offsetDeepBirths on: contacts born deep (the
        face-vertex one near step 783 of the plain run) start at zero force (a positive depth
        offset), no step gains more than 0.5 % of E0 where the plain run gains 3.4 % in one step,
        and O.energy's books balance (kinetic + elastic + contactSwitch = E0 within 1 %)."""
        stress.elasticBoxScene(27, 0.2, contactSet='voronoi')  # the set whose switches the offsets are for
        law = [f for e in O.engines if hasattr(e, 'lawDispatcher') for f in e.lawDispatcher.functors][0]
        law.offsetDeepBirths = True
        O.trackEnergy = True
        E0 = stress.kinetic() + stress.elastic()
        E, worstJump, worstOffset = E0, 0.0, 0.0
        for _ in range(1500):
            O.step()
            E1 = stress.kinetic() + stress.elastic()
            worstJump, E = max(worstJump, E1 - E), E1
            for i in O.interactions:
                if i.isReal and len(i.phys.depthOffsets):
                    worstOffset = max(worstOffset, max(i.phys.depthOffsets))
        self.assertLess(worstJump, 0.005 * E0)
        self.assertGreater(worstOffset, 0.004)  # a contact was born deep (5 % of R1 + R2) and offset
        books = stress.kinetic() + O.energy['elastPotential'] + O.energy['contactSwitch']
        self.assertLess(abs(books / E0 - 1), 0.01)
        self.assertLess(E, 1.005 * E0)

    def test_energy_of_fixed_pairs_not_counted(self):
        """The suite's own energy must ignore fixed-fixed pairs."""
        reset()
        O.materials.append(FrictMat(density=1000))
        for p in stress.box(1.0):
            O.bodies.append(p)
        O.bodies.append(spheropoly.sphere(0.1))
        O.engines = spheropoly.engines(gravity=(0, 0, 0), kn=1e5)
        O.dt = spheropoly.timeStep()
        O.step()
        self.assertEqual(stress.elastic(), 0.0)
        self.assertTrue(math.isfinite(stress.kinetic()))


if __name__ == '__main__':
    unittest.main()
