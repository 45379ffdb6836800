"""A Model Exchange importer that follows the FMI 2.0 event flags literally (a test utility).

Integrator: scipy's BDF (variable order 1-5, like CVODE's BDF) stepped by hand.  The importer
- locates state events from the sign changes of the event indicators between accepted steps
  (bisection on the dense output of the step, to 4 ulp of t), like CVODE's root finding;
- stops at time events (``nextEventTime``) as CVODE does with a stop time;
- calls ``fmi2CompletedIntegratorStep`` after every accepted step (step events);
- iterates ``fmi2NewDiscreteStates`` while ``newDiscreteStatesNeeded``;
- re-initialises its integrator **only** when ``valuesOfContinuousStatesChanged`` is true
  (``restart="flag"``, the literal reading of FMI 2.0).  Otherwise it continues with the BDF
  history it has, from the end of the step in which the event was found, as CVODE does when it
  is not re-initialised: the part of that step after the event was integrated with the
  right-hand side before the event.  ``restart="always"`` re-initialises at every event (what
  careful importers do), for comparison;
- fails, as CVODE does, on an indicator that is exactly zero at the restart point after an
  event ("root functions identically 0") and on a root found again at the same instant
  ("root found at and very near t").
"""

from __future__ import annotations

import ctypes
import shutil
import tempfile
from dataclasses import dataclass, field

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Model
from scipy.integrate import BDF


class DriverError(RuntimeError):
    """The literal importer could not go on (the CVODE failure it models, or an FMU error)."""


@dataclass
class Result:
    time: np.ndarray
    values: dict            # name -> array over time
    events: list = field(default_factory=list)      # (time, kind, valuesOfContinuousStatesChanged)
    restarts: int = 0
    indicators: np.ndarray | None = None            # event indicators at the output points


def _get(fn, n):
    """Call a low-level fmpy getter that fills a double array of n."""
    a = np.zeros(max(n, 1))
    fn(a.ctypes.data_as(ctypes.POINTER(ctypes.c_double)), n)
    return a[:n].copy()


def _set_states(fmu, x):
    a = np.ascontiguousarray(x, dtype=float)
    fmu.setContinuousStates(a.ctypes.data_as(ctypes.POINTER(ctypes.c_double)), len(a))


def _values(fmu, vrs, types):
    out = []
    for vr, ty in zip(vrs, types):
        if ty == "Real":
            out.append(fmu.getReal([vr])[0])
        elif ty == "Boolean":
            out.append(float(fmu.getBoolean([vr])[0]))
        else:
            out.append(float(fmu.getInteger([vr])[0]))
    return out


def simulate_literal(fmu_path, stop_time=None, output_interval=None, start_values=None, rtol=1e-6,
                     outputs=None, restart="flag", max_events=20000) -> Result:
    md = read_model_description(str(fmu_path))
    exp = md.defaultExperiment
    stop_time = float(stop_time if stop_time is not None else (exp.stopTime if exp and exp.stopTime else 1.0))
    dt = float(output_interval or stop_time / 500)
    variables = {v.name: v for v in md.modelVariables}
    names = outputs or [v.name for v in md.modelVariables if v.causality == "output"]
    vrs = [variables[n].valueReference for n in names]
    types = [variables[n].type for n in names]
    nx = md.numberOfContinuousStates
    nz = md.numberOfEventIndicators
    nominals = np.ones(nx)
    tmp = tempfile.mkdtemp(prefix="me_driver_")
    unzipdir = extract(str(fmu_path), unzipdir=tmp)
    fmu = FMU2Model(guid=md.guid, unzipDirectory=unzipdir,
                    modelIdentifier=md.modelExchange.modelIdentifier, instanceName="literal")
    try:
        fmu.instantiate()
        fmu.setupExperiment(tolerance=rtol, startTime=0.0)
        for name, value in (start_values or {}).items():
            v = variables[name]
            if v.type == "Real":
                fmu.setReal([v.valueReference], [float(value)])
            elif v.type == "Boolean":
                fmu.setBoolean([v.valueReference], [bool(value)])
            else:
                fmu.setInteger([v.valueReference], [int(value)])
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        return _run(fmu, nx, nz, nominals, stop_time, dt, names, vrs, types, rtol, restart, max_events)
    finally:
        try:
            fmu.terminate()
            fmu.freeInstance()
        except Exception:  # noqa: BLE001 -- the instance may already be in error
            pass
        shutil.rmtree(tmp, ignore_errors=True)


def _event_mode(fmu):
    """Event iteration; (valuesOfContinuousStatesChanged, terminate, next time event or inf)."""
    changed = False
    while True:
        needed, terminate, _, values_changed, next_defined, next_time = fmu.newDiscreteStates()
        changed = changed or bool(values_changed)
        if terminate:
            return changed, True, np.inf
        if not needed:
            break
    return changed, False, (next_time if next_defined else np.inf)


def _run(fmu, nx, nz, nominals, stop_time, dt, names, vrs, types, rtol, restart, max_events):
    t = 0.0
    changed, term, t_next = _event_mode(fmu)
    fmu.enterContinuousTimeMode()
    x = _get(fmu.getContinuousStates, nx)
    if nx:
        nominals = np.maximum(np.abs(_get(fmu.getNominalsOfContinuousStates, nx)), 1e-12)
    grid = list(np.arange(0.0, stop_time + 0.5 * dt, dt))
    times, rows, events, zrows = [], [], [], []
    restarts = 0

    def record(tt):
        times.append(tt)
        rows.append(_values(fmu, vrs, types))
        zrows.append(_get(fmu.getEventIndicators, nz))

    def result():
        return Result(np.array(times), {n: np.array([r[i] for r in rows]) for i, n in enumerate(names)},
                      events, restarts, np.array(zrows).reshape(len(zrows), nz))

    def set_point(tt, xx):
        fmu.setTime(tt)
        if nx:
            _set_states(fmu, xx)

    def indicators(tt, xx):
        set_point(tt, xx)
        return _get(fmu.getEventIndicators, nz)

    def rhs(tt, xx):
        set_point(tt, xx)
        try:
            return _get(fmu.getDerivatives, nx)
        except FMICallException:
            raise DriverError(f"fmi2GetDerivatives failed at t={tt} x={list(xx)}")

    def new_solver(t0, x0, bound):
        # a small first step (scipy's estimate probes a point far from x0, where a stiff model
        # may not be defined: a negative gas volume)
        h0 = min(1e-7 * stop_time, 0.5 * (bound - t0)) if bound > t0 else None
        return BDF(rhs, t0, x0, bound, rtol=rtol, atol=rtol * nominals, first_step=h0, jac=jac)

    def jac(tt, xx):
        # forward differences with positive increments, as CVODE's dense difference quotient
        f0 = rhs(tt, xx)
        J = np.empty((nx, nx))
        for j in range(nx):
            inc = 1.4901161193847656e-08 * max(abs(xx[j]), nominals[j])
            xp = np.array(xx, dtype=float)
            xp[j] += inc
            J[:, j] = (rhs(tt, xp) - f0) / inc
        set_point(tt, xx)
        return J

    record(0.0)
    gi = 1
    if term or nx == 0:
        # no states: only time events
        while not term and gi < len(grid):
            tn = min(t_next, stop_time)
            while gi < len(grid) and grid[gi] < tn - 1e-12:
                fmu.setTime(grid[gi])
                record(grid[gi])
                gi += 1
            if tn >= stop_time:
                break
            fmu.setTime(tn)
            fmu.enterEventMode()
            changed, term, t_next = _event_mode(fmu)
            events.append((tn, "time", changed))
            fmu.enterContinuousTimeMode()
            record(tn)
        return result()

    bound = min(t_next, stop_time)
    solver = new_solver(t, x, bound)
    z_old = indicators(t, x)
    last_root = (None, -np.inf)
    while t < stop_time:
        t_prev = t
        if solver.status == "finished":
            sol, t_new, x_new = None, solver.t, solver.y.copy()
        else:
            msg = solver.step()
            if solver.status == "failed":
                raise DriverError(f"BDF failed at t={solver.t}: {msg}")
            sol, t_new, x_new = solver.dense_output(), solver.t, solver.y.copy()
        t_lo, z_lo = t_prev, z_old
        while True:
            # earliest root of the indicators in (t_lo, t_new]
            z_new = indicators(t_new, x_new)
            hit = np.nonzero((np.sign(z_new) != np.sign(z_lo)) & (z_lo != 0.0))[0] if nz else []
            t_ev = None
            if len(hit) and sol is not None:
                t_ev, k_ev = _locate(indicators, sol, t_lo, t_new, z_lo, hit)
            elif len(hit):
                t_ev, k_ev = t_new, int(hit[0])
            t_out = t_ev if t_ev is not None else t_new
            while gi < len(grid) and grid[gi] <= t_out + 1e-13:
                tg = grid[gi]
                set_point(tg, sol(tg) if sol is not None else x_new)
                record(tg)
                gi += 1
            if t_ev is None:
                set_point(t_new, x_new)
                enter, term = fmu.completedIntegratorStep()
                z_old = z_new
                t = t_new
                kind = "step" if enter else None
                if not enter and t_new >= bound - 1e-13 and bound < stop_time:
                    kind = "time"
                if kind is None or term:
                    break
                x_ev = x_new
            else:
                ttol = 100 * np.finfo(float).eps * max(abs(t_ev), 1.0)
                if last_root[0] == k_ev and t_ev - last_root[1] <= ttol:
                    raise DriverError(f"root found at and very near t = {t_ev} (indicator {k_ev})")
                last_root = (k_ev, t_ev)
                x_ev = sol(t_ev)
                set_point(t_ev, x_ev)
                enter, term = fmu.completedIntegratorStep()
                kind = "state"
                t = t_ev
            if term:
                break
            fmu.enterEventMode()
            changed, term, t_next = _event_mode(fmu)
            if term:  # terminateSimulation from the event iteration: no continuous-time mode after it
                events.append((t, kind, changed))
                record(t)
                break
            fmu.enterContinuousTimeMode()
            events.append((t, kind, changed))
            if len(events) > max_events:
                raise DriverError(f"more than {max_events} events (t={t})")
            record(t)
            if term:
                break
            restarting = changed or restart == "always"
            if restarting:
                x_ev = _get(fmu.getContinuousStates, nx)
            z_after = indicators(t, x_ev)
            if np.any(z_after == 0.0):
                raise DriverError(f"t={t}: root functions identically 0 after the event "
                                  f"(indicators {np.nonzero(z_after == 0.0)[0].tolist()})")
            bound = min(t_next, stop_time)
            if restarting:
                solver = new_solver(t, x_ev, bound)
                restarts += 1
                z_old = z_after
                break
            # no restart: the integrator goes on from the end of its step with its history
            solver.t_bound = bound
            solver.status = "running" if solver.t < bound else "finished"
            if t >= t_new:
                set_point(t_new, x_new)
                z_old = z_after
                break
            t_lo, z_lo = t, z_after
        if term:
            break
        if solver.status == "finished" and solver.t >= stop_time - 1e-13:
            break
        if solver.status == "finished" and solver.t < bound - 1e-13:
            solver = new_solver(solver.t, solver.y, bound)
    while gi < len(grid) and not term:
        set_point(grid[gi], solver.y)
        record(grid[gi])
        gi += 1
    return result()


def _locate(indicators, sol, t_lo, t_hi, z_lo, hit):
    """Earliest root among the indicators ``hit`` in (t_lo, t_hi]: bisection to 4 ulp on each;
    returns the point just past the root (the new sign), as CVODE does."""
    best_t, best_k = t_hi, int(hit[0])
    for k in hit:
        a, b = t_lo, best_t
        za = z_lo[k]
        zb = indicators(b, sol(b))[k]
        if np.sign(zb) == np.sign(za):
            continue
        while b - a > 4 * np.finfo(float).eps * max(1.0, abs(b)):
            m = 0.5 * (a + b)
            zm = indicators(m, sol(m))[k]
            if np.sign(zm) == np.sign(za) and zm != 0.0:
                a = m
            else:
                b = m
        if b < best_t or k == best_k:
            best_t, best_k = b, int(k)
    return best_t, best_k
