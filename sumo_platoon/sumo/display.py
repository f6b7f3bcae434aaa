"""Is there a display for ``--gui``? Asked before anything starts.

Without one, sumo-gui dies at once and TraCI retries its connection for a minute before
failing with "Could not connect in 1 tries", which never names the display. On Linux and
the BSDs sumo-gui needs an X server (or XWayland): ``DISPLAY`` must be set, and a local
display ``:N`` must have its socket ``/tmp/.X11-unix/XN``. A remote display (``host:N``)
cannot be checked without connecting and is let through.
"""

from __future__ import annotations

import os
import re
import sys
from collections.abc import Mapping
from pathlib import Path

from sumo_platoon.errors import ScenarioError

X11_SOCKETS = Path("/tmp/.X11-unix")
_LOCAL = re.compile(r"(?:unix)?:(\d+)(?:\.\d+)?")
HOW = "run under xvfb-run, set DISPLAY to a running X server, or leave out --gui"


def display_problem(env: Mapping[str, str] | None = None, platform: str | None = None,
                    sockets: Path = X11_SOCKETS) -> str | None:
    """Why sumo-gui cannot open a window here, or None if it can (or cannot be told)."""
    env = os.environ if env is None else env
    platform = sys.platform if platform is None else platform
    if platform.startswith(("win", "darwin", "cygwin")):
        return None
    display = env.get("DISPLAY", "")
    if not display:
        return f"no display: the environment variable DISPLAY is not set ({HOW})"
    local = _LOCAL.fullmatch(display)
    if local and not (sockets / f"X{local.group(1)}").exists():
        return (f"DISPLAY={display} names no running X server (no {sockets}/X{local.group(1)}; "
                f"{HOW})")
    return None


def check_display(env: Mapping[str, str] | None = None, platform: str | None = None,
                  sockets: Path = X11_SOCKETS) -> None:
    problem = display_problem(env, platform, sockets)
    if problem is not None:
        raise ScenarioError(f"sumo-gui cannot start: {problem}", key="--gui")
