# encoding: utf-8
"""Poses of the narrow phase's body pairs along a YADE run, for benchmarks/kernel/bench_replay.cpp.

`dump(O, steps, path, meta)` runs `steps` steps of the loaded scene and writes, after each step,
the pose of every pair of SpheroPoly bodies whose interaction has a geometry (the pairs whose
narrow phase ran that step, so the ones the next step's Ig2 calls; a pair the collider adds during
the next step joins one step later). `meta` (a dict: the timed run's figures) goes to path + '.json'.

Binary format (little-endian), one file:
    b'SPPOSES1'
    int32 nShapes; per shape: int32 nv, ne, nf; float64 radius; float64 vertices[nv][3];
                   int32 edges[ne][2]; per face: int32 k, int32 loop[k]
    int32 nSteps;  per step: int32 n; per pair: int32 id1, id2, shape1, shape2;
                   float64 pos1[3], rot1[3][3], pos2[3], rot2[3][3]  (rotations row-major; pos2
                   with the periodic shift of the interaction: the image the Ig2 sees)
The rotation matrices are YADE's own (Quaternion.toRotationMatrix, the conversion the Ig2 uses),
so the kernel sees the Ig2's numbers.
"""
import json
import struct

from yade.minieigenHP import Vector3


def _shapeKey(s):
    return (s.radius, tuple(tuple(v) for v in s.vertices), tuple(tuple(e) for e in s.edges), tuple(tuple(f) for f in s.faces))


def dump(O, steps, path, meta):
    """Run `steps` steps of O and write the poses (format above); returns the number of pairs written."""
    shapes, index, ofBody = [], {}, {}
    for b in O.bodies:
        if b is None or type(b.shape).__name__ != 'SpheroPoly':
            continue
        k = _shapeKey(b.shape)
        if k not in index:
            index[k] = len(shapes)
            shapes.append(b.shape)
        ofBody[b.id] = index[k]
    with open(path, 'wb') as f:
        f.write(b'SPPOSES1')
        f.write(struct.pack('<i', len(shapes)))
        for s in shapes:
            f.write(struct.pack('<iiid', len(s.vertices), len(s.edges), len(s.faces), s.radius))
            for v in s.vertices:
                f.write(struct.pack('<3d', *v))
            for e in s.edges:
                f.write(struct.pack('<2i', *e))
            for loop in s.faces:
                f.write(struct.pack('<i%di' % len(loop), len(loop), *loop))
        f.write(struct.pack('<i', steps))
        total = 0
        for k in range(steps):
            if k and k % max(1, steps // 10) == 0:
                print('poses: %d of %d steps written' % (k, steps), flush=True)
            O.run(1, True)
            rows = []
            for i in O.interactions.all(False):
                if i.geom is None or i.id1 not in ofBody or i.id2 not in ofBody:
                    continue
                s1, s2 = O.bodies[i.id1].state, O.bodies[i.id2].state
                pos2 = s2.pos + (O.cell.hSize * Vector3(*[float(c) for c in i.cellDist]) if O.periodic else Vector3.Zero)
                R1, R2 = s1.ori.toRotationMatrix(), s2.ori.toRotationMatrix()
                rows.append(
                    struct.pack('<4i24d', i.id1, i.id2, ofBody[i.id1], ofBody[i.id2],
                                *(list(s1.pos) + [R1[r, c] for r in range(3) for c in range(3)] + list(pos2) + [R2[r, c] for r in range(3) for c in range(3)])))
            f.write(struct.pack('<i', len(rows)))
            f.write(b''.join(rows))
            total += len(rows)
    meta = dict(meta, shapes=len(shapes), pairs=total, steps=steps)
    with open(path + '.json', 'w') as f:
        json.dump(meta, f, indent=1)
    return total
