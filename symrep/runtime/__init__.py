"""Calling generated C from Python: the compiled extension (:mod:`symrep.runtime.compiled`)."""
