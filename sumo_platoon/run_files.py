"""The files of one run folder: SUMO writes into its staging folder ``.incomplete/``, and
``publish`` moves each file into the run folder once SUMO has closed it (so a killed run
never leaves a truncated ``fcd.parquet`` that looks complete; sumo/outputs_setup.py).
Below the SUMO options and the generated files, which both name the run's paths with it.
"""

from __future__ import annotations

import os
import shutil
from dataclasses import dataclass
from pathlib import Path

from sumo_platoon import rundir
from sumo_platoon.atomic import ensure_dir
from sumo_platoon.manifest import MANIFEST_NAME, read_manifest_or_none


@dataclass(frozen=True)
class RunFiles:
    run_dir: Path

    @property
    def staging(self) -> Path:
        return self.run_dir / rundir.STAGING

    def staged(self, name: str) -> Path:
        return self.staging / name

    def final(self, name: str) -> Path:
        return self.run_dir / name

    def prepare(self) -> None:
        """Make the run folder (an OutputWriteError naming it if it cannot be made: a file
        in the way, no such parent) and an empty staging folder in it. A non-empty folder
        without the tool's marker is refused (``rundir.check_owned``). ``run_entry.run_scenario``
        gives the engine a fresh folder beside the run folder; this guards direct users."""
        rundir.check_owned(self.run_dir)  # never clear a folder another tool or a user made
        ensure_dir(self.run_dir, "run folder")
        if not rundir.is_marked(self.run_dir):
            rundir.mark(self.run_dir)
        self._clear_previous_run()
        if self.staging.exists():
            shutil.rmtree(self.staging)
        self.staging.mkdir()

    def _clear_previous_run(self) -> None:
        """A run folder used again: drop the files the earlier run listed (and its MOE), so
        none of them passes for an output of this run. Other files are left alone."""
        if not (self.run_dir / MANIFEST_NAME).is_file():
            return
        listed = (read_manifest_or_none(self.run_dir) or {}).get("files") or []
        for name in [*listed, rundir.MOE_CSV, rundir.MOE_JSON, MANIFEST_NAME]:
            path = self.run_dir / str(name)
            if path.parent == self.run_dir and path.is_file():
                path.unlink()

    def discard(self, remove_run_dir: bool) -> None:
        """Drop the staging folder, and the run folder too if that leaves it empty."""
        shutil.rmtree(self.staging, ignore_errors=True)
        if remove_run_dir and self.run_dir.is_dir():
            if [p.name for p in self.run_dir.iterdir()] == [rundir.RUN_MARKER]:
                (self.run_dir / rundir.RUN_MARKER).unlink()
            if not any(self.run_dir.iterdir()):
                self.run_dir.rmdir()

    def publish(self) -> list[str]:
        """Move every staged file into the run folder (one rename each); their names."""
        names = []
        if not self.staging.exists():
            return names
        for p in sorted(self.staging.iterdir()):
            if p.is_file():
                os.replace(p, self.final(p.name))
                names.append(p.name)
        shutil.rmtree(self.staging, ignore_errors=True)
        return names
