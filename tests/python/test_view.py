"""YADE's 3-D view draws spheropolytopes (Gl1_SpheroPoly) and their contacts (Gl1_SpheroPolyGeom),
checked on pictures taken in a real display server: YADE with its GUI runs
scenes/view_snapshots.py under Xvfb, and the pictures are read back here. Each body's region has
its colour, in the order the bodies stand; elsewhere is the background; a body moved out of view
is gone; wire mode draws lines only; the contacts appear when asked for and not otherwise.

Skipped (with the reason) only when this YADE has no GUI or xvfb-run is missing: scripts/setup.sh
builds YADE with its GUI and scripts/install-deps.sh installs xvfb."""
import json
import os
import shutil
import subprocess
import tempfile
import unittest

import yade.config

HERE = os.path.dirname(os.path.abspath(__file__))
YADE = os.path.join(HERE, '..', '..', 'build', 'bin', 'yade')
BACKGROUND = (51, 51, 51)  # OpenGLRenderer.bgColor (0.2, 0.2, 0.2)

try:
    import numpy as np
    from PIL import Image
    MISSING = None
except ImportError as e:
    MISSING = 'numpy or PIL is missing (apt-get install python3-numpy python3-pil): %s' % e
if MISSING is None and 'QT5' not in yade.config.features:
    MISSING = 'this YADE has no GUI (no QT5 in yade.config.features)'
if MISSING is None and not shutil.which('xvfb-run'):
    MISSING = 'xvfb-run is missing (apt-get install xvfb xauth)'


def load(path):
    return np.asarray(Image.open(path).convert('RGB')).astype(float)


def dominant(img, channel):
    """Pixels whose colour is clearly the given channel (0 red, 1 green, 2 blue) under lighting."""
    c = img[..., channel]
    others = [img[..., k] for k in range(3) if k != channel]
    return (c > 60) & (c > 1.6 * others[0] + 15) & (c > 1.6 * others[1] + 15)


def yellow(img):
    r, g, b = img[..., 0], img[..., 1], img[..., 2]
    return (r > 120) & (g > 100) & (b < 0.5 * np.minimum(r, g))


def background(img):
    return np.all(np.abs(img - np.array(BACKGROUND)) <= 4, axis=-1)


@unittest.skipIf(MISSING is not None, MISSING or '')
class TestView(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.mkdtemp(prefix='spheropoly-view-')
        env = dict(os.environ)
        env.pop('DISPLAY', None)
        cmd = ['xvfb-run', '-a', '-s', '-screen 0 1280x1024x24', YADE, '-x', os.path.join(HERE, 'scenes', 'view_snapshots.py'), cls.dir]
        p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True, timeout=300, env=env)
        cls.log = p.stdout
        cls.rc = p.returncode

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir, ignore_errors=True)

    def picture(self, name):
        path = os.path.join(self.dir, name)
        self.assertTrue(os.path.exists(path), 'no %s; the view script said (rc %d):\n%s' % (name, self.rc, self.log[-3000:]))
        return load(path)

    def test_each_body_has_its_colour_in_order_and_the_background_elsewhere(self):
        img = self.picture('bodies.png')
        h, w, _ = img.shape
        self.assertEqual((w, h), (480, 320))
        xs = []
        for ch, name in ((0, 'cube (red)'), (1, 'yermis (green)'), (2, 'tetra (blue)')):
            m = dominant(img, ch)
            self.assertGreater(m.sum(), 300, '%s: %d pixels' % (name, m.sum()))
            xs.append(np.nonzero(m)[1].mean())
        self.assertLess(xs[0], xs[1], 'the cube stands left of the yermis')
        self.assertLess(xs[1], xs[2], 'the yermis stands left of the tetra')
        bg = background(img)
        self.assertGreater(bg.mean(), 0.6, 'most of the picture is background')
        band = bg[int(0.1 * h):int(0.25 * h), int(0.2 * w):int(0.8 * w)]  # above the bodies
        self.assertGreater(band.mean(), 0.98)
        # nothing of a body's colour where the background should be
        self.assertEqual(int((~bg[:int(0.25 * h)] & (dominant(img, 0) | dominant(img, 1) | dominant(img, 2))[:int(0.25 * h)]).sum()), 0)

    def test_a_body_moved_out_of_view_disappears(self):
        before, after = self.picture('bodies.png'), self.picture('moved.png')
        self.assertGreater(dominant(before, 2).sum(), 300)
        self.assertLess(dominant(after, 2).sum(), 5, 'the tetra moved 100 away is still drawn')
        for ch in (0, 1):
            self.assertGreater(dominant(after, ch).sum(), 0.9 * dominant(before, ch).sum())

    def test_wire_mode_draws_the_core_as_lines(self):
        solid, wire = self.picture('bodies.png'), self.picture('wire.png')
        for ch in (0, 1, 2):
            n = dominant(wire, ch).sum()
            self.assertGreater(n, 20, 'channel %d: no lines' % ch)
            self.assertLess(n, 0.5 * dominant(solid, ch).sum(), 'channel %d: wire mode filled the body' % ch)

    def test_the_coarse_lists_draw_the_same_bodies(self):
        fine, coarse = self.picture('bodies.png'), self.picture('coarse.png')
        with open(os.path.join(self.dir, 'info.json')) as f:
            info = json.load(f)
        self.assertEqual(info['listsWithCoarse'], 6, 'three cores, a fine and a coarse list each')
        for ch in (0, 1, 2):
            a, b = dominant(fine, ch).sum(), dominant(coarse, ch).sum()
            self.assertLess(abs(a - b), 0.1 * a, 'channel %d: %d pixels fine, %d coarse' % (ch, a, b))

    def test_bodies_of_one_geometry_share_one_display_list(self):
        self.picture('bodies.png')
        with open(os.path.join(self.dir, 'info.json')) as f:
            info = json.load(f)
        self.assertEqual(info['lists'], 3, 'two cubes, a yermis, a tetra: three cores')
        self.assertGreater(info['triangles'], 0)

    def test_contacts_are_drawn_when_asked_for(self):
        on, off = self.picture('contacts.png'), self.picture('nocontacts.png')
        with open(os.path.join(self.dir, 'info.json')) as f:
            self.assertGreater(json.load(f)['contacts'], 0)
        self.assertGreater(yellow(on).sum(), 10, 'no contact points or normals drawn')
        self.assertLess(yellow(off).sum(), 3)
        self.assertGreater(dominant(on, 0).sum(), 5, 'no contact forces drawn')
        self.assertLess(dominant(off, 0).sum(), 3)
        self.assertGreater(dominant(off, 2).sum(), 300, 'the blue cube')


if __name__ == '__main__':
    unittest.main()


class TestViewErrors(unittest.TestCase):
    """Run in the suite's own YADE (started with -n): the view cannot open, and says why."""

    def test_no_display_is_a_named_error(self):
        from yade import spheropoly
        ok, why = spheropoly.view.available()
        if ok:
            self.skipTest('this YADE has a display')
        with self.assertRaises(spheropoly.ViewError) as e:
            spheropoly.snapshot(os.path.join(tempfile.gettempdir(), 'spheropoly-no-view.png'))
        self.assertIn(why, str(e.exception))
        self.assertTrue('GUI' in why or 'display' in why, why)

    def test_bad_arguments_are_named(self):
        from yade import spheropoly
        with self.assertRaises(ValueError) as e:
            spheropoly.snapshot('picture.gif')
        self.assertIn('.png', str(e.exception))
        with self.assertRaises(ValueError):
            spheropoly.snapshot(42)
