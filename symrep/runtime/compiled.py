"""``symrep.compile(model)``: derive, emit and build a model's C once, then call it from Python.

The emitted tree is rendered in memory (the ``symrep emit`` machinery); its bytes, the extension
template and the toolchain identify a cache folder ``<cache>/compiled/<sha256>``, where the tree is
written, built with its own Makefile and linked into a CPython extension. A second ``compile`` of
the same model file (same path and content) in the same process reuses the rendered tree; a later
process derives it again, finds the folder and only imports the extension. The folder is assembled
under a temporary name and renamed into place, so a failed or concurrent build never leaves a
half-built entry.
"""

import hashlib
import os
import shutil
import sysconfig
import tempfile
from pathlib import Path

from symrep.codegen.emit import render_tree
from symrep.codegen.files import write_tree
from symrep.errors import SymrepError
from symrep.kinds import emission_units, model_reference
from symrep.models.loading import resolve_model_path
from symrep.runtime.extension import build_extension, build_signature, extension_source, load_extension, method_name
from symrep.runtime.native import function_entries

_RENDERED = {}   # _model_key -> (rendered files, model name, origin): derive once per process
_LOADED = {}     # built module path -> imported extension module


def cache_root():
    """The cache folder: ``$SYMREP_CACHE``, else ``$XDG_CACHE_HOME/symrep``, else ``~/.cache/symrep``."""
    if os.environ.get("SYMREP_CACHE"):
        return Path(os.environ["SYMREP_CACHE"])
    base = os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache"
    return Path(base) / "symrep"


def source_hash(files):
    """SHA-256 of the emitted files (sorted by path) and of :func:`build_signature`."""
    digest = hashlib.sha256()
    for path in sorted(files):
        data = files[path].encode() if isinstance(files[path], str) else files[path]
        digest.update(f"{path}\0{len(data)}\0".encode())
        digest.update(data)
    digest.update(build_signature().encode())
    return digest.hexdigest()


class CompiledModel:
    """The generated C functions of one model, callable with numpy arrays.

    Each function is an attribute named like the C function without the ``<model>_`` prefix (e.g.
    ``scara_dynamics`` is ``dynamics``); see docs/python_api.md for the calling convention.

    Attributes
    ----------
    model : str
        The model's name.
    folder : pathlib.Path
        The cache folder holding the emitted tree and the built extension.
    functions : dict of str to dict
        Method name -> its manifest record (ports, shapes, units, docs).
    batch_threads : callable
        ``batch_threads(n, threads=None)``: the number of threads a batch of ``n`` rows uses, by
        default or with ``threads=`` given (validated as the functions validate it).
    """

    def __init__(self, model, folder, module, entries):
        self.model, self.folder = model, Path(folder)
        self.functions = {method_name(e, model): e for e in entries}
        self.batch_threads = module.batch_threads
        for method in self.functions:
            if method in ("model", "folder", "functions", "batch_threads"):
                raise SymrepError(f"{model}: generated function {method!r} clashes with an attribute")
            # The builtin itself, not a wrapper: attribute lookup is the only Python-level cost.
            setattr(self, method, getattr(module, method))

    def __repr__(self):
        return f"<CompiledModel {self.model!r}: {', '.join(self.functions)}>"


def compile(model, cache_dir=None):  # noqa: A001 - the public name the API documents
    """Derive ``model``, emit its C and build (or reuse) a Python extension calling it.

    Parameters
    ----------
    model : str, pathlib.Path or model object
        A shipped model name (``"scara"``), a path to a TOML (or URDF) model file, or a model from
        :func:`symrep.load`.
    cache_dir : str or pathlib.Path, optional
        Cache folder (default :func:`cache_root`).

    Returns
    -------
    CompiledModel
        Its methods call the generated functions, e.g. ``dynamics(q, v) -> (M, C, g)``.

    Raises
    ------
    symrep.errors.ModelError
        If the model is invalid.
    symrep.errors.SymrepError
        If the C compiler fails (the message carries its output).

    Examples
    --------
    >>> import numpy as np, symrep
    >>> dyn = symrep.compile("scara")
    >>> M, C, g = dyn.dynamics(np.zeros(2), np.zeros(2))
    >>> M.shape, C.shape, g.shape
    ((2, 2), (2, 2), (2,))
    >>> bool(np.allclose(M, dyn.mass_matrix(np.zeros(2)), rtol=0, atol=0))
    True
    >>> dyn.mass_matrix(np.zeros((5, 2))).shape     # a leading batch axis
    (5, 2, 2)
    """
    reference = model_reference(model)
    key = _model_key(reference)
    if key not in _RENDERED:
        units = emission_units(reference)
        _RENDERED[key] = (render_tree(units), units[0].model, units[0].origin)
    files, name, origin = _RENDERED[key]
    digest = source_hash(files)
    root = Path(cache_dir) if cache_dir is not None else cache_root()
    folder = root / "compiled" / digest
    module_name = f"_symrep_{digest[:24]}"
    path = folder / f"{module_name}{sysconfig.get_config_var('EXT_SUFFIX')}"
    if str(path) not in _LOADED:
        if not path.is_file():
            _build(root, folder, files, module_name, name, origin)
        _LOADED[str(path)] = load_extension(path, module_name)
    # The stateless functions (manifest ``functions`` and unit solver groups); stateful controllers
    # with a state struct are not wrapped.
    entries = list(function_entries(folder).values())
    return CompiledModel(name, folder, _LOADED[str(path)], entries)


def _model_key(reference):
    """In-process memo key of a model's rendered tree: its file's resolved path and content hash
    (an edited model file is derived again)."""
    path = resolve_model_path(reference).resolve()
    return str(path), hashlib.sha256(path.read_bytes()).hexdigest()


def _build(root, folder, files, module_name, model_name, origin):
    """Assemble ``folder`` under a temporary name, then rename it into place."""
    (root / "compiled").mkdir(parents=True, exist_ok=True)
    scratch = Path(tempfile.mkdtemp(prefix=f".{folder.name[:12]}-", dir=root / "compiled"))
    try:
        write_tree(files, scratch)
        entries = list(function_entries(scratch).values())
        headers = [p[len("c/"):] for p in files if p.startswith("c/") and p.endswith(".h")]
        build_extension(scratch, module_name, extension_source(module_name, entries, headers, model_name, origin))
        try:
            os.rename(scratch, folder)
        except OSError:
            if not folder.is_dir():   # not a concurrent build of the same sources: a real failure
                raise
    finally:
        if scratch.exists():
            shutil.rmtree(scratch, ignore_errors=True)
