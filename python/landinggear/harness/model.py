"""What a model exposes, and how user values become FMU values.

A :class:`ModelInfo` comes from an FMU's ``modelDescription.xml`` (:func:`from_fmu`) or from rumoca's
compilation of the library model (:func:`from_rumoca`). Enumeration parameters accept literal names:
the mapping comes from the FMU's TypeDefinitions when it has them, else from the library source
(the parameter's declared enumeration type), 1-based as in Modelica/FMI.
"""

from __future__ import annotations

import difflib
import re
from dataclasses import dataclass, field
from pathlib import Path

from .. import library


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
        info.variables[v.name] = VarInfo(v.name, vtype, v.causality, v.variability, v.start,
                                         v.description or "", literals, v.valueReference)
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
    for n, decl in declared_types(model).items():  # states declared `output` are outputs too
        if decl.get("prefix") == "output" and n not in info.variables:
            info.variables[n] = VarInfo(n, "Real", "output", "continuous")
    _add_source_literals(info)
    return info


def _add_source_literals(info: ModelInfo) -> None:
    """Types from the library source: Boolean parameters, enumeration literals."""
    try:
        decls = declared_types(info.model)
    except Exception:  # a model not in the library (user file): no source info
        return
    for name, d in decls.items():
        var = info.variables.get(name)
        if var is None:
            continue
        if d["type"] == "Boolean" and var.type in ("Real", "Integer"):
            var.type = "Boolean"
        elif d["type"] == "Integer" and var.type == "Real":
            var.type = "Integer"
        elif var.literals is None:
            lits = enumeration_literals(d["type"], d["scope"])
            if lits:
                var.literals = lits
                if var.type == "Real":
                    var.type = "Integer"


# ---------------------------------------------------------------- library source scanning
_DECL_RE = re.compile(
    r"(?<![\w.])(?P<prefix>parameter|output|input|constant)?\s*"
    r"(?:(?:final|discrete|flow|stream|replaceable|inner|outer)\s+)*"
    r"(?P<type>[A-Za-z_][\w.]*)\s+(?P<name>[A-Za-z_]\w*)\s*(?=[(=;\"\[]|annotation|\s)"
)
_KEYWORDS = {"model", "block", "package", "record", "connector", "function", "type", "extends", "import",
             "within", "equation", "algorithm", "end", "if", "then", "else", "elseif", "for", "loop",
             "when", "while", "annotation", "initial", "public", "protected", "der", "connect", "assert",
             "partial", "encapsulated", "return", "and", "or", "not", "in"}


def _class_body(full: str) -> tuple[str, str] | None:
    info = next((c for c in library.classes() if c.name == full), None)
    if info is None:
        return None
    text = library._strip_comments_and_strings(info.file.read_text(encoding="utf-8"))
    lines = text.splitlines()
    short = full.rsplit(".", 1)[-1]
    body = []
    for line in lines[info.line - 1:]:
        body.append(line)
        if re.match(rf"^\s*end\s+{short}\s*;", line):
            break
    return "\n".join(body), full.rsplit(".", 1)[0]


def _resolve_class(name: str, scope: str) -> str | None:
    known = {c.name for c in library.classes()}
    parts = scope.split(".")
    for i in range(len(parts), 0, -1):
        cand = ".".join(parts[:i]) + "." + name
        if cand in known:
            return cand
    return name if name in known else None


def declared_types(model: str, _seen=None) -> dict[str, dict]:
    """Top-level component declarations of ``model`` (own and inherited): name -> {type, scope, prefix}."""
    _seen = _seen or set()
    if model in _seen:
        return {}
    _seen.add(model)
    got = _class_body(model)
    if got is None:
        raise HarnessError(f"{model} is not a class of the library")
    body, scope = got
    # the body without nested class definitions (crudely: keep depth-1 declarations)
    out: dict[str, dict] = {}
    for m in re.finditer(r"^\s*extends\s+([A-Za-z_][\w.]*)", body, re.M):
        base = _resolve_class(m.group(1), model)
        if base:
            try:
                out.update(declared_types(base, _seen))
            except HarnessError:
                pass
    depth = 0
    for line in body.splitlines()[1:]:
        if re.match(r"^\s*(?:partial\s+)?(?:model|block|record|package|function|connector|type)\s+\w+\s*(?!=)", line) \
                and not re.search(r"=\s*enumeration|=\s*\w", line.split('"')[0]):
            depth += 1
            continue
        if re.match(r"^\s*end\s+\w+\s*;", line):
            depth = max(0, depth - 1)
            continue
        if depth:
            continue
        m = _DECL_RE.match(line.strip())
        if not m or m.group("type") in _KEYWORDS or m.group("name") in _KEYWORDS:
            continue
        out[m.group("name")] = {"type": m.group("type"), "scope": model, "prefix": m.group("prefix") or ""}
    return out


def enumeration_literals(type_name: str, scope: str) -> list[str] | None:
    """Literals of enumeration type ``type_name`` as seen from class ``scope``, else None."""
    if type_name in ("Real", "Integer", "Boolean", "String"):
        return None
    full = _resolve_class(type_name, scope)
    if full is None:
        return None
    info = next((c for c in library.classes() if c.name == full), None)
    if info is None or info.restriction != "type":
        return None
    raw = info.file.read_text(encoding="utf-8")
    lines = raw.splitlines()
    text = "\n".join(lines[info.line - 1:])
    m = re.search(r"=\s*enumeration\s*\(", text)
    if not m:
        # a short type alias of another enumeration: type X = Other;
        a = re.match(r"[^=]*=\s*([A-Za-z_][\w.]*)\s*[;(\"]", text)
        return enumeration_literals(a.group(1), full) if a else None
    depth, i = 1, m.end()
    while i < len(text) and depth:
        depth += {"(": 1, ")": -1}.get(text[i], 0)
        i += 1
    inner = library._strip_comments_and_strings(text[m.end():i - 1])
    lits = [tok.strip().split()[0] for tok in inner.split(",") if tok.strip()]
    return [re.sub(r'"".*', "", lit) for lit in lits] or None
