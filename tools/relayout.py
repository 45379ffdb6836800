#!/usr/bin/env python3
"""Re-lay the LandingGear library out the way the MSL is laid out (issue 14, section 2).

Dev tool, idempotent: run it on a tree in the old layout and it moves and renames the classes of
the tables below and rewrites every reference to them across the repository; run it again and it
finds nothing to do. Classes it does not know about keep their place; references it cannot resolve
are listed at the end (exit status 0 unless --strict and something was left).

    python tools/relayout.py [--root .] [--dry-run] [--strict]

After merging branches that edit the library in the old layout (drop the commit "relayout: applied"
first, or merge the commit before it):

    python tools/relayout.py --dry-run | tail -20     # what it will do, and the notes
    python tools/relayout.py && git add -A && git commit -m "relayout: applied (python tools/relayout.py)"
    python tools/relayout.py --dry-run                 # "relayout: 0 changes (dry run)"
    landinggear check && make fmus && landinggear validate && make test

A class added by a merged branch keeps its place; add it to CLASS_MOVES to move it too.

What it rewrites:
- Modelica (modelica/LandingGear/**.mo): the class moves (files are moved with `git mv`, `within`
  lines and package.order files follow, new sub-packages get package.mo/package.order), renames of
  class declarations, every class reference (full or relative names, imports, extends, modifiers,
  function calls, connect statements are component references and do not change), element renames
  (declarations, uses, modifiers, dotted component references) and the names in documentation
  strings (modelica:// links, <code>...</code>).
- Text (python/landinggear/**, tests/**, README.md, validation/*.md, bench/*.md, docs/**.md,
  *.toml, *.json): dotted class names (full, or relative to LandingGear), unique short names of
  renamed classes, and component paths of renamed elements (`valve.wn` -> `valve.w_n`).
- Generated: Resources/Scripts/Conversion/ConvertLandingGear_from_OLD_to_NEW.mos (convertClass /
  convertElement lines) and the mapping table of UsersGuide.ReleaseNotes between the markers
  <!-- relayout:begin --> and <!-- relayout:end -->.

Conventions chosen (documented in UsersGuide.Conventions):
- sub-packages as in Modelica.Mechanics.Translational: Components, Sensors, Sources, Interfaces
  (connectors and the partial models that declare them), BaseClasses (other partials);
- connector classes Port_a/Port_b, Flange_a/Flange_b, HeatPort_a/HeatPort_b (MSL FluidPort_a...);
- parameter names with an underscore before a qualifier: v_start, w_n (as s_start, T_start, f_n).
"""

from __future__ import annotations

import argparse
import json
import re
import subprocess
import sys
from dataclasses import dataclass, field
from pathlib import Path

from landinggear.fmu.algorithms import tokenize  # one Modelica lexer (tokens: kind, text, start, end, line)
from landinggear.mosource import within_clause

OLD_VERSION = "0.1.0"
NEW_VERSION = "0.2.0"
L = "LandingGear"

# ---------------------------------------------------------------------------------------------
# The mapping: old full name -> new full name. A class inside a moved package moves with it.
# ---------------------------------------------------------------------------------------------


def _into(pkg: str, sub: str, names: str) -> dict[str, str]:
    return {f"{L}.{pkg}.{n}": f"{L}.{pkg}.{sub}.{n}" for n in names.split()}


CLASS_MOVES: dict[str, str] = {
    # connectors and the partial models that declare them: domain Interfaces packages (MSL)
    f"{L}.Interfaces.Hydraulic": f"{L}.Hydraulic.Interfaces",
    f"{L}.Interfaces.Hydraulic.PortA": f"{L}.Hydraulic.Interfaces.Port_a",
    f"{L}.Interfaces.Hydraulic.PortB": f"{L}.Hydraulic.Interfaces.Port_b",
    f"{L}.Interfaces.Translational": f"{L}.Mechanical.Translational.Interfaces",
    f"{L}.Interfaces.Rotational": f"{L}.Mechanical.Rotational.Interfaces",
    f"{L}.Interfaces.Thermal": f"{L}.Thermal.Interfaces",
    f"{L}.Interfaces.Signals": f"{L}.Control.Interfaces",
    f"{L}.Interfaces.BondGraph": f"{L}.BondGraph.Interfaces",
    # Hydraulic
    **_into("Hydraulic", "Sources", "PressureSource FlowSource Tank"),
    **_into("Hydraulic", "Sensors", "PressureSensor FlowSensor"),
    **_into("Hydraulic", "Components", "Volume Orifice VariableOrifice LaminarResistance Line CheckValve "
                                       "ReliefValve ServoValve3Way SingleActingActuator DoubleActingActuator SelectorValve GasAccumulator"),
    # Mechanical.Translational
    **_into("Mechanical.Translational", "Components", "Mass Spring Damper SpringDamper Fixed ElastoGap "
                                                      "MassWithStops MassWithFriction CoulombFriction"),
    **_into("Mechanical.Translational", "Sources", "Force ConstantForce Position Speed"),
    **_into("Mechanical.Translational", "Sensors", "PositionSensor SpeedSensor AccelerationSensor ForceSensor"),
    # Mechanical.Rotational
    **_into("Mechanical.Rotational", "Components", "Inertia Spring Damper SpringDamper TorsionFreePlay "
                                                   "ShimmyDamper Fixed InertiaWithFriction BearingFriction "
                                                   "Clutch IdealGear IdealRollingWheel IdealGearR2T"),
    **_into("Mechanical.Rotational", "BaseClasses", "PartialFriction"),
    **_into("Mechanical.Rotational", "Sources", "Torque ConstantTorque Position Speed"),
    **_into("Mechanical.Rotational", "Sensors", "AngleSensor SpeedSensor TorqueSensor PowerSensor"),
    # Thermal
    **_into("Thermal", "Components", "HeatCapacitor ThermalConductor Convection BodyRadiation"),
    **_into("Thermal", "Sources", "FixedTemperature PrescribedTemperature FixedHeatFlow PrescribedHeatFlow"),
    **_into("Thermal", "Sensors", "TemperatureSensor HeatFlowSensor"),
    # Control (signal blocks: no sensors)
    **_into("Control", "Sources", "Constant Step Ramp Sine TimeTable ContinuousClock BooleanConstant BooleanStep"),
    **_into("Control", "Components", "Gain Add Sum Product Feedback Integrator Derivative PID Limiter DeadZone "
                                     "FirstOrder SecondOrder TransferFunction Hysteresis SampleHold FixedDelay "
                                     "PadeDelay Table1D GreaterThreshold LessThreshold Greater And Or Not Switch "
                                     "Timer OnDelay"),
    # names that repeat their package
    f"{L}.Tyres.Vertical.TyreVertical": f"{L}.Tyres.Vertical.LoadDeflection",
    f"{L}.Tyres.BondGraphTyreContact": f"{L}.Tyres.BondGraphContact",
    f"{L}.Airframe.Vertical.VerticalAirframe": f"{L}.Airframe.Vertical.SprungMass",
    f"{L}.Airframe.Longitudinal.LongitudinalAircraft": f"{L}.Airframe.Longitudinal.Aircraft",
    f"{L}.Airframe.GearLeg.GearLegForeAft": f"{L}.Airframe.GearLeg.ForeAftCompliance",
    f"{L}.Airframe.NoseGear.CastoringNoseGear": f"{L}.Airframe.NoseGear.Castoring",
    f"{L}.BrakeHydraulics.BrakeServoValve": f"{L}.BrakeHydraulics.ServoValve",
    f"{L}.BrakeHydraulics.BrakeLine": f"{L}.BrakeHydraulics.Line",
    f"{L}.BrakeHydraulics.BrakeActuator": f"{L}.BrakeHydraulics.Actuator",
    f"{L}.Brakes.PartialDiscBrake": f"{L}.Brakes.BaseClasses.PartialDiscBrake",
}

# (class old full name, element old name) -> element new name; subclasses inherit the rename
ELEMENT_RENAMES: dict[tuple[str, str], str] = {
    (f"{L}.BrakeHydraulics.BrakeServoValve", "wn"): "w_n",
    (f"{L}.BrakeHydraulics.AntiSkidBrakeChannel", "wn"): "w_n",
    (f"{L}.BrakeHydraulics.BondGraphBrakeChannel", "wn"): "w_n",
    (f"{L}.Airframe.GearLeg.BrakeActuator", "wn"): "w_n",
    (f"{L}.Controllers.BrakingLaws.DecelerationSensor", "vStart"): "v_start",
    (f"{L}.Controllers.BrakingLaws.PartialReferenceSpeed", "vStart"): "v_start",
    (f"{L}.Airframe.GearLeg.GearLegForeAft", "vStart"): "v_start",
    (f"{L}.Airframe.GearLeg.AircraftShare", "vStart"): "v_start",
}

# (enumeration old full name, literal) -> literal it merges into (the old literal is deleted)
LITERAL_MERGES: dict[tuple[str, str], str] = {
    (f"{L}.Tyres.Friction.RunwayCondition", "icy"): "ice",
}

# classes of OLD_VERSION deleted in NEW_VERSION with no class that takes their place one to one: the
# conversion script reports each use (convertMessage, MLS 18.8.2) with what to use instead
REMOVED: dict[str, str] = {
    f"{L}.Airframe.GearLeg.frictionSeed002": f"removed (a private stand-in): use {L}.Tyres.Friction.magicFormulaFriction",
    f"{L}.Airframe.GearLeg.tyreDeflectionSeed002": f"removed (a private stand-in): use {L}.Tyres.Vertical.esduDeflection",
    f"{L}.Airframe.GearLeg.HalfAxleWheel": f"removed (a private stand-in): use {L}.Tyres.WheelContact",
    f"{L}.Airframe.GearLeg.BrakeActuator": f"removed (a private stand-in): use {L}.BrakeHydraulics.TransferFunctionBrakeLine",
    f"{L}.Airframe.GearLeg.DiscBrakeTorque": f"removed (a private stand-in): use {L}.Brakes.ThresholdDiscBrake",
    f"{L}.BrakeHydraulics.regularisedOrificeFlow": f"removed (a copy of the orifice law): use {L}.Hydraulic.orificeFlow "
                                                   f"with dpTransition",
    f"{L}.ShockAbsorbers.Utilities.orificeFlow": f"removed (a copy of the orifice law): orificeFlow(dp, A, Cd, rho, "
                                                 f"dpLaminar) is {L}.Hydraulic.orificeFlow(dp, A, Cd, rho, nu, "
                                                 f"lambda_crit, dpTransition=dpLaminar), nu and lambda_crit unused",
}

# new packages: icon and description
PACKAGE_KINDS = {
    "Components": ("LandingGear.Icons.Package", "Components"),
    "Sources": ("LandingGear.Icons.SourcesPackage", "Sources"),
    "Sensors": ("LandingGear.Icons.SensorsPackage", "Sensors"),
    "Interfaces": ("LandingGear.Icons.InterfacesPackage", "Connectors and partial models"),
    "BaseClasses": ("LandingGear.Icons.BaseClassesPackage", "Partial models shared by the components"),
}
DOMAIN_WORDS = {"Hydraulic": "hydraulic", "Translational": "translational", "Rotational": "rotational",
                "Thermal": "thermal", "Control": "signal", "Brakes": "brake"}
SUBPACKAGE_ORDER = ["UsersGuide", "Examples", "Components", "Sensors", "Sources", "Interfaces", "BaseClasses"]

TEXT_GLOBS = ["python/landinggear/**/*.py", "python/landinggear/**/*.toml", "python/landinggear/**/*.json",
              "tests/**/*.py", "tests/**/*.toml", "tests/**/*.json", "tests/**/*.md", "README.md",
              "validation/*.md", "validation/**/*.py", "validation/**/*.md", "bench/*.md", "docs/**/*.md",
              "*.md", "Makefile"]
SKIP_PARTS = {".venv", "build", "fmus", "__pycache__", ".git", "tools"}
SKIP_FILES = {"tests/test_relayout.py"}  # its synthetic library is written in the old names on purpose
BEGIN, END = "<!-- relayout:begin -->", "<!-- relayout:end -->"

# ---------------------------------------------------------------------------------------------
# Modelica source: tokens with offsets, and the class table
# ---------------------------------------------------------------------------------------------

CLASS_KW = {"model", "block", "connector", "record", "function", "package", "type", "class"}
PREFIX_KW = {"partial", "encapsulated", "final", "replaceable", "redeclare", "inner", "outer", "expandable",
             "impure", "pure", "operator"}
NOT_NAMES = {"end", "if", "then", "else", "elseif", "for", "loop", "in", "while", "when", "and", "or", "not",
             "true", "false", "der", "pre", "edge", "change", "initial", "terminal", "sample", "time",
             "annotation", "each", "final", "parameter", "constant", "input", "output", "flow", "discrete",
             "equation", "algorithm", "protected", "public", "within", "import", "extends", "connect",
             "return", "break", "assert", "terminate", "reinit", "noEvent", "smooth", "String", "Integer",
             "Real", "Boolean", "enumeration", "inner", "outer", "redeclare", "replaceable", "constrainedby"}


@dataclass
class Cls:
    name: str
    file: Path
    file_level: bool  # the class of its own file (X.mo) or directory (X/package.mo)
    short: bool = False
    restriction: str = ""
    extends: list = field(default_factory=list)  # (name text, scope)
    imports: dict = field(default_factory=dict)  # alias -> full name
    components: dict = field(default_factory=dict)  # name -> (type text, scope)
    literals: list = field(default_factory=list)


@dataclass
class Scan:
    """One .mo file: its tokens and, per token index, the innermost class (full name)."""
    path: Path
    text: str
    toks: list
    within: str
    scope_of: list  # innermost class per token ('' outside)
    decl_names: dict  # token index -> class full name (declaration or end name)


def scan_file(path: Path, classes: dict[str, Cls], lib_dir: Path) -> Scan:
    text = path.read_text(encoding="utf-8")
    toks = tokenize(text)
    within, i = within_clause(toks)
    rel = path.relative_to(lib_dir.parent).with_suffix("")
    own = ".".join(rel.parts[:-1] if rel.parts[-1] == "package" else rel.parts)
    stack: list[str] = []
    scope_of = [""] * len(toks)
    decl_names: dict[int, str] = {}
    section_decl: list = []  # per stack level: pending component type (for the component table)
    for k in range(i):
        scope_of[k] = ""
    n = len(toks)
    while i < n:
        t = toks[i]
        cur = stack[-1] if stack else within
        scope_of[i] = cur
        prev = toks[i - 1].text if i else ""
        if t.text == "end" and i + 2 < n and toks[i + 1].kind == "ident" and toks[i + 2].text == ";" \
                and stack and toks[i + 1].text == stack[-1].rsplit(".", 1)[-1]:
            scope_of[i + 1] = scope_of[i + 2] = cur
            decl_names[i + 1] = stack.pop()
            section_decl.pop()
            i += 3
            continue
        if t.text in CLASS_KW and prev != "." and prev != "end" and i + 1 < n and toks[i + 1].kind == "ident" \
                and not (t.text == "function" and prev in ("(", ",", "=")):
            name = toks[i + 1].text
            full = f"{cur}.{name}" if cur else name
            decl_names[i + 1] = full
            scope_of[i + 1] = cur
            c = classes.setdefault(full, Cls(full, path, full == own))
            c.restriction = t.text
            if i + 2 < n and toks[i + 2].text == "=":
                c.short = True
                # short class: base and literals are read in the enclosing scope
                j = i + 3
                while j < n and toks[j].text in ("input", "output", "parameter", "flow"):
                    j += 1
                if j < n and toks[j].text == "enumeration":
                    depth = 0
                    for k in range(j + 1, n):
                        s = toks[k].text
                        if s == "(":
                            depth += 1
                        elif s == ")":
                            depth -= 1
                            if depth == 0:
                                break
                        elif depth == 1 and toks[k].kind == "ident" and toks[k - 1].text in ("(", ","):
                            c.literals.append(toks[k].text)
                elif j < n and toks[j].kind == "ident":
                    c.extends.append((_dotted_text(toks, j)[0], cur))
                i += 2
                continue
            stack.append(full)
            section_decl.append(None)
            i += 2
            continue
        if stack and t.text == "import" and prev != ".":
            j = i + 1
            parts = []
            while j < n and toks[j].text != ";" and toks[j].kind != "string":
                parts.append(toks[j].text)
                j += 1
            body = "".join(parts)
            c = classes[stack[-1]]
            if "=" in body:
                alias, target = body.split("=", 1)
                c.imports[alias] = target
            elif not body.endswith(".*"):
                c.imports[body.rsplit(".", 1)[-1]] = body
        if stack and t.text == "extends" and i + 1 < n and toks[i + 1].kind == "ident":
            classes[stack[-1]].extends.append((_dotted_text(toks, i + 1)[0], stack[-1]))
        # component declaration: <type> <name> at statement start (after ; or prefixes)
        if stack and t.kind == "ident" and t.text not in NOT_NAMES and t.text not in CLASS_KW \
                and (prev in (";", "parameter", "constant", "input", "output", "flow", "discrete", "final",
                              "inner", "outer", "public", "protected") or (i - 1) in decl_names
                     or toks[i - 1].kind == "string") \
                and not _in_equations(toks, i):
            tname, j = _dotted_text(toks, i)
            if j < n and toks[j].text == "[":
                j = _skip_group(toks, j)
            while j < n and toks[j].kind == "ident" and toks[j].text not in NOT_NAMES:
                classes[stack[-1]].components[toks[j].text] = (tname, stack[-1])
                j += 1
                if j < n and toks[j].text in "[(":
                    j = _skip_group(toks, j)
                    if j < n and toks[j].text == "(":
                        j = _skip_group(toks, j)
                while j < n and toks[j].text not in (",", ";"):
                    if toks[j].text in "([{":
                        j = _skip_group(toks, j)
                    else:
                        j += 1
                if j < n and toks[j].text == ",":
                    j += 1
                else:
                    break
        i += 1
    return Scan(path, text, toks, within, scope_of, decl_names)


_EQ_CACHE: dict[int, list] = {}


def _in_equations(toks, i) -> bool:
    """True if token i lies in an equation or algorithm section (no declarations there)."""
    key = id(toks)
    if key not in _EQ_CACHE:
        flags, state, stack = [], False, []
        for k, t in enumerate(toks):
            if t.text in ("equation", "algorithm"):
                state = True
            elif t.text in ("public", "protected"):
                state = False
            elif t.text in CLASS_KW and k + 1 < len(toks) and toks[k + 1].kind == "ident" \
                    and (k == 0 or toks[k - 1].text not in (".", "end")):
                stack.append(state)
                state = False
            elif t.text == "end" and k + 2 < len(toks) and toks[k + 1].kind == "ident" and toks[k + 2].text == ";" \
                    and toks[k + 1].text not in ("if", "for", "when", "while") and stack:
                state = stack.pop()
            flags.append(state)
        _EQ_CACHE[key] = flags
    return _EQ_CACHE[key][i]


def _dotted_text(toks, i) -> tuple[str, int]:
    parts = [toks[i].text]
    j = i + 1
    while j + 1 < len(toks) and toks[j].text == "." and toks[j + 1].kind == "ident":
        parts.append(toks[j + 1].text)
        j += 2
    return ".".join(parts), j


def _skip_group(toks, j) -> int:
    depth = 0
    while j < len(toks):
        s = toks[j].text
        if s in "([{":
            depth += 1
        elif s in ")]}":
            depth -= 1
            if depth == 0:
                return j + 1
        j += 1
    return j


def read_library(lib_dir: Path) -> tuple[dict[str, Cls], dict[Path, Scan]]:
    classes: dict[str, Cls] = {}
    scans = {}
    for path in sorted(lib_dir.rglob("*.mo")):
        _EQ_CACHE.clear()
        scans[path] = scan_file(path, classes, lib_dir)
    return classes, scans


# ---------------------------------------------------------------------------------------------
# Name lookup (MLS 5.3, simplified: nested classes, inherited nested classes, imports, components)
# ---------------------------------------------------------------------------------------------


class Tree:
    """The class table of the old tree, or its image under the mapping (the new tree)."""

    def __init__(self, classes: dict[str, Cls], rename=lambda n: n):
        self.rename = rename
        self.classes = {rename(n): c for n, c in classes.items()}
        for n in list(self.classes):  # packages the mapping creates
            parts = n.split(".")
            for k in range(1, len(parts)):
                head = ".".join(parts[:k])
                if head not in self.classes:
                    self.classes[head] = Cls(head, Path(), True, restriction="package")
        self._anc: dict[str, list] = {}

    def ancestors(self, name: str) -> list[str]:
        if name in self._anc:
            return self._anc[name]
        self._anc[name] = []
        out = []
        c = self.classes.get(name)
        for text, scope in (c.extends if c else []):
            base = self.resolve(text, self.rename(scope) if scope else "")
            if base and base not in out:
                out.append(base)
                out.extend(a for a in self.ancestors(base) if a not in out)
        self._anc[name] = out
        return out

    def lookup_first(self, ident: str, scope: str):
        """('class', full) or ('component', (type text, scope)) or None."""
        s = scope
        while s:
            for owner in [s, *self.ancestors(s)]:
                c = self.classes.get(owner)
                if c is None:
                    continue
                if f"{owner}.{ident}" in self.classes:
                    return "class", f"{owner}.{ident}"
                if ident in c.components:
                    return "component", c.components[ident]
                if ident in c.imports:
                    return "class", self.rename(c.imports[ident])
            s = s.rsplit(".", 1)[0] if "." in s else ""
        return ("class", ident) if ident in self.classes else None

    def resolve_prefix(self, parts: list[str], scope: str) -> tuple[str | None, int]:
        """The class the first k parts name, and k (0 if the first part is no class)."""
        hit = self.lookup_first(parts[0], scope)
        if not hit or hit[0] != "class":
            return None, 0
        cur, k = hit[1], 1
        while k < len(parts):
            nxt = f"{cur}.{parts[k]}"
            if nxt in self.classes:
                cur, k = nxt, k + 1
                continue
            inherited = next((f"{a}.{parts[k]}" for a in self.ancestors(cur) if f"{a}.{parts[k]}" in self.classes),
                             None)
            if inherited is None:
                break
            cur, k = inherited, k + 1
        return cur, k

    def resolve(self, text: str, scope: str) -> str | None:
        parts = text.split(".")
        cls, k = self.resolve_prefix(parts, scope)
        return cls if k == len(parts) else None

    def component_type(self, owner: str, comp: str) -> str | None:
        for o in [owner, *self.ancestors(owner)]:
            c = self.classes.get(o)
            if c and comp in c.components:
                text, scope = c.components[comp]
                return self.resolve(text, self.rename(scope))
        return None

    def is_a(self, name: str, base: str) -> bool:
        return name == base or base in self.ancestors(name)


# ---------------------------------------------------------------------------------------------
# The plan: which entries apply, and the renaming function
# ---------------------------------------------------------------------------------------------


@dataclass
class Plan:
    moves: dict  # applicable class moves (old -> new)
    elements: dict  # (old class, elem) -> new elem
    literals: dict  # (old enum, lit) -> new lit
    done: list  # entries found already applied
    missing: list  # entries neither old nor new found
    subclasses: dict = field(default_factory=dict)  # old class of an element rename -> its subclasses

    def rename(self, name: str) -> str:
        parts = name.split(".")
        for k in range(len(parts), 0, -1):
            head = ".".join(parts[:k])
            if head in self.moves:
                return ".".join([self.moves[head], *parts[k:]])
            # a class inside a package whose name was given explicitly: follow the package
        return name


def make_plan(classes: dict[str, Cls]) -> Plan:
    moves, done, missing = {}, [], []
    olds = set(CLASS_MOVES)
    for new in CLASS_MOVES.values():
        if new in olds:
            raise SystemExit(f"relayout: mapping is not idempotent: {new} is also an old name")
    for old, new in CLASS_MOVES.items():
        if old in classes:
            moves[old] = new
        elif new in classes:
            done.append(old)
        else:
            missing.append(f"class {old} (-> {new}): not in this tree")
    # an explicit entry inside a moved package is relative to the package's new place
    plan = Plan(moves, {}, {}, done, missing)
    elements = {}
    for (cls, elem), new in ELEMENT_RENAMES.items():
        if cls in classes:
            elements[(cls, elem)] = new
        elif plan.rename(cls) not in classes and CLASS_MOVES.get(cls, cls) not in classes:
            missing.append(f"element {cls}.{elem}: class not in this tree")
    plan.elements = elements
    for (enum, lit), new in LITERAL_MERGES.items():
        c = classes.get(enum)
        if c is not None:  # references are rewritten even when the literal is already gone
            plan.literals[(enum, lit)] = new
        elif CLASS_MOVES.get(enum, enum) not in classes:
            missing.append(f"literal {enum}.{lit}: enumeration not in this tree")
    return plan


# ---------------------------------------------------------------------------------------------
# Rewriting references
# ---------------------------------------------------------------------------------------------


class Rewriter:
    def __init__(self, classes, plan: Plan):
        self.plan = plan
        self.old = Tree(classes)
        self.new = Tree(classes, plan.rename)
        self.unresolved: list[str] = []
        self.moved_short = {o.rsplit(".", 1)[-1] for o in plan.moves}
        # unique short names of renamed classes (for free text)
        counts: dict[str, int] = {}
        for n in classes:
            counts[n.rsplit(".", 1)[-1]] = counts.get(n.rsplit(".", 1)[-1], 0) + 1
        self.renamed_short = {}
        for o, nw in plan.moves.items():
            a, b = o.rsplit(".", 1)[-1], nw.rsplit(".", 1)[-1]
            if a != b and counts.get(a) == 1 and classes[o].restriction != "package" \
                    and sum(ch.isupper() for ch in a) >= 2:
                self.renamed_short[a] = o

    # --- element renames ---
    def element_rename(self, cls: str | None, elem: str) -> str | None:
        if not cls:
            return None
        for (c, e), new in self.plan.elements.items():
            if e == elem and self.old.is_a(cls, c):
                return new
        for (c, e), new in self.plan.literals.items():
            if e == elem and cls == c:
                return new
        return None

    def new_reference(self, parts: list[str], k: int, old_cls: str, scope: str) -> str | None:
        """New text for the class part parts[:k] (resolving to old_cls from old scope), or None."""
        new_cls = self.plan.rename(old_cls)
        new_scope = self.plan.rename(scope) if scope else ""
        if parts[0] == L and k >= 1:
            return new_cls if new_cls != old_cls else None
        if self.new.resolve(".".join(parts[:k]), new_scope) == new_cls:
            return None
        segs = new_cls.split(".")
        for m in range(min(k, len(segs)), len(segs) + 1):
            cand = ".".join(segs[-m:])
            if self.new.resolve(cand, new_scope) == new_cls:
                return cand
        return new_cls

    def rewrite_name(self, parts: list[str], scope: str, text_mode: bool = False) -> list[str] | None:
        """parts of a dotted name in `scope`; returns new parts or None (unchanged)."""
        cls, k = self.old.resolve_prefix(parts, scope)
        if cls is None:
            return self._rewrite_component_path(parts, scope) if not text_mode else None
        out = list(parts)
        new_text = self.new_reference(parts, k, cls, scope)
        if new_text is not None:
            out = new_text.split(".") + out[k:]
            k = len(new_text.split("."))
        if k < len(out):
            ren = self.element_rename(cls, out[k])
            if ren:
                out[k] = ren
            elif not text_mode and out[k][:1].isupper() and out[k] in self.moved_short:
                self.unresolved.append(f"{'.'.join(parts)} (in {scope}): '{out[k]}' is not a class of {cls}")
        return out if out != parts else None

    def _rewrite_component_path(self, parts, scope):
        if len(parts) < 2:
            return None
        hit = self.old.lookup_first(parts[0], scope)
        if not hit or hit[0] != "component":
            return None
        text, cscope = hit[1]
        t = self.old.resolve(text, cscope)
        out = list(parts)
        for k in range(1, len(parts)):
            if t is None:
                break
            ren = self.element_rename(t, parts[k])
            if ren:
                out[k] = ren
            t = self.old.component_type(t, parts[k])
        return out if out != parts else None

    # --- strings and free text ---
    DOTTED = re.compile(r"(?<![\w.])([A-Za-z_]\w*(?:\.[A-Za-z_]\w*)+)")

    def rewrite_text(self, text: str, scope: str, paths: dict) -> str:
        def dotted(m):
            parts = m.group(1).split(".")
            for sc in ([scope, L] if scope else [L]):
                cls, k = self.old.resolve_prefix(parts, sc)
                if cls is None:
                    continue
                new = self.rewrite_name(parts, sc, text_mode=True)
                return ".".join(new) if new else m.group(1)
            return m.group(1)

        def link_text(m):  # <a href="modelica://Old.Name">Name</a>: the shown short name follows
            old, shown = m.group(2), m.group(4)
            cls = self.old.resolve(old, L) if old.startswith(L) else None
            if cls and cls.rsplit(".", 1)[-1] == shown:
                shown = self.plan.rename(cls).rsplit(".", 1)[-1]
            return m.group(1) + m.group(2) + m.group(3) + shown + m.group(5)

        out = re.sub(r'(modelica://)([\w.]+)(\\?"\s*>)(\w+)(</a>)', link_text, text)
        out = self.DOTTED.sub(dotted, out)
        for short, old in self.renamed_short.items():
            new_short = ".".join(self.plan.moves[old].split(".")[-2:])
            out = re.sub(rf"(?<![\w./]){short}(?![\w])(?!\.(?:mo|png|py|md|toml|json)\b)", new_short, out)
        for (comp_re, elem), new in paths.items():
            out = re.sub(rf"(?<![\w.])({comp_re}(?:\[[^\]]*\])?\.){elem}\b", rf"\g<1>{new}", out)
        return out

    def component_paths(self) -> dict:
        """(component name regex, old element) -> new element, for text (FMU variable names)."""
        out = {}
        for name, c in self.old.classes.items():
            for comp, (text, scope) in c.components.items():
                t = self.old.resolve(text, scope)
                if t is None:
                    continue
                for (cls, elem), new in self.plan.elements.items():
                    if self.old.is_a(t, cls):
                        out[(re.escape(comp), elem)] = new
        return out


def rewrite_mo(scan: Scan, rw: Rewriter, paths: dict) -> str:
    toks, text = scan.toks, scan.text
    edits: list[tuple[int, int, str]] = []
    n = len(toks)
    mod_stack: list[str | None] = []  # type of the modification each open '(' belongs to
    i = 0
    if toks and toks[0].text == "within":
        while i < n and toks[i].text != ";":
            i += 1
    while i < n:
        t = toks[i]
        scope = scan.scope_of[i]
        if t.text == "(":
            mod_stack.append(_mod_type(toks, i, scan, rw, mod_stack))
            i += 1
            continue
        if t.text == ")":
            if mod_stack:
                mod_stack.pop()
            i += 1
            continue
        if t.kind == "string":
            if BEGIN in t.text:
                i += 1
                continue
            new = rw.rewrite_text(t.text, scope, paths)
            for (c, e), ne in rw.plan.elements.items():
                if scope and rw.old.is_a(scope, c):
                    new = re.sub(rf"(?<![\w.]){e}\b", ne, new)
            if new != t.text:
                edits.append((t.start, t.end, new))
            i += 1
            continue
        if i in scan.decl_names:
            old = scan.decl_names[i]
            new_short = rw.plan.rename(old).rsplit(".", 1)[-1]
            if old in rw.plan.moves and new_short != t.text:
                edits.append((t.start, t.end, new_short))
            i += 1
            continue
        if t.kind != "ident" or (i and toks[i - 1].text == ".") or t.text in NOT_NAMES:
            i += 1
            continue
        # a dotted name (subscripts allowed between parts for component references)
        parts, spans, j = [t.text], [(t.start, t.end)], i + 1
        while True:
            k = j
            if k < n and toks[k].text == "[":
                k = _skip_group(toks, k)
            if k + 1 < n and toks[k].text == "." and toks[k + 1].kind == "ident":
                parts.append(toks[k + 1].text)
                spans.append((toks[k + 1].start, toks[k + 1].end))
                j = k + 2
            else:
                break
        top = mod_stack[-1] if mod_stack else None
        is_modifier = (len(parts) == 1 and j < n and toks[j].text == "=" and i and
                       toks[i - 1].text in ("(", ",", "each", "final") and top not in (None, "-"))
        if is_modifier:
            ren = rw.element_rename(top, t.text)
            if ren:
                edits.append((t.start, t.end, ren))
        else:
            new = rw.rewrite_name(parts, scope)
            if new is None and len(parts) == 1:
                ren = rw.element_rename(scope, parts[0]) if _own_element(rw, scope, parts[0]) else None
                new = [ren] if ren else None
            if new is not None:
                if len(new) == len(parts):
                    for (a, b), old_p, new_p in zip(spans, parts, new):
                        if old_p != new_p:
                            edits.append((a, b, new_p))
                else:  # the class part changed length: replace the whole class part
                    cls, k = rw.old.resolve_prefix(parts, scope)
                    k_new = len(new) - (len(parts) - k)
                    edits.append((spans[0][0], spans[k - 1][1], ".".join(new[:k_new])))
                    for (a, b), old_p, new_p in zip(spans[k:], parts[k:], new[k_new:]):
                        if old_p != new_p:
                            edits.append((a, b, new_p))
        i = j
    if scan.within:
        new_within = _new_within(scan, rw)
        if new_within is not None:
            w0 = toks[1].start
            w1 = toks[[x.text for x in toks].index(";")].start
            edits.append((w0, w1, new_within))
    edits.sort()
    out, pos = [], 0
    for a, b, s in edits:
        if a < pos:
            continue
        out.append(text[pos:a])
        out.append(s)
        pos = b
    out.append(text[pos:])
    return "".join(out)


def _own_element(rw: Rewriter, scope: str, name: str) -> bool:
    """True if `name` in `scope` is an element of the class (own or inherited), not a class."""
    if not scope:
        return False
    hit = rw.old.lookup_first(name, scope)
    return hit is not None and hit[0] == "component" or any(
        e == name and rw.old.is_a(scope, c) for (c, e) in rw.plan.elements)


def _mod_type(toks, i, scan, rw, mod_stack) -> str | None:
    """The class whose elements the modification opened at toks[i] == '(' modifies, '-' if none."""
    scope = scan.scope_of[i]
    j = i - 1
    if j >= 0 and toks[j].text == "]":  # T name[n](...
        depth = 0
        while j >= 0:
            depth += toks[j].text == "]"
            depth -= toks[j].text == "["
            j -= 1
            if depth == 0:
                break
    if j < 0 or toks[j].kind != "ident":
        return "-"
    # extends T( ... / T name( ... / outer modification name( ... inside T(...)
    k = j
    while k - 2 >= 0 and toks[k - 1].text == "." and toks[k - 2].kind == "ident":
        k -= 2
    name = ".".join(tok.text for tok in toks[k:j + 1:2])
    before = toks[k - 1].text if k else ""
    if before == "extends":
        return rw.old.resolve(name, scope) or "-"
    if "." not in name and k and toks[k - 1].kind == "ident" and toks[k - 1].text not in NOT_NAMES:
        # T name(   -- declaration: the type is the dotted name before
        m = k - 1
        while m - 2 >= 0 and toks[m - 1].text == "." and toks[m - 2].kind == "ident":
            m -= 2
        tname = ".".join(tok.text for tok in toks[m:k:2])
        return rw.old.resolve(tname, scope) or "-"
    if "." not in name and k and toks[k - 1].text == "]":
        return "-"
    if "." not in name and before in ("(", ",") and mod_stack and mod_stack[-1] not in (None, "-"):
        return rw.old.component_type(mod_stack[-1], name) or "-"
    return "-"


def _new_within(scan: Scan, rw: Rewriter) -> str | None:
    owner = [n for n in scan.decl_names.values()]
    if not owner:
        return None
    top = min(owner, key=lambda n: n.count("."))
    new_top = rw.plan.rename(top)
    new_within = new_top.rsplit(".", 1)[0] if "." in new_top else ""
    return new_within if new_within != scan.within else None


# ---------------------------------------------------------------------------------------------
# Files: moves, package.order, new packages
# ---------------------------------------------------------------------------------------------


def class_path(lib_dir: Path, full: str) -> Path:
    rel = full.split(".")[1:]
    return lib_dir.joinpath(*rel)


def read_order(d: Path) -> list[str]:
    f = d / "package.order"
    return [ln.strip() for ln in f.read_text().splitlines() if ln.strip()] if f.is_file() else []


def write_order(d: Path, names: list[str]) -> None:
    (d / "package.order").write_text("".join(f"{n}\n" for n in names))


def package_mo(full: str) -> str:
    parent, short = full.rsplit(".", 1)
    icon, what = PACKAGE_KINDS.get(short, ("LandingGear.Icons.Package", short))
    domain = DOMAIN_WORDS.get(parent.rsplit(".", 1)[-1], parent.rsplit(".", 1)[-1].lower())
    if short in ("Components", "Sources", "Sensors"):
        desc = f"{what} of the {domain} domain"
    else:
        desc = f"{what} of the {domain} domain"
    body = (f"<html><p>{desc[0].upper() + desc[1:]} (the layout of the Modelica Standard Library: "
            f"Components, Sensors, Sources, Interfaces, BaseClasses). See "
            f"<a href=\\\"modelica://LandingGear.UsersGuide.Conventions\\\">UsersGuide.Conventions</a>.</p></html>")
    return (f"within {parent};\npackage {short} \"{desc[0].upper() + desc[1:]}\"\n  extends {icon};\n\n"
            f"  annotation (Documentation(info=\"{body}\"));\nend {short};\n")


def git_mv(root: Path, a: Path, b: Path, dry: bool) -> None:
    if dry:
        return
    b.parent.mkdir(parents=True, exist_ok=True)
    r = subprocess.run(["git", "mv", str(a), str(b)], cwd=root, capture_output=True, text=True)
    if r.returncode != 0:
        a.rename(b)


# ---------------------------------------------------------------------------------------------
# Generated outputs: conversion script and release-notes table
# ---------------------------------------------------------------------------------------------


def conversion_lines(plan: Plan, all_moves: dict) -> list[str]:
    out = [f"// Convert LandingGear from {OLD_VERSION} to {NEW_VERSION} (generated by tools/relayout.py)", ""]
    for old, new in sorted(all_moves.items(), key=lambda kv: -kv[0].count(".")):
        out.append(f'convertClass("{old}",\n             "{new}");')
    for (cls, elem), new in ELEMENT_RENAMES.items():
        if cls in REMOVED:  # reported by its convertMessage
            continue
        subs = sorted(c for c in plan.subclasses.get(cls, []) if c != cls) if plan else []
        names = ", ".join(f'"{c}"' for c in [cls, *subs])
        out.append(f'convertElement({{{names}}}, "{elem}", "{new}");')
    # an enumeration literal is converted as a hierarchical class name (the MLS defines no rule of its own
    # for literals; convertElement is for components and class parameters): the form of the MSL 4.0.0
    # script, convertClass("Modelica.Blocks.Types.Init.DoNotUse_InitialIntegratorState", "...Init.NoInit")
    for (enum, lit), new in LITERAL_MERGES.items():
        out.append(f'convertClass("{enum}.{lit}",\n             "{enum}.{new}");')
    for cls, why in REMOVED.items():
        out.append(f'convertMessage("{cls}",\n               "{cls} {why}");')
    return out


def release_table() -> str:
    rows = [f"<tr><td>{o[len(L) + 1:]}</td><td>{n[len(L) + 1:]}</td></tr>" for o, n in CLASS_MOVES.items()]
    rows += [f"<tr><td>{c[len(L) + 1:]}.{e}</td><td>{c[len(L) + 1:]}.{n} (element)</td></tr>"
             for (c, e), n in ELEMENT_RENAMES.items()]
    rows += [f"<tr><td>{c[len(L) + 1:]}.{e}</td><td>{c[len(L) + 1:]}.{n} (literal)</td></tr>"
             for (c, e), n in LITERAL_MERGES.items()]
    rows += [f"<tr><td>{c[len(L) + 1:]}</td><td>{why} (convertMessage)</td></tr>" for c, why in REMOVED.items()]
    return (f"{BEGIN}\n<table border=\\\"1\\\" cellpadding=\\\"2\\\">\n<tr><th>{OLD_VERSION}</th>"
            f"<th>{NEW_VERSION}</th></tr>\n" + "\n".join(rows) + f"\n</table>\n{END}")


# ---------------------------------------------------------------------------------------------
# Main
# ---------------------------------------------------------------------------------------------


def text_files(root: Path) -> list[Path]:
    seen = []
    for g in TEXT_GLOBS:
        for p in root.glob(g):
            if p.is_file() and not (set(p.relative_to(root).parts) & SKIP_PARTS) and p not in seen \
                    and p.relative_to(root).as_posix() not in SKIP_FILES:
                seen.append(p)
    return seen


def remove_literal(text: str, lit: str) -> str:
    """Delete `lit "description"` (and its comma) from an enumeration declaration."""
    return re.sub(rf",\s*\n?\s*{lit}\s*(\"(?:[^\"\\\\]|\\\\.)*\")?(?=\s*[,)])", "", text, count=1)


def run(root: Path, dry: bool) -> tuple[list[str], list[str]]:
    lib = root / "modelica" / L
    classes, scans = read_library(lib)
    plan = make_plan(classes)
    rw = Rewriter(classes, plan)
    paths = rw.component_paths()
    for (cls, _e) in plan.elements:
        plan.subclasses[cls] = sorted(n for n in classes if rw.old.is_a(n, cls) and n != cls)
    changed: list[str] = []

    # 1. rewrite every .mo file in memory
    new_text = {p: rewrite_mo(s, rw, paths) for p, s in scans.items()}
    for (enum, lit), new in plan.literals.items():
        if lit in classes[enum].literals:
            p = classes[enum].file
            new_text[p] = remove_literal(new_text[p], lit)
            rw.unresolved.append(f"removed literal {enum}.{lit}: check the functions and documentation "
                                 f"that named both {lit} and {new}")
    # 2. file moves of file-level classes
    dest: dict[Path, Path] = {p: p for p in scans}
    created_pkgs: set[str] = set()
    order_edits: list[tuple[str, str, str]] = []  # (old parent, old short, new parent/new short)
    for old in sorted(plan.moves, key=lambda n: n.count(".")):
        new = plan.rename(old)
        c = classes[old]
        old_parent = old.rsplit(".", 1)[0]
        new_parent = new.rsplit(".", 1)[0]
        if not c.file_level:
            if plan.rename(old_parent) != new_parent:
                rw.unresolved.append(f"cannot move nested class {old} to {new}: move its package instead")
            continue
        src = class_path(lib, old)
        is_dir = (src / "package.mo").is_file()
        src_file = src if is_dir else src.with_suffix(".mo")
        dst = class_path(lib, new)
        dst_file = dst if is_dir else dst.with_suffix(".mo")
        order_edits.append((old_parent, old.rsplit(".", 1)[-1], new))
        for p in list(dest):
            if p == src_file or (is_dir and src_file in p.parents):
                dest[p] = dst_file / dest[p].relative_to(src_file) if is_dir else dst_file
    # 3. write: moves first (git mv keeps history), then contents
    moved = [(p, d) for p, d in dest.items() if p != d]
    for p, d in sorted(moved):
        changed.append(f"move {p.relative_to(root)} -> {d.relative_to(root)}")
    if not dry:
        for p, d in sorted(moved):
            git_mv(root, p, d, dry)
    for p, s in scans.items():
        d = dest[p]
        if new_text[p] != s.text:
            changed.append(f"edit {d.relative_to(root)}")
            if not dry:
                d.write_text(new_text[p], encoding="utf-8")
    # 4. package.order and new packages
    if not dry:
        for old_parent, short, new in order_edits:
            od = class_path(lib, plan.rename(old_parent)) if old_parent != L else lib
            names = read_order(od)
            new_parent, new_short = new.rsplit(".", 1)
            if plan.rename(old_parent) == new_parent and short in names:  # renamed in place
                names[names.index(short)] = new_short
                write_order(od, names)
                continue
            if short in names:
                names.remove(short)
                write_order(od, names)
            _ensure_package(lib, new_parent, created_pkgs)
            add_to_order(class_path(lib, new_parent) if new_parent != L else lib, new_short)
        # in-place renames of file-level classes keep their order entry: handled above (same dir)
        _remove_empty_packages(lib, {e[0] for e in order_edits}, plan, changed, root)
        changed.extend(f"new package {n}" for n in sorted(created_pkgs))
    # 5. text files
    for p in text_files(root):
        t = p.read_text(encoding="utf-8")
        if BEGIN in t:
            continue
        nt = rw.rewrite_text(t, "", paths)
        if p.suffix == ".toml":
            nt = _merge_literals_in_data(nt, plan)
        if nt != t:
            changed.append(f"edit {p.relative_to(root)}")
            if not dry:
                p.write_text(nt, encoding="utf-8")
    # 6. generated: conversion script and release-notes table
    if not dry and plan.moves:  # a second run leaves them as the first wrote them
        _write_generated(root, lib, changed, plan)
    notes = [f"already applied: {d}" for d in plan.done]
    return changed, sorted(set(rw.unresolved)) + plan.missing + ([f"{len(notes)} entries already applied"]
                                                                if notes else [])


def _merge_literals_in_data(text: str, plan: Plan) -> str:
    """runway = "icy" -> "ice" in case files; duplicates in lists of literals are dropped."""
    for (enum, lit), new in LITERAL_MERGES.items():
        key = enum.rsplit(".", 1)[-1]
        del key
        text = re.sub(rf"(runway\s*=\s*)\"{lit}\"", rf'\1"{new}"', text)

        def dedup(m):
            items = re.findall(r'"(\w+)"', m.group(2))
            if lit not in items:
                return m.group(0)
            keep = []
            for it in items:
                it = new if it == lit else it
                if it not in keep:
                    keep.append(it)
            return m.group(1) + "[" + ", ".join(f'"{x}"' for x in keep) + "]"
        text = re.sub(r"(runway\s*=\s*)\[([^\]]*)\]", dedup, text)
    return text


def _ensure_package(lib: Path, full: str, created: set) -> None:
    d = class_path(lib, full)
    if (d / "package.mo").is_file():
        return
    parent = full.rsplit(".", 1)[0]
    _ensure_package(lib, parent, created)
    d.mkdir(parents=True, exist_ok=True)
    (d / "package.mo").write_text(package_mo(full), encoding="utf-8")
    write_order(d, [])
    created.add(full)
    add_to_order(class_path(lib, parent) if parent != L else lib, full.rsplit(".", 1)[-1])


def add_to_order(d: Path, short: str) -> None:
    """Append a class to package.order; the MSL sub-packages go first, in the MSL's order
    (UsersGuide, Examples, Components, Sensors, Sources, Interfaces, BaseClasses)."""
    names = read_order(d)
    if short in names:
        return
    rank = {n: k for k, n in enumerate(SUBPACKAGE_ORDER)}
    if short not in rank:
        write_order(d, names + [short])
        return
    head = [n for n in names if n in rank] + [short]
    head.sort(key=lambda n: rank[n])
    write_order(d, head + [n for n in names if n not in rank])


def _remove_empty_packages(lib: Path, parents: set, plan: Plan, changed: list, root: Path) -> None:
    for old_parent in sorted(parents, key=lambda n: -n.count(".")):
        if old_parent == L or old_parent in plan.moves:
            continue
        d = class_path(lib, plan.rename(old_parent))
        if not d.is_dir() or read_order(d):
            continue
        others = [p for p in d.iterdir() if p.name not in ("package.mo", "package.order")]
        body = (d / "package.mo").read_text() if (d / "package.mo").is_file() else ""
        nested = re.findall(r"^\s*(?:partial\s+)?(?:model|block|connector|record|function|type|class)\s+\w+",
                            body, re.M)
        if others or nested:
            continue
        subprocess.run(["git", "rm", "-q", "-r", "--cached", str(d)], cwd=root, capture_output=True)
        for p in d.iterdir():
            p.unlink()
        d.rmdir()
        pd = d.parent
        names = read_order(pd)
        if d.name in names:
            names.remove(d.name)
            write_order(pd, names)
        changed.append(f"remove empty package {old_parent}")


def _write_generated(root: Path, lib: Path, changed: list, plan: Plan) -> None:
    script = lib / "Resources" / "Scripts" / "Conversion" / f"ConvertLandingGear_from_{OLD_VERSION}_to_{NEW_VERSION}.mos"
    script.parent.mkdir(parents=True, exist_ok=True)
    content = "\n".join(conversion_lines(plan, CLASS_MOVES)) + "\n"
    if not script.is_file() or script.read_text() != content:
        script.write_text(content)
        changed.append(f"write {script.relative_to(root)}")
    for p in lib.rglob("*.mo"):
        t = p.read_text(encoding="utf-8")
        if BEGIN not in t:
            continue
        nt = re.sub(re.escape(BEGIN) + r".*?" + re.escape(END), lambda m: release_table(), t, flags=re.S)
        if nt != t:
            p.write_text(nt, encoding="utf-8")
            changed.append(f"edit {p.relative_to(root)} (release-notes table)")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--root", type=Path, default=Path(__file__).resolve().parents[1])
    ap.add_argument("--dry-run", action="store_true", help="list what would change, write nothing")
    ap.add_argument("--strict", action="store_true", help="exit 1 when something could not be resolved")
    ap.add_argument("--json", type=Path, help="write the changes and the unresolved list as JSON")
    args = ap.parse_args(argv)
    changed, unresolved = run(args.root.resolve(), args.dry_run)
    for c in changed:
        print(c)
    print(f"relayout: {len(changed)} changes{' (dry run)' if args.dry_run else ''}")
    if unresolved:
        print(f"relayout: {len(unresolved)} notes / unresolved:")
        for u in unresolved:
            print(f"  {u}")
    if args.json:
        args.json.write_text(json.dumps({"changed": changed, "unresolved": unresolved}, indent=1))
    return 1 if args.strict and [u for u in unresolved if "already applied" not in u] else 0


if __name__ == "__main__":
    sys.exit(main())
