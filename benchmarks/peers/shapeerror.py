# encoding: utf-8
"""Shape error of a peer's grain against the exact one, shared by benchmarks/peers/clumps.py,
levelset.py and potential.py (numpy only: it imports under any YADE, ours or Debian's).

The exact grains, in their own frame: the rounded cube (core cube of edge ``edge`` centred at the
origin, swept by ``radius``) and the yermis (three orthogonal segments of half-length ``h`` crossing at
the origin, swept by ``radius``). For each: points on its surface and its signed distance (< 0 inside).

The shape error of a represented surface S against the exact surface E is their Hausdorff distance,
max(max over E of dist(., S), max over S of dist(., E)), measured on samples: points of E
(``roundedCubeSurface``, ``yermisSurface``) with a distance to S the peer supplies, and points of S
with the exact signed distance here. The clumps lie inside the rounded cube, so their error is the
first term alone (clumps.py).
"""
import math

import numpy


def fibonacci(samples):
    """``samples`` unit vectors spread evenly over the sphere."""
    k = numpy.arange(samples) + 0.5
    z = 1 - 2 * k / samples
    phi = math.pi * (1 + 5**0.5) * k
    r = numpy.sqrt(1 - z * z)
    return numpy.stack([r * numpy.cos(phi), r * numpy.sin(phi), z], axis=1)


def roundedCubeSurface(samples, faceGrid=121, edge=1.0, radius=0.25):
    """Points on the surface of the rounded cube (core edge, spheroradius): a faceGrid x faceGrid
    grid on each flat face, and a Fibonacci sphere of ``samples`` directions, each point x mapped to
    the closest core point q plus radius along x - q (this covers the rounded edges and corners)."""
    x = 4 * edge * fibonacci(samples)
    q = numpy.clip(x, -edge / 2, edge / 2)
    d = x - q
    pts = [q + radius * d / numpy.linalg.norm(d, axis=1)[:, None]]
    u, v = (a.ravel() for a in numpy.meshgrid(*(2 * [numpy.linspace(-edge / 2, edge / 2, faceGrid)])))
    h = numpy.full_like(u, edge / 2 + radius)
    for axis in range(3):
        for sign in (-1, 1):
            cols = [u, v]
            cols.insert(axis, sign * h)
            pts.append(numpy.stack(cols, axis=1))
    return numpy.concatenate(pts)


def sharpCubeError(side, faceGrid=121, edge=1.0, radius=0.25):
    """Hausdorff distance between a sharp cube of edge `side` >= edge + 2 radius (YADE's Polyhedra) and
    the rounded cube it contains: the largest distance from a point of its surface (a faceGrid x faceGrid
    grid on each face, corners included) to the rounded solid."""
    g = numpy.linspace(-side / 2, side / 2, faceGrid)
    u, v = (a.ravel() for a in numpy.meshgrid(g, g))
    face = numpy.stack([u, v, numpy.full_like(u, side / 2)], axis=1)  # one face: the two cubes share their symmetries
    return float(roundedCubeDistance(face, edge, radius).max())


def roundedCubeDistance(p, edge=1.0, radius=0.25):
    """Exact signed distance of points p (N x 3) to the rounded cube."""
    q = numpy.abs(p) - edge / 2
    outside = numpy.linalg.norm(numpy.maximum(q, 0), axis=1)
    inside = numpy.minimum(q.max(axis=1), 0)
    return outside + inside - radius


def yermisCoreDistance(p, h):
    """Distance of points p (N x 3) to the three segments [-h, h] along x, y and z."""
    d = []
    for axis in range(3):
        q = numpy.zeros_like(p)
        q[:, axis] = numpy.clip(p[:, axis], -h, h)
        d.append(numpy.linalg.norm(p - q, axis=1))
    return numpy.min(d, axis=0)


def yermisDistance(p, h, radius):
    """Exact signed distance of points p to the yermis (the swept segments): distance to the core minus
    the radius, exact outside the grain and on its surface (inside, where two arms overlap, it is the
    distance to the core minus the radius, which the contact never reads)."""
    return yermisCoreDistance(p, h) - radius


def yermisSurface(samples, h, radius):
    """Points on the yermis' surface: on each arm's cylinder (a grid of len x ring points) and on the
    six end caps (Fibonacci hemispheres), keeping those not inside another arm."""
    ring = max(8, int(round(math.sqrt(samples / 6.0) * 2)))
    nLen = max(4, int(round(samples / (6.0 * ring))))
    ang = numpy.linspace(0, 2 * math.pi, ring, endpoint=False)
    s = numpy.linspace(-h, h, 2 * nLen)
    pts = []
    for axis in range(3):
        o = [a for a in range(3) if a != axis]
        S, A = (g.ravel() for g in numpy.meshgrid(s, ang))
        p = numpy.zeros((S.size, 3))
        p[:, axis] = S
        p[:, o[0]] = radius * numpy.cos(A)
        p[:, o[1]] = radius * numpy.sin(A)
        pts.append(p)
    u = fibonacci(max(100, samples // 3))
    for axis in range(3):
        for sign in (-1, 1):
            cap = u[sign * u[:, axis] > 0] * radius
            cap[:, axis] += sign * h
            pts.append(cap)
    p = numpy.concatenate(pts)
    return p[yermisCoreDistance(p, h) > radius * (1 - 1e-9)]


def nearestDistance(a, b, chunk=2000):
    """For each point of a (N x 3), the distance to the nearest point of b (M x 3), in chunks."""
    out = numpy.empty(len(a))
    bb = (b * b).sum(axis=1)[None, :]
    for i in range(0, len(a), chunk):
        x = a[i:i + chunk]
        d2 = (x * x).sum(axis=1)[:, None] + bb - 2 * x.dot(b.T)
        out[i:i + chunk] = numpy.sqrt(numpy.maximum(d2.min(axis=1), 0))
    return out


def hausdorff(exactToMethod, methodToExact):
    """Two-sided sampled Hausdorff distance from the two lists of distances (absolute values taken)."""
    return max(float(numpy.abs(exactToMethod).max()), float(numpy.abs(methodToExact).max()))


def trilinear(field, lo, spacing, p):
    """Trilinear interpolation of a grid field (nx x ny x nz, value at lo + spacing * (i, j, k)) at
    points p (N x 3), as YADE's LevelSet.distance interpolates; points outside the grid get +inf."""
    f = numpy.asarray(field)
    t = (p - numpy.asarray(lo)[None, :]) / spacing
    i0 = numpy.floor(t).astype(int)
    n = numpy.array(f.shape)
    ok = numpy.all((i0 >= 0) & (i0 < n[None, :] - 1), axis=1)
    i0 = numpy.clip(i0, 0, n[None, :] - 2)
    w = t - i0
    out = numpy.zeros(len(p))
    for dx in (0, 1):
        for dy in (0, 1):
            for dz in (0, 1):
                c = f[i0[:, 0] + dx, i0[:, 1] + dy, i0[:, 2] + dz]
                out += c * numpy.where(dx, w[:, 0], 1 - w[:, 0]) * numpy.where(dy, w[:, 1], 1 - w[:, 1]) * numpy.where(dz, w[:, 2], 1 - w[:, 2])
    out[~ok] = numpy.inf
    return out
