"""Which functions of a unit to emit: the ones asked for and everything they call."""

from symrep.errors import SymrepError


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
