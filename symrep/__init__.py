"""symrep: derive, prove and emit the models and controllers of three published control designs.

A generic core that knows no paper -- ``models`` (kinds, validation), ``algebra``, ``mechanics``,
``kinematics``, ``control``, ``proofs``, ``codegen`` (CasADi and C backends), ``runtime`` (calling
generated code), ``simulation`` -- and one package per paper under ``apps`` that registers itself
through one :class:`symrep.application.Application` (see docs/architecture.md).
"""

__version__ = "0.1.0"
