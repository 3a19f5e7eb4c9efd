"""Which functions of a unit to emit (the ones asked for and everything they call) and in which
precision: the options ``symrep emit --functions`` and ``--precision`` pass to a unit builder."""

from symrep.codegen.function_spec import PRECISIONS
from symrep.errors import SymrepError


def unit_options(what, precision="double", functions=None, precisions=("double",), selectable=False):
    """Keyword arguments for a unit builder: ``precision`` and ``functions`` only when they differ
    from the default, after checking that the builder (``what``, for the message) supports them.

    Parameters
    ----------
    what : str
        The builder in the error message, e.g. ``model kind nonlinear_class``.
    precision : str
        One of :data:`~symrep.codegen.function_spec.PRECISIONS`.
    functions : list of str or None
        Selected functions; None for all.
    precisions : tuple of str
        Precisions the builder supports.
    selectable : bool
        Whether the builder takes ``functions``.
    """
    if precision not in PRECISIONS:
        raise SymrepError(f"--precision: must be one of {', '.join(PRECISIONS)} (got {precision!r})")
    options = {}
    if precision != "double":
        if precision not in precisions:
            raise SymrepError(f"--precision {precision}: {what} is emitted in {', '.join(precisions)} only")
        options["precision"] = precision
    if functions is not None:
        if not selectable:
            raise SymrepError(f"--functions: {what} has no function selection")
        options["functions"] = functions
    return options


def select(prefix, available, dependencies, functions):
    """Short names (without ``prefix_``) to emit.

    Parameters
    ----------
    prefix : str
        C prefix of the unit's functions, e.g. ``motion_simulator``.
    available : list of str
        Short names of every function the unit can emit.
    dependencies : dict
        Short name -> short names it calls (transitively closed here).
    functions : iterable of str or None
        Requested names, short or prefixed; None selects everything.
    """
    if functions is None:
        return set(available)
    wanted = set()
    for name in functions:
        short = name[len(prefix) + 1:] if name.startswith(prefix + "_") else name
        if short not in available:
            raise SymrepError(f"--functions: {name!r} is not a function of {prefix}; "
                              f"valid: {', '.join(sorted(available))}")
        wanted.add(short)
    stack = list(wanted)
    while stack:
        for dependency in dependencies.get(stack.pop(), ()):
            if dependency not in wanted:
                wanted.add(dependency)
                stack.append(dependency)
    return wanted
