"""Summary of ``sumo-platoon sweep scenarios/sweeps/comm-loss-sumo.toml``: per point the
paper's MOEs (results.csv) with SUMO's collision count and the share of vehicle-time in the
sensor-only law (each run's manifest, "comm" block), as CSV and a markdown table.

    python tools/comm_sweep_sumo_table.py SWEEP_OUT_DIR [--out reproduction/comm_engine]
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import pandas as pd

COLUMNS = ["label", "comm.loss_probability", "DR", "Q_vehps", "fuel_L", "Jmax_mps3",
           "min_ttc_s", "n_collisions", "share_degraded", "floored_vehicle_steps"]


def summary(sweep_dir: Path) -> pd.DataFrame:
    from sumo_platoon.manifest import MANIFEST_NAME

    results = pd.read_csv(sweep_dir / "results.csv")
    rows = []
    for _, r in results.iterrows():
        manifest = json.loads((Path(r["run_dir"]) / MANIFEST_NAME).read_text())
        comm = manifest.get("comm", {})
        rows.append({**{k: r[k] for k in COLUMNS[:7]}, "n_collisions": manifest["n_collisions"],
                     "share_degraded": comm.get("share_degraded"),
                     "floored_vehicle_steps": comm.get("floored_vehicle_steps")})
    return pd.DataFrame(rows, columns=COLUMNS)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("sweep_dir", type=Path)
    ap.add_argument("--out", type=Path, default=Path("reproduction/comm_engine"))
    args = ap.parse_args()
    table = summary(args.sweep_dir)
    args.out.mkdir(parents=True, exist_ok=True)
    table.to_csv(args.out / "comm_sweep_sumo.csv", index=False)
    lines = ["| case | loss | DR | Q [veh/s] | fuel [L] | J_max [m/s^3] | min TTC [s] | collisions | share degraded |",
             "|---|---|---|---|---|---|---|---|---|"]
    for _, r in table.iterrows():
        lines.append(f"| {r['label']} | {r['comm.loss_probability']:.0%} | {r['DR']:.3f} | "
                     f"{r['Q_vehps']:.3f} | {r['fuel_L']:.3f} | {r['Jmax_mps3']:.2f} | "
                     f"{r['min_ttc_s']:.2f} | {r['n_collisions']} | {r['share_degraded']:.2f} |")
    (args.out / "comm_sweep_sumo.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    sys.exit(main())
