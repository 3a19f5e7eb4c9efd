"""C users: `make install PREFIX=...`, pkg-config's symrep.pc, symrep_status_string and the `-lm` link.

pkg-config is a system dependency of this test (Debian package ``pkg-config`` or ``pkgconf``).
"""

import os
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from symrep.runtime.native import GENERATED, NativeFunction, build_lock
from symrep.codegen.status import STATUSES

pytestmark = pytest.mark.slow   # minutes: scheduled first (tests/conftest.py)

PROGRAM = Path(__file__).with_name("c") / "installed_library_user.c"


@pytest.fixture(scope="module")
def prefix(tmp_path_factory):
    root = tmp_path_factory.mktemp("prefix")
    with build_lock(GENERATED):   # `install` builds generated/build, as other test files do
        subprocess.run(["make", "-s", "-C", str(GENERATED), "install", f"PREFIX={root}"], check=True,
                       capture_output=True)
    return root


def pkg_config(prefix, *args):
    env = {**os.environ, "PKG_CONFIG_PATH": str(prefix / "lib" / "pkgconfig")}
    result = subprocess.run(["pkg-config", *args, "symrep"], check=True, capture_output=True, text=True, env=env)
    return result.stdout.split()


def test_install_puts_headers_libraries_and_the_pc_file_under_prefix(prefix):
    headers = sorted(p.name for p in (GENERATED / "c").glob("*.h"))
    assert sorted(p.name for p in (prefix / "include" / "symrep").iterdir()) == headers
    assert {p.name for p in (prefix / "lib").iterdir()} == {"libsymrep.a", "libsymrep.so", "pkgconfig"}
    assert (prefix / "lib" / "pkgconfig" / "symrep.pc").is_file()


def test_pkg_config_gives_the_installed_include_dir_and_the_link_line_with_lm(prefix):
    assert shutil.which("pkg-config"), "pkg-config is a system dependency (apt-get install pkg-config)"
    cflags = pkg_config(prefix, "--cflags")
    libs = pkg_config(prefix, "--libs")
    assert [Path(f[2:]).resolve() for f in cflags] == [(prefix / "include" / "symrep").resolve()]
    assert [f for f in libs if not f.startswith("-L")] == ["-lsymrep", "-lm"]
    assert [Path(f[2:]).resolve() for f in libs if f.startswith("-L")] == [(prefix / "lib").resolve()]


@pytest.mark.parametrize("cc", ["gcc", "clang"])
def test_a_c_program_builds_from_pkg_config_alone_and_runs(prefix, tmp_path, cc):
    binary = tmp_path / "user"
    subprocess.run([cc, "-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic", *pkg_config(prefix, "--cflags"),
                    str(PROGRAM), "-o", str(binary), *pkg_config(prefix, "--libs")], check=True)
    env = {**os.environ, "LD_LIBRARY_PATH": str(prefix / "lib")}
    lines = subprocess.run([str(binary)], check=True, capture_output=True, text=True, env=env).stdout.splitlines()
    (M_ref,), status = NativeFunction("scara_mass_matrix")(np.array([0.3, -0.4]))
    assert status == "SYMREP_OK"
    np.testing.assert_array_equal([float(x) for x in lines[0].split()], M_ref.ravel())
    by_value = {s.value: f"{s.name}: {s.meaning}" for s in STATUSES}
    assert lines[1:] == [by_value.get(code, "unknown symrep status") for code in range(8)]
    assert 7 not in by_value
