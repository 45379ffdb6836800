"""landinggear: toolchain around the LandingGear Modelica library.

Build FMI 2.0 FMUs of the library's models (our own rumoca target, or OpenModelica
when ``omc`` is on PATH), run them with fmpy, sweep them on Dask, co-simulate
several FMUs, and check results against the published numbers of the seeds.
"""

__version__ = "0.1.0"
