"""The interpreter's dispatcher, native: op words, address words, the push-down list, store
codes, loads, index, branch and switch ops, with the flight interpreter's MCT costs.

It runs a job's interpretive program in place: LOC, BANKSET, MPAC, MODE, PUSHLOC, OVFIND, the
VAC area, EDOP and the flagwords are the erasable cells the flight interpreter uses
(:mod:`agc.interp.cells`), read at entry and written back at every boundary, so a snapshot or
a switch to basic code sees what Luminary099 would leave.  Arithmetic ops are the routines of
``scalar``, ``vector`` and ``trig`` (an :class:`~agc.interp.context.OpContext` each).

Control flow mirrors INTERPRETER.agc's entry points, which the project rope provides as trap
addresses: ``INTPRET`` (from ``TC INTPRET``), ``INTPRET +3`` (branches, a resumed job),
``DANZIG`` (after most ops and after an RTB routine's ``TCF DANZIG``) and ``NOIBNKSW`` (after
SETPD).  Between ops the dispatcher polls NEWJOB as DANZIG does and gives the machine back
whenever an interrupt is waiting, so interrupts are taken between interpretive ops (the real
interpreter is interruptible inside an op too: the delay is at most one op, docs/interpreter.md).

Costs (REF interpreter_timing.md, on a core that charges a not-taken BZF/BZMF 2 MCT): each op
charges its "to dispatcher" time, the dispatcher adds the operand-kind term and the tail to the
next op's dispatch (20 next op word / 7 right-hand op / 17 store code; 16/3/13 after SETPD;
21/-/18 after a branch).
"""

from __future__ import annotations

from .. import layout as Lay
from ..word import add15, add16, overflow_correct, sign_extend
from . import cells as C
from .context import MODE_DP, MODE_TP, MODE_VECTOR, InterpAbort, OpContext

M15 = 0o77777

# --- entry kinds (where control re-enters the dispatcher) -------------------------------------
DANZIG, NOIBNKSW, INTPRET3, FIRST = 0, 1, 2, 3
# tails: (next op word, right-hand op, store code)
TAILS = {DANZIG: (20, 7, 17), NOIBNKSW: (16, 3, 13), INTPRET3: (21, 7, 18), FIRST: (0, 0, 0)}

# --- run results ----------------------------------------------------------------------------
EXITED, YIELDED, TO_BASIC, SWITCHED, ABORTED, BUDGET = "exit", "yield", "basic", "switch", \
    "abort", "budget"

# push-down word counts by MODE (NO.WDS): TP 3, DP 2, vector 6
def _nwords(mode: int) -> int:
    return 3 if mode == MODE_TP else (2 if mode == MODE_DP else 6)


# addressed ops (op5 = code >> 2): name, operand words (None: special)
ADDRESSED = {
    0o00: "VLOAD", 0o01: "TAD", 0o02: "SIGN", 0o03: "VXSC", 0o04: "CGOTO", 0o05: "TLOAD",
    0o06: "DLOAD", 0o07: "V/SC", 0o10: "SLOAD", 0o11: "SSP", 0o12: "PDDL", 0o13: "MXV",
    0o14: "PDVL", 0o15: "CCALL", 0o16: "VXM", 0o17: "NORM", 0o20: "DMPR", 0o21: "DDV",
    0o22: "BDDV", 0o23: "GSHIFT", 0o24: "VAD", 0o25: "VSU", 0o26: "BVSU", 0o27: "DOT",
    0o30: "VXV", 0o31: "VPROJ", 0o32: "DSU", 0o33: "BDSU", 0o34: "DAD", 0o36: "DMP",
    0o37: "SETPD",
}
OPERAND_WORDS = {"TAD": 3, "SIGN": 2, "MXV": 18, "VXM": 18, "DMPR": 2, "DDV": 2, "BDDV": 2,
                 "VAD": 6, "VSU": 6, "BVSU": 6, "DOT": 6, "VXV": 6, "VPROJ": 6, "DSU": 2,
                 "BDSU": 2, "DAD": 2, "DMP": 2}
UNARY = {0o01: "SQRT", 0o02: "SIN", 0o03: "COS", 0o04: "ASIN", 0o05: "ACOS", 0o06: "DSQ",
         0o07: "ROUND", 0o10: "DCOMP", 0o11: "VDEF", 0o12: "UNIT", 0o13: "ABVAL", 0o14: "VSQ",
         0o15: "STADR", 0o16: "RVQ", 0o17: "PUSH"}
MISC = {0o00: "AXT", 0o01: "AXC", 0o02: "LXA", 0o03: "LXC", 0o04: "SXA", 0o05: "XCHX",
        0o06: "INCR", 0o07: "TIX", 0o10: "XAD", 0o11: "XSU", 0o12: ("BZE", "GOTO"),
        0o13: ("BPL", "BMN"), 0o14: ("RTB", "BHIZ"), 0o15: ("CALL", "ITA"), 0o16: "SWITCH",
        0o17: ("BOVB", "BOV")}

# "to dispatcher" MCTs of the ops the dispatcher itself carries out (standard context, E-bank
# operand; interpreter_timing.md, HW-corrected)
COST = {
    "DLOAD": 54, "SLOAD": 55, "TLOAD": 59, "VLOAD": 71, "SSP": 50, "SETPD": 35,
    "PDDL": {MODE_DP: 65, MODE_TP: 71, MODE_VECTOR: 82},
    "PDVL": {MODE_DP: 85, MODE_TP: 92, MODE_VECTOR: 90},
    "PUSH": {MODE_DP: 34, MODE_TP: 42, MODE_VECTOR: 52},
    "STORE": {MODE_DP: 46, MODE_TP: 53, MODE_VECTOR: 64},
    "STADR": 28,          # to the store code's dispatch, its tail included
    "EXIT": 12, "RVQ": 38, "GOTO": 50, "CALL": 62, "CGOTO": 78, "CCALL": 93,
    "RTB": 46, "BOV": (28, 55), "BOVB": (28, 52), "ITA": 62,
    "AXT": 41, "AXC": 42, "INCR": 42, "LXA": 60, "LXC": 60, "SXA": 59, "XCHX": 64,
    "XAD": 59, "XSU": 60, "TIX": (44, 72),
}
# operand-kind terms, relative to a direct E-bank operand (HW-corrected)
DIRECT_DELTA = {"E": 0, "V": -9, "F": 3}
INDEXED_DELTA = {("E", 1): 17, ("E", 2): 20, ("V", 1): 7, ("V", 2): 10, ("F", 1): 23,
                 ("F", 2): 26}
POP_DELTA_BY_MODE = -3     # op5 >= 020: REGUP
POP_DELTA_DEFINITE = 1     # op5 < 020


class Interpreter:
    """The native interpreter of one LGC.

    ``machine`` is the :class:`agc.cpu.machine.Machine` (its arrays are used directly);
    ``traps`` maps entry kinds to the 12-bit fixed-fixed addresses of the rope's ``INTPRET``,
    ``INTPRET +3``, ``DANZIG`` and ``NOIBNKSW``; ``ops`` maps op names to routines
    ``f(ctx, operand_words)`` (``f(ctx)`` for unary ops).  Hooks: ``on_newjob()`` (NEWJOB set
    at a poll: the Executive's CHANG2), ``on_alarm(code)``, ``on_abort(code)``.
    """

    def __init__(self, machine, traps: dict[str, int], ops: dict | None = None, *,
                 on_newjob=None, on_alarm=None, on_abort=None, catch_up=None):
        self.m = machine
        self.traps = traps
        self.ops = dict(ops or default_ops())
        self.on_newjob = on_newjob
        self.on_alarm = on_alarm
        self.on_abort = on_abort
        self.catch_up = catch_up
        self.ops_done = 0
        # MCT, counter cycles and ISR MCTs when the last TC INTPRET was taken and the last EXIT
        # left (for measuring an interpretive stretch from outside)
        self.entered_at = (0, 0, 0)
        self.exited_at = (0, 0, 0)

    # --- memory ---------------------------------------------------------------------------------
    def _fixed_index(self, bank: int, sub: int) -> int:
        if sub >= 0o6000:
            return 3 * 0o2000 + (sub - 0o6000)
        if sub >= 0o4000:
            return 2 * 0o2000 + (sub - 0o4000)
        bank &= 0o37
        if bank >= 0o30 and (int(self.m.chan[7]) & 0o100):
            bank += 0o10
        if bank >= Lay.FIXED_BANKS:
            return -1
        return bank * 0o2000 + (sub - 0o2000)

    def _fetch(self, loc: int) -> int:
        """The interpretive word at LOC under BANKSET's FBANK."""
        if loc < 0o2000:
            return int(self.m.mem[self._eflat(loc)]) & M15
        i = self._fixed_index(self.bankset >> 10, loc)
        return int(self.m.rom[i]) if i >= 0 else 0

    def _eflat(self, sub: int, eb: int | None = None) -> int:
        if sub < 0o1400:
            return sub
        if eb is None:
            eb = self.bankset & 7
        return eb * 0o400 + (sub - 0o1400)

    def _read(self, where, n: int) -> list[int]:
        kind, i = where
        if kind == "F":
            if i < 0:
                return [0] * n
            rom = self.m.rom
            return [int(rom[(i + k) % Lay.FIXED_WORDS]) for k in range(n)]
        mem = self.m.mem
        f = self.fixloc
        vac = self.ctx.vac
        out = []
        for k in range(n):
            j = (i + k) & 0o3777
            # the job's VAC area lives in the context while the interpreter runs
            out.append(vac[j - f] if f <= j < f + C.VAC_WORDS else int(mem[j]) & M15)
        return out

    def _write(self, flat: int, words) -> None:
        mem = self.m.mem
        for k, w in enumerate(words):
            mem[(flat + k) & 0o3777] = w & M15

    # --- state load/store ------------------------------------------------------------------------
    def _load_state(self) -> None:
        mem = self.m.mem
        self.fixloc = int(mem[C.FIXLOC])
        self.loc = int(mem[C.LOC]) & 0o7777
        self.bankset = int(mem[C.BANKSET])
        self.ctx = OpContext([int(mem[C.MPAC + i]) & M15 for i in range(7)],
                             int(mem[C.MODE]) & M15, int(mem[C.OVFIND]) & M15,
                             [int(mem[self.fixloc + i]) & M15 for i in range(C.VAC_WORDS)],
                             (int(mem[C.PUSHLOC]) - self.fixloc))
        self.edop = int(mem[Lay.EDOP]) & 0o177

    def _save_state(self) -> None:
        mem = self.m.mem
        c = self.ctx
        for i in range(7):
            mem[C.MPAC + i] = c.mpac[i] & M15
        mem[C.MODE] = c.mode & M15
        mem[C.OVFIND] = c.ovfind & M15
        mem[C.LOC] = self.loc
        mem[C.BANKSET] = self.bankset
        mem[C.PUSHLOC] = (self.fixloc + c.pushloc) & M15
        f = self.fixloc
        for i, w in enumerate(c.vac):
            mem[f + i] = w & M15
        mem[Lay.EDOP] = self.edop

    def _vac_cells_changed(self) -> None:
        """Reload the VAC area after a direct write into erasable (it may overlap)."""
        mem = self.m.mem
        self.ctx.vac = [int(mem[self.fixloc + i]) & M15 for i in range(C.VAC_WORDS)]

    def _charge(self, n: int) -> None:
        self.m.st[Lay.S_MCT] += n

    # --- entry points ---------------------------------------------------------------------------
    def enter_intpret(self, budget_mct: int) -> str:
        """At INTPRET (after ``TC INTPRET``): LOC := Q - 1, BANKSET := BB."""
        m = self.m
        mem = m.mem
        st = m.st
        self.entered_at = (int(st[Lay.S_MCT]) - 1, int(st[Lay.S_CTR_CYCLES]),
                           int(st[Lay.S_ISR_MCT]))
        mem[Lay.L] = 0  # RELINT; EXTEND; QXCH LOC leaves the old LOC in Q
        q = int(mem[Lay.Q]) & 0o7777
        mem[Lay.Q] = int(mem[C.LOC])
        mem[C.LOC] = q
        m.st[Lay.S_INTEN] = 1
        bb = int(mem[Lay.BB])
        mem[C.BANKSET] = bb
        mem[C.INTBIT15] = bb & 0o40000
        mem[Lay.EDOP] = 0
        self._charge(25)  # 26 from the TC INTPRET's dispatch; the TC took 1
        return self._run(FIRST, budget_mct)

    def enter(self, kind: int, budget_mct: int) -> str:
        """Re-enter at DANZIG, NOIBNKSW or INTPRET +3 (a trap in the rope)."""
        if kind == INTPRET3:
            mem = self.m.mem
            bb = int(mem[Lay.BB])
            mem[C.BANKSET] = bb
            mem[C.INTBIT15] = bb & 0o40000
            mem[Lay.EDOP] = 0
        return self._run(kind, budget_mct)

    # --- the loop -------------------------------------------------------------------------------
    def _run(self, entry: int, budget_mct: int) -> str:
        self._load_state()
        m = self.m
        st = m.st
        mem = m.mem
        while True:
            # -- DANZIG / NOIBNKSW / INTPRET+3: fetch what comes next
            if entry == DANZIG or entry == NOIBNKSW:
                if self.edop:
                    code = self.edop - 1
                    self.edop = 0
                    self._charge(TAILS[entry][1])
                    word = None
                else:
                    st[Lay.S_NW] = 0  # CCS NEWJOB: the Night Watchman sees it
                    nj = int(mem[C.NEWJOB]) & M15
                    if nj != 0 and nj < 0o40000:
                        self._save_state()
                        mem[Lay.BB] = self.bankset
                        self._set_z_trap(DANZIG)
                        if self.on_newjob is not None:
                            self.on_newjob()
                            return SWITCHED
                        return YIELDED
                    self.loc += 1
                    word = self._fetch(self.loc)
                    self._charge(TAILS[entry][2] if word < 0o40000 else TAILS[entry][0])
            else:  # INTPRET +3 or the first word after TC INTPRET: no INCR LOC
                word = self._fetch(self.loc)
                if entry == INTPRET3:
                    self._charge(TAILS[entry][2] if word < 0o40000 else TAILS[entry][0])
            if word is not None:
                if word < 0o40000:  # a store code (CCS: positive)
                    entry = self._store_code(word - 1)
                    entry = self._after(entry)
                    if isinstance(entry, str):
                        return entry
                    continue
                a = (~word & M15) - 1
                self.edop = (a >> 7) & 0o177
                code = a & 0o177
            try:
                entry = self._dispatch(code)
            except _Exit:
                self._charge(COST["EXIT"])
                self.ops_done += 1
                self._save_state()
                mem[Lay.BB] = self.bankset
                mem[Lay.EB] = (self.bankset & 7) << 8
                mem[Lay.FB] = self.bankset & 0o76000
                mem[Lay.Z] = self.loc + 1
                mem[Lay.A] = sign_extend(self.bankset)  # CA BANKSET; TS BBANK
                self._redirected()
                self.exited_at = (int(st[Lay.S_MCT]), int(st[Lay.S_CTR_CYCLES]),
                                  int(st[Lay.S_ISR_MCT]))
                return EXITED
            except InterpAbort as e:
                self._save_state()
                mem[Lay.BB] = self.bankset
                if self.on_abort is not None:
                    self.on_abort(e.code)
                return ABORTED
            self.ops_done += 1
            entry = self._after(entry)
            if isinstance(entry, str):
                return entry
            if st[Lay.S_MCT] >= budget_mct:
                self._save_state()
                mem[Lay.BB] = self.bankset
                self._set_z_trap(entry)
                return BUDGET

    def _after(self, entry):
        """Between ops: alarms raised, hardware catch-up, interrupts waiting -> give way."""
        c = self.ctx
        if c.alarms:
            codes, c.alarms = c.alarms, []
            if self.on_alarm is not None:
                self._save_state()
                for code in codes:
                    self.on_alarm(code)
                self._vac_cells_changed()
        if isinstance(entry, str):
            return entry
        st = self.m.st
        st[Lay.S_TCTRAP] = 0  # the interpreter executes TCs and other instructions all along
        st[Lay.S_NOTC] = 0
        if self.catch_up is not None:  # (which keeps the TC-trap monitor quiet tick by tick)
            gojams = int(st[Lay.S_GOJAMS])
            self.catch_up()
            if int(st[Lay.S_GOJAMS]) != gojams:
                return YIELDED  # a hardware restart: the machine is at 04000 already
        if st[Lay.S_RUPTREQ] != 0 and st[Lay.S_INTEN] != 0 and st[Lay.S_INISR] == 0:
            self._save_state()
            self.m.mem[Lay.BB] = self.bankset
            self._set_z_trap(entry)
            return YIELDED
        return entry

    def _set_z_trap(self, entry: int) -> None:
        name = {DANZIG: "DANZIG", NOIBNKSW: "NOIBNKSW", INTPRET3: "INTPRET3"}[entry]
        self.m.mem[Lay.Z] = self.traps[name]
        self._redirected()

    def _redirected(self) -> None:
        """Z was set by native code: no trap skip, and no RESUME substitution or INDEX pending
        (they belonged to the trapped instruction, which never executes)."""
        st = self.m.st
        st[Lay.S_TRAP_SKIP] = 0
        st[Lay.S_SUBST] = 0
        st[Lay.S_INDEX] = 0

    # --- addresses --------------------------------------------------------------------------------
    def _direct(self, v: int):
        """A direct address value (word - 1) -> ('V'|'E'|'F', where, delta kind)."""
        if v < 45:
            return "V", ("E", self.fixloc + v)
        if v < 0o4000:
            return "E", ("E", 0 if v == 45 else v)  # 45 itself lands on E0,1400 (INTERPRETER.agc)
        if (v & 0o1777) == 0o1777:  # the last word of a bank reads erasable 1777
            return "F", ("E", self._eflat(0o1777))
        bank = ((v + int(self.m.mem[C.INTBIT15])) >> 10) & 0o37
        return "F", ("F", self._fixed_index(bank, 0o2000 + (v & 0o1777)))

    def _indexed(self, w: int):
        """An indexed address word -> (kind, where, which index, effective address)."""
        if w & 0o40000:
            xn, v = 2, (~w & M15) - 1
        else:
            xn, v = 1, w - 1
        v &= M15
        if v & 0o74000:
            v = add15(v, int(self.m.mem[C.INTBIT15]))
        x = self.ctx.vac[C.X1 if xn == 1 else C.X2]
        e = add15(v, ~x & M15)
        if (e & 0o77700) == 0:
            return "V", ("E", self.fixloc + e), xn, e
        if (e & 0o74000) == 0:
            return "E", ("E", e), xn, e
        return "F", ("F", self._fixed_index(e >> 10, 0o2000 + (e & 0o1777))), xn, e

    def _operand(self, code: int, name: str):
        """Decode the operand of an addressed op: (where, cost delta, popped?, address value)."""
        if code & 2:  # indexed: the address word is always there
            self.loc += 1
            kind, where, xn, e = self._indexed(self._fetch(self.loc))
            return where, INDEXED_DELTA[(kind, xn)], e
        w = self._fetch(self.loc + 1)
        if w & 0o40000:  # no address word: pop from the push-down list
            op5 = code >> 2
            c = self.ctx
            if op5 >= 0o20:
                n = _nwords(c.mode)
                delta = POP_DELTA_BY_MODE
            elif op5 & 3 == 3:
                n = 2 if c.mode == MODE_VECTOR else 6
                delta = POP_DELTA_DEFINITE
            else:
                n = (6, 3, 2)[op5 & 3]
                delta = POP_DELTA_DEFINITE
            c.pushloc -= n
            return ("E", self.fixloc + c.pushloc), delta, None
        self.loc += 1
        kind, where = self._direct(w - 1)
        return where, DIRECT_DELTA[kind], w - 1

    # --- dispatch ---------------------------------------------------------------------------------
    def _dispatch(self, code: int) -> int:
        if code & 1:
            return self._addressed(code)
        if code & 2:
            return self._misc(code)
        if code & 4:
            return self._short_shift(code)
        op4 = code >> 3
        if op4 == 0:
            raise _Exit()
        return self._unary(UNARY[op4])

    def _addressed(self, code: int) -> int:
        op5 = code >> 2
        name = ADDRESSED.get(op5)
        c = self.ctx
        if name is None:
            raise InterpAbort(0o1103)  # op 35: no such op (a CCS hole in the flight code)
        if name == "SETPD":
            where, delta, _ = self._operand(code, name)
            c.pushloc = where[1] - self.fixloc
            self._charge(COST["SETPD"] + delta + 9)  # measured with a work-area operand
            return NOIBNKSW
        where, delta, v = self._operand(code, name)
        self._charge(delta)
        if name in ("DLOAD", "SLOAD", "TLOAD", "VLOAD", "PDDL", "PDVL"):
            self._load(name, where)
            return DANZIG
        if name == "SSP":
            self.loc += 1
            k = self._fetch(self.loc)
            self._store_flat(where, [k])
            self._charge(COST["SSP"])
            return DANZIG
        if name == "NORM":
            word = self.ops["NORM"](c)
            self._store_flat(where, [word])
            self._charge(c.cost)
            c.cost = 0
            return DANZIG
        if name == "GSHIFT":
            # the shift routines' costs include the count word's own (fixed-bank) address path:
            # take the operand-kind term back, keep the index's (INDEX path, X1 +20, X2 +23)
            self._charge(-delta + (0 if not code & 2 else (20 if delta in (17, 7, 23) else 23)))
            return self._general_shift(where, v)
        if name in ("CGOTO", "CCALL"):
            return self._computed(name, where)
        if name in ("VXSC", "V/SC"):
            n = 2 if c.mode == MODE_VECTOR else 6
        else:
            n = OPERAND_WORDS[name]
        self.ops[name](c, self._read(where, n))
        self._charge(c.cost)
        c.cost = 0
        return DANZIG

    def _store_flat(self, where, words) -> None:
        kind, i = where
        if kind != "E":
            return  # a store into fixed memory does nothing
        self._write(i, words)
        f = self.fixloc
        for k, w in enumerate(words):
            if f <= i + k < f + C.VAC_WORDS:
                self.ctx.vac[i + k - f] = w & M15

    # loads (INTERPRETER.agc section 2), with the register traffic that decides MPAC+2..6
    def _load(self, name: str, where) -> None:
        c = self.ctx
        mp = c.mpac
        if name == "DLOAD":
            x = self._read(where, 2)
            mp[0], mp[1], mp[2] = x[0], x[1], 0
            c.mode = MODE_DP
            self._charge(COST["DLOAD"])
        elif name == "SLOAD":
            x = self._read(where, 1)
            mp[0], mp[1], mp[2] = x[0], 0, 0
            c.mode = MODE_DP
            self._charge(COST["SLOAD"])
        elif name == "TLOAD":
            x = self._read(where, 3)
            mp[0], mp[1], mp[2] = x
            c.mode = MODE_TP
            self._charge(COST["TLOAD"])
        elif name == "VLOAD":
            x = self._read(where, 6)
            mp[0], mp[1], mp[3], mp[4], mp[5], mp[6] = x
            c.mode = MODE_VECTOR
            self._charge(COST["VLOAD"])
        elif name == "PDDL":
            x = self._read(where, 2)
            old = list(mp)
            mode = c.mode
            self._charge(COST["PDDL"][mode])
            vac = c.vac
            p = c.pushloc
            pd = vac[p:p + 4] + [0] * max(0, 4 - len(vac[p:p + 4]))
            mp[0], mp[1] = x
            self._pd_set(p, old[0], old[1])
            p2 = p + _nwords(mode)
            c.pushloc = p2
            if mode == MODE_TP:
                c.mode = MODE_DP
                mp[2] = 0
                self._pd_set(p2 - 1, old[2])
            elif mode == MODE_DP:
                mp[2] = 0
            else:
                c.mode = MODE_DP
                mp[2] = 0
                # DXCH MPAC +3 with A = 0 and L = the old second push-down word
                mp[3], mp[4] = 0, pd[1]
                self._pd_set(p2 - 4, old[3], old[4])
                mp[5], mp[6] = pd[2], pd[3]
                self._pd_set(p2 - 2, old[5], old[6])
        elif name == "PDVL":
            x = self._read(where, 6)
            old = list(mp)
            mode = c.mode
            self._charge(COST["PDVL"][mode])
            p = c.pushloc
            mp[0], mp[1] = x[0], x[1]
            self._pd_set(p, old[0], old[1])
            p2 = p + _nwords(mode)
            c.pushloc = p2
            if mode == MODE_TP:
                mp[3], mp[4] = x[2], x[3]
                self._pd_set(p2 - 1, old[2])
                mp[5], mp[6] = x[4], x[5]
            elif mode == MODE_DP:
                mp[3], mp[4], mp[5], mp[6] = x[2], x[3], x[4], x[5]
            else:
                mp[3], mp[4] = x[2], x[3]
                self._pd_set(p2 - 4, old[3], old[4])
                mp[5], mp[6] = x[4], x[5]
                self._pd_set(p2 - 2, old[5], old[6])
            c.mode = MODE_VECTOR

    def _pd_set(self, p: int, *words) -> None:
        vac = self.ctx.vac
        for k, w in enumerate(words):
            i = p + k
            if 0 <= i < len(vac):
                vac[i] = w & M15
            else:  # beyond the VAC area: straight into erasable
                self._write(self.fixloc + i, [w])

    def _push(self) -> None:
        c = self.ctx
        mp = c.mpac
        mode = c.mode
        p = c.pushloc
        self._pd_set(p, mp[0], mp[1])
        p2 = p + _nwords(mode)
        c.pushloc = p2
        if mode == MODE_TP:
            self._pd_set(p2 - 1, mp[2])
        elif mode == MODE_VECTOR:
            self._pd_set(p2 - 4, mp[3], mp[4])
            self._pd_set(p2 - 2, mp[5], mp[6])

    # --- store codes ------------------------------------------------------------------------------
    def _store_code(self, a: int) -> int:
        """A store code (the word less one in ``a``): STORE, STORE,1/2, STODL(*), STOVL(*), STCALL."""
        c = self.ctx
        e = a & 0o3777
        code = (a >> 11) & 7
        mode = c.mode
        cost = COST["STORE"][mode if mode in (MODE_DP, MODE_TP) else MODE_VECTOR]
        if code in (1, 2):
            x = c.vac[C.X1 if code == 1 else C.X2]
            e = add15(e, ~x & M15)
            cost += 7 if code == 1 else 6
        if e < 45:
            flat = self.fixloc + e
            cost -= 5
        else:
            flat = e  # 45 itself stays 45; above, EBANK := e and the subaddress is E-relative
        mp = c.mpac
        if mode == MODE_TP:
            words = mp[0:3]
        elif mode == MODE_DP:
            words = mp[0:2]
        else:
            words = [mp[0], mp[1], mp[3], mp[4], mp[5], mp[6]]
        self._store_flat(("E", flat), words)
        self._charge(cost)
        if code <= 2:
            return DANZIG
        if code <= 6:  # STODL / STOVL (direct or popped load), STODL* / STOVL* (indexed)
            name = "DLOAD" if code in (3, 4) else "VLOAD"
            indexed = code in (4, 6)
            opc = (0o06 if name == "DLOAD" else 0o00) << 2 | (3 if indexed else 1)
            where, delta, _ = self._operand(opc, name)
            # measured: the load after a store costs 3 MCT less than the load op alone
            # (indexed: 5 for STODL*, 4 for STOVL*)
            self._charge(delta - ((5 if code == 4 else 4) if indexed else 3))
            self._load(name, where)
            return DANZIG
        # STCALL: a CALL through the next word
        self.loc += 1
        polish = self._fetch(self.loc)
        self._charge(59)
        return self._call(polish)

    # --- unary ops ----------------------------------------------------------------------------------
    def _unary(self, name: str) -> int:
        c = self.ctx
        if name == "PUSH":
            self._charge(COST["PUSH"][c.mode if c.mode in (MODE_DP, MODE_TP) else MODE_VECTOR])
            self._push()
            return DANZIG
        if name == "STADR":
            # the next word is a store code stored complemented: run it as one
            self.loc += 1
            w = self._fetch(self.loc)
            self._charge(COST["STADR"])
            return self._store_code((~w & M15) - 1)
        if name == "RVQ":
            self._charge(COST["RVQ"])
            return self._goto_fixed(c.vac[C.QPRET])
        if name == "DCOMP" and c.mode == MODE_VECTOR:
            name = "VCOMP"
        elif name == "ABVAL" and c.mode != MODE_VECTOR:
            name = "ABS"
        self.ops[name](c)
        self._charge(c.cost)
        c.cost = 0
        return DANZIG

    def _short_shift(self, code: int) -> int:
        c = self.ctx
        right = bool(code & 0o10)
        if c.mode == MODE_VECTOR:
            n = (code >> 4) + 1
            self.ops["VSHORT"](c, not right, n)
        else:
            n = (code >> 5) + 1
            rounded = not (code & 0o20)
            self.ops["SHORT"](c, not right, rounded, n)
        self._charge(c.cost)
        c.cost = 0
        return DANZIG

    def _general_shift(self, where, v) -> int:
        """SL/SR/SLR/SRR/VSL/VSR: the count, direction and rounding come from the address word
        (bits 1-7 count, 8 pseudo-sign, 9 right, 10 round; INTERPRETER.agc GENSHIFT)."""
        c = self.ctx
        # the address value (after indexing) carries the fields in its low bits, as the
        # subaddress left in ADDRWD does
        sub = v & 0o1777
        count7 = sub & 0o177
        right = bool(sub & 0o400)
        rounded = bool(sub & 0o1000)
        if count7 == 0:
            n, left = 0, not right
        elif sub & 0o200:
            n, left = count7, not right
        else:
            n, left = 0o200 - count7, right
        reversed_ = count7 != 0 and not sub & 0o200
        if c.mode == MODE_VECTOR:
            self.ops["VGSHIFT"](c, left, n, reversed_)
        else:
            self.ops["GSHIFT"](c, left, rounded, n, reversed_)
        self._charge(c.cost)
        c.cost = 0
        return DANZIG

    # --- branches ------------------------------------------------------------------------------
    def _goto(self, polish: int) -> int:
        """GOTO: a fixed FCADR, or an erasable cell holding the branch address (any depth)."""
        mem = self.m.mem
        for _ in range(64):
            if polish & 0o74000:
                return self._goto_fixed(polish)
            # one level of indirection: 24 MCT through general erasable (GOTO erasable-indirect
            # 74 vs 50), 21 through the work area
            if polish < 45:
                polish = int(mem[self.fixloc + polish]) & M15
                self._charge(21)
            else:
                polish = int(mem[0 if polish == 45 else polish]) & M15
                self._charge(24)
        raise InterpAbort(0o1103)

    def _goto_fixed(self, polish: int) -> int:
        bs = (self.bankset & 7) | (polish & 0o76000)
        self.m.mem[Lay.BB] = bs
        self.m.mem[Lay.EB] = (bs & 7) << 8
        self.m.mem[Lay.FB] = bs & 0o76000
        self.bankset = bs
        self.m.mem[C.INTBIT15] = bs & 0o40000
        self.loc = 0o2000 + (polish & 0o1777)
        self.edop = 0
        return INTPRET3

    def _call(self, polish: int) -> int:
        c = self.ctx
        q = add16(add16(sign_extend(self.bankset & 0o76000), 0o176000), self.loc)
        c.vac[C.QPRET] = overflow_correct(q)
        return self._goto(polish)

    def _computed(self, name: str, where) -> int:
        self.loc += 1
        base = self._fetch(self.loc)
        k = self._read(where, 1)[0]
        a = add15(base, k)
        polish = int(self.m.rom[self._fixed_index(a >> 10, 0o2000 + (a & 0o1777))])
        self._charge(COST[name])
        if name == "CCALL":
            return self._call(polish)
        return self._goto(polish)

    def _branch_sign(self) -> tuple[int, int]:
        """BRANCH: sign of the first nonzero of MPAC, +1, +2 -> (+1/0/-1, MCTs it took).
        Per word: CCS (2), then TC Q (1) on plus, TCF +2 (1) on +0, nothing more on -0, and
        TCF NEG; INDEX Q; TC 2 (4) on minus; all zero ends with INDEX Q; TC 1 (3)."""
        cost = 0
        for w in self.ctx.mpac[0:3]:
            if w == 0:
                cost += 3
            elif w == M15:
                cost += 2
            elif w < 0o40000:
                return 1, cost + 4  # (measured: the plus return is one more than counted)
            else:
                return -1, cost + 6
        return 0, cost + 3

    def _misc(self, code: int) -> int:
        op4 = code >> 3
        b3 = (code >> 2) & 1
        entry = MISC[op4]
        self.loc += 1
        polish = self._fetch(self.loc)
        c = self.ctx
        vac = c.vac
        if isinstance(entry, tuple):
            name = entry[0] if b3 == 0 else entry[1]
        else:
            name = entry
        xi = C.X1 if b3 else C.X2
        if name in ("AXT", "AXC", "INCR"):
            v = polish if name != "AXC" else (~polish & M15)
            vac[xi] = add15(vac[xi], v) if name == "INCR" else v
            self._charge(COST[name] + (0 if b3 else 2))
            return DANZIG
        if name in ("LXA", "LXC", "SXA", "XCHX", "XAD", "XSU", "ITA"):
            flat = self._eaddr15(polish)
            cell = int(self.m.mem[flat]) & M15 if flat is not None else 0
            self._charge(COST[name] + (0 if b3 or name == "ITA" else 2)
                         + (-5 if polish < 45 else 0))
            if name == "LXA":
                vac[xi] = cell
            elif name == "LXC":
                vac[xi] = ~cell & M15
            elif name == "XAD":
                vac[xi] = add15(vac[xi], cell)
            elif name == "XSU":
                vac[xi] = add15(vac[xi], ~cell & M15)
            elif name == "SXA":
                self._store_flat(("E", flat), [vac[xi]])
            elif name == "XCHX":
                old = vac[xi]
                vac[xi] = cell
                self._store_flat(("E", flat), [old])
            else:  # ITA / STQ
                self._store_flat(("E", flat), [vac[C.QPRET]])
            return DANZIG
        if name == "TIX":
            si = C.S1 if b3 else C.S2
            a = add16(sign_extend(~vac[si] & M15), sign_extend(vac[xi]))
            if a == 0 or a == 0o177777 or (a & 0o100000):
                self._charge(COST["TIX"][0] + (0 if b3 else 2))
                return DANZIG
            vac[xi] = overflow_correct(a)
            self._charge(COST["TIX"][1] + (0 if b3 else 2))
            return self._goto(polish)
        if name in ("BZE", "BPL", "BMN"):
            # 15BITADR and the jump (25), CCS CYR and the call of BRANCH (3; BPL: 4), BRANCH,
            # the TCF out (1), and GOTO (22) when taken
            s, cost = self._branch_sign()
            taken = (s == 0) if name == "BZE" else (s >= 0 if name == "BPL" else s < 0)
            cost += 25 + (4 if name == "BPL" else 3) + 1
            if taken:
                self._charge(cost + 22)
                return self._goto(polish)
            self._charge(cost)
            return DANZIG
        if name == "GOTO":
            self._charge(COST["GOTO"])
            return self._goto(polish)
        if name == "BHIZ":
            if c.mpac[0] in (0, M15):
                self._charge(52)
                return self._goto(polish)
            self._charge(30)
            return DANZIG
        if name == "CALL":
            self._charge(COST["CALL"])
            return self._call(polish)
        if name in ("BOV", "BOVB"):
            ov = c.ovfind
            if ov == 0:
                self._charge(COST[name][0])
                return DANZIG
            # CCS OVFIND: plus goes through TCF +2 (1) to TS OVFIND (2); minus lands on the
            # TS directly; -0 skips the TS as well
            adj = 0 if ov < 0o40000 else (-1 if ov != M15 else -3)
            if ov != M15:
                c.ovfind = (ov - 1) if ov < 0o40000 else ((~ov & M15) - 1)
            self._charge(COST[name][1] + adj)
            if name == "BOV":
                return self._goto(polish)
            return self._to_basic(polish)
        if name == "RTB":
            self._charge(COST["RTB"])
            return self._to_basic(polish)
        if name == "SWITCH":
            return self._switch(polish)
        raise InterpAbort(0o1103)

    def _eaddr15(self, polish: int):
        """15ADRERS: an erasable address word (work area below 45D)."""
        if polish < 45:
            return self.fixloc + polish
        if polish == 45:
            return 45
        if polish < 0o4000:
            return polish
        return None

    def _to_basic(self, polish: int) -> str:
        """RTB / BOVB: run the basic routine at FCADR ``polish``; it returns to DANZIG."""
        self._save_state()
        mem = self.m.mem
        mem[Lay.BB] = self.bankset
        bank = (polish >> 10) & 0o37
        mem[Lay.FB] = bank << 10
        mem[Lay.BB] = (bank << 10) | (self.bankset & 7)
        mem[Lay.Z] = 0o2000 + (polish & 0o1777) if polish >= 0o2000 else polish
        mem[Lay.Q] = self.traps["DANZIG"]
        self._redirected()
        return TO_BASIC

    def _switch(self, polish: int) -> int:
        """Switch ops (code 162): bits 1-4 bit number, 5-6 branch kind, 7-8 operation, 9+ word."""
        n = polish & 0o17
        bit = (1 << (14 - n)) if n <= 14 else 0
        word = polish >> 8
        mem = self.m.mem
        addr = C.STATE + word
        old = int(mem[addr]) & M15
        op = (polish >> 6) & 3
        if op == 0:
            new = old | bit
        elif op == 1:
            new = old ^ bit
        elif op == 2:
            new = old & ~bit
        else:
            new = old
        if op != 3:
            self._store_flat(("E", addr), [new])
        br = (polish >> 4) & 3
        on = bool(old & bit)
        if br == 3:  # no branch
            self._charge((84, 84, 82, 0)[op])
            return DANZIG
        taken = (br == 1) or (br == 0 and on) or (br == 2 and not on)
        off_form = 1 if br == 2 else 0  # "CA Q; TCF TEST" is one TCF longer than "CS Q"
        if br == 1:
            self._charge((115, 115, 113, 0)[op])
        elif taken:
            self._charge((121, 121, 119, 111)[op] + off_form)
        else:
            self._charge((93, 93, 91, 83)[op] + off_form)
        if not taken:
            self.loc += 1
            return DANZIG
        target = self._fetch(self.loc + 1)
        return self._goto(target)


class _Exit(Exception):
    pass


def default_ops() -> dict:
    """The arithmetic routines, by op name (scalar, vector and trig modules)."""
    from . import scalar, trig, vector

    ops = dict(scalar.OPS)
    ops["SHORT"] = scalar.short_shift
    ops["GSHIFT"] = scalar.general_shift
    ops.update(vector.OPS)
    ops.update(trig.OPS)
    return ops
