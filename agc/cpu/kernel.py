"""The Block II CPU as one numba kernel over the machine's flat arrays.

``run_k`` executes instructions, interrupts, counter sequences, timers and hardware alarms
exactly as docs/cpu.md specifies, until an MCT budget, an instruction budget, a trap address or
a watched channel write.  Instruction semantics: agc_block2_reference.md section 3 (REF §3).

Conventions: every value is a Python/numba int64 holding a 15-bit word (0..077777) or a
16-bit accumulator word (0..0177777); helpers end in ``_k``.  Registers 0-7 live in mem[0..7]
with A, L, Q in 16 bits.  During an instruction mem[Z] holds the *next* Z (address + 1), so a
write to Z is a jump and a skip is ``mem[Z] += n``.
"""

from __future__ import annotations

from ..jit import kernel
from ..layout import (
    A, BB, BRUPT, CH13_T6_ENABLE, CH77_NIGHT_WATCHMAN, CH77_PARITY_FAIL, CH77_RUPT_LOCK,
    CH77_TC_TRAP, CTRQ_CAP, DINC, EB, FB, FIXED_BANKS, L, MCDU, MINC, NEVER, PCDU, PINC, Q,
    Q_COUNT, Q_CTR, Q_DUE, Q_INTERVAL, Q_KIND, S_ALARM_ENABLE, S_CHECK_PARITY, S_CQ_DUE,
    S_CTR_CYCLES, S_DOWNLINK, S_DOWNRUPT_AT, S_EXTEND, S_GOJAMS, S_INDEX, S_INISR, S_INTEN,
    S_ISR_MCT, S_ISR_START, S_LAST_RUPT, S_MCT, S_NEXT_TICK, S_NINSTR, S_NORUPT, S_NOTC, S_NW, S_OUT10,
    S_HIDDEN, S_PARITY_FAIL, S_RESTART_LAMP, S_RUPTLOCK, S_RUPTREQ, S_RUPTS_TAKEN, S_SCALER, S_STOP_CH,
    S_STOP_VAL, S_SUBST, S_TCTRAP, S_TRAP_SKIP, S_TRAPS_HAND, SHANC, SHINC, STOP_BUDGET,
    STOP_CHANNEL, STOP_INSTR, STOP_TRAP, TIME1, TIME2, TIME3, TIME4, TIME5, TIME6,
    TRAP_ERASABLE_BASE, Z, ZRUPT,
)

M15 = 0o77777
M16 = 0o177777
DOWNRUPT_DELAY = 1706  # 20 ms = 85333.33/50 MCT, rounded down (docs/cpu.md)


# --- word arithmetic (REF §1) ------------------------------------------------------------
@kernel(inline=True)
def sx_k(w):
    """Sign-extend a 15-bit word to 16 bits."""
    return (w & M15) | ((w << 1) & 0o100000)


@kernel(inline=True)
def oc_k(v):
    """Overflow-correct a 16-bit value to 15 bits (bit 16 becomes bit 15)."""
    return (v & 0o37777) | ((v >> 1) & 0o40000)


@kernel(inline=True)
def reg16_k(mem, k):
    """A central register as an operand: A, L, Q are 16 bits; EB, FB, Z, BB, ZERO hold 15 bits
    and reach the 16-bit bus sign-extended (REF §3: XCH, CA ... take SignExtend(K))."""
    if k > 2:
        return sx_k(mem[k])
    return mem[k]


@kernel(inline=True)
def setreg_k(mem, k, v):
    """Write a 16-bit value into a central register: A, L, Q keep 16 bits, the 15-bit registers
    take it overflow-corrected, ZERO ignores it."""
    if k <= 2:
        mem[k] = v & M16
    elif k != 7:
        mem[k] = oc_k(v)


@kernel(inline=True)
def add16_k(a, b):
    """16-bit ones'-complement add with end-around carry."""
    s = a + b
    if s & 0o200000:
        s = (s + 1) & M16
    return s


@kernel(inline=True)
def ovf_k(v):
    """+1 / -1 / 0 for positive overflow, negative overflow, none, of a 16-bit value."""
    t = v & 0o140000
    if t == 0o40000:
        return 1
    if t == 0o100000:
        return -1
    return 0


@kernel(inline=True)
def mag15_k(w):
    """Magnitude of a 15-bit ones'-complement word."""
    if w & 0o40000:
        return (~w) & M15
    return w


@kernel(inline=True)
def int15_k(w):
    if w & 0o40000:
        return -((~w) & M15)
    return w


@kernel(inline=True)
def word15_k(n):
    if n < 0:
        return (~(-n)) & M15
    return n & M15


# --- memory --------------------------------------------------------------------------------
@kernel(inline=True)
def fixed_index_k(mem, chan, addr):
    """rom index of a 12-bit fixed address (02000-07777), or -1 for a bank that does not exist."""
    if addr >= 0o6000:
        return 3 * 0o2000 + (addr - 0o6000)
    if addr >= 0o4000:
        return 2 * 0o2000 + (addr - 0o4000)
    bank = (mem[FB] >> 10) & 0o37
    if bank >= 0o30 and (chan[7] & 0o100) != 0:
        bank += 0o10
    if bank >= FIXED_BANKS:
        return -1
    return bank * 0o2000 + (addr - 0o2000)


@kernel(inline=True)
def erasable_index_k(mem, addr):
    if addr < 0o1400:
        return addr
    return ((mem[EB] >> 8) & 7) * 0o400 + (addr - 0o1400)


@kernel(inline=True)
def read_k(mem, rom, parity, chan, st, addr):
    """Read the 15-bit word at a 12-bit address >= 010 (erasable or fixed)."""
    if addr == 0o67:
        st[S_NW] = 0
    if addr < 0o2000:
        i = erasable_index_k(mem, addr)
        if i < 8:  # E0,1400-1407: the core cells behind the central registers
            return st[S_HIDDEN + i]
        return mem[i] & M15
    i = fixed_index_k(mem, chan, addr)
    if i < 0:
        st[S_PARITY_FAIL] = 1
        return 0
    w = rom[i]
    if st[S_CHECK_PARITY] != 0 and parity_bad_k(w, parity[i]):
        st[S_PARITY_FAIL] = 1
    return w


@kernel(inline=True)
def parity_bad_k(w, p):
    """True if the 16-bit word (15 data bits + parity bit) has even parity (REF §1: odd)."""
    x = ((w & M15) << 1) | (p & 1)
    n = 0
    while x:
        n ^= x & 1
        x >>= 1
    return n != 1


@kernel(inline=True)
def write15_k(mem, st, addr, w):
    """Store a 15-bit word at a 12-bit address >= 010, editing CYR/SR/CYL/EDOP; fixed ignored."""
    if addr == 0o67:
        st[S_NW] = 0
    if addr >= 0o2000:
        return
    w &= M15
    if addr < 0o24 and addr >= 0o20:
        if addr == 0o20:  # CYR: cycle right
            w = (w >> 1) | ((w & 1) << 14)
        elif addr == 0o21:  # SR: shift right, sign kept
            w = (w >> 1) | (w & 0o40000)
        elif addr == 0o22:  # CYL: cycle left
            w = ((w << 1) & M15) | (w >> 14)
        else:  # EDOP: bits 14-8 to 7-1
            w = (w >> 7) & 0o177
    i = erasable_index_k(mem, addr)
    if i < 8:
        st[S_HIDDEN + i] = w
    else:
        mem[i] = w


@kernel(inline=True)
def load16_k(mem, rom, parity, chan, st, addr):
    """An operand as a 16-bit value: A, L, Q as they are, other registers and memory
    sign-extended."""
    if addr < 8:
        return reg16_k(mem, addr)
    return sx_k(read_k(mem, rom, parity, chan, st, addr))


@kernel(inline=True)
def store16_k(mem, st, addr, v):
    """Store a 16-bit value: A, L, Q keep 16 bits, the other registers and memory get it
    overflow-corrected (ZERO ignores it)."""
    if addr < 8:
        setreg_k(mem, addr, v)
    else:
        write15_k(mem, st, addr, oc_k(v))


@kernel(inline=True)
def rewrite_k(mem, st, addr, w):
    """Instructions that rewrite their operand re-edit the editing registers (REF §2)."""
    if addr >= 0o20 and addr < 0o24:
        write15_k(mem, st, addr, w)


# --- channels ------------------------------------------------------------------------------
@kernel
def cpu_write_channel_k(mem, chan, st, ch, v):
    """A CPU write of a 15-bit value to channel ``ch`` (not 1, 2); returns the value stored."""
    v &= M15
    if ch == 7:
        v &= 0o160
    elif ch == 0o13:
        if v & 0o4000:
            st[S_TRAPS_HAND] |= 1
        if v & 0o10000:
            st[S_TRAPS_HAND] |= 2
        if v & 0o20000:
            st[S_TRAPS_HAND] |= 4
        v &= 0o43777
    elif ch == 0o33:
        v = chan[0o33] | 0o76000
    elif ch == 0o77:
        v = 0
    elif ch == 0o11:
        if v & 0o1000:
            st[S_RESTART_LAMP] = 0
    elif ch == 0o10:
        st[S_OUT10 + ((v >> 11) & 0o17)] = v
    elif ch == 0o34 or ch == 0o35:
        st[S_DOWNLINK] |= 1 if ch == 0o34 else 2
        if st[S_DOWNLINK] == 3:
            st[S_DOWNLINK] = 0
            st[S_DOWNRUPT_AT] = st[S_MCT] + DOWNRUPT_DELAY
    chan[ch] = v
    return v


# --- counters (REF §5) -----------------------------------------------------------------------
@kernel
def counter_pulse_k(mem, chan, st, dout, ctr, kind):
    """One unprogrammed sequence on counter cell ``ctr`` with its side effects; 1 MCT."""
    v = mem[ctr]
    ovf = 0
    if kind == PINC or kind == MINC:
        # through the ones'-complement adder: -0 + 1 = +1, +1 - 1 = -0, 37777 + 1 overflows
        s = add16_k(sx_k(v), 1 if kind == PINC else 0o177776)
        if ovf_k(s) != 0:
            ovf = 1
        v = oc_k(s)
    elif kind == PCDU:
        v = (v + 1) & M15
    elif kind == MCDU:
        v = (v - 1) & M15
    elif kind == DINC:
        if v == 0 or v == M15:
            ovf = 1
            dout[ctr, 1] += 1
        elif v & 0o40000:
            v = add16_k(sx_k(v), 1) & M15
            dout[ctr, 0] -= 1
        else:
            v = add16_k(sx_k(v), 0o177776) & M15
            dout[ctr, 0] += 1
    elif kind == SHINC or kind == SHANC:
        # 15 data bits: Luminary's RADAREAD takes bit 15 of RNRAD (DOUBLE, MASK BIT1) as the
        # top of a 15-bit count (docs/cpu.md)
        if v & 0o40000:
            ovf = 1
        v = ((v << 1) + (1 if kind == SHANC else 0)) & 0o77777
    mem[ctr] = v
    st[S_MCT] += 1
    st[S_CTR_CYCLES] += 1
    if ovf and kind == PINC:
        if ctr == TIME1:
            pinc_time2_k(mem)
        elif ctr == TIME3:
            st[S_RUPTREQ] |= 1 << 3
        elif ctr == TIME4:
            st[S_RUPTREQ] |= 1 << 4
        elif ctr == TIME5:
            st[S_RUPTREQ] |= 1 << 2
    elif ovf and kind == DINC:
        if ctr == TIME6:
            st[S_RUPTREQ] |= 1 << 1
            chan[0o13] &= ~CH13_T6_ENABLE & M15


@kernel(inline=True)
def pinc_time2_k(mem):
    mem[TIME2] = oc_k(add16_k(sx_k(mem[TIME2]), 1))


@kernel
def timer_side_effects_k(mem, st, addr, s16):
    """INCR/AUG overflow of TIME1 carries into TIME2; of TIME3/4/5 requests their RUPT."""
    if ovf_k(s16) == 0:
        return
    if addr == TIME1:
        pinc_time2_k(mem)
    elif addr == TIME3:
        st[S_RUPTREQ] |= 1 << 3
    elif addr == TIME4:
        st[S_RUPTREQ] |= 1 << 4
    elif addr == TIME5:
        st[S_RUPTREQ] |= 1 << 2


@kernel
def tick_k(mem, chan, st, dout):
    """Process one 3200 Hz scaler tick (docs/cpu.md); returns the channel-77 alarm bits raised."""
    k = st[S_SCALER] + 1
    st[S_SCALER] = k
    st[S_NEXT_TICK] = (80 * (k + 1) + 2) // 3
    s = k & 0o37777
    chan[4] = s
    chan[3] = (k >> 14) & 0o37777
    alarms = 0
    s12 = s & 0o7777
    if s12 == 0o4000:
        st[S_NW] = 1
    elif s12 == 0:
        if st[S_NW] != 0:
            alarms |= CH77_NIGHT_WATCHMAN
    s9 = s & 0o777
    if s9 == 0o400:
        st[S_RUPTLOCK] = 1
        st[S_NORUPT] = 1
    elif s9 == 0o300:
        if st[S_RUPTLOCK] != 0 or st[S_NORUPT] != 0:
            alarms |= CH77_RUPT_LOCK
    s5 = s & 0o37
    if s5 == 0o20:
        st[S_TCTRAP] = 1
        st[S_NOTC] = 1
    elif s5 == 0:
        if st[S_TCTRAP] != 0 or st[S_NOTC] != 0:
            alarms |= CH77_TC_TRAP
    if s5 == 0o20:
        counter_pulse_k(mem, chan, st, dout, TIME1, PINC)
        counter_pulse_k(mem, chan, st, dout, TIME3, PINC)
    elif s5 == 0:
        counter_pulse_k(mem, chan, st, dout, TIME5, PINC)
    elif s5 == 0o10:
        counter_pulse_k(mem, chan, st, dout, TIME4, PINC)
    if (s & 1) != 0 and (chan[0o13] & CH13_T6_ENABLE) != 0:
        counter_pulse_k(mem, chan, st, dout, TIME6, DINC)
    traps = st[S_TRAPS_HAND]
    if traps != 0:
        if (traps & 1) != 0 and (chan[0o31] & 0o77) != 0o77:
            traps &= ~1
            st[S_RUPTREQ] |= 1 << 10
        if (traps & 2) != 0 and (chan[0o31] & 0o7700) != 0o7700:
            traps &= ~2
            st[S_RUPTREQ] |= 1 << 10
        if (traps & 4) != 0 and (chan[0o32] & 0o1777) != 0o1777:
            traps &= ~4
            st[S_RUPTREQ] |= 1 << 10
        st[S_TRAPS_HAND] = traps
    return alarms


@kernel
def service_queue_k(mem, chan, st, ctrq, dout, native):
    """Service every due counter-queue row once, in counter-address order (docs/cpu.md).
    ``native``: the catch-up after a native service's MCTs, during which the CPU would have
    serviced each row at its due times: the next pulse is due ``interval`` after this one's
    due time (plus its own MCT), not after now, so a steady pulse train keeps its rate."""
    now = st[S_MCT]
    n = 0
    order = []
    for r in range(CTRQ_CAP):
        if ctrq[r, Q_COUNT] > 0 and ctrq[r, Q_DUE] <= now:
            order.append(r)
            n += 1
    # insertion sort by (counter, row)
    for i in range(1, n):
        j = i
        while j > 0 and ctrq[order[j - 1], Q_CTR] > ctrq[order[j], Q_CTR]:
            t = order[j - 1]
            order[j - 1] = order[j]
            order[j] = t
            j -= 1
    for i in range(n):
        r = order[i]
        counter_pulse_k(mem, chan, st, dout, ctrq[r, Q_CTR], ctrq[r, Q_KIND])
        ctrq[r, Q_COUNT] -= 1
        if native:
            ctrq[r, Q_DUE] = ctrq[r, Q_DUE] + 1 + max(ctrq[r, Q_INTERVAL], 0)
        else:
            ctrq[r, Q_DUE] = st[S_MCT] + max(ctrq[r, Q_INTERVAL], 1)
    due = NEVER
    for r in range(CTRQ_CAP):
        if ctrq[r, Q_COUNT] > 0 and ctrq[r, Q_DUE] < due:
            due = ctrq[r, Q_DUE]
    st[S_CQ_DUE] = due


@kernel
def gojam_k(mem, chan, st):
    """Hardware restart (docs/cpu.md GOJAM); 2 MCT."""
    mem[Q] = mem[Z] & M16
    mem[Z] = 0o4000
    st[S_INTEN] = 1
    st[S_INISR] = 0
    st[S_EXTEND] = 0
    st[S_INDEX] = 0
    st[S_SUBST] = 0
    st[S_RUPTREQ] = 0
    st[S_TRAPS_HAND] = 0
    st[S_PARITY_FAIL] = 0
    for ch in (0o5, 0o6, 0o10, 0o11, 0o12, 0o13, 0o14, 0o34, 0o35):
        chan[ch] = 0
    for r in range(16):
        st[S_OUT10 + r] = 0
    chan[0o33] |= 0o2000
    st[S_DOWNRUPT_AT] = -1
    st[S_DOWNLINK] = 0
    st[S_RESTART_LAMP] = 1
    st[S_GOJAMS] += 1
    st[S_MCT] += 2


@kernel
def hardware_work_k(mem, chan, st, ctrq, dout):
    """Step 2 of the boundary: alarms/GOJAM, scaler ticks, DOWNRUPT, counter queue, until idle."""
    work_k(mem, chan, st, ctrq, dout, False)


@kernel(inline=True)
def work_k(mem, chan, st, ctrq, dout, quiet_tc):
    """hardware_work_k's loop; ``quiet_tc``: clear the TC-trap monitor before every tick (the
    time of a native service)."""
    while True:
        busy = False
        if st[S_PARITY_FAIL] != 0:
            st[S_PARITY_FAIL] = 0
            chan[0o77] |= CH77_PARITY_FAIL
            if st[S_ALARM_ENABLE] & 1:
                gojam_k(mem, chan, st)
            busy = True
        while st[S_NEXT_TICK] <= st[S_MCT]:
            if quiet_tc:
                st[S_TCTRAP] = 0
                st[S_NOTC] = 0
            alarms = tick_k(mem, chan, st, dout)
            if alarms != 0:
                chan[0o77] |= alarms
                en = st[S_ALARM_ENABLE]
                fire = ((alarms & CH77_TC_TRAP) != 0 and (en & 2) != 0) or \
                       ((alarms & CH77_RUPT_LOCK) != 0 and (en & 4) != 0) or \
                       ((alarms & CH77_NIGHT_WATCHMAN) != 0 and (en & 8) != 0)
                if fire:
                    gojam_k(mem, chan, st)
            busy = True
        if st[S_DOWNRUPT_AT] >= 0 and st[S_DOWNRUPT_AT] <= st[S_MCT]:
            st[S_RUPTREQ] |= 1 << 8
            st[S_DOWNRUPT_AT] = -1
            busy = True
        if st[S_CQ_DUE] <= st[S_MCT]:
            service_queue_k(mem, chan, st, ctrq, dout, quiet_tc)
            busy = True
        if not busy:
            if quiet_tc:
                st[S_TCTRAP] = 0
                st[S_NOTC] = 0
            return


@kernel
def native_work_k(mem, chan, st, ctrq, dout):
    """hardware_work_k for the time a native service has just charged: the service stands
    for instructions of both kinds (TCs and others), so the TC-trap monitor is kept quiet tick
    by tick, as the instructions it replaces would have kept it."""
    work_k(mem, chan, st, ctrq, dout, True)


@kernel(inline=True)
def next_event_k(st):
    e = st[S_NEXT_TICK]
    if st[S_CQ_DUE] < e:
        e = st[S_CQ_DUE]
    d = st[S_DOWNRUPT_AT]
    if d >= 0 and d < e:
        e = d
    return e


# --- division (REF §3 DV) --------------------------------------------------------------------
@kernel
def dv_hardware_k(a, l, d):
    """Register-level model of the divide sequence, used for the cases REF §3 calls nonsense
    (dividend not smaller than the divisor, or a divisor with overflow).  Returns (A, L)."""
    ds = a & 0o100000
    if ds == 0:
        a = (~a) & M16
    if a == M16:
        ds = l & 0o100000
    if ds != 0:
        l = (~l) & M16
    l = add16_k(l, 0o40000)
    if ovf_k(l) != 1:
        a = add16_k(a, 1)
    rem = a
    dvs = d & 0o100000
    if dvs != 0:
        d = (~d) & M16
    qs = l & 0o100000
    quo = qs | ((l & 0o37777) << 1) | (qs >> 15)
    for _ in range(14):
        quo = (quo << 1) & M16
        rs = rem & 0o100000
        rem = rs | ((rem & 0o37777) << 1)
        if (quo & 0o100000) == 0:
            rem |= rs >> 15
        s = add16_k(rem, d)
        if s & 0o100000:
            quo |= 1
            rem = s
    a = qs | (quo & M15)
    ra = ((~a) & M16) if ds != dvs else a
    rl = rem if ds != 0 else ((~rem) & M16)
    return ra, rl


@kernel
def op_dv_k(mem, rom, parity, chan, st, k):
    a16 = mem[A]
    l16 = mem[L]
    a15 = oc_k(a16)
    l15 = l16 & M15
    # sign-normalise the dividend (REF §1 sign agreement)
    if a15 == 0 or a15 == M15:
        hi = M15 if (l15 & 0o40000) else 0
        lo = l15
    else:
        hi = a15
        lo = l15
        if (l15 & 0o40000) != (a15 & 0o40000):
            if l15 == 0 or l15 == M15:
                lo = M15 if (a15 & 0o40000) else 0
            else:
                mh = mag15_k(a15) - 1
                ml = 0o40000 - mag15_k(l15)
                if a15 & 0o40000:
                    hi = (~mh) & M15
                    lo = (~ml) & M15
                else:
                    hi = mh
                    lo = ml
    abs_a = mag15_k(hi)
    abs_l = mag15_k(lo)
    neg_dividend = ((abs_a == 0 and (l16 & 0o100000) != 0) or
                    (abs_a != 0 and (a16 & 0o100000) != 0))
    if k == A:
        d16 = a16 if (a16 & 0o100000) else ((~a16) & M16)
    elif k == L:
        d16 = ((~l16) & M16) if neg_dividend else l16
        d16 = sx_k(oc_k(add16_k(d16, 0o40000)))
    elif k == Z:
        d16 = mem[Z] | (0o100000 if neg_dividend else 0)
    elif k < 8:
        d16 = reg16_k(mem, k)
    else:
        d16 = sx_k(read_k(mem, rom, parity, chan, st, k))
    dk = oc_k(d16)
    abs_k = mag15_k(dk)
    if abs_a > abs_k or (abs_a == abs_k and abs_l != 0) or ovf_k(d16) != 0:
        ra, rl = dv_hardware_k(a16, l16, d16)
        mem[A] = ra
        mem[L] = rl
    elif abs_a == 0 and abs_l == 0:
        if (l15 & 0o40000) == (dk & 0o40000):
            w = 0o37777 if abs_k == 0 else 0
        else:
            w = 0o40000 if abs_k == 0 else M15
        mem[A] = sx_k(w)
    elif abs_a == abs_k and abs_l == 0:
        mem[A] = sx_k(0o37777 if hi == dk else 0o40000)
        mem[L] = sx_k(hi)
    else:
        mag = abs_a * 0o40000 + abs_l
        dividend = -mag if (hi & 0o40000) else mag
        divisor = int15_k(dk)
        qm = abs(dividend) // abs(divisor)
        quo = qm if (dividend < 0) == (divisor < 0) else -qm
        rem = dividend - quo * divisor
        # the quotient's sign is the sign product even when it is zero (the divide sequence
        # complements a zero quotient too)
        mem[A] = sx_k(qm if (dividend < 0) == (divisor < 0) else (~qm) & M15)
        if rem == 0:
            mem[L] = M16 if dividend < 0 else 0
        else:
            mem[L] = sx_k(word15_k(rem))


@kernel
def op_mp_k(mem, rom, parity, chan, st, k):
    a = oc_k(mem[A])
    if k < 8:
        b = oc_k(reg16_k(mem, k))
    else:
        b = read_k(mem, rom, parity, chan, st, k)
    if b == 0 or b == M15:
        hi = 0
        lo = 0
    elif a == 0 or a == M15:
        if (a == 0 and (b & 0o40000) != 0) or (a == M15 and (b & 0o40000) == 0):
            hi = M15
            lo = M15
        else:
            hi = 0
            lo = 0
    else:
        p = int15_k(a) * int15_k(b)
        m = abs(p)
        hi = m >> 14
        lo = m & 0o37777
        if p < 0:
            hi = (~hi) & M15
            lo = (~lo) & M15
    mem[A] = sx_k(hi)
    mem[L] = sx_k(lo)


# --- the run loop ------------------------------------------------------------------------------
@kernel
def run_k(mem, rom, parity, chan, st, ctrq, traps, watch, dout, target_mct, target_instr):
    """Run until a budget, a trap or a watched channel write; returns a STOP_* code."""
    while True:
        # 1. stop checks
        if st[S_MCT] >= target_mct:
            return STOP_BUDGET
        if st[S_NINSTR] >= target_instr:
            return STOP_INSTR
        # 2. hardware work due
        if st[S_PARITY_FAIL] != 0 or st[S_MCT] >= next_event_k(st):
            hardware_work_k(mem, chan, st, ctrq, dout)
        # 3. fetch
        pc = mem[Z] & 0o7777
        ext = st[S_EXTEND]
        pfail = 0
        if pc < 0o2000:
            full = TRAP_ERASABLE_BASE + erasable_index_k(mem, pc)
        else:
            full = fixed_index_k(mem, chan, pc)
        if st[S_SUBST] != 0:
            word = mem[BRUPT] & M15
        else:
            if pc < 8:
                raw = oc_k(mem[pc])  # a register fetched as an instruction: its true sign
            elif pc < 0o2000:
                if pc == 0o67:
                    st[S_NW] = 0
                i = full - TRAP_ERASABLE_BASE
                raw = st[S_HIDDEN + i] if i < 8 else mem[i] & M15
            elif full < 0:
                raw = 0  # a bank that does not exist: parity failure
                pfail = 1
            else:
                raw = rom[full]
                if st[S_CHECK_PARITY] != 0 and parity_bad_k(raw, parity[full]):
                    pfail = 1
            idx = st[S_INDEX]
            if idx != 0:
                word = oc_k(add16_k(sx_k(idx), sx_k(raw))) & M15
            else:
                word = raw
        # 4. interrupts (REF §4)
        edrupt = ext != 0 and (word >> 9) == 7
        rq = st[S_RUPTREQ]
        if edrupt or (rq != 0 and st[S_INTEN] != 0 and st[S_INISR] == 0 and ext == 0
                      and ovf_k(mem[A]) == 0 and word != 3 and word != 4 and word != 6):
            n = 0
            for i in range(1, 11):
                if rq & (1 << i):
                    n = i
                    break
            if n > 0 or edrupt:
                if n > 0:
                    st[S_RUPTREQ] = rq & ~(1 << n)
                    mem[Z] = 0o4000 + 4 * n
                else:
                    mem[Z] = 0
                mem[ZRUPT] = (pc + 1) & M15
                mem[BRUPT] = word
                st[S_EXTEND] = 0
                st[S_INDEX] = 0
                st[S_SUBST] = 0
                st[S_TRAP_SKIP] = 0
                st[S_INISR] = 1
                st[S_ISR_START] = st[S_MCT]
                st[S_LAST_RUPT] = n
                st[S_RUPTS_TAKEN] += 1
                if pfail != 0:
                    st[S_PARITY_FAIL] = 1
                # the alarm monitors see the entry as an instruction in an ISR, not a TC
                st[S_NORUPT] = 0
                st[S_TCTRAP] = 0
                if edrupt:
                    st[S_MCT] += 3
                    st[S_NINSTR] += 1
                else:
                    st[S_MCT] += 2
                continue
        # 5. traps
        if full >= 0 and traps[full] != 0 and st[S_TRAP_SKIP] == 0:
            return STOP_TRAP
        st[S_TRAP_SKIP] = 0
        if pfail != 0:
            st[S_PARITY_FAIL] = 1
        # 6. execute
        st[S_INDEX] = 0
        st[S_SUBST] = 0
        st[S_EXTEND] = 0
        mem[Z] = pc + 1
        eb0 = mem[EB]
        fb0 = mem[FB]
        bb0 = mem[BB]
        cost = 2
        tc = 0
        wch = -1
        wval = 0
        op = word >> 12
        if ext == 0:
            if op == 0:  # TC and its special addresses
                k = word & 0o7777
                cost = 1
                if k == 3:
                    st[S_INTEN] = 1
                elif k == 4:
                    st[S_INTEN] = 0
                elif k == 6:
                    st[S_EXTEND] = 1
                else:
                    if k != Q:
                        mem[Q] = mem[Z]
                    mem[Z] = k
                    tc = 1
            elif op == 1:
                k = word & 0o7777
                if k < 0o2000:  # CCS
                    if k < 8:
                        v = reg16_k(mem, k)
                        w = oc_k(v)
                        o = ovf_k(v)
                        if v & 0o100000:
                            d = (~v) & M16
                        else:
                            d = v
                        mem[A] = d - 1 if d > 1 else 0
                    else:
                        w = read_k(mem, rom, parity, chan, st, k)
                        o = 0
                        d = mag15_k(w)
                        mem[A] = d - 1 if d > 1 else 0
                        rewrite_k(mem, st, k, w)
                    if o == 1:
                        pass
                    elif o == -1:
                        mem[Z] += 2
                    elif w == 0:
                        mem[Z] += 1
                    elif w == M15:
                        mem[Z] += 3
                    elif w & 0o40000:
                        mem[Z] += 2
                else:  # TCF
                    mem[Z] = k
                    cost = 1
                    tc = 1
            elif op == 2:
                qc = (word >> 10) & 3
                k = word & 0o1777
                if qc == 0:  # DAS (k = address of the low word)
                    cost = 3
                    if k == L:  # DDOUBL
                        lsw = add16_k(mem[L], mem[L])
                        msw = add16_k(mem[A], mem[A])
                        o = ovf_k(lsw)
                        if o == 1:
                            msw = add16_k(msw, 1)
                        elif o == -1:
                            msw = add16_k(msw, 0o177776)
                        mem[A] = msw
                        mem[L] = sx_k(oc_k(lsw))
                    else:
                        hk = (k - 1) & 0o1777
                        lsw = add16_k(mem[L], load16_k(mem, rom, parity, chan, st, k))
                        msw = add16_k(mem[A], load16_k(mem, rom, parity, chan, st, hk))
                        o = ovf_k(lsw)
                        if o == 1:
                            msw = add16_k(msw, 1)
                        elif o == -1:
                            msw = add16_k(msw, 0o177776)
                        lsw = oc_k(lsw)
                        o = ovf_k(msw)
                        mem[A] = 1 if o == 1 else (0o177776 if o == -1 else 0)
                        mem[L] = 0
                        if k < 8:
                            if k != 7:
                                setreg_k(mem, k, sx_k(lsw))
                        else:
                            write15_k(mem, st, k, lsw)
                        store16_k(mem, st, hk, msw)
                elif qc == 1:  # LXCH
                    if k == L:
                        pass
                    elif k < 8:
                        t = mem[L]
                        mem[L] = reg16_k(mem, k)
                        if k != 7:
                            setreg_k(mem, k, t)
                    else:
                        t = read_k(mem, rom, parity, chan, st, k)
                        write15_k(mem, st, k, oc_k(mem[L]))
                        mem[L] = sx_k(t)
                elif qc == 2:  # INCR
                    if k < 8:
                        if k != 7:
                            setreg_k(mem, k, add16_k(1, reg16_k(mem, k)))
                    else:
                        s = add16_k(1, sx_k(read_k(mem, rom, parity, chan, st, k)))
                        write15_k(mem, st, k, oc_k(s))
                        timer_side_effects_k(mem, st, k, s)
                else:  # ADS
                    if k == A:
                        acc = add16_k(mem[A], mem[A])
                    else:
                        acc = add16_k(mem[A], load16_k(mem, rom, parity, chan, st, k))
                    mem[A] = acc
                    if k != A:
                        store16_k(mem, st, k, acc)
            elif op == 3:  # CA
                k = word & 0o7777
                if k == A:
                    pass
                elif k < 8:
                    mem[A] = reg16_k(mem, k)
                else:
                    w = read_k(mem, rom, parity, chan, st, k)
                    mem[A] = sx_k(w)
                    rewrite_k(mem, st, k, w)
            elif op == 4:  # CS
                k = word & 0o7777
                tc = 1
                if k < 8:
                    mem[A] = (~reg16_k(mem, k)) & M16
                else:
                    w = read_k(mem, rom, parity, chan, st, k)
                    mem[A] = sx_k((~w) & M15)
                    rewrite_k(mem, st, k, w)
            elif op == 5:
                qc = (word >> 10) & 3
                k = word & 0o1777
                if qc == 0:  # INDEX, or RESUME for INDEX 17
                    if k == BRUPT:
                        mem[Z] = (mem[ZRUPT] - 1) & M16
                        st[S_INISR] = 0
                        st[S_SUBST] = 1
                        st[S_ISR_MCT] += st[S_MCT] + 2 - st[S_ISR_START]
                    elif k < 8:
                        st[S_INDEX] = oc_k(reg16_k(mem, k))
                    else:
                        st[S_INDEX] = read_k(mem, rom, parity, chan, st, k)
                elif qc == 1:  # DXCH (k = address of the low word)
                    cost = 3
                    tc = 1
                    if k == L:
                        mem[L] = sx_k(oc_k(mem[L]))
                    else:
                        hk = (k - 1) & 0o1777
                        if k < 8:
                            t = reg16_k(mem, k)
                            if k != 7:
                                setreg_k(mem, k, mem[L])
                            mem[L] = t
                        else:
                            t = sx_k(read_k(mem, rom, parity, chan, st, k))
                            write15_k(mem, st, k, oc_k(mem[L]))
                            mem[L] = t
                        mem[L] = sx_k(oc_k(mem[L]))
                        if hk < 8:
                            t = reg16_k(mem, hk)
                            setreg_k(mem, hk, mem[A])
                            mem[A] = t
                        else:
                            t = sx_k(read_k(mem, rom, parity, chan, st, hk))
                            write15_k(mem, st, hk, oc_k(mem[A]))
                            mem[A] = t
                elif qc == 2:  # TS, OVSK, TCAA
                    tc = 1
                    acc = mem[A]
                    o = ovf_k(acc)
                    if k == A:
                        if o != 0:
                            mem[Z] += 1
                    elif k == Z:
                        mem[Z] = acc & M15
                        if o != 0:
                            mem[A] = 1 if o == 1 else 0o177776
                    else:
                        store16_k(mem, st, k, acc)
                        if o != 0:
                            mem[A] = 1 if o == 1 else 0o177776
                            mem[Z] += 1
                else:  # XCH
                    tc = 1
                    if k == A:
                        pass
                    elif k < 8:
                        t = reg16_k(mem, k)
                        if k != 7:
                            setreg_k(mem, k, mem[A])
                        mem[A] = t
                    else:
                        t = read_k(mem, rom, parity, chan, st, k)
                        write15_k(mem, st, k, oc_k(mem[A]))
                        mem[A] = sx_k(t)
            elif op == 6:  # AD
                k = word & 0o7777
                if k == A:
                    mem[A] = add16_k(mem[A], mem[A])
                elif k < 8:
                    mem[A] = add16_k(mem[A], reg16_k(mem, k))
                else:
                    w = read_k(mem, rom, parity, chan, st, k)
                    mem[A] = add16_k(mem[A], sx_k(w))
                    rewrite_k(mem, st, k, w)
            else:  # MASK
                k = word & 0o7777
                if k < 8:
                    mem[A] = mem[A] & reg16_k(mem, k)
                else:
                    w = read_k(mem, rom, parity, chan, st, k)
                    mem[A] = sx_k(oc_k(mem[A]) & w)
        else:
            if op == 0:  # I/O channel instructions
                pp = (word >> 9) & 7
                ch = word & 0o777
                acc = mem[A]
                if ch == 1 or ch == 2:
                    if pp == 0:
                        mem[A] = mem[ch]
                    elif pp == 1:
                        mem[ch] = acc
                    elif pp == 2:
                        mem[A] = acc & mem[ch]
                    elif pp == 3:
                        mem[ch] = acc & mem[ch]
                        mem[A] = mem[ch]
                    elif pp == 4:
                        mem[A] = acc | mem[ch]
                    elif pp == 5:
                        mem[ch] = acc | mem[ch]
                        mem[A] = mem[ch]
                    else:
                        mem[A] = acc ^ mem[ch]
                    if pp == 1 or pp == 3 or pp == 5:
                        wch = ch
                        wval = mem[ch]
                else:
                    c = oc_k(acc)
                    if pp == 0:
                        mem[A] = sx_k(chan[ch])
                    elif pp == 1:
                        wval = cpu_write_channel_k(mem, chan, st, ch, c)
                        wch = ch
                    elif pp == 2:
                        mem[A] = sx_k(c & chan[ch])
                    elif pp == 3:
                        v = c & chan[ch]
                        wval = cpu_write_channel_k(mem, chan, st, ch, v)
                        wch = ch
                        mem[A] = sx_k(v)
                    elif pp == 4:
                        mem[A] = sx_k(c | chan[ch])
                    elif pp == 5:
                        v = c | chan[ch]
                        wval = cpu_write_channel_k(mem, chan, st, ch, v)
                        wch = ch
                        mem[A] = sx_k(v)
                    else:
                        mem[A] = sx_k(c ^ chan[ch])
            elif op == 1:
                k = word & 0o7777
                if k < 0o2000:  # DV
                    cost = 6
                    op_dv_k(mem, rom, parity, chan, st, k)
                else:  # BZF
                    acc = mem[A]
                    if acc == 0 or acc == M16:
                        mem[Z] = k
                        cost = 1
                        tc = 1
            elif op == 2:
                qc = (word >> 10) & 3
                k = word & 0o1777
                if qc == 0:  # MSU: two's-complement difference made ones' complement
                    if k < 8:  # a register operand: the difference is formed in 16 bits
                        d = (mem[A] + ((~reg16_k(mem, k)) & M16) + 1) & M16
                        if d & 0o100000:
                            d = (d - 1) & M16
                        mem[A] = d
                    else:
                        w = read_k(mem, rom, parity, chan, st, k)
                        d = (oc_k(mem[A]) + ((~w) & M15) + 1) & M15
                        if d & 0o40000:  # sign-extend bit 15 into 16, then subtract 1
                            d = (d | 0o100000) - 1
                        mem[A] = d
                        rewrite_k(mem, st, k, w)
                elif qc == 1:  # QXCH
                    if k == Q:
                        pass
                    elif k < 8:
                        t = mem[Q]
                        mem[Q] = reg16_k(mem, k)
                        if k != 7:
                            setreg_k(mem, k, t)
                    else:
                        t = oc_k(mem[Q])
                        mem[Q] = sx_k(read_k(mem, rom, parity, chan, st, k))
                        write15_k(mem, st, k, t)
                else:  # AUG (qc 2), DIM (qc 3)
                    v = load16_k(mem, rom, parity, chan, st, k) & M16
                    if qc == 2:
                        inc = 1 if (v & 0o100000) == 0 else 0o177776
                        s = add16_k(inc, v)
                        store16_k(mem, st, k, s)
                        if k >= 8:
                            timer_side_effects_k(mem, st, k, s)
                    elif v != 0 and v != M16:
                        inc = 0o177776 if (v & 0o100000) == 0 else 1
                        store16_k(mem, st, k, add16_k(inc, v))
            elif op == 3 or op == 4:  # DCA, DCS (k = address of the low word)
                cost = 3
                k = word & 0o7777
                if k == L:
                    if op == 4:  # DCOM
                        mem[A] = (~mem[A]) & M16
                        mem[L] = (~mem[L]) & M16
                    mem[L] = sx_k(oc_k(mem[L]))
                else:
                    hk = (k - 1) & 0o7777
                    lo = load16_k(mem, rom, parity, chan, st, k)
                    if op == 4:
                        lo = (~lo) & M16
                    mem[L] = sx_k(oc_k(lo))
                    hi = load16_k(mem, rom, parity, chan, st, hk)
                    mem[A] = ((~hi) & M16) if op == 4 else hi
                    if k >= 0o20 and k < 0o24:
                        write15_k(mem, st, k, oc_k(lo if op == 3 else (~lo) & M16))
                    if hk >= 0o20 and hk < 0o24:
                        write15_k(mem, st, hk, oc_k(hi))
            elif op == 5:  # extracode INDEX keeps the extracode flag
                k = word & 0o7777
                if k < 8:
                    st[S_INDEX] = oc_k(reg16_k(mem, k))
                else:
                    st[S_INDEX] = read_k(mem, rom, parity, chan, st, k)
                st[S_EXTEND] = 1
            elif op == 6:
                k = word & 0o7777
                if k < 0o2000:  # SU
                    if k == A:
                        mem[A] = M16
                    elif k < 8:
                        mem[A] = add16_k(mem[A], (~reg16_k(mem, k)) & M16)
                    else:
                        w = read_k(mem, rom, parity, chan, st, k)
                        mem[A] = add16_k(mem[A], sx_k((~w) & M15))
                        rewrite_k(mem, st, k, w)
                else:  # BZMF
                    acc = mem[A]
                    if acc == 0 or (acc & 0o100000) != 0:
                        mem[Z] = k
                        cost = 1
                        tc = 1
            else:  # MP
                cost = 3
                op_mp_k(mem, rom, parity, chan, st, word & 0o7777)
        # end of instruction
        mem[7] = 0
        mem[Z] = mem[Z] & 0o7777
        if mem[BB] != bb0:
            mem[FB] = mem[BB] & 0o76000
            mem[EB] = (mem[BB] & 7) << 8
        elif mem[EB] != eb0 or mem[FB] != fb0:
            mem[BB] = (mem[FB] & 0o76000) | ((mem[EB] & 0o3400) >> 8)
        mem[EB] &= 0o3400
        mem[FB] &= 0o76000
        mem[BB] &= 0o76007
        mem[L] = sx_k(oc_k(mem[L]))
        mem[A] &= M16
        mem[Q] &= M16
        if st[S_INISR] != 0:
            st[S_NORUPT] = 0
        else:
            st[S_RUPTLOCK] = 0
        if tc != 0:
            st[S_NOTC] = 0
        else:
            st[S_TCTRAP] = 0
        st[S_MCT] += cost
        st[S_NINSTR] += 1
        # 7. watched channel
        if wch >= 0 and watch[wch] != 0:
            st[S_STOP_CH] = wch
            st[S_STOP_VAL] = wval
            return STOP_CHANNEL
