"""Find and load model files: a shipped name (``scara``) or a path to the user's own TOML."""

import tomllib
from pathlib import Path

from symrep.errors import ModelError

DATA_DIR = Path(__file__).with_name("data")


def _parsers():
    # Imported lazily so that adding a model kind touches only this table.
    from symrep.models.serial_chain import parse_serial_chain
    from symrep.models.nonlinear_class import parse_nonlinear_class
    from symrep.models.motion_simulator import parse_motion_simulator
    from symrep.models.platform_mechanism import parse_platform_mechanism

    return {"serial_chain": parse_serial_chain, "nonlinear_class": parse_nonlinear_class,
            "motion_simulator": parse_motion_simulator, "platform_mechanism": parse_platform_mechanism}


def available_models():
    """Names of the model files shipped with symrep, sorted."""
    return sorted(p.stem for p in DATA_DIR.glob("*.toml"))


def resolve_model_path(name_or_path):
    """Return the TOML path for a shipped model name or an existing file path.

    Raises
    ------
    ModelError
        If it is neither a shipped model nor a readable ``.toml`` file.
    """
    candidate = Path(name_or_path)
    if candidate.suffix == ".toml" or candidate.exists():
        if not candidate.is_file():
            raise ModelError("model", "must be a shipped model name or an existing .toml file", str(name_or_path))
        return candidate
    shipped = DATA_DIR / f"{name_or_path}.toml"
    if shipped.is_file():
        return shipped
    raise ModelError("model", f"must be one of {available_models()} or a path to a .toml file", str(name_or_path))


def read_document(name_or_path):
    """Parse a model's TOML into a dict; returns ``(document, path)``."""
    path = resolve_model_path(name_or_path)
    try:
        with open(path, "rb") as handle:
            return tomllib.load(handle), path
    except tomllib.TOMLDecodeError as exc:
        raise ModelError("file", f"must be valid TOML ({exc})", None, str(path)) from exc


def load_model(name_or_path):
    """Load and validate a model; the ``[model] kind`` field selects its parser.

    Parameters
    ----------
    name_or_path : str or Path
        A shipped model name (see :func:`available_models`) or a path to a TOML file.

    Returns
    -------
    object
        The validated model description, e.g. :class:`symrep.models.serial_chain.SerialChain`.
    """
    document, path = read_document(name_or_path)
    model = document.get("model")
    if not isinstance(model, dict):
        raise ModelError("model", "is required: a [model] table with name, kind, ...", None, str(path))
    kind = model.get("kind")
    parsers = _parsers()
    if kind not in parsers:
        raise ModelError("model.kind", f"must be one of {sorted(parsers)}", kind, str(path))
    return parsers[kind](document, str(path))
