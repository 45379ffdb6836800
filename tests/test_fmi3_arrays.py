"""FMI 3.0 array variables (FMI 3.0 standard, 2.4.7.6 <Dimension>; 2.2.6.1 the value arrays of
fmi3Get/Set: row-major, nValues counts elements).

Model: three decoupled decays der(x[i]) = -k[i] x[i], x(0) = x0, and y = A x[1:2] with a 2x2
parameter matrix A, s = x[1] + x[2] + x[3]. Closed form: x_i(t) = x0_i exp(-k_i t).

- the 3.0 FMU exports k, x0, A, x, y and der(x) as arrays (one value reference each, <Dimension>,
  start values row-major), the 2.0 FMU element by element; fmpy.validation finds nothing;
- fmi3Get/SetFloat64 take nValues = the number of elements; a wrong count or the value reference
  of an element inside an array is refused with fmi3Error;
- a set of k and A (in Instantiated) changes the solution as the closed form says, including the
  row-major order of A;
- fmi3GetDirectionalDerivative with an array seed: d der(x)/dx = diag(-k);
- the harness records the arrays element by element (y[1], y[2]) and takes element parameters
  (k[2]) for either version: the 3.0 run equals the 2.0 run within 1e-9 in Co-Simulation.
"""

from __future__ import annotations

import math
import shutil

import numpy as np
import pytest

fmpy = pytest.importorskip("fmpy")
from fmpy import extract, read_model_description  # noqa: E402
from fmpy.fmi1 import FMICallException  # noqa: E402
from fmpy.fmi3 import FMU3Slave  # noqa: E402
from fmpy.validation import validate_fmu  # noqa: E402

from landinggear.build import build_fmu  # noqa: E402
from landinggear.run import run  # noqa: E402

MODEL = """
model ArrayDecay "three decoupled decays and a 2x2 gain matrix"
  parameter Real k[3](each unit = "1/s") = {1, 2, 4} "decay rates";
  parameter Real x0[3] = {1, 2, 3} "initial values";
  parameter Real A[2, 2] = [1, 2; 3, 4] "gain matrix";
  Real x[3](each start = 0, each fixed = false) "decaying states";
  output Real y[2] "A * x[1:2]";
  output Real s "x[1] + x[2] + x[3]";
initial equation
  x = x0;
equation
  for i in 1:3 loop
    der(x[i]) = -k[i] * x[i];
  end for;
  y[1] = A[1, 1] * x[1] + A[1, 2] * x[2];
  y[2] = A[2, 1] * x[1] + A[2, 2] * x[2];
  s = x[1] + x[2] + x[3];
end ArrayDecay;
"""
X0 = np.array([1.0, 2.0, 3.0])


@pytest.fixture(scope="module")
def fmus(tmp_path_factory):
    d = tmp_path_factory.mktemp("fmi3_arrays")
    src = d / "ArrayDecay.mo"
    src.write_text(MODEL)
    return {v: build_fmu("ArrayDecay", out_dir=d / f"fmi{v}", file=src, compiler="rumoca", opt="-O1", fmi=v)
            for v in (2, 3)}


class Slave:
    """An fmpy FMU3Slave of the array model, with the messages of its logger."""

    def __init__(self, fmu):
        self.md = read_model_description(str(fmu))
        self.dir = extract(str(fmu))
        self.var = {v.name: v for v in self.md.modelVariables}
        self.log: list[str] = []
        self.f = FMU3Slave(guid=self.md.guid, unzipDirectory=self.dir,
                           modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName="arr")

        def logger(env, status, category, message):
            self.log.append(message.decode() if isinstance(message, bytes) else str(message))

        self.f.instantiate(logMessage=logger)

    def vr(self, *names):
        return [self.var[n].valueReference for n in names]

    def simulate(self, t_end, h=0.01):
        self.f.enterInitializationMode(startTime=0.0, stopTime=t_end)
        self.f.exitInitializationMode()
        t = 0.0
        while t < t_end - 1e-12:
            self.f.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            t += h

    def close(self):
        self.f.freeInstance()
        shutil.rmtree(self.dir, ignore_errors=True)


def test_arrays_are_fmi3_array_variables(fmus):
    assert validate_fmu(str(fmus[3])) == []
    md3 = read_model_description(str(fmus[3]))
    v3 = {v.name: v for v in md3.modelVariables}
    assert {n: v3[n].shape for n in ("k", "x0", "A", "x", "y", "der(x)", "s")} == {
        "k": (3,), "x0": (3,), "A": (2, 2), "x": (3,), "y": (2,), "der(x)": (3,), "s": ()}
    assert v3["A"].start.split() == ["1.0", "2.0", "3.0", "4.0"]          # row-major: A[1,1] A[1,2] A[2,1] A[2,2]
    assert v3["der(x)"].derivative is v3["x"]
    assert [d.variable.name for d in md3.derivatives] == ["der(x)"]
    assert sorted(o.variable.name for o in md3.outputs) == ["s", "y"]
    vrs = [v.valueReference for v in md3.modelVariables]
    assert len(vrs) == len(set(vrs))
    # FMI 2.0 stays scalar: one variable per element, with the value references the 3.0 arrays
    # start at (the runtime's element value references are vr .. vr + n - 1)
    v2 = {v.name: v.valueReference for v in read_model_description(str(fmus[2])).modelVariables}
    assert "k" not in v2 and v2["A[1,2]"] == v3["A"].valueReference + 1 and v2["x[3]"] == v3["x"].valueReference + 2


def test_get_and_set_count_elements(fmus):
    s = Slave(fmus[3])
    try:
        k, s_, x0 = s.vr("k", "s", "x0")
        s.f.setFloat64([k, x0], [0.5, 1.0, 3.0, 4.0, 5.0, 6.0])           # nValues = 6 for two arrays
        s.f.enterInitializationMode(startTime=0.0, stopTime=0.5)
        assert s.f.getFloat64([x0, k], 6) == [4.0, 5.0, 6.0, 0.5, 1.0, 3.0]
        with pytest.raises(FMICallException):
            s.f.getFloat64([k], 1)                                         # nValues must count the elements
        assert "nValues = 1" in s.log[-1] and "3 values" in s.log[-1]
        with pytest.raises(FMICallException):
            s.f.getFloat64([k + 1], 1)                                     # an element inside the array k
        assert "an element inside the array" in s.log[-1]
        s.f.exitInitializationMode()
        for i in range(50):
            s.f.doStep(currentCommunicationPoint=i * 0.01, communicationStepSize=0.01)
        vals = s.f.getFloat64([s_, k], 4)                                 # a scalar and an array together
        x = np.array([4.0, 5.0, 6.0]) * np.exp(-np.array([0.5, 1.0, 3.0]) * 0.5)
        assert vals[0] == pytest.approx(x.sum(), rel=1e-5)
        assert vals[1:] == [0.5, 1.0, 3.0]
    finally:
        s.close()


def test_set_array_parameters_changes_the_solution_as_the_closed_form(fmus):
    s = Slave(fmus[3])
    try:
        k_new = [0.5, 1.5, 3.0]
        a_new = [2.0, -1.0, 0.5, 3.0]                                      # A = [2 -1; 0.5 3], row-major
        s.f.setFloat64(s.vr("k", "A"), k_new + a_new)
        s.simulate(1.0)
        x = np.array(s.f.getFloat64(s.vr("x"), 3))
        expect = X0 * np.exp(-np.array(k_new) * 1.0)
        np.testing.assert_allclose(x, expect, rtol=1e-5)
        y = s.f.getFloat64(s.vr("y"), 2)
        assert y[0] == pytest.approx(2.0 * expect[0] - 1.0 * expect[1], rel=1e-5)
        assert y[1] == pytest.approx(0.5 * expect[0] + 3.0 * expect[1], rel=1e-5)
        # d der(x) / dx = diag(-k): the directional derivative along e_2 of the array x
        sens = s.f.getDirectionalDerivative(s.vr("der(x)"), s.vr("x"), [0.0, 1.0, 0.0], nSensitivity=3)
        np.testing.assert_allclose(sens, [0.0, -1.5, 0.0], atol=1e-6)
    finally:
        s.close()


def test_harness_records_arrays_element_wise_and_3_equals_2(fmus):
    for interface, tol in (("cs", 1e-9), ("me", 1e-6)):
        r2 = run("ArrayDecay", {"k[2]": 3.0}, stop_time=1.0, fmu=fmus[2], interface=interface)
        r3 = run("ArrayDecay", {"k[2]": 3.0}, stop_time=1.0, fmu=fmus[3], interface=interface)
        assert r2.status == r3.status == "ok", (r2.error, r3.error)
        assert sorted(r3.values) == sorted(r2.values) == ["s", "y[1]", "y[2]"]
        assert len(r3.time) == len(r2.time)
        for n, a in r2.values.items():
            np.testing.assert_allclose(r3.values[n], a, rtol=0, atol=tol * max(1.0, np.max(np.abs(a))))
        x1, x2, x3 = 1.0 * math.exp(-1.0), 2.0 * math.exp(-3.0), 3.0 * math.exp(-4.0)
        assert r3.final["y[1]"] == pytest.approx(x1 + 2 * x2, rel=1e-4)   # the set k[2] = 3 acts
        assert r3.final["s"] == pytest.approx(x1 + x2 + x3, rel=1e-4)
