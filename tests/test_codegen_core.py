"""The codegen core on small hand-made specs: CasADi translation, C lowering, status codes."""

import json

import casadi as ca
import numpy as np
import pytest
import sympy as sp

from symrep.codegen.casadi_backend import SympyToCasadi, casadi_function
from symrep.codegen.c_backend import lower
from symrep.codegen.emit import render_tree
from symrep.codegen.files import read_tree, write_atomically, write_tree
from symrep.codegen.function_spec import DomainCondition, FunctionSpec, Port
from symrep.runtime.native import NativeFunction
from symrep.codegen.op_count import op_count
from symrep.codegen.unit import EmitUnit

x, y = sp.symbols("x y", real=True)


def toy_unit():
    X = sp.Matrix([x, y])
    return EmitUnit(
        name="toy", model="toy", origin="tests/test_codegen_core.py", description="test functions",
        functions=[
            FunctionSpec("toy_sqrt", "toy", "sqrt of x with a domain guard", (Port("xy", X, "1", "x, y"),),
                         (Port("r", sp.Matrix([sp.sqrt(x) + y]), "1", "sqrt(x) + y"),),
                         (DomainCondition(x, "SYMREP_ERR_DOMAIN", "x >= 0"),)),
            FunctionSpec("toy_inverse", "toy", "1/x with a singularity guard", (Port("xy", X, "1", "x, y"),),
                         (Port("r", sp.Matrix([[1 / x, y], [sp.exp(y), sp.Piecewise((x, x > y), (y, True))]]),
                               "1", "2x2 matrix"),),
                         (DomainCondition(x**2, "SYMREP_ERR_SINGULAR", "x != 0", strict=True),)),
        ],
        parameters={"none": 0.0},
    )


@pytest.fixture(scope="module")
def toy_library(tmp_path_factory):
    out = tmp_path_factory.mktemp("toy-gen")
    write_tree(render_tree([toy_unit()]), out)
    return out


def test_c_returns_status_and_leaves_outputs_untouched(toy_library):
    sqrt_fn = NativeFunction("toy_sqrt", toy_library)
    (r,), status = sqrt_fn([4.0, 1.0])
    assert status == "SYMREP_OK" and r[0] == 3.0
    for bad, expected in (([-1.0, 0.0], "SYMREP_ERR_DOMAIN"), ([np.nan, 0.0], "SYMREP_ERR_NONFINITE_INPUT"),
                          ([1.0, np.inf], "SYMREP_ERR_NONFINITE_INPUT")):
        (r,), status = sqrt_fn(bad)
        assert status == expected and np.isnan(r).all()   # NaN prefill: nothing written
    inverse = NativeFunction("toy_inverse", toy_library)
    assert inverse([0.0, 1.0])[1] == "SYMREP_ERR_SINGULAR"
    assert inverse([1.0, 800.0])[1] == "SYMREP_ERR_NONFINITE_OUTPUT"   # exp(800) overflows
    (r,), status = inverse([2.0, 3.0])
    assert status == "SYMREP_OK"
    np.testing.assert_array_equal(r, [[0.5, 3.0], [np.exp(3.0), 3.0]])   # row-major layout


def test_casadi_translation_matches_sympy_on_every_supported_node():
    expr = (sp.sin(x) * sp.cos(y) + sp.tan(x / 3) + sp.atan2(y, x) + sp.sqrt(x**2 + 1) + x**-2
            + sp.Abs(y) * sp.sign(x) + sp.exp(-x) + sp.log(1 + y**2) + sp.Max(x, y) + sp.Min(x, 2)
            + sp.asin(x / 10) + sp.acos(y / 10) + sp.atan(x) + sp.tanh(y) + x**sp.Rational(3, 2)
            + sp.Piecewise((x, sp.And(x > 0, y < 1)), (2 * y, sp.Or(x < -1, sp.Not(y > 0))), (0, True)))
    sx_x, sx_y = ca.SX.sym("x"), ca.SX.sym("y")
    f = ca.Function("f", [sx_x, sx_y], [SympyToCasadi({x: sx_x, y: sx_y})(expr)])
    numeric = sp.lambdify([x, y], expr)
    for xv, yv in ((0.7, 0.3), (1.9, -2.5), (0.1, 5.0), (3.0, 0.9)):
        assert abs(float(f(xv, yv)) - numeric(xv, yv)) <= 1e-12 * abs(numeric(xv, yv))


def test_casadi_function_has_named_ports_and_shapes():
    f = casadi_function(toy_unit().functions[1])
    assert f.name_in() == ["xy"] and f.name_out() == ["r"]
    assert f.size_out(0) == (2, 2)
    np.testing.assert_allclose(np.array(f([2.0, 3.0])), [[0.5, 3.0], [np.exp(3.0), 3.0]], rtol=1e-15)


def test_cse_is_joint_over_outputs_and_op_count_is_what_is_printed():
    spec = FunctionSpec("shared", "t", "d", (Port("xy", sp.Matrix([x, y]), "1", "x"),),
                        (Port("a", sp.Matrix([sp.sin(x) * y]), "1", "a"),
                         Port("b", sp.Matrix([sp.sin(x) * y + 1]), "1", "b")))
    lowered = lower(spec)
    assert sum("sin" in code for _, code in lowered.temporaries) == 1
    assert not any("sin" in code for code in lowered.results)
    assert op_count(sp.sin(x) * y + 1) == 3 and op_count(x**3) == 2 and op_count(1 / x**2) == 2
    assert lowered.op_count == 3   # sin, *, +
    assert "pow(" not in "".join(code for _, code in lowered.temporaries)


def test_spec_validation_names_the_problem():
    with pytest.raises(ValueError, match="unbound symbols"):
        FunctionSpec("f", "m", "d", (Port("xy", sp.Matrix([x]), "1", "x"),),
                     (Port("r", sp.Matrix([x + y]), "1", "r"),))
    with pytest.raises(ValueError, match="reserved"):
        Port("t0", sp.Matrix([x]), "1", "x")
    with pytest.raises(ValueError, match="status"):
        DomainCondition(x, "SYMREP_ERR_NOPE", "x")


def _with_manifest(files):
    listed = sorted([*files, "manifest.json"])
    return {**files, "manifest.json": json.dumps({"generator": {"symrep": "test"}, "files": listed})}


def test_write_tree_is_atomic_and_removes_stale_owned_files(tmp_path):
    write_tree(_with_manifest({"c/a.c": "int a;\n", "casadi/f.casadi": b"x"}), tmp_path)
    (tmp_path / "build").mkdir()
    (tmp_path / "build" / "keep.o").write_bytes(b"o")
    removed = write_tree(_with_manifest({"c/b.c": "int b;\n"}), tmp_path)
    assert removed == ["c/a.c", "casadi/f.casadi"]
    assert set(read_tree(tmp_path)) == {"c/b.c", "manifest.json"}
    assert (tmp_path / "build" / "keep.o").exists()


def test_failed_write_leaves_the_previous_file_intact(tmp_path):
    target = tmp_path / "f.txt"
    write_atomically(target, "old")
    with pytest.raises(TypeError):
        write_atomically(target, 12345)   # not bytes: fails before the rename
    assert target.read_text() == "old"
    assert [p.name for p in tmp_path.iterdir()] == ["f.txt"]   # no temporary left behind


def test_constants_print_as_strict_c99_literals(tmp_path):
    spec = FunctionSpec("toy_pi", "toy", "pi and e", (Port("xy", sp.Matrix([x, y]), "1", "x"),),
                        (Port("r", sp.Matrix([sp.pi * x + sp.E * y + sp.pi / 2 + sp.sqrt(2) + sp.log(2)]),
                              "1", "pi x + e y + pi/2 + sqrt 2 + ln 2"),))
    lowered = lower(spec)
    assert "M_" not in "".join(code for _, code in lowered.temporaries) + lowered.results[0]
    unit = EmitUnit("toypi", "toy", "test", "pi", [spec], {})
    write_tree(render_tree([unit]), tmp_path)
    (r,), status = NativeFunction("toy_pi", tmp_path)([2.0, 3.0])
    expected = np.pi * 2 + np.e * 3 + np.pi / 2 + np.sqrt(2) + np.log(2)
    assert status == "SYMREP_OK" and abs(r[0] - expected) <= 1e-15 * expected


def test_dag_cse_mode_computes_the_same_function(tmp_path):
    shared = sp.sin(x) * y + sp.cos(x * y)
    outputs = sp.Matrix([shared**2 + shared, -shared * x, shared / (1 + y**2)])
    specs = [FunctionSpec(f"toy_{mode}", "toy", mode, (Port("xy", sp.Matrix([x, y]), "1", "x"),),
                          (Port("r", outputs, "1", "three outputs"),), cse=mode) for mode in ("full", "dag")]
    write_tree(render_tree([EmitUnit("toydag", "toy", "test", "cse modes", specs, {})]), tmp_path)
    full, dag = (NativeFunction(s.name, tmp_path)([0.3, -1.7])[0][0] for s in specs)
    np.testing.assert_allclose(dag, full, rtol=1e-15)
    assert sum("sin" in code for _, code in lower(specs[1]).temporaries) == 1
    with pytest.raises(ValueError, match="cse must be"):
        FunctionSpec("bad", "toy", "d", (Port("xy", sp.Matrix([x]), "1", "x"),),
                     (Port("r", sp.Matrix([x]), "1", "r"),), cse="fast")
