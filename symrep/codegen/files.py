"""Atomic writing of a generated tree: everything is rendered in memory first, then each file is
written to a temporary sibling and renamed into place, so an interrupted or failed emit never leaves
a half-written file."""

import os
import tempfile
from pathlib import Path

# Sub-folders of the output tree that symrep owns; stale files there are removed on emit.
OWNED = ("c", "casadi", "target")


def write_atomically(path, data):
    """Write ``data`` (bytes or str) to ``path`` via a temporary file and ``os.replace``."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    if isinstance(data, str):
        data = data.encode("utf-8")
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as handle:
            handle.write(data)
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def write_tree(files, out_dir):
    """Write ``{relative path: bytes|str}`` under ``out_dir``; drop stale files in owned folders.

    Returns the list of removed stale paths.
    """
    out_dir = Path(out_dir)
    for relative, data in sorted(files.items()):
        write_atomically(out_dir / relative, data)
    removed = []
    for folder in OWNED:
        for existing in sorted((out_dir / folder).rglob("*")) if (out_dir / folder).is_dir() else []:
            relative = existing.relative_to(out_dir).as_posix()
            if existing.is_file() and relative not in files:
                existing.unlink()
                removed.append(relative)
    return removed


def read_tree(out_dir):
    """``{relative path: bytes}`` of the generated files under ``out_dir`` (build/ excluded)."""
    out_dir = Path(out_dir)
    result = {}
    for path in sorted(out_dir.rglob("*")):
        relative = path.relative_to(out_dir).as_posix()
        if path.is_file() and not relative.startswith("build/"):
            result[relative] = path.read_bytes()
    return result
