"""The paper's three experiments, short: tests of the scene builders in
yade.spheropoly.experiments (hopper, true triaxial test, rough block), each well under a minute.

Every test asserts the physics that can fail: a hopper of rice empties and conserves mass; the
servo holds the lateral stress, q/p rises from about 0 to a peak below the Mohr-Coulomb bound of
a friction angle of 90 degrees (3 in compression, 1.5 in extension), and in extension the lateral
walls follow the sample in; the spring force of a stuck block grows and then drops. No number is
compared with a stored run.
"""
import math
import os
import unittest

from common import O, spheropoly

HERE = os.path.dirname(os.path.abspath(__file__))

# This tree's experiments (they may be newer than the installed copy).
ex = spheropoly.experimentsFromTree(os.path.join(HERE, '..', '..'))

# The short scenes (also what doc/experiments/*.md calls the CI versions).
HOPPER = dict(n=27, top=5.0, opening=3.0, angle=35.0, fillTime=1.5, maxTime=4.0, jamTime=1.0, seed=3, quiet=True)
TRIAXIAL = dict(aspect=0.3, n=27, pressure=100.0, strainRate=0.1, maxStrain=0.06, consolidationTime=3.0, tolerance=0.03, seed=2, quiet=True)
ROUGH = dict(asperities=200, speed=0.2, travel=1.0, settleTime=0.3, samples=1500, seed=1, quiet=True)


def assertRejected(test, cls, cases):
    """Each (keywords, exception, name) of ``cases``: ``cls(**keywords)`` raises ``exception``
    whose message names ``name`` (None: any message; a misspelt keyword is a TypeError)."""
    for kw, exc, name in cases:
        with test.assertRaises(exc, msg='%s(%r)' % (cls.__name__, kw)) as c:
            cls(**kw)
        if name is not None:
            test.assertIn(name, str(c.exception))


class TestScriptParams(unittest.TestCase):

    def test_presets_and_command_line(self):
        small = dict(n=10, top=8.0, shapes=('rice', 'tetra'), flag=False)
        paper = dict(n=500, top=12.0)
        a = ex.common.scriptParams('doc', small, paper, argv=[])
        self.assertEqual((a.n, a.top, a.shapes, a.paper), (10, 8.0, ('rice', 'tetra'), False))
        a = ex.common.scriptParams('doc', small, paper, argv=['--paper', '--n=7', '--shapes=yermis'])
        self.assertEqual((a.n, a.top, a.shapes, a.paper), (7, 12.0, ('yermis', ), True))
        self.assertEqual(a.explicit, {'paper', 'n', 'shapes'})
        with self.assertRaises(SystemExit):
            ex.common.scriptParams('doc', small, paper, argv=['--nn=3'])

    def test_checks(self):
        self.assertEqual(ex.common.numbers('0.2, 0.3', 'aspects'), (0.2, 0.3))
        with self.assertRaises(ValueError) as c:
            ex.common.numbers('0.2,-1', 'aspects')
        self.assertIn('aspects[1]', str(c.exception))
        masks, grains = ex.common.boundaryMasks(3)
        self.assertEqual([m & n for m in masks for n in masks if m != n], [0] * 6)
        self.assertTrue(all(m & grains for m in masks))


class TestHopper(unittest.TestCase):

    def test_rice_discharges_completely(self):
        h = ex.Hopper(shape='rice', **HOPPER)
        h.build()
        masses = [O.bodies[i].state.mass for i in h.grainIds]
        self.assertAlmostEqual(h.totalMass, sum(masses), delta=1e-12 * h.totalMass)
        # no initial overlap: the grid was built so, the first step must find no grain contact
        O.run(1, True)
        grainSet = set(h.grainIds)
        touching = [i for i in O.interactions if i.isReal and i.id1 in grainSet and i.id2 in grainSet]
        self.assertEqual(touching, [])
        h.fill()
        self.assertLess(h.settledKinetic, 0.05 * h.grainMass * h.gravity * h.span * h.n)
        h.discharge()
        r = h.results()
        self.assertGreaterEqual(r['dischargedFraction'], 0.95)
        self.assertFalse(r['jammed'])
        self.assertLess(r['massBalance'], 1e-12)
        self.assertGreater(r['flowRate'], 0)

    def test_bad_parameters(self):
        assertRejected(self, ex.Hopper, [(dict(shape='banana'), ValueError, 'shape'), (dict(opening=-1), ValueError, 'opening'),
                                         (dict(opening=9, top=8), ValueError, 'top'), (dict(n=2.5), TypeError, 'n'),
                                         (dict(fillDamping=1), ValueError, 'fillDamping'), (dict(openning=3), TypeError, None)])

    def test_critical_aspect(self):
        c, h = ex.hopper.criticalAspect([0.15, 0.2, 0.25, 0.3, 0.4], [True, True, False, False, False])
        self.assertAlmostEqual(c, 0.225)
        self.assertAlmostEqual(h, 0.025)
        self.assertEqual(ex.hopper.criticalAspect([0.2, 0.3], [False, False]), (None, None))

    def test_jamming_probability(self):
        # 4 seeds at each of three aspect ratios: all jammed, half, none -> the 1/2 crossing at 0.25
        aspects = [0.2] * 4 + [0.25] * 4 + [0.3] * 4
        jammed = [True] * 4 + [True, False, True, False] + [False] * 4
        jp = ex.hopper.jammingProbability(aspects, jammed, draws=2000)
        self.assertEqual([(t['aspect'], t['runs'], t['jammed']) for t in jp['table']], [(0.2, 4, 4), (0.25, 4, 2), (0.3, 4, 0)])
        self.assertAlmostEqual(jp['critical'], 0.25, delta=1e-12)
        for t in jp['table']:
            self.assertTrue(0 <= t['low'] <= t['probability'] <= t['high'] <= 1)
        # Wilson interval of 2 of 4: 0.150..0.850
        self.assertAlmostEqual(jp['table'][1]['low'], 0.1500, delta=1e-3)
        self.assertAlmostEqual(jp['table'][1]['high'], 0.8500, delta=1e-3)
        # the interval holds the estimate and is wider than nothing, narrower than the range
        lo = jp['low'] if jp['low'] is not None else 0.2
        hi = jp['high'] if jp['high'] is not None else 0.3
        self.assertLess(lo, 0.25)
        self.assertGreater(hi, 0.25)
        self.assertGreater(jp['crossingDraws'], 0.5)
        # more seeds give a narrower interval
        jp4 = ex.hopper.jammingProbability(aspects * 4, jammed * 4, draws=2000)
        self.assertLess(jp4['high'] - jp4['low'], hi - lo)
        # a non-monotone sample is pooled: 1, 1/4, 3/4, 0 -> 1, 1/2, 1/2, 0; crossing at the first 1/2
        self.assertEqual(ex.hopper._nonIncreasing([1, 0.25, 0.75, 0], [4, 4, 4, 4]), [1, 0.5, 0.5, 0])
        self.assertAlmostEqual(ex.hopper.halfCrossing([0.1, 0.2, 0.3, 0.4], [1, 0.5, 0.5, 0]), 0.2)
        self.assertAlmostEqual(ex.hopper.halfCrossing([0.1, 0.2], [0.9, 0.1]), 0.15)
        # no crossing: all flowing
        self.assertIsNone(ex.hopper.jammingProbability([0.3, 0.4], [False, False], draws=100)['critical'])
        with self.assertRaises(ValueError):
            ex.hopper.jammingProbability([0.2, 0.3], [True])


class TestTriaxial(unittest.TestCase):

    def shear(self, path):
        """The CI test of ``path``: consolidated within tolerance, then sheared; (analysis, curves)."""
        t = ex.Triaxial(path=path, **TRIAXIAL)
        t.build()
        t.consolidate()
        self.assertTrue(t.consolidated, 'consolidation stress error %.3f' % t.consolidationError)
        t.shear()
        return t.analysis(), t.curves()

    def test_compression(self):
        r, c = self.shear('compression')
        # the servo holds the lateral walls at the confining pressure
        self.assertLess(r['meanServoError'], 0.10)
        self.assertLess(r['servoError'], 0.30)
        # q/p starts at about 0 (isotropic consolidation) and rises to a peak
        self.assertLess(c['eta'][0], 0.1)
        self.assertGreater(r['peakEta'], 0.3)
        self.assertGreater(r['phi'], 5.0)
        # the axial strain reached, at the imposed rate
        self.assertGreaterEqual(c['eps'][-1, 2], TRIAXIAL['maxStrain'])
        self.assertLess(r['peakEta'], 3.0)  # M_c = 6 sin(phi) / (3 - sin(phi)) <= 3

    def test_extension_at_constant_mean_stress(self):
        r, c = self.shear('extension')
        # the lateral servo keeps p at the confining pressure while the top wall moves up
        self.assertLess(r['meanServoError'], 0.05)
        self.assertLess(r['servoError'], 0.20)
        # extension: the sample lengthens along z, shortens along x and y, and the walls keep it
        # loaded (the top wall moved up instead lost it: sigma_z about 0, q/p at the limit 1.5)
        self.assertLess(c['eps'][-1, 2], -0.5 * TRIAXIAL['maxStrain'])
        # the lateral walls follow the sample in, both of them (a dense sample dilates: less than
        # the isochoric half of the axial strain each)
        self.assertGreater(c['eps'][-1, 0], 0.1 * TRIAXIAL['maxStrain'])
        self.assertGreater(c['eps'][-1, 1], 0.1 * TRIAXIAL['maxStrain'])
        self.assertGreater(r['sigmaZMin'], 0.1)
        self.assertLess(c['eta'][0], 0.1)
        self.assertGreater(r['peakEta'], 0.3)
        self.assertLess(r['peakEta'], 1.35)
        # q < 0 (sigma_z the minor stress) at the end
        self.assertLess(c['q'][-1], 0)
        self.assertGreaterEqual(r['epsDAtPeak'], 0)
        self.assertGreaterEqual(c['epsD'][-1], TRIAXIAL['maxStrain'])

    def test_stiffness_number(self):
        # kn = kappa p d with d the bounding diameter, ks in the given ratio, passed to the Ip2
        t = ex.Triaxial(aspect=0.5, n=8, pressure=40.0, kn=1e4, ks=8e3, kappa=1500, quiet=True)
        t.build()
        from yade.wrapper import Ip2_FrictMat_FrictMat_SpheroPolyPhys
        ip2 = [f for e in O.engines if hasattr(e, 'physDispatcher') for f in e.physDispatcher.functors
               if isinstance(f, Ip2_FrictMat_FrictMat_SpheroPolyPhys)][0]
        self.assertAlmostEqual(ip2.kn / (1500 * 40.0 * t.span), 1.0, delta=1e-12)
        self.assertAlmostEqual(ip2.ks / ip2.kn, 0.8, delta=1e-12)
        t = ex.Triaxial(aspect=0.5, n=8, pressure=40.0, kn=1e4, ks=8e3, quiet=True)
        t.build()
        self.assertEqual((t.knUsed, t.ksUsed), (1e4, 8e3))
        with self.assertRaises(ValueError) as c:
            ex.Triaxial(kappa=-1)
        self.assertIn('kappa', str(c.exception))

    def test_bad_parameters(self):
        assertRejected(self, ex.Triaxial, [(dict(path='shear'), ValueError, 'path'), (dict(aspect=1.5), ValueError, 'aspect'),
                                           (dict(aspect=0), ValueError, 'aspect'), (dict(pressure=0), ValueError, 'pressure'), (dict(n=4), ValueError, 'n'),
                                           (dict(loadedFraction=1), ValueError, 'loadedFraction'), (dict(contactSet='voronoi'), ValueError, 'contactSet'),
                                           (dict(confining=100), TypeError, None)])
        # integralGain is kept for the shear; the servo starts proportional only
        t = ex.Triaxial(integralGain=0.1)
        self.assertEqual(t.integralGainShear, 0.1)

    def test_extension_by_unloading(self):
        r, c = self.shear('extensionUnloading')
        # the lateral walls keep the confining pressure while the top wall moves up and unloads
        self.assertLess(r['meanServoError'], 0.10)
        self.assertLess(r['servoError'], 0.30)
        self.assertLess(c['eps'][-1, 2], -0.5 * TRIAXIAL['maxStrain'])
        # sigma_z falls below the lateral stress: q < 0, |q|/p up from about 0, below the
        # tension-free 1.5
        self.assertLess(c['q'][-1], 0)
        self.assertLess(c['sigma'][-1, 2], 0.9 * c['sigma'][-1, :2].mean())
        self.assertLess(c['eta'][0], 0.1)
        self.assertGreater(r['peakEta'], 0.3)
        self.assertLess(r['peakEta'], 1.5)
        # the angles come from states with every wall loaded, which the summary counts
        self.assertGreater(r['loadedShare'], 0.5)
        self.assertGreaterEqual(r['minWallStress'], 0.0)

    def test_loaded_walls_only(self):
        # analysis() takes the peak and critical-state q/p from states in which every wall carries
        # loadedFraction of the pressure: a synthetic record whose largest q/p comes with an
        # unloaded wall (sigma_z = 0, the tension-free limit) must not give the angle
        t = ex.Triaxial(aspect=0.5, n=8, pressure=100.0, path='extensionUnloading', loadedFraction=0.05, quiet=True)
        t.build()
        t.L0, t.porosity0, t.consolidationError, t.maxOverlap = [1.0, 1.0, 1.0], 0.4, 0.0, 0.0
        rows = []
        for k in range(50):
            sz = 100.0 - 1.8 * k if k < 40 else 2.0 * (49 - k)  # unloads to 28, then falls to 0
            L = [1.0 - 0.001 * k, 1.0 - 0.001 * k, 1.0 + 0.002 * k]
            rows.append([0.01 * k] + L + [100.0, 100.0, sz, 40, min(100.0, sz)])
        t.records = rows
        r = t.analysis()
        c = t.curves()
        loaded = c['minWall'] >= 5.0
        self.assertAlmostEqual(r['peakEta'], float(c['eta'][loaded].max()), delta=1e-12)
        self.assertLess(r['peakEta'], float(c['eta'].max()) - 0.1)
        self.assertLess(r['loadedShare'], 1.0)
        # every state unloaded: no angle
        for row in t.records:
            row[-1] = 0.0
        self.assertTrue(math.isnan(t.analysis()['phi']))

    def test_inertial_number(self):
        # strainRate = I / (d sqrt(rho / p)), d the bounding diameter; the analysis reports I
        t = ex.Triaxial(aspect=0.4, n=8, pressure=50.0, density=2.0, inertialNumber=1e-3, quiet=True)
        t.build()
        self.assertAlmostEqual(t.strainRate * t.span * math.sqrt(2.0 / 50.0), 1e-3, delta=1e-15)
        with self.assertRaises(ValueError) as c:
            ex.Triaxial(inertialNumber=-1)
        self.assertIn('inertialNumber', str(c.exception))

    def test_group_runs(self):
        rows = [
            dict(path='compression', aspect=0.3, n=125, inertialNumber=1e-3, safety=0.5, phi=p, phiCritical=p - 5, psi=float('nan'), peakEta=1.0,
                 criticalEta=0.9) for p in (30.0, 32.0, 34.0)
        ]
        rows.append(
            dict(path='compression', aspect=0.3, n=250, inertialNumber=1e-3, safety=0.5, phi=31.0, phiCritical=float('nan'), psi=10.0, peakEta=1.0,
                 criticalEta=0.9))
        # the same set-up at a smaller time step is a group of its own
        rows.append(dict(rows[0], safety=0.25, phi=40.0))
        g = ex.triaxial.groupRuns(rows)
        self.assertEqual([(x['n'], x['safety'], x['runs']) for x in g], [(125, 0.25, 1), (125, 0.5, 3), (250, 0.5, 1)])
        g = [x for x in g if x['safety'] == 0.5]
        self.assertAlmostEqual(g[0]['phi'], 32.0)
        self.assertAlmostEqual(g[0]['phi_sd'], 2.0)
        self.assertEqual((g[0]['phi_min'], g[0]['phi_max']), (30.0, 34.0))
        self.assertEqual(g[0]['psi_runs'], 0)
        self.assertTrue(math.isnan(g[0]['psi']))
        self.assertTrue(math.isnan(g[1]['phi_sd']))
        self.assertEqual(g[1]['phiCritical_runs'], 0)

    def test_angles(self):
        # Drucker-Prager matched to Mohr-Coulomb, both ways: M_c = 6 sin(phi)/(3 - sin(phi))
        phi = math.radians(30)
        Mc = 6 * math.sin(phi) / (3 - math.sin(phi))
        Me = 6 * math.sin(phi) / (3 + math.sin(phi))
        self.assertAlmostEqual(math.asin(3 * Mc / (6 + Mc)), phi)
        self.assertAlmostEqual(math.asin(3 * Me / (6 - Me)), phi)


class TestRoughBlock(unittest.TestCase):

    def test_stick_slip(self):
        rb = ex.RoughBlock(**ROUGH)
        rb.build()
        rb.settle()
        # the block rests on the base under the load: the contact force carries it
        i = O.interactions[rb.baseId, rb.blockId]
        self.assertTrue(i.isReal)
        self.assertAlmostEqual(O.forces.f(rb.baseId)[2] / rb.load, -1.0, delta=0.1)
        rb.pull()
        r = rb.analysis()
        import numpy as np
        rec = np.array(rb.records)
        F = rec[:, 5]
        drops = ex.roughblock.forceDrops(F, 0.05 * r['meanForce'])
        self.assertGreaterEqual(len(drops), 1)
        first = drops[0]
        # while stuck the spring force grows (k x tip travel) ...
        k0 = max(0, first[0] - 50)
        self.assertGreater(F[first[0]], F[k0])
        # ... then drops by a good part of the mean force
        self.assertGreater(first[2], 0.1 * r['meanForce'])
        self.assertGreater(r['stuckFraction'], 0.3)
        self.assertGreater(r['apparentFriction'], 0.02)

    def test_force_drops(self):
        F = [0, 1, 2, 3, 1, 2, 3, 4, 5, 0.5, 1]
        d = ex.roughblock.forceDrops(F, 0.5)
        self.assertEqual([(a, b) for a, b, _ in d], [(3, 4), (8, 9)])
        self.assertAlmostEqual(d[1][2], 4.5)

    def test_bad_parameters(self):
        assertRejected(self, ex.RoughBlock, [(dict(speed=0), ValueError, 'speed'), (dict(tilt=95), ValueError, 'tilt'),
                                             (dict(asperities=2.5), TypeError, 'asperities'), (dict(samples=5), ValueError, 'samples'),
                                             (dict(velocity=1), TypeError, None)])


if __name__ == '__main__':
    unittest.main()
