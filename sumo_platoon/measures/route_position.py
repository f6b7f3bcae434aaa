"""Position along each vehicle's route, from SUMO's odometer: the one position every measure
and plot uses, whatever the road's geometry.

SUMO's FCD ``odometer`` (``--fcd-output.attributes ...,odometer``) is the distance a vehicle
has driven since its insertion, along its lanes, internal junction lanes included. So

    route position (m) = start (m) + odometer (m)

is the front bumper's distance along the route, on a straight corridor, a ring (where it
keeps growing lap after lap while x goes up and down) and through a junction (where x and
the lane position jump). Neither x nor the lane position is: x is a coordinate, and the lane
position restarts on every lane. (SUMO's ``distance`` attribute, ``--fcd-output.distance``,
is linear referencing: the lane position on a network without edge distances, not an
odometer.)

The start of each vehicle, in road order (front first):

- ``start_m`` given (the engine's manifest records each vehicle's corridor position at
  insertion minus its odometer then): used as is;
- else vehicle 0 starts at its first lane position minus its odometer then (the start of
  the edge it was first seen on), and each following vehicle is placed behind the one ahead
  at the first time both are on the same lane, where their lane positions are comparable:
  start_k = route_{k-1}(t) - (pos_{k-1}(t) - pos_k(t)) - odometer_k(t). Two vehicles that are
  never on one lane keep the vehicle-0 rule (their gap is then measured from different
  origins: NaN would be more honest, but SUMO's SSM device cannot follow such a pair either).

Gaps between consecutive vehicles then need the two to follow one route, which a platoon
does; vehicles of crossing streams have no common "along the road".
"""

from __future__ import annotations

import numpy as np
import pandas as pd


def route_positions_m(
    odometer_m: np.ndarray,
    lane_position_m: np.ndarray | None = None,
    lane_code: np.ndarray | None = None,
    start_m: np.ndarray | None = None,
) -> np.ndarray:
    """Route positions (time x vehicle, road order), m.

    ``odometer_m``, ``lane_position_m``, ``lane_code`` (any number per lane, NaN where the
    vehicle is absent): dense (time x vehicle) arrays; ``start_m``: per vehicle, NaN where
    unknown. Without lane data every unknown start is 0 (the odometer alone)."""
    odo = np.asarray(odometer_m, dtype=float)
    if odo.ndim != 2:
        raise ValueError(f"odometer_m must be (time x vehicle), got shape {odo.shape}")
    n_vehicles = odo.shape[1]
    start = np.full(n_vehicles, np.nan) if start_m is None else np.asarray(start_m, dtype=float).copy()
    if start.shape != (n_vehicles,):
        raise ValueError(f"start_m must have one value per vehicle ({n_vehicles}), got {start.shape}")
    have_lanes = lane_position_m is not None and lane_code is not None
    pos = np.asarray(lane_position_m, dtype=float) if have_lanes else None
    lane = np.asarray(lane_code, dtype=float) if have_lanes else None
    for k in range(n_vehicles):
        if np.isfinite(start[k]):
            continue
        if not have_lanes:
            start[k] = 0.0
            continue
        placed = False
        if k >= 1 and np.isfinite(start[k - 1]):
            together = np.flatnonzero((lane[:, k] == lane[:, k - 1]) & np.isfinite(pos[:, k])
                                      & np.isfinite(pos[:, k - 1]) & np.isfinite(odo[:, k])
                                      & np.isfinite(odo[:, k - 1]))
            if together.size:
                t = together[0]
                ahead = start[k - 1] + odo[t, k - 1]
                start[k] = ahead - (pos[t, k - 1] - pos[t, k]) - odo[t, k]
                placed = True
        if not placed:
            first = np.flatnonzero(np.isfinite(pos[:, k]) & np.isfinite(odo[:, k]))
            start[k] = pos[first[0], k] - odo[first[0], k] if first.size else np.nan
    return odo + start[np.newaxis, :]


def start_positions_from_manifest(vehicles: list[dict]) -> np.ndarray:
    """Each vehicle's ``start_position_m`` (route position minus odometer), NaN if absent."""
    out = np.full(len(vehicles), np.nan)
    for k, v in enumerate(vehicles):
        value = v.get("start_position_m")
        if isinstance(value, int | float) and np.isfinite(value):
            out[k] = float(value)
    return out


def route_position_frame(fcd: pd.DataFrame, vehicles: list[dict]) -> pd.DataFrame:
    """Route positions as a (time x vehicle) frame, the columns in the vehicles' road order
    (for plots); needs ``odometer_m`` in the FCD."""
    ids = [str(v["id"]) for v in vehicles]

    def wide(col: str) -> pd.DataFrame:
        return fcd.pivot_table(index="time_s", columns="vehicle", values=col,
                               observed=True).reindex(columns=ids)

    odo = wide("odometer_m")
    lane_pos = lane_code = None
    if "pos_m" in fcd.columns and "lane" in fcd.columns:
        codes = fcd["lane"].astype("category").cat.codes.astype(float)
        coded = fcd.assign(_lane_code=codes.where(codes >= 0))
        lane_code = coded.pivot_table(index="time_s", columns="vehicle", values="_lane_code",
                                      observed=True).reindex(index=odo.index, columns=ids).to_numpy()
        lane_pos = wide("pos_m").reindex(index=odo.index).to_numpy()
    pos = route_positions_m(odo.to_numpy(), lane_pos, lane_code, start_positions_from_manifest(vehicles))
    return pd.DataFrame(pos, index=odo.index, columns=ids)
