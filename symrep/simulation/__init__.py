"""Generic simulation tools: fixed-step integrators, parameter sweeps (Dask), closed loops of a
model kind and progress as a callback. The papers' reproductions live in :mod:`symrep.apps`."""
