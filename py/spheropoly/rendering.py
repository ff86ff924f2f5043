# encoding: utf-8
"""Pictures of exported scenes: render the ``.vtp`` files of :mod:`spheropoly.vtkexport` (or the last
step of a ``.pvd`` series) to PNG, off-screen with VTK. Needs only ``vtk`` (no YADE), so that YADE
runs it as a separate process::

    python3 rendering.py bodies.vtp -o scene.png [--contacts contacts.vtp] [--color body|shape|velocity]
                         [--view iso|front|side|top|x|-x|y|-y|z|-z] [--size 800x600] [--title TEXT]

Without a display (no ``DISPLAY``) it runs itself again under ``xvfb-run -a`` (Debian: xvfb,
xauth). Bodies are coloured by their YADE colour (``--color body``, the default), by geometry
(``shape``: one colour per geometry), by body id (``id``: neighbours differ), or by speed (``velocity``, with a colour bar); fixed bodies
(walls, plates, the hopper) keep their own colour and are drawn translucent (``--fixed-opacity``)
so that the grains inside show; contacts are small red spheres (then the grains are translucent too, ``--opacity``).
"""
import argparse
import math
import os
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

VIEWS = {
    'iso': (1.0, -1.6, 0.9),
    'front': (0.0, -1.0, 0.0),
    'side': (1.0, 0.0, 0.0),
    'top': (0.0, 0.0, 1.0),
    'x': (1.0, 0.0, 0.0),
    '-x': (-1.0, 0.0, 0.0),
    'y': (0.0, 1.0, 0.0),
    '-y': (0.0, -1.0, 0.0),
    'z': (0.0, 0.0, 1.0),
    '-z': (0.0, 0.0, -1.0)
}
COLORS = ('body', 'shape', 'id', 'velocity')
# distinct colours for --color shape (Paul Tol's bright scheme)
PALETTE = [(0.27, 0.47, 0.67), (0.93, 0.40, 0.47), (0.13, 0.53, 0.20), (0.80, 0.73, 0.27), (0.40, 0.80, 0.93), (0.67, 0.20, 0.47), (0.73, 0.73, 0.73)]


def lastStep(pvd):
    """The file of the last step of a ``.pvd`` series (absolute path)."""
    entries = [(float(d.get('timestep')), d.get('file')) for d in ET.parse(pvd).getroot().iter('DataSet')]
    if not entries:
        raise ValueError('%s lists no data set' % pvd)
    return os.path.join(os.path.dirname(os.path.abspath(pvd)), max(entries)[1])


def _read(path):
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
    if path.endswith('.pvd'):
        path = lastStep(path)
    if not os.path.exists(path):
        raise ValueError('no such file: %s' % path)
    r = vtkXMLPolyDataReader()
    r.SetFileName(path)
    r.Update()
    pd = r.GetOutput()
    if pd.GetNumberOfPoints() == 0 and pd.GetNumberOfCells() == 0:
        raise ValueError('%s holds no polygonal data' % path)
    return pd


def _split(pd, fixed):
    """The cells with field ``fixed`` == fixed (0 or 1), as polydata."""
    from vtkmodules.vtkFiltersCore import vtkThreshold
    from vtkmodules.vtkFiltersGeometry import vtkGeometryFilter
    if pd.GetCellData().GetArray('fixed') is None:
        return pd if not fixed else None
    t = vtkThreshold()
    t.SetInputData(pd)
    t.SetInputArrayToProcess(0, 0, 0, 1, 'fixed')  # 1 = cell data
    t.SetLowerThreshold(fixed - 0.5)
    t.SetUpperThreshold(fixed + 0.5)
    t.SetThresholdFunction(vtkThreshold.THRESHOLD_BETWEEN)
    g = vtkGeometryFilter()
    g.SetInputConnection(t.GetOutputPort())
    g.Update()
    out = g.GetOutput()
    return out if out.GetNumberOfCells() else None


def _speed(pd):
    import numpy as np
    from vtkmodules.util import numpy_support as ns
    v = ns.vtk_to_numpy(pd.GetCellData().GetArray('velocity'))
    a = ns.numpy_to_vtk(np.linalg.norm(v.reshape(-1, 3), axis=1), deep=1)
    a.SetName('speed')
    pd.GetCellData().AddArray(a)
    return a.GetRange()


def _idColors(pd):
    """A colour per body from its id: golden-ratio steps in hue, so that neighbours differ."""
    import colorsys
    import numpy as np
    from vtkmodules.util import numpy_support as ns
    ids = ns.vtk_to_numpy(pd.GetCellData().GetArray('id'))
    table = {}
    for i in np.unique(ids):
        h = (0.13 + 0.618034 * int(i)) % 1.0
        table[int(i)] = [int(255 * c) for c in colorsys.hsv_to_rgb(h, 0.6, 0.92)]
    rgb = np.array([table[int(i)] for i in ids], np.uint8).reshape(-1, 3)
    a = ns.numpy_to_vtk(rgb, deep=1)
    a.SetName('idColor')
    pd.GetCellData().AddArray(a)


def _bodyActor(pd, color, opacity, speedRange=None):
    from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper
    from vtkmodules.vtkCommonCore import vtkLookupTable
    m = vtkPolyDataMapper()
    m.SetInputData(pd)
    if color in ('body', 'id') and pd.GetCellData().GetArray('color' if color == 'body' else 'id') is not None:
        if color == 'id':
            _idColors(pd)
        m.SetScalarModeToUseCellFieldData()
        m.SelectColorArray('color' if color == 'body' else 'idColor')
        m.SetColorModeToDirectScalars()
        m.ScalarVisibilityOn()
    elif color == 'shape' and pd.GetCellData().GetArray('shape') is not None:
        lut = vtkLookupTable()
        lut.SetNumberOfTableValues(len(PALETTE))
        for k, c in enumerate(PALETTE):
            lut.SetTableValue(k, c[0], c[1], c[2], 1.0)
        lut.SetTableRange(0, len(PALETTE) - 1)
        lut.Build()
        m.SetLookupTable(lut)
        m.SetScalarModeToUseCellFieldData()
        m.SelectColorArray('shape')
        m.SetScalarRange(0, len(PALETTE) - 1)
        m.ScalarVisibilityOn()
    elif color == 'velocity' and speedRange is not None:
        lut = vtkLookupTable()
        lut.SetHueRange(0.667, 0.0)
        lut.Build()
        m.SetLookupTable(lut)
        m.SetScalarModeToUseCellFieldData()
        m.SelectColorArray('speed')
        m.SetScalarRange(speedRange[0], max(speedRange[1], speedRange[0] + 1e-12))
        m.ScalarVisibilityOn()
    else:
        m.ScalarVisibilityOff()
    a = vtkActor()
    a.SetMapper(m)
    p = a.GetProperty()
    p.SetOpacity(opacity)
    p.SetAmbient(0.15)
    p.SetDiffuse(0.85)
    p.SetInterpolationToPhong()
    p.SetSpecular(0.25)
    p.SetSpecularPower(30)
    p.SetColor(0.75, 0.75, 0.75)
    return a, m


def _fit(cam, bounds, direction, aspect, zoom):
    """A parallel projection along ``direction`` that fits the box ``bounds`` with a 4 % margin."""
    n = math.sqrt(sum(x * x for x in direction))
    d = [x / n for x in direction]
    up = (0.0, 1.0, 0.0) if abs(d[2]) > 0.99 else (0.0, 0.0, 1.0)
    # right = up x d, true up = d x right
    right = (up[1] * d[2] - up[2] * d[1], up[2] * d[0] - up[0] * d[2], up[0] * d[1] - up[1] * d[0])
    rn = math.sqrt(sum(x * x for x in right))
    right = [x / rn for x in right]
    up = (d[1] * right[2] - d[2] * right[1], d[2] * right[0] - d[0] * right[2], d[0] * right[1] - d[1] * right[0])
    corners = [(bounds[i], bounds[2 + j], bounds[4 + k]) for i in (0, 1) for j in (0, 1) for k in (0, 1)]
    us = [sum(c[q] * right[q] for q in range(3)) for c in corners]
    vs = [sum(c[q] * up[q] for q in range(3)) for c in corners]
    ws = [sum(c[q] * d[q] for q in range(3)) for c in corners]
    mu, mv, mw = (min(us) + max(us)) / 2, (min(vs) + max(vs)) / 2, (min(ws) + max(ws)) / 2
    focal = [mu * right[q] + mv * up[q] + mw * d[q] for q in range(3)]
    depth = max(ws) - min(ws) + max(us) - min(us) + max(vs) - min(vs) + 1e-9
    cam.ParallelProjectionOn()
    cam.SetFocalPoint(*focal)
    cam.SetPosition(*[focal[q] + 2 * depth * d[q] for q in range(3)])
    cam.SetViewUp(*up)
    half = max((max(vs) - min(vs)) / 2, (max(us) - min(us)) / 2 / aspect)
    cam.SetParallelScale(1.04 * max(half, 1e-9) / float(zoom))


FITS = ('all', 'moving')


def render(bodies, out, contacts=None, size=(800, 600), color='body', view='iso', opacity=None, fixedOpacity=0.25, title='', zoom=1.0, contactRadius=None,
           background=(1.0, 1.0, 1.0), fit='all', bounds=None):
    """Render the bodies file ``bodies`` (``.vtp`` or ``.pvd``: its last step), and the contacts file
    ``contacts`` if given, to the PNG ``out``. Returns ``out``.

    :param color: 'body' (the bodies' own colours), 'shape' (one colour per geometry), 'id'
        (a colour per body, neighbours differ) or 'velocity' (speed, with a colour bar).
    :param view: a direction from the scene to the camera: one of VIEWS, or a sequence of 3 numbers.
    :param opacity: of the moving bodies (default 1, or 0.35 when contacts are drawn).
    :param fixedOpacity: of the fixed bodies (field ``fixed`` = 1).
    :param contactRadius: of the contact spheres (default 0.6 % of the scene's diagonal).
    :param fit: the camera frames 'all' bodies, or the 'moving' ones (not the walls; all when none
        moves).
    :param bounds: the box (xmin, xmax, ymin, ymax, zmin, zmax) to frame instead.
    """
    from vtkmodules.vtkRenderingCore import (vtkRenderer, vtkRenderWindow, vtkWindowToImageFilter, vtkActor, vtkPolyDataMapper, vtkTextActor)
    from vtkmodules.vtkIOImage import vtkPNGWriter
    from vtkmodules.vtkFiltersSources import vtkSphereSource
    from vtkmodules.vtkFiltersCore import vtkGlyph3D
    import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (the render window's factory)
    import vtkmodules.vtkRenderingFreeType  # noqa: F401 (text)
    if color not in COLORS:
        raise ValueError('color must be one of %s (got %r)' % (', '.join(COLORS), color))
    if isinstance(view, str):
        if view not in VIEWS:
            raise ValueError('view must be one of %s or 3 numbers (got %r)' % (', '.join(VIEWS), view))
        direction = VIEWS[view]
    else:
        direction = tuple(float(x) for x in view)
        if len(direction) != 3 or not any(direction):
            raise ValueError('view must be 3 numbers, not all 0 (got %r)' % (view, ))
    w, h = int(size[0]), int(size[1])
    if w < 16 or h < 16:
        raise ValueError('size must be at least 16 x 16 pixels (got %r)' % (size, ))
    pd = _read(bodies)
    speedRange = _speed(pd) if color == 'velocity' and pd.GetCellData().GetArray('velocity') is not None else None
    cpd = _read(contacts) if contacts else None
    if opacity is None:
        opacity = 0.35 if cpd is not None and cpd.GetNumberOfPoints() else 1.0
    ren = vtkRenderer()
    ren.SetBackground(*background)
    from vtkmodules.vtkRenderingCore import vtkLightKit
    vtkLightKit().AddLightsToRenderer(ren)  # key, fill and back lights: shapes read on any side
    moving, fixed = _split(pd, 0), _split(pd, 1)
    mapperForBar = None
    for part, op in ((moving, opacity), (fixed, fixedOpacity)):
        if part is None or part.GetNumberOfCells() == 0 or op <= 0:
            continue
        # fixed bodies (walls, plates) keep their own colour: the shape and speed colours are the grains'
        actor, mapper = _bodyActor(part, color if part is moving else 'body', op, speedRange)
        ren.AddActor(actor)
        if part is moving:
            mapperForBar = mapper
    if fit not in FITS:
        raise ValueError('fit must be one of %s (got %r)' % (', '.join(FITS), fit))
    if bounds is not None:
        bounds = tuple(float(x) for x in bounds)
        if len(bounds) != 6 or not all(math.isfinite(x) for x in bounds) or any(bounds[2 * k] > bounds[2 * k + 1] for k in range(3)):
            raise ValueError('bounds must be 6 finite numbers xmin, xmax, ymin, ymax, zmin, zmax (got %r)' % (bounds, ))
    elif fit == 'moving' and moving is not None and moving.GetNumberOfCells():
        bounds = moving.GetBounds()
    else:
        bounds = pd.GetBounds()
    diag = math.sqrt(sum((bounds[2 * k + 1] - bounds[2 * k])**2 for k in range(3))) or 1.0
    if cpd is not None and cpd.GetNumberOfPoints():
        s = vtkSphereSource()
        s.SetRadius(contactRadius if contactRadius else 0.006 * diag)
        s.SetThetaResolution(12)
        s.SetPhiResolution(8)
        g = vtkGlyph3D()
        g.SetInputData(cpd)
        g.SetSourceConnection(s.GetOutputPort())
        g.ScalingOff()
        g.OrientOff()
        cm = vtkPolyDataMapper()
        cm.SetInputConnection(g.GetOutputPort())
        cm.ScalarVisibilityOff()
        ca = vtkActor()
        ca.SetMapper(cm)
        ca.GetProperty().SetColor(0.85, 0.1, 0.1)
        ren.AddActor(ca)
    if color == 'velocity' and mapperForBar is not None:
        from vtkmodules.vtkRenderingAnnotation import vtkScalarBarActor
        bar = vtkScalarBarActor()
        bar.SetLookupTable(mapperForBar.GetLookupTable())
        bar.SetTitle('speed')
        bar.SetNumberOfLabels(4)
        bar.SetWidth(0.08)
        bar.SetHeight(0.5)
        bar.GetTitleTextProperty().SetColor(0, 0, 0)
        bar.GetLabelTextProperty().SetColor(0, 0, 0)
        ren.AddActor2D(bar)
    text = title
    fd = pd.GetFieldData().GetArray('TimeValue')
    if fd is not None:
        text = (text + '\n' if text else '') + 't = %.4g s' % fd.GetValue(0)
    if text:
        t = vtkTextActor()
        t.SetInput(text)
        tp = t.GetTextProperty()
        tp.SetFontSize(max(13, h // 28))
        tp.SetColor(0.1, 0.1, 0.1)
        tp.SetVerticalJustificationToTop()
        t.GetPositionCoordinate().SetCoordinateSystemToNormalizedViewport()
        t.SetPosition(0.012, 0.985)
        ren.AddActor2D(t)
    _fit(ren.GetActiveCamera(), bounds, direction, w / float(h), zoom)
    ren.ResetCameraClippingRange()
    win = vtkRenderWindow()
    win.SetOffScreenRendering(1)
    win.SetSize(w, h)
    win.SetMultiSamples(0)
    win.SetAlphaBitPlanes(1)
    ren.UseFXAAOn()
    ren.SetUseDepthPeeling(1)  # translucent plates and grains drawn in depth order
    ren.SetMaximumNumberOfPeels(6)
    ren.SetOcclusionRatio(0.05)
    win.AddRenderer(ren)
    win.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(win)
    grab.ReadFrontBufferOff()
    grab.Update()
    folder = os.path.dirname(os.path.abspath(out))
    os.makedirs(folder, exist_ok=True)
    wr = vtkPNGWriter()
    wr.SetFileName(out)
    wr.SetInputConnection(grab.GetOutputPort())
    wr.Write()
    win.Finalize()
    return out


def montage(paths, out):
    """Put the PNG pictures ``paths`` (of one height) side by side into the PNG ``out``."""
    from vtkmodules.vtkIOImage import vtkPNGReader, vtkPNGWriter
    from vtkmodules.vtkFiltersCore import vtkImageAppend
    if not paths:
        raise ValueError('montage: no pictures')
    app = vtkImageAppend()
    app.SetAppendAxis(0)
    heights = set()
    for p in paths:
        r = vtkPNGReader()
        r.SetFileName(p)
        r.Update()
        heights.add(r.GetOutput().GetDimensions()[1])
        app.AddInputData(r.GetOutput())
    if len(heights) != 1:
        raise ValueError('montage: the pictures have different heights %s' % sorted(heights))
    w = vtkPNGWriter()
    w.SetFileName(out)
    w.SetInputConnection(app.GetOutputPort())
    w.Write()
    return out


def _size(text):
    try:
        w, h = (int(x) for x in text.lower().split('x'))
    except ValueError:
        raise argparse.ArgumentTypeError('size must be WIDTHxHEIGHT, e.g. 800x600 (got %r)' % text)
    return w, h


def _bounds(text):
    try:
        b = tuple(float(x) for x in text.split(','))
    except ValueError:
        b = ()
    if len(b) != 6:
        raise argparse.ArgumentTypeError('bounds must be 6 numbers xmin,xmax,ymin,ymax,zmin,zmax (got %r)' % text)
    return b


def _view(text):
    if text in VIEWS:
        return text
    try:
        v = tuple(float(x) for x in text.split(','))
    except ValueError:
        v = ()
    if len(v) != 3:
        raise argparse.ArgumentTypeError('view must be one of %s or x,y,z (got %r)' % (', '.join(VIEWS), text))
    return v


def parser():
    ap = argparse.ArgumentParser(description=__doc__.strip().splitlines()[0], formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('bodies', help='bodies .vtp (spheropoly.vtkexport) or .pvd series (its last step)')
    ap.add_argument('-o', '--out', required=True, help='PNG to write')
    ap.add_argument('--contacts', help='contacts .vtp or .pvd to draw as red spheres')
    ap.add_argument('--color', choices=COLORS, default='body', help='body colours, one colour per shape or per body id, or speed (default body)')
    ap.add_argument('--view', type=_view, default='iso', help='camera direction: %s or x,y,z (default iso)' % ', '.join(VIEWS))
    ap.add_argument('--size', type=_size, default=(800, 600), help='WIDTHxHEIGHT in pixels (default 800x600)')
    ap.add_argument('--opacity', type=float, default=None, help='of the moving bodies (default 1, 0.35 with contacts)')
    ap.add_argument('--fixed-opacity', type=float, default=0.25, help='of the fixed bodies (default 0.25)')
    ap.add_argument('--zoom', type=float, default=1.0, help='camera zoom after fitting the scene (default 1)')
    ap.add_argument('--contact-radius', type=float, default=None, help='radius of the contact spheres (default 0.6 %% of the scene diagonal)')
    ap.add_argument('--fit', choices=FITS, default='all', help='frame all bodies or the moving ones (default all)')
    ap.add_argument('--bounds', type=_bounds, default=None, help='frame this box instead: xmin,xmax,ymin,ymax,zmin,zmax')
    ap.add_argument('--title', default='', help='a line of text in the corner')
    return ap


def underDisplay(argv, script):
    """Run ``script`` with ``argv`` again under ``xvfb-run -a`` when there is no display; returns
    its exit code, or None when a display exists (or we run under Xvfb already)."""
    if os.environ.get('DISPLAY') or os.environ.get('SPHEROPOLY_UNDER_XVFB'):
        return None
    xvfb = shutil.which('xvfb-run')
    if xvfb is None:
        sys.stderr.write('rendering: no DISPLAY and no xvfb-run (apt-get install xvfb xauth); trying off-screen anyway\n')
        return None
    env = dict(os.environ, SPHEROPOLY_UNDER_XVFB='1')
    return subprocess.call([xvfb, '-a', '-s', '-screen 0 1920x1200x24', sys.executable, script] + list(argv), env=env)


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    a = parser().parse_args(argv)
    rc = underDisplay(argv, os.path.abspath(__file__))
    if rc is not None:
        return rc
    try:
        render(a.bodies, a.out, contacts=a.contacts, size=a.size, color=a.color, view=a.view, opacity=a.opacity, fixedOpacity=a.fixed_opacity, title=a.title,
               zoom=a.zoom, fit=a.fit, bounds=a.bounds, contactRadius=a.contact_radius)
    except ValueError as e:
        sys.stderr.write('rendering: %s\n' % e)
        return 2
    print('rendering: %s' % a.out)
    return 0


if __name__ == '__main__':
    sys.exit(main())
