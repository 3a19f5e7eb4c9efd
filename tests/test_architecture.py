"""The dependency rules of docs/architecture.md, enforced by import-linter (contracts in
pyproject.toml [tool.importlinter]): the core is layered, never imports an application, and the
applications are independent of each other."""

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from symrep.apps import APPLICATIONS, MODULES
from symrep.models import available_models

ROOT = Path(__file__).resolve().parents[1]
LINT = Path(sys.executable).with_name("lint-imports")


def lint(tree):
    """Run ``lint-imports`` on the package under ``tree`` with the project's contracts."""
    return subprocess.run([str(LINT), "--config", str(tree / "pyproject.toml"), "--no-cache"],
                          cwd=tree, capture_output=True, text=True, env={"PYTHONPATH": str(tree), "PATH": ""})


def test_the_import_contracts_hold():
    result = lint(ROOT)
    assert result.returncode == 0, result.stdout + result.stderr
    assert "3 kept, 0 broken" in result.stdout


@pytest.mark.parametrize("module, line, contract", [
    ("symrep/control/repetitive.py", "import symrep.proofs.exact", "core layers"),
    ("symrep/runtime/native.py", "import symrep.apps.hinf_pid", "never imports an application"),
    ("symrep/apps/hinf_pid/loop.py", "import symrep.apps.fuzzy_repetitive.design", "independent"),
])
def test_a_wrong_import_breaks_a_contract(tmp_path, module, line, contract):
    # A copy of the package with one upward import added: lint-imports must fail on it.
    shutil.copytree(ROOT / "symrep", tmp_path / "symrep", ignore=shutil.ignore_patterns("__pycache__"))
    shutil.copy(ROOT / "pyproject.toml", tmp_path / "pyproject.toml")
    target = tmp_path / module
    target.write_text(target.read_text() + f"\n{line}  # noqa\n")
    result = lint(tmp_path)
    assert result.returncode != 0
    broken = [text for text in result.stdout.splitlines() if text.endswith("BROKEN")]
    assert any(contract in text for text in broken), result.stdout


def test_every_application_registers_once_with_its_models():
    assert [app.name for app in APPLICATIONS] == list(MODULES)
    shipped = set(available_models())
    for app in APPLICATIONS:
        assert app.citation and (ROOT / app.docs).is_file()
        assert set(app.models) <= shipped
        files = {p.stem for p in (ROOT / "symrep" / "apps" / app.name / "models").glob("*.toml")}
        assert files == set(app.models), app.name
        assert set(app.checked_models) | set(app.emitted_models) <= shipped
