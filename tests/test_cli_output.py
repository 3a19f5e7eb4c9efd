"""CLI output for people: summary lines, tables not cut when piped, short numbers, progress totals,
no Dask port warning (issue 12, item 6)."""

import socket
import warnings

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
