"""The structural d(der x)/dx pattern the generator hands to the CS solver (grouped difference
quotients) must contain every nonzero of the true Jacobian: checked against a finite-difference
Jacobian taken through the FMU's Model Exchange interface at the initial point."""

from __future__ import annotations

import ctypes

import numpy as np
import pytest

fmpy = pytest.importorskip("fmpy")
from fmpy import extract, read_model_description  # noqa: E402
from fmpy.fmi2 import FMU2Model  # noqa: E402

from landinggear import library  # noqa: E402
from landinggear.fmu import render_ir  # noqa: E402
from landinggear.fmu.cgen import Ctx  # noqa: E402
from landinggear.fmu.modelgen import state_jacobian_pattern  # noqa: E402


def _continuous_time_instance(fmu, md, name):
    """A Model Exchange instance of fmu, initialised and in Continuous-Time Mode at t = 0."""
    m = FMU2Model(guid=md.guid, unzipDirectory=extract(str(fmu)), modelIdentifier=md.modelExchange.modelIdentifier,
                  instanceName=name)
    m.instantiate()
    m.setupExperiment(startTime=0.0)
    m.enterInitializationMode()
    m.exitInitializationMode()
    m.enterContinuousTimeMode()
    return m


@pytest.mark.parametrize("model", ["LandingGear.Examples.DropTest", "LandingGear.Examples.GearWalkBraking"])
def test_pattern_covers_fd_jacobian(model, fmu_of):
    ir = render_ir(library.load(model))
    nx = ir["solve"]["solve_layout"]["state_scalar_count"]
    pat = state_jacobian_pattern(ir["solve"], nx, Ctx(model, "test"))
    assert pat is not None and len(pat) == nx
    nnz = sum(len(r) for r in pat)
    fmu = fmu_of(model)
    md = read_model_description(str(fmu))
    m = _continuous_time_instance(fmu, md, "jac")
    assert md.numberOfContinuousStates == nx
    buf = np.zeros(nx)
    dbuf = np.zeros(nx)

    def getx():
        m.getContinuousStates(buf.ctypes.data_as(ctypes.POINTER(ctypes.c_double)), nx)
        return buf.copy()

    def setx(x):
        x = np.ascontiguousarray(x, dtype=float)
        m.setContinuousStates(x.ctypes.data_as(ctypes.POINTER(ctypes.c_double)), nx)

    def deriv():
        m.getDerivatives(dbuf.ctypes.data_as(ctypes.POINTER(ctypes.c_double)), nx)
        return dbuf.copy()

    x0 = getx()
    f0 = deriv()
    J = np.zeros((nx, nx))
    for j in range(nx):
        x = x0.copy()
        h = 1e-6 * max(abs(x[j]), 1e-3)
        x[j] += h
        setx(x)
        J[:, j] = (deriv() - f0) / h
    setx(x0)
    m.terminate()
    m.freeInstance()
    scale = np.maximum(np.abs(f0), 1.0)[:, None]
    offdiag = 0
    for i in range(nx):
        for j in range(nx):
            significant = abs(J[i, j]) * 1e-6 > 1e-9 * scale[i, 0]
            offdiag += significant and i != j
            if significant and j not in pat[i] and i != j:
                pytest.fail(f"{model}: d(der x[{i}])/dx[{j}] = {J[i, j]:.3g} is not in the pattern")
    assert offdiag > 0, "no coupling seen: the check would not catch a missing entry"
    assert nnz < nx * nx, "the pattern is not sparser than dense (test would not exercise grouping)"


@pytest.mark.parametrize("model", ["LandingGear.Examples.DropTest", "LandingGear.Examples.CoSim.BrakedWheel"])
def test_model_structure_dependencies(model, fmu_of):
    """modelDescription.xml lists, for every derivative and output, the states and inputs it
    depends on: perturbing any state or input NOT listed must leave it exactly unchanged
    (through the Model Exchange interface, at the initial point), and the lists must be sparse."""
    fmu = fmu_of(model)
    md = read_model_description(str(fmu))
    unknowns = list(md.outputs) + list(md.derivatives)
    assert unknowns and all(u.dependencies is not None for u in unknowns)
    states = [d.variable.derivative for d in md.derivatives]
    inputs = [v for v in md.modelVariables if v.causality == "input"]
    m = _continuous_time_instance(fmu, md, "deps")
    nx = len(states)
    buf = np.zeros(nx)
    m.getContinuousStates(buf.ctypes.data_as(ctypes.POINTER(ctypes.c_double)), nx)
    x0 = buf.copy()

    def values():
        x = np.ascontiguousarray(x_cur, dtype=float)
        m.setContinuousStates(x.ctypes.data_as(ctypes.POINTER(ctypes.c_double)), nx)
        d = np.zeros(nx)
        m.getDerivatives(d.ctypes.data_as(ctypes.POINTER(ctypes.c_double)), nx)
        outs = m.getReal([u.variable.valueReference for u in md.outputs]) if md.outputs else []
        return list(outs) + list(d)

    x_cur = x0.copy()
    base = values()
    knowns = [("x", j, s) for j, s in enumerate(states)] + [("u", 0, v) for v in inputs]
    listed_total, checked = 0, 0
    for kind, j, var in knowns:
        x_cur = x0.copy()
        if kind == "x":
            x_cur[j] += 1e-3 * max(abs(x0[j]), 1.0)
        else:
            u0 = m.getReal([var.valueReference])[0]
            m.setReal([var.valueReference], [u0 + 1e-3 * max(abs(u0), 1.0)])
        now = values()
        if kind == "u":
            m.setReal([var.valueReference], [u0])
        for k, u in enumerate(unknowns):
            deps = {d.valueReference for d in u.dependencies}
            if var.valueReference in deps:
                listed_total += 1
                continue
            checked += 1
            assert now[k] == base[k], f"{model}: {u.variable.name} changes with {var.name}, which is not listed"
    m.terminate()
    m.freeInstance()
    assert checked > 0 and listed_total < len(knowns) * len(unknowns)
