"""The type stubs (python/vakhum/__init__.pyi) declare exactly the module's
public names, and every public function and class has a docstring that names
what of the guide it implements: an equation, a chapter, a section or a
table (issue 12)."""
import ast
import inspect
import re
from pathlib import Path

import vakhum
import vakhum._vakhum as compiled

STUBS = Path(vakhum.__file__).with_name("__init__.pyi")
PRIVATE_TO_STUBS = {"Path", "Array"}  # aliases the stubs define for themselves


def declared():
    """Top-level names of the stubs -> the member names of each class."""
    names = {}
    for node in ast.parse(STUBS.read_text()).body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            members = {n.name for n in node.body if isinstance(n, ast.FunctionDef)}
            members |= {n.target.id for n in node.body if isinstance(n, ast.AnnAssign)}
            names[node.name] = members
        elif isinstance(node, ast.AnnAssign):
            names[node.target.id] = set()
        elif isinstance(node, ast.Assign):
            names.update({t.id: set() for t in node.targets})
    return {k: v for k, v in names.items() if k not in PRIVATE_TO_STUBS}


def public(names):
    return {n for n in names if not n.startswith("_")}


def test_stubs_name_every_public_name_and_no_other():
    stubs = declared()
    module = public(dir(compiled)) | {"__version__"}
    assert sorted(set(stubs) - module) == [], "declared in the stubs but not in the module"
    assert sorted(module - set(stubs)) == [], "in the module but not in the stubs"


def test_stubs_name_every_method_and_no_other():
    for name, members in declared().items():
        value = getattr(vakhum, name)
        if not inspect.isclass(value) or issubclass(value, BaseException):
            continue
        actual = public(n for n, _ in inspect.getmembers(value))
        assert sorted(public(members) - actual) == [], f"{name}: declared but missing"
        assert sorted(actual - members) == [], f"{name}: not in the stubs"


GUIDE_REFERENCE = re.compile(r"Eq\. ?\d|[Cc]hapter [IVX]+|§\d|Table \d")


def test_every_function_and_class_has_a_docstring_that_names_the_guide():
    for name in public(dir(compiled)):
        value = getattr(compiled, name)
        if callable(value):
            assert (value.__doc__ or "").strip(), f"{name} has no docstring"
            if not (inspect.isclass(value) and issubclass(value, BaseException)):
                assert GUIDE_REFERENCE.search(value.__doc__), f"{name}: the docstring names no equation or chapter"
        if inspect.isclass(value) and not issubclass(value, BaseException):
            for member, function in inspect.getmembers(value):
                if not member.startswith("_") and callable(function):
                    assert (function.__doc__ or "").strip(), f"{name}.{member} has no docstring"
                    assert GUIDE_REFERENCE.search(function.__doc__), f"{name}.{member}: names no equation or chapter"
