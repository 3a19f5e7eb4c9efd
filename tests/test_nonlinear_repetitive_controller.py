"""The Python controller (7): the learning memory is written only while learning, the delay is
exactly one period, and bad input leaves the state untouched."""

import numpy as np
import pytest

from symrep.control.nonlinear_repetitive.controller import NonlinearRepetitiveController
from symrep.errors import DomainError
from symrep.models import load_model


@pytest.fixture(scope="module")
def model():
    return load_model("pendulum")


def test_robust_branch_holds_the_memory_and_literal_stores_it(model):
    held, literal = NonlinearRepetitiveController(model), NonlinearRepetitiveController(model, memory="literal")
    x, xd = [1.0, 0.0], [0.0, 0.0]                    # z = 5 >= eps: robust branch
    u_held, info = held.step(x, xd)
    u_literal, _ = literal.step(x, xd)
    assert not info.learning and u_held == u_literal
    assert info.u_i == pytest.approx(-(20 + 0.5 * 10**2) * 5.0, rel=1e-15)
    assert held.buffer[0] == 0.0 and literal.buffer[0] == info.u_i


def test_learning_input_is_replayed_exactly_one_period_later(model):
    ctl = NonlinearRepetitiveController(model)
    N = model.buffer_length
    x, xd = [0.01, 0.0], [0.0, 0.0]                   # z = 0.05 < eps: learning
    _, first = ctl.step(x, xd)
    assert first.learning and first.u_i == pytest.approx(-30 * 0.05, rel=1e-14)
    for _ in range(N - 1):
        ctl.step([0.0, 0.0], [0.0, 0.0])               # z = 0: memory slots stay 0
    _, again = ctl.step(x, xd)                         # same phase, one period later
    assert again.u_i == pytest.approx(2 * first.u_i, rel=1e-14)
    assert ctl.head == 1


def test_nonfinite_input_raises_and_leaves_the_state_untouched(model):
    ctl = NonlinearRepetitiveController(model)
    ctl.step([0.01, 0.0], [0.0, 0.0])
    buffer, head = ctl.buffer.copy(), ctl.head
    for bad in (np.nan, np.inf):
        with pytest.raises(DomainError, match="finite"):
            ctl.step([bad, 0.0], [0.0, 0.0])
    assert ctl.head == head and np.array_equal(ctl.buffer, buffer)
    with pytest.raises(ValueError, match="memory"):
        NonlinearRepetitiveController(model, memory="sometimes")
