"""Every paper shape as a body, with mass properties computed by the library: closed forms,
aspect-ratio factories at constant volume, principal frame, mesh splitting, convex hulls."""
import math
import random
import time
import unittest

from common import O, reset, spheropoly, Vector3, Quaternion, Matrix3
from yade.wrapper import FrictMat, SpheroPoly

PI = math.pi


def capsule(l, R, rho=1.0):
    mc, mh = rho * PI * R * R * l, rho * 2.0 / 3.0 * PI * R**3
    axial = mc * R * R / 2 + 2 * mh * 2 * R * R / 5
    perp = mc * (l * l / 12 + R * R / 4) + 2 * mh * (2 * R * R / 5 + l * l / 4 + 3 * l * R / 8)
    return mc + 2 * mh, axial, perp


def yermisVolume(l, R):
    """Three orthogonal capsules of length l through one centre (valid for l/2 >= R):
    inclusion-exclusion with the Steinmetz bicylinder 16/3 R^3 and tricylinder 8(2-sqrt 2) R^3."""
    return 3 * (PI * R * R * l + 4.0 / 3.0 * PI * R**3) - 3 * 16.0 / 3.0 * R**3 + 8 * (2 - math.sqrt(2)) * R**3


class MassCase(unittest.TestCase):
    """A fresh scene with a density-1 material, and a relative comparison."""

    def setUp(self):
        reset()
        O.materials.append(FrictMat(density=1.0))

    def assertRel(self, a, b, tol=1e-6):
        self.assertLess(abs(a - b), tol * abs(b), '%r vs %r' % (a, b))


class TestMass(MassCase):

    def test_sphere(self):
        b = spheropoly.sphere(0.7)
        m = 4.0 / 3.0 * PI * 0.7**3
        self.assertRel(b.state.mass, m, 1e-12)
        for k in range(3):
            self.assertRel(b.state.inertia[k], 0.4 * m * 0.49, 1e-12)

    def test_rice_closed_form(self):
        for l, R in ((1.0, 0.1), (0.3, 0.5), (2.0, 0.05)):
            b = spheropoly.rice(length=l, radius=R)
            m, axial, perp = capsule(l, R)
            self.assertRel(b.state.mass, m, 1e-12)
            I = list(b.state.inertia)
            self.assertEqual(sum(1 for x in I if abs(x - axial) < 1e-10 * axial), 1, (I, axial))
            self.assertEqual(sum(1 for x in I if abs(x - perp) < 1e-10 * perp), 2, (I, perp))

    def test_rounded_box_steiner(self):
        a, b_, c, R = 1.0, 0.6, 0.3, 0.1
        body = spheropoly.box((a, b_, c), R)
        V = a * b_ * c + 2 * R * (a * b_ + b_ * c + c * a) + PI * R * R * (a + b_ + c) + 4.0 / 3.0 * PI * R**3
        self.assertRel(body.state.mass, V, 1e-12)
        self.assertTrue(body.state.inertia[0] <= body.state.inertia[1] <= body.state.inertia[2])

    def test_limits(self):
        # R -> 0: the polytope's own mass and inertia (cube: m a^2 / 6).
        c = spheropoly.cube(edge=2.0, radius=1e-9)
        self.assertRel(c.state.mass, 8.0, 1e-7)
        self.assertRel(c.state.inertia[0], 8.0 * 4 / 6, 1e-7)

    def test_yermis_against_inclusion_exclusion(self):
        for alpha in (0.2, 0.3, 0.45):
            R = 0.1
            l = 2 * R * (1 - alpha) / alpha
            b = spheropoly.yermis(length=l, radius=R)
            self.assertRel(b.state.mass, yermisVolume(l, R), 1e-6)
            I = b.state.inertia
            self.assertRel(I[0], I[2], 1e-6)  # cubic symmetry: isotropic inertia

    def test_aspect_factories_keep_volume(self):
        for alpha in (0.15, 0.27, 0.4, 0.6):
            y = spheropoly.yermisFromAspect(alpha, volume=0.3)
            self.assertRel(y.state.mass, 0.3, 2e-6)
            L = (y.shape.vertices[1] - y.shape.vertices[2]).norm()  # tip to tip of one arm pair
            self.assertAlmostEqual(spheropoly.aspectRatio(L, y.shape.radius), alpha, 12)
            r = spheropoly.riceFromAspect(alpha, volume=0.3)
            self.assertRel(r.state.mass, 0.3, 1e-12)
            L = (r.shape.vertices[1] - r.shape.vertices[0]).norm()
            self.assertAlmostEqual(spheropoly.aspectRatio(L, r.shape.radius), alpha, 12)

    def test_principal_frame_and_invariance(self):
        rnd = random.Random(5)
        pts = [Vector3(rnd.uniform(-1, 1), rnd.uniform(-1, 0.5), rnd.uniform(-0.3, 1)) for _ in range(12)]
        b1 = spheropoly.convexHull(pts, 0.1)
        q = Quaternion(Vector3(1, 2, 3).normalized(), 0.8)
        b2 = spheropoly.convexHull([q * p + Vector3(5, -2, 1) for p in pts], 0.1)
        self.assertRel(b1.state.mass, b2.state.mass, 1e-12)
        for k in range(3):
            self.assertRel(b1.state.inertia[k], b2.state.inertia[k], 1e-10)
        mp = b1.shape.massProperties()
        self.assertLess(mp['centroid'].norm(), 1e-12)  # stored about the centroid
        I = mp['inertia']
        off = max(abs(I[i, j]) for i in range(3) for j in range(3) if i != j)
        self.assertLess(off, 1e-12 * max(b1.state.inertia))  # and on the principal axes

    def test_convex_hull_merges_coplanar_faces(self):
        corners = [Vector3(x, y, z) for x in (0, 1) for y in (0, 2) for z in (0, 3)]
        b = spheropoly.convexHull(corners + [Vector3(0.5, 1, 1.5)], 0.1)  # an interior point is dropped
        self.assertEqual(len(b.shape.faces), 6)
        self.assertTrue(all(len(f) == 4 for f in b.shape.faces))
        self.assertEqual(len(b.shape.vertices), 8)
        V = 6 + 2 * 0.1 * (2 + 6 + 3) + PI * 0.01 * 6 + 4.0 / 3.0 * PI * 0.001
        self.assertRel(b.state.mass, V, 1e-12)

    def test_polyhedron_splits_nonconvex_faces(self):
        # An L-shaped prism given with its two L-shaped (non-convex) caps as single faces.
        L = [(0, 0, 0), (2, 0, 0), (2, 1, 0), (1, 1, 0), (1, 2, 0), (0, 2, 0)]
        v = [Vector3(*p) for p in L] + [Vector3(p[0], p[1], 1) for p in L]
        faces = [[5, 4, 3, 2, 1, 0], [6, 7, 8, 9, 10, 11]] + [[k, (k + 1) % 6, (k + 1) % 6 + 6, k + 6] for k in range(6)]
        b = spheropoly.polyhedron(v, faces, 1e-6)
        self.assertRel(b.state.mass, 3.0, 1e-4)
        self.assertGreater(len(b.shape.faces), 8)
        with self.assertRaises(ValueError):
            spheropoly.polyhedron(v, [[0, 1, 99]], 0.1)

    def test_polyline_and_polygon(self):
        p = spheropoly.polyline([(0, 0, 0), (1, 0, 0), (1, 1, 0)], 0.1)
        # Two capsules at a right-angle joint: V = pi R^2 (a+b) + 5/3 pi R^3 - 4/3 R^3 (overlap at the joint)
        R = 0.1
        self.assertRel(p.state.mass, PI * R * R * 2 + 5.0 / 3.0 * PI * R**3 - 4.0 / 3.0 * R**3, 1e-6)
        g = spheropoly.polygon([(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)], 0.1)
        V = 1 * 0.2 + PI * 0.01 / 2 * 4 + 4.0 / 3.0 * PI * 0.001
        self.assertRel(g.state.mass, V, 1e-12)

    def test_shared_shapes_and_timing(self):
        a = spheropoly.tetra(edge=1.0, radius=0.1)
        b = spheropoly.tetra(edge=1.0, radius=0.1, center=(3, 0, 0))
        self.assertTrue(a.shape.sharesCore(b.shape))  # one core
        self.assertNotEqual(repr(a.shape), repr(b.shape))  # in two shapes (the repr shows the address)
        # Timing of each factory (reported, not asserted: speed is measured in benchmarks).
        rnd = random.Random(1)
        sphere = [Vector3(rnd.gauss(0, 1), rnd.gauss(0, 1), rnd.gauss(0, 1)).normalized() for _ in range(160)]
        times = {}
        for name, fn in (('sphere', lambda: spheropoly.sphere(0.3 + rnd.random())), ('rice', lambda: spheropoly.rice(1 + rnd.random(), 0.1)),
                         ('tetra', lambda: spheropoly.tetra(1 + rnd.random(), 0.1)), ('cube', lambda: spheropoly.cube(1 + rnd.random(), 0.1)),
                         ('yermis', lambda: spheropoly.yermis(1 + rnd.random(), 0.15)), ('convexHull-160pts',
                                                                                         lambda: spheropoly.convexHull(sphere, 0.05 + 0.01 * rnd.random()))):
            t0 = time.time()
            body = fn()
            times[name] = time.time() - t0
        faces = len(body.shape.faces)
        self.assertGreater(faces, 250)
        print('\n  factory times [s]: ' + ', '.join('%s %.4f' % kv for kv in times.items()) + ' (hull: %d faces)' % faces)


class TestOwnShapes(MassCase):
    """Every body owns its SpheroPoly (colour, attributes); bodies of one geometry share its core."""

    def test_recolouring_one_body(self):
        a = spheropoly.cube(1.0, 0.1, color=(1, 0, 0))
        b = spheropoly.cube(1.0, 0.1, center=(3, 0, 0), color=(0, 1, 0))
        self.assertTrue(a.shape.sharesCore(b.shape))
        self.assertEqual(a.shape.coreId, b.shape.coreId)
        self.assertNotEqual(a.shape.coreId, 0)
        self.assertEqual(a.shape.color, Vector3(1, 0, 0))  # b's colour went to b only
        a.shape.color = Vector3(0, 0, 1)
        self.assertEqual(b.shape.color, Vector3(0, 1, 0))
        self.assertEqual(spheropoly.cube(1.0, 0.1, color=(1, 1, 0)).shape.color, Vector3(1, 1, 0))
        self.assertEqual((a.shape.color, b.shape.color), (Vector3(0, 0, 1), Vector3(0, 1, 0)))

    def test_editing_one_body_s_vertices(self):
        a = spheropoly.tetra(1.0, 0.1)
        b = spheropoly.tetra(1.0, 0.1, center=(3, 0, 0))
        design = [Vector3(v) for v in b.shape.vertices]
        a.shape.vertices = [1.5 * v for v in a.shape.vertices]
        self.assertEqual(list(a.shape.vertices), [1.5 * v for v in design])
        self.assertEqual(list(b.shape.vertices), design)
        self.assertFalse(a.shape.sharesCore(b.shape))
        self.assertAlmostEqual(a.shape.boundingRadius - 0.1, 1.5 * (b.shape.boundingRadius - 0.1), 12)
        c = spheropoly.tetra(1.0, 0.1)  # a later body of the first geometry
        self.assertEqual(list(c.shape.vertices), design)
        self.assertTrue(c.shape.sharesCore(b.shape))
        self.assertEqual(c.shape.massProperties()['volume'], b.shape.massProperties()['volume'])
        self.assertEqual(a.state.mass, b.state.mass)  # (the edit does not update the mass: documented)

    def test_dynamic_body_in_its_design_axes(self):
        rnd = random.Random(7)
        pts = [Vector3(rnd.uniform(-1, 1), rnd.uniform(-0.5, 0.5), rnd.uniform(-0.2, 0.3)) for _ in range(10)]
        verts, faces = SpheroPoly.convexHull(pts)
        mp = SpheroPoly(vertices=verts, faces=faces, radius=0.1).massProperties()
        I = mp['inertia']
        self.assertGreater(max(abs(I[i, j]) for i in range(3) for j in range(3) if i != j), 1e-3 * max(mp['principalMoments']))
        center, q = Vector3(1, 2, 3), Quaternion(Vector3(1, -2, 0.5).normalized(), 0.7)
        for ori in (None, q):
            b = spheropoly.fromCore(verts, faces=faces, radius=0.1, center=center, orientation=ori, principalFrame=False)
            self.assertTrue(b.dynamic)
            for k in range(3):
                self.assertRel(b.state.inertia[k], mp['principalMoments'][k], 1e-10)
            R = Quaternion.Identity if ori is None else ori
            for w, v in zip(b.shape.vertices, verts):
                self.assertLess((b.state.pos + b.state.ori * w - (center + R * (v - mp['centroid']))).norm(), 1e-12)
            self.assertTrue(b.shape.sharesCore(spheropoly.fromCore(verts, faces=faces, radius=0.1).shape))  # the principal one
        # A fixed body keeps its design axes in its vertices, at the identity rotation.
        f = spheropoly.fromCore(verts, faces=faces, radius=0.1, center=center, fixed=True, principalFrame=False)
        self.assertEqual(f.state.ori, Quaternion.Identity)
        for w, v in zip(f.shape.vertices, verts):
            self.assertLess((w - (v - mp['centroid'])).norm(), 1e-12)
        for k in range(3):
            self.assertRel(f.state.inertia[k], I[k, k], 1e-12)

    def test_cache_bound_and_emptying(self):
        previous = spheropoly.setShapeCacheLimit(3)
        try:
            spheropoly.clearShapeCache()
            self.assertEqual(spheropoly.shapeCacheInfo(), dict(entries=0, limit=3))
            bodies = [spheropoly.cube(1.0 + 0.1 * k, 0.1) for k in range(5)]
            self.assertEqual(spheropoly.shapeCacheInfo()['entries'], 3)
            # The first geometry left the cache: made again, it still finds its live core.
            self.assertTrue(spheropoly.cube(1.0, 0.1).shape.sharesCore(bodies[0].shape))
            spheropoly.clearShapeCache()
            self.assertEqual(spheropoly.shapeCacheInfo()['entries'], 0)
            again = spheropoly.cube(1.4, 0.1)
            self.assertTrue(again.shape.sharesCore(bodies[4].shape))
            self.assertEqual(again.state.mass, bodies[4].state.mass)
            self.assertEqual(spheropoly.setShapeCacheLimit(0), 3)
            spheropoly.cube(2.0, 0.1)
            self.assertEqual(spheropoly.shapeCacheInfo(), dict(entries=0, limit=0))
            with self.assertRaises(ValueError):
                spheropoly.setShapeCacheLimit(-1)
        finally:
            spheropoly.setShapeCacheLimit(previous)


# ---------------------------------------------------------------- meshes: welding, closure
CORNERS = [(x, y, z) for x in (0, 1) for y in (0, 1) for z in (0, 1)]
QUADS = [(0, 2, 6, 4), (1, 5, 7, 3), (0, 4, 5, 1), (2, 3, 7, 6), (0, 1, 3, 2), (4, 6, 7, 5)]  # outward


def unweldedCube(a, quads=QUADS):
    """The cube [0, a]^3 as an STL file gives it: each face with its own four vertices."""
    return [tuple(a * c for c in CORNERS[i]) for q in quads for i in q], [list(range(4 * k, 4 * k + 4)) for k in range(len(quads))]


def roundedCube(a, r):
    """Volume and moment about an axis through the centre of the cube of edge a dilated by r
    (density 1): the cube, 6 slabs on its faces, 12 quarter cylinders on its edges, 8 ball octants
    on its corners, with h = a/2 and, over a quarter disc of radius r at (h, h), the integral
    J = int (h + u)^2 dA = h^2 pi r^2 / 4 + 2 h r^3 / 3 + pi r^4 / 16."""
    h = a / 2
    J = h * h * PI * r * r / 4 + 2 * h * r**3 / 3 + PI * r**4 / 16
    V = a**3 + 6 * a * a * r + 3 * PI * a * r * r + 4.0 / 3.0 * PI * r**3
    I = (
        a**5 / 6  # the core
        + 2 * r * a**4 / 6  # the slabs on the two faces normal to the axis
        + 4 * (a * a * ((h + r)**3 - h**3) / 3 + r * a**4 / 12)  # the four slabs parallel to it
        + 4 * 2 * a * J  # the edges parallel to the axis
        + 8 * (a**3 / 12 * PI * r * r / 4 + a * J)  # the edges across it
        + 8 * 2 * (h * h * PI * r**3 / 6 + 2 * h * PI * r**4 / 16 + PI * r**5 / 30))  # the corners
    return V, I


class TestMeshes(MassCase):
    """polyhedron() welds coincident vertices and takes a closed mesh only, unless closed=False."""

    def test_unwelded_cube_is_the_cube(self):
        a, r = 1.0, 0.05
        V, I = roundedCube(a, r)
        welded = spheropoly.polyhedron([Vector3(*c) for c in CORNERS], QUADS, r)
        v, f = unweldedCube(a)
        loose = spheropoly.polyhedron(v, f, r)
        # ... also with each copy of a vertex off by rounding (1e-9 of the size, below WELD_REL).
        jittered = spheropoly.polyhedron([(x + 1e-9 * (k % 3), y, z - 1e-9 * (k % 2)) for k, (x, y, z) in enumerate(v)], f, r)
        for b in (welded, loose, jittered):
            self.assertEqual(len(b.shape.vertices), 8)
            self.assertTrue(b.shape.topology()['closed'])
            self.assertRel(b.state.mass, V, 1e-6)
            for k in range(3):
                self.assertRel(b.state.inertia[k], I, 1e-6)
        self.assertRel(V, 1.324086, 1e-6)  # 0.595 if it were taken as an open shell
        # The closed form above is the factory's.
        c = spheropoly.cube(a, r)
        self.assertRel(c.state.mass, V, 1e-12)
        self.assertRel(c.state.inertia[0], I, 1e-12)

    def test_open_mesh_is_an_error_naming_the_open_edges(self):
        v, f = unweldedCube(2.0, QUADS[:5])  # no x = 1 face (4, 6, 7, 5)
        with self.assertRaises(ValueError) as e:
            spheropoly.polyhedron(v, f, 0.1)
        msg = str(e.exception)
        self.assertIn('not closed', msg)
        self.assertIn('4 open edges', msg)
        self.assertIn('closed=False', msg)
        # Each open edge by input vertex index (the first copy) and coordinates: the rim of the
        # missing face, corners 4 (2,0,0), 5 (2,0,2), 6 (2,2,0), 7 (2,2,2).
        first = {}
        for k, p in enumerate(v):
            first.setdefault(p, k)
        for a, b in ((4, 6), (6, 7), (5, 7), (4, 5)):
            pa, pb = tuple(2.0 * c for c in CORNERS[a]), tuple(2.0 * c for c in CORNERS[b])
            ia, ib = sorted((first[pa], first[pb]))
            qa, qb = (pa, pb) if first[pa] < first[pb] else (pb, pa)
            self.assertIn('(%d %s)-(%d %s)' % (ia, qa, ib, qb), msg)
        # An edge of three faces (a fin on the cube) is named too.
        fin = [Vector3(*c) for c in CORNERS] + [Vector3(0.5, 0.5, 2)]
        with self.assertRaises(ValueError) as e:
            spheropoly.polyhedron(fin, QUADS + [(1, 3, 8)], 0.1)
        self.assertIn('more than two faces', str(e.exception))
        # A vertex on no face.
        with self.assertRaises(ValueError) as e:
            spheropoly.polyhedron([Vector3(*c) for c in CORNERS] + [Vector3(3, 3, 3)], QUADS, 0.1)
        self.assertIn('on no face', str(e.exception))

    def test_open_surface_with_closed_false(self):
        v, f = unweldedCube(2.0, QUADS[:5])
        b = spheropoly.polyhedron(v, f, 0.1, closed=False, fixed=True)
        t = b.shape.topology()
        self.assertFalse(t['closed'])
        self.assertEqual(len(b.shape.vertices), 8)  # welded all the same
        self.assertEqual(t['edgeKinds'].count('boundary'), 4)
        self.assertEqual(t['edgeKinds'].count('convex'), 8)


# ---------------------------------------------------------------- a face is a face
SQUARE = [(-1, -1, 0), (1, -1, 0), (1, 1, 0), (-1, 1, 0)]
FAN = SQUARE[:2] + [(1, 0, 0)] + SQUARE[2:] + [(-1, 0, 0), (0, 0, 0)]
SPLITS = {'two': (SQUARE, [(0, 1, 2), (0, 2, 3)]), 'fan': (FAN, [(0, 1, 6), (1, 2, 6), (2, 3, 6), (3, 4, 6), (4, 5, 6), (5, 0, 6)])}


def squarePlate(kind, R):
    """The square [-1, 1]^2 at z = 0, fixed, its vertices exactly where given: 'quad' (polygon),
    'two' triangles or a 'fan' of six around the centre (polyhedron(closed=False), which merges
    them back into the quad), or 'twoCore' / 'fanCore' (fromCore: the pieces as given, their
    shared edges flat)."""
    if kind == 'quad':
        b = spheropoly.polygon(SQUARE, R, fixed=True)
    elif kind in SPLITS:
        b = spheropoly.polyhedron(*SPLITS[kind], R, closed=False, fixed=True)
    else:
        v, f = SPLITS[kind[:-4]]
        b = spheropoly.fromCore(v, faces=f, radius=R, fixed=True)
    b.state.pos = Vector3(-1, -1, 0) - b.shape.vertices[0]  # the centroid is integrated: put the core back on z = 0
    return b


def yaw(angle):
    return Quaternion(Vector3(0, 0, 1), angle)


def restingBody(name, R, overlap):
    """A body resting on the plate with the given overlap (the poses of tests/kernel/test_flat_edges.cpp):
    a rice across the two triangles' diagonal and the fan's spokes, a box whose bottom edges
    cross the diagonal, a tetrahedron edge-down across it; none over the fan's centre vertex."""
    if name == 'rice':
        b, xy, q = spheropoly.rice(1.0, R), (0.2, 0.2), Quaternion.Identity
    elif name == 'box':
        b, xy, q = spheropoly.box((0.6, 0.5, 0.4), R), (0.5, 0.45), yaw(0.35)
    else:
        b = spheropoly.tetra(0.8, R)
        v = list(b.shape.vertices)
        low, high = (v[0] + v[1]) / 2, (v[2] + v[3]) / 2
        q = Quaternion()
        q.setFromTwoVectors(high - low, Vector3(0, 0, 1))  # edge (0, 1) lowest, horizontal
        d = q * (v[1] - v[0])
        q = yaw(math.atan2(1, -1) + 0.17 - math.atan2(d[1], d[0])) * q  # along (-1, 1), turned by 0.17
        xy = (0.1 - (q * low)[0], 0.3 - (q * low)[1])
    b.state.ori = q
    zLow = min((q * p)[2] for p in b.shape.vertices)
    b.state.pos = Vector3(xy[0], xy[1], 2 * R - overlap - zLow)
    return b


class TestFaceIsAFace(unittest.TestCase):
    """A body on a square plate has the same contacts and force whether the square is one quad
    (polygon), two triangles or a fan of six (issue 20, item 4): polyhedron() merges the pieces
    back into one face, and pieces kept as given (fromCore) share flat edges, which make no
    edge-edge contacts."""

    def setUp(self):
        reset()
        O.materials.append(FrictMat(density=1.0, frictionAngle=0.5))

    def test_pieces_merge_or_are_flat(self):
        for kind in ('two', 'fan'):
            shape = squarePlate(kind, 0.05).shape
            self.assertEqual([len(f) for f in shape.faces], [4], kind)  # merged: the fan's centre and rim midpoints dropped
            self.assertEqual(len(shape.vertices), 4, kind)
        kinds = squarePlate('twoCore', 0.05).shape.topology()['edgeKinds']
        self.assertEqual(sorted(kinds), ['boundary'] * 4 + ['flat'])
        kinds = squarePlate('fanCore', 0.05).shape.topology()['edgeKinds']
        self.assertEqual(kinds.count('flat'), 6)
        self.assertEqual(kinds.count('boundary'), 6)

    def test_same_contacts_on_quad_two_triangles_and_fan(self):
        R, overlap = 0.05, 0.01
        for contactSet in ('unique', 'paper', 'voronoi'):
            for name in ('rice', 'box', 'tetra'):
                seen = {}
                for kind in ('quad', 'two', 'fan', 'twoCore', 'fanCore'):
                    reset()
                    O.materials.append(FrictMat(density=1.0, frictionAngle=0.5))
                    O.bodies.append(squarePlate(kind, R))
                    O.bodies.append(restingBody(name, R, overlap))
                    O.engines = spheropoly.engines(gravity=(0, 0, 0), contactSet=contactSet, kn=1e4)
                    O.dt = 1e-5
                    O.step()
                    i = O.interactions[0, 1]
                    seen[kind] = (i.geom.nContacts, Vector3(O.forces.f(0)))
                with self.subTest(contactSet=contactSet, body=name):
                    n, f = seen['quad']
                    self.assertEqual(n, 4 if name == 'box' else 2)
                    self.assertLess(f[2], 0)  # pushed down
                    for kind in ('two', 'fan', 'twoCore', 'fanCore'):
                        self.assertEqual(seen[kind][0], n, (kind, seen))
                        self.assertLess((seen[kind][1] - f).norm(), 1e-9 * f.norm(), (kind, seen))


if __name__ == '__main__':
    unittest.main()
