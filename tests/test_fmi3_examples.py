"""Every example as an FMI 3.0 FMU against its FMI 2.0 FMU (`make fmi3`; not in `make test`: it
builds and runs every example twice in both interfaces).

Co-Simulation: the same solver and communication points, so the 3.0 outputs equal the 2.0 ones
within 1e-9 (relative to each signal's largest magnitude; bit for bit in practice); Model
Exchange (fmpy's CVODE on both): within 1e-6.  Both end at the same time (a terminate() too) and
fmpy.validation finds nothing in the 3.0 FMU.
"""

from __future__ import annotations

import os

import numpy as np
import pytest

fmpy = pytest.importorskip("fmpy")
from fmpy.validation import validate_fmu  # noqa: E402

from landinggear import library  # noqa: E402
from landinggear.build import ensure_fmu  # noqa: E402
from landinggear.run import run  # noqa: E402

pytestmark = pytest.mark.skipif(os.environ.get("LG_FMI3_EXAMPLES") != "1",
                                reason="every example twice: `make fmi3` (LG_FMI3_EXAMPLES=1)")

EXAMPLES = library.example_models()
TOL = {"cs": 1e-9, "me": 1e-6}


@pytest.mark.parametrize("model", EXAMPLES)
def test_example_fmi3_equals_fmi2(model):
    f2, f3 = ensure_fmu(model, fmi=2), ensure_fmu(model, fmi=3)
    assert validate_fmu(str(f3)) == []
    for interface in ("cs", "me"):
        r2 = run(model, fmu=f2, interface=interface)
        r3 = run(model, fmu=f3, interface=interface)
        assert r3.status == r2.status, (interface, r2.error, r3.error)
        if r2.status == "failed":
            continue
        assert r3.end_time == pytest.approx(r2.end_time, abs=TOL[interface] * max(1.0, abs(r2.end_time)))
        assert len(r3.time) == len(r2.time)
        worst = 0.0
        for n, a in r2.values.items():
            a = np.asarray(a)
            if a.dtype.kind not in "fiub":
                assert list(a) == list(r3.values[n]), n
                continue
            a, b = a.astype(float), np.asarray(r3.values[n]).astype(float)
            scale = max(1.0, float(np.nanmax(np.abs(a))))
            worst = max(worst, float(np.nanmax(np.abs(a - b))) / scale)
        print(f"{model} {interface}: {len(r2.time)} points, largest relative difference {worst:.3g}")
        assert worst <= TOL[interface], (interface, worst)
