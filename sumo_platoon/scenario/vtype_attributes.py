"""Which vType attributes a SUMO car-following model knows, read from SUMO's own XSD.

SUMO ignores an attribute it does not know (``acel`` for ``accel``) without a word, so a
misspelt parameter of the SUMO-driven leader silently changes nothing. The truth is the
schema SUMO validates route files with: ``$SUMO_HOME/data/xsd/types/route.xsd`` declares
``vTypeBaseType`` (attributes every vType takes) and one ``cf<Model>Type`` per
``carFollowing-<Model>`` element (the model's own). A model's known attributes are the
general ones plus its own; a model without an element of its own (KraussX, Kerner, Rail,
...) is checked against the general ones plus every model's, which still catches a typo.
"""

from __future__ import annotations

import functools
import os
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from lxml import etree

from sumo_platoon.errors import ScenarioError
from sumo_platoon.scenario.schema import did_you_mean

_XSD = "{http://www.w3.org/2001/XMLSchema}"
# every model reads these from the vType (MSCFModel base class) though not all list them
_TAKEN_BY_ALL = frozenset({"accel", "decel", "emergencyDecel", "apparentDecel", "tau",
                           "collisionMinGapFactor", "startupDelay"})
# attributes of vTypeBaseType that are not numbers a car_following_params table may hold
_NOT_PARAMETERS = {"refId", "vClass", "emissionClass", "guiShape", "color", "latAlignment",
                   "maneuverAngleTimes", "parkingBadges", "maxAccelProfile", "desAccelProfile",
                   "carFollowModel", "laneChangeModel", "imgFile", "osgFile"}


def route_xsd() -> Path | None:
    """SUMO's route-file type schema, from $SUMO_HOME or the eclipse-sumo package."""
    homes = [os.environ.get("SUMO_HOME")]
    try:
        import sumo  # the eclipse-sumo wheel: data files only, not the simulator

        homes.append(getattr(sumo, "SUMO_HOME", None))
    except ImportError:
        pass
    for home in homes:
        if home and (Path(home) / "data" / "xsd" / "types" / "route.xsd").is_file():
            return Path(home) / "data" / "xsd" / "types" / "route.xsd"
    return None


@functools.lru_cache(maxsize=1)
def _attributes() -> tuple[frozenset[str], dict[str, frozenset[str]]] | None:
    path = route_xsd()
    if path is None:
        return None
    root = etree.parse(str(path)).getroot()
    types = {t.get("name"): t for t in root.iter(f"{_XSD}complexType")}

    def names(type_name: str) -> frozenset[str]:
        node = types.get(type_name)
        if node is None:
            return frozenset()
        return frozenset(a.get("name") for a in node.iter(f"{_XSD}attribute") if a.get("name"))

    base = types["vTypeBaseType"]
    per_model = {}
    for element in base.iter(f"{_XSD}element"):
        name = element.get("name", "")
        if name.startswith("carFollowing-"):
            per_model[name.removeprefix("carFollowing-")] = names(element.get("type", ""))
    # vTypeBaseType lists every model's attributes too; the general ones are those no model
    # claims (accel and decel are both: every model has them)
    every = frozenset(a.get("name") for a in base.findall(f"{_XSD}attribute")) - _NOT_PARAMETERS
    claimed = frozenset().union(*per_model.values())
    return every - claimed, per_model


def known_attributes(model: str) -> frozenset[str] | None:
    """The vType attributes ``model`` takes (None: SUMO's schema is not installed)."""
    found = _attributes()
    if found is None:
        return None
    general, per_model = found
    own = per_model.get(model)
    if own is None:  # no element of its own in the schema: any model's attribute
        own = frozenset().union(*per_model.values())
    own = own | (_TAKEN_BY_ALL if model in per_model else frozenset())
    return general | own


def check_car_following_params(model: str, params: Mapping[str, Any]) -> None:
    """Refuse an attribute ``model`` does not know; ScenarioError keyed by the attribute."""
    known = known_attributes(model)
    if known is None:
        return
    for name in params:
        if name not in known:
            own = _attributes()[1].get(model)  # type: ignore[index]
            hint = did_you_mean(str(name), known)
            listed = f"; {model}'s own: {', '.join(sorted(own))}" if own else ""
            raise ScenarioError(
                f"SUMO's {model} vType has no attribute {name!r}{hint} (SUMO would ignore it "
                f"without a word; known from SUMO's schema data/xsd/types/route.xsd{listed})",
                key=str(name))
