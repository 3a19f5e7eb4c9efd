"""A non-editable install works: build a wheel, install it into a fresh venv, and from another
working directory emit a model and build the C with the generated Makefile."""

import os
import shutil
import site
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

pytestmark = pytest.mark.slow   # minutes: scheduled first (tests/conftest.py)

ROOT = Path(__file__).resolve().parents[1]


def test_wheel_install_emits_and_builds_from_another_directory(tmp_path):
    # Build from a copy of the sources so that the build leaves nothing in the checkout.
    source = tmp_path / "src"
    for name in ("symrep", "templates"):
        shutil.copytree(ROOT / name, source / name, ignore=shutil.ignore_patterns("__pycache__"))
    for name in ("pyproject.toml", "setup.py", "MANIFEST.in", "README.md"):
        shutil.copy(ROOT / name, source / name)
    wheels = tmp_path / "wheels"
    subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "-q", "-w", str(wheels), str(source)],
                   check=True, capture_output=True, text=True)
    (wheel,) = wheels.glob("symrep-*.whl")
    names = zipfile.ZipFile(wheel).namelist()
    assert "symrep/templates/c/unit.c.jinja" in names and "symrep/templates/make/Makefile.jinja" in names
    assert "symrep/apps/fuzzy_repetitive/models/scara.toml" in names

    # A venv whose dependencies come from the environment running the tests (itself a venv, so
    # --system-site-packages alone would not see them): a .pth file adds its site-packages. Its
    # editable symrep is not picked up (.pth files inside an added folder are not processed).
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--system-site-packages", str(venv)], check=True)
    python = venv / "bin" / "python"
    purelib = subprocess.run([str(python), "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
                             check=True, capture_output=True, text=True).stdout.strip()
    # Every folder this interpreter imports from (site-packages, and the cmeel prefix that pin's
    # own .pth adds, which a plain site-packages line would not bring), except any holding a
    # `symrep` package: the wheel's symrep must be the one imported.
    folders = [p for p in dict.fromkeys(site.getsitepackages() + sys.path)
               if p and Path(p).is_dir() and not Path(p, "symrep").is_dir()]
    Path(purelib, "test_env.pth").write_text("\n".join(folders) + "\n")
    subprocess.run([str(python), "-m", "pip", "install", "--no-deps", "-q", str(wheel)], check=True)

    work = tmp_path / "elsewhere"
    work.mkdir()
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    where = subprocess.run([str(python), "-c", "import symrep, symrep.codegen.templates as t; "
                            "print(symrep.__file__); print(t.TEMPLATE_DIR)"],
                           cwd=work, env=env, check=True, capture_output=True, text=True).stdout.split()
    assert all(Path(p).is_relative_to(venv) for p in where), where
    emit = subprocess.run([str(venv / "bin" / "symrep"), "emit", "scara", "--out", "D"], cwd=work, env=env,
                          capture_output=True, text=True)
    assert emit.returncode == 0, emit.stderr
    build = subprocess.run(["make", "-s", "-C", "D"], cwd=work, capture_output=True, text=True)
    assert build.returncode == 0, build.stdout + build.stderr
    assert (work / "D" / "build" / "libsymrep.a").is_file()
    assert "scara_mass_matrix" in (work / "D" / "c" / "scara.h").read_text()
