"""FMI 2.0 (Model Exchange + Co-Simulation) export of LandingGear models.

Pipeline (rumoca compiler): rumoca compiles the model to its checked Solve IR; our own target
(``landinggear/target``: target.toml + ir.jinja) dumps that IR as JSON; :mod:`.modelgen`
translates it into ``model.c``; gcc compiles it together with the generic runtime (the
version-independent core ``target/runtime/lg_core.c``, ``lg_events.c``, ``lg_cosim.c``,
``lg_state.c``, ``lg_deriv.c``, one FMI API layer ``lg_fmi2.c``) and the embedded stiff solver
(``lg_solver.c``) into
``binaries/linux64/<id>.so``; :mod:`.xml` writes ``modelDescription.xml``; all C sources go
into ``sources/``.  The OpenModelica path is in :mod:`.omc`.
"""

from __future__ import annotations

import hashlib
import json
import os
import re
import shutil
import subprocess
import tempfile
import uuid
import zipfile
from dataclasses import dataclass
from pathlib import Path

from . import sundials
from .cgen import UnsupportedConstruct

TARGET_DIR = Path(__file__).resolve().parents[1] / "target"
RUNTIME_DIR = TARGET_DIR / "runtime"
RUNTIME_CORE = ["lg_core.c", "lg_events.c", "lg_cosim.c", "lg_state.c", "lg_deriv.c", "lg_solver.c"]
RUNTIME_HEADERS = ["lg_model.h", "lg_runtime.h", "lg_solver.h"]
RUNTIME_FILES = ["lg_fmi2.c", *RUNTIME_CORE, *RUNTIME_HEADERS]
C_SOURCES = ["model.c", "lg_fmi2.c", *RUNTIME_CORE]  # compiled into the binary, in this order
# FMI 3.0: the same model.c and core with the FMI 3.0 layer, and headers of our own
# (written from the FMI 3.0 specification; fmpy's copies are not used)
FMI3_HEADERS = ["fmi3Functions.h", "fmi3FunctionTypes.h", "fmi3PlatformTypes.h"]
RUNTIME_FILES3 = ["lg_fmi3.c", *RUNTIME_CORE, *RUNTIME_HEADERS, *FMI3_HEADERS]
C_SOURCES3 = ["model.c", "lg_fmi3.c", *RUNTIME_CORE]
FMI_VERSIONS = (2, 3)


def c_sources(fmi: int = 2) -> list[str]:
    """The C files of the binary of an FMI ``fmi`` FMU (model.c, the API layer, the core)."""
    return C_SOURCES3 if fmi == 3 else C_SOURCES
FMI_HEADERS = ["fmi2Functions.h", "fmi2FunctionTypes.h", "fmi2TypesPlatform.h"]


class BuildError(RuntimeError):
    """The FMU could not be built; the message names the model and the reason."""


@dataclass
class BuildResult:
    model: str
    path: Path
    n_states: int
    n_event_indicators: int
    n_variables: int
    guid: str


def fmi_header_dir() -> Path:
    import fmpy

    d = Path(fmpy.__file__).resolve().parent / "c-code"
    if not (d / "fmi2Functions.h").exists():
        raise BuildError(f"FMI 2.0 headers not found in {d}")
    return d


def runtime_bytes(name: str) -> bytes:
    """Content of a runtime file of the target."""
    return (RUNTIME_DIR / name).read_bytes()


def target_hash() -> str:
    """Hash of everything that determines the generated FMU besides the model source."""
    h = hashlib.sha256()
    for p in sorted(list(TARGET_DIR.rglob("*")) + list(Path(__file__).resolve().parent.glob("*.py"))):
        if p.is_file() and "__pycache__" not in p.parts:
            h.update(p.name.encode())
            h.update(runtime_bytes(p.name) if p.parent == RUNTIME_DIR else p.read_bytes())
    return h.hexdigest()


def identifier_for(model: str) -> str:
    return re.sub(r"[^A-Za-z0-9_]", "_", model)


RUMOCA_RENDERS = [0]  # rumoca lowerings (a compile, or a recompile with other values, then a render) in this process


def render_ir(m) -> dict:
    """Render our target for a loaded rumoca Model and parse the IR dump."""
    import rumoca

    RUMOCA_RENDERS[0] += 1

    try:
        text = m.render(str(TARGET_DIR))
    except (rumoca.RumocaError, RuntimeError) as exc:
        raise BuildError(f"{m.name}: rumoca could not lower the model for FMU export: {exc}") from exc
    return json.loads(text)


def _fold_ranges(node, out):
    """(lower, upper, step) of every inlined for-loop (rumoca FunctionFold) in an IR tree."""
    if isinstance(node, dict):
        ff = node.get("FunctionFold")
        if isinstance(ff, dict):
            for b in ff.get("program", {}).get("domain", {}).get("binders", []):
                out.append((b.get("lower"), b.get("upper"), b.get("step", 1)))
        for v in node.values():
            _fold_ranges(v, out)
    elif isinstance(node, list):
        for v in node:
            _fold_ranges(v, out)
    return out


def structural_loop_parameters(m, ir) -> set:
    """Integer parameters that set the range of a for-loop rumoca inlined into the equations.

    rumoca 0.10.2 inlines a function with a for-loop into the equations with the loop range
    evaluated at compile time; an FMU whose such parameter is changed would silently keep the
    old loop count.  Each tunable Integer parameter is probed (recompiled with value + 1): those
    that change an inlined loop range are exported as constants of the FMU (not settable; rebuild
    to change them)."""
    ranges = _fold_ranges(ir.get("solve"), [])
    if not ranges:
        return set()
    names = [v["name"] for v in ir["dae"]["variables"] if v["role"] == "parameter"
             and (v.get("value_type") or {}).get("scalar") == "integer"
             and (v.get("attributes") or {}).get("tunable")]
    found = set()
    for n in names:
        try:
            v0 = int(round(float(m.parameters[n].value)))
        except Exception:  # noqa: BLE001 -- not a plain parameter of the model (record field...)
            continue
        for dv in (1, -1):
            try:
                other = render_ir(m.with_params(recompile=True, **{n: v0 + dv}))
            except Exception:  # noqa: BLE001 -- the value is rejected: try the other side
                continue
            if sorted(map(str, _fold_ranges(other.get("solve"), []))) != sorted(map(str, ranges)):
                found.add(n)
            break
    return found


_WRITE_RE = re.compile(r"\bP\[(\d+)\]\s*=(?!=)")
_SLOT_P_RE = re.compile(r"\bP\[(\d+)\]")
_TABLE_RE = re.compile(r"static const (?:double|int|unsigned char) lg_\w+\[\d+\] = \{[^}]*\};")


def read_parameter_slots(src: str, ir: dict) -> set:
    """Indices of the P slots that the generated ``model.c`` reads anywhere (a C expression of any
    block, the pre() sources of the runtime's tables); a slot only written (a calculated parameter
    nothing uses) or not mentioned at all is not read."""
    body = _TABLE_RE.sub("", src)
    reads = {int(i) for i in _SLOT_P_RE.findall(_WRITE_RE.sub("", body))}
    for b in (ir["solve"]["solve_layout"].get("pre_param_bindings") or []):
        if "P" in b.get("source", {}):
            reads.add(b["source"]["P"]["index"])
    return reads


def _binding_refs(E, eid, acc, seen):
    """Variable ids of the parameters a DAE expression refers to."""
    if not isinstance(eid, int) or eid in seen or not 0 <= eid < len(E):
        return acc
    seen.add(eid)
    op = E[eid].get("operation") or {}
    if op.get("kind") == "coordinate":
        c = op.get("coordinate") or {}
        if c.get("kind") == "parameter":
            acc.add(c.get("id"))
        return acc
    for f in ("lhs", "rhs", "operand", "base"):
        _binding_refs(E, op.get(f), acc, seen)
    for f in ("operands", "arguments", "elements"):
        for x in op.get(f) or []:
            _binding_refs(E, x, acc, seen)
    for sub in op.get("subscripts") or []:
        if isinstance(sub, dict):
            _binding_refs(E, sub.get("expression"), acc, seen)
    if op.get("kind") in ("function_value", "string_conversion"):
        _binding_refs(E, op.get("value"), acc, seen)
    return acc


def _probe_value(v):
    """Another value of the same type for a probe recompilation (None: not probeable)."""
    if isinstance(v, bool):
        return not v
    if isinstance(v, int):
        return v + 1
    if isinstance(v, float):
        return v * 1.1 + 0.1
    return None


def _semantic_solve(ir, reads) -> str:
    """The Solve IR as text for comparison, without what cannot change a run: the initial
    assignments of parameter slots nothing reads (rumoca computes an unused derived parameter at
    initialization for some values and folds it for others), and the order of the others."""
    solve = dict(ir["solve"])
    ini = dict(solve.pop("initialization", None) or {})
    rhs = ini.pop("update_rhs", None) or {}
    targets = ini.pop("update_targets", None) or []
    ini.pop("update_plan", None)
    progs, idx = rhs.get("programs") or [], rhs.get("output_indices") or []
    if len(progs) != len(idx):
        kept = [json.dumps([targets, progs], sort_keys=True)]
    else:
        kept = []
        for prog, i in zip(progs, idx):
            t = targets[i] if isinstance(i, int) and i < len(targets) else None
            if isinstance(t, dict) and "P" in t and t["P"]["index"] not in reads:
                continue
            kept.append(json.dumps([t, prog], sort_keys=True))
    return json.dumps([solve, ini, sorted(kept)], sort_keys=True)


def _solve_changes(m, base: dict, probe: dict, reads) -> bool | None:
    """Does recompiling ``m`` with the values ``probe`` instead of ``base`` (the same names) change
    the generated programs (the Solve IR)?  Both sides are recompiled with overrides: rumoca folds
    the bindings below an overridden parameter into start values, so an override of the value the
    model already has is the reference, not the model as loaded.  None when rumoca refuses."""
    try:
        a = render_ir(m.with_params(recompile=True, **base))
        b = render_ir(m.with_params(recompile=True, **probe))
    except Exception:  # noqa: BLE001 -- a value rumoca refuses: undecided
        return None
    return _semantic_solve(a, reads) != _semantic_solve(b, reads)


def folded_parameters(m, ir, src: str, param_values: dict) -> dict:
    """{parameter name: reason} of the parameters whose value this FMU cannot change at run time.

    rumoca evaluates a parameter at compile time where it decides the structure of the equations
    (an if-equation or if-expression whose branches involve different variables, a conditional
    component, an array size, ``Evaluate=true``); its value is then built into the code and
    setting it in the FMU would be accepted and have no effect.  Found here:

    - every declared parameter whose P slot no generated code reads (``model.c`` as generated):
      its value reaches nothing at run time (folded, or an alias rumoca resolved to another
      folded parameter; a parameter the model does not use at all is harmless either way);
    - the parameters read at run time whose value also flows, through the bindings, into a
      folded one: recompiled with another value (all of them together first), those that change
      the generated programs.  A value rumoca refuses counts as structural (loud rather than
      silent)."""
    dae = ir["dae"]
    E = dae.get("expressions") or []
    bindings = ir["solve"]["layout"]["bindings"]
    reads = read_parameter_slots(src, ir)
    byid = {v["id"]: v for v in dae["variables"] if v["role"] == "parameter"}

    def slots(v):
        return [bindings[sn]["P"]["index"] for sn in (v.get("scalar_names") or [v["name"]])
                if sn in bindings and "P" in bindings[sn]]

    out, folded = {}, set()
    for vid, v in byid.items():
        sl = slots(v)
        if sl and not any(i in reads for i in sl) and (v.get("value_type") or {}).get("scalar") != "string":
            out[v["name"]] = "its value is built into the code (nothing in the FMU reads it at run time)"
            if not (v.get("attributes") or {}).get("tunable"):
                folded.add(vid)
    feeders, work = set(), list(folded)
    while work:
        a = byid[work.pop()].get("attributes") or {}
        for r in _binding_refs(E, a.get("binding"), set(), set()):
            if r in byid and r not in folded and r not in feeders:
                feeders.add(r)
                work.append(r)
    names = []
    for r in sorted(feeders):
        n = byid[r]["name"]
        if n in out or n not in param_values:
            continue
        names.append(n)
    probes = {n: _probe_value(param_values[n]) for n in names}
    undecided = [n for n, v in probes.items() if v is None]
    probes = {n: v for n, v in probes.items() if v is not None}
    base = {n: param_values[n] for n in probes}
    together = _solve_changes(m, base, probes, reads) if probes else False
    if together is not False:
        for n, v in probes.items():
            ch = _solve_changes(m, {n: param_values[n]}, {n: v}, reads)
            if ch is not False:
                out[n] = ("its value is built into the code (it sets a folded parameter)" if ch
                          else "rumoca refuses to recompile it with another value")
    for n in undecided:
        out[n] = "it sets a folded parameter and cannot be probed"
    return out


def _param_values(m) -> dict:
    out = {}
    try:
        for p in m.parameters:
            if p.value is not None:
                out[p.name] = p.value
    except Exception:  # noqa: BLE001 -- metadata only
        pass
    return out


def _enum_info(m, dae) -> dict:
    """Enumeration literal names by variable name (best effort, from the DAE types)."""
    info = {}
    types = {vt["id"]: vt for vt in dae.get("value_types", [])}
    for v in dae.get("variables", []):
        vt = types.get(v.get("value_type_id"), {}).get("value_type", {})
        if vt.get("scalar") == "enumeration" or vt.get("enumeration"):
            lits = vt.get("enumeration", {}).get("literals") if isinstance(vt.get("enumeration"), dict) else None
            info[v["name"]] = lits or []
    return info


def make_locator(ir: dict, file_hint: Path | None = None, files: list | None = None):
    """Map a rumoca span {source, start, end} to 'file:line:col'.

    rumoca identifies a source by a hash; we find the file by checking, for the variables
    declared in that source, that the library file's text at the declaration span holds the
    variable's name. ``files``: the library files to search (default: all), so that a build
    reads only the files of the model's dependency set (:mod:`.sourcedeps`; a file outside it
    could otherwise match by chance and give its text to the messages in ``model.c``)."""
    from .. import library

    samples: dict = {}
    for v in ir.get("dae", {}).get("variables", []):
        sp = (v.get("declaration") or {}).get("span") or {}
        src = sp.get("source")
        if src is None:
            continue
        last = v["name"].split(".")[-1].split("[")[0]
        samples.setdefault(src, []).append((last, sp.get("start", 0), sp.get("end", 0)))
    for f in ir.get("dae", {}).get("functions", []) or []:  # files that hold only functions
        sp = (f.get("declaration") or {}).get("span") or {}
        if sp.get("source") is not None:
            samples.setdefault(sp["source"], []).append((f["name"].split(".")[-1], sp.get("start", 0), sp.get("end", 0)))
    files = ([Path(file_hint)] if file_hint else []) + sorted(library.LIBRARY_DIR.rglob("*.mo") if files is None
                                                               else files)
    cache: dict = {}

    def find(src):
        if src in cache:
            return cache[src]
        found = None
        checks = samples.get(src, [])[:5]
        if checks:
            for f in files:
                try:
                    text = f.read_bytes()
                except OSError:
                    continue
                if all(name.encode() in text[a:b + len(name) + 1] for name, a, b in checks):
                    found = (f, text)
                    break
        cache[src] = found
        return found

    def locate(span):
        try:
            src, start = span["source"], span["start"]
        except (TypeError, KeyError):
            return "unknown location"
        hit = find(src)
        if not hit:
            return f"source offset {start}"
        f, text = hit
        line = text.count(b"\n", 0, start) + 1
        col = start - (text.rfind(b"\n", 0, start) + 1) + 1
        try:
            rel = f.relative_to(library.REPO_ROOT)
        except ValueError:
            rel = f
        return f"{rel}:{line}:{col}"

    def text(span):
        """The source text of a span (None when the file is unknown)."""
        try:
            hit = find(span["source"])
            return hit[1][span["start"]:span["end"]].decode("utf-8", "replace") if hit else None
        except (TypeError, KeyError):
            return None

    locate.text = text
    return locate


def _with_overrides(m, model: str, overrides: dict):
    """``m`` recompiled with structural parameter values (a variant FMU)."""
    bad = [n for n, v in overrides.items() if not isinstance(v, (bool, int, float))]
    if bad:
        raise BuildError(f"{model}: cannot build a variant with {', '.join(f'{n} = {overrides[n]!r}' for n in bad)}: "
                         f"rumoca recompiles Boolean, Integer and Real values only (an enumeration parameter "
                         f"that is structural needs a model of its own that sets it, as "
                         f"Examples.NoseGearShimmyLimitCycle does)")
    try:
        return m.with_params(recompile=True, **overrides)
    except Exception as exc:  # noqa: BLE001 -- rumoca's own message names the value
        raise BuildError(f"{model}: rumoca could not recompile with "
                         f"{', '.join(f'{n} = {v!r}' for n, v in overrides.items())}: {exc}") from exc


STRUCTURAL_RESOURCE = "resources/landinggear-structural.json"


def structural_table(info, structural: dict, model: str, file, overrides) -> dict:
    """The FMU's record of its structural parameters (resources/landinggear-structural.json): per
    name its type, the value built in and why; and what the harness needs to rebuild a variant."""
    params = {}
    for v in info.variables:
        base = v.name.split("[")[0]
        if (v.name in structural or base in structural) and v.causality == "local" and v.variability == "constant":
            val = v.start
            if v.type == "Boolean" and val is not None:
                val = bool(val)
            elif v.type in ("Integer", "Enumeration") and val is not None:
                val = int(round(val))
            params[v.name] = {"type": v.type, "value": val,
                              "reason": structural.get(v.name, structural.get(base, ""))}
    return {"model": model, "file": str(Path(file).resolve()) if file else None,
            "overrides": dict(overrides or {}), "parameters": params}


def _generate_code(model: str, file: Path | str | None = None, overrides: dict | None = None):
    """The rumoca part of a build: compile ``model``, find its structural parameters (recompiles) and
    generate ``model.c``; (C source, ModelInfo with its structural table)."""
    from .. import library
    from . import algorithms, modelgen, sourcedeps

    try:
        prepared = algorithms.load(model, file=file)  # algorithm sections taken over (fmu.algorithms)
    except (library.LibraryError, UnsupportedConstruct) as exc:
        raise BuildError(str(exc)) from exc
    m = prepared.model
    try:
        if overrides:
            m = _with_overrides(m, model, overrides)
        ir = render_ir(m)
        ident = identifier_for(model)
        loops = structural_loop_parameters(m, ir)
        values = _param_values(m)
        deps = sourcedeps.dependency_files(model, Path(file) if file else None)
        loc = make_locator(ir, Path(file) if file else None,
                           None if deps is None else [f for f in deps if f.suffix == ".mo"
                                                      and Path(library.LIBRARY_DIR) in f.parents])
        enums = _enum_info(m, ir["dae"])
        src, info = modelgen.generate(ir, model, ident, values, locate=loc, enum_info=enums,
                                      structural=loops, algorithms=prepared.plans)
        # second pass: the parameters the generated code never reads are constants of the FMU
        structural = {n: "it sets the range of a loop built into the code" for n in loops}
        structural.update({n: r for n, r in folded_parameters(m, ir, src, values).items() if n not in structural})
        if set(structural) != set(loops):
            src, info = modelgen.generate(ir, model, ident, values, locate=loc, enum_info=enums,
                                          structural=set(structural), algorithms=prepared.plans)
    except UnsupportedConstruct as exc:
        raise BuildError(str(exc)) from exc
    finally:
        prepared.cleanup()
    info.structural = structural_table(info, structural, model, file, overrides)
    return src, info


def generated_code(model: str, file: Path | str | None = None, overrides: dict | None = None,
                   refresh: bool = False):
    """(model.c source, ModelInfo) of ``model``: from the code cache when its sources, rumoca and the
    generator are unchanged, else compiled (:mod:`.codecache`; ``refresh``: compile again). The same
    for the FMI 2.0 and 3.0 FMUs."""
    from . import codecache

    return codecache.cached(model, lambda: _generate_code(model, file, overrides), file=file,
                            overrides=overrides, refresh=refresh)


def generate_sources(model: str, out_dir: Path, file: Path | str | None = None, fmi: int = 2,
                     overrides: dict | None = None, refresh: bool = False):
    """Write the C sources of the FMI ``fmi`` FMU of ``model`` to ``out_dir`` (the generated code of
    :func:`generated_code`, compiled with rumoca or from the cache) and return (None, None, info): the
    rumoca model and IR are not kept (``overrides``: parameter values compiled in, a variant FMU)."""
    src, info = generated_code(model, file=file, overrides=overrides, refresh=refresh)
    out_dir.mkdir(parents=True, exist_ok=True)
    (out_dir / "model.c").write_text(src)
    for f in (RUNTIME_FILES3 if fmi == 3 else RUNTIME_FILES):
        (out_dir / f).write_bytes(runtime_bytes(f))
    if fmi != 3:
        hd = fmi_header_dir()
        for f in FMI_HEADERS:
            shutil.copy2(hd / f, out_dir / f)
    return None, None, info


def build_note(ident: str, fmi: int = 2) -> str:
    """sources/buildDescription.txt: how to rebuild the binary, with its CVODE dependency."""
    return ("Rebuild on another platform.\n\n"
            "The Co-Simulation solver is SUNDIALS CVODE (>= 6, BSD-3-Clause, https://github.com/LLNL/sundials),\n"
            "linked statically: give its headers and the static archive libsundials_cvode.a (which holds\n"
            "the serial vector, dense matrix, dense linear solver and Newton solver; Debian/Ubuntu:\n"
            "`apt-get download libsundials-dev && dpkg -x libsundials-dev_*.deb sun`, prefix sun/usr;\n"
            "that archive is compiled -O0, so the FMUs shipped here link one compiled -O2 from the same\n"
            "release's source, with the same results):\n"
            "  cc -O2 -shared -fPIC -std=c99 -DLG_USE_CVODE -I. -I<prefix>/include -o " + ident + ".so \\\n"
            "     " + " ".join(c_sources(fmi)) + " <prefix>/lib/<arch>/libsundials_cvode.a -Wl,--exclude-libs,ALL -lm\n\n"
            "Without CVODE (no -DLG_USE_CVODE, plain C99 and libm only) the CS solver is the embedded\n"
            "Rosenbrock method (ROS34PW2 / RODAS4, slower on the larger models):\n"
            "  cc -O2 -shared -fPIC -std=c99 -I. -o " + ident + ".so " + " ".join(c_sources(fmi)) + " -lm\n")


def compile_so(src_dir: Path, so_path: Path, opt: str = "-O2", fmi: int = 2) -> None:
    cc = os.environ.get("CC", "gcc")
    if shutil.which(cc) is None:
        raise BuildError(f"C compiler '{cc}' not found (apt-get install gcc)")
    try:
        sun = sundials.locate()
    except sundials.SundialsError as exc:
        raise BuildError(str(exc)) from exc
    so_path.parent.mkdir(parents=True, exist_ok=True)
    cmd = [cc, opt, "-shared", "-fPIC", "-std=c99", "-fvisibility=default",
           "-I", str(src_dir), *sun.cflags(), "-o", str(so_path),
           *(str(src_dir / f) for f in c_sources(fmi)), *sun.libs(), "-lm"]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        raise BuildError(f"gcc failed for {so_path.name}:\n{r.stderr[-4000:]}")


def build_rumoca_fmu(model: str, fmu_path: Path, file: Path | str | None = None, opt: str = "-O2",
                     description: str | None = None, fmi: int = 2, overrides: dict | None = None,
                     refresh: bool = False) -> BuildResult:
    """Build ``fmu_path`` (an FMI 2.0 or 3.0 ME+CS FMU of ``model``) with rumoca + gcc; ``overrides``:
    structural parameter values compiled in (see generate_sources); ``refresh``: compile with rumoca
    even when the code cache has the model."""
    if fmi not in FMI_VERSIONS:
        raise BuildError(f"{model}: FMI version {fmi!r} is not supported (2 or 3)")
    from . import xml

    fmu_path = Path(fmu_path)
    with tempfile.TemporaryDirectory(prefix="lgfmu_") as tmp:
        tmp = Path(tmp)
        src = tmp / "sources"
        _, _, info = generate_sources(model, src, file=file, fmi=fmi, overrides=overrides, refresh=refresh)
        ident = info.identifier
        platform = "x86_64-linux" if fmi == 3 else "linux64"
        compile_so(src, tmp / "binaries" / platform / f"{ident}.so", opt, fmi=fmi)
        guid = "{" + str(uuid.uuid5(uuid.NAMESPACE_URL, "landinggear:" + model + (":fmi3" if fmi == 3 else "") + ":" +
                                    hashlib.sha256((src / "model.c").read_bytes()).hexdigest())) + "}"
        from .. import library as _lib
        exp = _lib.experiment(model) if file is None else {}
        if fmi == 3:
            (tmp / "modelDescription.xml").write_text(xml.model_description3(info, guid, exp, description))
            (src / "buildDescription.xml").write_text(xml.build_description3(ident, c_sources(3)))
        else:
            (tmp / "modelDescription.xml").write_text(xml.model_description(info, guid, exp, description))
        (src / "buildDescription.txt").write_text(build_note(ident, fmi))
        res_file = tmp / STRUCTURAL_RESOURCE
        res_file.parent.mkdir(parents=True, exist_ok=True)
        res_file.write_text(json.dumps(info.structural, indent=1, sort_keys=True) + "\n")
        fmu_path.parent.mkdir(parents=True, exist_ok=True)
        part = fmu_path.with_suffix(".fmu.part")
        with zipfile.ZipFile(part, "w", zipfile.ZIP_DEFLATED) as z:
            for p in sorted(tmp.rglob("*")):
                if p.is_file():
                    z.write(p, p.relative_to(tmp).as_posix())
        part.replace(fmu_path)
    return BuildResult(model, fmu_path, info.nx, info.nz, len(info.variables), guid)
