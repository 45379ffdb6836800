"""The FMUs import into non-Python tools: tests/c/fmu_loader.c dlopens the shared library and
runs it through the FMI 2.0 C API (Co-Simulation and Model Exchange), compiled here with gcc."""

from __future__ import annotations

import math
import shutil
import subprocess
import zipfile
from pathlib import Path

import pytest

fmpy = pytest.importorskip("fmpy")
from fmpy import read_model_description, simulate_fmu  # noqa: E402

from landinggear.fmu import fmi_header_dir  # noqa: E402

HERE = Path(__file__).resolve().parent

pytestmark = pytest.mark.skipif(shutil.which("gcc") is None, reason="gcc is not installed")


@pytest.fixture(scope="session")
def loader(tmp_path_factory):
    out = tmp_path_factory.mktemp("loader")
    exe = out / "fmu_loader"
    r = subprocess.run(["gcc", "-O1", "-std=c99", "-Wall", "-D_POSIX_C_SOURCE=200809L",
                        "-I", str(fmi_header_dir()), "-o", str(exe), str(HERE / "c" / "fmu_loader.c"),
                        "-ldl", "-lm"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return exe


def _run(loader, fmu: Path, tmp: Path, stop: float, names: list[str]):
    md = read_model_description(str(fmu))
    d = tmp / fmu.stem
    with zipfile.ZipFile(fmu) as z:
        z.extractall(d)
    ident = md.coSimulation.modelIdentifier
    so = d / "binaries" / "linux64" / f"{ident}.so"
    vrs = {v.name: v.valueReference for v in md.modelVariables}
    args = [str(loader), str(so), ident, md.guid, (d / "resources").as_uri(), str(stop),
            str(len(md.derivatives)), str(md.numberOfEventIndicators)] + [str(vrs[n]) for n in names]
    r = subprocess.run(args, capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    out = {"CS": {}, "ME": {}}
    by_vr = {v: n for n, v in vrs.items()}
    for line in r.stdout.splitlines():
        parts = line.split()
        if parts[0] in ("CS", "ME"):
            out[parts[0]][by_vr[int(parts[1])]] = float(parts[2])
        elif parts[0].endswith("-terminated"):
            out[parts[0]] = float(parts[1])
    return out, r.stdout


def test_c_loader_bouncing_ball(loader, fmu_of, tmp_path):
    fmu = fmu_of("LandingGear.Tests.Hybrid.BouncingBall")
    out, text = _run(loader, fmu, tmp_path, 1.0, ["h", "v", "bounces"])
    assert "version 2.0" in text
    ref = simulate_fmu(str(fmu), fmi_type="CoSimulation", stop_time=1.0, output_interval=0.01,
                       output=["h", "v", "bounces"])
    assert out["CS"]["bounces"] == 1 == ref["bounces"][-1]
    assert abs(out["CS"]["h"] - ref["h"][-1]) < 1e-6
    assert abs(out["CS"]["v"] - ref["v"][-1]) < 1e-6
    # explicit Euler with 1e-4 s steps: the same bounce, within the Euler error
    assert out["ME"]["bounces"] == 1
    assert abs(out["ME"]["v"] - ref["v"][-1]) < 2e-2


def test_c_loader_terminate(loader, fmu_of, tmp_path):
    fmu = fmu_of("LandingGear.Tests.Hybrid.TerminateOnGround")
    out, _ = _run(loader, fmu, tmp_path, 5.0, ["h"])
    t_hit = (10 + math.sqrt(100 + 2 * 9.81 * 0.5)) / 9.81
    assert abs(out["CS-terminated"] - t_hit) < 1e-4
    assert abs(out["ME-terminated"] - t_hit) < 2e-3
