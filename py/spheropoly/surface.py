# encoding: utf-8
"""Triangle meshes of dilated surfaces: the boundary of a spheropolytope (core polytope + sphere of
radius :math:`R`), for pictures and ParaView. Pure functions of the core (numpy only, no YADE).

The mesh is the rounded hull built from the core's features, each piece on the exact surface:

* every face, offset by :math:`R` along its outward normal (both sides when the core is not a
  closed surface: a polygon, a plate);
* every edge, the part of the cylinder of radius :math:`R` about it that the faces leave open: the
  arc from one face normal to the other at a convex edge, half a cylinder at a boundary edge of an
  open surface, the whole cylinder at a free edge (rice, yermis, polyline), nothing at a flat or
  reflex edge (there the offset faces meet);
* every vertex, the part of its sphere whose directions :math:`u` satisfy
  :math:`u\\cdot(w-v)\\le 0` for each core neighbour :math:`w` (the vertex's Voronoi cone): the
  spherical polygon of the face normals at a convex polyhedron's corner, a hemisphere at a rice's
  end, a lune at a polyline's bend, the whole sphere for a one-vertex core.

Arcs are great-circle arcs cut into :math:`k=\\lceil\\varphi/\\Delta\\rceil` equal parts, with
:math:`\\Delta=2\\pi/` ``segments``; an edge's cylinder and its end vertices' patches share their
arcs' points, so the mesh of a convex core is closed (no cracks; the seams' points are merged).
The sphere patches are fans of rings about their centre direction, :math:`m` rings with
:math:`m=\\lceil\\alpha_{\\max}/\\Delta\\rceil` (:math:`\\alpha_{\\max}` the largest angle from the
centre to the boundary). Every mesh point lies on the exact surface, so the mesh is inscribed and
its area is below the exact one. Normals are the exact surface normals at the points.

**Error.** The faces are exact. A cylinder strip of angle :math:`\\delta\\le\\Delta` has the area
:math:`\\mathrm{sinc}(\\delta/2)` times the exact one, a relative deficit below
:math:`\\Delta^2/24`; the sphere patches' deficit is below :math:`\\Delta^2/4`
(measured: :math:`0.20\\text{--}0.21\\,\\Delta^2` for the whole sphere, :math:`0.13\\text{--}0.15\\,\\Delta^2`
for a cube's corners, at 8 to 64 segments; see :func:`areaErrorBound`). Hence for a convex core, with :math:`A_e` and :math:`A_v` the exact
cylinder and sphere parts,

.. math:: 0\\le A_{\\rm exact}-A_{\\rm mesh}\\le\\frac{\\Delta^2}{24}A_e+\\frac{\\Delta^2}{4}A_v .

For a cube of edge :math:`a=1`, :math:`R=0.1` (exact area :math:`6a^2+6\\pi aR+4\\pi R^2=8.0106`):
relative error 0.17 % at 16 segments (12: 0.31 %, 32: 0.043 %, 64: 0.011 %), i.e.
:math:`0.044\\,\\Delta^2` times the curved part of the area (the bound: 0.21 %, 0.38 %, 0.053 %, 0.013 %).
Checked by ``python3 tests/python/test_surface.py`` (plain Python: numpy only).

For a non-convex core the pieces overlap inside the body (the picture is right; the mesh's area is
not the body's). Cores with a bend between two free edges (a polyline) have hairline cracks at the
bend, as wide as the round-off of the points.
"""
import math

import numpy as np

DEFAULT_SEGMENTS = 16


def _unit(v):
    n = np.linalg.norm(v)
    return v / n if n > 0 else v


def _perpendicular(d):
    """A unit vector perpendicular to the unit ``d``, a fixed function of ``d`` (so that an edge's
    cylinder and its end caps start their circle at the same point)."""
    a = np.zeros(3)
    a[int(np.argmin(np.abs(d)))] = 1.0
    return _unit(np.cross(d, a))


def _arcParts(phi, delta):
    return max(1, int(math.ceil(phi / delta - 1e-9)))


def _rotate(a, axis, angles):
    """``a`` rotated about the unit ``axis`` by each of ``angles`` (Rodrigues): an (n, 3) array."""
    c, s = np.cos(angles)[:, None], np.sin(angles)[:, None]
    return a * c + np.cross(axis, a) * s + axis * np.dot(axis, a) * (1 - c)


def _arc(start, axis, phi, delta):
    """Points of the great-circle arc from the unit ``start`` about ``axis`` by ``phi``, both ends."""
    k = _arcParts(phi, delta)
    return _rotate(start, axis, np.linspace(0.0, phi, k + 1))


def _geodesic(a, b, m):
    """m+1 points from a to b on the shorter great circle (slerp); a, b not antipodal."""
    th = math.acos(max(-1.0, min(1.0, float(np.dot(a, b)))))
    t = np.linspace(0.0, 1.0, m + 1)[:, None]
    if th < 1e-12:
        return np.repeat(a[None, :], m + 1, axis=0)
    return (np.sin((1 - t) * th) * a + np.sin(t * th) * b) / math.sin(th)


class _Mesh(object):
    """Pieces accumulated as (points, normals, triangles); every triangle oriented along its
    points' normals at the end."""

    def __init__(self):
        self.points, self.normals, self.triangles, self.n = [], [], [], 0

    def add(self, points, normals, triangles):
        self.points.append(np.asarray(points, float))
        self.normals.append(np.asarray(normals, float))
        self.triangles.append(np.asarray(triangles, np.int64).reshape(-1, 3) + self.n)
        self.n += len(points)

    def arrays(self):
        if not self.points:
            return np.zeros((0, 3)), np.zeros((0, 3)), np.zeros((0, 3), np.int64)
        P, N, T = np.vstack(self.points), np.vstack(self.normals), np.vstack(self.triangles)
        # the pieces' shared seam points once (same place and same normal: a sharp edge keeps two)
        scale = max(float(np.max(np.abs(P))), 1e-300)
        keys = np.hstack([np.round(P / (1e-9 * scale)), np.round(N * 1e6)]).astype(np.int64)
        _, first, inverse = np.unique(keys, axis=0, return_index=True, return_inverse=True)
        P, N, T = P[first], N[first], inverse.reshape(-1)[T]
        if len(T):
            g = np.cross(P[T[:, 1]] - P[T[:, 0]], P[T[:, 2]] - P[T[:, 0]])
            flip = np.einsum('ij,ij->i', g, N[T].sum(axis=1)) < 0
            T[flip] = T[flip][:, ::-1]
        return P, N, T


def _strip(mesh, a, b, dirs, radius):
    """The cylinder strip between the points a, b swept over the unit directions ``dirs``."""
    k = len(dirs)
    pts = np.vstack([a + radius * dirs, b + radius * dirs])
    tri = []
    for j in range(k - 1):
        tri += [(j, k + j, k + j + 1), (j, k + j + 1, j + 1)]
    mesh.add(pts, np.vstack([dirs, dirs]), tri)


def _fan(mesh, center, c, boundary, radius, delta):
    """The sphere patch about ``center`` bounded by the closed loop of unit directions ``boundary``
    (no repeated end point), as rings of geodesics from the centre direction ``c``."""
    alpha = max(math.acos(max(-1.0, min(1.0, float(np.dot(c, u))))) for u in boundary)
    m = _arcParts(alpha, delta)
    B = len(boundary)
    G = np.vstack([_geodesic(c, u, m)[1:] for u in boundary])  # point (j, r) at j*m + r - 1, r = 1..m
    dirs = np.vstack([c[None, :], G])

    def idx(j, r):
        return 0 if r == 0 else 1 + (j % B) * m + r - 1

    tri = []
    for j in range(B):
        tri.append((0, idx(j, 1), idx(j + 1, 1)))
        for r in range(1, m):
            tri += [(idx(j, r), idx(j, r + 1), idx(j + 1, r + 1)), (idx(j, r), idx(j + 1, r + 1), idx(j + 1, r))]
    mesh.add(center + radius * dirs, dirs, tri)


def _newell(P, loop):
    n = np.zeros(3)
    for i, j in zip(loop, loop[1:] + loop[:1]):
        n += np.cross(P[i], P[j])
    return n


def _topology(P, edges, faces):
    """Unit face normals, the edge -> faces map (sorted vertex pairs), the full edge list, closed."""
    normals = [_unit(_newell(P, list(f))) for f in faces]
    edgeFaces = {}
    for k, f in enumerate(faces):
        for i, j in zip(f, list(f[1:]) + [f[0]]):
            edgeFaces.setdefault((min(i, j), max(i, j)), []).append(k)
    allEdges = set(edgeFaces)
    for e in edges:
        i, j = int(e[0]), int(e[1])
        if i != j:
            allEdges.add((min(i, j), max(i, j)))
    closed = bool(faces) and all(len(fs) == 2 for fs in edgeFaces.values())
    return normals, edgeFaces, sorted(allEdges), closed


def _core(vertices, edges, faces, radius):
    P = np.asarray([[float(x) for x in v] for v in vertices], float).reshape(-1, 3)
    if len(P) == 0:
        raise ValueError('dilatedSurface: the core has no vertices')
    if not np.all(np.isfinite(P)):
        raise ValueError('dilatedSurface: vertices must be finite')
    r = float(radius)
    if not (math.isfinite(r) and r >= 0):
        raise ValueError('dilatedSurface: radius must be finite and >= 0 (got %r)' % (radius, ))
    faces = [[int(i) for i in f] for f in faces]
    for f in faces:
        if len(f) < 3 or min(f) < 0 or max(f) >= len(P):
            raise ValueError('dilatedSurface: face %r must list >= 3 vertex indices in [0, %d)' % (f, len(P)))
    for e in edges:
        if len(e) != 2 or min(int(e[0]), int(e[1])) < 0 or max(int(e[0]), int(e[1])) >= len(P):
            raise ValueError('dilatedSurface: edge %r must be 2 vertex indices in [0, %d)' % (tuple(e), len(P)))
    return P, [tuple(int(i) for i in e) for e in edges], faces, r


def dilatedSurface(vertices, edges=(), faces=(), radius=0.0, segments=DEFAULT_SEGMENTS):
    """Triangle mesh of the dilated surface of the core (``vertices``, ``edges`` as index pairs,
    ``faces`` as index loops counter-clockwise seen from outside) swept by a sphere of ``radius``,
    in the core's frame (see the module description for the pieces and the error).

    :param segments: arcs per full circle (>= 3); the angular step is :math:`2\\pi/` segments.
    :returns: ``(points, normals, triangles)``: (n, 3) floats, (n, 3) unit normals, (m, 3) point
        indices, each triangle counter-clockwise seen from outside.

    With ``radius`` 0 only the faces are made (a sharp polyhedron: YADE's Box, Facet)."""
    P, edges, faces, R = _core(vertices, edges, faces, radius)
    n = int(segments)
    if n != segments or n < 3:
        raise ValueError('dilatedSurface: segments must be an integer >= 3 (got %r)' % (segments, ))
    delta = 2 * math.pi / n
    normals, edgeFaces, allEdges, closed = _topology(P, edges, faces)
    scale = max(float(np.max(np.ptp(P, axis=0))), R, 1e-300)
    tol = 1e-9 * scale
    mesh = _Mesh()
    # faces, offset along their normals
    for f, nf in zip(faces, normals):
        for side in ((1.0, ) if closed or R == 0 else (1.0, -1.0)):  # a sharp open face: one side (renderers light both)
            pts = P[f] + side * R * nf
            mesh.add(pts, np.repeat([side * nf], len(f), axis=0), [(0, i, i + 1) for i in range(1, len(f) - 1)])
    if R == 0:
        return mesh.arrays()
    # edges: the cylinder arcs the faces leave open
    for (a, b) in allEdges:
        d = P[b] - P[a]
        L = np.linalg.norm(d)
        if L <= tol:  # zero-length edge: its end spheres cover it
            continue
        d = d / L
        fs = edgeFaces.get((a, b), [])
        if not fs:  # free edge: the whole cylinder, from the same start point as its end caps
            dirs = _arc(_perpendicular(d), d, 2 * math.pi, delta)
        elif closed and len(fs) == 2:
            n1, n2 = normals[fs[0]], normals[fs[1]]
            other = [i for i in faces[fs[1]] if i not in (a, b)]
            s = float(np.dot(n1, P[other[0]] - P[a])) if other else 0.0
            if s >= -tol:  # flat (coplanar faces) or reflex edge: the offset faces meet there
                continue
            dirs = _arc(n1, _unit(np.cross(n1, n2)), math.acos(max(-1.0, min(1.0, float(np.dot(n1, n2))))), delta)
        elif not closed and len(fs) == 1:  # boundary of an open surface: half a cylinder, outwards
            nf = normals[fs[0]]
            o = _unit(np.cross(d, nf))
            if np.dot(o, P[faces[fs[0]]].mean(axis=0) - P[a]) > 0:
                o = -o
            dirs = _arc(nf, _unit(np.cross(nf, o)), math.pi, delta)
        else:  # non-manifold edge, or inside an open surface: the whole cylinder (hidden parts overlap)
            dirs = _arc(_perpendicular(d), d, 2 * math.pi, delta)
        _strip(mesh, P[a], P[b], dirs, R)
    # vertices: the part of the sphere in the Voronoi cone {u . (w - v) <= 0}
    neighbours = [[] for _ in range(len(P))]
    for (a, b) in allEdges:
        if np.linalg.norm(P[b] - P[a]) > tol:
            neighbours[a].append(b)
            neighbours[b].append(a)
    for v in range(len(P)):
        _vertexPatch(mesh, P, v, neighbours[v], R, delta)
    return mesh.arrays()


def _vertexPatch(mesh, P, v, nbrs, R, delta):
    E = [_unit(P[w] - P[v]) for w in nbrs]
    if not E:  # a lone vertex: the whole sphere as two hemispheres on one equator
        z = np.array([0.0, 0.0, 1.0])
        ring = _arc(_perpendicular(z), z, 2 * math.pi, delta)[:-1]
        _fan(mesh, P[v], z, ring, R, delta)
        _fan(mesh, P[v], -z, ring, R, delta)
        return
    if len(E) == 1:  # the end of a free edge: a hemisphere on the edge's own circle
        w = nbrs[0]
        d = _unit(P[max(v, w)] - P[min(v, w)])
        ring = _arc(_perpendicular(d), d, 2 * math.pi, delta)[:-1]
        _fan(mesh, P[v], -E[0], ring, R, delta)
        return
    E = np.array(E)
    eps = 1e-9

    def feasible(u):
        return bool(np.all(E.dot(u) <= eps))

    corners = []
    for i in range(len(E)):
        for j in range(i + 1, len(E)):
            c = np.cross(E[i], E[j])
            if np.linalg.norm(c) < 1e-9:  # parallel edges: no corner from this pair
                continue
            c = _unit(c)
            for u in (c, -c):
                if feasible(u) and all(np.linalg.norm(u - q) > 1e-7 for q in corners):
                    corners.append(u)
    if len(corners) < 2:  # empty cone (a yermis centre, a reflex corner): covered by the cylinders
        return
    if len(corners) == 2:  # a lune between two half great circles from a to -a
        a = corners[0]
        if np.dot(a, corners[1]) > -1 + 1e-9:
            return
        mids = []
        for e in E:
            if abs(np.dot(e, a)) > 1e-7:
                continue
            for m in (_unit(np.cross(e, a)), -_unit(np.cross(e, a))):
                if feasible(m) and all(np.linalg.norm(m - q) > 1e-7 for q in mids):
                    mids.append(m)
        if len(mids) != 2:
            return
        c = _unit(mids[0] + mids[1])
        if np.linalg.norm(mids[0] + mids[1]) < 1e-9:
            return
        halves = [_arc(a, _unit(np.cross(a, m)), math.pi, delta) for m in mids]
        # the loop: a -> -a along one half, back along the other
        loop = np.vstack([halves[0][:-1], halves[1][::-1][:-1]])
        _fan(mesh, P[v], c, loop, R, delta)
        return
    s = np.sum(corners, axis=0)
    if np.linalg.norm(s) < 1e-9:
        return
    c = _unit(s)
    t1 = _perpendicular(c)
    t2 = np.cross(c, t1)
    corners.sort(key=lambda u: math.atan2(float(np.dot(u, t2)), float(np.dot(u, t1))))
    loop = []
    for i in range(len(corners)):
        a, b = corners[i], corners[(i + 1) % len(corners)]
        phi = math.acos(max(-1.0, min(1.0, float(np.dot(a, b)))))
        loop.append(_arc(a, _unit(np.cross(a, b)), phi, delta)[:-1])
    _fan(mesh, P[v], c, np.vstack(loop), R, delta)


def meshArea(points, triangles):
    """Total area of the triangles (indices into ``points``)."""
    P, T = np.asarray(points, float), np.asarray(triangles, np.int64)
    if len(T) == 0:
        return 0.0
    return 0.5 * float(np.linalg.norm(np.cross(P[T[:, 1]] - P[T[:, 0]], P[T[:, 2]] - P[T[:, 0]]), axis=1).sum())


def roundedAreaParts(vertices, edges=(), faces=(), radius=0.0):
    """The exact area of a convex core dilated by ``radius``, in three parts: ``(faces, edges,
    vertices)``, i.e. :math:`A`, :math:`R\\sum_e L_e(\\pi-\\theta_e)` and :math:`4\\pi R^2`, with
    :math:`\\theta_e` the interior dihedral angle of edge :math:`e` (:math:`\\pi-\\theta_e=\\pi`
    at the rim of a flat polygon, whose faces count twice; a free edge's cylinder counts
    :math:`2\\pi`, a lone segment's). ValueError for a core that is not convex or mixes free edges
    with faces."""
    P, edges, faces, R = _core(vertices, edges, faces, radius)
    normals, edgeFaces, allEdges, closed = _topology(P, edges, faces)
    scale = max(float(np.max(np.ptp(P, axis=0))), 1e-300)
    areaF = sum(0.5 * np.linalg.norm(_newell(P, f)) for f in faces)
    free = [e for e in allEdges if e not in edgeFaces]
    if faces and free:
        raise ValueError('roundedAreaParts: a core with both faces and free edges is not a convex body')
    if closed:
        for f, nf in zip(faces, normals):
            if np.max((P - P[f[0]]).dot(nf)) > 1e-9 * scale:
                raise ValueError('roundedAreaParts: the core is not convex (a vertex lies outside the plane of face %r)' % (f, ))
        sumE = 0.0
        for (a, b), fs in edgeFaces.items():
            ext = math.acos(max(-1.0, min(1.0, float(np.dot(normals[fs[0]], normals[fs[1]])))))
            sumE += np.linalg.norm(P[b] - P[a]) * ext
        return areaF, R * sumE, 4 * math.pi * R * R
    if faces:
        if len(faces) != 1:
            raise ValueError('roundedAreaParts: an open surface of several faces is not handled')
        perimeter = sum(np.linalg.norm(P[b] - P[a]) for (a, b) in edgeFaces)
        return 2 * areaF, math.pi * R * perimeter, 4 * math.pi * R * R
    if len(free) > 1:
        raise ValueError('roundedAreaParts: a core of several free edges is not convex')
    length = sum(np.linalg.norm(P[b] - P[a]) for (a, b) in free)
    return 0.0, 2 * math.pi * R * length, 4 * math.pi * R * R


def roundedArea(vertices, edges=(), faces=(), radius=0.0):
    """The exact surface area of a convex core dilated by ``radius``:
    :math:`A+R\\sum_e L_e(\\pi-\\theta_e)+4\\pi R^2` (for a cube of edge :math:`a`:
    :math:`6a^2+6\\pi aR+4\\pi R^2`); see :func:`roundedAreaParts`."""
    return float(sum(roundedAreaParts(vertices, edges, faces, radius)))


def areaErrorBound(vertices, edges=(), faces=(), radius=0.0, segments=DEFAULT_SEGMENTS):
    """The bound on ``roundedArea - meshArea(dilatedSurface(...))`` for a convex core at
    ``segments``: :math:`\\Delta^2/24` of the cylinder part plus :math:`\\Delta^2/4` of the sphere
    part (largest deficit measured: 0.21), :math:`\\Delta=2\\pi/` segments. The mesh is inscribed, so the error is >= 0."""
    _, e, v = roundedAreaParts(vertices, edges, faces, radius)
    delta = 2 * math.pi / int(segments)
    return delta * delta * (e / 24 + v / 4)


def cube(edge=1.0):
    """Core of a cube of ``edge`` centred at the origin: ``(vertices, faces)``."""
    h = 0.5 * float(edge)
    V = [(x, y, z) for z in (-h, h) for y in (-h, h) for x in (-h, h)]
    F = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]
    return V, F
