# encoding: utf-8
"""True triaxial test of yermis grains between six servo-controlled walls (Galindo-Torres et al.
2009, Fig. 4).

The walls are spheroplanes: large fixed ``polygon`` plates that the script moves kinematically (by
their velocity; NewtonIntegrator moves non-dynamic bodies with it). Each wall is servo-controlled
to a target stress: its inward speed is ``gain x (sigma_target - sigma) A / (K dt + Gamma)``, with
A the wall's current loaded area, K = kn x (feature contacts on the wall) the stiffness and Gamma
the summed viscous damping coefficient of those contacts (the measured force includes the viscous
part, Gamma v: without it in the gain the loop oscillates), capped at ``wallSpeed``. Phases:

1. consolidation: all six walls at the confining pressure until every stress is within
   ``tolerance`` of it and the grains are quiet;
2. shear, one of three drained paths (the top wall moves at a constant true strain rate, the
   bottom wall stands):

   * ``compression``: the top wall moves down, the four lateral walls keep the confining pressure
     (the conventional path);
   * ``extension``, at constant mean stress: the top wall moves up, and the four lateral walls are
     servo-controlled to (3 p - sigma_z)/2, so that p stays at the confining pressure while
     sigma_z falls;
   * ``extensionUnloading``, at constant lateral stress: the top wall moves up, the four lateral
     walls keep the confining pressure (the conventional extension by axial unloading).

   (Driving the lateral walls in with the top wall servo-controlled to 3 p - sigma_x - sigma_y
   works with soft contacts but not with stiff ones: the lateral stresses grow without bound.)

A friction angle is quoted only from states in which every wall carries at least
``loadedFraction`` of the confining pressure (:meth:`Triaxial.analysis`): near the tension-free
limit (sigma_z -> 0 in extension) the Drucker-Prager angle measures that limit, not a friction.

The strain rate is given directly or through the inertial number I = strainRate d sqrt(rho / p)
(``inertialNumber``; d the grain's bounding diameter, rho its density): a test is quasi-static
for I <= 1e-3.

The contact stiffness can scale with the pressure: a stiffness number ``kappa`` = kn / (p d) > 0,
with d the grain's bounding diameter, sets kn = kappa p d (and ks in the ratio ks/kn given);
contact overlaps are then about d / kappa whatever the pressure.

Sign conventions (doc/experiments/triaxial.md): strains are compression-positive,
eps_i = -ln(L_i/L_i0); the volumetric strain is dilation-positive, eps_v = ln(V/V0);
eps_d = 2/3 |eps_z - (eps_x + eps_y)/2|; q = sigma_z - (sigma_x + sigma_y)/2, p = mean stress.
Drucker-Prager matched to Mohr-Coulomb: compression M = 6 sin(phi)/(3 - sin(phi)), extension
M = 6 sin(phi)/(3 + sin(phi)) with M the peak |q|/p; the dilatancy ratio D = d eps_v / d eps_d
after the minimum of eps_v gives psi by the same relations (sin(psi) = 3D/(6 + D) in compression,
which is Bolton's sin(psi) = -(d eps_v/d eps_1)/(2 - d eps_v/d eps_1) rewritten).
"""
import math
import os
import time

from yade.wrapper import Omega, FrictMat
from yade.minieigenHP import Vector3

from yade import spheropoly
from . import common

O = Omega()

PATHS = ('compression', 'extension', 'extensionUnloading')
EXTENSIONS = ('extension', 'extensionUnloading')
CONTACT_SETS = ('unique', 'paper')


class Triaxial(object):
    """One true triaxial test.

    :param aspect: yermis aspect ratio α = R/(R + l/2).
    :param n: number of grains (on an nx x ny x nz grid, nx = ny = floor(n^(1/3))).
    :param volume: grain volume (the authors': 0.3).
    :param pressure: confining pressure (the authors': 100).
    :param path: ``'compression'``, ``'extension'`` (at constant mean stress) or
        ``'extensionUnloading'`` (at constant lateral stress).
    :param strainRate: axial strain rate of the shear phase [1/s] (the authors': 1e-3).
    :param inertialNumber: if > 0, the strain rate is inertialNumber / (d sqrt(density / pressure))
        instead (d: the grain's bounding diameter); <= 1e-3 is quasi-static.
    :param loadedFraction: a state counts for the friction angles only if every wall carries at
        least this fraction of the confining pressure.
    :param maxStrain: the shear phase ends at this axial strain (compression) or deviatoric strain
        (extension).
    :param kn, ks, mu, en: contact stiffnesses per feature contact [N/m] (the authors': 1e4, 8e3),
        Cundall friction coefficient of the shear phase (0.25) and restitution (viscous normal
        damping).
    :param kappa: stiffness number kn / (p d) (d: the grain's bounding diameter). 0: kn and ks as
        given; > 0: kn = kappa p d and ks = kn ks/kn (the given ratio). 1000 or more keeps overlaps
        below about d/1000 at the confining pressure.
    :param consolidationMu: friction coefficient during the consolidation (0: a dense sample, the
        usual way to prepare one; ``mu``: a looser one).
    :param density: grain density (the authors': 1).
    :param damping: YADE's numerical damping (both phases).
    :param gain: servo gain (fraction of the force error corrected per step, 0 < gain <= 1).
    :param integralGain: integral action of the servo during the shear: per update, this fraction
        of the proportional speed is added to a running integral speed (0: proportional only).
    :param wallSpeed: largest wall speed of the servo.
    :param tolerance: relative stress error accepted at the end of the consolidation.
    :param consolidationTime: longest consolidation.
    :param servoPeriod: steps between servo updates.
    :param samples: records of the shear (one about every ``maxStrain / samples`` of strain, on a
        servo update).
    :param wallRadius: spheroradius of the wall plates.
    :param safety: time-step safety factor (:func:`spheropoly.timeStep`; 0.5: a quarter of the
        leap-frog's bound counting every contact of the most loaded grain in parallel; at 64
        grains halving it moves the friction angle less than the seeds do:
        doc/experiments/triaxial.md, Quasi-static results); ``dt`` > 0 overrides.
    :param seed: seed of the random grain orientations.
    """

    def __init__(self, aspect=0.3, n=64, volume=0.3, pressure=100.0, path='compression', strainRate=0.05, inertialNumber=0.0, maxStrain=0.15, kn=1e4, ks=8e3,
                 mu=0.25, consolidationMu=0.0, en=0.3, kappa=0.0, density=1.0, damping=0.2, gain=0.5, integralGain=0.05, wallSpeed=0.5, tolerance=0.02,
                 consolidationTime=4.0, servoPeriod=5, samples=3000, wallRadius=0.05, safety=0.5, dt=0.0, seed=1, contactSet='unique', loadedFraction=0.05,
                 quiet=False):
        common.setParameters(
            self, locals(), {
                '>0': 'volume pressure strainRate kn wallSpeed tolerance consolidationTime wallRadius density',
                '>=0': 'inertialNumber ks kappa mu consolidationMu dt',
                '(0,1]': 'aspect en gain safety',
                '[0,1)': 'damping loadedFraction',
                '[0,1]': 'integralGain',
                '(0,0.9]': 'maxStrain',
                'int>=8': 'n',
                'int>=1': 'servoPeriod',
                'int>=10': 'samples',
                'int>=0': 'seed'
            }, choices=dict(path=PATHS, contactSet=CONTACT_SETS))
        self.integralGainShear = self.integralGain
        self.quiet = bool(quiet)
        self.built = False
        self.records, self.nextRecord = [], 0.0

    # ------------------------------------------------------------ scene
    def build(self):
        """Reset the scene; grains on a loose grid with random orientations, six wall plates
        around it; engines, servo and time step."""
        O.reset()
        self.records, self.nextRecord = [], 0.0
        # grains get the friction of the phase; the walls are frictionless (lubricated platens), so
        # that they carry normal stress only: mu comes from the materials, tan(min(phi1, phi2))
        mat = FrictMat(density=self.density, frictionAngle=math.atan(self.consolidationMu), label='grain')
        O.materials.append(mat)
        wallMat = FrictMat(density=self.density, frictionAngle=0.0, label='wall')
        O.materials.append(wallMat)
        probe = spheropoly.yermisFromAspect(self.aspect, self.volume)
        self.span = 2 * probe.shape.boundingRadius
        self.grainMass = probe.state.mass
        if self.inertialNumber > 0:  # I = rate d sqrt(rho / p)
            self.strainRate = self.inertialNumber / (self.span * math.sqrt(self.density / self.pressure))
        self.cost = dict(consolidationSteps=0, shearSteps=0, consolidationTime=0.0, shearTime=0.0)
        # contact stiffness: as given, or from the stiffness number kappa = kn / (p d)
        if self.kappa > 0:
            self.knUsed = self.kappa * self.pressure * self.span
            self.ksUsed = self.ks * self.knUsed / self.kn
        else:
            self.knUsed, self.ksUsed = self.kn, self.ks
        nx = max(2, int(math.floor(self.n**(1.0 / 3.0) + 1e-9)))
        nz = int(math.ceil(self.n / float(nx * nx)))
        pitch = 1.02 * self.span
        half = [nx * pitch / 2, nx * pitch / 2, nz * pitch / 2]
        masks, grainMask = common.boundaryMasks(6)
        rnd = common.rng(self.seed)
        self.grainIds = []
        k = 0
        for l in range(nz):
            for i in range(nx):
                for j in range(nx):
                    if k == self.n:
                        break
                    c = (-half[0] + pitch * (i + 0.5), -half[1] + pitch * (j + 0.5), -half[2] + pitch * (l + 0.5))
                    g = spheropoly.yermisFromAspect(self.aspect, self.volume, center=c, orientation=common.randomOrientation(rnd), mask=grainMask, material=mat)
                    self.grainIds.append(O.bodies.append(g))
                    k += 1
        self.grainSet = set(self.grainIds)
        r = self.wallRadius
        size = 3 * max(half)
        self.walls = []  # (id, axis, side)
        for axis in range(3):
            for side in (-1, 1):
                u, v = (axis + 1) % 3, (axis + 2) % 3
                pts = []
                for a, b in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
                    p = [0.0, 0.0, 0.0]
                    p[u], p[v] = a * size, b * size
                    pts.append(tuple(p))
                center = [0.0, 0.0, 0.0]
                center[axis] = side * (half[axis] + r)
                w = spheropoly.polygon(pts, r, center=center, fixed=True, mask=masks[len(self.walls)], material=wallMat, color=(0.5, 0.5, 0.6))
                self.walls.append((O.bodies.append(w), axis, side))
        O.engines = spheropoly.engines(gravity=(0, 0, 0), damping=self.damping, contactSet=self.contactSet, kn=self.knUsed, ks=self.ksUsed, en=self.en)
        common.insertBeforeNewton(common.callback(self._servo, self.servoPeriod, label='triaxialServo'))
        O.dt = self.dt if self.dt > 0 else spheropoly.timeStep(safety=self.safety)
        self.targets = [self.pressure] * 6
        self.driven = {}  # wall index -> inward true strain rate of its axis (strain-controlled walls)
        self.standing = set()  # wall indices held in place
        self.constantMeanStress = False  # the lateral walls' target follows (3 p - sigma_z)/2
        self.feedForward = {}  # servo-controlled wall index -> inward strain rate added to the servo's speed
        self.integral = {}  # servo-controlled wall index -> integral part of its speed
        self.integralGain = 0.0  # fraction of the proportional speed added to the integral per update (shear only)
        self.recording = False
        self.built = True
        return self

    # ------------------------------------------------------------ measurement
    def dimensions(self):
        """Sample lengths along x, y, z between the wall surfaces."""
        pos = {(a, s): O.bodies[i].state.pos[a] for i, a, s in self.walls}
        r = self.wallRadius
        return [pos[(a, 1)] - pos[(a, -1)] - 2 * r for a in range(3)]

    def wallStresses(self):
        """Per wall (order of ``self.walls``): compressive stress, feature contacts, loaded area and
        the summed viscous damping coefficient of its contacts."""
        L = self.dimensions()
        out = []
        for i, a, s in self.walls:
            area = L[(a + 1) % 3] * L[(a + 2) % 3]
            f = O.forces.f(i)[a] * s
            nc, gamma = 0, 0.0
            for inter in O.bodies[i].intrs():
                if inter.isReal:
                    nc += inter.geom.nContacts
                    gamma += inter.phys.gammaN * inter.geom.nContacts
            out.append((f / area, nc, area, gamma))
        return out

    def deepestOverlap(self):
        """The largest feature-contact depth (overlap of the dilated shapes) among the grains now,
        over the grain's bounding diameter."""
        deepest = 0.0
        grains = self.grainSet
        for inter in O.interactions:
            if inter.isReal and inter.id1 in grains and inter.id2 in grains and len(inter.geom.depths):
                deepest = max(deepest, max(inter.geom.depths))
        return deepest / self.span

    def stresses(self):
        """Mean stress of each axis (average of its two walls)."""
        w = self.wallStresses()
        return [0.5 * (w[2 * a][0] + w[2 * a + 1][0]) for a in range(3)]

    def _servo(self):
        w = self.wallStresses()
        L = self.dimensions()
        if self.constantMeanStress:  # the lateral walls carry what the axial stress leaves of 3 p
            sz = 0.5 * (w[4][0] + w[5][0])
            for k in range(4):
                self.targets[k] = 0.5 * (3 * self.pressure - max(0.0, sz))
        for k, (i, a, s) in enumerate(self.walls):
            b = O.bodies[i]
            if k in self.driven:
                v = Vector3(0, 0, 0)
                v[a] = -s * self.driven[k] * L[a]
                b.state.vel = v
                continue
            if k in self.standing:
                b.state.vel = Vector3(0, 0, 0)
                continue
            sigma, nc, area, gamma = w[k]
            # the wall meets stiffness K and viscous damping gamma: a speed v changes its force by
            # (K dt + gamma) v within a step, so this speed corrects the fraction gain of the error
            K = self.knUsed * max(nc, 1)
            speed = self.gain * (self.targets[k] - sigma) * area / (K * O.dt + gamma)
            speed = max(-self.wallSpeed, min(self.wallSpeed, speed))
            if self.integralGain > 0:
                # integral action: the viscous term makes the proportional servo lag by a stress
                # error proportional to the speed the wall needs; the sum of past corrections
                # supplies that speed
                self.integral[k] = max(-self.wallSpeed, min(self.wallSpeed, self.integral.get(k, 0.0) + self.integralGain * speed))
                speed += self.integral[k]
            if k in self.feedForward:  # plus the speed of the expected deformation (inward strain rate x length)
                speed += self.feedForward[k] * L[a]
            v = Vector3(0, 0, 0)
            v[a] = -s * speed  # positive speed: inwards
            b.state.vel = v
        if self.recording and O.time >= self.nextRecord:
            self._record(w)

    def _record(self, w):
        L = self.dimensions()
        sig = [0.5 * (w[2 * a][0] + w[2 * a + 1][0]) for a in range(3)]
        self.records.append([O.time] + L + sig + [sum(x[1] for x in w), min(x[0] for x in w)])
        self.nextRecord = O.time + self.maxStrain / (self.strainRate * self.samples)

    # ------------------------------------------------------------ phases
    def _quiet(self):
        ek = sum(0.5 * O.bodies[i].state.mass * O.bodies[i].state.vel.squaredNorm() for i in self.grainIds)
        # against the elastic energy of one contact carrying the force p span^2
        scale = (self.pressure * self.span**2)**2 / (2 * self.knUsed)
        return ek, ek < 1e-3 * scale * len(self.grainIds)

    def consolidate(self):
        """Servo all six walls to the confining pressure until every stress is within tolerance and
        the grains are quiet (or consolidationTime). Records the reference lengths L0."""
        if not self.built:
            raise RuntimeError('Triaxial: call build() first')
        self.recording = False
        prog = common.Progress('triaxial consolidation', quiet=self.quiet)
        clock, iter0 = time.time(), O.iter
        chunk = max(self.servoPeriod, int(0.02 / O.dt) // self.servoPeriod * self.servoPeriod)
        t0 = O.time
        redone = False
        while True:
            O.run(chunk, True)
            w = self.wallStresses()
            err = max(abs(x[0] / self.pressure - 1) for x in w)
            ek, quiet = self._quiet()
            prog((O.time - t0) / self.consolidationTime, 'max stress error %.1f %%, kinetic %.3g' % (100 * err, ek))
            if not redone and O.time - t0 > 0.3 * self.consolidationTime:
                O.dt = self.dt if self.dt > 0 else spheropoly.timeStep(safety=self.safety)  # dense now: count the contacts
                redone = True
            if (err < self.tolerance and quiet) or O.time - t0 > self.consolidationTime:
                break
        self.consolidated = err < self.tolerance
        self.consolidationError = err
        if self.dt <= 0:
            O.dt = spheropoly.timeStep(safety=self.safety)
        self.L0 = self.dimensions()
        self.cost['consolidationSteps'] += O.iter - iter0
        self.cost['consolidationTime'] += time.time() - clock
        self.porosity0 = 1 - self.volume * len(self.grainIds) / (self.L0[0] * self.L0[1] * self.L0[2])
        prog(1, 'done: stress error %.1f %%, porosity %.3f, dt %.3g' % (100 * err, self.porosity0, O.dt), force=True)

    def shear(self):
        """The shear phase, until the strain measure reaches maxStrain.

        * compression: the top wall moves down at the true strain rate ``strainRate``, the bottom wall
          stands, the four lateral walls keep the confining pressure; ends at axial strain maxStrain;
        * extension at constant mean stress: the top wall moves up at the true strain rate
          ``strainRate``, the bottom wall stands, and the four lateral walls are servo-controlled to
          sigma_x = sigma_y = (3 p - sigma_z)/2 (on top of the speed that keeps the volume
          constant), so that p stays at the confining pressure while sigma_z falls; ends at
          deviatoric strain maxStrain;
        * extension by unloading: the same with the lateral walls at the confining pressure.
        """
        setFriction(self.mu, self.grainIds)
        clock, iter0 = time.time(), O.iter
        # wall indices: 0 x-, 1 x+, 2 y-, 3 y+, 4 z- (bottom), 5 z+ (top)
        ext = self.path in EXTENSIONS
        self.integral = {}
        self.integralGain = self.integralGainShear
        self.driven = {5: -self.strainRate if ext else self.strainRate}
        self.standing = {4}
        if ext:
            self.constantMeanStress = self.path == 'extension'
            # each lateral wall follows the axial extension at constant volume (its axis shortens at
            # half the axial rate, shared by its two walls); the servo corrects for dilation and stress
            self.feedForward = {k: 0.25 * self.strainRate for k in range(4)}
        self.recording = True
        self.records = []
        self._record(self.wallStresses())
        prog = common.Progress('triaxial %s a=%.2f p=%g' % (self.path, self.aspect, self.pressure), quiet=self.quiet)
        chunk = max(self.servoPeriod, int(0.02 / O.dt) // self.servoPeriod * self.servoPeriod)
        self.maxOverlap = 0.0
        while True:
            O.run(chunk, True)
            self.maxOverlap = max(self.maxOverlap, self.deepestOverlap())
            row = self.analysis(last=True)
            e = row['epsD'] if ext else abs(math.log(self.dimensions()[2] / self.L0[2]))
            prog(e / self.maxStrain,
                 '%s strain %.4f  q/p %.3f  p/p0 %.3f  eps_v %.4f' % ('deviatoric' if ext else 'axial', e, row['eta'], row['p'] / self.pressure, row['epsV']))
            if e >= self.maxStrain:
                break
        self.recording = False
        self.constantMeanStress = False
        self.feedForward = {}
        self.integralGain = 0.0
        self.cost['shearSteps'] += O.iter - iter0
        self.cost['shearTime'] += time.time() - clock
        prog(1, 'done', force=True)

    # ------------------------------------------------------------ analysis
    def curves(self, last=False):
        """numpy arrays of the shear phase: time, eps (3 axes, compression positive), eps_v
        (dilation positive), eps_d, sigma (3 axes), p, q, eta = |q|/p, wall contacts (with
        ``last``: of the latest record only)."""
        import numpy as np
        r = np.array(self.records[-1:] if last else self.records)
        t, L, sig = r[:, 0], r[:, 1:4], r[:, 4:7]
        eps = -np.log(L / np.array(self.L0))
        epsV = -eps.sum(axis=1)
        epsD = 2.0 / 3.0 * np.abs(eps[:, 2] - 0.5 * (eps[:, 0] + eps[:, 1]))
        p = sig.mean(axis=1)
        q = sig[:, 2] - 0.5 * (sig[:, 0] + sig[:, 1])
        return dict(time=t, eps=eps, epsV=epsV, epsD=epsD, sigma=sig, p=p, q=q, eta=np.abs(q) / p, contacts=r[:, 7], minWall=r[:, 8])

    def analysis(self, last=False):
        """Key numbers. With ``last``: the latest eta and eps_v only. Otherwise: peak eta (M) and
        the friction angle phi from it, the critical-state eta (mean over the last 20 % of the
        strain), the dilatancy ratio D (slope of eps_v against eps_d from the minimum of eps_v over
        the next ``0.05`` of eps_d, least squares) and psi, the error of the servo-controlled
        stress, the inertial number and the cost (steps, wall time).

        Peak and critical-state eta count only the states in which every wall carries at least
        ``loadedFraction`` of the confining pressure (``loadedShare``: the share of such states
        after the first 10 % of the shear); with none, phi and phiCritical are nan."""
        import numpy as np
        c = self.curves(last)
        if last:
            return dict(eta=float(c['eta'][-1]), epsV=float(c['epsV'][-1]), epsD=float(c['epsD'][-1]), p=float(c['p'][-1]))
        eta, epsD, epsV = c['eta'], c['epsD'], c['epsV']
        loaded = c['minWall'] >= self.loadedFraction * self.pressure
        ext = self.path in EXTENSIONS
        nan = float('nan')

        def angle(m):
            if math.isnan(m):
                return nan
            s = 3 * m / (6 - m) if ext else 3 * m / (6 + m)
            return math.degrees(math.asin(min(1.0, s)))

        k = int(np.argmax(np.where(loaded, eta, -1.0))) if loaded.any() else 0
        M = float(eta[k]) if loaded.any() else nan
        phi = angle(M)
        late = (epsD >= 0.8 * epsD[-1]) & loaded
        etaCrit = float(eta[late].mean()) if late.any() else nan
        m = int(np.argmin(epsV))
        sel = (epsD >= epsD[m]) & (epsD <= epsD[m] + 0.05)
        D = float(np.polyfit(epsD[sel], epsV[sel], 1)[0]) if sel.sum() >= 3 and np.ptp(epsD[sel]) > 0 else float('nan')
        if math.isnan(D):
            psi = float('nan')
        else:
            s = 3 * D / (6 - D) if ext else 3 * D / (6 + D)
            psi = math.degrees(math.asin(max(-1.0, min(1.0, s))))
        phiCrit = angle(etaCrit)
        # the servo-controlled stresses: the mean stress at constant p, the lateral ones otherwise
        held = c['p'][:, None] if self.path == 'extension' else c['sigma'][:, :2]
        after = len(held) // 10
        dev = np.abs(held[after:] / self.pressure - 1)
        sz = c['sigma'][after:, 2] / self.pressure
        steps = self.cost['consolidationSteps'] + self.cost['shearSteps']
        wall = self.cost['consolidationTime'] + self.cost['shearTime']
        return dict(aspect=self.aspect, pressure=self.pressure, path=self.path, n=len(self.grainIds), porosity0=self.porosity0, peakEta=M,
                    epsDAtPeak=float(epsD[k]), phi=phi, criticalEta=etaCrit, phiCritical=phiCrit, dilatancy=D, psi=psi, epsVMin=float(epsV[m]),
                    epsVEnd=float(epsV[-1]), servoError=float(dev.max()), meanServoError=float(dev.mean()), sigmaZMin=float(sz.min()),
                    sigmaZMax=float(sz.max()), consolidationError=self.consolidationError, dt=O.dt, safety=self.safety if self.dt <= 0 else 0.0,
                    strainRate=self.strainRate, kn=self.knUsed, kappa=self.knUsed / (self.pressure * self.span), span=self.span, maxOverlap=self.maxOverlap,
                    seed=self.seed, inertialNumber=self.strainRate * self.span * math.sqrt(self.density / self.pressure),
                    loadedShare=float(loaded[after:].mean()), minWallStress=float(c['minWall'][after:].min() / self.pressure), bodies=len(O.bodies),
                    threads=O.numThreads, steps=steps, shearSteps=self.cost['shearSteps'], wallTime=wall, msPerStep=1e3 * wall / max(steps, 1))

    def tag(self):
        return runTag(self.path, self.aspect, self.pressure, len(self.grainIds), self.seed)

    def write(self, folder):
        """Write <folder>/triaxial_<tag>.csv (the shear-phase curves) and return its path."""
        c = self.curves()
        rows = []
        for k in range(len(c['time'])):
            rows.append([c['time'][k]] + list(c['eps'][k]) + [c['epsV'][k], c['epsD'][k]] + list(c['sigma'][k]) +
                        [c['p'][k], c['q'][k], c['eta'][k], int(c['contacts'][k]), c['minWall'][k]])
        path = os.path.join(folder, 'triaxial_%s.csv' % self.tag())
        common.writeCSV(
            path,
            ['time', 'eps_x', 'eps_y', 'eps_z', 'eps_v', 'eps_d', 'sigma_x', 'sigma_y', 'sigma_z', 'p', 'q', 'q_over_p', 'wall_contacts', 'min_wall_stress'],
            rows)
        return path


def runTag(path, aspect, pressure, n, seed):
    """The name of a test's files (triaxial_<tag>.csv, triaxial_<tag>_bodies.png)."""
    return '%s_a%.2f_p%g_n%d_s%d' % (path, aspect, pressure, n, seed)


def setFriction(mu, ids):
    """Give the bodies ``ids`` (which share one material) the friction coefficient ``mu``: their
    material (new contacts) and the existing contacts among them."""
    ids = set(ids)
    O.bodies[next(iter(ids))].material.frictionAngle = math.atan(mu)
    for i in O.interactions:
        if i.isReal and i.id1 in ids and i.id2 in ids:
            i.phys.tangensOfFrictionAngle = float(mu)


def plotFigure4(runs, summary, path, aspect=None):
    """A figure like the paper's Fig. 4: q/p, eps_v and the axial and mean stresses (over the
    confining pressure) against eps_d for the runs at ``aspect`` (default: the first run's), and the
    peak and critical-state friction angles and the dilatancy angle against the aspect ratio (mean
    over the confining pressures, error bars: their spread, min to max)."""
    import numpy as np
    plt = common.pyplot()
    fig, ax = plt.subplots(2, 3, figsize=(14, 8))
    if aspect is None and runs:
        aspect = runs[0][0]['aspect']
    for res, c in runs:
        if abs(res['aspect'] - aspect) > 1e-9:
            continue
        label = '%s p=%g' % ({'compression': 'comp', 'extension': 'ext p', 'extensionUnloading': 'ext unl'}[res['path']], res['pressure'])
        style = {'compression': '-', 'extension': '--'}.get(res['path'], ':')
        line, = ax[0, 0].plot(c['epsD'], c['eta'], style, label=label)
        ax[0, 1].plot(c['epsD'], c['epsV'], style, label=label, color=line.get_color())
        ax[0, 2].plot(c['epsD'], c['sigma'][:, 2] / res['pressure'], style, label='$\\sigma_z/p_0$ ' + label, color=line.get_color())
        ax[0, 2].plot(c['epsD'], c['p'] / res['pressure'], ':', label='$p/p_0$ ' + label, color=line.get_color())
    ax[0, 0].axhline(1.5, color='grey', lw=0.8, ls=':')
    ax[0, 0].set_ylabel('$|q|/p$ (dotted: 1.5, extension with $\\sigma_z$ = 0)')
    ax[0, 0].set_title('yermis, aspect ratio %.2f' % aspect)
    ax[0, 1].set_ylabel('volumetric strain $\\epsilon_v$ (dilation > 0)')
    ax[0, 2].set_ylabel('stress / confining pressure')
    ax[0, 2].set_yscale('log')
    for a in ax[0]:
        a.set_xlabel('deviatoric strain $\\epsilon_d$')
        a.grid(alpha=0.3)
        a.legend(fontsize=7)
    for col, key, name in ((0, 'phi', 'peak friction angle $\\phi$ [deg]'), (1, 'phiCritical', 'critical-state friction angle [deg]'),
                           (2, 'psi', 'dilatancy angle $\\psi$ [deg]')):
        for pathName, marker in (('compression', 'o-'), ('extension', 's--'), ('extensionUnloading', '^:')):
            rows = [r for r in summary if r['path'] == pathName and not math.isnan(r[key])]
            alphas = sorted(set(r['aspect'] for r in rows))
            if not alphas:
                continue
            mean = [np.mean([r[key] for r in rows if r['aspect'] == a]) for a in alphas]
            lo = [m - min(r[key] for r in rows if r['aspect'] == a) for a, m in zip(alphas, mean)]
            hi = [max(r[key] for r in rows if r['aspect'] == a) - m for a, m in zip(alphas, mean)]
            ax[1, col].errorbar(alphas, mean, yerr=[lo, hi], fmt=marker, capsize=3, label=pathName)
        ax[1, col].set_xlabel('aspect ratio $\\alpha$')
        ax[1, col].set_ylabel(name)
        ax[1, col].grid(alpha=0.3)
        ax[1, col].legend(fontsize=8)
    ax[1, 0].set_title('Drucker-Prager friction angle at the peak of $|q|/p$')
    ax[1, 1].set_title('at the critical state (last 20 % of the strain)')
    ax[1, 2].set_title('dilatancy angle (after the minimum of $\\epsilon_v$)')
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def run(out='', aspects=(0.3, ), pressures=(100.0, ), paths=PATHS, picture=False, **kw):
    """One test per (aspect, pressure, path) with the parameters ``kw`` of :class:`Triaxial`; writes
    each run's CSV, triaxial_summary.csv (one line per run: :meth:`Triaxial.analysis`) and
    triaxial.png (like Fig. 4) into ``out`` (default out/triaxial-<date>); with ``picture``, also
    triaxial_<tag>_bodies.png (:meth:`Triaxial.tag`), the sample at the end of the shear between its
    translucent walls (:func:`spheropoly.picture`). Returns the summary."""
    aspects = common.numbers(aspects, 'aspects', check=lambda v, n: common.inRange(v, n, 0, 1, loOpen=True))
    pressures = common.numbers(pressures, 'pressures')
    if isinstance(paths, str):
        paths = tuple(s for s in paths.split(',') if s)
    for p in paths:
        common.choice(p, 'paths', PATHS)
    folder = common.outputDir('triaxial', out)
    runs, summary = [], []
    for a in aspects:
        for p in pressures:
            for path in paths:
                t = Triaxial(aspect=a, pressure=p, path=path, **kw)
                t.build()
                t.consolidate()
                t.shear()
                t.write(folder)
                if picture:
                    png = os.path.join(folder, 'triaxial_%s_bodies.png' % t.tag())
                    print('triaxial: picture %s' % spheropoly.picture(png, size=(480, 480), color='id', fixedOpacity=0.1, fit='moving', zoom=0.9,
                                                                      title='%s, aspect %.2f, p = %g: end of the shear' % (path, a, p)))
                res = t.analysis()
                summary.append(res)
                runs.append((res, t.curves()))
                print('triaxial: %s a=%.2f p=%g: peak q/p %.3f (phi %.1f deg), critical q/p %.3f (phi %.1f deg), D %.3f (psi %.1f deg), '
                      'sigma_z/p %.2f..%.2f, servo error %.1f %% (mean %.1f %%), all walls loaded in %.0f %% of the states; '
                      'I = %.2g; %d bodies, %d steps, %.0f s (%.2f ms/step)' %
                      (path, a, p, res['peakEta'], res['phi'], res['criticalEta'], res['phiCritical'], res['dilatancy'], res['psi'], res['sigmaZMin'],
                       res['sigmaZMax'], 100 * res['servoError'], 100 * res['meanServoError'], 100 * res['loadedShare'], res['inertialNumber'], res['bodies'],
                       res['steps'], res['wallTime'], res['msPerStep']))
                keys = sorted(summary[0])  # after every test: a stopped sweep keeps what it ran
                common.writeCSV(os.path.join(folder, 'triaxial_summary.csv'), keys, [[r[k] for k in keys] for r in summary])
    plotFigure4(runs, summary, os.path.join(folder, 'triaxial.png'), aspect=aspects[0])
    return summary


def readRun(path):
    """The shear-phase curves of a test from its CSV (:meth:`Triaxial.write`), as :meth:`Triaxial.curves` gives them."""
    import numpy as np
    c = common.readCSV(path)
    f = {k: np.asarray(v, dtype=float) for k, v in c.items()}
    return dict(time=f['time'], eps=np.stack([f['eps_x'], f['eps_y'], f['eps_z']],
                                             axis=1), epsV=f['eps_v'], epsD=f['eps_d'], sigma=np.stack([f['sigma_x'], f['sigma_y'], f['sigma_z']], axis=1),
                p=f['p'], q=f['q'], eta=f['q_over_p'], contacts=f['wall_contacts'], minWall=f['min_wall_stress'])


def groupRuns(rows, keys=('path', 'aspect', 'n', 'inertialNumber', 'safety'), fields=('phi', 'phiCritical', 'psi', 'peakEta', 'criticalEta')):
    """Group summary rows (dicts of :meth:`Triaxial.analysis`) by ``keys`` and give, per group and
    field, the runs, mean, sample standard deviation, min and max over the runs whose value is a
    number (seeds and pressures of one group are its spread). Returns a list of dicts sorted by the
    keys; ``runs`` counts every row of the group, ``<field>_runs`` those with a number."""
    groups = {}
    for r in rows:
        groups.setdefault(tuple(r[k] for k in keys), []).append(r)
    out = []
    for key in sorted(groups):
        g = groups[key]
        d = dict(zip(keys, key))
        d['runs'] = len(g)
        for f in fields:
            v = [float(r[f]) for r in g if not math.isnan(float(r[f]))]
            m = sum(v) / len(v) if v else float('nan')
            sd = math.sqrt(sum((x - m)**2 for x in v) / (len(v) - 1)) if len(v) > 1 else float('nan')
            d.update({f + '_runs': len(v), f: m, f + '_sd': sd, f + '_min': min(v) if v else float('nan'), f + '_max': max(v) if v else float('nan')})
        out.append(d)
    return out
