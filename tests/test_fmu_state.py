"""FMU state (get/set/free, serialize/deserialize) and directional derivatives of our FMUs.

Session-scoped builds (rumoca target, gcc -O1) of three hybrid test models and of
Tests.FMUState.DirectionalDerivatives.  Checked with fmpy:
- Co-Simulation rollback: a run to t1, fmi2GetFMUstate, a continuation that goes elsewhere
  (other communication steps, a changed parameter) to t2, fmi2SetFMUstate, the original
  continuation to t2: bit-identical to an uninterrupted run, across the events between t1 and t2
  (bounce with reinit, relief valve opening, sampled-controller ticks).  The same through
  serialize -> free -> deserialize -> set, also into a fresh instance (not initialized).
- Model Exchange: the same with a fixed-step importer loop that handles state, time and step
  events (state restore and event handling right: first bounce at sqrt(2 h0/g)).
- A serialized state of another model, of the other FMU type, or truncated gives fmi2Error with
  the reason in the log.
- fmi2GetDirectionalDerivative against the closed-form partials of the model (linear
  oscillator: -c/m, -d/m, 1/m; implicit equation and cubic state: v/(1 + 0.5 cos w), -3 kq q^2 ...),
  against a hand central difference, linear in the direction, and without any effect on the
  instance (all values before/after, and a CS run with and without the calls).
- fmpy.validate_fmu reports nothing; the flags are in both ModelExchange and CoSimulation.
"""

from __future__ import annotations

import ctypes
import math

import numpy as np
import pytest

fmpy = pytest.importorskip("fmpy")
from fmpy import read_model_description  # noqa: E402
from fmpy.fmi1 import FMICallException  # noqa: E402
from fmpy.validation import validate_fmu  # noqa: E402
from fmu_instance import FMUInstance  # noqa: E402


DD = "LandingGear.Tests.FMUState.DirectionalDerivatives"
MODELS = {
    "BouncingBall": "LandingGear.Tests.Hybrid.BouncingBall",
    "ReliefVolume": "LandingGear.Tests.Hybrid.ReliefVolume",
    "SampledPI": "LandingGear.Tests.Hybrid.SampledPI",
    "Terminate": "LandingGear.Tests.Hybrid.TerminateOnGround",
    "DD": DD,
}
# model -> (t1, t2, communication step, outputs, discrete variable that must change in (t1, t2],
#           a parameter changed in the continuation that is rolled back)
ROLLBACK = {
    "BouncingBall": (0.3, 0.8, 0.01, ["h", "v"], "bounces", ("g", 5.0)),      # bounce at 0.4515 s
    "ReliefVolume": (0.1, 0.3, 0.02, ["p", "qRelief"], "open", ("qPump", 2e-4)),  # opens ~0.133 s
    "SampledPI": (0.12, 0.4, 0.02, ["y", "u", "integral"], None, ("kp", 5.0)),  # ticks every 0.05 s
}
# (communication steps longer than the solver's steps, so that a solver restart instead of the
# restored solver snapshot would show: it changes the results by 1e-9..1e-11 relative here)


@pytest.fixture(scope="session")
def fmus(fmu_of):
    return {k: fmu_of(m) for k, m in MODELS.items()}


class Instance(FMUInstance):
    """An instantiated 2.0 FMU (fmpy) with a logger that keeps the messages."""

    def __init__(self, fmu, kind="CS", name="inst"):
        super().__init__(fmu, kind, name)
        self.nx = self.md.numberOfContinuousStates
        self.nz = self.md.numberOfEventIndicators

    def init(self, params=None):
        self.f.setupExperiment(startTime=0.0)
        self.f.enterInitializationMode()
        for k, v in (params or {}).items():
            self.f.setReal([self.vr[k]], [v])
        self.f.exitInitializationMode()

    def get_discrete(self, name):
        typ = next(v.type for v in self.md.modelVariables if v.name == name)
        getter = self.f.getInteger if typ in ("Integer", "Enumeration") else self.f.getBoolean
        return float(getter([self.vr[name]])[0])

    def all_reals(self):
        return list(self.f.getReal([v.valueReference for v in self.md.modelVariables if v.type == "Real"]))

    def close(self):
        try:
            self.f.terminate()
        except Exception:
            pass
        super().close()


def _cs_run(inst, t, t_end, dt, outs, disc=None):
    """doStep from t to t_end; rows of [t, outputs..., discrete variable]"""
    rows = []
    for k in range(int(round((t_end - t) / dt))):
        inst.f.doStep(t, dt)
        t = t + dt
        row = [t] + inst.get(outs)
        if disc:
            row.append(inst.get_discrete(disc))
        rows.append(row)
    return np.array(rows), t


def _cs_to(inst, t_end, dt):
    t = 0.0
    for k in range(int(round(t_end / dt))):
        inst.f.doStep(t, dt)
        t += dt
    return t


# ---- model description ----------------------------------------------------------------------

@pytest.mark.parametrize("key", list(MODELS))
def test_validate_and_flags(fmus, key):
    assert validate_fmu(str(fmus[key])) == []
    md = read_model_description(str(fmus[key]))
    for part in (md.modelExchange, md.coSimulation):
        assert part.canGetAndSetFMUstate and part.canSerializeFMUstate and part.providesDirectionalDerivative


# ---- Co-Simulation rollback -----------------------------------------------------------------

@pytest.mark.parametrize("key", list(ROLLBACK))
def test_cs_rollback(fmus, key):
    t1, t2, dt, outs, disc, (par, val) = ROLLBACK[key]
    ref = Instance(fmus[key], "CS", "ref")
    ref.init()
    t = _cs_to(ref, t1, dt)
    expected, _ = _cs_run(ref, t, t2, dt, outs, disc)
    ref.close()
    if disc:
        assert expected[-1, -1] != expected[0, -1], f"{key}: no event between t1 and t2"

    a = Instance(fmus[key], "CS", "a")
    a.init()
    t = _cs_to(a, t1, dt)
    at_t1 = a.all_reals()
    s = a.f.getFMUstate()
    # a continuation elsewhere: other communication steps, a changed parameter
    a.f.setReal([a.vr[par]], [val])
    first, _ = _cs_run(a, t, t2, dt * 0.5, outs, disc)
    assert not np.array_equal(first[-1, 1:], at_t1[:len(outs)])
    a.f.setFMUstate(s)
    assert a.all_reals() == at_t1
    s_again = a.f.getFMUstate()
    assert a.f.serializeFMUstate(s_again) == a.f.serializeFMUstate(s)   # everything restored
    a.f.freeFMUstate(s_again)
    again, _ = _cs_run(a, t, t2, dt, outs, disc)
    assert np.array_equal(again, expected), f"{key}: restored continuation differs by " \
        f"{np.max(np.abs(again - expected)):.3g}"
    # the state can be set again (it is not consumed)
    a.f.setFMUstate(s)
    again2, _ = _cs_run(a, t, t2, dt, outs, disc)
    assert np.array_equal(again2, expected)
    # serialize -> free -> deserialize -> set
    blob = a.f.serializeFMUstate(s)
    a.f.freeFMUstate(s)
    s2 = a.f.deSerializeFMUstate(blob)
    a.f.setFMUstate(s2)
    again3, _ = _cs_run(a, t, t2, dt, outs, disc)
    assert np.array_equal(again3, expected)
    a.f.freeFMUstate(s2)
    a.close()

    # into a fresh instance that was only instantiated (the solver is created from the state)
    b = Instance(fmus[key], "CS", "b")
    s3 = b.f.deSerializeFMUstate(blob)
    b.f.setFMUstate(s3)
    b.f.freeFMUstate(s3)
    assert b.all_reals() == at_t1
    again4, _ = _cs_run(b, t, t2, dt, outs, disc)
    assert np.array_equal(again4, expected)
    b.close()


def test_cs_rollback_after_parameter_change_and_state_before_init(fmus):
    # a state taken before initialization restores the start point: the run after it equals a
    # fresh run even when the first run changed a parameter
    fmu = fmus["BouncingBall"]
    ref = Instance(fmu, "CS", "ref")
    ref.init()
    expected, _ = _cs_run(ref, 0.0, 0.6, 0.01, ["h", "v"])
    ref.close()
    a = Instance(fmu, "CS", "a")
    a.f.setupExperiment(startTime=0.0)
    s = a.f.getFMUstate()
    a.f.enterInitializationMode()
    a.f.setReal([a.vr["h0"]], [2.0])
    a.f.exitInitializationMode()
    other, _ = _cs_run(a, 0.0, 0.6, 0.01, ["h", "v"])
    assert abs(other[0, 1] - 2.0) < 0.01
    a.f.setFMUstate(s)
    a.f.enterInitializationMode()
    a.f.exitInitializationMode()
    again, _ = _cs_run(a, 0.0, 0.6, 0.01, ["h", "v"])
    assert np.array_equal(again, expected)
    a.f.freeFMUstate(s)
    a.close()


def test_cs_rollback_past_terminate(fmus):
    # the terminate flag is part of the state: after terminate() (fmi2Discard) a state taken
    # before the stop continues again, and the stop comes at the same time
    a = Instance(fmus["Terminate"], "CS", "a")
    a.init()
    t = _cs_to(a, 1.0, 0.01)
    s = a.f.getFMUstate()

    def until_stop(t):
        for k in range(300):
            try:
                a.f.doStep(t, 0.01)
            except FMICallException as exc:   # fmi2Discard: terminate() at the last successful time
                assert exc.status == 2
                return a.f.getRealStatus(2)
            t += 0.01
        return None

    t_hit = (10 + math.sqrt(100 + 2 * 9.81 * 0.5)) / 9.81
    first = until_stop(t)
    assert first is not None and abs(first - t_hit) < 1e-6
    assert a.f.getBooleanStatus(3)       # fmi2Terminated
    a.f.setFMUstate(s)
    assert not a.f.getBooleanStatus(3)
    assert until_stop(t) == first
    a.f.freeFMUstate(s)
    a.close()


# ---- Model Exchange ----------------------------------------------------------------------------

class MERunner:
    """A fixed-step (explicit Euler) Model Exchange importer with state, time and step events."""

    def __init__(self, inst):
        self.i = inst
        self.x = np.zeros(max(inst.nx, 1))
        self.dx = np.zeros(max(inst.nx, 1))
        self.z = np.zeros(max(inst.nz, 1))
        self.zprev = np.zeros(max(inst.nz, 1))
        P = ctypes.POINTER(ctypes.c_double)
        self.px, self.pdx = self.x.ctypes.data_as(P), self.dx.ctypes.data_as(P)
        self.pz = self.z.ctypes.data_as(P)
        self.next_time = math.inf
        self.t = 0.0

    def event(self):
        f = self.i.f
        f.enterEventMode()
        self._iterate()

    def _iterate(self):
        f = self.i.f
        while True:
            need, term, _, xch, ntd, nt = f.newDiscreteStates()
            if not need:
                break
        self.next_time = nt if ntd else math.inf
        f.enterContinuousTimeMode()
        self.sync()

    def start(self, params=None):
        self.i.init(params)
        self._iterate()

    def sync(self):
        """re-read the importer's copies from the FMU (after an event or a setFMUstate)"""
        self.i.f.getContinuousStates(self.px, self.i.nx)
        if self.i.nz:
            self.i.f.getEventIndicators(self.pz, self.i.nz)
        self.zprev[:] = self.z

    def run(self, t_end, h, outs, disc=None):
        f, nx, nz = self.i.f, self.i.nx, self.i.nz
        rows = []
        while self.t < t_end - 1e-12:
            f.getDerivatives(self.pdx, nx)
            tn = min(self.t + h, t_end)
            time_event = self.next_time <= tn
            if time_event:
                tn = self.next_time
            self.x[:nx] += (tn - self.t) * self.dx[:nx]
            self.t = tn
            f.setTime(self.t)
            f.setContinuousStates(self.px, nx)
            state_event = False
            if nz:
                f.getEventIndicators(self.pz, nz)
                state_event = bool(np.any(np.sign(self.z[:nz]) != np.sign(self.zprev[:nz])))
            step_event, _ = f.completedIntegratorStep()
            if time_event or state_event or step_event:
                self.event()
            else:
                self.zprev[:] = self.z
            rows.append([self.t] + self.i.get(outs) + ([self.i.get_discrete(disc)] if disc else []))
        return np.array(rows)


@pytest.mark.parametrize("key", ["BouncingBall", "SampledPI"])
def test_me_state_restore(fmus, key):
    t1, t2, _, outs, disc, _ = ROLLBACK[key]
    h = 1e-3
    ref = MERunner(Instance(fmus[key], "ME", "ref"))
    ref.start()
    ref.run(t1, h, outs, disc)
    expected = ref.run(t2, h, outs, disc)
    ref.i.close()
    if disc:
        assert expected[-1, -1] != expected[0, -1], f"{key}: no event between t1 and t2"

    r = MERunner(Instance(fmus[key], "ME", "a"))
    r.start()
    r.run(t1, h, outs, disc)
    at_t1 = r.i.all_reals()
    nt1 = r.next_time
    s = r.i.f.getFMUstate()
    r.run(t2, 0.7 * h, outs, disc)             # elsewhere
    r.i.f.setFMUstate(s)
    r.t, r.next_time = t1, nt1           # the importer's own time and next-event bookkeeping
    r.sync()
    assert r.i.all_reals() == at_t1
    again = r.run(t2, h, outs, disc)
    assert np.array_equal(again, expected)
    blob = r.i.f.serializeFMUstate(s)
    r.i.f.freeFMUstate(s)
    s2 = r.i.f.deSerializeFMUstate(blob)
    r.i.f.setFMUstate(s2)
    r.i.f.freeFMUstate(s2)
    r.t, r.next_time = t1, nt1
    r.sync()
    again2 = r.run(t2, h, outs, disc)
    assert np.array_equal(again2, expected)
    r.i.close()
    if key == "BouncingBall":
        # event handling after the restore: first bounce at sqrt(2 h0/g), v = e g t_b upward
        tb = math.sqrt(2 * 1.0 / 9.81)
        k = int(np.argmax(again[:, 2] > 0))
        assert abs(again[k, 0] - tb) < 2 * h
        assert abs(again[k, 2] - 0.8 * 9.81 * tb) < 0.05


# ---- errors -----------------------------------------------------------------------------------

def test_deserialize_foreign_state_fails(fmus):
    a = Instance(fmus["BouncingBall"], "CS", "a")
    a.init()
    _cs_to(a, 0.1, 0.01)
    s = a.f.getFMUstate()
    blob = a.f.serializeFMUstate(s)
    a.f.freeFMUstate(s)
    a.close()

    b = Instance(fmus["ReliefVolume"], "CS", "b")
    b.init()
    with pytest.raises(FMICallException):
        b.f.deSerializeFMUstate(blob)
    text = " ".join(m for st, m in b.messages if st == 3)
    assert "belongs to another model" in text and "BouncingBall" in text and "ReliefVolume" in text
    # the instance is still usable
    _cs_to(b, 0.05, 0.01)
    b.close()

    m = Instance(fmus["BouncingBall"], "ME", "m")  # same model, other FMU type
    with pytest.raises(FMICallException):
        m.f.deSerializeFMUstate(blob)
    assert any("Co-Simulation" in msg for _, msg in m.messages)
    with pytest.raises(FMICallException):           # truncated
        m.f.deSerializeFMUstate(blob[:-8])
    with pytest.raises(FMICallException):           # not a state at all
        m.f.deSerializeFMUstate(b"\0" * len(blob))
    assert any("bad magic" in msg for _, msg in m.messages)
    m.close()


# ---- directional derivatives -------------------------------------------------------------------

P = dict(m=2.0, c=50.0, d=3.0, kq=1.5)
X0 = dict(x=0.3, v=-0.7, q=0.8, F=3.0)
UNKNOWNS = ["der(x)", "der(v)", "der(q)", "a", "w"]
KNOWNS = ["x", "v", "q", "F"]


def _dd_me(fmus):
    inst = Instance(fmus["DD"], "ME", "dd")
    r = MERunner(inst)
    r.start()
    inst.f.setReal([inst.vr["F"]], [X0["F"]])
    r.x[:3] = [X0["x"], X0["v"], X0["q"]]
    order = [v.variable.derivative.name for v in inst.md.derivatives]
    assert order == ["x", "v", "q"]
    inst.f.setContinuousStates(r.px, 3)
    return inst, r


def _closed_form(w):
    x, v, q = X0["x"], X0["v"], X0["q"]
    m, c, d, kq = P["m"], P["c"], P["d"], P["kq"]
    den = 1 + 0.5 * math.cos(w)
    dw = {"x": v / den, "v": x / den, "q": 0.0, "F": 1 / (c * den)}
    J = {
        "der(x)": {"x": 0.0, "v": 1.0, "q": 0.0, "F": 0.0},
        "der(v)": {"x": -c / m, "v": -d / m, "q": 0.0, "F": 1 / m},
        "der(q)": {k: kq * dw[k] for k in KNOWNS},
        "w": dw,
    }
    J["der(q)"]["q"] = -3 * kq * q ** 2
    J["a"] = J["der(v)"]
    return J


def test_directional_derivative_closed_form(fmus):
    inst, r = _dd_me(fmus)
    w = inst.get(["w"])[0]
    assert abs(w + 0.5 * math.sin(w) - (X0["x"] * X0["v"] + X0["F"] / P["c"])) < 1e-10
    J = _closed_form(w)
    unk = [inst.vr[n] for n in UNKNOWNS]
    for k in KNOWNS:
        col = inst.f.getDirectionalDerivative(unk, [inst.vr[k]], [1.0])
        for name, val in zip(UNKNOWNS, col):
            exp = J[name][k]
            assert abs(val - exp) <= 1e-7 * max(1.0, abs(exp)), f"d {name}/d {k} = {val}, closed form {exp}"
    # linear in the direction: J (x, v, q, F) . dv  = sum of the columns
    dv = [1.0, 2.0, -1.0, 0.5]
    got = inst.f.getDirectionalDerivative(unk, [inst.vr[k] for k in KNOWNS], dv)
    for name, val in zip(UNKNOWNS, got):
        exp = sum(J[name][k] * s for k, s in zip(KNOWNS, dv))
        assert abs(val - exp) <= 1e-7 * max(1.0, abs(exp))
    inst.close()


def test_directional_derivative_against_hand_difference(fmus):
    inst, r = _dd_me(fmus)
    unk = [inst.vr[n] for n in UNKNOWNS]
    x0 = r.x[:3].copy()

    def values(x, F):
        r.x[:3] = x
        inst.f.setContinuousStates(r.px, 3)
        inst.f.setReal([inst.vr["F"]], [F])
        return np.array(inst.f.getReal(unk))

    for j, k in enumerate(KNOWNS):
        dd = np.array(inst.f.getDirectionalDerivative(unk, [inst.vr[k]], [1.0]))
        h = 1e-6
        xp, xm = x0.copy(), x0.copy()
        Fp = Fm = X0["F"]
        if j < 3:
            xp[j] += h
            xm[j] -= h
        else:
            Fp, Fm = X0["F"] + h, X0["F"] - h
        fd = (values(xp, Fp) - values(xm, Fm)) / (2 * h)
        values(x0, X0["F"])
        assert np.allclose(dd, fd, rtol=1e-6, atol=1e-8), f"d/d{k}: FMU {dd}, hand {fd}"
    inst.close()


def test_directional_derivative_leaves_state_unchanged(fmus):
    inst, r = _dd_me(fmus)
    vrs = [v.valueReference for v in inst.md.modelVariables if v.type == "Real"]
    before = list(inst.f.getReal(vrs))
    z0 = r.x[:3].copy()
    inst.f.getDirectionalDerivative([inst.vr[n] for n in UNKNOWNS], [inst.vr[k] for k in KNOWNS], [1, 1, 1, 1])
    assert list(inst.f.getReal(vrs)) == before
    inst.f.getContinuousStates(r.px, 3)
    assert np.array_equal(r.x[:3], z0)
    # knowns that are neither states nor inputs: error
    with pytest.raises(FMICallException):
        inst.f.getDirectionalDerivative([inst.vr["der(v)"]], [inst.vr["a"]], [1.0])
    assert any("neither a continuous state" in m for _, m in inst.messages)
    inst.close()

    # Co-Simulation: d(outputs)/d(input) in the middle of a run, and the run is unaffected
    def cs(with_dd):
        c = Instance(fmus["DD"], "CS", "cs")
        c.init()
        c.f.setReal([c.vr["F"]], [X0["F"]])
        t, rows, cols = 0.0, [], []
        for k in range(40):
            c.f.doStep(t, 0.01)
            t += 0.01
            if with_dd:
                cols.append(c.f.getDirectionalDerivative([c.vr["a"], c.vr["w"], c.vr["der(q)"]], [c.vr["F"]], [1.0]))
            rows.append(c.get(["x", "v", "q", "a", "w"]))
        c.close()
        return np.array(rows), np.array(cols)

    plain, _ = cs(False)
    rows, cols = cs(True)
    assert np.array_equal(rows, plain)
    w = rows[:, 4]
    den = 1 + 0.5 * np.cos(w)
    assert np.allclose(cols[:, 0], 1 / P["m"], rtol=1e-8)
    assert np.allclose(cols[:, 1], 1 / (P["c"] * den), rtol=1e-6)
    assert np.allclose(cols[:, 2], P["kq"] / (P["c"] * den), rtol=1e-6)
