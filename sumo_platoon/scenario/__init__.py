"""Scenario files and user .sumocfg declarations, validated into a ``Scenario``."""

from sumo_platoon.scenario.load import load_scenario
from sumo_platoon.scenario.loader import scenario_from_dict
from sumo_platoon.scenario.model import Scenario
from sumo_platoon.scenario.overrides import apply_overrides

__all__ = ["Scenario", "apply_overrides", "load_scenario", "scenario_from_dict"]
