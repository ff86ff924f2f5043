# encoding: utf-8
"""The paper's three experiments as scene builders (Galindo-Torres et al., Phys. Rev. E 79,
060301, 2009):

* :mod:`.hopper` (Figs. 2-3): :class:`~.hopper.Hopper`, :func:`~.hopper.run`,
  :func:`~.hopper.criticalAspect` -- frictionless rice, tetra and yermis discharged from a hopper
  made of spheropolytope plates;
* :mod:`.triaxial` (Fig. 4): :class:`~.triaxial.Triaxial`, :func:`~.triaxial.run` -- a true
  triaxial test of yermis between six servo-controlled walls, compression and extension;
* :mod:`.roughblock` (Fig. 5): :class:`~.roughblock.RoughBlock`, :func:`~.roughblock.run`,
  :func:`~.roughblock.roughSurface` -- a rough block pulled by a spring over a rough base;
* :mod:`.common`: parameters, output folders, progress, CSV, figures.

Each class takes keyword parameters only (unknown ones are a TypeError, bad values a ValueError
naming the parameter), builds the scene in ``O`` with ``build()``, runs its phases, and gives its
key numbers (``results()`` / ``analysis()``) and files (``write(folder)``). The scripts
scripts/hopper.py, scripts/triaxial.py and scripts/roughblock.py run them from the command line
or a yade-batch table; doc/experiments/ describes each.
"""
from . import common, hopper, triaxial, roughblock
from .hopper import Hopper
from .triaxial import Triaxial
from .roughblock import RoughBlock, roughSurface

__all__ = ['common', 'hopper', 'triaxial', 'roughblock', 'Hopper', 'Triaxial', 'RoughBlock', 'roughSurface']
