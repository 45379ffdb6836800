"""A small structural reader of Modelica source, for linting the library.

It does not evaluate anything. It reads what `landinggear check` needs: every class with
its restriction, prefixes, extends clauses, class annotation, component declarations
(type, name, modification, annotation) and connect equations (with their annotation).
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path

_TOKEN_RE = re.compile(
    r"""
    (?P<ws>\s+)
  | (?P<lcomment>//[^\n]*)
  | (?P<bcomment>/\*.*?\*/)
  | (?P<string>"(?:[^"\\]|\\.)*")
  | (?P<qident>'(?:[^'\\]|\\.)*')
  | (?P<number>\d+(?:\.\d*)?(?:[eE][-+]?\d+)?|\.\d+(?:[eE][-+]?\d+)?)
  | (?P<ident>[A-Za-z_][A-Za-z0-9_]*)
  | (?P<op>\.\^|\.\*|\./|\.\+|\.-|:=|==|<>|<=|>=|[-+*/^=<>(){}\[\],;:.])
    """,
    re.S | re.X,
)

CLASS_KEYWORDS = {"model", "block", "connector", "record", "function", "package", "type", "class", "operator"}
PREFIXES = {"partial", "encapsulated", "final", "replaceable", "redeclare", "inner", "outer", "expandable",
            "impure", "pure"}
COMPONENT_PREFIXES = {"parameter", "constant", "input", "output", "flow", "stream", "discrete", "final",
                      "inner", "outer", "replaceable", "redeclare", "each"}
SECTION_KEYWORDS = {"equation", "algorithm", "initial", "public", "protected"}


@dataclass
class Token:
    kind: str
    text: str
    line: int


@dataclass
class Component:
    type_name: str
    name: str
    prefixes: list[str]
    modification: str
    annotation: str
    line: int
    protected: bool


@dataclass
class Connect:
    a: str
    b: str
    annotation: str
    line: int


@dataclass
class ClassDef:
    name: str  # full name
    restriction: str
    partial: bool
    file: Path
    line: int
    short: bool = False  # short class definition: type X = Real(...)
    short_base: str = ""
    short_text: str = ""
    annotation: str = ""
    description: str = ""
    extends: list[str] = field(default_factory=list)
    components: list[Component] = field(default_factory=list)
    connects: list[Connect] = field(default_factory=list)
    children: list[str] = field(default_factory=list)
    enumeration: list[str] = field(default_factory=list)
    imports: dict[str, str] = field(default_factory=dict)  # short name -> full name

    @property
    def short_name(self) -> str:
        return self.name.rsplit(".", 1)[-1]

    @property
    def scope(self) -> str:
        return self.name.rsplit(".", 1)[0] if "." in self.name else ""


def tokenize(text: str) -> list[Token]:
    out: list[Token] = []
    pos, line = 0, 1
    n = len(text)
    while pos < n:
        m = _TOKEN_RE.match(text, pos)
        if not m:
            out.append(Token("op", text[pos], line))
            pos += 1
            continue
        kind = m.lastgroup
        s = m.group(0)
        if kind not in ("ws", "lcomment", "bcomment"):
            out.append(Token(kind, s, line))
        line += s.count("\n")
        pos = m.end()
    return out


def within_clause(toks) -> tuple[str, int]:
    """The package named by a leading ``within A.B;`` of a token list (any tokens with ``.text``)
    and the index of the token after its ``;``: ("", 0) when the file has no within clause."""
    if not toks or toks[0].text != "within":
        return "", 0
    j = 1
    parts = []
    while j < len(toks) and toks[j].text != ";":
        parts.append(toks[j].text)
        j += 1
    return "".join(parts), j + 1


class _Reader:
    def __init__(self, tokens: list[Token], file: Path):
        self.t = tokens
        self.i = 0
        self.file = file

    def peek(self, k: int = 0) -> Token | None:
        j = self.i + k
        return self.t[j] if j < len(self.t) else None

    def text(self, k: int = 0) -> str:
        tok = self.peek(k)
        return tok.text if tok else ""

    def next(self) -> Token:
        tok = self.t[self.i]
        self.i += 1
        return tok

    def eof(self) -> bool:
        return self.i >= len(self.t)

    def balanced(self) -> str:
        """Read a parenthesised/bracketed group starting at the current '(' / '[' / '{'; return its text."""
        start = self.i
        depth = 0
        while not self.eof():
            tok = self.next()
            if tok.text in "([{":
                depth += 1
            elif tok.text in ")]}":
                depth -= 1
                if depth == 0:
                    break
        return " ".join(tok.text for tok in self.t[start:self.i])

    def name(self) -> str:
        parts = [self.next().text]
        while self.text() == "." and self.peek(1) and self.peek(1).kind == "ident":
            self.next()
            parts.append(self.next().text)
        return ".".join(parts)

    def expression(self) -> str:
        """Read an expression up to the ',' / ';' / annotation / description string that ends a declaration."""
        start = self.i
        depth = 0
        while not self.eof():
            t = self.text()
            if t in "([{":
                depth += 1
            elif t in ")]}":
                depth -= 1
            elif depth == 0 and (t in (",", ";", "annotation") or self.peek().kind == "string"):
                break
            self.next()
        return " ".join(tok.text for tok in self.t[start:self.i])

    def skip_to_semicolon(self) -> str:
        start = self.i
        depth = 0
        while not self.eof():
            tok = self.t[self.i]
            if tok.text in "([{":
                depth += 1
            elif tok.text in ")]}":
                depth -= 1
            elif tok.text == ";" and depth <= 0:
                self.i += 1
                break
            self.i += 1
        return " ".join(tok.text for tok in self.t[start:self.i])


def _parse_class(r: _Reader, scope: str, out: list[ClassDef]) -> ClassDef | None:
    """At a class definition (prefixes already allowed). Returns the class or None if not a class."""
    start = r.i
    partial = False
    while r.text() in PREFIXES:
        if r.text() == "partial":
            partial = True
        r.next()
    restriction = r.text()
    if restriction not in CLASS_KEYWORDS:
        r.i = start
        return None
    r.next()
    if restriction == "operator" and r.text() in ("record", "function"):
        restriction = r.next().text
    if restriction == "expandable":
        restriction = r.next().text
    line = r.peek().line
    cname = r.next().text
    full = f"{scope}.{cname}" if scope else cname
    cls = ClassDef(full, restriction, partial, r.file, line)
    out.append(cls)
    if r.text() == "=":  # short class definition
        r.next()
        first = r.i
        rest = r.skip_to_semicolon()
        cls.short = True
        cls.short_text = rest
        m = re.match(r"\s*(?:(?:input|output|parameter|flow)\s+)*([A-Za-z_][\w.\s]*?)\s*(\(|\[|\"|annotation|;|$)", rest)
        cls.short_base = re.sub(r"\s+", "", m.group(1)) if m else ""
        if cls.short_base.startswith("enumeration"):
            cls.short_base = "enumeration"
            # literals: identifiers right after '(' or ',' at depth 1 (description strings are tokens too)
            depth, prev = 0, ""
            for tok in r.t[first:r.i]:
                if tok.text == "(":
                    depth += 1
                elif tok.text == ")":
                    depth -= 1
                    if depth == 0:
                        break
                elif depth == 1 and tok.kind == "ident" and prev in ("(", ","):
                    cls.enumeration.append(tok.text)
                prev = tok.text
        ann = re.search(r"\bannotation\s*\((.*)\)\s*;?\s*$", rest, re.S)
        cls.annotation = ann.group(1) if ann else ""
        return cls
    if r.peek() and r.peek().kind == "string":
        cls.description = r.next().text
    _parse_body(r, cls, out)
    return cls


def _parse_body(r: _Reader, cls: ClassDef, out: list[ClassDef]) -> None:
    section = "public"
    protected = False
    while not r.eof():
        tok = r.peek()
        s = tok.text
        if s == "end" and r.text(1) == cls.short_name and r.text(2) == ";":
            r.i += 3
            return
        if s == "end" and r.peek(1) and r.peek(1).kind == "ident" and r.text(1) not in (
                "if", "for", "when", "while") and r.text(2) == ";":
            # end of some class with a different name (mismatch) - stop here
            r.i += 3
            return
        if s in ("public", "protected"):
            protected = s == "protected"
            section = "public"
            r.next()
            continue
        if s == "initial" and r.text(1) in ("equation", "algorithm"):
            section = r.text(1)
            r.i += 2
            continue
        if s in ("equation", "algorithm"):
            section = s
            r.next()
            continue
        if s == "annotation":
            r.next()
            cls.annotation += r.balanced()
            if r.text() == ";":
                r.next()
            continue
        if section in ("equation", "algorithm"):
            if s == "connect" and r.text(1) == "(":
                line = tok.line
                r.next()
                body = r.balanced()
                args = body.strip()[1:-1].split(",")
                ann = ""
                if r.text() == "annotation":
                    r.next()
                    ann = r.balanced()
                r.skip_to_semicolon()
                cls.connects.append(Connect(args[0].replace(" ", ""), args[-1].replace(" ", ""), ann, line))
            else:
                r.skip_to_semicolon()
            continue
        if s == "import":
            text = r.skip_to_semicolon().replace(" ", "")[len("import"):].rstrip(";")
            text = re.sub(r'".*"$', "", text)
            if "=" in text:
                alias, target = text.split("=", 1)
                cls.imports[alias] = target
            elif not text.endswith(".*"):
                cls.imports[text.rsplit(".", 1)[-1]] = text
            continue
        if s == "extends":
            r.next()
            cls.extends.append(r.name())
            r.skip_to_semicolon()
            continue
        # nested class?
        j = 0
        while r.text(j) in PREFIXES:
            j += 1
        if r.text(j) in CLASS_KEYWORDS and not (r.text(j) == "type" and False):
            child = _parse_class(r, cls.name, out)
            if child is not None:
                cls.children.append(child.name)
                if r.text() == ";":
                    r.next()
                continue
        _parse_component(r, cls, protected)


def _parse_component(r: _Reader, cls: ClassDef, protected: bool) -> None:
    prefixes = []
    while r.text() in COMPONENT_PREFIXES:
        prefixes.append(r.next().text)
    if r.eof():
        return
    tok = r.peek()
    if tok.kind != "ident":
        r.skip_to_semicolon()
        return
    type_name = r.name()
    if r.text() == "[":
        r.balanced()
    while not r.eof():
        if r.peek().kind != "ident":
            r.skip_to_semicolon()
            return
        line = r.peek().line
        name = r.next().text
        mod = ""
        ann = ""
        if r.text() == "[":
            r.balanced()
        if r.text() == "(":
            mod += r.balanced()
        if r.text() in ("=", ":="):  # binding: its expression may itself be an if-expression
            r.next()
            mod += " = " + r.expression()
        if r.text() == "if":  # condition of a conditional component
            r.expression()
        while r.peek() and r.peek().kind == "string":
            r.next()
            if r.text() == "+":
                r.next()
        if r.text() == "annotation":
            r.next()
            ann = r.balanced()
        cls.components.append(Component(type_name, name, prefixes, mod, ann, line, protected))
        if r.text() == ",":
            r.next()
            continue
        if r.text() == ";":
            r.next()
        return


def parse_file(path: Path, scope: str, text: str | None = None) -> list[ClassDef]:
    """The classes of a file (``text``: its content when the caller has read it already)."""
    tokens = tokenize(path.read_text(encoding="utf-8") if text is None else text)
    r = _Reader(tokens, path)
    out: list[ClassDef] = []
    # skip 'within X;'
    if r.text() == "within":
        r.skip_to_semicolon()
    while not r.eof():
        before = r.i
        if _parse_class(r, scope, out) is None:
            r.skip_to_semicolon()
        if r.text() == ";":
            r.next()
        if r.i == before:
            r.next()
    return out


def parse_library(root: Path) -> dict[str, ClassDef]:
    """Every class of a directory-structured library, by full name."""
    classes: dict[str, ClassDef] = {}
    for path in sorted(root.rglob("*.mo")):
        rel = path.relative_to(root.parent).with_suffix("")
        parts = list(rel.parts)
        if parts[-1] == "package":
            parts = parts[:-1]
        scope = ".".join(parts[:-1])
        for c in parse_file(path, scope):
            classes[c.name] = c
    return classes


def resolve(classes: dict[str, ClassDef], name: str, scope: str) -> ClassDef | None:
    """Resolve a (possibly relative) class name as seen from ``scope``, Modelica-style (simplified)."""
    if name in classes:
        return classes[name]
    first, _, rest = name.partition(".")
    parts = scope.split(".") if scope else []
    while True:
        base = ".".join(parts)
        owner = classes.get(base)
        if owner is not None and first in owner.imports:
            target = owner.imports[first] + (f".{rest}" if rest else "")
            return classes.get(target)
        cand = f"{base}.{first}" if base else first
        if cand in classes:
            full = f"{cand}.{rest}" if rest else cand
            if full in classes:
                return classes[full]
            # the first part may be found through an extends (inherited nested class): give up cleanly
            return classes.get(full)
        if not parts:
            return None
        parts.pop()


def ancestors(classes: dict[str, ClassDef], cls: ClassDef, _seen: set | None = None) -> list[ClassDef]:
    """The classes ``cls`` extends, transitively (including short-class bases)."""
    seen = _seen if _seen is not None else set()
    out = []
    bases = list(cls.extends)
    if cls.short and cls.short_base:
        bases.append(cls.short_base)
    for b in bases:
        c = resolve(classes, b, cls.scope) or resolve(classes, b, cls.name)
        if c is not None and c.name not in seen:
            seen.add(c.name)
            out.append(c)
            out.extend(ancestors(classes, c, seen))
    return out
