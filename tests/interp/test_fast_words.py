"""The fast forms of the interpreter's subroutines (``agc.interp.fastword``, numba kernels)
against the register-level models they replace (the ``_dmpsub``, ``_das``, ``_sqrtsub`` ...
of ``scalar``, ``vector`` and ``trig``), over random words.

The words are drawn to hit what the flight code's results depend on: both zeros, +-1,
+-POSMAX, +-1/2, +-1/4, words whose DP partners disagree in sign, sums that overflow.  Each
kernel is checked compiled and as plain Python (``py_func``, what ``AGC_JIT=0`` runs).  The
ops that call the kernels are also checked whole against the same ops with the reference
subroutines patched in (MPAC, MODE, OVFIND, VAC cells and the MCT cost).
"""

from __future__ import annotations

import random

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from agc.interp import fastword as F
from agc.interp import scalar as S
from agc.interp import trig as T
from agc.interp import vector as V
from agc.interp.context import MODE_DP, MODE_TP, MODE_VECTOR, InterpAbort, OpContext

SPECIAL = [0, 0o77777, 1, 0o77776, 0o37777, 0o40000, 0o20000, 0o57777, 0o10000, 0o67777,
           0o17777, 0o60000, 0o37776, 0o40001, 2, 0o77775]
WORD = st.one_of(st.sampled_from(SPECIAL), st.integers(0, 0o77777))
# a 16-bit A value: a sign-extended word, or any pattern (overflowed sums)
A16 = st.one_of(WORD.map(V._sx), st.integers(0, 0o177777))
EXAMPLES = settings(max_examples=800, deadline=None)


def _both(kernel):
    """The compiled kernel and its Python source (identical when JIT is off)."""
    return [kernel, getattr(kernel, "py_func", kernel)]


def _outcome(fn, *args):
    """fn(*args), or the exception's type: the fast and the reference forms must fail alike."""
    try:
        return fn(*args)
    except (AssertionError, InterpAbort) as e:
        return type(e)


# --- DP subroutines ------------------------------------------------------------------------
@EXAMPLES
@given(st.tuples(WORD, WORD, WORD, WORD))
def test_dmpsub(w):
    m0, m1, x0, x1 = w
    ref = V._dmpsub(m0, m1, x0, x1)
    c = OpContext([m0, m1, 0o12345, 0, 0, 0, 0])
    S._dmpsub(c, x0, x1)
    m = [m0, m1, 0o12345]
    T._dmpsub(m, (x0, x1))
    assert tuple(c.mpac[:3]) == tuple(m) == ref
    for f in _both(F.dmpsub):
        assert f(m0, m1, x0, x1) == ref


@EXAMPLES
@given(st.tuples(WORD, WORD))
def test_dsqsub(w):
    m0, m1 = w
    ref = V._dsqsub(m0, m1)
    c = OpContext([m0, m1, 0o12345, 0, 0, 0, 0])
    S._dsq_ref(c)
    m = [m0, m1, 0o12345]
    T._dsqsub(m)
    assert tuple(c.mpac[:3]) == tuple(m) == ref
    for f in _both(F.dsqsub):
        assert f(m0, m1) == ref


@EXAMPLES
@given(WORD, WORD, A16, A16)
def test_das(k0, k1, a, l):  # noqa: E741
    ref = V._das(k0, k1, a, l)
    assert S._das(k0, k1, a, l) == ref
    for f in _both(F.das):
        assert f(k0, k1, a, l) == ref


@EXAMPLES
@given(st.tuples(WORD, WORD, WORD, WORD, WORD, WORD))
def test_tpsum(w):
    k0, k1, k2, x0, x1, x2 = w
    h1, h2, ov = V._das(k1, k2, V._sx(x1), V._sx(x2))
    a = V._add(V._add(ov, V._sx(x0)), V._sx(k0))
    for f in _both(F.tpsum):
        assert f(k0, k1, k2, x0, x1, x2) == (a, h1, h2)


# --- vector subroutines and ops ------------------------------------------------------------
VECTOR = st.lists(WORD, min_size=7, max_size=7)
OPERAND = st.lists(WORD, min_size=6, max_size=6)
MATRIX = st.lists(WORD, min_size=18, max_size=18)
OVFIND = st.sampled_from([0, 1, 0o77776])


def _state(c):
    return (list(c.mpac), c.mode, c.ovfind, list(c.vac), c.pushloc, c.cost, list(c.alarms))


@EXAMPLES
@given(VECTOR, OPERAND, OVFIND)
def test_dotsub(m, x, ovf):
    c1, c2 = OpContext(m, ovfind=ovf), OpContext(m, ovfind=ovf)
    ref = V._dotsub_ref(c1, m, x[0:2], x[2:4], x[4:6])
    assert V._dotsub(c2, m, x, 0, 2, 4) == ref
    assert c1.ovfind == c2.ovfind
    for f in _both(F.dotsub):
        assert f(m[0], m[1], m[3], m[4], m[5], m[6], *x) == F.dotsub(m[0], m[1], m[3], m[4],
                                                                      m[5], m[6], *x)


@EXAMPLES
@given(VECTOR, OVFIND)
def test_vsqsub(m, ovf):
    c1, c2 = OpContext(m, ovfind=ovf), OpContext(m, ovfind=ovf)
    ref = V._vsqsub_ref(c1, m)
    assert V._vsqsub(c2, m) == ref
    assert c1.ovfind == c2.ovfind
    py = getattr(F.vsqsub, "py_func", F.vsqsub)
    assert py(m[0], m[1], m[3], m[4], m[5], m[6]) == F.vsqsub(m[0], m[1], m[3], m[4], m[5],
                                                             m[6])


@EXAMPLES
@given(VECTOR, OPERAND, OVFIND)
def test_vxv(m, x, ovf):
    c1 = OpContext(m, MODE_VECTOR, ovfind=ovf)
    c2 = OpContext(m, MODE_VECTOR, ovfind=ovf)
    V._vxv_ref(c1, x)
    V.vxv(c2, x)
    assert _state(c2) == _state(c1)
    py = getattr(F.vxv, "py_func", F.vxv)
    args = (m[0], m[1], m[3], m[4], m[5], m[6], *x)
    assert py(*args) == F.vxv(*args)


@EXAMPLES
@given(st.tuples(WORD, WORD, WORD))
def test_sqrtsub(t):
    ref = _outcome(V._sqrtsub, OpContext(), *t)
    for f in _both(F.sqrtsub):
        got = f(*t)
        if ref is InterpAbort:
            assert got[5] == 1
        else:
            assert got == ref + (0,)
    assert _outcome(V._fsqrtsub, OpContext(), *t) == ref


# UNIT's pre-shift counts: -20 (no normalization), otherwise 0..13 places; the divisor is the
# normalized root (>= 1/2)
MT = st.one_of(st.just(-20), st.integers(-13, 0))
ROOT = st.one_of(st.sampled_from([0o20000, 0o37777, 0o20001]), st.integers(0o20000, 0o37777))


@EXAMPLES
@given(WORD, WORD, MT, ROOT, WORD)
def test_unitdv(m0, m1, mt, d0, d1):
    ref = _outcome(V._unitdv, m0, m1, mt, d0, d1)
    for f in _both(F.unitdv):
        assert _outcome(f, m0, m1, mt, d0, d1) == ref


def _with_reference_subroutines(monkeypatch):
    """The vector/trig ops with the register-level subroutines in place of the kernels."""
    def dotsub_ref(c, m, x, i, j, k):
        return V._dotsub_ref(c, m, x[i:i + 2], x[j:j + 2], x[k:k + 2])

    def sine_ref(hi, lo):
        m = [hi, lo, 0]
        cost = T._sine(m)
        return m[0], m[1], m[2], cost

    monkeypatch.setattr(V, "_dotsub", dotsub_ref)
    monkeypatch.setattr(V, "_vsqsub", V._vsqsub_ref)
    monkeypatch.setattr(V, "_fsqrtsub", V._sqrtsub)
    monkeypatch.setattr(V, "_kunitdv", V._unitdv)
    monkeypatch.setattr(V, "vxv", V._vxv_ref)
    monkeypatch.setattr(V, "_fdmpsub", V._dmpsub)
    monkeypatch.setattr(T, "_ksine", sine_ref)
    monkeypatch.setattr(S, "_fdmpsub", V._dmpsub)
    monkeypatch.setattr(S, "_fdsqsub", V._dsqsub)


def _run(op, m, mode, ovf, *args):
    c = OpContext(m, mode, ovfind=ovf)
    try:
        op(c, *args)
    except InterpAbort as e:
        return ("abort", e.code)
    return _state(c)


OPS = [  # (name, MODE, operand strategy)
    ("DOT", MODE_VECTOR, OPERAND), ("MXV", MODE_VECTOR, MATRIX), ("VXM", MODE_VECTOR, MATRIX),
    ("VPROJ", MODE_VECTOR, OPERAND), ("VXSC", MODE_VECTOR, st.lists(WORD, min_size=2,
                                                                    max_size=2)),
    ("VXSC", MODE_DP, OPERAND), ("UNIT", MODE_VECTOR, None), ("ABVAL", MODE_VECTOR, None),
    ("VSQ", MODE_VECTOR, None), ("VXV", MODE_VECTOR, OPERAND),
]


@pytest.mark.parametrize("name,mode,operand", OPS, ids=[f"{o[0]}-{o[1]:o}" for o in OPS])
def test_vector_ops_match_reference(name, mode, operand, monkeypatch):
    @settings(max_examples=300, deadline=None)
    @given(VECTOR, OVFIND, operand if operand is not None else st.none())
    def check(m, ovf, x):
        args = () if x is None else (x,)
        fast = _run(V.OPS[name], m, mode, ovf, *args)
        with monkeypatch.context() as mp:
            _with_reference_subroutines(mp)
            ref = _run(getattr(V, V.OPS[name].__name__), m, mode, ovf, *args)
        assert fast == ref

    check()


SCALAR_OPS = [("DMP", S.dmp, True), ("DMPR", S.dmpr, True), ("DSQ", S.dsq, False),
              ("SIN", T.sin, False), ("COS", T.cos, False)]


@pytest.mark.parametrize("name,op,addressed", SCALAR_OPS, ids=[o[0] for o in SCALAR_OPS])
def test_scalar_ops_match_reference(name, op, addressed, monkeypatch):
    @settings(max_examples=400, deadline=None)
    @given(VECTOR, st.sampled_from([MODE_DP, MODE_TP]), OVFIND,
           st.lists(WORD, min_size=2, max_size=2))
    def check(m, mode, ovf, x):
        args = (x,) if addressed else ()
        fast = _run(op, m, mode, ovf, *args)
        with monkeypatch.context() as mp:
            _with_reference_subroutines(mp)
            ref = _run(getattr(S if op.__module__.endswith("scalar") else T, op.__name__), m,
                       mode, ovf, *args)
        assert fast == ref

    check()


def test_random_sweep():
    """Many more random cases than hypothesis draws, for the kernels alone (seeded)."""
    rng = random.Random(20261216)

    def word():
        return rng.choice(SPECIAL) if rng.random() < 0.3 else rng.randrange(0o100000)

    for _ in range(20000):
        w = [word() for _ in range(12)]
        assert F.dmpsub(*w[:4]) == V._dmpsub(*w[:4])
        assert F.dsqsub(*w[:2]) == V._dsqsub(*w[:2])
        m = [w[0], w[1], 0, w[2], w[3], w[4], w[5]]
        c1, c2 = OpContext(m), OpContext(m)
        assert V._dotsub(c2, m, w[6:], 0, 2, 4) == V._dotsub_ref(c1, m, w[6:8], w[8:10],
                                                                  w[10:12])
        assert c1.ovfind == c2.ovfind
        c1, c2 = OpContext(m, MODE_VECTOR), OpContext(m, MODE_VECTOR)
        V._vxv_ref(c1, w[6:])
        V.vxv(c2, w[6:])
        assert _state(c1) == _state(c2)
        ref = [w[0], w[1], 0]
        cost = T._sine(ref)
        assert F.sine(w[0], w[1]) == (*ref, cost)


def test_sin_coefficients_agree():
    assert F.SIN_COEFFS == T.SIN_COEFFS
