"""The contract between generated model.c and the runtime: lg_model.h.

The generator reads the slot kinds (enum lg_slot_kind) and LG_MAX_CLOCKS from the header; the
model table names every field of struct lg_model by a designated initialiser."""

from __future__ import annotations

import re
import shutil
import subprocess
from pathlib import Path

import pytest

from landinggear.fmu import RUNTIME_DIR, BuildError, generate_sources, modelgen

HEADER = RUNTIME_DIR / "lg_model.h"
PROBE = """#include "lg_model.h"
int main(void)
{
    printf("Y %d\\nP %d\\nD %d\\nS %d\\nMAX %d\\n", LG_SLOT_Y, LG_SLOT_P, LG_SLOT_D, LG_SLOT_S, LG_MAX_CLOCKS);
    return 0;
}
"""
# y(0) = 2, der(y) = -a*y with a = 3; a String parameter: one variable of each slot kind
SMALL = """model Small
  parameter Real a = 3;
  parameter String label = "gear";
  Real y(start = 2, fixed = true);
equation
  der(y) = -a*y;
end Small;
"""
TWO_CLOCKS = """model TwoClocks
  discrete Real a(start = 0, fixed = true);
  discrete Real b(start = 0, fixed = true);
equation
  when sample(0, 0.1) then
    a = pre(a) + 1;
  end when;
  when sample(0, 0.25) then
    b = pre(b) + 1;
  end when;
end TwoClocks;
"""
# u = a y and v = w + 1 solved exactly, w^3 + w = u by Newton between them: at y = 1 (a = 2)
# u = 2, w = 1 (the real root of w^3 + w - 2), v = 2 and der(y) = -v = -2
CHAIN = """model Chain
  parameter Real a = 2;
  Real y(start = 1, fixed = true);
  Real u;
  Real w(start = 0.5);
  Real v;
equation
  u = a*y;
  w^3 + w = u;
  v = w + 1;
  der(y) = -v;
end Chain;
"""
needs_cc = pytest.mark.skipif(shutil.which("gcc") is None, reason="gcc is needed")


def struct_fields(header: Path) -> list[str]:
    """Field names of struct lg_model in declaration order."""
    text = re.sub(r"/\*.*?\*/", "", header.read_text(), flags=re.S)
    body = re.search(r"typedef struct lg_model \{(.*?)\} lg_model;", text, re.S).group(1)
    names = []
    for decl in body.split(";"):
        decl = " ".join(decl.split())
        if decl:
            fp = re.search(r"\(\*(\w+)\)", decl)  # a function pointer
            assert fp or "," not in decl, f"one field per declaration: {decl}"
            names.append(fp.group(1) if fp else re.findall(r"\w+", decl)[-1])
    return names


def table_fields(model_c: str) -> list[str]:
    """The designated initialisers of LG_MODEL, in order."""
    table = model_c.split("const lg_model LG_MODEL = {", 1)[1].split("};", 1)[0]
    return re.findall(r"^\s*\.(\w+) = ", table, re.M)


@needs_cc
def test_slot_kinds_and_clock_limit_are_read_from_the_header(tmp_path):
    """What gcc compiles from lg_model.h is what the generator writes."""
    (tmp_path / "probe.c").write_text(PROBE)
    exe = tmp_path / "probe"
    subprocess.run(["gcc", "-std=c99", "-I", str(RUNTIME_DIR), "-o", str(exe), str(tmp_path / "probe.c")], check=True)
    got = dict(line.split() for line in subprocess.run([str(exe)], capture_output=True, text=True,
                                                       check=True).stdout.splitlines())
    assert {k: int(got[k]) for k in "YPDS"} == modelgen.SLOT == {"Y": 0, "P": 1, "D": 2, "S": 3}
    assert int(got["MAX"]) == modelgen.MAX_CLOCKS == 64


@needs_cc
def test_model_table_names_every_field_once_in_order(tmp_path):
    """Every field of struct lg_model is initialised by name, in declaration order, and model.c
    compiles without warnings against the header."""
    src = tmp_path / "Small.mo"
    src.write_text(SMALL)
    _, _, info = generate_sources("Small", tmp_path / "c", file=src)
    model_c = (tmp_path / "c" / "model.c").read_text()
    fields = struct_fields(HEADER)
    assert len(fields) == 78 and len(set(fields)) == 78
    assert table_fields(model_c) == fields
    r = subprocess.run(["gcc", "-std=c99", "-Wall", "-Wextra", "-Werror", "-Wno-unused-parameter", "-c",
                        "-I", str(tmp_path / "c"), "-o", str(tmp_path / "model.o"), str(tmp_path / "c" / "model.c")],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    # the variable kinds of the generator are the slot kinds the runtime reads
    kinds = re.search(r"lg_var_kind\[\d+\] = \{([^}]*)\}", model_c).group(1)
    assert [int(k) for k in kinds.split(",")] == [modelgen.SLOT[v.kind] for v in info.variables]
    assert {v.name: v.kind for v in info.variables} == {"a": "P", "label": "S", "y": "Y", "der(y)": "D"}


def test_every_field_is_read_by_the_runtime():
    """No field of struct lg_model is generated for nothing: each is read (``M->field``) by a
    runtime file (lg_disc_mode, rumoca's per-row pre() modes, was filled in and never read)."""
    src = "\n".join(p.read_text() for p in sorted(RUNTIME_DIR.glob("*.c")))
    unread = [f for f in struct_fields(HEADER) if not re.search(r"->" + f + r"\b", src)]
    assert unread == []


def test_derivative_slot_is_read_through_the_runtime(fmu_of):
    """der(y) (slot kind D) is computed by the runtime on fmi2GetReal: der(y) = -a y at every
    output point, y = 2 exp(-3 t); the String parameter (kind S) reads back its value."""
    fmpy = pytest.importorskip("fmpy")
    from fmpy.fmi2 import FMU2Slave

    fmu = fmu_of("Small", source=SMALL)
    r = fmpy.simulate_fmu(str(fmu), fmi_type="ModelExchange", stop_time=0.5, output_interval=0.05,
                          relative_tolerance=1e-8, output=["y", "der(y)"])
    assert r["der(y)"] == pytest.approx(-3.0 * r["y"], rel=1e-12)
    assert r["y"][-1] == pytest.approx(2.0 * 2.718281828459045 ** -1.5, rel=1e-6)
    md = fmpy.read_model_description(str(fmu))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    unzipped = fmpy.extract(str(fmu))
    s = FMU2Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier=md.coSimulation.modelIdentifier)
    s.instantiate()
    try:
        s.setupExperiment()
        s.enterInitializationMode()
        s.exitInitializationMode()
        assert s.getString([vr["label"]]) == [b"gear"]
        assert s.getReal([vr["der(y)"]]) == pytest.approx([-6.0])
    finally:
        s.terminate()
        s.freeInstance()
        shutil.rmtree(unzipped, ignore_errors=True)


def explicit_run_cases(model_c: str) -> list[tuple[int, int | None]]:
    """(block, explicit program or None: returns the block) of every case of lg_explicit_run."""
    body = model_c.split("static int lg_explicit_run(", 1)[1].split("\n}\n", 1)[0]
    return [(int(b), int(e) if e else None) for b, e in
            re.findall(r"case (\d+): (?:if \(lg_ex(\d+)\(t, Y, P\)\) return \1;|return \1;)", body)]


def test_explicit_run_solves_the_explicit_blocks_and_stops_at_newton(tmp_path, fmu_of):
    """lg_explicit_run has one case per block, in order: the block's exact solution
    (lg_block_explicit) falling through to the next, or a return at a Newton block; the runtime
    solves the Newton block and resumes after it: u, w, v and der(y) at y = 1 as worked by hand."""
    fmpy = pytest.importorskip("fmpy")
    src = tmp_path / "Chain.mo"
    src.write_text(CHAIN)
    generate_sources("Chain", tmp_path / "c", file=src)
    model_c = (tmp_path / "c" / "model.c").read_text()
    explicit = [int(v) for v in re.search(r"lg_block_explicit\[\d+\] = \{([^}]*)\}", model_c).group(1).split(",")]
    cases = explicit_run_cases(model_c)
    assert [b for b, _ in cases] == list(range(len(explicit)))
    assert [e if e is not None else -1 for _, e in cases] == explicit
    assert -1 in explicit and sum(e >= 0 for e in explicit) >= 2  # Newton between exact solutions
    assert f"return {len(explicit)};" in model_c.split("static int lg_explicit_run(", 1)[1].split("\n}\n", 1)[0]
    fmu = fmu_of("Chain", source=CHAIN)
    r = fmpy.simulate_fmu(str(fmu), fmi_type="CoSimulation", stop_time=0.0, output_interval=0.1,
                          output=["u", "w", "v", "der(y)"])
    assert [r[k][0] for k in ("u", "w", "v", "der(y)")] == pytest.approx([2.0, 1.0, 2.0, -2.0], rel=1e-9)


def test_block_by_block_evaluation_gives_the_same_values(fmu_of, monkeypatch):
    """LG_EXPLICIT_RUN=0 (the benchmarks' "before"): one explicit_prog call per block, the same
    values to the bit as lg_explicit_run over the whole run; y follows der(y) = -(w + 1) with
    w^3 + w = 2 y from y = 1 (y decreases, w stays below 1)."""
    fmpy = pytest.importorskip("fmpy")
    fmu = fmu_of("Chain", source=CHAIN)
    runs = {}
    for flag in ("1", "0"):
        monkeypatch.setenv("LG_EXPLICIT_RUN", flag)
        runs[flag] = fmpy.simulate_fmu(str(fmu), fmi_type="CoSimulation", stop_time=0.5, output_interval=0.05,
                                       output=["y", "w", "v"])
    for k in ("y", "w", "v"):
        assert list(runs["0"][k]) == list(runs["1"][k])
    y, w = runs["1"]["y"], runs["1"]["w"]
    assert list(w ** 3 + w) == pytest.approx(list(2.0 * y), rel=1e-9)
    assert y[-1] < 1.0 and w[-1] < 1.0


def test_more_clocks_than_the_runtime_keeps_are_rejected(tmp_path, monkeypatch):
    """A model with more periodic clocks than LG_MAX_CLOCKS fails at build time, naming the limit
    (the runtime would never activate the others); shown with the limit lowered to 1."""
    src = tmp_path / "TwoClocks.mo"
    src.write_text(TWO_CLOCKS)
    monkeypatch.setattr(modelgen, "MAX_CLOCKS", 1)
    with pytest.raises(BuildError, match=r"2 clocks \(the runtime keeps at most LG_MAX_CLOCKS = 1\)"):
        generate_sources("TwoClocks", tmp_path / "c", file=src)
