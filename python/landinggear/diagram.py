"""Diagram geometry from the graphical annotations, with the specification's placement semantics.

MLS 3.5 section 18.3 (``Placement``): a component's ``transformation(origin, extent, rotation)`` maps the
coordinate system of the component class's Icon layer onto ``extent`` (a first corner right of the
second flips the icon horizontally, a first corner above the second flips it vertically), then
rotates the result by ``rotation`` degrees counter-clockwise about the point {0,0} of the extent's
frame, and finally moves that point to ``origin`` (default {0,0}). A component placed with
``extent={{-10,60},{10,80}}, rotation=-90`` and no ``origin`` therefore turns about the diagram's
{0,0} and lands at (70, 0).

A connector of a component sits where its ``iconTransformation`` (else its ``transformation``)
puts the centre of its extent in the component class's Icon layer, carried into the enclosing diagram
by the component's own transformation. A connector of the class itself sits at the centre of its
``transformation`` in the Diagram layer. From these positions :func:`diagram_problems` finds line ends
off their connector, overlapping placements, components and line points outside the coordinate system
(the class's own boundary connectors excepted), lines that run through a component they do not
connect, lines of different connection sets drawn on top of each other and name labels covered by
another component; :func:`rotation_problems` finds rotated placements without ``origin``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from . import mosource

DEFAULT_EXTENT = ((-100.0, -100.0), (100.0, 100.0))
END_TOLERANCE = 2.0  # a line end further than this from its connector's centre is off the connector
OVERLAP_FRACTION = 0.2  # share of the smaller box two placements may cover of each other


# --- a small reader of annotation modifications -------------------------------------------------

class _Ann:
    """Recursive-descent reader: ``(a(b=1, c={1,2}), d=-3)`` -> ``{"a": {"b": 1.0, "c": [1.0, 2.0]}, "d": -3.0}``.

    Expressions other than numbers, arrays, strings, names and calls are kept as ``None``.
    """

    def __init__(self, text: str):
        self.toks = mosource.tokenize(text)
        self.i = 0

    def text(self) -> str:
        return self.toks[self.i].text if self.i < len(self.toks) else ""

    def take(self) -> str:
        t = self.text()
        self.i += 1
        return t

    def modification(self) -> dict:
        out: dict = {}
        if self.text() != "(":
            return out
        self.take()
        while self.text() not in (")", ""):
            while self.text() in mosource.COMPONENT_PREFIXES:
                self.take()
            name = self.take()
            while self.text() == ".":
                self.take()
                name += "." + self.take()
            value: object = None
            if self.text() == "(":
                value = self.modification()
            if self.text() == "=":
                self.take()
                value = self.expression()
            out[name] = value
            if self.text() == ",":
                self.take()
        self.take()
        return out

    def expression(self):
        value = self.term()
        while self.text() in ("+", "-"):
            op = self.take()
            rhs = self.term()
            value = _arith(op, value, rhs)
        return value

    def term(self):
        value = self.factor()
        while self.text() in ("*", "/"):
            op = self.take()
            rhs = self.factor()
            value = _arith(op, value, rhs)
        return value

    def factor(self):
        t = self.text()
        if t == "-":
            self.take()
            v = self.factor()
            return -v if isinstance(v, float) else None
        if t == "+":
            self.take()
            return self.factor()
        if t == "(":
            self.take()
            v = self.expression()
            self.take()  # ')'
            return v
        if t == "{":
            self.take()
            items = []
            while self.text() not in ("}", ""):
                items.append(self.expression())
                if self.text() == ",":
                    self.take()
            self.take()
            return items
        tok = self.toks[self.i] if self.i < len(self.toks) else None
        if tok is None:
            return None
        self.take()
        if tok.kind == "number":
            return float(tok.text)
        if tok.kind == "string":
            return tok.text[1:-1]
        name = tok.text
        while self.text() == ".":
            self.take()
            name += "." + self.take()
        if self.text() == "(":
            args = self.modification()
            args["__call__"] = name
            return args
        if name in ("true", "false"):
            return name == "true"
        return name


def _arith(op, a, b):
    if not isinstance(a, float) or not isinstance(b, float):
        return None
    if op == "+":
        return a + b
    if op == "-":
        return a - b
    if op == "*":
        return a * b
    return a / b if b else None


def read_annotation(text: str) -> dict:
    """The annotation's modification as nested dicts (``text`` starts with its opening parenthesis)."""
    try:
        return _Ann(text or "").modification()
    except (IndexError, AttributeError, TypeError):
        return {}


# --- placement transformation (MLS 18.3) ----------------------------------------------------------

Point = tuple[float, float]
Box = tuple[Point, Point]


def _extent(value) -> Box | None:
    try:
        (x1, y1), (x2, y2) = value
        return (float(x1), float(y1)), (float(x2), float(y2))
    except (TypeError, ValueError):
        return None


@dataclass
class Transformation:
    extent: Box
    origin: Point = (0.0, 0.0)
    rotation: float = 0.0
    has_origin: bool = False

    @classmethod
    def from_annotation(cls, t: dict | None) -> "Transformation | None":
        if not isinstance(t, dict):
            return None
        ext = _extent(t.get("extent"))
        if ext is None:
            return None
        origin = t.get("origin")
        has_origin = isinstance(origin, list) and len(origin) == 2 and all(isinstance(v, float) for v in origin)
        rot = t.get("rotation")
        return cls(ext, tuple(origin) if has_origin else (0.0, 0.0),
                   float(rot) if isinstance(rot, float) else 0.0, has_origin)

    def apply(self, p: Point, frame: Box = DEFAULT_EXTENT) -> Point:
        """Point ``p`` of the placed class's coordinate system ``frame`` in the enclosing diagram."""
        (fx1, fy1), (fx2, fy2) = frame
        (x1, y1), (x2, y2) = self.extent
        # map the frame's lower-left/upper-right onto the extent's first/second corner
        flo_x, fhi_x = min(fx1, fx2), max(fx1, fx2)
        flo_y, fhi_y = min(fy1, fy2), max(fy1, fy2)
        u = x1 + (p[0] - flo_x) / (fhi_x - flo_x) * (x2 - x1)
        v = y1 + (p[1] - flo_y) / (fhi_y - flo_y) * (y2 - y1)
        a = math.radians(self.rotation)
        c, s = math.cos(a), math.sin(a)
        return (self.origin[0] + c * u - s * v, self.origin[1] + s * u + c * v)

    def centre(self) -> Point:
        """The centre of the placed extent: where a connector placed with this transformation sits."""
        (x1, y1), (x2, y2) = self.extent
        return _rotate_about(((x1 + x2) / 2, (y1 + y2) / 2), self.rotation, self.origin)

    def box(self, frame: Box = DEFAULT_EXTENT) -> Box:
        """Axis-aligned bounding box of the placed frame."""
        return _map_box(self, frame, frame)


def _rotate_about(p: Point, degrees: float, origin: Point) -> Point:
    a = math.radians(degrees)
    c, s = math.cos(a), math.sin(a)
    return (origin[0] + c * p[0] - s * p[1], origin[1] + s * p[0] + c * p[1])


def _map_box(t: Transformation, box: Box, frame: Box) -> Box:
    """Axis-aligned bounding box of ``box`` (in the placed class's frame) in the enclosing diagram."""
    (x1, y1), (x2, y2) = box
    pts = [t.apply(q, frame) for q in ((x1, y1), (x2, y1), (x2, y2), (x1, y2))]
    xs, ys = [q[0] for q in pts], [q[1] for q in pts]
    return (min(xs), min(ys)), (max(xs), max(ys))


# --- the library's classes as the diagram sees them -----------------------------------------------

@dataclass
class Placed:
    """A component drawn in a diagram."""
    name: str
    cls: mosource.ClassDef | None  # its class, if resolved
    transformation: Transformation
    line: int
    owner: str  # class that declares it
    is_connector: bool


class Geometry:
    def __init__(self, classes: dict[str, mosource.ClassDef]):
        self.classes = classes
        self._ann: dict[str, dict] = {}

    def annotation(self, text: str) -> dict:
        if text not in self._ann:
            self._ann[text] = read_annotation(text)
        return self._ann[text]

    def chain(self, cls: mosource.ClassDef) -> list[mosource.ClassDef]:
        return [cls, *mosource.ancestors(self.classes, cls)]

    def frame(self, cls: mosource.ClassDef | None, layer: str) -> Box:
        """The coordinate-system extent of a layer (own, else inherited, else the default)."""
        if cls is None:
            return DEFAULT_EXTENT
        for c in self.chain(cls):
            lay = self.annotation(c.annotation).get(layer)
            if isinstance(lay, dict):
                cs = lay.get("coordinateSystem")
                if isinstance(cs, dict) and _extent(cs.get("extent")) is not None:
                    return _extent(cs.get("extent"))
        return DEFAULT_EXTENT

    def components(self, cls: mosource.ClassDef) -> list[tuple[mosource.Component, mosource.ClassDef]]:
        """Own and inherited components, each with the class that declares it."""
        out, seen = [], set()
        for c in self.chain(cls):
            for comp in c.components:
                if comp.name not in seen:
                    seen.add(comp.name)
                    out.append((comp, c))
        return out

    def resolve(self, comp: mosource.Component, owner: mosource.ClassDef) -> mosource.ClassDef | None:
        return mosource.resolve(self.classes, comp.type_name, owner.name)

    def is_connector(self, cls: mosource.ClassDef | None) -> bool:
        seen = 0
        while cls is not None and seen < 10:
            if cls.restriction == "connector":
                return True
            if not cls.short:
                return False
            cls = mosource.resolve(self.classes, cls.short_base, cls.scope)
            seen += 1
        return False

    def placed(self, cls: mosource.ClassDef, icon: bool = False) -> list[Placed]:
        """Components with a Placement in the Diagram layer (``icon``: their Icon-layer placement)."""
        out = []
        for comp, owner in self.components(cls):
            pl = self.annotation(comp.annotation).get("Placement")
            if not isinstance(pl, dict):
                continue
            t = None
            if icon:
                t = Transformation.from_annotation(pl.get("iconTransformation"))
            if t is None:
                t = Transformation.from_annotation(pl.get("transformation"))
            if t is None:
                continue
            k = self.resolve(comp, owner)
            out.append(Placed(comp.name, k, t, comp.line, owner.name, self.is_connector(k)))
        return out

    def box(self, p: Placed) -> Box:
        return p.transformation.box(self.frame(p.cls, "Icon"))

    def name_label(self, p: Placed) -> Box | None:
        """Where the ``%name`` text of the placed component's icon lands (own or inherited Icon)."""
        if p.cls is None:
            return None
        for c in self.chain(p.cls):
            icon = self.annotation(c.annotation).get("Icon")
            graphics = icon.get("graphics") if isinstance(icon, dict) else None
            for g in graphics if isinstance(graphics, list) else []:
                if isinstance(g, dict) and g.get("__call__") == "Text" and "%name" in str(g.get("textString")):
                    ext = _extent(g.get("extent"))
                    if ext is not None:
                        return _map_box(p.transformation, ext, self.frame(p.cls, "Icon"))
        return None

    def connector_position(self, cls: mosource.ClassDef, ref: str, placed: dict[str, Placed]) -> Point | None:
        """Where connector ``ref`` of a connect equation of ``cls`` sits in its diagram."""
        parts = [s.split("[")[0] for s in ref.split(".")]
        comp = placed.get(parts[0])
        if comp is None:
            return None
        if len(parts) == 1:
            return comp.transformation.centre()
        if len(parts) != 2 or comp.cls is None:
            return None
        inner = {p.name: p for p in self.placed(comp.cls, icon=True)}.get(parts[1])
        if inner is None:
            return None
        return comp.transformation.apply(inner.transformation.centre(), self.frame(comp.cls, "Icon"))

    def line_points(self, con: mosource.Connect) -> list[Point]:
        line = self.annotation(con.annotation).get("Line")
        pts = line.get("points") if isinstance(line, dict) else None
        try:
            return [(float(x), float(y)) for x, y in pts]
        except (TypeError, ValueError):
            return []


# --- the checks -----------------------------------------------------------------------------------

def _overlap_fraction(a: Box, b: Box) -> float:
    w = min(a[1][0], b[1][0]) - max(a[0][0], b[0][0])
    h = min(a[1][1], b[1][1]) - max(a[0][1], b[0][1])
    if w <= 0 or h <= 0:
        return 0.0
    area = min((a[1][0] - a[0][0]) * (a[1][1] - a[0][1]), (b[1][0] - b[0][0]) * (b[1][1] - b[0][1]))
    return w * h / area if area > 0 else 0.0


def _inside(b: Box, frame: Box) -> bool:
    (lx, ly), (hx, hy) = (min(frame[0][0], frame[1][0]), min(frame[0][1], frame[1][1])), \
        (max(frame[0][0], frame[1][0]), max(frame[0][1], frame[1][1]))
    e = 1e-9
    return lx - e <= b[0][0] and b[1][0] <= hx + e and ly - e <= b[0][1] and b[1][1] <= hy + e


def _segment_crosses(p: Point, q: Point, box: Box) -> bool:
    """Does segment p-q pass through the open box (Liang-Barsky clipping)?"""
    (lx, ly), (hx, hy) = box
    t0, t1 = 0.0, 1.0
    dx, dy = q[0] - p[0], q[1] - p[1]
    for pk, qk in ((-dx, p[0] - lx), (dx, hx - p[0]), (-dy, p[1] - ly), (dy, hy - p[1])):
        if pk == 0:
            if qk <= 0:
                return False
            continue
        t = qk / pk
        if pk < 0:
            t0 = max(t0, t)
        else:
            t1 = min(t1, t)
    return t1 - t0 > 1e-9


def _shrunk(b: Box, share: float = 0.1) -> Box:
    w, h = b[1][0] - b[0][0], b[1][1] - b[0][1]
    return (b[0][0] + share * w, b[0][1] + share * h), (b[1][0] - share * w, b[1][1] - share * h)


def _collinear_length(pa: list[Point], pb: list[Point]) -> float:
    """Length two polylines run on top of each other (horizontal and vertical segments)."""
    total = 0.0
    for a0, a1 in zip(pa, pa[1:]):
        for b0, b1 in zip(pb, pb[1:]):
            for k in (0, 1):  # k = 1: both horizontal (same y); k = 0: both vertical (same x)
                o = 1 - k
                if a0[k] == a1[k] == b0[k] == b1[k]:
                    lo = max(min(a0[o], a1[o]), min(b0[o], b1[o]))
                    hi = min(max(a0[o], a1[o]), max(b0[o], b1[o]))
                    total += max(0.0, hi - lo)
    return total


def _connection_sets(connects: list[mosource.Connect]) -> dict[str, str]:
    """Representative of each connector's connection set (union-find over the connect equations)."""
    parent: dict[str, str] = {}

    def find(x: str) -> str:
        while parent.setdefault(x, x) != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x
    for con in connects:
        parent[find(con.a)] = find(con.b)
    return {x: find(x) for x in list(parent)}


def diagram_problems(classes: dict[str, mosource.ClassDef], cls: mosource.ClassDef,
                     geo: Geometry | None = None) -> list[str]:
    """What is wrong with the Diagram layer of ``cls``, one message per fault (empty: nothing)."""
    geo = geo or Geometry(classes)
    problems: list[str] = []
    placed = geo.placed(cls)
    by_name = {p.name: p for p in placed}
    frame = geo.frame(cls, "Diagram")
    own = [p for p in placed if p.owner == cls.name]
    for p in own:
        if not p.is_connector and not _inside(geo.box(p), frame):
            problems.append(f"'{p.name}' lies outside the diagram's coordinate system (line {p.line})")
    boxes = [(p, geo.box(p)) for p in placed]
    for i, (a, ba) in enumerate(boxes):
        for b, bb in boxes[i + 1:]:
            if a.owner != cls.name and b.owner != cls.name:
                continue
            frac = _overlap_fraction(ba, bb)
            if frac > OVERLAP_FRACTION:
                problems.append(f"placements of '{a.name}' and '{b.name}' overlap ({frac:.0%} of the smaller, "
                                f"line {a.line if a.owner == cls.name else b.line})")
    for p in own:
        label = None if p.is_connector else geo.name_label(p)
        if label is None:
            continue
        area = (label[1][0] - label[0][0]) * (label[1][1] - label[0][1])
        for q, bq in boxes:
            if q is p or area <= 0:
                continue
            w = min(label[1][0], bq[1][0]) - max(label[0][0], bq[0][0])
            h = min(label[1][1], bq[1][1]) - max(label[0][1], bq[0][1])
            if w > 0 and h > 0 and w * h / area > OVERLAP_FRACTION:
                problems.append(f"the name label of '{p.name}' is {w * h / area:.0%} covered by '{q.name}' "
                                f"(line {p.line})")
    for con in cls.connects:
        pts = geo.line_points(con)
        if len(pts) < 2:
            continue
        for ref, end, which in ((con.a, pts[0], "first"), (con.b, pts[-1], "last")):
            pos = geo.connector_position(cls, ref, by_name)
            if pos is None:
                continue
            d = math.hypot(end[0] - pos[0], end[1] - pos[1])
            if d > END_TOLERANCE:
                problems.append(f"connect({con.a}, {con.b}) (line {con.line}): {which} point "
                                f"{{{end[0]:g},{end[1]:g}}} is {d:.1f} units off {ref} at "
                                f"{{{pos[0]:.1f},{pos[1]:.1f}}}")
        own_connector_ends = [k for k, ref in ((0, con.a), (len(pts) - 1, con.b))
                              if "." not in ref and ref.split("[")[0] in by_name]
        for k, q in enumerate(pts):
            if k not in own_connector_ends and not _inside((q, q), frame):
                problems.append(f"connect({con.a}, {con.b}) (line {con.line}): point {{{q[0]:g},{q[1]:g}}} "
                                f"lies outside the diagram's coordinate system")
        ends = {con.a.split(".")[0].split("[")[0], con.b.split(".")[0].split("[")[0]}
        # obstacles: the other components, and the class's own connectors (its boundary glyphs)
        crossed = sorted({p.name for p, b in boxes if p.name not in ends
                          and (not p.is_connector or p.owner == cls.name)
                          and any(_segment_crosses(u, v, _shrunk(b)) for u, v in zip(pts, pts[1:]))})
        if crossed:
            problems.append(f"connect({con.a}, {con.b}) (line {con.line}) runs through {', '.join(crossed)}")
    drawn = [(con, geo.line_points(con)) for con in cls.connects]
    drawn = [(con, pts) for con, pts in drawn if len(pts) >= 2]
    sets = _connection_sets([con for con, _ in drawn])
    for i, (ca, pa) in enumerate(drawn):
        for cb, pb in drawn[i + 1:]:
            if sets[ca.a] != sets[cb.a] and _collinear_length(pa, pb) > 0.5:
                problems.append(f"connect({ca.a}, {ca.b}) (line {ca.line}) and connect({cb.a}, {cb.b}) "
                                f"(line {cb.line}) of different connection sets are drawn on top of each other")
    return problems


def rotation_problems(geo: Geometry, cls: mosource.ClassDef) -> list[str]:
    """Rotated placements (Diagram or Icon layer) that give no ``origin``: they turn about {0,0}."""
    out = []
    for comp in cls.components:
        pl = geo.annotation(comp.annotation).get("Placement")
        if not isinstance(pl, dict):
            continue
        for key in ("transformation", "iconTransformation"):
            t = Transformation.from_annotation(pl.get(key))
            if t is not None and t.rotation % 360 != 0 and not t.has_origin:
                out.append(f"'{comp.name}' is rotated by {t.rotation:g} degrees in its {key} without an origin "
                           f"(line {comp.line}): it turns about {{0,0}}, not about its extent's centre; "
                           f"give origin= and an extent centred on {{0,0}}")
    return out


def has_diagram(cls: mosource.ClassDef) -> bool:
    """Models and blocks with connections or placed parts (connectors alone make an icon, not a diagram)."""
    return cls.restriction in ("model", "block", "class") and not cls.partial and (
        bool(cls.connects) or any("Placement" in c.annotation and not c.prefixes.count("input")
                                  and not c.prefixes.count("output") for c in cls.components))


def library_problems(classes: dict[str, mosource.ClassDef], prefix: str = "") -> list[dict]:
    geo = Geometry(classes)
    out = []
    for cls in classes.values():
        if not cls.name.startswith(prefix):
            continue
        msgs = rotation_problems(geo, cls)
        if has_diagram(cls):
            msgs += diagram_problems(classes, cls, geo)
        for msg in msgs:
            out.append({"class": cls.name, "problem": f"diagram: {msg}", "file": str(cls.file), "line": cls.line})
    return out
