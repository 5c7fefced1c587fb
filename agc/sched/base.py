"""What every native service shares: the machine's registers and memory, the clock, and the
way back to rope code.

A native service runs when the CPU reaches its trap address (the label of the same name in the
project rope).  It reads and writes the same cells the flight routine would, charges the MCTs
the flight routine takes (docs/operating_layer.md), and sets Z where the flight routine would
have gone next.
"""

from __future__ import annotations

from .. import layout as Lay
from .cells import BANKRUPT

M15 = 0o77777


class Service:
    """Base of the native services: register and memory helpers over a Machine."""

    def __init__(self, machine, symbols: dict[str, int]):
        self.m = machine
        self.sym = symbols

    # --- registers and memory ----------------------------------------------------------------
    @property
    def mem(self):
        return self.m.mem

    def reg(self, i: int) -> int:
        return int(self.m.mem[i])

    def a15(self) -> int:
        """A as a 15-bit word (its sign bit 16)."""
        a = int(self.m.mem[Lay.A])
        return ((a >> 1) & 0o40000) | (a & 0o37777)

    def set_a(self, w15: int) -> None:
        w = w15 & M15
        self.m.mem[Lay.A] = w | ((w & 0o40000) << 1)

    def set_l(self, w15: int) -> None:
        w = w15 & M15
        self.m.mem[Lay.L] = w | ((w & 0o40000) << 1)

    def l15(self) -> int:
        v = int(self.m.mem[Lay.L])
        return ((v >> 1) & 0o40000) | (v & 0o37777)

    def q(self) -> int:
        return int(self.m.mem[Lay.Q]) & 0o7777

    def e(self, flat: int) -> int:
        return int(self.m.mem[flat]) & M15

    def set_e(self, flat: int, w: int) -> None:
        self.m.mem[flat] = w & M15

    def word(self, addr12: int) -> int:
        """The word at a 12-bit address under the current banks (a constant after a TC)."""
        return self.m.read(addr12) & M15

    def superbank_bits(self) -> int:
        return int(self.m.chan[7]) & 0o160

    def set_bb(self, bb: int) -> None:
        mem = self.m.mem
        mem[Lay.BB] = bb & 0o76007
        mem[Lay.FB] = bb & 0o76000
        mem[Lay.EB] = (bb & 7) << 8

    def set_superbank(self, bbcon: int) -> None:
        self.m.chan[7] = bbcon & 0o160

    def inhint(self) -> None:
        self.m.st[Lay.S_INTEN] = 0

    def relint(self) -> None:
        self.m.st[Lay.S_INTEN] = 1

    def charge(self, n: int) -> None:
        self.m.st[Lay.S_MCT] += n

    # --- going on ------------------------------------------------------------------------------
    def goto(self, addr12: int) -> None:
        """Continue at a 12-bit address (current banks)."""
        self.m.mem[Lay.Z] = addr12 & 0o7777
        st = self.m.st
        st[Lay.S_TRAP_SKIP] = 0
        st[Lay.S_SUBST] = 0  # a RESUME's pending BRUPT word belonged to the trapped address
        st[Lay.S_INDEX] = 0

    def dtcb(self, genadr: int, bbcon: int) -> None:
        """Jump to a 2CADR (DTCB): Z := the 12-bit address, BB and the superbank := the BBCON."""
        self.set_bb(bbcon)
        self.set_superbank(bbcon)
        self.goto(genadr)

    def resume_noq(self) -> None:
        """NOQRSM: BBANK (with the superbank bits), A and L of the interrupted program back from
        BANKRUPT, ARUPT and LRUPT; RELINT; RESUME (the rope's RESUMEX)."""
        br = self.e(BANKRUPT)
        self.set_superbank(br)
        self.set_bb(br)
        a, l = self.a15(), self.l15()  # DXCH ARUPT
        self.set_a(self.e(Lay.ARUPT))
        self.set_l(self.e(Lay.LRUPT))
        self.set_e(Lay.ARUPT, a)
        self.set_e(Lay.LRUPT, l)
        self.relint()
        self.goto(self.address("RESUMEX"))

    def swap_q(self) -> None:
        """QXCH QRUPT."""
        mem = self.m.mem
        q = int(mem[Lay.Q])
        mem[Lay.Q] = mem[Lay.QRUPT]
        mem[Lay.QRUPT] = q

    def address(self, name: str) -> int:
        return int(self.sym[name])
