"""The foundation steps of ``symrep demo``; each returns summary rows ``[(what, result)]``."""

import shutil
import subprocess

from symrep.application import build_committed_units, committed_units, obligations, renames
from symrep.apps import APPLICATIONS
from symrep.cli.emit import casadi_function_count
from symrep.cli.output import progress_bar
from symrep.codegen.emit import render_tree
from symrep.codegen.files import write_tree
from symrep.errors import SymrepError
from symrep.proofs.obligation import PASSING, discharge
from symrep.runtime.native import GENERATED, build_library, build_lock


def prove():
    """Discharge every obligation; fail if any does not pass."""
    pending = obligations(APPLICATIONS)
    results = []
    with progress_bar("proof obligations", len(pending)) as advance:
        for obligation in pending:
            results.append(discharge(obligation))
            advance(f"{obligation.model}/{obligation.name}")
    failing = [f"{r.model}/{r.name}: {r.status}" for r in results if r.status not in PASSING]
    if failing:
        raise SymrepError("obligations not proved: " + "; ".join(failing))
    errata = sum(r.status != "proved" for r in results)
    return [("proof obligations", f"{len(results)} passed ({errata} errata confirmed as misprints), "
             f"{sum(r.seconds for r in results):.1f} s")]


def emit():
    """Regenerate generated/ (deterministic, atomic)."""
    with progress_bar("deriving", len(committed_units(APPLICATIONS))) as advance:
        units = build_committed_units(APPLICATIONS, progress=advance)
    with progress_bar("emitting", len(units)) as advance:
        files = render_tree(units, progress=advance, renamed_from=renames(APPLICATIONS))
    write_tree(files, GENERATED)
    functions = casadi_function_count(files)
    return [("generated/", f"{len(files)} files, {functions} CasADi functions")]


def build():
    """Build the C library with the strict flags, and for Cortex-M4F when the cross compiler exists."""
    library = build_library()
    rows = [("host C library", f"{library.relative_to(GENERATED.parent)} "
             "(-std=c99 -Wall -Wextra -Werror -pedantic -O2)")]
    if shutil.which("arm-none-eabi-gcc"):
        with build_lock(GENERATED):
            result = subprocess.run(["make", "-s", "-C", str(GENERATED), "size"], capture_output=True, text=True)
        if result.returncode != 0:
            raise SymrepError(f"Cortex-M4F build failed:\n{result.stderr}")
        total = result.stdout.strip().splitlines()[-1].split()
        rows.append(("Cortex-M4F library", f"text {total[0]} B, data {total[1]} B, bss {total[2]} B"))
    else:
        rows.append(("Cortex-M4F library", "skipped: arm-none-eabi-gcc not installed "
                     "(apt-get install gcc-arm-none-eabi libnewlib-arm-none-eabi)"))
    return rows


def cross_check():
    """C = CasADi = SymPy = pinocchio for the SCARA at 1000 random states."""
    from symrep.oracles.cross_check import cross_check_serial_chain

    report = cross_check_serial_chain("scara", samples=1000)
    worst = max(max(pairs.values()) for pairs in report.values())
    return [("SCARA cross-check, 1000 states", f"worst relative error {worst:.1e} (tolerance 1e-12)")]
