"""Memory map, registers, counters, channels and the indices of the machine-state arrays.

Everything the CPU kernel, the reference stepper, snapshots and tools agree on lives here.
Ref: docs/reference agc_block2_reference.md sections 2, 4, 5 and 6.

The machine state is a handful of flat int64 arrays (owned by :class:`agc.cpu.machine.Machine`):

``mem``    erasable memory, 2048 words, index = bank * 0400 + offset.  Words 0-7 are the
           central registers A, L, Q, EB, FB, Z, BB, ZERO; A and Q hold 16 bits (two sign
           bits), L holds 16 bits inside an instruction and is overflow-corrected at the end
           of every instruction, all other cells 15 bits.
``rom``    fixed memory, 36 banks of 02000 words, index = bank * 02000 + offset.
``parity`` the parity bit of each fixed word as read from the rope (0/1).
``chan``   the 512 I/O channels (chan[1] and chan[2] are unused: channels 1 and 2 *are* L, Q).
``st``     CPU flip-flops, counters of the unprogrammed sequences and bookkeeping (S_* below).
``ctrq``   the counter-request queue: CTRQ_CAP rows of (due MCT, counter, kind, count, interval).
``traps``  one byte per full address (TRAP_SIZE) - 1 stops the kernel before that address executes.
``watch``  one byte per channel - 1 stops the kernel after an instruction writes that channel.
``dout``   per-counter output pulses of DINC sequences: [counter, 0] net POUT-MOUT, [counter, 1] ZOUTs.
"""

# --- sizes -----------------------------------------------------------------------------------
ERASABLE_BANKS = 8
ERASABLE_BANK_WORDS = 0o400
ERASABLE_WORDS = ERASABLE_BANKS * ERASABLE_BANK_WORDS  # 2048
FIXED_BANKS = 36  # banks 00..43 octal
FIXED_BANK_WORDS = 0o2000
FIXED_WORDS = FIXED_BANKS * FIXED_BANK_WORDS  # 36864
N_CHANNELS = 0o1000
MCT_PER_SECOND = 1024000.0 / 12.0  # 85333.33 memory cycles per second
MCT_SECONDS = 12.0 / 1024000.0  # 11.71875 us

# Full-address space used by traps and traces: fixed words first, then erasable.
TRAP_FIXED_BASE = 0
TRAP_ERASABLE_BASE = FIXED_WORDS
TRAP_SIZE = FIXED_WORDS + ERASABLE_WORDS

# --- central and special registers (Luminary099 ERASABLE_ASSIGNMENTS names) -----------------
A, L, Q, EB, FB, Z, BB, ZERO = 0, 1, 2, 3, 4, 5, 6, 7
ARUPT, LRUPT, QRUPT = 0o10, 0o11, 0o12
SAMPTIME = 0o13
ZRUPT, BBRUPT, BRUPT = 0o15, 0o16, 0o17
CYR, SR, CYL, EDOP = 0o20, 0o21, 0o22, 0o23
TIME2, TIME1, TIME3, TIME4, TIME5, TIME6 = 0o24, 0o25, 0o26, 0o27, 0o30, 0o31
CDUX, CDUY, CDUZ, CDUT, CDUS = 0o32, 0o33, 0o34, 0o35, 0o36
OPTY, OPTX = CDUT, CDUS
PIPAX, PIPAY, PIPAZ = 0o37, 0o40, 0o41
RHCP, RHCY, RHCR = 0o42, 0o43, 0o44
INLINK, RNRAD, GYROCMD = 0o45, 0o46, 0o47
CDUXCMD, CDUYCMD, CDUZCMD, CDUTCMD, CDUSCMD = 0o50, 0o51, 0o52, 0o53, 0o54
THRUST, LEMONM, OUTLINK, ALTM = 0o55, 0o56, 0o57, 0o60
NEWJOB = 0o67  # touched by the Night Watchman circuit

REGISTER_NAMES = {
    A: "A", L: "L", Q: "Q", EB: "EB", FB: "FB", Z: "Z", BB: "BB", ZERO: "ZERO",
    ARUPT: "ARUPT", LRUPT: "LRUPT", QRUPT: "QRUPT", SAMPTIME: "SAMPTIME", 0o14: "SAMPTIME+1",
    ZRUPT: "ZRUPT", BBRUPT: "BBRUPT", BRUPT: "BRUPT",
    CYR: "CYR", SR: "SR", CYL: "CYL", EDOP: "EDOP",
    TIME2: "TIME2", TIME1: "TIME1", TIME3: "TIME3", TIME4: "TIME4", TIME5: "TIME5", TIME6: "TIME6",
    CDUX: "CDUX", CDUY: "CDUY", CDUZ: "CDUZ", CDUT: "CDUT", CDUS: "CDUS",
    PIPAX: "PIPAX", PIPAY: "PIPAY", PIPAZ: "PIPAZ", RHCP: "RHCP", RHCY: "RHCY", RHCR: "RHCR",
    INLINK: "INLINK", RNRAD: "RNRAD", GYROCMD: "GYROCMD",
    CDUXCMD: "CDUXCMD", CDUYCMD: "CDUYCMD", CDUZCMD: "CDUZCMD", CDUTCMD: "CDUTCMD",
    CDUSCMD: "CDUSCMD", THRUST: "THRUST", LEMONM: "LEMONM", OUTLINK: "OUTLINK", ALTM: "ALTM",
}
REGISTER_ADDRESSES = {v: k for k, v in REGISTER_NAMES.items()}

# First and last counter cells (unprogrammed sequences target these).
FIRST_COUNTER = TIME2
LAST_COUNTER = ALTM

# --- unprogrammed sequence kinds (codes as used by the community's socket protocol) ----------
PINC, PCDU, MINC, MCDU, DINC, SHINC, SHANC = 0, 1, 2, 3, 4, 5, 6
SEQ_NAMES = {PINC: "PINC", PCDU: "PCDU", MINC: "MINC", MCDU: "MCDU", DINC: "DINC",
             SHINC: "SHINC", SHANC: "SHANC"}
SEQ_CODES = {v: k for k, v in SEQ_NAMES.items()}

# --- interrupts: number n vectors to 04000 + 4n; lower n = higher priority -----------------
RUPT_T6, RUPT_T5, RUPT_T3, RUPT_T4 = 1, 2, 3, 4
RUPT_KEY1, RUPT_KEY2, RUPT_UP, RUPT_DOWN, RUPT_RADAR, RUPT_HAND = 5, 6, 7, 8, 9, 10
N_RUPTS = 10
RUPT_NAMES = {1: "T6RUPT", 2: "T5RUPT", 3: "T3RUPT", 4: "T4RUPT", 5: "KEYRUPT1",
              6: "KEYRUPT2", 7: "UPRUPT", 8: "DOWNRUPT", 9: "RADARUPT", 10: "RUPT10"}
GOJAM_VECTOR = 0o4000

# --- channels ------------------------------------------------------------------------------
CH_HISCALAR, CH_LOSCALAR = 0o3, 0o4
CH_PYJETS, CH_ROLLJETS, CH_SUPERBNK = 0o5, 0o6, 0o7
CH_OUT0, CH_DSALMOUT, CH_CHAN12, CH_CHAN13, CH_CHAN14 = 0o10, 0o11, 0o12, 0o13, 0o14
CH_MNKEYIN, CH_NAVKEYIN = 0o15, 0o16
CH_CHAN30, CH_CHAN31, CH_CHAN32, CH_CHAN33 = 0o30, 0o31, 0o32, 0o33
CH_DNTM1, CH_DNTM2 = 0o34, 0o35
CH_ALARMS = 0o77  # restart-monitor alarm latches

SUPERBANK_MASK = 0o160
CH13_T6_ENABLE = 0o40000
CH13_TRAP_BITS = 0o34000  # bits 12-14 arm the HANDRUPT traps; they do not read back
CH11_RESTART_RESET = 0o1000  # writing bit 10 turns the RESTART lamp off
CH33_LATCHES = 0o76000  # bits 11-15 are latches that a write resets to 1

# Power-up values of the inverted input channels (0 = signal present).
POWERUP_CHANNELS = {CH_CHAN30: 0o37777, CH_CHAN31: 0o77777, CH_CHAN32: 0o77777, CH_CHAN33: 0o77777}

# Channel 77 alarm latch bits.
CH77_PARITY_FAIL = 0o1
CH77_TC_TRAP = 0o4
CH77_RUPT_LOCK = 0o10
CH77_NIGHT_WATCHMAN = 0o20

# Hardware-alarm enable bits (st[S_ALARM_ENABLE]).
ALARM_PARITY = 1
ALARM_TC_TRAP = 2
ALARM_RUPT_LOCK = 4
ALARM_NIGHT_WATCHMAN = 8
ALARM_ALL = 15

# --- st: the CPU state vector ---------------------------------------------------------------
S_MCT = 0  # memory cycles since power-up (the one clock)
S_NINSTR = 1  # instructions executed since power-up
S_EXTEND = 2  # extracode flag for the next instruction
S_INTEN = 3  # interrupts enabled (RELINT / INHINT)
S_INISR = 4  # inside an interrupt service routine (until RESUME)
S_INDEX = 5  # pending index value added to the next instruction word (15 bits)
S_SUBST = 6  # 1: next instruction is BRUPT (set by RESUME)
S_RUPTREQ = 7  # pending interrupt requests, bit n for interrupt n (1..10)
S_SCALER = 8  # 3200 Hz scaler ticks since power-up (channels 4 and 3 are its low/high 14 bits)
S_NEXT_TICK = 9  # MCT of the next scaler tick
S_CQ_DUE = 10  # earliest due MCT in the counter queue (a large number if empty)
S_DOWNRUPT_AT = 11  # MCT at which DOWNRUPT fires (-1 if not armed)
S_DOWNLINK = 12  # bit 0: channel 34 written, bit 1: channel 35 written
S_TRAPS_HAND = 13  # armed HANDRUPT traps: 1 = 31A, 2 = 31B, 4 = 32
S_ALARM_ENABLE = 14  # ALARM_* bits of the hardware alarms that may cause GOJAM
S_NW = 15  # Night Watchman armed (NEWJOB not yet touched)
S_RUPTLOCK = 16  # rupt lock monitor: never left an ISR since arming
S_NORUPT = 17  # rupt lock monitor: never entered an ISR since arming
S_TCTRAP = 18  # TC trap monitor: only TCs since arming
S_NOTC = 19  # TC trap monitor: no TC since arming
S_PARITY_FAIL = 20  # a parity failure happened in the current instruction
S_CHECK_PARITY = 21  # check fixed-memory parity on every fixed read
S_RESTART_LAMP = 22  # the DSKY RESTART lamp flip-flop
S_STOP_CH = 23  # channel written by the instruction that stopped the kernel
S_STOP_VAL = 24  # value written
S_TRAP_SKIP = 25  # 1: do not trap at the next boundary (resume after a trap stop)
S_GOJAMS = 26  # hardware restarts since power-up
S_LAST_RUPT = 27  # number of the last interrupt taken (0 = EDRUPT with none pending)
S_RUPTS_TAKEN = 28  # interrupts taken since power-up
S_CTR_CYCLES = 29  # MCTs spent in unprogrammed (counter) sequences since power-up
S_ISR_MCT = 30  # MCTs spent inside interrupt service routines (entry to RESUME) since power-up
S_ISR_START = 31  # MCT of the current interrupt's entry
S_OUT10 = 32  # 16 words: the last relay word written to channel 10 for each row (0..15)
S_HIDDEN = 48  # 8 words: the core cells behind registers 0-7, reachable only as E0,1400-1407
ST_SIZE = 56

# Counter queue rows.
CTRQ_CAP = 256
Q_DUE, Q_CTR, Q_KIND, Q_COUNT, Q_INTERVAL = 0, 1, 2, 3, 4
CTRQ_COLS = 5
NEVER = 1 << 62

# --- kernel stop reasons ---------------------------------------------------------------------
STOP_BUDGET = 1  # the MCT target was reached
STOP_INSTR = 2  # the instruction budget was reached
STOP_TRAP = 3  # the next instruction is at a trap address (not executed yet)
STOP_CHANNEL = 4  # an instruction wrote a watched channel (st[S_STOP_CH], st[S_STOP_VAL])
STOP_NAMES = {STOP_BUDGET: "budget", STOP_INSTR: "instructions", STOP_TRAP: "trap",
              STOP_CHANNEL: "channel"}

# Bump when the meaning of any array above changes (snapshots and kernel caches check it).
KERNEL_ABI = 2  # 2: st[30], st[31] count the MCTs inside interrupt routines


def fixed_index(bank: int, offset: int) -> int:
    """Index into ``rom`` of fixed bank ``bank`` (0..043), offset 0..01777."""
    return bank * FIXED_BANK_WORDS + offset


def erasable_index(bank: int, offset: int) -> int:
    """Index into ``mem`` of erasable bank ``bank`` (0..7), offset 0..0377."""
    return bank * ERASABLE_BANK_WORDS + offset


def format_fixed(bank: int, offset: int) -> str:
    """The listing form of a fixed address, ``bb,aaaa`` (fixed-fixed banks 2, 3 as 4000-7777)."""
    if bank == 2:
        return f"{0o4000 + offset:04o}"
    if bank == 3:
        return f"{0o6000 + offset:04o}"
    return f"{bank:02o},{0o2000 + offset:04o}"


def format_erasable(bank: int, offset: int) -> str:
    """The listing form of an erasable address: unswitched as ``0nnn``, switched as ``En,1aaa``."""
    if bank <= 2:
        return f"{bank * 0o400 + offset:04o}"
    return f"E{bank},{0o1400 + offset:04o}"


def format_full_address(full: int) -> str:
    """Format a full address (trap space) as a listing address."""
    if full >= TRAP_ERASABLE_BASE:
        e = full - TRAP_ERASABLE_BASE
        return format_erasable(e // ERASABLE_BANK_WORDS, e % ERASABLE_BANK_WORDS)
    return format_fixed(full // FIXED_BANK_WORDS, full % FIXED_BANK_WORDS)
