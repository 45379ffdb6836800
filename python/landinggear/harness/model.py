"""What a model exposes, and how user values become FMU values.

A :class:`ModelInfo` comes from an FMU's ``modelDescription.xml`` (:func:`from_fmu`) or from rumoca's
compilation of the library model (:func:`from_rumoca`). Enumeration parameters accept literal names:
the mapping comes from the FMU's TypeDefinitions when it has them, else from the library source
(the parameter's declared enumeration type), 1-based as in Modelica/FMI.
"""

from __future__ import annotations

import difflib
from dataclasses import dataclass, field
from pathlib import Path

from .. import library
from . import arrays


class HarnessError(RuntimeError):
    """A user-facing error of the harness; the message says what went wrong and what to do next."""


@dataclass
class VarInfo:
    name: str
    type: str = "Real"  # Real | Integer | Boolean | Enumeration | String
    causality: str = "local"  # parameter | calculatedParameter | input | output | local | independent
    variability: str = "continuous"
    start: object = None
    description: str = ""
    literals: list[str] | None = None  # enumeration literals, in order (value = index + 1)
    value_reference: int | None = None


@dataclass
class ModelInfo:
    model: str
    variables: dict[str, VarInfo] = field(default_factory=dict)
    source: str = "fmu"  # fmu | rumoca
    structural: dict = field(default_factory=dict)  # name -> {type, value, reason}: built into the FMU's code

    @property
    def parameters(self) -> dict[str, VarInfo]:
        return {n: v for n, v in self.variables.items() if v.causality == "parameter"}

    @property
    def outputs(self) -> list[str]:
        """The model's output variables. Outputs of sub-components (``wheel.slip``: some exporters
        mark nested output connectors causality="output" too) are left out when the model has
        top-level outputs, as FMI 2.0 means them."""
        outs = [n for n, v in self.variables.items() if v.causality == "output"]
        top = [n for n in outs if "." not in n.split("[", 1)[0]]
        return top or outs

    @property
    def inputs(self) -> list[str]:
        return [n for n, v in self.variables.items() if v.causality == "input"]

    def resolve(self, raw: dict[str, object] | None, what: str = "parameter") -> dict[str, object]:
        """Check names and convert values (literal names, true/false, numbers in strings)."""
        out: dict[str, object] = {}
        settable = {**self.parameters, **{n: self.variables[n] for n in self.inputs}}
        for name, value in (raw or {}).items():
            if name not in settable:
                raise HarnessError(unknown_name_message(self.model, name, settable, what))
            out[name] = convert_value(self.model, settable[name], value)
        return out


def unknown_name_message(model: str, name: str, known, what: str = "parameter") -> str:
    close = difflib.get_close_matches(name, sorted(known), n=5, cutoff=0.5)
    if not close:  # case-insensitive and substring matches help for short names
        low = name.lower()
        close = [k for k in sorted(known) if low in k.lower() or k.lower() in low][:5]
    hint = f" Closest: {', '.join(close)}." if close else ""
    listing = "" if close else f" It has: {', '.join(sorted(known)[:30])}{' ...' if len(known) > 30 else ''}."
    return (f"{model} has no {what} '{name}'.{hint}{listing} "
            f"(list them with: landinggear run {model} --list)")


def convert_value(model: str, var: VarInfo, value):
    """``value`` (as given on the command line or in a spec) converted for ``var``."""
    if isinstance(value, str):
        text = value.strip()
        if var.literals:
            lit = text.split(".")[-1]  # accept Surface.wet and wet
            if lit in var.literals:
                return var.literals.index(lit) + 1
            try:
                iv = int(text)
            except ValueError:
                close = difflib.get_close_matches(lit, var.literals, n=3, cutoff=0.3)
                hint = f" Did you mean {', '.join(close)}?" if close else ""
                raise HarnessError(f"{model}: '{text}' is not a literal of {var.name} "
                                   f"(one of: {', '.join(var.literals)}).{hint}") from None
            return convert_value(model, var, iv)
        if var.type == "Boolean" or text.lower() in ("true", "false"):
            if text.lower() in ("true", "1", "yes", "on"):
                return True
            if text.lower() in ("false", "0", "no", "off"):
                return False
            raise HarnessError(f"{model}: {var.name} is Boolean; give true or false, got '{text}'")
        if var.type == "String":
            return text
        try:
            num = float(text)
        except ValueError:
            raise HarnessError(f"{model}: {var.name} expects a number, got '{text}'") from None
        return convert_value(model, var, num)
    if isinstance(value, bool):
        if var.type in ("Boolean",):
            return value
        return 1.0 if value and var.type == "Real" else (1 if value else 0) if var.type != "Real" else 0.0
    if var.type == "Boolean":
        if value in (0, 1):
            return bool(value)
        raise HarnessError(f"{model}: {var.name} is Boolean; give true or false, got {value!r}")
    if var.type in ("Integer", "Enumeration") or var.literals:
        if float(value) != int(value):
            raise HarnessError(f"{model}: {var.name} is an integer, got {value!r}")
        iv = int(value)
        if var.literals and not 1 <= iv <= len(var.literals):
            raise HarnessError(f"{model}: {var.name} must be 1..{len(var.literals)} "
                               f"({', '.join(var.literals)}), got {iv}")
        return iv
    return float(value)


# ---------------------------------------------------------------- from an FMU
def from_fmu(fmu: Path | str, model: str | None = None) -> ModelInfo:
    from fmpy import read_model_description

    md = read_model_description(str(fmu), validate=False)
    name = model or md.modelName
    info = ModelInfo(name, source="fmu")
    for v in md.modelVariables:
        literals = None
        vtype = v.type
        if v.type == "Enumeration" and v.declaredType is not None and getattr(v.declaredType, "items", None):
            items = sorted(v.declaredType.items, key=lambda it: int(it.value))
            literals = [it.name for it in items]
        if arrays.shape(v):  # an FMI 3.0 array: its elements, named as the FMI 2.0 scalars
            for n, start in zip(arrays.element_names(v), arrays.start_values(v)):
                info.variables[n] = VarInfo(n, vtype, v.causality, v.variability, start, v.description or "",
                                            literals, v.valueReference)
            continue
        info.variables[v.name] = VarInfo(v.name, vtype, v.causality, v.variability, v.start,
                                         v.description or "", literals, v.valueReference)
    from .structural import read

    # parameters whose value is built into the code are constants of the FMU; the harness still
    # takes them (run/sweep/cosim build a variant FMU with the new value: harness.structural)
    for n, entry in ((read(fmu) or {}).get("parameters") or {}).items():
        var = info.variables.get(n)
        if var is not None:
            var.causality, var.variability = "parameter", "structural"
            info.structural[n] = entry
    _add_source_literals(info)
    return info


# ---------------------------------------------------------------- from rumoca
def from_rumoca(model: str, file: str | Path | None = None) -> ModelInfo:
    m = library.load(model, file=file)
    info = ModelInfo(model, source="rumoca")
    for n in m.parameters.names:
        p = m.parameters[n]
        info.variables[n] = VarInfo(n, "Real", "parameter", p.kind, p.value)
    for n in list(m.inputs.names if hasattr(m.inputs, "names") else m.inputs):
        info.variables[n] = VarInfo(n, "Real", "input", "continuous")
    for n in list(m.outputs.names if hasattr(m.outputs, "names") else m.outputs):
        info.variables[n] = VarInfo(n, "Real", "output", "continuous")
    for n, (prefixes, _) in library.declarations(model).items():  # states declared `output` are outputs too
        if "output" in prefixes and n not in info.variables:
            info.variables[n] = VarInfo(n, "Real", "output", "continuous")
    _add_source_literals(info)
    return info


def _add_source_literals(info: ModelInfo) -> None:
    """Types from the library source: Boolean and Integer parameters, enumeration literals."""
    for name, (_, t) in library.declarations(info.model).items():  # {} for a user's own file
        var = info.variables.get(name)
        if var is None:
            continue
        if t == "Boolean" and var.type in ("Real", "Integer"):
            var.type = "Boolean"
        elif t == "Integer" and var.type == "Real":
            var.type = "Integer"
        elif var.literals is None and getattr(t, "short_base", "") == "enumeration" and t.enumeration:
            var.literals = list(t.enumeration)
            if var.type == "Real":
                var.type = "Integer"


# ---------------------------------------------------------------- experiment settings
def check_experiment(start_time=None, stop_time=None, output_interval=None, timeout=None,
                     label=lambda key: key, where: str = "") -> None:
    """Refuse settings that cannot describe a run, naming the setting and its value: a stop time
    that is not > 0, a start time not before the stop time, an output interval or timeout that is
    not > 0. ``label`` turns a key (stop_time, ...) into the name the user wrote (--stop-time,
    run.stop_time); ``where`` prefixes the message (a file name)."""
    pre = f"{where}: " if where else ""

    def bad(key, value, need):
        return HarnessError(f"{pre}{label(key)} {need}, got {value!r}")

    for key, value in (("start_time", start_time), ("stop_time", stop_time),
                       ("output_interval", output_interval), ("timeout", timeout)):
        if value is not None and (isinstance(value, bool) or not isinstance(value, (int, float))
                                  or value != value or value in (float("inf"), float("-inf"))):
            raise bad(key, value, "must be a finite number")
    if stop_time is not None and stop_time <= 0:
        raise bad("stop_time", stop_time, "must be > 0 (the end of the run, in seconds)")
    if output_interval is not None and output_interval <= 0:
        raise bad("output_interval", output_interval, "must be > 0")
    if timeout is not None and timeout <= 0:
        raise bad("timeout", timeout, "must be > 0 seconds")
    if start_time is not None and stop_time is not None and start_time >= stop_time:
        raise HarnessError(f"{pre}{label('start_time')} ({start_time!r}) must be before "
                           f"{label('stop_time')} ({stop_time!r})")


def check_binaries(fmu: Path | str, interface: str | None = None) -> None:
    """Refuse an FMU that cannot run on this machine, saying why: no binaries at all (a
    source-only FMU), or binaries for other platforms only."""
    import zipfile

    import fmpy
    from fmpy import read_model_description

    path = Path(fmu)
    try:
        if path.is_dir():
            names = [str(p.relative_to(path)).replace("\\", "/") for p in path.rglob("*")]
        else:
            with zipfile.ZipFile(path) as z:
                names = z.namelist()
    except (OSError, zipfile.BadZipFile) as exc:
        raise HarnessError(f"{path}: not an FMU (a zip archive with modelDescription.xml): {exc}") from None
    if "modelDescription.xml" not in names:
        raise HarnessError(f"{path}: not an FMU: it has no modelDescription.xml")
    md = read_model_description(str(path), validate=False)
    ids = {k.modelIdentifier for k in (md.coSimulation, md.modelExchange) if k is not None}
    fmi3 = md.fmiVersion.startswith("3")
    here = fmpy.platform_tuple if fmi3 else fmpy.platform
    libs: dict[str, list[str]] = {}
    for n in names:
        parts = n.split("/")
        if len(parts) == 3 and parts[0] == "binaries" and parts[2]:
            libs.setdefault(parts[1], []).append(parts[2])
    ext = fmpy.sharedLibraryExtension
    ok = [p for p, files in libs.items() if any(f == i + ext for f in files for i in ids)]
    if here in ok:
        return
    has_src = any(n.startswith("sources/") and n.endswith(".c") for n in names)
    rebuild = (" It carries its C sources: compile them for this platform (see sources/ in the FMU) or ask "
               "its exporter for a " + here + " binary.") if has_src else \
        f" Export it again on (or for) {here}."
    if not libs:
        raise HarnessError(f"{path.name} ({md.modelName}, FMI {md.fmiVersion}) has no binaries: it cannot run "
                           f"here.{rebuild}")
    raise HarnessError(f"{path.name} ({md.modelName}, FMI {md.fmiVersion}) has binaries for "
                       f"{', '.join(sorted(libs))} only, not for this machine ({here}).{rebuild}")


def documented_signals(model: str) -> list[str]:
    """The signals a library model's documentation names for plotting: the ``<code>`` names of
    its "Signals:" paragraph (own or inherited documentation); [] for other models."""
    import re

    from .. import mosource

    classes = library.parsed_classes()
    cls = classes.get(model)
    if cls is None:
        return []
    for c in [cls, *mosource.ancestors(classes, cls)]:
        m = re.search(r"<p>\s*Signals\b[^:]*:(?P<body>.*?)</p>", c.annotation or "", re.S)
        if m:
            return re.findall(r"<code>\s*([A-Za-z_][\w.\[\]]*)\s*</code>", m.group("body"))
    return []
