"""Structural parameters: values rumoca built into an FMU's code.

An FMU of this project lists them in ``resources/landinggear-structural.json`` (see
``landinggear.fmu.folded_parameters``) and exports them as constants, so ``fmi2Set*`` refuses
them. When a run, a sweep or a co-simulation sets one to another value, :func:`apply` swaps in a
variant FMU built with that value (``landinggear.build.variant_fmu``, cached under
``build/variants/``); an FMU that cannot be rebuilt (another tool's, or an enumeration value)
fails with a message naming the parameter.
"""

from __future__ import annotations

import json
import zipfile
from pathlib import Path

from .model import HarnessError, ModelInfo

RESOURCE = "resources/landinggear-structural.json"


def read(fmu: Path | str) -> dict | None:
    """The structural table of an FMU of this project (None for other FMUs)."""
    path = Path(fmu)
    try:
        if path.is_dir():
            f = path / RESOURCE
            return json.loads(f.read_text()) if f.exists() else None
        with zipfile.ZipFile(path) as z:
            if RESOURCE not in z.namelist():
                return None
            return json.loads(z.read(RESOURCE))
    except (OSError, zipfile.BadZipFile, json.JSONDecodeError):
        return None


def _same(a, b) -> bool:
    try:
        return float(a) == float(b)
    except (TypeError, ValueError):
        return a == b


def _typed(entry: dict, value):
    t = entry.get("type")
    if t == "Boolean":
        return bool(value)
    if t == "Integer":
        return int(value)
    if t == "Real":
        return float(value)
    return value  # Enumeration: refused by the build with its reason


def wanted(info: ModelInfo, values: dict) -> dict:
    """The structural values of ``values`` that differ from the ones built into the FMU."""
    table = info.structural or {}
    return {n: v for n, v in values.items() if n in table and not _same(v, table[n].get("value"))}


def apply(info: ModelInfo, fmu: Path | str, values: dict, quiet: bool = False) -> tuple[Path, dict]:
    """(the FMU to run, the values to set in it through FMI): structural values that differ from
    the built ones select a variant FMU with them compiled in; the others are set as usual."""
    import sys

    fmu = Path(fmu)
    meta = read(fmu)
    rest = {n: v for n, v in values.items() if n not in (info.structural or {})}
    change = wanted(info, values)
    if not change:
        return fmu, rest
    names = ", ".join(f"{n} = {v!r}" for n, v in change.items())
    if not meta or not meta.get("model"):
        raise HarnessError(f"{info.model}: {names}: the value is built into this FMU's code (a structural "
                           f"parameter) and the FMU cannot be rebuilt here; export it again with the new value")
    overrides = dict(meta.get("overrides") or {})
    for n, v in change.items():
        entry = info.structural[n]
        if entry.get("type") == "Enumeration" or info.variables[n].literals:
            raise HarnessError(f"{info.model}: {n} = {v!r}: this enumeration parameter is structural (rumoca "
                               f"built its value into the code: {entry.get('reason', '')}) and rumoca cannot "
                               f"recompile an enumeration value; use a model that sets it (extends "
                               f"{info.model}({n} = ...))")
        overrides[n] = _typed(entry, v)
    from .. import build
    from ..fmu import BuildError

    if not quiet:
        print(f"note: {names} is built into the code of {info.model}'s FMU (structural); using a variant FMU "
              f"built with it (cached in build/variants/)", file=sys.stderr)
    try:
        path = build.variant_fmu(meta["model"], overrides, file=meta.get("file"))
    except BuildError as exc:
        raise HarnessError(f"{info.model}: {names} is structural (built into the FMU's code) and the variant "
                           f"FMU with it could not be built: {exc}") from exc
    # a parameter tunable in the original may be built into the variant
    vmeta = read(path) or {}
    vtable = vmeta.get("parameters") or {}
    late = {n: v for n, v in rest.items() if n in vtable and not _same(v, vtable[n].get("value"))}
    if late:
        raise HarnessError(f"{info.model}: with {names} the parameters "
                           f"{', '.join(late)} are structural too; set them in one variant build "
                           f"(`landinggear build` of a model that extends {info.model} with these values)")
    return path, {n: v for n, v in rest.items() if n not in vtable}
