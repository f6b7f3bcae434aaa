"""The link model against its own definition: Gilbert-Elliott statistics, ages, seeds, slots."""

import math

import numpy as np
import pytest

from sumo_platoon.comm.links import LinkTable
from sumo_platoon.comm.params import CommParams, GilbertElliott, comm_params_from_dict
from sumo_platoon.errors import ParameterError


def _ages(params, steps, links=1, step_s=0.1, **advance):
    table = LinkTable(params, step_s, capacity=links)
    table.add(np.zeros(links, int), np.arange(1, links + 1))
    return np.array([table.advance(**advance).copy() for _ in range(steps)])


def _loss_runs(ages):
    """With one beacon per step and no latency a message is lost exactly when the age is > 0;
    a run of lost messages ends where the age drops back to 0, at the age it had reached."""
    lost = ages > 0
    ends = lost[:-1] & ~lost[1:]
    return lost, ages[:-1][ends]


@pytest.mark.parametrize("loss, burst", [(0.2, 4.0), (0.05, 2.0), (0.4, 10.0)])
def test_gilbert_chain_matches_stationary_loss_and_mean_burst(loss, burst):
    chain = GilbertElliott.from_loss_and_burst(loss, burst)
    params = CommParams(loss_model="gilbert_elliott", loss_probability=loss, mean_burst_length=burst,
                        seed=3, timeout_s=1.0)
    ages = _ages(params, 1500, links=800)[300:]  # burn-in: links start in Good
    lost, runs = _loss_runs(ages)
    # the loss indicator of a two-state chain is correlated with rho = 1 - p_gb - p_bg:
    # the variance of its mean grows by (1 + rho) / (1 - rho)
    rho = 1.0 - chain.p_good_bad - chain.p_bad_good
    sigma = math.sqrt(loss * (1 - loss) / lost.size * (1 + rho) / (1 - rho))
    assert abs(lost.mean() - loss) < 5 * sigma
    # run lengths are geometric with mean 1/p_bg: variance (1 - p) / p^2
    p = chain.p_bad_good
    assert abs(runs.mean() - burst) < 5 * math.sqrt((1 - p) / p**2 / runs.size)
    assert abs(runs.mean() - burst) < 0.05 * burst


def test_general_gilbert_elliott_stationary_loss():
    params = CommParams(loss_model="gilbert_elliott", ge_p_good_bad=0.05, ge_p_bad_good=0.25,
                        ge_loss_good=0.05, ge_loss_bad=0.7, seed=1, timeout_s=2.0)
    expected = (0.25 * 0.05 + 0.05 * 0.7) / 0.3  # pi_G l_G + pi_B l_B
    assert params.chain().stationary_loss == pytest.approx(expected)
    lost = _ages(params, 1500, links=800)[300:] > 0
    assert abs(lost.mean() - expected) < 0.01


def test_bernoulli_loss_is_independent():
    params = CommParams(loss_model="bernoulli", loss_probability=0.3, seed=5, timeout_s=2.0)
    lost, runs = _loss_runs(_ages(params, 1000, links=500)[10:])
    assert abs(lost.mean() - 0.3) < 5 * math.sqrt(0.21 / lost.size)
    assert runs.mean() == pytest.approx(1 / 0.7, rel=0.02)  # geometric runs of an independent loss


def test_perfect_link_gives_the_planned_delay_always():
    assert np.all(_ages(CommParams(), 500, links=7) == 0)


def test_constant_latency_and_beacon_period():
    ages = _ages(CommParams(latency_min_s=0.3, latency_max_s=0.3), 50)
    assert ages[:3, 0].tolist() == [0, 1, 2] and np.all(ages[3:] == 3)
    ages = _ages(CommParams(beacon_period_s=0.3), 30)
    assert ages[:9, 0].tolist() == [0, 1, 2] * 3
    with pytest.raises(ParameterError, match="beacon_period_s.*whole number"):
        CommParams(beacon_period_s=0.25).steps(0.1)


def test_uniform_latency_stays_in_its_bounds_and_covers_them():
    ages = _ages(CommParams(latency_min_s=0.1, latency_max_s=0.4, seed=2, timeout_s=1.0), 400, links=50)[5:]
    assert ages.min() >= 1 and ages.max() <= 4
    assert set(np.unique(ages)) == {1, 2, 3, 4}


def test_range_loss():
    params = CommParams(range_loss_start_m=100.0, range_loss_end_m=300.0, seed=4, timeout_s=5.0)
    d = np.array([50.0, 200.0, 400.0])
    table = LinkTable(params, 0.1, capacity=3)
    table.add([0, 0, 0], [1, 2, 3])
    received = np.array([table.advance(distance_m=d) == 0 for _ in range(4000)])
    assert received[:, 0].all() and not received[100:, 2].any()
    assert received[:, 1].mean() == pytest.approx(0.5, abs=0.03)
    with pytest.raises(ParameterError, match="distances"):
        table.advance()


def test_deterministic_under_seed():
    params = CommParams(loss_model="gilbert_elliott", loss_probability=0.3, mean_burst_length=3,
                        latency_max_s=0.2, seed=11)
    a, b = _ages(params, 300, links=20), _ages(params, 300, links=20)
    c = _ages(CommParams(loss_model="gilbert_elliott", loss_probability=0.3, mean_burst_length=3,
                         latency_max_s=0.2, seed=12), 300, links=20)
    assert np.array_equal(a, b) and not np.array_equal(a, c)


def test_slots_are_reused_and_grow():
    table = LinkTable(CommParams(), 0.1, capacity=2)
    first = table.add([0, 1], [1, 2])
    table.remove(first[:1])
    again = table.add([5], [6])
    assert again.tolist() == [first[0]]
    more = table.add([1, 2, 3], [2, 3, 4])
    assert table.capacity >= 5 and len(set(more.tolist()) | {again[0], first[1]}) == 5
    table.advance()
    assert np.all(table.extra_age[table.active] == 0)
    silent = table.add([9], [10], fresh=False)
    assert table.advance()[silent[0]] == 0  # the first beacon arrives at once
    table.remove(again)
    with pytest.raises(ParameterError, match="not open"):
        table.remove(again)


def test_muted_sender_ages_by_one_a_step():
    table = LinkTable(CommParams(), 0.1, capacity=2)
    table.add([0, 1], [1, 2])
    ages = [table.advance(muted=np.array([True, False])).copy() for _ in range(5)]
    # added fresh at step 0 (the message of step 0 is held), then nothing new arrives
    assert [a[0] for a in ages] == [0, 1, 2, 3, 4] and all(a[1] == 0 for a in ages)


@pytest.mark.parametrize("kwargs, match", [
    ({"loss_model": "bernoulli", "loss_probability": 1.0}, "loss_probability = 1.0"),
    ({"loss_probability": 0.1}, "loss_model 'none'"),
    ({"loss_model": "gilbert_elliott", "loss_probability": 0.9, "mean_burst_length": 1.0}, "> 1"),
    ({"mean_burst_length": 0.5}, "mean_burst_length"),
    ({"loss_model": "wifi"}, "loss_model"),
    ({"latency_min_s": 0.3, "latency_max_s": 0.1}, "latency_max_s"),
    ({"range_loss_start_m": 10.0}, "go together"),
    ({"timeout_s": float("nan")}, "finite"),
    ({"seed": -1}, "seed"),
    ({"ge_p_good_bad": 0.1}, "all four"),
])
def test_bad_values_refused(kwargs, match):
    with pytest.raises(ParameterError, match=match):
        CommParams(**kwargs)


def test_timeout_must_outlast_a_perfect_link():
    with pytest.raises(ParameterError, match="timeout_s.*every receiver would degrade"):
        CommParams(beacon_period_s=0.5, timeout_s=0.3).steps(0.1)


def test_comm_table_with_did_you_mean():
    p = comm_params_from_dict({"loss_model": "bernoulli", "loss_probability": 0.1,
                               "degraded_time_gap_s": "none"})
    assert p.loss_probability == 0.1 and p.degraded_time_gap_s is None
    with pytest.raises(ParameterError, match=r"\[comm\]: unknown key 'loss_probabilty'; did you mean 'loss_probability'"):
        comm_params_from_dict({"loss_probabilty": 0.1})
    with pytest.raises(ParameterError, match=r"\[comm\]: CommParams.timeout_s = 'x'"):
        comm_params_from_dict({"timeout_s": "x"})
