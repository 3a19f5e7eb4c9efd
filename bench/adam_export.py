"""Export ADAM's (ami-iit, PyPI ``adam-robotics``) CasADi dynamics of one robot as C, for
bench/bench_serial_robots.py. Runs in ADAM's own venv (out/bench/adam-venv), never in symrep's.

ADAM is floating-base; the fixed-base functions are its functions with the base at the identity
and at rest (joint rows and columns only), as an ADAM user would build them:
inverse dynamics ``M(q) a + h(q, v)``, M (``crba``), C(q, v) v + g (``rnea`` bias force),
forward dynamics ``solve(M, tau - h)`` (CasADi's symbolic solve: ADAM's ABA is floating-base,
so the base would not stay fixed), d tau/d(q, v) by ``casadi.jacobian`` of the inverse dynamics.

Run: ``python bench/adam_export.py URDF NAME JOINT[,JOINT...] GX,GY,GZ OUTDIR``. Writes
OUTDIR/adam_NAME.c and .h with functions NAME_inverse_dynamics, ..., each CasADi's C API.
"""

import sys
from pathlib import Path

import casadi as ca
import numpy as np
from adam.casadi import KinDynComputations


def functions(urdf, joints, gravity, name):
    kd = KinDynComputations(urdf, joints, gravity=np.array([*gravity, 0.0, 0.0, 0.0]))
    n = len(joints)
    H, v_base = ca.densify(ca.SX.eye(4)), ca.densify(ca.SX.zeros(6))   # ADAM indexes them densely
    q, v, a, tau = (ca.SX.sym(s, n) for s in ("q", "v", "a", "tau"))
    M = kd.mass_matrix(H, q)[6:, 6:]
    h = kd.bias_force(H, q, v_base, v)[6:]
    tau_id = ca.mtimes(M, a) + h
    return [ca.Function(f"{name}_inverse_dynamics", [q, v, a], [tau_id], {"cse": True}),
            ca.Function(f"{name}_mass_matrix", [q], [M], {"cse": True}),
            ca.Function(f"{name}_bias", [q, v], [h], {"cse": True}),
            ca.Function(f"{name}_forward_dynamics", [q, v, tau], [ca.solve(M, tau - h)], {"cse": True}),
            ca.Function(f"{name}_inverse_dynamics_derivatives", [q, v, a],
                        [ca.jacobian(tau_id, q), ca.jacobian(tau_id, v)], {"cse": True})]


def main(argv):
    urdf, name, joints, gravity, outdir = argv
    out = Path(outdir)
    out.mkdir(parents=True, exist_ok=True)
    gen = ca.CodeGenerator(f"adam_{name}.c", {"with_header": True})
    for f in functions(urdf, joints.split(","), [float(g) for g in gravity.split(",")], name):
        gen.add(f)
        print(f"{f.name()} {f.n_instructions()}")
    gen.generate(str(out) + "/")


if __name__ == "__main__":
    main(sys.argv[1:])
