"""symrep.compile: the generated CPython extension (shapes, out=, batches, statuses, the GIL)."""

import os
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pytest

import symrep
from symrep.runtime.native import NativeFunction
from symrep.runtime.status_error import StatusError

RNG = np.random.default_rng(12)


@pytest.fixture(scope="module")
def cache(tmp_path_factory):
    return tmp_path_factory.mktemp("cache")


@pytest.fixture(scope="module")
def scara(cache):
    return symrep.compile("scara", cache_dir=cache)


def states(n):
    return RNG.uniform(-3, 3, (n, 2)), RNG.uniform(-4, 4, (n, 2)), RNG.uniform(-20, 20, (n, 2))


def test_methods_are_named_without_the_model_prefix(scara):
    assert set(scara.functions) == {"mass_matrix", "coriolis_matrix", "gravity", "friction", "dynamics",
                                    "inverse_dynamics", "forward_dynamics"}
    assert scara.functions["dynamics"]["c_symbol"] == "scara_dynamics"


def test_results_equal_the_ctypes_call_of_the_same_c(scara):
    # Same generated source, same Makefile flags: the results must be bit-identical to the ctypes
    # path (which tests/test_codegen_scara.py checks against the symbolic model at 1e-12).
    q, v, tau = (x[0] for x in states(1))
    M, C, g = scara.dynamics(q, v)
    (M_ref, C_ref, g_ref), status = NativeFunction("scara_dynamics")(q, v)
    assert status == "SYMREP_OK"
    assert M.shape == (2, 2) and C.shape == (2, 2) and g.shape == (2,)
    np.testing.assert_array_equal(M, M_ref)
    np.testing.assert_array_equal(C, C_ref)
    np.testing.assert_array_equal(g, g_ref.reshape(2))
    np.testing.assert_array_equal(scara.mass_matrix(q), M_ref)
    a = scara.forward_dynamics(q, v, tau)
    (a_ref,), _ = NativeFunction("scara_forward_dynamics")(q, v, tau)
    np.testing.assert_array_equal(a, a_ref.reshape(2))


def test_lists_strided_views_and_keywords_are_accepted(scara):
    q, v, _ = (x[0] for x in states(1))
    expected = scara.coriolis_matrix(q, v)
    wide = np.zeros((2, 2))
    wide[:, 0] = q
    np.testing.assert_array_equal(scara.coriolis_matrix(list(q), v=v), expected)
    np.testing.assert_array_equal(scara.coriolis_matrix(v=v, q=wide[:, 0]), expected)


def test_batch_rows_equal_single_calls(scara):
    Q, V, T = states(37)
    M, C, g = scara.dynamics(Q, V)
    A = scara.forward_dynamics(Q, V, T)
    assert M.shape == (37, 2, 2) and C.shape == (37, 2, 2) and g.shape == (37, 2) and A.shape == (37, 2)
    for i in range(37):
        for got, want in zip((M[i], C[i], g[i]), scara.dynamics(Q[i], V[i])):
            np.testing.assert_array_equal(got, want)
        np.testing.assert_array_equal(A[i], scara.forward_dynamics(Q[i], V[i], T[i]))
    assert scara.mass_matrix(np.zeros((0, 2))).shape == (0, 2, 2)


def test_out_buffers_are_filled_and_returned(scara):
    q, v, _ = (x[0] for x in states(1))
    out = (np.empty((2, 2)), np.empty((2, 2)), np.empty(2))
    result = scara.dynamics(q, v, out=out)
    assert all(r is o for r, o in zip(result, out))
    for got, want in zip(out, scara.dynamics(q, v)):
        np.testing.assert_array_equal(got, want)
    M = np.empty((2, 2))
    assert scara.mass_matrix(q, out=M) is M
    batch = np.empty((5, 2, 2))
    Q = states(5)[0]
    assert scara.mass_matrix(Q, out=(batch,)) is batch
    np.testing.assert_array_equal(batch, scara.mass_matrix(Q))


@pytest.mark.parametrize("shape, message", [
    ((3,), r"scara_mass_matrix: input 'q' must have shape \(2,\) or \(N, 2\); got \(3,\)"),
    ((2, 1), r"input 'q' must have shape \(2,\) or \(N, 2\); got \(2, 1\)"),
    ((4, 2, 2), r"got \(4, 2, 2\)"),
])
def test_a_wrong_input_shape_names_the_port_and_the_expected_shape(scara, shape, message):
    with pytest.raises(ValueError, match=message):
        scara.mass_matrix(np.zeros(shape))


def test_bad_out_buffers_and_arguments_are_rejected(scara):
    q = np.zeros(2)
    with pytest.raises(ValueError, match=r"out 'M' must be a writable C-contiguous float64 array of shape \(2, 2\)"):
        scara.mass_matrix(q, out=np.empty((2, 2), dtype=np.float32))
    with pytest.raises(ValueError, match=r"out 'M' .* shape \(N, 2, 2\) \(N = 3\)"):
        scara.mass_matrix(np.zeros((3, 2)), out=np.empty((2, 2, 2)))
    with pytest.raises(ValueError, match=r"out 'M' .* shape \(2, 2\)"):
        scara.mass_matrix(q, out=np.empty((2, 4))[:, ::2])
    readonly = np.empty((2, 2))
    readonly.flags.writeable = False
    with pytest.raises(ValueError, match="writable"):
        scara.mass_matrix(q, out=readonly)
    with pytest.raises(ValueError, match="out must be a tuple of 3 arrays"):
        scara.dynamics(q, q, out=np.empty((2, 2)))
    overlapping = np.empty(4)
    with pytest.raises(ValueError, match="out buffer 'tau_f' overlaps input 'v'"):
        scara.friction(overlapping[:2], out=overlapping[:2])
    with pytest.raises(ValueError, match="must share one leading batch axis"):
        scara.coriolis_matrix(np.zeros((3, 2)), np.zeros((4, 2)))
    with pytest.raises(TypeError, match="missing input 'v'"):
        scara.coriolis_matrix(q)
    with pytest.raises(TypeError, match="takes 1 inputs"):
        scara.mass_matrix(q, q)
    with pytest.raises(TypeError, match="unexpected keyword argument 'x'"):
        scara.mass_matrix(q, x=q)
    with pytest.raises(ValueError, match="could not convert|must have shape"):
        scara.mass_matrix(["a", "b"])


def test_a_non_ok_status_raises_status_error_with_function_status_and_inputs(scara):
    q = np.array([0.1, np.nan])
    with pytest.raises(StatusError) as caught:
        scara.mass_matrix(q)
    error = caught.value
    assert isinstance(error, symrep.StatusError) and isinstance(error, symrep.SymrepError)
    assert (error.function, error.status, error.code, error.index) == ("scara_mass_matrix",
                                                                      "SYMREP_ERR_NONFINITE_INPUT", 1, None)
    assert list(error.inputs) == ["q"]
    np.testing.assert_array_equal(error.inputs["q"], q)
    assert str(error).startswith("scara_mass_matrix: SYMREP_ERR_NONFINITE_INPUT (an input element is NaN")
    assert "q=[0.1, nan]" in str(error)


def test_a_failing_batch_row_is_named_and_earlier_rows_are_written(scara):
    Q, V, T = states(6)
    Q[3, 0] = np.inf
    out = np.full((6, 2), -7.0)
    with pytest.raises(StatusError, match="at batch index 3") as caught:
        scara.forward_dynamics(Q, V, T, out=out)
    assert caught.value.index == 3 and caught.value.status == "SYMREP_ERR_NONFINITE_INPUT"
    np.testing.assert_array_equal(caught.value.inputs["q"], Q[3])
    np.testing.assert_array_equal(out[:3], scara.forward_dynamics(Q[:3], V[:3], T[:3]))
    assert (out[3:] == -7.0).all()


def test_a_status_array_collects_every_row_instead_of_raising(scara):
    Q, V, T = states(6)
    Q[1, 1] = np.nan
    Q[4, 0] = np.nan
    status = np.full(6, -1, dtype=np.int32)
    out = np.full((6, 2), -7.0)
    scara.forward_dynamics(Q, V, T, out=out, status=status)
    assert status.tolist() == [0, 1, 0, 0, 1, 0]
    assert (out[[1, 4]] == -7.0).all()
    good = [0, 2, 3, 5]
    np.testing.assert_array_equal(out[good], scara.forward_dynamics(Q[good], V[good], T[good]))
    single = np.full((), -1, dtype=np.int32)
    scara.mass_matrix(np.array([np.nan, 0.0]), status=single)
    assert int(single) == 1
    with pytest.raises(ValueError, match=r"status must be a writable C-contiguous int32 array of shape \(N,\)"):
        scara.mass_matrix(Q, status=np.zeros(6))


def test_the_batch_loop_releases_the_gil(scara):
    # A thread that wakes from a 5 ms sleep needs the GIL to record its time. If the batch loop held
    # the GIL, the record could only happen as the call returns (the GIL is handed over at the first
    # bytecode after it); with the GIL released it happens near the start of the loop. The batch is
    # sized to last about 0.2 s, so "in the first half of the call" separates the two cleanly.
    q, v, tau = states(1)
    probe = 20_000
    start = time.perf_counter()
    scara.forward_dynamics(*(np.repeat(x, probe, axis=0) for x in (q, v, tau)))
    per_row = (time.perf_counter() - start) / probe
    n = int(min(3_000_000, max(probe, 0.2 / per_row)))
    Q, V, T = (np.repeat(x, n, axis=0) for x in (q, v, tau))
    woke = []
    sleeper = threading.Thread(target=lambda: (time.sleep(0.005), woke.append(time.perf_counter())))
    called = time.perf_counter()
    sleeper.start()
    scara.forward_dynamics(Q, V, T)
    returned = time.perf_counter()
    sleeper.join()
    assert woke[0] - called < (returned - called) / 2


def test_threads_split_a_batch_with_results_identical_to_one_loop(scara):
    # every row is evaluated by the same C function on its own inputs, so any split must give the
    # single-thread loop's bits; 10 007 rows split unevenly (prime) and over more threads than CPUs
    Q, V, T = states(10_007)
    one = scara.dynamics(Q, V, threads=1)
    for threads in (None, 2, 3, 64):
        for got, want in zip(scara.dynamics(Q, V, threads=threads), one):
            np.testing.assert_array_equal(got, want)
    out = np.full((10_007, 2), -7.0)
    scara.forward_dynamics(Q, V, T, out=out, threads=5)
    np.testing.assert_array_equal(out, scara.forward_dynamics(Q, V, T, threads=1))
    np.testing.assert_array_equal(scara.mass_matrix(Q[:300], threads=8), one[0][:300])   # > blocks
    assert scara.mass_matrix(np.zeros((0, 2)), threads=4).shape == (0, 2, 2)


def test_the_default_thread_count_follows_the_cpus_and_the_batch_size(scara):
    from symrep.runtime.extension import BLOCK_ROWS, MAX_THREADS, MIN_ROWS_PER_THREAD

    cpus = min(len(os.sched_getaffinity(0)), MAX_THREADS)
    assert scara.batch_threads(0) == 1 and scara.batch_threads(MIN_ROWS_PER_THREAD - 1) == 1
    assert scara.batch_threads(10_000) == max(1, min(cpus, 10_000 // MIN_ROWS_PER_THREAD))
    assert scara.batch_threads(10**9) == cpus
    # threads= is honoured up to one thread per block of BLOCK_ROWS rows
    assert scara.batch_threads(4 * BLOCK_ROWS, threads=4) == 4 == scara.batch_threads(10**6, threads=4)
    assert scara.batch_threads(2 * BLOCK_ROWS + 1, threads=4) == 3 and scara.batch_threads(3, threads=4) == 1


@pytest.mark.parametrize("threads", [1, 2, 4])
def test_a_threaded_batch_raises_for_its_lowest_failing_row(scara, threads):
    # failures in the first, a middle and the last chunk of every split: whichever thread finishes
    # first, the error is the single-thread one, for the lowest row
    Q, V, T = states(9_000)
    Q[8_990, 0] = np.nan
    V[4_700, 1] = np.inf
    Q[2_300, 1] = np.nan
    for _ in range(20):      # the threads' timing differs from run to run; the error must not
        out = np.full((9_000, 2), -7.0)
        with pytest.raises(StatusError, match="at batch index 2300") as caught:
            scara.forward_dynamics(Q, V, T, out=out, threads=threads)
        assert caught.value.index == 2_300 and caught.value.status == "SYMREP_ERR_NONFINITE_INPUT"
    np.testing.assert_array_equal(caught.value.inputs["q"], Q[2_300])
    np.testing.assert_array_equal(out[:2_300], scara.forward_dynamics(Q[:2_300], V[:2_300], T[:2_300]))
    assert (out[2_300] == -7.0).all() and (out[4_700] == -7.0).all() and (out[8_990] == -7.0).all()
    status = np.full(9_000, -1, dtype=np.int32)
    scara.forward_dynamics(Q, V, T, status=status, threads=threads)
    assert np.flatnonzero(status).tolist() == [2_300, 4_700, 8_990]


@pytest.mark.parametrize("threads", [0, -1, 65, 2**70, 2.0, "2", True])
def test_a_bad_threads_value_names_the_argument_and_the_range(scara, threads):
    message = r"scara_mass_matrix: threads must be an integer from 1 to 64 \(or None for the default\); got "
    with pytest.raises(ValueError, match=message):
        scara.mass_matrix(np.zeros((5, 2)), threads=threads)
    with pytest.raises(ValueError, match=message):
        scara.mass_matrix(np.zeros(2), threads=threads)
    with pytest.raises(ValueError, match="batch_threads: threads must be an integer from 1 to 64"):
        scara.batch_threads(5, threads=threads)


def test_a_second_compile_reuses_the_cached_build(scara, cache):
    built = sorted(scara.folder.glob("_symrep_*.so"))
    assert len(built) == 1
    stamp = built[0].stat().st_mtime_ns
    again = symrep.compile(symrep.load("scara"), cache_dir=cache)
    assert again.folder == scara.folder and built[0].stat().st_mtime_ns == stamp
    assert [p.name for p in (cache / "compiled").iterdir()] == [scara.folder.name]


def test_a_failing_build_raises_with_the_compiler_output_and_leaves_no_entry(tmp_path, monkeypatch):
    monkeypatch.setenv("CC", "false")    # a compiler that always fails (and changes the cache key)
    with pytest.raises(symrep.SymrepError, match="failed"):
        symrep.compile("scara", cache_dir=tmp_path)
    assert list((tmp_path / "compiled").iterdir()) == []


def test_an_invalid_model_raises_model_error(tmp_path):
    with pytest.raises(symrep.ModelError, match="model: must be one of"):
        symrep.compile("no_such_model", cache_dir=tmp_path)


def test_a_urdf_path_compiles_like_a_toml_model(cache):
    # the serial-robot route (numbers folded) through the same extension; pinocchio is the oracle
    from symrep.oracles.pinocchio_serial_chain import PinocchioDynamics

    urdf = Path(__file__).resolve().parent / "data" / "tilted_arm.urdf"
    arm, oracle = symrep.compile(urdf, cache_dir=cache), PinocchioDynamics(symrep.load(urdf))
    q, v, a = RNG.uniform(-3, 3, (3, 3))
    tau, expected = arm.inverse_dynamics(q, v, a), oracle.inverse_dynamics(q, v, a)
    assert np.max(np.abs(tau - expected)) <= 1e-12 * np.max(np.abs(expected))
    assert np.max(np.abs(arm.mass_matrix(q) - oracle.M(q))) <= 1e-12 * np.max(np.abs(oracle.M(q)))


def test_status_meaning_of_singular_reads_as_the_failure():
    from symrep.codegen.status import BY_NAME

    assert "must be nonzero" in BY_NAME["SYMREP_ERR_SINGULAR"].meaning


def test_importing_symrep_imports_no_heavy_dependency():
    code = ("import sys, symrep; symrep.__version__; symrep.__all__; "
            "print(sorted(m for m in ('casadi', 'sympy', 'numpy', 'pinocchio', 'jinja2') if m in sys.modules))")
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert result.stdout.strip() == "[]"
