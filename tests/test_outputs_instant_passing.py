"""``instant_passing_times_s``: a sweep point's passing times read straight from the
instant-loop records, equal to the frame path (``passing_times_s(read_instant(...))``) on
SUMO's own output and on the odd files where the frame path is the answer."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from sumo_platoon.errors import OutputReadError
from sumo_platoon.outputs.detectors import instant_passing_times_s, passing_times_s, read_instant

DATA = Path(__file__).resolve().parent / "data" / "sumo_small"


def _same(a: dict, b: dict) -> None:
    assert list(a) == list(b)
    for key in a:
        assert type(a[key]) is type(b[key]), key
        assert a[key] == b[key] or (math.isnan(a[key]) and math.isnan(b[key])), key


def test_sumos_instant_file_gives_the_frames_passing_times():
    path = DATA / "instant_250.xml"
    expected = passing_times_s(read_instant(path)).to_dict()
    got = instant_passing_times_s(path)
    _same(got, expected)
    assert len(got) >= 3 and all(t > 0 for t in got.values())


def _instant(tmp_path: Path, records: str) -> Path:
    path = tmp_path / "instant_100.xml"
    path.write_text(f'<instantE1>\n{records}</instantE1>\n')
    return path


@pytest.mark.parametrize("records, expected", [
    # the first enter of each vehicle, leaves ignored, vehicles in sorted order
    ('<instantOut id="d" time="5.25" state="enter" vehID="b" speed="10"/>\n'
     '<instantOut id="d" time="4.50" state="enter" vehID="a" speed="10"/>\n'
     '<instantOut id="d" time="3.00" state="leave" vehID="a" speed="10"/>\n'
     '<instantOut id="d" time="7.75" state="enter" vehID="a" speed="10"/>\n',
     {"a": 4.5, "b": 5.25}),
    ("", {}),  # no record at all
    # what the frame path decides: a time in another notation, a record without a time
    ('<instantOut id="d" time="1e1" state="enter" vehID="a"/>\n'
     '<instantOut id="d" time="2.5" state="enter" vehID="b"/>\n', {"a": 10.0, "b": 2.5}),
    ('<instantOut id="d" state="enter" vehID="a"/>\n'
     '<instantOut id="d" time="2.5" state="enter" vehID="a"/>\n', {"a": 2.5}),
    # a record without a vehicle (the frame drops it), with a time float() would read
    # (1_0) where pandas keeps the column's strings
    ('<instantOut id="d" time="1.5" state="enter"/>\n'
     '<instantOut id="d" time="2.5" state="enter" vehID="a"/>\n', {"a": 2.5}),
    ('<instantOut id="d" time="1_0" state="enter" vehID="a"/>\n'
     '<instantOut id="d" time="2.5" state="enter" vehID="b"/>\n', {"a": "1_0", "b": "2.5"}),
])
def test_odd_files_give_what_the_frame_path_gives(tmp_path, records, expected):
    path = _instant(tmp_path, records)
    got = instant_passing_times_s(path)
    _same(got, passing_times_s(read_instant(path)).to_dict())
    _same(got, expected)


def test_a_file_of_another_kind_is_refused_as_read_instant_refuses_it():
    path = DATA / "e1_250.xml"
    with pytest.raises(OutputReadError, match="holds e1 detector output, not instant"):
        read_instant(path)
    with pytest.raises(OutputReadError, match="holds e1 detector output, not instant"):
        instant_passing_times_s(path)


@pytest.mark.parametrize("first, then", [("0.0", "-0.0"), ("-0.0", "0.0")])
def test_of_two_equal_times_the_later_records_is_kept_as_the_frame_keeps_it(tmp_path, first, then):
    path = _instant(tmp_path, f'<instantOut id="d" time="{first}" state="enter" vehID="a"/>\n'
                              f'<instantOut id="d" time="{then}" state="enter" vehID="a"/>\n')
    sign = math.copysign(1.0, float(then))
    assert math.copysign(1.0, passing_times_s(read_instant(path))["a"]) == sign
    assert math.copysign(1.0, instant_passing_times_s(path)["a"]) == sign
