"""Float reference for the interpreter's scalar ops: what each fixed-point op means.

Values are fractions as the words hold them (REF §1: a DP is hi*2^-14 + lo*2^-28, a TP adds
mid and lo at 2^-28 and 2^-42), all in the open interval (-1, 1).  The functions take and
return float64 (numpy arrays or scalars); ``a`` is the accumulator (MPAC), ``b`` the operand.

=========  ===================================  =========================================
op         meaning                              result compared
=========  ===================================  =========================================
DAD        a + b                                DP (MPAC, MPAC+1)
DSU        a - b                                DP
BDSU       b - a                                DP
TAD        a + b  (TP)                          TP (MPAC..MPAC+2)
DMP        a * b                                TP
DMPR       a * b                                DP
DSQ        a * a                                TP
DDV        a / b   (|a| < |b|)                  DP
BDDV       b / a   (|b| < |a|)                  DP
SIGN       -a if b < 0 else a                   TP
DCOMP      -a                                   TP
ABS        |a|                                  TP
ROUND      a  (TP in, rounded to DP)            DP
SRn/SR     a * 2^-n                             TP
SRnR/SRR   a * 2^-n                             DP
SLn/SL     a * 2^n    (|a * 2^n| < 1)           TP
SLnR/SLR   a * 2^n                              DP
NORM       (a * 2^k, k), 1/2 <= |a * 2^k| < 1   TP, and k
=========  ===================================  =========================================

``ERROR_BOUND_LSB``: the worst |fixed - float| of the flight algorithm (bit-identical in
``agc.interp.scalar``), in units of 2^-28 (the DP LSB; one TP LSB is 2^-14 of it), for
operands anywhere in the op's range, the words of each operand agreeing in sign or not
(``DDV``/``BDDV`` have a separate, tighter figure for sign-agreeing operands).  Where the LGC
is exact the bound is 0.  The figures, and why:

* DAD DSU BDSU TAD SIGN DCOMP ABS SL SLn NORM: 0 -- ones'-complement adds, complements and
  doublings lose nothing while the result is in range.  (DAD/DSU/BDSU/TAD overflow -- OVFIND
  set, result wrapped -- exactly when |result| >= 1, whatever the operands' word signs: the
  OVERFLOW fix-up absorbs a high-word overflow that the low word cancels.  A left shift
  overflows when the *high word* doubles out of range, so a TP like (020000, -5, 0), just
  under 1/2, overflows on SL1 although its double would fit.)
* DMP, DSQ: < 1 TP LSB (2^-14): DMPSUB drops the low half of minor x minor and each partial
  product is truncated toward zero; the truncations stay below 2^-42 together (measured
  0.99994 TP LSB).
* SRn/SR (truncating): < 1 TP LSB for counts up to 13 (the bits shifted out of MPAC+2 are
  dropped); a count of 14 or more first moves whole words, dropping MPAC+2 (< 1 TP LSB of
  the result), then shifts the rest: < 2 TP LSB (2^-13) in all.
* ROUND, SLnR/SLR: 1/2 LSB, rounding half away from zero on the exact TP.
* SRnR/SRR: 1/2 LSB plus what the shift drops before the round decision (the high half of
  MPAC+2 x 2^-n is truncated, and word moves drop MPAC+2): 1/2 + 2^-13.
* DMPR: 1/2 LSB of the round plus DMP's TP LSB.
* DDV, BDDV: the routine divides the normalized operands with two DVs and the approximation
  (A + sB)/(C + sD) ~ Q + s(R - QD)/C (s = 2^-14), dropping terms of order s^2 (its own
  comment: "possibly introducing error into the low two bits").  The dropped term is about
  (QD^2 - RD)/C^2 LSB with C >= 1/2, so up to ~4 LSB when the signs agree (D >= 0; measured
  3.98) and ~8 when the divisor's minor word has the other sign (D < 0; measured 8.74), plus
  the truncations.  Bounds 5 and 12.
"""

from __future__ import annotations

import numpy as np

__all__ = ["dad", "dsu", "bdsu", "tad", "dmp", "dmpr", "dsq", "ddv", "bddv", "sign", "dcomp",
           "abs_", "round_", "shift", "norm", "in_range", "LSB", "TP_LSB", "ERROR_BOUND_LSB",
           "DDV_AGREEING_BOUND_LSB"]

LSB = 2.0 ** -28       # DP LSB
TP_LSB = 2.0 ** -42    # TP LSB

ERROR_BOUND_LSB = {
    "DAD": 0.0, "DSU": 0.0, "BDSU": 0.0, "TAD": 0.0,
    "DMP": 2.0 ** -14, "DSQ": 2.0 ** -14, "DMPR": 0.5 + 2.0 ** -14,
    "DDV": 12.0, "BDDV": 12.0,
    "SIGN": 0.0, "DCOMP": 0.0, "ABS": 0.0,
    "ROUND": 0.5,
    "SR": 2.0 ** -13, "SRR": 0.5 + 2.0 ** -13,
    "SL": 0.0, "SLR": 0.5,
    "NORM": 0.0,
}
# DDV/BDDV with both operands' words agreeing in sign (what a load or a previous op leaves)
DDV_AGREEING_BOUND_LSB = 5.0


def in_range(x):
    """True where |x| < 1: the result fits a DP/TP without overflow."""
    return np.abs(x) < 1.0


def dad(a, b):
    return np.add(a, b)


def dsu(a, b):
    return np.subtract(a, b)


def bdsu(a, b):
    return np.subtract(b, a)


def tad(a, b):
    return np.add(a, b)


def dmp(a, b):
    return np.multiply(a, b)


def dmpr(a, b):
    return np.multiply(a, b)


def dsq(a):
    return np.multiply(a, a)


def ddv(a, b):
    """MPAC / X; the op overflows (±POSMAX, OVFIND) unless |a| < |b|."""
    return np.divide(a, b)


def bddv(a, b):
    """X / MPAC; overflows unless |b| < |a|."""
    return np.divide(b, a)


def sign(a, b):
    """-a where the operand is negative, else a."""
    return np.where(np.asarray(b) < 0, -np.asarray(a), a)


def dcomp(a):
    return np.negative(a)


def abs_(a):
    return np.abs(a)


def round_(a):
    """ROUND means no change of value: the DP is the TP to within half an LSB."""
    return np.asarray(a, dtype=np.float64)


def shift(a, n):
    """a * 2^n (n > 0 left, n < 0 right): every scalar shift, rounded or not."""
    return np.ldexp(np.asarray(a, dtype=np.float64), n)


def norm(a):
    """(a * 2^k, k) with 1/2 <= |a * 2^k| < 1; (a, 0) for a == 0 (NORM does not shift zero)."""
    a = np.asarray(a, dtype=np.float64)
    m, e = np.frexp(a)                  # a = m * 2^e, 1/2 <= |m| < 1
    k = np.where(a == 0, 0, -e)
    return np.where(a == 0, a, m), k.astype(np.int64)
