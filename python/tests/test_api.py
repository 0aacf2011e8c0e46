"""The package's names: each in the type stubs, with the stubs' members, and in docs/python.md."""
import ast
import inspect
import pathlib

import granmovie as gm
from conftest import SOURCE

STUBS = pathlib.Path(gm.__file__).with_name("__init__.pyi")


def stub_names():
    """Top-level names of the stubs, and each class's members."""
    tree = ast.parse(STUBS.read_text())
    names, members = set(), {}
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            names.add(node.name)
        elif isinstance(node, ast.AnnAssign):
            names.add(node.target.id)
        if isinstance(node, ast.ClassDef):
            members[node.name] = {n.name for n in node.body if isinstance(n, ast.FunctionDef)} | {
                n.target.id for n in node.body if isinstance(n, ast.AnnAssign)}
    return names, members


def public_members(cls):
    return {name for name in dir(cls) if not name.startswith("__") and name not in dir(object)
            and not (name.startswith("_") and name != "_repr_png_")} - set(dir(BaseException))


def test_stubs_are_installed_with_the_package():
    assert STUBS.is_file() and STUBS.with_name("py.typed").is_file()


def test_every_name_has_a_stub():
    names, members = stub_names()
    assert set(gm.__all__) <= names
    for name in gm.__all__:
        obj = getattr(gm, name)
        if inspect.isclass(obj) and not issubclass(obj, BaseException) and name != "Image":
            missing = public_members(obj) - members[name]
            assert not missing, f"{name}: no stub for {sorted(missing)}"
    assert {"time", "suggested_tc"} <= members["CollapseError"]


def test_every_name_is_documented():
    doc = (SOURCE / "docs/python.md").read_text()
    _, members = stub_names()
    for name in gm.__all__:
        assert f"`{name}" in doc or f"gm.{name}" in doc, f"docs/python.md does not document {name}"
        for member in members.get(name, ()):
            if not member.startswith("_") or member == "_repr_png_":
                assert f".{member}" in doc or f"`{member}" in doc or f"{member}=" in doc, \
                    f"docs/python.md does not document {name}.{member}"
