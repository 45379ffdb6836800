"""Algorithm sections of models and blocks in the FMU build (Modelica 3.4, sections 11.1-11.2).

rumoca 0.10.2 cannot carry them through: its ToDae stage refuses ``for`` and ``while`` loops in
a model's algorithm section ("declarative algorithm requires scalar assignments and
conditionals"), its function lowering refuses general ``while`` loops, and its Solve IR keeps
only the first of two assignments of one variable in a ``when`` statement (``y := pre(y) + 1;
y := 2*y`` became ``pre(y) + 1`` in the FMU, silently).  So the build takes every algorithm
section of a model or block over:

1. the section is parsed here (statements and expressions);
2. a copy of the class's source is rewritten so that the section becomes one equation
   ``(outputs) = lgAlgorithm_<n>({time, ..., time}, inputs...)`` of a generated function, so
   that rumoca sorts it among the equations like any other call.  The when conditions and the
   event-generating relations of the section are hoisted into Boolean variables of the class
   (rumoca makes their zero crossings and time events); the variables assigned inside
   ``when`` statements are set by a when-equation on those conditions from the function's
   result; Integer and Boolean results go through ``integer(r + 0.5)`` / ``r > 0.5``;
3. rumoca sees a stand-in body for the function (it reads every input); :mod:`.funcgen`
   emits the C translation made here instead (:meth:`Plan.c_function`), which executes the
   statements in order with the section's inputs, conditions and start values.

Semantics kept (MLS 11.1.2): at the start of the section each assigned discrete-time variable
(Integer, Boolean, a Real assigned in a when statement) holds ``pre(v)``, each continuous-time
one its start value; a when statement (MLS 11.2.7) runs when one of its conditions becomes true
(``c and not pre(c)``), at initialization only when its condition holds ``initial()``, and the
first branch of ``elsewhen`` that fires wins.  Relations inside ``while`` loops, in ``noEvent``,
or that read a value the section computes (a loop index, an assigned variable) do not generate
events: they are evaluated where they stand.  The other relations, ``edge``/``change``/
``initial``, ``der``, ``pre`` of other variables and calls of other functions on values the
section does not compute are evaluated by rumoca in the call's arguments (so relations keep
their events).  Anything else the translation does not handle
fails the build with the class, the construct and its file and line.

The first input of every generated function, ``time`` repeated n + 1 times, gives it a signature no other
function of the model has (calls are matched to functions by signature, see
modelgen._resolve_call), and makes sure rumoca never folds a call with constant arguments.
"""

from __future__ import annotations

import re
import shutil
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

from ..mosource import _TOKEN_RE, CLASS_KEYWORDS  # one Modelica lexer for the source scanner and this
from ..mosource import PREFIXES as CLASS_PREFIXES
from ..mosource import within_clause
from .cgen import UnsupportedConstruct, cnum

FN_PREFIX = "lgAlgorithm_"
WHILE_LIMIT = 10_000_000  # iterations of one while loop before the FMU stops with an error

SECTION_END = {"equation", "algorithm", "initial", "public", "protected", "annotation", "end", "external"}
RELATIONS = {"<", "<=", ">", ">=", "==", "<>"}
C_FUN1 = {
    "abs": "fabs", "sqrt": "sqrt", "sin": "sin", "cos": "cos", "tan": "tan", "asin": "asin",
    "acos": "acos", "atan": "atan", "sinh": "sinh", "cosh": "cosh", "tanh": "tanh", "exp": "exp",
    "log": "log", "log10": "log10", "floor": "floor", "ceil": "ceil", "sign": "lg_sign",
    "integer": "floor", "Integer": "", "noEvent": "", "Real": "",
}
C_FUN2 = {"min": "fmin", "max": "fmax", "atan2": "atan2", "div": "lg_div", "mod": "lg_mod", "rem": "fmod"}


class AlgorithmError(UnsupportedConstruct):
    """An algorithm section the FMU build cannot translate; the message names class, construct, line."""


# ---------------------------------------------------------------------------------------------
# tokens and syntax tree


@dataclass
class Tok:
    kind: str
    text: str
    start: int
    end: int
    line: int


def tokenize(text: str) -> list[Tok]:
    out, pos, line = [], 0, 1
    while pos < len(text):
        m = _TOKEN_RE.match(text, pos)
        if not m:
            out.append(Tok("op", text[pos], pos, pos + 1, line))
            pos += 1
            continue
        s = m.group(0)
        if m.lastgroup not in ("ws", "lcomment", "bcomment"):
            out.append(Tok(m.lastgroup, s, pos, m.end(), line))
        line += s.count("\n")
        pos = m.end()
    return out


@dataclass
class Node:
    """An expression: kind num | str | bool | ref | call | un | bin | if | array | end."""

    kind: str
    line: int
    start: int  # source offsets of the whole expression (its text is the source slice)
    end: int
    value: object = None  # num: float, str/bool: text, un/bin: operator, call: function name
    parts: list = field(default_factory=list)  # ref: [(name, [subscript Nodes])]
    args: list = field(default_factory=list)  # call/un/bin/array operands; if: [c1, e1, c2, e2, ..., else]
    is_int: bool = False

    def name(self) -> str:
        return ".".join(p for p, _ in self.parts)

    def walk(self):
        yield self
        for a in self.args:
            yield from a.walk()
        for _, subs in self.parts:
            for s in subs:
                yield from s.walk()


@dataclass
class Stmt:
    """kind assign | if | for | while | when | break | assert."""

    kind: str
    line: int
    target: Node | None = None
    expr: Node | None = None
    branches: list = field(default_factory=list)  # if/when: [(cond, [Stmt])]; else as (None, [...])
    var: str = ""
    range: tuple = ()  # for: (start, step or None, stop)
    body: list = field(default_factory=list)
    message: Node | None = None


class Parser:
    def __init__(self, toks: list[Tok], i: int, where):
        self.t, self.i, self.where = toks, i, where

    def peek(self, k=0) -> str:
        j = self.i + k
        return self.t[j].text if j < len(self.t) else ""

    def tok(self) -> Tok:
        return self.t[min(self.i, len(self.t) - 1)]

    def fail(self, what, line=None):
        self.where.fail(what, line if line is not None else self.tok().line)

    def expect(self, s):
        if self.peek() != s:
            self.fail(f"syntax: expected `{s}`, found `{self.peek()}`")
        self.i += 1

    # -- statements ------------------------------------------------------------------------
    def statements(self, stops) -> list[Stmt]:
        out = []
        while self.i < len(self.t) and not self._at_stop(stops):
            out.append(self.statement())
        return out

    def _at_stop(self, stops):
        s = self.peek()
        if s == "end" and self.peek(1) in ("if", "for", "while", "when"):
            return "end" in stops
        if s in stops:
            return True
        return s in SECTION_END and "section" in stops

    def statement(self) -> Stmt:
        t = self.tok()
        s = t.text
        if s == "if":
            st = Stmt("if", t.line)
            self.i += 1
            st.branches.append((self.expression(), self._block_after("then", ("elseif", "else", "end"))))
            while self.peek() == "elseif":
                self.i += 1
                st.branches.append((self.expression(), self._block_after("then", ("elseif", "else", "end"))))
            if self.peek() == "else":
                self.i += 1
                st.branches.append((None, self.statements(("end",))))
            self._end("if")
            return st
        if s == "when":
            st = Stmt("when", t.line)
            self.i += 1
            st.branches.append((self.expression(), self._block_after("then", ("elsewhen", "end"))))
            while self.peek() == "elsewhen":
                self.i += 1
                st.branches.append((self.expression(), self._block_after("then", ("elsewhen", "end"))))
            self._end("when")
            return st
        if s == "for":
            st = Stmt("for", t.line)
            self.i += 1
            if self.tok().kind != "ident":
                self.fail("for statement without a loop variable")
            st.var = self.t[self.i].text
            self.i += 1
            self.expect("in")
            a = self.expression()
            parts = [a]
            while self.peek() == ":":
                self.i += 1
                parts.append(self.expression())
            if self.peek() == ",":
                self.fail("for statement with several iterators (write nested loops)")
            if len(parts) == 2:
                st.range = (parts[0], None, parts[1])
            elif len(parts) == 3:
                st.range = (parts[0], parts[1], parts[2])
            else:
                self.fail("for statement over an array or an implicit range (write `for i in a:b loop`)", t.line)
            st.body = self._block_after("loop", ("end",))
            self._end("for")
            return st
        if s == "while":
            st = Stmt("while", t.line)
            self.i += 1
            st.expr = self.expression()
            st.body = self._block_after("loop", ("end",))
            self._end("while")
            return st
        if s == "break":
            self.i += 1
            self.expect(";")
            return Stmt("break", t.line)
        if s == "return":
            self.fail("return statement (not allowed in a model's algorithm)")
        if s == "(":
            self.fail("assignment of several outputs `(a, b) := f(...)`")
        if s in ("assert", "terminate", "reinit", "print") and self.peek(1) == "(":
            if s != "assert":
                self.fail(f"`{s}()` in an algorithm section (write it in a when-equation)")
            self.i += 1
            self.expect("(")
            st = Stmt("assert", t.line, expr=self.expression())
            if self.peek() == ",":
                self.i += 1
                st.message = self.expression()
            if self.peek() == ",":
                self.fail("assert with an assertion level")
            self.expect(")")
            self._comment()
            self.expect(";")
            return st
        if t.kind != "ident":
            self.fail(f"statement starting with `{s}`")
        target = self.primary()
        if target.kind != "ref":
            if target.kind == "call":
                self.fail(f"call of `{target.value}` as a statement")
            self.fail("statement")
        if self.peek() != ":=":
            self.fail(f"statement (expected `:=` after `{target.name()}`, found `{self.peek()}`)")
        self.i += 1
        st = Stmt("assign", t.line, target=target, expr=self.expression())
        self._comment()
        self.expect(";")
        return st

    def _comment(self):
        while self.tok().kind == "string":
            self.i += 1
            if self.peek() == "+":
                self.i += 1
        if self.peek() == "annotation":
            self.i += 1
            self._skip_group()

    def _skip_group(self):
        depth = 0
        while self.i < len(self.t):
            s = self.peek()
            self.i += 1
            if s in "([{":
                depth += 1
            elif s in ")]}":
                depth -= 1
                if depth == 0:
                    return

    def _block_after(self, kw, stops):
        self.expect(kw)
        return self.statements(stops)

    def _end(self, kw):
        self.expect("end")
        self.expect(kw)
        self._comment()
        self.expect(";")

    # -- expressions ------------------------------------------------------------------------
    def _node(self, kind, t0: Tok, **kw) -> Node:
        end = self.t[self.i - 1].end
        return Node(kind, t0.line, t0.start, end, **kw)

    def expression(self) -> Node:
        t0 = self.tok()
        if self.peek() == "if":
            args = []
            self.i += 1
            args.append(self.expression())
            self.expect("then")
            args.append(self.expression())
            while self.peek() == "elseif":
                self.i += 1
                args.append(self.expression())
                self.expect("then")
                args.append(self.expression())
            self.expect("else")
            args.append(self.expression())
            return self._node("if", t0, args=args)
        return self._or()

    def _binary(self, sub, ops, t0=None):
        t0 = self.tok()
        a = sub()
        while self.peek() in ops:
            op = self.peek()
            self.i += 1
            b = sub()
            a = self._node("bin", t0, value=op, args=[a, b])
        return a

    def _or(self):
        return self._binary(self._and, ("or",))

    def _and(self):
        return self._binary(self._not, ("and",))

    def _not(self):
        t0 = self.tok()
        if self.peek() == "not":
            self.i += 1
            a = self._not()
            return self._node("un", t0, value="not", args=[a])
        return self._relation()

    def _relation(self):
        t0 = self.tok()
        a = self._arith()
        if self.peek() in RELATIONS:
            op = self.peek()
            self.i += 1
            b = self._arith()
            return self._node("bin", t0, value=op, args=[a, b])
        return a

    def _arith(self):
        t0 = self.tok()
        if self.peek() in ("-", "+"):
            op = self.peek()
            self.i += 1
            a = self._term()
            a = self._node("un", t0, value=op, args=[a])
        else:
            a = self._term()
        while self.peek() in ("+", "-", ".+", ".-"):
            op = self.peek()[-1]
            self.i += 1
            b = self._term()
            a = self._node("bin", t0, value=op, args=[a, b])
        return a

    def _term(self):
        t0 = self.tok()
        a = self._factor()
        while self.peek() in ("*", "/", ".*", "./"):
            op = self.peek()[-1]
            self.i += 1
            b = self._factor()
            a = self._node("bin", t0, value=op, args=[a, b])
        return a

    def _factor(self):
        t0 = self.tok()
        a = self.primary()
        if self.peek() in ("^", ".^"):
            self.i += 1
            if self.peek() in ("-", "+"):  # x^-1
                t1 = self.tok()
                op = self.peek()
                self.i += 1
                b = self._node("un", t1, value=op, args=[self.primary()])
            else:
                b = self.primary()
            a = self._node("bin", t0, value="^", args=[a, b])
        return a

    def primary(self) -> Node:
        t0 = self.tok()
        s = t0.text
        if t0.kind == "number":
            self.i += 1
            is_int = not re.search(r"[.eE]", s)
            return self._node("num", t0, value=float(s), is_int=is_int)
        if t0.kind == "string":
            self.i += 1
            while self.tok().kind == "string" or self.peek() == "+" and self.t[self.i + 1].kind == "string":
                self.i += 1
            return self._node("str", t0, value=s)
        if s in ("true", "false"):
            self.i += 1
            return self._node("bool", t0, value=s)
        if s == "(":
            self.i += 1
            e = self.expression()
            if self.peek() == ",":
                self.fail("tuple expression")
            self.expect(")")
            e = Node(e.kind, e.line, t0.start, self.t[self.i - 1].end, e.value, e.parts, e.args, e.is_int)
            return e
        if s == "{":
            self.i += 1
            args = [self.expression()]
            while self.peek() == ",":
                self.i += 1
                args.append(self.expression())
            if self.peek() == "for":
                self.fail("array comprehension")
            self.expect("}")
            return self._node("array", t0, args=args)
        if s == "[":
            self.fail("matrix constructor `[...]`")
        if s == "end":
            self.i += 1
            return self._node("end", t0)
        if t0.kind == "ident" or s == ".":
            if s == ".":
                self.i += 1
            parts = []
            while True:
                if self.tok().kind not in ("ident", "qident"):
                    self.fail("name")
                name = self.t[self.i].text
                self.i += 1
                subs = []
                if self.peek() == "[":
                    self.i += 1
                    subs.append(self._subscript())
                    while self.peek() == ",":
                        self.i += 1
                        subs.append(self._subscript())
                    self.expect("]")
                parts.append((name, subs))
                if self.peek() == "." and self.i + 1 < len(self.t) and self.t[self.i + 1].kind == "ident":
                    self.i += 1
                    continue
                break
            if self.peek() == "(":
                if any(subs for _, subs in parts):
                    self.fail("call of a subscripted name")
                fname = ".".join(p for p, _ in parts)
                self.i += 1
                args = []
                if self.peek() != ")":
                    args.append(self._arg(fname))
                    while self.peek() == ",":
                        self.i += 1
                        args.append(self._arg(fname))
                self.expect(")")
                return self._node("call", t0, value=fname, args=args)
            return self._node("ref", t0, parts=parts)
        self.fail(f"expression starting with `{s}`")

    def _arg(self, fname):
        if self.tok().kind == "ident" and self.peek(1) == "=":
            self.fail(f"named argument in the call of `{fname}`")
        e = self.expression()
        if self.peek() == "for":
            self.fail(f"reduction `{fname}(... for ...)`")
        return e

    def _subscript(self):
        if self.peek() == ":":
            self.fail("slice `:` in a subscript")
        e = self.expression()
        if self.peek() == ":":
            self.fail("range in a subscript")
        return e


# ---------------------------------------------------------------------------------------------
# classes and their algorithm sections in a source file


@dataclass
class Section:
    cls: str  # full name of the model/block
    restriction: str
    file: Path
    line: int
    start: int  # offsets of the section in the file's text (from the `algorithm` keyword)
    end: int
    statements: list
    error: str | None = None  # a construct the build cannot translate (raised if the class is used)


class _Where:
    def __init__(self, cls, file):
        self.cls, self.file = cls, file

    def fail(self, what, line):
        raise AlgorithmError(f"{self.cls}: the algorithm section at {display_path(self.file)}:{line} has "
                             f"{what}, which the FMU build does not support")


def display_path(p: Path) -> str:
    from .. import library

    try:
        return str(Path(p).resolve().relative_to(library.REPO_ROOT))
    except ValueError:
        return str(p)


def scan_file(path: Path, scope: str = "", text: str | None = None) -> list[Section]:
    """The algorithm sections of the models/blocks/classes of a file (functions' are rumoca's);
    ``text``: the file's content when the caller has read it already."""
    if text is None:
        text = path.read_text(encoding="utf-8")
    if "algorithm" not in text:
        return []
    toks = tokenize(text)
    out: list[Section] = []
    stack: list[tuple[str, str]] = []  # (full name, restriction)
    opened = -1
    within, i = within_clause(toks)
    if i:
        scope = within
    while i < len(toks):
        s = toks[i].text
        if s == "end" and i + 2 < len(toks) and toks[i + 2].text == ";" and stack \
                and toks[i + 1].text == stack[-1][0].rsplit(".", 1)[-1]:
            stack.pop()
            i += 3
            continue
        j = i
        while j < len(toks) and toks[j].text in CLASS_PREFIXES:
            j += 1
        # a class starts an element: after `;`, a section keyword, a description or at the top
        starts_element = (i == 0 or toks[i - 1].text in (";", "public", "protected") or toks[i - 1].kind == "string"
                          or i - 1 == opened)
        if j < len(toks) and toks[j].text in CLASS_KEYWORDS and starts_element:
            r = toks[j].text
            k = j + 1
            if r in ("operator", "expandable") and k < len(toks) and toks[k].text in CLASS_KEYWORDS:
                r = toks[k].text
                k += 1
            if k < len(toks) and toks[k].kind == "ident" and k + 1 < len(toks):
                name = toks[k].text
                if toks[k + 1].text == "=" or name == "extends":
                    i = k + 1  # short class definition (or `model extends`): no body of its own here
                    continue
                outer = stack[-1][0] if stack else scope
                stack.append((f"{outer}.{name}" if outer else name, r))
                opened = k  # the class name: an element may follow it directly
                i = k + 1
                continue
        if s == "algorithm" and stack and not (i > 0 and toks[i - 1].text == "initial") \
                and stack[-1][1] in ("model", "block", "class"):
            cls = stack[-1][0]
            where = _Where(cls, path)
            p = Parser(toks, i + 1, where)
            sec = Section(cls, stack[-1][1], path, toks[i].line, toks[i].start, toks[i].end, [])
            try:
                sec.statements = p.statements(("section",))
            except AlgorithmError as exc:
                sec.error = str(exc)
                # skip to the end of the section so that the scan goes on
                depth = 0
                while p.i < len(toks):
                    t = toks[p.i].text
                    if t in ("if", "for", "while", "when") and toks[p.i - 1].text in (
                            ";", "loop", "algorithm", "then", "else"):  # a statement, not an if-expression
                        depth += 1
                    elif t == "end" and p.i + 1 < len(toks) and toks[p.i + 1].text in ("if", "for", "while", "when"):
                        depth -= 1
                    elif depth <= 0 and t in SECTION_END:
                        break
                    p.i += 1
            sec.end = toks[p.i - 1].end if p.i > i + 1 else toks[i].end
            out.append(sec)
            i = p.i
            continue
        i += 1
    return out


# ---------------------------------------------------------------------------------------------
# the class's declarations (types of the names a section reads and writes)


class Scope:
    """Declarations seen from a class (mosource), to type the names an algorithm section uses."""

    def __init__(self, classes: dict, cls_name: str):
        self.classes = classes
        self.cls = classes.get(cls_name)

    def _comps(self, cls):
        from .. import mosource

        out = {}
        if cls is None:
            return out
        for c in reversed([cls, *mosource.ancestors(self.classes, cls)]):
            for comp in c.components:
                out[comp.name] = (comp, c)
        return out

    def component(self, path: list[str]):
        """(Component, its type: builtin name or ClassDef or None) of a dotted component path."""
        from .. import library

        cls = self.cls
        comp = t = None
        for part in path:
            if cls is None or isinstance(cls, str):
                return None
            hit = self._comps(cls).get(part)
            if hit is None:
                return None
            comp, owner = hit
            t = library._resolve_type(self.classes, comp.type_name, owner.name)
            cls = t
        return comp, t

    def enum_literal(self, name: str):
        """Ordinal (1-based) of an enumeration literal `Type.lit`, or None."""
        from .. import mosource

        if "." not in name or self.cls is None:
            return None
        tname, lit = name.rsplit(".", 1)
        t = mosource.resolve(self.classes, tname, self.cls.name)
        seen = 0
        while t is not None and t.short and t.short_base != "enumeration" and seen < 10:
            t = mosource.resolve(self.classes, t.short_base, t.scope)
            seen += 1
        if t is not None and t.enumeration and lit in t.enumeration:
            return t.enumeration.index(lit) + 1
        return None


def _kind(t) -> str:
    """real | integer | boolean | enum | string | other of a resolved type."""
    if t in ("Real", "Integer", "Boolean", "String"):
        return t.lower()
    if t is None:
        return "real"
    if getattr(t, "short_base", "") == "enumeration":
        return "enum"
    return "other"


def _start_of(comp) -> str | None:
    """The text of the start modifier of a declaration, or None."""
    mod = comp.modification or ""
    m = re.search(r"(?<![\w.])start\s*=", mod)
    if not m:
        return None
    i, depth = m.end(), 0
    j = i
    while j < len(mod):
        ch = mod[j]
        if ch in "([{":
            depth += 1
        elif ch in ")]}":
            if depth == 0:
                break
            depth -= 1
        elif ch == "," and depth == 0:
            break
        j += 1
    return mod[i:j].strip() or None


# ---------------------------------------------------------------------------------------------
# the plan of one section: its inputs, outputs, hoisted conditions, C and Modelica text


@dataclass
class Output:
    name: str  # the variable (dotted path)
    kind: str  # real | integer | boolean
    whens: set = field(default_factory=set)  # the when statements (indices) that assign it
    outside: bool = False  # assigned outside when statements
    start: str = "0"  # Modelica text of its start value
    local: str = ""  # C local

    @property
    def in_when(self) -> bool:
        return bool(self.whens)


@dataclass
class Arg:
    text: str  # Modelica expression passed in the call (class scope)
    rank: int = 0


@dataclass
class Mode:
    """One generated function: the continuous part of a section (when = None: no when statement
    fires), or when statement ``when`` (its call sits in a when-equation of the same conditions,
    one branch per elsewhen, the branch number its last argument)."""

    fname: str
    when: int | None
    outputs: list  # Output
    args: list  # Arg
    init_arg: dict  # output/variable name -> argument index of its value at the start
    status: bool = False  # its last result is the status (0, or the code of a failed assert...)


class Plan:
    """One algorithm section taken over by the build."""

    def __init__(self, sec: Section, first_index: int, classes: dict, text: str):
        self.sec = sec
        self.text = text  # the file's source
        self.where = _Where(sec.cls, sec.file)
        self.scope = Scope(classes, sec.cls)
        self.prefix = f"lgAlg{first_index}_"
        self.outputs: dict[str, Output] = {}
        self.shared: list[Arg] = []  # the section's inputs, after the tag (argument 0)
        self.arg_of: dict[str, int] = {}  # key -> argument index (1-based: 0 is the tag)
        self.status_codes: list[tuple[int, str]] = []
        self.needs_status = False
        self.whens: list[Stmt] = []
        if sec.error:
            raise AlgorithmError(sec.error)
        self._collect_outputs(sec.statements, None, ())
        self._collect_inputs(sec.statements, (), False)
        for o in self.outputs.values():
            if o.outside and o.in_when:
                self.fail(f"`{o.name}` assigned both inside and outside a when statement", sec.line)
            if len(o.whens) > 1:
                self.fail(f"`{o.name}` assigned in two when statements", sec.line)
        # one function for the continuous part, and (rumoca takes no tuple call in a
        # when-equation) one per variable a when statement sets, and for its status
        self.modes = []
        if self.needs_status or any(not o.in_when for o in self.outputs.values()):
            self.modes.append(self._mode(first_index, None, [o for o in self.outputs.values() if not o.in_when],
                                         self.needs_status))
        for i in range(len(self.whens)):
            for o in self.outputs.values():
                if i in o.whens:
                    self.modes.append(self._mode(first_index + len(self.modes), i, [o], False))
            if self.needs_status:
                self.modes.append(self._mode(first_index + len(self.modes), i, [], True))

    def fail(self, what, line):
        self.where.fail(what, line)

    # -- analysis ------------------------------------------------------------------------------
    def _collect_outputs(self, stmts, when, iters):
        for st in stmts:
            if st.kind == "assign":
                t = st.target
                if any(subs for _, subs in t.parts):
                    self.fail(f"an assignment to an array element `{self.text[t.start:t.end]}`", st.line)
                name = t.name()
                if name in iters:
                    self.fail(f"an assignment to the loop variable `{name}`", st.line)
                hit = self.scope.component(name.split("."))
                if hit is None:
                    self.fail(f"an assignment to `{name}`, which is not declared in the class", st.line)
                comp, typ = hit
                kind = _kind(typ)
                if kind not in ("real", "integer", "boolean"):
                    self.fail(f"an assignment to `{name}` of type {comp.type_name}", st.line)
                if self._is_array_decl(comp):
                    self.fail(f"an assignment to the array `{name}`", st.line)
                if "parameter" in comp.prefixes or "constant" in comp.prefixes:
                    self.fail(f"an assignment to the parameter `{name}`", st.line)
                o = self.outputs.get(name)
                if o is None:
                    o = self.outputs[name] = Output(name, kind, start=_start_of(comp) or
                                                    ("false" if kind == "boolean" else "0"))
                if when is None:
                    o.outside = True
                else:
                    o.whens.add(when)
            elif st.kind == "when":
                if when is not None:
                    self.fail("a when statement inside another when statement", st.line)
                if iters:
                    self.fail("a when statement inside a loop", st.line)
                st.var = str(len(self.whens))
                self.whens.append(st)
                for _, body in st.branches:
                    self._collect_outputs(body, int(st.var), iters)
            elif st.kind == "if":
                for _, body in st.branches:
                    if any(s.kind == "when" for s in body):
                        self.fail("a when statement inside an if statement", st.line)
                    self._collect_outputs(body, when, iters)
            elif st.kind in ("for", "while"):
                if any(s.kind == "when" for s in st.body):
                    self.fail(f"a when statement inside a {st.kind} loop", st.line)
                self._collect_outputs(st.body, when, iters + ((st.var,) if st.kind == "for" else ()))

    def _is_array_decl(self, comp) -> bool:
        """Declared with array dimensions (mosource drops them: look at the declaration's line)."""
        owner = self.scope.cls
        for c in self.scope.classes.values():
            if comp in c.components:
                owner = c
                break
        try:
            text = Path(owner.file).read_text(encoding="utf-8").splitlines()[comp.line - 1]
        except (OSError, IndexError, AttributeError):
            return False
        return re.search(rf"(\]\s*{re.escape(comp.name)}\b|\b{re.escape(comp.name)}\s*\[)", text) is not None

    def _add_arg(self, key, text, rank=0) -> int:
        if key in self.arg_of:
            a = self.shared[self.arg_of[key] - 1]
            a.rank = max(a.rank, rank)
            return self.arg_of[key]
        self.shared.append(Arg(text, rank))
        self.arg_of[key] = len(self.shared)
        return self.arg_of[key]

    def _reads_local(self, node: Node, iters) -> str | None:
        """The first assigned variable or loop index an expression reads (outside pre()), or None."""
        stack = [(node, False)]
        while stack:
            n, in_pre = stack.pop()
            if n.kind == "ref":
                nm = n.name()
                if nm in iters or (nm in self.outputs and not in_pre):
                    return nm
            if n.kind == "call" and n.value == "pre":
                for a in n.args:
                    stack.append((a, True))
                continue
            for a in n.args:
                stack.append((a, in_pre))
            for _, subs in n.parts:
                for s in subs:
                    stack.append((s, in_pre))
        return None

    def _collect_inputs(self, stmts, iters, no_event):
        for st in stmts:
            if st.kind == "assign":
                self._expr_inputs(st.expr, iters, no_event)
            elif st.kind == "assert":
                self._expr_inputs(st.expr, iters, no_event)
                msg = '"assertion failed"'
                if st.message is not None:
                    bad = self._reads_local(st.message, iters)
                    if bad:
                        self.fail(f"an assert message that reads `{bad}`, which the algorithm computes", st.line)
                    msg = self.text[st.message.start:st.message.end]
                code = len(self.status_codes) + 2
                self.status_codes.append((code, msg))
                st.var = str(code)
                self.needs_status = True
            elif st.kind == "if":
                for c, body in st.branches:
                    if c is not None:
                        self._expr_inputs(c, iters, no_event)
                    self._collect_inputs(body, iters, no_event)
            elif st.kind == "for":
                for e in st.range:
                    if e is not None:
                        self._expr_inputs(e, iters, no_event)
                self._collect_inputs(st.body, iters + (st.var,), no_event)
            elif st.kind == "while":
                self.needs_status = True
                self._expr_inputs(st.expr, iters, True)
                self._collect_inputs(st.body, iters, True)
            elif st.kind == "when":
                for c, body in st.branches:
                    bad = self._reads_local(c, iters)
                    if bad:
                        self.fail(f"a when condition that reads `{bad}`, which the same algorithm assigns", st.line)
                    self._collect_inputs(body, iters, no_event)

    def _expr_inputs(self, e: Node, iters, no_event):
        k = e.kind
        if k == "ref":
            nm = e.name()
            for _, subs in e.parts:
                for s in subs:
                    self._expr_inputs(s, iters, no_event)
            if nm in iters or nm in self.outputs or nm == "time":
                if nm in self.outputs and any(subs for _, subs in e.parts):
                    self.fail(f"a subscript on the scalar `{nm}`", e.line)
                return
            if self.scope.enum_literal(nm) is not None:
                return
            subs_parts = [i for i, (_, subs) in enumerate(e.parts) if subs]
            if subs_parts and subs_parts != [len(e.parts) - 1]:
                self.fail(f"a subscripted component path `{self.text[e.start:e.end]}`", e.line)
            if subs_parts:
                self.needs_status = True  # an index out of range stops the FMU (lga_ix)
            self._input(nm, e, len(e.parts[-1][1]) if subs_parts else 0)
            return
        if k == "call":
            f = e.value
            if f == "pre":
                if len(e.args) != 1 or e.args[0].kind != "ref" or any(s for _, s in e.args[0].parts):
                    self.fail("pre() of something other than a scalar variable", e.line)
                nm = e.args[0].name()
                o = self.outputs.get(nm)
                kind = self._input_kind(nm) if o is None else o.kind
                txt = f"if pre({nm}) then 1 else 0" if kind == "boolean" else f"pre({nm})"
                if o is not None:
                    txt = self._pre_text(o)
                self._add_arg("pre:" + nm, txt)
                return
            if f in ("edge", "change", "initial", "terminal"):
                bad = self._reads_local(e, iters)
                if bad:
                    self.fail(f"{f}() of `{bad}`, which the same algorithm assigns", e.line)
                txt = self.text[e.start:e.end]
                self._add_arg("expr:" + txt, f"if {txt} then 1 else 0")
                return
            if f == "sample":
                self.fail("sample() outside a when condition", e.line)
            if f == "der":
                if len(e.args) != 1 or e.args[0].kind != "ref":
                    self.fail("der() of an expression", e.line)
                self._add_arg("der:" + e.args[0].name(), self.text[e.start:e.end])
                return
            if f == "size":
                if len(e.args) != 2 or e.args[0].kind != "ref":
                    self.fail("size() without a dimension", e.line)
                self._input(e.args[0].name(), e.args[0], 1)
                return
            if f in ("sum", "product") and len(e.args) == 1 and e.args[0].kind == "ref" \
                    and not any(s for _, s in e.args[0].parts):
                self._input(e.args[0].name(), e.args[0], 1)
                return
            if f == "noEvent":
                for a in e.args:
                    self._expr_inputs(a, iters, True)
                return
            if f == "smooth":
                for a in e.args[1:]:
                    self._expr_inputs(a, iters, no_event)
                return
            if f not in C_FUN1 and f not in C_FUN2:
                self._function_call(e, iters)
                return
            for a in e.args:
                self._expr_inputs(a, iters, no_event)
            return
        if k == "bin" and e.value in RELATIONS and not no_event and self._reads_local(e, iters) is None:
            # an event-generating relation (MLS 8.5): evaluated in the call's arguments, where
            # rumoca makes its zero crossing
            txt = self.text[e.start:e.end]
            self._add_arg("expr:" + txt, f"if {txt} then 1 else 0")
            return
        if k == "str":
            self.fail("a String expression", e.line)
        if k == "array":
            self.fail("an array constructor `{...}`", e.line)
        if k == "end":
            self.fail("`end` in a subscript", e.line)
        for a in e.args:
            self._expr_inputs(a, iters, no_event)

    def _function_call(self, e: Node, iters):
        """A call of a function other than a numeric built-in: evaluated in the call's arguments
        (rumoca translates it there) when it reads no value the section computes."""
        from .. import library, mosource

        f = e.value
        bad = self._reads_local(e, iters)
        if bad:
            self.fail(f"a call of `{f}` on `{bad}`, a value the section computes (the FMU build "
                      "translates Modelica's numeric built-in functions only; call the function in an "
                      "equation, or on values the section does not assign)", e.line)
        fn = mosource.resolve(self.scope.classes, f, self.scope.cls.name) if self.scope.cls else None
        outs = [c for c in (fn.components if fn else []) if "output" in c.prefixes]
        kind = _kind(library._resolve_type(self.scope.classes, outs[0].type_name, fn.name)) if outs else "real"
        if fn is None or fn.restriction != "function" or not outs or kind in ("string", "other") \
                or self._is_array_decl(outs[0]):
            self.fail(f"a call of `{f}` (not a function of a scalar Real, Integer or Boolean result "
                      "that the build can find)", e.line)
        txt = self.text[e.start:e.end]
        self._add_arg("expr:" + txt, f"if {txt} then 1 else 0" if kind == "boolean" else
                      (f"Integer({txt})" if kind == "enum" else txt))

    def _input_kind(self, nm):
        hit = self.scope.component(nm.split("."))
        if hit is None:
            return "real"  # a package constant or a name rumoca resolves: passed as a Real
        return _kind(hit[1])

    def _input(self, nm, e, rank):
        kind = self._input_kind(nm)
        if kind in ("string", "other"):
            self.fail(f"a read of `{nm}` (not a Real, Integer, Boolean or enumeration variable)", e.line)
        if kind in ("boolean", "enum") and rank:
            self.fail(f"a read of the {kind} array `{nm}`", e.line)
        text = {"boolean": f"if {nm} then 1 else 0", "enum": f"Integer({nm})"}.get(kind, nm)
        self._add_arg("val:" + nm, text, rank)

    # -- the generated functions -----------------------------------------------------------------
    def _mode(self, index: int, when: int | None, outs: list, status: bool) -> Mode:
        """Outputs and arguments of one generated function (see :class:`Mode`)."""
        args = [Arg("{" + ", ".join(["time"] * (index + 1)) + "}", 1)] + list(self.shared)
        init_arg = {}
        for o in self.outputs.values():
            if o.in_when and (when is None or when not in o.whens):
                # set by a when statement that does not run in this call: its value now
                text = self._target(o) if o.kind != "boolean" else f"if {o.name} then 1 else 0"
            elif o.kind != "real" or o.in_when:
                text = self._pre_text(o)  # discrete-time (MLS 11.1.2)
            else:
                text = o.start  # continuous-time (MLS 11.1.2)
            init_arg[o.name] = len(args)
            args.append(Arg(text))
        if when is not None:
            args.append(Arg("0"))  # the branch: set in each branch of the when-equation
        return Mode(f"{FN_PREFIX}{index}", when, outs, args, init_arg, status)

    def _pre_text(self, o: Output) -> str:
        """pre() of an assigned variable as a Real argument.  A when statement's Integer or
        Boolean is the integer/threshold of a discrete Real set by the when-equation: its pre is
        that Real's (the when-equation's own target keeps its pre through the event iteration)."""
        if o.kind == "real":
            return f"pre({o.name})"
        if o.in_when:
            return f"pre({self._aux(o)})"
        return f"pre({o.name})" if o.kind == "integer" else f"if pre({o.name}) then 1 else 0"

    def n_functions(self) -> int:
        return len(self.modes)

    def _aux(self, o: Output) -> str:
        return self.prefix + "v_" + o.name.replace(".", "_")

    def _target(self, o: Output) -> str:
        return o.name if o.kind == "real" else self._aux(o)

    def _stand_in(self, m: Mode) -> str:
        n_out = len(m.outputs) + (1 if m.status else 0)
        ins = " ".join(f"input Real a{k}{'[' + ', '.join([':'] * a.rank) + ']' if a.rank else ''};"
                       for k, a in enumerate(m.args))
        reads = " + ".join(f"sum(a{k})" if a.rank else f"a{k}" for k, a in enumerate(m.args))
        return (f"function {m.fname} \"stand-in for the algorithm of {self.sec.cls} (the FMU build "
                f"replaces its body by the translation of the section)\" {ins} "
                + " ".join(f"output Real o{j};" for j in range(n_out))
                + " algorithm " + " ".join(f"o{j} := {reads};" for j in range(n_out))
                + f" end {m.fname};")

    def _call(self, m: Mode, branch: int | None = None) -> str:
        texts = [a.text for a in m.args]
        if branch is not None:
            texts[-1] = str(branch)
        targets = [self._target(o) for o in m.outputs]
        if m.status:
            targets.append(self._status(m))
        lhs = targets[0] if len(targets) == 1 else f"({', '.join(targets)})"
        return f"{lhs} = {m.fname}({', '.join(texts)});"

    def _status(self, m: Mode) -> str:
        return f"{self.prefix}status{'' if m.when is None else m.when + 1}"

    def replacement(self) -> str:
        """The text that takes the section's place in the class (same number of lines)."""
        fns = [self._stand_in(m) for m in self.modes]
        decls, eqs = [], []
        for o in self.outputs.values():
            if o.kind != "real":
                start = o.start if o.kind == "integer" else f"if {o.start} then 1 else 0"
                fixed = ", fixed = true" if o.in_when else ""
                decls.append(f"{'discrete ' if o.in_when else ''}Real {self._aux(o)}(start = {start}{fixed});")
                conv = f"integer({self._aux(o)} + 0.5)" if o.kind == "integer" else f"{self._aux(o)} > 0.5"
                eqs.append(f"{o.name} = {conv};")
        for m in self.modes:
            if m.when is None:
                eqs.insert(0, self._call(m))
        for i, st in enumerate(self.whens):
            ms = [m for m in self.modes if m.when == i]
            parts = []
            for b, (cond, _) in enumerate(st.branches):
                kw = "when" if b == 0 else "elsewhen"
                parts.append(f"{kw} {self.text[cond.start:cond.end]} then " + " ".join(self._call(m, b + 1) for m in ms))
            eqs.append(" ".join(parts) + " end when;")
        if self.needs_status:
            where = f"{self.sec.cls} ({display_path(self.sec.file)}:{self.sec.line})"
            for m in (m for m in self.modes if m.status):
                s = self._status(m)
                decls.append(f"{'discrete ' if m.when is not None else ''}Real {s}"
                             f"{'(start = 0, fixed = true)' if m.when is not None else ''};")
                for code, msg in self.status_codes:
                    eqs.append(f"assert(noEvent(abs({s} - {code}) > 0.5), {msg});")
                eqs.append(f"assert(noEvent(abs({s} - 1) > 0.5), \"{where}: a while loop of the algorithm "
                           f"did not end after {WHILE_LIMIT} iterations\");")
                eqs.append(f"assert(noEvent(abs({s} + 1) > 0.5), \"{where}: an array index of the "
                           "algorithm is out of range\");")
        text = "protected " + " ".join(fns) + " " + " ".join(decls) + " equation " + " ".join(eqs)
        old = self.text[self.sec.start:self.sec.end]
        return text + "\n" * old.count("\n") + " "

    # -- C translation --------------------------------------------------------------------------
    def c_function(self, fname: str, cname: str, dims: list[list[int]]) -> str:
        """The C body of generated function ``fname`` (funcgen's calling convention: scalar
        inputs `double a<k>`, arrays `const double *a<k>`, results `double *o<j>`); ``dims``: the
        dimensions rumoca gives each input."""
        m = next(x for x in self.modes if x.fname == fname)
        self._mode_now, self._dims = m, dims
        params = [f"const double *a{k}" if dims[k] else f"double a{k}" for k in range(len(m.args))]
        n_out = len(m.outputs) + (1 if m.status else 0)
        params += [f"double *o{j}" for j in range(n_out)]
        lines = [f"static void {cname}({', '.join(params)})", "{",
                 "    const double t_ = a0[0];", "    int st_ = 0;", "    (void)t_; (void)st_;"]
        for j, o in enumerate(self.outputs.values()):
            o.local = f"v{j}"
            lines.append(f"    double v{j} = a{m.init_arg[o.name]}; /* {o.name} */")
        self._uses_end = False
        self._iters: dict[str, str] = {}
        self._nloop = 0
        lines += self._stmts(self.sec.statements, "    ")
        if self._uses_end:
            lines.append("lg_end:")
        for j, o in enumerate(m.outputs):
            lines.append(f"    *o{j} = {o.local};")
        if m.status:
            lines.append(f"    *o{len(m.outputs)} = (double)st_;")
        lines.append("    " + " ".join(f"(void)a{k};" for k in range(len(m.args))))
        lines.append("}")
        return "\n".join(lines)

    def _stmts(self, stmts, ind) -> list[str]:
        out = []
        for st in stmts:
            out += self._stmt(st, ind)
        return out

    def _stmt(self, st: Stmt, ind) -> list[str]:
        if st.kind == "assign":
            return [f"{ind}{self.outputs[st.target.name()].local} = {self.c(st.expr)};"]
        if st.kind == "if":
            out = []
            for i, (c, body) in enumerate(st.branches):
                if c is None:
                    out.append(f"{ind}else {{")
                else:
                    out.append(f"{ind}{'if' if i == 0 else 'else if'} (({self.c(c)}) != 0.0) {{")
                out += self._stmts(body, ind + "    ")
                out.append(f"{ind}}}")
            return out
        if st.kind == "for":
            self._nloop += 1
            n = self._nloop
            a, s, b = st.range
            var = f"i{n}_{re.sub(r'[^A-Za-z0-9_]', '_', st.var)}"
            saved = self._iters.get(st.var)
            out = [f"{ind}{{ const double lo{n} = {self.c(a)}, st{n} = {self.c(s) if s is not None else '1.0'}, "
                   f"hi{n} = {self.c(b)};",
                   f"{ind}  const long n{n} = st{n} == 0.0 ? 0 : (long)floor((hi{n} - lo{n}) / st{n} + 1e-12) + 1;",
                   f"{ind}  long k{n};",
                   f"{ind}  for (k{n} = 0; k{n} < n{n}; ++k{n}) {{",
                   f"{ind}    const double {var} = lo{n} + (double)k{n} * st{n};"]
            self._iters[st.var] = var
            out += self._stmts(st.body, ind + "    ")
            out += [f"{ind}  }}", f"{ind}}}"]
            if saved is None:
                del self._iters[st.var]
            else:
                self._iters[st.var] = saved
            return out
        if st.kind == "while":
            self._nloop += 1
            n = self._nloop
            self._uses_end = True
            out = [f"{ind}{{ long w{n} = 0;",
                   f"{ind}  while (({self.c(st.expr)}) != 0.0) {{",
                   f"{ind}    if (++w{n} > {WHILE_LIMIT}L) {{ st_ = 1; goto lg_end; }}"]
            out += self._stmts(st.body, ind + "    ")
            out += [f"{ind}  }}", f"{ind}}}"]
            return out
        if st.kind == "break":
            return [f"{ind}break;"]
        if st.kind == "assert":
            self._uses_end = True
            return [f"{ind}if (!(({self.c(st.expr)}) != 0.0)) {{ st_ = {st.var}; goto lg_end; }}"]
        if st.kind == "when":
            m = self._mode_now
            if m.when != int(st.var):
                return [f"{ind}/* when statement (line {st.line}): runs in {FN_PREFIX}* of its when-equation */"]
            out = []
            branch = f"a{len(m.args) - 1}"
            for i, (_, body) in enumerate(st.branches):
                out.append(f"{ind}{'if' if i == 0 else 'else if'} ({branch} == {i + 1}.0) {{")
                out += self._stmts(body, ind + "    ")
                out.append(f"{ind}}}")
            return out
        raise AssertionError(st.kind)

    def c(self, e: Node) -> str:
        k = e.kind
        if k == "num":
            return cnum(e.value)
        if k == "bool":
            return "1.0" if e.value == "true" else "0.0"
        if k == "ref":
            nm = e.name()
            if nm in self._iters:
                return self._iters[nm]
            if nm in self.outputs:
                return self.outputs[nm].local
            if nm == "time":
                return "t_"
            if "val:" + nm not in self.arg_of:
                return cnum(float(self.scope.enum_literal(nm)))
            a = self.arg_of["val:" + nm]
            subs = e.parts[-1][1]
            dims = self._dims[a]
            if not subs:
                if dims:
                    self.where.fail(f"a read of the array `{nm}` without subscripts", e.line)
                return f"a{a}"
            if len(subs) != len(dims):
                self.where.fail(f"`{nm}` read with {len(subs)} subscripts (it has {len(dims)} dimensions)", e.line)
            idx = "0"
            for s, d in zip(subs, dims):
                idx = f"({idx}) * {d} + lga_ix({self.c(s)}, {d}, &st_)"
            return f"a{a}[{idx}]"
        if k == "call":
            f = e.value
            if f == "pre":
                return f"a{self.arg_of['pre:' + e.args[0].name()]}"
            if f in ("edge", "change", "initial", "terminal"):
                return f"a{self.arg_of['expr:' + self.text[e.start:e.end]]}"
            if f == "der":
                return f"a{self.arg_of['der:' + e.args[0].name()]}"
            if f == "size":
                d = self._dims[self.arg_of["val:" + e.args[0].name()]]
                if e.args[1].kind != "num" or not 1 <= int(e.args[1].value) <= len(d):
                    self.where.fail("size() with a dimension that is not a literal within range", e.line)
                return cnum(float(d[int(e.args[1].value) - 1]))
            if f in ("sum", "product") and len(e.args) == 1 and e.args[0].kind == "ref":
                a = self.arg_of["val:" + e.args[0].name()]
                n = 1
                for d in self._dims[a]:
                    n *= d
                return f"lga_{f}(a{a}, {n})"
            if f == "smooth":
                return self.c(e.args[1])
            if f in C_FUN1:
                if len(e.args) != 1:
                    self.where.fail(f"`{f}` with {len(e.args)} arguments", e.line)
                return f"{C_FUN1[f]}({self.c(e.args[0])})"
            if f in C_FUN2:
                if len(e.args) != 2:
                    self.where.fail(f"`{f}` with {len(e.args)} arguments", e.line)
                return f"{C_FUN2[f]}({self.c(e.args[0])}, {self.c(e.args[1])})"
            return f"a{self.arg_of['expr:' + self.text[e.start:e.end]]}"  # see _function_call
        if k == "un":
            a = self.c(e.args[0])
            return {"not": f"(double)(({a}) == 0.0)", "-": f"(-{a})", "+": f"({a})"}[e.value]
        if k == "bin":
            op = e.value
            key = "expr:" + self.text[e.start:e.end]
            if op in RELATIONS and key in self.arg_of and self._reads_local(e, tuple(self._iters)) is None:
                return f"a{self.arg_of[key]}"
            a, b = self.c(e.args[0]), self.c(e.args[1])
            if op in ("+", "-", "*", "/"):
                return f"({a} {op} {b})"
            if op == "^":
                return f"lg_pow({a}, {b})"
            if op in RELATIONS:
                return f"(double)({a} { {'<>': '!=', '==': '=='}.get(op, op)} {b})"
            if op == "and":
                return f"(double)(({a}) != 0.0 && ({b}) != 0.0)"
            if op == "or":
                return f"(double)(({a}) != 0.0 || ({b}) != 0.0)"
        if k == "if":
            args = e.args
            out = self.c(args[-1])
            for i in range(len(args) - 3, -1, -2):
                out = f"((({self.c(args[i])}) != 0.0) ? {self.c(args[i + 1])} : {out})"
            return out
        self.where.fail(f"the expression `{self.text[e.start:e.end]}`", e.line)


C_HELPERS = """
/* algorithm sections (landinggear.fmu.algorithms): a 1-based index checked against its extent
   (st = -1 when out of range: the model's assert on the status then stops the FMU), sum, product */
static inline int lga_ix(double i, int n, int *st) { int k = (int)i - 1; if (k < 0 || k >= n || (double)(k + 1) != i) { *st = -1; return 0; } return k; }
static inline double lga_sum(const double *a, int n) { double s = 0.0; int i; for (i = 0; i < n; ++i) s += a[i]; return s; }
static inline double lga_product(const double *a, int n) { double s = 1.0; int i; for (i = 0; i < n; ++i) s *= a[i]; return s; }
"""


# ---------------------------------------------------------------------------------------------
# which classes a model uses, and the prepared source tree


def _used_classes(classes: dict, model: str) -> set:
    """Full names of the classes a model instantiates (components, transitively) or extends."""
    from .. import library, mosource

    seen, todo = set(), [model]
    while todo:
        name = todo.pop()
        if name in seen:
            continue
        seen.add(name)
        cls = classes.get(name)
        if cls is None:
            continue
        for c in [cls, *mosource.ancestors(classes, cls)]:
            todo.append(c.name)
            for comp in c.components:
                t = library._resolve_type(classes, comp.type_name, c.name)
                if t is not None and not isinstance(t, str):
                    todo.append(t.name)
            # a redeclared/replaceable choice may name other classes in the modification
            for comp in c.components:
                for m in re.finditer(r"\b([A-Z][\w.]*)\b", comp.modification or ""):
                    t = mosource.resolve(classes, m.group(1), c.name)
                    if t is not None and t.restriction in ("model", "block", "class"):
                        todo.append(t.name)
    return seen


def _scan_tree(root: Path) -> list[Section]:
    out = []
    for path in sorted(root.rglob("*.mo")):
        rel = path.relative_to(root.parent).with_suffix("")
        parts = list(rel.parts)
        if parts[-1] == "package":
            parts = parts[:-1]
        out += scan_file(path, ".".join(parts[:-1]))
    return out


_SCAN: dict = {}


def library_sections() -> list[Section]:
    """The algorithm sections of the library's models and blocks (cached per library version)."""
    from .. import library

    stamp = library.library_stamp()
    if stamp not in _SCAN:
        _SCAN.clear()
        _SCAN[stamp] = _scan_tree(library.LIBRARY_DIR)
    return _SCAN[stamp]


def _plans(sections: list[Section], classes: dict, first_index: int):
    """Plans of the sections (generated functions numbered from ``first_index``), and the
    message of each class whose section cannot be translated (that section stays as written)."""
    plans, errors, index, texts = [], {}, first_index, {}
    for sec in sections:
        if sec.file not in texts:
            texts[sec.file] = sec.file.read_text(encoding="utf-8")
        try:
            p = Plan(sec, index, classes, texts[sec.file])
        except AlgorithmError as exc:
            errors.setdefault(sec.cls, str(exc))
            continue
        index += p.n_functions()
        plans.append(p)
    return plans, errors, index


@dataclass
class _Tree:
    """The library with its algorithm sections rewritten, in a temporary directory (one per
    library version and process: every model that uses such a class loads from it)."""

    tmp: object
    root: Path
    plans: list
    errors: dict
    next_index: int
    session: object


_TREE: dict = {}


def _library_tree(classes: dict) -> _Tree:
    import rumoca

    from .. import library

    stamp = library.library_stamp()
    if stamp not in _TREE:
        _TREE.clear()
        plans, errors, nxt = _plans(_scan_tree(library.LIBRARY_DIR), classes, 1)
        tmp = tempfile.TemporaryDirectory(prefix="lgalg_")
        root = Path(tmp.name) / "modelica"
        shutil.copytree(library.MODELICA_ROOT, root, ignore=shutil.ignore_patterns("__pycache__"))
        by_file: dict = {}
        for p in plans:
            by_file.setdefault(p.sec.file, []).append(p)
        for f, ps in by_file.items():
            (root / f.relative_to(library.MODELICA_ROOT)).write_text(_rewrite(ps[0].text, ps), encoding="utf-8")
        _TREE[stamp] = _Tree(tmp, root, plans, errors, nxt, rumoca.Session([str(root)]))
    return _TREE[stamp]


@dataclass
class Prepared:
    model: object  # the rumoca Model
    plans: dict  # generated function name -> Plan
    tmp: object = None  # a TemporaryDirectory of this load only (a user's rewritten file)

    def cleanup(self):
        if self.tmp is not None:
            self.tmp.cleanup()
            self.tmp = None


def _rewrite(text: str, plans: list[Plan]) -> str:
    for p in sorted(plans, key=lambda p: -p.sec.start):
        text = text[:p.sec.start] + p.replacement() + text[p.sec.end:]
    return text


def load(model: str, file: Path | str | None = None) -> Prepared:
    """The rumoca Model of ``model`` for the FMU build, with the algorithm sections of the classes
    it uses taken over (their plans by generated function name).  A model that uses none is
    loaded as it stands (:func:`landinggear.library.load`); a section the build cannot translate
    fails here with its class, construct and line."""
    import rumoca

    from .. import library, mosource

    classes = dict(library.parsed_classes())
    user_sections = []
    if file is not None:
        file = Path(file).resolve()
        for c in mosource.parse_file(file, ""):
            classes[c.name] = c
        user_sections = scan_file(file)
    used = _used_classes(classes, model)
    if not any(s.cls in used for s in library_sections() + user_sections):
        return Prepared(library.load(model, file=file), {})
    tree = _library_tree(dict(library.parsed_classes()))
    user_plans, user_errors, _ = _plans(user_sections, classes, tree.next_index)
    for cls, msg in list(tree.errors.items()) + list(user_errors.items()):
        if cls in used:
            raise AlgorithmError(msg)
    plans = {m.fname: p for p in tree.plans + user_plans for m in p.modes}
    try:
        if file is None:
            return Prepared(tree.session.load(str(tree.root / "LandingGear" / "package.mo"), model=model), plans)
        tmp = tempfile.TemporaryDirectory(prefix="lgalg_user_")
        copy = Path(tmp.name) / file.name
        copy.write_text(_rewrite(file.read_text(encoding="utf-8"), user_plans) if user_plans
                        else file.read_text(encoding="utf-8"), encoding="utf-8")
        try:
            m = rumoca.Session([str(tree.root), tmp.name]).load(str(copy), model=model)
        except BaseException:
            tmp.cleanup()
            raise
        return Prepared(m, plans, tmp)
    except rumoca.RumocaError as exc:
        raise library.LibraryError(f"{model}: {library.format_rumoca_error(exc)}") from exc
