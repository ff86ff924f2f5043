# encoding: utf-8
"""Spheropolytopes for YADE: polytopes dilated by a sphere, interacting through many feature
contacts at once (Galindo-Torres, Alonso-Marroquín et al., Phys. Rev. E 79, 060301, 2009).

The C++ classes (:yref:`SpheroPoly`, :yref:`Bo1_SpheroPoly_Aabb`, :yref:`SpheroPolyGeom`,
``Ig2_*_SpheroPoly_SpheroPolyGeom``, :yref:`SpheroPolyPhys`,
:yref:`Ip2_FrictMat_FrictMat_SpheroPolyPhys`,
:yref:`Law2_SpheroPolyGeom_SpheroPolyPhys_CundallStrack`) are a YADE plugin and live in
``yade`` like the built-in ones. This module adds what a script needs around them:

* body factories in the style of ``utils.sphere``: :func:`sphere`, :func:`rice`, :func:`tetra`,
  :func:`cube`, :func:`box`, :func:`yermis`, :func:`riceFromAspect`, :func:`yermisFromAspect`,
  :func:`polyline`, :func:`polygon`, :func:`polyhedron`, :func:`convexHull`; each computes the
  exact mass properties (:func:`massProperties`) and stores the vertices in the principal frame;
  each body gets its own shape, and bodies of one geometry share its core (:func:`clearShapeCache`
  empties the factories' cache of geometries);
* :func:`engines`, the engine list of a spheropolytope scene;
* :func:`timeStep`, a stable time step that counts simultaneous contacts, and
  :func:`checkTimeStep`, which warns when ``O.dt`` exceeds the stable estimate;
* :func:`load`, ``O.load`` that keeps the scene when the file does not load;
* :func:`VTKRecorder`, the engine that writes the bodies' surfaces and the contacts for ParaView
  (:mod:`spheropoly.vtkexport`), and :func:`picture`, a PNG of the scene (off-screen);
* :func:`snapshot`, a PNG from YADE's own 3-D view (:mod:`spheropoly.view`; needs the GUI and a
  display), where :yref:`Gl1_SpheroPoly` draws the bodies and :yref:`Gl1_SpheroPolyGeom` the
  contacts.

Example::

    from yade import spheropoly
    O.bodies.append(utils.wall(0, axis=2))
    O.bodies.append(spheropoly.cube(edge=1, radius=0.1, center=(0, 0, 2)))
    O.engines = spheropoly.engines(gravity=(0, 0, -9.81), kn=1e4)
    O.dt = spheropoly.timeStep()
    O.run(1000, True)
"""
from .shapes import (sphere, rice, tetra, cube, box, yermis, riceFromAspect, yermisFromAspect, polyline, polygon, polyhedron, convexHull, massProperties,
                     fromCore, aspectRatio, clearShapeCache, shapeCacheInfo, setShapeCacheLimit)
from .scene import engines, timeStep, checkTimeStep, TimeStepWarning, contactsOf, load, LoadError

__all__ = [
    'sphere', 'rice', 'tetra', 'cube', 'box', 'yermis', 'riceFromAspect', 'yermisFromAspect', 'polyline', 'polygon', 'polyhedron', 'convexHull',
    'massProperties', 'fromCore', 'aspectRatio', 'clearShapeCache', 'shapeCacheInfo', 'setShapeCacheLimit', 'engines', 'timeStep', 'checkTimeStep',
    'TimeStepWarning', 'contactsOf', 'load', 'LoadError'
]

# The paper's three experiments as scene builders (hopper, true triaxial test, rough block).
from . import experiments  # noqa: E402
from .experiments import Hopper, Triaxial, RoughBlock  # noqa: E402

__all__ += ['experiments', 'Hopper', 'Triaxial', 'RoughBlock', 'experimentsFromTree']


def experimentsFromTree(root):
    """The experiments package from the source tree at ``root`` (the repository: ``root/py/spheropoly``)
    when it has one, else the installed one: the project's scripts and tests use the tree's copy,
    which may be newer than the installed one. ``yade.spheropoly`` imported the installed
    experiments already, so they are dropped from ``sys.modules`` and imported again."""
    import importlib
    import os
    import sys
    src = os.path.abspath(os.path.join(root, 'py', 'spheropoly'))
    if os.path.isdir(os.path.join(src, 'experiments')) and src not in __path__:
        __path__.insert(0, src)
        for m in [m for m in sys.modules if m.startswith(__name__ + '.experiments')]:
            del sys.modules[m]
    return importlib.import_module(__name__ + '.experiments')


# ParaView export and pictures: the recorder engine, the one-off writers, PNG pictures.
from . import surface, vtkexport  # noqa: E402
from .vtkexport import VTKRecorder, picture  # noqa: E402

__all__ += ['surface', 'vtkexport', 'VTKRecorder', 'picture']

# YADE's 3-D view from a script (needs YADE's GUI and a display).
from . import view  # noqa: E402
from .view import snapshot, ViewError  # noqa: E402

__all__ += ['view', 'snapshot', 'ViewError']
