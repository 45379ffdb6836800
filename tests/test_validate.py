"""The validation runner: cases, enumeration literals, tolerances, report, malformed files."""

from __future__ import annotations

import math

import pytest

from landinggear import validate

MODEL = "LandingGear.Tests.Validation.CoastDown"


def _write(tmp_path, text):
    d = tmp_path / "cases"
    d.mkdir()
    (d / "coast.toml").write_text(text)
    return d


def test_enumeration_literals_map_to_indices():
    from landinggear.harness.model import HarnessError, from_rumoca

    info = from_rumoca(MODEL)
    assert info.variables["surface"].literals == ["dry", "wet", "ice"]
    assert info.resolve({"surface": "wet", "v0": 20}) == {"surface": 2, "v0": 20.0}
    with pytest.raises(HarnessError, match="one of: dry, wet, ice"):
        info.resolve({"surface": "snow"})


def test_cases_pass_fail_and_predict(tmp_path, monkeypatch):
    g = 9.81
    d = _write(tmp_path, f"""
[[case]]
id = "dry-stop-time"
model = "{MODEL}"
parameters = {{ surface = "dry" }}
output = "stopTime"
published = {20 / (0.8 * g)}
tolerance = 0.01
[[case]]
id = "wet-distance"
model = "{MODEL}"
parameters = {{ surface = "wet" }}
output = "stopDistance"
published = {400 / (2 * 0.5 * g)}
abs_tolerance = 0.2
[[case]]
id = "wet-wrong"
model = "{MODEL}"
parameters = {{ surface = "wet" }}
output = "stopDistance"
published = 30.0
tolerance = 0.05
[[case]]
id = "wet-known"
model = "{MODEL}"
parameters = {{ surface = "wet" }}
output = "stopDistance"
published = 30.0
deviation = "a documented reason"
[[case]]
id = "dry-unexpected"
model = "{MODEL}"
output = "stopTime"
published = {20 / (0.8 * g)}
deviation = "said to fail, but passes"
[[case]]
id = "ice-prediction"
model = "{MODEL}"
parameters = {{ surface = "ice" }}
output = "stopTime"
stop_time = 25
[[plot]]
id = "coast"
model = "{MODEL}"
parameters = {{ surface = "dry" }}
y = ["v"]
""")
    monkeypatch.setattr(validate, "CASES_DIR", d)
    cases, comps, plots = validate.load_cases(d)
    assert len(cases) == 6 and len(plots) == 1
    res = validate.validate(tmp_path / "out", backend="rumoca")
    status = {c["id"]: c["status"] for c in res["cases"]}
    assert status == {"dry-stop-time": "pass", "wet-distance": "pass", "wet-wrong": "fail",
                      "wet-known": "known deviation", "dry-unexpected": "unexpected pass",
                      "ice-prediction": "prediction"}
    ours = {c["id"]: c["ours"] for c in res["cases"]}
    assert math.isclose(ours["ice-prediction"], 20 / (0.1 * g), rel_tol=2e-3)
    assert res["failed"] == ["wet-wrong", "dry-unexpected"]
    assert res["known_deviations"] == ["wet-known"]
    report = (tmp_path / "out" / "report.md").read_text()
    assert "wet-wrong" not in report or "FAIL" in report
    assert "❌ FAIL" in report and "prediction" in report
    assert "Known deviation: a documented reason" in report
    assert (tmp_path / "out" / "coast.png").stat().st_size > 1000


def test_failing_run_is_recorded(tmp_path):
    d = _write(tmp_path, f"""
[[case]]
id = "bad-parameter"
model = "{MODEL}"
parameters = {{ v0 = -1 }}
output = "stopTime"
published = 1.0
[[case]]
id = "good"
model = "{MODEL}"
output = "stopTime"
published = {20 / (0.8 * 9.81)}
""")
    res = validate.validate(tmp_path / "out", backend="rumoca", jobs=2, cases_dir=d)  # two worker processes
    by_id = {c["id"]: c for c in res["cases"]}
    assert by_id["bad-parameter"]["status"] == "error"
    assert "v0 must be > 0, got v0 = -1" in by_id["bad-parameter"]["error"]
    assert by_id["good"]["status"] == "pass"


def test_malformed_case_names_the_field(tmp_path):
    d = _write(tmp_path, f"""
[[case]]
id = "no-output"
model = "{MODEL}"
published = 1.0
""")
    with pytest.raises(validate.CaseError, match="coast.toml: case #1 \\(no-output\\) has no 'output' field"):
        validate.load_cases(d)


def test_enumeration_with_descriptions_and_import_alias(tmp_path):
    from landinggear import mosource

    lib = tmp_path / "Lib"
    lib.mkdir()
    (lib / "package.mo").write_text('''within;
package Lib
  type Surface = enumeration(dry "dry (asphalt, concrete)", wet "wet, 3 mm water") "runway (dry, wet)";
  model M
    import S = Lib.Surface;
    parameter S surface = S.wet;
  end M;
end Lib;
''')
    classes = mosource.parse_library(lib)
    assert classes["Lib.Surface"].enumeration == ["dry", "wet"]
    comp = classes["Lib.M"].components[0]
    assert mosource.resolve(classes, comp.type_name, "Lib.M").name == "Lib.Surface"


def test_structural_boolean_parameter_recompiles():
    from landinggear.simulate import simulate

    tr = simulate(MODEL, stop_time=1.0, params={"frictionless": 1.0})
    assert tr.final("v") == pytest.approx(20.0)
    tr = simulate(MODEL, stop_time=1.0, params={"frictionless": 0.0})
    assert tr.final("v") == pytest.approx(20.0 - 0.8 * 9.81, rel=1e-3)


def test_stability_entries_load_and_crossings():
    """The shimmy case file's [[stability]] entry, and the zero crossing of the real part (hand numbers)."""
    from landinggear import stability_report

    validate.load_cases()
    (entry,) = validate.STABILITY["shimmy.toml"]
    assert entry.closed_form == "shimmy" and entry.critical_damper_at == 26.4
    assert entry.states == {"nose.wheel.phi": 0.0}
    pts = [{"value": 10.0, "re": 2.0}, {"value": 20.0, "re": -3.0}, {"value": 30.0, "re": -1.0}]
    assert stability_report._crossings(pts) == [pytest.approx(14.0)]  # 10 + 10 * 2/5
    with pytest.raises(ValueError, match="stability #1 has no 'vary'"):
        stability_report.load({"stability": [{"id": "x", "model": "M"}]}, "f.toml")
