"""Embedded Co-Simulation solver (python/landinggear/target/runtime/lg_solver.c).

Compiles the C test drivers in tests/solver/ with gcc and runs each case with every
method: the Rosenbrock-W method ROS34PW2 (the default of lg_solver) and RODAS4 from the plain
C99 build, and SUNDIALS CVODE (the FMUs' Co-Simulation solver) from the build with
-DLG_USE_CVODE linked with libsundials_cvode.a (landinggear.fmu.sundials); the numbers each case
checks (closed forms and reference solutions) are in tests/solver/test_solver.c.
"""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
RUNTIME = ROOT / "python" / "landinggear" / "target" / "runtime"
SOLVER_DIR = ROOT / "tests" / "solver"

CASES = [
    "decay",
    "oscillator",
    "robertson",
    "hydraulic",
    "vdp1000",
    "falling_ball",
    "multi_indicator",
    "comm_steps",
    "bouncing_ball",
    "errors",
    "rhs_recover",
    "nx0",
    "zero_at_start",
    "reentrant",
    "relief_valve",
    "atol_vector",
    "tiny_span",
    "dense_root",
    "tol_proportional",
    "sparsity",
    "zero_at_end",
    "drop_test",
    "w_order",
    "prothero_robinson",
    "event_jacobian",
]
METHODS = ["ros34pw2", "rodas4", "cvode"]  # Rosenbrock-W (Jacobian reuse), RODAS4, CVODE (BDF)

pytestmark = pytest.mark.skipif(shutil.which("gcc") is None, reason="gcc not on PATH")


def _cvode():
    """CVODE's compile and link flags (skips when SUNDIALS cannot be found or fetched)."""
    from landinggear.fmu import sundials

    try:
        sun = sundials.locate()
    except sundials.SundialsError as exc:
        pytest.skip(str(exc))
    return tuple(sun.cflags()), tuple(sun.libs())


def _build(tmp: Path, main: str, extra: tuple[str, ...] = (), cvode: bool = False) -> Path:
    exe = tmp / (Path(main).stem + ("_cvode" if cvode else ""))
    cflags, libs = _cvode() if cvode else ((), ())
    cmd = [
        "gcc", "-std=c99", "-O2", "-Wall", "-Wextra", "-pedantic", "-Werror", *extra, *cflags,
        f"-I{RUNTIME}", str(SOLVER_DIR / main), str(RUNTIME / "lg_solver.c"), *libs, "-lm", "-o", str(exe),
    ]
    res = subprocess.run(cmd, capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    return exe


@pytest.fixture(scope="session")
def test_exe(tmp_path_factory):
    return _build(tmp_path_factory.mktemp("lg_solver"), "test_solver.c")


@pytest.fixture(scope="session")
def test_exe_cvode(tmp_path_factory):
    return _build(tmp_path_factory.mktemp("lg_solver_cvode"), "test_solver.c", cvode=True)


def test_case_list_matches(test_exe):
    out = subprocess.run([str(test_exe), "list"], capture_output=True, text=True, check=True).stdout
    assert out.split() == CASES


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("case", CASES)
def test_solver_case(request, case, method):
    exe = request.getfixturevalue("test_exe_cvode" if method == "cvode" else "test_exe")
    res = subprocess.run([str(exe), case, method], capture_output=True, text=True, timeout=60)
    line = res.stdout.strip()
    print(line)
    assert res.returncode == 0 and f"{case} PASS" in line, line + res.stderr


def test_portable_build_and_no_global_state(tmp_path):
    """The runtime is compiled on other platforms: the header must be valid C++ too, and the
    source must build with strict flags (no VLAs, no GNU extensions)."""
    if shutil.which("g++") is not None:
        src = tmp_path / "h.cpp"
        src.write_text('#include "lg_solver.h"\nint main() { return lg_solver_new(0, 0, 0, 0, 0, 1e-6, 1e-6) ? 0 : 1; }\n')
        res = subprocess.run(["g++", "-fsyntax-only", f"-I{RUNTIME}", str(src)], capture_output=True, text=True)
        assert res.returncode == 0, res.stderr
        # the source itself also compiles as C++ (casts on malloc, no C-only constructs)
        res = subprocess.run(["g++", "-x", "c++", "-fsyntax-only", "-Wall", "-Wextra", "-Werror",
                              str(RUNTIME / "lg_solver.c")], capture_output=True, text=True)
        assert res.returncode == 0, res.stderr
    res = subprocess.run(
        ["gcc", "-std=c99", "-Wall", "-Wextra", "-pedantic", "-Werror", "-Wvla", "-Wshadow",
         "-c", str(RUNTIME / "lg_solver.c"), "-o", str(tmp_path / "s.o")],
        capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    nm = shutil.which("nm")
    if nm:
        syms = subprocess.run([nm, str(tmp_path / "s.o")], capture_output=True, text=True).stdout
        # reentrancy: no writable global or static data (B/D/b/d sections)
        data = [ln for ln in syms.splitlines() if len(ln.split()) == 3 and ln.split()[1] in "BDbdCc"]
        assert not data, data


def test_bench_runs(tmp_path):
    exe = _build(tmp_path, "bench_solver.c")
    res = subprocess.run([str(exe), "1"], capture_output=True, text=True, timeout=120)
    assert res.returncode == 0, res.stdout + res.stderr
    assert "robertson" in res.stdout and "hydraulic" in res.stdout


@pytest.mark.parametrize("method", ["ros34pw2", "cvode"])
def test_cases_under_sanitizers(tmp_path, method):
    """All cases again with AddressSanitizer/UBSan: no out-of-bounds access, leak or UB (CVODE:
    our part of the build; the archive itself is not instrumented)."""
    try:
        exe = _build(tmp_path, "test_solver.c", ("-fsanitize=address,undefined", "-fno-omit-frame-pointer",
                                                 "-O1", "-g"), cvode=method == "cvode")
    except AssertionError as exc:  # toolchain without sanitizer runtimes
        pytest.skip(f"sanitizers unavailable: {str(exc)[:200]}")
    res = subprocess.run([str(exe), "all", method], capture_output=True, text=True, timeout=120,
                         env={"ASAN_OPTIONS": "detect_leaks=1", "UBSAN_OPTIONS": "halt_on_error=1",
                              "PATH": "/usr/bin:/bin"})
    assert res.returncode == 0, res.stdout[-2000:] + res.stderr[-3000:]
    assert res.stdout.count(" PASS ") == len(CASES)


@pytest.mark.parametrize("cvode", [False, True], ids=["rosenbrock", "cvode"])
def test_threads(tmp_path, cvode):
    """Instances running concurrently in POSIX threads give bit-identical results."""
    exe = _build(tmp_path, "test_threads.c", ("-pthread", "-Wno-unused-function", "-D_POSIX_C_SOURCE=200809L"),
                 cvode=cvode)
    res = subprocess.run([str(exe)], capture_output=True, text=True, timeout=60)
    assert res.returncode == 0 and "threads PASS" in res.stdout, res.stdout + res.stderr
