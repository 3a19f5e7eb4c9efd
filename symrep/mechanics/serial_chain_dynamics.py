"""Dynamics of a serial chain model: the Lagrangian M, C, g plus joint friction, all symbolic."""

from dataclasses import dataclass

import sympy as sp

from symrep.mechanics.friction import friction_torque
from symrep.mechanics.lagrangian import LagrangianDynamics, lagrangian_dynamics
from symrep.mechanics.serial_chain import (SymbolicSerialChain, kinetic_energy, potential_energy,
                                           symbolic_serial_chain)


@dataclass
class SerialChainDynamics:
    """A serial chain's symbolic dynamics ``M v' + C v + g + tau_f = tau``."""

    chain: SymbolicSerialChain
    dynamics: LagrangianDynamics
    friction: sp.Matrix

    @property
    def parameters(self):
        """The :class:`~symrep.mechanics.parameters.ParameterTable` of the chain."""
        return self.chain.parameters


def derive_serial_chain_dynamics(model):
    """Derive M(q), C(q, v), g(q) (Euler-Lagrange) and the friction torque of a serial chain."""
    chain = symbolic_serial_chain(model)
    dynamics = lagrangian_dynamics(kinetic_energy(chain), potential_energy(chain), chain.q, chain.v)
    return SerialChainDynamics(chain, dynamics, friction_torque(chain.v, chain.friction))


def describe(model_ref, numeric=False):
    """Quantities printed by ``symrep derive``: ``({name: expr}, {parameter: value})``."""
    from symrep.mechanics.serial_chain import symbolic_parameters_supported
    from symrep.models import load_model

    model = load_model(model_ref)
    if not symbolic_parameters_supported(model):    # numbers folded: see the serial-robot unit
        from symrep.codegen.units.serial_robot import describe_robot

        return describe_robot(model)
    derived = derive_serial_chain_dynamics(model)
    shown = derived.parameters.substitute if numeric else (lambda e: e)
    dyn = derived.dynamics
    quantities = {"M(q)": shown(dyn.M), "C(q, v)": shown(dyn.C), "g(q)": shown(dyn.g),
                  "tau_f(v)": shown(derived.friction)}
    return quantities, derived.parameters.as_dict()
