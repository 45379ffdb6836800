"""The linear-stability entries of `landinggear validate` (``[[stability]]`` in a case file): a
stability chart from the FMU's linearisation, and, for the shimmy model, its stability boundary
(critical speeds, critical damper) against the Routh-Hurwitz closed form (``landinggear.shimmy``).

::

    [[stability]]
    id = "shimmy-chart"
    title = "..."
    model = "LandingGear.Examples.NoseGearShimmy"
    vary = "forwardSpeed=2:60:30"
    series = "damperCoefficient=0,60,100"
    states = { "nose.wheel.phi" = 0.0 }      # operating point (optional)
    closed_form = "shimmy"                   # compare the boundary with landinggear.shimmy (optional)
    critical_damper_at = 26.4                # also find the FMU's critical damper at this speed
    tolerance = 0.01
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path


@dataclass
class StabilityEntry:
    id: str
    title: str
    model: str
    vary: str
    series: str | None = None
    parameters: dict = field(default_factory=dict)
    states: dict = field(default_factory=dict)
    closed_form: str = ""
    critical_damper_at: float | None = None
    tolerance: float = 0.01
    source: str = ""


def load(data: dict, fname: str) -> list[StabilityEntry]:
    out = []
    for i, e in enumerate(data.get("stability", [])):
        for key in ("id", "model", "vary"):
            if key not in e:
                raise ValueError(f"{fname}: stability #{i + 1} has no '{key}' field")
        out.append(StabilityEntry(
            id=e["id"], title=e.get("title", e["id"]), model=e["model"], vary=e["vary"], series=e.get("series"),
            parameters=dict(e.get("parameters", {})), states={k: float(v) for k, v in e.get("states", {}).items()},
            closed_form=e.get("closed_form", ""), critical_damper_at=e.get("critical_damper_at"),
            tolerance=float(e.get("tolerance", 0.01)), source=fname))
    return out


def _crossings(points) -> list[float]:
    """Parameter values where the least-damped eigenvalue's real part changes sign (linear interpolation)."""
    out = []
    for a, b in zip(points, points[1:]):
        if a["re"] is None or b["re"] is None:
            continue
        if (a["re"] < 0) != (b["re"] < 0):
            t = a["re"] / (a["re"] - b["re"])
            out.append(a["value"] + t * (b["value"] - a["value"]))
    return out


def _fmu_critical_damper(entry: StabilityEntry, speed: float, hi: float = 1e3) -> float:
    """Bisection of the least-damped real part over the damper coefficient, from the FMU's linearisation."""
    from .linearize import least_damped, open_model, prepare

    info, lin = open_model(entry.model)

    def re(c):
        p = {**entry.parameters, "forwardSpeed": speed, "damperCoefficient": c}
        lin_p, values = prepare(info, lin, p)
        return least_damped(lin_p.linearize(values, check=False, states=entry.states).eigenvalues).real

    lo = 0.0
    if re(lo) < 0:
        return 0.0
    for _ in range(40):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if re(mid) > 0 else (lo, mid)
    return 0.5 * (lo + hi)


def _shimmy_rows(entry: StabilityEntry, res: dict) -> list[dict]:
    from . import shimmy

    g = shimmy.GearParameters.from_example(entry.parameters)
    rows = []
    for curve in res["curves"]:
        damper = float(next(iter(curve["series"].values()))) if curve["series"] else float(
            entry.parameters.get("damperCoefficient", 0.0))
        lo, hi = curve["points"][0]["value"], curve["points"][-1]["value"]
        closed = [v for v in shimmy.critical_speeds(g, damper) if lo <= v <= hi]
        fmu = _crossings(curve["points"])
        for k in range(max(len(closed), len(fmu))):
            c = closed[k] if k < len(closed) else None
            f = fmu[k] if k < len(fmu) else None
            rows.append({"what": f"critical speed, damper {damper:g} N m s/rad", "unit": "m/s",
                         "closed": c, "fmu": f, "tolerance": entry.tolerance})
    if entry.critical_damper_at is not None:
        v = float(entry.critical_damper_at)
        rows.append({"what": f"critical damper coefficient at {v:g} m/s", "unit": "N m s/rad",
                     "closed": shimmy.critical_damper(g, v), "fmu": _fmu_critical_damper(entry, v),
                     "tolerance": entry.tolerance})
    return rows


def _ok(row) -> bool:
    if row["closed"] is None or row["fmu"] is None:
        return False
    return abs(row["fmu"] - row["closed"]) <= row["tolerance"] * abs(row["closed"])


def run(entries: list[StabilityEntry], out_dir: Path) -> tuple[list[str], list[str]]:
    """Markdown lines of the section and the ids that failed."""
    from .linearize import plot_stability, stability_map

    lines, failed = [], []
    for e in entries:
        lines += [f"### {e.title}", ""]
        try:
            res = stability_map(e.model, e.vary, e.series, e.parameters, states=e.states)
        except Exception as exc:  # reported in the section, never loses the report
            lines += [f"⚠️ error: {type(exc).__name__}: {str(exc).splitlines()[0][:300]}", ""]
            failed.append(e.id)
            continue
        fig = plot_stability(res, str(out_dir / f"{e.id}.png"), title=e.title)
        if e.closed_form == "shimmy":
            rows = _shimmy_rows(e, res)
            lines += ["| boundary | closed form (Routh-Hurwitz) | FMU linearisation | difference | status |",
                      "|---|---|---|---|---|"]
            for r in rows:
                ok = _ok(r)
                diff = ("–" if r["closed"] is None or r["fmu"] is None
                        else f"{100 * (r['fmu'] - r['closed']) / abs(r['closed']):+.2f} %")
                fmt = (lambda x: "–" if x is None else f"{x:.4g} {r['unit']}")
                lines.append(f"| {r['what']} | {fmt(r['closed'])} | {fmt(r['fmu'])} | {diff} | "
                             f"{'✅ within' if ok else '❌ outside'} ±{100 * r['tolerance']:.0f} % |")
                if not ok:
                    failed.append(f"{e.id}: {r['what']}")
            lines.append("")
        lines += [f"![{e.title}]({Path(fig).name})", ""]
    return lines, failed
