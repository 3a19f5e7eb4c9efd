"""Writing a generated tree into a folder that may hold the user's own files.

Rules (issue 9, item 5)
-----------------------
* symrep owns only the files listed in the folder's own symrep ``manifest.json`` (its ``files``
  list; a manifest from before that list existed is read by the paths it names, see
  :func:`owned_files`). Only those are ever replaced or removed.
* A folder that exists, is not empty and has no symrep manifest is refused, unless ``force``;
  even then no file symrep did not write is removed or overwritten (a clash is refused).
* Everything that can fail for the user's reasons is checked before any rendering starts
  (:func:`output_folder`): ``out`` is a file, its parent is missing or not a folder, the place is
  not writable (``/proc``, a read-only mount). The check is the real thing: the staging folder is
  created there, not guessed from permission bits (root passes every ``os.access``).
* Two emits into one folder at once: the second refuses with a clear message. The lock is
  ``fcntl.flock`` on a sibling file ``.NAME.symrep-lock`` (a sibling, since the folder itself is
  replaced); after locking, the lock file's inode is compared with the path's, so unlinking it on
  release cannot let two processes hold two different lock files.

The swap
--------
The new tree is written in full into a sibling staging folder ``.NAME.symrep-new-XXXX`` (same
file system, so renames are atomic). Then:

1. every file of the old folder that symrep does not own (and the ``build/`` output of make) is
   **hard-linked** into the staging folder at the same relative path (copied when the file
   system refuses hard links). The old folder is not modified, so a kill here loses nothing;
2. ``rename(out, .NAME.symrep-old-XXXX)`` then ``rename(staging, out)``;
3. the backup is removed (the user's files survive through their second link).

A process killed at any point leaves either the old tree at ``out`` or the new one, plus
siblings named as above. The next emit (holding the lock, so no live emit owns them) recovers:
if ``out`` is missing and a backup exists (killed between the two renames of step 2), the backup
is renamed back; then every staging and backup sibling is removed. On an exception or
KeyboardInterrupt in this process the same cleanup runs at once, so nothing is left behind.
"""

import errno
import fcntl
import json
import os
import shutil
import stat
import tempfile
from contextlib import contextmanager
from pathlib import Path

from symrep.errors import SymrepError

MANIFEST = "manifest.json"
# Always symrep's in a folder with a symrep manifest (also for manifests without a files list).
ALWAYS_OWNED = ("Makefile", MANIFEST, "c/symrep_common.h")
# Written by `make` in the generated folder: not symrep's, carried over like the user's files.
BUILD_DIR = "build"
NEW_TAG, OLD_TAG, LOCK_TAG = ".symrep-new-", ".symrep-old-", ".symrep-lock"


def _sibling_prefix(out, tag):
    return f".{out.name}{tag}"


def symrep_manifest(out):
    """The parsed symrep manifest of folder ``out``, or None when it has none (or a foreign one)."""
    path = Path(out) / MANIFEST
    try:
        document = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, ValueError):
        return None
    generator = document.get("generator") if isinstance(document, dict) else None
    return document if isinstance(generator, dict) and "symrep" in generator else None


def _paths_named_in(value):
    if isinstance(value, str):
        if value.startswith(("c/", "casadi/")) and ".." not in value.split("/"):
            yield value
    elif isinstance(value, dict):
        for item in value.values():
            yield from _paths_named_in(item)
    elif isinstance(value, list):
        for item in value:
            yield from _paths_named_in(item)


def owned_files(document):
    """Relative paths a symrep manifest says symrep wrote: its ``files`` list, else every
    ``c/...`` and ``casadi/...`` path it names, plus :data:`ALWAYS_OWNED`."""
    listed = document.get("files")
    if isinstance(listed, list) and all(isinstance(p, str) for p in listed):
        return set(listed) | set(ALWAYS_OWNED)
    return set(_paths_named_in(document)) | set(ALWAYS_OWNED)


def _is_empty_dir(path):
    with os.scandir(path) as entries:
        return next(entries, None) is None


@contextmanager
def _lock(out):
    path = out.parent / _sibling_prefix(out, LOCK_TAG)
    try:
        fd = os.open(path, os.O_RDWR | os.O_CREAT, 0o644)
    except OSError as exc:
        raise _unwritable(out, exc) from None
    try:
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            same = os.fstat(fd).st_ino == os.stat(path).st_ino
        except (BlockingIOError, FileNotFoundError):
            same = False
        if not same:
            raise SymrepError(f"--out {out}: another symrep emit is writing this folder "
                              f"(lock {path.name}); try again when it has finished")
        try:
            yield
        finally:
            os.unlink(path)
    finally:
        os.close(fd)


def _unwritable(out, exc):
    return SymrepError(f"--out {out}: cannot write in {out.parent} "
                       f"({exc.strerror or exc.__class__.__name__})")


def _recover(out):
    """Undo what a killed emit left: restore a backup when ``out`` is missing, drop the siblings."""
    parent = out.parent
    backups = sorted(parent.glob(_sibling_prefix(out, OLD_TAG) + "*"))
    if not os.path.lexists(out):
        for backup in backups:
            if os.path.isdir(backup / "tree"):
                os.rename(backup / "tree", out)   # killed between the two renames of the swap
                break
    for stale in backups + sorted(parent.glob(_sibling_prefix(out, NEW_TAG) + "*")):
        shutil.rmtree(stale)


class OutputFolder:
    """A locked, checked output folder and its staging sibling; see the module docstring."""

    def __init__(self, out, force):
        self.out, self.force = out, force
        manifest = symrep_manifest(out) if out.is_dir() else None
        self.owned = owned_files(manifest) if manifest is not None else set()
        self.staging = None

    def check(self):
        out = self.out
        if out.is_symlink():
            raise SymrepError(f"--out {out}: is a symbolic link; give the folder it points to "
                              f"({os.path.realpath(out)})")
        if os.path.lexists(out) and not out.is_dir():
            raise SymrepError(f"--out {out}: is a file, not a folder")
        if not out.parent.is_dir():
            raise SymrepError(f"--out {out}: the parent folder {out.parent} does not exist")
        if out.is_dir() and not self.owned and not _is_empty_dir(out) and not self.force:
            raise SymrepError(f"--out {out}: folder is not empty and has no symrep {MANIFEST}; "
                              "pass --force to write into it (files symrep did not write are kept)")

    def stage(self):
        """Create the staging sibling (this is the writability check)."""
        try:
            self.staging = Path(tempfile.mkdtemp(prefix=_sibling_prefix(self.out, NEW_TAG),
                                                 dir=self.out.parent))
        except OSError as exc:
            raise _unwritable(self.out, exc) from None
        # The new tree keeps the old folder's permissions (mkdtemp makes it 0700).
        os.chmod(self.staging, stat.S_IMODE(os.stat(self.out).st_mode) if self.out.is_dir() else 0o755)

    def commit(self, files):
        """Write ``{relative path: bytes|str}`` and swap it in; returns the removed stale paths."""
        out, staging = self.out, self.staging
        foreign = self._foreign_files() if out.is_dir() else []
        clash = sorted(set(foreign) & set(files))
        if clash:
            raise SymrepError(f"--out {out}: would overwrite {clash[0]}, which symrep did not write "
                              f"({len(clash)} such file(s)); move them away first")
        for relative, data in sorted(files.items()):
            target = staging / relative
            target.parent.mkdir(parents=True, exist_ok=True)
            write_file(target, data)
        for relative in foreign:
            _carry(out / relative, staging / relative)
        removed = sorted(p for p in self.owned - set(files) if os.path.lexists(out / p))
        if not out.is_dir():
            os.rename(staging, out)
            self.staging = None
            return removed
        backup = Path(tempfile.mkdtemp(prefix=_sibling_prefix(out, OLD_TAG), dir=out.parent))
        swapped = False
        try:
            os.rename(out, backup / "tree")   # into a fresh name that mkdtemp picked safely
            try:
                os.rename(staging, out)
            except BaseException:
                os.rename(backup / "tree", out)
                raise
            swapped, self.staging = True, None
        finally:
            _remove_finishing(backup, swallow_interrupt=swapped)
        return removed

    def _foreign_files(self):
        """Relative paths (files, symlinks, empty folders as 'dir/') under ``out`` symrep does not own."""
        result = []
        for root, dirs, names in os.walk(self.out):
            rel_root = Path(root).relative_to(self.out)
            for name in names + [d for d in dirs if os.path.islink(os.path.join(root, d))]:
                relative = (rel_root / name).as_posix()
                if relative not in self.owned:
                    result.append(relative)
            dirs[:] = [d for d in dirs if not os.path.islink(os.path.join(root, d))]
            if not names and not dirs and rel_root != Path("."):
                result.append(rel_root.as_posix() + "/")
        return sorted(result)

    def cleanup(self):
        """Remove the staging folder if it was not swapped in (after an error or Ctrl-C)."""
        if self.staging is not None:
            _remove_finishing(self.staging, swallow_interrupt=False)
        self.staging = None


def _remove_finishing(path, swallow_interrupt):
    """``rmtree(path)`` carried to the end even through Ctrl-C. Once the new tree is in place the
    emit has happened, so an interrupt then is not re-raised (it would claim nothing was written)."""
    interrupted = False
    while True:
        try:
            shutil.rmtree(path, ignore_errors=False)
            break
        except FileNotFoundError:
            break
        except KeyboardInterrupt:
            interrupted = True
    if interrupted and not swallow_interrupt:
        raise KeyboardInterrupt


def _carry(source, target):
    """Give ``target`` the content of ``source`` without touching ``source`` (hard link, else copy)."""
    if str(target).endswith("/") or (source.is_dir() and not source.is_symlink()):
        target.mkdir(parents=True, exist_ok=True)
        return
    target.parent.mkdir(parents=True, exist_ok=True)
    if source.is_symlink():
        os.symlink(os.readlink(source), target)
        return
    try:
        os.link(source, target)
    except OSError as exc:
        if exc.errno not in (errno.EPERM, errno.EXDEV, errno.EMLINK, errno.ENOTSUP):
            raise
        shutil.copy2(source, target)


@contextmanager
def output_folder(out_dir, force=False):
    """Check, lock and stage ``out_dir`` before rendering; yields an :class:`OutputFolder`.

    Call ``commit(files)`` on it to swap the new tree in. Raises SymrepError for every problem of
    the place itself (see the module docstring); OSError only for what cannot be foreseen.
    """
    out = Path(os.path.abspath(out_dir))
    OutputFolder(out, force).check()
    with _lock(out):
        _recover(out)
        folder = OutputFolder(out, force)   # re-read: recovery may have restored the old tree
        folder.check()
        folder.stage()
        try:
            yield folder
        finally:
            folder.cleanup()


def write_file(path, data):
    """Write ``data`` (bytes or str, UTF-8) to a new file ``path``, mode 0644."""
    if isinstance(data, str):
        data = data.encode("utf-8")
    with open(path, "wb") as handle:
        handle.write(data)
    os.chmod(path, 0o644)


def write_atomically(path, data):
    """Write ``data`` (bytes or str) to ``path`` via a temporary sibling file and ``os.replace``."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    os.close(fd)
    try:
        write_file(tmp, data)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def write_tree(files, out_dir, force=False):
    """Write ``{relative path: bytes|str}`` as the whole tree ``out_dir`` (see the module docstring).

    Returns the sorted relative paths symrep had written there before and no longer writes.
    """
    with output_folder(out_dir, force) as folder:
        return folder.commit(files)


def read_tree(out_dir):
    """``{relative path: bytes}`` of the generated files under ``out_dir`` (build/ excluded)."""
    out_dir = Path(out_dir)
    result = {}
    for path in sorted(out_dir.rglob("*")):
        relative = path.relative_to(out_dir).as_posix()
        if path.is_file() and not relative.startswith(BUILD_DIR + "/"):
            result[relative] = path.read_bytes()
    return result
