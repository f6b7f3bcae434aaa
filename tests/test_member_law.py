"""PlatoonParams.member_law: each system's answer for each member of the paper's presets,
and the corridor's topology, the roles and the stability laws built from it.

The expected values are written out by hand from the paper (section 2 and 5.2,
hybrid_platoon_paper.md) and docs/core.md: in the hybrid
system vehicle 1 runs CTG (Eq. 6, h = 1.4 s) behind vehicle 0 and vehicles 2..n run CS
(Eq. 10) with vehicle 1 as leader, sigma_i = (i - 1) g; the CS-based system's vehicle 1
takes vehicle 0 as leader and predecessor, its followers vehicle 0 (``cs_leader``
"exogenous", Figure 1a) or vehicle 1 ("first"); the CTG-based system's vehicle i reads
min(r, i) predecessors with h_leader = 0.594 s for vehicle 1 and h_follower = 0.262 s
(r = 2) or 0.198 s (r = 3) behind it.
"""

from __future__ import annotations

import numpy as np
import pytest

from sumo_platoon.core.roles import ctg_spec
from sumo_platoon.core.topology import build_topology
from sumo_platoon.errors import ParameterError
from sumo_platoon.params import CSGains, CTGGains, MemberLaw
from sumo_platoon.presets import preset
from sumo_platoon.stability.comm import comm_position_ratios, comm_vehicle_laws
from sumo_platoon.stability.local import cross_check_local_stability, vehicle_state_matrices
from sumo_platoon.stability.platoon import position_ratios, spacing_error_ratios, vehicle_laws

# member: (law, targets, time gaps h of the member and those ahead in its errors)
EXPECTED = {
    "hybrid-5.2": {1: ("ctg", (0,), (1.4,)), 2: ("cs", (1, 1), ()), 3: ("cs", (2, 1), ()),
                   4: ("cs", (3, 1), ()), 5: ("cs", (4, 1), ())},
    "unstable-5.1": {1: ("ctg", (0,), (1.4,)), 5: ("cs", (4, 1), ())},
    "cs-5.2": {1: ("cs", (0, 0), ()), 2: ("cs", (1, 0), ()), 3: ("cs", (2, 0), ()),
               5: ("cs", (4, 0), ())},
    "ctg-r2-5.2": {1: ("ctg", (0,), (0.594,)), 2: ("ctg", (1, 0), (0.262, 0.594)),
                   3: ("ctg", (2, 1), (0.262, 0.262)), 5: ("ctg", (4, 3), (0.262, 0.262))},
    "ctg-r3-5.2": {1: ("ctg", (0,), (0.594,)), 2: ("ctg", (1, 0), (0.198, 0.594)),
                   3: ("ctg", (2, 1, 0), (0.198, 0.198, 0.594)),
                   4: ("ctg", (3, 2, 1), (0.198, 0.198, 0.198)),
                   5: ("ctg", (4, 3, 2), (0.198, 0.198, 0.198))},
}


@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_each_members_law_targets_and_time_gaps_by_hand(name):
    params = preset(name)
    for member, (law, targets, gaps) in EXPECTED[name].items():
        got = params.member_law(member)
        assert (got.member, got.law, got.targets, got.time_gaps_s) == (member, law, targets, gaps)
        assert not got.sensor_only


def test_the_derived_numbers_of_each_law():
    hybrid, ctg3 = preset("hybrid-5.2"), preset("ctg-r3-5.2")
    head, follower = hybrid.member_law(1), hybrid.member_law(4)
    assert (head.predecessors, head.leader, head.time_gap_s, head.hops) == (1, None, 1.4, (1,))
    # CS: one predecessor, the leader (vehicle 1) 3 gaps ahead: sigma_4 = 3 g; no time gap
    assert (follower.predecessors, follower.leader, follower.time_gap_s) == (1, 1, 0.0)
    assert follower.hops == (1, 3) and follower.spacing_time_gaps_s == (0.0, 0.0)
    # CTG r = 3, member 3: H_3j = h_3, h_3 + h_2, h_3 + h_2 + h_1 (h_1 = h_leader)
    m3 = ctg3.member_law(3)
    assert (m3.predecessors, m3.leader, m3.time_gap_s, m3.hops) == (3, None, 0.198, (1, 2, 3))
    assert m3.spacing_time_gaps_s == pytest.approx((0.198, 0.396, 0.99), abs=1e-15)
    cs_head = preset("cs-5.2").member_law(1)
    assert (cs_head.leader, cs_head.hops) == (0, (1, 1))  # vehicle 0 is leader and predecessor


def test_cs_leader_first_and_a_hybrids_cs_leader_setting():
    first = preset("cs-5.2").with_(cs_leader="first")
    assert [first.member_law(i).targets for i in (1, 2, 3)] == [(0, 0), (1, 1), (2, 1)]
    # the hybrid's followers take vehicle 1 whatever cs_leader says
    assert preset("hybrid-5.2").with_(cs_leader="exogenous").member_law(3).leader == 1


def test_acceleration_weights_drop_vehicle_0_only_when_unknown():
    def weights(name, member, known):
        return preset(name).with_(exogenous_acceleration_known=known).member_law(member) \
            .accel_weights(known)

    assert weights("hybrid-5.2", 1, False) == (0.0,) and weights("hybrid-5.2", 1, True) == (1.0,)
    assert weights("hybrid-5.2", 2, False) == (1.0, 1.0)
    assert weights("cs-5.2", 1, False) == (0.0, 0.0) and weights("cs-5.2", 3, False) == (1.0, 0.0)
    assert weights("ctg-r3-5.2", 3, False) == (1.0, 1.0, 0.0)
    assert weights("ctg-r3-5.2", 4, False) == (1.0, 1.0, 1.0)


def test_the_sensor_only_law():
    law = MemberLaw.sensor_only_ctg(3, 2.5)
    assert (law.law, law.targets, law.time_gaps_s, law.predecessors) == ("ctg", (2,), (2.5,), 1)
    assert law.sensor_only and law.accel_weights(True) == (0.0,)


def test_members_beyond_the_size_are_answered_and_member_0_is_refused():
    # the fleet forms platoons of vehicles whose own parameters may say a smaller size
    assert preset("ctg-r3-5.2").member_law(7).targets == (6, 5, 4)
    assert preset("hybrid-5.2").member_law(9).targets == (8, 1)
    with pytest.raises(ParameterError, match="member index 0"):
        preset("hybrid-5.2").member_law(0)


@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_topology_rows_are_the_member_laws(name):
    params = preset(name)
    top = build_topology([params], chained=False)
    g = params.delays.g_s
    hop = params.vehicle.length_m + params.vehicle.standstill_gap_m
    for k in top.controlled:
        law = params.member_law(int(top.member[k]))
        index = {int(top.member[v]): int(v) for v in range(top.n_vehicles)}
        if law.law == "ctg":
            row = int(np.flatnonzero(top.ctg.vehicle == k)[0])
            r = law.predecessors
            assert top.ctg.pred[row, :r].tolist() == [index[t] for t in law.targets]
            assert top.ctg.delay_s[row, :r] == pytest.approx([h * g for h in law.hops])
            assert top.ctg.time_gap_s[row, :r] == pytest.approx(law.spacing_time_gaps_s)
            assert top.eq_gap_per_speed_s[k] == pytest.approx(law.time_gap_s + g)
        else:
            row = int(np.flatnonzero(top.cs.vehicle == k)[0])
            assert int(top.cs.pred[row]) == index[law.targets[0]] == index[law.member - 1]
            assert int(top.cs.leader[row]) == index[law.leader]
            assert top.cs.leader_delay_s[row] == pytest.approx(law.hops[1] * g)
            assert top.cs.leader_spacing_m[row] == pytest.approx(law.hops[1] * hop)
            assert top.eq_gap_per_speed_s[k] == pytest.approx(g)


@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_stability_laws_read_the_member_laws(name):
    params = preset(name)
    g = params.delays.g_s
    for law_z, law_x in zip(vehicle_laws(params), comm_vehicle_laws(params), strict=True):
        law = params.member_law(law_z.member)
        assert [t.source for t in law_z.terms] == list(law.targets)
        assert [t.delay_s for t in law_z.terms] == pytest.approx([h * g for h in law.hops])
        # the communication form splits the predecessor's sensed and received terms
        assert {t.source for t in law_x.terms} == set(law.targets)
    matrices = vehicle_state_matrices(params)
    for member, m in matrices.items():
        law = params.member_law(member)
        if law.law == "ctg":  # -(r k_v + k_s sum H_ij) / phi on the speed
            expected = -(law.predecessors * params.ctg.k_v
                         + params.ctg.k_s * sum(law.spacing_time_gaps_s))
            assert m[2, 1] * params.vehicle.actuation_lag_s == pytest.approx(expected)


def test_roles_ask_the_member_law():
    ctg3 = preset("ctg-r3-5.2")
    spec = ctg_spec(ctg3, 4, (5.0, 5.0, 5.0), (1.0, 1.0, 1.0))
    assert spec.time_gap_s == ctg3.member_law(4).spacing_time_gaps_s


@pytest.mark.parametrize("name", ["cs-5.2", "hybrid-5.2", "ctg-r3-5.2"])
def test_topology_weights_drop_an_unknown_vehicle_0_where_the_member_law_reads_it(name):
    params = preset(name).with_(exogenous_acceleration_known=False)
    top = build_topology([params], chained=False)
    for k in top.controlled:
        law = params.member_law(int(top.member[k]))
        weights = law.accel_weights(False)
        if law.law == "ctg":
            row = int(np.flatnonzero(top.ctg.vehicle == k)[0])
            assert top.ctg.accel_weight[row, : law.predecessors].tolist() == list(weights)
        else:
            row = int(np.flatnonzero(top.cs.vehicle == k)[0])
            got = (float(top.cs.pred_accel_weight[row]), float(top.cs.leader_accel_weight[row]))
            assert got == weights
    if name == "cs-5.2":  # by hand: member 3 senses vehicle 2 (1.0), leader vehicle 0 (0.0)
        row = int(np.flatnonzero(top.cs.vehicle == 3)[0])
        assert (top.cs.pred_accel_weight[row], top.cs.leader_accel_weight[row]) == (1.0, 0.0)


def test_local_cross_check_covers_the_members_that_run_each_law():
    def pattern(params):
        cc = cross_check_local_stability(params)
        return cc.prop1_holds is not None, cc.prop2_holds is not None

    hybrid, cs = preset("hybrid-5.2"), preset("cs-5.2")
    assert pattern(hybrid) == (True, True) and pattern(hybrid.with_(size=2)) == (True, True)
    assert pattern(hybrid.with_(size=1)) == (False, True)  # the CTG head alone
    assert pattern(cs) == (True, False) and pattern(cs.with_(size=1)) == (True, False)
    assert pattern(preset("ctg-r3-5.2")) == (False, True)
    # Prop. 2 is vehicle 1's: its h_leader 0.5 s holds (slack 1 x 0.6 - 0.5 x 1 = 0.1),
    # the followers' 0.2 s would not (0.3 - 0.5 = -0.2)
    cc = cross_check_local_stability(BINDING_H)
    assert cc.prop2_holds is True and cc.ctg_eigen_holds is True
    # lambda = 0: Eq. 11's second slack (q1 + q4) lambda is 0 and M has a pole at 0
    flat = cross_check_local_stability(cs.with_(cs=CSGains(q1=0.4, q3=0.9, q4=0.6, lam=0.0)))
    assert flat.prop1_holds is False and flat.cs_eigen_holds is False
    # k_s = 0: Eq. 12's slack k_p is 0 and vehicle 1's M has a pole at 0
    no_ks = BINDING_H.with_(ctg=CTGGains(k_s=0.0, k_v=0.1, k_a=0.0, time_gap_s=0.5))
    flat = cross_check_local_stability(no_ks)
    assert flat.prop2_holds is False and flat.ctg_eigen_holds is False


# a CTG platoon whose Prop. 2 slack (1 + k_a)(k_v + h k_s) - phi k_s binds on h
BINDING_H = preset("ctg-r2-5.2").with_(
    size=2, ctg=CTGGains(k_s=1.0, k_v=0.1, k_a=0.0, time_gap_s=0.5), follower_time_gap_s=0.2)


def test_spacing_error_ratios_add_the_time_gap_term_of_ctg_members_only():
    w = np.array([0.05, 0.4, 2.0])
    z = 1j * w
    for name, size in (("hybrid-5.2", 3), ("ctg-r2-5.2", 3)):
        params = preset(name).with_(size=size)
        t = position_ratios(params, w)
        delay = np.exp(-params.delays.g_s * z)
        # Eq. 5 (CTG, with h_i) and Eq. 8 (CS): e^{-g z} T_{i-1} - T_i [- h_i z T_i]
        h = {"hybrid-5.2": (1.4, 0.0, 0.0), "ctg-r2-5.2": (0.594, 0.262, 0.262)}[name]
        errors = [delay * t[i - 1] - t[i] - h[i - 1] * z * t[i] for i in (1, 2, 3)]
        expected = np.array([errors[1] / errors[0], errors[2] / errors[1]])
        assert np.allclose(spacing_error_ratios(params, w), expected, rtol=1e-12, atol=0)


def test_a_degraded_member_reads_its_predecessor_sensed_at_g():
    params = preset("hybrid-5.2")
    laws = comm_vehicle_laws(params, 0.3, frozenset({2}), 1.7)
    (term,) = laws[1].terms  # member 2: Eq. 6 on vehicle 1 alone, no communicated term
    assert (term.source, term.delay_s) == (1, params.delays.g_s)
    assert [t.source for t in laws[2].terms] == [2, 2, 1]  # member 3 keeps its CS law


@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_the_communication_form_at_age_0_is_the_platoons_with_vehicle_0_unknown(name):
    params = preset(name).with_(exogenous_acceleration_known=False)
    w = np.array([0.05, 0.4, 2.0])
    assert np.allclose(comm_position_ratios(params, w, 0.0), position_ratios(params, w),
                       rtol=1e-12, atol=1e-15)


def test_the_communication_forms_sources_and_ages_by_hand():
    x, g = 0.3, 0.1

    def looked_at(name, member):
        law = comm_vehicle_laws(preset(name), x)[member - 1]
        return [(t.source, round(t.delay_s, 9)) for t in law.terms]

    def ages(*pairs):
        return [(source, round(age_s, 9)) for source, age_s in pairs]

    # the predecessor's position and speed sensed at g, its acceleration received x older;
    # the others received: j g + x (CTG), sigma_i + x (CS leader)
    assert looked_at("hybrid-5.2", 3) == ages((2, g), (2, g + x), (1, 2 * g + x))
    assert looked_at("ctg-r3-5.2", 3) == ages((2, g), (2, g + x), (1, 2 * g + x),
                                                 (0, 3 * g + x))
    assert looked_at("cs-5.2", 4) == ages((3, g), (3, g + x), (0, 4 * g + x))
    # CS vehicle 1: vehicle 0 is leader and predecessor, its position and speed sensed
    assert looked_at("cs-5.2", 1) == ages((0, g), (0, g + x), (0, g), (0, g + x))
