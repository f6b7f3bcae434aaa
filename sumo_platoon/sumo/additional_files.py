"""Which file attributes of a user's additional file SUMO reads, and which it writes.

The engine redirects every output of a run into the run folder, so an additional file that
declares outputs runs from a copy whose output names point there (sumo/options.py). SUMO
reads the inputs such a file names (a variable speed sign's steps, a calibrator's
definitions, an ``<include>``) relative to the additional file's own folder
(``NLTriggerBuilder::getFileName``, ``FileHelpers::getConfigurationRelative``), so in the
copy they are named by absolute path, resolved the way SUMO resolves them; never staged.
"""

from __future__ import annotations

from pathlib import Path

# Every (element, attribute) of $SUMO_HOME/data/xsd/additional_file.xsd (eclipse-sumo 1.28,
# with types/base.xsd's includeType) that names a file. The XSD types each one xsd:string,
# so the direction is SUMO's reader's: detectors, meandata and probes write their ``file``;
# a calibrator writes ``output`` and reads its definitions from ``file``; a variable speed
# sign reads its steps from ``file``; SaveTLS* timed events write ``dest``.
# tests/test_engine_user_files.py checks that the XSD names no other.
OUTPUT_ATTRIBUTES: frozenset[tuple[str, str]] = frozenset({
    ("inductionLoop", "file"), ("e1Detector", "file"),
    ("laneAreaDetector", "file"), ("e2Detector", "file"),
    ("entryExitDetector", "file"), ("e3Detector", "file"),
    ("instantInductionLoop", "file"),
    ("edgeData", "file"), ("laneData", "file"),
    ("vTypeProbe", "file"), ("routeProbe", "file"),
    ("calibrator", "output"),
    ("timedEvent", "dest"),
})
INPUT_ATTRIBUTES: frozenset[tuple[str, str]] = frozenset({
    ("variableSpeedSign", "file"),
    ("calibrator", "file"),
    ("include", "href"),
})
# outputs SUMO resolves against its working directory, not the additional file's folder
# (a calibrator's ``output="cal.xml"`` lands in the cwd: seen with SUMO 1.28); the copy
# names them by absolute path in the staging area. ``timedEvent dest`` the same, to be safe.
CWD_RELATIVE_OUTPUTS: frozenset[tuple[str, str]] = frozenset({
    ("calibrator", "output"), ("timedEvent", "dest"),
})
# a ``file`` the XSD does not know (e.g. an old rerouter's) is treated as an input: SUMO
# either reads it or ignores it, and redirecting it would break a read
FILE_ATTRIBUTES = ("file", "output", "dest", "href")


def file_references(root) -> tuple[list[tuple[object, str]], list[tuple[object, str]]]:
    """(outputs, inputs) of a parsed additional file: (element, attribute) pairs whose
    value is set, in document order."""
    outputs, inputs = [], []
    for el in root.iter():
        if not isinstance(el.tag, str):
            continue  # comments, processing instructions
        for attr in FILE_ATTRIBUTES:
            if not el.get(attr):
                continue
            if (el.tag, attr) in OUTPUT_ATTRIBUTES:
                outputs.append((el, attr))
            elif (el.tag, attr) in INPUT_ATTRIBUTES or attr == "file":
                inputs.append((el, attr))
    return outputs, inputs


def resolve_input(value: str, additional_file: Path) -> str:
    """An input's path as SUMO finds it: absolute as given, else relative to the folder of
    the additional file that names it."""
    p = Path(value)
    return str(p if p.is_absolute() else (additional_file.parent / p).resolve())
