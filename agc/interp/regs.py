"""The CPU register arithmetic the interpreter's routines are built from (REF §1, §3).

The register-level models in ``scalar``, ``vector`` and ``trig`` (and the references of the
``fastword`` kernels) compute with these: memory words are 15-bit, A and L values 16-bit
(bit 16 the true sign, bit 15 the overflow).  ``_sx`` loads a word into a register, ``_oc``
stores one back; ``_add`` is the 16-bit ones'-complement add with end-around carry; MP, DAS,
DDOUBL and DV are the instructions' results word for word, both zeros and overflows included.
The two multiply subroutines at the end (DMPSUB, DSQSUB) are the sequences of MPs and DASes
every module shares.
"""

from __future__ import annotations

from ..word import overflow_of

_M15 = 0o77777
_M16 = 0o177777


def _sx(w):
    """15-bit word -> 16-bit register value (bit 15 copied into bit 16)."""
    return (w & _M15) | ((w << 1) & 0o100000)


def _oc(v):
    """16-bit value -> 15-bit word as stored (bit 16 becomes bit 15)."""
    return (v & 0o37777) | ((v >> 1) & 0o40000)


def _add(a, b):
    """16-bit ones'-complement add with end-around carry."""
    s = a + b
    if s > _M16:
        s = (s + 1) & _M16
    return s


_ovf = overflow_of  # +1 / -1 / 0: the overflow of a 16-bit value (REF §1)


def _pm1(o):
    """A after TS of an overflowing value (or DAS's net overflow) o = +1 / -1 / 0: +1, -1
    (177776) or +0."""
    return 1 if o == 1 else (0o177776 if o == -1 else 0)


def _ts_carry(t):
    """``TS`` of a 16-bit sum, then ``CAF ZERO`` on the path where it did not overflow (the
    carry step of the flight code's DP adds): (A = +1 / -1 / +0, the MCTs of ``CAF ZERO``: 0
    when the overflowing TS skipped it, else 2)."""
    o = _ovf(t)
    return (_pm1(o), 0) if o else (0, 2)


def _int(w):
    """Signed value of a 15-bit word (-0 is 0)."""
    return -(~w & _M15) if w & 0o40000 else w


def _ccs(w):
    """CCS class of a 15-bit word: 0 > +0, 1 = +0, 2 < -0, 3 = -0."""
    if w == 0:
        return 1
    if w == _M15:
        return 3
    return 2 if w & 0o40000 else 0


def _incr(w):
    """INCR of a word."""
    return _oc(_add(1, _sx(w)))


def _dim(w):
    """DIM of a word: its magnitude one less (+-0 kept)."""
    if w == 0 or w == _M15:
        return w
    return w - 1 if not w & 0o40000 else w + 1


def _sr_edit(w):
    """A word written to SR (020): shifted right one, sign kept."""
    return (w >> 1) | (w & 0o40000)


def _mp(a, k):
    """MP: (A, L) = A x K as two 15-bit words, A and K 15-bit words (A as stored: pass a
    16-bit A through ``_oc`` first).

    K = +-0 gives (+0, +0); A = +-0 gives (-0, -0) if the signs differ, else (+0, +0)."""
    if k == 0 or k == _M15:
        return 0, 0
    if a == 0 or a == _M15:
        if (a == 0) == ((k & 0o40000) != 0):
            return _M15, _M15
        return 0, 0
    p = _int(a) * _int(k)
    if p >= 0:
        return p >> 14, p & 0o37777
    p = -p
    return (p >> 14) ^ _M15, (p & 0o37777) ^ _M15


def _das(hi, lo, a, l):  # noqa: E741
    """DAS: words (hi, lo) += the 16-bit (A, L); returns (hi', lo', A') with A' the net
    overflow of the high sum as A holds it: +1, -1 (177776) or +0."""
    s_lo = _add(l, _sx(lo))
    s_hi = _add(a, _sx(hi))
    o = _ovf(s_lo)
    if o > 0:
        s_hi = _add(s_hi, 1)
    elif o < 0:
        s_hi = _add(s_hi, 0o177776)
    return _oc(s_hi), _oc(s_lo), _pm1(_ovf(s_hi))


def _ddoubl(a, l):  # noqa: E741
    """DDOUBL: (A, L) doubled with carry; A keeps its overflow (16 bits), L is corrected."""
    s_lo = _add(l, l)
    s_hi = _add(a, a)
    o = _ovf(s_lo)
    if o > 0:
        s_hi = _add(s_hi, 1)
    elif o < 0:
        s_hi = _add(s_hi, 0o177776)
    return s_hi, _sx(_oc(s_lo))


def _dv_hardware(a, l, d):  # noqa: E741
    """The register-level model of the divide sequence for operands REF §3 calls nonsense."""
    ds = a & 0o100000
    if ds == 0:
        a = (~a) & _M16
    if a == _M16:
        ds = l & 0o100000
    if ds != 0:
        l = (~l) & _M16  # noqa: E741
    l = _add(l, 0o40000)  # noqa: E741
    if _ovf(l) != 1:
        a = _add(a, 1)
    rem = a
    dvs = d & 0o100000
    if dvs != 0:
        d = (~d) & _M16
    qs = l & 0o100000
    quo = qs | ((l & 0o37777) << 1) | (qs >> 15)
    for _ in range(14):
        quo = (quo << 1) & _M16
        rs = rem & 0o100000
        rem = rs | ((rem & 0o37777) << 1)
        if (quo & 0o100000) == 0:
            rem |= rs >> 15
        s = _add(rem, d)
        if s & 0o100000:
            quo |= 1
            rem = s
    a = qs | (quo & _M15)
    ra = ((~a) & _M16) if ds != dvs else a
    rl = rem if ds != 0 else ((~rem) & _M16)
    return ra, _sx(_oc(rl))


def _dv_refused(a, l, d):  # noqa: E741
    raise AssertionError("DV with a dividend not smaller than the divisor")


def _dv_with(nonsense):
    """DV (the one model) with ``nonsense`` called for a dividend not smaller than the divisor
    (A, L and K 16-bit there)."""
    def _dv(a, l, k):  # noqa: E741
        """DV: (A, L) / K (K a 15-bit word); returns the 16-bit (A, L) (REF §3 DV)."""
        a15 = _oc(a)
        l15 = l & _M15
        hi, lo = a15, l15
        if a15 == 0 or a15 == _M15:
            hi = _M15 if l15 & 0o40000 else 0
        elif (l15 ^ a15) & 0o40000:
            if l15 == 0 or l15 == _M15:
                lo = _M15 if a15 & 0o40000 else 0
            else:
                mh = (a15 ^ _M15 if a15 & 0o40000 else a15) - 1
                ml = 0o40000 - (l15 ^ _M15 if l15 & 0o40000 else l15)
                hi, lo = ((mh ^ _M15, ml ^ _M15) if a15 & 0o40000 else (mh, ml))
        abs_a = hi ^ _M15 if hi & 0o40000 else hi
        abs_l = lo ^ _M15 if lo & 0o40000 else lo
        abs_k = k ^ _M15 if k & 0o40000 else k
        if abs_a > abs_k or (abs_a == abs_k and abs_l != 0):
            return nonsense(a, l, _sx(k))
        if abs_a == 0 and abs_l == 0:
            if (l15 & 0o40000) == (k & 0o40000):
                return _sx(0o37777 if abs_k == 0 else 0), l
            return _sx(0o40000 if abs_k == 0 else _M15), l
        if abs_a == abs_k:
            return _sx(0o37777 if hi == k else 0o40000), _sx(hi)
        mag = abs_a * 0o40000 + abs_l
        neg_n = bool(hi & 0o40000)
        neg_d = bool(k & 0o40000)
        qm, rm = divmod(mag, abs_k)
        q = qm if neg_n == neg_d else qm ^ _M15
        if rm == 0:
            r = _M16 if neg_n else 0
        else:
            r = _sx(rm ^ _M15 if neg_n else rm)
        return _sx(q), r
    return _dv


# DV as the hardware does it, the "total nonsense" operands included (scalar's DDV meets them)
_dv = _dv_with(_dv_hardware)
# DV refusing those operands with AssertionError: the vector routines never divide so (their
# dividends are below the divisor), and their kernels (``fastword._dv``) refuse alike, which
# tests/interp/test_fast_words.py compares
_dv_strict = _dv_with(_dv_refused)


# --- the multiply subroutines of the interpreter, register level ---------------------------
def _dmpsub(m0, m1, x0, x1):
    """DMPSUB: DP (m0, m1) x DP (x0, x1) -> TP words (p0, p1, p2): the minor x minor product
    keeps only its high word, the cross products are accumulated with DAS, then major x
    major with the carry.  (The reference of ``fastword.dmpsub``.)"""
    h, _ = _mp(m1, x1)
    a, l = _mp(x1, m0)  # noqa: E741
    p1, p2, _ = _das(0, h, _sx(a), _sx(l))
    a, l = _mp(m1, x0)  # noqa: E741
    p1, p2, ov = _das(p1, p2, _sx(a), _sx(l))
    a, l = _mp(m0, x0)  # noqa: E741
    p0, p1, _ = _das(_oc(ov), p1, _sx(a), _sx(l))
    return p0, p1, p2


def _dsqsub(m0, m1):
    """DSQSUB: (m0, m1)^2 -> TP words (minor^2 high word, the cross term doubled with DDOUBL,
    major^2).  (The reference of ``fastword.dsqsub``.)"""
    h, _ = _mp(m1, m1)
    a, l = _mp(m1, m0)  # noqa: E741
    a, l = _ddoubl(_sx(a), _sx(l))  # noqa: E741
    p1, p2, ov = _das(0, h, a, l)
    a, l = _mp(m0, m0)  # noqa: E741
    p0, p1, _ = _das(_oc(ov), p1, _sx(a), _sx(l))
    return p0, p1, p2
