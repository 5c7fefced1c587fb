"""The import arrows of docs/architecture.md: lower layers never import higher ones."""

import ast
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1] / "agc"

# module (dotted, relative to agc) -> the agc modules it may import
ALLOWED = {
    "word": set(),
    "layout": set(),
    "isa": {"word"},
    "jit": set(),
    "errors": set(),
    "cpu": {"word", "isa", "layout", "jit", "cpu"},
    "rope": {"word", "layout", "errors"},
    "binsource": {"word", "layout", "errors", "rope"},
    "snapshot": {"word", "layout", "errors", "rope", "cpu"},
    "demo": {"word", "isa", "layout"},
    # pad loads convert through the assembler's typed symbols and write through the machine's API
    "padload": {"asm", "errors", "word", "layout"},
    # the truth model knows nothing of the AGC
    "plant": {"plant"},
    # devices see the machine only through its channels and counters
    "devices": {"word", "layout", "devices"},
    # the assembler sits beside the files layer: it makes ropes, it never runs them
    "asm": {"word", "isa", "layout", "errors", "rope", "asm"},
    # the native interpreter works on a machine it is handed (duck-typed): no cpu import
    "interp": {"word", "isa", "layout", "jit", "interp"},
    # the native operating layer drives the interpreter (CHANG2, alarms from ops)
    "sched": {"word", "layout", "interp", "sched", "errors"},
    # float references of the ops and programs: numpy only
    "reference": {"reference", "word"},
    # the world ties the machine's devices to the plant on one clock (agc/world.py)
    "world": {"layout", "devices", "plant"},
    # scenarios build an LGC, a world and its devices, and write what they did
    "scenario": {"layout", "devices", "plant", "world", "errors", "system", "scenario"},
    "system": {"word", "isa", "layout", "jit", "cpu", "rope", "snapshot", "errors", "demo",
               "binsource", "asm", "sched", "interp", "padload"},
}


def _agc_imports(path: Path, modname: str) -> set[str]:
    tree = ast.parse(path.read_text())
    pkg = modname.split(".")
    if path.name == "__init__.py":
        pkg = pkg + ["__init__"]  # "from . import x" in a package means the package itself
    found = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            if node.level:
                base = pkg[: len(pkg) - node.level]
                target = base + (node.module.split(".") if node.module else [])
                if not target and node.names:  # "from . import layout"
                    target = [node.names[0].name]
                elif target == base and node.names:
                    target = base + [node.names[0].name]
            elif node.module and node.module.startswith("agc"):
                target = node.module.split(".")[1:]
            else:
                continue
            if target:
                found.add(target[0])
        elif isinstance(node, ast.Import):
            for a in node.names:
                if a.name.startswith("agc."):
                    found.add(a.name.split(".")[1])
    return found


def test_import_arrows():
    bad = []
    for path in sorted(ROOT.rglob("*.py")):
        rel = path.relative_to(ROOT).with_suffix("")
        parts = list(rel.parts)
        if parts[-1] == "__init__":
            parts = parts[:-1]
        if not parts:
            continue
        top = parts[0]
        if top not in ALLOWED:
            continue  # tools on top (cli, __main__) may import anything
        for imp in _agc_imports(path, ".".join(parts)):
            if imp != top and imp not in ALLOWED[top]:
                bad.append(f"agc/{rel}.py imports agc.{imp}")
    assert not bad, "layering violations:\n" + "\n".join(bad)


def test_only_jit_imports_numba():
    for path in ROOT.rglob("*.py"):
        if path.name == "jit.py":
            continue
        tree = ast.parse(path.read_text())
        for node in ast.walk(tree):
            names = []
            if isinstance(node, ast.Import):
                names = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom) and node.module:
                names = [node.module]
            assert not any(n.split(".")[0] == "numba" for n in names), f"{path} imports numba"
