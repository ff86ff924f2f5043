# encoding: utf-8
"""Parameter checks shared by the factories and the experiment builders: each returns the value
converted, or raises TypeError (not a number) / ValueError (out of range) naming the parameter."""
import math


def number(x, name):
    """``x`` as a finite float; TypeError if it is not a number, ValueError if not finite."""
    if isinstance(x, bool):
        raise TypeError('%s must be a number (got %r)' % (name, x))
    try:
        v = float(x)
    except (TypeError, ValueError):
        raise TypeError('%s must be a number (got %r)' % (name, x))
    if not math.isfinite(v):
        raise ValueError('%s must be finite (got %r)' % (name, x))
    return v


def positive(x, name):
    """``x`` as a float > 0, else ValueError naming ``name``."""
    v = number(x, name)
    if not v > 0:
        raise ValueError('%s must be > 0 (got %r)' % (name, x))
    return v


def nonNegative(x, name):
    """``x`` as a float >= 0, else ValueError naming ``name``."""
    v = number(x, name)
    if v < 0:
        raise ValueError('%s must be >= 0 (got %r)' % (name, x))
    return v


def inRange(x, name, lo, hi, loOpen=False, hiOpen=False):
    """``x`` as a float in [lo, hi] (open ends as asked), else ValueError naming ``name``."""
    v = number(x, name)
    if (v < lo or (loOpen and v == lo)) or (v > hi or (hiOpen and v == hi)):
        raise ValueError('%s must be in %s%g, %g%s (got %r)' % (name, '(' if loOpen else '[', lo, hi, ')' if hiOpen else ']', x))
    return v


def count(x, name, minimum=1):
    """``x`` as an int >= ``minimum``, else ValueError (TypeError if not an integer)."""
    if isinstance(x, bool) or not (isinstance(x, int) or (isinstance(x, float) and x.is_integer())):
        raise TypeError('%s must be an integer (got %r)' % (name, x))
    v = int(x)
    if v < minimum:
        raise ValueError('%s must be >= %d (got %r)' % (name, minimum, x))
    return v
