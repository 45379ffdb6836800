"""Reference trajectories (tests/references/, `landinggear conform --references check|update`): the
comparison finds a changed signal, a changed status, a lost or new signal and names the worst one; the
stored files are byte-for-byte reproducible; and a subset of the stored references is checked against
FMUs built from this tree (the full check is `make references` and part of `make conform`)."""

from __future__ import annotations

import numpy as np
import pytest

from landinggear import conform as cf
from landinggear import references as refs


def _run(values: dict, t=None, status="ok", end=1.0):
    t = np.linspace(0.0, end, 101) if t is None else t
    return {"status": status, "error": None, "end_time": end, "time": t,
            "values": {k: (v(t) if callable(v) else v) for k, v in values.items()}}


SIGNALS = {"x": lambda t: np.sin(2 * np.pi * t), "n": lambda t: np.floor(4 * t)}
SETTINGS = {"stop_time": 1.0, "interval": 0.01, "tolerance": 1e-6}


def _check(old: dict, new: dict, tol=None):
    return refs.compare("M", {**refs.compact(old), "settings": SETTINGS}, {**refs.compact(new), "settings": SETTINGS},
                        tol)


def test_same_run_is_the_same_and_stored_compactly():
    ref = refs.compact(_run(SIGNALS))
    assert len(ref["time"]) == refs.POINTS and ref["time"][-1] == 1.0
    assert ref["final"] == {"n": 4.0, "x": pytest.approx(0.0, abs=1e-9)}
    c = _check(_run(SIGNALS), _run(SIGNALS))
    assert c.verdict == "same" and c.worst.ratio == 0.0 and not c.notes


def test_a_changed_signal_is_found_with_its_worst_point():
    # x moves by 3e-6 (1.5e-6 of its range 2) around t = 0.5: allowed is 1e-6 * 2 + 1e-12
    bumped = {**SIGNALS, "x": lambda t: np.sin(2 * np.pi * t) + np.where(np.abs(t - 0.5) < 0.02, 3e-6, 0.0)}
    c = _check(_run(SIGNALS), _run(bumped))
    assert c.verdict == "differ" and c.worst.name == "x"
    assert c.worst.ratio == pytest.approx(3e-6 / (1e-6 * 2 + 1e-12), rel=1e-3) and 0.48 <= c.worst.at <= 0.52
    assert c.worst.final_ratio == 0.0  # the end is untouched
    assert _check(_run(SIGNALS), _run(bumped), refs.Tolerances(rtol=1e-5, reason="r")).verdict == "same"
    text = refs.markdown([c], 1.0)
    assert "**DIFFER**" in text and "`x`" in text and "1.5 @ 0.5" in text.replace("1.5 @ 0.505", "1.5 @ 0.5")


def test_status_end_time_and_signal_set_are_compared():
    c = _check(_run(SIGNALS), {"status": "failed", "error": "assert failed at t=0", "end_time": None, "time": None,
                               "values": {}})
    assert c.verdict == "differ" and "status failed (assert failed at t=0), reference ok" in c.notes[0]
    bad = {"status": "failed", "error": "M.m: must be > 0", "end_time": None, "time": None, "values": {}}
    assert _check(bad, bad).verdict == "same"  # a Bad* model that keeps failing
    c = _check(_run(SIGNALS), _run(SIGNALS, t=np.linspace(0, 0.9, 91), end=0.9, status="terminated"))
    assert c.verdict == "differ" and c.notes[0].startswith("end time 0.9 s, reference 1 s")
    c = _check(_run(SIGNALS), _run({"x": SIGNALS["x"], "y": SIGNALS["n"]}))
    assert c.verdict == "differ"
    assert any("no longer in the FMU: n" in n for n in c.notes) and any("without a reference: y" in n for n in c.notes)
    assert refs.compare("M", None, refs.compact(_run(SIGNALS))).verdict == "missing"


def test_models_without_a_reference_are_one_line_of_the_report():
    """147 Tests models have no reference: one line names them, the table keeps the checked ones."""
    gone = [refs.compare(f"LandingGear.Tests.P.M{i}", None, refs.compact(_run(SIGNALS))) for i in range(3)]
    text = refs.markdown([_check(_run(SIGNALS), _run(SIGNALS)), *gone], 1.0)
    assert "3 without a reference" in text and "Tests.P.M0, Tests.P.M1, Tests.P.M2." in text
    assert "MISSING" not in text and sum(line.startswith("| ") for line in text.splitlines()) == 2  # header, M


def test_event_value_after_the_event_is_stored():
    t = np.array([0.0, 0.5, 0.5, 1.0])  # a jump from 0 to 1 at 0.5
    ref = refs.compact({"status": "ok", "error": None, "end_time": 1.0, "time": t,
                        "values": {"b": np.array([0.0, 0.0, 1.0, 1.0])}}, points=3)
    assert ref["signals"]["b"] == [0.0, 1.0, 1.0]


def test_stored_file_is_reproducible_and_tolerances_need_a_reason(tmp_path):
    run = _run(SIGNALS)
    assert refs.write("M", run, SETTINGS, tmp_path) == ("ok", True)
    first = refs.ref_path("M", tmp_path).read_bytes()
    assert refs.write("M", run, SETTINGS, tmp_path) == ("ok", False)  # same numbers: not rewritten
    assert refs.dumps("M", refs.compact(run), SETTINGS) == first  # no time stamp in the gzip header
    assert refs.load("M", tmp_path)["signals"]["n"][-1] == 4.0
    f = tmp_path / "tolerances.toml"
    f.write_text('[model."A.B"]\nrtol = 1e-4\n')
    with pytest.raises(ValueError, match="needs a reason"):
        refs.load_tolerances(f)
    f.write_text('[model."A.B"]\nrtol = 1e-4\nreason = "relay limit cycle"\n')
    assert refs.load_tolerances(f)["A.B"].rtol == 1e-4


def test_every_example_has_a_reference_and_none_is_stale():
    """Every example has its reference; no reference is left for a model that no longer exists (a
    renamed model: `git mv` its file). Tests models without one are listed by the check and written
    with `--references update` (tests/references/README.md)."""
    models = cf.conform_models()
    examples = [m for m in models if m.startswith("LandingGear.Examples.")]
    missing = [m for m in examples if not refs.ref_path(m).exists()]
    assert not missing, f"no reference for {missing[:5]}: `landinggear conform --references update MODEL`"
    assert refs.stale(models) == []
    refs.load_tolerances()  # the shipped tolerances parse and give their reasons


# a small subset built from this tree: an example with states, events (bounces), a model that must fail
SUBSET = ["LandingGear.Examples.CoSim.DropTestMonolithic", "LandingGear.Tests.Hybrid.BouncingBall",
          "LandingGear.Tests.Translational.BadMass"]


@pytest.mark.timeout(900)
def test_subset_matches_its_stored_references(tmp_path):
    from concurrent.futures import ThreadPoolExecutor

    with ThreadPoolExecutor(max_workers=2) as pool:
        checks = list(pool.map(lambda m: refs.check_model(m, tmp_path, timeout=120), SUBSET))
    report = refs.markdown(checks, 0.0)
    assert [c.verdict for c in checks] == ["same"] * len(SUBSET), report
    drop, ball, bad = checks
    assert len(drop.diffs) >= 6 and any(d.name == "bounces" for d in ball.diffs) and not bad.diffs
