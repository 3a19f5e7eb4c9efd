"""Repetitive control of g(x) x^(n) + f(x) = u (Seo & Lee): the law (7), the Python controller
and the classic switching controller it is compared with. The assumption checks are
:mod:`symrep.proofs.nonlinear_class_assumptions`."""
