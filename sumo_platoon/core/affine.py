"""The affine form of a law: the constant and the gain of every state sample it reads.

The laws of ``core/laws.py`` are affine in the states they read: a command is a constant
(gains times desired spacings) plus a gain times each delayed position, speed and
acceleration it looks at, and so is a spacing error. ``affine_coefficients`` reads those
gains off a law once, by evaluating it on unit states (and checks the law is affine on
random states); ``law_terms`` turns them into ``AffineTerms``, one history sample each,
which the corridor's ``control.Controller`` and the dynamic rows of ``roles.row_layout``
lay out in slots. Below both, so that neither imports the other for it.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, fields, replace

import numpy as np

from sumo_platoon.core.history import ACCEL, POSITION, SPEED, split_delay

_AFFINE_CHECK_STATE = 1e3  # the random states of the check are of this order
_AFFINE_CHECK_TOLERANCE = 1e-9  # relative to the state times the largest coefficient


@dataclass(frozen=True)
class StateInput:
    """One state argument of a law: where each of its entries comes from in the history."""

    name: str  # the law's keyword
    vehicle: np.ndarray  # index of the vehicle looked at, shaped like the argument
    quantity: int  # POSITION, SPEED or ACCEL
    delay_steps: np.ndarray  # shaped like the argument (float: may be fractional)


@dataclass(frozen=True)
class AffineTerms:
    """u[row] += command_weight * x and e[row] += error_weight * x, for each term's sample x
    (the quantity of ``vehicle`` ``delay_steps`` steps ago); all arrays (k,)."""

    row: np.ndarray
    vehicle: np.ndarray
    quantity: np.ndarray
    delay_steps: np.ndarray
    command_weight: np.ndarray
    error_weight: np.ndarray

    def _columns(self) -> tuple[np.ndarray, ...]:
        return tuple(getattr(self, f.name) for f in fields(self))

    @classmethod
    def concatenate(cls, parts: list[AffineTerms]) -> AffineTerms:
        return cls(*(np.concatenate(c) for c in zip(*(p._columns() for p in parts), strict=True)))

    def select(self, mask: np.ndarray) -> AffineTerms:
        return AffineTerms(*(c[mask] for c in self._columns()))


def affine_coefficients(law: Callable, states: dict[str, tuple[int, ...]], parameters: dict):
    """The constant and the coefficient of every state entry of a law affine in its states.

    ``states`` maps each state keyword to its shape ((m,) or (m, R)); ``parameters`` holds
    the other keywords. Returns ``(constant, coefficients)``: ``constant`` is the pair
    (command, spacing error) at zero states, each (m,); ``coefficients[name]`` the pair of
    arrays shaped like that state. Refuses a law that is not affine.
    """
    zeros = {name: np.zeros(shape) for name, shape in states.items()}
    constant = np.array(law(**zeros, **parameters))
    coefficients = {}
    for name, shape in states.items():
        pair = np.empty((2, *shape))
        columns = pair.reshape(2, shape[0], -1)  # a view: (m,) states as one column
        for column in range(columns.shape[2]):
            unit = np.zeros(shape)
            unit.reshape(shape[0], -1)[:, column] = 1.0  # one column of every row: rows do not mix
            columns[:, :, column] = np.array(law(**{**zeros, name: unit}, **parameters)) - constant
        coefficients[name] = pair
    _check_affine(law, states, parameters, constant, coefficients)
    return constant, coefficients


def _check_affine(law, states, parameters, constant, coefficients) -> None:
    rng = np.random.default_rng(0)
    sample = {name: rng.uniform(-_AFFINE_CHECK_STATE, _AFFINE_CHECK_STATE, shape)
              for name, shape in states.items()}
    direct = np.array(law(**sample, **parameters))
    rebuilt = constant.copy()
    for name, values in sample.items():
        pair = coefficients[name]
        rebuilt += (pair * values).reshape(2, values.shape[0], -1).sum(axis=2)
    largest = max((float(np.abs(c).max(initial=0.0)) for c in coefficients.values()), default=0.0)
    tolerance = _AFFINE_CHECK_TOLERANCE * _AFFINE_CHECK_STATE * max(1.0, largest)
    if not np.allclose(direct, rebuilt, rtol=0.0, atol=tolerance):
        raise ValueError(f"{law.__name__} is not affine in its states {', '.join(states)}")


def law_terms(law: Callable, rows: np.ndarray, inputs: list[StateInput], parameters: dict):
    """The affine terms and the constant (2, m) of one law over the vehicles ``rows``."""
    m = rows.size
    states = {s.name: s.vehicle.shape for s in inputs}
    constant, coefficients = affine_coefficients(law, states, parameters)
    parts = []
    for s in inputs:
        pair = coefficients[s.name]
        row_of_entry = rows.reshape(m, *([1] * (s.vehicle.ndim - 1)))
        parts.append(AffineTerms(
            row=np.broadcast_to(row_of_entry, s.vehicle.shape).ravel(),
            vehicle=s.vehicle.ravel(),
            quantity=np.full(s.vehicle.size, s.quantity),
            delay_steps=np.broadcast_to(s.delay_steps, s.vehicle.shape).ravel(),
            command_weight=pair[0].ravel(),
            error_weight=pair[1].ravel(),
        ))
    return AffineTerms.concatenate(parts), constant


_STATE_NAMES = {POSITION: "pos_m", SPEED: "speed_mps", ACCEL: "accel_mps2"}


def states_of(who: str, vehicle: np.ndarray, delay_steps: np.ndarray,
               quantities: tuple[int, ...] = (POSITION, SPEED, ACCEL)) -> list[StateInput]:
    """The law arguments ``{who}_pos_m``, ``{who}_speed_mps``, ... of ``vehicle``."""
    return [StateInput(f"{who}_{_STATE_NAMES[q]}", vehicle, q, delay_steps) for q in quantities]


def interpolated(terms: AffineTerms) -> AffineTerms:
    """Fractional delays as two whole-step terms: (1 - f) of the newer, f of the older."""
    whole, fraction = split_delay(terms.delay_steps)
    newer = replace(terms, delay_steps=whole.astype(float),
                    command_weight=terms.command_weight * (1.0 - fraction),
                    error_weight=terms.error_weight * (1.0 - fraction))
    older = replace(terms, delay_steps=(whole + 1).astype(float),
                    command_weight=terms.command_weight * fraction,
                    error_weight=terms.error_weight * fraction)
    return AffineTerms.concatenate([newer, older.select(fraction > 0)])
