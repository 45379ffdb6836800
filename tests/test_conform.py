"""`landinggear conform`: the comparison, the explained list, and the CI subset (a handful of small
Tests models; the full suite runs under `make conform`)."""

from __future__ import annotations

import json

import numpy as np
import pytest

from landinggear import conform as cf

LIM = cf.Limits(rtol=2e-3, atol=1e-9)


def _cmp(ta, a, tb, b, dt=0.01, k=1, limits=LIM):
    grid = np.arange(0.0, 1.0 + dt / 2, dt)
    return cf.compare_signals("s", np.asarray(ta), np.asarray(a), np.asarray(tb), np.asarray(b), grid, k, limits)


# ---- the comparison ---------------------------------------------------------------------------
def test_step_a_little_later_is_inside_the_time_tube():
    # a Boolean switching at 0.503 (rumoca, event point kept) and at 0.507 (a grid backend)
    t = np.linspace(0, 1, 101)
    ta = np.sort(np.concatenate([t, [0.503, 0.503]]))
    a = (ta > 0.503).astype(float)
    a[np.nonzero(ta == 0.503)[0][-1]] = 1.0  # after the event
    b = (t >= 0.51).astype(float)
    d = _cmp(ta, a, t, b)
    assert d.ratio == 0.0 and d.final_ratio == 0.0


def test_step_two_intervals_later_is_a_difference():
    t = np.linspace(0, 1, 101)
    d = _cmp(t, (t >= 0.50).astype(float), t, (t >= 0.53).astype(float))
    assert d.abs_diff == pytest.approx(1.0)
    assert d.ratio == pytest.approx(1.0 / (2e-3 * 1.0 + 1e-9))
    assert 0.50 <= d.at <= 0.53


def test_ratio_is_relative_to_the_range_of_the_signal():
    t = np.linspace(0, 1, 101)
    a = 1e5 + 1e3 * np.sin(2 * np.pi * t)  # range 2e3 on a 1e5 level
    bump = np.where(np.abs(t - 0.5) < 0.055, 3.0, 0.0)  # 3 (1.5e-3 of the range), 11 points wide
    # (no time tube: on the steep flank a tube of one point would take up +-63)
    assert _cmp(t, a, t, a + bump, k=0).ratio == pytest.approx(3.0 / (2e-3 * 2e3 + 1e-9), rel=1e-6)  # 0.75
    assert _cmp(t, a, t, a + 2 * bump, k=0).ratio > 1  # 6 > 4: a difference
    assert _cmp(t, a, t, a + 30 * bump, k=1).ratio > 1  # 90 is more than the tube takes up


def test_constant_signal_scaled_by_its_magnitude():
    t = np.linspace(0, 1, 11)
    # a constant 5.0: 1e-2 of its magnitude is the range used (allowed 1e-4)
    assert _cmp(t, 5.0 + 0 * t, t, 5.0 + 1e-9 + 0 * t).ratio < 1e-4
    assert _cmp(t, 5.0 + 0 * t, t, 5.0001 + 0 * t).ratio == pytest.approx(1e-4 / (2e-3 * 5e-2 + 1e-9), rel=1e-4)
    assert _cmp(t, 5.0 + 0 * t, t, 5.001 + 0 * t).ratio > 1


def test_final_value_compared_without_the_tube():
    t = np.linspace(0, 1, 101)
    a = (t >= 0.995).astype(float)  # switches in the last interval
    d = _cmp(t, a, t, 0 * t)
    assert d.final_ratio > 1


def test_final_values_at_each_runs_own_end():
    """Two runs that terminate() 4 us apart (within the end-time tolerance), a Boolean turning true
    at the terminating event: at the final time each run's own final value counts. The later run
    interpolated at the earlier end read 0.998 against 1 (PilotBrakingLanding.stopped, ratio 1.1)."""
    def run(name, end):
        t = np.append(np.arange(0.0, 9.82 + 1e-9, 0.01), [end, end])
        v = np.append(np.zeros(len(t) - 1), 1.0)
        return {"backend": name, "status": "terminated", "end_time": end, "time": t, "values": {"stopped": v}}

    settings = {"stop_time": 10.0, "interval": 0.01}
    a, b = run("fmu-cs", 9.821845), run("rumoca", 9.821841)
    p = cf.compare_pair(a, b, ["stopped"], settings, LIM)
    assert p.verdict == "agree" and p.worst_final.final_a == p.worst_final.final_b == 1.0
    late = run("fmu-me", 9.821841)
    late["values"]["stopped"][-1] = 0.0  # the final value differs: still a difference
    assert cf.compare_pair(a, late, ["stopped"], settings, LIM).verdict == "differ"


def test_event_rows_a_round_off_apart_are_one_instant():
    """rumoca's simulator wrote the rows before and after the terminating event of
    AntiSkidLandingBondGraph 1.3e-13 s apart (7.407657623292383: stopped = 0, ...512: 1); CS ended
    7e-6 s earlier with stopped = 1. Only rumoca's very last row was moved to the common end, so
    its row before the event was read there: stopped 1 against 0, ratio 500 (full conform run)."""
    grid_t = np.arange(0.0, 7.40 + 1e-9, 0.01)
    cs = {"backend": "fmu-cs", "status": "terminated", "end_time": 7.407650610838455,
          "time": np.append(grid_t, 7.407650610838455), "values": {"stopped": np.append(0 * grid_t, 1.0)}}
    rum_t = np.append(grid_t, [7.407657623292383, 7.407657623292512])
    rum = {"backend": "rumoca", "status": "terminated", "end_time": 7.407657623292512, "time": rum_t,
           "values": {"stopped": np.append(0 * grid_t, [0.0, 1.0])}}
    settings = {"stop_time": 60.0, "interval": 0.01}
    p = cf.compare_pair(cs, rum, ["stopped"], settings, LIM)
    assert p.verdict == "agree" and p.worst.ratio == 0.0 and p.worst_final.final_b == 1.0
    rum["values"]["stopped"][-1] = 0.0  # a final value that really differs is still found
    assert cf.compare_pair(cs, rum, ["stopped"], settings, LIM).verdict == "differ"


def test_nan_on_one_side_is_a_difference():
    t = np.linspace(0, 1, 11)
    b = t.copy()
    b[5] = np.nan
    assert _cmp(t, t, t, b, dt=0.1, k=0).ratio == np.inf


def _run(backend, status="ok", end=1.0, values=None):
    t = np.linspace(0, end, 101)
    return {"backend": backend, "status": status, "error": None if status == "ok" else "assert",
            "end_time": end if status == "ok" else None, "time": t if status == "ok" else None,
            "values": {n: f(t) for n, f in (values or {}).items()}, "wall": 0.0}


SETTINGS = {"stop_time": 1.0, "interval": 0.01, "tolerance": 1e-6}


def test_judge_verdicts():
    same = {"x": np.sin}
    runs = {b: _run(b, values=same) for b in cf.BACKENDS}
    assert cf.judge("M", runs, ["x"], SETTINGS, LIM, {}).verdict == "agree"
    runs["rumoca"] = _run("rumoca", values={"x": lambda t: np.sin(t) + 0.01})
    r = cf.judge("M", runs, ["x"], SETTINGS, LIM, {})
    assert r.verdict == "disagree"
    assert [p.verdict for p in r.pairs] == ["agree", "differ", "differ"]
    e = cf.Explained("M", "rumoca", "tests/x.py::t", "")
    assert cf.judge("M", runs, ["x"], SETTINGS, LIM, {"M": e}).verdict == "explained"
    wrong_side = cf.Explained("M", "fmu-cs", "tests/x.py::t", "")  # CS-ME agree: CS is not the culprit
    assert cf.judge("M", runs, ["x"], SETTINGS, LIM, {"M": wrong_side}).verdict == "disagree"
    # both FMU interfaces wrong against rumoca
    runs2 = {b: _run(b, values={"x": lambda t: np.sin(t) + 0.01}) for b in ("fmu-cs", "fmu-me")}
    runs2["rumoca"] = _run("rumoca", values=same)
    both = cf.Explained("M", "fmu-cs, fmu-me", "tests/x.py::t", "")
    assert cf.judge("M", runs2, ["x"], SETTINGS, LIM, {"M": both}).verdict == "explained"
    assert cf.judge("M", runs2, ["x"], SETTINGS, LIM, {"M": wrong_side}).verdict == "disagree"
    # every backend rejects the model (an invalid parameter on purpose): agreement
    failed = {b: _run(b, status="failed") for b in cf.BACKENDS}
    assert cf.judge("M", failed, ["x"], SETTINGS, LIM, {}).verdict == "rejected"
    # one fails, the others run: a disagreement
    runs = {b: _run(b, values=same) for b in cf.BACKENDS}
    runs["fmu-me"] = _run("fmu-me", status="failed")
    assert cf.judge("M", runs, ["x"], SETTINGS, LIM, {}).verdict == "disagree"
    # terminate() at different times
    runs = {b: _run(b, values=same) for b in cf.BACKENDS}
    runs["fmu-cs"] = _run("fmu-cs", end=0.9, values=same)
    r = cf.judge("M", runs, ["x"], SETTINGS, LIM, {})
    assert r.verdict == "disagree" and "end times" in r.pairs[0].note
    # a build failure is an error, unless the export refuses the model by design (listed as "fmu")
    build = {"build": {"error": "build failed: x"}}
    assert cf.judge("M", build, [], SETTINGS, LIM, {}).verdict == "error"
    assert cf.judge("M", build, [], SETTINGS, LIM, {"M": cf.Explained("M", "fmu", "t", "")}).verdict == "explained"
    assert cf.judge("M", build, [], SETTINGS, LIM, {"M": e}).verdict == "error"


# ---- the report ---------------------------------------------------------------------------------
def _report():
    same = {"x": np.sin, "y": np.cos}
    agree = {b: _run(b, values=same) for b in cf.BACKENDS}
    off = {b: _run(b, values=same) for b in cf.BACKENDS}
    off["rumoca"] = _run("rumoca", values={"x": np.sin, "y": lambda t: np.cos(t) + 0.01})  # ratio 0.01 / (2e-3 * 0.47)
    failed = {b: _run(b, values=same) for b in cf.BACKENDS}
    failed["fmu-me"] = _run("fmu-me", status="failed")
    results = [cf.judge(m, runs, ["x", "y"], SETTINGS, LIM, {}) for m, runs in
               (("P.Agree", agree), ("P.Off", off), ("P.Failed", failed))]
    return cf.Report(results, LIM, 12.0)


def test_report_opens_with_the_counts_and_the_worst_differences():
    report = _report()
    text = cf.markdown(report)
    first = text.splitlines()[0]
    assert first.startswith("3 models: 1 agree, 0 rejected") and "0 explained, 2 disagree, 0 errors (12 s)" in first
    rows = cf.worst_rows(report)
    # the failed run first, then the difference of y (its pair's worst, 0.01 against 2e-3 * range(cos)),
    # then the model that agrees
    assert [r[0].model for r in rows] == ["P.Failed", "P.Off", "P.Agree"]
    off = rows[1][2]
    assert off.name == "y" and off.abs_diff == pytest.approx(0.01, rel=1e-6)
    assert rows[1][3] == pytest.approx(0.01 / (2e-3 * (1 - np.cos(1.0) + 0.01) + 1e-9), rel=1e-3)  # range of both
    assert rows[2][3] == 0.0
    worst = text[text.index("Worst differences"):text.index("Every model")]
    assert worst.index("P.Failed") < worst.index("P.Off") < worst.index("P.Agree")
    assert "fmu-me failed" in worst and "`y`" in worst


def test_report_written_again_from_its_json(tmp_path):
    report = _report()
    data = json.loads(json.dumps(cf.to_json(report), default=float))
    assert cf.markdown(cf.from_json(data)) == cf.markdown(report)
    f = tmp_path / "c.json"
    f.write_text(json.dumps(cf.to_json(report), default=float))
    from landinggear.cli import main

    assert main(["conform", "--from-json", str(f), "--out", str(tmp_path / "c.md")]) == 0
    assert (tmp_path / "c.md").read_text() == cf.markdown(report)


# ---- the explained list -----------------------------------------------------------------------
def test_shipped_explained_entries_name_existing_tests():
    entries = cf.load_explained()
    assert "LandingGear.Tests.Hybrid.TouchAndReturn" in entries
    for e in entries.values():
        assert set(e.wrongs) <= {*cf.BACKENDS, "fmu"} and e.reason


def test_explained_entry_without_its_test_is_refused(tmp_path):
    f = tmp_path / "x.toml"
    f.write_text('[[explained]]\nmodel = "M"\nwrong = "rumoca"\ntest = "tests/test_conform.py::test_nothing_here"\n')
    with pytest.raises(ValueError, match="does not exist"):
        cf.load_explained(f)
    f.write_text('[[explained]]\nmodel = "M"\nwrong = "omc"\ntest = "tests/test_conform.py::test_judge_verdicts"\n')
    with pytest.raises(ValueError, match="not one of"):
        cf.load_explained(f)


# ---- the CI subset ----------------------------------------------------------------------------
CI_MODELS = [
    "LandingGear.Tests.Hybrid.SampledPI",  # sampled control: every backend agrees
    "LandingGear.Tests.Hybrid.TouchAndReturn",  # rumoca misses a 20 us dip: explained
    "LandingGear.Tests.Translational.BadMass",  # invalid parameter: rejected by every backend
    # the hybrid Tests models whose own tests check the FMUs against closed forms but never against
    # rumoca's simulator (Tests.Hybrid's others are compared with it in tests/test_fmu_hybrid.py and
    # test_fmu_discrete_starts.py); small, 1-2 s horizons
    "LandingGear.Tests.Events.DiscreteRelations",
    "LandingGear.Tests.Events.EdgeChange",
    "LandingGear.Tests.Events.IntegerEquations",
    "LandingGear.Tests.Hybrid.TimeEventParameters",
    "LandingGear.Tests.Hybrid.AffineTimeThresholds",
]


@pytest.fixture(scope="module")
def fmu_dir(tmp_path_factory):
    return tmp_path_factory.mktemp("conform_fmus")


def test_conform_ci_subset(fmu_dir, tmp_path):
    from landinggear.cli import main

    out = tmp_path / "c.json"
    rc = main(["conform", "LandingGear.Tests.Hybrid.SampledPI", "--fmus", str(fmu_dir), "--json", str(out)])
    assert rc == 0
    data = json.loads(out.read_text())
    assert [m["verdict"] for m in data["models"]] == ["agree"]
    report = cf.conform(models=CI_MODELS, jobs=2, fmu_dir=fmu_dir, timeout=120)
    verdicts = {r.model.rsplit(".", 1)[1]: r.verdict for r in report.results}
    assert verdicts == {"SampledPI": "agree", "TouchAndReturn": "explained", "BadMass": "rejected",
                        "DiscreteRelations": "agree", "EdgeChange": "agree", "IntegerEquations": "agree",
                        "TimeEventParameters": "agree", "AffineTimeThresholds": "agree"}, cf.markdown(report)
    assert not report.failed
    pi = report.results[0]
    # every output and every state compared, in all three pairs
    assert all(p.compared >= 2 and not p.missing for p in pi.pairs)
    assert "BadMass" in cf.markdown(report) and "rejected by all" in cf.markdown(report)
    bad = next(r for r in report.results if r.verdict == "rejected")
    assert all("m must be > 0, got -1" in (x["error"] or "") for x in bad.runs.values())


def test_conform_catches_a_real_difference(fmu_dir):
    """HysteresisRelay at a loose tolerance 1e-3: the switch times drift by about a second a cycle, so
    the FMUs' switch count leaves rumoca's (closed form: 40 at 1e-8, tests/test_hybrid_closed_forms.py);
    conform must report it. (At fmpy's 1e-5 the FMUs now keep the closed form's 40 switches.)"""
    report = cf.conform(models=["LandingGear.Tests.Hybrid.HysteresisRelay"], fmu_dir=fmu_dir, tolerance=1e-3,
                        timeout=120)
    r = report.results[0]
    assert r.verdict == "disagree" and report.failed
    by_pair = {(p.a, p.b): p for p in r.pairs}
    for pair in (("fmu-cs", "rumoca"), ("fmu-me", "rumoca")):
        assert by_pair[pair].verdict == "differ"
        assert by_pair[pair].ratios["switches"][1] > 1  # a switch more or less at the final time


def test_common_grid_is_the_output_grid():
    g = cf.common_grid(7.4076, 0.01)  # a run that terminate()s between two output points
    assert len(g) == 742 and g[100] == pytest.approx(1.0, abs=1e-12) and g[-1] == 7.4076
    g = cf.common_grid(30.0, 0.01)
    assert len(g) == 3001 and g[-1] == pytest.approx(30.0)
