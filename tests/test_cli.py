"""The command line: the README's main job, trace output, and clean one-line errors."""

import subprocess
import sys

import pytest

from agc.cli import main


def run_cli(*args, capsys):
    code = main(list(args))
    out, err = capsys.readouterr()
    return code, out, err


def test_run_demo_reports(capsys):
    code, out, err = run_cli("run", "--demo", "--seconds", "2", capsys=capsys)
    assert code == 0, err
    assert "T3CNT" in out and "hardware restarts" in out
    # 2 s of LGC time: T3RUPT at 15 ms then every 20 ms -> 100 of them
    line = next(x for x in out.splitlines() if x.strip().startswith("T3CNT"))
    assert int(line.split("=")[1].split()[0]) == 100
    line = next(x for x in out.splitlines() if x.strip().startswith("KEYCNT"))
    assert int(line.split("=")[1].split()[0]) == 1


def test_trace_and_final_state(tmp_path, capsys):
    rope = tmp_path / "demo.bin"
    assert run_cli("demo-rope", "-o", str(rope), capsys=capsys)[0] == 0
    code, out, err = run_cli("trace", str(rope), "--max-mct", "40", capsys=capsys)
    assert code == 0, err
    lines = out.splitlines()
    # the first instruction is INHINT at 04000 (1 MCT), then TCF START (1 MCT)
    assert lines[0].startswith("MCT=1 4000 W=00004 INHINT")
    assert lines[1].startswith("MCT=2 4001 W=1")
    assert "Z=" in out and "TIME1=00000" in out
    final = [x for x in lines if " " not in x]  # NAME=octal items, one per line
    assert final[0].startswith("MCT=") and final[1].startswith("INSTRUCTIONS=")
    assert "A=" + final[2][2:] == final[2] and final[5].startswith("EB=")


def test_trace_until_stops_before_address(tmp_path, capsys):
    rope = tmp_path / "demo.bin"
    run_cli("demo-rope", "-o", str(rope), capsys=capsys)
    code, out, _ = run_cli("trace", str(rope), "--until", "4001", "--max-mct", "1000", capsys=capsys)
    assert code == 0
    trace = [x for x in out.splitlines() if " W=" in x]
    assert len(trace) == 1  # only INHINT ran
    assert "Z=04001" in out


@pytest.mark.parametrize("args,needle", [
    (["trace", "/nonexistent/rope.bin"], "rope.bin"),
    (["run", "/nonexistent/rope.bin"], "rope.bin"),
    (["trace", "{rope}", "--until", "99999"], "--until"),
    (["trace", "{rope}", "--until", "2000"], "switched fixed"),
    (["trace", "{rope}", "--until", "77,2000"], "fixed bank"),
    (["trace", "{bad}"], "bad.bin"),
])
def test_bad_input_is_one_line(tmp_path, capsys, args, needle):
    rope = tmp_path / "demo.bin"
    run_cli("demo-rope", "-o", str(rope), capsys=capsys)
    bad = tmp_path / "bad.bin"
    bad.write_bytes(b"\x00" * 1001)  # odd byte count
    args = [a.format(rope=rope, bad=bad) for a in args]
    code, out, err = run_cli(*args, capsys=capsys)
    assert code == 2
    assert needle in err
    assert len(err.strip().splitlines()) == 1
    assert "Traceback" not in err


def test_console_script_entry_point():
    r = subprocess.run([sys.executable, "-m", "agc", "run", "--seconds", "0.2"],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    assert "ran " in r.stdout


def test_run_default_is_the_project_rope_with_its_operating_layer(capsys):
    code, out, err = run_cli("run", "--seconds", "4.5", capsys=capsys)
    assert code == 0, err
    assert "programs/system/main.agc" in out
    assert "demo cycle: 2 major cycles done" in out      # one every 2 s, the first at 0.01 s
    assert "duty cycle" in out and "restart groups: 1.1" in out
    assert "FAILREG 00000 00000 00000" in out


def test_accuracy_prints_every_op(capsys):
    code, out, err = run_cli("accuracy", "--samples", "30", capsys=capsys)
    assert code == 0, err
    rows = {ln.split()[0]: ln.split() for ln in out.splitlines()[2:]}
    for op in ("DAD", "DMP", "DDV", "SQRT", "SIN", "ASIN", "VXV", "MXV", "UNIT"):
        assert op in rows
    assert float(rows["DAD"][2]) == 0.0       # exact where the LGC is exact
    assert float(rows["SIN"][2]) > 0.0


def test_accuracy_rejects_bad_samples(capsys):
    code, out, err = run_cli("accuracy", "--samples", "0", capsys=capsys)
    assert code != 0
    assert len(err.strip().splitlines()) == 1 and "Traceback" not in err


def test_bad_noun_table_is_one_line(tmp_path, capsys):
    import shutil
    from pathlib import Path

    src = Path(__file__).resolve().parents[1] / "programs" / "system"
    for f in src.iterdir():
        shutil.copy(f, tmp_path)
    (tmp_path / "nouns.toml").write_text('[68]\ncomponents = ["NOPE"]\nformats = ["whole"]\n')
    code, out, err = run_cli("run", str(tmp_path / "main.agc"), "--seconds", "0.1", capsys=capsys)
    assert code == 2
    assert len(err.strip().splitlines()) == 1 and "Traceback" not in err
    assert "nouns.toml" in err and "[68]" in err and "NOPE" in err
