"""FMI 3.0 array variables, element by element.

An FMI 3.0 FMU exports an array of the model as one variable with ``<Dimension>`` (one value
reference, values in row-major order); the FMI 2.0 FMU of the same model has one scalar per
element, named ``x[1]``, ``x[2]`` (``A[1,2]`` for a matrix, ``der(x[1])`` for a derivative).
The harness records, reports and takes parameters by those element names for both versions, so
the results of a 2.0 and a 3.0 FMU compare column by column.

What fmpy 0.3.x does with arrays: ``read_model_description`` gives the array variable a
``shape`` (from ``<Dimension start>``, or from the start of the variable a ``<Dimension
valueReference>`` names) and keeps its ``start`` as the space-separated text of the XML;
``simulate_fmu`` records an array as one column of that shape (rows of ``shape`` per time) and
``apply_start_values`` takes an array as a list of all its elements; ``getFloat64(vrs, nValues)``
needs ``nValues`` when an array is among ``vrs``.
"""

from __future__ import annotations

import re
from itertools import product

_DER = re.compile(r"^der\((?P<inner>.*)\)$")


def shape(var) -> tuple:
    """The shape of an fmpy model variable (() for a scalar, as fmpy reads <Dimension start>)."""
    return tuple(getattr(var, "shape", None) or ())


def element_names(var) -> list[str]:
    """The element names of ``var`` in row-major order ([name] for a scalar)."""
    dims = shape(var)
    if not dims:
        return [var.name]
    m = _DER.match(var.name)
    idx = [",".join(map(str, t)) for t in product(*(range(1, n + 1) for n in dims))]
    if m:
        return [f"der({m['inner']}[{i}])" for i in idx]
    return [f"{var.name}[{i}]" for i in idx]


def elements(md) -> dict:
    """{element name: (array variable, row-major offset)} of the array variables of ``md``."""
    out = {}
    for v in md.modelVariables:
        if shape(v):
            out.update({n: (v, k) for k, n in enumerate(element_names(v))})
    return out


def start_values(var) -> list:
    """The start values of an array variable, as fmpy keeps them (a space-separated string)."""
    s = var.start
    if s is None:
        return [None] * len(element_names(var))
    return s.split() if isinstance(s, str) else list(s)


def whole_arrays(params: dict, elems: dict) -> dict:
    """``params`` with element values (``x[2]``) gathered into their arrays (``x``: all elements,
    the others at their start values), as fmpy's apply_start_values takes an array."""
    out, arrays = {}, {}
    for name, value in params.items():
        if name in elems:
            var, k = elems[name]
            arrays.setdefault(var.name, (var, start_values(var)))[1][k] = value
        else:
            out[name] = value
    for name, (var, values) in arrays.items():
        if any(v is None for v in values):
            missing = [n for n, v in zip(element_names(var), values) if v is None]
            raise ValueError(f"{name}: no start value for {', '.join(missing)}; set every element")
        out[name] = values
    return out
