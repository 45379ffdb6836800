"""modelDescription.xml (FMI 2.0) for the FMUs of our rumoca target."""

from __future__ import annotations

import datetime
from xml.sax.saxutils import quoteattr

from .cgen import cnum


def _q(s) -> str:
    return quoteattr(str(s))


def _num(v) -> str:
    r = cnum(v)
    return r.replace("INFINITY", "1e308").replace("NAN", "0")


def model_description(info, guid: str, experiment: dict | None = None, description: str | None = None) -> str:
    from .. import __version__

    experiment = experiment or {}
    ident = info.identifier
    now = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ")
    L = ['<?xml version="1.0" encoding="UTF-8"?>']
    desc = description or f"{info.name} (LandingGear library)"
    L.append(f'<fmiModelDescription fmiVersion="2.0" modelName={_q(info.name)} guid={_q(guid)} '
             f'description={_q(desc)} generationTool={_q("landinggear " + __version__ + " (rumoca target)")} '
             f'generationDateAndTime="{now}" variableNamingConvention="structured" '
             f'numberOfEventIndicators="{info.nz}">')
    L.append(f'  <ModelExchange modelIdentifier={_q(ident)} canGetAndSetFMUstate="true" '
             f'canSerializeFMUstate="true" providesDirectionalDerivative="true" '
             f'canNotUseMemoryManagementFunctions="false"/>')
    L.append(f'  <CoSimulation modelIdentifier={_q(ident)} canHandleVariableCommunicationStepSize="true" '
             f'canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" '
             f'canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true" '
             f'canNotUseMemoryManagementFunctions="false"/>')
    units = sorted({v.unit for v in info.variables if v.unit})
    if units:
        L.append("  <UnitDefinitions>")
        for u in units:
            L.append(f"    <Unit name={_q(u)}/>")
        L.append("  </UnitDefinitions>")
    enums = {}
    for v in info.variables:
        if v.type == "Enumeration" and v.enum_literals:
            enums.setdefault(tuple(v.enum_literals), f"Enum{len(enums) + 1}")
    if enums:
        L.append("  <TypeDefinitions>")
        for lits, name in enums.items():
            L.append(f"    <SimpleType name={_q(name)}>")
            L.append("      <Enumeration>")
            for i, lit in enumerate(lits, 1):
                L.append(f"        <Item name={_q(lit)} value=\"{i}\"/>")
            L.append("      </Enumeration>")
            L.append("    </SimpleType>")
        L.append("  </TypeDefinitions>")
    L.append("  <LogCategories>")
    L.append('    <Category name="logEvents"/>')
    L.append('    <Category name="logStatusWarning"/>')
    L.append('    <Category name="logStatusError"/>')
    L.append("  </LogCategories>")
    if experiment:
        attrs = []
        for k in ("StartTime", "StopTime", "Tolerance"):
            if k in experiment:
                attrs.append(f'{k[0].lower() + k[1:]}="{_num(experiment[k])}"')
        if "Interval" in experiment:
            attrs.append(f'stepSize="{_num(experiment["Interval"])}"')
        L.append(f"  <DefaultExperiment {' '.join(attrs)}/>")
    L.append("  <ModelVariables>")
    index = {}
    for i, v in enumerate(info.variables, 1):
        index[v.vr] = i
        attrs = [f"name={_q(v.name)}", f'valueReference="{v.vr}"']
        d = v.description
        if v.type == "Enumeration" and v.enum_literals:
            lits = ", ".join(f"{k}={n}" for k, n in enumerate(v.enum_literals, 1))
            d = ((d + "; ") if d else "") + "enumeration: " + lits
        if d:
            attrs.append(f"description={_q(d)}")
        attrs.append(f'causality="{v.causality}"')
        attrs.append(f'variability="{v.variability}"')
        if v.initial and not (v.causality == "input"):
            attrs.append(f'initial="{v.initial}"')
        L.append(f"    <!-- {i} -->")
        L.append(f"    <ScalarVariable {' '.join(attrs)}>")
        ta = []
        if v.type == "Real":
            if v.unit:
                ta.append(f"unit={_q(v.unit)}")
            if v.min is not None:
                ta.append(f'min="{_num(v.min)}"')
            if v.max is not None:
                ta.append(f'max="{_num(v.max)}"')
            if v.nominal is not None and v.nominal != 0:
                ta.append(f'nominal="{_num(abs(v.nominal))}"')
            if v.derivative_of is not None:
                ta.append(f'derivative="{index[v.derivative_of]}"')
        if v.type == "Enumeration":
            if v.enum_literals:
                ta.insert(0, f'declaredType="{enums[tuple(v.enum_literals)]}"')
            else:
                v.type = "Integer"
        need_start = v.start is not None and (v.initial in ("exact", "approx") or v.causality == "input")
        if v.type == "String":
            ta.append(f"start={_q(v.text or '')}")
        elif need_start:
            if v.type == "Real":
                ta.append(f'start="{_num(v.start)}"')
            elif v.type == "Boolean":
                ta.append(f'start="{"true" if v.start else "false"}"')
            else:
                ta.append(f'start="{int(round(v.start))}"')
        L.append(f"      <{v.type} {' '.join(ta)}/>".replace(" />", "/>"))
        L.append("    </ScalarVariable>")
    L.append("  </ModelVariables>")
    L.append("  <ModelStructure>")
    def unknown(vr):
        """<Unknown> with the states and inputs it depends on, when the analysis found them
        (no attribute: depends on all, as FMI 2.0 reads its absence)."""
        deps = info.dependencies.get(vr)
        if deps is None:
            return f'      <Unknown index="{index[vr]}"/>'
        return f'      <Unknown index="{index[vr]}" dependencies="{" ".join(str(index[d]) for d in deps)}"/>'

    if info.outputs:
        L.append("    <Outputs>")
        for vr in info.outputs:
            L.append(unknown(vr))
        L.append("    </Outputs>")
    if info.derivatives:
        L.append("    <Derivatives>")
        for vr in info.derivatives:
            L.append(unknown(vr))
        L.append("    </Derivatives>")
    init_unknowns = [v for v in info.variables
                     if (v.causality == "output" and v.initial in ("approx", "calculated"))
                     or v.causality == "calculatedParameter"
                     or (v.derivative_of is not None)
                     or (v.kind == "Y" and v.index < info.nx and v.initial in ("approx", "calculated"))]
    if init_unknowns:
        L.append("    <InitialUnknowns>")
        for v in sorted(init_unknowns, key=lambda v: index[v.vr]):
            L.append(f'      <Unknown index="{index[v.vr]}"/>')
        L.append("    </InitialUnknowns>")
    L.append("  </ModelStructure>")
    L.append("</fmiModelDescription>")
    return "\n".join(L) + "\n"


# ---- FMI 3.0 ------------------------------------------------------------------------------------

FMI3_TYPES = {"Real": "Float64", "Integer": "Int32", "Boolean": "Boolean", "String": "String",
              "Enumeration": "Enumeration"}


def fmi3_extra_vrs(info) -> tuple[int, list[int]]:
    """Value references the FMI 3.0 FMU adds after the model's (lg_fmi3.c): time, then one
    Float64 per event indicator."""
    n = len(info.variables)
    return n, [n + 1 + k for k in range(info.nz)]


def _enum_types(info) -> dict:
    enums: dict = {}
    for v in info.variables:
        if v.type == "Enumeration" and v.enum_literals:
            enums.setdefault(tuple(v.enum_literals), f"Enum{len(enums) + 1}")
    return enums


def _variable3(v, enums) -> str:
    """One <Float64|Int32|Boolean|String|Enumeration> element of FMI 3.0 (value references as in
    the FMI 2.0 FMU: unique across types; `derivative` names the state's value reference)."""
    typ = v.type
    if typ == "Enumeration" and not v.enum_literals:
        typ = "Integer"
    tag = FMI3_TYPES[typ]
    attrs = [f"name={_q(v.name)}", f'valueReference="{v.vr}"']
    if v.description:
        attrs.append(f"description={_q(v.description)}")
    attrs.append(f'causality="{v.causality}"')
    attrs.append(f'variability="{v.variability}"')
    if v.initial and v.causality != "input":
        attrs.append(f'initial="{v.initial}"')
    if tag == "Enumeration":
        attrs.insert(1, f'declaredType="{enums[tuple(v.enum_literals)]}"')
    if tag == "Float64":
        if v.unit:
            attrs.append(f"unit={_q(v.unit)}")
        if v.min is not None:
            attrs.append(f'min="{_num(v.min)}"')
        if v.max is not None:
            attrs.append(f'max="{_num(v.max)}"')
        if v.nominal is not None and v.nominal != 0:
            attrs.append(f'nominal="{_num(abs(v.nominal))}"')
        if v.derivative_of is not None:
            attrs.append(f'derivative="{v.derivative_of}"')
    need_start = v.start is not None and (v.initial in ("exact", "approx") or v.causality == "input")
    if tag == "String":
        return f"    <String {' '.join(attrs)}>\n      <Start value={_q(v.text or '')}/>\n    </String>"
    if need_start:
        if tag == "Float64":
            attrs.append(f'start="{_num(v.start)}"')
        elif tag == "Boolean":
            attrs.append(f'start="{"true" if v.start else "false"}"')
        else:
            attrs.append(f'start="{int(round(v.start))}"')
    return f"    <{tag} {' '.join(attrs)}/>"


def model_description3(info, guid: str, experiment: dict | None = None, description: str | None = None) -> str:
    """modelDescription.xml of FMI 3.0 (ME + CS) for the same model and runtime as the 2.0 one."""
    from .. import __version__

    experiment = experiment or {}
    ident = info.identifier
    now = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ")
    desc = description or f"{info.name} (LandingGear library)"
    caps = ('canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" '
            'providesAdjointDerivatives="true"')
    L = ['<?xml version="1.0" encoding="UTF-8"?>',
         f'<fmiModelDescription fmiVersion="3.0" modelName={_q(info.name)} instantiationToken={_q(guid)} '
         f'description={_q(desc)} generationTool={_q("landinggear " + __version__ + " (rumoca target)")} '
         f'generationDateAndTime="{now}" variableNamingConvention="structured">',
         f'  <ModelExchange modelIdentifier={_q(ident)} {caps} needsCompletedIntegratorStep="true"/>',
         f'  <CoSimulation modelIdentifier={_q(ident)} {caps} canHandleVariableCommunicationStepSize="true" '
         f'maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="true" '
         f'canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="true"/>']
    units = sorted({v.unit for v in info.variables if v.unit})
    if units:
        L.append("  <UnitDefinitions>")
        L.extend(f"    <Unit name={_q(u)}/>" for u in units)
        L.append("  </UnitDefinitions>")
    enums = _enum_types(info)
    if enums:
        L.append("  <TypeDefinitions>")
        for lits, name in enums.items():
            L.append(f"    <EnumerationType name={_q(name)}>")
            L.extend(f"      <Item name={_q(lit)} value=\"{i}\"/>" for i, lit in enumerate(lits, 1))
            L.append("    </EnumerationType>")
        L.append("  </TypeDefinitions>")
    L.append("  <LogCategories>")
    L.extend(f'    <Category name="{c}"/>' for c in ("logEvents", "logStatusWarning", "logStatusError"))
    L.append("  </LogCategories>")
    if experiment:
        attrs = [f'{k[0].lower() + k[1:]}="{_num(experiment[k])}"' for k in ("StartTime", "StopTime", "Tolerance")
                 if k in experiment]
        if "Interval" in experiment:
            attrs.append(f'stepSize="{_num(experiment["Interval"])}"')
        L.append(f"  <DefaultExperiment {' '.join(attrs)}/>")
    vr_time, vr_ind = fmi3_extra_vrs(info)
    L.append("  <ModelVariables>")
    L.append(f'    <Float64 name="time" valueReference="{vr_time}" causality="independent" variability="continuous" '
             f'description="Simulation time"/>')
    L.extend(_variable3(v, enums) for v in info.variables)
    for k, vr in enumerate(vr_ind):
        L.append(f'    <Float64 name="_eventIndicator_{k + 1}" valueReference="{vr}" causality="local" '
                 f'variability="continuous" description="event indicator {k + 1} of the runtime (a relation of the '
                 f'model, with hysteresis)"/>')
    L.append("  </ModelVariables>")
    L.append("  <ModelStructure>")

    def unknown(tag, vr):
        deps = info.dependencies.get(vr)
        if deps is None:
            return f'    <{tag} valueReference="{vr}"/>'
        return f'    <{tag} valueReference="{vr}" dependencies="{" ".join(str(d) for d in deps)}"/>'

    L.extend(unknown("Output", vr) for vr in info.outputs)
    L.extend(unknown("ContinuousStateDerivative", vr) for vr in info.derivatives)
    init_unknowns = [v for v in info.variables
                     if (v.causality == "output" and v.initial in ("approx", "calculated"))
                     or v.causality == "calculatedParameter"
                     or (v.derivative_of is not None)
                     or (v.kind == "Y" and v.index < info.nx and v.initial in ("approx", "calculated"))]
    L.extend(f'    <InitialUnknown valueReference="{v.vr}"/>' for v in sorted(init_unknowns, key=lambda v: v.vr))
    L.extend(f'    <EventIndicator valueReference="{vr}"/>' for vr in vr_ind)
    L.append("  </ModelStructure>")
    L.append("</fmiModelDescription>")
    return "\n".join(L) + "\n"


def build_description3(ident: str, sources: list[str]) -> str:
    """sources/buildDescription.xml (FMI 3.0): the C files of the binary, C99, libm; CVODE is optional
    (LG_USE_CVODE, see buildDescription.txt)."""
    L = ['<?xml version="1.0" encoding="UTF-8"?>',
         '<fmiBuildDescription fmiVersion="3.0">',
         f'  <BuildConfiguration modelIdentifier={_q(ident)} description="plain C99; link with libm">',
         '    <SourceFileSet language="C99">']
    L.extend(f"      <SourceFile name={_q(s)}/>" for s in sources)
    L.append('      <PreprocessorDefinition name="LG_USE_CVODE" optional="true" description="Co-Simulation with '
             'SUNDIALS CVODE (>= 6, linked statically: see buildDescription.txt); without it the embedded '
             'Rosenbrock solver"/>')
    L.append("    </SourceFileSet>")
    L.append('    <Library name="m" description="the C math library"/>')
    L.append("  </BuildConfiguration>")
    L.append("</fmiBuildDescription>")
    return "\n".join(L) + "\n"
