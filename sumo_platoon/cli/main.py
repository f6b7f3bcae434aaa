"""The ``sumo-platoon`` command line: one module per subcommand, registered here.

Each subcommand module exposes ``register(subparsers)``, which adds its parser and sets
``func`` to a callable taking the parsed arguments and returning an exit code. A
``SumoPlatoonError`` becomes one line on stderr and exit code 2 (a traceback only with
``--debug``); so does any other ``OSError`` (a safety net: it names ``exc.filename``).

``-q`` / ``-v`` work before or after the subcommand, on every one: ``-q`` turns the progress
bars and the summary lines off (warnings and errors stay), ``-v`` shows the library's
``sumo_platoon`` log at INFO (what each sweep point did), ``-vv`` at DEBUG.

SIGTERM and SIGHUP end a command as Ctrl-C does (exit 128 + the signal's number), and
SIGXFSZ is ignored so a write past ``ulimit -f`` fails with an error (``signals.py``).
"""

from __future__ import annotations

import argparse
import importlib
import logging
import signal
import sys
import traceback

from sumo_platoon import __version__, signals
from sumo_platoon.errors import SumoPlatoonError

SUBCOMMAND_MODULES = (
    "sumo_platoon.cli.stability_cmd",
    "sumo_platoon.cli.simulate_cmd",
    "sumo_platoon.cli.run_cmd",
    "sumo_platoon.cli.metrics_cmd",
    "sumo_platoon.cli.export_cmd",
    "sumo_platoon.cli.plot_cmd",
    "sumo_platoon.cli.sweep_cmd",
    "sumo_platoon.cli.reproduce_cmd",
    "sumo_platoon.cli.comm_sweep_cmd",
)

EXIT_USAGE = 2


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> None:  # argparse's own exit code is already 2
        self.print_usage(sys.stderr)
        self.exit(EXIT_USAGE, f"{self.prog}: error: {message}\n")


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="sumo-platoon", description="Hybrid, CTG and CS platoons of CAVs driven inside SUMO.")
    parser.add_argument("--version", action="version", version=f"sumo-platoon {__version__}")
    parser.add_argument("--debug", action="store_true", help="show tracebacks on errors")
    _add_verbosity(parser, argparse_default=False)
    subparsers = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    for module_name in SUBCOMMAND_MODULES:
        try:
            module = importlib.import_module(module_name)
        except ModuleNotFoundError as exc:
            if exc.name == module_name:  # not written yet
                continue
            raise
        module.register(subparsers)
    for sub in subparsers.choices.values():
        _add_verbosity(sub, argparse_default=True)
    return parser


def _add_verbosity(parser: argparse.ArgumentParser, argparse_default: bool) -> None:
    # on a subcommand the defaults are SUPPRESS, so `sumo-platoon -q sweep F` is not undone
    # by the subparser's own default
    quiet = {"default": argparse.SUPPRESS} if argparse_default else {"default": False}
    verbose = {"default": argparse.SUPPRESS} if argparse_default else {"default": 0}
    parser.add_argument("-q", "--quiet", action="store_true", **quiet,
                        help="no progress bars and no summary lines (warnings and errors stay)")
    parser.add_argument("-v", "--verbose", action="count", **verbose,
                        help="log what the library does (-v INFO, -vv DEBUG)")


def configure_logging(quiet: bool, verbose: int) -> None:
    """One handler on stderr for the ``sumo_platoon`` logger. The CLI's own summary lines
    are INFO on ``sumo_platoon.cli``, shown unless ``-q``; the library's INFO with ``-v``."""
    from sumo_platoon.progress import set_quiet

    set_quiet(quiet)
    root = logging.getLogger("sumo_platoon")
    for h in list(root.handlers):
        if getattr(h, "_sumo_platoon_cli", False):
            root.removeHandler(h)
    handler = logging.StreamHandler(sys.stderr)
    handler._sumo_platoon_cli = True  # type: ignore[attr-defined]
    handler.setFormatter(_Formatter())
    root.addHandler(handler)
    root.propagate = False
    if quiet:
        root.setLevel(logging.WARNING)
    else:
        root.setLevel(logging.DEBUG if verbose >= 2 else logging.INFO)
    lib_level = logging.WARNING if (quiet or verbose == 0) else root.level
    handler.addFilter(lambda rec: rec.name.startswith("sumo_platoon.cli") or rec.levelno >= lib_level)


class _Formatter(logging.Formatter):
    """Summary lines as they are; the library's records with their level and module."""

    def format(self, record: logging.LogRecord) -> str:
        if record.name.startswith("sumo_platoon.cli") and record.levelno == logging.INFO:
            return record.getMessage()
        name = record.name.removeprefix("sumo_platoon.")
        return f"{record.levelname.lower()}: {name}: {record.getMessage()}"


def _os_error_text(exc: OSError) -> str:
    reason = exc.strerror or str(exc)
    names = [str(f) for f in (exc.filename, exc.filename2) if f is not None]
    return f"{' -> '.join(names)}: {reason}" if names else reason


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "func", None):
        parser.print_help(sys.stderr)
        return EXIT_USAGE
    configure_logging(bool(getattr(args, "quiet", False)), int(getattr(args, "verbose", 0) or 0))
    try:
        with signals.handling():  # SIGTERM/SIGHUP as Ctrl-C; SIGXFSZ -> an OSError
            return int(args.func(args) or 0)
    except SumoPlatoonError as exc:
        if args.debug:
            traceback.print_exc()
        print(f"sumo-platoon {args.command}: error: {exc}", file=sys.stderr)
        return EXIT_USAGE
    except OSError as exc:  # a file the library did not wrap: still one line, naming it
        if args.debug:
            traceback.print_exc()
        print(f"sumo-platoon {args.command}: error: {_os_error_text(exc)}", file=sys.stderr)
        return EXIT_USAGE
    except KeyboardInterrupt as exc:
        if isinstance(exc, signals.Interrupted) and exc.signum != signal.SIGINT:
            print(f"sumo-platoon {args.command}: interrupted ({exc.name})", file=sys.stderr)
            return exc.exit_code
        print(f"sumo-platoon {args.command}: interrupted", file=sys.stderr)
        return 130
