# encoding: utf-8
"""What the three experiments share: parameter checks, script parameters (command line, yade-batch
table, ``--paper`` preset), output folders, progress lines, CSV files, figures, group masks that
keep fixed boundaries from interacting with each other, random orientations, and per-step Python
callbacks."""
import argparse
import csv
import math
import os
import random
import sys
import time

from yade.wrapper import Omega, PyRunner
from yade.minieigenHP import Quaternion, Vector3

O = Omega()

# ---------------------------------------------------------------- parameter checks
from ..checks import number, positive, nonNegative, inRange, count  # noqa: F401 (re-exported)


def _rule(text):
    """The check of one rule of :func:`setParameters`: '>0', '>=0', 'int>=K' or an interval such
    as '(0,1]' (a round bracket: that end open)."""
    t = text.replace(' ', '')
    if t == '>0':
        return positive
    if t == '>=0':
        return nonNegative
    if t.startswith('int>='):
        k = int(t[5:])
        return lambda x, name: count(x, name, minimum=k)
    if len(t) >= 5 and t[0] in '[(' and t[-1] in '])' and ',' in t:
        lo, hi = (float(v) for v in t[1:-1].split(','))
        return lambda x, name: inRange(x, name, lo, hi, loOpen=t[0] == '(', hiOpen=t[-1] == ')')
    raise ValueError('setParameters: unknown rule %r' % (text, ))


def setParameters(obj, values, rules, choices=None):
    """Check the constructor arguments ``values`` (a dict, e.g. ``locals()``) and set each as an
    attribute of ``obj``: ``rules`` maps a rule ('>0', '>=0', 'int>=K', or an interval '(0,1]')
    to the space-separated names it applies to, ``choices`` a name to its allowed values. Every
    name is checked before any is set, so a bad value leaves ``obj`` as it was; the error (from
    :mod:`spheropoly.checks`) names the parameter."""
    checked = {}
    for rule, names in rules.items():
        check = _rule(rule)
        for name in names.split():
            checked[name] = check(values[name], name)
    for name, options in (choices or {}).items():
        checked[name] = choice(values[name], name, options)
    for name, v in checked.items():
        setattr(obj, name, v)


def choice(x, name, options):
    """``x`` if it is one of ``options``, else ValueError listing them."""
    if x not in options:
        raise ValueError('%s must be one of %s (got %r)' % (name, ', '.join(repr(o) for o in options), x))
    return x


def numbers(x, name, check=positive):
    """A non-empty tuple of numbers from a sequence, a number, or a comma-separated string."""
    if isinstance(x, str):
        x = [s for s in x.replace(' ', '').split(',') if s]
    elif not isinstance(x, (list, tuple)):
        x = [x]
    if not x:
        raise ValueError('%s must hold at least one value' % name)
    out = []
    for k, v in enumerate(x):
        if isinstance(v, str):
            try:
                v = float(v)
            except ValueError:
                raise TypeError('%s[%d] must be a number (got %r)' % (name, k, v))
        out.append(check(v, '%s[%d]' % (name, k)))
    return tuple(out)


# ---------------------------------------------------------------- script parameters
def _convert(text, default, name):
    if isinstance(default, bool):
        t = str(text).strip().lower()
        if t in ('1', 'true', 'yes', 'on', ''):
            return True
        if t in ('0', 'false', 'no', 'off'):
            return False
        raise ValueError('--%s must be a boolean (1/0, true/false; got %r)' % (name, text))
    if isinstance(default, int):
        return int(text)
    if isinstance(default, float):
        return float(text)
    if isinstance(default, tuple):
        return tuple(s for s in str(text).split(',') if s)
    return str(text)


def scriptParams(doc, small, paper, argv=None, help=None):
    """Parameters of an experiment script, from (later wins) the small defaults ``small`` or, with
    ``paper`` true anywhere, the paper-sized preset ``paper`` (a dict of overrides), then the
    columns of a yade-batch table (``utils.readParamsFromTable``), then ``--name=value`` options of
    the command line. Every key of ``small`` is a parameter; ``paper`` (bool) and ``out`` (the
    output folder; '' = out/<name>-<date>) are always added. Lists are comma-separated on the
    command line (``--alphas=0.2,0.3``) and tuples in a table (``(0.2,0.3)``). Returns a
    namespace; ``explicit`` is the set of names given in the table or on the command line."""
    from yade import utils
    defaults = dict(small)
    defaults.setdefault('paper', False)
    defaults.setdefault('out', '')
    unknown = set(paper) - set(defaults)
    if unknown:
        raise KeyError('paper preset names unknown parameters: %s' % sorted(unknown))
    utils.readParamsFromTable(noTableOk=True, **defaults)
    from yade.params import table
    fromTable = set()
    for item in O.tags['params'].split(','):  # readParamsFromTable sets it: the names the table gave
        if '=' in item:
            fromTable.add(item.split('=', 1)[0])
    ap = argparse.ArgumentParser(description=doc.strip().splitlines()[0], prog=os.path.basename(sys.argv[0]) if sys.argv else None, allow_abbrev=False)
    for k, v in defaults.items():
        kind = 'list' if isinstance(v, tuple) else type(v).__name__
        h = (help or {}).get(k, '')
        shown = ','.join(str(x) for x in v) if isinstance(v, tuple) else v
        ap.add_argument('--' + k, default=None, nargs='?' if isinstance(v, bool) else None, const='1' if isinstance(v, bool) else None,
                        help='%s (%s; small default %r%s)' % (h, kind, shown, '' if k not in paper else ', paper %r' % (paper[k], )))
    args = argv if argv is not None else [a for a in sys.argv[1:] if a.startswith('--')]
    cli = ap.parse_args(args)
    given = {k: _convert(getattr(cli, k), defaults[k], k) for k in defaults if getattr(cli, k) is not None}
    usePaper = given.get('paper', getattr(table, 'paper'))
    values = dict(defaults)
    if usePaper:
        values.update(paper)
    for k in fromTable:
        values[k] = getattr(table, k)
    values.update(given)
    values['paper'] = bool(usePaper)
    ns = argparse.Namespace(**values)
    ns.explicit = fromTable | set(given)
    return ns


# ---------------------------------------------------------------- output
def outputDir(name, out=''):
    """Create and return the output folder: ``out``, or out/<name>-<YYYYmmdd-HHMMSS>/ (relative
    to the working directory); the line naming it is printed."""
    if not out:
        out = os.path.join('out', '%s-%s' % (name, time.strftime('%Y%m%d-%H%M%S')))
    os.makedirs(out, exist_ok=True)
    print('%s: writing into %s' % (name, out))
    sys.stdout.flush()
    return out


def writeCSV(path, header, rows, fmt='%.9g'):
    """Write ``rows`` (sequences of numbers or strings) under ``header`` to ``path``."""
    with open(path, 'w', newline='') as f:
        w = csv.writer(f)
        w.writerow(header)
        for r in rows:
            w.writerow([(fmt % x) if isinstance(x, float) else x for x in r])
    return path


def readCSV(path):
    """A CSV written by :func:`writeCSV` as a dict of column name -> list (floats where possible)."""
    with open(path, newline='') as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    cols = {h: [] for h in header}
    for r in body:
        for h, x in zip(header, r):
            try:
                cols[h].append(float(x))
            except ValueError:
                cols[h].append(x)
    return cols


def readSummaries(folder, name, required=(), who='summary'):
    """Every row of every CSV called ``name`` under ``folder`` (searched recursively), as dicts
    with the file's folder under 'folder'. A file that lacks a column of ``required`` (written by
    an older version of the experiment) is skipped with a line naming it. Exits with a message when
    no such file exists."""
    import glob
    files = sorted(glob.glob(os.path.join(folder, '**', name), recursive=True))
    if not files:
        print('%s: no %s under %s' % (who, name, folder))
        sys.exit(1)
    rows = []
    for f in files:
        c = readCSV(f)
        missing = [k for k in required if k not in c]
        if missing:
            print('%s: %s lacks %s (an older version of the experiment wrote it): skipped' % (who, f, ', '.join(missing)))
            continue
        n = len(next(iter(c.values()))) if c else 0
        for k in range(n):
            r = {key: c[key][k] for key in c}
            r['folder'] = os.path.dirname(f)
            rows.append(r)
    return rows


def pyplot():
    """matplotlib.pyplot on the Agg backend (no display needed)."""
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    return plt


class Progress(object):
    """Progress lines of a long run: ``<name>: 37%  t=1.23 s  <what>``, at most one every
    ``every`` seconds of wall time (and always at 100 %)."""

    def __init__(self, name, every=5.0, quiet=False):
        self.name, self.every, self.quiet = name, every, quiet
        self.start = self.last = time.time()

    def __call__(self, fraction, what='', force=False):
        now = time.time()
        if self.quiet or (not force and fraction < 1 and now - self.last < self.every):
            return
        self.last = now
        print('%s: %3d%%  t=%.4g s  %s  (%.0f s wall)' % (self.name, int(100 * min(max(fraction, 0), 1)), O.time, what, now - self.start))
        sys.stdout.flush()

    def wall(self):
        return time.time() - self.start


# ---------------------------------------------------------------- scene helpers
def boundaryMasks(n):
    """Group masks for ``n`` fixed boundary bodies and the particles: each boundary gets its own bit,
    the particles all of them, so that boundaries touching each other (the plates of a hopper, the
    walls of a triaxial box) never interact while every particle meets every boundary. Returns
    (list of boundary masks, particle mask)."""
    if n > 30:
        raise ValueError('boundaryMasks: at most 30 boundaries (got %d)' % n)
    masks = [1 << (k + 1) for k in range(n)]
    return masks, (1 << (n + 1)) - 1


def randomOrientation(rng):
    """A uniformly distributed random rotation (Shoemake's method) from ``rng`` (random.Random)."""
    u1, u2, u3 = rng.random(), rng.random(), rng.random()
    a, b = math.sqrt(1 - u1), math.sqrt(u1)
    q = Quaternion(a * math.sin(2 * math.pi * u2), a * math.cos(2 * math.pi * u2), b * math.sin(2 * math.pi * u3), b * math.cos(2 * math.pi * u3))
    q.normalize()
    return q


def rng(seed):
    """A random.Random seeded with ``seed`` (an int): every experiment draws from its own."""
    return random.Random(count(seed, 'seed', minimum=0))


def callback(fn, iterPeriod=1, label=None):
    """A PyRunner calling ``fn()`` every ``iterPeriod`` steps. PyRunner commands run in the
    ``__main__`` namespace, so ``fn`` is stored there under a private name."""
    import __main__
    name = '_spheropolyExperiment_%s' % (label or fn.__name__)
    setattr(__main__, name, fn)
    return PyRunner(iterPeriod=int(iterPeriod), command='%s()' % name, label=label or '')


def insertBeforeNewton(engine):
    """Insert ``engine`` into O.engines right before the NewtonIntegrator (so that forces it adds
    with O.forces.addF act in the same step)."""
    from yade.wrapper import NewtonIntegrator
    es = list(O.engines)
    for k, e in enumerate(es):
        if isinstance(e, NewtonIntegrator):
            es.insert(k, engine)
            O.engines = es
            return
    raise RuntimeError('insertBeforeNewton: no NewtonIntegrator in O.engines')


def newton():
    """The NewtonIntegrator of O.engines."""
    from yade.wrapper import NewtonIntegrator
    for e in O.engines:
        if isinstance(e, NewtonIntegrator):
            return e
    raise RuntimeError('no NewtonIntegrator in O.engines')


def kineticEnergy(ids):
    """Translational plus rotational kinetic energy of the bodies ``ids``."""
    e = 0.0
    for i in ids:
        s = O.bodies[i].state
        w = s.angVel
        # angular velocity in the principal frame: inertia is diagonal there
        wl = s.ori.conjugate() * w
        e += 0.5 * s.mass * s.vel.squaredNorm() + 0.5 * sum(s.inertia[k] * wl[k]**2 for k in range(3))
    return e


def vec(x):
    """A Vector3 from a sequence."""
    return Vector3(float(x[0]), float(x[1]), float(x[2]))


def atDesign(body, points):
    """Put a body built with ``principalFrame=False`` (it stands in its design axes, shifted to the
    centroid) where its design ``points`` say: position = design point 0 - vertex 0 in the world axes."""
    body.state.pos = vec(points[0]) - body.state.ori * body.shape.vertices[0]
    body.state.refPos = body.state.pos
    return body
