"""How a time to reach a criterion (convergence, entry into a region) is reported when the run
may end before it is reached: ``None`` in JSON next to ``"reached": false``, and in text
"not reached within N periods" (periodic runs) or "within T s"."""


def reach_text(seconds, periods=None, duration_s=None, digits=2, unit=""):
    """``seconds`` as text, or "not reached within ``periods`` periods" / "``duration_s`` s"
    when it is ``None``.

    Parameters
    ----------
    seconds : float or None
        The time at which the criterion was met, None when it was not within the run.
    periods : int, optional
        Length of a periodic run in periods (preferred in the text).
    duration_s : float, optional
        Length of the run, s (used when ``periods`` is not given).
    digits : int
        Decimals of a reached time.
    unit : str
        Appended to a reached time (e.g. ``" s"``).
    """
    if seconds is not None:
        return f"{seconds:.{digits}f}{unit}"
    if periods is not None:
        return f"not reached within {periods} period{'s' if periods != 1 else ''}"
    if duration_s is not None:
        return f"not reached within {duration_s:g} s"
    return "not reached"
