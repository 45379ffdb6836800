"""`landinggear plot`: figures from results (time histories of a run, scatter of a sweep)."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from .harness import io
from .harness.model import HarnessError, unknown_name_message


def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def default_signals(df, x: str = "time", n: int = 6) -> list[str]:
    """What to plot when nothing is named: the first ``n`` numeric columns that change over the run
    (then constant numeric ones if none change). Text columns (Strings, enumeration literals) only
    when asked for."""
    cols = [c for c in df.columns if c != x and _numeric(df[c])]
    varying = [c for c in cols if df[c].nunique(dropna=True) > 1]
    return (varying or cols)[:n]


def plot_timeseries(df, variables, out, title: str | None = None, x: str = "time") -> Path:
    """One panel per variable against ``x`` (default time); text columns (Strings, enumeration
    literals) as steps between their values."""
    plt = _plt()
    cols = [c for c in df.columns if c != x]
    variables = list(variables) if variables else default_signals(df, x)
    for v in variables:
        if v not in df.columns:
            raise HarnessError(unknown_name_message(title or "the result", v, cols, "column"))
    if not variables:
        raise HarnessError(f"{title or 'the result'}: no numeric column to plot; name columns with --vars "
                           f"(it has: {', '.join(cols[:20])})")
    n = len(variables)
    fig, axes = plt.subplots(n, 1, figsize=(7, 1.9 * n + 0.8), sharex=True, squeeze=False)
    for ax, v in zip(axes[:, 0], variables):
        if _numeric(df[v]):
            ax.plot(df[x], df[v].astype(float), lw=1.4)
        else:
            ax.step(df[x], df[v].astype(str), where="post", lw=1.4)
        ax.set_ylabel(v)
        ax.grid(alpha=0.3)
    axes[-1, 0].set_xlabel("time [s]" if x == "time" else x)
    if title:
        fig.suptitle(title, fontsize=10)
    return save_figure(fig, out)


def save_figure(fig, out) -> Path:
    """Lay out, write (creating the folder) and close a matplotlib figure."""
    import matplotlib.pyplot as plt

    fig.tight_layout()
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out


META = {"run_id", "status", "error", "wall_seconds", "run_seconds", "cpu_seconds", "end_time", "worker", "peak_rss_mb", "key"}


def plot_sweep(df, parameters, outputs, out, title: str | None = None) -> Path:
    """Scatter of each output against each varying parameter; failed runs marked on the axis."""
    plt = _plt()
    import numpy as np

    ok = df[df["status"] != "failed"]
    params = [p for p in (parameters or []) if p in df.columns] or \
        [c for c in df.columns if c not in META and c not in (outputs or [])][:3]
    outs = [o for o in (outputs or []) if o in df.columns and _numeric(ok[o])][:4] or \
        [c for c in df.columns if c not in META and c not in params and _numeric(ok[c])][:4]
    if not params or not outs:
        raise HarnessError("nothing to plot: the table has no parameter or numeric output columns "
                           "(give --vars OUTPUT ... and --x PARAMETER)")
    fig, axes = plt.subplots(len(outs), len(params), figsize=(3.4 * len(params) + 0.6, 2.6 * len(outs) + 0.8),
                             squeeze=False)
    failed = df[df["status"] == "failed"]
    for i, o in enumerate(outs):
        for j, p in enumerate(params):
            ax = axes[i, j]
            xs = ok[p]
            cat = not _numeric(xs)
            if cat:
                levels = sorted(map(str, df[p].dropna().unique()))
                xs = ok[p].map(lambda v: levels.index(str(v)))
                ax.set_xticks(range(len(levels)), levels)
            ax.scatter(xs, ok[o].astype(float), s=14, alpha=0.75)
            if len(failed) and not cat and _numeric(failed[p]):
                lo = np.nanmin(ok[o].astype(float)) if len(ok) else 0.0
                ax.scatter(failed[p], [lo] * len(failed), marker="x", color="red", s=30, label="failed")
            if i == len(outs) - 1:
                ax.set_xlabel(p)
            if j == 0:
                ax.set_ylabel(o)
            ax.grid(alpha=0.3)
    n_ok, n_fail = len(ok), len(failed)
    fig.suptitle(f"{title or 'sweep'}: {n_ok} runs ok, {n_fail} failed", fontsize=10)
    return save_figure(fig, out)


def _numeric(s) -> bool:
    import pandas as pd

    try:
        pd.to_numeric(s.dropna())
    except (ValueError, TypeError):
        return False
    return s.dropna().map(lambda v: not isinstance(v, (str, bool))).all()


def plot(result, variables=None, out=None, x: str | None = None) -> Path:
    """A figure of a result file: time histories if it has a time column, else a sweep scatter."""
    path = Path(result)
    if not path.exists():
        raise HarnessError(f"{path}: no such file (write one with `landinggear run MODEL --out {path.name}` "
                           f"or `landinggear sweep SPEC --out {path.name}`)")
    try:
        df = io.read_table(path)
    except Exception as exc:
        raise HarnessError(f"{path}: cannot read it as CSV or parquet: {exc}") from exc
    out = Path(out) if out else path.with_suffix(".png")
    if "time" in df.columns and "status" not in df.columns:
        return plot_timeseries(df, variables, out, title=path.stem, x=x or "time")
    params = [x] if x else None
    if variables:
        for v in variables:
            if v not in df.columns:
                raise HarnessError(unknown_name_message(str(path), v, list(df.columns), "column"))
    return plot_sweep(df, params, variables, out, title=path.stem)


EPILOG = """Examples:
  landinggear run LandingGear.Examples.DropTest --out drop.csv && landinggear plot drop.csv --vars strokeMax loadFactorMax
  landinggear plot results.parquet --vars stopDistance --x aircraftMass --out mass.png"""


def register(sub) -> None:
    p = sub.add_parser("plot", help="figures from run or sweep results (CSV/parquet)",
                       description="Plot a result table: time histories when it has a time column (a run), "
                                   "else each output against each parameter (a sweep).",
                       epilog=EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("result", help="a .csv or .parquet written by `landinggear run` or `landinggear sweep`")
    p.add_argument("--vars", nargs="+", default=None, help="variables (columns) to plot; default: the first few")
    p.add_argument("--x", default=None, help="x axis: a column (default time, or the sweep's parameters)")
    p.add_argument("--out", default=None, help="PNG file (default: RESULT with .png)")
    p.set_defaults(func=_main)


def _main(args) -> int:
    try:
        out = plot(args.result, args.vars, args.out, args.x)
    except HarnessError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    print(f"-> {out}")
    return 0
