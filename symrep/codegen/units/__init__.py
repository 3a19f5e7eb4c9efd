"""Emission units of the generic model kinds: which functions a model of each kind contributes
to a generated tree (applications add their own units, see :mod:`symrep.application`)."""
