"""Diagram geometry (MLS 18.3 placement transformation) and the diagram checks of `landinggear check`.

The positions below are worked by hand from the specification: a placement maps the component class's
Icon coordinate system onto ``extent``, rotates by ``rotation`` degrees counter-clockwise about {0,0}
of the extent's frame and moves that point to ``origin`` (default {0,0}).
"""

from __future__ import annotations

import textwrap
from pathlib import Path

import pytest

from landinggear import check, diagram, library, mosource

LIB = """
within;
package Lib
  connector P "a pin"
    Real p(unit="Pa"); flow Real q(unit="m3/s");
    annotation(Icon(graphics={Rectangle(extent={{-100,100},{100,-100}})}), Documentation(info="<html>p</html>"));
  end P;
  partial model PartialTwo "two pins, left and right"
    P a annotation(Placement(transformation(extent={{-110,-10},{-90,10}})));
    P b annotation(Placement(transformation(extent={{90,-10},{110,10}})));
  end PartialTwo;
  model Two "element"
    extends PartialTwo;
  equation
    a.q + b.q = 0; a.p - b.p = a.q;
    annotation(Icon(graphics={Rectangle(extent={{-100,50},{100,-50}})}), Documentation(info="<html>t</html>"));
  end Two;
  model Small "icon coordinate system of half size: its pin sits at x = -50"
    P a annotation(Placement(transformation(extent={{-60,-10},{-40,10}})));
  equation
    a.p = 0;
    annotation(Icon(coordinateSystem(extent={{-50,-50},{50,50}}), graphics={Rectangle(extent={{-50,50},{50,-50}})}),
      Documentation(info="<html>s</html>"));
  end Small;
  model Named "element with its name above"
    extends PartialTwo;
  equation
    a.q + b.q = 0; a.p = b.p;
    annotation(Icon(graphics={Rectangle(extent={{-100,50},{100,-50}}), Text(extent={{-100,90},{100,60}}, textString="%name")}),
      Documentation(info="<html>n</html>"));
  end Named;
  model D "the diagram under test"
    P outer annotation(Placement(transformation(extent={{-110,-10},{-90,10}})));
    @BODY@
    annotation(experiment(StopTime=1), Documentation(info="<html>d</html>"));
  end D;
  annotation(Icon(graphics={Rectangle(extent={{-1,1},{1,-1}})}), Documentation(info="<html>x</html>"));
end Lib;
"""


def _lib(tmp_path: Path, body: str) -> dict[str, mosource.ClassDef]:
    lib = tmp_path / "Lib"
    lib.mkdir()
    (lib / "package.mo").write_text(textwrap.dedent(LIB).replace("@BODY@", textwrap.dedent(body)))
    return mosource.parse_library(lib)


def _problems(tmp_path: Path, body: str) -> list[str]:
    classes = _lib(tmp_path, body)
    return diagram.diagram_problems(classes, classes["Lib.D"]) + diagram.rotation_problems(
        diagram.Geometry(classes), classes["Lib.D"])


def _positions(tmp_path: Path, body: str, *refs: str):
    classes = _lib(tmp_path, body)
    geo = diagram.Geometry(classes)
    cls = classes["Lib.D"]
    placed = {p.name: p for p in geo.placed(cls)}
    return [geo.connector_position(cls, ref, placed) for ref in refs]


def test_read_annotation_numbers_arrays_and_calls():
    ann = diagram.read_annotation('(Placement(transformation(origin={0,-70}, extent={{-10,-10},{10,10}}, '
                                  'rotation=-90)), Line(points={{1,2},{3,-4.5}}, color={0,0,127}))')
    t = ann["Placement"]["transformation"]
    assert t == {"origin": [0.0, -70.0], "extent": [[-10.0, -10.0], [10.0, 10.0]], "rotation": -90.0}
    assert ann["Line"]["points"] == [[1.0, 2.0], [3.0, -4.5]]


@pytest.mark.parametrize("placement, a, b", [
    # plain: the icon's x = -100 lands on the extent's left edge
    ("extent={{-10,-10},{10,10}}", (-10, 0), (10, 0)),
    # extent off the centre, no rotation: a simple shift
    ("extent={{20,30},{40,50}}", (20, 40), (40, 40)),
    # horizontal flip: the first corner is right of the second, so a is on the right
    ("extent={{10,-10},{-10,10}}", (10, 0), (-10, 0)),
    # rotation about origin: a (-10,0) of the frame turns by -90 degrees to (0,10), then + origin
    ("origin={0,70}, extent={{-10,-10},{10,10}}, rotation=-90", (0, 80), (0, 60)),
    # the DropTest fault: no origin, so the extent {{-10,60},{10,80}} turns about the diagram's {0,0}:
    # a at (-10,70) -> (70,10); b at (10,70) -> (70,-10)
    ("extent={{-10,60},{10,80}}, rotation=-90", (70, 10), (70, -10)),
    # +90 degrees: (-10,0) -> (0,-10)
    ("origin={30,0}, extent={{-10,-10},{10,10}}, rotation=90", (30, -10), (30, 10)),
])
def test_connector_positions_follow_mls_18_3(tmp_path, placement, a, b):
    body = f"Two e annotation(Placement(transformation({placement})));"
    pa, pb = _positions(tmp_path, body, "e.a", "e.b")
    assert pa == pytest.approx(a, abs=1e-9)
    assert pb == pytest.approx(b, abs=1e-9)


def test_icon_coordinate_system_of_the_placed_class_is_mapped_onto_the_extent(tmp_path):
    # Small's icon spans -50..50, its pin sits at x = -50: the pin lands on the extent's left edge
    body = "Small s annotation(Placement(transformation(extent={{0,0},{20,20}})));"
    assert _positions(tmp_path, body, "s.a")[0] == pytest.approx((0, 10))


def test_a_correct_diagram_has_no_problems(tmp_path):
    problems = _problems(tmp_path, """
        Two e1 annotation(Placement(transformation(extent={{-60,-10},{-40,10}})));
        Two e2 annotation(Placement(transformation(origin={0,-30}, extent={{-10,-10},{10,10}}, rotation=-90)));
      equation
        connect(outer, e1.a) annotation(Line(points={{-100,0},{-60,0}}));
        connect(e1.b, e2.a) annotation(Line(points={{-40,0},{0,0},{0,-20}}));
        connect(e2.b, outer) annotation(Line(points={{0,-40},{0,-60},{-100,-60},{-100,0}}));
        """)
    assert problems == []


def test_line_end_off_its_connector_is_found(tmp_path):
    # the line of the second connect was drawn to the element's centre, not to its pin
    problems = _problems(tmp_path, """
        Two e1 annotation(Placement(transformation(extent={{-60,-10},{-40,10}})));
      equation
        connect(outer, e1.a) annotation(Line(points={{-100,0},{-50,0}}));
        """)
    assert len(problems) == 1
    assert "last point {-50,0} is 10.0 units off e1.a at {-60.0,0.0}" in problems[0]


def test_rotation_without_origin_is_found_and_its_lines_are_off(tmp_path):
    # drawn as if the element turned about its extent's centre (0,70): a at (0,80), b at (0,60);
    # the specification puts a at (70,10), 99.0 units away
    problems = _problems(tmp_path, """
        Two e annotation(Placement(transformation(extent={{-10,60},{10,80}}, rotation=-90)));
      equation
        connect(outer, e.a) annotation(Line(points={{-100,0},{-100,80},{0,80}}));
        """)
    text = "\n".join(problems)
    assert "'e' is rotated by -90 degrees in its transformation without an origin" in text
    assert "is 99.0 units off e.a at {70.0,10.0}" in text


def test_overlapping_placements_are_found(tmp_path):
    problems = _problems(tmp_path, """
        Two e1 annotation(Placement(transformation(extent={{-10,-10},{10,10}})));
        Two e2 annotation(Placement(transformation(extent={{-4,-4},{16,16}})));
        Two e3 annotation(Placement(transformation(extent={{40,-10},{60,10}})));
        """)
    assert problems == [p for p in problems if "overlap" in p] and len(problems) == 1
    assert "'e1' and 'e2' overlap" in problems[0]


def test_component_outside_the_coordinate_system_is_found(tmp_path):
    problems = _problems(tmp_path, """
        Two e annotation(Placement(transformation(extent={{95,-10},{115,10}})));
        """)
    assert len(problems) == 1 and problems[0].startswith("'e' lies outside the diagram's coordinate system")


def test_line_through_a_third_component_is_found(tmp_path):
    problems = _problems(tmp_path, """
        Two e1 annotation(Placement(transformation(extent={{-60,-10},{-40,10}})));
        Two e2 annotation(Placement(transformation(extent={{-10,-10},{10,10}})));
        Two e3 annotation(Placement(transformation(extent={{40,-10},{60,10}})));
      equation
        connect(e1.b, e3.a) annotation(Line(points={{-40,0},{40,0}}));
        """)
    assert len(problems) == 1 and "runs through e2" in problems[0]


def test_lines_of_different_connection_sets_on_top_of_each_other_are_found(tmp_path):
    body = """
        Two e1 annotation(Placement(transformation(extent={{-60,20},{-40,40}})));
        Two e2 annotation(Placement(transformation(extent={{-60,-40},{-40,-20}})));
      equation
        connect(outer, e1.a) annotation(Line(points={{-100,0},{-80,0},{-80,30},{-60,30}}));
        connect(e2.a, e1.b) annotation(Line(points={{-60,-30},{-80,-30},{-80,10},{-30,10},{-30,30},{-40,30}}));
        """
    problems = _problems(tmp_path, body)
    # the two run together on x = -80 from y = 0 to 10
    assert len(problems) == 1 and "different connection sets are drawn on top of each other" in problems[0]


def test_check_lint_reports_diagram_problems(tmp_path):
    classes = _lib(tmp_path, """
        Two e annotation(Placement(transformation(extent={{-10,60},{10,80}}, rotation=-90)));
        """)
    text = "\n".join(f"{p['class']}: {p['problem']}" for p in check.lint(classes))
    assert "Lib.D: diagram: 'e' is rotated by -90 degrees" in text


def test_covered_name_label_is_found(tmp_path):
    # n1's label spans y = 6..9; n2's icon (its whole -100..100 frame) starts at y = 8: a third covered
    problems = _problems(tmp_path, """
        Named n1 annotation(Placement(transformation(extent={{-10,-10},{10,10}})));
        Named n2 annotation(Placement(transformation(extent={{-10,8},{10,28}})));
        """)
    assert len(problems) == 1 and "the name label of 'n1' is 33% covered by 'n2'" in problems[0]


def test_the_library_diagrams_are_right():
    problems = diagram.library_problems(mosource.parse_library(library.LIBRARY_DIR))
    assert problems == [], "\n".join(f"{p['class']}: {p['problem']}" for p in problems)


def test_line_through_the_class_connector_glyph_is_found(tmp_path):
    # the class connector 'outer' spans -110..-90 x -10..10; the line from e1 to e2 passes over it
    problems = _problems(tmp_path, """
        Two e1 annotation(Placement(transformation(extent={{-80,30},{-60,50}})));
        Two e2 annotation(Placement(transformation(extent={{-80,-50},{-60,-30}})));
      equation
        connect(e1.a, e2.a) annotation(Line(points={{-80,40},{-100,40},{-100,-40},{-80,-40}}));
        """)
    assert len(problems) == 1 and "runs through outer" in problems[0]


def test_line_point_outside_the_coordinate_system_is_found(tmp_path):
    # a detour beyond y = 100; the end on the class's own connector may sit on the boundary
    problems = _problems(tmp_path, """
        Two e1 annotation(Placement(transformation(extent={{-60,-10},{-40,10}})));
      equation
        connect(outer, e1.b) annotation(Line(points={{-100,0},{-100,110},{-30,110},{-30,0},{-40,0}}));
        """)
    assert [p for p in problems if "outside" in p] == problems and len(problems) == 2
    assert "point {-100,110} lies outside" in problems[0]
