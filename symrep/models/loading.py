"""Find and load model files: a shipped name (``scara``) or a path to the user's own TOML."""

import tomllib
from pathlib import Path

from symrep.errors import ModelError

DATA_DIR = Path(__file__).with_name("data")
# Applications ship their models as TOML files under symrep/apps/<app>/models/ (found by this
# layout convention, without importing the applications).
APPS_DIR = Path(__file__).resolve().parents[1] / "apps"


def _parsers():
    # Imported lazily so that adding a model kind touches only this table.
    from symrep.models.serial_chain import parse_serial_chain
    from symrep.models.nonlinear_class import parse_nonlinear_class
    from symrep.models.motion_simulator import parse_motion_simulator
    from symrep.models.platform_mechanism import parse_platform_mechanism

    return {"serial_chain": parse_serial_chain, "nonlinear_class": parse_nonlinear_class,
            "motion_simulator": parse_motion_simulator, "platform_mechanism": parse_platform_mechanism}


def shipped_model_files():
    """``{name: path}`` of every model file shipped with symrep (core data and applications)."""
    paths = sorted(DATA_DIR.glob("*.toml")) + sorted(APPS_DIR.glob("*/models/*.toml"))
    files = {}
    for path in paths:
        if path.stem in files:
            raise ModelError("model", f"shipped name must be unique (also {files[path.stem]})", path.stem, str(path))
        files[path.stem] = path
    return files


def available_models():
    """Names of the model files shipped with symrep, sorted."""
    return sorted(shipped_model_files())


MAX_FILE_BYTES = 1_000_000   # a model file is small; a larger one is refused before parsing
MODEL_SUFFIXES = (".toml", ".urdf")   # a URDF is read by pinocchio (symrep.models.urdf_import)


def resolve_model_path(name_or_path):
    """Return the TOML path for a shipped model name or an existing file path.

    Raises
    ------
    ModelError
        If it is neither a shipped model nor a readable ``.toml`` file.
    """
    shown = str(name_or_path)[:200]
    try:
        candidate = Path(name_or_path)
        given = candidate.suffix in MODEL_SUFFIXES or candidate.exists()
        shipped = None if given else shipped_model_files().get(str(name_or_path))
        found = candidate.is_file() if given else shipped is not None
    except (OSError, ValueError, TypeError) as exc:   # NUL in the name, name too long, ...
        raise ModelError("model", f"must be a shipped model name or a readable .toml or .urdf file "
                         f"({type(exc).__name__})", shown) from None
    if given and not found:
        raise ModelError("model", "must be a shipped model name or an existing .toml file (or .urdf)", shown)
    if given:
        return candidate
    if found:
        return shipped
    raise ModelError("model", f"must be one of {available_models()} or a path to a .toml or .urdf file", shown)


def read_document(name_or_path):
    """Parse a model's TOML into a dict; returns ``(document, path)``.

    Every failure of reading or decoding (unreadable file, larger than :data:`MAX_FILE_BYTES`,
    not UTF-8, invalid TOML, an integer too long to convert, nesting too deep) is a
    :class:`ModelError` naming the file.
    """
    path = resolve_model_path(name_or_path)
    try:
        with open(path, "rb") as handle:
            data = handle.read(MAX_FILE_BYTES + 1)
    except OSError as exc:
        raise ModelError("file", f"must be readable ({exc.strerror or type(exc).__name__})", None,
                         str(path)) from None
    if len(data) > MAX_FILE_BYTES:
        raise ModelError("file", f"must be at most {MAX_FILE_BYTES} bytes", None, str(path))
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise ModelError("file", f"must be UTF-8 text (invalid byte at offset {exc.start})", None,
                         str(path)) from None
    try:
        return tomllib.loads(text), path
    except tomllib.TOMLDecodeError as exc:
        raise ModelError("file", f"must be valid TOML ({exc})", None, str(path)) from None
    except ValueError as exc:   # e.g. an integer literal beyond Python's digit limit
        raise ModelError("file", f"must be valid TOML with numbers of at most 4300 digits ({exc})"[:300],
                         None, str(path)) from None
    except (RecursionError, MemoryError):
        raise ModelError("file", "must be valid TOML without deeply nested arrays or tables", None,
                         str(path)) from None


def parse_document(document, path):
    """Validate a parsed TOML ``document`` read from ``path``; the ``[model] kind`` picks the parser.

    Raises
    ------
    ModelError
        Carrying every problem found (see :class:`symrep.models.fields.Problems`).
    """
    model = document.get("model")
    if not isinstance(model, dict):
        raise ModelError("model", "is required: a [model] table with name, kind, ...", None, str(path))
    kind = model.get("kind")
    parsers = _parsers()
    if not isinstance(kind, str) or kind not in parsers:
        raise ModelError("model.kind", f"must be one of {sorted(parsers)}", kind, str(path))
    return parsers[kind](document, str(path))


def load_model(name_or_path):
    """Load and validate a model; the ``[model] kind`` field selects its parser.

    Parameters
    ----------
    name_or_path : str or Path
        A shipped model name (see :func:`available_models`), a path to a TOML file, or a path
        to a URDF file (imported with the defaults of :func:`symrep.models.urdf_import.urdf_document`).

    Returns
    -------
    object
        The validated model description, e.g. :class:`symrep.models.serial_chain.SerialChain`.

    Raises
    ------
    ModelError
        For any problem of the file (never another exception); ``errors`` lists them all.
    """
    path = resolve_model_path(name_or_path)
    if path.suffix == ".urdf":     # a URDF is a serial chain read by pinocchio
        from symrep.models.urdf_import import load_urdf

        return load_urdf(path)
    document, path = read_document(path)
    return parse_document(document, path)
