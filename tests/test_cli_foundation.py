"""The symrep CLI: verbs, JSON output, exit codes, clear errors, nothing half-written."""

import json

import pytest

from symrep.cli import check as check_module
from symrep.cli.main import main
from symrep.models.loading import resolve_model_path
from symrep.proofs.obligation import Obligation, Verdict


def run(capsys, *argv):
    code = main(list(argv))
    captured = capsys.readouterr()
    return code, captured.out, captured.err


def test_help_lists_the_verbs(capsys):
    with pytest.raises(SystemExit) as info:
        main(["--help"])
    assert info.value.code == 0
    out = capsys.readouterr().out
    for verb in ("derive", "check", "emit", "demo"):
        assert verb in out


def test_check_json_reports_every_obligation_and_exits_zero(capsys):
    code, out, _ = run(capsys, "check", "--model", "scara", "--json")
    document = json.loads(out)
    records = document["results"]
    assert code == 0 and len(records) == 4
    assert document["summary"]["proved"] == document["summary"]["total"] == 4
    for record in records:
        assert {"name", "model", "status", "seconds"} <= set(record)
        assert record["model"] == "scara" and record["status"] == "proved"


def test_check_exits_non_zero_when_an_obligation_fails(capsys, monkeypatch):
    failing = [Obligation("always_false", "toy", "0 = 1", lambda: Verdict(False, "1"))]
    monkeypatch.setattr(check_module, "all_obligations", lambda models=None: failing)
    code, out, _ = run(capsys, "check", "--json")
    assert code == 1 and json.loads(out)["results"][0]["status"] == "refuted"


def test_derive_json_prints_the_symbolic_dynamics(capsys):
    code, out, _ = run(capsys, "derive", "scara", "--json")
    document = json.loads(out)
    assert code == 0 and document["kind"] == "serial_chain"
    mass = document["quantities"]["M(q)"]
    assert mass["shape"] == [2, 2] and "cos(q2)" in mass["expressions"][0][0]
    assert document["parameters"]["m_2"] == 2.0458


def test_bad_model_is_a_clear_error_and_emit_writes_nothing(capsys, tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text(resolve_model_path("scara").read_text().replace("mass = 6.5225", "mass = -1.0"))
    out_dir = tmp_path / "out"
    code, _, err = run(capsys, "emit", str(bad), "--out", str(out_dir))
    assert code == 2 and "joints[0].link.mass" in err and ">= 0" in err
    assert not out_dir.exists()
    code, _, err = run(capsys, "derive", str(tmp_path / "missing.toml"))
    assert code == 2 and "existing .toml file" in err


def test_emit_refuses_a_partial_emit_into_the_committed_tree(capsys):
    code, _, err = run(capsys, "emit", "scara")
    assert code == 2 and "--out" in err


def test_emit_a_user_model_into_another_folder(capsys, tmp_path):
    mine = tmp_path / "mine.toml"
    mine.write_text(resolve_model_path("scara").read_text().replace('name = "scara"', 'name = "mine"'))
    code, _, _ = run(capsys, "emit", str(mine), "--out", str(tmp_path / "g"))
    manifest = json.loads((tmp_path / "g" / "manifest.json").read_text())
    assert code == 0 and {f["name"] for f in manifest["functions"]} >= {"mine_mass_matrix", "mine_dynamics"}
    assert "mine.toml" in (tmp_path / "g" / "c" / "mine.c").read_text()


def test_simulate_scheduler_flag_reaches_the_target(capsys, monkeypatch):
    from symrep.cli import simulate as simulate_module

    seen = {}
    monkeypatch.setattr(simulate_module, "resolve",
                        lambda target: lambda out_dir, params, progress: seen.update(params) or {"ok": True})
    code, out, _ = run(capsys, "simulate", "hinf-pid", "--no-plots", "--json", "--scheduler", "tcp://127.0.0.1:8786")
    assert code == 0 and seen == {"scheduler": "tcp://127.0.0.1:8786"} and json.loads(out) == {"ok": True}
    code, _, err = run(capsys, "simulate", "hinf-pid", "--scheduler", "tcp://a:1", "--param", "scheduler=tcp://b:2")
    assert code == 2 and "once" in err
