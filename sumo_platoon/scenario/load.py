"""``load_scenario``: a scenario file of either kind, ``--set`` overrides applied.

A ``.toml`` scenario goes through ``scenario/loader.py``, a user's ``.sumocfg`` through
``scenario/sumocfg.py`` (which builds its platoons with the loader's checks). The choice
is made here, above both readers, so that neither imports the other for it.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import Any

from sumo_platoon.errors import ScenarioError
from sumo_platoon.scenario.loader import read_toml, scenario_from_dict
from sumo_platoon.scenario.model import Scenario
from sumo_platoon.scenario.overrides import apply_overrides
from sumo_platoon.scenario.sumocfg import load_sumocfg


def load_scenario(path: str | Path,
                  overrides: Iterable[str] | Mapping[str, Any] = ()) -> Scenario:
    """Load a scenario file (``.toml``, or a user's ``.sumocfg``), ``--set`` overrides applied.

    ``overrides``: ``key=value`` texts (the command line's ``--set``) or a mapping of dotted
    keys to values (``{"platoon.n": 7}``), applied by ``scenario.overrides.apply_overrides``."""
    path = Path(path)
    if path.suffix == ".sumocfg":
        # (key, value) pairs: the sumocfg reader takes a list, and a pair is not re-parsed
        items = list(overrides.items()) if isinstance(overrides, Mapping) else list(overrides)
        return load_sumocfg(path, items)
    if path.suffix != ".toml":
        raise ScenarioError(f"expected a .toml scenario or a .sumocfg, got a {path.suffix or 'file without suffix'!r}",
                            file=str(path))
    raw = apply_overrides(read_toml(path), _as_overrides(overrides), file=str(path))
    return scenario_from_dict(raw, base_dir=path.parent, file=str(path), default_name=path.stem)


def _as_overrides(overrides: Iterable[str] | Mapping[str, Any]) -> Any:
    return overrides if isinstance(overrides, Mapping) else list(overrides)
