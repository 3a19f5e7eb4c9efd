"""Independent simulations of a parameter sweep, run through Dask (``dask.distributed``).

Contract: ``function(task) -> dict`` is a module-level (picklable) pure function of one task
(a dict of plain values). :func:`run_sweep` returns one :class:`TaskOutcome` per task *in task
order*, whichever worker ran it, so results are identical on a local cluster, a remote one or the
in-process serial runner. A task that raises (in the worker, or because its worker died) becomes
an outcome with ``ok=False`` carrying its parameters and the error; the rest of the sweep
completes.

Schedulers: ``None`` -> a :class:`distributed.LocalCluster` with at most ``workers`` processes
(one thread each), closed afterwards; ``"tcp://host:port"`` -> an existing scheduler (not
closed); ``"serial"`` -> no Dask, in this process (for debugging and as the reference).
"""

import logging
import traceback
from dataclasses import dataclass, field
from pathlib import Path

from symrep.errors import SymrepError

SERIAL = "serial"
MAX_LOCAL_WORKERS = 2     # the machines this runs on in CI have 2 cores
CONNECT_TIMEOUT = 5       # s, to reach an existing scheduler


@dataclass
class TaskOutcome:
    """Result of one task: ``ok`` and ``result``, or ``error`` (with ``task`` for the report)."""

    index: int
    task: dict
    ok: bool
    result: dict = field(default_factory=dict)
    error: str = ""


def guarded(function, task):
    """Run ``function(task)`` and return ``(True, result)`` or ``(False, error text)``.

    Runs on the worker, so the exception is captured where it happens (with its traceback tail).
    """
    try:
        return True, function(task)
    except Exception as exc:  # a failed simulation is reported, not fatal to the sweep
        frame = traceback.extract_tb(exc.__traceback__)[-1]
        return False, f"{type(exc).__name__}: {exc} (at {Path(frame.filename).name}:{frame.lineno} in {frame.name})"


def _outcome(index, task, payload):
    ok, value = payload
    return TaskOutcome(index, task, True, value) if ok else TaskOutcome(index, task, False, error=value)


def _run_serial(function, tasks, advance):
    outcomes = []
    for index, task in enumerate(tasks):
        outcomes.append(_outcome(index, task, guarded(function, task)))
        advance(task)
    return outcomes


def _client(scheduler, workers):
    from distributed import Client, LocalCluster

    if scheduler is None:
        # The scheduler's HTTP server (health/metrics) starts even without a dashboard, on 8787
        # by default, and warns "Port 8787 is already in use" when another cluster holds it: ask
        # for a free port on the loopback instead (port 0 is never "changed", so no warning).
        cluster = LocalCluster(n_workers=max(1, min(workers, MAX_LOCAL_WORKERS)), threads_per_worker=1,
                               processes=True, dashboard_address=None, silence_logs=logging.ERROR,
                               scheduler_kwargs={"dashboard_address": "127.0.0.1:0"})
        return Client(cluster), cluster
    try:
        return Client(scheduler, timeout=CONNECT_TIMEOUT), None
    except OSError as exc:
        raise SymrepError(f"--scheduler: cannot reach a Dask scheduler at {scheduler!r} ({exc})") from None


def run_sweep(function, tasks, scheduler=None, workers=MAX_LOCAL_WORKERS, advance=None):
    """Run ``function`` on every task; ``[TaskOutcome]`` in task order.

    Parameters
    ----------
    function : callable
        Module-level ``function(task: dict) -> dict``.
    tasks : list of dict
        Independent tasks.
    scheduler : str or None
        ``None`` (local cluster), a scheduler address, or ``"serial"``.
    workers : int
        Local cluster size (capped at :data:`MAX_LOCAL_WORKERS`).
    advance : callable, optional
        Called with each finished task (progress bars).
    """
    advance = advance or (lambda task: None)
    tasks = list(tasks)
    if scheduler == SERIAL:
        return _run_serial(function, tasks, advance)
    from distributed import as_completed

    client, cluster = _client(scheduler, workers)
    try:
        futures = client.map(guarded, [function] * len(tasks), tasks, pure=False)
        index_of = {future.key: i for i, future in enumerate(futures)}
        outcomes = [None] * len(tasks)
        for future in as_completed(futures):
            i = index_of[future.key]
            try:
                payload = future.result()
            except Exception as exc:  # the worker itself died or the task could not be sent
                payload = (False, f"{type(exc).__name__}: {exc} (worker failure)")
            outcomes[i] = _outcome(i, tasks[i], payload)
            advance(tasks[i])
        return outcomes
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
