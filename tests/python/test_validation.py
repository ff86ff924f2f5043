"""One validation (issue 23, item 2): SpheroPoly(...), the factories and the mass properties agree
on accept/reject for generated near-degenerate cores, on both sides of each named tolerance
(SpheroPoly.tolerances(), kernel/Tolerances.hpp): faces just off planar, just not convex, of just
no area, edges just too short, face vertices just coincident. A factory that takes the core as it
is (fromCore, polyline) accepts exactly what SpheroPoly accepts (and then its mass properties do
too); the mesh factories (polygon, polyhedron) repair what they can (a face they split, vertices
they weld) and keep a face whole exactly when SpheroPoly accepts it whole."""
import math
import unittest

from common import O, reset, spheropoly, Vector3
from yade.wrapper import SpheroPoly, FrictMat

TOL = SpheroPoly.tolerances()
FACTORS = (0.25, 0.5, 0.9, 1.1, 2.0, 4.0)
R = 0.1


def twistedQuad(k):
    """Vertices alternately +h, -h off z = 0: Newell's normal is z, vertex 1 is 2h off the plane
    through vertex 0, the diameter about sqrt(2): planar while 2h <= planarity x diameter."""
    h = k * TOL['planarity'] * math.sqrt(2) / 2
    return [(0, 0, h), (1, 0, -h), (1, 1, h), (0, 1, -h)], [], [(0, 1, 2, 3)]


def dentedPentagon(k):
    """A unit square with a vertex dented in by e in the middle of its top side: convex while e <=
    convexity / 4 (the turn there is -e against |a||b| = 1/4)."""
    e = k * TOL['convexity'] / 4
    return [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0.5, 1 - e, 0), (0, 1, 0)], [], [(0, 1, 2, 3, 4)]


def sliver(k):
    """A triangle of area k x zeroArea x diameter^2 (diameter 1)."""
    e = 2 * k * TOL['zeroArea']
    return [(0, 0, 0), (1, 0, 0), (0.5, e, 0)], [], [(0, 1, 2)]


def lengthScale(points):
    """The length scale of validation (kernel coreLengthScale): twice the largest distance of a
    point from their mean."""
    n = len(points)
    mean = [sum(p[c] for p in points) / n for c in range(3)]
    return 2 * max(math.sqrt(sum((p[c] - mean[c])**2 for c in range(3))) for p in points)


def shortEdge(k):
    """A polyline whose last edge is k x zeroLength x L (L of the core with that edge at 0)."""
    d = k * TOL['zeroLength'] * lengthScale([(0, 0, 0), (1, 0, 0), (1, 0, 0)])
    return [(0, 0, 0), (1, 0, 0), (1 + d, 0, 0)], [(0, 1), (1, 2)], []


def coincidentFaceVertices(k):
    """A plate whose vertices 1 and 2 are k x zeroLength x L apart."""
    d = k * TOL['zeroLength'] * lengthScale([(0, 0, 0), (1, 0, 0), (1, 0, 0), (0, 1, 0)])
    return [(0, 0, 0), (1, 0, 0), (1, d, 0), (0, 1, 0)], [], [(0, 1, 2, 3)]


# name: (core generator, valid for factors below 1, words of the rule)
FAMILIES = {
    'twisted quad': (twistedQuad, True, 'not planar'),
    'dented pentagon': (dentedPentagon, True, 'not convex'),
    'sliver': (sliver, False, 'zero area'),
    'short edge': (shortEdge, False, 'zero length'),
    'coincident face vertices': (coincidentFaceVertices, False, 'zero length'),
}


# What the mesh factories make of the face cores, given whether SpheroPoly accepts the core as it
# is: (accepted, number of faces, number of vertices); None: not checked.
def meshExpectation(factory, name, shape):
    if name in ('twisted quad', 'dented pentagon'):
        if factory == 'polyhedron' and name == 'dented pentagon' and shape:
            # A valid dent is straight within WELD_REL (1e-7): the vertex is dropped, a square stays.
            return (True, 1, 4)
        return (True, None, None)  # kept whole exactly when valid, else split (checked below)
    if name == 'coincident face vertices' and factory == 'polyhedron':
        return (True, 1, 3)  # closer than WELD_REL x the diagonal: welded into one vertex
    if name == 'sliver' and factory == 'polyhedron':
        return (False, None, None)  # its apex is straight within WELD_REL: dropped, nothing is left
    return (shape, None, None)  # nothing to repair: as SpheroPoly


def outcome(fn, *args, **kw):
    """(accepted, result or the ValueError's message)."""
    try:
        return True, fn(*args, **kw)
    except ValueError as e:
        return False, str(e)


def shapeAccepts(v, e, f):
    return outcome(SpheroPoly, vertices=[Vector3(*p) for p in v], edges=[list(x) for x in e], faces=[list(x) for x in f], radius=R)


class TestAgreement(unittest.TestCase):

    def setUp(self):
        reset()
        O.materials.append(FrictMat(density=1000))

    def cases(self):
        for name, (make, validBelow, rule) in FAMILIES.items():
            for k in FACTORS:
                v, e, f = make(k)
                yield name, k, (k < 1) == validBelow, rule, v, e, f

    def test_the_factories_use_the_shapes_tolerances(self):
        from yade.spheropoly import shapes
        self.assertEqual(shapes.COPLANAR_REL, TOL['coplanar'])
        self.assertEqual(shapes.TOLERANCES, TOL)
        self.assertEqual(sorted(TOL), ['convexity', 'coplanar', 'planarity', 'zeroArea', 'zeroLength'])

    def test_SpheroPoly_on_both_sides_of_each_tolerance(self):
        for name, k, valid, rule, v, e, f in self.cases():
            with self.subTest(core=name, factor=k):
                ok, what = shapeAccepts(v, e, f)
                self.assertEqual(ok, valid, what)
                if not ok:
                    self.assertIn(rule, what)

    def test_fromCore_and_its_mass_agree_with_SpheroPoly(self):
        for name, k, valid, rule, v, e, f in self.cases():
            with self.subTest(core=name, factor=k):
                shape, _ = shapeAccepts(v, e, f)
                ok, what = outcome(spheropoly.fromCore, v, e, f, radius=R)
                self.assertEqual(ok, shape, what)
                if not ok:
                    self.assertIn(rule, what)
                    self.assertNotIn('massProperties', what)  # refused by the shape, not later by the mass

    def test_polyline_agrees_with_SpheroPoly(self):
        for k in FACTORS:
            v, e, f = shortEdge(k)
            with self.subTest(factor=k):
                self.assertEqual(outcome(spheropoly.polyline, v, R)[0], shapeAccepts(v, e, f)[0])

    def test_mesh_factories_keep_a_face_whole_exactly_when_SpheroPoly_does(self):
        for name, k, valid, rule, v, e, f in self.cases():
            if not f:
                continue
            shape, _ = shapeAccepts(v, e, f)
            for factory, call in (('polygon', lambda: spheropoly.polygon(v, R)), ('polyhedron', lambda: spheropoly.polyhedron(v, f, R, closed=False))):
                with self.subTest(core=name, factor=k, factory=factory):
                    ok, body = outcome(call)
                    accepted, nFaces, nVertices = meshExpectation(factory, name, shape)
                    self.assertEqual(ok, accepted, body)
                    if not ok:
                        continue
                    if name in ('twisted quad', 'dented pentagon'):
                        self.assertEqual(len(body.shape.faces) == 1, shape, body.shape.faces)  # whole iff valid
                    if nFaces is not None:
                        self.assertEqual(len(body.shape.faces), nFaces)
                    if nVertices is not None:
                        self.assertEqual(len(body.shape.vertices), nVertices)


if __name__ == '__main__':
    unittest.main()
