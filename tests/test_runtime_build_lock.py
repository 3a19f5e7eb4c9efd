"""`make` on a generated tree runs under one lock (runtime.native.build_lock): a second process
waits instead of writing the same object files at the same time."""

import subprocess
import sys
import textwrap

from symrep.runtime.native import build_lock

TRY_LOCK = textwrap.dedent("""
    import fcntl, sys
    with open(sys.argv[1], "w") as handle:
        try:
            fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            sys.exit(1)
""")


def other_process_gets_the_lock(tree):
    return subprocess.run([sys.executable, "-c", TRY_LOCK, str(tree / "build" / ".lock")]).returncode == 0


def test_the_lock_is_exclusive_while_held_and_free_after(tmp_path):
    with build_lock(tmp_path):
        assert (tmp_path / "build" / ".lock").is_file()
        assert not other_process_gets_the_lock(tmp_path)
    assert other_process_gets_the_lock(tmp_path)
