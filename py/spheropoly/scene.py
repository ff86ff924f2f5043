# encoding: utf-8
"""Engines and time step of a spheropolytope scene."""
import math
import warnings

from yade.minieigenHP import Vector3

from yade.wrapper import (Omega, ForceResetter, InsertionSortCollider, InteractionLoop, NewtonIntegrator, Bo1_SpheroPoly_Aabb, Bo1_Sphere_Aabb,
                          Bo1_Wall_PeriodicAabb, Bo1_Facet_Aabb, Bo1_Box_Aabb, Ig2_SpheroPoly_SpheroPoly_SpheroPolyGeom, Ig2_Sphere_SpheroPoly_SpheroPolyGeom,
                          Ig2_Wall_SpheroPoly_SpheroPolyGeom, Ig2_Facet_SpheroPoly_SpheroPolyGeom, Ip2_FrictMat_FrictMat_SpheroPolyPhys,
                          Law2_SpheroPolyGeom_SpheroPolyPhys_CundallStrack, InteractionBalancer, SpheroPolyCollider, SpheroPolyInteractionLoop, SpheroPoly,
                          Sphere, SpheroPolyPhys)

O = Omega()

_CONTACT_SETS = ('unique', 'paper', 'voronoi')


def _smallestRadius():
    radii = [b.shape.radius for b in O.bodies if isinstance(b.shape, (SpheroPoly, Sphere))]
    return min(radii) if radii else None


# The pairs of body kinds that engines() makes contacts for, and with which functors: a
# spheropolytope against every kind (the functors of this plugin); YADE's spheres against each
# other and the boundaries (YADE's ScGeom functors, withSpheres). Static boundaries (Wall, Facet,
# Box) need no functor between themselves as long as neither body of the pair is dynamic.
_KINDS = ('SpheroPoly', 'Sphere', 'Wall', 'Facet', 'Box')


def _pair(a, b):
    return tuple(sorted((a, b), key=_KINDS.index))


def _covered(withSpheres):
    pairs = {_pair('SpheroPoly', k) for k in ('SpheroPoly', 'Sphere', 'Wall', 'Facet')}
    if withSpheres:
        pairs |= {_pair('Sphere', k) for k in ('Sphere', 'Wall', 'Facet', 'Box')}
    return pairs


def _uncoveredPairs(withSpheres):
    """The pairs of body kinds in O.bodies that can meet (two bodies, one of them dynamic) and that
    no functor of engines(withSpheres=...) covers: [(kind, kind, body id, body id)]."""
    first, firstDynamic = {}, {}  # kind -> a body id; a dynamic body id
    count, dynamic = {}, {}
    for b in O.bodies:
        if b is None or b.shape is None or b.isClump:
            continue
        k = type(b.shape).__name__
        count[k] = count.get(k, 0) + 1
        first.setdefault(k, b.id)
        if b.dynamic:
            dynamic[k] = dynamic.get(k, 0) + 1
            firstDynamic.setdefault(k, b.id)
    covered = _covered(withSpheres)
    kinds = sorted(count, key=lambda k: _KINDS.index(k) if k in _KINDS else len(_KINDS))
    out = []
    for i, a in enumerate(kinds):
        for b in kinds[i:]:
            if a == b:
                meet = count[a] >= 2 and dynamic.get(a, 0) >= 1
            else:
                meet = dynamic.get(a, 0) >= 1 or dynamic.get(b, 0) >= 1
            if not meet or (a in _KINDS and b in _KINDS and _pair(a, b) in covered):
                continue
            ida = firstDynamic.get(a, first[a])
            idb = firstDynamic.get(b, first[b]) if a != b else next(x.id for x in O.bodies
                                                                    if x is not None and x.shape is not None and type(x.shape).__name__ == a and x.id != ida)
            out.append((a, b, ida, idb))
    return out


def engines(gravity=(0, 0, -9.81), damping=0.0, contactSet='unique', kn=None, ks=None, mu=None, en=None, gammaN=None, resetSprings=True, verletDist=None,
            withSpheres=True, balancePeriod=200, spinSteps=50):
    """The engine list of a spheropolytope scene, to assign to ``O.engines``; every engine and
    the law functors carry a label (``O.labeledEngine(label)``, or the label as a name in scripts)::

        ForceResetter ('forceResetter'),
        SpheroPolyCollider ('collider'; SpheroPoly, Sphere, Wall, Facet, Box bounds),
        SpheroPolyInteractionLoop ('interactionLoop'; YADE's InteractionLoop, the law's forces
                         summed per thread;
                         Ig2 for SpheroPoly against SpheroPoly, Sphere, Wall and Facet;
                         Ip2_FrictMat_FrictMat_SpheroPolyPhys ('spheroPolyIp2');
                         the multi-contact Law2 ('spheroPolyLaw');
                         with withSpheres, YADE's ScGeom functors for Sphere against Sphere, Wall,
                         Facet and Box, with Law2_ScGeom_FrictPhys_CundallStrack ('sphereLaw')
                         and, for damped contacts, Law2_ScGeom_ViscElPhys_Basic ('sphereDampedLaw')),
        InteractionBalancer ('balancer'; OpenMP threads only; absent if balancePeriod is 0),
        NewtonIntegrator ('newton'; exactAsphericalRot=True)

    The pairs of body kinds now in ``O.bodies`` that can meet (two bodies, one of them dynamic)
    must all be covered: a pair that no functor handles (a Box against a SpheroPoly, YADE spheres
    with ``withSpheres=False``, a shape of another kind) raises ValueError naming the pair and two
    of its bodies, as does a body that no functor can handle (a SpheroPoly without geometry, a
    Facet of zero area, a Sphere of radius <= 0, a Wall in a sheared periodic cell; see
    :yref:`SpheroPolyInteractionLoop.checkBodies`).

    :param gravity: gravity vector.
    :param damping: YADE's non-viscous damping of NewtonIntegrator (0: none).
    :param contactSet: ``'unique'`` (default: each physical contact once, by inclusion-exclusion
        over the feature pairs; continuous potential, conserves energy), ``'paper'`` (the published
        sum, duplicates included; continuous too) or ``'voronoi'`` (count-once rules
        by Voronoi regions, for comparison: its terms appear at finite depth and elastic collisions
        gain energy).
        See doc/contact-model.md.
    :param kn, ks, mu, en, gammaN: contact parameters (see
        :yref:`Ip2_FrictMat_FrictMat_SpheroPolyPhys`); None: from the materials. They hold for
        every pair, YADE's spheres included: a damped pair of spheres (``en`` < 1 or ``gammaN``
        given) gets YADE's linear spring-dashpot, :yref:`Law2_ScGeom_ViscElPhys_Basic`, with the
        same kn, ks, mu and normal dashpot (from ``en`` with the pair's reduced mass).
    :param resetSprings: Cundall reset of a separated contact's spring (False: the paper's code).
    :param verletDist: how far bounds are enlarged [m]; default: 0.1 x the smallest spheroradius of
        the bodies already in the scene (so add bodies first, or give it).
    :param withSpheres: also dispatch YADE's own spheres against each other and against walls,
        facets and boxes (YADE's Ig2_*_Sphere_ScGeom functors) when True.
    :param spinSteps: a spinning body's box covers the rotation of this many steps at its present
        angular velocity (:yref:`SpheroPolyCollider`, which runs again when a body has turned
        further); None: YADE's :yref:`InsertionSortCollider`, with the boxes of the bodies'
        bounding spheres (valid in every orientation: more pairs of boxes overlap).
    :param balancePeriod: steps between two reorders of the interaction container by
        :yref:`InteractionBalancer`, which spreads the pairs' work evenly along it for the OpenMP
        loop (inactive on one thread: the results there stay those of a run without it); 0: no
        balancer.

    In a periodic cell, a floor bigger than the period (a plate, ``utils.wall``; the Wall bounds
    come from :yref:`Bo1_Wall_PeriodicAabb`, finite there) needs
    ``O.labeledEngine('collider').allowBiggerThanPeriod = True``; the bodies on it must stay within its extent in
    unwrapped coordinates (doc/peers.md).

    The engines do not know the time step: set ``O.dt = spheropoly.timeStep()`` and, for a
    time step chosen by hand, call :func:`checkTimeStep` (it warns above the stable estimate).
    """
    if contactSet not in _CONTACT_SETS:
        raise ValueError("contactSet must be one of %s (got %r)" % (_CONTACT_SETS, contactSet))
    if verletDist is None:
        r = _smallestRadius()
        if r is None:
            raise ValueError('verletDist: no SpheroPoly or Sphere body in the scene yet to take a length from; '
                             'append the bodies first or give verletDist (e.g. 0.1 x the spheroradius)')
        verletDist = 0.1 * r
    if not (isinstance(verletDist, (int, float)) and math.isfinite(verletDist) and verletDist >= 0):
        raise ValueError('verletDist must be a finite length >= 0 (got %r)' % (verletDist, ))
    if isinstance(balancePeriod, bool) or not isinstance(balancePeriod, int) or balancePeriod < 0:
        raise ValueError('balancePeriod must be an integer number of steps >= 0 (got %r)' % (balancePeriod, ))
    SpheroPolyInteractionLoop.checkBodies('spheropoly.engines()')
    uncovered = _uncoveredPairs(withSpheres)
    if uncovered:
        a, b, ida, idb = uncovered[0]
        hint = (' (withSpheres=True covers YADE spheres)' if 'Sphere' in (a, b) and not withSpheres else '')
        raise ValueError('spheropoly.engines(): no contact functor for %s-%s pairs (e.g. bodies %d and %d): they would pass '
                         'through each other%s%s' %
                         (a, b, ida, idb, hint, '; also uncovered: ' + ', '.join('%s-%s' % p[:2] for p in uncovered[1:]) if len(uncovered) > 1 else ''))
    ip2 = Ip2_FrictMat_FrictMat_SpheroPolyPhys(label='spheroPolyIp2')
    for name, value in (('kn', kn), ('ks', ks), ('mu', mu), ('en', en), ('gammaN', gammaN)):
        if value is not None:
            setattr(ip2, name, float(value))
    ig2 = [
        Ig2_SpheroPoly_SpheroPoly_SpheroPolyGeom(contactSet=contactSet),
        Ig2_Sphere_SpheroPoly_SpheroPolyGeom(contactSet=contactSet),
        Ig2_Wall_SpheroPoly_SpheroPolyGeom(),
        Ig2_Facet_SpheroPoly_SpheroPolyGeom(contactSet=contactSet)
    ]
    ip2s = [ip2]
    law2 = [Law2_SpheroPolyGeom_SpheroPolyPhys_CundallStrack(resetSprings=resetSprings, label='spheroPolyLaw')]
    if withSpheres:
        from yade.wrapper import (Ig2_Sphere_Sphere_ScGeom, Ig2_Wall_Sphere_ScGeom, Ig2_Facet_Sphere_ScGeom, Ig2_Box_Sphere_ScGeom,
                                  Law2_ScGeom_FrictPhys_CundallStrack, Law2_ScGeom_ViscElPhys_Basic)
        ig2 += [Ig2_Sphere_Sphere_ScGeom(), Ig2_Wall_Sphere_ScGeom(), Ig2_Facet_Sphere_ScGeom(), Ig2_Box_Sphere_ScGeom()]
        law2 += [Law2_ScGeom_FrictPhys_CundallStrack(label='sphereLaw'), Law2_ScGeom_ViscElPhys_Basic(label='sphereDampedLaw')]
    balancer = [InteractionBalancer(iterPeriod=balancePeriod, label='balancer')] if balancePeriod > 0 else []
    bo1s = [Bo1_SpheroPoly_Aabb(), Bo1_Sphere_Aabb(), Bo1_Wall_PeriodicAabb(), Bo1_Facet_Aabb(), Bo1_Box_Aabb()]
    if spinSteps is None:
        collider = InsertionSortCollider(bo1s, verletDist=verletDist, label='collider')
    else:
        collider = SpheroPolyCollider(bo1s, verletDist=verletDist, spinSteps=spinSteps, label='collider')
    return [
        ForceResetter(label='forceResetter'),
        collider,
        SpheroPolyInteractionLoop(ig2, ip2s, law2, label='interactionLoop'),
    ] + balancer + [
        NewtonIntegrator(gravity=gravity, damping=damping, exactAsphericalRot=True, label='newton'),
    ]


def _ip2():
    for e in O.engines:
        if isinstance(e, InteractionLoop):
            for f in e.physDispatcher.functors:
                if isinstance(f, Ip2_FrictMat_FrictMat_SpheroPolyPhys):
                    return f
    return None


def _stiffnessAndDamping(ip2, b):
    """(k, gamma) of one feature contact of body b: k = max(k_n, k_s) (a contact's stiffness
    matrix k_n n n^T + k_s (1 - n n^T) has that largest eigenvalue), gamma_n per contact (from en
    with the body's own mass as the pair's reduced mass, its upper bound)."""
    R = b.shape.radius
    E, nu = getattr(b.mat, 'young', math.nan), getattr(b.mat, 'poisson', math.nan)
    kn = ip2.kn if not math.isnan(ip2.kn) else E * R  # a contact with an equal body: harmonic mean = own stiffness
    if not math.isnan(ip2.ks):
        ks = ip2.ks
    elif not math.isnan(ip2.kn):
        ks = kn * nu if not math.isnan(nu) else 0.0
    else:
        ks = E * nu * R if not (math.isnan(E) or math.isnan(nu)) else 0.0
    m = b.state.mass
    if not math.isnan(ip2.gammaN):
        gamma = ip2.gammaN
    elif not math.isnan(ip2.en) and ip2.en < 1:
        le = math.log(ip2.en)
        gamma = 2 * (-le / math.sqrt(math.pi**2 + le * le)) * math.sqrt(kn * m)
    else:
        gamma = 0.0
    return max(kn, ks), max(gamma, ip2.gammaT)


def _leapFrogFactor(zeta):
    """The damped leap-frog's stable step relative to the undamped one: (sqrt(1 + zeta^2) - zeta)."""
    return math.sqrt(1 + zeta * zeta) - zeta


def timeStep(safety=0.1, contacts=None):
    """A stable time step for the spheropolytope bodies in ``O.bodies``::

        dt = safety * min over dynamic bodies and modes of (sqrt(1 + zeta^2) - zeta) / omega

    over the body's modes: translation, omega^2 = N k / m, and rotation about each principal axis
    i, omega^2 = N k r_i^2 / I_i, each with its damping ratio zeta = N gamma / (2 sqrt(N k M))
    (M = m, or I_i / r_i^2). m is the mass, I_i the principal moments, r_i the largest lever arm
    about axis i (farthest surface point from the axis), N the contact count of the body: the sum
    over its feature contacts of their positive weights (SpheroPolyGeom.weights; term i pushes with
    w_i k delta_i, so its stiffness is w_i k, and the negative-weight corrections of the count-once
    set only soften the body: the sum of the positive ones bounds its stiffness, where counting
    every term would count a crossing of two edges, with its two terms and their shared
    correction, twice), k = max(k_n, k_s) per contact (the tangential springs stiffen
    rotation as much as the normal ones, and more when k_s > k_n) and gamma the larger of the
    contact's normal and tangential dashpots (from ``en`` with the body's mass as the pair's
    reduced mass, its upper bound). The paper's rule, dt = 0.1 sqrt(m/k_n), ignores N, rotation,
    k_s and damping.

    (sqrt(1 + zeta^2) - zeta) 2 / omega is the leap-frog's stability bound with a viscous dashpot
    (velocity at the half step); safety = 1 gives half of it, the critical step this module
    compares against (:func:`checkTimeStep`).

    :param safety: fraction of that step (0.1 keeps the energy error of a collision well below 1 %).
    :param contacts: N; default: the contact count of the body above, and at
        least the number of its core vertices (capped at 8), so that a cube about to land flat is
        counted with its 4 vertices.
    """
    if not (isinstance(safety, (int, float)) and 0 < safety <= 1):
        raise ValueError('safety must be in (0, 1] (got %r)' % (safety, ))
    ip2 = _ip2()
    if ip2 is None:
        raise RuntimeError('timeStep: no Ip2_FrictMat_FrictMat_SpheroPolyPhys in O.engines (use spheropoly.engines())')
    counts = {}
    for i in O.interactions:
        if i.isReal and hasattr(i.geom, 'nContacts'):
            w = i.geom.weights
            n = sum(x for x in w if x > 0) if len(w) == i.geom.nContacts else i.geom.nContacts
            for bid in (i.id1, i.id2):
                counts[bid] = counts.get(bid, 0) + n
    best = math.inf
    for b in O.bodies:
        if b is None or not b.dynamic or not isinstance(b.shape, (SpheroPoly, Sphere)):
            continue
        R = b.shape.radius
        k, gamma = _stiffnessAndDamping(ip2, b)
        verts = list(b.shape.vertices) if isinstance(b.shape, SpheroPoly) else [Vector3(0, 0, 0)]
        N = contacts if contacts is not None else max(counts.get(b.id, 0), min(len(verts), 8), 1)
        modes = [b.state.mass]  # the inertia of each mode, per unit lever arm squared
        for axis in range(3):
            # Lever arm about principal axis `axis`: the farthest surface point from that axis
            # (vertices are stored in the principal frame).
            j, l = (axis + 1) % 3, (axis + 2) % 3
            r = max(math.hypot(v[j], v[l]) for v in verts) + R
            if b.state.inertia[axis] > 0:
                modes.append(b.state.inertia[axis] / (r * r))
        for M in modes:
            omega = math.sqrt(N * k / M)
            zeta = N * gamma / (2 * math.sqrt(N * k * M))
            best = min(best, _leapFrogFactor(zeta) / omega)
    if best == math.inf:
        raise RuntimeError('timeStep: no dynamic SpheroPoly or Sphere body in the scene')
    return safety * best


class TimeStepWarning(UserWarning):
    """O.dt is above the stable estimate of :func:`timeStep` (``safety=1``)."""


def checkTimeStep(dt=None):
    """Compare ``dt`` (default: ``O.dt``) with the critical step ``timeStep(safety=1)`` of the
    bodies and contacts now in the scene; warn (:class:`TimeStepWarning`) when it is larger, since
    the integration is then unstable (energy grows, bodies pass through each other). Call it after
    setting ``O.dt`` and whenever bodies, materials or ``kn`` change: :func:`engines` cannot check,
    as it does not know the time step. Returns ``dt / timeStep(safety=1)`` (above 1: unstable;
    :func:`timeStep`'s default ``safety=0.1`` gives 0.1).
    """
    if dt is None:
        dt = O.dt
    if not (isinstance(dt, (int, float)) and math.isfinite(dt) and dt > 0):
        raise ValueError('dt must be finite and > 0 (got %r)' % (dt, ))
    ratio = dt / timeStep(safety=1)
    if ratio > 1:
        warnings.warn(
            'time step %g is %.3g x the stable estimate spheropoly.timeStep(safety=1) = %g: the integration is unstable; '
            'use O.dt = spheropoly.timeStep()' % (dt, ratio, dt / ratio), TimeStepWarning, stacklevel=2)
    return ratio


def contactsOf(interaction):
    """The feature contacts (terms) of an interaction as a list of dicts: point, normal, depth,
    key, weight (the term's weight in the pair's potential, see SpheroPolyGeom.weights), force (the
    term's elastic force w kn (depth - offset) normal on body 2), offset (the depth offset of a
    contact born deep, see Law2_SpheroPolyGeom_SpheroPolyPhys_CundallStrack.offsetDeepBirths) and
    contact (the label of its physical contact, SpheroPolyGeom.components), with that physical
    contact's load N and tangential force (SpheroPolyPhys.loads, .shears)."""
    g, p = interaction.geom, interaction.phys
    phys = isinstance(p, SpheroPolyPhys)
    n = len(g.depths)
    forces = list(p.forces) if phys else []
    offsets = list(p.depthOffsets) if phys else []
    weights = list(g.weights) or [1] * n
    labels = list(g.components) if len(g.components) == n else list(range(n))
    loads = list(p.loads) if phys else []
    shears = list(p.shears) if phys else []

    def at(seq, k, default=None):
        return seq[k] if k < len(seq) else default

    return [
        dict(point=g.points[k], normal=g.normals[k], depth=g.depths[k], key=tuple(g.keys[k]), force=at(forces, k), weight=weights[k],
             offset=at(offsets, labels[k], 0.0), contact=labels[k], load=at(loads, labels[k]), shear=at(shears, labels[k])) for k in range(n)
    ]


class LoadError(RuntimeError):
    """A saved scene could not be loaded by :func:`load`; the scene in memory is the one from before."""


def load(path):
    """``O.load(path)`` that leaves the scene as it was when the file does not load.

    YADE's ``O.load`` empties the scene before it parses the file, so garbage or a truncated save
    leaves an empty scene behind. This keeps a binary copy of the scene (``O.sceneToString()``,
    released when the call returns), and if loading fails restores it and raises
    :class:`LoadError` naming the file and YADE's reason. A missing file raises
    ``FileNotFoundError`` without touching the scene.
    """
    import os
    path = os.fspath(path)
    if not os.path.isfile(path):
        raise FileNotFoundError('spheropoly.load: no such file: %r' % path)
    saved = O.sceneToString()
    try:
        O.load(path)
    except (RuntimeError, MemoryError, ValueError, TypeError) as e:
        O.stringToScene(saved, '_spheropolyLoadBackup')
        raise LoadError('spheropoly.load: %r is not a YADE scene that loads (%s: %s); the scene was left as it was' % (path, type(e).__name__, e)) from None
