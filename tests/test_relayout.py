"""tools/relayout.py: moves, renames and reference rewriting on a small library, idempotence, and the
repository's own tree already in the new layout."""

from __future__ import annotations

import importlib.util
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def _relayout():
    spec = importlib.util.spec_from_file_location("relayout", ROOT / "tools" / "relayout.py")
    mod = importlib.util.module_from_spec(spec)
    sys.modules["relayout"] = mod  # dataclasses look their module up
    spec.loader.exec_module(mod)
    return mod


FILES = {
    "package.mo": 'within;\npackage LandingGear "lib"\n  annotation (Documentation(info="<html>'
                  '<a href=\\"modelica://LandingGear.Hydraulic.Orifice\\">Orifice</a></html>"));\n'
                  'end LandingGear;\n',
    "package.order": "Icons\nInterfaces\nHydraulic\nExamples\n",
    "Icons.mo": "within LandingGear;\npackage Icons \"icons\"\n" + "".join(
        f"  partial package {n} \"icon\"\n  end {n};\n"
        for n in ("Package", "SourcesPackage", "SensorsPackage", "InterfacesPackage", "BaseClassesPackage"))
        + "end Icons;\n",
    "Interfaces/package.mo": 'within LandingGear;\npackage Interfaces "connectors"\nend Interfaces;\n',
    "Interfaces/package.order": "Hydraulic\n",
    "Interfaces/Hydraulic.mo": '''within LandingGear.Interfaces;
package Hydraulic "hydraulic connector"
  connector Port "port"
    Real p;
    flow Real q;
  end Port;
  connector PortA "filled"
    extends Port;
  end PortA;
  partial model PartialTwoPort "two ports"
    PortA port_a;
    PortA port_b;
    Real dp;
  equation
    dp = port_a.p - port_b.p;
    port_a.q + port_b.q = 0;
  end PartialTwoPort;
end Hydraulic;
''',
    "Hydraulic/package.mo": 'within LandingGear;\npackage Hydraulic "hydraulics"\nend Hydraulic;\n',
    "Hydraulic/package.order": "Orifice\nLine\nNewValve\n",
    "Hydraulic/Orifice.mo": '''within LandingGear.Hydraulic;
model Orifice "orifice"
  extends LandingGear.Interfaces.Hydraulic.PartialTwoPort;
  parameter Real wn = 1 "conductance";
equation
  port_a.q = wn*dp;
  annotation (Documentation(info="<html><p>q = wn*dp</p></html>"));
end Orifice;
''',
    "Hydraulic/Line.mo": '''within LandingGear.Hydraulic;
model Line "two orifices in series"
  Orifice o1(wn=2);
  Orifice o2(wn=o1.wn);
  Interfaces.Hydraulic.PortA port_a;
  Interfaces.Hydraulic.PortA port_b;
equation
  connect(port_a, o1.port_a);
  connect(o1.port_b, o2.port_a);
  connect(o2.port_b, port_b);
end Line;
''',
    "Hydraulic/NewValve.mo": '''within LandingGear.Hydraulic;
model NewValve "a class the mapping does not know: it keeps its place"
  Line line;
  Orifice leak(wn=0.5);
  Real k = leak.wn;
end NewValve;
''',
    "Examples/package.mo": 'within LandingGear;\npackage Examples "examples"\nend Examples;\n',
    "Examples/package.order": "Demo\n",
    "Examples/Demo.mo": '''within LandingGear.Examples;
model Demo "source, line, sink"
  LandingGear.Hydraulic.NewValve valve;
  output Real k = valve.line.o1.wn "the FMU name of an output stays";
end Demo;
''',
}

MOVES = {
    "LandingGear.Interfaces.Hydraulic": "LandingGear.Hydraulic.Interfaces",
    "LandingGear.Interfaces.Hydraulic.PortA": "LandingGear.Hydraulic.Interfaces.Port_a",
    "LandingGear.Hydraulic.Orifice": "LandingGear.Hydraulic.Components.Orifice",
    "LandingGear.Hydraulic.Line": "LandingGear.Hydraulic.Components.Line",
    "LandingGear.Hydraulic.Absent": "LandingGear.Hydraulic.Components.Absent",
}


@pytest.fixture()
def tree(tmp_path, monkeypatch):
    lib = tmp_path / "modelica" / "LandingGear"
    for rel, text in FILES.items():
        (lib / rel).parent.mkdir(parents=True, exist_ok=True)
        (lib / rel).write_text(text)
    (tmp_path / "README.md").write_text("See `Hydraulic.Orifice` and LandingGear.Interfaces.Hydraulic.PortA; "
                                        "set `o1.wn`.\n")
    mod = _relayout()
    monkeypatch.setattr(mod, "CLASS_MOVES", MOVES)
    monkeypatch.setattr(mod, "ELEMENT_RENAMES", {("LandingGear.Hydraulic.Orifice", "wn"): "w_n"})
    monkeypatch.setattr(mod, "LITERAL_MERGES", {})
    return tmp_path, mod


def _compile(root: Path, model: str):
    import rumoca

    return rumoca.Session([str(root / "modelica")]).load(
        str(root / "modelica" / "LandingGear" / "package.mo"), model=model)


def test_relayout_moves_renames_and_rewrites(tree):
    root, mod = tree
    lib = root / "modelica" / "LandingGear"
    changed, notes = mod.run(root, dry=False)
    assert (lib / "Hydraulic" / "Components" / "Orifice.mo").is_file()
    assert (lib / "Hydraulic" / "Interfaces.mo").is_file()
    assert not (lib / "Interfaces").exists(), "the emptied package is removed"
    assert (lib / "Hydraulic" / "NewValve.mo").is_file(), "an unknown class keeps its place"
    assert (lib / "package.order").read_text().split() == ["Icons", "Hydraulic", "Examples"]
    assert (lib / "Hydraulic" / "package.order").read_text().split() == ["Components", "Interfaces", "NewValve"]
    assert (lib / "Hydraulic" / "Components" / "package.order").read_text().split() == ["Orifice", "Line"]
    orifice = (lib / "Hydraulic" / "Components" / "Orifice.mo").read_text()
    assert orifice.startswith("within LandingGear.Hydraulic.Components;")
    assert "extends LandingGear.Hydraulic.Interfaces.PartialTwoPort;" in orifice
    assert "parameter Real w_n = 1" in orifice and "port_a.q = w_n*dp;" in orifice and "q = w_n*dp" in orifice
    interfaces = (lib / "Hydraulic" / "Interfaces.mo").read_text()
    assert interfaces.startswith("within LandingGear.Hydraulic;\npackage Interfaces")
    assert "connector Port_a" in interfaces and "end Port_a;" in interfaces and "Port_a port_b;" in interfaces
    line = (lib / "Hydraulic" / "Components" / "Line.mo").read_text()
    assert "Orifice o1(w_n=2);" in line and "Orifice o2(w_n=o1.w_n);" in line
    assert "Interfaces.Port_a port_a;" in line  # relative name, still resolving from the new place
    valve = (lib / "Hydraulic" / "NewValve.mo").read_text()
    assert "Components.Line line;" in valve and "Components.Orifice leak(w_n=0.5);" in valve
    assert "Real k = leak.w_n;" in valve
    demo = (lib / "Examples" / "Demo.mo").read_text()
    assert "output Real k = valve.line.o1.w_n" in demo
    top = (lib / "package.mo").read_text()
    assert 'modelica://LandingGear.Hydraulic.Components.Orifice\\">Orifice</a>' in top
    readme = (root / "README.md").read_text()
    assert readme == ("See `Hydraulic.Components.Orifice` and LandingGear.Hydraulic.Interfaces.Port_a; "
                      "set `o1.w_n`.\n")
    assert any("LandingGear.Hydraulic.Absent" in n for n in notes), "an entry without its class is reported"
    mos = (lib / "Resources" / "Scripts" / "Conversion" /
           f"ConvertLandingGear_from_{mod.OLD_VERSION}_to_{mod.NEW_VERSION}.mos").read_text()
    assert 'convertClass("LandingGear.Hydraulic.Orifice",' in mos
    assert 'convertElement({"LandingGear.Hydraulic.Orifice"}, "wn", "w_n");' in mos


def test_relayout_result_compiles_with_the_same_equations(tree):
    pytest.importorskip("rumoca")
    root, mod = tree
    before = _compile(root, "LandingGear.Examples.Demo")
    mod.run(root, dry=False)
    after = _compile(root, "LandingGear.Examples.Demo")
    assert type(before).__name__ == type(after).__name__ == "Model"
    def names(m):
        return {k: sorted(str(v).replace("w_n", "wn") for v in getattr(m, k))
                for k in ("states", "algebraics", "parameters", "outputs")}

    assert names(before) == names(after)
    assert "valve.line.o1.w_n" in str(after.parameters) and "k" in str(after.outputs)


def test_relayout_is_idempotent(tree):
    root, mod = tree
    mod.run(root, dry=False)
    snapshot = {p: p.read_text() for p in root.rglob("*") if p.is_file()}
    changed, notes = mod.run(root, dry=False)
    assert changed == []
    assert {p: p.read_text() for p in root.rglob("*") if p.is_file()} == snapshot


def test_repository_is_in_the_new_layout():
    """The script finds nothing left to do on this tree (after a merge: run it, see README)."""
    out = subprocess.run([sys.executable, str(ROOT / "tools" / "relayout.py"), "--dry-run"],
                         capture_output=True, text=True, cwd=ROOT, timeout=300)
    assert out.returncode == 0, out.stderr
    assert "relayout: 0 changes (dry run)" in out.stdout, out.stdout[-3000:]
