"""Rebuild every network in ``networks/`` from its plain-XML sources with netconvert.

A network NAME is the set ``NAME.nod.xml`` + ``NAME.edg.xml`` (+ optional ``NAME.typ.xml``,
``NAME.con.xml``); the output is ``NAME.net.xml`` beside them. ``tests/test_networks_build.py``
checks that every shipped ``.net.xml`` equals a fresh build, so run this after editing a source:

    python tools/build_networks.py            # all networks (networks/ and the sumocfg example)
    python tools/build_networks.py corridor   # one
"""

from __future__ import annotations

import argparse
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
NETWORKS_DIR = ROOT / "networks"
# folders whose *.nod.xml sources are built in place (the user-sumocfg example ships its own)
SOURCE_DIRS = (NETWORKS_DIR, ROOT / "scenarios" / "user_sumocfg_example")

# No internal links: a straight corridor needs none, and without them a vehicle's position
# along the corridor is the sum of edge lengths before its edge plus its lane position.
# No offset normalisation keeps x equal to the distance from the corridor's start.
NETCONVERT_OPTIONS = (
    "--no-internal-links",
    "--no-turnarounds",
    "--offset.disable-normalization",
)
# The geometry networks (issue 12) keep SUMO's internal junction lanes: a vehicle on the
# ring or turning at the junction drives them, which is what the measures must get right
# (positions along the route from SUMO's odometer, not x or the lane position).
WITH_INTERNAL_LINKS = frozenset({"ring", "junction"})


def netconvert_options(name: str) -> tuple[str, ...]:
    if name in WITH_INTERNAL_LINKS:
        return tuple(o for o in NETCONVERT_OPTIONS if o != "--no-internal-links")
    return NETCONVERT_OPTIONS

_OPTIONAL_SOURCES = {"typ.xml": "--type-files", "con.xml": "--connection-files"}
_HEADER_RE = re.compile(r"<!-- generated on .*?-->\s*", re.DOTALL)


def netconvert_binary() -> str:
    try:
        import sumolib

        binary = sumolib.checkBinary("netconvert")
        if Path(binary).exists():
            return binary
    except Exception:  # sumolib missing or SUMO_HOME unset: fall back to PATH
        pass
    found = shutil.which("netconvert")
    if found is None:
        raise FileNotFoundError("netconvert not found (install eclipse-sumo)")
    return found


def network_names(src_dir: Path = NETWORKS_DIR) -> list[str]:
    return sorted(p.name[: -len(".nod.xml")] for p in src_dir.glob("*.nod.xml"))


def build_network(name: str, out_path: Path, src_dir: Path = NETWORKS_DIR) -> Path:
    """Run netconvert on NAME's sources in ``src_dir``, writing ``out_path``."""
    cmd = [
        netconvert_binary(),
        "--node-files", f"{name}.nod.xml",
        "--edge-files", f"{name}.edg.xml",
    ]
    for suffix, option in _OPTIONAL_SOURCES.items():
        if (src_dir / f"{name}.{suffix}").exists():
            cmd += [option, f"{name}.{suffix}"]
    cmd += [*netconvert_options(name), "--output-file", os.path.relpath(Path(out_path).resolve(), src_dir)]
    # relative source names keep the machine's paths out of the header
    proc = subprocess.run(cmd, cwd=src_dir, capture_output=True, text=True)
    if proc.returncode != 0:
        raise RuntimeError(f"netconvert failed for {name}:\n{proc.stdout}{proc.stderr}")
    return Path(out_path)


def normalised_text(net_path: Path) -> str:
    """The network without netconvert's header comment (timestamp, options, paths)."""
    return _HEADER_RE.sub("", Path(net_path).read_text(encoding="utf-8"), count=1)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("names", nargs="*", help="networks to build (default: all)")
    args = parser.parse_args(argv)
    for src_dir in SOURCE_DIRS:
        for name in network_names(src_dir):
            if args.names and name not in args.names:
                continue
            out = build_network(name, src_dir / f"{name}.net.xml", src_dir)
            print(f"built {out.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
