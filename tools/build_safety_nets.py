"""Rebuild the networks of the safety benchmark set (``scenarios/safety/<name>/``).

Each scenario folder with a ``<name>.netccfg`` (netconvert's own configuration, naming the
plain-XML sources .nod/.edg/.con/.tll beside it) gets ``<name>.net.xml`` rebuilt from it;
folders without one ship a hand-written network. Run after editing a source:

    python tools/build_safety_nets.py            # every scenario
    python tools/build_safety_nets.py onramp     # one
"""

from __future__ import annotations

import argparse
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SAFETY_DIR = ROOT / "scenarios" / "safety"


def netconvert_binary() -> str:
    import sumolib

    return sumolib.checkBinary("netconvert")


def network_names() -> list[str]:
    return sorted(p.parent.name for p in SAFETY_DIR.glob("*/*.netccfg") if p.stem == p.parent.name)


def build(name: str, output: Path | None = None) -> Path:
    """``netconvert -c NAME.netccfg`` in the scenario's folder; ``output`` elsewhere than
    its NAME.net.xml (a test's fresh build)."""
    folder = SAFETY_DIR / name
    config = folder / f"{name}.netccfg"
    if not config.is_file():
        raise FileNotFoundError(f"{config}: no netconvert configuration")
    target = output or folder / f"{name}.net.xml"
    # the header netconvert writes names the output file: the shipped one keeps it relative
    redirect = [] if output is None else ["--output-file", str(output)]
    proc = subprocess.run([netconvert_binary(), "-c", config.name, "--no-warnings", *redirect],
                          cwd=folder, capture_output=True, text=True)
    if proc.returncode != 0:
        raise RuntimeError(f"netconvert -c {config}: {proc.stderr.strip()}")
    return target


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("names", nargs="*", help="scenario names (default: all with a .netccfg)")
    args = parser.parse_args(argv)
    names = args.names or network_names()
    for name in names:
        print(build(name), file=sys.stderr)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
