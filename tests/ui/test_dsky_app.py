"""The terminal DSKY, driven headless with textual's test pilot: keys in, screen out."""

import asyncio

from agc import layout as Lay
from agc.system import LGC
from agc.ui.dsky_app import DskyApp


def _run(coro):
    return asyncio.run(coro)


def test_keys_reach_the_lgc_and_the_display_shows_the_channels():
    lgc = LGC.demo()
    app = DskyApp(lgc, speed=4.0)

    async def go():
        async with app.run_test(size=(80, 24)) as pilot:
            await pilot.pause(0.3)  # a few ticks: the demo's T4RUPT lights PROG 00
            await pilot.press("v", "1", "6", "n")
            for _ in range(200):  # until the four KEYRUPTs have been taken
                await pilot.pause(0.05)
                if lgc.read(0o102) == 4 and "00" in str(app.query_one("#panel").render()):
                    break
            panel = str(app.query_one("#panel").render())
            status = str(app.query_one("#status").render())
            return panel, status

    panel, status = _run(go())
    assert "00" in panel and "PROG" in panel
    # pressed faster than the LGC runs, none is lost: they go in one a tick
    assert "MCT" in status and "LGC" in status
    # the demo rope counts KEYRUPT1s in 0102 and keeps the last code in 0103
    assert lgc.read(0o102) == 4 and lgc.read(0o103) == 0o37  # NOUN last
    assert lgc.seconds > 0.5


def test_buttons_and_pro():
    lgc = LGC.demo()
    app = DskyApp(lgc, speed=2.0)

    async def go():
        async with app.run_test(size=(80, 24)) as pilot:
            await pilot.click("#k_ENTR")
            for _ in range(200):  # the click reaches the app asynchronously
                await pilot.pause(0.05)
                if lgc.read(0o103) == 0o34:
                    break
            app.action_key("PRO")  # what the p binding and the PRO button call
            app.tick()             # keys reach the LGC one a tick
            pressed = not lgc.machine.read_channel(0o32) & 0o20000
            t = lgc.seconds
            while lgc.seconds < t + 0.6:  # PRO is held half a second of LGC time
                app.tick()
            released = bool(lgc.machine.read_channel(0o32) & 0o20000)
            return pressed, released

    pressed, released = _run(go())
    assert lgc.read(0o103) == 0o34  # ENTR
    assert pressed, "PRO not seen on channel 32"
    assert released, "PRO not released"


def test_status_line_shows_the_duty_cycle_of_the_native_operating_layer():
    # the project rope's demo cycle keeps the machine about half busy (its 362 interpretive
    # ops take about 1 s of every 2)
    from agc.system import LGC
    from agc.ui.dsky_app import DskyApp

    lgc = LGC.system()
    lgc.load_pad("erasable_loads/system_demo.toml")
    app = DskyApp(lgc, speed=1.0)
    lgc.run(seconds=4.0)
    assert app._duty() == ""          # one sample: no window yet
    lgc.run(seconds=2.0)
    text = app._duty()
    duty = float(text.split()[1].rstrip("%"))
    assert 35.0 < duty < 65.0
    assert DskyApp(LGC.demo(), speed=1.0)._duty() == ""   # no operating layer: nothing shown


def test_v16n36_on_the_project_rope_shows_the_clock_running():
    # the "a person can run agc dsky, key V16N36E and watch the clock run"
    lgc = LGC.system()
    lgc.load_pad("erasable_loads/system_demo.toml")
    app = DskyApp(lgc, speed=8.0)

    async def go():
        async with app.run_test(size=(80, 24)) as pilot:
            await pilot.pause(0.2)
            await pilot.press("v", "1", "6", "n", "3", "6", "e")
            seen = []
            for _ in range(300):
                await pilot.pause(0.05)
                panel = str(app.query_one("#panel").render())
                if "16" in panel and "36" in panel and "+00" in panel:
                    seen.append(panel)
                    if len({p for p in seen}) >= 2:  # the seconds changed on the screen
                        break
            return seen

    seen = _run(go())
    assert len(set(seen)) >= 2, "the clock did not run on the screen"


def test_a_scenario_runs_its_world_under_the_terminal_dsky():
    # agc dsky SCENARIO.toml: the scenario's LGC with its devices and plant; the world's
    # clock advances with the machine's and the IMU's CDUs count
    from pathlib import Path

    from agc.scenario import load_scenario
    from agc.scenario.runner import build

    sc = load_scenario(Path(__file__).resolve().parents[2] / "scenarios" / "coast_1h.toml")
    lgc, world, _ = build(sc, sc.seed)
    app = DskyApp(lgc, speed=20.0, world=world)

    async def go():
        async with app.run_test(size=(80, 24)) as pilot:
            for _ in range(40):
                await pilot.pause(0.05)
                if world.state.mct > 85333:
                    break

    _run(go())
    assert world.state.mct == lgc.mct > 85333            # the plant kept pace with the LGC
    assert lgc.machine.mem[Lay.CDUY] != 0                # the IMU counted the gimbals
