"""`landinggear bench` writes issue 10's goals table from its own tables (landinggear/bench.py):
the figures and the met / not met verdicts on rows whose numbers are worked out by hand."""

from __future__ import annotations

import pytest

from landinggear import bench
from landinggear.harness.model import HarnessError

ASL = "LandingGear.Examples.AntiSkidLanding"


def _landing(case="AntiSkidLanding", model=ASL, params=None, end=7.41, cpu=0.0247, steps=1000, rejected=10,
             status="ok"):
    return {"case": case, "model": model, "parameters": params or {}, "end_time": end, "cpu_s": cpu,
            "status": status, "stats": {"steps": steps, "rejected": rejected}}


def _cs_row(model, before, after, me, rumoca=None, steps=100, rejected=5):
    return {"model": f"LandingGear.Examples.{model}", "me_s": me, "rumoca_s": rumoca,
            "rosenbrock": {"seconds": before, "stats": {"steps": 50, "rejected": 0}},
            "cvode": {"seconds": after, "stats": {"steps": steps, "rejected": rejected}}}


def test_the_landing_cases_are_every_law_on_every_runway():
    cases = bench.landing_cases()
    assert cases[0] == ("AntiSkidLanding", ASL, {})
    gw = {(p["law"], p["runway"]) for _, m, p in cases if m == bench.GEAR_WALK}
    assert gw == {(law, rw) for law in (1, 2, 3) for rw in (1, 2, 3, 4)}
    assert len(cases) == 13


def test_real_time_goals_at_their_thresholds():
    # 7.41 s in 24.6 ms is 301.2x real time: met; in 24.8 ms 298.8x: not met
    G = bench.goals(landing=[_landing(cpu=0.0246)])
    asl = next(g for g in G if g["goal"].startswith("AntiSkidLanding"))
    assert asl["met"] is True and asl["measured"] == "301x (24.6 ms CPU for 7.41 s)"
    G = bench.goals(landing=[_landing(cpu=0.0248)])
    assert next(g for g in G if g["goal"].startswith("AntiSkidLanding"))["met"] is False
    # the landing goal is judged on the slowest case: 20 s in 0.5 s is 40x, under 50x
    rows = [_landing(), _landing("GearWalkBraking pbmFuzzy ice", bench.GEAR_WALK, {"law": 3, "runway": 4},
                                 end=20.0, cpu=0.5)]
    land = next(g for g in bench.goals(landing=rows) if g["goal"].startswith("landing runs"))
    assert land["met"] is False and land["measured"] == "lowest 40x (GearWalkBraking pbmFuzzy ice)"
    rows[1]["cpu_s"] = 0.39  # 51x
    land = next(g for g in bench.goals(landing=rows) if g["goal"].startswith("landing runs"))
    assert land["met"] is True
    rows[1]["status"] = "failed"  # a failed run does not meet it at any speed
    land = next(g for g in bench.goals(landing=rows) if g["goal"].startswith("landing runs"))
    assert land["met"] is False and "failed: GearWalkBraking pbmFuzzy ice" in land["measured"]


def test_rejected_share_is_of_the_step_attempts():
    # 100 steps and 11 rejections: 11 / 111 = 9.9 % (met); 12 rejections: 12 / 112 = 10.7 % (not met)
    rows = [_cs_row("DropTest", 0.03, 0.01, 0.02, steps=100, rejected=11)]
    rej = next(g for g in bench.goals(cs_solver=rows) if g["goal"].startswith("rejected"))
    assert rej["met"] is True and rej["measured"] == "highest 9.9 % (`DropTest`)"
    rows = [_cs_row("DropTest", 0.03, 0.01, 0.02, steps=100, rejected=12)]
    rej = next(g for g in bench.goals(cs_solver=rows, landing=[_landing(steps=100, rejected=5)])
               if g["goal"].startswith("rejected"))
    assert rej["met"] is False and "`DropTest` 10.7 %" in rej["measured"]


def test_ratio_goals():
    rows = [_cs_row("DropTest", before=0.09, after=0.03, me=0.04, rumoca=0.2),     # 3.0x, ME/CS 1.33, rumoca 6.7
            _cs_row("NH90HardLanding", before=0.10, after=0.05, me=0.2, rumoca=0.14),  # 2.0x, rumoca 2.8
            _cs_row("NH90CrashLanding", before=0.4, after=0.1, me=0.5, rumoca=1.0)]    # 4.0x
    G = bench.goals(cs_solver=rows)
    imp = next(g for g in G if g["goal"].startswith("impact"))
    assert imp["met"] is False and imp["measured"] == "DropTest 3.0x, NH90HardLanding 2.0x, NH90CrashLanding 4.0x"
    me = next(g for g in G if "fmpy ME" in g["goal"])
    assert me["met"] is True and me["measured"].startswith("lowest ME / CS 1.33 (`DropTest`)")
    ru = next(g for g in G if "rumoca" in g["goal"])
    assert ru["met"] is False and ru["measured"].startswith("lowest rumoca / CS 2.8 (`NH90HardLanding`")
    stats = next(g for g in G if g["goal"].startswith("solver statistics"))
    assert stats["met"] is True and stats["measured"].startswith("3 of 3")


def test_single_run_and_sweep_goals():
    single = [{"what": "FMU co-simulation (embedded solver), loaded once, reset per run", "cpu_seconds": 0.002},
              {"what": "scipy solve_ivp LSODA, same equations, outputs and points", "cpu_seconds": 0.021}]
    sweeps = [{"workload": "tiny runs", "workers": 1, "runs_per_s": 400.0},
              {"workload": "tiny runs", "workers": 2, "runs_per_s": 590.0},   # 295 per worker
              {"workload": "0.2 s runs", "workers": 1, "runs_per_s": 2.0},
              {"workload": "0.2 s runs", "workers": 2, "runs_per_s": 3.7}]    # 1.85
    G = bench.goals(single=single, sweeps=sweeps)
    lsoda = next(g for g in G if "LSODA" in g["goal"])
    assert lsoda["met"] is True and lsoda["measured"] == "10.5x"
    tiny = next(g for g in G if g["goal"].startswith("sweep overhead"))
    assert tiny["met"] is False and "295 runs/s per worker with 2" in tiny["measured"]
    scale = next(g for g in G if g["goal"].startswith("sweep scaling"))
    assert scale["met"] is True and scale["measured"].startswith("1.85")


def test_goals_not_measured_in_a_partial_run_say_so():
    G = bench.goals()
    assert len(G) == 10
    assert all(g["met"] is None and g["measured"] == "not measured in this run" for g in G)
    text = "\n".join(bench._goals_report(G))
    assert text.count("| — |") == 10
    text = "\n".join(bench._goals_report(bench.goals(landing=[_landing(cpu=0.05)])))
    assert "| **not met** |" in text


def test_only_rejects_an_unknown_section(tmp_path):
    with pytest.raises(HarnessError, match="unknown bench section"):
        bench.bench(only=["sweeps"], out=tmp_path / "r.md")
