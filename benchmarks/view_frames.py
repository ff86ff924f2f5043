# encoding: utf-8
"""Time per frame of YADE's 3-D view: our rounded cubes and yermis (Gl1_SpheroPoly, one display list
per shared core; cube-fine: the cubes with the coarse list for small bodies off, lodPixels 0) against YADE's own spheres (Gl1_Sphere) and Polyhedra cubes (Gl1_Polyhedra), the
same counts, in one run, in one view. Needs YADE's GUI and a display (Xvfb here: Mesa's software
renderer, so the figures are a floor for a machine with a GPU):

    xvfb-run -a -s '-screen 0 1280x1024x24' build/bin/yade -j1 -x benchmarks/view_frames.py [--counts=1000,10000]
             [--kinds=cube,yermis,cube-fine,yade-sphere,polyhedra] [--frames=10] [--size=800x600] [--out=benchmarks/results]

Bodies stand on a cubic grid of spacing 2 (no engine runs: only drawing is timed), the camera sees
the whole grid (showEntireScene). After two frames of warm-up (which build our display lists), each
of --frames frames is one synchronous repaint of the view plus the event processing that shows it;
the median is reported. Writes view_frames.csv/json/png into --out.
"""
import argparse
import math
import os
import statistics
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(sys.argv[0])))
from benchlib import intList, options, write, pyplot, savefig
from yade import utils, spheropoly
from yade.wrapper import Omega, Gl1_SpheroPoly  # noqa: E402

O = Omega()
KINDS = ('cube', 'yermis', 'cube-fine', 'yade-sphere', 'polyhedra')


def args():
    ap = argparse.ArgumentParser()
    ap.add_argument('--counts', default='1000,10000')
    ap.add_argument('--kinds', default=','.join(KINDS))
    ap.add_argument('--frames', default='10')
    ap.add_argument('--size', default='800x600')
    ap.add_argument('--out', default=os.path.join('benchmarks', 'results'))
    a = options(ap)
    a.counts = intList(a.counts, '--counts')
    a.frames = intList(a.frames, '--frames')[0]
    a.kinds = [k.strip() for k in a.kinds.split(',') if k.strip()]
    bad = [k for k in a.kinds if k not in KINDS]
    if bad:
        raise ValueError('--kinds: unknown kind(s) %s (known: %s)' % (bad, ', '.join(KINDS)))
    try:
        a.size = tuple(int(s) for s in a.size.split('x'))
        assert len(a.size) == 2 and min(a.size) > 0
    except (ValueError, AssertionError):
        raise ValueError('--size must be WIDTHxHEIGHT (got %r)' % (a.size, ))
    return a


def body(kind, c):
    if kind in ('cube', 'cube-fine'):
        return spheropoly.cube(1.0, 0.1, center=c)
    if kind == 'yermis':
        return spheropoly.yermis(1.4, 0.12, center=c)
    if kind == 'yade-sphere':
        return utils.sphere(c, 0.6)
    return polyCube(c)


def polyCube(c):
    """A YADE Polyhedra cube of side 1.2 (the rounded cube's size) centred at c."""
    from yade import polyhedra_utils
    from yade.minieigenHP import Vector3
    from yade.wrapper import PolyhedraMat
    if not any(isinstance(m, PolyhedraMat) for m in O.materials):
        O.materials.append(PolyhedraMat())
    v = [Vector3(sx * 0.6, sy * 0.6, sz * 0.6) for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]
    b = polyhedra_utils.polyhedra(O.materials[-1], v=v)
    b.state.pos = Vector3(*c)
    return b


def grid(n):
    k = int(math.ceil(n**(1.0 / 3)))
    return [(2.0 * i, 2.0 * j, 2.0 * l) for i in range(k) for j in range(k) for l in range(k)][:n]


def frameTimes(frames):
    from PyQt5.QtWidgets import QApplication
    w = spheropoly.view.widget()
    if w is None:
        raise RuntimeError('view_frames: no 3-D view widget')
    for _ in range(2):
        w.repaint()
        QApplication.processEvents()
    out = []
    for _ in range(frames):
        t0 = time.perf_counter()
        w.repaint()
        QApplication.processEvents()
        out.append(time.perf_counter() - t0)
    return out


def main():
    a = args()
    ok, why = spheropoly.view.available()
    if not ok:
        raise SystemExit('view_frames: ' + why)
    rows = []
    v = None
    for n in a.counts:
        for kind in a.kinds:
            O.reset()
            Gl1_SpheroPoly.lodPixels = 0 if kind == 'cube-fine' else 4
            O.bodies.append([body(kind, c) for c in grid(n)])
            v = spheropoly.view.view(size=a.size, overlays=False)
            v.showEntireScene()
            ts = frameTimes(a.frames)
            r = dict(kind=kind, bodies=n, ms_per_frame=1e3 * statistics.median(ts), ms_min=1e3 * min(ts), ms_max=1e3 * max(ts))
            rows.append(r)
            print('view_frames: %-11s %6d bodies: %8.1f ms/frame (min %.1f, max %.1f)' % (kind, n, r['ms_per_frame'], r['ms_min'], r['ms_max']))
            sys.stdout.flush()
    for r in rows:
        ref = [q for q in rows if q['bodies'] == r['bodies'] and q['kind'] == 'yade-sphere']
        r['ratio_to_yade_sphere'] = r['ms_per_frame'] / ref[0]['ms_per_frame'] if ref else ''
    stem = write(a.out, 'view_frames', rows, ['kind', 'bodies', 'ms_per_frame', 'ms_min', 'ms_max', 'ratio_to_yade_sphere'], frames=a.frames,
                 size='%dx%d' % a.size, renderer=renderer())
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(6, 4))
    for kind in a.kinds:
        pts = [(r['bodies'], r['ms_per_frame']) for r in rows if r['kind'] == kind]
        ax.loglog([p[0] for p in pts], [p[1] for p in pts], 'o-', label=kind)
    ax.set_xlabel('bodies in view')
    ax.set_ylabel('ms per frame (median)')
    ax.set_title('YADE 3-D view, %s' % renderer(), fontsize=9)
    ax.grid(True, which='both', alpha=0.3)
    ax.legend()
    savefig(fig, stem)


def renderer():
    try:
        from OpenGL.GL import glGetString, GL_RENDERER
        return glGetString(GL_RENDERER).decode()
    except Exception:
        return 'display %s (PyOpenGL absent: renderer not read)' % os.environ.get('DISPLAY', '?')


main()
