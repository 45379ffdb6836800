"""`landinggear robust`: every example declares its operating range, the ranges are the ones issue 9
asks for, and a small Latin hypercube over each (3 runs per example and interface) ends 100 % in ME
and CS. The full sweeps are `make robust`."""

from __future__ import annotations

import math

import pandas as pd
import pytest

from landinggear import library, robust
from landinggear.build import build_fmu

RUNWAYS = ["dry", "wet", "snow", "ice"]
# co-simulation parts with top-level inputs: driven by `landinggear cosim` (tests/test_cosim.py)
PARTS_WITH_INPUTS = {"LandingGear.Examples.CoSim.BrakedWheel", "LandingGear.Examples.CoSim.StrutAirframe",
                     "LandingGear.Examples.CoSim.Tyre"}


def _ranges():
    return {r.name: r for r in robust.load_ranges()}


def _bounds(r, name):
    v = r.spec.parameters[name]
    return (v["min"], v["max"])


def test_every_standalone_example_has_a_range():
    models = {r.spec.model for r in robust.load_ranges()}
    examples = set(library.example_models())
    assert PARTS_WITH_INPUTS <= examples
    assert examples - PARTS_WITH_INPUTS <= models, sorted(examples - PARTS_WITH_INPUTS - models)


def test_declared_ranges_are_those_of_issue_9():
    rs = _ranges()
    drop = rs["DropTest"]
    assert _bounds(drop, "sinkSpeed") == (1.0, 3.66)  # up to the 12 ft/s reserve-energy drop
    assert _bounds(drop, "aircraftMass") == (2000.0, 6000.0)
    assert _bounds(drop, "liftRatio") == (0.67, 1.0)
    for name, mass in (("NH90HardLanding", 9100.0), ("NH90CrashLanding", 8700.0)):
        lo, hi = _bounds(rs[name], "helicopterMass")
        assert lo == pytest.approx(0.9 * mass) and hi == pytest.approx(1.1 * mass)
    assert _bounds(rs["NH90HardLanding"], "sinkSpeed") == (2.44, 4.0)  # seed 004 table 4.1
    assert _bounds(rs["NH90CrashLanding"], "sinkSpeed") == (6.0, 11.0)
    anti = rs["AntiSkidLanding"]
    assert _bounds(anti, "slipSetpoint") == (0.06, 0.18)
    assert {"aircraftMass", "touchdownSpeed"} <= set(anti.spec.parameters)
    decl = library.declarations("LandingGear.Examples.GearWalkBraking")
    laws = list(decl["law"][1].enumeration)
    gear = [r for r in rs.values() if r.spec.model == "LandingGear.Examples.GearWalkBraking"]
    assert list(decl["runway"][1].enumeration) == RUNWAYS
    for law in laws:  # every law on every runway (the deceleration law in two regimes: dry, contaminated)
        mine = [r for r in gear if r.spec.parameters["law"] == law]
        assert mine, law
        covered = {w for r in mine for w in (lambda v: v if isinstance(v, list) else [v])(r.spec.parameters["runway"])}
        assert covered == set(RUNWAYS), (law, covered)  # (a flooded range repeats "wet" with water depths)
    dry = rs["GearWalkBraking deceleration dry"].spec.parameters  # the law cycles the brake only there
    assert dry["runway"] == "dry" and {"discFriction", "strutStiffness"} <= set(dry)
    for model in ("LandingGear.Examples.AntiSkidLanding", "LandingGear.Examples.AntiSkidLandingBondGraph"):
        assert list(library.declarations(model)["runway"][1].enumeration) == RUNWAYS
        # every runway, in one sweep or in two (the bond graph: dry/wet and snow/ice apart)
        covered = [w for r in rs.values() if r.spec.model == model and "waterDepth" not in r.spec.parameters
                   for w in r.spec.parameters["runway"]]
        assert sorted(covered) == sorted(RUNWAYS), (model, covered)
    shipped = rs["sweeps/droptest.toml"].spec  # unchanged, run in both interfaces
    assert (shipped.samples, _bounds(rs["sweeps/droptest.toml"], "sinkSpeed")) == (40, (2.0, 3.5))
    assert shipped.parameters["aircraftMass"] == [3000, 4000, 5000]


def test_summary_counts_failures_and_ratio():
    df = pd.DataFrame({"run_id": [0, 1, 2, 3], "status": ["ok", "terminated", "ok", "ok"],
                       "run_seconds": [1.0, 2.0, 3.0, 25.0], "error": [None] * 4, "x": [1, 2, 3, 4]})
    o = robust.summarise(df, "n", "m", "me", ["x"])
    assert (o.total, o.ended, o.median_s, o.max_ratio, o.slowest) == (4, 4, 2.5, 10.0, {"x": 4})
    assert o.passed  # 10 x the median is allowed, more is not
    df.loc[3, "run_seconds"] = 25.1
    assert not robust.summarise(df, "n", "m", "me", ["x"]).passed
    df.loc[3, ["status", "error", "run_seconds"]] = ["failed", "timeout", float("nan")]
    o = robust.summarise(df, "n", "m", "me", ["x"])
    assert (o.ended, math.isinf(o.max_ratio), o.passed) == (3, True, False)
    assert o.failures == ["run 3 (x=4): timeout"]


def test_summary_uses_cpu_time_when_recorded():
    """A 1 ms run preempted by other jobs has a wall time of 30 ms but a CPU time of 1 ms: the rule
    counts what the run costs (CPU time in its run process) when the sweep recorded it."""
    df = pd.DataFrame({"run_id": [0, 1, 2], "status": ["ok"] * 3, "error": [None] * 3,
                       "run_seconds": [0.001, 0.001, 0.030], "cpu_seconds": [0.001, 0.0011, 0.0012]})
    o = robust.summarise(df, "n", "m", "cs")
    assert o.median_s == pytest.approx(0.0011) and o.max_ratio == pytest.approx(0.0012 / 0.0011) and o.passed
    df.loc[2, "cpu_seconds"] = 0.012  # a run that really does 11 x the work still fails
    assert not robust.summarise(df, "n", "m", "cs").passed
    df.loc[1, "cpu_seconds"] = None  # not recorded for every run (an older table): wall time
    assert robust.time_column(df) == "run_seconds"


def test_results_section_replaced_in_place_and_others_kept():
    other = "# Benchmark results\n\n## Sweep throughput\n\ntable\n"
    first = robust.merge_section(other, f"{robust.BEGIN}\nA\n{robust.END}\n")
    assert first.startswith(other) and first.count(robust.BEGIN) == 1
    more = first + "\n## Later section\n\nkept\n"
    second = robust.merge_section(more, f"{robust.BEGIN}\nB\n{robust.END}\n")
    assert "A\n" not in second and "B\n" in second
    assert second.startswith(other) and second.endswith("## Later section\n\nkept\n")


@pytest.fixture(scope="module")
def range_fmus(tmp_path_factory):
    out = tmp_path_factory.mktemp("robust_fmus")
    models = sorted({r.spec.model for r in robust.load_ranges()})
    return {m: str(build_fmu(m, out_dir=out, compiler="rumoca", opt="-O1")) for m in models}


@pytest.mark.timeout(1500)  # 7 FMU builds and 72 short runs; about 3 minutes on an idle 2-core machine
def test_quick_subset_ends_in_both_interfaces(range_fmus, tmp_path):
    """3 Latin-hypercube runs of every range (and of the shipped sweep) in ME and in CS: all end."""
    outcomes = robust.robust(quick=True, workers=2, out_dir=tmp_path, fmus=range_fmus)
    assert len(outcomes) == 2 * len(robust.load_ranges())
    bad = [f"{o.name} [{o.interface}] {o.ended}/{o.total}: {o.failures}" for o in outcomes if o.ended != o.total]
    assert not bad, bad
    assert all(o.total == robust.QUICK_SAMPLES for o in outcomes)


def test_bench_rewrite_keeps_the_robust_section(tmp_path):
    path = tmp_path / "RESULTS.md"
    path.write_text(f"# Benchmark results\n\nold tables\n\n{robust.BEGIN}\nrobust figures\n{robust.END}\n")
    new = robust.keep_section(path, "# Benchmark results\n\nnew tables\n")
    assert "new tables" in new and "old tables" not in new
    assert f"{robust.BEGIN}\nrobust figures\n{robust.END}" in new
    assert robust.keep_section(tmp_path / "none.md", "x\n") == "x\n"
