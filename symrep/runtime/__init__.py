"""Loading and calling generated code: the C library through ctypes, the compiled extension
(:mod:`symrep.runtime.compiled`), the CasADi functions, status codes."""
