"""Imported once by conftest's fork server (``_CLI_PRELOAD``, after the modules): what a
sweep's worker slot loads before its points (studies/worker.preload: the fleet's compiled
kernels from numba's cache, numba with them, SUMO's option list, the VT-Micro table),
so that each forked run inherits it instead of paying it (about 0.4 s CPU a run that
builds a fleet; the run's own ``warm`` call then finds it done)."""

from sumo_platoon.studies.worker import preload

preload()
