"""Cache of the generated model code (rumoca compile, structural detection, ``model.c``).

The rumoca part of an FMU build (compile the model, render the IR, probe the structural parameters
with recompiles, generate ``model.c`` and the variable table) depends on the model's Modelica
sources, the rumoca version and the generator, not on the FMI version nor on the C runtime. It is
done once per model and kept under ``build/codegen/`` keyed by a hash of exactly those inputs, so

- the FMI 2.0 and 3.0 FMUs of a model share one compile (the second build reads the first's entry);
- a build after a change of the C runtime, the XML writer or the FMI layer does no rumoca work;
- a change of a ``.mo`` file the model can depend on (its dependency set, :mod:`.sourcedeps`: the
  files of the classes it names, transitively, their enclosing packages, and the algorithm sections
  the build numbers library-wide; every source of the library and of the user's directory when the
  set cannot be determined), of the rumoca version, of the generator (``fmu/*.py``, ``mosource.py``), the target
  templates or the runtime headers the generator reads gives another key: the model is compiled
  again. Editing a component compiles again only the models whose set holds its file.

``LANDINGGEAR_CODEGEN_CACHE=off`` disables the cache (every build compiles); the directory is
``$LANDINGGEAR_CODEGEN_CACHE`` when that names one.
"""

from __future__ import annotations

import contextlib
import fcntl
import hashlib
import json
import os
import pickle
from pathlib import Path

ENV = "LANDINGGEAR_CODEGEN_CACHE"
KEEP_PER_MODEL = 6  # entries kept per model (other values of the sources, variants); the oldest go

_MEMO: dict = {}  # key -> (src, info) in this process
STATS = {"hits": 0, "misses": 0}


def cache_dir() -> Path | None:
    """The cache directory, or None when the cache is off."""
    from .. import library

    v = os.environ.get(ENV, "").strip()
    if v.lower() in ("off", "0", "no", "false"):
        return None
    return Path(v) if v else library.REPO_ROOT / "build" / "codegen"


def generator_hash() -> str:
    """The generator: fmu/*.py, mosource.py, the target templates and the runtime headers modelgen reads
    (not the C runtime sources, which only the gcc step uses)."""
    from . import RUNTIME_DIR, TARGET_DIR

    h = hashlib.sha256()
    files = sorted(Path(__file__).resolve().parent.glob("*.py"))
    files.append(Path(__file__).resolve().parents[1] / "mosource.py")  # the Modelica reader of fmu.algorithms
    files += sorted(p for p in TARGET_DIR.rglob("*") if p.is_file() and "__pycache__" not in p.parts
                    and not (p.parent == RUNTIME_DIR and p.suffix == ".c"))
    for p in files:
        h.update(p.name.encode() + b"\0" + p.read_bytes() + b"\0")
    return h.hexdigest()


def user_sources(file: Path) -> bytes:
    """A user's file and what rumoca can load from its directory, which is on the library path of that
    build: the other top-level classes there (``X.mo`` and packages ``X/package.mo`` with their files)."""
    file = Path(file).resolve()
    d = file.parent
    paths = [p for p in d.glob("*.mo") if p != file]
    for pkg in d.iterdir():
        if pkg.is_dir() and (pkg / "package.mo").is_file():
            paths += [*pkg.rglob("*.mo"), *pkg.rglob("package.order")]
    out = [b"file:" + str(file).encode(), file.read_bytes()]
    for p in sorted(paths):
        out += [str(p.relative_to(d)).encode(), p.read_bytes()]
    return b"\0".join(out)


def sources_digest(model: str, file=None) -> bytes:
    """The Modelica sources the generated code of ``model`` depends on: the files of its dependency
    set (:func:`.sourcedeps.dependencies`, labels and contents), or, when that set cannot be
    determined, every source of the library and of the user's directory."""
    from .. import library
    from . import sourcedeps

    deps = sourcedeps.dependencies(model, Path(file) if file is not None else None)
    if deps is None:
        out = [b"all", library.library_stamp(library.LIBRARY_DIR).encode()]
        return b"\0".join(out + ([user_sources(file)] if file is not None else []))
    h = hashlib.sha256(b"deps")
    for label, data in deps:
        h.update(label.encode() + b"\0" + hashlib.sha256(data).digest())
    return h.hexdigest().encode()


def key(model: str, file=None, overrides: dict | None = None) -> str:
    """Hash of everything the generated code depends on."""
    import rumoca

    h = hashlib.sha256()
    h.update(f"model={model}\0rumoca={rumoca.version()}\0".encode())
    h.update(sources_digest(model, file))
    h.update(generator_hash().encode())
    h.update(json.dumps(sorted((overrides or {}).items()), default=repr).encode())
    return h.hexdigest()


@contextlib.contextmanager
def _lock(path: Path):
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "w") as fh:
        fcntl.flock(fh, fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(fh, fcntl.LOCK_UN)


def _prune(d: Path, stem: str, keep: Path) -> None:
    entries = sorted(d.glob(stem + "-*.pkl"), key=lambda p: p.stat().st_mtime, reverse=True)
    for p in entries[KEEP_PER_MODEL:]:
        if p != keep:
            with contextlib.suppress(OSError):
                p.unlink()


def cached(model: str, compute, file=None, overrides: dict | None = None, refresh: bool = False):
    """``compute()`` -> (model.c source, ModelInfo), or the stored result for the same key.
    ``refresh``: compute and store again (a forced build)."""
    d = cache_dir()
    if d is None:
        STATS["misses"] += 1
        return compute()
    k = key(model, file, overrides)
    if not refresh and k in _MEMO:
        STATS["hits"] += 1
        return _MEMO[k]
    from . import identifier_for

    stem = identifier_for(model)
    path = d / f"{stem}-{k[:24]}.pkl"
    with _lock(d / f".{stem}-{k[:24]}.lock"):  # a parallel build of the same model waits for this one
        if not refresh and path.exists():
            try:
                value = pickle.loads(path.read_bytes())
                STATS["hits"] += 1
                _MEMO[k] = value
                return value
            except Exception:  # noqa: BLE001 -- a damaged entry is computed again
                pass
        value = compute()
        STATS["misses"] += 1
        tmp = path.with_suffix(f".{os.getpid()}.tmp")
        tmp.write_bytes(pickle.dumps(value, protocol=pickle.HIGHEST_PROTOCOL))
        tmp.replace(path)
        _MEMO[k] = value
    _prune(d, stem, path)
    return value
