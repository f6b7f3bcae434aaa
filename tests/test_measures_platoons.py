"""Platoon episodes and corridor measures from formation events and FCD, by hand."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from sumo_platoon.measures.platoons import corridor_measures, episode_table, membership
from sumo_platoon.measures.vtmicro import rates


def _fcd(vehicles, times, speed=10.0, accel=0.0):
    rows = [(t, v, speed, accel, 10.0 * t) for v in vehicles for t in times]
    return pd.DataFrame(rows, columns=["time_s", "vehicle", "speed_mps", "accel_mps2", "x_m"])


EVENTS = pd.DataFrame(
    [(0.0, "A", 0, "leader", 1, "form"), (0.0, "B", 0, "follower", 2, "join"),
     (0.0, "C", 1, "leader", 1, "form"), (5.0, "B", 0, "follower", 2, "leave"),
     (9.0, "C", 1, "leader", 1, "exogenous")],
    columns=["time_s", "vehicle", "platoon", "role", "member", "event"])


def test_each_sample_carries_its_place_until_the_vehicle_leaves():
    m = membership(EVENTS, _fcd(["A", "B", "C", "H"], np.arange(10.0)))
    assert set(m["vehicle"]) == {"A", "B", "C"}  # H, a human, had no place
    assert sorted(m.loc[m["vehicle"] == "B", "time_s"]) == [0.0, 1.0, 2.0, 3.0, 4.0]
    size_a = m[m["vehicle"] == "A"].set_index("time_s")["size"]
    assert list(size_a) == [2] * 5 + [1] * 5
    assert m["step_km"].iloc[0] == pytest.approx(10.0 * 1.0 / 1000.0)


def test_corridor_measures_by_hand():
    m = membership(EVENTS, _fcd(["A", "B", "C"], np.arange(10.0)))
    c = corridor_measures(m, duration_s=9.0)
    # 10 + 5 + 10 samples of 10 m; A and B together for 5 samples each
    assert c["cav_km"] == pytest.approx(0.25)
    assert c["platooned_km"] == pytest.approx(0.10)
    assert c["platooned_share"] == pytest.approx(0.4)
    assert c["mean_platoon_size"] == pytest.approx((5 * 2 + 5 * 1 + 5 * 2 + 10 * 1) / 25)
    assert c["size_distribution"] == {1: pytest.approx(15 / 25), 2: pytest.approx(10 / 25)}
    assert c["episodes_per_hour"] == pytest.approx(3600 * 2 / 9.0)


def test_episodes_by_hand():
    fcd = _fcd(["A", "B", "C"], np.arange(10.0))
    fcd.loc[(fcd["vehicle"] == "A") & (fcd["time_s"] == 4.0), "accel_mps2"] = 2.0
    m = membership(EVENTS, fcd)
    ep = episode_table(EVENTS, m).set_index("platoon")
    assert list(ep.index) == [0, 1]
    assert ep.loc[0, "max_size"] == 2 and ep.loc[0, "mean_size"] == pytest.approx(1.5)
    assert ep.loc[0, "vehicles"] == 2 and ep.loc[0, "duration_s"] == pytest.approx(10.0)
    assert ep.loc[0, "member_km"] == pytest.approx(0.15)
    # A's acceleration jumps 0 -> 2 -> 0 m/s^2 in 1 s steps: |jerk| 2 m/s^3
    assert ep.loc[0, "max_jerk_mps3"] == pytest.approx(2.0)
    assert ep.loc[1, "max_jerk_mps3"] == pytest.approx(0.0)
    assert ep.loc[0, "joins"] == 1 and ep.loc[1, "joins"] == 0
    # C alone: 10 member-seconds at 36 km/h and a = 0, at the VT-Micro rate for that state
    rate = float(rates(np.array([10.0]), np.array([0.0]))["fuel"][0])
    assert 1e-4 < rate < 1e-3  # L/s: between idle (4.4e-4) and motorway rates
    assert ep.loc[1, "fuel_L"] == pytest.approx(10 * rate, rel=1e-12)
    assert ep.loc[0, "fuel_L"] > 15 * rate  # A's one accelerating second costs more


def test_the_last_event_of_a_vehicle_at_one_time_is_its_place_and_a_leave_ends_it():
    events = pd.DataFrame(
        [(2.0, "A", 0, "leader", 1, "form"), (0.0, "A", 5, "follower", 2, "join"),
         (0.0, "A", 7, "follower", 3, "reindex"), (4.0, "A", 0, "free", 1, "leave")],
        columns=["time_s", "vehicle", "platoon", "role", "member", "event"])
    m = membership(events, _fcd(["A"], np.arange(0.0, 6.0, 0.5)))
    by_t = m.set_index("time_s")
    # unsorted events are ordered; at t = 0 the later row (reindex, platoon 7) wins
    assert list(by_t.loc[[0.0, 1.5], "platoon"]) == [7, 7]
    assert list(by_t.loc[[2.0, 3.5], "platoon"]) == [0, 0] and by_t.loc[2.0, "member"] == 1
    assert by_t.index.max() == 3.5  # from the leave at 4 s on, no place
    assert m["step_km"].iloc[0] == pytest.approx(10.0 * 0.5 / 1000.0)  # the FCD's own step


def test_membership_of_a_run_without_cav_samples_is_empty_with_its_columns():
    m = membership(EVENTS, _fcd(["H"], np.arange(3.0)))
    assert m.empty and list(m.columns) == ["time_s", "vehicle", "platoon", "member", "role",
                                           "size", "speed_mps", "accel_mps2", "step_km"]
    one = membership(EVENTS, _fcd(["A"], np.array([0.0])))  # one time: a step of 1 s
    assert one["step_km"].tolist() == [pytest.approx(0.01)]


def test_corridor_measures_of_nothing_and_of_a_standstill():
    empty = corridor_measures(membership(EVENTS, _fcd(["H"], np.arange(3.0))), 10.0)
    assert empty["cav_km"] == 0.0 and empty["platooned_km"] == 0.0
    assert np.isnan(empty["platooned_share"]) and np.isnan(empty["mean_platoon_size"])
    assert empty["size_distribution"] == {} and empty["episodes_per_hour"] == 0.0
    still = corridor_measures(membership(EVENTS, _fcd(["A", "B"], np.arange(3.0), speed=0.0)),
                              0.0)
    assert still["cav_km"] == 0.0 and np.isnan(still["platooned_share"])
    assert still["episodes_per_hour"] == pytest.approx(3600 * 1 / 1e-9)  # no division by 0


def test_splits_count_cut_ins_and_a_lone_sample_has_no_jerk():
    events = pd.DataFrame(
        [(0.0, "A", 0, "leader", 1, "form"), (0.0, "B", 0, "follower", 2, "join"),
         (2.0, "B", 1, "leader", 1, "cut-in"), (3.0, "C", 1, "follower", 2, "split"),
         (3.0, "C", 1, "follower", 2, "join")],
        columns=["time_s", "vehicle", "platoon", "role", "member", "event"])
    fcd = pd.concat([_fcd(["A", "B"], np.arange(5.0)), _fcd(["C"], np.array([3.0]))])
    ep = episode_table(events, membership(events, fcd)).set_index("platoon")
    assert ep.loc[1, "splits"] == 2 and ep.loc[1, "joins"] == 1 and ep.loc[0, "splits"] == 0
    assert ep.loc[1, "vehicles"] == 2 and ep.loc[1, "max_size"] == 2
    assert ep.loc[0, "start_s"] == 0.0 and ep.loc[0, "end_s"] == 4.0
    assert ep.loc[1, "start_s"] == 2.0 and ep.loc[1, "duration_s"] == pytest.approx(3.0)


def test_a_run_folder_gets_its_episodes_and_measures(tmp_path):
    import json

    from sumo_platoon.measures.platoons import platoon_measures_for_run, read_events

    assert platoon_measures_for_run(tmp_path) is None  # no platoons.csv
    (tmp_path / "platoons.csv").write_text("time_s,vehicle,platoon,role,member,event,detail\n")
    assert platoon_measures_for_run(tmp_path) is None  # no event
    EVENTS.assign(detail="").to_csv(tmp_path / "platoons.csv", index=False)
    rows = "".join(f'<timestep time="{t:.1f}">'
                   + "".join(f'<vehicle id="{v}" x="{10 * t:.1f}" y="0" speed="10" pos="0" '
                             f'lane="e_0" acceleration="0"/>' for v in "ABC") + "</timestep>"
                   for t in range(10))
    (tmp_path / "fcd.xml").write_text(f"<fcd-export>{rows}</fcd-export>\n")
    corridor = platoon_measures_for_run(tmp_path)
    assert corridor["episodes"] == 2 and corridor["events"] == {"form": 2, "join": 1,
                                                                "leave": 1, "exogenous": 1}
    assert corridor["platooned_share"] == pytest.approx(0.4)
    text = (tmp_path / "platoon_measures.json").read_text()
    assert text.endswith("}\n") and json.loads(text)["cav_km"] == pytest.approx(0.25)
    episodes = pd.read_csv(tmp_path / "platoon_episodes.csv")
    assert list(episodes["platoon"]) == [0, 1] and list(episodes["max_size"]) == [2, 1]
    with pytest.raises(Exception, match="no column"):
        (tmp_path / "bad.csv").write_text("time_s,vehicle\n0,A\n")
        read_events(tmp_path / "bad.csv")


def _events(rows):
    return pd.DataFrame(rows, columns=["time_s", "vehicle", "platoon", "role", "member", "event"])


def test_each_sample_carries_its_role_and_a_two_sample_fcd_its_own_step():
    m = membership(EVENTS, _fcd(["A", "B", "C"], np.arange(10.0)))
    roles = m.groupby("vehicle")["role"].unique()
    assert [list(roles[v]) for v in "ABC"] == [["leader"], ["follower"], ["leader"]]
    assert list(m.loc[m["vehicle"] == "B", "member"].unique()) == [2]
    # two FCD times 0.5 s apart: the step is 0.5 s (a single time is taken as 1 s)
    two = membership(EVENTS, _fcd(["A"], np.array([0.0, 0.5])))
    assert two["step_km"].tolist() == [pytest.approx(0.005)] * 2


def test_episode_step_comes_from_membership_else_one_second():
    m = membership(EVENTS, _fcd(["A", "B", "C"], np.arange(0.0, 5.0, 0.5)))
    assert m.attrs["step_s"] == 0.5
    ep = episode_table(EVENTS, m).set_index("platoon")
    # C alone at 0.0 .. 4.5 s, each sample 0.5 s long: 5.0 s
    assert ep.loc[1, "duration_s"] == pytest.approx(4.5 + 0.5)
    rate = float(rates(np.array([10.0]), np.array([0.0]))["fuel"][0])
    assert ep.loc[1, "fuel_L"] == pytest.approx(10 * rate * 0.5, rel=1e-12)
    # a frame without membership's step (built or read back otherwise) is taken at 1 s
    bare = m.copy()
    bare.attrs = {}
    assert episode_table(EVENTS, bare).set_index("platoon").loc[1, "duration_s"] == \
        pytest.approx(4.5 + 1.0)


def test_jerk_of_a_two_sample_member_and_none_of_a_one_sample_member():
    events = _events([(0.0, "A", 0, "leader", 1, "form"), (0.0, "B", 1, "leader", 1, "form")])
    fcd = pd.concat([_fcd(["A"], np.array([0.0, 0.5])), _fcd(["B"], np.array([0.0]))])
    fcd.loc[(fcd["vehicle"] == "A") & (fcd["time_s"] == 0.5), "accel_mps2"] = 1.5
    ep = episode_table(events, membership(events, fcd)).set_index("platoon")
    assert ep.loc[0, "max_jerk_mps3"] == pytest.approx(1.5 / 0.5)  # one difference over 0.5 s
    assert np.isnan(ep.loc[1, "max_jerk_mps3"])  # one sample: no difference


def test_no_jerk_across_a_members_absence_from_its_platoon():
    # B leaves platoon 0 at 3 s (to platoon 1) and comes back at 6 s. Its acceleration steps
    # 0 -> 3 m/s^2 at 3 s, while it is away: platoon 0 holds B's samples 0, 1, 2 (a = 0) and
    # 6 .. 9 (a = 3), and no two consecutive ones differ, so its largest jerk is 0; platoon 1
    # holds 3, 4, 5 (a = 3): 0 as well. Differencing 2 s -> 6 s as one step would give 3.
    events = _events([(0.0, "A", 0, "leader", 1, "form"), (0.0, "B", 0, "follower", 2, "join"),
                      (3.0, "B", 1, "leader", 1, "split"), (6.0, "B", 0, "follower", 2, "join")])
    fcd = _fcd(["A", "B"], np.arange(10.0))
    fcd.loc[(fcd["vehicle"] == "B") & (fcd["time_s"] >= 3.0), "accel_mps2"] = 3.0
    ep = episode_table(events, membership(events, fcd)).set_index("platoon")
    assert ep.loc[0, "max_jerk_mps3"] == 0.0 and ep.loc[1, "max_jerk_mps3"] == 0.0
    # the same step while B is in platoon 0 (at 7 s) is seen: 3 m/s^3
    fcd.loc[(fcd["vehicle"] == "B") & (fcd["time_s"] < 7.0), "accel_mps2"] = 0.0
    ep = episode_table(events, membership(events, fcd)).set_index("platoon")
    assert ep.loc[0, "max_jerk_mps3"] == pytest.approx(3.0) and ep.loc[1, "max_jerk_mps3"] == 0.0


def test_joins_and_splits_are_zero_without_such_events():
    events = _events([(0.0, "A", 0, "leader", 1, "form"), (0.0, "B", 1, "leader", 1, "form")])
    ep = episode_table(events, membership(events, _fcd(["A", "B"], np.arange(3.0))))
    assert ep["joins"].tolist() == [0, 0] and ep["splits"].tolist() == [0, 0]
    ep = episode_table(EVENTS, membership(EVENTS, _fcd(["A", "B", "C"], np.arange(10.0))))
    assert ep["splits"].tolist() == [0, 0]  # a join but no split or cut-in in the file


def test_a_run_folder_duration_is_its_fcd_span_and_the_json_two_space_indented(tmp_path):

    from sumo_platoon.measures.platoons import platoon_measures_for_run

    # the same run 100 s later: events and FCD at 100 .. 109 s, a span of 9 s
    EVENTS.assign(time_s=EVENTS["time_s"] + 100.0, detail="").to_csv(tmp_path / "platoons.csv",
                                                                     index=False)
    rows = "".join(f'<timestep time="{t:.1f}">'
                   + "".join(f'<vehicle id="{v}" x="{10 * t:.1f}" y="0" speed="10" pos="0" '
                             f'lane="e_0" acceleration="0"/>' for v in "ABC") + "</timestep>"
                   for t in range(100, 110))
    (tmp_path / "fcd.xml").write_text(f"<fcd-export>{rows}</fcd-export>\n")
    corridor = platoon_measures_for_run(tmp_path)
    assert corridor["episodes_per_hour"] == pytest.approx(3600 * 2 / 9.0)
    text = (tmp_path / "platoon_measures.json").read_text()
    assert text.splitlines()[1].startswith('  "cav_km": ')  # two spaces, like moe.json


def test_an_episodes_authority_is_the_share_of_member_steps_sumo_left_alone():
    m = membership(EVENTS, _fcd(["A", "B", "C"], np.arange(10.0)))
    # platoon 0: A 10 samples, B 5 (15); SUMO overruled A at 2 s and B at 3 s; C at 4 s.
    # An overrule of B after it left (7 s) is nobody's in platoon 0
    overrules = pd.DataFrame({"time_s": [2.0, 3.0, 4.0, 7.0], "vehicle": ["A", "B", "C", "B"]})
    ep = episode_table(EVENTS, m, overrules).set_index("platoon")
    assert ep.loc[0, "authority"] == pytest.approx(1 - 2 / 15)
    assert ep.loc[1, "authority"] == pytest.approx(1 - 1 / 10)
    clean = episode_table(EVENTS, m, overrules.iloc[:0]).set_index("platoon")
    assert (clean["authority"] == 1.0).all()
    assert episode_table(EVENTS, m)["authority"].isna().all()  # no overrules.csv: unknown
