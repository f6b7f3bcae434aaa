"""core/affine.py by hand: the affine read-off of a law against its hand coefficients, its
check refusing a law just past its tolerance or a product of states, and the split of a
fractional delay into two whole-step terms."""

import numpy as np
import pytest

from sumo_platoon.core.affine import AffineTerms, affine_coefficients
from sumo_platoon.core.affine import interpolated as _interpolated
from sumo_platoon.core.history import POSITION, SPEED


def test_affine_coefficients_of_an_affine_law_are_exact():
    def law(x, y, offset):
        return 2.0 * x + 3.0 * y[:, 0] - 0.5 * y[:, 1] + offset, x - y[:, 1] - 7.0

    constant, coefficients = affine_coefficients(law, {"x": (2,), "y": (2, 2)},
                                                 {"offset": np.array([5.0, -1.0])})
    assert constant.tolist() == [[5.0, -1.0], [-7.0, -7.0]]
    assert coefficients["x"].tolist() == [[2.0, 2.0], [1.0, 1.0]]
    assert coefficients["y"].tolist() == [[[3.0, -0.5], [3.0, -0.5]], [[0.0, -1.0], [0.0, -1.0]]]


def _sample_of_check(shape):
    # the check's random states, drawn as it documents: uniform in +-1e3 from seed 0
    return np.random.default_rng(0).uniform(-1e3, 1e3, shape)


@pytest.mark.parametrize("gain", [0.25, 10.0])
def test_affine_check_refuses_a_curve_just_above_its_tolerance(gain):
    # u = gain x + eps x^2: read off as gain + eps; at the sample x the rebuilt value is
    # off by eps (x^2 - x). The tolerance is 1e-9 * 1e3 * max(1, largest coefficient).
    x = _sample_of_check((3,))
    tolerance = 1e-9 * 1e3 * max(1.0, gain)
    worst = float(np.max(np.abs(x**2 - x)))

    def curved(eps):
        def law(x):
            return gain * x + eps * x**2, 0.0 * x
        law.__name__ = "curved"
        return law

    affine_coefficients(curved(0.995 * tolerance / worst), {"x": (3,)}, {})
    with pytest.raises(ValueError, match="curved is not affine in its states x"):
        affine_coefficients(curved(1.005 * tolerance / worst), {"x": (3,)}, {})
    # the spacing error is checked too
    def in_error(x):
        return gain * x, gain * x + 1.1 * tolerance / worst * x**2
    with pytest.raises(ValueError, match="not affine"):
        affine_coefficients(in_error, {"x": (3,)}, {})


def test_affine_check_refuses_a_product_of_states():
    def law(a, b):
        return a * b, a - b
    with pytest.raises(ValueError, match="law is not affine in its states a, b"):
        affine_coefficients(law, {"a": (2,), "b": (2,)}, {})


def test_interpolated_weights_are_one_minus_f_and_f():
    terms = AffineTerms(row=np.array([0, 1]), vehicle=np.array([3, 4]),
                        quantity=np.array([POSITION, SPEED]), delay_steps=np.array([2.25, 3.0]),
                        command_weight=np.array([2.0, 5.0]), error_weight=np.array([-1.0, 0.5]))
    out = _interpolated(terms)
    # the whole delay keeps one term; the fractional one becomes 2 and 3 steps at 0.75, 0.25
    assert out.delay_steps.tolist() == [2.0, 3.0, 3.0]
    assert out.row.tolist() == [0, 1, 0] and out.vehicle.tolist() == [3, 4, 3]
    assert out.command_weight.tolist() == [1.5, 5.0, 0.5]
    assert out.error_weight.tolist() == [-0.75, 0.5, -0.25]
