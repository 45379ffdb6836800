"""Where the Modelica library lives, what classes it has, and how to compile them with rumoca."""

from __future__ import annotations

import functools
import hashlib
import os
import re
from pathlib import Path

REPO_ROOT = Path(__file__).resolve().parents[2]
MODELICA_ROOT = Path(os.environ.get("LANDINGGEAR_MODELICA", REPO_ROOT / "modelica"))
LIBRARY_DIR = MODELICA_ROOT / "LandingGear"
LIBRARY_FILE = LIBRARY_DIR / "package.mo"
FMU_DIR = Path(os.environ.get("LANDINGGEAR_FMUS", REPO_ROOT / "fmus"))


class LibraryError(RuntimeError):
    """A model could not be found or compiled; the message says which and why."""


def library_stamp(root: Path = LIBRARY_DIR) -> str:
    """A hash of every .mo and package.order file of the library (changes when any source changes)."""
    h = hashlib.sha256()
    for path in sorted(list(root.rglob("*.mo")) + list(root.rglob("package.order"))):
        h.update(str(path.relative_to(root)).encode())
        h.update(path.read_bytes())
    return h.hexdigest()


def classes() -> list:
    """Every class of the library (mosource.ClassDef: name, restriction, partial, file, line, ...)."""
    return list(parsed_classes().values())


def models(prefix: str = "LandingGear", include_partial: bool = False) -> list[str]:
    """Full names of the models and blocks under ``prefix``."""
    return [c.name for c in classes()
            if c.restriction in ("model", "block", "class")
            and (include_partial or not c.partial)
            and (c.name == prefix or c.name.startswith(prefix + "."))]


def example_models() -> list[str]:
    """The models of LandingGear.Examples (what `landinggear build` builds by default)."""
    return models("LandingGear.Examples")


@functools.lru_cache(maxsize=1)
def session():
    """One rumoca session with the library on its path (cached)."""
    import rumoca

    return rumoca.Session([str(MODELICA_ROOT)])


def load(model: str, file: Path | str | None = None):
    """Compile ``model`` with rumoca. ``file`` is a user's own .mo file (library still on the path)."""
    import rumoca

    known = {c.name for c in classes()}
    if file is None and model not in known:
        import difflib

        close = difflib.get_close_matches(model, sorted(known), n=5, cutoff=0.5)
        hint = f" Did you mean: {', '.join(close)}?" if close else ""
        raise LibraryError(f"unknown model '{model}'.{hint}")
    if file is None:
        file = LIBRARY_FILE
    else:
        file = Path(file).resolve()
        sess = rumoca.Session([str(MODELICA_ROOT), str(file.parent)])
        try:
            return sess.load(str(file), model=model)
        except rumoca.RumocaError as exc:
            raise LibraryError(f"{model}: {format_rumoca_error(exc)}") from exc
    try:
        return session().load(str(file), model=model)
    except rumoca.RumocaError as exc:
        raise LibraryError(f"{model}: {format_rumoca_error(exc)}") from exc


def format_rumoca_error(exc) -> str:
    """The compiler's message with the source locations it gave."""
    parts = [str(exc).strip()]
    for d in getattr(exc, "diagnostics", []) or []:
        loc = f"{d.file}:{d.line}:{d.column}" if d.file else ""
        msg = f"{loc} {d.level}: {d.message}".strip()
        if msg not in parts[0]:
            parts.append(msg)
    return "\n".join(parts)


def experiment(model: str) -> dict[str, float]:
    """The experiment annotation of ``model`` (StopTime, Interval, Tolerance, StartTime), if any."""
    cls = parsed_classes().get(model)
    m = None
    for m in re.finditer(r"experiment\s*\((?P<args>[^)]*)\)", cls.annotation if cls else ""):
        pass
    if m is None:
        return {}
    return {key: float(val) for key, val in re.findall(r"(\w+)\s*=\s*([-+0-9.eE]+)", m.group("args"))}


_PARSED: dict[str, dict] = {}


def parsed_classes() -> dict:
    """The library's classes as read by :mod:`landinggear.mosource` (cached per source stamp)."""
    from . import mosource

    stamp = library_stamp()
    if stamp not in _PARSED:
        _PARSED.clear()
        _PARSED[stamp] = _parse_cached(stamp)
    return _PARSED[stamp]


PARSE_CACHE = REPO_ROOT / "build" / "cache"


def _parse_cached(stamp: str) -> dict:
    """mosource.parse_library, kept on disk per library stamp and parser source (parsing the whole
    library takes seconds; every sweep and run of a library model reads its declarations)."""
    import pickle

    from . import mosource

    parser = hashlib.sha256(Path(mosource.__file__).read_bytes()).hexdigest()[:16]
    path = PARSE_CACHE / f"classes-{stamp[:24]}-{parser}.pickle"
    try:
        with open(path, "rb") as fh:
            return pickle.load(fh)
    except (OSError, pickle.PickleError, EOFError, AttributeError, ImportError):
        pass
    classes = mosource.parse_library(LIBRARY_DIR)
    try:
        PARSE_CACHE.mkdir(parents=True, exist_ok=True)
        for old in PARSE_CACHE.glob("classes-*.pickle"):
            old.unlink(missing_ok=True)
        tmp = path.with_suffix(f".{os.getpid()}.tmp")
        with open(tmp, "wb") as fh:
            pickle.dump(classes, fh, protocol=pickle.HIGHEST_PROTOCOL)
        tmp.replace(path)
    except OSError:  # a read-only checkout: parse every time
        pass
    return classes


BUILTIN_TYPES = ("Real", "Integer", "Boolean", "String")


def _resolve_type(classes, type_name: str, scope: str):
    """A builtin name, or the mosource.ClassDef of ``type_name`` following short-class aliases."""
    from . import mosource

    if type_name in BUILTIN_TYPES:
        return type_name
    t = mosource.resolve(classes, type_name, scope)
    seen = 0
    while t is not None and t.short and t.short_base != "enumeration" and seen < 10:
        if t.short_base in BUILTIN_TYPES:
            return t.short_base
        t = mosource.resolve(classes, t.short_base, t.scope)
        seen += 1
    return t


def declarations(model: str) -> dict[str, tuple[list[str], object]]:
    """Top-level components of ``model``, own and inherited: name -> (prefixes, type), where type is
    'Real'/'Integer'/'Boolean'/'String', a mosource.ClassDef (e.g. an enumeration), or None."""
    from . import mosource

    classes = parsed_classes()
    cls = classes.get(model)
    if cls is None:
        return {}
    out: dict[str, tuple[list[str], object]] = {}
    for c in reversed([cls, *mosource.ancestors(classes, cls)]):  # own declarations win
        for comp in c.components:
            if not comp.protected:
                out[comp.name] = (comp.prefixes, _resolve_type(classes, comp.type_name, c.name))
    return out


def declared_type(model: str, component: str):
    """The type ``component`` of ``model`` is declared with (see :func:`declarations`); None if unknown.
    A dotted name (``pade.n``, ``wheel[1].mu``) is followed through the component types."""
    scope = model
    t = None
    for part in re.sub(r"\[[^\]]*\]", "", component).split("."):
        if scope is None:
            return None
        t = declarations(scope).get(part, ([], None))[1]
        scope = getattr(t, "name", None)
    return t
