"""Progress reporting as a callback: long runs take ``progress(label, total)``, a context manager
that yields ``advance(text)``; the CLI passes its progress bar, library callers pass nothing."""

from contextlib import contextmanager


@contextmanager
def no_progress(label, total):
    """The default ``progress``: reports nothing; yields an ``advance(text="")`` that does nothing."""
    yield lambda text="": None
