"""SUMO's per-vehicle vType clones, and the vType a user wrote behind each.

A per-vehicle vType setter (TraCI's ``vehicle.setTau``, ``setSpeedFactor``, ``setDecel``,
...) makes SUMO give that vehicle a vType of its own: ``MSBaseVehicle::getSingularType``
clones the vType as ``MSVehicleType::buildSingularType(type id + "@" + vehicle id)``
(SUMO 1.28; measured: a bus of vType ``BUS`` becomes ``BUS@bus``, the first vehicle of
flow ``car`` of vType ``car`` becomes ``car@car.0``). From then on SUMO reports the clone's
id everywhere (``vehicle.getTypeID``, the FCD's ``type``, vehroutes, tripinfo), and
restoring the value does not bring the original id back. The engine sets tau and the speed
factor of the CAVs it drives under SUMO's safe speed, so every such CAV carries a clone.
"""

from __future__ import annotations


def original_vtype(vtype_id: str, vehicle_id: str) -> str:
    """The vType the user wrote for ``vehicle_id``: ``vtype_id`` without SUMO's clone
    suffix ``@<vehicle id>`` (unchanged when it has none)."""
    suffix = "@" + vehicle_id
    if len(vtype_id) > len(suffix) and vtype_id.endswith(suffix):
        return vtype_id[: -len(suffix)]
    return vtype_id
