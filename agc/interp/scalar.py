"""The scalar interpretive ops, bit for bit and MCT for MCT what Luminary099's interpreter does.

Ops (REF §7): DAD DSU BDSU TAD DMP DMPR DDV BDDV SIGN (addressed), DSQ ROUND DCOMP ABS
(unary), the short shifts SL1..SR4R, the general shifts SL SR SLR SRR and NORM (TSLC).
Each function takes an :class:`~agc.interp.context.OpContext` (and the operand words where
the op has an operand), mutates it and adds its cost to ``c.cost`` (the contract of
``context.py``: dispatch of the op alone in its word with a direct E-bank operand, up to the
entry of DANZIG, the dispatcher's 20-MCT tail excluded).

How the flight code computes is reproduced with a few machine-level primitives (16-bit
ones'-complement add, MP, DV, DAS, TS with its overflow skip; REF §1 and §3), because its
results depend on details no "mathematical" formula captures: words of a DP/TP need not agree
in sign, a zero may be +0 or -0 and the two steer different branches, an overflowed sum is left
wrapped.  Costs are the sums of the instruction times (REF §3 table; BZF/BZMF 1 taken, 2 not)
along the path the data take; the constants name the straight-line stretches.

Facts of the flight code worth knowing (all checked against the oracle recordings):

* DAD/DSU/BDSU/TAD leave MODE alone (a TP stays TP, MPAC+2 untouched by DAD); on overflow
  of the high word the OVERFLOW fix-up adds back +-1 through MPAC+1/MPAC and, when the
  result really is out of range, leaves it wrapped and sets OVFIND to +1 or -1 (77776) by the
  overflow's sign.
* DMP leaves the unrounded TP product in MPAC..+2 (MPAC+2 = the high half of the middle
  partial products plus the high half of minor x minor; the low half of minor x minor is
  dropped) and does not change MODE; DMPR and ROUND set MODE to DP and MPAC+2 to +0.
* DSQ squares the DP in MPAC,+1 (MPAC+2 is overwritten) and keeps MODE.
* DDV/BDDV keep MODE; a zero dividend returns at once with MPAC (and MPAC+2) untouched;
  division overflow (|dividend| >= |divisor|, zero divisor) gives +-(37777, 37777) with the
  sign product and OVFIND = +1, MPAC+2 then keeps whatever it held unless the divisor's high
  word was zero (then +0); a normal quotient leaves MPAC+2 = +0.
* ABS and NORM test the sign of the first non-zero of MPAC, +1, +2 whatever MODE is, and the
  complement (ABS, SIGN, DCOMP) complements MPAC+2 too.
* SRn/SR (truncating) shift the TP and keep MODE; SRnR/SRR round into a DP (MODE DP, MPAC+2
  +0).  SLn/SL shift the TP left one place at a time (MPAC+2 shifts into MPAC+1), overflow
  sets OVFIND to +-1 and leaves the wrapped result; SLnR/SLR round at the end.
* NORM stores the complement of the shift count (a zero argument: -0, no shift).
"""

from __future__ import annotations

from .context import MODE_DP, OpContext
# DMPSUB / DSQSUB as numba kernels; ``_dmpsub`` and ``_dsq_ref`` below are their register-level
# reference (through ``regs``; tests/interp/test_fast_words.py)
from .fastword import dmpsub as _fdmpsub, dsqsub as _fdsqsub
from .regs import _add, _ccs, _das, _ddoubl, _dim, _dv, _incr, _mp, _oc, _ovf, _pm1, _sx
from .regs import _ts_carry
from .regs import _dmpsub as _dmpsub_words, _dsqsub as _dsqsub_words

__all__ = [
    "dad", "dsu", "bdsu", "tad", "dmp", "dmpr", "ddv", "bddv", "sign", "dsq", "round_",
    "dcomp", "abs_", "short_shift", "general_shift", "norm", "OPS",
]

_M15 = 0o77777
_M16 = 0o177777
_POSMAX = 0o37777

# --- dispatcher stretches (from the OPJUMP "TS CYR" to the op routine's first instruction) ---
_ADDR = 39   # addressed op, direct E-bank operand (ADDRESS .. GEADDR .. INDJUMP table)
_UNARY = 16  # unary op (OPJUMP2, OPJUMP3, UNAJUMP table)
_SHORT = 15  # short shift (OPJUMP3 .. CCS MODE, TCF SHORTT)
_GSHIFT = 47  # general shift: its count word takes the fixed-bank address path, then GSHIFT

# --- straight-line routine stretches ----------------------------------------------------
_COMP_SCALAR = 15   # COMP: DCS/DXCH MPAC, CCS MODE, TCF DCOMP, CS/TS MPAC+2, TCF DANZIG
_COMP_VECTOR = 24   # COMP in vector mode (complements the other two components)
_DMPSUB = 49        # DMPSUB with its return (the source's own figure)
_DSQSUB = 33        # DSQSUB with its return
_MPACSHR = 27       # MPACSHR: TP shift right by multiplies, to DANZIG
_TC_Q = 2           # TC Q: the TC, then the return word executed at Q


# The machine-level primitives (REF §1, §3; A-register values 16-bit, memory words 15-bit)
# are those of ``regs``.
# ============================================================================================
# shared routines
# ============================================================================================
def _overflow_fixup(c, s):
    """OVERFLOW (L = 0): high word of MPAC overflowed with sign s (A = +-1).  Adds +-1 back
    through MPAC+1 and MPAC; if that overflows again the wrapped result stays and OVFIND is
    set to +-1.  Returns its cost (from INDEX A to the return, TC Q included)."""
    m = c.mpac
    buf = _POSMAX if s > 0 else 0o40000            # CS LIMITS +-1
    a = 0o040000 if s > 0 else 0o137777            # AUG A: +-1.0 with overflow
    t = _add(a, _sx(m[1]))
    m[1] = _oc(t)
    cost = 15
    a, dc = _ts_carry(t)
    cost += dc
    a = _add(a, _sx(buf))
    t = _add(a, _sx(m[0]))
    m[0] = _oc(t)
    cost += 8
    o = _ovf(t)
    if o:
        c.ovfind = _oc(_pm1(o))
        return cost + 5                             # TCF SETOVF2, TS OVFIND, TC Q
    return cost + 2


def _branch(m):
    """BRANCH on the TP in MPAC: (+1 / 0 / -1, cost from CCS MPAC to the return slot)."""
    cost = 0
    for i in range(3):
        w = m[i]
        cost += 2
        if w == 0:
            cost += 1                               # TCF +2
        elif w == _M15:
            pass
        elif w & 0o40000:
            return -1, cost + 4                     # TCF NEG, INDEX Q, TC 2
        else:
            return 1, cost + _TC_Q
    return 0, cost + 3                              # INDEX Q, TC 1


def _comp(c):
    """COMP: complement MPAC (DP/TP: MPAC..+2; vector: all three components)."""
    m = c.mpac
    m[0] ^= _M15
    m[1] ^= _M15
    if c.mode & 0o40000:
        m[3] ^= _M15
        m[4] ^= _M15
        m[5] ^= _M15
        m[6] ^= _M15
        return _COMP_VECTOR
    m[2] ^= _M15
    return _COMP_SCALAR


def _round(c):
    """VROUND after MODE := DP: round MPAC+2 into MPAC,+1, MPAC+2 := +0.  Cost from
    XCH MPAC+2 to the return (TC Q included)."""
    m = c.mpac
    m2 = m[2]
    m[2] = 0
    a = _sx(m2)
    o = _ovf(_add(a, a))
    if not o:
        return 6 + _TC_Q
    t = _add(_pm1(o), _sx(m[1]))
    m[1] = _oc(t)
    o = _ovf(t)
    if not o:
        return 10 + _TC_Q
    t = _add(_pm1(o), _sx(m[0]))
    m[0] = _oc(t)
    o = _ovf(t)
    if not o:
        return 14 + _TC_Q
    c.ovfind = _oc(_pm1(o))
    return 16 + _TC_Q


def _roundsub(c):
    """ROUNDSUB (CAF ZERO, TS MODE, VROUND): cost from CAF ZERO to the return."""
    c.mode = MODE_DP
    return 4 + _round(c)


def _dmpsub(c, y0, y1):
    """DMPSUB: TP MPAC := DP MPAC x (y0, y1), partial products accumulated with DAS."""
    m = c.mpac
    m[0], m[1], m[2] = _dmpsub_words(m[0], m[1], y0, y1)


def _tpagree(c):
    """TPAGREE: force sign agreement of the TP in MPAC.  Cost from LXCH Q to the return."""
    m = c.mpac
    s, bc = _branch(m)
    cost = 2 + 1 + bc                               # LXCH Q, TC BRANCH
    if s == 0:
        m[0] = m[1] = m[2] = 0
        return cost + 1 + 2 + 1 + 2 + 2 + 2         # TCF ARGZERO .. TC L
    if s > 0:
        q = _POSMAX
        a = 0o040000
        cost += 1 + 2                               # TCF ARG+, CAF POSMAX
    else:
        q = 0o140000
        a = 0o137777
        cost += 2 + 1                               # CS POSMAX, TCF +2
    cost += 2 + 3                                   # TS Q, AUG A
    t = _add(a, _sx(m[2]))
    m[2] = _oc(t)
    cost += 4
    a, dc = _ts_carry(t)
    cost += dc
    t = _add(_add(a, q), _sx(m[1]))
    m[1] = _oc(t)
    cost += 6
    a, dc = _ts_carry(t)
    cost += dc
    t = _add(_add(a, q), _sx(m[0]))
    m[0] = _oc(t)
    cost += 6
    o = _ovf(t)
    if not o:                                       # (not seen: the sum always overflows)
        m[1] = m[0]
        cost += 2
    return cost + _TC_Q                             # TC L


# ============================================================================================
# add / subtract
# ============================================================================================
def _dp_add(c, a, l, cost):
    """ENDVXV: DAS MPAC, overflow fix-up."""
    m = c.mpac
    m[0], m[1], carry = _das(m[0], m[1], a, l)
    if carry == 0:
        c.cost += cost + 5                          # DAS, EXTEND, BZF taken
        return
    c.cost += cost + 6 + 1 + _overflow_fixup(c, 1 if carry == 1 else -1) + 1


def dad(c: OpContext, x) -> None:
    """DAD X: MPAC,+1 += X (DP)."""
    _dp_add(c, _sx(x[0]), _sx(x[1]), _ADDR + 6)


def dsu(c: OpContext, x) -> None:
    """DSU X: MPAC,+1 -= X (DP)."""
    _dp_add(c, _sx(x[0]) ^ _M16, _sx(x[1]) ^ _M16, _ADDR + 7)


def bdsu(c: OpContext, x) -> None:
    """BDSU X: MPAC,+1 := X - MPAC,+1 (DP)."""
    m = c.mpac
    a, l = _sx(m[0]) ^ _M16, _sx(m[1]) ^ _M16
    m[0], m[1] = x[0], x[1]
    _dp_add(c, a, l, _ADDR + 14)


def tad(c: OpContext, x) -> None:
    """TAD X: MPAC..+2 += X (TP); minor parts first, the high word by AD."""
    m = c.mpac
    m[1], m[2], carry = _das(m[1], m[2], _sx(x[1]), _sx(x[2]))
    t = _add(_add(carry, _sx(x[0])), _sx(m[0]))
    m[0] = _oc(t)
    o = _ovf(t)
    if not o:
        c.cost += _ADDR + 18
        return
    c.cost += _ADDR + 17 + 1 + 1 + _overflow_fixup(c, o) + 1


# ============================================================================================
# multiply, square, round
# ============================================================================================
def dmp(c: OpContext, x) -> None:
    """DMP X: TP MPAC := MPAC,+1 x X (unrounded; MODE kept)."""
    m = c.mpac
    m[0], m[1], m[2] = _fdmpsub(m[0], m[1], x[0], x[1])
    c.cost += _ADDR + 1 + _DMPSUB + 1


def dmpr(c: OpContext, x) -> None:
    """DMPR X: DMP then round to DP (MODE DP)."""
    m = c.mpac
    m[0], m[1], m[2] = _fdmpsub(m[0], m[1], x[0], x[1])
    c.mode = MODE_DP
    c.cost += _ADDR + 1 + _DMPSUB + 1 + 2 + _round(c) + 1


def dsq(c: OpContext) -> None:
    """DSQ: TP MPAC := (MPAC,+1)^2 (MODE kept)."""
    m = c.mpac
    m[0], m[1], m[2] = _fdsqsub(m[0], m[1])
    c.cost += _UNARY + 1 + _DSQSUB + 1


def _dsq_ref(c: OpContext) -> None:
    """DSQ, register level (the reference of ``dsq``)."""
    m = c.mpac
    m[0], m[1], m[2] = _dsqsub_words(m[0], m[1])
    c.cost += _UNARY + 1 + _DSQSUB + 1


def round_(c: OpContext) -> None:
    """ROUND: TP -> DP, rounding on MPAC+2 (MODE DP)."""
    c.cost += _UNARY + 1 + _roundsub(c) + 1


# ============================================================================================
# divide
# ============================================================================================
def ddv(c: OpContext, x) -> None:
    """DDV X: MPAC := MPAC / X."""
    _divide(c, x[0], x[1], _ADDR + 15)


def bddv(c: OpContext, x) -> None:
    """BDDV X: MPAC := X / MPAC."""
    m = c.mpac
    b0, b1 = m[0], m[1]
    m[0], m[1] = x[0], x[1]
    _divide(c, b0, b1, _ADDR + 17)


def _divide(c, b0, b1, cost):
    """DDV/BDDV in bank 00: MPAC (dividend) / BUF = (b0, b1) (divisor)."""
    m = c.mpac
    dvsign = 0o77776
    maxdv = False
    k = 0                                           # divisor normalization shifts
    cost += 8 + 2                                   # CS ONE, 3 x TS; CCS BUF
    path = "zero"
    br = _ccs(b0)
    if br == 0:                                     # BUFPOS
        cost += 1 + 2
        if b0 != 1:
            cost += 1
            path = "pos"
        else:
            cost += 2 + 1
            if b1 == 0 or b1 == _M15 or not b1 & 0o40000:
                cost += 1
                path = "pos"
            else:
                cost += 2 + 2 + 2 + 2 + 2 + 2 + 1
                b1 = _oc(_add(0o040000, _sx(b1)))
                b0 = 0
    elif br == 1:
        cost += 1
    elif br == 2:                                   # BUFNEG
        cost += 1 + 2
        if b0 != 0o77776:
            cost += 1
            path = "neg"
        else:
            cost += 2 + 1
            if b1 == _M15 or b1 & 0o40000 or b1 == 0:
                cost += 1
                path = "neg"
            else:
                cost += 2 + 2 + 1 + 2 + 2 + 2 + 2 + 1
                b1 = _oc(_add(0o137777, _sx(b1)))
                b0 = 0
    if path == "zero":                              # BUFZERO
        m[2] = 0
        cost += 2 + 1 + _tpagree(c) + 2             # TS MPAC+2, TC TPAGREE, CCS MPAC
        br = _ccs(m[0])
        if br == 0 or br == 2:                      # divisor < 2^-14 <= dividend: overflow
            cost += 1                               # TCF OVF+ (-1)
            if br == 2:
                cost += 2
                dvsign = _incr(dvsign)
            cost += 2 + 1                           # CS BUF+1, TCF SGNDVOVF
            c.cost += cost + _sgndvovf(c, _sx(b1) ^ _M16, dvsign)
            return
        if br == 1:
            cost += 1
        # shift dividend and divisor left 14 (the old BUF high zero lands in MPAC+1)
        m[0], m[1] = m[1], b0
        b0, b1 = b1, 0
        cost += 8 + 2                               # 4 x XCH, CCS BUF
        br = _ccs(b0)
        if br == 0:
            cost += 1
            path = "pos"
        elif br == 2:
            cost += 1
            path = "neg"
        else:                                       # zero divisor
            if br == 1:
                cost += 1
            cost += 2                               # CS MPAC
            c.cost += cost + _sgndvovf(c, _sx(m[0]) ^ _M16, dvsign)
            return
    if path == "neg":                               # BUF-
        b0 ^= _M15
        b1 ^= _M15
        dvsign = _incr(dvsign)
        cost += 9
    # BUF+: the dividend
    cost += 2
    br = _ccs(m[0])
    neg = False
    if br == 0:
        cost += 1
    elif br == 2:
        cost += 1
        neg = True
    else:
        if br == 1:
            cost += 1
        cost += 2
        br = _ccs(m[1])
        cost += 1
        if br == 2:
            neg = True
        elif br != 0:
            c.cost += cost                          # zero dividend: nothing changes
            return
    if neg:                                         # MPAC-
        m[0] ^= _M15
        m[1] ^= _M15
        dvsign = _incr(dvsign)
        cost += 9
    # MPAC+: room for the quotient?
    a = _add(_add(_sx(m[0]) ^ _M16, 0o177776), _sx(b0))
    cost += 8
    br = _ccs(_oc(a))
    if br == 0:
        cost += 1
    else:
        if br == 1:                                 # (not reached: the sum is never +0)
            cost += 2 + 1                           # the constant 60001 runs as AD L
        elif br == 2:
            cost += 1
        # sign agreement of dividend and divisor
        m[0], m[1], cc = _agree(m[0], m[1])
        b0, b1, cb = _agree(b0, b1)
        cost += cc + cb + 6                         # CS MPAC, AD BUF, CCS A
        a = _add(_sx(m[0]) ^ _M16, _sx(b0))
        if a == 0:
            raise AssertionError("DDV: unreachable +0 after sign agreement")
        if a == _M16:                               # equal majors
            maxdv = True
            cost += 2 + 2 + 2 + 1
            a = _add(_sx(m[1]) ^ _M16, _sx(b1))
            if a == 0 or a & 0o100000:
                cost += 1                           # BZMF taken
                c.cost += cost + _dvovf(c, dvsign)
                return
            cost += 2 + 1
        elif a & 0o100000:                          # divisor smaller: overflow
            cost += 1
            c.cost += cost + _dvovf(c, dvsign)
            return
        else:
            cost += 1
    # DVNORM: normalize the divisor
    while True:
        cost += 6                                   # CA BUF, DOUBLE, OVSK
        if _ovf(_add(_sx(b0), _sx(b0))):
            break
        b0, b1, _ = _das(b0, b1, _sx(b0), _sx(b1))
        k += 1
        cost += 1 + 3 + 4 + 3
    # shift the dividend as much (DDOUBL chain entered through INDEX DVNORMCT)
    a, l = _sx(m[0]), _sx(m[1])
    for _ in range(k):
        a, l = _ddoubl(a, l)
    m[0], m[1] = _oc(a), _oc(l)
    cost += 3 + 2 + 1 + 3 * k + 3 + 2              # DXCH, INDEX, TC, DDOUBLs, DXCH, CCS
    if maxdv:
        cost += 1 + 2 + 2 + 1                       # TCF MAXDV, CS, AD, EXTEND
        a = _add(_sx(m[0]) ^ _M16, _sx(b0))
        if a == 0 or a == _M16:
            cost += 1 + 2 + 2 + 2 + 2 + 1 + 2       # BZF taken .. AD BUF
            m[0] = _POSMAX
            a = _add(_add(_sx(b1) ^ _M16, _sx(m[1])), _sx(b0))
            cost += _finaldv(c, a, b0, dvsign)
            c.cost += cost + 2 + 1
            return
        cost += 2 + 1                               # BZF not taken, TCF GENDDV
    # GENDDV
    a, l = _dv(_sx(m[0]), _sx(m[1]), b0)
    q, r = _oc(a), _oc(l)
    p_hi, _ = _mp(q ^ _M15, b1)
    a = _add(_sx(p_hi), _sx(r))
    cost += 3 + 7 + 3 + 2 + 4 + 2 + 2               # DXCH, DV, DXCH, CS, MP, AD, OVSK
    if _ovf(a):
        a = _add(a, _sx(b0) ^ _M16)
        q = _incr(q)
        cost += 3 + 2 + 1
        down = True
    else:
        cost += 1 + 1
        if a == 0 or a & 0o100000:
            cost += 1
            down = False
        else:
            cost += 2
            down = True
    if down:                                        # +DOWN
        a = _add(a, _sx(b0) ^ _M16)
        cost += 3 + 1
        if a == 0 or a == _M16:
            cost += 1
            q = _incr(q)
            cost += 2 + 1
        else:
            cost += 2 + 1
            if a & 0o100000:                        # went negative: add it back
                cost += 1 + 2
                a = _add(a, _sx(b0))
            else:
                cost += 2
                q = _incr(q)
                cost += 2 + 1
    else:                                           # -UP
        cost += 1
        if a == 0 or a == _M16:
            cost += 1
            m[0] = q
            cost += _sign_tail(c, a, dvsign)
            c.cost += cost + 2 + 1
            return
        cost += 2 + 3 + 2                           # BZF not taken, DIM, AD BUF
        q = _dim(q)
        a = _add(a, _sx(b0))
    m[0] = q
    cost += _finaldv(c, a, b0, dvsign)
    c.cost += cost + 2 + 1                          # TS MPAC+2, TCF DANZIG


def _agree(hi, lo):
    """The sign agreement block of MPAC+ (hi >= +0): (hi, lo, cost)."""
    t = _add(0o040000, _sx(lo))
    lo = _oc(t)
    cost = 8
    a, dc = _ts_carry(t)
    cost += dc
    t = _add(_add(a, _POSMAX), _sx(hi))
    return _oc(t), lo, cost + 4


def _finaldv(c, a, b0, dvsign):
    """FINALDV: the minor part by DV, then the sign.  Cost up to the return (TC Q)."""
    a, _ = _dv(a, 0, b0)
    c.mpac[2] = 0
    return 2 + 7 + _sign_tail(c, a, dvsign)


def _sign_tail(c, a, dvsign):
    """FINALDV+3: TS MPAC+1, then complement MPAC,+1 if DVSIGN = -0 (MPAC+2 := +0)."""
    m = c.mpac
    m[1] = _oc(a)
    m[2] = 0
    cost = 2 + 2
    if dvsign == _M15:
        m[0] ^= _M15
        m[1] ^= _M15
        return cost + 4 + 3 + 2 + _TC_Q
    return cost + _TC_Q


def _sgndvovf(c, a, dvsign):
    """SGNDVOVF: BZMF on A (the negated sign source), then DVOVF; cost from EXTEND BZMF."""
    if a == 0 or a & 0o100000:
        cost = 1 + 1
    else:
        cost = 1 + 2 + 2
        dvsign = _incr(dvsign)
    return cost + _dvovf(c, dvsign)


def _dvovf(c, dvsign):
    """DVOVF: MPAC := +-(POSMAX, POSMAX), OVFIND := 1 (MPAC+2 untouched); cost to DANZIG."""
    m = c.mpac
    m[0] = m[1] = _POSMAX
    cost = 2 + 2 + 1 + 2 + 2
    if dvsign == _M15:
        m[0] ^= _M15
        m[1] ^= _M15
        cost += 4 + 3 + 2
    cost += _TC_Q
    c.ovfind = 1
    return cost + 2 + 2 + 1


# ============================================================================================
# sign, complement, absolute value
# ============================================================================================
def sign(c: OpContext, x) -> None:
    """SIGN X: complement MPAC if the DP X is negative (its high word, or its low word if the
    high word is +-0)."""
    cost = _ADDR + 4
    br = _ccs(x[0])
    if br == 0:
        c.cost += cost + 1
        return
    if br == 2:
        c.cost += cost + 1 + _comp(c)
        return
    if br == 1:
        cost += 1
    cost += 4
    if _ccs(x[1]) == 2:
        c.cost += cost + 1 + _comp(c)
        return
    c.cost += cost + 1


def dcomp(c: OpContext) -> None:
    """DCOMP: complement MPAC, MPAC+1 and MPAC+2 (DP or TP MODE; MODE kept)."""
    c.cost += _UNARY + _comp(c)


def abs_(c: OpContext) -> None:
    """ABS: complement MPAC if the first non-zero of MPAC, +1, +2 is negative."""
    s, bc = _branch(c.mpac)
    cost = _UNARY + 2 + 1 + 1 + bc
    if s < 0:
        c.cost += cost + 1 + _comp(c)
    else:
        c.cost += cost + 1


# ============================================================================================
# shifts
# ============================================================================================
def _shift_right(c, n, rounded):
    """TP shift right by n = 1..14 with multiplies (MPACSHR) or shift and round to DP
    (MPACSRND, then MODE DP).  Cost from the TC MPACSRND / MPACSHR to DANZIG."""
    m = c.mpac
    bit = 1 << (14 - n)
    if not rounded:
        hi2, _ = _mp(bit, m[2])
        m0, m1 = m[0], m[1]
        h, l = _mp(bit, m0)
        h1, l1 = _mp(bit, m1)
        m[0] = h
        m[1], m[2], _ = _das(l, hi2, _sx(h1), _sx(l1))
        return _MPACSHR
    h2, _ = _mp(m[2], bit)
    h1, l1 = _mp(m[1], bit)
    m1 = h1
    a = _add(_sx(h2), _sx(l1))
    a = _add(a, a)
    cost = 1 + 16 + 4
    o = _ovf(a)
    if o:
        t = _add(_pm1(o), _sx(m1))
        m1 = _oc(t)
        cost += 2
    else:
        cost += 1
    h0, l0 = _mp(m[0], bit)
    m[0], m[1], _ = _das(0, m1, _sx(h0), _sx(l0))
    m[2] = 0
    c.mode = MODE_DP
    return cost + 13 + _TC_Q + 1 + 2                # ... DAS, TC Q, TCF NEWMODE, TS MODE


def _shift_left(c, n, rounded):
    """TP shift left one place at a time (TSSL loop), n >= 1; the round at the end (CCS CYR).
    Cost from the loop's first DCA to DANZIG (the TS MPTEMP between passes included)."""
    m = c.mpac
    m0, m1, m2 = m[0], m[1], m[2]
    cost = 0
    for _ in range(n):
        m1, m2, a = _das(m1, m2, _sx(m1), _sx(m2))
        t = _add(_add(a, _sx(m0)), _sx(m0))
        m0 = _oc(t)
        o = _ovf(t)
        if o:
            c.ovfind = _oc(_pm1(o))
            cost += 17
        else:
            cost += 16
    cost += 3 * (n - 1)
    m[0], m[1], m[2] = m0, m1, m2
    cost += 2                                       # CCS CYR
    if rounded:
        cost += 1 + _roundsub(c)
    return cost + 1


def short_shift(c: OpContext, left: bool, rounded: bool, n: int) -> None:
    """SLn / SLnR / SRn / SRnR, n = 1..4, in DP or TP MODE."""
    if not 1 <= n <= 4:
        raise ValueError(f"short shift count {n} outside 1..4")
    cost = _SHORT + 8                               # CAF SIX, MASK CYR, TS SR, CCS CYR
    if left:
        cost += 1 + 4                               # TCF TSSL; CA SR, TS MPTEMP
        cost += _shift_left(c, n, rounded)
    else:
        cost += 8                                   # INDEX SR, CAF BIT14, TS MPTEMP, CCS CYR
        cost += _shift_right(c, n, rounded)
    c.cost += cost


def general_shift(c: OpContext, left: bool, rounded: bool, n: int, reversed_: bool = False) -> None:
    """SL / SLR / SR / SRR by n >= 0 places (the count after indexing; ``left`` the direction
    actually shifted).  ``reversed_``: an indexed count went negative, so the op shifts the
    other way than its mnemonic (the RIGHT-/LEFT- prologue, 8 MCT more)."""
    if n < 0:
        raise ValueError("general_shift: give the direction in 'left' and n >= 0")
    cost = _GSHIFT + 4                              # MASK ADDRWD, CCS A
    if n == 0:
        cost += 6
        if rounded:
            cost += 1 + _roundsub(c) + 1
        else:
            cost += 1
        c.cost += cost
        return
    cost += 1 + 13                                  # TCF GENSHFT2 .. INDEX A, TCF +1
    if reversed_:
        cost += 8                                   # RIGHT- / LEFT- prologue
    if left:
        cost += 1                                   # TCF LEFT (or LEFT-)
        cost += 3 + 9                               # CCS MODE, TCF GENSCL; GENSCL
        cost += _shift_left(c, n, rounded)
        c.cost += cost
        return
    cost += 3 + 2                                   # CCS MODE, TCF GENSCR; CA MPTEMP
    m = c.mpac
    while n > 13:                                   # whole-word shifts
        m[0], m[1], m[2] = 0, m[0], m[1]
        n -= 14
        cost += 5 + 14                              # AD NEG12, BZMF not taken; the move
        if n == 0:
            cost += 6                               # CAF BIT10, MASK, CCS A
            if rounded:
                cost += 1 + _roundsub(c) + 1
            else:
                cost += 1
            c.cost += cost
            return
        cost += 3                                   # TS MPTEMP, TC GENSCR +1
    cost += 4 + 12 + 1                              # AD NEG12, BZMF taken; DOSSHFT; TCF
    cost += _shift_right(c, n, rounded)
    c.cost += cost


def norm(c: OpContext) -> int:
    """NORM X (TSLC): shift the TP in MPAC left until |MPAC| >= 1/2; returns the word stored
    at X: the complement of the shift count (-0 for a zero argument, which is not shifted)."""
    cost = _ADDR + 5 + 2 + 1                        # TSLC; TS MPTEMP, TC BRANCH
    s, bc = _branch(c.mpac)
    cost += bc
    if s == 0:
        c.cost += cost + 1 + 8
        return _M15
    if s > 0:
        cost += 1                                   # TCF +2
    cost += 1 + _tpagree(c) + 3                     # TC TPAGREE; CA MPAC, TCF TSLCTEST
    m = c.mpac
    m0, m1, m2 = m[0], m[1], m[2]
    count = 0
    a = _sx(m0)
    while True:
        cost += 4                                   # DOUBLE, OVSK
        if _ovf(_add(a, a)):
            break
        count += 1
        m1, m2, carry = _das(m1, m2, _sx(m1), _sx(m2))
        a = _add(_add(carry, _sx(m0)), _sx(m0))
        m0 = _oc(a)
        cost += 1 + 2 + 4 + 3 + 2 + 2
    m[0], m[1], m[2] = m0, m1, m2
    c.cost += cost + 8
    return (~count) & _M15


# ============================================================================================
def _short(left, rounded, n):
    def op(c: OpContext) -> None:
        short_shift(c, left, rounded, n)
    op.__name__ = f"S{'L' if left else 'R'}{n}{'R' if rounded else ''}"
    return op


def _general(left, rounded):
    def op(c: OpContext, n: int, reversed_: bool = False) -> None:
        general_shift(c, left, rounded, n, reversed_)
    op.__name__ = f"S{'L' if left else 'R'}{'R' if rounded else ''}"
    return op


# mnemonic -> routine.  Addressed ops take (c, words); DSQ ROUND DCOMP ABS and SL1..SR4R take
# (c); SL SLR SR SRR take (c, n, reversed_=False); NORM takes (c) and returns the word to store.
# (DCOMP in vector MODE does what the flight code's shared COMP does there: VCOMP, 40 MCT.)
OPS = {
    "DAD": dad, "DSU": dsu, "BDSU": bdsu, "TAD": tad, "DMP": dmp, "DMPR": dmpr,
    "DDV": ddv, "BDDV": bddv, "SIGN": sign, "DSQ": dsq, "ROUND": round_, "DCOMP": dcomp,
    "ABS": abs_, "NORM": norm,
    "SL": _general(True, False), "SLR": _general(True, True),
    "SR": _general(False, False), "SRR": _general(False, True),
}
for _n in range(1, 5):
    for _left in (True, False):
        for _rnd in (False, True):
            _f = _short(_left, _rnd, _n)
            OPS[_f.__name__] = _f
del _n, _left, _rnd, _f
