"""The Modelica files the generated code of one model can depend on: the code cache's key
(:mod:`.codecache`) hashes these instead of the whole library, so that editing one component
compiles again only the models that can use it.

The set errs on the side of too many files. Starting from the file that declares the model (a
user's file: that file) it takes, transitively:

- for every name of a file of the set (a dotted name ``A.B.C`` outside strings and comments: a
  component type, an extends, a function call, a modifier, an enumeration literal), every class it
  can denote under Modelica's lookup (MLS sect. 5.3): for ``A``, a class ``A`` declared in the file's
  class or an enclosing package of it, a top-level ``A``, the classes of the file's import
  clauses, and any class ``A`` nested in a class that something extends, constrains or defines a
  short class of (an inherited member);
  for ``B``, a class ``B`` declared in a candidate for ``A`` or nested in an extended class; and so
  on. A name whose first part is no class (a component) has its other parts looked up anywhere;
- the ``package.mo`` and ``package.order`` of every package that encloses a file of the set;
- when a file of the set has an algorithm section of a model or block: every library file that has
  one, and their own dependencies (the build numbers the generated functions of those sections
  across the whole library, :mod:`.algorithms`, so the names in ``model.c`` depend on all of them).

A class that appears, disappears or moves where a name of the set could find it changes the set,
and so the key. A class the token scan sees but :mod:`landinggear.mosource` does not place is a
candidate for every name of its short name. When the set cannot be determined (the model's file is
not found, a file cannot be read), :func:`dependencies` returns None and the key falls back to
every source.
"""

from __future__ import annotations

import contextlib
import hashlib
import os
import pickle
from dataclasses import dataclass
from pathlib import Path

_NAMED_AFTER = {"model", "block", "connector", "record", "function", "package", "type", "class", "operator", "end"}
# the reserved words of Modelica (MLS 3.6, sect. 2.3.3): never a class name
_KEYWORDS = set("""algorithm and annotation block break class connect connector constant constrainedby der
discrete each else elseif elsewhen encapsulated end enumeration equation expandable extends external false
final flow for function if import impure in initial inner input loop model not operator or outer output
package parameter partial protected public pure record redeclare replaceable return stream then true type
when while within""".split())


@dataclass(frozen=True)
class FileInfo:
    within: str  # the package of the within clause ("" without one)
    classes: frozenset  # full names of the classes the file declares (mosource)
    loose: frozenset  # short names the token scan sees declared that mosource does not place
    refs: frozenset  # the dotted names of the file, as tuples of their parts
    imports: tuple  # (alias or "", full name, unqualified: ``.*`` or ``.{...}``) per import clause
    bases: frozenset  # short names of the classes the file extends (or defines a short class of)
    sections: bool  # has an algorithm section of a model/block (numbered library-wide by the build)


@dataclass(frozen=True)
class Source:
    """One Modelica source file or package.order: ``label`` names it in the key (stable across
    checkouts), ``packages`` are the package directories that enclose it."""

    path: Path
    label: str
    packages: tuple  # directories, outermost first


_INFO: dict = {}  # (path, scope, sha256 of the content) -> FileInfo
_SCANNED = [0]  # files scanned by this process (not found in the memo)


def _memo_file() -> Path | None:
    """Where the scans are kept between processes: next to the code cache (None: cache off), one
    file per version of the scanners (this module, mosource, fmu.algorithms)."""
    from .. import mosource
    from . import algorithms
    from .codecache import cache_dir

    d = cache_dir()
    if d is None:
        return None
    h = hashlib.sha256()
    for m in (mosource, algorithms):
        h.update(Path(m.__file__).read_bytes())
    h.update(Path(__file__).read_bytes())
    return d / f"sourcedeps-{h.hexdigest()[:16]}.pkl"


def _load_memo() -> None:
    f = _memo_file()
    if _INFO or f is None or not f.exists():
        return
    try:
        stored = pickle.loads(f.read_bytes())
    except Exception:  # noqa: BLE001 -- a damaged memo is scanned again
        return
    if isinstance(stored, dict):
        _INFO.update({k: v for k, v in stored.items() if isinstance(v, FileInfo)})


def _store_memo(keys: list) -> None:
    """Keep the scans of ``keys`` (the files of the last call) for the next process. Entries are
    keyed by the file's content, so whichever process writes last, every entry stays true."""
    f = _memo_file()
    if f is None:
        return
    with contextlib.suppress(OSError):
        f.parent.mkdir(parents=True, exist_ok=True)
        tmp = f.with_suffix(f".{os.getpid()}.tmp")
        tmp.write_bytes(pickle.dumps({k: _INFO[k] for k in keys}, protocol=pickle.HIGHEST_PROTOCOL))
        tmp.replace(f)
        for old in f.parent.glob("sourcedeps-*.pkl"):  # the scans of other scanner versions
            if old != f:
                old.unlink()


def _key(path: Path, data: bytes, scope: str) -> tuple:
    return str(path), scope, hashlib.sha256(data).hexdigest()


def file_info(path: Path, data: bytes, scope: str) -> FileInfo:
    """What a file declares and names (``scope``: the package the file is within)."""
    k = _key(path, data, scope)
    if k not in _INFO:
        _INFO[k] = _scan(path, data.decode("utf-8"), scope)
        _SCANNED[0] += 1
    return _INFO[k]


def _scan(path: Path, text: str, scope: str) -> FileInfo:
    from .. import mosource
    from . import algorithms

    toks = mosource.tokenize(text)
    within, _ = mosource.within_clause(toks)
    scope = within or scope
    classes = {c.name for c in mosource.parse_file(path, scope, text)}
    placed = {n.rsplit(".", 1)[-1] for n in classes}
    declared, refs, bases, imports = set(), set(), set(), []
    i, n = 0, len(toks)
    while i < n:
        t = toks[i]
        if t.text == "import":
            j = i + 1
            while j < n and toks[j].text != ";":
                j += 1
            imports.append(_import_clause([x.text for x in toks[i + 1:j] if x.kind != "string"]))
        if t.kind not in ("ident", "qident") or t.text in _KEYWORDS or (i and toks[i - 1].text == "."):
            i += 1
            continue
        prev = toks[i - 1].text if i else ""
        if prev in _NAMED_AFTER or (prev == "extends" and i > 1 and toks[i - 2].text in _NAMED_AFTER):
            declared.add(t.text)  # model X, type X = ..., end X, model extends X
        parts, j = [t.text], i + 1
        while j + 1 < n and toks[j].text == "." and toks[j + 1].kind in ("ident", "qident"):
            parts.append(toks[j + 1].text)
            j += 2
        refs.add(tuple(parts))
        if prev in ("extends", "constrainedby") or (prev == "=" and i > 2 and toks[i - 3].text in _NAMED_AFTER):
            bases.add(parts[-1])  # extends B, constrainedby B, model X = B (X has B's members)
        i = j
    try:
        sections = "algorithm" in text and bool(algorithms.scan_file(path, scope, text))
    except Exception:  # noqa: BLE001 -- a file the scanner cannot read counts as having one
        sections = True
    return FileInfo(within, frozenset(classes), frozenset(declared - placed), frozenset(refs), tuple(imports),
                    frozenset(bases), sections)


def _import_clause(words: list) -> tuple:
    """(alias, full name, unqualified) of the words of ``import ...`` (without ``import`` and ``;``)."""
    text = "".join(words)
    alias = ""
    if "=" in text:
        alias, text = text.split("=", 1)
    unqualified = text.endswith(".*") or "{" in text
    name = text.split(".{", 1)[0].removesuffix(".*")
    return alias, name, unqualified


def _tree(root: Path, label: str, top_packages: bool) -> list[Source]:
    """The .mo and package.order files below ``root``; ``top_packages``: ``root`` itself holds
    top-level classes (a library root or a user's directory), else ``root`` is a package."""
    out = []
    for p in sorted([*root.rglob("*.mo"), *root.rglob("package.order")]):
        rel = p.relative_to(root)
        dirs = [root / Path(*rel.parts[:k]) for k in range(0 if not top_packages else 1, len(rel.parts))]
        if p.name == "package.mo":
            dirs = dirs[:-1]  # a package's own file: its own directory is not an enclosing package
        out.append(Source(p, f"{label}{rel.as_posix()}", tuple(d for d in dirs if (d / "package.mo").is_file())))
    return out


def library_sources() -> list[Source]:
    """Every source file below the Modelica root (the library path of a build)."""
    from .. import library

    return _tree(Path(library.MODELICA_ROOT), "lib:", True)


def user_dir_sources(file: Path) -> list[Source]:
    """A user's file (first) and what rumoca can load from its directory, which is on the library
    path of that build: the other top-level classes there (``X.mo`` and packages ``X/package.mo``
    with their files)."""
    file = Path(file).resolve()
    d = file.parent
    out = [Source(file, "file:" + str(file), ())]
    out += [Source(p, "user:" + p.name, ()) for p in sorted(d.glob("*.mo")) if p != file]
    for pkg in sorted(q for q in d.iterdir() if q.is_dir() and (q / "package.mo").is_file()):
        out += _tree(pkg, f"user:{pkg.name}/", False)
    return out


def _model_file(model: str, sources: list[Source], infos: dict) -> Source | None:
    """The library file that declares ``model``: its own file, or the file of the innermost
    enclosing class that has one and declares the model's short name."""
    from .. import library

    by_path = {s.path: s for s in sources}
    parts = model.split(".")
    root = Path(library.MODELICA_ROOT)
    for k in range(len(parts), 0, -1):
        base = root.joinpath(*parts[:k])
        for cand in (base.with_suffix(".mo"), base / "package.mo"):
            s = by_path.get(cand)
            if s is not None and model in infos[s.path].classes:
                return s
    return None


def dependencies(model: str, file: Path | None = None) -> list[tuple[str, bytes]] | None:
    """(label, content) of every source the generated code of ``model`` can depend on, sorted by
    label; None when the set cannot be determined (then every source counts)."""
    found = _dependencies(model, file)
    return None if found is None else [(s.label, data) for s, data in found]


def dependency_files(model: str, file: Path | None = None) -> list[Path] | None:
    """The paths of :func:`dependencies` (None: every source)."""
    found = _dependencies(model, file)
    return None if found is None else [s.path for s, _ in found]


def _dependencies(model: str, file: Path | None):
    _load_memo()
    scanned = _SCANNED[0]
    try:
        user = user_dir_sources(file) if file is not None else []
        sources = library_sources() + user
        data = {s.path: s.path.read_bytes() for s in sources}
        scopes = {s.path: ".".join(d.name for d in s.packages) for s in sources if s.path.suffix == ".mo"}
        infos = {p: file_info(p, data[p], scope) for p, scope in scopes.items()}
    except (OSError, UnicodeDecodeError, ValueError):
        return None
    if _SCANNED[0] != scanned:
        _store_memo([_key(p, data[p], scope) for p, scope in scopes.items()])
    seed = user[0] if user else _model_file(model, sources, infos)
    if seed is None:
        return None
    return [(s, data[s.path]) for s in _closure(seed, sources, infos)]


class _Table:
    """The classes of all sources: where each is declared, and what a name can denote."""

    def __init__(self, sources: list[Source], infos: dict):
        self.file_of: dict = {}  # full class name -> Source
        self.by_short: dict = {}  # short name -> full names
        self.loose: dict = {}  # short name -> Sources that declare it where mosource does not place it
        bases = set()
        for s in sources:
            info = infos.get(s.path)
            if info is None:
                continue
            bases |= info.bases
            for c in info.classes:
                self.file_of.setdefault(c, s)
                self.by_short.setdefault(c.rsplit(".", 1)[-1], []).append(c)
            for short in info.loose:
                self.loose.setdefault(short, []).append(s)
        # classes nested in a class that something extends: members of every class that extends it
        self.inherited = {short: [c for c in names if "." in c and c.rsplit(".", 2)[-2] in bases]
                          for short, names in self.by_short.items()}

    def denoted(self, parts: tuple, scope: str, imports: tuple) -> set:
        """The sources of every class the name ``parts`` can denote from a class of ``scope``."""
        first = parts[0]
        cands = set(self.inherited.get(first, ()))
        prefix = scope
        while True:
            full = f"{prefix}.{first}" if prefix else first
            if full in self.file_of:
                cands.add(full)
            if not prefix:
                break
            prefix = prefix.rpartition(".")[0]
        for alias, name, unqualified in imports:
            if alias == first or (not alias and not unqualified and name.rsplit(".", 1)[-1] == first):
                cands.add(name)
            if unqualified:
                cands.add(f"{name}.{first}")
        out = set(self.loose.get(first, ()))
        cands &= self.file_of.keys()
        if not cands:  # a component (or nothing): its other parts may name classes anywhere
            for p in parts[1:]:
                out |= {self.file_of[c] for c in self.by_short.get(p, ())}
                out |= set(self.loose.get(p, ()))
            return out
        for p in parts[1:]:
            out |= {self.file_of[c] for c in cands}
            nxt = {f"{c}.{p}" for c in cands} & self.file_of.keys()
            nxt |= set(self.inherited.get(p, ()))
            out |= set(self.loose.get(p, ()))
            cands = nxt
        return out | {self.file_of[c] for c in cands}


def _own_scope(s: Source) -> str:
    """The full name of the class a file declares at its top (from its place in the tree)."""
    names = [d.name for d in s.packages]
    if s.path.name != "package.mo":
        names.append(s.path.stem)
    else:
        names.append(s.path.parent.name)
    return ".".join(names)


def _closure(seed: Source, sources: list[Source], infos: dict) -> list[Source]:
    table = _Table(sources, infos)
    package_files = {s.path: s for s in sources if s.path.name == "package.mo"}
    orders = {s.path.parent: s for s in sources if s.path.name == "package.order"}
    library_sections = [s for s in sources if s.path in infos and infos[s.path].sections and s.label.startswith("lib:")]
    seen: dict = {}
    todo = [seed]
    sections_added = False
    while todo:
        s = todo.pop()
        if s.path in seen:
            continue
        seen[s.path] = s
        for d in s.packages:
            if d / "package.mo" in package_files:
                todo.append(package_files[d / "package.mo"])
        info = infos[s.path]
        scope = _own_scope(s) if s.label.startswith("lib:") else info.within
        for ref in info.refs:
            todo.extend(table.denoted(ref, scope, info.imports))
        if info.sections and not sections_added:
            sections_added = True
            todo.extend(library_sections)
    dirs = {d for s in seen.values() for d in s.packages} | {s.path.parent for s in seen.values()}
    out = dict(seen)
    for d in dirs:
        if d in orders:
            out[orders[d].path] = orders[d]
    return sorted(out.values(), key=lambda s: s.label)
