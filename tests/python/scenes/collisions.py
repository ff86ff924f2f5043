# Elastic, frictionless collisions of a rounded tetrahedron (edge 1, R 0.1) with a rounded cube
# (edge 0.6, R 0.1) at three orientations (k = 0, 1, 2), no gravity, kn = 1e3, no damping: the
# bodies meet and separate again within 2 time units. Used by tests/python/test_contacts.py
# (TestConservation) and benchmarks/handover_blend.py.
from yade import spheropoly
from yade.wrapper import Omega, FrictMat
from yade.minieigenHP import Vector3, Quaternion

O = Omega()


def tetraCube(k, dt):
    """Build collision k in a fresh scene at time step dt; returns the two bodies."""
    O.reset()
    O.dt = dt
    O.materials.append(FrictMat(density=1.0, frictionAngle=0))
    a = spheropoly.tetra(edge=1.0, radius=0.1, center=(0, 0, 0))
    b = spheropoly.cube(edge=0.6, radius=0.1, center=(1.2, 0.15 * k - 0.2, 0.1 * k))
    a.state.ori = Quaternion(Vector3(1, k, 2).normalized(), 0.4 + k)
    b.state.ori = Quaternion(Vector3(k, 1, -1).normalized(), 1.3 * k)
    O.bodies.append([a, b])
    a.state.vel, b.state.vel = Vector3(0.5, 0, 0), Vector3(-0.5, 0.05, 0)
    a.state.angVel = Vector3(0.3, -0.2, 0.1)
    O.engines = spheropoly.engines(gravity=(0, 0, 0), kn=1e3, verletDist=0.02)
    return a, b
