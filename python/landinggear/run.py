"""`landinggear run`: one run of a model's FMU with fmpy (Co-Simulation by default)."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from .harness import fmus, io
from .harness.backends import STATUS_FAILED, RunResult, run_fmu, run_rumoca
from .harness.model import HarnessError, ModelInfo, check_binaries, check_experiment, from_fmu, from_rumoca

BACKENDS = ("auto", "fmu", "rumoca")


def pick_backend(backend: str) -> str:
    if backend == "auto":
        return "fmu"
    if backend not in BACKENDS:
        raise HarnessError(f"unknown backend '{backend}'; use one of {', '.join(BACKENDS)}")
    return backend


def model_info(model: str | None, backend: str = "auto", fmu: str | Path | None = None,
               file: str | Path | None = None, runnable: bool = True) -> tuple[ModelInfo, Path | None]:
    """What ``model`` exposes, and its FMU (None for the rumoca backend).

    With ``fmu`` (a file of any exporter) the model name is the FMU's own (``model`` may be None);
    ``runnable`` also checks that the FMU has binaries for this machine."""
    backend = pick_backend(backend) if fmu is None else "fmu"
    if backend == "fmu":
        if not fmu and not model:
            raise HarnessError("give a MODEL name or --fmu FILE")
        path = Path(fmu) if fmu else fmus.ensure(model, file=file)
        if not path.exists():
            raise HarnessError(f"FMU {path} does not exist" + ("" if fmu else
                               f"; build it with `landinggear build {model}`"))
        if runnable:
            check_binaries(path)
        info = from_fmu(path, None if fmu else model)
        if fmu and model and model != info.model:
            print(f"note: {path.name} holds the model {info.model}; results are reported as {info.model}, "
                  f"not {model}", file=sys.stderr)
        return info, path
    if not model:
        raise HarnessError("give a MODEL name (or --fmu FILE)")
    return from_rumoca(model, file=file), None


def run(model: str | None, parameters: dict | None = None, stop_time: float | None = None, interface: str = "cs",
        backend: str = "auto", fmu: str | Path | None = None, output_interval: float | None = None,
        record: list[str] | None = None, file: str | Path | None = None,
        timeout: float | None = None, start_time: float | None = None) -> RunResult:
    """Run ``model`` once and return its :class:`RunResult` (never raises for a failing run: its
    status is "failed" and ``error`` says why). Unknown names raise :class:`HarnessError`.

    ``parameters`` take numbers, booleans, or enumeration literal names (``{"runway": "wet"}``).
    """
    if interface not in ("cs", "me", "auto"):
        raise HarnessError(f"--interface must be cs, me or auto, got '{interface}'")
    check_experiment(start_time, stop_time, output_interval, timeout, label=lambda k: "--" + k.replace("_", "-"))
    info, path = model_info(model, backend, fmu, file)
    if interface == "auto":
        interface = "cs" if path is None or _has_interface(path, "cs") else "me"
    model = info.model
    values = info.resolve(parameters)
    if path is not None:
        _check_default_start(path, start_time, stop_time)
        from .harness import structural

        path, fmu_values = structural.apply(info, path, values)
        res = run_fmu(path, model, fmu_values, stop_time=stop_time, interface=interface, start_time=start_time,
                      output_interval=output_interval, outputs=info.outputs, record=record, timeout=timeout)
    else:
        if start_time not in (None, 0, 0.0):
            raise HarnessError("--start-time needs the fmu backend (rumoca's simulator starts at 0)")
        res = run_rumoca(model, values, stop_time=stop_time, output_interval=output_interval,
                         outputs=info.outputs, file=file)
    # converted values (numbers, booleans), but enumeration literals stay names as the user gave them
    res.parameters = {k: (str(parameters[k]).split(".")[-1] if isinstance(parameters[k], str)
                          and info.variables[k].literals else values[k]) for k in values}
    return res


def _has_interface(path, interface: str) -> bool:
    from fmpy import read_model_description

    md = read_model_description(str(path), validate=False)
    return (md.coSimulation if interface == "cs" else md.modelExchange) is not None


def _check_default_start(path, start_time, stop_time) -> None:
    """A stop time before the FMU's default start time (or the reverse) is refused up front."""
    from fmpy import read_model_description

    exp = read_model_description(str(path), validate=False).defaultExperiment
    start = start_time if start_time is not None else (float(exp.startTime) if exp is not None and exp.startTime
                                                       else 0.0)
    stop = stop_time if stop_time is not None else (float(exp.stopTime) if exp is not None and exp.stopTime
                                                    else start + 1.0)
    if start >= stop:
        raise HarnessError(f"the start time ({start:g} s{'' if start_time is not None else ', the FMU default'}) "
                           f"must be before the stop time ({stop:g} s"
                           f"{'' if stop_time is not None else ', the FMU default'}); set --start-time/--stop-time")


def parse_sets(items: list[str] | None) -> dict[str, str]:
    out: dict[str, str] = {}
    for item in items or []:
        if "=" not in item:
            raise HarnessError(f"--set expects NAME=VALUE, got '{item}' (example: --set runway=wet)")
        k, v = item.split("=", 1)
        out[k.strip()] = v.strip()
    return out


def plot_signals(model: str, info: ModelInfo, variables: list[str] | None = None) -> list[str] | None:
    """What `run --plot` draws: ``variables`` if given, else the signals the model's documentation
    names ("Signals:" paragraph), else None (the plot picks the outputs that vary)."""
    from .harness.model import documented_signals

    if variables:
        for v in variables:
            if v not in info.variables:
                from .harness.model import unknown_name_message

                raise HarnessError(unknown_name_message(model, v, info.variables, "variable"))
        return list(variables)
    return [s for s in documented_signals(model) if s in info.variables] or None


def write_outputs(res: RunResult, out: str | None = None, json_file: str | None = None,
                  plot: str | None = None, variables: list[str] | None = None) -> list[str]:
    written = []
    if out and res.time is not None:
        io.atomic_write_table(out, res.frame())
        written.append(out)
    if json_file:
        io.atomic_write_json(json_file, res.to_json())
        written.append(json_file)
    if plot and res.time is not None:
        from .plot import plot_timeseries

        plot_timeseries(res.frame(), variables, plot, title=res.model)
        written.append(plot)
    return written


EPILOG = """Examples:
  landinggear run LandingGear.Examples.DropTest --set sinkSpeed=3.5 --json drop.json
  landinggear run LandingGear.Examples.AntiSkidLanding --set runway=wet --out wet.parquet --plot wet.png
  landinggear run LandingGear.Tests.Harness.DampedDrop --interface me --stop-time 0.5
  landinggear run LandingGear.Examples.DropTest --list      # parameters and outputs"""


def register(sub) -> None:
    p = sub.add_parser("run", help="run a model's FMU once with fmpy (builds it if needed)",
                       description="Run a library model's FMU once with fmpy (Co-Simulation by default; "
                                   "the FMU is built first if missing or stale) and print every output's "
                                   "final value.", epilog=EPILOG,
                       formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("model", nargs="?", default=None,
                   help="full model name, e.g. LandingGear.Examples.DropTest (optional with --fmu: the FMU's "
                        "own model name is used)")
    p.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                   help="set a parameter (repeatable); enumerations take literal names, Booleans true/false")
    p.add_argument("--stop-time", type=float, default=None, help="stop time [s] (default: the experiment annotation)")
    p.add_argument("--start-time", type=float, default=None, help="start time [s] (default: the FMU's, else 0)")
    p.add_argument("--timeout", type=float, default=None, help="stop the run as failed after this many seconds")
    p.add_argument("--interface", choices=("cs", "me", "auto"), default="auto",
                   help="cs: the FMU's own integrator; me: Model Exchange with fmpy's CVODE; auto (default): "
                        "cs if the FMU has it, else me")
    p.add_argument("--backend", choices=BACKENDS, default="auto",
                   help="fmu, rumoca (its own simulator, no FMU) or auto (the same as fmu)")
    p.add_argument("--fmu", default=None, help="use this FMU file instead of building one")
    p.add_argument("--file", default=None, help="a .mo file of your own that defines MODEL")
    p.add_argument("--output-interval", type=float, default=None, help="output interval [s]")
    p.add_argument("--out", default=None, help="write the time history to FILE.csv or FILE.parquet")
    p.add_argument("--json", default=None, dest="json_file", help="write {model, parameters, final, status, wall_seconds}")
    p.add_argument("--plot", default=None, help="plot over time to FILE.png: the signals the model's documentation "
                                                "names (e.g. speeds, slip, pressure, temperature), else the outputs that vary")
    p.add_argument("--vars", nargs="+", default=None, help="with --plot: these variables instead (recorded too)")
    p.add_argument("--list", action="store_true", help="list the model's parameters and outputs, then exit")
    p.add_argument("--log", action="store_true", help="print the FMU's log messages")
    from .build import add_fmi_option
    add_fmi_option(p, "run")
    p.set_defaults(func=_main)


def _list(info: ModelInfo) -> None:
    print(f"{info.model} ({info.source})")
    print("parameters:")
    for n, v in info.parameters.items():
        extra = f"  [{', '.join(v.literals)}]" if v.literals else ""
        if v.variability == "structural":
            extra += "  (structural: built into the FMU; another value builds a variant)"
        print(f"  {n:30s} {v.type:8s} = {v.start}{extra}")
    print("outputs:", ", ".join(info.outputs) or "(none)")
    if info.inputs:
        print("inputs:", ", ".join(info.inputs))


def _main(args) -> int:
    try:
        if getattr(args, "fmi", None):
            from .build import BuildError, use_fmi
            try:
                use_fmi(args.fmi)
            except BuildError as exc:
                raise HarnessError(str(exc)) from exc
        if args.list:
            info, _ = model_info(args.model, args.backend, args.fmu, args.file, runnable=False)
            _list(info)
            return 0
        print(f"{args.model or args.fmu}: running ({args.backend if args.fmu is None else 'fmu'}, {args.interface}) ...",
              file=sys.stderr, flush=True)
        signals = None
        if args.plot or args.vars:
            info, _ = model_info(args.model, args.backend, args.fmu, args.file, runnable=False)
            signals = plot_signals(info.model, info, args.vars)
        res = run(args.model, parse_sets(args.set), args.stop_time, args.interface, args.backend, args.fmu,
                  args.output_interval, record=signals, file=args.file, timeout=args.timeout,
                  start_time=args.start_time)
    except HarnessError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    if args.log:
        for m in res.log:
            print(f"  log: {m}", file=sys.stderr)
    written = write_outputs(res, args.out, args.json_file, args.plot, signals)
    if res.status == STATUS_FAILED:
        print(f"error: {res.error}", file=sys.stderr)
        return 1
    width = max([len(n) for n in res.final] + [6])
    print(f"{res.model}: {res.status} at t={res.end_time:g} s in {res.wall_seconds:.3f} s ({res.backend})")
    for n, v in res.final.items():
        print(f"  {n:{width}s} = {v:.6g}" if isinstance(v, float) else f"  {n:{width}s} = {v}")
    for w in written:
        print(f"  -> {w}")
    return 0
