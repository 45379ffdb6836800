"""`landinggear check`: the whole library compiles and its annotations are complete."""

from __future__ import annotations

import json
import textwrap
from pathlib import Path

import pytest

from landinggear import check, mosource


@pytest.fixture(scope="module")
def report():
    return check.check("LandingGear", jobs=2)


def test_every_class_compiles(report):
    assert report["classes"] > 0
    assert report["failed"] == [], "\n".join(f"{f['class']}: {f['message']}" for f in report["failed"])


def test_no_annotation_problems(report):
    problems = report["annotation_problems"]
    assert problems == [], "\n".join(f"{p['class']}: {p['problem']}" for p in problems)


def _lint_source(tmp_path: Path, source: str):
    lib = tmp_path / "Lib"
    lib.mkdir()
    (lib / "package.mo").write_text(textwrap.dedent(source))
    return check.lint(mosource.parse_library(lib))


def test_lint_finds_missing_annotations(tmp_path):
    problems = _lint_source(tmp_path, """
        within;
        package Lib
          connector P
            Real p(unit="Pa"); flow Real q(unit="m3/s");
            annotation(Icon(graphics={Ellipse(extent={{-1,1},{1,-1}})}), Documentation(info="<html>p</html>"));
          end P;
          model A "no icon, no documentation, parameter without unit"
            parameter Real k = 1;
            P a;
            P b annotation(Placement(transformation(extent={{-10,-10},{10,10}})));
          equation
            connect(a, b);
            a.q = k*(a.p - b.p);
          end A;
          annotation(Icon(graphics={Rectangle(extent={{-1,1},{1,-1}})}), Documentation(info="<html>x</html>"));
        end Lib;
        """)
    text = "\n".join(f"{p['class']}: {p['problem']}" for p in problems)
    assert "Lib.A: no Icon" in text
    assert "Lib.A: no Documentation" in text
    assert "parameter 'k' has no unit" in text
    assert "component 'a' (P) has no Placement" in text
    assert "component 'b'" not in text
    assert "connect(a, b) has no Line" in text
    assert "Lib.P" not in text


def test_lint_accepts_units_through_types(tmp_path):
    problems = _lint_source(tmp_path, """
        within;
        package Lib
          type Pressure = Real(final unit="Pa");
          type P2 = Pressure(displayUnit="bar");
          model B
            parameter P2 p0 = 1e5;
            parameter Real ratio(unit="1") = 0.5;
            parameter Integer n = 2;
            parameter Boolean on = true;
            annotation(Icon(graphics={Rectangle(extent={{-1,1},{1,-1}})}), Documentation(info="<html>b</html>"));
          end B;
          annotation(Icon(graphics={Rectangle(extent={{-1,1},{1,-1}})}), Documentation(info="<html>x</html>"));
        end Lib;
        """)
    assert problems == []


def test_cli_json(tmp_path):
    from landinggear.cli import main

    out = tmp_path / "check.json"
    rc = main(["check", "--only", "LandingGear.Interfaces", "--json", str(out)])
    data = json.loads(out.read_text())
    assert set(data) == {"classes", "failed", "annotation_problems"}
    assert rc == (0 if not data["failed"] and not data["annotation_problems"] else 1)
