"""`landinggear plot`: time histories of a run and the scatter of a sweep, from CSV/parquet."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from landinggear.cli import main
from landinggear.harness.model import HarnessError
from landinggear.plot import plot


def test_plot_time_history_from_a_real_run(tmp_path):
    from landinggear.build import ensure_fmu

    fmu = ensure_fmu("LandingGear.Tests.Harness.DampedDrop")
    csv = tmp_path / "run.csv"
    assert main(["run", "LandingGear.Tests.Harness.DampedDrop", "--out", str(csv), "--fmu", str(fmu)]) == 0
    png = tmp_path / "run.png"
    assert main(["plot", str(csv), "--vars", "x", "v", "--out", str(png)]) == 0
    assert png.stat().st_size > 5000


def test_plot_sweep_scatter(tmp_path):
    rng = np.random.default_rng(0)
    df = pd.DataFrame({"run_id": range(20), "k": rng.uniform(1, 2, 20), "runway": ["dry", "wet"] * 10,
                       "x": rng.normal(size=20), "status": ["ok"] * 19 + ["failed"], "error": [None] * 19 + ["boom"]})
    path = tmp_path / "sweep.parquet"
    df.to_parquet(path)
    out = plot(path, ["x"], tmp_path / "s.png")
    assert out.stat().st_size > 5000


def test_plot_unknown_variable_lists_closest(tmp_path):
    path = tmp_path / "r.csv"
    pd.DataFrame({"time": [0, 1], "stroke": [0, 1]}).to_csv(path, index=False)
    with pytest.raises(HarnessError, match="has no column 'strok'. Closest: stroke"):
        plot(path, ["strok"])
    with pytest.raises(HarnessError, match="no such file"):
        plot(tmp_path / "missing.csv")
