"""Loading and calling generated code: the C library through ctypes, the CasADi functions, status codes."""
