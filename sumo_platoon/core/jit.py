"""The compiler of the fleet's step, loaded only by what runs the engine.

``njit`` is numba's ``njit(cache=True)`` (compiled code kept on disk beside the module, so
a process compiles a kernel once per install, not once per run); with numba missing it
is the plain Python function, and numba itself runs the same functions as Python under
``NUMBA_DISABLE_JIT=1`` (the tests' and the mutation runs' mode). The kernels live in
``core/step_kernels.py``; ``kernels()`` imports them on first use, so that a command that
only reads results (``stability``, ``plot``, ``metrics``) never imports numba: the fleet,
the transitions and the authority ask for them when they are built, not when imported.
"""

from __future__ import annotations

import importlib
import os
from types import ModuleType

_KERNELS = "sumo_platoon.core.step_kernels"


def njit(fn=None, **options):
    """``@njit`` or ``@njit(inline="always")``: numba's, with ``cache=True``."""
    if fn is None:
        return lambda f: njit(f, **options)
    if os.environ.get("NUMBA_DISABLE_JIT", "0") not in ("", "0"):
        return fn  # what numba would return; without importing it (0.4 s a process)
    try:
        import numba
    except ImportError:  # pure Python: the same code, only slower
        return fn
    return numba.njit(cache=True, **options)(fn)


def kernels() -> ModuleType:
    """The compiled stages (imported, and numba with them, on the first call)."""
    return importlib.import_module(_KERNELS)
