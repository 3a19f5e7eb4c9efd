"""``--precision single`` (float code) and ``--functions`` (emit only what is used)."""

import re
import shutil
import subprocess
import sys

import numpy as np
import pytest
import sympy as sp

from symrep.apps.fuzzy_repetitive.units import build_unit as fuzzy_repetitive_unit
from symrep.apps.hinf_pid.units import build_unit as hinf_pid_unit
from symrep.codegen import precision
from symrep.codegen.emit import render_tree
from symrep.codegen.files import write_tree
from symrep.codegen.function_spec import FunctionSpec, Port
from symrep.errors import SymrepError
from symrep.kinds import emission_units
from symrep.runtime import precision_error
from symrep.runtime.native import GENERATED, build_library

STRICT = ["-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic", "-Wdouble-promotion",
          "-Wconversion", "-Wshadow"]


@pytest.fixture(scope="module")
def single_tree(tmp_path_factory):
    """scara, pendulum, hinf_pid and fuzzy_repetitive emitted in single precision."""
    out = tmp_path_factory.mktemp("single")
    write_tree(render_tree(emission_units("scara", "single") + emission_units("pendulum", "single")
                           + [hinf_pid_unit("single"), fuzzy_repetitive_unit("scara", "single")]), out)
    return out


def _symrep(*args):
    return subprocess.run([sys.executable, "-m", "symrep.cli.main", *args], capture_output=True, text=True)


def test_spec_rejects_an_unknown_precision():
    x = sp.Matrix([sp.Symbol("x", real=True)])
    with pytest.raises(ValueError, match="precision must be one of"):
        FunctionSpec("f", "m", "doc", (Port("x", x, "1", "x"),), (Port("y", x, "1", "y"),),
                     precision="half")


def test_single_code_is_float_throughout(single_tree):
    source = re.sub(r"/\*.*?\*/", "", (single_tree / "c" / "scara.c").read_text(), flags=re.S)
    assert not re.search(r"\bdouble\b", source)
    assert "cosf(" in source and not re.search(r"\bcos\(", source)
    literals = re.findall(r"(?<![\w.])\d+\.\d+(?:e[-+]?\d+)?F?\b", source)
    assert literals and all(lit.endswith("F") for lit in literals), literals[:5]
    assert "int scara_dynamics(const float *q, const float *v, float *M, float *C, float *g);" \
        in (single_tree / "c" / "scara.h").read_text()
    for name in ("hinf_pid_controller", "pendulum_controller"):
        controller = (single_tree / "c" / f"{name}.c").read_text()
        assert not re.search(r"\bdouble\b", controller) and "symrep_all_finite_float(" in controller, name
    assert "int pendulum_controller_step(pendulum_controller_state *state, const float *x, const float *xd, " \
        "float *u, float *z);" in (single_tree / "c" / "pendulum_controller.h").read_text()
    # fuzzy repetitive: float except the accumulators (period rings, G_f history: ACCUMULATOR)
    header = (single_tree / "c" / "fuzzy_repetitive_controller.h").read_text()
    assert "int fuzzy_repetitive_step(fuzzy_repetitive_state *s, float e, float *ur);" in header
    doubles = re.findall(r"^\s+double (\w+)\[", re.sub(r"/\*.*?\*/", "", header, flags=re.S), re.M)
    assert doubles == ["ur_ring", "f_ring", "f_past"], doubles
    source = (single_tree / "c" / "fuzzy_repetitive_controller.c").read_text()
    assert "powf(" in source and "{ 1.0F, 0.71788168F }, 2," in source   # G_f (27) den, float literals
    assert not (single_tree / "c" / "fuzzy_repetitive_simulation.c").exists()   # the host's loop: double only


@pytest.mark.parametrize("compiler", ["gcc", "clang"])
def test_single_code_builds_with_promotion_and_conversion_warnings(single_tree, compiler, tmp_path):
    for source in sorted((single_tree / "c").glob("*.c")):
        result = subprocess.run([compiler, *STRICT, "-O2", f"-I{single_tree / 'c'}", "-c", str(source),
                                 "-o", str(tmp_path / (source.stem + ".o"))], capture_output=True, text=True)
        assert result.returncode == 0, result.stderr


def test_manifest_records_each_function_precision(single_tree):
    import json
    document = json.loads((single_tree / "manifest.json").read_text())
    assert {f["precision"] for f in document["functions"]} == {"single"}
    for unit in ("hinf_pid", "pendulum", "fuzzy_repetitive"):
        assert document["units"][unit]["controller"]["precision"] == "single", unit
    assert "simulation" not in document["units"]["fuzzy_repetitive"]
    committed = json.loads((GENERATED / "manifest.json").read_text())
    assert {f["precision"] for f in committed["functions"]} == {"double"}


def test_single_is_refused_for_double_only_units(tmp_path):
    with pytest.raises(SymrepError, match="model kind platform_mechanism is emitted in double only"):
        emission_units("stewart_6ups", "single")
    result = _symrep("emit", "stewart_6ups", "--precision", "single", "--out", str(tmp_path / "out"))
    assert result.returncode == 2 and "model kind platform_mechanism is emitted in double only" in result.stderr
    assert not (tmp_path / "out").exists()


def test_functions_selection_keeps_only_the_named_functions(tmp_path):
    (unit,) = emission_units("scara", functions=["dynamics", "scara_gravity"])
    assert [f.name for f in unit.functions] == ["scara_gravity", "scara_dynamics"]
    with pytest.raises(SymrepError, match="'jacobian' is not a function of scara; valid: coriolis_matrix"):
        emission_units("scara", functions=["jacobian"])
    with pytest.raises(SymrepError, match="model kind nonlinear_class has no function selection"):
        emission_units("pendulum", functions=["plant_f"])
    result = _symrep("emit", "scara", "--unit", "hinf_pid", "--functions", "dynamics",
                     "--out", str(tmp_path))
    assert result.returncode == 2 and "exactly one MODEL" in result.stderr
    assert not any(tmp_path.iterdir())


def test_motion_simulator_selection_keeps_the_solver_dependencies():
    units = emission_units("motion_simulator", functions=["inverse_kinematics", "forward_dynamics"])
    names = {f.name for u in units for f in u.functions}
    assert names == {"motion_simulator_inverse_kinematics", "motion_simulator_loop_closure",
                     "motion_simulator_forward_dynamics_at_pose"}
    kinematics = units[0]
    solve = kinematics.extra_files["c/motion_simulator_solve.c"]
    assert "int motion_simulator_forward_dynamics(" in solve
    assert [f["name"] for f in kinematics.extra_manifest["solvers"]["functions"]] == \
        ["motion_simulator_forward_kinematics", "motion_simulator_forward_dynamics"]
    (only_fk,) = emission_units("motion_simulator", functions=["forward_kinematics"])
    assert "motion_simulator_forward_dynamics" not in only_fk.extra_files["c/motion_simulator_solve.h"]


def test_single_precision_error_is_measured_and_recorded(single_tree, tmp_path):
    """Float (on the emulated M4F) vs double (host) over the documented ranges: within a bound
    from float's unit roundoff, and equal to the figures the manifest quotes."""
    assert shutil.which("qemu-system-arm"), "qemu-system-arm missing: apt-get install qemu-system-arm"
    build_library(GENERATED)
    build_library(single_tree)
    measured = precision_error.measure(GENERATED, single_tree, tmp_path)
    assert set(measured) >= {"scara_dynamics", "hinf_pid_torque", "hinf_pid_step", "hinf_pid_step_long",
                             "fuzzy_repetitive_step", "pendulum_controller_step", "pendulum_plant_forward"}
    unit_roundoff = float(np.finfo(np.float32).eps) / 2
    for name, entry in measured.items():
        assert entry["status_mismatches"] == 0, name
        # 1000 u: float rounding of inputs and constants, amplified by the function's conditioning.
        # The 10 s trajectory's torque passes through zero, so there the error is relative to its range.
        figure = "error_relative_to_range" if name.endswith("_long") else "max_relative_error"
        assert entry[figure] < 1000 * unit_roundoff, (name, entry)
    recorded = precision.recorded()
    for name, entry in measured.items():
        assert name in recorded, f"{name}: run bench/bench_cortex_m4.py --write-precision"
        assert recorded[name]["max_relative_error"] == pytest.approx(entry["max_relative_error"], rel=1e-2)
