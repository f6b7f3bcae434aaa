"""comm/params.py by hand: every default against docs/communication.md's key table, every
rule of CommParams and GilbertElliott on both sides of its bound, Gilbert's chain from a
loss and a burst length, its stationary values, and the conversion to whole steps at the
1e-9 tolerances."""

from __future__ import annotations

import math
import re
from dataclasses import fields
from pathlib import Path

import pytest

from sumo_platoon.comm.params import (
    COMM_KEYS,
    CommParams,
    GilbertElliott,
    comm_params_from_dict,
)
from sumo_platoon.errors import ParameterError

DOCS = Path(__file__).resolve().parents[1] / "docs" / "communication.md"


def _documented_defaults() -> dict[str, object]:
    """The `[comm]` key table of docs/communication.md: key(s) | default(s) | meaning."""
    out: dict[str, object] = {}
    text = DOCS.read_text().split("### The `[comm]` table", 1)[1]
    table = text.split("| key | default | meaning |", 1)[1].split("\n\n", 1)[0]
    for line in table.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) != 3 or not cells[0].startswith("`"):
            continue
        keys = re.findall(r"`([a-z0-9_]+)`", cells[0])
        default = re.sub(r"\s*\(.*\)", "", cells[1])
        values = [v.strip() for v in default.split(",")]
        if len(values) == 1:
            values *= len(keys)
        for key, value in zip(keys, values, strict=True):
            out[key] = None if value == "none" else value.strip('"') if value.startswith('"') \
                else float(value)
    return out


def test_every_default_is_the_documented_one():
    documented = _documented_defaults()
    assert set(documented) == set(COMM_KEYS)
    params = CommParams()
    for f in fields(CommParams):
        assert getattr(params, f.name) == documented[f.name], f.name
    assert params.seed == 0 and isinstance(params.seed, int)


@pytest.mark.parametrize("name", ["p_good_bad", "p_bad_good", "loss_good", "loss_bad"])
def test_gilbert_elliott_probabilities_are_in_0_1(name):
    base = {"p_good_bad": 0.5, "p_bad_good": 0.5, "loss_good": 0.5, "loss_bad": 0.5}
    for ok in (0.0, 1.0, 0.5):
        if name == "p_bad_good" and ok == 0.0:
            continue  # absorbing with p_good_bad > 0: the next test
        assert getattr(GilbertElliott(**{**base, name: ok}), name) == ok
    for bad in (-1e-12, 1.0 + 1e-12, math.nan, math.inf, "0.5"):
        with pytest.raises(ParameterError, match=rf"GilbertElliott\.{name} = .*: a probability in \[0, 1\]"):
            GilbertElliott(**{**base, name: bad})


def test_gilbert_elliott_refuses_an_absorbing_bad_state_only():
    with pytest.raises(ParameterError, match="p_bad_good = 0: the Bad state would absorb"):
        GilbertElliott(0.5, 0.0)
    with pytest.raises(ParameterError, match="absorb"):
        GilbertElliott(1e-12, 0.0)
    # never entering Bad (p_gb = 0) it may never leave it: no link is ever absorbed
    stuck_good = GilbertElliott(0.0, 0.0)
    assert stuck_good.loss_good == 0.0 and stuck_good.loss_bad == 1.0  # the defaults
    assert stuck_good.stationary_bad == 0.0  # total rate 0: P(Bad) 0, no division
    assert stuck_good.stationary_loss == 0.0
    assert stuck_good.mean_bad_sojourn == math.inf
    assert GilbertElliott(0.5, 1.0).p_bad_good == 1.0  # one message in Bad, then back


def test_gilbert_elliott_stationary_values_by_hand():
    ge = GilbertElliott(0.05, 0.2, 0.1, 0.6)
    assert ge.stationary_bad == pytest.approx(0.05 / 0.25)  # 0.2
    assert ge.stationary_loss == pytest.approx(0.8 * 0.1 + 0.2 * 0.6)  # 0.2
    assert ge.mean_bad_sojourn == pytest.approx(5.0)  # 1 / 0.2
    lossless_bad = GilbertElliott(0.3, 0.7, 0.0, 0.0)
    assert lossless_bad.stationary_bad == pytest.approx(0.3)
    assert lossless_bad.stationary_loss == 0.0


def test_gilbert_chain_from_loss_and_burst_by_hand():
    # loss L, burst B: p_bg = 1/B, p_gb = L p_bg / (1 - L); 0.2, 5: 0.2, 0.05
    ge = GilbertElliott.from_loss_and_burst(0.2, 5.0)
    assert (ge.p_good_bad, ge.p_bad_good, ge.loss_good, ge.loss_bad) == pytest.approx(
        (0.2 * 0.2 / 0.8, 0.2, 0.0, 1.0))
    assert ge.stationary_loss == pytest.approx(0.2)
    assert ge.mean_bad_sojourn == pytest.approx(5.0)
    # loss 0.5 with bursts of 1: p_gb = 0.5 / 0.5 = 1 exactly, allowed; 0.6: 1.5, refused
    assert GilbertElliott.from_loss_and_burst(0.5, 1.0).p_good_bad == 1.0
    with pytest.raises(ParameterError, match=r"needs P\(Good -> Bad\) = 1.5 > 1"):
        GilbertElliott.from_loss_and_burst(0.6, 1.0)
    assert GilbertElliott.from_loss_and_burst(0.0, 1.0).p_good_bad == 0.0
    for loss in (1.0, -1e-12, math.nan, math.inf):
        with pytest.raises(ParameterError, match=r"loss_probability = .*: must be in \[0, 1\)"):
            GilbertElliott.from_loss_and_burst(loss, 2.0)
    for burst in (1.0 - 1e-12, math.nan, math.inf):
        with pytest.raises(ParameterError, match="mean_burst_length = .*: must be >= 1 message"):
            GilbertElliott.from_loss_and_burst(0.1, burst)


def _refused(field: str, **kwargs):
    with pytest.raises(ParameterError, match=rf"CommParams\.{field} = "):
        CommParams(**kwargs)


def test_every_number_must_be_finite_and_not_a_bool():
    CommParams(seed=3)
    for bad in (math.nan, math.inf, -math.inf, True, "0.5"):
        with pytest.raises(ParameterError, match="CommParams.timeout_s = .*must be a finite number"):
            CommParams(timeout_s=bad)
    with pytest.raises(ParameterError, match="CommParams.range_loss_start_m = nan: must be a finite"):
        CommParams(range_loss_start_m=math.nan, range_loss_end_m=10.0)


def test_loss_model_and_probability():
    _refused("loss_model", loss_model="burst")
    assert CommParams(loss_model="bernoulli", loss_probability=0.0).loss_probability == 0.0
    assert CommParams(loss_model="bernoulli", loss_probability=0.999).loss_probability == 0.999
    _refused("loss_probability", loss_model="bernoulli", loss_probability=1.0)
    _refused("loss_probability", loss_model="bernoulli", loss_probability=-1e-12)
    with pytest.raises(ParameterError, match="loss_model 'none' loses nothing"):
        CommParams(loss_probability=0.1)
    assert CommParams(mean_burst_length=1.0).mean_burst_length == 1.0
    _refused("mean_burst_length", mean_burst_length=1.0 - 1e-12)


def test_the_ge_fields_go_together_and_with_their_model():
    four = {"ge_p_good_bad": 0.05, "ge_p_bad_good": 0.25, "ge_loss_good": 0.01, "ge_loss_bad": 0.9}
    p = CommParams(loss_model="gilbert_elliott", **four)
    ge = p.chain()
    assert (ge.p_good_bad, ge.p_bad_good, ge.loss_good, ge.loss_bad) == (0.05, 0.25, 0.01, 0.9)
    for drop in four:
        three = {k: v for k, v in four.items() if k != drop}
        with pytest.raises(ParameterError, match="ge_\\* fields go together"):
            CommParams(loss_model="gilbert_elliott", **three)
    with pytest.raises(ParameterError, match="only with loss_model 'gilbert_elliott'"):
        CommParams(loss_model="bernoulli", **four)
    # an impossible (loss, burst) pair is refused when the record is built
    with pytest.raises(ParameterError, match=r"P\(Good -> Bad\) = 9 > 1"):
        CommParams(loss_model="gilbert_elliott", loss_probability=0.9, mean_burst_length=1.0)


def test_chain_of_each_model():
    none = CommParams().chain()
    assert (none.p_good_bad, none.p_bad_good, none.loss_good, none.loss_bad) == (0.0, 1.0, 0.0, 0.0)
    assert none.stationary_loss == 0.0
    b = CommParams(loss_model="bernoulli", loss_probability=0.3).chain()
    assert (b.p_good_bad, b.p_bad_good, b.loss_good, b.loss_bad) == (0.0, 1.0, 0.3, 0.3)
    assert b.stationary_loss == pytest.approx(0.3)
    g = CommParams(loss_model="gilbert_elliott", loss_probability=0.2, mean_burst_length=4.0).chain()
    assert (g.p_good_bad, g.p_bad_good) == pytest.approx((0.2 * 0.25 / 0.8, 0.25))
    assert g.stationary_loss == pytest.approx(0.2)


def test_range_loss_ends():
    p = CommParams(range_loss_start_m=0.0, range_loss_end_m=1e-9)
    assert (p.range_loss_start_m, p.range_loss_end_m) == (0.0, 1e-9)
    with pytest.raises(ParameterError, match="range_loss_start_m and range_loss_end_m go together"):
        CommParams(range_loss_start_m=10.0)
    with pytest.raises(ParameterError, match="go together"):
        CommParams(range_loss_end_m=10.0)
    _refused("range_loss_end_m", range_loss_start_m=10.0, range_loss_end_m=10.0)
    _refused("range_loss_end_m", range_loss_start_m=-1e-12, range_loss_end_m=10.0)
    _refused("range_loss_end_m", range_loss_start_m=20.0, range_loss_end_m=10.0)


def test_latency_beacon_and_the_positive_fields():
    assert CommParams(latency_min_s=0.0, latency_max_s=0.0).latency_max_s == 0.0
    assert CommParams(latency_min_s=0.2, latency_max_s=0.2).latency_min_s == 0.2  # constant
    _refused("latency_max_s", latency_min_s=0.2, latency_max_s=0.1)
    _refused("latency_max_s", latency_min_s=-1e-12, latency_max_s=0.1)
    _refused("beacon_period_s", beacon_period_s=0.0)
    _refused("beacon_period_s", beacon_period_s=-0.1)
    assert CommParams(beacon_period_s=1e-9).beacon_period_s == 1e-9
    for name in ("timeout_s", "blend_s", "gap_opening_rate", "gap_closing_rate",
                 "transition_jerk_mps3", "safety_decel_mps2", "max_decel_mps2"):
        assert getattr(CommParams(**{name: 1e-9}), name) == 1e-9
        with pytest.raises(ParameterError, match=rf"CommParams\.{name} = 0.0: must be > 0"):
            CommParams(**{name: 0.0})
    for name in ("safety_gap_m", "recovery_s", "degraded_time_gap_s", "degraded_gap_margin_s"):
        assert getattr(CommParams(**{name: 0.0}), name) == 0.0
        with pytest.raises(ParameterError, match=rf"CommParams\.{name} = -1e-12: must be >= 0"):
            CommParams(**{name: -1e-12})
    assert CommParams(seed=0).seed == 0
    for bad in (-1, True, 1.0):
        with pytest.raises(ParameterError, match="CommParams.seed = .*: must be a whole number >= 0"):
            CommParams(seed=bad)


def test_steps_round_to_whole_steps_at_the_tolerance():
    for bad in (0.0, -0.1, math.nan, math.inf):
        with pytest.raises(ParameterError, match="step_s = .*: must be finite and > 0"):
            CommParams().steps(bad)
    s = CommParams().steps(0.1)
    assert (s.beacon_period, s.latency_min, s.latency_max, s.timeout, s.recovery) == (1, 0, 0, 5, 30)
    # a beacon of one step is allowed (ratio 1); 0.3 / 0.1 = 2.9999999999999996 is 3 steps
    assert CommParams(beacon_period_s=0.1).steps(0.1).beacon_period == 1
    assert CommParams(beacon_period_s=0.3).steps(0.1).beacon_period == 3
    for bad in (0.25, 0.05, 1e-12):  # 2.5 steps; 0.5 steps; a ratio of 1e-11, rounded to 0
        with pytest.raises(ParameterError, match="beacon_period_s = .*: must be a whole number "
                                                 r"\(>= 1\) of steps of 0.1 s"):
            CommParams(beacon_period_s=bad).steps(0.1)
    # at step 1 s the ratios are the periods themselves: 3 + 0.5e-9 is 3 steps; 3 + 1.005e-9
    # is past the 1e-9 tolerance (and inside 1.01e-9)
    assert CommParams(beacon_period_s=3 + 0.5e-9, timeout_s=5.0).steps(1.0).beacon_period == 3
    with pytest.raises(ParameterError, match="beacon_period_s"):
        CommParams(beacon_period_s=3 + 1.005e-9, timeout_s=5.0).steps(1.0)
    # latencies: ceil(x / dt - 1e-9): 0.2 / 0.1 = 2 exactly -> 2 steps; 2 + 1.005e-9 -> 3;
    # 2 + 0.5e-9 -> 2 (a message within a step of rounding is on time)
    lat = CommParams(latency_min_s=0.2, latency_max_s=0.2, timeout_s=1.0).steps(0.1)
    assert (lat.latency_min, lat.latency_max) == (2, 2)
    lat = CommParams(latency_min_s=2 + 1.005e-9, latency_max_s=2 + 1.005e-9, timeout_s=10.0).steps(1.0)
    assert (lat.latency_min, lat.latency_max) == (3, 3)
    lat = CommParams(latency_min_s=2 + 0.5e-9, latency_max_s=2 + 0.5e-9, timeout_s=10.0).steps(1.0)
    assert (lat.latency_min, lat.latency_max) == (2, 2)
    lat = CommParams(latency_min_s=0.1, latency_max_s=0.4, timeout_s=1.0).steps(0.1)
    assert (lat.latency_min, lat.latency_max) == (1, 4)
    # timeout: floor(x / dt + 1e-9): 3 - 0.5e-9 -> 3; 3 - 1.005e-9 -> 2; 0.7 / 0.1 -> 7
    assert CommParams(timeout_s=3 - 0.5e-9).steps(1.0).timeout == 3
    assert CommParams(timeout_s=3 - 1.005e-9).steps(1.0).timeout == 2
    assert CommParams(timeout_s=0.7).steps(0.1).timeout == 7
    # recovery: ceil(x / dt - 1e-9)
    assert CommParams(recovery_s=2.0, timeout_s=5.0).steps(1.0).recovery == 2
    assert CommParams(recovery_s=2 + 1.005e-9, timeout_s=5.0).steps(1.0).recovery == 3
    assert CommParams(recovery_s=2 + 0.5e-9, timeout_s=5.0).steps(1.0).recovery == 2
    assert CommParams(recovery_s=0.0).steps(0.1).recovery == 0


def test_the_timeout_must_cover_a_beacon_period_and_the_largest_latency():
    # beacon 2 steps + latency 1 step = 3 steps: a timeout of 3 steps is enough, 2 not
    ok = CommParams(beacon_period_s=0.2, latency_max_s=0.1, timeout_s=0.3).steps(0.1)
    assert (ok.beacon_period, ok.latency_max, ok.timeout) == (2, 1, 3)
    with pytest.raises(ParameterError, match=r"CommParams.timeout_s = 0.2: is 2 steps of 0.1 s, "
                                             r"shorter than one beacon period plus the largest "
                                             r"latency \(2 \+ 1 steps\)"):
        CommParams(beacon_period_s=0.2, latency_max_s=0.1, timeout_s=0.2).steps(0.1)
    # every step, no latency: one step of timeout is enough
    assert CommParams(timeout_s=0.1).steps(0.1).timeout == 1


def test_comm_table():
    p = comm_params_from_dict({"loss_model": "none", "beacon_period_s": "none", "timeout_s": 0.7})
    assert (p.loss_model, p.beacon_period_s, p.timeout_s) == ("none", None, 0.7)
    assert comm_params_from_dict({}) == CommParams()
    # one unknown key among known ones, and two: the first is named
    with pytest.raises(ParameterError, match=r"\[comm\]: unknown key 'timout_s'; did you mean 'timeout_s'\?"):
        comm_params_from_dict({"seed": 1, "timout_s": 0.5})
    with pytest.raises(ParameterError, match=r"unknown key 'zzz'; known keys: loss_model, "):
        comm_params_from_dict({"zzz": 1, "timout_s": 0.5})
    with pytest.raises(ParameterError, match=r"^x\.toml \[comm\]: CommParams.blend_s = 0: must be > 0"):
        comm_params_from_dict({"blend_s": 0}, where="x.toml [comm]")
    with pytest.raises(ParameterError, match=r"\[comm\]: must be a table of keys, got list"):
        comm_params_from_dict([("seed", 1)])


def test_a_comm_value_of_the_wrong_kind_is_refused_with_its_key():
    # a number's field given "none" (which only the optional fields take) or a string
    with pytest.raises(ParameterError, match=r"^\[comm\]: CommParams.loss_probability = 'none': "
                                             r"must be a number$"):
        comm_params_from_dict({"loss_probability": "none"})
    with pytest.raises(ParameterError, match=r"CommParams.timeout_s = '0.5': must be a number$"):
        comm_params_from_dict({"timeout_s": "0.5"})
    with pytest.raises(ParameterError, match=r"CommParams.latency_max_s = True: must be a number$"):
        comm_params_from_dict({"latency_max_s": True})
    # an optional field says it may be unset; the seed must be whole; the model a string
    with pytest.raises(ParameterError, match=r"CommParams.beacon_period_s = 'off': must be a "
                                             r'number or "none" \(unset\)$'):
        comm_params_from_dict({"beacon_period_s": "off"})
    with pytest.raises(ParameterError, match=r"CommParams.seed = 1.5: must be a whole number$"):
        comm_params_from_dict({"seed": 1.5})
    with pytest.raises(ParameterError, match=r"CommParams.loss_model = 1: must be a string$"):
        comm_params_from_dict({"loss_model": 1})
    # the right kinds pass: ints for floats, "none" for an optional field, None itself
    p = comm_params_from_dict({"timeout_s": 1, "beacon_period_s": "none",
                               "range_loss_start_m": None, "seed": 3, "loss_model": "none"})
    assert (p.timeout_s, p.beacon_period_s, p.range_loss_start_m, p.seed) == (1, None, None, 3)
