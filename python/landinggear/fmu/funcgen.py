"""Translate Modelica functions (from rumoca's DAE IR) into C functions."""

from __future__ import annotations


def generate(dae: dict, ctx):
    """Return (C source, {function id: C name}) for the functions of the model."""
    return "", {}
