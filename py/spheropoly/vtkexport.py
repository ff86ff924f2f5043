# encoding: utf-8
"""ParaView export of a spheropolytope scene, with the ``vtk`` Python module (Debian's python3-vtk9).

:func:`VTKRecorder` is the engine, in the style of YADE's ``VTKRecorder``::

    O.engines = spheropoly.engines(gravity=(0, 0, -9.81), kn=1e4) + [spheropoly.VTKRecorder(fileName='out/vtk/run-', iterPeriod=500)]

Each output step writes

* ``<fileName>bodies.<iter>.vtp``: the bodies' dilated surfaces as triangles (the mesh of
  :mod:`spheropoly.surface`, made once per shared core in the body frame and moved per body), with
  the cell fields ``id``, ``velocity``, ``angularVelocity``, ``contacts`` (feature contacts of the
  body's real interactions), ``neighbours`` (its real interactions), ``fixed`` (1: not dynamic),
  ``shape`` (index of the geometry), ``color`` (the body's colour, RGB 0-255), and the point
  field ``Normals``;
* ``<fileName>contacts.<iter>.vtp``: one point per feature contact (:yref:`SpheroPolyGeom.points`)
  with ``normal``, ``force`` (:yref:`SpheroPolyPhys.forces`, on body 2), ``weight``
  (:yref:`SpheroPolyGeom.weights`), ``depth``, ``component`` (:yref:`SpheroPolyGeom.components`,
  the physical contact, when the attribute exists; else -1), ``id1``, ``id2``;

and keeps the time series ``<fileName>bodies.pvd`` and ``<fileName>contacts.pvd`` up to date:
open the ``.pvd`` in ParaView (File > Open) to step through the run; colour by ``color``
(Map Scalars off) or any field.

YADE's own shapes: ``Sphere``, ``Box``, ``Facet`` and ``Wall`` (drawn as a square spanning the other
bodies) are exported too; clumps are represented by their members; other shapes are skipped (their
number is the field ``skippedBodies``). Contacts are those of :yref:`SpheroPolyGeom`; other
interactions count as one contact in ``contacts``, with no point in the contacts file.

Each geometry's mesh is made once (bodies made by the factories share their shape's core); after
changing a YADE shape (a Sphere's radius, a Box's extents) in place, call :func:`clearCache`. Files are compressed with
LZ4 (ParaView 5.5 and later read it; ``compression='zlib'`` for older readers). Cost, measured on
10 000 cubes (3e6 triangles, 12 segments): 0.9-2.4 s per bodies file (0.4 s of it the arrays),
94 MB; a picture of them (:func:`picture`, 640 x 480 under Xvfb) 4.4 s.

The recorder is a PyRunner whose command calls :func:`record`, so it survives ``O.save`` /
``O.load``; after a load, :func:`record` reads the ``.pvd`` back and continues it (steps at or after
the loaded time are replaced).
"""
import math
import os
import sys
import xml.etree.ElementTree as ET

import numpy as np

from . import surface

DEFAULT_SEGMENTS = 12
_SERIES = {}  # .pvd path -> list of (time, file name relative to the .pvd)


def _vtk():
    try:
        from vtkmodules import vtkCommonCore, vtkCommonDataModel, vtkIOXML
        from vtkmodules.util import numpy_support
    except ImportError as e:
        raise ImportError('spheropoly.vtkexport needs the vtk Python module (Debian: apt-get install python3-vtk9; '
                          'scripts/install-deps.sh installs it): %s' % e)
    return vtkCommonCore, vtkCommonDataModel, vtkIOXML, numpy_support


def _segments(segments):
    n = segments
    if isinstance(n, bool) or not isinstance(n, int) or n < 3:
        raise ValueError('segments must be an integer >= 3 (got %r)' % (segments, ))
    return n


# ---------------------------------------------------------------- meshes of shapes
def _shapeKey(shape):
    kind = type(shape).__name__
    if kind == 'SpheroPoly':
        return (kind, tuple(tuple(v) for v in shape.vertices), tuple(tuple(e) for e in shape.edges), tuple(tuple(f) for f in shape.faces), float(shape.radius))
    if kind == 'Sphere':
        return (kind, float(shape.radius))
    if kind == 'Box':
        return (kind, tuple(shape.extents))
    if kind == 'Facet':
        return (kind, tuple(tuple(v) for v in shape.vertices))
    return None


# Identity -> (a shape, its key), so that a key is made once per core (bodies of one geometry share
# their SpheroPoly's core) or per shape object (YADE's shapes). The shape kept holds the core, so its
# number cannot go to another core while the entry lives; an entry whose shape has changed its core
# since is made again.
_keys = {}


def _identity(shape):
    core = getattr(shape, 'coreId', None)
    return ('core', core) if core else ('object', id(shape))


def _sharedShapeKey(shape):
    ident = _identity(shape)
    k = _keys.get(ident)
    if k is not None and (k[0].sharesCore(shape) if ident[0] == 'core' else k[0] is shape):
        return k[1]
    key = _shapeKey(shape)
    _keys[ident] = (shape, key)
    return key


def clearCache():
    """Forget the shapes' meshes (a SpheroPoly whose vertices, edges, faces or radius change gets a
    new core, whose mesh is made anew anyway; YADE's shapes changed in place need this)."""
    _keys.clear()
    _caches.clear()


def _shapeMesh(key, segments):
    kind = key[0]
    if kind == 'SpheroPoly':
        return surface.dilatedSurface(key[1], key[2], key[3], key[4], segments)
    if kind == 'Sphere':
        return surface.dilatedSurface([(0, 0, 0)], (), (), key[1], max(segments, 16))
    if kind == 'Box':
        V, F = surface.cube(2.0)
        return surface.dilatedSurface([np.multiply(v, key[1]) for v in V], (), F, 0.0)
    if kind == 'Facet':
        return surface.dilatedSurface(key[1], (), [(0, 1, 2)], 0.0)
    raise ValueError('no mesh for %s' % kind)


def _rotations(q):
    """Rotation matrices (n, 3, 3) of the unit quaternions q (n, 4) as (x, y, z, w)."""
    x, y, z, w = q[:, 0], q[:, 1], q[:, 2], q[:, 3]
    return np.stack([
        np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)], -1),
        np.stack([2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)], -1),
        np.stack([2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)], -1)
    ], -2)


class _MeshCache(object):
    """Meshes per shape (content key), made once."""

    def __init__(self, segments):
        self.segments, self.meshes, self.index = segments, {}, {}

    def get(self, key):
        m = self.meshes.get(key)
        if m is None:
            m = self.meshes[key] = _shapeMesh(key, self.segments)
            self.index[key] = len(self.index)
        return m, self.index[key]


_caches = {}


def _cache(segments):
    c = _caches.get(segments)
    if c is None:
        c = _caches[segments] = _MeshCache(segments)
    return c


# ---------------------------------------------------------------- the scene as arrays
def _contactCounts():
    contacts, neighbours = {}, {}
    from yade.wrapper import Omega
    for i in Omega().interactions:
        if not i.isReal:
            continue
        n = getattr(i.geom, 'nContacts', 1)
        for b in (i.id1, i.id2):
            contacts[b] = contacts.get(b, 0) + n
            neighbours[b] = neighbours.get(b, 0) + 1
    return contacts, neighbours


def sceneSurfaces(segments=DEFAULT_SEGMENTS, bodies=None):
    """The bodies' surfaces as numpy arrays: a dict with ``points``, ``normals``, ``triangles``
    and the per-triangle fields (``id``, ``velocity``, ``angularVelocity``, ``contacts``,
    ``neighbours``, ``fixed``, ``shape``, ``color``), plus ``skipped`` (bodies of shapes not drawn).
    ``bodies``: ids to draw (default: all)."""
    from yade.wrapper import Omega
    O = Omega()
    segments = _segments(segments)
    cache = _cache(segments)
    contacts, neighbours = _contactCounts()
    groups, walls, skipped = {}, [], 0
    ids = range(len(O.bodies)) if bodies is None else bodies
    for bid in ids:
        b = O.bodies[bid]
        if b is None or b.shape is None or b.isClump:
            continue
        shape = b.shape
        kind = type(shape).__name__
        if kind == 'Wall':
            walls.append(b)
            continue
        key = _sharedShapeKey(shape)
        if key is None:
            skipped += 1
            continue
        s = b.state
        q = s.ori
        row = (b.id, tuple(s.pos), (q[0], q[1], q[2], q[3]), tuple(s.vel), tuple(s.angVel), tuple(shape.color), 0 if b.dynamic else 1)
        groups.setdefault(key, []).append(row)
    parts = []
    for key, rows in groups.items():
        (P, N, T), shapeIndex = cache.get(key)
        if len(T) == 0:
            continue
        m = len(rows)
        pos = np.array([r[1] for r in rows], float)
        rot = _rotations(np.array([r[2] for r in rows], float))
        rt = np.ascontiguousarray(rot.transpose(0, 2, 1))
        X = np.matmul(P[None, :, :], rt) + pos[:, None, :]
        Nw = np.matmul(N[None, :, :], rt)
        parts.append(dict(points=X.reshape(-1, 3), normals=Nw.reshape(-1, 3), nPoints=len(P), triangles=T, rows=rows, shape=shapeIndex, count=m))
    out = _assemble(parts, contacts, neighbours)
    if walls:
        _addWalls(out, walls, contacts, neighbours, cache)
    out['skipped'] = skipped
    return out


def _cat(arrays, stack=np.concatenate):
    return arrays[0] if len(arrays) == 1 else stack(arrays)


def _assemble(parts, contacts, neighbours):
    pts, nrm, tri = [], [], []
    fields = dict(id=[], velocity=[], angularVelocity=[], contacts=[], neighbours=[], fixed=[], shape=[], color=[])
    base = 0
    for p in parts:
        m, nP, T = p['count'], p['nPoints'], p['triangles']
        pts.append(p['points'])
        nrm.append(p['normals'])
        offsets = base + nP * np.arange(m)
        tri.append((T[None, :, :] + offsets[:, None, None]).reshape(-1, 3))
        base += nP * m
        nT = len(T)
        rows = p['rows']
        fields['id'].append(np.repeat([r[0] for r in rows], nT))
        fields['velocity'].append(np.repeat(np.array([r[3] for r in rows], float), nT, axis=0))
        fields['angularVelocity'].append(np.repeat(np.array([r[4] for r in rows], float), nT, axis=0))
        fields['contacts'].append(np.repeat([contacts.get(r[0], 0) for r in rows], nT))
        fields['neighbours'].append(np.repeat([neighbours.get(r[0], 0) for r in rows], nT))
        fields['fixed'].append(np.repeat([r[6] for r in rows], nT))
        fields['shape'].append(np.full(m * nT, p['shape']))
        fields['color'].append(np.repeat(np.array([r[5] for r in rows], float), nT, axis=0))
    out = dict(points=_cat(pts, np.vstack) if pts else np.zeros((0, 3)), normals=_cat(nrm, np.vstack) if nrm else np.zeros((0, 3)),
               triangles=_cat(tri, np.vstack) if tri else np.zeros((0, 3), np.int64))
    for k, v in fields.items():
        width = 3 if k in ('velocity', 'angularVelocity', 'color') else 1
        out[k] = _cat(v) if v else np.zeros((0, width) if width == 3 else 0)
    return out


def _addWalls(out, walls, contacts, neighbours, cache):
    """Each Wall as a square in its plane spanning the other bodies' bounds (1 x 1 when alone)."""
    P = out['points']
    if len(P):
        lo, hi = P.min(axis=0), P.max(axis=0)
    else:
        lo, hi = -0.5 * np.ones(3), 0.5 * np.ones(3)
    margin = 0.1 * float(np.max(hi - lo)) + 1e-9
    lo, hi = lo - margin, hi + margin
    for b in walls:
        ax, c = int(b.shape.axis), float(b.state.pos[b.shape.axis])
        u, v = (ax + 1) % 3, (ax + 2) % 3
        corners = np.zeros((4, 3))
        corners[:, ax] = c
        for k, (a, bb) in enumerate(((lo[u], lo[v]), (hi[u], lo[v]), (hi[u], hi[v]), (lo[u], hi[v]))):
            corners[k, u], corners[k, v] = a, bb
        n = np.zeros(3)
        n[ax] = 1.0 if b.shape.sense >= 0 else -1.0
        base = len(out['points'])
        out['points'] = np.vstack([out['points'], corners])
        out['normals'] = np.vstack([out['normals'], np.repeat([n], 4, axis=0)])
        out['triangles'] = np.vstack([out['triangles'], np.array([[0, 1, 2], [0, 2, 3]]) + base])
        for k, val in (('id', b.id), ('contacts', contacts.get(b.id, 0)), ('neighbours', neighbours.get(b.id,
                                                                                                        0)), ('fixed', 0 if b.dynamic else 1), ('shape', -1)):
            out[k] = np.concatenate([out[k], [val, val]])
        for k, val in (('velocity', tuple(b.state.vel)), ('angularVelocity', tuple(b.state.angVel)), ('color', tuple(b.shape.color))):
            out[k] = np.vstack([out[k].reshape(-1, 3), [val, val]])


def sceneContacts():
    """The feature contacts of the real interactions with a :yref:`SpheroPolyGeom`, as numpy
    arrays: ``points``, ``normal``, ``force``, ``weight``, ``depth``, ``component``, ``id1``, ``id2``."""
    from yade.wrapper import Omega
    cols = dict(points=[], normal=[], force=[], weight=[], depth=[], component=[], id1=[], id2=[])
    for i in Omega().interactions:
        if not i.isReal or not hasattr(i.geom, 'nContacts'):
            continue
        g, ph = i.geom, i.phys
        n = g.nContacts
        if n == 0:
            continue
        cols['points'] += [tuple(p) for p in g.points]
        cols['normal'] += [tuple(p) for p in g.normals]
        forces = list(getattr(ph, 'forces', []))
        cols['force'] += [tuple(f) for f in forces] if len(forces) == n else [(0.0, 0.0, 0.0)] * n
        w = list(g.weights)
        cols['weight'] += w if len(w) == n else [1.0] * n
        cols['depth'] += list(g.depths)
        comp = list(getattr(g, 'components', []))
        cols['component'] += comp if len(comp) == n else [-1] * n
        cols['id1'] += [i.id1] * n
        cols['id2'] += [i.id2] * n
    out = {}
    for k, v in cols.items():
        if k in ('points', 'normal', 'force'):
            out[k] = np.array(v, float).reshape(-1, 3)
        elif k in ('component', 'id1', 'id2'):
            out[k] = np.array(v, np.int64)
        else:
            out[k] = np.array(v, float)
    return out


# ---------------------------------------------------------------- VTK objects and files
def _array(ns, values, name, kind='float'):
    a = np.ascontiguousarray(values, dtype={'float': np.float64, 'float32': np.float32, 'int': np.int32, 'uchar': np.uint8}[kind])
    arr = ns.numpy_to_vtk(a, deep=1)
    arr.SetName(name)
    return arr


def _fieldData(pd, ns, skipped=None):
    from yade.wrapper import Omega
    O = Omega()
    fd = pd.GetFieldData()
    fd.AddArray(_array(ns, [O.time], 'TimeValue'))
    fd.AddArray(_array(ns, [O.iter], 'iteration', 'int'))
    if skipped is not None:
        fd.AddArray(_array(ns, [skipped], 'skippedBodies', 'int'))


def bodiesPolyData(segments=DEFAULT_SEGMENTS, bodies=None):
    """The bodies' surfaces (:func:`sceneSurfaces`) as a ``vtkPolyData``."""
    core, dm, _, ns = _vtk()
    s = sceneSurfaces(segments, bodies)
    pd = dm.vtkPolyData()
    points = core.vtkPoints()
    points.SetData(_array(ns, s['points'], 'Points'))
    pd.SetPoints(points)
    cells = dm.vtkCellArray()
    T = s['triangles']
    cells.SetData(ns.numpy_to_vtkIdTypeArray(np.arange(0, 3 * len(T) + 1, 3, dtype=ns.ID_TYPE_CODE), deep=1),
                  ns.numpy_to_vtkIdTypeArray(np.ascontiguousarray(T.reshape(-1), dtype=ns.ID_TYPE_CODE), deep=1))
    pd.SetPolys(cells)
    pd.GetPointData().SetNormals(_array(ns, s['normals'], 'Normals', 'float32'))
    cd = pd.GetCellData()
    for name in ('id', 'contacts', 'neighbours', 'fixed', 'shape'):
        cd.AddArray(_array(ns, s[name], name, 'int'))
    cd.AddArray(_array(ns, s['velocity'], 'velocity'))
    cd.AddArray(_array(ns, s['angularVelocity'], 'angularVelocity'))
    cd.AddArray(_array(ns, np.clip(np.round(255 * s['color']), 0, 255), 'color', 'uchar'))
    _fieldData(pd, ns, s['skipped'])
    return pd


def contactsPolyData():
    """The feature contacts (:func:`sceneContacts`) as a ``vtkPolyData`` of vertices."""
    core, dm, _, ns = _vtk()
    c = sceneContacts()
    pd = dm.vtkPolyData()
    points = core.vtkPoints()
    points.SetData(_array(ns, c['points'], 'Points'))
    pd.SetPoints(points)
    n = len(c['points'])
    verts = dm.vtkCellArray()
    verts.SetData(ns.numpy_to_vtkIdTypeArray(np.arange(n + 1, dtype=ns.ID_TYPE_CODE), deep=1),
                  ns.numpy_to_vtkIdTypeArray(np.arange(n, dtype=ns.ID_TYPE_CODE), deep=1))
    pd.SetVerts(verts)
    d = pd.GetPointData()
    for name in ('normal', 'force', 'weight', 'depth'):
        d.AddArray(_array(ns, c[name], name))
    for name in ('component', 'id1', 'id2'):
        d.AddArray(_array(ns, c[name], name, 'int'))
    _fieldData(pd, ns)
    return pd


COMPRESSIONS = ('lz4', 'zlib', 'none')


def _write(pd, path, compression='lz4'):
    _, _, io, _ = _vtk()
    if compression not in COMPRESSIONS:
        raise ValueError('compression must be one of %s (got %r)' % (', '.join(COMPRESSIONS), compression))
    folder = os.path.dirname(os.path.abspath(path))
    os.makedirs(folder, exist_ok=True)
    w = io.vtkXMLPolyDataWriter()
    w.SetFileName(path)
    w.SetInputData(pd)
    w.SetDataModeToAppended()
    w.EncodeAppendedDataOff()
    # 10 000 cubes (3e6 triangles): lz4 0.3 s and 108 MB, zlib 6 s and 68 MB, none 1.4 s and 382 MB
    {'lz4': w.SetCompressorTypeToLZ4, 'zlib': w.SetCompressorTypeToZLib, 'none': w.SetCompressorTypeToNone}[compression]()
    if not w.Write():
        raise IOError('could not write %s' % path)
    return path


def writeBodies(path, segments=DEFAULT_SEGMENTS, bodies=None, compression='lz4'):
    """Write the bodies' surfaces to the ``.vtp`` file ``path``; returns ``path``.
    ``compression``: 'lz4' (fast; ParaView >= 5.5 reads it), 'zlib' (a third smaller, 20 times
    slower), 'none'."""
    return _write(bodiesPolyData(segments, bodies), path, compression)


def writeContacts(path, compression='lz4'):
    """Write the feature contacts to the ``.vtp`` file ``path``; returns ``path``."""
    return _write(contactsPolyData(), path, compression)


def readSeries(pvd):
    """The (time, file) entries of a ``.pvd`` file, files relative to it; [] when it is missing."""
    if not os.path.exists(pvd):
        return []
    root = ET.parse(pvd).getroot()
    return [(float(d.get('timestep')), d.get('file')) for d in root.iter('DataSet')]


def _writeSeries(pvd, entries):
    root = ET.Element('VTKFile', type='Collection', version='0.1', byte_order='LittleEndian')
    coll = ET.SubElement(root, 'Collection')
    for t, f in entries:
        ET.SubElement(coll, 'DataSet', timestep='%.17g' % t, group='', part='0', file=f)
    tmp = pvd + '.tmp'
    ET.indent(root)
    ET.ElementTree(root).write(tmp, xml_declaration=True, encoding='utf-8')
    os.replace(tmp, pvd)


def _append(pvd, t, path):
    entries = _SERIES.get(pvd)
    if entries is None:  # first step in this process: continue a loaded run's series, if any
        entries = [e for e in readSeries(pvd) if e[0] < t]
    entries = [e for e in entries if e[0] < t] + [(t, os.path.relpath(path, os.path.dirname(os.path.abspath(pvd))))]
    _SERIES[pvd] = entries
    _writeSeries(pvd, entries)


def record(fileName, segments=DEFAULT_SEGMENTS, contacts=True, compression='lz4'):
    """One output step of :func:`VTKRecorder` (its PyRunner calls this): write the bodies (and the
    contacts) of the current step and extend the ``.pvd`` series. Returns the files written."""
    from yade.wrapper import Omega
    O = Omega()
    written = []
    for what, on, write in (('bodies', True, lambda p: writeBodies(p, segments, compression=compression)), ('contacts', contacts,
                                                                                                            lambda p: writeContacts(p, compression))):
        if not on:
            continue
        path = '%s%s.%08d.vtp' % (fileName, what, O.iter)
        write(path)
        _append('%s%s.pvd' % (fileName, what), O.time, path)
        written.append(path)
    return written


def VTKRecorder(fileName='vtk/', iterPeriod=0, virtPeriod=0.0, realPeriod=0.0, segments=DEFAULT_SEGMENTS, contacts=True, compression='lz4', initRun=True,
                label='vtkRecorder'):
    """A ``PyRunner`` that writes the scene for ParaView every ``iterPeriod`` steps (or
    ``virtPeriod`` simulated / ``realPeriod`` wall seconds): ``<fileName>bodies.<iter>.vtp``,
    ``<fileName>contacts.<iter>.vtp`` and the series ``<fileName>bodies.pvd``,
    ``<fileName>contacts.pvd`` (see the module description for the fields). ``fileName`` is a
    prefix, as in YADE's VTKRecorder (``'out/run-'`` or a folder ``'out/vtk/'``).

    :param segments: arcs per full circle of the rounded surfaces (>= 3). The surface area is
        below the exact one by at most :math:`\\Delta^2/24` of the edges' cylinders plus
        :math:`\\Delta^2/4` of the vertices' spheres, :math:`\\Delta=2\\pi/` segments
        (:mod:`spheropoly.surface`): for a cube of edge 1 and radius 0.1, 0.31 % at the default 12.
    :param contacts: also write the contacts.
    :param compression: of the files: 'lz4' (default), 'zlib' or 'none' (see :func:`writeBodies`).
    :param initRun: also write at the first step the engine runs.

    Survives ``O.save`` / ``O.load`` (the command is a string calling :func:`record`)."""
    from yade.wrapper import PyRunner
    if not isinstance(fileName, str) or not fileName:
        raise ValueError('VTKRecorder: fileName must be a non-empty string prefix (got %r)' % (fileName, ))
    _segments(segments)
    if compression not in COMPRESSIONS:
        raise ValueError('VTKRecorder: compression must be one of %s (got %r)' % (', '.join(COMPRESSIONS), compression))
    periods = dict(iterPeriod=iterPeriod, virtPeriod=virtPeriod, realPeriod=realPeriod)
    for k, v in periods.items():
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) or v < 0:
            raise ValueError('VTKRecorder: %s must be a finite number >= 0 (got %r)' % (k, v))
    if iterPeriod != int(iterPeriod):
        raise ValueError('VTKRecorder: iterPeriod must be an integer (got %r)' % (iterPeriod, ))
    if not any(periods.values()):
        raise ValueError('VTKRecorder: give iterPeriod, virtPeriod or realPeriod > 0')
    command = ('from yade.spheropoly import vtkexport as _spheropolyVtk; _spheropolyVtk.record(%r, segments=%d, contacts=%r, compression=%r)' %
               (fileName, segments, bool(contacts), compression))
    return PyRunner(command=command, iterPeriod=int(iterPeriod), virtPeriod=float(virtPeriod), realPeriod=float(realPeriod), initRun=bool(initRun), label=label)


# ---------------------------------------------------------------- pictures
def _python():
    """The interpreter that runs rendering.py: YADE's own (it has the vtk module YADE uses)."""
    exe = sys.executable or ''
    if os.path.basename(exe).startswith('python') and os.access(exe, os.X_OK):
        return exe
    return '/usr/bin/python3'


def picture(path, contacts=False, segments=DEFAULT_SEGMENTS, bodies=None, color='body', view='iso', size=(800, 600), opacity=None, fixedOpacity=0.25, title='',
            zoom=1.0, fit='all', bounds=None, contactRadius=None):
    """Render the current scene to the PNG ``path`` (off-screen, under Xvfb when there is no
    display): the bodies' surfaces, and the feature contacts as red spheres with ``contacts``.
    The scene is exported with :func:`writeBodies` / :func:`writeContacts` into a temporary folder
    and drawn by :mod:`spheropoly.rendering` in a separate process (the options are its
    :func:`render`'s: ``color`` 'body', 'shape', 'id' or 'velocity'; ``view`` 'iso', 'front', 'side',
    'top', an axis such as '-y', or 3 numbers; ``size`` in pixels; ``opacity`` of the moving
    bodies; ``fixedOpacity`` of the fixed ones; ``title``; ``zoom``; ``fit`` 'all' or 'moving': what
    the camera frames; ``bounds``: a box (xmin, xmax, ymin, ymax, zmin, zmax) to frame instead;
    ``contactRadius``: of the contact spheres, default 0.6 % of the scene's diagonal).
    Returns ``path``."""
    import shutil
    import subprocess
    import tempfile
    from . import rendering as _picture
    if color not in _picture.COLORS:
        raise ValueError('picture: color must be one of %s (got %r)' % (', '.join(_picture.COLORS), color))
    if isinstance(view, str):
        if view not in _picture.VIEWS:
            raise ValueError('picture: view must be one of %s or 3 numbers (got %r)' % (', '.join(_picture.VIEWS), view))
        viewArg = view
    else:
        v = [float(x) for x in view]
        if len(v) != 3 or not any(v):
            raise ValueError('picture: view must be 3 numbers, not all 0 (got %r)' % (view, ))
        viewArg = ','.join('%.9g' % x for x in v)
    w, h = (int(size[0]), int(size[1]))
    tmp = tempfile.mkdtemp(prefix='spheropoly-picture-')
    try:
        args = [
            _python(),
            os.path.abspath(_picture.__file__),
            writeBodies(os.path.join(tmp, 'bodies.vtp'), segments, bodies), '-o', path, '--color', color, '--view=' + viewArg, '--size',
            '%dx%d' % (w, h), '--fixed-opacity',
            '%g' % fixedOpacity, '--zoom',
            '%g' % zoom
        ]
        if contacts:
            args += ['--contacts', writeContacts(os.path.join(tmp, 'contacts.vtp'))]
        if opacity is not None:
            args += ['--opacity', '%g' % opacity]
        if contactRadius is not None:
            if not (isinstance(contactRadius, (int, float)) and math.isfinite(contactRadius) and contactRadius > 0):
                raise ValueError('picture: contactRadius must be a finite number > 0 (got %r)' % (contactRadius, ))
            args += ['--contact-radius', '%.9g' % contactRadius]
        if fit not in _picture.FITS:
            raise ValueError('picture: fit must be one of %s (got %r)' % (', '.join(_picture.FITS), fit))
        args += ['--fit', fit]
        if bounds is not None:
            b = [float(x) for x in bounds]
            if len(b) != 6:
                raise ValueError('picture: bounds must be 6 numbers (got %r)' % (bounds, ))
            args += ['--bounds=' + ','.join('%.9g' % x for x in b)]
        if title:
            args += ['--title', title]
        out = subprocess.run(args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True)
        if out.returncode != 0:
            raise RuntimeError('picture: rendering %s failed (%s):\n%s' % (path, ' '.join(args), out.stdout))
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return path
