"""Shared helpers of the harness commands (run, sweep, cosim, plot, bench).

- :mod:`.model`: what a model or FMU exposes (parameters, outputs, enumeration literals) and the
  conversion of user values (``runway=wet``, ``hang=true``) to what the FMU expects;
- :mod:`.backends`: one run of a model through an FMU (fmpy, CS or ME) or rumoca's simulator;
- :mod:`.child`: the subprocess that isolates one run (sweeps, timeouts);
- :mod:`.io`: atomic writes of tables and JSON.
"""

from .model import HarnessError  # noqa: F401
