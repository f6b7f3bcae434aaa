"""SUMO's own counts of a run, from its ``--statistic-output`` (statistics.xml).

The engine always asks SUMO for the file (sumo/options.py, with
``--duration-log.statistics`` so that it counts the arrived vehicles too), and the run's
summary states these counts, never a number of its own: the vehicles the engine looked at
are not the vehicles SUMO inserted (a human driver no CAV ever followed is SUMO's alone).
"""

from __future__ import annotations

from pathlib import Path

from lxml import etree

from sumo_platoon.errors import OutputReadError

# manifest key -> (element, attribute) of statistics.xml
COUNTS: dict[str, tuple[str, str]] = {
    "loaded": ("vehicles", "loaded"),
    "inserted": ("vehicles", "inserted"),
    "running": ("vehicles", "running"),
    "waiting": ("vehicles", "waiting"),
    "arrived": ("vehicleTripStatistics", "count"),
    "teleported": ("teleports", "total"),
    "collisions": ("safety", "collisions"),
    "emergency_stops": ("safety", "emergencyStops"),
    "emergency_braking": ("safety", "emergencyBraking"),
}


def read_statistics(path: str | Path) -> dict[str, int]:
    """The counts of ``COUNTS`` found in SUMO's statistic output (a missing element, e.g.
    vehicleTripStatistics without ``--duration-log.statistics``, leaves its key out)."""
    p = Path(path)
    try:
        root = etree.parse(str(p)).getroot()
    except (OSError, etree.XMLSyntaxError) as exc:
        raise OutputReadError(f"{p}: not a readable SUMO statistic output ({exc})") from exc
    if root.tag != "statistics":
        raise OutputReadError(f"{p}: root element <{root.tag}>, expected <statistics>")
    out = {}
    for key, (element, attribute) in COUNTS.items():
        node = root.find(element)
        if node is not None and node.get(attribute) is not None:
            try:
                out[key] = int(float(node.get(attribute)))
            except ValueError as exc:
                raise OutputReadError(f"{p}: <{element} {attribute}="
                                      f"{node.get(attribute)!r}> is not a count") from exc
    return out


def run_counts(run_dir: str | Path, file_name: str) -> dict[str, int] | None:
    """SUMO's counts of a finished run folder, None if SUMO wrote no statistics (it did not
    get to close, e.g. a failed start) or they cannot be read."""
    path = Path(run_dir) / file_name
    if not path.is_file():
        return None
    try:
        return read_statistics(path)
    except OutputReadError:
        return None


def summary_text(counts: dict[str, int]) -> str:
    """"124 inserted, 122 arrived, 2 running, 0 teleported, 0 collisions" (SUMO's words)."""
    parts = [f"{counts['inserted']} inserted"] if "inserted" in counts else []
    for key, word in (("arrived", "arrived"), ("running", "running"),
                      ("waiting", "waiting to depart"), ("teleported", "teleported"),
                      ("collisions", "collision(s)")):
        if key in counts and (counts[key] or key in ("arrived", "teleported", "collisions")):
            parts.append(f"{counts[key]} {word}")
    return ", ".join(parts)
