"""modelDescription.xml (FMI 2.0 and 3.0) and buildDescription.xml (FMI 3.0) for the FMUs of our
rumoca target.

Both versions describe the same model and runtime; they share everything but the element names.
FMI 2.0 has scalars only (an array of the model is exported element by element, ``x[1]``,
``x[2]``, ...). FMI 3.0 exports an array of the model as one array variable (section 2.4.7.6 of
the FMI 3.0 standard): one value reference, ``<Dimension start="n"/>`` per dimension, its start
values in row-major order, and ``fmi3Get/Set*`` counting its elements in ``nValues``.
"""

from __future__ import annotations

import datetime
import re
from dataclasses import dataclass
from math import prod
from xml.sax.saxutils import quoteattr

from .cgen import cnum

LOG_CATEGORIES = ("logEvents", "logStatusWarning", "logStatusError")


def _q(s) -> str:
    return quoteattr(str(s))


def _num(v) -> str:
    r = cnum(v)
    return r.replace("INFINITY", "1e308").replace("NAN", "0")


# ---- parts both versions share ------------------------------------------------------------------

def _root_attrs(info, token_name: str, guid: str, description: str | None) -> str:
    """The attributes of <fmiModelDescription> after fmiVersion (guid / instantiationToken)."""
    from .. import __version__

    now = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ")
    desc = description or f"{info.name} (LandingGear library)"
    return (f'modelName={_q(info.name)} {token_name}={_q(guid)} description={_q(desc)} '
            f'generationTool={_q("landinggear " + __version__ + " (rumoca target)")} '
            f'generationDateAndTime="{now}" variableNamingConvention="structured"')


def _enum_types(info) -> dict:
    """{literals: type name} of the enumerations of the model's variables, in order."""
    enums: dict = {}
    for v in info.variables:
        if v.type == "Enumeration" and v.enum_literals:
            enums.setdefault(tuple(v.enum_literals), f"Enum{len(enums) + 1}")
    return enums


def _units(info) -> list[str]:
    units = sorted({v.unit for v in info.variables if v.unit})
    if not units:
        return []
    return ["  <UnitDefinitions>", *(f"    <Unit name={_q(u)}/>" for u in units), "  </UnitDefinitions>"]


def _type_definitions(enums: dict, fmi: int) -> list[str]:
    """<TypeDefinitions>: FMI 2.0 <SimpleType><Enumeration>, FMI 3.0 <EnumerationType>."""
    if not enums:
        return []
    L = ["  <TypeDefinitions>"]
    for lits, name in enums.items():
        items = [f"<Item name={_q(lit)} value=\"{i}\"/>" for i, lit in enumerate(lits, 1)]
        if fmi == 2:
            L += [f"    <SimpleType name={_q(name)}>", "      <Enumeration>",
                  *(f"        {it}" for it in items), "      </Enumeration>", "    </SimpleType>"]
        else:
            L += [f"    <EnumerationType name={_q(name)}>", *(f"      {it}" for it in items),
                  "    </EnumerationType>"]
    L.append("  </TypeDefinitions>")
    return L


def _log_categories() -> list[str]:
    return ["  <LogCategories>", *(f'    <Category name="{c}"/>' for c in LOG_CATEGORIES), "  </LogCategories>"]


def _default_experiment(experiment: dict | None) -> list[str]:
    if not experiment:
        return []
    attrs = [f'{k[0].lower() + k[1:]}="{_num(experiment[k])}"' for k in ("StartTime", "StopTime", "Tolerance")
             if k in experiment]
    if "Interval" in experiment:
        attrs.append(f'stepSize="{_num(experiment["Interval"])}"')
    return [f"  <DefaultExperiment {' '.join(attrs)}/>"]


def _value_type(v) -> str:
    """Real, Integer, Boolean, String, or Enumeration (an enumeration with literals)."""
    return "Integer" if v.type == "Enumeration" and not v.enum_literals else v.type


def _common_attrs(v, description: str | None) -> list[str]:
    """name, valueReference, description, causality, variability, initial."""
    attrs = [f"name={_q(v.name)}", f'valueReference="{v.vr}"']
    if description:
        attrs.append(f"description={_q(description)}")
    attrs += [f'causality="{v.causality}"', f'variability="{v.variability}"']
    if v.initial and v.causality != "input":
        attrs.append(f'initial="{v.initial}"')
    return attrs


def _real_attrs(v, derivative) -> list[str]:
    """unit, min, max, nominal and derivative (its reference ``derivative``) of a Real."""
    attrs = []
    if v.unit:
        attrs.append(f"unit={_q(v.unit)}")
    if v.min is not None:
        attrs.append(f'min="{_num(v.min)}"')
    if v.max is not None:
        attrs.append(f'max="{_num(v.max)}"')
    if v.nominal is not None and v.nominal != 0:
        attrs.append(f'nominal="{_num(abs(v.nominal))}"')
    if v.derivative_of is not None:
        attrs.append(f'derivative="{derivative}"')
    return attrs


def _needs_start(v) -> bool:
    return v.start is not None and (v.initial in ("exact", "approx") or v.causality == "input")


def _start_text(v) -> str:
    """The start value of a numeric or Boolean variable as the XML writes it."""
    if _value_type(v) == "Real":
        return _num(v.start)
    if v.type == "Boolean":
        return "true" if v.start else "false"
    return str(int(round(v.start)))


def _initial_unknowns(info) -> list:
    """The variables of <InitialUnknowns> (FMI 2.0) / <InitialUnknown> (3.0), in vr order."""
    return [v for v in info.variables
            if (v.causality == "output" and v.initial in ("approx", "calculated"))
            or v.causality == "calculatedParameter"
            or (v.derivative_of is not None)
            or (v.kind == "Y" and v.index < info.nx and v.initial in ("approx", "calculated"))]


def _dependencies(info, vr, ref) -> str | None:
    """The dependencies attribute value of unknown ``vr`` (``ref`` maps a vr to what the
    attribute names), None when the analysis did not find them (depends on all)."""
    deps = info.dependencies.get(vr)
    if deps is None:
        return None
    return " ".join(str(r) for r in dict.fromkeys(ref(d) for d in deps))


# ---- FMI 2.0 ------------------------------------------------------------------------------------

def model_description(info, guid: str, experiment: dict | None = None, description: str | None = None) -> str:
    """modelDescription.xml of FMI 2.0 (ME + CS); every variable a scalar."""
    ident = info.identifier
    L = ['<?xml version="1.0" encoding="UTF-8"?>',
         f'<fmiModelDescription fmiVersion="2.0" {_root_attrs(info, "guid", guid, description)} '
         f'numberOfEventIndicators="{info.nz}">',
         f'  <ModelExchange modelIdentifier={_q(ident)} canGetAndSetFMUstate="true" '
         f'canSerializeFMUstate="true" providesDirectionalDerivative="true" '
         f'canNotUseMemoryManagementFunctions="false"/>',
         f'  <CoSimulation modelIdentifier={_q(ident)} canHandleVariableCommunicationStepSize="true" '
         f'canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" '
         f'canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true" '
         f'canNotUseMemoryManagementFunctions="false"/>']
    enums = _enum_types(info)
    L += _units(info) + _type_definitions(enums, 2) + _log_categories() + _default_experiment(experiment)
    index = {v.vr: i for i, v in enumerate(info.variables, 1)}
    L.append("  <ModelVariables>")
    for i, v in enumerate(info.variables, 1):
        L += [f"    <!-- {i} -->", *_scalar_variable2(v, enums, index), "    </ScalarVariable>"]
    L.append("  </ModelVariables>")
    L.append("  <ModelStructure>")
    for tag, vrs in (("Outputs", info.outputs), ("Derivatives", info.derivatives)):
        if vrs:
            L += [f"    <{tag}>", *(_unknown2(info, vr, index) for vr in vrs), f"    </{tag}>"]
    init = _initial_unknowns(info)
    if init:
        L += ["    <InitialUnknowns>", *(f'      <Unknown index="{index[v.vr]}"/>' for v in init),
              "    </InitialUnknowns>"]
    L += ["  </ModelStructure>", "</fmiModelDescription>"]
    return "\n".join(L) + "\n"


def _scalar_variable2(v, enums, index) -> list[str]:
    """<ScalarVariable ...> and its type element (FMI 2.0: `derivative` is an index)."""
    d = v.description
    if v.type == "Enumeration" and v.enum_literals:
        lits = ", ".join(f"{k}={n}" for k, n in enumerate(v.enum_literals, 1))
        d = ((d + "; ") if d else "") + "enumeration: " + lits
    typ = _value_type(v)
    ta = _real_attrs(v, index.get(v.derivative_of)) if typ == "Real" else []
    if typ == "Enumeration":
        ta.insert(0, f'declaredType="{enums[tuple(v.enum_literals)]}"')
    if typ == "String":
        ta.append(f"start={_q(v.text or '')}")
    elif _needs_start(v):
        ta.append(f'start="{_start_text(v)}"')
    return [f"    <ScalarVariable {' '.join(_common_attrs(v, d))}>",
            f"      <{typ} {' '.join(ta)}/>".replace(" />", "/>")]


def _unknown2(info, vr, index) -> str:
    deps = _dependencies(info, vr, index.__getitem__)
    if deps is None:
        return f'      <Unknown index="{index[vr]}"/>'
    return f'      <Unknown index="{index[vr]}" dependencies="{deps}"/>'


# ---- FMI 3.0 ------------------------------------------------------------------------------------

FMI3_TYPES = {"Real": "Float64", "Integer": "Int32", "Boolean": "Boolean", "String": "String",
              "Enumeration": "Enumeration"}

_ELEMENT = re.compile(r"^(?P<base>.*)\[(?P<idx>\d+(?:,\d+)*)\]$")
_DER_ELEMENT = re.compile(r"^der\((?P<base>.*)\[(?P<idx>\d+(?:,\d+)*)\]\)$")


@dataclass
class Var3:
    """A variable of the FMI 3.0 FMU: a scalar of the model, or an array of it (``elements``,
    consecutive value references, row-major; the array has the value reference of its first
    element)."""
    name: str
    elements: list
    dims: tuple = ()

    @property
    def head(self):
        return self.elements[0]

    @property
    def vr(self) -> int:
        return self.elements[0].vr


def _element(v):
    """(array name, index tuple) of an array element name ``a[i,j]`` / ``der(a[i])``, else None."""
    m = _DER_ELEMENT.match(v.name)
    if m:
        return f"der({m['base']})", tuple(int(i) for i in m["idx"].split(","))
    m = _ELEMENT.match(v.name)
    if m:
        return m["base"], tuple(int(i) for i in m["idx"].split(","))
    return None


def _array_key(v, nx: int):
    """What every element of one FMI 3.0 array must share."""
    return (v.type, v.kind, v.causality, v.variability, v.initial, v.unit, v.min, v.max, v.nominal,
            tuple(v.enum_literals or ()), _needs_start(v), v.kind == "Y" and v.index < nx, v.derivative_of is None)


def _row_major(dims):
    """The index tuples of an array of ``dims`` in row-major order (1-based)."""
    out = [()]
    for n in dims:
        out = [t + (i,) for t in out for i in range(1, n + 1)]
    return out


def _take_array(variables, i, nx):
    """The run of elements of one array starting at variables[i] (a Var3), or None when the run
    is not a whole array of equal elements in row-major order."""
    first = _element(variables[i])
    if first is None or variables[i].type == "String":
        return None
    base, key, run = first[0], _array_key(variables[i], nx), []
    while i + len(run) < len(variables):
        v = variables[i + len(run)]
        e = _element(v)
        if e is None or e[0] != base or len(e[1]) != len(first[1]) or _array_key(v, nx) != key:
            break
        run.append((v, e[1]))
    dims = tuple(max(idx[k] for _, idx in run) for k in range(len(first[1])))
    if [idx for _, idx in run] != _row_major(dims):
        return None
    return Var3(base, [v for v, _ in run], dims)


def fmi3_variables(info) -> list[Var3]:
    """The model's variables as the FMI 3.0 FMU exports them, in value-reference order: every
    whole array of equal elements (type, causality, variability, initial, attributes, state or not)
    as one array variable, everything else as a scalar. An array of derivatives is kept only when
    the states it belongs to form an array with the same elements, in the same order."""
    variables, out, i = info.variables, [], 0
    while i < len(variables):
        a = _take_array(variables, i, info.nx)
        out.append(a or Var3(variables[i].name, [variables[i]]))
        i += len(out[-1].elements)
    heads = {a.vr: a for a in out if a.dims}
    checked = []
    for a in out:
        if a.dims and a.head.derivative_of is not None:
            x = heads.get(a.head.derivative_of)
            if x is None or [e.derivative_of for e in a.elements] != [e.vr for e in x.elements]:
                checked += [Var3(e.name, [e]) for e in a.elements]
                continue
        checked.append(a)
    return checked


def fmi3_element_counts(info) -> list[int]:
    """Per value reference of the model: the number of elements of the FMI 3.0 variable it is the
    value reference of (1: a scalar), 0 for the further elements of an array (lg_model.h
    var_elements)."""
    counts = [0] * len(info.variables)
    for a in fmi3_variables(info):
        counts[a.vr] = len(a.elements)
    return counts


def fmi3_extra_vrs(info) -> tuple[int, list[int]]:
    """Value references the FMI 3.0 FMU adds after the model's (lg_fmi3.c): time, then one
    Float64 per event indicator."""
    n = len(info.variables)
    return n, [n + 1 + k for k in range(info.nz)]


def _variable3(a: Var3, enums, ref) -> str:
    """One <Float64|Int32|Boolean|String|Enumeration> element of FMI 3.0 (value references as in
    the FMI 2.0 FMU: unique across types; `derivative` names the state's value reference; an
    array has its <Dimension> and its start values in row-major order)."""
    v = a.head
    typ = _value_type(v)
    tag = FMI3_TYPES[typ]
    attrs = _common_attrs(v, v.description)
    attrs[0] = f"name={_q(a.name)}"
    if tag == "Enumeration":
        attrs.insert(1, f'declaredType="{enums[tuple(v.enum_literals)]}"')
    if tag == "Float64":
        attrs += _real_attrs(v, ref(v.derivative_of) if v.derivative_of is not None else None)
    if tag == "String":
        return f"    <String {' '.join(attrs)}>\n      <Start value={_q(v.text or '')}/>\n    </String>"
    if _needs_start(v):
        attrs.append(f'start="{" ".join(_start_text(e) for e in a.elements)}"')
    if not a.dims:
        return f"    <{tag} {' '.join(attrs)}/>"
    dims = "".join(f'\n      <Dimension start="{n}"/>' for n in a.dims)
    return f"    <{tag} {' '.join(attrs)}>{dims}\n    </{tag}>"


def model_description3(info, guid: str, experiment: dict | None = None, description: str | None = None) -> str:
    """modelDescription.xml of FMI 3.0 (ME + CS) for the same model and runtime as the 2.0 one."""
    ident = info.identifier
    caps = ('canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" '
            'providesAdjointDerivatives="true"')
    L = ['<?xml version="1.0" encoding="UTF-8"?>',
         f'<fmiModelDescription fmiVersion="3.0" {_root_attrs(info, "instantiationToken", guid, description)}>',
         f'  <ModelExchange modelIdentifier={_q(ident)} {caps} needsCompletedIntegratorStep="true"/>',
         f'  <CoSimulation modelIdentifier={_q(ident)} {caps} canHandleVariableCommunicationStepSize="true" '
         f'maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="true" '
         f'canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="true"/>']
    enums = _enum_types(info)
    L += _units(info) + _type_definitions(enums, 3) + _log_categories() + _default_experiment(experiment)
    variables = fmi3_variables(info)
    owner = {e.vr: a.vr for a in variables for e in a.elements}   # element vr -> FMI 3.0 vr
    vr_time, vr_ind = fmi3_extra_vrs(info)
    L.append("  <ModelVariables>")
    L.append(f'    <Float64 name="time" valueReference="{vr_time}" causality="independent" variability="continuous" '
             f'description="Simulation time"/>')
    L.extend(_variable3(a, enums, owner.__getitem__) for a in variables)
    for k, vr in enumerate(vr_ind):
        L.append(f'    <Float64 name="_eventIndicator_{k + 1}" valueReference="{vr}" causality="local" '
                 f'variability="continuous" description="event indicator {k + 1} of the runtime (a relation of the '
                 f'model, with hysteresis)"/>')
    L.append("  </ModelVariables>")
    L.append("  <ModelStructure>")

    def unknowns(tag, vrs):
        for vr in dict.fromkeys(owner[x] for x in vrs):
            deps = _dependencies3(info, variables, vr, owner)
            yield (f'    <{tag} valueReference="{vr}"/>' if deps is None
                   else f'    <{tag} valueReference="{vr}" dependencies="{deps}"/>')

    L.extend(unknowns("Output", info.outputs))
    L.extend(unknowns("ContinuousStateDerivative", info.derivatives))
    L.extend(f'    <InitialUnknown valueReference="{vr}"/>'
             for vr in dict.fromkeys(owner[v.vr] for v in _initial_unknowns(info)))
    L.extend(f'    <EventIndicator valueReference="{vr}"/>' for vr in vr_ind)
    L.append("  </ModelStructure>")
    L.append("</fmiModelDescription>")
    return "\n".join(L) + "\n"


def _dependencies3(info, variables, vr, owner) -> str | None:
    """The dependencies of the FMI 3.0 variable ``vr``: the union over its elements (None: one
    element depends on all)."""
    a = next(x for x in variables if x.vr == vr)
    deps: dict = {}
    for e in a.elements:
        d = info.dependencies.get(e.vr)
        if d is None:
            return None
        deps.update(dict.fromkeys(owner[x] for x in d))
    return " ".join(map(str, deps))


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
