"""Record an interpretive program (tests/interp/test_program.py's) on Luminary099's own
interpreter: its results and its MCT cost, to check the same source assembled into the project
rope and run there as a job.  Needs the Luminary099 source:

    python tools/record_oracle_program.py /path/to/virtualagc/Luminary099
"""

from __future__ import annotations

import gzip
import json
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tests" / "interp"))

from program import CELLS, LINES, READ, SYMBOLS  # noqa: E402

from tools.flight_oracle import FlightInterpreter  # noqa: E402

OUT = ROOT / "tests/interp/data/oracle_program.json.gz"


def main(argv):
    fi = FlightInterpreter(argv[1] if len(argv) > 1 else "/tmp/lum")
    r = fi.run(LINES, symbols=SYMBOLS, cells=CELLS, read=READ)
    assert r["end"] == "DONE", r["end"]
    with gzip.open(OUT, "wt") as f:
        json.dump({"source": "Luminary099 INTERPRETER.agc on agc's CPU (tools/flight_oracle.py)",
                   "lines": LINES, "result": r}, f)
    print(f"{OUT}: {r['mct']} MCT ({r['ctr']} of them counter cycles)")


if __name__ == "__main__":
    main(sys.argv)
