# encoding: utf-8
"""Hopper flow of frictionless grains (Galindo-Torres et al. 2009, Figs. 2-3).

The container and the hopper are spheropolytopes themselves: fixed ``polygon`` plates, four
trapezoids forming an open square frustum (the hopper) under four rectangles (the container), and a
square plate closing the opening. Grains are placed on a grid above the hopper with random
orientations and no initial overlap, dropped and left to settle; the closing plate is then removed
and the discharged mass is recorded against time.

Use::

    from yade.spheropoly.experiments import hopper
    h = hopper.Hopper(shape='yermis', aspect=0.3, n=120)
    h.build(); h.fill(); h.discharge()
    print(h.results())
    h.write('out/myhopper')

or all at once: ``hopper.run(out='out/myhopper', shape='rice')``.
"""
import math
import time

from yade.wrapper import Omega, FrictMat
from yade import spheropoly
from . import common

O = Omega()

SHAPES = ('rice', 'tetra', 'yermis')


class Hopper(object):
    """A hopper discharge experiment. All lengths in the units of ``volume`` (default: the
    authors' particle volume 0.3, so that a grain is about one unit long).

    :param shape: ``'rice'``, ``'tetra'`` or ``'yermis'``.
    :param n: number of grains.
    :param volume: volume of each grain (constant across aspect ratios, as in the paper).
    :param aspect: aspect ratio α = R/(R + l/2) of rice and yermis (default: 0.5 for rice, 0.3 for
        yermis).
    :param tetraRadius: spheroradius of the tetra / its core edge.
    :param opening: side of the square opening.
    :param top: side of the hopper's top (and of the container).
    :param angle: half-angle of the hopper walls from the vertical [deg].
    :param wallRadius: spheroradius of the plates.
    :param kn, en, mu: contact stiffness per feature contact [N/m], restitution, friction coefficient
        (the paper's hopper has μ = 0).
    :param density: grain density.
    :param gravity: magnitude of gravity (along -z).
    :param fillDamping: YADE's numerical damping during the filling (0 during the discharge).
    :param fillTime: longest settling time; settling ends earlier when the grains' kinetic energy
        falls below ``settleEnergy`` × their potential energy scale (m g span per grain).
    :param maxTime: longest discharge time.
    :param jamTime: the flow is "jammed" when no grain leaves during this time with grains left.
    :param safety: time-step safety factor (:func:`spheropoly.timeStep`).
    :param seed: seed of the random orientations.
    :param contactSet: ``'unique'`` or ``'paper'`` (see doc/contact-model.md).
    """

    def __init__(self, shape='rice', n=120, volume=0.3, aspect=None, tetraRadius=0.2, opening=2.5, top=8.0, angle=35.0, wallRadius=0.05, kn=1e4, en=0.3, mu=0.0,
                 density=1.0, gravity=9.81, fillDamping=0.3, fillTime=3.0, settleEnergy=1e-3, maxTime=12.0, jamTime=1.5, safety=0.15, seed=1,
                 contactSet='unique', quiet=False):
        if aspect is None:
            aspect = 0.5 if shape == 'rice' else 0.3
        common.setParameters(
            self, locals(), {
                '>0': 'volume opening top wallRadius kn density gravity fillTime settleEnergy maxTime jamTime',
                '>=0': 'mu',
                '(0,1]': 'aspect en safety',
                '(0,10]': 'tetraRadius',
                '(0,80]': 'angle',
                '[0,1)': 'fillDamping',
                'int>=1': 'n',
                'int>=0': 'seed'
            }, choices=dict(shape=SHAPES, contactSet=('unique', 'paper')))
        if self.top <= self.opening:
            raise ValueError('top (%g) must be larger than opening (%g)' % (self.top, self.opening))
        self.quiet = bool(quiet)
        self.history = []  # (time, discharged mass, grains left)
        self.fillLog = []  # (time, kinetic energy)
        self.built = False

    # ------------------------------------------------------------ scene
    def grain(self, **kw):
        """One grain of the chosen shape and volume (a Body)."""
        if self.shape == 'rice':
            return spheropoly.riceFromAspect(self.aspect, self.volume, **kw)
        if self.shape == 'yermis':
            return spheropoly.yermisFromAspect(self.aspect, self.volume, **kw)
        # tetra of core edge e and R = tetraRadius e: V(e) = V(1) e^3 by scaling
        unit = spheropoly.tetra(1.0, self.tetraRadius)
        e = (self.volume / spheropoly.massProperties(unit.shape)['volume'])**(1.0 / 3.0)
        return spheropoly.tetra(e, self.tetraRadius * e, **kw)

    def build(self):
        """Reset the scene; add the hopper, the container, the closing plate and the grains on a grid
        above the hopper (random orientations, no overlap); set engines and time step."""
        O.reset()
        self.history, self.fillLog = [], []
        mat = FrictMat(density=self.density, frictionAngle=math.atan(self.mu), label='grain')
        O.materials.append(mat)
        probe = self.grain()
        self.span = 2 * probe.shape.boundingRadius
        self.grainMass = probe.state.mass
        a, b, r = self.top / 2, self.opening / 2, self.wallRadius
        self.hopperHeight = (a - b) / math.tan(math.radians(self.angle))
        z0, z1 = 0.0, self.hopperHeight
        per = max(1, int((self.top - 2 * r) / (1.05 * self.span)))
        layers = int(math.ceil(self.n / float(per * per)))
        pitch = (self.top - 2 * r) / per
        if pitch < self.span:
            raise ValueError('top (%g) is too small for grains of span %g' % (self.top, self.span))
        gridBottom = z1 + 0.6 * self.span
        self.containerHeight = gridBottom + layers * pitch + self.span - z1
        z2 = z1 + self.containerHeight
        masks, self.grainMask = common.boundaryMasks(9)
        plates = []
        corners = [(-1, -1), (1, -1), (1, 1), (-1, 1)]
        for k in range(4):  # the hopper: 4 trapezoids from the opening (z0) up to the top (z1)
            (u0, v0), (u1, v1) = corners[k], corners[(k + 1) % 4]
            pts = [(b * u0, b * v0, z0), (b * u1, b * v1, z0), (a * u1, a * v1, z1), (a * u0, a * v0, z1)]
            plates.append(pts)
        for k in range(4):  # the container: 4 vertical rectangles
            (u0, v0), (u1, v1) = corners[k], corners[(k + 1) % 4]
            plates.append([(a * u0, a * v0, z1), (a * u1, a * v1, z1), (a * u1, a * v1, z2), (a * u0, a * v0, z2)])
        grey = (0.6, 0.6, 0.6)
        self.plateIds = []
        for k, pts in enumerate(plates):
            body = spheropoly.polygon(pts, r, fixed=True, color=grey, mask=masks[k], material=mat)
            self.plateIds.append(O.bodies.append(common.atDesign(body, pts)))
        # the closing plate: its top surface just under the opening
        c = b + 2 * r
        self.gateZ = z0 - 2 * r
        gate = spheropoly.polygon([(-c, -c, 0), (c, -c, 0), (c, c, 0), (-c, c, 0)], r, center=(0, 0, self.gateZ), fixed=True, color=(0.8, 0.2, 0.2),
                                  mask=masks[8], material=mat)
        self.gateId = O.bodies.append(gate)
        rnd = common.rng(self.seed)
        self.grainIds = []
        k = 0
        for layer in range(layers):
            for i in range(per):
                for j in range(per):
                    if k == self.n:
                        break
                    x = -a + r + pitch * (i + 0.5)
                    y = -a + r + pitch * (j + 0.5)
                    z = gridBottom + pitch * (layer + 0.5)
                    g = self.grain(center=(x, y, z), orientation=common.randomOrientation(rnd), mask=self.grainMask, material=mat)
                    self.grainIds.append(O.bodies.append(g))
                    k += 1
        self.totalMass = sum(O.bodies[i].state.mass for i in self.grainIds)
        O.engines = spheropoly.engines(gravity=(0, 0, -self.gravity), damping=self.fillDamping, contactSet=self.contactSet, kn=self.kn, mu=self.mu, en=self.en)
        O.dt = spheropoly.timeStep(safety=self.safety)
        self.removedMass = 0.0
        self.cost = dict(steps=0, wallTime=0.0)
        self.bodiesAtStart = len(O.bodies)
        self.built = True
        return self

    def _checkBuilt(self):
        if not self.built:
            raise RuntimeError('Hopper: call build() first')

    def _live(self):
        return [i for i in self.grainIds if O.bodies[i] is not None]

    def _kinetic(self):
        return sum(0.5 * O.bodies[i].state.mass * O.bodies[i].state.vel.squaredNorm() for i in self._live())

    def fill(self):
        """Let the grains fall onto the closed hopper and settle (numerical damping ``fillDamping``),
        until their mean kinetic energy is below settleEnergy × m g span or fillTime has passed."""
        self._checkBuilt()
        prog = common.Progress('hopper fill', quiet=self.quiet)
        scale = self.settleEnergy * self.grainMass * self.gravity * self.span * self.n
        chunk = max(1, int(0.02 / O.dt))
        t0 = O.time
        clock, iter0 = time.time(), O.iter
        self.bodiesAtStart = len(O.bodies)
        while O.time - t0 < self.fillTime:
            O.run(chunk, True)
            ek = self._kinetic()
            self.fillLog.append((O.time, ek))
            prog((O.time - t0) / self.fillTime, 'kinetic=%.3g J' % ek)
            if O.time - t0 > 0.5 and ek < scale:
                break
        O.dt = spheropoly.timeStep(safety=self.safety)  # now counting the actual contacts
        self.cost['steps'] += O.iter - iter0
        self.cost['wallTime'] += time.time() - clock
        self.settledKinetic = self.fillLog[-1][1]
        prog(1, 'settled: kinetic=%.3g J, dt=%.3g s' % (self.settledKinetic, O.dt), force=True)

    def discharge(self):
        """Remove the closing plate and run until every grain has left, the flow has stopped
        (jammed: nothing left for jamTime with grains in the hopper) or maxTime. Grains that have
        fallen one span below the opening count as discharged and are removed."""
        self._checkBuilt()
        common.newton().damping = 0.0
        if O.bodies[self.gateId] is not None:
            O.bodies.erase(self.gateId)
        self.t0 = O.time
        self.history = [(0.0, 0.0, len(self._live()))]
        prog = common.Progress('hopper %s' % self.shape, quiet=self.quiet)
        chunk = max(1, int(0.01 / O.dt))
        lastOut, self.jammed = 0.0, False
        below = -self.span - 2 * self.wallRadius
        clock, iter0 = time.time(), O.iter
        while True:
            O.run(chunk, True)
            for i in self._live():
                if O.bodies[i].state.pos[2] < below:
                    self.removedMass += O.bodies[i].state.mass
                    O.bodies.erase(i)
            t = O.time - self.t0
            left = len(self._live())
            if self.history[-1][1] < self.removedMass:
                lastOut = t
            self.history.append((t, self.removedMass, left))
            prog(t / self.maxTime, 'discharged %.1f %% (%d grains left)' % (100 * self.removedMass / self.totalMass, left))
            if left == 0 or t >= self.maxTime:
                break
            if t - lastOut >= self.jamTime:
                self.jammed = True
                break
        self.cost['steps'] += O.iter - iter0
        self.cost['wallTime'] += time.time() - clock
        prog(1, 'done: discharged %.1f %%%s' % (100 * self.removedMass / self.totalMass, ', jammed' if self.jammed else ''), force=True)

    # ------------------------------------------------------------ analysis
    def massLeft(self):
        """Mass of the grains still in the scene."""
        return sum(O.bodies[i].state.mass for i in self._live())

    def results(self):
        """Key numbers of the discharge: flow rate (slope of the discharged mass between 20 % and
        80 % of the finally discharged mass, least squares), discharged fraction, jammed flag,
        duration, mass balance error; the cost (bodies at the start, steps, wall time, ms per step)."""
        import numpy as np
        h = np.array(self.history)
        t, m = h[:, 0], h[:, 1]
        final = m[-1]
        sel = (m >= 0.2 * final) & (m <= 0.8 * final)
        if final > 0 and sel.sum() >= 3 and np.ptp(t[sel]) > 0:
            rate = float(np.polyfit(t[sel], m[sel], 1)[0])
        else:
            rate = 0.0
        return dict(shape=self.shape, aspect=self.aspect if self.shape != 'tetra' else float('nan'), n=self.n, span=self.span, opening=self.opening,
                    openingOverSpan=self.opening / self.span, totalMass=self.totalMass, discharged=float(final),
                    dischargedFraction=float(final / self.totalMass), flowRate=rate, jammed=bool(self.jammed), duration=float(t[-1]),
                    massBalance=float(abs(self.massLeft() + self.removedMass - self.totalMass) / self.totalMass), dt=O.dt, seed=self.seed,
                    bodies=self.bodiesAtStart, steps=self.cost['steps'], wallTime=self.cost['wallTime'],
                    msPerStep=1e3 * self.cost['wallTime'] / max(1, self.cost['steps']))

    def write(self, folder, tag=None):
        """Write <folder>/hopper_<tag>.csv (time, discharged mass, grains left),
        <folder>/hopper_<tag>_summary.csv (the numbers of :func:`results`) and
        <folder>/hopper_<tag>.png (discharged mass against time). ``tag`` defaults to the shape
        (plus the aspect ratio for rice and yermis). Returns the paths."""
        tag = tag or self.tag()
        import os
        data = os.path.join(folder, 'hopper_%s.csv' % tag)
        common.writeCSV(data, ['time', 'discharged_mass', 'grains_left'], self.history)
        res = self.results()
        summary = os.path.join(folder, 'hopper_%s_summary.csv' % tag)
        keys = sorted(res)
        common.writeCSV(summary, keys, [[res[k] for k in keys]])
        fig = os.path.join(folder, 'hopper_%s.png' % tag)
        plotDischarge([(tag, self.history, res)], fig)
        return data, summary, fig

    def tag(self):
        return self.shape if self.shape == 'tetra' else '%s_a%.3f' % (self.shape, self.aspect)


def plotDischarge(runs, path, title=None):
    """Discharged mass fraction against time for ``runs`` = [(label, history, results), ...]."""
    import numpy as np
    plt = common.pyplot()
    fig, ax = plt.subplots(figsize=(6, 4.2))
    for label, history, res in runs:
        h = np.array(history)
        ax.plot(h[:, 0], h[:, 1] / res['totalMass'], label='%s%s' % (label, ' (jammed)' if res['jammed'] else ''))
    ax.set_xlabel('time since opening [s]')
    ax.set_ylabel('discharged mass / total mass')
    ax.set_ylim(0, 1.05)
    ax.grid(alpha=0.3)
    ax.legend()
    ax.set_title(title or 'hopper discharge, mu = 0')
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def run(out='', shapes=SHAPES, aspect=None, riceAspect=None, picture=False, **kw):
    """Fill and discharge one hopper per shape in ``shapes`` with the parameters ``kw`` of
    :class:`Hopper` (``aspect``: of the yermis, ``riceAspect``: of the rice; None: the class
    defaults); write each run's CSV and figure plus hopper_all.png and hopper_summary.csv into
    ``out`` (default out/hopper-<date>); with ``picture``, also hopper_<tag>_bodies.png, the grains
    left at the end in the translucent hopper (:func:`spheropoly.picture`), and hopper_bodies.png,
    those of every shape side by side. Returns the list of
    :func:`Hopper.results` dicts."""
    if isinstance(shapes, str):
        shapes = tuple(s for s in shapes.split(',') if s)
    for s in shapes:
        common.choice(s, 'shapes', SHAPES)
    if not shapes:
        raise ValueError('shapes must name at least one of %s' % ', '.join(SHAPES))
    folder = common.outputDir('hopper', out)
    runs, results, pictures = [], [], []
    for s in shapes:
        a = {'yermis': aspect, 'rice': riceAspect}.get(s)
        h = Hopper(shape=s, aspect=a, **kw)
        h.build()
        print('hopper: %s: %d grains of span %.3g (opening / span = %.2f), seed %d, dt = %.3g s' % (h.tag(), h.n, h.span, h.opening / h.span, h.seed, O.dt))
        h.fill()
        h.discharge()
        h.write(folder)
        if picture:
            import os
            a = h.top / 2  # framed: the funnel and the container's lower part, where the grains stay
            pictures.append(
                spheropoly.picture(os.path.join(folder, 'hopper_%s_bodies.png' % h.tag()), size=(400, 520), view=(1, -2, 0.6), color='id', fixedOpacity=0.12,
                                   bounds=(-a, a, -a, a, h.gateZ, h.hopperHeight + 0.5 * h.top), title='%s, end of the discharge' % h.tag()))
            print('hopper: picture %s' % pictures[-1])
        res = h.results()
        results.append(res)
        runs.append((h.tag(), list(h.history), res))
        print('hopper: %s: flow rate %.4g mass/s, discharged %.1f %% in %.2f s, %s, mass balance error %.1e' %
              (h.tag(), res['flowRate'], 100 * res['dischargedFraction'], res['duration'], 'JAMMED' if res['jammed'] else 'not jammed', res['massBalance']))
    import os
    plotDischarge(runs, os.path.join(folder, 'hopper_all.png'))
    if len(pictures) > 1:
        from .. import rendering as _picture
        print('hopper: pictures side by side in %s' % _picture.montage(pictures, os.path.join(folder, 'hopper_bodies.png')))
    keys = sorted(results[0])
    common.writeCSV(os.path.join(folder, 'hopper_summary.csv'), keys, [[r[k] for k in keys] for r in results])
    print('hopper: data and figures in %s' % folder)
    return results


def criticalAspect(aspects, jammed):
    """Estimate of the critical aspect ratio from runs at ``aspects`` with flags ``jammed``: the
    midpoint between the largest jammed α below the smallest flowing one and that flowing α, with
    half the gap as uncertainty. Returns (estimate, halfWidth) or (None, None) when the runs do not
    bracket a transition (all jammed or all flowing)."""
    pairs = sorted(zip(aspects, jammed))
    flowing = [a for a, j in pairs if not j]
    jam = [a for a, j in pairs if j]
    if not flowing or not jam:
        return None, None
    lo = max([a for a in jam if a < min(flowing)] or [None], key=lambda x: -1 if x is None else x)
    hi = min(flowing)
    if lo is None:
        return None, None
    return 0.5 * (lo + hi), 0.5 * (hi - lo)


def _nonIncreasing(values, weights):
    """Weighted least-squares non-increasing fit of ``values`` (pool-adjacent-violators)."""
    blocks = []  # [mean, weight, count]
    for v, w in zip(values, weights):
        blocks.append([float(v), float(w), 1])
        while len(blocks) > 1 and blocks[-2][0] < blocks[-1][0]:
            m2, w2, c2 = blocks.pop()
            m1, w1, c1 = blocks.pop()
            blocks.append([(m1 * w1 + m2 * w2) / (w1 + w2), w1 + w2, c1 + c2])
    out = []
    for m, w, c in blocks:
        out += [m] * c
    return out


def halfCrossing(aspects, probabilities):
    """The aspect ratio where a non-increasing jamming probability (at sorted ``aspects``) falls to
    1/2, by linear interpolation between the last point above 1/2 and the next one; None when it
    does not cross (all above or all at or below 1/2)."""
    for k in range(1, len(aspects)):
        p0, p1 = probabilities[k - 1], probabilities[k]
        if p0 > 0.5 >= p1:
            return aspects[k - 1] + (p0 - 0.5) / (p0 - p1) * (aspects[k] - aspects[k - 1])
    return None


def _wilson(k, n, z=1.959964):
    """95 % Wilson score interval of a binomial proportion k/n."""
    p = k / float(n)
    d = 1 + z * z / n
    c = (p + z * z / (2 * n)) / d
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    return max(0.0, min(p, c - h)), min(1.0, max(p, c + h))  # (at k = 0 or n, c -+ h is p up to round-off)


def jammingProbability(aspects, jammed, draws=4000, seed=1, level=0.95):
    """Jamming probability against the aspect ratio from runs at ``aspects`` (several seeds per
    value allowed) with flags ``jammed``, and the critical aspect ratio where it falls to 1/2.

    Per aspect ratio: runs, jammed runs, the fraction and its 95 % Wilson interval. The critical
    value is the 1/2 crossing (:func:`halfCrossing`) of the non-increasing least-squares fit of the
    fractions (weights: the runs); its interval comes from ``draws`` posterior draws: each aspect
    ratio's probability drawn from Beta(k + 1/2, n - k + 1/2) (Jeffreys prior, k jammed of n), fitted
    and crossed the same way; the interval holds the central ``level`` of the crossings. Draws that
    do not cross count as outside on their side (all jammed: above the largest aspect ratio; all
    flowing: below the smallest). Returns a dict: ``table`` (list of dicts aspect, runs, jammed,
    probability, low, high), ``critical`` (None when the fit does not cross), ``low``, ``high``
    (None when the interval reaches past the range sampled), ``crossingDraws`` (fraction of the
    draws that crossed)."""
    if len(aspects) != len(jammed) or not aspects:
        raise ValueError('jammingProbability: aspects and jammed must be non-empty and of one length (got %d, %d)' % (len(aspects), len(jammed)))
    common.count(draws, 'draws')
    common.inRange(level, 'level', 0, 1, loOpen=True, hiOpen=True)
    groups = {}
    for a, j in zip(aspects, jammed):
        g = groups.setdefault(round(float(a), 9), [0, 0])
        g[0] += 1
        g[1] += 1 if j else 0
    al = sorted(groups)
    runs = [groups[a][0] for a in al]
    jam = [groups[a][1] for a in al]
    frac = [k / float(n) for k, n in zip(jam, runs)]
    table = []
    for a, n, k, f in zip(al, runs, jam, frac):
        lo, hi = _wilson(k, n)
        table.append(dict(aspect=a, runs=n, jammed=k, probability=f, low=lo, high=hi))
    crit = halfCrossing(al, _nonIncreasing(frac, runs))
    rnd = common.rng(seed)
    below, above, crossings = 0, 0, []
    for _ in range(int(draws)):
        p = [rnd.betavariate(k + 0.5, n - k + 0.5) for k, n in zip(jam, runs)]
        fit = _nonIncreasing(p, runs)
        c = halfCrossing(al, fit)
        if c is not None:
            crossings.append(c)
        elif fit[0] <= 0.5:
            below += 1
        else:
            above += 1
    # order statistics over all draws, the non-crossing ones placed beyond the sampled range
    ordered = [-math.inf] * below + sorted(crossings) + [math.inf] * above
    tail = 0.5 * (1 - level)
    lo = ordered[int(math.floor(tail * (len(ordered) - 1)))]
    hi = ordered[int(math.ceil((1 - tail) * (len(ordered) - 1)))]
    return dict(table=table, critical=crit, low=lo if math.isfinite(lo) else None, high=hi if math.isfinite(hi) else None,
                crossingDraws=len(crossings) / float(draws), level=level)
