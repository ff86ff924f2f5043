# Pictures from YADE's 3-D view for tests/python/test_view.py, under a display (xvfb-run):
#   xvfb-run -a build/bin/yade -x tests/python/scenes/view_snapshots.py OUTDIR
# Writes OUTDIR/bodies.png (a red cube, a green yermis, a blue tetra, left to right, seen from -y),
# OUTDIR/wire.png (the same in wire mode), OUTDIR/coarse.png (the same with every body's coarse list), OUTDIR/moved.png (the tetra moved far out of view),
# OUTDIR/contacts.png and OUTDIR/nocontacts.png (a blue cube pressed into a grey plate, with and
# without the contacts drawn) and OUTDIR/info.json (display lists, triangles, contact count).
import json
import os
import sys

from yade import spheropoly
from yade.wrapper import Omega, FrictMat, Gl1_SpheroPoly
from yade.minieigenHP import Vector3, Quaternion

O = Omega()
out = sys.argv[1]
os.makedirs(out, exist_ok=True)
info = {}
Gl1_SpheroPoly.lodPixels = 0  # the fine lists only, until coarse.png
camera = dict(size=(480, 320), eye=(0, -9, 0), lookAt=(0, 0, 0), overlays=False)

O.bodies.append([
    spheropoly.cube(1.0, 0.1, center=(-1.8, 0, 0), color=(1, 0, 0)),
    spheropoly.yermis(1.4, 0.12, center=(0, 0, 0), color=(0, 1, 0), orientation=Quaternion(Vector3(0, 0, 1), 0.5)),
    spheropoly.tetra(1.4, 0.1, center=(1.8, 0, 0), color=(0, 0, 1)),
    # a second cube of the same geometry, behind the first (shares its core and display list)
    spheropoly.cube(1.0, 0.1, center=(-1.8, 3, 0), color=(1, 0, 0)),
])
spheropoly.snapshot(os.path.join(out, 'bodies.png'), **camera)
info['lists'] = Gl1_SpheroPoly.lists
info['triangles'] = Gl1_SpheroPoly.triangles
spheropoly.snapshot(os.path.join(out, 'wire.png'), wire=True, **camera)
Gl1_SpheroPoly.lodPixels = 1e9  # every body takes the coarse list
spheropoly.snapshot(os.path.join(out, 'coarse.png'), **camera)
info['listsWithCoarse'] = Gl1_SpheroPoly.lists
Gl1_SpheroPoly.lodPixels = 4  # the default
O.bodies[2].state.pos = Vector3(100, 0, 0)
spheropoly.snapshot(os.path.join(out, 'moved.png'), **camera)

O.reset()
O.materials.append(FrictMat(density=1.0, frictionAngle=0.5))
O.bodies.append(spheropoly.polygon([(-2, -2, 0), (2, -2, 0), (2, 2, 0), (-2, 2, 0)], 0.05, fixed=True, color=(0.5, 0.5, 0.5)))
O.bodies.append(spheropoly.cube(1.0, 0.1, center=(0, 0, 0.64), color=(0, 0, 1), orientation=Quaternion(Vector3(1, 1, 0).normalized(), 0.02)))
O.engines = spheropoly.engines(gravity=(0, 0, -10), kn=1e4)
O.dt = 1e-5
O.step()
info['contacts'] = sum(i.geom.nContacts for i in O.interactions if i.isReal)
cam = dict(size=(480, 320), eye=(0.3, -4, 2.2), lookAt=(0, 0, 0.3), overlays=False)
spheropoly.snapshot(os.path.join(out, 'contacts.png'), contacts=True, **cam)
spheropoly.snapshot(os.path.join(out, 'nocontacts.png'), contacts=False, **cam)
with open(os.path.join(out, 'info.json'), 'w') as f:
    json.dump(info, f)
print('view_snapshots: wrote', out)
