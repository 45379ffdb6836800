"""`landinggear run` on real FMUs of LandingGear.Tests.Harness.DampedDrop (built with landinggear.build)."""

from __future__ import annotations

import json
import math

import pytest

from landinggear.cli import main
from landinggear.harness.model import HarnessError, VarInfo, convert_value, from_fmu
from landinggear.run import run

M = "LandingGear.Tests.Harness.DampedDrop"


@pytest.fixture(scope="session")
def fmu():
    from landinggear.build import ensure_fmu

    return ensure_fmu(M)


def closed_form_x(t, m=100.0, k=1e5, d=2e3, v0=3.0):
    w0 = math.sqrt(k / m)
    zeta = d / (2 * math.sqrt(k * m))
    wd = w0 * math.sqrt(1 - zeta ** 2)
    return v0 / wd * math.exp(-zeta * w0 * t) * math.sin(wd * t)


def test_run_json_content(fmu, tmp_path, capsys):
    out = tmp_path / "r.json"
    rc = main(["run", M, "--set", "runway=wet", "--set", "k=2e5", "--stop-time", "0.15", "--json", str(out)])
    assert rc == 0
    data = json.loads(out.read_text())
    assert {"model", "parameters", "final", "status", "wall_seconds"} <= set(data)
    assert data["model"] == M and data["status"] == "ok"
    assert data["parameters"] == {"runway": "wet", "k": 2e5}
    outputs = {v.name for v in from_fmu(fmu).variables.values() if v.causality == "output"}
    assert set(data["final"]) == outputs and {"x", "v", "mu", "energy"} <= outputs
    amp = 3.0 / math.sqrt(2e5 / 100.0)
    assert data["final"]["x"] == pytest.approx(closed_form_x(0.15, k=2e5), abs=1e-3 * amp)
    assert data["final"]["mu"] == pytest.approx(0.5)  # wet
    assert 0 < data["wall_seconds"] < 30


def test_enumeration_literals(fmu):
    info = from_fmu(fmu, M)
    assert info.parameters["runway"].literals == ["dry", "wet", "ice"]
    assert run(M, {"runway": "ice"}, stop_time=0.02, fmu=fmu).final["mu"] == pytest.approx(0.05)
    assert run(M, {"runway": "Surface.wet"}, stop_time=0.02, fmu=fmu).final["mu"] == pytest.approx(0.5)
    assert run(M, {"runway": 1}, stop_time=0.02, fmu=fmu).final["mu"] == pytest.approx(0.8)


def test_unknown_parameter_lists_closest(fmu, capsys):
    rc = main(["run", M, "--set", "runwy=wet", "--fmu", str(fmu)])
    err = capsys.readouterr().err
    assert rc == 2
    assert "has no parameter 'runwy'" in err and "Closest: runway" in err


def test_unknown_literal_lists_literals(fmu):
    with pytest.raises(HarnessError, match=r"'slush' is not a literal of runway \(one of: dry, wet, ice\)"):
        run(M, {"runway": "slush"}, fmu=fmu)
    with pytest.raises(HarnessError, match="Did you mean wet"):
        run(M, {"runway": "wett"}, fmu=fmu)


def test_assert_becomes_clear_error(fmu, capsys):
    res = run(M, {"m": -1}, fmu=fmu)
    assert res.status == "failed"
    assert "m must be > 0, got -1" in res.error and "fmi2Error" in res.error
    rc = main(["run", M, "--set", "m=-1", "--fmu", str(fmu)])
    assert rc == 1 and "m must be > 0, got -1" in capsys.readouterr().err


def test_me_agrees_with_cs_and_closed_form(fmu):
    cs = run(M, stop_time=0.2, interface="cs", fmu=fmu)
    me = run(M, stop_time=0.2, interface="me", fmu=fmu)
    assert me.backend == "fmu-me" and cs.backend == "fmu-cs"
    amp = 3.0 / 30.0
    for r in (cs, me):
        assert r.final["x"] == pytest.approx(closed_form_x(0.2), abs=2e-3 * amp)


def test_out_csv_and_plot(fmu, tmp_path):
    import pandas as pd

    csv, png = tmp_path / "r.csv", tmp_path / "r.png"
    assert main(["run", M, "--out", str(csv), "--plot", str(png), "--stop-time", "0.1", "--fmu", str(fmu)]) == 0
    df = pd.read_csv(csv)
    assert df["time"].iloc[-1] == pytest.approx(0.1) and "x" in df
    assert df["x"].iloc[-1] == pytest.approx(closed_form_x(0.1), abs=2e-4)
    assert png.stat().st_size > 5000


def test_boolean_and_number_conversion():
    b = VarInfo("flag", "Boolean", "parameter")
    assert convert_value("M", b, "true") is True and convert_value("M", b, "false") is False
    with pytest.raises(HarnessError, match="Boolean"):
        convert_value("M", b, "maybe")
    r = VarInfo("k", "Real", "parameter")
    assert convert_value("M", r, "2e5") == 2e5
    with pytest.raises(HarnessError, match="expects a number"):
        convert_value("M", r, "stiff")


@pytest.mark.parametrize("interface", ["cs", "me"])
def test_terminate_is_honoured(fmu, interface, tmp_path):
    res = run(M, {"tStop": 0.05}, stop_time=0.2, fmu=fmu, interface=interface)
    assert res.status == "terminated"
    assert res.end_time == pytest.approx(0.05, abs=1e-6)
    assert res.final["x"] == pytest.approx(closed_form_x(0.05), abs=2e-3 * 0.1)  # values at the terminate time
    js = tmp_path / "t.json"
    assert main(["run", M, "--set", "tStop=0.05", "--fmu", str(fmu), "--interface", interface, "--json", str(js)]) == 0
    assert json.loads(js.read_text())["status"] == "terminated"


@pytest.mark.parametrize("interface", ["cs", "me"])
def test_boolean_parameter_by_name(fmu, interface):
    assert run(M, {"flag": "true"}, stop_time=0.02, interface=interface, fmu=fmu).final["flagOut"] == 1
    assert run(M, {"flag": False}, stop_time=0.02, interface=interface, fmu=fmu).final["flagOut"] == 0


def test_final_holds_the_top_level_outputs_only():
    """Outputs of sub-components (controller.y, wheel.slip) are not the model's outputs."""
    from landinggear.build import ensure_fmu

    model = "LandingGear.Examples.CoSim.AntiSkidMonolithic"
    res = run(model, stop_time=0.05, fmu=ensure_fmu(model))
    assert res.status == "ok"
    assert set(res.final) == {"slip", "aircraftSpeed", "wheelSpeed", "pressure", "command"}
    assert res.final["aircraftSpeed"] == pytest.approx(61.7, abs=0.01)  # no braking before the pilot delay
    assert res.final["command"] == -1
