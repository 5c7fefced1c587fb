"""PINBALL, native (REF §9; Luminary099 PINBALL_GAME_BUTTONS_AND_LIGHTS.agc): the verb/noun
keyboard and display system of the project rope, a first set of verbs and nouns.

Keys: KEYRUPT1 reads channel 15 and enters a CHARIN job (priority 30) with the key code in its
MPAC, as the flight code does; the job works the key and ends.  The display goes out through
DSPTAB and T4RUPT (agc.sched.display), so the DSKY sees relay words on channel 10 at the flight
rate; OPR ERR, VERB/NOUN flash and KEY REL are channel-11 bits.  VERBREG, NOUNREG, DSPCOUNT,
XREG/YREG/ZREG and NOUNCADR are kept at their Luminary099 addresses.

Implemented: program displays (NVSUB, NVSUBUSY, ENDIDLE with V32/V33/V34 and PRO), VERB/NOUN
entry; data loads (a leading + or - means decimal, exactly 5 digits;
no sign octal, 1-5 digits, 8 and 9 refused); CLR; ENTR (execute at pass 0, accept data at
higher passes); RSET (OPR ERR, PROG lamp and FAILREG cleared, display re-sent); KEY REL (lamp
off).  Verbs 01-05 (octal display), 06 (decimal), 07 (DP decimal), 11-17 (monitors, every second),
21-25 (loads), 27 (fixed memory), 32/33/34 (recycle / proceed / terminate), 35 (lamp test, 5 s),
36 (fresh start), 37 (change program: 00).  Nouns 01/02/03 (machine address to be specified, as
fraction / whole / degrees), 06 (option codes), 08 (alarm data), 09 (alarm codes), 10 (channel
to be specified), 20 (ICDU angles), 21 (PIPAs), 25 (checklist code), 36 (LGC clock), 65
(sampled LGC time); request verbs 50, 97, 99 shown by a program through NVSUB; FLASHON and
FLASHOFF.
Everything else answers OPR ERR.  Not yet: the extended verbs, a noun table driven by the typed
symbol table (docs/dsky.md).
"""

from __future__ import annotations

from .. import layout as Lay
from . import cells as C
from .base import M15, Service

# Luminary099 addresses
VERBREG, NOUNREG, DSPCOUNT = 0o1001, 0o1002, 0o777
XREG, YREG, ZREG = 0o1003, 0o1004, 0o1005
NOUNCADR = 0o1017
PRIO30 = 0o30000

# channel 11 lamps
KEY_REL, VN_FLASH, OPR_ERR = 0o20, 0o40, 0o100

# relay codes (REF §6)
CODES = {"0": 0o25, "1": 0o03, "2": 0o31, "3": 0o33, "4": 0o17, "5": 0o36, "6": 0o34,
         "7": 0o23, "8": 0o35, "9": 0o37, " ": 0}
KEYS = {0o01: "1", 0o02: "2", 0o03: "3", 0o04: "4", 0o05: "5", 0o06: "6", 0o07: "7",
        0o10: "8", 0o11: "9", 0o20: "0", 0o21: "VERB", 0o22: "RSET", 0o31: "KEY REL",
        0o32: "+", 0o33: "-", 0o34: "ENTR", 0o36: "CLR", 0o37: "NOUN"}

# nouns: number -> (components, scale per component, fixed address or None = to be specified)
#   scales: "octal", "fraction" (.XXXXX), "whole", "degrees" (XXX.XX of a 15-bit CDU word),
#   "hours"/"minutes"/"seconds" of a DP centisecond clock
OPTION1, ALMCADR, LOADSTAT, DSPTEM1 = 0o1144, 0o1363, 0o1014, 0o1045
# request verbs a program shows (with a noun) for the crew to act on, then PRO / V33 / V34:
# 50 please perform, 97 perform engine fail procedure, 99 please enable engine
REQUEST_VERBS = (50, 97, 99)
NOUNS = {
    1: (3, "fraction", None), 2: (3, "whole", None), 3: (3, "degrees", None),
    6: (3, "octal", OPTION1), 8: (3, "octal", ALMCADR), 9: (3, "octal", C.FAILREG),
    25: (3, "octal", DSPTEM1),
    10: (3, "octal", "channel"),
    20: (3, "degrees", Lay.CDUX), 21: (3, "whole", Lay.PIPAX),
    36: (3, "clock", Lay.TIME2), 65: (3, "clock", Lay.TIME2),
}
DISPLAY_VERBS = {1: (0,), 2: (1,), 3: (2,), 4: (0, 1), 5: (0, 1, 2), 6: None, 7: "dp",
                 27: "fixed"}
LOAD_VERBS = {21: (0,), 22: (1,), 23: (2,), 24: (0, 1), 25: (0, 1, 2)}


def _signed(w: int) -> int:
    return w - M15 if w & 0o40000 else w


class Pinball(Service):
    SERVICES = ("KEYRUPT1", "CHARIN", "NVSUB", "NVSUBUSY", "ENDIDLE", "FLASHON", "FLASHOFF")

    def __init__(self, machine, symbols, executive=None, restarts=None, display=None,
                 nouns=None):
        super().__init__(machine, symbols)
        self.executive = executive
        self.restarts = restarts
        self.display = display
        self.typed = dict(nouns or {})   # noun -> [agc.sched.nouns.Component]: the rope's own
        self.reset()

    def reset(self) -> None:
        self.mode = None          # "verb", "noun", "addr", "data", "prog" or None
        self.verb = [" ", " "]
        self.noun = [" ", " "]
        self.regs = [[" "] * 6 for _ in range(3)]   # sign + 5 digits, R1-R3
        self.loading: list[int] = []                 # registers still to load
        self.reg = 0                                 # the register being loaded
        self.entry = ""                              # digits keyed into it
        self.sign = ""                               # "+" / "-" (decimal) or "" (octal)
        self.noun_addr = None                        # the noun's (or specified) machine address
        self.channel = None                          # noun 10's channel
        self.vn = (0, 0)
        self.values: dict[int, int] = {}             # loaded words by component
        self.monitor = None                          # (verb, noun) refreshed every second
        self.next_monitor = 0
        self.lamp_test_until = None
        self.blocked = False       # the crew is using the DSKY (any key but RSET; KEY REL frees)
        self.busy_waiter = None    # FCADR of a job asleep in NVSUBUSY
        self.idle_waiter = None    # FCADR of a job asleep in ENDIDLE
        self.internal = False      # the display in progress came from NVSUB
        self.pro_down = False
        self.restarted = False

    # --- interrupt and job ---------------------------------------------------------------------
    def KEYRUPT1(self) -> None:
        """From the KEYRUPT1 lead-in: a CHARIN job for the key (REF §9), then RESUME."""
        self.set_e(C.BANKRUPT, self.a15() | self.superbank_bits())
        key = int(self.m.chan[Lay.CH_MNKEYIN]) & 0o37
        self.executive.enter_job(PRIO30, self.address("CHARIN"), 0, vac=False)
        k = self.e(C.LOCCTR) // C.CORE_SET_WORDS
        self.set_e(C.CORE_SET_0 + C.CORE_SET_WORDS * k, key)     # into the job's MPAC
        self.charge(95)
        self.resume_noq()

    def CHARIN(self) -> None:
        self.restarted = False
        self.key(KEYS.get(self.e(C.MPAC), None))
        self.charge(350)
        self._show()
        if not self.restarted:  # V36's fresh start has dropped this job already
            self.executive.ENDOFJOB()

    # --- keys ----------------------------------------------------------------------------------
    def key(self, name: str | None) -> None:
        if name is None:
            return self._oprerr()
        if name == "RSET":
            return self._rset()
        if name == "KEY REL":
            return self._release()
        if name == "PRO":       # the PRO key is V33, proceed (REF §9)
            return self._respond(+1)
        self.blocked = True        # any key but RSET, KEY REL and PRO holds the DSKY
        if name in ("VERB", "NOUN"):
            self.internal = False  # the crew starts an operation of its own
        if name == "VERB":
            self.mode, self.verb, self.monitor = "verb", [" ", " "], None
            self.loading = []
            self._flash(False)
            return None
        if name == "NOUN":
            self.mode, self.noun, self.monitor = "noun", [" ", " "], None
            return None
        if name in "0123456789":
            return self._digit(name)
        if name in "+-":
            if self.mode == "data" and not self.entry and not self.sign:
                self.sign = name
                self.regs[self.reg] = [name] + [" "] * 5
                return None
            return self._oprerr()
        if name == "CLR":
            if self.mode in ("data", "addr"):
                self.entry, self.sign = "", ""
                self.regs[self.reg] = [" "] * 6
            return None
        if name == "ENTR":
            return self._enter()
        return self._oprerr()

    def _digit(self, d: str) -> None:
        if self.mode in ("verb", "noun", "prog"):
            field = self.verb if self.mode == "verb" else self.noun
            if field[0] == " ":
                field[0] = d
            elif field[1] == " ":
                field[1] = d
            return None  # a third digit is ignored (DSPCOUNT blocks it)
        if self.mode in ("data", "addr"):
            if len(self.entry) >= 5:
                return None
            if not self.sign and d in "89":
                return self._oprerr()
            self.entry += d
            reg = self.regs[self.reg]
            reg[len(self.entry)] = d
            return None
        return self._oprerr()

    def _enter(self) -> None:
        if self.mode in ("data", "addr"):
            return self._accept()
        if self.mode == "prog":
            return self._change_program()
        return self._execute()

    # --- executing a verb ------------------------------------------------------------------------
    def _execute(self) -> None:
        try:
            v = int("".join(self.verb))
        except ValueError:
            return self._oprerr()
        self.mode = None
        if v in (32, 33, 34):   # resequence / proceed / terminate a program's request
            return self._respond({32: 0, 33: +1, 34: -1}[v])
        if v == 35:
            return self._lamp_test()
        if v == 36:
            self.restarts.fresh_start(clear_failreg=True)
            self.reset()
            self.restarted = True
            return None
        if v == 37:
            self.mode, self.noun = "prog", [" ", " "]
            self._flash(True)
            return None
        try:
            n = int("".join(self.noun))
        except ValueError:
            return self._oprerr()
        if n in self.typed:
            return self._typed_verb(v, n)
        noun = NOUNS.get(n)
        base = v - 10 if 11 <= v <= 17 else v
        if noun is None or not (base in DISPLAY_VERBS or v in LOAD_VERBS):
            return self._oprerr()
        if base == 27 and noun[2] is not None:  # fixed memory: a machine address noun only
            return self._oprerr()
        # REF §9: an octal-only noun with a decimal verb, a decimal-only noun with an octal one
        if (noun[1] == "octal" and base in (6, 7)) or (noun[1] == "clock" and base <= 5):
            return self._oprerr()
        self.vn = (v, n)
        self.channel = None
        if noun[2] == "channel":  # channel to be specified: its number in R3 first
            noun = (noun[0], noun[1], None)
        if noun[2] is None:  # machine address to be specified: octal in R3 first
            self.mode, self.reg, self.entry, self.sign = "addr", 2, "", ""
            self.regs[2] = [" "] * 6
            self._flash(True)
            return None
        self.noun_addr = noun[2]
        return self._run_verb()

    def _channel_noun(self) -> bool:
        return NOUNS[self.vn[1]][2] == "channel"

    def _typed_verb(self, v: int, n: int) -> None:
        """A noun of the rope's noun table (agc.sched.nouns): display and load verbs."""
        from .nouns import display as show

        comps = self.typed[n]
        self.vn = (v, n)
        base = v - 10 if 11 <= v <= 17 else v
        if v in LOAD_VERBS:
            if any(k >= len(comps) for k in LOAD_VERBS[v]):
                return self._oprerr()
            self.loading = list(LOAD_VERBS[v])
            return self._next_load()
        if base == 6:
            for k, comp in enumerate(comps):
                self.regs[k] = show(comp, self.m.mem)
        elif base in (1, 2, 3, 4, 5):
            for r, k in enumerate(DISPLAY_VERBS[base]):
                if k >= len(comps):
                    return self._oprerr()
                self.regs[r] = [" "] + list(f"{int(self.m.mem[comps[k].address]) & M15:05o}")
        else:
            return self._oprerr()
        if v != base:
            self.monitor = (base, n)
            self.next_monitor = self.m.mct + round(Lay.MCT_PER_SECOND)
        return None

    def _run_verb(self) -> None:
        v, n = self.vn
        if v in LOAD_VERBS:
            self.loading = list(LOAD_VERBS[v])
            self.values = {}
            return self._next_load()
        base = v - 10 if 11 <= v <= 17 else v
        self._display(base, n)
        if v != base:
            self.monitor = (base, n)
            self.next_monitor = self.m.mct + round(Lay.MCT_PER_SECOND)
        return None

    def _display(self, base: int, n: int) -> None:
        ncomp, scale, _ = NOUNS[n]
        comps = DISPLAY_VERBS[base]
        if comps is None:  # V06: decimal, every component
            for k in range(ncomp):
                self.regs[k] = self._decimal(n, k)
            return
        if comps == "dp":  # V07: the DP at the address as a 10-digit decimal fraction, R1 R2
            hi, lo = self._word(0), self._word(1)
            val = (_signed(hi) * 16384 + _signed(lo)) / 2 ** 28
            digits = f"{min(round(abs(val) * 1e10), 9999999999):010d}"
            sign = "-" if val < 0 else "+"
            self.regs[0] = [sign] + list(digits[:5])
            self.regs[1] = [sign] + list(digits[5:])
            return
        if comps == "fixed":  # V27: fixed memory at an FCADR keyed in R3
            bank, off = (self.noun_addr >> 10) & 0o77, self.noun_addr & 0o1777
            i = bank * 0o2000 + off
            w = int(self.m.rom[i]) if 0 <= i < Lay.FIXED_WORDS else 0
            self.regs[0] = [" "] + list(f"{w:05o}")
            self.regs[2] = [" "] + list(f"{self.noun_addr:05o}")
            return
        for r, k in enumerate(comps):
            self.regs[r] = [" "] + list(f"{self._word(k):05o}")
        if NOUNS[n][2] is None and base != 5:  # MCTBS: R3 keeps showing the address
            self.regs[2] = [" "] + list(f"{self.noun_addr:05o}")

    def _word(self, k: int) -> int:
        if self.channel is not None:  # noun 10: the channel keyed in R3
            return int(self.m.chan[(self.channel + k) & 0o777]) & M15
        return int(self.m.mem[(self.noun_addr + k) & 0o3777]) & M15

    def _decimal(self, n: int, k: int) -> list[str]:
        ncomp, scale, _ = NOUNS[n]
        w = self._word(k)
        if scale == "clock":
            cs = ((self._word(0) & 0o37777) << 14) | (self._word(1) & 0o37777)
            if k == 0:
                val = cs // 360000
            elif k == 1:
                val = (cs // 6000) % 60
            else:
                val = cs % 6000   # seconds x 100: 0SS.SS
            return ["+"] + list(f"{val:05d}")
        signed = w - M15 if w & 0o40000 else w
        if scale == "fraction":
            val = round(abs(signed) / 16384 * 1e5)
        elif scale == "whole":
            val = abs(signed)
        elif scale == "degrees":
            val = round(w / 32768 * 36000)
            signed = 1
        else:
            return [" "] + list(f"{w:05o}")
        return ["-" if signed < 0 else "+"] + list(f"{min(val, 99999):05d}")

    # --- loads -------------------------------------------------------------------------------------
    def _next_load(self) -> None:
        if not self.loading:
            self._flash(False)
            self.mode = None
            if self.internal:  # a program's load request: the data are in (LOADSTAT -0)
                self._respond(0)
            return None
        self.reg = self.loading[0]
        self.mode, self.entry, self.sign = "data", "", ""
        self.regs[self.reg] = [" "] * 6
        self._flash(True)
        return None

    def _accept(self) -> None:
        if self.sign and len(self.entry) != 5:  # decimal needs all five digits
            return self._oprerr()
        if not self.entry:
            return self._oprerr()
        if self.mode == "addr":
            if self.sign:          # an address must be octal: alarm and recycle
                self.entry, self.sign = "", ""
                return self._oprerr()
            v, n = self.vn
            value = int(self.entry, 8)
            self.noun_addr = value if v == 27 else value & 0o3777
            self.set_e(NOUNCADR, self.noun_addr & M15)
            self.regs[2] = [" "] + list(f"{self.noun_addr:05o}")
            if self._channel_noun():
                self.channel = value & 0o777
            self.mode = None
            self._flash(False)
            return self._run_verb()
        v, n = self.vn
        k = self.loading.pop(0)
        if n in self.typed:
            from .nouns import load

            if not load(self.typed[n][k], self.m.mem, self.entry, self.sign):
                self.loading.insert(0, k)
                return self._oprerr()
            return self._next_load()
        word = None if (NOUNS[n][1] == "clock" and not self.sign) else \
            self._to_word(n, self.entry, self.sign)   # the clock nouns are decimal only
        if word is None:
            self.loading.insert(0, k)
            return self._oprerr()
        self.set_e((XREG, YREG, ZREG)[k], word)
        self.set_e((self.noun_addr + k) & 0o3777, word)
        return self._next_load()

    def _to_word(self, n: int, digits: str, sign: str):
        if not sign:
            return int(digits, 8) & M15
        scale = NOUNS[n][1]
        val = int(digits)
        if scale == "fraction":
            mag = round(val / 1e5 * 16384)
        elif scale == "whole":
            mag = val
        elif scale == "degrees":
            return round(val / 36000 * 32768) & M15
        else:
            return None
        if mag > 0o37777:
            return None
        return (~mag & M15) if sign == "-" else mag

    # --- the rest -------------------------------------------------------------------------------
    def _change_program(self) -> None:
        try:
            p = int("".join(self.noun))
        except ValueError:
            return self._oprerr()
        if p != 0:                  # only P00 exists yet
            return self._oprerr()
        self.mode = None
        self._flash(False)
        self.executive.enter_job(0o3000, self.address("GOTOP00H"), 0, vac=False)
        return None

    # --- program displays (NVSUB, NVSUBUSY, ENDIDLE) --------------------------------------------
    def NVSUB(self) -> None:
        """``CAF VVNN; TC NVSUB``: show (and run) verb VV noun NN for a program; returns to L+2,
        or to L+1 without doing anything while the crew is using the DSKY."""
        q = self.q()
        a = self.a15()
        self.charge(60)
        if self.blocked:
            self.goto(q)
            return
        if a & 0o40000:  # blank codes: -4 full, -3 keep PROG, -2 keep PROG and VERB, -1 R's
            code = (~a & M15)
            if code >= 3:
                self.verb = [" ", " "]
            if code >= 2:
                self.noun = [" ", " "]
            self.regs = [[" "] * 6 for _ in range(3)]
            self._show()
            self.goto(q + 1)
            return
        v, n = (a >> 7) & 0o177, a & 0o177
        if v:
            self.verb = list(f"{v:02d}")
        if n:
            self.noun = list(f"{n:02d}")
        if v and n:
            self.internal = True
            if v in REQUEST_VERBS and n in NOUNS and NOUNS[n][2] not in (None, "channel"):
                # a request verb only shows its noun (octal) and waits for the crew
                self.noun_addr, self.channel = NOUNS[n][2], None
                for r in range(NOUNS[n][0]):
                    self.regs[r] = [" "] + list(f"{self._word(r):05o}")
            else:
                self._execute()
        self._show()
        self.goto(q + 1)

    def FLASHON(self) -> None:
        """``TC FLASHON``: VERB/NOUN flashing (a program's display becomes a request)."""
        self._flash(True)
        self.charge(8)
        self.goto(self.q())

    def FLASHOFF(self) -> None:
        self._flash(False)
        self.charge(8)
        self.goto(self.q())

    def NVSUBUSY(self) -> None:
        """``CAF wakeadr; TC NVSUBUSY``: the job sleeps until the crew releases the DSKY (KEY
        REL); the KEY REL lamp is lit meanwhile."""
        self.busy_waiter = self.a15()
        self._lamp(KEY_REL, True)
        self.charge(20)
        self.executive.JOBSLEEP()

    def ENDIDLE(self) -> None:
        """``TC ENDIDLE`` after a program's display: the job sleeps until the crew answers;
        it wakes at L+1 on V34 (terminate), L+2 on V33 or PRO (proceed), L+3 when the data are
        in or on V32 (recycle).  LOADSTAT holds the answer (+0 waiting)."""
        q = self.q()
        fb = (int(self.m.mem[Lay.FB]) >> 10) & 0o37
        self.idle_waiter = q if q >= 0o4000 else ((fb << 10) | (q & 0o1777))
        self.set_e(LOADSTAT, 0)
        self.charge(25)
        self.set_a(self.idle_waiter)
        self.executive.JOBSLEEP()

    def _respond(self, answer: int) -> None:
        """The crew's answer to a waiting program: +1 proceed, -1 terminate, 0 data in or
        recycle; no program waiting: V34 ends in P00, the others do nothing."""
        self.set_e(LOADSTAT, {1: 1, -1: ~1 & M15, 0: M15}[answer])
        self.blocked = False
        self._flash(False)
        if self.idle_waiter is None:
            if answer == -1:
                self.executive.enter_job(0o3000, self.address("GOTOP00H"), 0, vac=False)
            return None
        cadr, self.idle_waiter = self.idle_waiter, None
        self.executive.wake(cadr, {-1: 0, 1: 1, 0: 2}[answer])
        return None

    def _release(self) -> None:
        """KEY REL: the crew lets programs have the DSKY again."""
        self.blocked = False
        self._lamp(KEY_REL, False)
        if self.busy_waiter is not None:
            cadr, self.busy_waiter = self.busy_waiter, None
            self.executive.wake(cadr, 0)

    def _rset(self) -> None:
        self._lamp(OPR_ERR, False)
        for i in range(3):
            self.set_e(C.FAILREG + i, 0)
        lamps = self.e(C.DSPTAB + 11)
        self.set_e(C.DSPTAB + 11, (lamps & ~C.PROG_LAMP) | 0o40000)
        if self.display is not None:
            self.display.start()     # re-send the whole display

    def _oprerr(self) -> None:
        self._lamp(OPR_ERR, True)

    def _lamp(self, bit: int, on: bool) -> None:
        ch = int(self.m.chan[0o11])
        self.m.chan[0o11] = (ch | bit) if on else (ch & ~bit)

    def _flash(self, on: bool) -> None:
        self._lamp(VN_FLASH, on)

    def _lamp_test(self) -> None:
        """V35: every digit 8, every sign +, the lamps on, for 5 s (REF §9)."""
        self.lamp_test_until = self.m.mct + round(5 * Lay.MCT_PER_SECOND)
        self._saved = (list(self.verb), list(self.noun), [list(r) for r in self.regs])
        self.verb, self.noun = ["8", "8"], ["8", "8"]
        self.regs = [["+"] + ["8"] * 5 for _ in range(3)]
        self._saved_prog = self.e(C.DSPTAB)
        self.set_e(C.DSPTAB, ~((CODES["8"] << 5) | CODES["8"]) & M15)
        self._saved_lamps = (int(self.m.chan[0o11]), self.e(C.DSPTAB + 11))
        self._lamp(0o174, True)  # UPLINK ACTY, TEMP, KEY REL, V/N FLASH, OPR ERR
        self.set_e(C.DSPTAB + 11, 0o40000 | 0o1777)

    def tick(self) -> None:
        """From T4RUPT: the PRO key (channel 32 bit 14, 0 while pressed), the end of a lamp
        test, monitor refreshes (once a second)."""
        now = self.m.mct
        down = not int(self.m.chan[0o32]) & 0o20000
        if down and not self.pro_down:
            self.key("PRO")
            self._show()
        self.pro_down = down
        if self.lamp_test_until is not None and now >= self.lamp_test_until:
            self.lamp_test_until = None
            self.verb, self.noun, self.regs = self._saved
            ch, lamps = self._saved_lamps
            self.m.chan[0o11] = (int(self.m.chan[0o11]) & ~0o174) | (ch & 0o174)
            self.set_e(C.DSPTAB + 11, lamps | 0o40000)
            p = self._saved_prog
            self.set_e(C.DSPTAB, (~p & M15) if not p & 0o40000 else p)
            self._show()
        if self.monitor is not None and now >= self.next_monitor and self.mode is None:
            base, n = self.monitor
            if n in self.typed:
                self._typed_verb(base + 10, n)
            else:
                self._display(base, n)
            self.next_monitor = now + round(Lay.MCT_PER_SECOND)
            self._show()

    # --- the display ---------------------------------------------------------------------------
    def _show(self) -> None:
        """Put VERB, NOUN and R1-R3 into DSPTAB +1..+10 (rows 10..1), pending where changed;
        VERBREG/NOUNREG/DSPCOUNT mirror the entry state."""
        r1, r2, r3 = self.regs
        rows = [
            (self.verb[0], self.verb[1], False),          # DSPTAB+1: row 10, VERB
            (self.noun[0], self.noun[1], False),          # +2: row 9, NOUN
            (" ", r1[1], False),                          # +3: row 8, R1D1
            (r1[2], r1[3], r1[0] == "+"),                 # +4: row 7, R1D2-3, R1 +
            (r1[4], r1[5], r1[0] == "-"),                 # +5: row 6, R1D4-5, R1 -
            (r2[1], r2[2], r2[0] == "+"),                 # +6: row 5, R2D1-2, R2 +
            (r2[3], r2[4], r2[0] == "-"),                 # +7: row 4, R2D3-4, R2 -
            (r2[5], r3[1], False),                        # +8: row 3, R2D5, R3D1
            (r3[2], r3[3], r3[0] == "+"),                 # +9: row 2, R3D2-3, R3 +
            (r3[4], r3[5], r3[0] == "-"),                 # +10: row 1, R3D4-5, R3 -
        ]
        for i, (a, b, flag) in enumerate(rows, start=1):
            data = (0o2000 if flag else 0) | (CODES[a] << 5) | CODES[b]
            cur = self.e(C.DSPTAB + i)
            sent = (~cur & 0o3777) if cur & 0o40000 else cur
            if sent != data or cur & 0o40000:
                self.set_e(C.DSPTAB + i, ~data & M15)
        for addr, field in ((VERBREG, self.verb), (NOUNREG, self.noun)):
            txt = "".join(field).strip()
            self.set_e(addr, int(txt) if txt.isdigit() else 0)
