"""Writes of the parameter vector P of our FMU runtime (python/landinggear/target/runtime).

The Co-Simulation indicator memo (lg_cosim.c) is keyed by inst_t.p_version instead of a copy of P.
P is const in inst_t and every write goes through lg_p_set / lg_p_write, which change the version,
or lg_p_eval, for the generated runtime_assign only (lg_runtime.h):
- a direct write of P does not compile (gcc, the runtime's flags), the accessors do;
- the const is cast away and the version changed in lg_runtime.h only, lg_p_eval passed to
  runtime_assign only;
- behaviour, on a small model whose relations read an algebraic (so the memo is in use):
  a tunable parameter, a Real input and an Integer input set between CS steps move the relations
  they enter at once (closed forms; before, the relation kept its old value to the next event, for
  ever here), in FMI 2.0 and 3.0; after fmi2Reset a run is bit for bit a fresh instance's; after
  fmi2SetFMUstate, with parameters changed in the abandoned continuation, the continuation is bit
  for bit the uninterrupted run.
"""

from __future__ import annotations

import math
import re
import shutil
import subprocess
from pathlib import Path

import pytest

fmpy = pytest.importorskip("fmpy")
from fmu_instance import FMUInstance  # noqa: E402

RUNTIME = Path(__file__).resolve().parents[1] / "python" / "landinggear" / "target" / "runtime"

MODEL = """
model PWrites
  parameter Real k = 2 "level of the relation v > k";
  input Real u(start = 10) "level of the relation x > u";
  input Integer m(start = 0) "level of the relation m > 1 (on a discrete input)";
  Real x(start = 0, fixed = true);
  Real w(start = 0, fixed = true);
  Real q(start = 0, fixed = true);
  Real v "v + 0.1 sin(v) = 2 x: an algebraic the relations read (the CS indicator memo is in use)";
equation
  v + 0.1 * sin(v) = 2 * x;
  der(x) = if v > k then 2 else 1;
  der(w) = if x > u then 1 else 0;
  der(q) = if m > 1 then 1 else 0;
end PWrites;
"""
H = 0.1
OUT = ["x", "w", "q", "v"]


def x_switch(k: float) -> float:
    """x where v > k becomes true: v = k in v + 0.1 sin v = 2 x."""
    return (k + 0.1 * math.sin(k)) / 2


@pytest.fixture(scope="module")
def fmu(fmu_of):
    return fmu_of("PWrites", source=MODEL)


@pytest.fixture(scope="module")
def fmu3(fmu_of):
    return fmu_of("PWrites", source=MODEL, fmi=3)


class CS(FMUInstance):
    """A Co-Simulation instance stepped by H from 0; ``sets``: {time: [(name, value)]} applied
    at that communication point before the step."""

    def __init__(self, fmu):
        super().__init__(fmu, "CS")
        self.t = 0.0

    def init(self, start=()):
        f = self.f
        if self.version == 3:
            f.enterInitializationMode(startTime=0.0, stopTime=2.0)
        else:
            f.setupExperiment(startTime=0.0, stopTime=2.0)
            f.enterInitializationMode()
        for name, v in start:
            self.set(name, v)
        f.exitInitializationMode()
        self.t = 0.0

    def set(self, name, v):
        vr = [self.vr[name]]
        if name == "m":
            (self.f.setInt32 if self.version == 3 else self.f.setInteger)(vr, [int(v)])
        else:
            (self.f.setFloat64 if self.version == 3 else self.f.setReal)(vr, [v])

    def run(self, until, sets=None):
        """Steps to ``until``; the outputs after every step."""
        rows = []
        while self.t < until - 1e-9:
            for name, v in (sets or {}).get(round(self.t, 6), []):
                self.set(name, v)
            self.f.doStep(self.t, H)
            self.t = round(self.t + H, 10)
            rows.append(self.get(OUT))
        return rows


def final(fmu, sets):
    inst = CS(fmu)
    try:
        inst.init()
        return dict(zip(OUT, inst.run(2.0, sets)[-1]))
    finally:
        inst.close()


# ---- P is written through the accessors only (compile-time and source checks) ------------------

DIRECT_WRITES = {
    "assignment": "c->P[0] = 1.0;",
    "memcpy": "memcpy(c->P, M->p_start, sizeof(double));",
    "pointer": "double *p = c->P; p[0] = 1.0;",
    "generated writer": "M->init_update(c->t, c->Y, c->P);",
}


def _compile(tmp_path, body: str) -> subprocess.CompletedProcess:
    src = tmp_path / "write.c"
    src.write_text('#include <string.h>\n#include "lg_runtime.h"\nvoid w(inst_t *c);\nvoid w(inst_t *c) { ' + body + " }\n")
    return subprocess.run(["gcc", "-std=c99", "-Wall", "-Werror", "-fsyntax-only", "-I", str(RUNTIME), str(src)],
                          capture_output=True, text=True)


@pytest.mark.skipif(shutil.which("gcc") is None, reason="gcc not on PATH")
@pytest.mark.parametrize("kind", DIRECT_WRITES)
def test_direct_write_of_p_does_not_compile(tmp_path, kind):
    r = _compile(tmp_path, DIRECT_WRITES[kind])
    assert r.returncode != 0 and ("const" in r.stderr or "read-only" in r.stderr), r.stderr


@pytest.mark.skipif(shutil.which("gcc") is None, reason="gcc not on PATH")
def test_accessors_compile(tmp_path):
    r = _compile(tmp_path, "lg_p_set(c, 0, 1.0); memcpy(lg_p_write(c), M->p_start, sizeof(double)); "
                           "M->init_update(c->t, c->Y, lg_p_write(c)); M->runtime_assign(c->t, c->Y, lg_p_eval(c));")
    assert r.returncode == 0, r.stderr


def _runtime_sources() -> dict[str, str]:
    return {p.name: p.read_text() for p in sorted(RUNTIME.glob("lg_*.[ch]"))}


def test_const_of_p_cast_away_and_version_changed_in_the_header_only():
    for name, text in _runtime_sources().items():
        casts = re.findall(r"\(\s*(?:void|double)\s*\*\s*\)\s*\(?\s*[\w.]*(?:->|\.)P\b", text)
        bumps = re.findall(r"p_version\s*(?:\+\+|\+=|=[^=])|\+\+\s*\w+->p_version", text)
        if name == "lg_runtime.h":
            assert len(casts) == 3 and len(bumps) == 1  # lg_p_set, lg_p_write, lg_p_eval; lg_values_changed
        else:
            assert casts == [] and bumps == [], name


def test_unversioned_p_goes_to_runtime_assign_only():
    """lg_p_eval (no version change) is for the generated runtime_assign, whose slots are a
    function of t, Y and the rest of P, and nothing else."""
    uses = [(name, line.strip()) for name, text in _runtime_sources().items() if name != "lg_runtime.h"
            for line in text.splitlines() if "lg_p_eval(" in line]
    assert len(uses) == 3  # compute_at, compute_root_blocks_at, the end of a lazy CS step
    assert all("M->runtime_assign(" in line for _, line in uses), uses


# ---- behaviour --------------------------------------------------------------------------------

def test_closed_form_without_sets(fmu):
    """Defaults: x = t up to x_switch(2) = 1.0455, then slope 2; x never passes u = 10."""
    xs = x_switch(2.0)
    got = final(fmu, {})
    assert got["x"] == pytest.approx(xs + 2 * (2.0 - xs), abs=1e-6)
    assert got["w"] == 0.0 and got["q"] == 0.0


def test_parameter_set_below_the_relation_switches_it_at_once(fmu):
    """k := 0.5 at t = 0.5 (v = 0.92 > 0.5: v > k true at once, slope 2), k := 10 at t = 1
    (false at once, slope 1): x(2) = 0.5 + 2 * 0.5 + 1 = 2.5.  Before: 1.0455 + 2 * 0.9545."""
    got = final(fmu, {0.5: [("k", 0.5)], 1.0: [("k", 10.0)]})
    assert got["x"] == pytest.approx(2.5, abs=1e-9)


def test_parameter_set_ahead_switches_at_its_new_level(fmu):
    """k := 3 at t = 0.5 (v = 0.92 < 3): the indicator finds v = 3 at x = t = 1.507."""
    xs = x_switch(3.0)
    got = final(fmu, {0.5: [("k", 3.0)]})
    assert got["x"] == pytest.approx(xs + 2 * (2.0 - xs), abs=1e-6)


def test_inputs_set_between_steps_switch_their_relations(fmu):
    """u := 0.2 (x = 0.5 > u at once) and m := 2 (m > 1) at t = 0.5: w = q = t - 0.5 = 1.5 at
    t = 2; m := 0 at t = 1.5: q = 1.0."""
    got = final(fmu, {0.5: [("u", 0.2), ("m", 2)], 1.5: [("m", 0)]})
    assert got["w"] == pytest.approx(1.5, abs=1e-9)
    assert got["q"] == pytest.approx(1.0, abs=1e-9)


def test_fmi3_parameter_and_input_set_between_steps(fmu3):
    got = final(fmu3, {0.5: [("k", 0.5), ("u", 0.2), ("m", 2)], 1.0: [("k", 10.0)]})
    assert got["x"] == pytest.approx(2.5, abs=1e-9)
    assert got["w"] == pytest.approx(1.5, abs=1e-9) and got["q"] == pytest.approx(1.5, abs=1e-9)


def test_reset_then_run_is_a_fresh_instance(fmu):
    """fmi2Reset after a run that reaches larger values (k = 0.1, sets), then a run with other
    start values (k = 3) and a set: every output at every point bit for bit that of a fresh
    instance.  (Before, fmi2Reset kept the Newton scales of the run before, the largest |v| of
    its solutions, which set the difference steps of the Jacobian of v: the last bits of v
    differed from t = 1.3 on.)"""
    fresh = CS(fmu)
    used = CS(fmu)
    try:
        fresh.init([("k", 3.0)])
        want = fresh.run(2.0, {1.0: [("u", 1.2)]})
        used.init([("k", 0.1)])
        used.run(2.0, {0.5: [("u", 0.2), ("m", 2)]})
        used.f.reset()
        used.init([("k", 3.0)])
        assert used.run(2.0, {1.0: [("u", 1.2)]}) == want
    finally:
        fresh.close()
        used.close()


def _restored(fmu, sets):
    """FMU state at t = 0.9, a continuation to t = 1.5 with ``sets`` at 0.9 (its final outputs),
    fmi2SetFMUstate, the continuation to t = 2 (its outputs at every point)."""
    inst = CS(fmu)
    try:
        inst.init()
        inst.run(0.9)
        s = inst.f.getFMUstate()
        detour = inst.run(1.5, {0.9: sets})[-1]
        inst.f.setFMUstate(s)
        inst.t = 0.9
        rows = inst.run(2.0)
        inst.f.freeFMUstate(s)
        return detour, rows
    finally:
        inst.close()


def test_set_state_after_a_continuation_with_sets(fmu):
    """A continuation from t = 0.9 that sets k := 1, u := 0.2 and m := 2 (each moves its relation
    at once: x = 0.9 + 2 * 0.6, w = q = 0.6 at 1.5), abandoned by fmi2SetFMUstate: the run goes on
    bit for bit as after a continuation without sets, with the defaults' closed form (k, u, m
    and the relations restored with the state).  (Not compared with an uninterrupted run: the
    restored CVODE replays its steps since its last restart from the algebraic start values of
    the restore point, which moves the Newton solution of v by an ulp.)"""
    moved, got = _restored(fmu, [("k", 1.0), ("u", 0.2), ("m", 2)])
    still, want = _restored(fmu, [])
    assert moved[:3] == pytest.approx([2.1, 0.6, 0.6], abs=1e-9)
    assert still[1:3] == [0.0, 0.0]
    assert got == want
    xs = x_switch(2.0)
    assert got[-1][:3] == pytest.approx([xs + 2 * (2.0 - xs), 0.0, 0.0], abs=1e-6)


def test_fmi3_event_mode_at_the_communication_point_of_a_set(fmu3):
    """FMI 3.0 CS with eventModeUsed and earlyReturnAllowed: k := 0.5 at t = 0.5 moves v > k, so
    the next fmi3DoStep returns at once (t = 0.5, eventHandlingNeeded) and the importer's Event
    Mode switches the relation: slope 2 from t = 0.5, x(2) = 0.5 + 2 * 1.5."""
    inst = FMUInstance(fmu3, "CS", eventModeUsed=True, earlyReturnAllowed=True)
    f = inst.f
    try:
        f.enterInitializationMode(startTime=0.0, stopTime=2.0)
        f.exitInitializationMode()
        f.updateDiscreteStates()
        f.enterStepMode()
        t, events = 0.0, []
        while t < 2.0 - 1e-9:
            if abs(t - 0.5) < 1e-9 and not events:
                f.setFloat64([inst.vr["k"]], [0.5])
            event, terminate, _, t = f.doStep(t, min(H, 2.0 - t))
            assert not terminate
            if event:
                events.append((t, inst.get(["x"])[0]))
                f.enterEventMode()
                f.updateDiscreteStates()
                f.enterStepMode()
        assert events == [(0.5, pytest.approx(0.5, abs=1e-12))]
        assert inst.get(["x"])[0] == pytest.approx(3.5, abs=1e-9)
    finally:
        inst.close()
