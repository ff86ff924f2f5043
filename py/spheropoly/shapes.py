# encoding: utf-8
"""Body factories for spheropolytopes, in the style of ``utils.sphere``.

Every factory builds the core polytope, validates it (:yref:`SpheroPoly` raises ValueError
naming the problem), computes the mass properties of the dilated body with the library
(:func:`massProperties`: closed forms for convex cores, an adaptive integration with an error
bound for the others), and returns a :yref:`Body` whose

* position is the centroid (``center``),
* vertices are stored in the principal frame, so that ``state.inertia`` is diagonal,
* orientation is ``orientation`` (default: identity, i.e. the principal axes are the world
  axes, the smallest moment along x),
* mass and inertia are those of the material's density.

Every body owns its :yref:`SpheroPoly` (its colour, and attributes that can be changed for that
body alone); bodies of the same geometry share its validated, immutable core
(:yref:`SpheroPoly.sharesCore`), so that a body costs no copy of the derived topology. A cache
(:func:`shapeCacheInfo`) keeps the last geometries made, so that the next body of one of them
is neither validated nor integrated again; :func:`clearShapeCache` empties it. Unknown keyword
arguments are errors (TypeError).
"""
import collections
import math

from yade.wrapper import Body, SpheroPoly
from yade.minieigenHP import Vector3, Quaternion, Matrix3
from yade import utils

from .checks import number, positive

_IDENTITY = Quaternion.Identity
# Geometry key -> (prototype SpheroPoly, mass properties at density 1, stored moments), least
# recently used first. The prototypes are never given to a body: each body gets a sharedCopy.
_shapeCache = collections.OrderedDict()
_shapeCacheLimit = 256


def clearShapeCache():
    """Empty the factories' cache of geometries (their prototype shapes and mass properties). The
    bodies made so far keep their shapes and share their cores as before; the next body of a
    geometry is validated and integrated again (and shares the core of live bodies of that
    geometry all the same)."""
    _shapeCache.clear()


def shapeCacheInfo():
    """The factories' cache of geometries: a dict with ``entries`` (geometries held) and
    ``limit`` (the most it holds; the least recently used one goes first)."""
    return dict(entries=len(_shapeCache), limit=_shapeCacheLimit)


def setShapeCacheLimit(limit):
    """Let the factories' cache hold at most ``limit`` geometries (an integer >= 0; 0: no cache;
    the default is 256). Returns the previous limit."""
    global _shapeCacheLimit
    if isinstance(limit, bool) or not isinstance(limit, int) or limit < 0:
        raise ValueError('limit must be an integer >= 0 (got %r)' % (limit, ))
    previous, _shapeCacheLimit = _shapeCacheLimit, limit
    _trimShapeCache()
    return previous


def _trimShapeCache():
    while len(_shapeCache) > _shapeCacheLimit:
        _shapeCache.popitem(last=False)


_finite = number
_positive = positive


def _vector(x, name):
    try:
        c = [float(a) for a in x]
    except TypeError:
        raise TypeError('%s must be a sequence of 3 numbers (got %r)' % (name, x))
    if len(c) != 3:
        raise ValueError('%s must have 3 components (got %d)' % (name, len(c)))
    if not all(math.isfinite(a) for a in c):
        raise ValueError('%s must be finite (got %r)' % (name, x))
    return Vector3(*c)


def _quaternion(q):
    if q is None:
        return _IDENTITY
    if not isinstance(q, Quaternion):
        raise TypeError('orientation must be a Quaternion (got %r)' % (q, ))
    if not all(math.isfinite(q[i]) for i in range(4)) or abs(q.norm() - 1) > 1e-9 or q.norm() == 0:
        if q.norm() > 0 and all(math.isfinite(q[i]) for i in range(4)):
            q = Quaternion(q)
            q.normalize()
        else:
            raise ValueError('orientation must be a finite, non-zero Quaternion (got %r)' % (q, ))
    return q


def massProperties(shape, density=1.0, relTol=1e-6):
    """Mass properties of the spheropolytope ``shape`` (a :yref:`SpheroPoly`) at ``density``.

    Returns a dict: ``volume``, ``mass``, ``centroid``, ``inertia`` (tensor about the centroid,
    shape axes), ``principalMoments`` (ascending), ``principalAxes`` (columns, right-handed),
    ``relError`` (estimated relative error: 0 for the closed forms of convex cores, below
    ``relTol`` for the adaptive integration of non-convex ones), ``exact``, ``evaluations``.
    """
    if not isinstance(shape, SpheroPoly):
        raise TypeError('massProperties needs a SpheroPoly (got %s)' % type(shape).__name__)
    _positive(density, 'density')
    _positive(relTol, 'relTol')
    return shape.massProperties(float(density), float(relTol))


def _checkMaterial(mat):
    """Density finite and > 0; friction angle (FrictMat) in [0, pi/2)."""
    rho = mat.density
    if not (math.isfinite(rho) and rho > 0):
        raise ValueError('material %r: density must be finite and > 0 (got %r)' % (mat.label, rho))
    phi = getattr(mat, 'frictionAngle', None)
    if phi is not None and not (math.isfinite(phi) and 0 <= phi < math.pi / 2):
        raise ValueError('material %r: frictionAngle must be in [0, pi/2) rad (got %r)' % (mat.label, phi))


def fromCore(vertices, edges=(), faces=(), radius=None, center=(0, 0, 0), orientation=None, material=-1, fixed=False, color=None, mask=1, relTol=1e-6,
             principalFrame=None):
    """A body from an explicit core: ``vertices`` (design frame), ``edges`` (index pairs),
    ``faces`` (index loops, planar and convex, counter-clockwise seen from outside) and the
    spheroradius ``radius``. The factories below all end here.

    The body gets a shape of its own (:yref:`SpheroPoly.sharedCopy` of the cached geometry): its
    colour, and any attribute changed from Python, are this body's alone, while bodies of the same
    geometry share one core. Changing the shape's vertices, edges, faces or radius afterwards does
    not update the body's mass and inertia.

    :param center: where the centroid of the body goes.
    :param orientation: orientation of the principal frame (default: the world axes); with
        ``principalFrame=False``, of the design frame.
    :param material: as in ``utils.sphere`` (index, label, Material, or callable; -1: the last
        defined material, or YADE's default one).
    :param fixed: all degrees of freedom blocked.
    :param color: (r, g, b) or None for a random color.
    :param mask: :yref:`Body.groupMask`.
    :param relTol: relative tolerance of the mass properties of non-convex cores.
    :param principalFrame: whether the body's axes are its principal axes (default: True for
        dynamic bodies, False for fixed ones). False keeps the body where its design axes say
        (shifted to the centroid): a dynamic body then has its vertices in the principal frame
        all the same (``state.inertia`` the principal moments) and the orientation ``orientation``
        times the rotation of its principal axes, so that it stands exactly as designed; a fixed
        body (a wall, a hopper) has its vertices in the design axes and the identity rotation, and
        its ``state.inertia`` is then the diagonal of the inertia tensor (irrelevant for a fixed
        body).
    """
    if radius is None:
        raise TypeError('radius is required')
    _positive(radius, 'radius')
    center = _vector(center, 'center')
    orientation = _quaternion(orientation)
    verts = [_vector(v, 'vertex %d' % i) for i, v in enumerate(vertices)]
    edgeList = [tuple(int(i) for i in e) for e in edges]
    faceList = [tuple(int(i) for i in f) for f in faces]
    if principalFrame is None:
        principalFrame = not fixed
    principal = bool(principalFrame or not fixed)  # the frame of the stored vertices
    key = (tuple(tuple(v) for v in verts), tuple(edgeList), tuple(faceList), float(radius), float(relTol), principal)
    cached = _shapeCache.get(key)
    if cached is None:
        design = SpheroPoly(vertices=verts, edges=[list(e) for e in edgeList], faces=[list(f) for f in faceList], radius=float(radius))
        mp = design.massProperties(1.0, float(relTol))
        axes, c = (mp['principalAxes'], mp['centroid']) if principal else (Matrix3.Identity, mp['centroid'])
        shape = SpheroPoly(vertices=[axes.transpose() * (v - c) for v in design.vertices], edges=design.edges, faces=design.faces, radius=float(radius))
        moments = mp['principalMoments'] if principal else Vector3(*[mp['inertia'][i, i] for i in range(3)])
        cached = (shape, mp, moments)
        if _shapeCacheLimit > 0:
            _shapeCache[key] = cached
            _trimShapeCache()
    else:
        _shapeCache.move_to_end(key)
    shape, mp, moments = cached
    b = Body()
    b.shape = shape.sharedCopy()
    utils._commonBodySetup(b, mp['volume'], moments, material, pos=center, fixed=fixed)
    _checkMaterial(b.mat)
    # Principal vertices placed in the design axes: the rotation from the principal frame to them.
    b.state.ori = orientation * Quaternion(mp['principalAxes']) if principal and not principalFrame else orientation
    # Isotropic inertia (sphere, cube, regular tetrahedron) needs no gyroscopic integration.
    b.aspherical = max(moments) - min(moments) > 1e-12 * max(moments)
    b.shape.color = Vector3(*color) if color is not None else utils.randomColor()
    b.mask = int(mask)
    return b


def sphere(radius, **kw):
    """A sphere as a one-vertex spheropolytope of spheroradius ``radius``."""
    return fromCore([(0, 0, 0)], radius=radius, **kw)


def rice(length, radius, **kw):
    """A "rice" (spherocylinder): a segment of ``length`` swept by a sphere of ``radius``."""
    l = _positive(length, 'length')
    return fromCore([(-l / 2, 0, 0), (l / 2, 0, 0)], [(0, 1)], radius=radius, **kw)


def tetra(edge, radius, **kw):
    """A regular tetrahedron of core edge ``edge`` swept by ``radius``."""
    a = _positive(edge, 'edge') / (2 * math.sqrt(2))
    v = [(a, a, a), (a, -a, -a), (-a, a, -a), (-a, -a, a)]
    f = [(0, 1, 2), (0, 3, 1), (0, 2, 3), (1, 3, 2)]
    return fromCore(v, faces=f, radius=radius, **kw)


def box(extents, radius, **kw):
    """A rectangular box of core edge lengths ``extents`` = (a, b, c), swept by ``radius``."""
    e = _vector(extents, 'extents')
    for i in range(3):
        _positive(e[i], 'extents[%d]' % i)
    x, y, z = e[0] / 2, e[1] / 2, e[2] / 2
    v = [(-x, -y, -z), (x, -y, -z), (x, y, -z), (-x, y, -z), (-x, -y, z), (x, -y, z), (x, y, z), (-x, y, z)]
    f = [(0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7)]
    return fromCore(v, faces=f, radius=radius, **kw)


def cube(edge, radius, **kw):
    """A cube of core edge ``edge`` swept by ``radius``."""
    a = _positive(edge, 'edge')
    return box((a, a, a), radius, **kw)


def yermis(length, radius, **kw):
    """A "yermis": three mutually orthogonal segments of ``length`` crossing at their midpoints
    (a 3-D cross of six arms of length/2, no faces), swept by ``radius``: the paper's non-convex
    grain. Its mass properties come from the adaptive integration (see :func:`massProperties`)."""
    h = _positive(length, 'length') / 2
    v = [(0, 0, 0), (h, 0, 0), (-h, 0, 0), (0, h, 0), (0, -h, 0), (0, 0, h), (0, 0, -h)]
    return fromCore(v, [(0, i) for i in range(1, 7)], radius=radius, **kw)


def aspectRatio(length, radius):
    """The paper's aspect ratio of a rice or yermis: α = R / (R + length/2) (α → 1: a sphere)."""
    return radius / (radius + length / 2.0)


def _aspect(aspect):
    a = _finite(aspect, 'aspect')
    if not 0 < a <= 1:
        raise ValueError('aspect must be in (0, 1] (got %r)' % (aspect, ))
    return a


def riceFromAspect(aspect, volume, **kw):
    """A rice of aspect ratio ``aspect`` = R/(R + l/2) and particle ``volume``
    (V = πR²l + 4/3 πR³, solved for R)."""
    a, V = _aspect(aspect), _positive(volume, 'volume')
    lOverR = 2 * (1 - a) / a
    R = (V / (math.pi * (lOverR + 4.0 / 3.0)))**(1.0 / 3.0)
    if lOverR == 0:
        return sphere(R, **kw)
    return rice(lOverR * R, R, **kw)


_yermisUnitVolume = {}


def yermisFromAspect(aspect, volume, relTol=1e-6, **kw):
    """A yermis of aspect ratio ``aspect`` = R/(R + l/2) and particle ``volume``: the volume of
    the unit-radius yermis of that aspect is integrated once (arms overlap near the centre), then
    the shape is scaled."""
    a, V = _aspect(aspect), _positive(volume, 'volume')
    lOverR = 2 * (1 - a) / a
    if lOverR == 0:
        return sphere((3 * V / (4 * math.pi))**(1.0 / 3.0), relTol=relTol, **kw)
    k = (a, relTol)
    if k not in _yermisUnitVolume:
        h = lOverR / 2
        unit = SpheroPoly(vertices=[(0, 0, 0), (h, 0, 0), (-h, 0, 0), (0, h, 0), (0, -h, 0), (0, 0, h), (0, 0, -h)], edges=[(0, i) for i in range(1, 7)],
                          faces=[], radius=1.0)
        _yermisUnitVolume[k] = unit.massProperties(1.0, relTol)['volume']
    s = (V / _yermisUnitVolume[k])**(1.0 / 3.0)
    return yermis(lOverR * s, s, relTol=relTol, **kw)


def polyline(points, radius, **kw):
    """An open polyline through ``points`` (consecutive points joined by edges), swept by ``radius``."""
    pts = list(points)
    if len(pts) < 2:
        raise ValueError('a polyline needs at least 2 points (got %d)' % len(pts))
    return fromCore(pts, [(i, i + 1) for i in range(len(pts) - 1)], radius=radius, **kw)


# ---------------------------------------------------------------- face splitting
def _newell(P, loop):
    n = Vector3(0, 0, 0)
    for k in range(len(loop)):
        a, b = P[loop[k]], P[loop[(k + 1) % len(loop)]]
        n += Vector3((a[1] - b[1]) * (a[2] + b[2]), (a[2] - b[2]) * (a[0] + b[0]), (a[0] - b[0]) * (a[1] + b[1]))
    return n


# The named tolerances of validation, those of the C++ shape (kernel/Tolerances.hpp).
TOLERANCES = SpheroPoly.tolerances()


def _isPlanarConvex(P, loop):
    """Whether ``loop`` is a face that SpheroPoly keeps whole: the shape's own face check
    (SpheroPoly.faceProblem: area, planarity, convexity), on the loop's vertices."""
    return SpheroPoly.faceProblem([P[i] for i in loop], list(range(len(loop)))) == ''


def _earClip(P, loop):
    """Triangulate a simple polygon loop (planar or not) by ear clipping in its best-fit plane."""
    n = _newell(P, loop)
    if n.norm() == 0:
        raise ValueError('face %r is degenerate (zero area)' % (list(loop), ))
    n = n / n.norm()
    idx = list(loop)
    tris = []

    def inside(p, a, b, c):
        return all((y - x).cross(p - x).dot(n) >= 0 for x, y in ((a, b), (b, c), (c, a)))

    while len(idx) > 3:
        m = len(idx)
        for k in range(m):
            i0, i1, i2 = idx[(k - 1) % m], idx[k], idx[(k + 1) % m]
            a, b, c = P[i0], P[i1], P[i2]
            if (b - a).cross(c - b).dot(n) <= 0:
                continue  # reflex corner: not an ear
            if any(inside(P[j], a, b, c) for j in idx if j not in (i0, i1, i2)):
                continue
            tris.append((i0, i1, i2))
            idx.pop(k)
            break
        else:
            raise ValueError('face %r is not a simple polygon: it cannot be split into triangles' % (list(loop), ))
    tris.append(tuple(idx))
    return tris


def _splitFaces(P, faces):
    out = []
    for f in faces:
        f = [int(i) for i in f]
        if len(f) < 3:
            raise ValueError('face %r has fewer than 3 vertices' % (f, ))
        if any(i < 0 or i >= len(P) for i in f):
            raise ValueError('face %r refers to a vertex out of range 0..%d' % (f, len(P) - 1))
        out.extend([tuple(f)] if _isPlanarConvex(P, f) else _earClip(P, f))
    return out


# Two faces sharing an edge are coplanar when their unit normals differ by at most this: the
# kernel's Tolerances::coplanarRel (its EdgeKind::Flat), so that what is merged here is what the
# kernel would class flat.
COPLANAR_REL = TOLERANCES['coplanar']


def _unitNormal(P, loop):
    n = _newell(P, loop)
    return n / n.norm() if n.norm() > 0 else n


def _dropCollinear(P, faces, tol):
    """Drop the vertices that are straight (turn below ``tol``, forward) in every face holding
    them: a point on a face's side that no other face turns at (a rim midpoint, a fan's centre
    once its pieces are merged into two halves). The faces stay convex and planar."""
    faces = [list(f) for f in faces]
    straight = {}
    for f in faces:
        m = len(f)
        for k in range(m):
            a, v, b = P[f[k - 1]], P[f[k]], P[f[(k + 1) % m]]
            u, w = v - a, b - v
            ok = u.cross(w).norm() <= tol * u.norm() * w.norm() and u.dot(w) > 0
            straight[f[k]] = straight.get(f[k], True) and ok
    drop = set(v for v, ok in straight.items() if ok)
    if not drop:
        return faces, False
    out = [[v for v in f if v not in drop] for f in faces]
    return [f for f in out if len(f) >= 3], True


def _mergePairs(P, faces):
    """Greedy: merge two faces sharing an edge where their union is one planar convex loop, each
    face at most once per pass, until no pair merges."""
    faces = [tuple(f) for f in faces]
    while True:
        side = {}  # directed edge -> face
        for i, f in enumerate(faces):
            for k in range(len(f)):
                side[(f[k], f[(k + 1) % len(f)])] = i
        used, out = set(), []
        for i, f in enumerate(faces):
            if i in used:
                continue
            for k in range(len(f)):
                a, b = f[k], f[(k + 1) % len(f)]
                j = side.get((b, a))
                if j is None or j == i or j in used:
                    continue
                g = faces[j]
                fb = f[f.index(b):] + f[:f.index(b)]  # b ... a
                ga = g[g.index(a):] + g[:g.index(a)]  # a ... b
                union = fb + ga[1:-1]
                if len(set(union)) == len(union) and _isPlanarConvex(P, union):
                    used.update((i, j))
                    out.append(union)
                    break
        if not used:
            return faces
        faces = out + [f for i, f in enumerate(faces) if i not in used]


def _isPlanarRegion(P, loop, verts):
    """Every vertex of ``verts`` within the shape's planarity tolerance (``TOLERANCES['planarity']``)
    times the bounding-box diagonal of the plane of the boundary ``loop`` (Newell): pieces joined
    by nearly coplanar edges may still bend as a whole."""
    n = _newell(P, loop)
    if n.norm() == 0:
        return False
    n = n / n.norm()
    lo = [min(P[v][c] for v in verts) for c in range(3)]
    hi = [max(P[v][c] for v in verts) for c in range(3)]
    diag = math.sqrt(sum((hi[c] - lo[c])**2 for c in range(3)))
    c = P[loop[0]]
    return all(abs((P[v] - c).dot(n)) <= TOLERANCES['planarity'] * diag for v in verts)


def _boundaryLoop(faces):
    """The boundary of a set of consistently oriented faces as one loop, or None (holes, pinches)."""
    inner = set((f[k], f[(k + 1) % len(f)]) for f in faces for k in range(len(f)))
    nxt = {}
    for a, b in inner:
        if (b, a) not in inner:
            if a in nxt:
                return None
            nxt[a] = b
    if not nxt:
        return None
    start = next(iter(nxt))
    loop, v = [start], nxt[start]
    while v != start:
        if v not in nxt or len(loop) > len(nxt):
            return None
        loop.append(v)
        v = nxt[v]
    return loop if len(loop) == len(nxt) else None


def _mergeCoplanar(P, faces, dropStraight=True):
    """Rebuild each planar region (faces joined by edges across which the unit normals differ by
    at most ``COPLANAR_REL``, all within the planarity tolerance of one plane) from its boundary:
    one face if the region is convex; else its boundary split into triangles and those merged
    greedily into convex pieces (Hertel-Mehlhorn: at most four times the fewest). So a quad given
    as two triangles, a fan, or an STL's triangulated planar face is one face again, and no
    vertex is left inside a planar region (it would touch as a vertex). A region with a hole, or
    not planar as a whole, keeps its faces, merged greedily. Then (``dropStraight``) the vertices
    left on a straight side of every face holding them are dropped. Returns the new loops."""
    faces = [tuple(f) for f in faces]
    normals = [_unitNormal(P, f) for f in faces]
    side = {}
    for i, f in enumerate(faces):
        for k in range(len(f)):
            side[(f[k], f[(k + 1) % len(f)])] = i
    root = list(range(len(faces)))

    def find(i):
        while root[i] != i:
            root[i] = root[root[i]]
            i = root[i]
        return i

    for (a, b), i in side.items():
        j = side.get((b, a))
        if j is not None and (normals[i] - normals[j]).norm() <= COPLANAR_REL:
            root[find(i)] = find(j)
    regions = {}
    for i in range(len(faces)):
        regions.setdefault(find(i), []).append(faces[i])
    out = []
    for region in regions.values():
        if len(region) == 1:
            out += region
            continue
        loop = _boundaryLoop(region)
        pieces = None
        if loop is not None and _isPlanarRegion(P, loop, set(v for f in region for v in f)):
            if _isPlanarConvex(P, loop):
                pieces = [tuple(loop)]
            else:
                try:
                    tris = _earClip(P, loop)
                except ValueError:  # e.g. a side of straight vertices left as the last ear
                    tris = None
                if tris and all(_isPlanarConvex(P, t) for t in tris):
                    pieces = _mergePairs(P, tris)
        out += pieces if pieces is not None else _mergePairs(P, region)
    while dropStraight:
        out, dropped = _dropCollinear(P, out, WELD_REL)
        if not dropped:
            break
    return [tuple(f) for f in out]


def _compact(P, faces, keep=()):
    """Remove the vertices on no face (but those in ``keep``) and renumber: (vertices, faces, old
    index of each kept vertex)."""
    used = set(v for f in faces for v in f) | set(keep)
    old = [v for v in range(len(P)) if v in used]
    new = {v: k for k, v in enumerate(old)}
    return [P[v] for v in old], [tuple(new[v] for v in f) for f in faces], old


def polygon(points, radius, **kw):
    """A plate: the polygon through ``points``, swept by ``radius``: one face if it is convex;
    else split into triangles, merged back into convex pieces (the edges between the pieces are
    flat, ``topology()['edgeKinds']``, and make no edge-edge contacts, so that a body across them
    touches the plate as one face). The shape's vertices are the points, in order."""
    P = [_vector(p, 'point %d' % i) for i, p in enumerate(points)]
    if len(P) < 3:
        raise ValueError('a polygon needs at least 3 points (got %d)' % len(P))
    # Every point stays, in order (a caller places the plate by its point 0, experiments.common.atDesign).
    return fromCore(P, faces=_mergeCoplanar(P, _splitFaces(P, [range(len(P))]), dropStraight=False), radius=radius, **kw)


# Coincident vertices are welded when closer than WELD_REL times the diagonal of the mesh's
# bounding box: above float32's rounding of coordinates (6e-8 relative), so that copies of a vertex
# computed separately in single precision weld, and above the kernel's zero edge length
# (TOLERANCES['zeroLength'], 1e-9 of the diagonal), so that a welded mesh has no degenerate
# edge; far below any feature of a grain (a vertex pair this close is one vertex at any overlap).
WELD_REL = 1e-7


def _weld(P, faces, tol):
    """Weld the vertices of ``P`` closer than ``tol`` (each joins the first earlier vertex within
    ``tol``; a grid of cells of size ``tol`` finds it) and remap ``faces``: a loop's repeated
    consecutive vertices are dropped, and a loop left with fewer than 3 (it had no area at the weld
    scale) is dropped. Returns the welded vertices, the faces, and for each welded vertex the input
    index it comes from (its first copy)."""
    cells, rep = {}, []
    for i, p in enumerate(P):
        key = tuple(int(math.floor(p[c] / tol)) for c in range(3)) if tol > 0 else (0, 0, 0)
        found = None
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                for dz in (-1, 0, 1):
                    for j in cells.get((key[0] + dx, key[1] + dy, key[2] + dz), ()):
                        if (P[j] - p).norm() <= tol and (found is None or j < found):
                            found = j
        if found is None:
            cells.setdefault(key, []).append(i)
            rep.append(i)
        else:
            rep.append(rep[found])
    origin = sorted(set(rep))
    index = {o: k for k, o in enumerate(origin)}
    welded = []
    for f in faces:
        loop = [index[rep[i]] for i in f]
        loop = [v for k, v in enumerate(loop) if v != loop[k - 1]] if len(set(loop)) > 1 else loop[:1]
        if len(loop) >= 3:
            welded.append(tuple(loop))
    return [P[o] for o in origin], welded, origin


def _openEdges(faces):
    """The undirected edges of ``faces`` not used by exactly two loops: {(a, b): uses}, a < b."""
    uses = {}
    for f in faces:
        for k in range(len(f)):
            e = (min(f[k], f[k - 1]), max(f[k], f[k - 1]))
            uses[e] = uses.get(e, 0) + 1
    return {e: n for e, n in uses.items() if n != 2}


def polyhedron(vertices, faces, radius, closed=True, **kw):
    """A body from a polygon mesh, convex or not: ``vertices`` and ``faces`` (index loops,
    counter-clockwise seen from outside), swept by ``radius``.

    The mesh is cleaned up as mesh files need:

    * coincident vertices are welded: those closer than ``WELD_REL`` (1e-7) times the diagonal of
      the mesh's bounding box become one, and the faces are remapped onto them (an STL file, whose
      every triangle has its own three vertices, gives the same body as the indexed mesh);
    * non-planar or non-convex faces are split into triangles;
    * each planar region (adjacent faces whose unit normals differ by at most ``COPLANAR_REL``,
      1e-5) is rebuilt from its boundary: one face if it is convex, else a few convex pieces;
      the vertices then left on a straight side of every face holding them are dropped. So a
      quad given as two triangles, a fan or an STL's triangulated planar face is one face
      again, and no vertex is left inside a planar face (where the contact code would still
      count it as a vertex: doc/kernel.md, "Edge kinds"); a region with a hole keeps its pieces.
      The edges between coplanar pieces are flat, ``topology()['edgeKinds']``, and make no
      edge-edge contacts.

    :param closed: True (default): the mesh must be a closed surface, every edge used by exactly
        two faces and every vertex on a face; otherwise ValueError names the open (one face) or
        over-used (more than two faces) edges by vertex index (of ``vertices``, the first copy of a
        welded vertex) and coordinates. The body is then the solid the surface encloses, dilated
        by ``radius``. False: an open surface (a hopper wall, a plate), welded all the same, is
        accepted; the body is then a shell of thickness 2 ``radius`` (its mass and inertia are
        the shell's), and vertices on no face are kept as spheres.
    :param kw: as for :func:`fromCore` (``center``, ``orientation``, ``material``, ``fixed``, ...).

    Example: the unit cube as an STL file gives it, six faces of four vertices each, rounded by 0.1::

        corners = [(x, y, z) for x in (0, 1) for y in (0, 1) for z in (0, 1)]
        quads = [(0, 2, 6, 4), (1, 5, 7, 3), (0, 4, 5, 1), (2, 3, 7, 6), (0, 1, 3, 2), (4, 6, 7, 5)]
        b = spheropoly.polyhedron([corners[i] for q in quads for i in q],
                                  [range(4 * k, 4 * k + 4) for k in range(6)], 0.1)
        # b.state.mass: 1 + 6 * 0.1 + 3 pi 0.01 + 4/3 pi 0.001 at density 1
    """
    P = [_vector(p, 'vertex %d' % i) for i, p in enumerate(vertices)]
    faces = [[int(i) for i in f] for f in faces]
    for f in faces:
        if len(f) < 3:
            raise ValueError('face %r has fewer than 3 vertices' % (f, ))
        if any(i < 0 or i >= len(P) for i in f):
            raise ValueError('face %r refers to a vertex out of range 0..%d' % (f, len(P) - 1))
    diagonal = 0.0
    if P:
        lo = [min(p[c] for p in P) for c in range(3)]
        hi = [max(p[c] for p in P) for c in range(3)]
        diagonal = math.sqrt(sum((hi[c] - lo[c])**2 for c in range(3)))
    P, faces, origin = _weld(P, faces, WELD_REL * diagonal)
    if closed:
        bad = _openEdges(faces)
        if bad or not faces:
            name = lambda v: '%d %s' % (origin[v], tuple(P[v]))

            def listed(edges):
                shown = ['(%s)-(%s)' % (name(a), name(b)) for a, b in sorted(edges)[:12]]
                return ', '.join(shown) + (', and %d more' % (len(edges) - 12) if len(edges) > 12 else '')

            openEdges = [e for e, n in bad.items() if n == 1]
            overUsed = [e for e, n in bad.items() if n > 2]
            what = []
            if not faces:
                what.append('it has no face')
            if openEdges:
                what.append('%d open edge%s (used by one face): %s' % (len(openEdges), 's' if len(openEdges) > 1 else '', listed(openEdges)))
            if overUsed:
                what.append('%d edge%s used by more than two faces: %s' % (len(overUsed), 's' if len(overUsed) > 1 else '', listed(overUsed)))
            raise ValueError('polyhedron: the mesh is not closed: %s; pass closed=False for an open surface (a wall, a plate)' % '; '.join(what))
        used = set(v for f in faces for v in f)
        loose = [v for v in range(len(P)) if v not in used]
        if loose:
            raise ValueError('polyhedron: vertices on no face (a closed mesh has none): %s; pass closed=False to keep them as spheres' %
                             ', '.join('%d %s' % (origin[v], tuple(P[v])) for v in loose[:12]))
    loose = set(range(len(P))) - set(v for f in faces for v in f)  # none if closed
    P, faces, _ = _compact(P, _mergeCoplanar(P, _splitFaces(P, faces)), keep=loose)
    return fromCore(P, faces=faces, radius=radius, **kw)


def convexHull(points, radius, **kw):
    """The convex hull of ``points`` (CGAL), with coplanar hull facets merged into polygon faces,
    swept by ``radius``."""
    P = [_vector(p, 'point %d' % i) for i, p in enumerate(points)]
    if len(P) < 4:
        raise ValueError('a convex hull needs at least 4 points (got %d)' % len(P))
    verts, faces = SpheroPoly.convexHull(P)
    return fromCore(verts, faces=faces, radius=radius, **kw)
