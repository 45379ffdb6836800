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


def _dirs() -> list[Path]:
    return [ROOT, *sorted(p for p in ROOT.rglob("*") if p.is_dir())]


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
