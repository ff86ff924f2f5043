"""Helpers shared by the Python tests (run inside YADE by tests/python/run.py)."""
import math
import os
import tempfile

from yade import *  # noqa: F401,F403  (O, classes)
from yade import utils
from yade.minieigenHP import Vector3, Quaternion, Matrix3
from yade import spheropoly

O = Omega()


def reset(dt=1e-4):
    O.reset()
    O.dt = dt


def tmpfile(suffix):
    fd, path = tempfile.mkstemp(suffix=suffix, prefix='spheropoly-test-')
    os.close(fd)
    return path


def plate(size=10.0, radius=0.05, z=0.0, material=-1):
    """A static square plate (one face) whose top surface is at height z + radius."""
    h = size / 2
    return spheropoly.polygon([(-h, -h, 0), (h, -h, 0), (h, h, 0), (-h, h, 0)], radius, center=(0, 0, z), fixed=True, material=material)


def faceDown(body):
    """Orientation putting the body's face whose normal is closest to -z exactly onto -z."""
    normals = body.shape.topology()['faceNormals']
    R = body.state.ori.toRotationMatrix()
    n = min(normals, key=lambda m: (R * m)[2])
    q = Quaternion()
    q.setFromTwoVectors(R * n, Vector3(0, 0, -1))
    return q * body.state.ori
