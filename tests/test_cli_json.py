"""Every ``--json`` document is plain JSON data valid against its verb's schema (docs/schemas/),
errors included (issue 12, item 5).

The slow reproductions are validated where their tests already run them: ``simulate hinf-pid``
in test_hinf_pid_simulation.py, ``simulate nonlinear-repetitive`` in
test_nonlinear_repetitive_simulation.py, ``assumptions`` in test_nonlinear_repetitive_assumptions.py.
"""

import json
from pathlib import Path

import numpy as np
import pytest
import sympy as sp
from jsonschema import Draft202012Validator

from cli_schemas import DOCUMENTS, validate as valid, validator
from symrep.cli.main import main
from symrep.cli.output import json_value


def run_json(capsys, *argv):
    code = main(list(argv))
    out = capsys.readouterr().out
    return code, json.loads(out)


def test_every_schema_is_a_valid_draft_2020_12_schema():
    assert {"derive", "check", "simulate", "zpetc", "assumptions", "ik", "fk", "workspace", "emit", "import",
            "demo"} <= set(DOCUMENTS)
    for schema in DOCUMENTS.values():
        Draft202012Validator.check_schema(schema)


def test_derive_json_is_valid_with_matrices_as_shape_and_expressions(capsys):
    code, document = run_json(capsys, "derive", "scara", "--numeric", "--json")
    assert code == 0 and valid("derive", document)["numeric"] is True
    mass = document["quantities"]["M(q)"]
    assert mass["shape"] == [2, 2] and mass["expressions"][1][1] == "0.012672837978"
    assert document["quantities"]["g(q)"] == {"shape": [2, 1], "rows": [[0], [0]]}
    assert "Matrix(" not in json.dumps(document)
    code, document = run_json(capsys, "derive", "pendulum", "--json")
    assert code == 0 and valid("derive", document)["kind"] == "nonlinear_class"


def test_check_json_is_valid_and_has_a_summary(capsys):
    code, document = run_json(capsys, "check", "--model", "scara", "--name", "M_*", "--json")
    assert code == 0 and valid("check", document)["summary"]["proved"] == 2 == len(document["results"])


def test_zpetc_ik_fk_workspace_json_are_valid(capsys, tmp_path):
    code, document = run_json(capsys, "zpetc", "--num", "1", "--den", "1", "3", "2", "--dt", "0.01", "--json")
    assert code == 0 and valid("zpetc", document)["preview"] == 1
    code, ik = run_json(capsys, "ik", "--roll", "0.1", "--pitch", "0.05", "--json")
    assert code == 0 and len(valid("ik", ik)["theta1"]) == 2
    code, fk = run_json(capsys, "fk", "--theta11", repr(ik["theta1"][0]), "--theta12", repr(ik["theta1"][1]),
                        "--guess", "0.1", "0.05", "--json")
    assert code == 0 and abs(valid("fk", fk)["roll"] - 0.1) <= 1e-9 and abs(fk["pitch"] - 0.05) <= 1e-9
    # +-80 deg: part of the grid is unreachable, so the (slow) reference plots are skipped
    code, document = run_json(capsys, "workspace", "--points", "3", "--range-deg", "80", "--out", str(tmp_path),
                              "--json")
    assert code == 0 and 0 < valid("workspace", document)["reachable_fraction"] < 1 and document["failures"]


def test_simulate_json_is_valid(capsys, tmp_path):
    code, document = run_json(capsys, "simulate", "fuzzy-repetitive", "--no-plots", "--json",
                              "--param", "periods=3", "--param", "substeps=4", "--param", "sil=0",
                              "--param", "halving_check=0")
    assert code == 0 and len(valid("simulate", document)["cases"]) == 4
    # the friction-free plant's exact fixed-gain envelope shrinks by Theorem 2's 1 - k_r = 0.7 a
    # period (0.02: the plant is nonlinear), also in a run as short as 3 periods
    ratios = document["friction_free"]["exact_fixed_envelope_ratio"]
    assert len(ratios) == 2 and all(abs(r - 0.7) < 0.02 for r in ratios), ratios


def test_emit_json_lists_what_it_wrote_and_what_check_finds_stale(capsys, tmp_path):
    out = tmp_path / "gen"
    emit = ["emit", "--unit", "hinf_pid", "--out", str(out)]   # the quickest unit: nothing to derive
    code, written = run_json(capsys, *emit, "--json")
    on_disk = sorted(p.relative_to(out).as_posix() for p in out.rglob("*") if p.is_file())
    assert code == 0 and valid("emit", written)["mode"] == "write" and written["files"] == on_disk
    assert written["removed"] == [] and written["casadi_functions"] == sum(p.startswith("casadi/") for p in on_disk)
    code, checked = run_json(capsys, *emit, "--check", "--json")
    assert code == 0 and valid("emit", checked)["up_to_date"] is True and checked["files"] == on_disk
    source = next(p for p in on_disk if p.endswith(".c"))
    (out / source).write_text("/* edited */\n")
    (out / "c" / "mine.c").write_text("int mine;\n")
    code, checked = run_json(capsys, *emit, "--check", "--json")
    assert code == 1 and valid("emit", checked)["up_to_date"] is False
    assert checked["stale"] == [source] and checked["extra"] == ["c/mine.c"]


def test_emit_text_output_is_unchanged_without_json(capsys, tmp_path):
    out = tmp_path / "gen"
    assert main(["emit", "--unit", "hinf_pid", "--out", str(out)]) == 0
    captured, files = capsys.readouterr(), sum(p.is_file() for p in out.rglob("*"))
    assert captured.out == "" and " ".join(captured.err.split()) == f"wrote {files} files to {out}"


def test_import_json_carries_the_model_document_and_its_toml(capsys, tmp_path):
    from symrep.cli.import_robot import import_text

    urdf = Path(__file__).resolve().parent / "data" / "tilted_arm.urdf"
    code, document = run_json(capsys, "import", str(urdf), "--json")
    assert code == 0 and valid("import", document)["output"] is None
    assert document["toml"] == import_text(urdf) and document["joints"] == ["a", "b", "c"]
    assert document["model"]["joints"][1]["type"] == "prismatic" and document["tip"] == "tool"
    toml = tmp_path / "arm.toml"
    code, document = run_json(capsys, "import", str(urdf), "-o", str(toml), "--lock", "b=0.25", "--json")
    assert code == 0 and valid("import", document)["output"] == str(toml) and toml.read_text() == document["toml"]
    assert document["locked"] == {"b": 0.25} and document["joints"] == ["a", "c"]
    corrupted = json.loads(json.dumps(document))
    corrupted["model"]["joints"][0]["link"]["mass"] = "2.0"
    assert not validator("import").is_valid(corrupted)
    del corrupted["toml"]
    assert not validator("import").is_valid(corrupted)
    code, document = run_json(capsys, "import", str(tmp_path / "missing.urdf"), "--json")
    assert code == 2 and valid("import", document)["error"]["field"] == "urdf"


def test_demo_json_records_every_step_and_a_failing_one(capsys, monkeypatch):
    # Stand-in steps (the real ones take minutes; tests of each step's work are elsewhere): the JSON
    # and text summaries of a passing step with styled cells and of a step that raises.
    from rich.text import Text

    from symrep.cli import demo

    def broken(progress):
        raise RuntimeError("no compiler")

    monkeypatch.setattr(demo, "steps", lambda: [
        ("first", lambda progress: [("generated/", "12 files"), ("check", Text("ok", style="green"))]),
        ("second", broken)])
    code, document = run_json(capsys, "demo", "--json")
    assert code == 1 and valid("demo", document)["summary"]["steps"] == 2 and document["summary"]["failed"] == 1
    first, second = document["steps"]
    assert first["ok"] and first["error"] is None and first["rows"] == [
        {"what": "generated/", "result": "12 files"}, {"what": "check", "result": "ok"}]
    assert not second["ok"] and second["error"] == "RuntimeError: no compiler"
    assert second["rows"] == [{"what": "second", "result": "FAILED: RuntimeError: no compiler"}]
    corrupted = json.loads(json.dumps(document))
    corrupted["steps"][1]["ok"] = True       # an error text on a step marked ok
    assert not validator("demo").is_valid(corrupted)
    corrupted["steps"][1]["seconds"] = "0.1"
    assert not validator("demo").is_valid(corrupted)
    assert main(["demo"]) == 1                # the text summary: the same table as before, as TSV when piped
    lines = capsys.readouterr().out.splitlines()
    assert lines[0] == "step\tresult\tseconds" and lines[1].startswith("generated/\t12 files\t")
    assert lines[2] == "check\tok\t" and lines[3].startswith("second\tFAILED: RuntimeError: no compiler\t")


@pytest.mark.parametrize("argv, verb, exit_code, field", [
    (("ik", "--roll", "1.5", "--pitch", "0", "--json"), "ik", 3, None),
    (("check", "--model", "scara", "--name", "no_such_*", "--json"), "check", 1, None),
    (("simulate", "nonlinear-repetitive", "--param", "periods=1", "--json", "--no-plots"), "simulate", 2, None),
    (("derive", "no_such_model", "--json"), "derive", 2, None),
    (("zpetc", "--num", "1", "--den", "1", "1", "--dt", "0", "--json"), "zpetc", 2, None),
    (("emit", "--json"), "emit", 2, None),
    (("emit", "no_such_model", "--out", "unused", "--json"), "emit", 2, None),
])
def test_errors_with_json_print_the_error_object_on_stdout(capsys, argv, verb, exit_code, field):
    code, document = run_json(capsys, *argv)
    error = valid(verb, document)["error"]
    assert code == exit_code == error["exit_code"] and error["message"] and error["problems"]


def test_a_usage_error_with_json_names_the_option(capsys):
    with pytest.raises(SystemExit) as stop:
        main(["check", "--budget", "soon", "--json"])
    captured = capsys.readouterr()
    error = valid("check", json.loads(captured.out))["error"]
    assert stop.value.code == 2 == error["exit_code"] and error["field"] == "--budget"
    assert "--budget" in captured.err


def test_a_model_error_names_its_field(capsys, tmp_path):
    from symrep.models.loading import resolve_model_path

    bad = tmp_path / "bad.toml"
    bad.write_text(resolve_model_path("scara").read_text().replace("mass = 6.5225", "mass = -1.0"))
    code, document = run_json(capsys, "derive", str(bad), "--json")
    assert code == 2 and valid("derive", document)["error"]["field"] == "joints[0].link.mass"


def test_a_sympy_string_where_a_number_or_matrix_is_expected_fails_validation(capsys):
    code, document = run_json(capsys, "derive", "scara", "--numeric", "--json")
    assert code == 0 and valid("derive", document)
    corrupted = json.loads(json.dumps(document))
    corrupted["quantities"]["M(q)"] = sp.sstr(sp.Matrix([[1, 2], [3, 4]]))      # the old output
    assert not validator("derive").is_valid(corrupted)
    corrupted = json.loads(json.dumps(document))
    corrupted["parameters"]["m_2"] = "2.0458"
    assert not validator("derive").is_valid(corrupted)
    corrupted = json.loads(json.dumps(document))
    corrupted["quantities"]["M(q)"]["expressions"][0][0] = "Matrix([[1]])"
    assert not validator("derive").is_valid(corrupted)
    code, checked = run_json(capsys, "check", "--model", "scara", "--name", "M_symmetric", "--json")
    corrupted = json.loads(json.dumps(checked))
    corrupted["results"][0]["seconds"] = "0.5"
    assert not validator("check").is_valid(corrupted)
    corrupted = json.loads(json.dumps(checked))
    corrupted["summary"]["extra"] = 1
    assert not validator("check").is_valid(corrupted)


def test_the_encoder_gives_numbers_nested_lists_and_matrix_objects():
    x = sp.Symbol("x")
    assert json_value(sp.Matrix([[1, sp.Rational(1, 2)], [0, sp.Float(0.1) * 3]])) == {
        "shape": [2, 2], "rows": [[1, 0.5], [0, 0.30000000000000004]]}
    assert json_value(sp.Matrix([[x * sp.Float(0.0243613864)]])) == {"shape": [1, 1],
                                                                      "expressions": [["0.0243613864*x"]]}
    assert json_value(sp.cos(x)) == {"expression": "cos(x)"}
    assert json_value(np.arange(6.0).reshape(2, 3)) == {"shape": [2, 3], "rows": [[0, 1, 2], [3, 4, 5]]}
    assert json_value({"a": [np.float64(np.nan), np.int64(2), np.bool_(True), float("inf")]}) == {
        "a": [None, 2, True, None]}
    with pytest.raises(TypeError):
        json_value(object())
