"""The link model against its own definition: Gilbert-Elliott statistics, ages, seeds, slots."""

from __future__ import annotations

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


# comm/links.py against a direct loop over links and steps, and at exact probabilities.
#
# tests/test_comm_links.py checks the link model's statistics; these pin its realisation.
# The module's docstring fixes the random stream (one (k, capacity) float32 block per step
# from PCG64(seed), k the rows the model uses: chain and loss, range, latency), so a run is
# reproducible from the seed: ``_reference_ages`` replays that stream with a plain loop per
# link and step (its own chain, loss, range, latency and delivery, written from the
# docstring), and the table must give the same ages at every step. Where a draw equals a
# probability exactly, P(lost) = p means lost iff u < p: delivered at u == p.


STEP_S = 0.1


def _reference_ages(params, n_links, n_steps, capacity, phase=None, distance_m=None, muted=None,
                    fresh=False):
    """Ages (steps x links) by a loop, from the stream the docstring describes."""
    p_gb, p_bg, loss_g, loss_b = 0.0, 1.0, 0.0, 0.0
    if params.loss_model == "bernoulli":
        loss_g = loss_b = params.loss_probability
    elif params.loss_model == "gilbert_elliott":
        p_gb, p_bg = params.ge_p_good_bad, params.ge_p_bad_good
        loss_g, loss_b = params.ge_loss_good, params.ge_loss_bad
    beacon = 1 if params.beacon_period_s is None else round(params.beacon_period_s / STEP_S)
    lo = round(params.latency_min_s / STEP_S)
    hi = round(params.latency_max_s / STEP_S)
    ranged = params.range_loss_start_m is not None
    rows = (2 if p_gb > 0 else (1 if loss_g > 0 else 0)) + ranged + (hi > lo)
    rng = np.random.Generator(np.random.PCG64(params.seed))
    phase = [0] * n_links if phase is None else list(phase)
    bad = [False] * n_links
    newest = [0 if fresh else None] * n_links
    in_flight = [[] for _ in range(n_links)]  # (arrival step, send step)
    ages = np.zeros((n_steps, n_links))
    for t in range(n_steps):
        u = rng.random((rows, capacity), dtype=np.float32) if rows else None
        for i in range(n_links):
            row = 0
            send = (t + phase[i]) % beacon == 0 and not (muted is not None and muted[t][i])
            if p_gb > 0:
                if send:
                    bad[i] = bool(u[0, i] >= p_bg) if bad[i] else bool(u[0, i] < p_gb)
                    send = bool(u[1, i] >= (loss_b if bad[i] else loss_g))
                row = 2
            elif loss_g > 0:
                send = send and bool(u[0, i] >= loss_g)
                row = 1
            if ranged:
                width = params.range_loss_end_m - params.range_loss_start_m
                p = min(max((distance_m[i] - params.range_loss_start_m) / width, 0.0), 1.0)
                send = send and bool(u[row, i] >= p)
                row += 1
            latency = lo + int(float(u[row, i]) * (hi - lo + 1)) if hi > lo else lo
            if send:
                in_flight[i].append((t + latency, t))
            due = [s for a, s in in_flight[i] if a == t]
            if due:
                newest[i] = max(due) if newest[i] is None else max(newest[i], *due)
            ages[t, i] = np.inf if newest[i] is None else t - newest[i]
    return ages


def _table_ages(params, n_links, n_steps, capacity=None, phase=None, distance_m=None, muted=None,
                fresh=False):
    table = LinkTable(params, STEP_S) if capacity is None else LinkTable(params, STEP_S, capacity)
    table.add(np.zeros(n_links, int), np.arange(1, n_links + 1), fresh=fresh, phase=phase)
    out = []
    for t in range(n_steps):
        kw = {}
        if distance_m is not None:
            kw["distance_m"] = np.resize(np.asarray(distance_m, float), table.capacity)
        if muted is not None:
            kw["muted"] = np.resize(np.asarray(muted[t]), table.capacity)
        age = table.advance(**kw)[:n_links].astype(float)
        age[age > 10 ** 15] = np.inf  # never received: t - NEVER
        out.append(age)
    return np.array(out), table


GE = dict(loss_model="gilbert_elliott", ge_p_good_bad=0.3, ge_p_bad_good=0.4, ge_loss_good=0.1,
          ge_loss_bad=0.8)


@pytest.mark.parametrize("params, phase, distance_m, mute", [
    # the chain with losses in both states, range loss, uniform latency 1..3 steps, beacon
    # every 2 steps with phases 0 and 1, a muted sender
    (CommParams(**GE, range_loss_start_m=10.0, range_loss_end_m=50.0, latency_min_s=0.1,
                latency_max_s=0.3, beacon_period_s=0.2, timeout_s=1.0, seed=5),
     [0, 1, 1, 0, 1], [5.0, 20.0, 30.0, 45.0, 60.0], True),
    # Bernoulli, beacon every 3 steps with phase 1 and 2 (t + phase, not t - phase)
    (CommParams(loss_model="bernoulli", loss_probability=0.35, beacon_period_s=0.3, timeout_s=1.0,
                seed=8), [1, 2, 0], None, False),
    # no loss, a constant latency of one step: the ring of two slots, no random draw
    (CommParams(latency_min_s=0.1, latency_max_s=0.1, seed=1), None, None, True),
    # no loss, uniform latency 0..2 steps: the latency is the only row drawn
    (CommParams(latency_max_s=0.2, timeout_s=1.0, seed=3), None, None, False),
    # beacon every 2 steps, no latency: the fast path is for a period of 1 only
    (CommParams(beacon_period_s=0.2, seed=2), [0, 1], None, False),
])
def test_ages_are_the_documented_stream_replayed_by_a_loop(params, phase, distance_m, mute):
    n = len(phase) if phase is not None else 3
    steps = 60
    muted = [[mute and 20 <= t < 30 and i == 0 for i in range(n)] for t in range(steps)]
    got, table = _table_ages(params, n, steps, phase=phase, distance_m=distance_m, muted=muted)
    assert table.capacity == 16  # the default; the block drawn is 16 wide
    want = _reference_ages(params, n, steps, 16, phase=phase, distance_m=distance_m, muted=muted)
    np.testing.assert_array_equal(got, want)
    assert np.isfinite(want).any() and (want > 0).any()  # something is delivered, something late


def test_the_block_drawn_is_as_wide_as_the_table_and_grows_by_doubling():
    params = CommParams(**GE, timeout_s=1.0, seed=4)
    table = LinkTable(params, STEP_S, capacity=4)
    table.add(np.zeros(3, int), np.arange(1, 4))
    assert table.capacity == 4
    table.add(np.zeros(2, int), np.arange(4, 6))  # 5 links in 4 slots: max(2 x 4, 4 + 1) = 8
    assert table.capacity == 8
    table.add(np.zeros(12, int), np.arange(6, 18))  # 17 in 8: max(2 x 8, 8 + 9) = 17
    assert table.capacity == 17
    # a wider table draws another block each step: the same seed, other ages
    got, _ = _table_ages(params, 3, 40, capacity=17)
    np.testing.assert_array_equal(got, _reference_ages(params, 3, 40, 17))
    assert not np.array_equal(got, _reference_ages(params, 3, 40, 16))


def _first_draws(seed, rows, capacity=1):
    rng = np.random.Generator(np.random.PCG64(seed))
    return [rng.random((rows, capacity), dtype=np.float32) for _ in range(2)]


def _first_ages(params, steps=2):
    table = LinkTable(params, STEP_S, capacity=1)
    table.add([0], [1], fresh=False)
    return [int(table.advance()[0]) for _ in range(steps)]


NEVER_AGE = 10 ** 15  # an age above this: nothing received yet


def test_a_bernoulli_draw_equal_to_the_loss_delivers():
    u = float(_first_draws(21, 1)[0][0, 0])
    assert _first_ages(CommParams(loss_model="bernoulli", loss_probability=u, seed=21), 1) == [0]
    above = float(np.nextafter(np.float32(u), np.float32(1.0)))  # the next float32 up: lost
    assert _first_ages(CommParams(loss_model="bernoulli", loss_probability=above, seed=21), 1)[0] \
        > NEVER_AGE


def test_chain_draws_equal_to_its_probabilities():
    seed = 22
    (u0, u1) = _first_draws(seed, 2)
    ge = dict(loss_model="gilbert_elliott", seed=seed, timeout_s=1.0)
    # Good -> Bad with p = u: u < p is false, the link stays Good and loses nothing
    stay = CommParams(**ge, ge_p_good_bad=float(u0[0, 0]), ge_p_bad_good=0.5, ge_loss_good=0.0,
                      ge_loss_bad=1.0)
    assert _first_ages(stay, 1) == [0]
    # in Good, a loss draw equal to loss_good: delivered
    keep = CommParams(**ge, ge_p_good_bad=1e-12, ge_p_bad_good=0.5, ge_loss_good=float(u0[1, 0]),
                      ge_loss_bad=1.0)
    assert _first_ages(keep, 1) == [0]
    # Bad at step 0 (p_gb = 1); at step 1 the draw equals p_bg: it stays Bad (leaves iff
    # u < p_bg) and Bad loses all, so nothing is ever received
    bad = CommParams(**ge, ge_p_good_bad=1.0, ge_p_bad_good=float(u1[0, 0]), ge_loss_good=0.0,
                     ge_loss_bad=1.0)
    assert min(_first_ages(bad, 2)) > NEVER_AGE
    # ...while p_bg just above the draw takes it back to Good, which delivers at step 1
    up = float(np.nextafter(np.float32(u1[0, 0]), np.float32(1.0)))
    back = CommParams(**ge, ge_p_good_bad=1.0, ge_p_bad_good=up, ge_loss_good=0.0, ge_loss_bad=1.0)
    assert _first_ages(back, 2)[1] == 0


def test_a_range_draw_equal_to_the_range_loss_delivers():
    u = float(_first_draws(23, 1)[0][0, 0])
    params = CommParams(range_loss_start_m=0.0, range_loss_end_m=1.0, seed=23, timeout_s=1.0)
    for d, delivered in ((u, True), (float(np.nextafter(np.float32(u), np.float32(1.0))), False),
                         (2.0, False), (0.0, True)):
        table = LinkTable(params, STEP_S, capacity=1)
        table.add([0], [1], fresh=False)
        assert (table.advance(distance_m=np.array([d]))[0] == 0) == delivered, d


@pytest.mark.parametrize("capacity", [0, -1, 2.5, "4"])
def test_capacity_must_be_a_whole_number_of_at_least_one(capacity):
    with pytest.raises(ParameterError, match=f"LinkTable capacity = {capacity!r}: must be a whole"):
        LinkTable(CommParams(), STEP_S, capacity=capacity)
    assert LinkTable(CommParams(), STEP_S, capacity=1).capacity == 1


def test_closed_slots_have_no_sender_and_no_receiver():
    # -1 on a closed slot: callers index per-vehicle arrays with sender / receiver and mask by
    # `active`; -1 is a valid index into any such array and names no vehicle
    table = LinkTable(CommParams(), STEP_S, capacity=3)
    assert table.sender.tolist() == [-1] * 3 and table.receiver.tolist() == [-1] * 3
    slots = table.add([4, 5], [6, 7])
    table.remove(slots[:1])
    assert table.sender.tolist() == [-1, 5, -1] and table.receiver.tolist() == [-1, 7, -1]
    assert table.active.tolist() == [False, True, False]
