"""Scalar algebraic blocks affine in their unknown are solved exactly by the FMU target
(fmu.modelgen.affine_path + the inverse program), others are left to Newton.

The register programs below are written in the form rumoca's Solve IR uses; the inverse is
checked by compiling nothing: it is replayed in Python from the path it returns."""

from __future__ import annotations

import pytest

from landinggear.fmu.modelgen import affine_path


def Y(dst, i):
    return {"LoadY": {"dst": dst, "index": i}}


def P(dst, i):
    return {"LoadP": {"dst": dst, "index": i}}


def B(op, dst, lhs, rhs):
    return {"Binary": {"op": op, "dst": dst, "lhs": lhs, "rhs": rhs}}


def U(op, dst, arg):
    return {"Unary": {"op": op, "dst": dst, "arg": arg}}


def OUT(src):
    return {"StoreOutput": {"src": src}}


def run(ops, Yv, Pv):
    """Evaluate a register program (the residual)."""
    r = {}
    fns = {"Add": lambda a, b: a + b, "Sub": lambda a, b: a - b, "Mul": lambda a, b: a * b,
           "Div": lambda a, b: a / b}
    for op in ops:
        (k, a), = op.items()
        if k == "LoadY":
            r[a["dst"]] = Yv[a["index"]]
        elif k == "LoadP":
            r[a["dst"]] = Pv[a["index"]]
        elif k == "Binary":
            r[a["dst"]] = fns[a["op"]](r[a["lhs"]], r[a["rhs"]])
        elif k == "Unary":
            r[a["dst"]] = -r[a["arg"]] if a["op"] == "Neg" else r[a["arg"]]
        elif k == "StoreOutput":
            return r[a["src"]], r
    raise AssertionError("no output")


def invert(ops, path, Yv, Pv):
    """Replay the inverse the generated C performs (see modelgen._inverse_lines)."""
    _, r = run(ops, Yv, Pv)
    v = 0.0
    for kind, a, side in reversed(path[1:-1]):
        if kind == "Unary" and a["op"] == "Neg":
            v = -v
        if kind != "Binary":
            continue
        o = r[a["rhs"] if side == "lhs" else a["lhs"]]
        v = {"Add": v - o, "Sub": (v + o) if side == "lhs" else (o - v),
             "Mul": v / o, "Div": v * o}[a["op"]]
    return v


AFFINE = {
    # ps - (dp + p) = 0, unknown dp (Y0), p (Y1) = 2e7, ps (P0)
    "ps - (dp + p)": [P(0, 0), Y(1, 0), Y(2, 1), B("Add", 3, 1, 2), B("Sub", 4, 0, 3), OUT(4)],
    "(y - a)/k": [Y(0, 0), P(1, 0), B("Sub", 2, 0, 1), P(3, 1), B("Div", 4, 2, 3), OUT(4)],
    "-(k*y) + a": [P(0, 1), Y(1, 0), B("Mul", 2, 0, 1), U("Neg", 3, 2), P(4, 0), B("Add", 5, 3, 4), OUT(5)],
    "a - y*k": [P(0, 0), Y(1, 0), P(2, 1), B("Mul", 3, 1, 2), B("Sub", 4, 0, 3), OUT(4)],
}


@pytest.mark.parametrize("name", list(AFFINE))
def test_affine_residual_solved_exactly(name):
    ops = AFFINE[name]
    path = affine_path(ops, 0)
    assert path is not None, name
    Pv = [2.0e7 + 1234.5, 4.0]
    Yv = [0.0, 2.0e7]
    y = invert(ops, path, Yv, Pv)
    res, _ = run(ops, [y, Yv[1]], Pv)
    worked = {  # by hand
        "ps - (dp + p)": 1234.5,
        "(y - a)/k": Pv[0],
        "-(k*y) + a": Pv[0] / 4.0,
        "a - y*k": Pv[0] / 4.0,
    }[name]
    assert y == pytest.approx(worked, rel=1e-15, abs=1e-9)
    assert abs(res) <= 4e-9 * max(1.0, abs(Pv[0]))


NOT_AFFINE = {
    "y*y - a": [Y(0, 0), Y(1, 0), B("Mul", 2, 0, 1), P(3, 0), B("Sub", 4, 2, 3), OUT(4)],
    "y*y (one load)": [Y(0, 0), B("Mul", 1, 0, 0), OUT(1)],
    "a/y - 1": [P(0, 0), Y(1, 0), B("Div", 2, 0, 1), P(3, 1), B("Sub", 4, 2, 3), OUT(4)],
    "sin(y) - a": [Y(0, 0), U("Sin", 1, 0), P(2, 0), B("Sub", 3, 1, 2), OUT(3)],
    "y + y*a (branch)": [Y(0, 0), P(1, 0), B("Mul", 2, 0, 1), B("Add", 3, 0, 2), OUT(3)],
    "residual without y": [P(0, 0), P(1, 1), B("Sub", 2, 0, 1), OUT(2)],
}


@pytest.mark.parametrize("name", list(NOT_AFFINE))
def test_nonaffine_residual_left_to_newton(name):
    assert affine_path(NOT_AFFINE[name], 0) is None


def test_array_equation_rows_solved_one_by_one():
    """x = y of three elements as rumoca writes it (one program: tensor load, three loads,
    tensor subtraction, a range of stores): each row, reduced by one_output, is affine in its
    own unknown and its inverse gives that unknown exactly; another row's unknown is not in it."""
    from landinggear.fmu.modelgen import one_output

    ops = [{"TensorLoad": {"dst_start": 0, "input": "Y", "input_start": 0, "count": 3, "seed_start": None,
                           "lanes": 1}},
           Y(3, 10), Y(4, 11), Y(5, 12),
           {"TensorBinary": {"dst_start": 6, "op": "Sub", "lhs_start": 0, "rhs_start": 3, "count": 3,
                             "lhs_stride": 1, "rhs_stride": 1, "lanes": 1}},
           {"StoreOutputRange": {"start": 6, "count": 3, "stride": 1}}]
    Yv = {0: 1.5, 1: -2.25, 2: 1e6 + 0.125, 10: 0.0, 11: 0.0, 12: 0.0}
    for k in range(3):
        row = one_output(ops, k)
        assert sum("StoreOutput" in op for op in row) == 1
        path = affine_path(row, 10 + k)
        assert path is not None, k
        assert invert(row, path, Yv, []) == Yv[k]  # Y[10 + k] = Y[k], by hand
        assert affine_path(row, 10 + (k + 1) % 3) is None


def _lazy_if(dst, y_index):
    """f = if P[0] > 0 then Y[y_index] else 0 as rumoca writes it (a FunctionConditional whose arms
    are programs of their own)."""
    arm = {"condition": [P(0, 0), {"Const": {"dst": 1, "value": 0.0}}, {"Compare": {"op": "Gt", "dst": 2, "lhs": 0, "rhs": 1}},
                         OUT(2)],
           "result": [Y(0, y_index), OUT(0)]}
    return {"FunctionConditional": {"dst_start": dst, "program": {"arms": [arm], "fallback": [
        {"Const": {"dst": 0, "value": 0.0}}, OUT(0)]}}}


def test_lazy_if_expression_is_a_value_of_the_residual():
    """y - (if c then g else 0): affine in y when the branches do not read y (the PBM + fuzzy
    law's uFuzzy, which Newton solved with three to six evaluations of the inference)."""
    ops = [Y(0, 0), _lazy_if(1, 5), B("Sub", 2, 0, 1), OUT(2)]
    path = affine_path(ops, 0)
    assert path is not None and [k for k, _, _ in path] == ["LoadY", "Binary", "StoreOutput"]
    assert affine_path([Y(0, 0), _lazy_if(1, 0), B("Sub", 2, 0, 1), OUT(2)], 0) is None  # a branch reads y
