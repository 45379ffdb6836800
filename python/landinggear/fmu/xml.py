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
