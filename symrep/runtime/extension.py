"""Build a CPython extension module that calls the generated C functions of one emitted tree.

The module's C comes from ``templates/python/extension.c.jinja``; it is compiled with the system C
compiler against this interpreter's headers and numpy's, and linked with the tree's static
``build/libsymrep.a`` (built by the tree's own Makefile, i.e. with the flags a C user gets).
"""

import importlib.util
import os
import re
import subprocess
import sys
import sysconfig
from pathlib import Path

import numpy as np

from symrep import __version__
from symrep.codegen.c_strings import c_string_literal
from symrep.codegen.templates import TEMPLATE_DIR, render
from symrep.errors import SymrepError

TEMPLATE = "python/extension.c.jinja"
_IDENTIFIER = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")
# C99 for the generated library (its Makefile); the extension includes Python.h, which needs C11 on
# 3.11+ for static_assert, so it is compiled as C11 with the same warnings-as-errors.
# -pthread: batches are split across POSIX threads (the template's run_batch).
EXTENSION_CFLAGS = ("-std=c11", "-O2", "-fPIC", "-shared", "-pthread", "-Wall", "-Wextra", "-Werror")
# The valid range of threads= is 1..MAX_THREADS; by default a batch gets one thread per CPU the
# process may use (at most MAX_THREADS) but never fewer than MIN_ROWS_PER_THREAD rows per thread,
# below which starting a thread costs more than its share of the loop (docs/python_api.md).
MAX_THREADS = 64
MIN_ROWS_PER_THREAD = 2048
# Threads take rows from a shared batch BLOCK_ROWS at a time (a late thread takes fewer blocks, a
# preempted one holds up at most one); a batch gets at most one thread per block.
BLOCK_ROWS = 128


def compiler():
    """The C compiler command: ``$CC`` or ``cc``."""
    return os.environ.get("CC", "cc")


def build_signature():
    """Everything besides the emitted sources that changes the built module (part of the cache key)."""
    return "\n".join([__version__, (TEMPLATE_DIR / TEMPLATE).read_text(), compiler(), *EXTENSION_CFLAGS,
                      f"threads {MAX_THREADS} {MIN_ROWS_PER_THREAD} {BLOCK_ROWS}", sys.version, np.__version__,
                      sysconfig.get_config_var("EXT_SUFFIX") or ""])


def _port_context(port):
    rows, cols = port["shape"]
    dims = (rows,) if cols == 1 else (rows, cols)
    core = f"({rows},)" if cols == 1 else f"({rows}, {cols})"
    batch = f"(N, {rows})" if cols == 1 else f"(N, {rows}, {cols})"
    return {"name": _identifier(port["name"]), "ndim": len(dims), "dims": (rows, cols), "size": rows * cols,
            "shape": core, "batch_shape": batch}


def _identifier(name):
    if not _IDENTIFIER.match(name):
        raise SymrepError(f"generated name {name!r} is not a C identifier")
    return name


def method_name(entry, model_name):
    """The Python name of a generated function: its C name without the ``<model>_`` prefix."""
    prefix = f"{model_name}_"
    name = entry["name"]
    return name[len(prefix):] if name.startswith(prefix) and len(name) > len(prefix) else name


def docstring(method, entry):
    """The method's docstring: text signature (for ``inspect``), summary and ports with units."""
    inputs = [p["name"] for p in entry["inputs"]]
    lines = [f"{method}($module, {', '.join(inputs)}, *, out=None, status=None, threads=None)", "--", "",
             entry["doc"], "", f"Calls the generated C function ``{entry['c_symbol']}``.", "",
             "Parameters", "----------"]
    for port in entry["inputs"]:
        shape = _port_context(port)
        lines += [f"{port['name']} : array_like, shape {shape['shape']} or {shape['batch_shape']}",
                  f"    {port['description']} [{port['unit']}]."]
    lines += ["out : ndarray or tuple of ndarray, optional",
              "    Caller-owned float64 C-contiguous outputs of the result shapes.",
              "status : ndarray of int32, optional",
              "    Receives the status per state instead of raising StatusError.",
              "threads : int, optional",
              f"    Threads for a batch, 1 to {MAX_THREADS} (default: one per CPU the process may use,",
              f"    at most one per {MIN_ROWS_PER_THREAD} rows; a single state runs on the calling thread).", "",
              "Returns", "-------"]
    for port in entry["outputs"]:
        shape = _port_context(port)
        lines += [f"{port['name']} : ndarray, shape {shape['shape']} (or {shape['batch_shape']})",
                  f"    {port['description']} [{port['unit']}]."]
    return "\n".join(lines)


def extension_source(module, entries, headers, model_name, origin):
    """C source of the extension ``module`` wrapping ``entries`` (manifest function records)."""
    functions = []
    for entry in entries:
        method = _identifier(method_name(entry, model_name))
        functions.append({"method": method, "c_symbol": _identifier(entry["c_symbol"]),
                          "inputs": [_port_context(p) for p in entry["inputs"]],
                          "outputs": [_port_context(p) for p in entry["outputs"]],
                          "doc_literal": c_string_literal(docstring(method, entry))})
    max_ports = max([1] + [max(len(f["inputs"]), len(f["outputs"])) for f in functions])
    return render(TEMPLATE, module=_identifier(module), version=__version__,
                  origin=origin,
                  headers=sorted(headers), functions=functions, max_ports=max_ports,
                  max_threads=MAX_THREADS, min_rows_per_thread=MIN_ROWS_PER_THREAD, block_rows=BLOCK_ROWS,
                  module_doc_literal=c_string_literal(f"Generated C functions of {origin}."))


def build_extension(tree, module, source):
    """Write ``source`` into ``tree``, build ``tree/build/libsymrep.a`` and link the extension.

    Returns the path of the built module file. Raises :class:`SymrepError` with the compiler's output
    when a step fails.
    """
    tree = Path(tree)
    c_file = tree / f"{module}.c"
    c_file.write_text(source)
    _run(["make", "-s", "-C", str(tree), "build/libsymrep.a"], "building the generated C library")
    target = tree / f"{module}{sysconfig.get_config_var('EXT_SUFFIX')}"
    _run([compiler(), *EXTENSION_CFLAGS, f"-I{sysconfig.get_paths()['include']}", f"-I{np.get_include()}",
          f"-I{tree / 'c'}", str(c_file), str(tree / "build" / "libsymrep.a"), "-lm", "-o", str(target)],
         "compiling the Python extension")
    return target


def load_extension(path, module):
    """Import the built extension file ``path`` as ``module``."""
    spec = importlib.util.spec_from_file_location(module, path)
    loaded = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(loaded)
    return loaded


def _run(command, what):
    result = subprocess.run(command, capture_output=True, text=True)
    if result.returncode != 0:
        raise SymrepError(f"{what} failed ({' '.join(command)}):\n{result.stdout}{result.stderr}")
