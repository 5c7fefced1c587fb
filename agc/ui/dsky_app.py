"""The terminal DSKY: a textual app that runs an LGC paced to real time (or a multiple) and shows
its DSKY as the crew saw it, with the 19 keys as buttons and keyboard shortcuts.

Layout (fits 80x24, works over ssh): the lamp panel on the left, the COMP ACTY lamp, PROG, VERB,
NOUN and R1-R3 on the right, the keyboard below, a status line (MCT, LGC time, speed).
Keys: digits, ``v`` VERB, ``n`` NOUN, ``+`` ``-``, ``c`` CLR, ``e`` ENTR, ``p`` PRO (held for
half a second), ``k`` KEY REL, ``r`` RSET, ``q`` quits.  Everything goes through
:class:`agc.devices.dsky.Dsky`, i.e. through the channels.
"""

from __future__ import annotations

from textual.app import App, ComposeResult
from textual.containers import Grid, Horizontal
from textual.css.query import NoMatches
from textual.widgets import Button, Footer, Static

from .. import layout as Lay
from ..devices.dsky import Dsky

LEFT_LAMPS = ["UPLINK ACTY", "NO ATT", "STBY", "KEY REL", "OPR ERR", "PRIO DISP", "NO DAP",
              "TEMP", "GIMBAL LOCK", "PROG", "RESTART", "TRACKER", "ALT", "VEL"]

KEYPAD = [["VERB", "+", "7", "8", "9", "CLR"],
          ["NOUN", "-", "4", "5", "6", "PRO"],
          ["ENTR", "0", "1", "2", "3", "KEY REL"],
          ["RSET"]]


def lamp_markup(name: str, lit: bool) -> str:
    return f"[black on yellow] {name:^11} [/]" if lit else f"[grey35] {name:^11} [/]"


class DskyApp(App):
    """``DskyApp(lgc, speed=1.0, server=None)``: ``server`` is an optional
    :class:`agc.devices.wire.WireServer` polled with the display."""

    CSS = """
    Screen { layout: vertical; }
    #top { height: 16; }
    #lamps { width: 32; }
    #panel { width: 1fr; padding: 0 2; }
    #keys { grid-size: 6 4; grid-gutter: 0 1; height: 6; }
    Button { min-width: 8; height: 1; border: none; }
    #status { height: 1; }
    """
    BINDINGS = [("v", "key('VERB')", "VERB"), ("n", "key('NOUN')", "NOUN"),
                ("e", "key('ENTR')", "ENTR"), ("c", "key('CLR')", "CLR"),
                ("p", "key('PRO')", "PRO"), ("k", "key('KEY REL')", "KEY REL"),
                ("r", "key('RSET')", "RSET"), ("plus", "key('+')", "+"),
                ("minus", "key('-')", "-"), ("q", "quit", "quit")] + \
        [(str(d), f"key('{d}')", str(d)) for d in range(10)]

    TICK = 0.05  # seconds of wall time between display updates

    def __init__(self, lgc, *, speed: float = 1.0, server=None, world=None):
        super().__init__()
        self.lgc = lgc
        self.world = world        # agc.world.World: the devices and the plant run along
        self.dsky = Dsky(lgc)
        self.speed = speed
        self.server = server
        self._pro_release = None
        self._keys: list[str] = []     # keys not yet given to the LGC: one a tick, so a fast
                                       # typist (or a paste) never overwrites channel 15 before
                                       # the LGC has read the key before

    def compose(self) -> ComposeResult:
        with Horizontal(id="top"):
            yield Static(id="lamps")
            yield Static(id="panel")
        with Grid(id="keys"):
            for row in KEYPAD:
                for k in row:
                    yield Button(k, id="k_" + k.replace(" ", "_").replace("+", "plus")
                                 .replace("-", "minus"))
        yield Static(id="status")
        yield Footer()

    def on_mount(self) -> None:
        self.refresh_display()
        self.set_interval(self.TICK, self.tick)

    # --- running ------------------------------------------------------------------------------
    def tick(self) -> None:
        if self._keys:
            self._deliver(self._keys.pop(0))
        (self.world or self.lgc).run(seconds=self.TICK * self.speed)
        if self.server is not None:
            self.server.poll(0.0)
        if self._pro_release is not None and self.lgc.seconds >= self._pro_release:
            self.dsky.release_pro()
            self._pro_release = None
        self.refresh_display()

    def refresh_display(self) -> None:
        try:
            self._refresh()
        except NoMatches:  # a tick during start-up or shut-down: nothing to draw on
            pass

    def _refresh(self) -> None:
        d = self.dsky.poll()
        m = self.lgc.machine
        lamps = set(d.lamps)
        if m.st[Lay.S_RESTART_LAMP]:  # the RESTART lamp is a flip-flop, not a channel bit
            lamps.add("RESTART")
        left = "\n".join(lamp_markup(a, a in lamps) + lamp_markup(b, b in lamps)
                         for a, b in zip(LEFT_LAMPS[0::2], LEFT_LAMPS[1::2]))
        self.query_one("#lamps", Static).update(left)
        comp = "[black on green] COMP ACTY [/]" if "COMP ACTY" in lamps else "[grey35] COMP ACTY [/]"
        panel = (f"{comp}        PROG\n"
                 f"                      [b green]{d.prog}[/]\n"
                 f"  VERB      NOUN\n"
                 f"   [b green]{d.verb}[/]        [b green]{d.noun}[/]\n"
                 f"  ─────────────────────\n"
                 f"   [b green]{d.r1}[/]\n"
                 f"  ─────────────────────\n"
                 f"   [b green]{d.r2}[/]\n"
                 f"  ─────────────────────\n"
                 f"   [b green]{d.r3}[/]")
        self.query_one("#panel", Static).update(panel)
        wire = (f"wire :{self.server.port} {len(self.server.clients)} client(s)"
                if self.server is not None else "")
        self.query_one("#status", Static).update(
            f"MCT {m.mct}  LGC {self.lgc.seconds:9.2f} s  x{self.speed:g}{self._duty()}  {wire}")

    def _duty(self) -> str:
        """The duty cycle over the last 2 s of LGC time (share of MCTs outside the idle job),
        when the rope runs the native operating layer."""
        os_ = getattr(self.lgc, "os", None)
        if os_ is None:
            return ""
        samples = self.__dict__.setdefault("_duty_samples", [])
        now = (self.lgc.mct, os_.executive.idle_total())
        samples.append(now)
        window = round(2.0 * Lay.MCT_PER_SECOND)
        while len(samples) > 2 and now[0] - samples[1][0] >= window:
            samples.pop(0)
        m0, i0 = samples[0]
        if now[0] <= m0:
            return ""
        return f"  duty {100 * (1 - (now[1] - i0) / (now[0] - m0)):5.1f}%"

    # --- keys ---------------------------------------------------------------------------------
    def action_key(self, name: str) -> None:
        self._keys.append(name)

    def _deliver(self, name: str) -> None:
        self.dsky.press(name)
        if name == "PRO":
            self._pro_release = self.lgc.seconds + 0.5

    def on_button_pressed(self, event: Button.Pressed) -> None:
        self.action_key(str(event.button.label))

    def on_unmount(self) -> None:
        if self.server is not None:
            self.server.close()
