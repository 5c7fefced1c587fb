"""Float reference for the interpreter's vector ops: what each fixed-point op means.

Values are fractions as the words hold them (REF §1: a DP is hi*2^-14 + lo*2^-28), each vector
component a DP, all in (-1, 1).  The functions take and return float64 numpy arrays (vectors
shape (3,), matrices (3, 3) row-major as the 18 words hold them) or floats; ``v`` is the
vector accumulator (MPAC), ``x`` the operand.

==========  =====================================  =======================================
op          meaning                                 result compared
==========  =====================================  =======================================
VAD         v + x                                   vector (3 DPs)
VSU         v - x                                   vector
BVSU        x - v                                   vector
DOT         v . x                                   DP (MPAC, MPAC+1)
VXV         v x x (right-handed, v first)           vector
VPROJ       (v . x) x                               vector
VXSC        v s   (either operand in MPAC)          vector
V/SC        v / s   (|v_i| < |s|)                   vector
MXV         M v                                     vector
VXM         v^T M  (= M^T v)                        vector
UNIT        v / (2|v|)  (a unit vector at B1)       vector; LVSQUARE |v|^2, LV |v| (DPs)
ABVAL       |v|                                     DP
VSQ         v . v                                   DP
VCOMP       -v                                      vector
VDEF        (a, b, c) from three DPs                vector
VSLn/VSL    v 2^n   (|v_i 2^n| < 1)                 vector
VSRn/VSR    v 2^-n                                  vector
==========  =====================================  =======================================

``ERROR_BOUND_LSB``: the worst |fixed - float| of the flight algorithm (bit-identical in
``agc.interp.vector``), in units of 2^-28 (the DP LSB), per component, for operands anywhere
in the op's range and words agreeing in sign or not.  Where the LGC is exact it is 0.  UNIT,
ABVAL and LV get worse as |v| shrinks: ``error_bound_lsb(op, length)`` adds the term
``LENGTH_TERM_LSB[op] = (c, p)``, c / |v|^p.  The figures (measured on >= 10^5 random cases,
then rounded up), and why:

* VAD VSU BVSU VCOMP VDEF VSL VSLn: 0 -- adds, complements and doublings are exact in range
  (the OVERFLOW fix-up repairs a high-word overflow that the low word cancels).
* VXSC: 1/2 + 2^-13 -- DMPSUB's truncations (< 2^-42) then VROUND's round to nearest (measured
  0.50005).
* DOT, VSQ, MXV, VXM, LVSQUARE: 1 + 2^-12 -- the DP is the TP with MPAC+2 dropped (< 1 LSB);
  the three products' truncations add < 3 x 2^-42 (measured 1.00006).
* VXV: 2 + 2^-12 -- each component is the difference of two products truncated to DP (measured
  1.98).
* VPROJ: 3/2 + 2^-12 -- the dot product truncated to DP (< 1 LSB, times |x_i| < 1), then the
  rounded products (measured 1.44).
* V/SC: 5 -- the DDV divide (two DVs and an approximation dropping terms of order 2^-28,
  "possibly introducing error into the low two bits"); V/SC agrees the words of the vector and
  the divisor first, so DDV's sign-agreeing figure applies (measured 3.5; DDV 3.98).
* VSRn: 1/2 (rounded shift); VSR: 1 -- counts of 14 and more first move whole words with a
  rounding each time, then round again (measured 0.75).
* ABVAL, LV: 8 + 3 x 2^-14 / |v| -- |v|^2 is a TP truncated below 2^-42 (error < 3 x 2^-42,
  i.e. ~1.5 x 2^-42 / |v| in |v|), then the SQRT routine's two Newton steps and its
  unnormalizing shift (measured 6.6 for |v| >= 1/2).  With every component below 2^-21 the
  square is 0 and so is the result.
* UNIT: 10 + 1.5 x 2^-14 / |v|^2 -- the relative error of |v| (from the TP square) times the
  half-unit component, plus the root's and the division's (measured 9.9).  UNIT takes its
  overflow exit (+POSMAX, OVFIND) when |v|^2 >= 1 and when every component is below 2^-21
  (each square, < 2^-42, vanishes from the TP square).
"""

from __future__ import annotations

import numpy as np

__all__ = [
    "vad", "vsu", "bvsu", "dot", "vxv", "vproj", "vxsc", "vsc", "mxv", "vxm", "unit", "abval",
    "vsq", "vcomp", "vdef", "vsl", "vsr", "LSB", "ERROR_BOUND_LSB", "LENGTH_TERM_LSB",
    "error_bound_lsb",
]

LSB = 2.0 ** -28  # DP LSB

ERROR_BOUND_LSB = {
    "VAD": 0.0, "VSU": 0.0, "BVSU": 0.0, "VCOMP": 0.0, "VDEF": 0.0, "VSL": 0.0,
    "VXSC": 0.5 + 2.0 ** -13,
    "DOT": 1.0 + 2.0 ** -12, "VSQ": 1.0 + 2.0 ** -12, "MXV": 1.0 + 2.0 ** -12,
    "VXM": 1.0 + 2.0 ** -12, "LVSQUARE": 1.0 + 2.0 ** -12,
    "VXV": 2.0 + 2.0 ** -12,
    "VPROJ": 1.5 + 2.0 ** -12,
    "V/SC": 5.0,
    "VSRn": 0.5, "VSR": 1.0,
    "ABVAL": 8.0, "LV": 8.0,
    "UNIT": 10.0,
}
# the length-dependent part: (c, p) -> c / |v|^p LSB
LENGTH_TERM_LSB = {
    "ABVAL": (3.0 * 2.0 ** -14, 1),
    "LV": (3.0 * 2.0 ** -14, 1),
    "UNIT": (1.5 * 2.0 ** -14, 2),
}


def error_bound_lsb(op: str, length: float | None = None) -> float:
    """The error bound of ``op`` in LSB (2^-28); UNIT, ABVAL and LV need the vector's length."""
    b = ERROR_BOUND_LSB[op]
    if op in LENGTH_TERM_LSB:
        if length is None:
            raise ValueError(f"{op}: the bound depends on |v|; give length")
        c, p = LENGTH_TERM_LSB[op]
        b += c / length ** p if length > 0 else float("inf")
    return b


def _v(a):
    return np.asarray(a, dtype=np.float64)


def vad(v, x):
    return _v(v) + _v(x)


def vsu(v, x):
    return _v(v) - _v(x)


def bvsu(v, x):
    return _v(x) - _v(v)


def dot(v, x):
    return float(np.dot(_v(v), _v(x)))


def vxv(v, x):
    return np.cross(_v(v), _v(x))


def vproj(v, x):
    return dot(v, x) * _v(x)


def vxsc(v, s):
    return _v(v) * float(s)


def vsc(v, s):
    return _v(v) / float(s)


def mxv(m, v):
    return _v(m).reshape(3, 3) @ _v(v)


def vxm(v, m):
    return _v(v) @ _v(m).reshape(3, 3)


def abval(v):
    return float(np.sqrt(np.dot(_v(v), _v(v))))


def vsq(v):
    return float(np.dot(_v(v), _v(v)))


def unit(v):
    """(the half-unit vector v / (2|v|), |v|^2, |v|)."""
    sq = vsq(v)
    n = np.sqrt(sq)
    return _v(v) / (2.0 * n), sq, float(n)


def vcomp(v):
    return -_v(v)


def vdef(a, b, c):
    return _v([a, b, c])


def vsl(v, n):
    return _v(v) * 2.0 ** n


def vsr(v, n):
    return _v(v) * 2.0 ** -n
