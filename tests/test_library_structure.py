"""Directory structure of the Modelica library as OpenModelica/OMEdit load it (Modelica spec 13.4):
package.mo and package.order at every level, package.order complete and exact, `within` lines
and file names matching the path. Pure file reading, no compiler."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1] / "modelica" / "LandingGear"

_PREFIXES = r"(?:(?:encapsulated|partial|final|replaceable|redeclare|inner|outer|expandable|pure|impure|operator)\s+)*"
_RESTR = r"(?:model|block|connector|record|package|function|type|class|operator\s+record|operator\s+function|operator)"
_CLASS_RE = re.compile(rf"^\s*{_PREFIXES}{_RESTR}\s+([A-Za-z_]\w*)\b(?!\s*=\s*$)", re.M)


def _strip(text: str) -> str:
    """Remove comments and string literals (which may contain 'model' or ';')."""
    text = re.sub(r'"(?:\\.|[^"\\])*"', '""', text, flags=re.S)
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    return re.sub(r"//[^\n]*", "", text)


RESOURCES = ROOT / "Resources"  # modelica://LandingGear/Resources/... (conversion scripts): no package


def _dirs() -> list[Path]:
    return [ROOT, *sorted(p for p in ROOT.rglob("*") if p.is_dir() and p != RESOURCES
                          and RESOURCES not in p.parents)]


def _order(d: Path) -> list[str]:
    return [ln.strip() for ln in (d / "package.order").read_text().splitlines() if ln.strip()]


def _top_level_classes(text: str) -> list[str]:
    """Names of the classes declared at nesting depth 0 of a file (a class file: one name)."""
    names, depth = [], 0
    tokens = re.finditer(rf"\bend\s+[A-Za-z_]\w*\s*;|\bend\s+(?:if|for|when|while)\b|"
                         rf"^\s*{_PREFIXES}{_RESTR}\s+([A-Za-z_]\w*)\s*(?:\(|=|\"|\n|$|extends|[A-Za-z])",
                         text, flags=re.M)
    for m in tokens:
        tok = m.group(0)
        if re.match(r"\bend\s+(?:if|for|when|while)\b", tok):
            continue
        if tok.lstrip().startswith("end"):
            depth -= 1
            continue
        name = m.group(1)
        rest = text[m.end(1):m.end(1) + 200]
        # short class definitions (type X = Real(...); model X = Y(...);) open no scope
        if re.match(r"\s*=", rest):
            if depth == 0:
                names.append(name)
            continue
        if depth == 0:
            names.append(name)
        depth += 1
    return names


def _nested_in_package(d: Path) -> set[str]:
    """Classes declared directly inside the package of package.mo (depth 1)."""
    text = _strip((d / "package.mo").read_text())
    names, depth = set(), 0
    for m in re.finditer(rf"\bend\s+[A-Za-z_]\w*\s*;|^\s*{_PREFIXES}{_RESTR}\s+([A-Za-z_]\w*)", text, flags=re.M):
        tok = m.group(0)
        if tok.lstrip().startswith("end"):
            depth -= 1
            continue
        rest = text[m.end(1):m.end(1) + 200]
        if depth == 1:
            names.add(m.group(1))
        if not re.match(r"\s*=", rest):
            depth += 1
    return names


def _within(text: str) -> str | None:
    m = re.match(r"\s*within\s*([\w.]*)\s*;", _strip(text))
    return m.group(1) if m else None


def _qualified(d: Path) -> str:
    rel = d.relative_to(ROOT.parent)
    return ".".join(rel.parts)


DIRS = _dirs()


@pytest.mark.parametrize("d", DIRS, ids=lambda p: _qualified(p))
def test_directory_has_package_mo_and_order(d):
    assert (d / "package.mo").is_file(), f"{d}: no package.mo"
    assert (d / "package.order").is_file(), f"{d}: no package.order"


@pytest.mark.parametrize("d", DIRS, ids=lambda p: _qualified(p))
def test_package_order_entries_exist(d):
    order = _order(d)
    dupes = sorted({n for n in order if order.count(n) > 1})
    assert not dupes, f"{_qualified(d)}/package.order lists twice: {dupes}"
    nested = _nested_in_package(d)
    missing = [n for n in order
               if not (d / f"{n}.mo").is_file() and not (d / n / "package.mo").is_file() and n not in nested]
    assert not missing, f"{_qualified(d)}/package.order lists missing classes: {missing}"


@pytest.mark.parametrize("d", DIRS, ids=lambda p: _qualified(p))
def test_every_class_is_listed(d):
    order = set(_order(d))
    files = [p.stem for p in d.glob("*.mo") if p.name != "package.mo"]
    subdirs = [p.name for p in d.iterdir() if p.is_dir() and (p / "package.mo").is_file()]
    nested = _nested_in_package(d)
    clash = sorted((set(files) | set(subdirs)) & nested | set(files) & set(subdirs))
    assert not clash, f"{_qualified(d)}: class defined twice (file, directory or inside package.mo): {clash}"
    unlisted = sorted(n for n in [*files, *subdirs, *nested] if n not in order)
    assert not unlisted, f"{_qualified(d)}: not in package.order: {unlisted}"


FILES = sorted(ROOT.rglob("*.mo"))


@pytest.mark.parametrize("f", FILES, ids=lambda p: str(p.relative_to(ROOT.parent)))
def test_within_and_class_name_match_the_path(f):
    text = f.read_text()
    within = _within(text)
    if f.name == "package.mo":
        expected = _qualified(f.parent.parent) if f.parent != ROOT else ""
        name = f.parent.name
    else:
        expected = _qualified(f.parent)
        name = f.stem
    if f == ROOT / "package.mo":
        assert within in (None, ""), f"{f}: top-level package must have 'within;' or none, got {within!r}"
    else:
        assert within == expected, f"{f}: within {within!r}, expected {expected!r}"
    classes = _top_level_classes(_strip(text))
    assert classes == [name], f"{f}: top-level classes {classes}, expected exactly [{name!r}]"
    assert re.search(rf"\bend\s+{name}\s*;\s*$", _strip(text)), f"{f}: does not end with 'end {name};'"


def test_structure_walk_found_the_library():
    assert len(DIRS) >= 15 and len(FILES) >= 150


# --- portability lints that OpenModelica would flag (cheap, text based) ---------------------------

def _code(f: Path) -> str:
    return _strip(f.read_text())


def test_files_are_utf8_without_bom():
    bad = []
    for f in FILES + [d / "package.order" for d in DIRS]:
        raw = f.read_bytes()
        try:
            raw.decode("utf-8")
        except UnicodeDecodeError:
            bad.append(f"{f}: not UTF-8")
        if raw.startswith(b"\xef\xbb\xbf"):
            bad.append(f"{f}: BOM")
        if b"\r" in raw:
            bad.append(f"{f}: CR line ends")
    assert not bad, "\n".join(bad)


def test_no_vendor_annotations_and_no_msl():
    bad = []
    for f in FILES:
        t = _code(f)
        for m in re.finditer(r"\b__[A-Za-z]\w*", t):
            bad.append(f"{f}:{t.count(chr(10), 0, m.start()) + 1}: vendor annotation {m.group(0)}")
        for m in re.finditer(r"(?<![\w.])Modelica\.\w+", t):
            bad.append(f"{f}:{t.count(chr(10), 0, m.start()) + 1}: MSL reference {m.group(0)} (library is MSL-free)")
    assert not bad, "\n".join(bad)


_COND_DECL = re.compile(r"^\s*(?:[\w.]+\s+)*?[A-Z][\w.]*\s+([a-zA-Z_]\w*)\s*"
                        r"(\((?:[^()]|\((?:[^()]|\([^()]*\))*\))*\))?\s+if\s", re.M)
_COMP_DECL = re.compile(r"^\s*(?:(?:parameter|constant|discrete|input|output|flow|final|inner|outer|replaceable)\s+)*"
                        r"([A-Z][\w.]*)\s*(?:\[[^\]]*\])?\s+([a-zA-Z_]\w*)\b", re.M)


def _class_texts() -> dict[str, str]:
    """Qualified class name -> its own text (nested classes included), from the files."""
    out = {}

    def scan(text, scope):
        pos = 0
        for m in re.finditer(rf"^\s*{_PREFIXES}{_RESTR}\s+([A-Za-z_]\w*)\b", text, re.M):
            if m.start() < pos:
                continue
            name = m.group(1)
            q = f"{scope}.{name}" if scope else name
            rest = text[m.end():]
            short = re.match(r"\s*=\s*([^;]*);", rest)
            if short:
                out[q] = "extends " + short.group(1).split('"')[0].strip() + ";"
                pos = m.end() + short.end()
                continue
            end = re.search(rf"\bend\s+{name}\s*;", rest)
            if not end:
                continue
            out[q] = rest[:end.start()]
            scan(out[q], q)
            pos = m.end() + end.end()

    for f in FILES:
        parts = list(f.relative_to(ROOT.parent).with_suffix("").parts)
        if parts[-1] == "package":
            parts = parts[:-1]
        scan(_code(f), ".".join(parts[:-1]))
    return out


def _resolve(name: str, scope: str, classes: dict[str, str]) -> str | None:
    name = re.sub(r"^(input|output)\s+", "", name).split("(")[0].strip()
    if name in classes:
        return name
    while scope:
        if f"{scope}.{name}" in classes:
            return f"{scope}.{name}"
        scope = scope.rpartition(".")[0]
    return None


def _conditional_members(q: str, classes: dict[str, str], depth: int = 0) -> set[str]:
    text = classes.get(q, "")
    names = {m.group(1) for m in _COND_DECL.finditer(text)}
    for m in re.finditer(r"\bextends\s+([\w.]+)", text):
        b = _resolve(m.group(1), q, classes) or _resolve(m.group(1), q.rpartition(".")[0], classes)
        if b and b != q and depth < 20:
            names |= _conditional_members(b, classes, depth + 1)
    return names


def test_conditional_components_only_in_connect():
    """Spec 4.4.5: a conditional component may only be modified or used in connect()."""
    classes = _class_texts()
    assert "LandingGear.Thermal.Interfaces.PartialConditionalHeatPort" in classes
    assert "heatPort" in _conditional_members("LandingGear.Mechanical.Rotational.Components.Clutch", classes)
    bad = []
    for q, text in classes.items():
        scope = q.rpartition(".")[0]
        comps = {m.group(2): m.group(1) for m in _COMP_DECL.finditer(text)}
        lines = [ln for ln in text.splitlines() if "connect(" not in ln]
        body = "\n".join(lines)
        # a subcomponent's conditional member: comp.member
        for m in re.finditer(r"(?<![\w.])([a-zA-Z_]\w*)\.([a-zA-Z_]\w*)\b", body):
            typ = comps.get(m.group(1))
            cls = _resolve(typ, q, classes) or _resolve(typ, scope, classes) if typ else None
            if cls and m.group(2) in _conditional_members(cls, classes):
                bad.append(f"{q}: {m.group(0)}")
        # the class's own conditional members in its equations
        for n in {m.group(1) for m in _COND_DECL.finditer(text)}:
            for m in re.finditer(rf"^(?!\s*(?:[\w.]+\s+)*?[A-Z][\w.]*\s+{n}\b).*(?<![\w.]){n}\b(?!\s*\()", body, re.M):
                bad.append(f"{q}: {m.group(0).strip()[:100]}")
    assert not bad, "conditional component used outside connect:\n" + "\n".join(sorted(set(bad)))
