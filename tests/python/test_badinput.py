"""Bad input: every invalid argument raises a clear Python exception naming the problem, and
leaves the scene as it was (same bodies, engines, materials, time step, shape attributes)."""
import math
import unittest
import warnings

from common import O, reset, spheropoly, Vector3, Quaternion, tmpfile, plate
from yade.wrapper import (FrictMat, SpheroPoly, Ip2_FrictMat_FrictMat_SpheroPolyPhys, Ig2_SpheroPoly_SpheroPoly_SpheroPolyGeom,
                          Ig2_Sphere_SpheroPoly_SpheroPolyGeom, Ig2_Facet_SpheroPoly_SpheroPolyGeom, InteractionBalancer)

NAN, INF = float('nan'), float('inf')
BAD_NUMBERS = (NAN, INF, -INF)


def snapshot():
    """What an invalid call must not change."""
    shapes = []
    for b in O.bodies:
        s = b.shape
        if isinstance(s, SpheroPoly):
            shapes.append((b.id, [tuple(v) for v in s.vertices], [tuple(e) for e in s.edges], [list(f) for f in s.faces], s.radius))
        else:
            shapes.append((b.id, type(s).__name__))
    return dict(nBodies=len(O.bodies), engines=[type(e).__name__ for e in O.engines], nMaterials=len(O.materials), dt=O.dt, iter=O.iter, shapes=shapes,
                pos=[tuple(b.state.pos) for b in O.bodies])


class SceneKept(unittest.TestCase):
    """A small scene (a plate, a cube, engines) that every test compares before and after."""

    def setUp(self):
        reset()
        O.materials.append(FrictMat(density=1000, frictionAngle=0.4, label='grain'))
        O.bodies.append(plate())
        O.bodies.append(spheropoly.cube(edge=1.0, radius=0.1, center=(0, 0, 1)))
        O.engines = spheropoly.engines(kn=1e5, en=0.5)
        O.dt = spheropoly.timeStep()
        self.before = snapshot()

    def tearDown(self):
        self.assertEqual(snapshot(), self.before, 'the scene changed after an invalid call')

    def bad(self, exc, words, fn, *args, **kw):
        """fn(*args, **kw) raises exc whose message contains every word of `words`."""
        with self.assertRaises(exc) as cm:
            fn(*args, **kw)
        msg = str(cm.exception)
        for w in words.split('|'):
            self.assertIn(w, msg, 'message %r does not name %r' % (msg, w))
        return msg


# ---------------------------------------------------------------- malformed shapes
SQUARE = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)]
TETRA = [(1, 1, 1), (1, -1, -1), (-1, 1, -1), (-1, -1, 1)]
TETRA_OUT = [(0, 1, 2), (0, 3, 1), (0, 2, 3), (1, 3, 2)]


class TestMalformedShapes(SceneKept):
    """Every validation rule of SpheroPoly, through the factories and through SpheroPoly itself."""

    CASES = [
        # (words in the message, vertices, edges, faces)
        ('out of range', SQUARE, [(0, 4)], []),
        ('out of range', SQUARE, [(0, -1)], []),
        ('out of range', SQUARE, [], [(0, 1, 7)]),
        ('zero length', [(0, 0, 0), (0, 0, 0)], [(0, 1)], []),
        ('zero length', [(0, 0, 0), (1, 0, 0), (1 + 1e-14, 0, 0)], [(0, 1), (1, 2)], []),
        ('itself', SQUARE, [(2, 2)], []),
        ('not planar', [(0, 0, 0), (1, 0, 0), (1, 1, 0.1), (0, 1, 0)], [], [(0, 1, 2, 3)]),
        ('not convex', [(0, 0, 0), (2, 0, 0), (1, 0.3, 0), (1, 2, 0)], [], [(0, 1, 2, 3)]),
        ('at least 3', SQUARE, [], [(0, 1)]),
        ('twice', SQUARE, [], [(0, 1, 1, 2)]),
        ('more than two faces', [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1)], [], [(0, 1, 2), (1, 0, 3), (0, 1, 4)]),
        ('same direction', SQUARE, [], [(0, 1, 2), (0, 1, 3)]),
        ('inwards', TETRA, [], [tuple(reversed(f)) for f in TETRA_OUT]),
        ('degenerate', [(0, 0, 0), (1, 0, 0), (2, 0, 0)], [], [(0, 1, 2)]),
        ('finite', [(0, 0, NAN), (1, 0, 0)], [(0, 1)], []),
    ]

    def test_fromCore(self):
        for words, v, e, f in self.CASES:
            with self.subTest(words=words, edges=e, faces=f):
                self.bad(ValueError, words, spheropoly.fromCore, v, e, f, radius=0.1)

    def test_SpheroPoly_constructor(self):
        for words, v, e, f in self.CASES:
            if words == 'finite':
                continue  # Vector3 from a tuple with NaN is a valid Vector3: tested by assignment below
            with self.subTest(words=words, edges=e, faces=f):
                self.bad(ValueError, words, SpheroPoly, vertices=v, edges=e, faces=[list(x) for x in f], radius=0.1)

    def test_assignment_keeps_shape(self):
        """Assigning invalid geometry to a shape in the scene restores its previous geometry."""
        s = O.bodies[1].shape
        for attr, value, words in (('radius', -1.0, 'radius'), ('radius', 0.0, 'radius'), ('radius', NAN, 'radius'), ('radius', INF, 'radius'),
                                   ('vertices', [Vector3(0, 0, 0)] * 8, 'degenerate'), ('vertices', [Vector3(NAN, 0, 0)] + list(s.vertices)[1:], 'finite'),
                                   ('edges', [(0, 99)], 'out of range'), ('faces', [[0, 1]], 'at least 3'), ('faces', [[0, 1, 2, 3]] * 3, 'same direction')):
            with self.subTest(attr=attr, value=value):
                self.bad(ValueError, words, setattr, s, attr, value)

    def test_polyhedron_and_polygon(self):
        self.bad(ValueError, 'fewer than 3', spheropoly.polyhedron, SQUARE, [(0, 1)], 0.1)
        self.bad(ValueError, 'out of range', spheropoly.polyhedron, SQUARE, [(0, 1, 9)], 0.1)
        self.bad(ValueError, 'inwards', spheropoly.polyhedron, TETRA, [tuple(reversed(f)) for f in TETRA_OUT], 0.1)
        self.bad(ValueError, 'degenerate', spheropoly.polygon, [(0, 0, 0), (1, 0, 0), (2, 0, 0)], 0.1)
        self.bad(ValueError, 'at least 3', spheropoly.polygon, [(0, 0, 0), (1, 0, 0)], 0.1)
        self.bad(ValueError, 'at least 2', spheropoly.polyline, [(0, 0, 0)], 0.1)
        self.bad(ValueError, 'coplanar', spheropoly.convexHull, SQUARE, 0.1)
        self.bad(ValueError, 'coplanar', spheropoly.convexHull, [(0, 0, 0)] * 5, 0.1)
        self.bad(ValueError, 'at least 4', spheropoly.convexHull, SQUARE[:3], 0.1)


# ---------------------------------------------------------------- numbers
FACTORIES = {
    # name: (callable taking **kw, the keyword arguments of a valid call)
    'sphere': (spheropoly.sphere, dict(radius=0.2)),
    'rice': (spheropoly.rice, dict(length=1.0, radius=0.1)),
    'tetra': (spheropoly.tetra, dict(edge=1.0, radius=0.1)),
    'cube': (spheropoly.cube, dict(edge=1.0, radius=0.1)),
    'box': (spheropoly.box, dict(extents=(1.0, 0.5, 0.2), radius=0.1)),
    'yermis': (spheropoly.yermis, dict(length=1.0, radius=0.1)),
    'riceFromAspect': (spheropoly.riceFromAspect, dict(aspect=0.5, volume=1.0)),
    'yermisFromAspect': (spheropoly.yermisFromAspect, dict(aspect=0.5, volume=1.0)),
    'polyline': (spheropoly.polyline, dict(points=[(0, 0, 0), (1, 0, 0), (1, 1, 0)], radius=0.1)),
    'polygon': (spheropoly.polygon, dict(points=SQUARE, radius=0.1)),
    'polyhedron': (spheropoly.polyhedron, dict(vertices=TETRA, faces=TETRA_OUT, radius=0.1)),
    'convexHull': (spheropoly.convexHull, dict(points=TETRA + [(0, 0, 0)], radius=0.1)),
    'fromCore': (spheropoly.fromCore, dict(vertices=[(0, 0, 0), (1, 0, 0)], edges=[(0, 1)], radius=0.1)),
}
SCALARS = ('radius', 'length', 'edge', 'aspect', 'volume')
VECTORS = ('extents', )
POINT_LISTS = ('points', 'vertices')


class TestNumbers(SceneKept):

    def test_valid_calls_work(self):
        for name, (fn, kw) in FACTORIES.items():
            with self.subTest(factory=name):
                self.assertGreater(fn(**kw).state.mass, 0)

    def test_scalar_arguments(self):
        """Zero, negative, NaN and inf in every scalar argument of every factory: ValueError naming it."""
        for name, (fn, kw) in FACTORIES.items():
            for arg in SCALARS:
                if arg not in kw:
                    continue
                for value in (0.0, -1.0) + BAD_NUMBERS:
                    with self.subTest(factory=name, arg=arg, value=value):
                        self.bad(ValueError, arg, fn, **dict(kw, **{arg: value}))
        for name in ('riceFromAspect', 'yermisFromAspect'):
            fn, kw = FACTORIES[name]
            self.bad(ValueError, 'aspect', fn, **dict(kw, aspect=1.5))
        self.bad(TypeError, 'radius', spheropoly.sphere, radius='big')
        self.bad(TypeError, 'radius', spheropoly.fromCore, [(0, 0, 0)])

    def test_vector_arguments(self):
        """NaN/inf in center (every factory), extents, and in any point or vertex."""
        for name, (fn, kw) in FACTORIES.items():
            for bad in BAD_NUMBERS:
                with self.subTest(factory=name, center=bad):
                    self.bad(ValueError, 'center|finite', fn, **dict(kw, center=(0, bad, 0)))
                for arg in VECTORS:
                    if arg in kw:
                        with self.subTest(factory=name, arg=arg, value=bad):
                            self.bad(ValueError, arg + '|finite', fn, **dict(kw, **{arg: (1.0, bad, 1.0)}))
                for arg in POINT_LISTS:
                    if arg in kw:
                        pts = [list(p) for p in kw[arg]]
                        pts[1][2] = bad
                        with self.subTest(factory=name, arg=arg, value=bad):
                            self.bad(ValueError, '1|finite', fn, **dict(kw, **{arg: pts}))
            with self.subTest(factory=name, center='2 components'):
                self.bad(ValueError, 'center|3 components', fn, **dict(kw, center=(0, 0)))
        for e in ((1, 0, 1), (1, -1, 1)):
            self.bad(ValueError, 'extents[1]', spheropoly.box, e, 0.1)

    def test_orientation(self):
        for name, (fn, kw) in FACTORIES.items():
            for q in (Quaternion(NAN, 0, 0, 1), Quaternion(INF, 0, 0, 1), Quaternion(0, 0, 0, 0)):
                with self.subTest(factory=name, q=q):
                    self.bad(ValueError, 'orientation', fn, **dict(kw, orientation=q))
            with self.subTest(factory=name, q='tuple'):
                self.bad(TypeError, 'orientation|Quaternion', fn, **dict(kw, orientation=(1, 0, 0, 0)))
        # A finite, non-unit quaternion is normalised, not refused.
        b = spheropoly.cube(1.0, 0.1, orientation=Quaternion(2, 0, 0, 0))
        self.assertAlmostEqual(b.state.ori.norm(), 1.0, 12)

    def test_unknown_keywords(self):
        for name, (fn, kw) in FACTORIES.items():
            with self.subTest(factory=name):
                self.bad(TypeError, 'bogus', fn, **dict(kw, bogus=1))
        self.bad(TypeError, 'bogus', spheropoly.engines, bogus=1)
        self.bad(TypeError, 'bogus', spheropoly.timeStep, bogus=1)
        self.bad(TypeError, 'bogus', spheropoly.massProperties, O.bodies[1].shape, bogus=1)


class TestMaterial(SceneKept):
    """A factory given a material of zero, negative or non-finite density (the body would have no
    mass and the integration divides by it), or a friction angle outside [0, pi/2)."""

    def test_density(self):
        for rho in (0.0, -1000.0, NAN, INF):
            m = FrictMat(density=rho, label='bad')
            for name, (fn, kw) in FACTORIES.items():
                with self.subTest(density=rho, factory=name):
                    self.bad(ValueError, 'density', fn, **dict(kw, material=m))

    def test_friction_angle(self):
        for phi in (-0.1, math.pi / 2, 2.0, NAN):
            m = FrictMat(density=1000, frictionAngle=phi)
            with self.subTest(frictionAngle=phi):
                self.bad(ValueError, 'frictionAngle', spheropoly.cube, 1.0, 0.1, material=m)
        # The limits that are valid: 0 (frictionless) and just below pi/2.
        for phi in (0.0, 1.5):
            spheropoly.cube(1.0, 0.1, material=FrictMat(density=1000, frictionAngle=phi))

    def test_massProperties(self):
        s = O.bodies[1].shape
        for rho in (0.0, -1.0, NAN):
            self.bad(ValueError, 'density', spheropoly.massProperties, s, density=rho)
        self.bad(TypeError, 'SpheroPoly', spheropoly.massProperties, 'cube')


class TestFunctors(SceneKept):
    """Ip2 and Ig2 parameters out of range: ValueError on assignment and in the constructor, and
    the old value is kept (also the functors inside O.engines)."""

    IP2_BAD = [('kn', 0.0, 'kn'), ('kn', -1.0, 'kn'), ('kn', INF, 'kn'), ('ks', -1.0, 'ks'), ('mu', -0.1, 'mu'), ('mu', INF, 'mu'), ('en', 0.0, 'en'),
               ('en', -0.5, 'en'), ('en', 1.01, 'en'), ('en', INF, 'en'), ('gammaN', -1.0, 'gammaN'), ('gammaT', -1.0, 'gammaT'), ('gammaT', NAN, 'gammaT')]

    def ip2(self):
        return O.engines[2].physDispatcher.functors[0]

    def test_ip2_assignment_keeps_old_value(self):
        for ip2 in (self.ip2(), Ip2_FrictMat_FrictMat_SpheroPolyPhys(), Ip2_FrictMat_FrictMat_SpheroPolyPhys(kn=1e4, mu=0.2, en=0.9)):
            for attr, value, words in self.IP2_BAD:
                old = [getattr(ip2, a) for a in ('kn', 'ks', 'mu', 'en', 'gammaN', 'gammaT')]
                with self.subTest(ip2=ip2, attr=attr, value=value):
                    self.bad(ValueError, words, setattr, ip2, attr, value)
                    now = [getattr(ip2, a) for a in ('kn', 'ks', 'mu', 'en', 'gammaN', 'gammaT')]
                    self.assertEqual([repr(x) for x in now], [repr(x) for x in old])
            # Still usable: a valid assignment afterwards works and the next error names its own attribute.
            ip2.mu = 0.3
            self.assertEqual(ip2.mu, 0.3)

    def test_ip2_en_and_gammaN(self):
        ip2 = self.ip2()
        self.bad(ValueError, 'en or gammaN', setattr, ip2, 'gammaN', 1.0)
        self.assertTrue(math.isnan(ip2.gammaN))
        self.assertEqual(ip2.en, 0.5)

    def test_ip2_constructor(self):
        for attr, value, words in self.IP2_BAD:
            with self.subTest(attr=attr, value=value):
                self.bad(ValueError, words, Ip2_FrictMat_FrictMat_SpheroPolyPhys, **{attr: value})
        self.bad(ValueError, 'en or gammaN', Ip2_FrictMat_FrictMat_SpheroPolyPhys, en=0.5, gammaN=1.0)
        for kw in (dict(kn=1, mu=-1), dict(en=2)):
            self.bad(ValueError, 'restitution' if 'en' in kw else 'mu', spheropoly.engines, **kw)

    def test_contact_set(self):
        self.bad(ValueError, 'contactSet|bogus', spheropoly.engines, contactSet='bogus')
        for cls in (Ig2_SpheroPoly_SpheroPoly_SpheroPolyGeom, Ig2_Sphere_SpheroPoly_SpheroPolyGeom, Ig2_Facet_SpheroPoly_SpheroPolyGeom):
            with self.subTest(cls=cls.__name__):
                self.bad(ValueError, 'contactSet|bogus', cls, contactSet='bogus')
                ig = cls(contactSet='paper')
                self.bad(ValueError, 'contactSet|bogus', setattr, ig, 'contactSet', 'bogus')
                self.assertEqual(ig.contactSet, 'paper')
                self.assertTrue(ig.paperSet)
        ig = O.engines[2].geomDispatcher.functors[0]
        self.bad(ValueError, 'contactSet', setattr, ig, 'contactSet', 'Unique ')
        self.assertEqual(ig.contactSet, 'unique')
        # The three names are accepted, each gives its own set (the Voronoi-region rules: 'voronoi').
        for name in ('voronoi', 'paper', 'unique'):
            ig2 = Ig2_SpheroPoly_SpheroPoly_SpheroPolyGeom(contactSet=name)
            self.assertEqual((ig2.contactSet, ig2.paperSet), (name, name == 'paper'))

    def test_handover_blend(self):
        for cls in (Ig2_SpheroPoly_SpheroPoly_SpheroPolyGeom, Ig2_Sphere_SpheroPoly_SpheroPolyGeom, Ig2_Facet_SpheroPoly_SpheroPolyGeom):
            for v in (-0.1, 1.0, 2.0, NAN, INF):
                with self.subTest(cls=cls.__name__, value=v):
                    self.bad(ValueError, 'handoverBlend', cls, handoverBlend=v)
                    ig = cls(handoverBlend=0.1)
                    self.bad(ValueError, 'handoverBlend', setattr, ig, 'handoverBlend', v)
                    self.assertEqual(ig.handoverBlend, 0.1)  # the old value kept
        ig = Ig2_SpheroPoly_SpheroPoly_SpheroPolyGeom(handoverBlend=0)
        self.assertEqual(ig.handoverBlend, 0)

    def test_term_margin(self):
        for cls in (Ig2_SpheroPoly_SpheroPoly_SpheroPolyGeom, Ig2_Sphere_SpheroPoly_SpheroPolyGeom, Ig2_Facet_SpheroPoly_SpheroPolyGeom):
            for v in (-0.1, -1e-300, NAN, INF):
                with self.subTest(cls=cls.__name__, value=v):
                    self.bad(ValueError, 'termMargin', cls, termMargin=v)
                    ig = cls(termMargin=0.2)
                    self.bad(ValueError, 'termMargin', setattr, ig, 'termMargin', v)
                    self.assertEqual(ig.termMargin, 0.2)  # the old value kept
        self.assertEqual(Ig2_SpheroPoly_SpheroPoly_SpheroPolyGeom(termMargin=0).termMargin, 0)

    def test_engine_arguments(self):
        for v in (-1.0, NAN, INF):
            self.bad(ValueError, 'verletDist', spheropoly.engines, verletDist=v)
        for s in (0.0, -0.1, 1.5, NAN):
            self.bad(ValueError, 'safety', spheropoly.timeStep, safety=s)
        for p in (-1, 1.5, NAN, True, '200'):
            self.bad(ValueError, 'balancePeriod', spheropoly.engines, balancePeriod=p)

    def test_balancer_blocks(self):
        for v in (0, -3):
            with self.subTest(value=v):
                self.bad(ValueError, 'blocks', InteractionBalancer, blocks=v)
                b = InteractionBalancer(blocks=8)
                self.bad(ValueError, 'blocks', setattr, b, 'blocks', v)
                self.assertEqual(b.blocks, 8)  # the old value kept


class TestTimeStep(SceneKept):

    def test_warns_above_the_stable_estimate(self):
        crit = spheropoly.timeStep(safety=1)
        with warnings.catch_warnings(record=True) as w:
            warnings.simplefilter('always')
            self.assertAlmostEqual(spheropoly.checkTimeStep(), 0.1, 12)  # O.dt = timeStep(): safety 0.1
            self.assertEqual(len(w), 0)
            ratio = spheropoly.checkTimeStep(2 * crit)
            self.assertAlmostEqual(ratio, 2.0, 12)
        self.assertEqual(len(w), 1)
        self.assertTrue(issubclass(w[0].category, spheropoly.TimeStepWarning))
        self.assertIn('unstable', str(w[0].message))
        with self.assertWarns(spheropoly.TimeStepWarning):
            saved = O.dt
            try:
                O.dt = 1.5 * crit
                spheropoly.checkTimeStep()
            finally:
                O.dt = saved
        for dt in (0.0, -1.0, NAN, INF):
            self.bad(ValueError, 'dt', spheropoly.checkTimeStep, dt)

    def test_no_engines(self):
        engines = O.engines
        O.engines = []
        try:
            self.bad(RuntimeError, 'Ip2', spheropoly.checkTimeStep, 1e-4)
        finally:
            O.engines = engines


class TestFiles(SceneKept):
    """O.load of a file that does not parse raises. YADE's O.load replaces the scene by an empty
    one before it parses (Omega::loadSimulation, YADE core), so a failed load does NOT leave the
    scene: these tests assert the error, assert that limitation (so that a YADE that keeps the
    scene makes them fail and they can be tightened), and the workaround, O.saveTmp() before
    loading and O.loadTmp() after a failure, which restores the scene exactly."""

    def loadFails(self, path, exceptions=(RuntimeError, )):
        O.saveTmp('beforeLoad')
        with self.assertRaises(exceptions) as cm:
            O.load(path)
        self.assertEqual(len(O.bodies), 0, 'YADE now keeps the scene on a failed load: tighten this test')
        O.loadTmp('beforeLoad')
        return str(cm.exception)

    def test_garbage_files(self):
        cases = [('.xml', b'this is not <a yade> file', 'XML'), ('.xml', b'<?xml version="1.0"?>\n<boost_serialization>\n', ''),
                 ('.yade.gz', b'\x1f\x8bgarbage', 'gzip'), ('.xml.bz2', b'BZh9 nonsense', '')]
        for suffix, data, words in cases:
            path = tmpfile(suffix)
            with open(path, 'wb') as f:
                f.write(data)
            with self.subTest(suffix=suffix, data=data[:20]):
                self.assertIn(words, self.loadFails(path))
        # A missing file is refused before the scene is touched.
        self.bad(RuntimeError, "doesn't exist", O.load, '/nonexistent/spheropoly.xml')
        self.assertEqual(snapshot(), self.before)

    def test_binary_garbage(self):
        """Binary garbage: boost's binary archive reads a huge length and raises MemoryError, not
        a message naming the file (YADE core; reported)."""
        path = tmpfile('.yade')
        with open(path, 'wb') as f:
            f.write(b'\x00\x01\x02\x03' * 64)
        self.loadFails(path, (RuntimeError, MemoryError))

    def test_truncated_save(self):
        """A real save, cut in half, does not load; O.loadTmp restores the scene."""
        for suffix in ('.xml', '.yade.gz'):
            path = tmpfile(suffix)
            O.save(path)
            data = open(path, 'rb').read()
            with open(path, 'wb') as f:
                f.write(data[:len(data) // 2])
            with self.subTest(suffix=suffix):
                self.loadFails(path, (RuntimeError, MemoryError))

    def test_load_helper_keeps_the_scene(self):
        """spheropoly.load: every file above that O.load fails on raises LoadError naming the file
        and leaves the scene as it was (tearDown compares it); a real save loads."""
        good = tmpfile('.yade.gz')
        O.save(good)
        truncated = tmpfile('.xml')
        O.save(truncated)
        data = open(truncated, 'rb').read()
        cases = [('.xml', b'this is not <a yade> file'), ('.yade.gz', b'\x1f\x8bgarbage'), ('.xml.bz2', b'BZh9 nonsense'), ('.yade', b'\x00\x01\x02\x03' * 64),
                 ('.xml', data[:len(data) // 2])]
        for suffix, content in cases:
            path = tmpfile(suffix)
            with open(path, 'wb') as f:
                f.write(content)
            with self.subTest(suffix=suffix, data=content[:20]):
                with self.assertRaises(spheropoly.LoadError) as cm:
                    spheropoly.load(path)
                self.assertIn(path, str(cm.exception))
                self.assertEqual(snapshot(), self.before)
        self.bad(FileNotFoundError, 'no such file', spheropoly.load, '/nonexistent/spheropoly.xml')
        O.bodies.erase(1)
        spheropoly.load(good)
        self.assertEqual(snapshot(), self.before)


if __name__ == '__main__':
    unittest.main()
