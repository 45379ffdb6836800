"""`landinggear cosim` on real CS FMUs of LandingGear.Examples.CoSim: convergence to the monolithic
FMU as the communication step shrinks, SSP 1.0 export readable (and runnable) by fmpy."""

from __future__ import annotations

import zipfile

import numpy as np
import pytest

from landinggear.cosim import (HarnessError, SystemError_, cosimulate, errors_against, load_system, prepare,
                               reference_run, study, write_ssp)


@pytest.fixture(scope="session")
def system():
    s = load_system("droptest.toml")
    prepare(s, progress=False)
    return s


@pytest.fixture(scope="session")
def antiskid():
    s = load_system("antiskid.toml")
    prepare(s, progress=False)
    return s


@pytest.mark.parametrize("method", ["jacobi", "gauss-seidel"])
def test_cosim_converges_first_order(system, method):
    steps = [1e-3, 5e-4, 2.5e-4]
    rows = study(system, steps, method, progress=False)
    errs = [r["error"] for r in rows]
    assert errs[0] > errs[1] > errs[2]
    for r in rows[1:]:  # halving the step halves the error: a first-order master
        assert 1.7 < r["error_ratio"] < 2.4, rows
    assert errs[-1] < 0.02  # 2 % of the peak values at h = 0.25 ms


@pytest.mark.parametrize("method", ["jacobi", "gauss-seidel"])
def test_antiskid_split_converges(antiskid, method):
    """Controller FMU (Controllers.AntiSkid.SlipController) + braked-wheel FMU against the monolithic model."""
    rows = study(antiskid, [1e-3, 5e-4, 2.5e-4], method, progress=False)
    for r in rows[1:]:
        assert 1.7 < r["error_ratio"] < 2.4, rows
    assert rows[-1]["error"] < 0.01
    res = cosimulate(antiskid, 2.5e-4, method)
    slip = res.values["wheel.slip"][res.time > 1.5]
    assert np.all(np.abs(slip - 0.14) < 0.005)  # the controller holds the set point through the FMU boundary


def test_cosim_matches_monolithic_peak(system):
    res = cosimulate(system, 1e-4, "gauss-seidel")
    ref = reference_run(system, dt=2.5e-5)
    assert res.time[-1] == pytest.approx(system.stop_time)
    # peak tyre force and stroke of the co-simulation within 1 % of the monolithic FMU's
    assert res.values["tyre.fTyre"].max() == pytest.approx(np.max(ref.values["fTyre"]), rel=0.01)
    assert res.values["airframe.stroke"].max() == pytest.approx(np.max(ref.values["stroke"]), rel=0.01)
    err = errors_against(res, ref, system.compare)
    assert max(err.values()) < 0.01


def test_ssp_export_is_valid_and_runs_in_fmpy(system, tmp_path):
    from fmpy.ssp.simulation import simulate_ssp
    from fmpy.ssp.ssd import read_ssd

    ssp = write_ssp(system, tmp_path / "droptest.ssp")
    with zipfile.ZipFile(ssp) as z:
        names = set(z.namelist())
    assert "SystemStructure.ssd" in names
    assert {"resources/LandingGear.Examples.CoSim.StrutAirframe.fmu",
            "resources/LandingGear.Examples.CoSim.Tyre.fmu"} <= names
    ssd = read_ssd(str(ssp), validate=True)  # against the SSP 1.0 XML schema shipped with fmpy
    assert {e.name for e in ssd.system.elements} == {"airframe", "tyre"}
    assert len(ssd.system.connections) == 2
    airframe = next(e for e in ssd.system.elements if e.name == "airframe")
    kinds = {c.name: c.kind for c in airframe.connectors}
    assert kinds["fTyre"] == "input" and kinds["vAxle"] == "output" and kinds["sinkSpeed"] == "parameter"
    params = {p.name: float(p.value) for p in airframe.parameterBindings[0].parameterValues[0].parameters}
    assert params == {"sinkSpeed": 3.0, "liftRatio": 1.0}
    # another master (fmpy's SSP simulator) runs the archive and gets our result
    theirs = simulate_ssp(str(ssp), stop_time=system.stop_time, step_size=1e-4)
    ours = cosimulate(system, 1e-4, "jacobi")
    assert theirs["tyre.fTyre"][-1] == pytest.approx(ours.values["tyre.fTyre"][-1], rel=1e-3)
    assert theirs["airframe.stroke"][-1] == pytest.approx(ours.values["airframe.stroke"][-1], rel=1e-3)


def test_cli_cosim(system, tmp_path, capsys):
    from landinggear.cli import main

    ssp, csv, js = tmp_path / "s.ssp", tmp_path / "c.csv", tmp_path / "c.json"
    rc = main(["cosim", "droptest.toml", "--step", "5e-4", "--ssp", str(ssp), "--out", str(csv),
               "--steps", "1e-3", "5e-4", "--json", str(js)])
    out = capsys.readouterr().out
    assert rc == 0 and ssp.exists() and csv.exists() and js.exists()
    assert "error against LandingGear.Examples.CoSim.DropTestMonolithic" in out


def test_system_file_errors_name_the_field(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text('[components.a]\nmodel = "LandingGear.Examples.CoSim.Tyre"\n'
                   '[components.b]\nmodel = "LandingGear.Examples.CoSim.StrutAirframe"\n'
                   '[[connections]]\nfrom = "a.fTyre"\nto = "c.fTyre"\n')
    with pytest.raises(SystemError_, match=r"connections\[0\].to: the system has no component 'c'"):
        load_system(bad)
    bad.write_text('[components.a]\nmodel = "LandingGear.Examples.CoSim.Tyre"\n')
    with pytest.raises(SystemError_, match="components: needs at least two"):
        load_system(bad)


def test_unknown_connector_lists_closest(system, tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text('[components.a]\nmodel = "LandingGear.Examples.CoSim.Tyre"\n'
                   '[components.b]\nmodel = "LandingGear.Examples.CoSim.StrutAirframe"\n'
                   '[[connections]]\nfrom = "a.fTyr"\nto = "b.fTyre"\n')
    s = load_system(bad)
    with pytest.raises(HarnessError, match="has no output 'fTyr'. Closest: fTyre"):
        prepare(s, progress=False)
