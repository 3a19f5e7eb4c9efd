"""Model files are untrusted input: expressions cannot run code, every table refuses unknown keys
with a suggestion, one load reports all its problems, magnitudes are bounded, names that become C
identifiers are checked, degenerate plants are refused, and reading never raises anything but
ModelError (issue 9, items 1-4, 6-7, model side)."""

import copy
import math
import os
import sys
import tomllib
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
import sympy as sp

from symrep.errors import ModelError
from symrep.models import fields, load_model
from symrep.models.expression_field import MAX_EXPONENT, parse_expression
from symrep.models.loading import available_models, parse_document, resolve_model_path

PACKAGE = Path(__file__).resolve().parents[1] / "symrep"
SHIPPED = available_models()
# The per-leaf sweeps below load the file once per (leaf, value): the Panda (7 joints imported from
# URDF) has exactly the UR5's tables and keys, and would add ~1 min of CI for no new field.
PER_LEAF = [name for name in SHIPPED if name != "panda"]
X1, X2 = sp.Symbol("x1", real=True), sp.Symbol("x2", real=True)
VARIABLES = {"x1": X1, "x2": X2}


def document(name):
    return tomllib.loads(resolve_model_path(name).read_text())


def problems_of(doc, source="my_arm.toml"):
    """The ModelErrors of validating ``doc`` (empty when it loads)."""
    try:
        parse_document(doc, source)
    except ModelError as error:
        return error.errors
    return []


def leaves(node, path=()):
    """Every (path, value) of a non-table, non-array-of-tables value in a parsed document."""
    if isinstance(node, dict):
        for key, value in node.items():
            yield from leaves(value, path + (key,))
    elif isinstance(node, list) and node and all(isinstance(v, dict) for v in node):
        for i, value in enumerate(node):
            yield from leaves(value, path + (i,))
    else:
        yield path, node


def tables(node, path=()):
    """Every table of a parsed document (the top level included), with its path."""
    if isinstance(node, dict):
        yield path, node
        for key, value in node.items():
            yield from tables(value, path + (key,))
    elif isinstance(node, list):
        for i, value in enumerate(node):
            yield from tables(value, path + (i,))


def dotted(path):
    return "".join(f"[{p}]" if isinstance(p, int) else f".{p}" for p in path).lstrip(".")


def replaced(doc, path, value):
    variant = copy.deepcopy(doc)
    node = variant
    for key in path[:-1]:
        node = node[key]
    node[path[-1]] = value
    return variant


# ---- item 1: expressions --------------------------------------------------------------------

TOKENS = ["x1", "x2", "1", "0.5", "2", "32", "33", "1e9", "1e300", "9", "+", "-", "*", "/", "**",
          "(", ")", ",", " ", ".", "sin", "cos", "atan2", "sqrt", "log", "pi", "E", "__import__",
          "open", "os", "system", "eval", "lambda", ":", "[", "]", "'", '"', "__class__",
          "__globals__", "exec", "getattr", "import", "x1.real", "b'", "\\", "#", ";", "=", "\n",
          "*/", "/*", "{", "}", "@", "~", "%", "//", "<", "and", "not", "if", "else", "for", "in",
          "Symbol", "Integer", "Function", "1j", "True", "None", "...", "_", "\x00"]


WARM_UP = ("sin(x1) + cos(x1) + tan(x1) + exp(x1) + log(x2) + sqrt(x2) + Abs(x1) + sign(x1) + "
           "tanh(x1) + sinh(x1) + cosh(x1) + atan(x1) + asin(x1/9) + acos(x1/9) + atan2(x1, x2) + pi*E")


@settings(max_examples=400, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(st.lists(st.sampled_from(TOKENS), min_size=1, max_size=30).map("".join))
def test_random_python_like_text_has_no_side_effect_and_only_model_errors(tmp_path, monkeypatch, text):
    monkeypatch.chdir(tmp_path)
    parse_expression(WARM_UP, VARIABLES, "warm-up")   # SymPy's own lazy imports happen here, not below
    modules, files = set(sys.modules), set(os.listdir(tmp_path))
    try:
        expr = parse_expression(text, VARIABLES, "plant.g", "fuzz.toml")
    except ModelError as error:
        assert str(error).startswith("plant.g in fuzz.toml: ")
    else:
        assert isinstance(expr, sp.Expr) and expr.free_symbols <= {X1, X2}
    assert set(os.listdir(tmp_path)) == files
    assert set(sys.modules) == modules


@pytest.mark.parametrize("text, token", [
    ("__import__('os').system('touch pwned')", "'"),
    ("x1.__class__", "attribute access 'x1.__class__'"),
    ("x1.real", "attribute access 'x1.real'"),
    ("open(x1)", "unknown function 'open'"),
    ("getattr(x1, x1)", "unknown function 'getattr'"),
    ("Symbol(x1)", "unknown function 'Symbol'"),
    ("x1[0]", "character '['"),
    ("(x1, x2)", "Tuple '(x1, x2)'"),
    ("x1 if x2 else 1", "conditional"),
    ("lambda x1, x2 ", "not valid expression syntax"),
    ("sin(*(x1, x2))", "positional arguments only"),
    ("atan2(x1)", "atan2 takes 2 arguments"),
    ("y + 1", "unknown names ['y']"),
    ("x1 # */ int evil = 1", "character '#'"),
    ("x1 +\n1", "character '\\n'"),
    ("x1 // 2", "operator '//'"),
    ("9**9**9**9", "exponent '9**9**9' must be a rational literal"),
    ("x1**x2", "exponent 'x2' must be a rational literal"),
    ("x1**33", f"|p|, q <= {MAX_EXPONENT}"),
    ("(x1**32)**32", "polynomial degree bound"),
    ("((9**32)**32)**32", "would exceed 1024 bits"),
    ("1e300*x1", "outside 0 or 1e-9 <= |x| <= 1e9"),
    ("1/0 + x1", "real and finite"),
    ("sqrt(-1)", "real and finite"),
    ("x1*" * 300 + "1", "too large"),
    ("-" * 60 + "x1", "too deeply nested"),
    ("(" * 300 + "x1" + ")" * 300, "not valid expression syntax"),
])
def test_each_refusal_names_the_field_and_the_offending_token(text, token):
    with pytest.raises(ModelError) as caught:
        parse_expression(text, VARIABLES, "plant.f", "m.toml")
    message = str(caught.value)
    assert caught.value.field == "plant.f" and message.startswith("plant.f in m.toml: ")
    assert token in message, message
    assert "\n" not in message


@pytest.mark.parametrize("text, expected", [
    ("1.5 + 0.5*cos(x1)", sp.Rational(3, 2) + sp.cos(X1) / 2),
    ("x1**(1/2) + x2**-2 + x1**0.25", sp.sqrt(X1) + X2**-2 + X1**sp.Rational(1, 4)),
    ("atan2(x2, x1) - sign(x1)*Abs(x2)", sp.atan2(X2, X1) - sp.sign(X1) * sp.Abs(X2)),
    ("-(+x1) * E**2 / pi", -X1 * sp.E**2 / sp.pi),
    ("tanh(x1) + sinh(x2) + cosh(x1) + asin(x2/10) + acos(x1/10) + atan(x1) + tan(x2) + exp(log(x1))",
     sp.tanh(X1) + sp.sinh(X2) + sp.cosh(X1) + sp.asin(X2 / 10) + sp.acos(X1 / 10) + sp.atan(X1)
     + sp.tan(X2) + sp.exp(sp.log(X1))),
    ("0.1*x1 + 1e-3", X1 / 10 + sp.Rational(1, 1000)),
])
def test_the_grammar_builds_exact_sympy_objects(text, expected):
    assert parse_expression(text, VARIABLES, "f") - expected == 0


def _called_names(path):
    """Names of everything ``path`` calls or imports (from its syntax tree, docstrings excluded)."""
    import ast

    names = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Call):
            func = node.func
            names.add(func.id if isinstance(func, ast.Name) else getattr(func, "attr", ""))
        elif isinstance(node, ast.ImportFrom):
            names.add(node.module or "")
            names.update(alias.name for alias in node.names)
    return names


def test_no_text_evaluator_anywhere_in_the_package():
    # eval/exec/parse_expr/sympy's parser nowhere; sympify nowhere in the model layer (elsewhere it
    # only wraps SymPy objects symrep built, never a string from a file).
    anywhere = {"eval", "exec", "parse_expr", "sympy.parsing.sympy_parser", "sympy.parsing"}
    found = [(p.name, n) for p in PACKAGE.rglob("*.py") for n in _called_names(p) & anywhere]
    found += [(p.name, n) for p in (PACKAGE / "models").rglob("*.py")
              for n in _called_names(p) & {"sympify", "S"}]
    assert found == []
    assert len(list(PACKAGE.rglob("*.py"))) > 30


# ---- item 3: unknown keys, all problems of a load ------------------------------------------

def test_the_issue_example_suggests_the_close_key():
    doc = document("scara")
    doc["joints"][0]["link"]["stiction"] = 1.0
    (error,) = problems_of(doc)
    assert str(error).startswith(
        "unknown key 'stiction' in joints[0].link of my_arm.toml (did you mean 'friction'?)")
    assert error.field == "joints[0].link.stiction"


@pytest.mark.parametrize("name", SHIPPED)
def test_every_table_of_every_kind_refuses_an_unknown_key(name):
    doc = document(name)
    assert problems_of(doc) == []
    checked = 0
    for path, table in tables(doc):
        variant = copy.deepcopy(doc)
        node = variant
        for key in path:
            node = node[key]
        node["massx"] = 1.0
        errors = problems_of(variant)
        assert len(errors) == 1, [str(e) for e in errors]
        where = dotted(path) or "the top level"
        assert str(errors[0]).startswith(f"unknown key 'massx' in {where} of my_arm.toml"), str(errors[0])
        checked += 1
    assert checked == sum(1 for _ in tables(doc)) >= 5


def test_one_load_reports_every_problem_one_per_line(tmp_path):
    text = resolve_model_path("scara").read_text()
    for old, new in [("mass = 6.5225", "mass = -1.0"), ("coulomb = 1.734", "coulomb = -2.0"),
                     ('name = "scara"', 'name = "my arm"'), ("viscous = 2.288", "viscouss = 2.288")]:
        text = text.replace(old, new, 1)
    path = tmp_path / "many.toml"
    path.write_text(text)
    with pytest.raises(ModelError) as caught:
        load_model(path)
    fields_found = sorted(e.field for e in caught.value.errors)
    assert fields_found == sorted(["joints[0].link.mass", "joints[1].friction.coulomb", "model.name",
                                   "joints[0].friction.viscouss", "joints[0].friction.viscous"])
    lines = str(caught.value).splitlines()
    assert len(lines) == 5 and all(str(path) in line for line in lines)
    assert "did you mean 'viscous'?" in str(caught.value)


def test_the_report_stops_at_the_limit():
    doc = document("scara")
    doc["model"].update({f"extra{i}": i for i in range(3 * fields.LIMIT)})
    errors = problems_of(doc)
    assert len(errors) == fields.LIMIT + 1
    assert f"stopped after {fields.LIMIT}" in str(errors[-1])


# ---- items 2 and 4: names, magnitudes, degenerate models -------------------------------------

@pytest.mark.parametrize("bad", ["my arm", "3dof", "int", "x" * 41, "__x", "_Reserved", "arm-2",
                                 "a*/b", "é", "", 7])
@pytest.mark.parametrize("model_name", ["scara", "motion_simulator", "pendulum", "stewart_6ups"])
def test_model_names_must_be_c_identifiers(model_name, bad):
    errors = problems_of(replaced(document(model_name), ("model", "name"), bad))
    assert [e.field for e in errors] == ["model.name"]
    assert "must be a C identifier: [A-Za-z_][A-Za-z0-9_]*" in str(errors[0])


def test_a_com_of_1e200_is_refused_with_the_range():
    errors = problems_of(replaced(document("scara"), ("joints", 0, "link", "com"), [1e200, 0.0, 0.0]))
    assert [e.field for e in errors] == ["joints[0].link.com[0]"]
    assert "|x| <= 1000" in str(errors[0])


@pytest.mark.parametrize("name", PER_LEAF)
def test_every_numeric_field_is_bounded(name):
    doc = document(name)
    numeric = [(p, v) for p, v in leaves(doc) if isinstance(v, (int, float)) and not isinstance(v, bool)]
    numeric += [(p + (i,), x) for p, v in leaves(doc) if isinstance(v, list) and v
                and all(isinstance(x, float) for x in v) for i, x in enumerate(v)]
    assert len(numeric) >= 8
    for path, _ in numeric:
        for huge in (1e200, 10**400, -1e200, 1e-300):
            errors = problems_of(replaced(doc, path, huge))
            assert errors, (path, huge)
            assert any(e.field.startswith(dotted(path[:-1]) if isinstance(path[-1], int)
                                          else dotted(path)) for e in errors), (path, [str(e) for e in errors])


@pytest.mark.parametrize("name", PER_LEAF)
def test_any_value_of_any_type_gives_model_error_or_loads(name):
    doc = document(name)
    weird = ["", "x1 +", [], [[]], {}, {"a": 1}, True, 10**400, -0.0, math.nan, math.inf,
             "1" * 3000, [1.0] * 1000, [{"a": 1}], 2]
    tried = 0
    for path, _ in leaves(doc):
        for value in weird:
            try:
                parse_document(replaced(doc, path, value), "w.toml")
            except ModelError as error:
                assert all(str(e).strip() and "\n" not in str(e) for e in error.errors)
            tried += 1
    for path, _ in tables(doc):
        if path:
            for value in (1, "t", []):
                try:
                    parse_document(replaced(doc, path, value), "w.toml")
                except ModelError:
                    pass
                tried += 1
    assert tried > 100


PENDULUM = resolve_model_path("pendulum").read_text()


@pytest.mark.parametrize("g, reason", [
    ("0", "identically 0"),
    ("x1 - x1", "identically 0"),
    ("0*cos(x1)", "identically 0"),
    ("sin(x1)**2 + cos(x1)**2 - 1", "identically 0"),
    ("x1", "g = 0 at the region centre (x1 = 0, x2 = 0)"),
    ("sin(x1)*x2", "g = 0 at the region centre"),
])
def test_a_vanishing_g_is_refused_and_no_obligation_can_run_on_it(tmp_path, g, reason):
    from symrep.proofs import nonlinear_class

    path = tmp_path / "degenerate.toml"
    path.write_text(PENDULUM.replace('g = "1.5 + 0.5*cos(x1)"', f'g = "{g}"'))
    with pytest.raises(ModelError) as caught:
        load_model(path)
    assert caught.value.field == "plant.g" and reason in str(caught.value)
    assert "assumption 2" in str(caught.value)
    with pytest.raises(ModelError):
        nonlinear_class.obligations(str(path))


# ---- item 6, model side: reading never raises anything else ------------------------------------

@pytest.mark.parametrize("content, rule", [
    (b"\xff\xfe[model]\n", "must be UTF-8"),
    (bytes(range(256)) * 4, "must be UTF-8"),
    (b"a = " + b"9" * 5000 + b"\n", "4300 digits"),
    (b"a = " + b"[" * 5000 + b"]" * 5000 + b"\n", "deeply nested"),
    (b"a = " + b"{b = " * 3000 + b"1" + b"}" * 3000 + b"\n", "deeply nested"),
    (b"[model\n", "valid TOML"),
    (b"a = 1\x00\n", "valid TOML"),
    (b"x = 1\n" * 200_000, "at most 1000000 bytes"),
])
def test_undecodable_files_are_one_model_error_naming_the_file(tmp_path, content, rule):
    path = tmp_path / "hostile.toml"
    path.write_bytes(content)
    with pytest.raises(ModelError) as caught:
        load_model(path)
    assert rule in str(caught.value) and str(path) in str(caught.value)


@pytest.mark.parametrize("ref", ["a\x00b.toml", "x" * 5000, "/", "/proc/self/mem.toml"])
def test_odd_paths_are_model_errors(ref):
    with pytest.raises(ModelError):
        load_model(ref)


@pytest.mark.parametrize("kind", [["serial_chain"], {"a": 1}, 3, None])
def test_an_unhashable_or_missing_kind_is_a_model_error(kind):
    doc = document("scara")
    doc["model"]["kind"] = kind
    (error,) = problems_of(doc)
    assert error.field == "model.kind"
