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
from landinggear.build import build_fmu  # noqa: E402
from landinggear.fmu import render_ir  # noqa: E402
from landinggear.fmu.cgen import Ctx  # noqa: E402
from landinggear.fmu.modelgen import state_jacobian_pattern  # noqa: E402


@pytest.mark.parametrize("model", ["LandingGear.Examples.DropTest", "LandingGear.Examples.GearWalkBraking"])
def test_pattern_covers_fd_jacobian(model, tmp_path):
    ir = render_ir(library.load(model))
    nx = ir["solve"]["solve_layout"]["state_scalar_count"]
    pat = state_jacobian_pattern(ir["solve"], nx, Ctx(model, "test"))
    assert pat is not None and len(pat) == nx
    nnz = sum(len(r) for r in pat)
    fmu = build_fmu(model, out_dir=tmp_path, compiler="rumoca", opt="-O1")
    md = read_model_description(str(fmu))
    unzip = extract(str(fmu))
    m = FMU2Model(guid=md.guid, unzipDirectory=unzip, modelIdentifier=md.modelExchange.modelIdentifier,
                  instanceName="jac")
    m.instantiate()
    m.setupExperiment(startTime=0.0)
    m.enterInitializationMode()
    m.exitInitializationMode()
    m.enterContinuousTimeMode()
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
