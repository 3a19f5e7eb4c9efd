"""Seo & Lee model files (kind nonlinear_class): loaded exactly, every bad field named with its range."""

import pytest
import sympy as sp

from symrep.errors import ModelError
from symrep.models import load_model
from symrep.models.expression_field import parse_expression
from symrep.models.loading import resolve_model_path

TEXT = resolve_model_path("pendulum").read_text()


def variant(tmp_path, old, new):
    assert old in TEXT, old
    path = tmp_path / "variant.toml"
    path.write_text(TEXT.replace(old, new, 1))
    return path


def test_shipped_example_loads_with_exact_expressions():
    model = load_model("pendulum")
    x1, x2 = model.state
    assert model.kind == "nonlinear_class" and model.n == 2
    assert sp.simplify(model.g - (sp.Rational(3, 2) + sp.cos(x1) / 2)) == 0
    assert sp.simplify(model.f - (2 * sp.sin(x1) + x2 / 2)) == 0
    assert model.x_d == sp.sin(sp.pi * model.t) / 2          # 0.5 became the exact 1/2
    assert model.buffer_length == 2000 and model.kbar == (5.0,)
    assert model.constants["k_l"] == 15.0 and model.constants["eps"] == 0.5


@pytest.mark.parametrize("old, new, field, rule", [
    ('g = "1.5 + 0.5*cos(x1)"', 'g = "1.5 + y"', "plant.g", "unknown names ['y']"),
    ('g = "1.5 + 0.5*cos(x1)"', 'g = "__import__(1)"', "plant.g", "unknown function '__import__'"),
    ('g = "1.5 + 0.5*cos(x1)"', 'g = "foo(x1)"', "plant.g", "unknown function 'foo'"),
    ('f = "2*sin(x1) + 0.5*x2"', 'f = "2*sin(x1) +* x2"', "plant.f", "not valid expression syntax"),
    ('f = "2*sin(x1) + 0.5*x2"', 'f = "x3"', "plant.f", "unknown names ['x3']"),
    ('x_d = "0.5*sin(pi*t)"', 'x_d = "0.5*sin(pi*x1)"', "reference.x_d", "unknown names ['x1']"),
    ('x_d = "0.5*sin(pi*t)"', 'x_d = "1/0"', "reference.x_d", "real and finite"),
    ("\nn = 2", "\nn = 1", "plant.n", "integer in [2, 6]"),
    ("kbar = [5.0]", "kbar = [5.0, 1.0]", "controller.kbar", "list of 1 finite numbers"),
    ("rate_hz = 1000.0", "rate_hz = 333.3", "controller.rate_hz", "integer number of samples"),
    ("period = 2.0 ", "period = -2.0 ", "reference.period", "> 0"),
    ("k_s = 0.5", "k_s = 0.0", "constants.k_s", "> 0"),
    ("g_u = 2.0", "g_u = 0.5", "constants.g_u", ">= constants.g_l"),
    ("k_a = 20.0", "k_a_typo = 20.0", "constants.k_a", "required but missing"),
    ("lower = [-2.0, -4.0], upper = [2.0, 4.0]", "lower = [2.0, -4.0], upper = [2.0, 4.0]",
     "plant.region.upper[0]", "must be > plant.region.lower[0]"),
    ("periods = 12", "periods = 1", "simulation.periods", "integer in [2, 1000]"),
])
def test_bad_fields_are_named_with_their_valid_range(tmp_path, old, new, field, rule):
    with pytest.raises(ModelError) as caught:
        load_model(variant(tmp_path, old, new))
    # one problem each, except the typo: its unknown key and the missing k_a are both reported
    assert any(e.field == field and rule in str(e) for e in caught.value.errors), str(caught.value)
    assert len(caught.value.errors) == (2 if "typo" in new else 1), str(caught.value)


def test_unknown_constant_keys_are_refused(tmp_path):
    with pytest.raises(ModelError, match=r"unknown key 'k_extra' in constants of .*variant.toml"):
        load_model(variant(tmp_path, "eps = 0.5", "eps = 0.5\nk_extra = 1.0"))


def test_expressions_are_parsed_over_the_whitelist_only():
    x = sp.Symbol("x1", real=True)
    assert parse_expression("2*x1**2 + exp(-x1)", {"x1": x}, "f") == 2 * x**2 + sp.exp(-x)
    for text in ("x1.__class__", "open('f')", "lambda: 1", "x1; 2", "'a'"):
        with pytest.raises(ModelError, match="^f: "):
            parse_expression(text, {"x1": x}, "f")


def test_derive_prints_the_plant_and_the_controller(capsys):
    import json

    from symrep.cli.main import main

    assert main(["derive", "pendulum", "--json"]) == 0
    document = json.loads(capsys.readouterr().out)
    assert document["kind"] == "nonlinear_class"
    quantities = document["quantities"]
    # -(20 + 0.5*10^2) z
    assert quantities["u_i, |z| >= eps (7)"] == {"expression": "-350*x1 - 70*x2 + 350*xd0 + 70*xd1"}
    assert "sign(" in quantities["u_f (7)"]["expression"]
