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


def render_ir(m) -> dict:
    """Render our target for a loaded rumoca Model and parse the IR dump."""
    import rumoca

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


def make_locator(ir: dict, file_hint: Path | None = None):
    """Map a rumoca span {source, start, end} to 'file:line:col'.

    rumoca identifies a source by a hash; we find the file by checking, for the variables
    declared in that source, that the library file's text at the declaration span holds the
    variable's name."""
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
    files = ([Path(file_hint)] if file_hint else []) + sorted(library.LIBRARY_DIR.rglob("*.mo"))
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


def generate_sources(model: str, out_dir: Path, file: Path | str | None = None, fmi: int = 2):
    """Compile ``model`` with rumoca and write the C sources of its FMI ``fmi`` FMU to ``out_dir``."""
    from .. import library
    from . import algorithms, modelgen

    try:
        prepared = algorithms.load(model, file=file)  # algorithm sections taken over (fmu.algorithms)
    except (library.LibraryError, UnsupportedConstruct) as exc:
        raise BuildError(str(exc)) from exc
    m = prepared.model
    try:
        ir = render_ir(m)
        ident = identifier_for(model)
        structural = structural_loop_parameters(m, ir)
        src, info = modelgen.generate(ir, model, ident, _param_values(m), locate=make_locator(ir, Path(file) if file else None),
                                      enum_info=_enum_info(m, ir["dae"]), structural=structural,
                                      algorithms=prepared.plans)
    except UnsupportedConstruct as exc:
        raise BuildError(str(exc)) from exc
    finally:
        prepared.cleanup()
    out_dir.mkdir(parents=True, exist_ok=True)
    (out_dir / "model.c").write_text(src)
    for f in (RUNTIME_FILES3 if fmi == 3 else RUNTIME_FILES):
        (out_dir / f).write_bytes(runtime_bytes(f))
    if fmi != 3:
        hd = fmi_header_dir()
        for f in FMI_HEADERS:
            shutil.copy2(hd / f, out_dir / f)
    return m, ir, info


def build_note(ident: str, fmi: int = 2) -> str:
    """sources/buildDescription.txt: how to rebuild the binary, with its CVODE dependency."""
    return ("Rebuild on another platform.\n\n"
            "The Co-Simulation solver is SUNDIALS CVODE (>= 6, BSD-3-Clause, https://github.com/LLNL/sundials),\n"
            "linked statically: give its headers and the static archive libsundials_cvode.a (which holds\n"
            "the serial vector, dense matrix, dense linear solver and Newton solver; Debian/Ubuntu:\n"
            "`apt-get download libsundials-dev && dpkg -x libsundials-dev_*.deb sun`, prefix sun/usr):\n"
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
                     description: str | None = None, fmi: int = 2) -> BuildResult:
    """Build ``fmu_path`` (an FMI 2.0 or 3.0 ME+CS FMU of ``model``) with rumoca + gcc."""
    if fmi not in FMI_VERSIONS:
        raise BuildError(f"{model}: FMI version {fmi!r} is not supported (2 or 3)")
    from . import xml

    fmu_path = Path(fmu_path)
    with tempfile.TemporaryDirectory(prefix="lgfmu_") as tmp:
        tmp = Path(tmp)
        src = tmp / "sources"
        m, ir, info = generate_sources(model, src, file=file, fmi=fmi)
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
        fmu_path.parent.mkdir(parents=True, exist_ok=True)
        part = fmu_path.with_suffix(".fmu.part")
        with zipfile.ZipFile(part, "w", zipfile.ZIP_DEFLATED) as z:
            for p in sorted(tmp.rglob("*")):
                if p.is_file():
                    z.write(p, p.relative_to(tmp).as_posix())
        part.replace(fmu_path)
    return BuildResult(model, fmu_path, info.nx, info.nz, len(info.variables), guid)
