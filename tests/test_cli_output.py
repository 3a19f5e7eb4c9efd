"""CLI output for people: summary lines, tables not cut when piped, short numbers, progress totals,
no Dask port warning (issue 12, item 6)."""

import io
import json
import re
import socket
import warnings
from contextlib import contextmanager

import numpy as np
import pytest
import sympy as sp
from rich.console import Console

from symrep.cli import check as check_module
from symrep.cli import output
from symrep.cli.main import main
from symrep.cli.output import expression_text, print_table
from symrep.proofs.obligation import Obligation, Verdict
from symrep.simulation.reach import reach_text
from symrep.simulation.sweep import run_sweep


def test_a_local_cluster_does_not_warn_about_a_port_in_use(capfd):
    # Hold the port the scheduler's HTTP server would take by default (another cluster on the
    # machine may hold it already: either way it is busy while the sweep starts its cluster).
    holder = socket.socket()
    holder.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    try:
        holder.bind(("0.0.0.0", 8787))
        holder.listen()
    except OSError:
        pass   # already in use by someone else: the condition this test needs
    try:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            outcomes = run_sweep(dict, [{"i": 1}, {"i": 2}], scheduler=None, workers=1)
    finally:
        holder.close()
    assert [o.result for o in outcomes] == [{"i": 1}, {"i": 2}]
    assert not [w for w in caught if "already in use" in str(w.message)]
    assert "already in use" not in capfd.readouterr().err


def run(capsys, *argv):
    code = main(list(argv))
    captured = capsys.readouterr()
    return code, captured.out, captured.err


def test_check_ends_with_a_summary_line_of_counts_and_time(capsys):
    code, out, _ = run(capsys, "check", "--model", "scara", "--name", "M_*")
    last = out.strip().splitlines()[-1]
    assert code == 0 and re.fullmatch(r"2 proved, 0 refuted as expected, 0 refuted, 0 undecided, 0 error "
                                      r"\(2 obligations\) in \d+\.\d s", last), last


def test_check_counts_an_erratum_as_refuted_as_expected(capsys, monkeypatch):
    erratum = [Obligation("printed_claim", "toy", "0 = 1 as printed", lambda: Verdict(False, "1"), erratum=True),
               Obligation("corrected", "toy", "0 = 0", lambda: Verdict(True))]
    monkeypatch.setattr(check_module, "all_obligations", lambda models=None: erratum)
    code, out, _ = run(capsys, "check", "--json")
    summary = json.loads(out)["summary"]
    assert code == 0 and summary["refuted-as-expected"] == 1 and summary["proved"] == 1 and summary["total"] == 2


@pytest.mark.parametrize("argv, named", [(("--name", "no_such_*"), "--name 'no_such_*'"),
                                         (("--model", "scara", "--name", "x"), "--model scara --name 'x'")])
def test_check_exits_1_when_the_filter_selects_nothing(capsys, argv, named):
    code, out, err = run(capsys, "check", *argv)
    lines = err.strip().splitlines()
    assert code == 1 and out == "" and len(lines) == 1 and "no obligation matches" in lines[0] and named in lines[0]


def test_a_piped_table_is_tab_separated_and_never_cut(capsys):
    long = "SymrepError: t = 2.6470 s: motion_simulator_forward_dynamics " + "x" * 300
    print_table(["name", "detail"], [["a", long], ["b", 0.1 + 0.2]], title="t")
    out = capsys.readouterr().out
    assert out.splitlines() == ["# t", "name\tdetail", f"a\t{long}", "b\t0.30000000000000004"]


def test_a_terminal_table_folds_long_cells_instead_of_cutting_them(monkeypatch):
    screen = io.StringIO()
    monkeypatch.setattr(output, "stdout", Console(file=screen, force_terminal=True, width=40, color_system=None))
    long = "reason_" + "".join(str(i % 10) for i in range(200))
    print_table(["name", "detail"], [["a", long]])
    text = re.sub(r"[\s│┃┏┓┗┛━─┡┩└┘┌┐╇╈┼┃]", "", screen.getvalue())
    assert long in text and "…" not in screen.getvalue()


def test_derive_numeric_prints_shortest_floats(capsys):
    code, out, _ = run(capsys, "derive", "scara", "--numeric")
    assert code == 0 and "0.0243613864⋅cos(q₂)" in out and "0.02436138639999" not in out
    assert "0.012672837978" in out and "0.0126728379779999" not in out
    assert expression_text(sp.Float(2.288) * sp.Symbol("v")) == "2.288*v"


def test_emit_progress_totals_count_units_not_labels(monkeypatch):
    from symrep.cli import emit as emit_module

    calls = []

    @contextmanager
    def recording_bar(description, total):
        seen = []
        calls.append((description, total, seen))
        yield seen.append

    def render_tree(units, progress=None, renamed_from=None):
        for unit in units:
            progress(unit)
        return {}

    monkeypatch.setattr(emit_module, "progress_bar", recording_bar)
    monkeypatch.setattr(emit_module, "render_tree", render_tree)
    # two labels, one of which builds three units (like an application's units())
    emit_module._render([("model", lambda: "unit 1"), ("app", lambda: ["unit 2", "unit 3", "unit 4"])], None)
    assert [(d, t, len(seen)) for d, t, seen in calls] == [("deriving", 2, 2), ("emitting", 4, 4)]


def test_a_case_that_does_not_converge_says_not_reached(capsys):
    from symrep.apps.fuzzy_repetitive.reproduction import reached

    settled = np.zeros((300, 2))
    settled[50, 0] = 1.0                        # above threshold in the first period only
    late = settled.copy()
    late[250, 1] = 1.0                          # still above threshold in the last period
    assert reached(settled, 100) == [True, True] and reached(late, 100) == [True, False]
    assert reach_text(None, 3) == "not reached within 3 periods" and reach_text(None, duration_s=2.5) == \
        "not reached within 2.5 s" and reach_text(1.234, 3) == "1.23"
    argv = ("simulate", "fuzzy-repetitive", "--no-plots", "--param", "periods=3", "--param", "substeps=4",
            "--param", "sil=0", "--param", "halving_check=0")
    code, out, _ = run(capsys, *argv, "--json")
    cases = json.loads(out)["cases"]
    assert code == 0 and any(False in c["reached"] for c in cases)
    for case in cases:
        for ok, time in zip(case["reached"], case["convergence_time_s"]):
            assert (time is None) == (not ok)
    code, out, _ = run(capsys, *argv)
    assert code == 0 and "not reached within 3 periods" in out
