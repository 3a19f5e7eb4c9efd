"""The examples of docs/python_api.md and of the public API's docstrings, run as doctests."""

import doctest
import importlib
from pathlib import Path

import pytest

DOCS = Path(__file__).resolve().parents[1] / "docs" / "python_api.md"
MODULES = ["symrep.api", "symrep.runtime.compiled", "symrep.codegen.c_strings"]
FLAGS = doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE


@pytest.fixture(autouse=True)
def private_cache(tmp_path_factory, monkeypatch):
    # One cache for the whole module: the examples compile the SCARA once, not once per test.
    monkeypatch.setenv("SYMREP_CACHE", str(tmp_path_factory.getbasetemp() / "doctest-cache"))


def test_docs_python_api_examples():
    result = doctest.testfile(str(DOCS), module_relative=False, optionflags=FLAGS)
    assert result.attempted > 10 and result.failed == 0


@pytest.mark.parametrize("name", MODULES)
def test_docstring_examples(name):
    result = doctest.testmod(importlib.import_module(name), optionflags=FLAGS)
    assert result.attempted > 0 and result.failed == 0
