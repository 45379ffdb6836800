"""`landinggear build`: FMI 2.0 and 3.0 FMUs (Model Exchange + Co-Simulation) of library models.

Python API (used by the harness):

    from landinggear.build import build_fmu, ensure_fmu
    path = ensure_fmu("LandingGear.Examples.DropTest")      # build if missing or stale
    path = build_fmu("My.Model", file="my/Model.mo", force=True)

Compilers: ``rumoca`` (our own FMI target, always available), ``omc`` (OpenModelica's
buildModelFMU, when omc is on PATH), ``auto`` (omc when on PATH, otherwise rumoca).
Every build is registered in ``<out>/manifest.json``; an FMU whose model sources, build
options and target sources are unchanged is not rebuilt.  FMI versions (``fmi=2`` or ``3``,
``--fmi 2|3|both``): the FMI 2.0 FMU is ``<out>/<model>.fmu`` (manifest key: the model name), the
FMI 3.0 FMU ``<out>/<model>.fmi3.fmu`` (manifest key ``<model>@fmi3``); every manifest entry
records its ``fmi_version``.  Both are built from the same generated model.c and runtime.
"""

from __future__ import annotations

import argparse
import multiprocessing
import contextlib
import fcntl
import hashlib
import json
import os
import sys
import time
from concurrent.futures import ProcessPoolExecutor, as_completed
from pathlib import Path

from . import library
from .fmu import RUMOCA_RENDERS, BuildError, build_rumoca_fmu, target_hash
from .fmu import omc as _omc

MANIFEST = "manifest.json"


def _resolve_compiler(compiler: str, fmi: int = 2) -> str:
    if compiler == "auto":
        # FMI 3.0: our rumoca target (the omc path exports FMI 2.0 here)
        return "omc" if fmi == 2 and _omc.omc_path() else "rumoca"
    if compiler == "omc" and fmi == 3:
        raise BuildError("FMI 3.0 FMUs are built with --compiler rumoca (the omc path exports FMI 2.0)")
    if compiler not in ("rumoca", "omc"):
        raise BuildError(f"unknown compiler '{compiler}' (auto, rumoca or omc)")
    return compiler


def _compiler_version(compiler: str) -> str:
    if compiler == "omc":
        return _omc.omc_version()
    import rumoca

    return f"rumoca {rumoca.version()}"


DEFAULT_FMI = 2  # the FMI version `run`, `sweep`, `validate` and the Python API use unless told otherwise
# `landinggear build` without --fmi: both versions (issue 15: 2.0 until 3.0 passed its tests, then both;
# test_fmi3.py and `make fmi3`, every example, pass)
BUILD_DEFAULT = "both"
FMI_ENV = "LANDINGGEAR_FMI"  # set by `run/sweep/validate --fmi` (inherited by sweep workers)


def default_fmi() -> int:
    """The FMI version of the FMUs the harness builds and runs: $LANDINGGEAR_FMI (2 or 3), else DEFAULT_FMI."""
    v = os.environ.get(FMI_ENV, "").strip()
    return int(v) if v in ("2", "3") else DEFAULT_FMI


def use_fmi(option: str | int | None) -> int:
    """`run`, `sweep`, `validate --fmi 2|3`: the FMUs of this process and its workers."""
    versions = fmi_versions(option)
    if len(versions) != 1:
        raise BuildError("--fmi both is for `landinggear build`; run, sweep and validate take 2 or 3")
    os.environ[FMI_ENV] = str(versions[0])
    return versions[0]


def fmi_versions(option: str | int | None) -> list[int]:
    """--fmi 2|3|both -> [2], [3] or [2, 3]."""
    if option in (None, ""):
        return [DEFAULT_FMI]
    text = str(option).strip().lower()
    if text == "both":
        return [2, 3]
    if text in ("2", "2.0"):
        return [2]
    if text in ("3", "3.0"):
        return [3]
    raise BuildError(f"--fmi {option}: choose 2, 3 or both")


def manifest_key(model: str, fmi: int = 2) -> str:
    return model if fmi == 2 else f"{model}@fmi3"


def source_hash(model: str, file: Path | str | None, compiler: str, opt: str, fmi: int = 2) -> str:
    h = hashlib.sha256()
    h.update(library.library_stamp().encode())
    h.update(f"|{model}|{compiler}|{opt}|".encode())
    if fmi != 2:
        h.update(f"fmi{fmi}|".encode())
    if file is not None:  # the user's file and the other classes of its directory (on rumoca's path)
        from .fmu.codecache import user_sources

        h.update(user_sources(file))
    if compiler == "rumoca":
        h.update(target_hash().encode())
        from .fmu.sundials import SundialsError, archive_digest

        try:  # the CVODE archive the binary links: a rebuilt archive rebuilds the FMUs
            h.update(archive_digest().encode())
        except SundialsError:
            pass  # compile_so reports it
    return h.hexdigest()


@contextlib.contextmanager
def _locked(out_dir: Path):
    out_dir.mkdir(parents=True, exist_ok=True)
    with open(out_dir / ".manifest.lock", "w") as fh:
        fcntl.flock(fh, fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(fh, fcntl.LOCK_UN)


def read_manifest(out_dir: Path | str = library.FMU_DIR) -> dict:
    p = Path(out_dir) / MANIFEST
    if not p.exists():
        return {"fmus": {}}
    try:
        data = json.loads(p.read_text())
    except json.JSONDecodeError:
        return {"fmus": {}}
    data.setdefault("fmus", {})
    return data


def _update_manifest(out_dir: Path, model: str, entry: dict | None) -> None:
    with _locked(out_dir):
        data = read_manifest(out_dir)
        if entry is None:
            data["fmus"].pop(model, None)
        else:
            data["fmus"][model] = entry
        tmp = out_dir / (MANIFEST + f".{os.getpid()}.tmp")
        tmp.write_text(json.dumps(data, indent=2, sort_keys=True) + "\n")
        tmp.replace(out_dir / MANIFEST)


def fmu_path_for(model: str, out_dir: Path | str = library.FMU_DIR, fmi: int = 2) -> Path:
    return Path(out_dir) / (f"{model}.fmu" if fmi == 2 else f"{model}.fmi3.fmu")


def is_current(model: str, out_dir: Path | str = library.FMU_DIR, file=None, compiler: str = "auto",
               opt: str = "-O2", fmi: int = 2) -> bool:
    out_dir = Path(out_dir)
    comp = _resolve_compiler(compiler, fmi)
    entry = read_manifest(out_dir)["fmus"].get(manifest_key(model, fmi))
    path = fmu_path_for(model, out_dir, fmi)
    return bool(entry and path.exists() and entry.get("source_hash") == source_hash(model, file, comp, opt, fmi))


def build_fmu(model: str, out_dir: Path | str = library.FMU_DIR, file: Path | str | None = None,
              force: bool = False, compiler: str = "auto", opt: str = "-O2", fmi: int = 2,
              refresh_code: bool | None = None) -> Path:
    """Build the FMI ``fmi`` FMU of ``model`` into ``out_dir`` (skipped when up to date).

    The rumoca part (compile, structural parameters, model.c) comes from the code cache when the
    sources, rumoca and the generator are unchanged (:mod:`landinggear.fmu.codecache`), so the 2.0
    and 3.0 FMUs of a model share it; ``refresh_code`` (default: ``force``) compiles it again."""
    out_dir = Path(out_dir)
    comp = _resolve_compiler(compiler, fmi)
    path = fmu_path_for(model, out_dir, fmi)
    shash = source_hash(model, file, comp, opt, fmi)
    entry = read_manifest(out_dir)["fmus"].get(manifest_key(model, fmi))
    if not force and entry and path.exists() and entry.get("source_hash") == shash:
        return path
    t0 = time.perf_counter()
    renders0 = RUMOCA_RENDERS[0]
    messages = ""
    if comp == "rumoca":
        res = build_rumoca_fmu(model, path, file=file, opt=opt, fmi=fmi,
                               refresh=force if refresh_code is None else refresh_code)
        counts = {"states": res.n_states, "event_indicators": res.n_event_indicators,
                  "variables": res.n_variables}
    else:
        try:
            _, messages = _omc.build_omc_fmu(model, path, library.LIBRARY_FILE,
                                             Path(file).resolve() if file else None)
        except _omc.OmcError as exc:
            raise BuildError(str(exc)) from exc
        counts = _counts_from_fmu(path)
    entry = {
        "model": model,
        "fmi_version": f"{fmi}.0",
        "compiler": comp,
        "compiler_version": _compiler_version(comp),
        "source_hash": shash,
        "library_stamp": library.library_stamp(),
        "options": {"opt": opt, "file": str(file) if file else None},
        "fmu": str(path),
        "build_seconds": round(time.perf_counter() - t0, 3),
        "rumoca_compiles": RUMOCA_RENDERS[0] - renders0,  # 0: model.c from the code cache
        "built_at": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
        **counts,
    }
    if messages:
        entry["messages"] = messages
    _update_manifest(out_dir, manifest_key(model, fmi), entry)
    return path


VARIANT_DIR = library.REPO_ROOT / "build" / "variants"


def variant_fmu(model: str, overrides: dict, file: Path | str | None = None, opt: str = "-O2",
                out_dir: Path | str | None = None) -> Path:
    """The FMU of ``model`` with structural parameter values compiled in (``overrides``: name ->
    bool/int/float), built once and cached under ``build/variants/<model>/`` by the hash of the
    model's sources, the target and the values (a lock keeps parallel sweeps from building the
    same variant twice)."""
    key = hashlib.sha256((source_hash(model, file, "rumoca", opt) + json.dumps(
        {k: overrides[k] for k in sorted(overrides)}, sort_keys=True)).encode()).hexdigest()[:20]
    d = Path(out_dir) if out_dir else VARIANT_DIR / model
    path = d / f"{key}.fmu"
    with _locked(d):
        if not path.exists():
            build_rumoca_fmu(model, path, file=file, opt=opt, overrides=dict(overrides))
    return path


def ensure_fmu(model: str, out_dir: Path | str = library.FMU_DIR, file: Path | str | None = None,
               compiler: str = "rumoca", opt: str = "-O2", fmi: int | None = None) -> Path:
    """The FMI ``fmi`` FMU of ``model`` (default: default_fmi()), built first if missing or stale."""
    return build_fmu(model, out_dir=out_dir, file=file, force=False, compiler=compiler, opt=opt,
                     fmi=fmi or default_fmi())


def _counts_from_fmu(path: Path) -> dict:
    try:
        from fmpy import read_model_description

        md = read_model_description(str(path))
        return {"states": len(md.derivatives), "event_indicators": md.numberOfEventIndicators,
                "variables": len(md.modelVariables)}
    except Exception:  # noqa: BLE001 -- counts are informative only
        return {"states": None, "event_indicators": None, "variables": None}


def _build_one(args):
    """The FMUs of one model, one per FMI version in turn (the first compiles, the others read the
    code cache): a list of (model, path, error, seconds, was up to date)."""
    model, out_dir, file, force, compilers, opt, versions = args
    out = []
    for i, fmi in enumerate(versions):
        t0 = time.perf_counter()
        compiler = compilers[fmi]
        try:
            was = is_current(model, out_dir, file, compiler, opt, fmi) and not force
            path = build_fmu(model, out_dir, file, force, compiler, opt, fmi, refresh_code=force and i == 0)
            out.append((model, str(path), None, time.perf_counter() - t0, was))
        except (BuildError, library.LibraryError) as exc:
            out.append((model, None, str(exc), time.perf_counter() - t0, False))
        except Exception as exc:  # noqa: BLE001 -- report, keep building the others
            out.append((model, None, f"{type(exc).__name__}: {exc}", time.perf_counter() - t0, False))
    return out


def register(sub) -> None:
    p = sub.add_parser(
        "build",
        help="build FMI 2.0 / 3.0 FMUs (Model Exchange + Co-Simulation) of library models",
        description="Build FMI 2.0 FMUs (ME + CS) of models into OUT/<model>.fmu (FMI 3.0: "
                    "OUT/<model>.fmi3.fmu) and register them in OUT/manifest.json. Without MODEL: every "
                    "model of LandingGear.Examples. Up-to-date FMUs are skipped.\n\nExamples:\n  "
                    "landinggear build\n  landinggear build --fmi both\n  landinggear build "
                    "LandingGear.Examples.DropTest --compiler rumoca\n  landinggear build My.Gear "
                    "--file my/Gear.mo --out myfmus",
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("models", nargs="*", metavar="MODEL", help="full model names (default: all examples)")
    p.add_argument("--compiler", choices=["auto", "rumoca", "omc"], default="auto",
                   help="auto: omc when on PATH, else rumoca (default)")
    p.add_argument("--out", default=str(library.FMU_DIR), help="output directory (default: fmus/)")
    p.add_argument("--jobs", "-j", type=int, default=1, help="parallel builds")
    p.add_argument("--file", default=None, help="a .mo file of your own that defines MODEL")
    p.add_argument("--force", action="store_true", help="rebuild even when up to date")
    p.add_argument("--opt", default="-O2", help="C optimisation flag (default -O2)")
    add_fmi_option(p)
    p.set_defaults(func=_main)


def add_fmi_option(p, what: str = "build") -> None:
    if what == "build":
        p.add_argument("--fmi", default=BUILD_DEFAULT, choices=["2", "3", "both"],
                       help="FMI version: 2, 3, or both (default: each model as a 2.0 and a 3.0 FMU)")
    else:
        p.add_argument("--fmi", default=None, choices=["2", "3"],
                       help=f"FMI version of the FMUs to {what} (built if missing): 2 (default) or 3")


def _main(args) -> int:
    models = args.models or library.example_models()
    if not models:
        print("no models to build (LandingGear.Examples is empty)", file=sys.stderr)
        return 1
    if args.file and not args.models:
        print("--file needs the MODEL name(s) it defines", file=sys.stderr)
        return 2
    out_dir = Path(args.out)
    try:
        versions = fmi_versions(getattr(args, "fmi", None))
        comps = {v: _resolve_compiler(args.compiler, v) for v in versions}
    except BuildError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    # one job per model: its FMI versions share one rumoca compile (fmu.codecache); the models that took
    # longest last time first, so that the parallel workers finish together
    last = read_manifest(out_dir)["fmus"]
    models = sorted(models, key=lambda m: -sum(last.get(manifest_key(m, v), {}).get("build_seconds", 0.0)
                                               for v in versions))
    jobs = [(m, out_dir, args.file, args.force, comps, args.opt, versions) for m in models]
    failures = 0
    if args.jobs > 1 and len(jobs) > 1:
        # spawn, not fork: a forked child inherits rumoca's locks from a threaded parent and can hang
        with ProcessPoolExecutor(max_workers=args.jobs, mp_context=multiprocessing.get_context("spawn")) as ex:
            futs = [ex.submit(_build_one, j) for j in jobs]
            results = [r for f in as_completed(futs) for r in f.result()]
    else:
        results = [r for j in jobs for r in _build_one(j)]
    for model, path, err, secs, was in sorted(results, key=lambda r: (r[0], str(r[1]))):
        if err:
            failures += 1
            print(f"FAILED {model}: {err}", file=sys.stderr)
        else:
            v = 3 if str(path).endswith(".fmi3.fmu") else 2
            print(f"{'up to date' if was else 'built':>10}  {model} -> {path} ({secs:.1f} s, {comps[v]}, FMI {v}.0)")
    print(f"{len(results) - failures} FMU(s) ok, {failures} failed; manifest: {out_dir / MANIFEST}")
    return 1 if failures else 0
