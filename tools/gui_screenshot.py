"""docs/img/gui_platoons.png: sumo-gui's view of a run with the CAVs coloured by platoon.

    xvfb-run -a -s "-screen 0 1600x900x24" python tools/gui_screenshot.py \\
        scenarios/flow_corridor/flow.sumocfg docs/img/gui_platoons.png --at 120 --track cavs.40

Runs the scenario with ``--gui`` (TraCI, sumo-gui) and saves the view at SUMO time
``--at`` seconds, following the vehicle ``--track``; the run folder is a temporary one.
"""

from __future__ import annotations

import argparse
import tempfile
from pathlib import Path

from sumo_platoon.scenario import load_scenario
from sumo_platoon.sumo.engine import Engine, RunOptions, StepObserver


class Shot(StepObserver):
    def __init__(self, path: Path, at_s: float, track: str | None, zoom: float) -> None:
        self.path, self.at_s, self.track, self.zoom = path, at_s, track, zoom
        self.taken = self.aimed = False

    def stepped(self, engine, state, step: int) -> None:
        t = state.start_time_s + step * engine.scenario.step_s
        if not self.aimed and t >= self.at_s - 2.0:  # sumo-gui moves the view as it draws
            engine.adapter.gui_view(self.track, self.zoom)
            self.aimed = True
        if not self.taken and t >= self.at_s - 1e-9:
            engine.adapter.gui_screenshot(str(self.path.resolve()))
            self.taken = True
        if self.taken and t >= self.at_s + 1.0:  # sumo-gui has drawn (and saved) since
            raise KeyboardInterrupt


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("scenario", type=Path)
    p.add_argument("png", type=Path)
    p.add_argument("--at", type=float, default=120.0, help="SUMO time of the view (s)")
    p.add_argument("--track", default=None, help="vehicle to centre the view on")
    p.add_argument("--zoom", type=float, default=400.0, help="sumo-gui zoom (percent)")
    p.add_argument("--set", dest="overrides", action="append", default=[])
    args = p.parse_args()
    args.png.parent.mkdir(parents=True, exist_ok=True)
    sc = load_scenario(args.scenario, args.overrides)
    with tempfile.TemporaryDirectory() as tmp:
        shot = Shot(args.png, args.at, args.track, args.zoom)
        try:
            Engine(sc, Path(tmp) / "run", RunOptions(gui=True, compute_moe=False),
                   observers=[shot]).run()
        except KeyboardInterrupt:
            pass
    print(f"{args.png}: {'written' if args.png.exists() else 'NOT written'}")
    return 0 if args.png.exists() else 1


if __name__ == "__main__":
    raise SystemExit(main())
