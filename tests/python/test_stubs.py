"""The type stubs cover the extension module, and every public name has a docstring."""
import ast
import inspect
from pathlib import Path

import hexaglide as hg
from hexaglide import _hexaglide

STUBS = Path(__file__).resolve().parents[2] / "python" / "hexaglide" / "_hexaglide.pyi"


def stub_names():
    tree = ast.parse(STUBS.read_text(encoding="utf-8"))
    names = {}
    for node in tree.body:
        if isinstance(node, ast.ClassDef):
            names[node.name] = {n.name if isinstance(n, ast.FunctionDef) else n.target.id
                                for n in node.body if isinstance(n, (ast.FunctionDef, ast.AnnAssign))}
        elif isinstance(node, ast.FunctionDef):
            names[node.name] = set()
        elif isinstance(node, ast.AnnAssign):
            names[node.target.id] = set()
    return names


def test_every_name_of_the_extension_is_in_the_stubs():
    stubs = stub_names()
    for name, value in vars(_hexaglide).items():
        if name.startswith("__"):
            continue
        assert name in stubs, f"{name} has no stub"
        if inspect.isclass(value) and not issubclass(value, BaseException):
            members = {m for m in vars(value) if not m.startswith("_")}
            missing = members - stubs[name]
            assert not missing, f"{name}: no stub for {sorted(missing)}"


def test_every_public_name_exists_and_says_what_it_is():
    for name in hg.__all__:
        value = getattr(hg, name)
        if callable(value):
            assert (value.__doc__ or "").strip(), f"{name} has no docstring"
