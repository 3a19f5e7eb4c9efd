"""Emission is safe for the folder it writes (issue 9, item 5): only symrep's own files are
replaced, the tree is swapped in whole, a killed or interrupted emit leaves the old tree and no
orphans, and two emits into one folder do not interleave."""

import json
import os
import signal
import subprocess
import sys
from pathlib import Path

import pytest

from symrep.cli.main import main
from symrep.codegen.files import read_tree, write_tree

ROOT = Path(__file__).resolve().parents[1]
EMIT = ["emit", "--unit", "hinf_pid"]   # the quickest unit: gains are arguments, nothing to derive


def tree(files):
    """A small symrep tree: ``files`` plus a manifest listing them."""
    listed = sorted([*files, "manifest.json"])
    return {**files, "manifest.json": json.dumps({"generator": {"symrep": "test"}, "files": listed})}


def siblings(out):
    return sorted(p.name for p in out.parent.iterdir() if p.name.startswith(f".{out.name}."))


def snapshot(out):
    return {p.relative_to(out).as_posix(): p.read_bytes() for p in sorted(out.rglob("*")) if p.is_file()}


def test_only_files_listed_in_the_manifest_are_removed(tmp_path):
    out = tmp_path / "gen"
    write_tree(tree({"c/a.c": "int a;\n", "c/old.h": "\n", "casadi/f.casadi": b"x"}), out)
    (out / "c" / "mine.c").write_text("int mine(void) { return 1; }\n")
    (out / "notes.txt").write_text("my notes\n")
    (out / "build").mkdir()
    (out / "build" / "keep.o").write_bytes(b"o")
    (out / "empty").mkdir()
    os.symlink("notes.txt", out / "link")
    removed = write_tree(tree({"c/a.c": "int a2;\n"}), out)
    assert removed == ["c/old.h", "casadi/f.casadi"]
    assert snapshot(out) == {"c/a.c": b"int a2;\n", "c/mine.c": b"int mine(void) { return 1; }\n",
                             "notes.txt": b"my notes\n", "build/keep.o": b"o", "link": b"my notes\n",
                             "manifest.json": snapshot(out)["manifest.json"]}
    assert (out / "empty").is_dir() and os.readlink(out / "link") == "notes.txt"
    assert siblings(out) == []


def test_a_foreign_non_empty_folder_is_refused_unless_force_and_force_keeps_its_files(tmp_path, capsys):
    out = tmp_path / "mine"
    out.mkdir()
    (out / "thesis.tex").write_text("precious\n")
    code = main([*EMIT, "--out", str(out)])
    err = capsys.readouterr().err
    assert code == 2 and "not empty and has no symrep manifest.json" in err and "--force" in err
    assert snapshot(out) == {"thesis.tex": b"precious\n"} and siblings(out) == []
    assert main([*EMIT, "--out", str(out), "--force"]) == 0
    after = snapshot(out)
    assert after["thesis.tex"] == b"precious\n" and "c/hinf_pid_controller.c" in after
    # thesis.tex is not in the manifest, so the next emit (no --force needed now) keeps it too.
    assert main([*EMIT, "--out", str(out)]) == 0 and snapshot(out) == after


def test_force_never_overwrites_a_file_symrep_did_not_write(tmp_path, capsys):
    out = tmp_path / "mine"
    (out / "c").mkdir(parents=True)
    (out / "c" / "hinf_pid.h").write_text("/* my own header */\n")
    code = main([*EMIT, "--out", str(out), "--force"])
    err = capsys.readouterr().err
    assert code == 2 and "would overwrite c/hinf_pid.h, which symrep did not write" in err
    assert snapshot(out) == {"c/hinf_pid.h": b"/* my own header */\n"} and siblings(out) == []


@pytest.mark.parametrize("where, message", [
    ("file", "is a file, not a folder"),
    ("link", "is a symbolic link"),
    ("missing/deeper", "does not exist"),
    ("/proc/symrep-out", "cannot write in /proc"),
    ("/sys/symrep-out", "cannot write in /sys"),
])
def test_an_unwritable_out_fails_fast_in_one_line_before_deriving(tmp_path, capsys, monkeypatch, where, message):
    from symrep.cli import emit as emit_module

    (tmp_path / "file").write_text("x\n")
    (tmp_path / "target").mkdir()
    os.symlink(tmp_path / "target", tmp_path / "link")
    out = where if where.startswith("/") else str(tmp_path / where)
    monkeypatch.setattr(emit_module, "_render", lambda *a: pytest.fail("rendered before checking --out"))
    code = main([*EMIT, "--out", out])
    err = capsys.readouterr().err
    assert code == 2 and message in err, err
    assert len(err.strip().splitlines()) == 1 and "Traceback" not in err


SLOW_EMIT = """
import sys, time
import symrep.codegen.files as files
import symrep.cli.emit as emit
mode = sys.argv[1]
if mode == "write":
    original = files.write_file
    count = [0]
    def slow_write(path, data):
        original(path, data)
        count[0] += 1
        if count[0] == 3:
            print("writing", flush=True)
            time.sleep(60)
    files.write_file = slow_write
else:
    original = emit._render
    def slow_render(*args):
        print("rendering", flush=True)
        time.sleep(float(mode))
        return original(*args)
    emit._render = slow_render
from symrep.cli.main import entry
entry(sys.argv[2:])
"""


def start(tmp_path, mode, out):
    script = tmp_path / "slow_emit.py"
    script.write_text(SLOW_EMIT)
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    process = subprocess.Popen([sys.executable, str(script), mode, *EMIT, "--out", str(out)], env=env,
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    marker = process.stdout.readline().strip()
    assert marker in ("writing", "rendering"), process.stderr.read()
    return process


@pytest.fixture
def emitted(tmp_path):
    """An output folder holding a previous emit, with one file altered and one user file."""
    out = tmp_path / "gen"
    assert main([*EMIT, "--out", str(out)]) == 0
    (out / "c" / "hinf_pid.c").write_text("/* an older emit */\n")   # so old and new trees differ
    (out / "mine.txt").write_text("mine\n")
    return out


def test_a_process_killed_mid_write_leaves_the_old_tree_and_the_next_emit_cleans_up(tmp_path, emitted):
    before = snapshot(emitted)
    process = start(tmp_path, "write", emitted)
    process.kill()
    process.wait()
    assert snapshot(emitted) == before
    assert any(".symrep-new-" in name for name in siblings(emitted))   # the killed run's staging
    assert main([*EMIT, "--out", str(emitted)]) == 0
    assert siblings(emitted) == [] and (emitted / "mine.txt").read_text() == "mine\n"
    assert (emitted / "c" / "hinf_pid.c").read_bytes() != before["c/hinf_pid.c"]


def test_ctrl_c_mid_write_exits_130_with_the_old_tree_and_no_orphans(tmp_path, emitted):
    before = snapshot(emitted)
    process = start(tmp_path, "write", emitted)
    process.send_signal(signal.SIGINT)
    _, err = process.communicate(timeout=60)
    assert process.returncode == 130 and "interrupted; nothing written" in err
    assert "Traceback" not in err
    assert snapshot(emitted) == before and siblings(emitted) == []


def test_killed_between_the_two_renames_the_next_emit_restores_then_replaces(tmp_path, emitted):
    before = snapshot(emitted)
    # The state a SIGKILL between rename(out, backup) and rename(staging, out) leaves.
    backup = emitted.parent / f".{emitted.name}.symrep-old-dead"
    backup.mkdir()
    os.rename(emitted, backup / "tree")
    (emitted.parent / f".{emitted.name}.symrep-new-dead").mkdir()
    assert not emitted.exists()
    assert main([*EMIT, "--out", str(emitted)]) == 0
    assert siblings(emitted) == [] and (emitted / "mine.txt").read_text() == "mine\n"
    assert set(snapshot(emitted)) == set(before)


def test_a_second_emit_into_the_same_folder_refuses_while_the_first_runs(tmp_path, emitted, capsys):
    first = start(tmp_path, "3", emitted)
    code = main([*EMIT, "--out", str(emitted)])
    err = capsys.readouterr().err
    assert code == 2 and "another symrep emit is writing this folder" in err
    _, first_err = first.communicate(timeout=120)
    assert first.returncode == 0, first_err
    assert siblings(emitted) == [] and (emitted / "mine.txt").read_text() == "mine\n"
    assert main([*EMIT, "--out", str(emitted), "--check"]) == 0


def test_emit_check_still_reports_a_stale_tree(emitted, capsys):
    assert main([*EMIT, "--out", str(emitted), "--check"]) == 1
    assert "stale: c/hinf_pid.c" in capsys.readouterr().err
    assert read_tree(emitted)["mine.txt"] == b"mine\n"
