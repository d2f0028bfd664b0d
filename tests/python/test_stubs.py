"""The shipped type stub python/gridnav/_core.pyi is generated (make stubs); it must list every public
name of the compiled module, so a binding added without regenerating the stub fails here."""

import ast
from pathlib import Path

import gridnav
from gridnav import _core


def test_stub_lists_every_core_name():
    stub = Path(gridnav.__file__).with_name("_core.pyi")
    assert stub.exists(), "python/gridnav/_core.pyi is missing: run `make stubs`"
    tree = ast.parse(stub.read_text())
    declared = None
    for node in tree.body:
        if isinstance(node, ast.AnnAssign) and getattr(node.target, "id", "") == "__all__":
            declared = set(ast.literal_eval(node.value))
    assert declared is not None
    public = {n for n in dir(_core) if not n.startswith("_")}
    assert public - declared == set(), f"stale stub: run `make stubs` (missing {sorted(public - declared)})"
