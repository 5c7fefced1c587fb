"""Float reference for the interpreter's SQRT, SIN, COS, ASIN and ACOS, with the LGC scalings.

What the fixed-point ops (``agc.interp.trig``) approximate, in revolutions and with the
interpreter's factors of two (REF §7):

* ``sqrt(x)  = sqrt(x)``                       for 0 <= x < 1
* ``sin(x)   = sin(2 pi x) / 2``               x in revolutions, -1 < x < 1
* ``cos(x)   = cos(2 pi x) / 2``
* ``asin(x)  = asin(2 x) / (2 pi)``            -1/2 <= x <= 1/2, result in revolutions
* ``acos(x)  = acos(2 x) / (2 pi)``

The functions take and return numpy arrays (or scalars) of float64.

``ERROR_WORST_LSB`` holds the measured worst-case error of the flight algorithm, in units
of 2^-28 (the DP LSB), of the DP result (MPAC, MPAC+1) against these functions evaluated at
the exact value of the argument words, over the whole argument range (any word
combination, signs agreeing or not; SQRT also from TP arguments); ``ERROR_BOUND_LSB`` the
bound the property tests assert (the worst plus about one LSB).  ``ERROR_TYPICAL_LSB`` is
the median absolute error and ``ERROR_RELATIVE`` the worst relative error where the
result's magnitude is at least 1/16 (below that the DP quantisation dominates).
``python tools/record_oracle_trig.py --measure N`` reproduces the figures.

Measured with that tool (1.2 million arguments per op, seed 1) and with targeted
scans (every high word of SQRT's normalised range with the extreme low words, then every
low word for the 40 worst; SIN/COS for every low word of the 64 high words around each
fold point 1/4, 3/4 and their negatives; ASIN/ACOS where 1/2 - x falls on SQRT's worst
seeds):

========  =====================  ======  =========  ==============  =====
op        worst (LSB of 2^-28)   median  99th pct   worst relative  bound
========  =====================  ======  =========  ==============  =====
SQRT      7.7                    0.47    2.9        6.8e-8          8.5
SIN       5.7                    0.62    3.0        6.5e-8          6.5
COS       5.7                    0.62    3.0        6.4e-8          6.5
ASIN      3.3                    0.51    1.9        1.3e-7          4.0
ACOS      3.3                    0.51    1.9        7.4e-8          4.0
========  =====================  ======  =========  ==============  =====

(relative: over results of magnitude >= 1/16.)  SQRT's error is largest just above
y = 1/8 of its normalised range (arguments just above 1/4): the linear seed is
worst at the band edges and the SP Newton step truncates to 14 bits, so the one DP step
leaves up to 7.7 LSB.  SIN/COS's worst is at the fold point |2x| = 1/2 (x = ±1/4, ±3/4
and COS's 0, ±1/2), where Hastings' quartic is off by 1.9 LSB and the truncating products
add the rest; ASIN/ACOS combine the 7th-degree polynomial's 1.15 LSB with the square
root's error scaled by about 1/3.
"""

from __future__ import annotations

import numpy as np

__all__ = ["sqrt", "sin", "cos", "asin", "acos", "REFERENCE", "ERROR_WORST_LSB",
           "ERROR_BOUND_LSB", "ERROR_TYPICAL_LSB", "ERROR_RELATIVE", "DOMAIN", "LSB"]

LSB = 2.0 ** -28


def sqrt(x):
    return np.sqrt(np.asarray(x, dtype=np.float64))


def sin(x):
    return 0.5 * np.sin(2.0 * np.pi * np.asarray(x, dtype=np.float64))


def cos(x):
    return 0.5 * np.cos(2.0 * np.pi * np.asarray(x, dtype=np.float64))


def asin(x):
    return np.arcsin(np.clip(2.0 * np.asarray(x, dtype=np.float64), -1.0, 1.0)) / (2.0 * np.pi)


def acos(x):
    return np.arccos(np.clip(2.0 * np.asarray(x, dtype=np.float64), -1.0, 1.0)) / (2.0 * np.pi)


REFERENCE = {"SQRT": sqrt, "SIN": sin, "COS": cos, "ASIN": asin, "ACOS": acos}

# the worst errors found (see the table) and the bounds the tests use (about 1 LSB more)
ERROR_WORST_LSB = {"SQRT": 7.7, "SIN": 5.74, "COS": 5.74, "ASIN": 3.33, "ACOS": 3.33}
ERROR_BOUND_LSB = {"SQRT": 8.5, "SIN": 6.5, "COS": 6.5, "ASIN": 4.0, "ACOS": 4.0}
ERROR_TYPICAL_LSB = {"SQRT": 0.47, "SIN": 0.62, "COS": 0.62, "ASIN": 0.51, "ACOS": 0.51}
ERROR_RELATIVE = {"SQRT": 6.8e-8, "SIN": 6.5e-8, "COS": 6.4e-8, "ASIN": 1.3e-7, "ACOS": 7.4e-8}

# argument ranges where the ops are defined (values of the argument words)
DOMAIN = {"SQRT": (0.0, 1.0), "SIN": (-1.0, 1.0), "COS": (-1.0, 1.0), "ASIN": (-0.5, 0.5),
          "ACOS": (-0.5, 0.5)}
