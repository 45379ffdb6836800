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
