"""The package as a user meets it: typed, documented, its examples run."""

from __future__ import annotations

import ast
import doctest
from pathlib import Path

import ridx
from ridx import _ridx

PACKAGE = Path(ridx.__file__).parent


def test_the_stubs_name_everything_the_extension_exports():
    stub = ast.parse((PACKAGE / "_ridx.pyi").read_text())
    declared = {n.name for n in stub.body if isinstance(n, (ast.FunctionDef, ast.ClassDef))}
    declared |= {t.id for n in stub.body if isinstance(n, ast.AnnAssign) for t in [n.target] if isinstance(t, ast.Name)}
    exported = {name for name in dir(_ridx) if not name.startswith("__")}
    assert exported <= declared, exported - declared
    assert (PACKAGE / "py.typed").is_file()


def test_every_public_function_has_a_docstring():
    for name in ridx.__all__:
        value = getattr(ridx, name)
        if callable(value):
            assert (value.__doc__ or "").strip(), name


def test_the_docstring_examples_run():
    failures, tried = doctest.testmod(ridx, optionflags=doctest.ELLIPSIS)
    assert tried >= 4 and failures == 0


def test_the_exceptions_are_one_hierarchy():
    for error in (ridx.DecodeError, ridx.EncodeError, ridx.CaptureError, ridx.EvaluationError):
        assert issubclass(error, ridx.Error) and issubclass(error, ValueError)
    assert ridx.DecodeError.__module__ == "ridx"
