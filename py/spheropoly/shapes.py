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

Bodies of the same geometry share one :yref:`SpheroPoly` (no per-body copy of vertices, edges,
faces). Unknown keyword arguments are errors (TypeError).
"""
import math

from yade.wrapper import Body, SpheroPoly
from yade.minieigenHP import Vector3, Quaternion, Matrix3
from yade import utils

from .checks import number, positive

_IDENTITY = Quaternion.Identity
_shapeCache = {}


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


def fromCore(vertices, edges=(), faces=(), radius=None, center=(0, 0, 0), orientation=None, material=-1, fixed=False,
             color=None, mask=1, relTol=1e-6, principalFrame=None):
    """A body from an explicit core: ``vertices`` (design frame), ``edges`` (index pairs),
    ``faces`` (index loops, planar and convex, counter-clockwise seen from outside) and the
    spheroradius ``radius``. The factories below all end here.

    :param center: where the centroid of the body goes.
    :param orientation: orientation of the principal frame (default: the world axes).
    :param material: as in ``utils.sphere`` (index, label, Material, or callable; -1: the last
        defined material, or YADE's default one).
    :param fixed: all degrees of freedom blocked.
    :param color: (r, g, b) or None for a random color.
    :param mask: :yref:`Body.groupMask`.
    :param relTol: relative tolerance of the mass properties of non-convex cores.
    :param principalFrame: store the vertices in the principal frame (default: True for dynamic
        bodies, False for fixed ones). False keeps the design axes (only shifted to the centroid),
        so that a fixed wall or hopper stands exactly as designed; its ``state.inertia`` is then
        the diagonal of the inertia tensor (irrelevant for a fixed body).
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
    key = (tuple(tuple(v) for v in verts), tuple(edgeList), tuple(faceList), float(radius), float(relTol), bool(principalFrame))
    cached = _shapeCache.get(key)
    if cached is None:
        design = SpheroPoly(vertices=verts, edges=[list(e) for e in edgeList], faces=[list(f) for f in faceList],
                            radius=float(radius))
        mp = design.massProperties(1.0, float(relTol))
        axes, c = (mp['principalAxes'], mp['centroid']) if principalFrame else (Matrix3.Identity, mp['centroid'])
        shape = SpheroPoly(vertices=[axes.transpose() * (v - c) for v in design.vertices], edges=design.edges,
                           faces=design.faces, radius=float(radius))
        moments = mp['principalMoments'] if principalFrame else Vector3(*[mp['inertia'][i, i] for i in range(3)])
        cached = (shape, mp, moments)
        _shapeCache[key] = cached
    shape, mp, moments = cached
    b = Body()
    b.shape = shape
    utils._commonBodySetup(b, mp['volume'], moments, material, pos=center, fixed=fixed)
    _checkMaterial(b.mat)
    b.state.ori = orientation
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
        unit = SpheroPoly(vertices=[(0, 0, 0), (h, 0, 0), (-h, 0, 0), (0, h, 0), (0, -h, 0), (0, 0, h), (0, 0, -h)],
                          edges=[(0, i) for i in range(1, 7)], faces=[], radius=1.0)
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


def _isPlanarConvex(P, loop, tol=1e-9):
    n = _newell(P, loop)
    if n.norm() == 0:
        return False
    n = n / n.norm()
    diam = max((P[i] - P[j]).norm() for i in loop for j in loop)
    c = P[loop[0]]
    if any(abs((P[i] - c).dot(n)) > 1e-6 * diam for i in loop):
        return False
    m = len(loop)
    for k in range(m):
        a = P[loop[(k + 1) % m]] - P[loop[k]]
        b = P[loop[(k + 2) % m]] - P[loop[(k + 1) % m]]
        if a.cross(b).dot(n) < -tol * a.norm() * b.norm():
            return False
    return True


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

    guard = 0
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
        guard += 1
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


def polygon(points, radius, **kw):
    """A plate: the polygon through ``points`` (one face; split into convex pieces if it is not
    convex), swept by ``radius``."""
    P = [_vector(p, 'point %d' % i) for i, p in enumerate(points)]
    if len(P) < 3:
        raise ValueError('a polygon needs at least 3 points (got %d)' % len(P))
    return fromCore(P, faces=_splitFaces(P, [range(len(P))]), radius=radius, **kw)


def polyhedron(vertices, faces, radius, **kw):
    """Any closed mesh, convex or not: ``vertices`` and ``faces`` (index loops, counter-clockwise
    seen from outside); non-planar or non-convex faces are split into triangles."""
    P = [_vector(p, 'vertex %d' % i) for i, p in enumerate(vertices)]
    return fromCore(P, faces=_splitFaces(P, faces), radius=radius, **kw)


def convexHull(points, radius, **kw):
    """The convex hull of ``points`` (CGAL), with coplanar hull facets merged into polygon faces,
    swept by ``radius``."""
    P = [_vector(p, 'point %d' % i) for i, p in enumerate(points)]
    if len(P) < 4:
        raise ValueError('a convex hull needs at least 4 points (got %d)' % len(P))
    verts, faces = SpheroPoly.convexHull(P)
    return fromCore(verts, faces=faces, radius=radius, **kw)
