"""Build the hand-written FMI 2.0 FMUs of foreign_fmu.c (gcc) into FMU archives, for the harness
tests: ``build_fmu(kind, out_dir)`` with kind "strings", "fixedstep" or "terminator". Also an FMU
without binaries and one with binaries for another platform only (``no_binaries``, ``other_platform``)."""

from __future__ import annotations

import subprocess
import zipfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
SOURCE = HERE / "foreign_fmu.c"

_STRINGS = """
  <ModelExchange modelIdentifier="StringsAndEnums"/>
  <CoSimulation modelIdentifier="StringsAndEnums" canHandleVariableCommunicationStepSize="true"/>
  <TypeDefinitions>
    <SimpleType name="GearState">
      <Enumeration><Item name="up" value="1"/><Item name="down" value="2"/><Item name="locked" value="3"/></Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.1"/>
  <ModelVariables>
    <ScalarVariable name="y" valueReference="0" causality="output" variability="continuous" initial="exact"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="rate" valueReference="1" causality="parameter" variability="fixed" initial="exact"><Real start="1"/></ScalarVariable>
    <ScalarVariable name="der(y)" valueReference="2" causality="local" variability="continuous"><Real derivative="1"/></ScalarVariable>
    <ScalarVariable name="gear" valueReference="1" causality="parameter" variability="fixed" initial="exact"><Enumeration declaredType="GearState" start="2"/></ScalarVariable>
    <ScalarVariable name="mode" valueReference="2" causality="output" variability="discrete"><Enumeration declaredType="GearState"/></ScalarVariable>
    <ScalarVariable name="greeting" valueReference="0" causality="parameter" variability="fixed" initial="exact"><String start="hello"/></ScalarVariable>
    <ScalarVariable name="message" valueReference="1" causality="output" variability="discrete"><String/></ScalarVariable>
    <ScalarVariable name="phase" valueReference="2" causality="output" variability="discrete"><String/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs><Unknown index="1"/><Unknown index="5"/><Unknown index="7"/><Unknown index="8"/></Outputs>
    <Derivatives><Unknown index="3"/></Derivatives>
    <InitialUnknowns><Unknown index="3"/><Unknown index="5"/><Unknown index="7"/><Unknown index="8"/></InitialUnknowns>
  </ModelStructure>"""

_FIXED = """
  <CoSimulation modelIdentifier="FixedStepEuler" canHandleVariableCommunicationStepSize="false"/>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="x" valueReference="0" causality="output" variability="continuous" initial="exact"><Real start="1"/></ScalarVariable>
    <ScalarVariable name="a" valueReference="1" causality="parameter" variability="fixed" initial="exact"><Real start="2"/></ScalarVariable>
    <ScalarVariable name="u" valueReference="2" causality="input" variability="continuous"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="h" valueReference="3" causality="parameter" variability="fixed" initial="exact"><Real start="0.01"/></ScalarVariable>
    <ScalarVariable name="misbehave" valueReference="0" causality="parameter" variability="fixed" initial="exact"><Integer start="0"/></ScalarVariable>
    <ScalarVariable name="steps" valueReference="1" causality="output" variability="discrete"><Integer/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs><Unknown index="1"/><Unknown index="6"/></Outputs>
    <InitialUnknowns><Unknown index="6"/></InitialUnknowns>
  </ModelStructure>"""

_TERMINATOR = """
  <ModelExchange modelIdentifier="EarlyTerminator"/>
  <CoSimulation modelIdentifier="EarlyTerminator" canHandleVariableCommunicationStepSize="true"/>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="x" valueReference="0" causality="output" variability="continuous" initial="exact"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="tEnd" valueReference="1" causality="parameter" variability="fixed" initial="exact"><Real start="0.3"/></ScalarVariable>
    <ScalarVariable name="der(x)" valueReference="2" causality="local" variability="continuous"><Real derivative="1"/></ScalarVariable>
    <ScalarVariable name="done" valueReference="0" causality="output" variability="discrete"><Boolean/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs><Unknown index="1"/><Unknown index="4"/></Outputs>
    <Derivatives><Unknown index="3"/></Derivatives>
    <InitialUnknowns><Unknown index="3"/><Unknown index="4"/></InitialUnknowns>
  </ModelStructure>"""

KINDS = {  # kind: (variant, model identifier, model name, body)
    "strings": (1, "StringsAndEnums", "Foreign.StringsAndEnums", _STRINGS),
    "fixedstep": (2, "FixedStepEuler", "Foreign.FixedStepEuler", _FIXED),
    "terminator": (3, "EarlyTerminator", "Foreign.EarlyTerminator", _TERMINATOR),
}


def model_description(kind: str) -> str:
    variant, ident, name, body = KINDS[kind]
    return (f'<?xml version="1.0" encoding="UTF-8"?>\n<fmiModelDescription fmiVersion="2.0" modelName="{name}" '
            f'guid="{{foreign-{variant}}}" generationTool="hand-written (tests/foreign)" '
            f'numberOfEventIndicators="0">{body}\n</fmiModelDescription>\n')


def _compile(kind: str, out: Path) -> Path:
    from landinggear.fmu import fmi_header_dir

    variant, ident, _, _ = KINDS[kind]
    so = out / f"{kind}-build" / f"{ident}.so"
    so.parent.mkdir(parents=True, exist_ok=True)
    cmd = ["gcc", "-std=c99", "-O1", "-shared", "-fPIC", f"-I{fmi_header_dir()}", f"-DFOREIGN_VARIANT={variant}",
           "-o", str(so), str(SOURCE), "-lm"]
    subprocess.run(cmd, check=True, capture_output=True, text=True)
    return so


def build_fmu(kind: str, out_dir: Path | str, binaries: str | None = "linux64") -> Path:
    """The FMU of ``kind`` in ``out_dir``; ``binaries`` names the platform folder of the shared
    library (None: an FMU with sources only)."""
    out = Path(out_dir)
    _, ident, _, _ = KINDS[kind]
    suffix = "" if binaries == "linux64" else f"-{binaries or 'nobinaries'}"
    fmu = out / f"{ident}{suffix}.fmu"
    so = _compile(kind, out)
    with zipfile.ZipFile(fmu, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("modelDescription.xml", model_description(kind))
        z.write(SOURCE, "sources/foreign_fmu.c")
        if binaries == "linux64":
            z.write(so, f"binaries/linux64/{ident}.so")
        elif binaries:
            z.writestr(f"binaries/{binaries}/{ident}.dll", b"MZ not a real library")
    return fmu


SOURCE3 = HERE / "foreign_fmu3.c"
_FMI3 = """<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Foreign.Fmi3Ramp" instantiationToken="{foreign-fmi3}"
  generationTool="hand-written (tests/foreign)">
  <CoSimulation modelIdentifier="Fmi3Ramp" canHandleVariableCommunicationStepSize="true"/>
  <TypeDefinitions>
    <EnumerationType name="Level"><Item name="low" value="1"/><Item name="high" value="2"/></EnumerationType>
  </TypeDefinitions>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.1"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous"/>
    <Float64 name="x" valueReference="1" causality="output" variability="continuous" initial="exact" start="0"/>
    <Float64 name="rate" valueReference="2" causality="parameter" variability="fixed" initial="exact" start="1"/>
    <Float64 name="tEnd" valueReference="3" causality="parameter" variability="fixed" initial="exact" start="1e300"/>
    <String name="phase" valueReference="4" causality="output" variability="discrete"/>
    <Enumeration name="level" valueReference="5" declaredType="Level" causality="output" variability="discrete"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="1"/>
    <Output valueReference="4"/>
    <Output valueReference="5"/>
  </ModelStructure>
</fmiModelDescription>
"""


def _fmi3_stubs(header: Path) -> str:
    """fmpy loads every FMI 3.0 function of the standard by name: the ones foreign_fmu3.c does not
    define become stubs that return fmi3Error (a separate file, so their prototypes do not clash)."""
    import re

    names = sorted(set(re.findall(r"typedef\s+\w+\s*\(?\s*(fmi3\w+)TYPE", header.read_text())))
    defined = set(re.findall(r"^\w[\w *]*?\b(fmi3\w+)\s*\(", SOURCE3.read_text(), re.M))
    return "".join(f"int {n}(void) {{ return 3; }}\n" for n in names if n not in defined)


def build_fmu3(out_dir: Path | str) -> Path:
    """The FMI 3.0 Co-Simulation FMU of foreign_fmu3.c (binaries/x86_64-linux)."""
    from landinggear.fmu import fmi_header_dir

    out = Path(out_dir)
    so = out / "fmi3-build" / "Fmi3Ramp.so"
    so.parent.mkdir(parents=True, exist_ok=True)
    stubs = so.parent / "fmi3_stubs.c"
    stubs.write_text(_fmi3_stubs(fmi_header_dir() / "fmi3FunctionTypes.h"))
    subprocess.run(["gcc", "-std=c99", "-O1", "-shared", "-fPIC", f"-I{fmi_header_dir()}", "-o", str(so),
                    str(SOURCE3), str(stubs), "-lm"], check=True, capture_output=True, text=True)
    fmu = out / "Fmi3Ramp.fmu"
    with zipfile.ZipFile(fmu, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("modelDescription.xml", _FMI3)
        z.write(SOURCE3, "sources/foreign_fmu3.c")
        z.write(so, "binaries/x86_64-linux/Fmi3Ramp.so")
    return fmu
