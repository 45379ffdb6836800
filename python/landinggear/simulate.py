"""Run a model with rumoca's own simulator (no FMU needed) and write the result as CSV."""

from __future__ import annotations

import csv
import sys
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from . import library


class SimulationFailed(RuntimeError):
    """The simulation did not run to its stop time; the message says why."""


@dataclass
class Trajectory:
    """A simulation result: time and every variable, as numpy arrays."""

    model: str
    time: np.ndarray
    values: dict[str, np.ndarray] = field(default_factory=dict)
    termination: str | None = None

    def __getitem__(self, name: str) -> np.ndarray:
        try:
            return self.values[name]
        except KeyError:
            import difflib

            close = difflib.get_close_matches(name, list(self.values), n=5, cutoff=0.4)
            hint = f" Closest: {', '.join(close)}." if close else ""
            raise KeyError(f"{self.model} has no variable '{name}'.{hint}") from None

    def __contains__(self, name: str) -> bool:
        return name in self.values

    @property
    def names(self) -> list[str]:
        return list(self.values)

    def final(self, name: str) -> float:
        return float(self[name][-1])

    def at(self, name: str, t: float) -> float:
        return float(np.interp(t, self.time, self[name]))

    def write_csv(self, path: Path | str) -> None:
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_suffix(path.suffix + ".tmp")
        names = self.names
        with tmp.open("w", newline="") as fh:
            w = csv.writer(fh)
            w.writerow(["time", *names])
            cols = [self.time, *[np.broadcast_to(self.values[n], self.time.shape) for n in names]]
            for row in zip(*cols):
                w.writerow([repr(float(x)) for x in row])
        tmp.replace(path)


def simulate(model: str, stop_time: float | None = None, params: dict[str, float] | None = None,
             dt: float | None = None, file: str | Path | None = None, solver: str | None = None,
             rtol: float | None = None, atol: float | None = None) -> Trajectory:
    """Simulate ``model`` with rumoca from 0 to ``stop_time`` (default: its experiment annotation).

    ``params`` overrides parameters by name. Unknown parameter names fail with the closest
    matches; solver failures raise :class:`SimulationFailed` with rumoca's message.
    """
    import rumoca

    m = library.load(model, file=file)
    exp = library.experiment(model) if file is None else {}
    if stop_time is None:
        stop_time = exp.get("StopTime", 1.0)
    if dt is None:
        dt = exp.get("Interval", stop_time / 500.0)
    params = dict(params or {})
    known = set(m.parameters.names)
    for name in params:
        if name not in known:
            import difflib

            close = difflib.get_close_matches(name, sorted(known), n=5, cutoff=0.4)
            hint = f" Closest: {', '.join(close)}." if close else ""
            raise library.LibraryError(f"{model} has no parameter '{name}'.{hint}")
    if params:
        # Recompile with the new values rather than overriding them at simulation time: rumoca folds
        # parameters into scheduled time events (`time >= tOn`) at compile time, so an override
        # would leave those events at the defaults. Recompiling needs the declared Python type;
        # enumeration values cannot be recompiled, so they stay simulation-time overrides.
        typed, overrides = {}, {}
        for n, value in params.items():
            if file is None:
                kind = library.declared_type(model, n)
            else:  # a user's file: an integral value is passed as an Integer (rumoca takes it for a Real too)
                kind = "Integer" if float(value).is_integer() else None
            if getattr(kind, "short_base", "") == "enumeration":
                overrides[n] = value
            elif kind == "Boolean":
                typed[n] = bool(value)
            elif kind == "Integer":
                typed[n] = int(round(value))
            else:
                typed[n] = float(value)
        try:
            if typed:
                m = m.with_params(recompile=True, **typed)
            params = overrides
        except rumoca.RumocaError:
            # a value the compiler rejects (e.g. a zero sample period): override at simulation time
            # instead, where the model's own assert gives its message
            structural = [n for n in typed if m.parameters[n].kind == "structural"]
            if structural:
                try:
                    m = m.with_params(recompile=True, **{n: typed[n] for n in structural})
                except rumoca.RumocaError as exc:
                    raise SimulationFailed(f"{model}: {library.format_rumoca_error(exc)}") from exc
            params = {**overrides, **{n: float(v) for n, v in typed.items() if n not in structural}}
    cfg = rumoca.SimConfig(solver=solver, rtol=rtol if rtol is not None else exp.get("Tolerance"), atol=atol)
    try:
        res = m.simulate((0.0, float(stop_time)), dt=dt, config=cfg, params=params or None)
    except rumoca.RumocaError as exc:
        raise SimulationFailed(f"{model}: {library.format_rumoca_error(exc)}") from exc
    time = np.asarray(res.time, dtype=float)
    values = {n: np.asarray(res[n], dtype=float) for n in res.names}
    return Trajectory(model, time, values, res.termination)


def _parse_sets(items: list[str]) -> dict[str, float]:
    out = {}
    for item in items or []:
        if "=" not in item:
            raise SystemExit(f"--set expects name=value, got '{item}'")
        k, v = item.split("=", 1)
        try:
            out[k.strip()] = float(v)
        except ValueError:
            if v.strip().lower() in ("true", "false"):
                out[k.strip()] = 1.0 if v.strip().lower() == "true" else 0.0
            else:
                raise SystemExit(f"--set {k}: '{v}' is not a number")
    return out


def register(sub) -> None:
    p = sub.add_parser(
        "simulate",
        help="simulate a model with rumoca's own simulator and write CSV",
        description="Simulate a library model with rumoca's simulator (no FMU needed) and write "
                    "every variable to CSV.\n\nExample:\n  landinggear simulate "
                    "LandingGear.Examples.DropTest --stop-time 1 --set sinkSpeed=3.05 --out drop.csv",
        formatter_class=__import__("argparse").RawDescriptionHelpFormatter,
    )
    p.add_argument("model", help="full model name, e.g. LandingGear.Examples.DropTest")
    p.add_argument("--stop-time", type=float, default=None, help="stop time [s] (default: experiment annotation)")
    p.add_argument("--set", action="append", default=[], metavar="NAME=VALUE", help="override a parameter")
    p.add_argument("--dt", type=float, default=None, help="output interval [s]")
    p.add_argument("--file", default=None, help="a .mo file of your own that defines MODEL")
    p.add_argument("--out", default=None, help="CSV file (default: MODEL.csv)")
    p.set_defaults(func=_main)


def _main(args) -> int:
    try:
        traj = simulate(args.model, args.stop_time, _parse_sets(args.set), dt=args.dt, file=args.file)
    except (library.LibraryError, SimulationFailed) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    out = args.out or f"{args.model}.csv"
    traj.write_csv(out)
    print(f"{args.model}: {len(traj.time)} points to t={traj.time[-1]:g} s, {len(traj.names)} variables -> {out}")
    return 0
