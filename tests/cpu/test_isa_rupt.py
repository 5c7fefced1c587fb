"""Interrupts, RESUME, EDRUPT, GOJAM, timer interrupts and counter pulses.

Expected values are worked out by hand from agc_block2_reference.md sections 4 and 5
("REF §4", "REF §5") and docs/cpu.md ("CPU.md": the boundary, GOJAM, the scaler, counter
pulses).  Programs that take interrupts start at 04060, after the vectors 04004-04053; every
vector holds ``TCF <itself>`` unless a test puts an ISR there.
"""

import pytest

from agc import layout as Lay

from .conftest import cost, make, park_vectors, reg, rupt_pending, steps, w

K = 0o100
ORG = 0o4060


def rmake(engine, program, **kw):
    m = make(engine, program, origin=ORG, **kw)
    park_vectors(m)
    return m


# --- when an interrupt is taken ------------------------------------------------------------------


def test_rupt_entry_saves_zrupt_brupt(engine):
    """REF §4 entry / CPU.md boundary 4: ZRUPT := address + 1 of the interrupted instruction,
    BRUPT := its word, Z := 04000 + 4n, ISR flag set, request cleared; not executed."""
    m = rmake(engine, [("CA", K), ("CA", K + 1)], mem={K: 0o7})
    m.request_interrupt(Lay.RUPT_KEY1)
    steps(m)  # entry + the TCF parked at 04024
    assert m.z == 0o4024
    assert reg(m, Lay.ZRUPT) == ORG + 1
    assert reg(m, Lay.BRUPT) == w("CA", K)
    assert int(m.st[Lay.S_INISR]) == 1
    assert m.pending_interrupts == []
    assert int(m.st[Lay.S_LAST_RUPT]) == Lay.RUPT_KEY1
    assert int(m.st[Lay.S_RUPTS_TAKEN]) == 1
    assert m.a == 0  # CA K was not executed


@pytest.mark.parametrize("n", range(1, 11))
def test_rupt_vectors(engine, n):
    """REF §4 table: interrupt n vectors to 04000 + 4n."""
    m = rmake(engine, ["NOOP"])
    m.request_interrupt(n)
    steps(m)
    assert m.z == 0o4000 + 4 * n
    assert int(m.st[Lay.S_LAST_RUPT]) == n


def test_rupt_not_taken_when_disabled(engine):
    """REF §4: taken only when interrupts are enabled."""
    m = rmake(engine, ["NOOP", "NOOP", "NOOP"])
    m.st[Lay.S_INTEN] = 0
    m.request_interrupt(Lay.RUPT_T3)
    steps(m, 3)
    assert m.z == ORG + 3
    assert int(m.st[Lay.S_RUPTS_TAKEN]) == 0
    assert m.pending_interrupts == [Lay.RUPT_T3]


def test_rupt_not_taken_before_inhint(engine):
    """REF §4: not taken when the instruction about to execute is INHINT (it then disables)."""
    m = rmake(engine, ["INHINT", "NOOP", "NOOP"])
    m.request_interrupt(Lay.RUPT_T3)
    steps(m, 3)
    assert m.z == ORG + 3
    assert int(m.st[Lay.S_RUPTS_TAKEN]) == 0
    assert rupt_pending(m, Lay.RUPT_T3)


def test_rupt_not_taken_before_relint(engine):
    """REF §4: not taken before RELINT; taken before the next instruction."""
    m = rmake(engine, ["RELINT", ("CA", K)])
    m.request_interrupt(Lay.RUPT_T3)
    steps(m)
    assert int(m.st[Lay.S_RUPTS_TAKEN]) == 0
    assert m.z == ORG + 1
    steps(m)
    assert int(m.st[Lay.S_RUPTS_TAKEN]) == 1
    assert reg(m, Lay.ZRUPT) == ORG + 2
    assert reg(m, Lay.BRUPT) == w("CA", K)


def test_relint_enables_pending_rupt(engine):
    """REF §3 RELINT: enable interrupts; a pending request is taken after it."""
    m = rmake(engine, ["RELINT", "NOOP"])
    m.st[Lay.S_INTEN] = 0
    m.request_interrupt(Lay.RUPT_T5)
    steps(m)
    assert int(m.st[Lay.S_INTEN]) == 1
    steps(m)
    assert m.z == 0o4010
    assert reg(m, Lay.ZRUPT) == ORG + 2


def test_rupt_not_taken_before_or_after_extend(engine):
    """REF §4: never between EXTEND and its instruction (nor before EXTEND)."""
    m = rmake(engine, ["EXTEND", w("DCA", K), ("CA", K)], mem={K: 0o3, K + 1: 0o4})
    m.request_interrupt(Lay.RUPT_T4)
    steps(m, 2)
    assert int(m.st[Lay.S_RUPTS_TAKEN]) == 0
    assert (m.a, m.l) == (0o3, 0o4)
    steps(m)
    assert int(m.st[Lay.S_RUPTS_TAKEN]) == 1
    assert reg(m, Lay.ZRUPT) == ORG + 3
    assert reg(m, Lay.BRUPT) == w("CA", K)


@pytest.mark.parametrize("a", [0o040000, 0o100000, 0o077777])
def test_rupt_not_taken_with_overflow_in_a(engine, a):
    """REF §1/§4: while A holds overflow (either sign) interrupts are not taken."""
    m = rmake(engine, ["NOOP", ("CA", K), "NOOP"], a=a, mem={K: 0o5})
    m.request_interrupt(Lay.RUPT_T3)
    steps(m)
    assert int(m.st[Lay.S_RUPTS_TAKEN]) == 0
    steps(m)  # CA K (still not interruptible: A had overflow at that boundary)
    assert int(m.st[Lay.S_RUPTS_TAKEN]) == 0
    assert m.a == 0o5
    steps(m)
    assert int(m.st[Lay.S_RUPTS_TAKEN]) == 1
    assert reg(m, Lay.ZRUPT) == ORG + 3


@pytest.mark.parametrize("which", ["l", "q"])
def test_overflow_in_l_or_q_does_not_block(engine, which):
    """REF §1: only overflow in A blocks interrupts, not in L or Q."""
    m = rmake(engine, ["NOOP"], **{which: 0o040000})
    m.request_interrupt(Lay.RUPT_T3)
    steps(m)
    assert int(m.st[Lay.S_RUPTS_TAKEN]) == 1


def test_rupt_not_taken_inside_isr(engine):
    """REF §4: not taken while in an ISR (until RESUME); after RESUME the next is taken with the
    same ZRUPT/BRUPT (the BRUPT about to be re-executed is what is interrupted)."""
    m = rmake(engine, ["NOOP", ("CA", K)], mem={K: 0o7, K + 1: 0o1})
    m.load_fixed(0o4024, [w("CA", K + 1), w("CA", K + 1), w("RESUME")])
    m.request_interrupt(Lay.RUPT_KEY1)
    steps(m)  # entry + CA K+1
    assert m.z == 0o4025
    m.request_interrupt(Lay.RUPT_T3)
    steps(m)  # CA K+1, in the ISR: not interrupted
    assert m.z == 0o4026
    assert int(m.st[Lay.S_RUPTS_TAKEN]) == 1
    steps(m)  # RESUME
    assert int(m.st[Lay.S_INISR]) == 0
    steps(m)  # T3RUPT taken before the resumed NOOP, then the TCF at 04014
    assert int(m.st[Lay.S_LAST_RUPT]) == Lay.RUPT_T3
    assert m.z == 0o4014
    assert reg(m, Lay.ZRUPT) == ORG + 1
    assert reg(m, Lay.BRUPT) == w("NOOP", location=ORG)


def test_priority_lowest_number_first(engine):
    """REF §4: the highest-priority (lowest-numbered) pending request wins; the others stay."""
    m = rmake(engine, ["NOOP"])
    for n in (10, 5, 3, 7):
        m.request_interrupt(n)
    steps(m)
    assert int(m.st[Lay.S_LAST_RUPT]) == 3
    assert m.z == 0o4014
    assert m.pending_interrupts == [5, 7, 10]


def test_priority_chain_with_resume(engine):
    """REF §4: each RESUME lets the next pending request in, by priority; finally BRUPT runs."""
    m = rmake(engine, [("CA", K)], mem={K: 0o7})
    for v in (0o4014, 0o4024, 0o4050):
        m.load_fixed(v, [w("RESUME")])
    for n in (10, 5, 3):
        m.request_interrupt(n)
    order = []
    for _ in range(3):
        steps(m)  # entry + RESUME
        order.append(int(m.st[Lay.S_LAST_RUPT]))
        assert reg(m, Lay.ZRUPT) == ORG + 1
        assert reg(m, Lay.BRUPT) == w("CA", K)
    assert order == [3, 5, 10]
    steps(m)
    assert m.a == 0o7
    assert m.z == ORG + 1
    assert int(m.st[Lay.S_RUPTS_TAKEN]) == 3


def test_rupt_after_index_saves_indexed_word(engine):
    """REF §3 INDEX / §4: interrupts may occur between INDEX and the indexed instruction; BRUPT
    is the indexed word (CA 0200 + 2 = CA 0202) and RESUME executes it."""
    m = rmake(engine, [("INDEX", K), ("CA", 0o200)], mem={K: 2, 0o202: 0o1357})
    m.load_fixed(0o4014, [w("RESUME")])
    steps(m)  # INDEX
    m.request_interrupt(Lay.RUPT_T3)
    steps(m)  # entry + RESUME
    assert reg(m, Lay.BRUPT) == w("CA", 0o202)
    assert reg(m, Lay.ZRUPT) == ORG + 2
    assert m.a == 0
    steps(m)  # the substituted BRUPT
    assert m.a == 0o1357
    assert m.z == ORG + 2


def test_isr_changing_brupt_before_resume(engine):
    """REF §4 RESUME: BRUPT (not the memory word at ZRUPT - 1) is executed, so an ISR that
    rewrites BRUPT changes what runs: memory holds CA K (= 1), BRUPT is made CA K+1 (= 2)."""
    m = rmake(engine, ["NOOP", ("CA", K)], mem={K: 0o1, K + 1: 0o2})
    m.load_fixed(0o4014, [w("CA", 0o200), w("TS", Lay.BRUPT), w("RESUME")])
    m.write(0o200, w("CA", K + 1))
    steps(m)  # NOOP
    m.request_interrupt(Lay.RUPT_T3)
    steps(m, 3)  # entry + CA 0200, TS BRUPT, RESUME
    steps(m)
    assert m.a == 0o2
    assert m.z == ORG + 2


# --- EDRUPT --------------------------------------------------------------------------------------


def test_edrupt_without_request_vectors_to_0(engine):
    """REF §4 EDRUPT: with none pending it vectors to address 0; ZRUPT/BRUPT set, ISR flag set,
    extracode cleared; 3 MCT and it counts as an executed instruction."""
    m = rmake(engine, ["EXTEND", ("EDRUPT", 0o0)])
    steps(m)
    assert cost(m) == 3
    assert m.instructions == 2
    assert m.z == 0
    assert reg(m, Lay.ZRUPT) == ORG + 2
    assert reg(m, Lay.BRUPT) == w("EDRUPT", 0)
    assert int(m.st[Lay.S_INISR]) == 1
    assert int(m.st[Lay.S_EXTEND]) == 0
    assert int(m.st[Lay.S_LAST_RUPT]) == 0
    assert int(m.st[Lay.S_RUPTS_TAKEN]) == 1


def test_edrupt_takes_pending_request_even_if_disabled(engine):
    """REF §4 EDRUPT: always enters the interrupt path and takes the highest pending request."""
    m = rmake(engine, ["EXTEND", ("EDRUPT", 0o0)])
    m.st[Lay.S_INTEN] = 0
    m.request_interrupt(Lay.RUPT_UP)
    m.request_interrupt(Lay.RUPT_HAND)
    steps(m)
    assert cost(m) == 3
    assert m.z == 0o4034
    assert m.pending_interrupts == [Lay.RUPT_HAND]
    assert int(m.st[Lay.S_LAST_RUPT]) == Lay.RUPT_UP
    assert reg(m, Lay.ZRUPT) == ORG + 2


# --- GOJAM ---------------------------------------------------------------------------------------


def test_gojam(engine):
    """REF §4 GOJAM / CPU.md GOJAM: Q := Z, Z := 04000, interrupts enabled, ISR and extracode
    cleared, requests and HANDRUPT traps cleared, channels 5, 6, 10-14, 34, 35 zeroed, channel
    33 bit 11 set, RESTART lamp on, 2 MCT; erasable, channel 7 and other inputs kept."""
    m = make(engine, [("CA", K), "EXTEND"], mem={K: 0o7})
    steps(m, 2)
    assert m.z == 0o4002
    for ch in (0o5, 0o6, 0o10, 0o11, 0o12, 0o13, 0o14, 0o34, 0o35):
        m.set_input(ch, 0o1234)
    m.set_input(0o7, 0o100)
    m.set_input(0o15, 0o25)
    m.set_input(0o33, 0o0)
    m.st[Lay.S_OUT10 + 3] = 0o14321
    m.request_interrupt(3)
    m.request_interrupt(5)
    m.st[Lay.S_INTEN] = 0
    m.st[Lay.S_INISR] = 1
    m.st[Lay.S_TRAPS_HAND] = 7
    m.st[Lay.S_RESTART_LAMP] = 0
    before = m.mct
    m.gojam()
    assert m.mct - before == 2
    assert m.z == 0o4000
    assert m.q == 0o4002
    assert int(m.st[Lay.S_INTEN]) == 1
    assert int(m.st[Lay.S_INISR]) == 0
    assert int(m.st[Lay.S_EXTEND]) == 0
    assert int(m.st[Lay.S_RUPTREQ]) == 0
    assert int(m.st[Lay.S_TRAPS_HAND]) == 0
    assert int(m.st[Lay.S_RESTART_LAMP]) == 1
    assert int(m.st[Lay.S_GOJAMS]) == 1
    for ch in (0o5, 0o6, 0o10, 0o11, 0o12, 0o13, 0o14, 0o34, 0o35):
        assert m.read_channel(ch) == 0, oct(ch)
    assert m.relay_rows() == [0] * 16
    assert m.read_channel(0o33) == 0o2000
    assert m.read_channel(0o7) == 0o100
    assert m.read_channel(0o15) == 0o25
    assert m.read(K) == 0o7
    assert m.a == 0o7
    steps(m)  # execution restarts at 04000 (CA K)
    assert m.z == 0o4001


# --- timer interrupts from the scaler ------------------------------------------------------------


def test_t3rupt_from_time3_overflow_at_tick_16(engine):
    """REF §5 / CPU.md scaler: TIME1 and TIME3 PINC at s & 037 == 020, i.e. tick 16 at MCT
    ceil(80*16/3) = 427.  TIME3 = 037777 overflows to +0 and requests T3RUPT, taken at once:
    427 + PINC TIME1 + PINC TIME3 + entry 2 + the TCF at 04014 = 432.  (Tick 8 at MCT 214
    costs the TIME4 PINC on the way.)"""
    m = make(engine, [("TCF", 0o4000)], mem={Lay.TIME3: 0o37777})
    park_vectors(m)
    m.run(until_mct=427)
    assert m.mct == 427
    assert m.read(Lay.TIME3) == 0o37777
    assert m.read(Lay.TIME1) == 0
    assert m.read(Lay.TIME4) == 1
    assert int(m.st[Lay.S_RUPTS_TAKEN]) == 0
    steps(m)
    assert m.read(Lay.TIME1) == 1
    assert m.read(Lay.TIME3) == 0
    assert int(m.st[Lay.S_LAST_RUPT]) == Lay.RUPT_T3
    assert m.z == 0o4014
    assert reg(m, Lay.ZRUPT) == 0o4001
    assert reg(m, Lay.BRUPT) == w("TCF", 0o4000)
    assert m.mct == 432


def test_t6rupt_one_dinc_after_time6_reaches_zero(engine):
    """REF §5 / CPU.md scaler: with channel 13 bit 15 set, TIME6 is DINCed on odd ticks
    (tick 1 at MCT 27, tick 3 at MCT 80).  TIME6 = 1: tick 1 -> -0 (POUT); tick 3 -> ZOUT,
    T6RUPT requested, channel 13 bit 15 cleared."""
    m = make(engine, ["INHINT", ("TCF", 0o4001)], mem={Lay.TIME6: 0o1}, chans={0o13: 0o40000})
    m.run(until_mct=28)
    assert m.read(Lay.TIME6) == 0o77777
    assert int(m.dout[Lay.TIME6, 0]) == 1
    assert not rupt_pending(m, Lay.RUPT_T6)
    m.run(until_mct=80)
    assert not rupt_pending(m, Lay.RUPT_T6)
    steps(m)
    assert rupt_pending(m, Lay.RUPT_T6)
    assert m.read(Lay.TIME6) == 0o77777
    assert int(m.dout[Lay.TIME6, 1]) == 1
    assert m.read_channel(0o13) == 0


# --- counter pulses via the queue ----------------------------------------------------------------


def pulse(engine, counter, kind, value, chans=None):
    """INHINT, then one queued pulse before a 1-MCT NOOP; returns the machine."""
    m = make(engine, ["INHINT", "NOOP"], chans=chans)
    steps(m)
    m.write(counter, value)
    m.queue_counter(counter, kind)
    assert cost(m) == 2  # the pulse (1) + NOOP (1)
    assert int(m.st[Lay.S_CTR_CYCLES]) == 1
    return m


@pytest.mark.parametrize("kind,counter,value,after", [
    ("PINC", Lay.PIPAX, 0o00005, 0o00006),
    ("PINC", Lay.PIPAX, 0o37777, 0o00000),   # overflow to +0
    ("PINC", Lay.PIPAX, 0o77777, 0o00001),   # -0 -> +1
    ("PINC", Lay.PIPAX, 0o77776, 0o77777),   # -1 -> -0
    ("MINC", Lay.PIPAY, 0o00005, 0o00004),
    ("MINC", Lay.PIPAY, 0o00000, 0o77776),   # +0 -> -1
    ("MINC", Lay.PIPAY, 0o77777, 0o77776),   # -0 + (-1) = -1
    ("MINC", Lay.PIPAY, 0o40000, 0o77777),   # overflow to -0
    ("MINC", Lay.PIPAY, 0o00001, 0o77777),   # +1 - 1 = -0 (ones' complement adder)
    ("PCDU", Lay.CDUX, 0o77777, 0o00000),    # two's complement wrap
    ("PCDU", Lay.CDUX, 0o00005, 0o00006),
    ("PCDU", Lay.CDUX, 0o37777, 0o40000),    # no ones'-complement overflow
    ("MCDU", Lay.CDUY, 0o00000, 0o77777),
    ("MCDU", Lay.CDUY, 0o40000, 0o37777),
    ("MCDU", Lay.CDUY, 0o00006, 0o00005),
    ("SHINC", Lay.INLINK, 0o12345, 0o24712),
    ("SHINC", Lay.INLINK, 0o30001, 0o60002),  # 15 data bits: bit 14 moves up to bit 15
    ("SHINC", Lay.INLINK, 0o70001, 0o60002),  # bit 15 shifted out
    ("SHANC", Lay.RNRAD, 0o25252, 0o52525),   # Luminary RADAREAD reads bit 15 of RNRAD
    ("SHANC", Lay.INLINK, 0o12345, 0o24713),
    ("SHANC", Lay.INLINK, 0o00000, 0o00001),
])
def test_counter_pulse_values(engine, kind, counter, value, after):
    """REF §5 / CPU.md counter pulses: one pulse, 1 MCT, no interrupt on these counters."""
    m = pulse(engine, counter, kind, value)
    assert m.read(counter) == after
    assert int(m.st[Lay.S_RUPTREQ]) == 0


def test_pinc_time1_overflow_pincs_time2(engine):
    """CPU.md counter pulses: TIME1 overflow -> PINC TIME2 (no extra MCT)."""
    m = make(engine, ["INHINT", "NOOP"], mem={Lay.TIME1: 0o37777, Lay.TIME2: 0o12})
    steps(m)
    m.queue_counter(Lay.TIME1, "PINC")
    assert cost(m) == 2
    assert m.read(Lay.TIME1) == 0
    assert m.read(Lay.TIME2) == 0o13


@pytest.mark.parametrize("timer,rupt", [(Lay.TIME3, Lay.RUPT_T3), (Lay.TIME4, Lay.RUPT_T4),
                                        (Lay.TIME5, Lay.RUPT_T5)])
def test_pinc_timer_overflow_requests_rupt(engine, timer, rupt):
    """CPU.md counter pulses: PINC overflow of TIME3/4/5 requests T3/T4/T5RUPT."""
    m = pulse(engine, timer, "PINC", 0o37777)
    assert m.read(timer) == 0
    assert m.pending_interrupts == [rupt]


def test_pinc_timer_no_overflow_no_rupt(engine):
    m = pulse(engine, Lay.TIME5, "PINC", 0o37776)
    assert m.read(Lay.TIME5) == 0o37777
    assert m.pending_interrupts == []


def test_queued_t3rupt_taken_when_enabled(engine):
    """REF §4/§5: a T3RUPT requested by a queued PINC is taken at the same boundary when
    interrupts are enabled: pulse 1 + entry 2 + the TCF at 04014 1 = 4 MCT."""
    m = rmake(engine, ["NOOP"], mem={Lay.TIME3: 0o37777})
    m.queue_counter(Lay.TIME3, "PINC")
    assert cost(m) == 4
    assert m.z == 0o4014
    assert reg(m, Lay.ZRUPT) == ORG + 1


@pytest.mark.parametrize("value,after,pm,z", [
    (0o00003, 0o00002, 1, 0),
    (0o00001, 0o77777, 1, 0),    # +1 + (-1) = -0, POUT
    (0o77776, 0o77777, -1, 0),   # -1 + 1 = -0, MOUT
    (0o77772, 0o77773, -1, 0),
])
def test_dinc_steps_toward_zero(engine, value, after, pm, z):
    """CPU.md counter pulses: DINC >0: add -1, POUT; <0: add +1, MOUT; dout records them."""
    m = pulse(engine, Lay.TIME6, "DINC", value, chans={0o13: 0o40000})
    assert m.read(Lay.TIME6) == after
    assert int(m.dout[Lay.TIME6, 0]) == pm
    assert int(m.dout[Lay.TIME6, 1]) == z
    assert not rupt_pending(m, Lay.RUPT_T6)
    assert m.read_channel(0o13) == 0o40000


@pytest.mark.parametrize("value", [0o00000, 0o77777])
def test_dinc_time6_zout_requests_t6rupt(engine, value):
    """CPU.md counter pulses: DINC of ±0: ZOUT, no change; on TIME6 it requests T6RUPT and
    clears channel 13 bit 15 (other bits kept)."""
    m = pulse(engine, Lay.TIME6, "DINC", value, chans={0o13: 0o40003})
    assert m.read(Lay.TIME6) == value
    assert int(m.dout[Lay.TIME6, 1]) == 1
    assert int(m.dout[Lay.TIME6, 0]) == 0
    assert rupt_pending(m, Lay.RUPT_T6)
    assert m.read_channel(0o13) == 0o3


def test_dinc_zout_on_other_counter_no_rupt(engine):
    """CPU.md counter pulses: ZOUT on a counter other than TIME6 requests nothing."""
    m = pulse(engine, Lay.GYROCMD, "DINC", 0o0, chans={0o13: 0o40000})
    assert int(m.dout[Lay.GYROCMD, 1]) == 1
    assert m.pending_interrupts == []
    assert m.read_channel(0o13) == 0o40000


def test_two_counters_due_together_cost_2(engine):
    """CPU.md boundary 2d: every due row is serviced once, 1 MCT each."""
    m = make(engine, ["INHINT", "NOOP"])
    steps(m)
    m.queue_counter(Lay.PIPAX, "PINC")
    m.queue_counter(Lay.CDUZ, "MCDU")
    assert cost(m) == 3
    assert m.read(Lay.PIPAX) == 1
    assert m.read(Lay.CDUZ) == 0o77777
