"""The conversion script of version 0.2.0 checked without a tool that runs it (omc is not here).

Rules of the Modelica specification, sect. 18.8.2 "Conversion Rules" (MLS 3.6, annotations chapter,
``conversion(from(version=..., script=...))``):

- the script is an unordered sequence of ``conversion-rule ";"`` and Modelica comments; a rule is a
  call of convertClass, convertClassIf, convertElement, convertModifiers or convertMessage with
  literal strings or arrays of literal strings (vectorised); the empty string only inside ``fill``;
- the rules are unordered, the longer path matches first, and an ambiguity is an error (one old name
  converted to two different new names);
- the class named in convertElement / convertModifiers is the OLD name (before convertClass), and
  the library's own inheritance is not used: every old class that had the element is listed.

Checked against the library (0.2.0, this tree): every convertClass target exists (a class, or a
literal of an enumeration), no convertClass source exists any more, every element rename names an
element the converted class has and the old name it no longer has, every convertMessage names a
class that is gone.  Against version 0.1.0 (the trees before the commit of the main line that set
version="0.2.0", from git; skipped without the history): every source existed, every renamed element existed in
each class listed, no class that had it by inheritance is missing from the list, and every class of
0.1.0 is either still there, converted, or reported by a convertMessage.
"""

from __future__ import annotations

import re
import shutil
import subprocess
import tarfile
import io
from dataclasses import dataclass
from pathlib import Path

import pytest

from landinggear import library, mosource

ROOT = Path(__file__).resolve().parents[1]
LIB = ROOT / "modelica" / "LandingGear"
RULES = {"convertClass": (2, 2), "convertClassIf": (4, 4), "convertElement": (3, 3),
         "convertModifiers": (3, 4), "convertMessage": (2, 3)}


# --- reading the script (MLS 18.8.2 grammar: calls of literal strings and arrays of them) ----------

@dataclass
class Rule:
    name: str
    args: list  # str | list[str] | bool
    line: int


_TOKEN = re.compile(r'\s+|//[^\n]*|/\*.*?\*/|"(?:\\.|[^"\\])*"|[A-Za-z_]\w*|-?\d+|[(){},;=]', re.S)


def tokens(text: str) -> list[tuple[str, int]]:
    out, pos = [], 0
    while pos < len(text):
        m = _TOKEN.match(text, pos)
        if m is None:
            raise ValueError(f"line {text.count(chr(10), 0, pos) + 1}: unexpected {text[pos:pos + 20]!r}")
        t = m.group(0)
        if not (t.isspace() or t.startswith("//") or t.startswith("/*")):
            out.append((t, text.count("\n", 0, pos) + 1))
        pos = m.end()
    return out


def _string(t: str) -> str:
    return t[1:-1].replace('\\"', '"').replace("\\\\", "\\")


def _argument(toks, i):
    """(value, next index): a string, {strings}, fill("", 0) (an empty array), or true/false."""
    t, line = toks[i]
    if t.startswith('"'):
        if t == '""':
            raise ValueError(f"line {line}: the empty string is only allowed in fill(\"\", 0)")
        return _string(t), i + 1
    if t == "{":
        items, i = [], i + 1
        while toks[i][0] != "}":
            v, i = _argument(toks, i)
            if not isinstance(v, str):
                raise ValueError(f"line {line}: an array holds literal strings only")
            items.append(v)
            if toks[i][0] == ",":
                i += 1
        return items, i + 1
    if t == "fill" and [x for x, _ in toks[i + 1:i + 6]] == ["(", '""', ",", "0", ")"]:
        return [], i + 6
    if t in ("true", "false"):
        return t == "true", i + 1
    raise ValueError(f"line {line}: {t!r} is not a literal string, an array of them or fill(\"\", 0)")


def parse(text: str) -> list[Rule]:
    toks, rules, i = tokens(text), [], 0
    while i < len(toks):
        name, line = toks[i]
        if name not in RULES or toks[i + 1][0] != "(":
            raise ValueError(f"line {line}: {name!r} is not a conversion rule ({', '.join(RULES)})")
        args, i = [], i + 2
        while toks[i][0] != ")":
            if toks[i][0] == "simplify" and toks[i + 1][0] == "=":  # convertModifiers(..., simplify=true)
                i += 2
            v, i = _argument(toks, i)
            args.append(v)
            if toks[i][0] == ",":
                i += 1
        lo, hi = RULES[name]
        if not lo <= len(args) <= hi:
            raise ValueError(f"line {line}: {name} takes {lo}..{hi} arguments, got {len(args)}")
        rules.append(Rule(name, args, line))
        i += 1
        if i < len(toks) and toks[i][0] == ";":
            i += 1
    return rules


def _names(v) -> list[str]:
    return v if isinstance(v, list) else [v]


# --- the libraries ----------------------------------------------------------------------------------

def elements(classes: dict, name: str) -> set[str]:
    """Component names of a class, own and inherited (mosource)."""
    cls = classes.get(name)
    if cls is None:
        return set()
    return {c.name for k in [cls, *mosource.ancestors(classes, cls)] for c in k.components}


def literals(classes: dict, name: str) -> set[str] | None:
    """The literals if ``name`` is an enumeration type, else None."""
    cls = classes.get(name)
    return set(cls.enumeration) if cls is not None and cls.short_base == "enumeration" else None


def exists(classes: dict, name: str) -> bool:
    """A class, or Type.literal of an enumeration type."""
    if name in classes:
        return True
    owner, _, lit = name.rpartition(".")
    lits = literals(classes, owner)
    return lits is not None and lit in lits


def converter(rules):
    """old name -> new name by the convertClass rules, longest old path first (MLS 18.8.2)."""
    moves = {}
    for r in rules:
        if r.name == "convertClass":
            for old in _names(r.args[0]):
                moves[old] = r.args[1]

    def convert(name: str) -> str:
        parts = name.split(".")
        for k in range(len(parts), 0, -1):
            head = ".".join(parts[:k])
            if head in moves:
                return moves[head] + name[len(head):]
        return name

    return convert


def _annotation_script() -> tuple[str, Path]:
    text = (LIB / "package.mo").read_text()
    m = re.search(r'conversion\s*\(\s*from\s*\(\s*version\s*=\s*"([^"]+)"\s*,\s*script\s*=\s*'
                  r'"modelica://LandingGear/([^"]+)"', text)
    assert m, "package.mo has conversion(from(version=..., script=\"modelica://LandingGear/...\"))"
    return m.group(1), LIB / m.group(2)


@pytest.fixture(scope="module")
def script():
    version, path = _annotation_script()
    assert path.is_file(), path
    return version, parse(path.read_text())


@pytest.fixture(scope="module")
def new():
    return mosource.parse_library(LIB)


def _tree_classes(rev: str, d: Path) -> dict:
    tar = subprocess.run(["git", "-C", str(ROOT), "archive", rev, "modelica/LandingGear"], capture_output=True)
    if tar.returncode != 0:
        pytest.skip(f"git archive {rev} failed: {tar.stderr.decode()[-200:]}")
    with tarfile.open(fileobj=io.BytesIO(tar.stdout)) as t:
        t.extractall(d, filter="data")
    top = (d / "modelica" / "LandingGear" / "package.mo").read_text()
    assert 'version="0.1.0"' in top, f"{rev} is a 0.1.0 tree"
    return mosource.parse_library(d / "modelica" / "LandingGear")


@pytest.fixture(scope="module")
def old(tmp_path_factory):
    """The library of the version converted from: the trees of 0.1.0 just before the commit of the main
    line that set version="0.2.0" (a merge: both parents, whose union is what 0.1.0 users can have)."""
    if shutil.which("git") is None:
        pytest.skip("git is not installed")
    r = subprocess.run(["git", "-C", str(ROOT), "log", "-m", "--first-parent", "--format=%H %P",
                        '-Sversion="0.2.0"', "--", "modelica/LandingGear/package.mo"],
                       capture_output=True, text=True)
    lines = r.stdout.split("\n")
    if r.returncode != 0 or not lines[0].strip():
        pytest.skip("no git history of the version change (a shallow clone or an export)")
    parents = [x for x in lines[0].split() if x][1:]
    classes: dict = {}
    for i, rev in enumerate(parents):
        for name, cls in _tree_classes(rev, tmp_path_factory.mktemp(f"lg010_{i}")).items():
            if name in classes and cls.enumeration:  # a literal one branch had already dropped
                classes[name].enumeration = sorted(set(classes[name].enumeration) | set(cls.enumeration))
            classes.setdefault(name, cls)
    return classes


# --- the parser itself --------------------------------------------------------------------------------

def test_parser_reads_the_rule_forms_and_rejects_what_the_spec_forbids():
    rules = parse('// comment\nconvertClass("A.B", "C.B");\n/* block */ convertElement({"A.B", "A.D"}, "x", "y")\n'
                  'convertModifiers("A.B", {"k"}, fill("", 0), simplify=true);\nconvertMessage("A.E", "gone");')
    assert [(r.name, r.args) for r in rules] == [
        ("convertClass", ["A.B", "C.B"]), ("convertElement", [["A.B", "A.D"], "x", "y"]),
        ("convertModifiers", ["A.B", ["k"], [], True]), ("convertMessage", ["A.E", "gone"])]
    for bad in ('convertClass("A", "");', 'convertClass("A");', 'renameClass("A", "B");',
                'convertClass(A, "B");', 'convertElement("A", {"x", 1}, "y");'):
        with pytest.raises(ValueError):
            parse(bad)


def test_longest_path_is_converted_first():
    convert = converter(parse('convertClass("A", "C"); convertClass("A.B", "D");'))
    assert (convert("A.F"), convert("A.B.E"), convert("X.Y")) == ("C.F", "D.E", "X.Y")


# --- the script against the spec and the library ------------------------------------------------------

def test_annotation_names_the_script_and_an_older_version(script):
    version, rules = script
    top = (LIB / "package.mo").read_text()
    assert re.search(r'\bversion\s*=\s*"0\.2\.0"', top) and version == "0.1.0"
    assert rules, "the script has rules"


def test_no_ambiguous_rules(script):
    _, rules = script
    classes, elems = {}, {}
    for r in rules:
        if r.name == "convertClass":
            for o in _names(r.args[0]):
                assert classes.setdefault(o, r.args[1]) == r.args[1], f"line {r.line}: {o} converted twice"
        if r.name == "convertElement":
            for c in _names(r.args[0]):
                key = (c, r.args[1])
                assert elems.setdefault(key, r.args[2]) == r.args[2], f"line {r.line}: {key} renamed twice"
    assert not {o for o, n in classes.items() if o == n}, "a class converted to itself"


def test_class_targets_exist_and_sources_are_gone(script, new):
    _, rules = script
    bad = []
    for r in rules:
        if r.name == "convertClass":
            for o in _names(r.args[0]):
                if exists(new, o):
                    bad.append(f"line {r.line}: source {o} still exists")
            if not exists(new, r.args[1]):
                bad.append(f"line {r.line}: target {r.args[1]} does not exist")
        if r.name == "convertMessage" and exists(new, r.args[0]):
            bad.append(f"line {r.line}: {r.args[0]} is reported as removed but exists")
    assert not bad, "\n".join(bad)


def test_element_renames_name_the_new_elements(script, new):
    _, rules = script
    convert, bad = converter(rules), []
    for r in rules:
        if r.name not in ("convertElement", "convertModifiers"):
            continue
        for c in _names(r.args[0]):
            target = convert(c)
            if target not in new:
                bad.append(f"line {r.line}: {c} (as {target}) does not exist; a removed class needs "
                           f"convertMessage, not {r.name}")
                continue
            have = elements(new, target)
            if r.name == "convertElement":
                if r.args[2] not in have:
                    bad.append(f"line {r.line}: {target} has no element {r.args[2]}")
                if r.args[1] in have:
                    bad.append(f"line {r.line}: {target} still has {r.args[1]}")
            else:
                for mod in r.args[2]:
                    if mod.split("=")[0].strip().split(".")[0] not in have:
                        bad.append(f"line {r.line}: {target} has no element for the modifier {mod}")
    assert not bad, "\n".join(bad)


def test_enumeration_literal_merge_icy_into_ice(script, new):
    """RunwayCondition.icy (0.1.0) is converted to .ice as a hierarchical class name (the MSL 4.0.0 form for
    Blocks.Types.Init.DoNotUse_InitialIntegratorState); the enumeration has ice and no icy."""
    _, rules = script
    enum = "LandingGear.Tyres.Friction.RunwayCondition"
    assert converter(rules)(f"{enum}.icy") == f"{enum}.ice"
    assert "ice" in literals(new, enum) and "icy" not in literals(new, enum)
    assert not [r for r in rules if r.name == "convertElement" and enum in _names(r.args[0])], \
        "a literal is no element (component or class parameter) of the enumeration: convertClass"


def test_sources_existed_in_the_old_version(script, old):
    _, rules = script
    bad = []
    for r in rules:
        if r.name in ("convertClass", "convertMessage"):
            bad += [f"line {r.line}: {o} is not in 0.1.0" for o in _names(r.args[0]) if not exists(old, o)]
        if r.name == "convertElement":
            for c in _names(r.args[0]):
                if r.args[1] not in elements(old, c):
                    bad.append(f"line {r.line}: {c} had no element {r.args[1]} in 0.1.0")
    assert not bad, "\n".join(bad)


def test_element_renames_list_every_old_class_that_had_the_element(script, old):
    """The library's inheritance is not used by a conversion (MLS 18.8.2): a class of 0.1.0 that had
    the renamed element from a listed base class must be listed itself."""
    _, rules = script
    missing = []
    for r in rules:
        if r.name != "convertElement":
            continue
        listed = set(_names(r.args[0]))
        for name, cls in old.items():
            if name in listed or r.args[1] not in elements(old, name):
                continue
            if {a.name for a in mosource.ancestors(old, cls)} & listed:
                missing.append(f"line {r.line}: {name} inherits {r.args[1]} from a listed class")
    assert not missing, "\n".join(missing)


def test_every_old_class_is_kept_converted_or_reported(script, old, new):
    _, rules = script
    convert = converter(rules)
    reported = {n for r in rules if r.name == "convertMessage" for n in _names(r.args[0])}
    lost = []
    for name, cls in old.items():
        if exists(new, convert(name)) or name in reported:
            continue
        members = [n for n in old if n.startswith(name + ".")]
        if cls.restriction == "package" and members and all(
                exists(new, convert(n)) or n in reported for n in members):
            continue  # a package emptied into others: its classes are converted one by one
        lost.append(name)
    for name in old:  # and the literals of the enumerations
        for lit in sorted(literals(old, name) or ()):
            if not exists(new, convert(f"{name}.{lit}")):
                lost.append(f"{name}.{lit}")
    assert not lost, "classes of 0.1.0 that the script neither converts nor reports: " + ", ".join(lost)
