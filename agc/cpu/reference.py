"""The reference stepper: a slow, readable, pure-Python model of the Block II CPU.

It implements exactly the scheduling contract of docs/cpu.md (clock, scaler and timers, alarms,
GOJAM, the instruction boundary, channel writes, counter pulses) and the instruction semantics
of agc_block2_reference.md section 3 (cited *REF §n*).  The numba kernel (``agc/cpu/kernel.py``)
implements the same contract; the two are compared instruction by instruction, so this module
favours obviousness over speed: one small method per instruction family, every value a Python
``int``, the machine arrays read and written in place.

Conventions.  Registers 0-7 (A, L, Q, EB, FB, Z, BB, ZERO) live in ``mem[0..7]``; A and Q hold
16 bits, L holds 16 bits inside an instruction and is overflow-corrected at its end.  While an
instruction executes ``mem[Z]`` holds the *next* Z (its address + 1): a write to Z is a jump and
a skip is ``Z += n``.  Instructions read and write registers 0-7 as 16-bit values (no sign
extension, no overflow correction); memory cells are sign-extended on read and
overflow-corrected on write.

Places where docs/cpu.md or REF leave a choice open are marked ``# AMBIGUITY:``.

>>> from agc.cpu.machine import Machine
>>> from agc.isa import encode
>>> m = Machine(engine="reference", alarms=0)
>>> m.load_fixed(0o4000, [encode("CA", 0o4002)[0], 0, 0o12345])
>>> _ = m.step()
>>> oct(m.a), oct(m.z), m.mct
('0o12345', '0o4001', 2)
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Optional

from .. import layout as Lay
from ..isa import decode, disassemble
from ..layout import (
    A, BB, BRUPT, CYL, CYR, EB, EDOP, FB, L, NEVER, NEWJOB, Q, SR, TIME1, TIME2, TIME3, TIME4,
    TIME5, TIME6, Z, ZERO, ZRUPT,
)
from ..word import add16, dabs16, neg16, overflow_correct, overflow_of, sign_extend, to_int

M15 = 0o77777
M16 = 0o177777
SIGN16 = 0o100000
SIGN15 = 0o40000

# docs/cpu.md: DOWNRUPT is armed "at S_MCT + 1707 (20 ms; AGC_PER_SECOND/50 rounded down)".
# AMBIGUITY: 85333.33/50 = 1706.67, which rounded down is 1706, not 1707.  The definition
# (rounded down) is taken over the literal figure.
DOWNRUPT_DELAY = int(Lay.MCT_PER_SECOND / 50)

# Timer whose overflow (PINC, INCR, AUG) requests an interrupt (REF §4, §5).
_TIMER_RUPT = {TIME3: Lay.RUPT_T3, TIME4: Lay.RUPT_T4, TIME5: Lay.RUPT_T5}

# Channels zeroed by GOJAM (docs/cpu.md "GOJAM").
_GOJAM_CHANNELS = (0o5, 0o6, 0o10, 0o11, 0o12, 0o13, 0o14, 0o34, 0o35)

# Scaler alarms (docs/cpu.md): (enable bit in S_ALARM_ENABLE, channel 77 latch bit).
_ALARM_LATCH = {
    Lay.ALARM_TC_TRAP: Lay.CH77_TC_TRAP,
    Lay.ALARM_RUPT_LOCK: Lay.CH77_RUPT_LOCK,
    Lay.ALARM_NIGHT_WATCHMAN: Lay.CH77_NIGHT_WATCHMAN,
}


# --- trace records -------------------------------------------------------------------------
@dataclass(frozen=True)
class TraceRecord:
    """What the reference stepper reports after each instruction and each interrupt entry.

    ``kind`` is ``"instr"`` or ``"rupt"``; ``z_addr`` the 12-bit address of the instruction
    executed (for ``"rupt"``: of the interrupted instruction); ``full_addr`` its trap-space full
    address (-1 for a fixed bank that does not exist) and ``bank`` the listing form of it;
    ``word`` the 15-bit word actually executed (after indexing or BRUPT substitution);
    ``extracode`` the flag in force when it executed; ``mct``, ``a``, ``l``, ``q`` the state
    after it; ``rupt`` the interrupt number for ``"rupt"`` records (0 for EDRUPT with no
    request pending, and for every ``"instr"`` record).
    """

    mct: int
    kind: str
    z_addr: int
    full_addr: int
    bank: str
    word: int
    extracode: bool
    a: int
    l: int  # noqa: E741
    q: int
    rupt: int = 0

    def text(self) -> str:
        """One trace line in the docs/trace.md format, e.g.
        ``MCT=12 4003 W=54100 TS     0100 A=000002 L=000000 Q=000000``; an interrupt entry
        is ``MCT=n RUPT T3RUPT A=... L=... Q=...`` (``RUPT EDRUPT`` for an EDRUPT that found no
        request pending)."""
        regs = f"A={self.a & M16:06o} L={self.l & M16:06o} Q={self.q & M16:06o}"
        if self.kind == "rupt":
            name = Lay.RUPT_NAMES.get(self.rupt, "EDRUPT")
            return f"MCT={self.mct} RUPT {name} {regs}"
        return f"MCT={self.mct} {self.bank} W={self.word:05o} " \
               f"{disassemble(self.word, self.extracode)} {regs}"


# --- editing registers (REF §2) ---------------------------------------------------------------
def _edit(addr: int, w: int) -> int:
    """The word a write of ``w`` leaves in editing register ``addr`` (020-023; REF §2)."""
    w &= M15
    if addr == CYR:  # cycle right: bit 1 goes to bit 15
        return (w >> 1) | ((w & 1) << 14)
    if addr == SR:  # shift right, bit 15 kept
        return (w >> 1) | (w & SIGN15)
    if addr == CYL:  # cycle left: bit 15 goes to bit 1
        return ((w << 1) & M15) | (w >> 14)
    if addr == EDOP:  # the second interpretive opcode of a packed word
        return (w >> 7) & 0o177
    return w


def _is_edit(addr: int) -> bool:
    return CYR <= addr <= EDOP


# --- GOJAM (docs/cpu.md "GOJAM") ----------------------------------------------------------------
def gojam_ref(mem, chan, st) -> None:
    """Hardware restart: Q := Z, Z := 04000, interrupts enabled, flags and requests cleared,
    output channels zeroed, channel 33 bit 11 set, DOWNRUPT disarmed, RESTART lamp on, 2 MCT.

    Scaler, timers, erasable memory and the counter queue are untouched (docs/cpu.md, REF §4).
    """
    mem[Q] = int(mem[Z]) & M16
    mem[Z] = Lay.GOJAM_VECTOR
    st[Lay.S_INTEN] = 1
    st[Lay.S_INISR] = 0
    st[Lay.S_EXTEND] = 0
    st[Lay.S_INDEX] = 0
    st[Lay.S_SUBST] = 0
    st[Lay.S_RUPTREQ] = 0
    st[Lay.S_TRAPS_HAND] = 0
    for ch in _GOJAM_CHANNELS:
        chan[ch] = 0
    for row in range(16):
        st[Lay.S_OUT10 + row] = 0
    chan[Lay.CH_CHAN33] = int(chan[Lay.CH_CHAN33]) | 0o2000
    st[Lay.S_DOWNRUPT_AT] = -1
    st[Lay.S_RESTART_LAMP] = 1
    st[Lay.S_GOJAMS] += 1
    st[Lay.S_MCT] += 2


# --- the stepper ----------------------------------------------------------------------------------
class _Cpu:
    """The machine arrays plus the per-instruction scratch state of the reference stepper."""

    def __init__(self, mem, rom, parity, chan, st, ctrq, traps, watch, dout):
        self.mem, self.rom, self.parity, self.chan = mem, rom, parity, chan
        self.st, self.ctrq, self.traps, self.watch, self.dout = st, ctrq, traps, watch, dout
        # Per-instruction results, reset before every execution.
        self.was_tc = False
        self.keep_extend = False
        self.branch_taken = True
        self.chan_written = -1
        self.chan_value = 0

    # --- small accessors ------------------------------------------------------------------
    def g(self, i: int) -> int:
        return int(self.st[i])

    def s(self, i: int, v: int) -> None:
        self.st[i] = v

    def reg(self, r: int) -> int:
        return int(self.mem[r])

    def set_reg(self, r: int, v: int) -> None:
        """Write a central register as a 16-bit value (ZERO ignores writes)."""
        if r != ZERO:
            self.mem[r] = v & M16

    def request(self, n: int) -> None:
        self.st[Lay.S_RUPTREQ] |= 1 << n

    # --- memory map (REF §2) --------------------------------------------------------------
    def locate(self, addr: int) -> tuple[str, int, int, int]:
        """Map a 12-bit address under the current banks.

        Returns ``("E", mem index, 0, 0)``, ``("F", rom index, bank, offset)`` or, for a fixed
        bank that does not exist (44-47 through the superbank), ``("X", -1, bank, offset)``.
        """
        addr &= 0o7777
        if addr < 0o1400:
            return "E", addr, 0, 0
        if addr < 0o2000:
            bank = (self.reg(EB) >> 8) & 7
            i = bank * Lay.ERASABLE_BANK_WORDS + (addr - 0o1400)
            if i < 0o10:
                # E0,1400-1407 reach the core cells behind the central registers ("H")
                return "H", i, 0, 0
            return "E", i, 0, 0
        if addr < 0o4000:
            bank = (self.reg(FB) >> 10) & 0o37
            if bank >= 0o30 and int(self.chan[Lay.CH_SUPERBNK]) & 0o100:
                bank += 0o10
            off = addr - 0o2000
        elif addr < 0o6000:
            bank, off = 2, addr - 0o4000
        else:
            bank, off = 3, addr - 0o6000
        if bank >= Lay.FIXED_BANKS:
            return "X", -1, bank, off
        return "F", bank * Lay.FIXED_BANK_WORDS + off, bank, off

    def full_address(self, addr: int) -> tuple[int, str]:
        """Trap-space full address and its listing text (-1 for a missing fixed bank)."""
        kind, i, bank, off = self.locate(addr)
        if kind in ("E", "H"):
            full = Lay.TRAP_ERASABLE_BASE + i
            return full, Lay.format_full_address(full)
        if kind == "F":
            return i, Lay.format_full_address(i)
        return -1, Lay.format_fixed(bank, off)

    def read_fixed(self, kind: str, i: int) -> tuple[int, bool]:
        """A fixed word and whether reading it is a parity failure (docs/cpu.md "GOJAM").

        A bank that does not exist reads as +0 and always fails; with S_CHECK_PARITY a word
        whose stored parity bit makes the 16-bit word even fails.
        """
        if kind == "X":
            # AMBIGUITY: the value read from a non-existent fixed bank is not specified; +0.
            return 0, True
        w = int(self.rom[i]) & M15
        fail = False
        if self.g(Lay.S_CHECK_PARITY):
            ones = bin(w).count("1") + (int(self.parity[i]) & 1)
            fail = (ones & 1) == 0
        return w, fail

    def touch(self, addr: int) -> None:
        """An operand reference: touching NEWJOB (067) satisfies the Night Watchman (REF §4)."""
        if (addr & 0o7777) == NEWJOB:
            self.s(Lay.S_NW, 0)

    # AMBIGUITY: register, editing, counter and Night Watchman behaviour is keyed on the 12-bit
    # address K (the S register decodes it), so a switched-erasable alias of E0 (EB = 0,
    # 1400-1777) acts as a plain memory cell even where it shares storage with a register.
    def read_op(self, addr: int) -> int:
        """Operand read: A, L, Q as 16-bit values; EB, FB, Z, BB (15-bit registers) and memory
        sign-extended onto the 16-bit bus; ZERO reads +0 (REF §3: CA K = SignExtend(K), 16 bits
        only for L and Q)."""
        addr &= 0o7777
        self.touch(addr)
        if addr < 0o10:
            if addr == ZERO:
                return 0
            if addr > Q:
                return sign_extend(self.reg(addr) & M15)
            return self.reg(addr) & M16
        kind, i, _, _ = self.locate(addr)
        if kind == "E":
            return sign_extend(int(self.mem[i]))
        if kind == "H":
            return sign_extend(self.g(Lay.S_HIDDEN + i))
        w, fail = self.read_fixed(kind, i)
        if fail:
            self.s(Lay.S_PARITY_FAIL, 1)
        return sign_extend(w)

    def write_op(self, addr: int, v: int) -> None:
        """Operand write: A, L, Q take the 16-bit value, other registers and erasable the overflow-corrected
        word (edited in 020-023), fixed memory ignores it (REF §1, §2)."""
        addr &= 0o7777
        self.touch(addr)
        if addr < 0o10:
            if addr > Q:  # the 15-bit registers take the corrected value
                v = overflow_correct(v & M16) & M15
            self.set_reg(addr, v)
            return
        kind, i, _, _ = self.locate(addr)
        if kind not in ("E", "H"):
            return
        w = overflow_correct(v & M16) & M15
        if _is_edit(addr):
            w = _edit(addr, w)
        if kind == "H":
            self.s(Lay.S_HIDDEN + i, w)
        else:
            self.mem[i] = w

    def reedit(self, addr: int) -> None:
        """CA, CS, AD, SU, CCS, MSU, DCA, DCS rewrite their operand; an editing register is
        edited again by that rewrite (REF §2)."""
        addr &= 0o7777
        if _is_edit(addr):
            self.mem[addr] = _edit(addr, int(self.mem[addr]))

    # --- channels (docs/cpu.md "Channels written by the CPU") ----------------------------------
    def read_chan(self, ch: int) -> int:
        """Channels 1, 2 read L, Q (16 bits); others the stored 15-bit value."""
        if ch in (1, 2):
            return self.reg(ch) & M16
        return int(self.chan[ch]) & M15

    def write_chan(self, ch: int, v: int) -> None:
        """A CPU write of channel ``ch`` with the special cases of docs/cpu.md; records the
        channel and the value after the rules for the watched-channel stop."""
        st = self.st
        if ch in (1, 2):
            stored = v & M16
            self.set_reg(ch, stored)
        else:
            w = v & M15
            if ch == Lay.CH_SUPERBNK:
                stored = w & Lay.SUPERBANK_MASK
            elif ch == Lay.CH_CHAN13:
                if w & 0o4000:
                    st[Lay.S_TRAPS_HAND] |= 1
                if w & 0o10000:
                    st[Lay.S_TRAPS_HAND] |= 2
                if w & 0o20000:
                    st[Lay.S_TRAPS_HAND] |= 4
                stored = w & 0o43777
            elif ch == Lay.CH_CHAN33:
                stored = int(self.chan[ch]) | Lay.CH33_LATCHES
            elif ch == Lay.CH_ALARMS:
                stored = 0
            else:
                stored = w
            self.chan[ch] = stored
            if ch == Lay.CH_DSALMOUT and w & Lay.CH11_RESTART_RESET:
                st[Lay.S_RESTART_LAMP] = 0
            if ch == Lay.CH_OUT0:
                st[Lay.S_OUT10 + ((w >> 11) & 0o17)] = w
            if ch in (Lay.CH_DNTM1, Lay.CH_DNTM2):
                st[Lay.S_DOWNLINK] |= 1 if ch == Lay.CH_DNTM1 else 2
                if int(st[Lay.S_DOWNLINK]) & 3 == 3:
                    # AMBIGUITY: S_MCT here is the clock before this instruction is charged
                    # ("execute; charge the MCT", docs/cpu.md step 6).
                    st[Lay.S_DOWNRUPT_AT] = int(st[Lay.S_MCT]) + DOWNRUPT_DELAY
                    st[Lay.S_DOWNLINK] = 0
        self.chan_written = ch
        self.chan_value = stored

    # --- counter pulses (docs/cpu.md "Counter pulses", REF §5) -----------------------------
    def pulse(self, ctr: int, kind: int, charge: bool = True) -> None:
        """One unprogrammed sequence on counter cell ``ctr`` (1 MCT unless ``charge`` is off,
        as for the TIME2 carry that shares TIME1's cycle)."""
        mem, st = self.mem, self.st
        if charge:
            st[Lay.S_MCT] += 1
            st[Lay.S_CTR_CYCLES] += 1
        x = int(mem[ctr]) & M15
        overflow = False
        if kind == Lay.PINC or kind == Lay.MINC:
            s = add16(sign_extend(x), 1 if kind == Lay.PINC else 0o177776)
            overflow = overflow_of(s) != 0
            mem[ctr] = overflow_correct(s)
        elif kind == Lay.PCDU:
            mem[ctr] = (x + 1) & M15
        elif kind == Lay.MCDU:
            mem[ctr] = (x - 1) & M15
        elif kind == Lay.DINC:
            if x == 0 or x == M15:  # ZOUT, no change
                self.dout[ctr, 1] += 1
                if ctr == TIME6:
                    self.request(Lay.RUPT_T6)
                    self.chan[Lay.CH_CHAN13] = int(self.chan[Lay.CH_CHAN13]) & ~Lay.CH13_T6_ENABLE
            elif x & SIGN15:  # negative: add +1, MOUT (-1 -> -0)
                mem[ctr] = overflow_correct(add16(sign_extend(x), 1))
                self.dout[ctr, 0] -= 1
            else:  # positive: add -1, POUT (+1 -> -0)
                mem[ctr] = overflow_correct(add16(sign_extend(x), 0o177776))
                self.dout[ctr, 0] += 1
            return
        elif kind == Lay.SHINC or kind == Lay.SHANC:
            overflow = bool(x & 0o40000)     # 15 data bits (docs/cpu.md)
            mem[ctr] = ((x << 1) + (1 if kind == Lay.SHANC else 0)) & 0o77777
            return  # SHINC/SHANC overflow has no CPU side effect here
        # AMBIGUITY: only a PINC overflow has side effects (TIME2 carry, T3/T4/T5RUPT), as in
        # the PINC row of the docs/cpu.md table; MINC ("—") and SHINC/SHANC overflows of a
        # timer cell (possible only through the counter queue) do nothing.
        if overflow and kind == Lay.PINC:
            self.timer_overflow(ctr)

    def timer_overflow(self, ctr: int) -> None:
        """Overflow of TIME1 carries into TIME2 (free); of TIME3/4/5 requests T3/T4/T5RUPT."""
        if ctr == TIME1:
            self.pulse(TIME2, Lay.PINC, charge=False)
        elif ctr in _TIMER_RUPT:
            self.request(_TIMER_RUPT[ctr])

    # --- the scaler (docs/cpu.md "The 3200 Hz scaler and the timers", REF §4, §5) ------------
    def tick(self) -> None:
        """Process one scaler tick: scaler channels, alarm monitors, timers, TIME6, traps."""
        st, chan = self.st, self.chan
        n = self.g(Lay.S_SCALER) + 1
        st[Lay.S_SCALER] = n
        st[Lay.S_NEXT_TICK] = (80 * (n + 1) + 2) // 3
        chan[Lay.CH_LOSCALAR] = n & 0o37777
        chan[Lay.CH_HISCALAR] = (n >> 14) & 0o37777
        s = n & 0o37777

        fired = 0  # ALARM_* bits of the alarms raised by this tick
        # 1. Night Watchman.
        if s & 0o7777 == 0o4000:
            st[Lay.S_NW] = 1
        elif s & 0o7777 == 0 and self.g(Lay.S_NW):
            fired |= Lay.ALARM_NIGHT_WATCHMAN
        # 2. Rupt lock.
        if s & 0o777 == 0o400:
            st[Lay.S_RUPTLOCK] = 1
            st[Lay.S_NORUPT] = 1
        elif s & 0o777 == 0o300 and (self.g(Lay.S_RUPTLOCK) or self.g(Lay.S_NORUPT)):
            fired |= Lay.ALARM_RUPT_LOCK
        # 3. TC trap.
        if s & 0o37 == 0o20:
            st[Lay.S_TCTRAP] = 1
            st[Lay.S_NOTC] = 1
        elif s & 0o37 == 0 and (self.g(Lay.S_TCTRAP) or self.g(Lay.S_NOTC)):
            fired |= Lay.ALARM_TC_TRAP
        for bit, latch in _ALARM_LATCH.items():
            if fired & bit:
                chan[Lay.CH_ALARMS] = int(chan[Lay.CH_ALARMS]) | latch
        # 4-6. The timers.
        if s & 0o37 == 0o20:
            self.pulse(TIME1, Lay.PINC)
            self.pulse(TIME3, Lay.PINC)
        if s & 0o37 == 0o00:
            self.pulse(TIME5, Lay.PINC)
        if s & 0o37 == 0o10:
            self.pulse(TIME4, Lay.PINC)
        # 7. TIME6.
        if s & 1 and int(chan[Lay.CH_CHAN13]) & Lay.CH13_T6_ENABLE:
            self.pulse(TIME6, Lay.DINC)
        # 8. HANDRUPT traps.
        armed = self.g(Lay.S_TRAPS_HAND)
        if armed & 1 and int(chan[Lay.CH_CHAN31]) & 0o77 != 0o77:
            armed &= ~1
            self.request(Lay.RUPT_HAND)
        if armed & 2 and int(chan[Lay.CH_CHAN31]) & 0o7700 != 0o7700:
            armed &= ~2
            self.request(Lay.RUPT_HAND)
        if armed & 4 and int(chan[Lay.CH_CHAN32]) & 0o1777 != 0o1777:
            armed &= ~4
            self.request(Lay.RUPT_HAND)
        st[Lay.S_TRAPS_HAND] = armed
        # An enabled alarm restarts the machine after the tick's counter work.
        if fired & self.g(Lay.S_ALARM_ENABLE):
            gojam_ref(self.mem, self.chan, self.st)

    # --- the counter queue (docs/cpu.md boundary step 2d) ------------------------------------
    def service_queue(self) -> None:
        """Service every due row once, in ascending counter order (ties: row order)."""
        q, st = self.ctrq, self.st
        now = self.g(Lay.S_MCT)
        # AMBIGUITY: the rows serviced are those due at the MCT when servicing starts; rows
        # that become due while earlier rows are pulsed wait for the next pass of step 2.
        rows = [r for r in range(Lay.CTRQ_CAP)
                if int(q[r, Lay.Q_COUNT]) > 0 and int(q[r, Lay.Q_DUE]) <= now]
        rows.sort(key=lambda r: (int(q[r, Lay.Q_CTR]), r))
        for r in rows:
            self.pulse(int(q[r, Lay.Q_CTR]), int(q[r, Lay.Q_KIND]))
            q[r, Lay.Q_COUNT] -= 1
            q[r, Lay.Q_DUE] = self.g(Lay.S_MCT) + max(int(q[r, Lay.Q_INTERVAL]), 1)
        due = NEVER
        for r in range(Lay.CTRQ_CAP):
            if int(q[r, Lay.Q_COUNT]) > 0:
                due = min(due, int(q[r, Lay.Q_DUE]))
        st[Lay.S_CQ_DUE] = due

    def hardware_work(self) -> None:
        """Boundary step 2: parity/alarm GOJAM, scaler ticks, DOWNRUPT, counter queue, repeated
        until nothing is due."""
        st = self.st
        while True:
            worked = False
            # a. A parity failure of the previous instruction.
            # AMBIGUITY: its channel 77 latch bit is set here, at the boundary, not at the read.
            if self.g(Lay.S_PARITY_FAIL):
                st[Lay.S_PARITY_FAIL] = 0
                self.chan[Lay.CH_ALARMS] = int(self.chan[Lay.CH_ALARMS]) | Lay.CH77_PARITY_FAIL
                if self.g(Lay.S_ALARM_ENABLE) & Lay.ALARM_PARITY:
                    gojam_ref(self.mem, self.chan, self.st)
                worked = True
            # b. Scaler ticks, one at a time.
            while self.g(Lay.S_NEXT_TICK) <= self.g(Lay.S_MCT):
                self.tick()
                worked = True
            # c. DOWNRUPT.
            at = self.g(Lay.S_DOWNRUPT_AT)
            if 0 <= at <= self.g(Lay.S_MCT):
                self.request(Lay.RUPT_DOWN)
                st[Lay.S_DOWNRUPT_AT] = -1
                worked = True
            # d. The counter queue.
            if self.g(Lay.S_CQ_DUE) <= self.g(Lay.S_MCT):
                self.service_queue()
                worked = True
            if not worked:
                return

    # --- fetch (boundary step 3) ---------------------------------------------------------------
    def fetch(self, pc: int) -> tuple[int, bool]:
        """The word to execute at ``pc``: BRUPT under RESUME substitution, else the word at pc
        plus the pending index (REF §3 INDEX).  Returns (word, parity failure)."""
        if self.g(Lay.S_SUBST):
            return int(self.mem[BRUPT]) & M15, False
        fail = False
        if pc < 0o10:
            # A register fetched as an instruction (XXALQ, XLQ, RETURN): its 16-bit value as
            # a 15-bit word, bit 16 standing for the sign as on the bus.
            # AMBIGUITY: overflow-corrected (A with overflow executes its true sign).
            w = 0 if pc == ZERO else overflow_correct(self.reg(pc) & M16)
        else:
            self.touch(pc)  # fetching from NEWJOB touches it too
            kind, i, _, _ = self.locate(pc)
            if kind == "E":
                w = int(self.mem[i]) & M15
            elif kind == "H":
                w = self.g(Lay.S_HIDDEN + i) & M15
            else:
                w, fail = self.read_fixed(kind, i)
        idx = self.g(Lay.S_INDEX) & M15
        if idx:
            w = overflow_correct(add16(sign_extend(w), sign_extend(idx))) & M15
        return w, fail

    # --- interrupts (boundary step 4, REF §4) -----------------------------------------------
    def interrupt_due(self, word: int) -> bool:
        st = self.st
        if self.g(Lay.S_EXTEND) and (word >> 9) == 0o7:
            return True  # EDRUPT always enters the interrupt sequence
        return bool(self.g(Lay.S_INTEN) and not self.g(Lay.S_INISR) and not self.g(Lay.S_EXTEND)
                    and overflow_of(self.reg(A)) == 0 and word not in (3, 4, 6)
                    and (int(st[Lay.S_RUPTREQ]) & 0o3776))

    def enter_interrupt(self, pc: int, word: int) -> int:
        """The RUPT sequence: ZRUPT := pc + 1, BRUPT := word, Z := vector, ISR flag set.

        Returns the interrupt number (0 for EDRUPT with no request pending, vector 0)."""
        st = self.st
        edrupt = bool(self.g(Lay.S_EXTEND))
        req = self.g(Lay.S_RUPTREQ)
        n = 0
        for k in range(1, Lay.N_RUPTS + 1):
            if req & (1 << k):
                n = k
                break
        if n:
            st[Lay.S_RUPTREQ] = req & ~(1 << n)
        self.mem[ZRUPT] = (pc + 1) & M15
        self.mem[BRUPT] = word & M15
        self.mem[Z] = Lay.GOJAM_VECTOR + 4 * n if n else 0
        st[Lay.S_INISR] = 1
        st[Lay.S_ISR_START] = st[Lay.S_MCT]
        st[Lay.S_EXTEND] = 0
        st[Lay.S_INDEX] = 0
        st[Lay.S_SUBST] = 0
        st[Lay.S_LAST_RUPT] = n
        st[Lay.S_RUPTS_TAKEN] += 1
        # The pre-empted instruction's trap skip is spent; the alarm monitors see the entry
        # as an instruction inside an ISR that is not a TC (docs/cpu.md step 4).
        st[Lay.S_TRAP_SKIP] = 0
        st[Lay.S_NORUPT] = 0
        st[Lay.S_TCTRAP] = 0
        if edrupt:
            st[Lay.S_MCT] += 3
            st[Lay.S_NINSTR] += 1
        else:
            st[Lay.S_MCT] += 2
        return n

    # --- execution (boundary step 6) -----------------------------------------------------------
    def execute(self, word: int, ext: bool) -> int:
        """Execute one instruction word; returns its MCT cost (REF §3, agc/isa.py)."""
        self.was_tc = False
        self.keep_extend = False
        self.branch_taken = True
        self.chan_written = -1
        op = word >> 12
        qc = (word >> 10) & 3
        k12 = word & 0o7777
        k10 = word & 0o1777
        if not ext:
            if op == 0:
                self.op_tc(word)
            elif op == 1:
                self.op_ccs(k10) if qc == 0 else self.op_tcf(k12)
            elif op == 2:
                (self.op_das, self.op_lxch, self.op_incr, self.op_ads)[qc](k10)
            elif op == 3:
                self.op_ca(k12)
            elif op == 4:
                self.op_cs(k12)
            elif op == 5:
                (self.op_index, self.op_dxch, self.op_ts, self.op_xch)[qc](k10)
            elif op == 6:
                self.op_ad(k12)
            else:
                self.op_mask(k12)
        else:
            if op == 0:
                self.op_channel((word >> 9) & 7, word & 0o777)
            elif op == 1:
                self.op_dv(k10) if qc == 0 else self.op_bzf(k12)
            elif op == 2:
                (self.op_msu, self.op_qxch, self.op_aug, self.op_dim)[qc](k10)
            elif op == 3:
                self.op_dca(k12)
            elif op == 4:
                self.op_dcs(k12)
            elif op == 5:
                self.op_index_ext(k12)
            elif op == 6:
                self.op_su(k10) if qc == 0 else self.op_bzmf(k12)
            else:
                self.op_mp(k12)
        d = decode(word, ext)
        if not self.branch_taken and d.op is not None and d.op.mct_alt:
            return d.op.mct_alt
        return d.mct

    def skip(self, n: int) -> None:
        self.mem[Z] = (int(self.mem[Z]) + n) & M16

    # TC family (REF §3) ------------------------------------------------------------------------
    def op_tc(self, word: int) -> None:
        """TC K: Q := Z, Z := K; TC 3/4/6 are RELINT, INHINT, EXTEND (REF §3)."""
        if word == 3:
            self.s(Lay.S_INTEN, 1)
        elif word == 4:
            self.s(Lay.S_INTEN, 0)
        elif word == 6:
            self.keep_extend = True
        else:
            k = word & 0o7777
            if k != Q:
                # RETURN = TC Q keeps Q: the word in Q then executes at address 2 (normally a
                # TC to the return address), so Q ends as 000003 (REF §3 TC).
                self.set_reg(Q, self.reg(Z))
            self.set_reg(Z, k)
            self.was_tc = True

    def op_tcf(self, k: int) -> None:
        """TCF K: Z := K, Q untouched (REF §3)."""
        self.set_reg(Z, k)
        self.was_tc = True

    def op_bzf(self, k: int) -> None:
        """BZF K: branch if the raw 16-bit A is +0 or -0 (REF §3); 1 MCT taken, 2 not."""
        a = self.reg(A)
        self.branch(k, a == 0 or a == M16)

    def op_bzmf(self, k: int) -> None:
        """BZMF K: branch if the raw 16-bit A is +0 or has bit 16 set (REF §3)."""
        a = self.reg(A)
        self.branch(k, a == 0 or bool(a & SIGN16))

    def branch(self, k: int, taken: bool) -> None:
        self.branch_taken = taken
        if taken:
            self.set_reg(Z, k)
            self.was_tc = True

    # CCS (REF §3) ---------------------------------------------------------------------------------
    def op_ccs(self, k: int) -> None:
        """CCS K: A := DABS(K) of the 16-bit value, skip 0/1/2/3 for >+0, +0, <-0, -0."""
        v = self.read_op(k)
        self.reedit(k)
        self.set_reg(A, dabs16(v))
        if v == 0:
            self.skip(1)
        elif v == M16:
            self.skip(3)
        elif v & SIGN16:
            self.skip(2)

    # Loads, stores and exchanges (REF §3) ----------------------------------------------------------
    def op_ca(self, k: int) -> None:
        """CA K: A := K (sign-extended memory, 16-bit register)."""
        self.set_reg(A, self.read_op(k))
        self.reedit(k)

    def op_cs(self, k: int) -> None:
        """CS K: A := the 16-bit complement of K (COM = CS A)."""
        self.set_reg(A, neg16(self.read_op(k)))
        self.reedit(k)
        self.was_tc = True  # raises TC0/TCF0 transients (docs/cpu.md alarm monitors)

    def op_ts(self, k: int) -> None:
        """TS K: K := A; on overflow A := +-1 and skip (REF §3).

        The skip and A := +-1 come before the store, so OVSK (TS A) leaves A unchanged and
        TCAA (TS Z) jumps to A itself, both as REF §3 describes.
        """
        # AMBIGUITY: REF gives no TCAA skip; with the store last, TS Z with overflow jumps to
        # A (the skip is overwritten) and A := +-1.
        a = self.reg(A)
        ov = overflow_of(a)
        if ov:
            self.skip(1)
            self.set_reg(A, 1 if ov > 0 else 0o177776)
        self.write_op(k, a)
        self.was_tc = True

    def op_xch(self, k: int) -> None:
        """XCH K: A <-> K."""
        t = self.read_op(k)
        self.write_op(k, self.reg(A))
        self.set_reg(A, t)
        self.was_tc = True

    def op_lxch(self, k: int) -> None:
        """LXCH K: L <-> K (ZL = LXCH ZERO)."""
        t = self.read_op(k)
        self.write_op(k, self.reg(L))
        self.set_reg(L, t)

    def op_qxch(self, k: int) -> None:
        """QXCH K: Q <-> K (ZQ = QXCH ZERO)."""
        t = self.read_op(k)
        self.write_op(k, self.reg(Q))
        self.set_reg(Q, t)

    # Double precision (REF §3) ----------------------------------------------------------------------
    @staticmethod
    def dp_pair(field: int, mask: int) -> tuple[int, int]:
        """(K, K+1) from the address field of a DP instruction, which holds K+1."""
        # AMBIGUITY: a field of 0 gives K = the top of the address space (01777 or 07777).
        return (field - 1) & mask, field

    def op_dxch(self, k10: int) -> None:
        """DXCH K: (A,L) <-> (K,K+1), L with K+1 first (so DXCH L: A:=Q, L:=A, Q:=L;
        DTCF, DTCB jump), REF §3."""
        # Registers exchange 16 bits, but L is overflow-corrected between the two halves as at
        # the end of any instruction (REF §1), so DXCH L gives A := Q corrected.
        k, k1 = self.dp_pair(k10, 0o1777)
        t = self.read_op(k1)
        self.write_op(k1, self.reg(L))
        self.set_reg(L, sign_extend(overflow_correct(t)))
        t = self.read_op(k)
        self.write_op(k, self.reg(A))
        self.set_reg(A, t)
        self.was_tc = True

    def op_dca(self, k12: int) -> None:
        """DCA K: L := K+1, then A := K (REF §3)."""
        # AMBIGUITY: done in the hardware order, L first, so DCA L gives A = L = old Q.
        k, k1 = self.dp_pair(k12, 0o7777)
        self.set_reg(L, self.read_op(k1))
        self.set_reg(A, self.read_op(k))
        self.reedit(k1)
        self.reedit(k)

    def op_dcs(self, k12: int) -> None:
        """DCS K: L := -(K+1), then A := -K (DCOM = DCS A), REF §3."""
        k, k1 = self.dp_pair(k12, 0o7777)
        self.set_reg(L, neg16(self.read_op(k1)))
        self.set_reg(A, neg16(self.read_op(k)))
        self.reedit(k1)
        self.reedit(k)

    def op_das(self, k10: int) -> None:
        """DAS K: (K,K+1) += (A,L) with the low word's overflow carried into the high sum;
        then A := the high sum's overflow (+1, -1, +0), L := +0, and the sums are stored
        (K+1 first), so DDOUBL = DAS A keeps the doubled (A,L) with A's overflow (REF §3)."""
        k, k1 = self.dp_pair(k10, 0o1777)
        lo = add16(self.reg(L), self.read_op(k1))
        hi = add16(self.reg(A), self.read_op(k))
        carry = overflow_of(lo)
        if carry:
            hi = add16(hi, 1 if carry > 0 else 0o177776)
        ov = overflow_of(hi)
        # The low sum's overflow has been carried out, so it is stored corrected (sign-extended
        # in a register); the high sum keeps 16 bits in a register (docs/cpu.md DAS).
        self.set_reg(A, 1 if ov > 0 else (0o177776 if ov < 0 else 0))
        self.set_reg(L, 0)
        self.write_op(k1, sign_extend(overflow_correct(lo)))
        self.write_op(k, hi)

    # Arithmetic (REF §3) ---------------------------------------------------------------------------
    def op_ad(self, k: int) -> None:
        """AD K: A := A + K, 16-bit ones' complement, overflow kept (DOUBLE = AD A)."""
        self.set_reg(A, add16(self.reg(A), self.read_op(k)))
        self.reedit(k)

    def op_su(self, k: int) -> None:
        """SU K: A := A + NOT K (SU A gives -0)."""
        self.set_reg(A, add16(self.reg(A), neg16(self.read_op(k))))
        self.reedit(k)

    def op_ads(self, k: int) -> None:
        """ADS K: A := A + K; K := A (corrected in memory, 16 bits in a register)."""
        s = add16(self.reg(A), self.read_op(k))
        self.set_reg(A, s)
        self.write_op(k, s)

    def op_mask(self, k: int) -> None:
        """MASK K: A := Corrected(A) AND K, sign-extended; a 16-bit AND for registers."""
        v = self.read_op(k)
        if (k & 0o7777) < 0o10:
            self.set_reg(A, self.reg(A) & v)
        else:
            self.set_reg(A, sign_extend(overflow_correct(self.reg(A)) & v & M15))

    def op_msu(self, k: int) -> None:
        """MSU K: two's-complement difference A - K converted to ones' complement (REF §3):
        d = A15 + ~K15 + 1 in 15 bits; if bit 15 of d is set, bit 16 is set and 1 subtracted
        (so a difference of -16384 reads as 0137777, a negative overflow)."""
        v = self.read_op(k)
        self.reedit(k)
        a = self.reg(A)
        if (k & 0o7777) < 0o10:
            # AMBIGUITY: "K = Q uses 16 bits": for registers the difference is formed in 16
            # bits (two's complement) and converted to ones' complement when bit 16 is set.
            d = (a + neg16(v) + 1) & M16
            if d & SIGN16:
                d = (d - 1) & M16
        else:
            # AMBIGUITY: "A15" read as the overflow-corrected A, the 15-bit form of A that
            # MASK, MP, DV and the channel instructions use.
            d = (overflow_correct(a) + (~v & M15) + 1) & M15
            if d & SIGN15:
                d = ((d | SIGN16) - 1) & M16
        self.set_reg(A, d)

    def op_incr(self, k: int) -> None:
        """INCR K: K := K + 1; an overflowing sum on TIME1/3/4/5 carries or interrupts."""
        s = add16(self.read_op(k), 1)
        self.write_op(k, s)
        self.counter_side_effects(k, s)

    def op_aug(self, k: int) -> None:
        """AUG K: magnitude up by one (+1 if K >= +0, -1 if K <= -0); side effects as INCR."""
        v = self.read_op(k)
        s = add16(v, 0o177776 if v & SIGN16 else 1)
        self.write_op(k, s)
        self.counter_side_effects(k, s)

    def op_dim(self, k: int) -> None:
        """DIM K: magnitude down by one, +-0 unchanged, no side effects.

        The step uses the ones'-complement adder as DINC does, so +1 and -1 both give -0.
        """
        # AMBIGUITY: REF only says "magnitude down by 1"; +1 -> -0 and -1 -> -0 (the adder's
        # results, like DINC in docs/cpu.md).  A +-0 operand is left alone (not rewritten).
        v = self.read_op(k)
        if v == 0 or v == M16:
            return
        if v & SIGN16:
            s = add16(v, 1)
        else:
            s = add16(v, 0o177776)
        self.write_op(k, s)

    def counter_side_effects(self, k: int, s: int) -> None:
        """INCR/AUG overflow on timers: TIME1 -> PINC TIME2, TIME3/4/5 -> T3/T4/T5RUPT."""
        if (k & 0o7777) in (TIME1, TIME3, TIME4, TIME5) and overflow_of(s) != 0:
            self.timer_overflow(k & 0o7777)

    # INDEX and RESUME (REF §3, §4) ----------------------------------------------------------------
    def op_index(self, k: int) -> None:
        """INDEX K (basic, erasable): the next word += C(K); INDEX 017 is RESUME."""
        if k == BRUPT:
            self.op_resume()
            return
        self.s(Lay.S_INDEX, overflow_correct(self.read_op(k)) & M15)

    def op_index_ext(self, k: int) -> None:
        """EXTEND INDEX K (any 12-bit address): as INDEX, and the extracode flag is kept."""
        self.s(Lay.S_INDEX, overflow_correct(self.read_op(k)) & M15)
        self.keep_extend = True

    def op_resume(self) -> None:
        """RESUME: Z := ZRUPT - 1 with BRUPT executed there (S_SUBST); the ISR ends."""
        self.set_reg(Z, int(self.mem[ZRUPT]) - 1)
        self.s(Lay.S_SUBST, 1)
        self.s(Lay.S_INISR, 0)
        st = self.st
        st[Lay.S_ISR_MCT] += int(st[Lay.S_MCT]) + 2 - int(st[Lay.S_ISR_START])

    # Multiply and divide (REF §3) ----------------------------------------------------------------
    def op_mp(self, k: int) -> None:
        """MP K: (A,L) := A x K.  A overflow-corrected first; K = +-0 -> (+0,+0); A = +-0 ->
        (-0,-0) for opposite signs else (+0,+0); otherwise the exact 28-bit product with both
        words carrying its sign."""
        a = overflow_correct(self.reg(A)) & M15
        kw = overflow_correct(self.read_op(k)) & M15
        if kw in (0, M15):
            hi = lo = 0
        elif a in (0, M15):
            hi = lo = M15 if (a & SIGN15) != (kw & SIGN15) else 0
        else:
            p = to_int(a) * to_int(kw)
            m = abs(p)
            hi, lo = m >> 14, m & 0o37777
            if p < 0:
                hi, lo = ~hi & M15, ~lo & M15
        self.set_reg(A, sign_extend(hi))
        self.set_reg(L, sign_extend(lo))

    def op_dv(self, k: int) -> None:
        """DV K: (A,L) / K (REF §3), with the special divisors and the four cases of the brief."""
        a16 = self.reg(A)
        l16 = self.reg(L)
        a_w = overflow_correct(a16) & M15
        l_w = overflow_correct(l16) & M15
        # The DV sign rule: the dividend's sign is A's, or L's when A is +-0.
        if a_w in (0, M15):
            negative = bool(l_w & SIGN15)
        else:
            negative = bool(a_w & SIGN15)

        # The divisor as the sequence sees it, as a 16-bit value.
        if k == A:
            d16 = a16 if a16 & SIGN16 else neg16(a16)  # -|A|
        elif k == L:
            d16 = neg16(l16) if negative else l16
            d16 = sign_extend(overflow_correct(add16(d16, 0o40000)))
        elif k == Z:
            d16 = (self.reg(Z) | (SIGN16 if negative else 0)) & M16
        else:  # other registers: their 16-bit value; memory: the sign-extended word
            d16 = self.read_op(k)
        k_w = overflow_correct(d16) & M15
        k_mag = (~k_w & M15) if k_w & SIGN15 else k_w
        k_neg = bool(k_w & SIGN15)

        # The dividend sign-normalised: magnitudes of the agreeing words.
        value = to_int(a_w) * 16384 + to_int(l_w)
        a_mag, l_mag = abs(value) >> 14, abs(value) & 0o37777
        norm_a = (~a_mag & M15) if negative else a_mag

        if a_mag > k_mag or (a_mag == k_mag and l_mag != 0) or overflow_of(d16) != 0:
            # (1) Divide overflow: the register-level model of the hardware.
            qa, ql = _dv_hardware(a16, l16, d16)
            self.set_reg(A, qa)
            self.set_reg(L, ql)
        elif a_mag == 0 and l_mag == 0:
            # (2) Zero dividend: A := +-0 (+-037777 when the divisor is also zero), L kept.
            same = bool(l_w & SIGN15) == k_neg
            if k_mag == 0:
                # AMBIGUITY: -037777 is stored as the sign-extended word 040000 (0140000).
                self.set_reg(A, 0o37777 if same else sign_extend(0o40000))
            else:
                self.set_reg(A, 0 if same else M16)
        elif a_mag == k_mag:
            # (3) |A| = |K|, L = +-0: the largest quotient, L := the old (normalised) A.
            self.set_reg(A, 0o37777 if norm_a == k_w else sign_extend(0o40000))
            self.set_reg(L, sign_extend(norm_a))
        else:
            # (4) Normal: truncated quotient, remainder with the dividend's sign.
            q_mag, r_mag = divmod(abs(value), k_mag)
            # AMBIGUITY: a zero quotient carries the sign product too (REF §3: "sign =
            # sign(dividend)·sign(divisor)"), so it can be -0; the hardware divide model
            # (_dv_hardware) gives the same (A, L) as this exact division on every case-4
            # input tried, -0 quotients included.
            q_w = (~q_mag & M15) if negative != k_neg else q_mag
            r_w = (~r_mag & M15) if negative else r_mag
            self.set_reg(A, sign_extend(q_w))
            self.set_reg(L, sign_extend(r_w))

    # Channels (REF §3, docs/cpu.md) -----------------------------------------------------------------
    def op_channel(self, pp: int, ch: int) -> None:
        """READ, WRITE, RAND, WAND, ROR, WOR, RXOR on channel ``ch`` (L, Q for 1, 2)."""
        a = self.reg(A)
        if pp == 0:  # READ
            v = self.read_chan(ch)
            self.set_reg(A, v if ch in (1, 2) else sign_extend(v))
            return
        if pp == 1:  # WRITE
            self.write_chan(ch, a if ch in (1, 2) else overflow_correct(a))
            return
        if pp == 7:  # EDRUPT never gets here: boundary step 4 takes it
            return
        c = self.read_chan(ch)
        if ch in (1, 2):
            x = a  # 16-bit logic on L and Q
        else:
            x = overflow_correct(a) & M15
        if pp in (2, 3):
            r = x & c
        elif pp in (4, 5):
            r = x | c
        else:
            r = x ^ c
        self.set_reg(A, r if ch in (1, 2) else sign_extend(r))
        if pp in (3, 5):  # WAND, WOR also write the channel
            self.write_chan(ch, r)

    # --- end of instruction (boundary step 6) ---------------------------------------------------
    def finish(self, bb_before: int) -> None:
        """ZERO, Z masking, bank-register resync, L correction, alarm monitors."""
        mem, st = self.mem, self.st
        mem[ZERO] = 0
        mem[Z] = int(mem[Z]) & 0o7777
        st[Lay.S_EXTEND] = 1 if self.keep_extend else 0
        eb, fb, bb = int(mem[EB]), int(mem[FB]), int(mem[BB])
        if bb != bb_before:
            fb = bb & 0o76000
            eb = (bb & 7) << 8
        else:
            # AMBIGUITY: docs/cpu.md masks EB and FB only after forming BB; EB and FB are
            # masked first here (they have no other bits), so a 16-bit value written to FB
            # cannot leak its low bits into BB's EB field.
            bb = (fb & 0o76000) | ((eb & 0o3400) >> 8)
        mem[EB] = eb & 0o3400
        mem[FB] = fb & 0o76000
        mem[BB] = bb & 0o76007
        mem[L] = sign_extend(overflow_correct(int(mem[L])))
        if self.g(Lay.S_INISR):
            st[Lay.S_NORUPT] = 0
        else:
            st[Lay.S_RUPTLOCK] = 0
        if self.was_tc:
            st[Lay.S_NOTC] = 0
        else:
            st[Lay.S_TCTRAP] = 0

    # --- the boundary loop (docs/cpu.md "The boundary") -----------------------------------------
    def run(self, target_mct: int, target_instr: int,
            trace: Optional[Callable[[TraceRecord], None]]) -> int:
        st, mem = self.st, self.mem
        while True:
            # 1. Stop checks.
            if self.g(Lay.S_MCT) >= target_mct:
                return Lay.STOP_BUDGET
            if self.g(Lay.S_NINSTR) >= target_instr:
                return Lay.STOP_INSTR
            # 2. Pending hardware work.
            self.hardware_work()
            # 3. Fetch.
            pc = self.reg(Z) & 0o7777
            full, where = self.full_address(pc)
            word, fetch_fail = self.fetch(pc)
            ext = bool(self.g(Lay.S_EXTEND))
            # 4. Interrupt.
            if self.interrupt_due(word):
                # AMBIGUITY: a parity failure of the fetch counts once the word is used (taken
                # into BRUPT or executed), not when the boundary stops at a trap.
                if fetch_fail:
                    st[Lay.S_PARITY_FAIL] = 1
                n = self.enter_interrupt(pc, word)
                if trace is not None:
                    trace(TraceRecord(self.g(Lay.S_MCT), "rupt", pc, full, where, word, ext,
                                      self.reg(A), self.reg(L), self.reg(Q), n))
                continue
            # 5. Trap.
            skip = self.g(Lay.S_TRAP_SKIP)
            st[Lay.S_TRAP_SKIP] = 0
            if full >= 0 and self.traps[full] and not skip:
                return Lay.STOP_TRAP
            # 6. Execute.
            if fetch_fail:
                st[Lay.S_PARITY_FAIL] = 1
            st[Lay.S_INDEX] = 0
            st[Lay.S_SUBST] = 0
            # AMBIGUITY: not masked here, so an instruction at 07777 sees Z = 010000; the
            # next Z is masked to 12 bits at the end (docs/cpu.md step 6).
            mem[Z] = pc + 1
            bb_before = self.reg(BB)
            cost = self.execute(word, ext)
            st[Lay.S_MCT] += cost
            st[Lay.S_NINSTR] += 1
            self.finish(bb_before)
            if trace is not None:
                trace(TraceRecord(self.g(Lay.S_MCT), "instr", pc, full, where, word, ext,
                                  self.reg(A), self.reg(L), self.reg(Q), 0))
            # 7. Watched channel.
            ch = self.chan_written
            if ch >= 0 and self.watch[ch]:
                st[Lay.S_STOP_CH] = ch
                st[Lay.S_STOP_VAL] = self.chan_value
                return Lay.STOP_CHANNEL


def _dv_hardware(a: int, l: int, d: int) -> tuple[int, int]:  # noqa: E741
    """The register-level model of the divide used when the quotient overflows (REF §3 DV
    case 1).  16-bit arithmetic throughout, ``add16`` the ones'-complement adder; ``d`` is the
    16-bit divisor.  Returns the new (A, L) as 16-bit values (L is corrected later, as after
    every instruction)."""
    a &= M16
    l &= M16  # noqa: E741
    d &= M16
    dividend_sign = a & SIGN16
    if not dividend_sign:
        a = neg16(a)
    if a == M16:
        dividend_sign = l & SIGN16
    if dividend_sign:
        l = neg16(l)  # noqa: E741
    l = add16(l, 0o40000)  # noqa: E741
    if overflow_of(l) != 1:
        a = add16(a, 1)
    remainder = a
    divisor_sign = d & SIGN16
    if divisor_sign:
        d = neg16(d)
    quotient_sign = l & SIGN16
    quotient = (quotient_sign | ((l & 0o37777) << 1) | (quotient_sign >> 15)) & M16
    for _ in range(14):
        quotient = (quotient << 1) & M16
        rs = remainder & SIGN16
        remainder = (rs | ((remainder & 0o37777) << 1)) & M16
        if (quotient & SIGN16) == 0:
            remainder |= rs >> 15
        s = add16(remainder, d)
        if s & SIGN16:
            quotient |= 1
            remainder = s
    a = quotient_sign | (quotient & 0o77777)
    new_a = neg16(a) if dividend_sign != divisor_sign else a
    new_l = remainder if dividend_sign else neg16(remainder)
    return new_a & M16, new_l & M16


# --- the entry point used by agc.cpu.machine -------------------------------------------------------
def run_reference(mem, rom, parity, chan, st, ctrq, traps, watch, dout, target_mct, target_instr,
                  trace=None) -> int:
    """Run the machine arrays (in place) until a stop; returns the ``STOP_*`` code.

    Same contract as the numba kernel (docs/cpu.md).  ``trace``, if given, is called with a
    :class:`TraceRecord` after each executed instruction and each interrupt entry.
    """
    cpu = _Cpu(mem, rom, parity, chan, st, ctrq, traps, watch, dout)
    return cpu.run(int(target_mct), int(target_instr), trace)
