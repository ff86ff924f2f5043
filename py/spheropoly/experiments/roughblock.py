# encoding: utf-8
"""Friction of rough surfaces: a rough block pulled by a spring over a rough base (Galindo-Torres
et al. 2009, Fig. 5).

Each surface is one spheropolytope: a square face with many edges (asperities) sticking out of it,
built with :func:`spheropoly.fromCore` (the plate's 4 corners and face, plus a base and a tip
vertex and an edge per asperity; bases uniformly random on the face, directions tilted from the
normal by up to ``tilt``). The base is fixed; the block (mass ``mass``) is pressed down by
``load`` (as its weight: gravity = load/mass) and pulled along x by a spring of stiffness ``k``
whose tip moves at constant ``speed``. The block's rotations and its y translation are blocked
(it slides along x and may lift along z). The base is longer than the block by the tip travel,
with the same asperity density, so that the contact area stays constant. With μ = 0 every
lateral resistance comes from the normal forces of inclined asperity contacts.

Stick-slip measures (:meth:`RoughBlock.analysis`): the fraction of the pulling time during which
the block moves slower than ``stuckSpeed`` × the tip speed, and the force drops: decreases of the
spring force larger than ``dropThreshold`` × the mean force, with hysteresis (a drop starts when the
force has fallen by the threshold below its latest maximum and ends when it has risen by the
threshold above its latest minimum).
"""
import math
import os
import time

from yade.wrapper import Omega, FrictMat
from yade.minieigenHP import Vector3

from yade import spheropoly
from . import common

O = Omega()


def roughSurface(size, asperities, length, radius, tilt, sense, rnd, sizeX=None, **kw):
    """A rough plate: a ``sizeX`` x ``size`` face (sizeX defaults to size) in the plane z = 0 of the
    design frame with ``asperities`` edges of ``length`` pointing to z * ``sense`` (+1: up),
    tilted from the normal by a uniform random angle up to ``tilt`` [deg] in a random azimuth, bases
    uniformly random (drawn from ``rnd``, a random.Random) at least ``radius`` from the border;
    swept by ``radius``. Returns (body, design vertices)."""
    size = common.positive(size, 'size')
    sizeX = size if sizeX is None else common.positive(sizeX, 'sizeX')
    asperities = common.count(asperities, 'asperities', minimum=0)
    length = common.positive(length, 'length')
    radius = common.positive(radius, 'radius')
    tilt = common.inRange(tilt, 'tilt', 0, 80)
    if sense not in (1, -1):
        raise ValueError('sense must be +1 or -1 (got %r)' % (sense, ))
    hx, hy = sizeX / 2, size / 2
    verts = [(-hx, -hy, 0.0), (hx, -hy, 0.0), (hx, hy, 0.0), (-hx, hy, 0.0)]
    edges = []
    for k in range(asperities):
        x = rnd.uniform(-hx + radius, hx - radius)
        y = rnd.uniform(-hy + radius, hy - radius)
        th = math.radians(tilt) * rnd.random()
        ph = 2 * math.pi * rnd.random()
        d = (math.sin(th) * math.cos(ph), math.sin(th) * math.sin(ph), sense * math.cos(th))
        verts.append((x, y, 0.0))
        verts.append((x + length * d[0], y + length * d[1], length * d[2]))
        edges.append((len(verts) - 2, len(verts) - 1))
    body = spheropoly.fromCore(verts, edges, [(0, 1, 2, 3)], radius=radius, principalFrame=False, **kw)
    return body, verts


class RoughBlock(object):
    """One spring-pulled rough block.

    :param size: side of the block's square face (the authors': 3).
    :param asperities: asperity edges on the block (the authors': 200); the base gets the same
        density over its larger area.
    :param length: asperity length (0.2), :param radius: spheroradius (0.05), :param tilt: largest
        asperity tilt from the normal [deg].
    :param load: normal load (400), :param mass: block mass (1).
    :param k: spring stiffness (100), :param speed: spring-tip speed (the authors': 1e-4 and 1e-2).
    :param travel: tip travel of the pulling phase.
    :param kn, ks, mu, en: contact stiffnesses per feature contact (1e4, 5e3), friction (0) and
        restitution of a block-base contact (normal viscous damping).
    :param dt: time step (the authors': 1e-3).
    :param settleTime: time under the load with the tip standing, before pulling.
    :param samples: about how many records of the pulling phase.
    :param stuckSpeed: the block is "stuck" when slower than stuckSpeed x speed.
    :param dropThreshold: force drops are counted above this fraction of the mean force.
    :param seed: seed of the random asperities.
    """

    def __init__(self, size=3.0, asperities=200, length=0.2, radius=0.05, tilt=10.0, load=400.0, mass=1.0, k=100.0, speed=1e-2, travel=1.0, kn=1e4, ks=5e3,
                 mu=0.0, en=0.5, dt=1e-3, settleTime=0.5, samples=4000, stuckSpeed=0.1, dropThreshold=0.05, seed=1, contactSet='unique', quiet=False):
        common.setParameters(
            self, locals(), {
                '>0': 'size length radius load mass k speed travel kn dt stuckSpeed dropThreshold',
                '>=0': 'ks mu settleTime',
                '[0,80]': 'tilt',
                '(0,1]': 'en',
                'int>=0': 'asperities seed',
                'int>=10': 'samples'
            }, choices=dict(contactSet=('unique', 'paper')))
        self.quiet = bool(quiet)
        self.built = False
        self.records = []

    def build(self):
        """Reset the scene; the fixed base (asperities up) and the block (asperities down) just out of
        contact above it; engines with the spring callback; time step ``dt``."""
        O.reset()
        self.records = []
        mat = FrictMat(density=1.0, frictionAngle=math.atan(self.mu), label='rough')
        O.materials.append(mat)
        rnd = common.rng(self.seed)
        baseX = self.size + self.travel + self.length
        nBase = int(round(self.asperities * baseX / self.size))
        base, bv = roughSurface(self.size, nBase, self.length, self.radius, self.tilt, +1, rnd, sizeX=baseX, fixed=True, material=mat, color=(0.6, 0.6, 0.6))
        # the base's left end under the block's left end, its extra length ahead in +x
        shift = Vector3((baseX - self.size) / 2, 0, 0)
        self.baseId = O.bodies.append(common.atDesign(base, [Vector3(*bv[0]) + shift]))
        block, kv = roughSurface(self.size, self.asperities, self.length, self.radius, self.tilt, -1, rnd, material=mat, color=(0.2, 0.5, 0.8))
        gap = 2 * self.length + 2 * self.radius + 0.02
        common.atDesign(block, [Vector3(kv[0][0], kv[0][1], kv[0][2] + gap)])  # (dynamic: principal vertices, rotated)
        f = self.mass / block.state.mass
        block.state.mass = self.mass
        block.state.inertia = block.state.inertia * f
        block.state.blockedDOFs = 'yXYZ'
        self.blockId = O.bodies.append(block)
        self.nBase = nBase
        O.engines = spheropoly.engines(gravity=(0, 0, -self.load / self.mass), contactSet=self.contactSet, kn=self.kn, ks=self.ks, mu=self.mu, en=self.en,
                                       verletDist=0.2 * self.radius)
        common.insertBeforeNewton(common.callback(self._spring, 1, label='roughSpring'))
        O.dt = self.dt
        self.tipStart = None
        self.x0 = O.bodies[self.blockId].state.pos[0]
        self.force = 0.0
        self.recordPeriod = 1
        self.stable = spheropoly.timeStep(safety=1.0)
        self.cost = dict(steps=0, wallTime=0.0)
        self.built = True
        return self

    def tip(self):
        """Current position of the spring tip along x (relative to the block's start)."""
        if self.tipStart is None:
            return 0.0
        return self.speed * (O.time - self.tipStart)

    def _spring(self):
        b = O.bodies[self.blockId]
        x = b.state.pos[0] - self.x0
        self.force = self.k * (self.tip() - x)
        O.forces.addF(self.blockId, Vector3(self.force, 0, 0))
        if self.tipStart is not None and O.iter % self.recordPeriod == 0:
            i = O.interactions[self.baseId, self.blockId] if O.interactions.has(self.baseId, self.blockId) else None
            nc = i.geom.nContacts if i is not None and i.isReal else 0
            self.records.append((O.time - self.tipStart, self.tip(), x, b.state.vel[0], b.state.pos[2], self.force, nc))

    def settle(self):
        """Let the block come down on the base under the load, the tip standing (settleTime)."""
        if not self.built:
            raise RuntimeError('RoughBlock: call build() first')
        clock, iter0 = time.time(), O.iter
        O.run(max(1, int(self.settleTime / O.dt)), True)
        self.cost['steps'] += O.iter - iter0
        self.cost['wallTime'] += time.time() - clock
        self.stable = spheropoly.timeStep(safety=1.0)

    def pull(self):
        """Move the spring tip at ``speed`` over ``travel``, recording about ``samples`` rows."""
        steps = int(math.ceil(self.travel / self.speed / O.dt))
        self.recordPeriod = max(1, steps // self.samples)
        self.tipStart = O.time
        self.records = []
        prog = common.Progress('roughblock v=%g' % self.speed, quiet=self.quiet)
        chunk = max(1, steps // 50)
        done = 0
        clock, iter0 = time.time(), O.iter
        while done < steps:
            n = min(chunk, steps - done)
            O.run(n, True)
            done += n
            prog(done / float(steps), 'tip %.4f  spring force %.1f' % (self.tip(), self.force))
        self.cost['steps'] += O.iter - iter0
        self.cost['wallTime'] += time.time() - clock
        prog(1, 'done', force=True)

    def analysis(self):
        """Stick-slip measures of the sliding regime (from the first time the block moves as fast as
        the tip, ``slidingFrom`` in tip travel): stuck fraction, force drops (count, mean and largest
        amplitude, mean drop / mean force), mean and largest spring force, apparent friction
        coefficient (mean force / load), mean block speed / tip speed; the set-up (asperity count and
        tilt, seed) and the cost (bodies, steps, wall time, ms per step)."""
        import numpy as np
        r = np.array(self.records)
        t, F, v = r[:, 0], r[:, 5], r[:, 3]
        # the sliding regime: from the first time the block moves as fast as the tip (the first slip,
        # or the end of the loading ramp of a smooth slide); the initial ramp is not stick-slip
        fast = np.nonzero(v >= self.speed)[0]
        k0 = int(fast[0]) if len(fast) else 0
        t, F, v = t[k0:], F[k0:], v[k0:]
        mean = float(np.mean(F))
        stuck = float(np.mean(np.abs(v) < self.stuckSpeed * self.speed))
        drops = forceDrops(F, self.dropThreshold * max(abs(mean), 1e-12))
        amps = [d[2] for d in drops]
        return dict(speed=self.speed, asperities=self.asperities, baseAsperities=self.nBase, meanForce=mean, maxForce=float(F.max()),
                    apparentFriction=mean / self.load, stuckFraction=stuck, drops=len(drops), meanDrop=float(np.mean(amps)) if amps else 0.0,
                    maxDrop=float(max(amps)) if amps else 0.0, relativeDrop=(float(np.mean(amps)) / mean) if amps and mean > 0 else 0.0,
                    meanSpeedRatio=float(np.mean(v) / self.speed), slidingFrom=float(r[k0, 1]), duration=float(r[-1, 0]), dt=O.dt, stableDt=self.stable,
                    tilt=self.tilt, seed=self.seed, travel=self.travel, bodies=len(O.bodies), steps=self.cost['steps'], wallTime=self.cost['wallTime'],
                    msPerStep=1e3 * self.cost['wallTime'] / max(1, self.cost['steps']))

    def write(self, folder):
        """Write <folder>/roughblock_v<speed>.csv and return its path."""
        path = os.path.join(folder, 'roughblock_v%g.csv' % self.speed)
        common.writeCSV(path, ['time', 'tip', 'block_x', 'block_vx', 'block_z', 'spring_force', 'contacts'], self.records)
        return path


def forceDrops(F, threshold):
    """Force drops of the series ``F`` larger than ``threshold``, with hysteresis: a drop starts
    when F has fallen ``threshold`` below its running maximum and ends when F has risen
    ``threshold`` above its running minimum. Returns [(index of the maximum, index of the minimum,
    amplitude), ...]."""
    drops = []
    hi, hiAt, lo, loAt, falling = F[0], 0, F[0], 0, False
    for k, f in enumerate(F):
        if not falling:
            if f > hi:
                hi, hiAt = f, k
            elif f < hi - threshold:
                falling, lo, loAt = True, f, k
        else:
            if f < lo:
                lo, loAt = f, k
            elif f > lo + threshold:
                drops.append((hiAt, loAt, float(hi - lo)))
                falling, hi, hiAt = False, f, k
    if falling:
        drops.append((hiAt, loAt, float(hi - lo)))
    return drops


def plotForces(runs, path):
    """Spring force against tip displacement for ``runs`` = [(RoughBlock, analysis), ...]."""
    import numpy as np
    plt = common.pyplot()
    fig, ax = plt.subplots(2, 1, figsize=(7, 7))
    styles = ['--', '-', ':', '-.']
    for k, (rb, res) in enumerate(runs):
        r = np.array(rb.records)
        label = 'tip speed %g: stuck %.0f %%, %d drops' % (rb.speed, 100 * res['stuckFraction'], res['drops'])
        ax[0].plot(r[:, 1], r[:, 5], styles[k % 4], lw=1, label=label)
        ax[1].plot(r[:, 1], r[:, 3] / rb.speed, styles[k % 4], lw=1, label='tip speed %g' % rb.speed)
    ax[0].set_xlabel('spring tip displacement')
    ax[0].set_ylabel('spring force')
    ax[0].legend(fontsize=8)
    ax[0].grid(alpha=0.3)
    ax[0].set_title('rough block pulled by a spring (mu = 0, load %g)' % runs[0][0].load)
    ax[1].set_xlabel('spring tip displacement')
    ax[1].set_ylabel('block speed / tip speed')
    ax[1].set_yscale('symlog', linthresh=0.1)
    ax[1].grid(alpha=0.3)
    ax[1].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def run(out='', speeds=(1e-2, 1.0), picture=False, **kw):
    """One block per tip speed in ``speeds`` (same surfaces: same seed), parameters ``kw`` of
    :class:`RoughBlock`; writes each run's CSV, roughblock_summary.csv and roughblock.png (spring
    force against tip displacement) into ``out`` (default out/roughblock-<date>); with ``picture``, also
    roughblock_v<speed>_bodies.png, the two plates at the end of the pull with their feature
    contacts as red spheres (:func:`spheropoly.picture`). Returns the list of
    :meth:`RoughBlock.analysis` dicts."""
    speeds = common.numbers(speeds, 'speeds')
    folder = common.outputDir('roughblock', out)
    runs = []
    for v in speeds:
        rb = RoughBlock(speed=v, **kw)
        rb.build()
        rb.settle()
        rb.pull()
        rb.write(folder)
        if picture:
            png = os.path.join(folder, 'roughblock_v%g_bodies.png' % v)
            print('roughblock: picture %s' % spheropoly.picture(png, contacts=True, size=(800, 400), view=(0.2, -1, 0.18), opacity=0.3, fixedOpacity=0.3,
                                                                contactRadius=1.5 * rb.radius, title='spring speed %g: end of the pull, contacts in red' % v))
        res = rb.analysis()
        runs.append((rb, res))
        print('roughblock: v=%g: mean force %.1f (apparent friction %.3f), stuck %.1f %% of the time, %d force drops of mean %.1f (%.0f %% of the mean '
              'force); %d steps, %.0f s (%.3f ms/step)' % (v, res['meanForce'], res['apparentFriction'], 100 * res['stuckFraction'], res['drops'],
                                                           res['meanDrop'], 100 * res['relativeDrop'], res['steps'], res['wallTime'], res['msPerStep']))
        summary = [x for _, x in runs]
        keys = sorted(summary[0])  # after every speed: a stopped run keeps what it ran
        common.writeCSV(os.path.join(folder, 'roughblock_summary.csv'), keys, [[r[k] for k in keys] for r in summary])
    plotForces(runs, os.path.join(folder, 'roughblock.png'))
    return summary
