"""A few independent calls at once in processes forked from this one (the reproduction's figures).

Each call runs in a child forked from this process, so it sees every module already
imported here (``warm`` names more to import first, once, instead of once per child) and
the arguments are pickled only to reach it. Its return value comes back pickled; an
exception it raises is raised here by ``call_all``, as if the call had run here. Off Linux
(no fork) or with one job, the calls run here one after another.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable, Sequence
from typing import Any


def call_all(calls: Sequence[tuple[Callable[..., Any], tuple]], jobs: int,
             warm: Sequence[str] = ()) -> list[Any]:
    """``[f(*args) for f, args in calls]``, ``jobs`` calls at a time, in the given order."""
    from sumo_platoon.studies.runner import default_start_method

    for name in warm:
        importlib.import_module(name)
    if jobs <= 1 or len(calls) <= 1 or default_start_method() != "fork":
        return [f(*args) for f, args in calls]
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor

    with ProcessPoolExecutor(max_workers=min(int(jobs), len(calls)),
                             mp_context=multiprocessing.get_context("fork")) as pool:
        futures = [pool.submit(f, *args) for f, args in calls]
        return [fut.result() for fut in futures]
