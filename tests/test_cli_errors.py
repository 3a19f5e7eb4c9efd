"""Every error a user can cause is one line with a documented exit code (issue 9, items 6, 7)."""

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from symrep.cli import check as check_module
from symrep.cli.main import EXIT_DOMAIN, EXIT_INTERRUPTED, EXIT_USAGE, main
from symrep.errors import ModelError
from symrep.models.loading import resolve_model_path
from symrep.proofs.obligation import (PROVED, UNDECIDED, BudgetExceeded, Obligation, Verdict,
                                      discharge, time_budget)

ROOT = Path(__file__).resolve().parents[1]


def one_line(err):
    lines = [line for line in err.splitlines() if line.strip()]
    assert "Traceback" not in err and len(lines) == 1, err
    return lines[0]


def run(capsys, *argv):
    code = main(list(argv))
    return code, capsys.readouterr().err


@pytest.mark.parametrize("dt", ["1e-300", "1e300", "nan", "inf", "-1", "0"])
def test_zpetc_refuses_an_extreme_dt_with_the_valid_range(capsys, dt):
    code, err = run(capsys, "zpetc", "--num", "1", "--den", "1", "3", "2", f"--dt={dt}")
    assert code == EXIT_USAGE and one_line(err).startswith("symrep: error: dt:")
    assert "[1e-09, 1000] s" in err or "> 0" in err


def test_zpetc_refuses_a_plant_beyond_the_order_limit(capsys):
    code, err = run(capsys, "zpetc", "--num", "1", "--den", *["1"] * 14, "--dt", "0.01")
    assert code == EXIT_USAGE and "den: degree must be <= 12" in one_line(err)
    code, err = run(capsys, "zpetc", "--discrete", "--num", *["0"] * 13, "1", "--den", "1", "--dt", "0.01")
    assert code == EXIT_USAGE and "num: degree must be <= 12" in one_line(err)


def test_ik_on_an_unreachable_pose_exits_3(capsys):
    code, err = run(capsys, "ik", "--roll", "1.5", "--pitch", "0")
    assert code == EXIT_DOMAIN and "unreachable" in one_line(err)


@pytest.mark.parametrize("content", [b"\xff\xfe\x00binary\x00", b'[model\nname = "x', "name = 1\n" * 3])
def test_a_broken_model_file_is_one_line_exit_2(capsys, tmp_path, content):
    path = tmp_path / "broken.toml"
    path.write_bytes(content if isinstance(content, bytes) else content.encode())
    code, err = run(capsys, "derive", str(path))
    assert code == EXIT_USAGE and one_line(err).startswith("symrep: error:")


@pytest.mark.parametrize("body", ["x = " + "9" * 5000 + "\n", "x = " + "[" * 5000 + "]" * 5000 + "\n"])
def test_huge_integers_and_deep_nesting_are_one_line_exit_2(capsys, tmp_path, body):
    path = tmp_path / "big.toml"
    path.write_text(resolve_model_path("scara").read_text() + body)
    code, err = run(capsys, "derive", str(path))
    assert code == EXIT_USAGE and one_line(err).startswith("symrep: error:")


def test_a_model_error_with_several_problems_prints_one_line_each(capsys, monkeypatch):
    error = ModelError("joints[0].link.mass", "must be a finite number > 0", -1.0, "my_arm.toml")
    error.errors = [error, ModelError("joints[1].axis", "must be a unit vector", None, "my_arm.toml")]

    def fail(_):
        raise error

    monkeypatch.setattr(check_module, "all_obligations", fail)
    code, err = run(capsys, "check")
    lines = err.strip().splitlines()
    assert code == EXIT_USAGE and len(lines) == 2 and "Traceback" not in err
    assert "joints[0].link.mass" in lines[0] and "joints[1].axis" in lines[1]


def test_an_unexpected_os_error_is_one_line_exit_2(capsys, monkeypatch):
    def fail(_):
        raise PermissionError(13, "Permission denied", "/somewhere/read-only")

    monkeypatch.setattr(check_module, "all_obligations", fail)
    code, err = run(capsys, "check")
    assert code == EXIT_USAGE and one_line(err) == "symrep: error: /somewhere/read-only: Permission denied"


def test_ctrl_c_mid_derivation_exits_130_in_one_line():
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    # Every obligation (~20 s on an idle 2-core machine; `check --model scara` alone ends in ~3 s,
    # too close to the sleep): the signal lands inside a derivation, not at exit.
    process = subprocess.Popen([sys.executable, "-m", "symrep.cli.main", "check"],
                               env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    time.sleep(8)   # past start-up and imports, inside the obligations
    assert process.poll() is None, "finished before it could be interrupted"
    process.send_signal(signal.SIGINT)
    _, err = process.communicate(timeout=60)
    assert process.returncode == EXIT_INTERRUPTED
    assert "Traceback" not in err and err.strip().splitlines()[-1] == "symrep: interrupted; nothing written"


def _slow_check():
    # A Python-level loop that never ends by itself, as a stand-in for a SymPy computation.
    while True:
        sum(range(1000))


def test_an_obligation_past_its_budget_is_undecided_with_the_reason():
    start = time.perf_counter()
    result = discharge(Obligation("slow", "toy", "never finishes", _slow_check), budget=0.3)
    elapsed = time.perf_counter() - start
    assert result.status == UNDECIDED and result.detail == "time budget: not finished within 0.3 s"
    assert 0.3 <= elapsed < 5
    quick = discharge(Obligation("quick", "toy", "holds", lambda: Verdict(True)), budget=0.3)
    assert quick.status == PROVED


def test_the_budget_restores_the_previous_alarm_handler_and_cancels_its_timer():
    def previous(signum, frame):
        raise AssertionError("the budget's alarm reached the previous handler")

    old = signal.signal(signal.SIGALRM, previous)
    try:
        with time_budget(0.2):
            pass
        assert signal.getsignal(signal.SIGALRM) is previous
        assert signal.getitimer(signal.ITIMER_REAL) == (0.0, 0.0)
        with pytest.raises(BudgetExceeded):
            with time_budget(0.1):
                _slow_check()
        assert signal.getsignal(signal.SIGALRM) is previous
    finally:
        signal.signal(signal.SIGALRM, old)


def test_check_budget_flag_reaches_discharge_and_ends_undecided(capsys, monkeypatch):
    monkeypatch.setattr(check_module, "all_obligations",
                        lambda _: [Obligation("slow", "toy", "never finishes", _slow_check)])
    code = main(["check", "--budget", "0.2", "--json"])
    out = capsys.readouterr().out
    assert code == 1 and '"status": "undecided"' in out and "time budget" in out


@pytest.mark.parametrize("budget", ["0", "-1", "nan", "inf", "soon"])
def test_a_bad_budget_is_a_usage_error(capsys, budget):
    with pytest.raises(SystemExit) as stop:
        main(["check", "--budget", budget])
    assert stop.value.code == EXIT_USAGE and "--budget" in capsys.readouterr().err


def test_derive_past_its_budget_is_undecided_exit_1(capsys, monkeypatch):
    from symrep.mechanics import serial_chain_dynamics

    monkeypatch.setattr(serial_chain_dynamics, "describe", lambda *a, **k: _slow_check())
    code, err = run(capsys, "derive", "scara", "--budget", "0.2")
    assert code == 1 and "undecided (time budget: not finished within 0.2 s)" in one_line(err)


@pytest.mark.parametrize("name", ["my-arm", "int", "2dof", "arm;x", "_Reserved"])
def test_a_model_name_that_is_not_a_c_identifier_is_one_line_exit_2(capsys, tmp_path, name):
    text = resolve_model_path("scara").read_text()
    model = tmp_path / "arm.toml"
    model.write_text(text.replace('name = "scara"', f'name = "{name}"', 1))
    assert f'name = "{name}"' in model.read_text()
    for argv in (("derive", str(model)), ("emit", str(model), "--out", str(tmp_path / "out"))):
        code, err = run(capsys, *argv)
        assert code == EXIT_USAGE and "Traceback" not in err
        assert "model.name" in one_line(err) and "[A-Za-z_][A-Za-z0-9_]*" in err
    assert not (tmp_path / "out").exists()
