# encoding: utf-8
"""YADE's 3-D view from a script: :func:`snapshot` opens the view (or takes the open one), places
the camera, lets Qt draw, and saves the picture. The bodies are drawn by :yref:`Gl1_SpheroPoly`
and, with ``contacts=True``, the feature contacts by :yref:`Gl1_SpheroPolyGeom`.

It needs a YADE built with its GUI (``'QT5'`` in ``yade.config.features``; scripts/setup.sh builds
it so) started without ``-n`` on a display; on a machine without one, run YADE under Xvfb::

    xvfb-run -a -s '-screen 0 1280x1024x24' build/bin/yade -x script.py

In the interactive shell the view is F11 (or ``yade.qt.View()``) and the controller F12; nothing
here is needed there. For pictures without YADE's GUI (any YADE build, off-screen), see
:func:`yade.spheropoly.picture`.
"""
import os
import time


class ViewError(RuntimeError):
    """The 3-D view cannot be opened or did not draw."""


def available():
    """``(True, '')`` if YADE's 3-D view can open here, else ``(False, why)``."""
    import yade.config
    import yade.runtime
    if 'QT5' not in yade.config.features:
        return False, 'this YADE was built without its GUI (no QT5 in yade.config.features; scripts/setup.sh builds it with YADE_GUI=ON)'
    if not getattr(yade.runtime, 'hasDisplay', False):
        return False, 'YADE has no display: start it without -n, with DISPLAY set (or under xvfb-run)'
    return True, ''


def _pump(seconds):
    from PyQt5.QtWidgets import QApplication
    end = time.time() + seconds
    while time.time() < end:
        QApplication.processEvents()
        time.sleep(0.01)


def view(size=(640, 480), eye=None, lookAt=None, up=(0, 0, 1), overlays=True):
    """The 3-D view (opened if none is), ``size`` pixels, with the camera at ``eye`` looking at
    ``lookAt`` (both None: YADE's own placement, the whole scene in view). ``overlays=False``
    hides YADE's scale and time display (the view's ``scale`` and ``timeDisp``)."""
    if (eye is None) != (lookAt is None):
        raise ValueError('view: give both eye and lookAt, or neither (got eye=%r, lookAt=%r)' % (eye, lookAt))
    ok, why = available()
    if not ok:
        raise ViewError('the 3-D view cannot open: ' + why)
    from yade import qt
    from yade.minieigenHP import Vector3
    views = qt.views()
    v = views[0] if views else qt.View()
    v.screenSize = tuple(int(s) for s in size)
    v.scale = bool(overlays)
    v.timeDisp = 'rvi' if overlays else ''
    _pump(0.2)
    if eye is not None:
        v.upVector = Vector3(*up)
        v.eyePosition = Vector3(*eye)
        v.lookAt = Vector3(*lookAt)
    else:
        v.showEntireScene()
    return v


def widget():
    """The Qt widget of the open 3-D view (a QGLViewer), or None: for what YADE's view object
    does not wrap (repaints, QGLViewer's slots)."""
    from PyQt5.QtWidgets import QApplication
    return next((w for w in QApplication.allWidgets() if w.inherits('QGLViewer')), None)


def _setFormat(fmt):
    """QGLViewer writes snapshots as JPEG unless told otherwise (a slot YADE does not wrap)."""
    from PyQt5.QtCore import QMetaObject, Q_ARG, Qt
    w = widget()
    if w is not None:
        QMetaObject.invokeMethod(w, 'setSnapshotFormat', Qt.DirectConnection, Q_ARG('QString', fmt))


def snapshot(fileName, size=(640, 480), eye=None, lookAt=None, up=(0, 0, 1), contacts=False, wire=False, overlays=True, timeout=20.0):
    """Draw the scene in YADE's 3-D view and save it as ``fileName`` (PNG, or JPEG for .jpg);
    returns ``fileName``.

    :param size: the view's size in pixels.
    :param eye, lookAt, up, overlays: the camera and YADE's scale and time display (see :func:`view`).
    :param contacts: also draw the feature contacts (points, normals, forces;
        :yref:`Gl1_SpheroPolyGeom`).
    :param wire: draw every body's core as lines (:yref:`Gl1_SpheroPoly.wire`).
    :raises ViewError: no GUI or no display (named), or no picture within ``timeout`` seconds.
    """
    formats = {'.png': 'PNG', '.jpg': 'JPEG', '.jpeg': 'JPEG'}
    ext = os.path.splitext(fileName)[1].lower() if isinstance(fileName, str) else None
    if ext not in formats:
        raise ValueError('snapshot: fileName must be a path ending in .png, .jpg or .jpeg (got %r)' % (fileName, ))
    v = view(size=size, eye=eye, lookAt=lookAt, up=up, overlays=overlays)
    _setFormat(formats[ext])
    from yade import qt
    from yade.wrapper import Gl1_SpheroPoly
    r = qt.Renderer()
    r.intrGeom = bool(contacts)
    Gl1_SpheroPoly.wire = bool(wire)
    out = os.path.abspath(fileName)
    d = os.path.dirname(out)
    if d:
        os.makedirs(d, exist_ok=True)
    if os.path.exists(out):
        os.remove(out)
    _pump(0.3)  # a frame with the new camera and settings
    v.saveSnapshot(out)
    end = time.time() + timeout
    while time.time() < end:
        _pump(0.05)
        if os.path.exists(out) and os.path.getsize(out) > 0:
            _pump(0.1)  # the writer has closed the file
            return fileName
    raise ViewError('snapshot: the view drew no picture into %s within %g s' % (out, timeout))
