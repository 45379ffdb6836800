"""`landinggear check`: compile every non-partial model and block with rumoca, lint annotations.

Lint rules (what makes the library pleasant in OMEdit and honest about units):
- every non-partial class (but types) has an Icon (its own or inherited) and a Documentation annotation;
- every component of a model/block/connector type has a Placement, every connect a Line;
- every Real parameter has a unit (through a Units type or a ``unit=`` modifier);
- every model of Examples and Tests has an experiment annotation;
- every diagram is drawn right under the specification's placement semantics (``diagram``: line ends on
  their connectors, no overlapping placements, no rotated placement without ``origin``, parts inside
  the coordinate system, no line through a component it does not connect, no lines of different
  connection sets on top of each other).
"""

from __future__ import annotations

import argparse
import multiprocessing
import re
import sys
import time
from concurrent.futures import ProcessPoolExecutor

from . import diagram, library, mosource
from .harness.io import atomic_write_json

BUILTIN_NO_UNIT = {"Integer", "Boolean", "String"}
COMPILED = ("model", "block", "class")
SIGNAL_PACKAGES = ("LandingGear.Control.", "LandingGear.Control.Interfaces.",
                   "LandingGear.ShockAbsorbers.Utilities.PeakHold")  # a signal block outside Control
GENERIC_DOMAIN_PACKAGES = ("LandingGear.BondGraph.",)


def _has(ann: str, key: str) -> bool:
    return re.search(rf"\b{key}\s*\(", ann or "") is not None


def _real_unit_known(classes, cls: mosource.ClassDef, comp: mosource.Component) -> bool | None:
    """True if the Real component has a unit, False if it has none, None if it is not Real."""
    if re.search(r"\bunit\s*=", comp.modification):
        return True
    t = comp.type_name
    if t in BUILTIN_NO_UNIT:
        return None
    if t == "Real":
        return False
    seen = 0
    c = mosource.resolve(classes, t, cls.name)
    while c is not None and seen < 20:
        seen += 1
        if not c.short:
            return None  # record / model / block instance
        if c.short_base == "enumeration" or c.short_base in BUILTIN_NO_UNIT:
            return None
        if re.search(r"\bunit\s*=", c.short_text):
            return True
        if c.short_base == "Real":
            return False
        c = mosource.resolve(classes, c.short_base, c.scope)
    return None if c is None and t not in ("Real",) else False


def lint(classes: dict[str, mosource.ClassDef]) -> list[dict]:
    problems: list[dict] = []

    def add(cls, problem):
        problems.append({"class": cls.name, "problem": problem, "file": str(cls.file), "line": cls.line})

    for cls in classes.values():
        if cls.restriction == "type" or cls.partial:
            continue
        chain = [cls, *mosource.ancestors(classes, cls)]
        if cls.restriction != "function" and not any(_has(c.annotation, "Icon") for c in chain):
            add(cls, "no Icon annotation (own or inherited)")
        if not _has(cls.annotation, "Documentation"):
            add(cls, "no Documentation annotation")
        in_example = cls.name.startswith(("LandingGear.Examples.", "LandingGear.Tests."))
        if in_example and cls.restriction in COMPILED and not _has(cls.annotation, "experiment"):
            add(cls, "example/test model without experiment annotation")
        if cls.restriction in ("function", "record", "type"):
            continue
        # generic signal blocks and bond-graph elements: their parameters take the unit of the
        # signal or domain they are used in
        generic_signal = ((cls.restriction == "block" and cls.name.startswith(SIGNAL_PACKAGES))
                          or cls.name.startswith(GENERIC_DOMAIN_PACKAGES))
        protected = {c.name for c in cls.components if c.protected}
        for comp in cls.components:
            target = mosource.resolve(classes, comp.type_name, cls.name)
            if not comp.protected and target is not None and target.restriction in ("model", "block", "connector"):
                if not _has(comp.annotation, "Placement"):
                    add(cls, f"component '{comp.name}' ({comp.type_name}) has no Placement (line {comp.line})")
            if ("parameter" in comp.prefixes or "constant" in comp.prefixes) and not generic_signal:
                if _real_unit_known(classes, cls, comp) is False:
                    add(cls, f"parameter '{comp.name}' has no unit (line {comp.line}): use a Units type "
                             f"or unit=\"1\" for a dimensionless value")
        for con in cls.connects:
            if con.a.split(".")[0].split("[")[0] in protected or con.b.split(".")[0].split("[")[0] in protected:
                continue  # internal wiring of a conditional connector, not drawn
            if not _has(con.annotation, "Line"):
                add(cls, f"connect({con.a}, {con.b}) has no Line annotation (line {con.line})")
    problems.extend(diagram.library_problems(classes))
    return problems


def _compile_one(name: str) -> tuple[str, str | None, float]:
    from .fmu import algorithms

    t0 = time.perf_counter()
    try:
        # a model with algorithm sections compiles as the FMU build gives it to rumoca
        algorithms.load(name).cleanup()
        return name, None, time.perf_counter() - t0
    except Exception as exc:  # the compiler's message, whatever rumoca raised
        return name, str(exc), time.perf_counter() - t0


def compile_all(names: list[str], jobs: int = 1, progress=None) -> list[dict]:
    failed = []
    if jobs > 1:
        # spawn, not fork: a forked child inherits rumoca's locks from a threaded parent and can hang
        with ProcessPoolExecutor(jobs, mp_context=multiprocessing.get_context("spawn")) as pool:
            results = pool.map(_compile_one, names, chunksize=4)
            for name, err, _ in results:
                if progress:
                    progress(name)
                if err:
                    failed.append({"class": name, "message": err})
    else:
        for name in names:
            _, err, _ = _compile_one(name)
            if progress:
                progress(name)
            if err:
                failed.append({"class": name, "message": err})
    return failed


def check(prefix: str = "LandingGear", jobs: int = 1, progress=None) -> dict:
    """Compile every non-partial model/block under ``prefix`` and lint the library's annotations."""
    classes = mosource.parse_library(library.LIBRARY_DIR)
    names = [c.name for c in classes.values()
             if c.restriction in COMPILED and not c.partial and not c.short
             and (c.name == prefix or c.name.startswith(prefix + "."))]
    failed = compile_all(names, jobs=jobs, progress=progress)
    problems = [p for p in lint(classes) if p["class"] == prefix or p["class"].startswith(prefix + ".")
                or p["class"].startswith(prefix)]
    return {"classes": len(names), "failed": failed, "annotation_problems": problems}


def register(sub) -> None:
    p = sub.add_parser(
        "check",
        help="compile every non-partial model/block with rumoca and lint annotations",
        description="Load the library with rumoca, compile every non-partial model and block, and lint "
                    "annotations (Icon, Documentation, Placement, Line, units, experiment) and the diagrams "
                    "(connector positions by MLS 18.3: line ends, overlaps, rotation without origin, parts "
                    "outside, lines through components or on top of other connection sets, covered labels).\n\n"
                    "Example:\n  landinggear check --json check.json\n  landinggear check --only LandingGear.Hydraulic",
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("--json", default=None, metavar="FILE", help="write the report as JSON")
    p.add_argument("--only", default="LandingGear", metavar="PREFIX", help="check only classes under PREFIX")
    p.add_argument("--jobs", type=int, default=2, help="parallel compile processes (default 2)")
    p.set_defaults(func=_main)


def _main(args) -> int:
    count = [0]

    def progress(name):
        count[0] += 1
        if sys.stderr.isatty():
            print(f"\r  compiled {count[0]} classes", end="", file=sys.stderr, flush=True)

    t0 = time.perf_counter()
    report = check(args.only, jobs=max(1, args.jobs), progress=progress)
    if sys.stderr.isatty():
        print(file=sys.stderr)
    if args.json:
        atomic_write_json(args.json, report)
    for f in report["failed"]:
        print(f"FAILED {f['class']}: {f['message']}")
    for p in report["annotation_problems"]:
        print(f"ANNOTATION {p['class']}: {p['problem']}  [{p['file']}:{p['line']}]")
    print(f"{report['classes']} classes compiled in {time.perf_counter() - t0:.1f} s: "
          f"{len(report['failed'])} failed, {len(report['annotation_problems'])} annotation problems")
    if report["failed"] or report["annotation_problems"]:
        print("fix the classes above (the message gives the compiler's reason and location)", file=sys.stderr)
        return 1
    return 0
