"""The manifest's summary of a run: its status and counts, the authority of its commands,
its communication and timing, its vehicles, and the stability findings of the platoons it
formed (one warning line per finding)."""

from __future__ import annotations

from dataclasses import dataclass, field


def _ranges(values: list[int]) -> str:
    """[2, 3, 4, 7] -> "2-4, 7"."""
    runs: list[list[int]] = []
    for v in values:
        if runs and v == runs[-1][-1] + 1:
            runs[-1].append(v)
        else:
            runs.append([v])
    return ", ".join(f"{r[0]}-{r[-1]}" if len(r) > 2 else ", ".join(map(str, r)) for r in runs)


@dataclass
class FindingCount:
    """One stability finding of the platoons formed: where its warning line is, the first
    platoon found so, and every platoon and size (as checked) it concerns."""

    index: int  # in the run's warnings
    first_time_s: float
    first_platoon: int
    platoons: set = field(default_factory=set)
    sizes: set = field(default_factory=set)

    def message(self, finding: str) -> str:
        k = len(self.platoons)
        n = f"n = {_ranges(sorted(self.sizes))}"
        return (f"{finding}: {k} platoon{'s' if k > 1 else ''} formed so ({n} as checked), "
                f"the first, platoon {self.first_platoon}, at t = {self.first_time_s:g} s "
                f"(platoons.csv has an 'unstable' row for each)")
