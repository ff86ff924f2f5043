"""ParaView export (spheropoly.vtkexport): the files read back with VTK give the body count, a
cube's surface area within the tessellation's stated error, the contacts of O.interactions, the
per-body fields; the recorder's .pvd series survives O.save / O.load; a picture is drawn.

Skipped (with the reason) only when the vtk Python module is missing: scripts/install-deps.sh
installs it (python3-vtk9)."""
import math
import os
import shutil
import tempfile
import unittest

from common import O, reset, spheropoly, utils, Vector3, Quaternion
from yade.wrapper import FrictMat

try:
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
    from vtkmodules.util import numpy_support
    import numpy as np
    VTK = None
except ImportError as e:
    VTK = 'the vtk Python module is missing (apt-get install python3-vtk9): %s' % e


def read(path):
    r = vtkXMLPolyDataReader()
    r.SetFileName(path)
    r.Update()
    return r.GetOutput()


def cellArray(pd, name):
    return numpy_support.vtk_to_numpy(pd.GetCellData().GetArray(name))


def pointArray(pd, name):
    return numpy_support.vtk_to_numpy(pd.GetPointData().GetArray(name))


def triangles(pd):
    P = numpy_support.vtk_to_numpy(pd.GetPoints().GetData())
    T = numpy_support.vtk_to_numpy(pd.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    return P, T


def pile():
    """A cube, a tetra, a rice, a yermis and a sphere dropped on a plate, moving and touching."""
    reset()
    O.materials.append(FrictMat(density=1.0, frictionAngle=0.3))
    O.bodies.append(spheropoly.polygon([(-3, -3, 0), (3, -3, 0), (3, 3, 0), (-3, 3, 0)], 0.05, fixed=True, color=(.6, .6, .6)))
    O.bodies.append([
        spheropoly.cube(edge=0.8, radius=0.1, center=(0, 1.4, 0.52)),
        spheropoly.tetra(edge=1.0, radius=0.1, center=(0, 0, 0.75)),
        spheropoly.rice(length=1.0, radius=0.15, center=(-1.5, 0, 0.22)),
        spheropoly.yermis(length=1.2, radius=0.12, center=(1.5, 0, 0.8)),
        spheropoly.sphere(0.3, center=(0, -1.4, 0.36)),
    ])
    O.engines = spheropoly.engines(gravity=(0, 0, -9.81), kn=1e5, en=0.3)
    O.dt = spheropoly.timeStep(safety=0.1)


@unittest.skipIf(VTK is not None, VTK)
class TestExport(unittest.TestCase):

    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix='spheropoly-vtk-')

    def tearDown(self):
        shutil.rmtree(self.dir, ignore_errors=True)

    def test_cube_area_within_stated_error(self):
        reset()
        a, R = 1.0, 0.1
        q = Quaternion(Vector3(1, 2, 3).normalized(), 0.7)
        b = spheropoly.cube(edge=a, radius=R, center=(0.3, -0.2, 1.1), orientation=q)
        O.bodies.append(b)
        exact = 6 * a * a + 6 * math.pi * a * R + 4 * math.pi * R * R
        for segments in (8, 12, 32):
            pd = read(spheropoly.vtkexport.writeBodies(os.path.join(self.dir, 'b%d.vtp' % segments), segments=segments))
            P, T = triangles(pd)
            area = spheropoly.surface.meshArea(P, T)
            V = [tuple(v) for v in b.shape.vertices]
            bound = spheropoly.surface.areaErrorBound(V, [tuple(e) for e in b.shape.edges], b.shape.faces, R, segments)
            self.assertGreaterEqual(exact - area, -1e-9, 'the mesh is inscribed')
            self.assertLessEqual(exact - area, bound, 'segments %d: area %.6g, exact %.6g' % (segments, area, exact))
            # every point at distance R from the cube, in the body frame (checks the rotation)
            local = np.array([tuple(b.state.ori.conjugate() * (Vector3(*p) - b.state.pos)) for p in P[::7]])
            d = np.linalg.norm(np.maximum(np.abs(local) - a / 2, 0), axis=1)
            np.testing.assert_allclose(d, R, atol=1e-9)
            self.assertEqual(set(cellArray(pd, 'id')), {b.id})

    def test_bodies_contacts_fields(self):
        pile()
        O.run(300, True)
        real = [i for i in O.interactions if i.isReal]
        self.assertTrue(real, 'the pile touches')
        bodies = read(spheropoly.vtkexport.writeBodies(os.path.join(self.dir, 'bodies.vtp')))
        contacts = read(spheropoly.vtkexport.writeContacts(os.path.join(self.dir, 'contacts.vtp')))
        ids = cellArray(bodies, 'id')
        self.assertEqual(len(set(ids)), len(O.bodies))
        expected = sum(i.geom.nContacts for i in real if hasattr(i.geom, 'nContacts'))
        self.assertGreater(expected, 0)
        self.assertEqual(contacts.GetNumberOfPoints(), expected)
        self.assertEqual(contacts.GetNumberOfVerts(), expected)
        # the contacts' fields, in the order of O.interactions
        force, weight, normal = pointArray(contacts, 'force'), pointArray(contacts, 'weight'), pointArray(contacts, 'normal')
        component, id1 = pointArray(contacts, 'component'), pointArray(contacts, 'id1')
        k = 0
        for i in real:
            for j in range(i.geom.nContacts):
                np.testing.assert_allclose(force[k], tuple(i.phys.forces[j]), rtol=1e-12, atol=1e-300)
                np.testing.assert_allclose(normal[k], tuple(i.geom.normals[j]), rtol=1e-12)
                self.assertEqual(weight[k], i.geom.weights[j])
                self.assertEqual(id1[k], i.id1)
                if hasattr(i.geom, 'components'):
                    self.assertEqual(component[k], i.geom.components[j])
                k += 1
        # per-body fields: velocity, contact count
        vel, nc = cellArray(bodies, 'velocity'), cellArray(bodies, 'contacts')
        for b in O.bodies:
            rows = ids == b.id
            np.testing.assert_allclose(vel[rows][0], tuple(b.state.vel), rtol=1e-12, atol=1e-300)
            n = sum(i.geom.nContacts for i in b.intrs() if i.isReal)
            self.assertEqual(nc[rows][0], n)
        self.assertEqual(list(cellArray(bodies, 'fixed')[ids == 0][:1]), [1])

    def test_yade_shapes(self):
        reset()
        O.bodies.append(utils.wall(0, axis=2))
        O.bodies.append(utils.sphere((0, 0, 1), 0.5))
        O.bodies.append(utils.facet([(0, 0, 2), (1, 0, 2), (0, 1, 2)]))
        O.bodies.append(utils.box((2, 0, 1), (0.5, 0.25, 0.125)))
        pd = read(spheropoly.vtkexport.writeBodies(os.path.join(self.dir, 'yade.vtp')))
        ids = cellArray(pd, 'id')
        self.assertEqual(set(ids), {0, 1, 2, 3})
        P, T = triangles(pd)
        area = {b: spheropoly.surface.meshArea(P, T[ids == b]) for b in range(4)}
        self.assertAlmostEqual(area[1], 4 * math.pi * 0.25, delta=spheropoly.surface.areaErrorBound([(0, 0, 0)], (), (), 0.5, 16))
        self.assertAlmostEqual(area[2], 0.5, places=9)
        self.assertAlmostEqual(area[3], 8 * (0.5 * 0.25 + 0.25 * 0.125 + 0.5 * 0.125), places=9)
        self.assertGreater(area[0], 0)

    def test_recorder_series_survives_save_load(self):
        pile()
        prefix = os.path.join(self.dir, 'run-')
        O.engines = O.engines + [spheropoly.VTKRecorder(fileName=prefix, iterPeriod=50)]
        O.run(200, True)
        series = spheropoly.vtkexport.readSeries(prefix + 'bodies.pvd')
        self.assertEqual(len(series), 4)
        self.assertEqual(len(spheropoly.vtkexport.readSeries(prefix + 'contacts.pvd')), 4)
        for t, f in series:
            pd = read(os.path.join(self.dir, f))
            self.assertEqual(len(set(cellArray(pd, 'id'))), len(O.bodies))
            self.assertAlmostEqual(pd.GetFieldData().GetArray('TimeValue').GetValue(0), t, places=12)
        saved = os.path.join(self.dir, 'scene.yade.gz')
        O.save(saved)
        O.run(100, True)  # steps after the save, to be replaced when the saved state continues
        O.load(saved)
        spheropoly.vtkexport._SERIES.clear()  # as in a new process: the series is read back from the .pvd
        O.run(100, True)
        times = [t for t, f in spheropoly.vtkexport.readSeries(prefix + 'bodies.pvd')]
        self.assertEqual(times, sorted(set(times)), 'no step twice')
        self.assertEqual(len(times), 6)
        self.assertTrue(all(os.path.exists(os.path.join(self.dir, f)) for t, f in spheropoly.vtkexport.readSeries(prefix + 'bodies.pvd')))

    def test_bad_arguments(self):
        for kw in (dict(), dict(iterPeriod=-1), dict(iterPeriod=2.5), dict(iterPeriod=10, segments=2), dict(iterPeriod=10,
                                                                                                            fileName=''), dict(virtPeriod=float('nan'))):
            with self.assertRaises(ValueError, msg=str(kw)):
                spheropoly.VTKRecorder(**kw)
        with self.assertRaises(ValueError):
            spheropoly.vtkexport.writeBodies(os.path.join(self.dir, 'x.vtp'), segments=1)


@unittest.skipIf(VTK is not None, VTK)
@unittest.skipIf(not os.environ.get('DISPLAY') and shutil.which('xvfb-run') is None, 'no display and no xvfb-run (apt-get install xvfb xauth)')
class TestPicture(unittest.TestCase):

    def test_picture_shows_the_body_colours(self):
        reset()
        O.bodies.append(spheropoly.cube(edge=1.0, radius=0.1, color=(1, 0, 0)))
        O.bodies.append(spheropoly.sphere(0.5, center=(2, 0, 0), color=(0, 0, 1)))
        d = tempfile.mkdtemp(prefix='spheropoly-picture-')
        try:
            path = spheropoly.picture(os.path.join(d, 'p.png'), size=(160, 120), view='-y')
            from vtkmodules.vtkIOImage import vtkPNGReader
            r = vtkPNGReader()
            r.SetFileName(path)
            r.Update()
            img = r.GetOutput()
            self.assertEqual(img.GetDimensions()[:2], (160, 120))
            px = numpy_support.vtk_to_numpy(img.GetPointData().GetScalars()).astype(float)[:, :3]
            red = np.sum((px[:, 0] > 2 * px[:, 2] + 40) & (px[:, 0] > 2 * px[:, 1] + 40))
            blue = np.sum((px[:, 2] > 2 * px[:, 0] + 40) & (px[:, 2] > 2 * px[:, 1] + 40))
            white = np.sum(np.all(px > 250, axis=1))
            self.assertGreater(red, 500, 'the red cube shows')
            self.assertGreater(blue, 500, 'the blue sphere shows')
            self.assertGreater(white, 0.3 * len(px), 'the background is white')
            with self.assertRaises(ValueError):
                spheropoly.picture(os.path.join(d, 'q.png'), color='rainbow')
        finally:
            shutil.rmtree(d, ignore_errors=True)


if __name__ == '__main__':
    unittest.main()
