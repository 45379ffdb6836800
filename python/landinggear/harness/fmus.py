"""Getting the FMU of a model for a run: :func:`landinggear.build.ensure_fmu` (built if missing or stale)."""

from __future__ import annotations

import sys
from pathlib import Path

from .. import build
from .model import HarnessError


def ensure(model: str, file: str | Path | None = None, fmi: int | None = None) -> Path:
    """The FMU of ``model`` (built if missing or stale), FMI ``fmi`` (default: build.default_fmi())."""
    fmi = fmi or build.default_fmi()
    try:
        if file is not None:
            return Path(build.build_fmu(model, file=file, fmi=fmi))
        return Path(build.ensure_fmu(model, fmi=fmi))
    except HarnessError:
        raise
    except Exception as exc:  # build errors carry the model, construct and location
        stale = Path(build.fmu_path_for(model, fmi=fmi)) if file is None else None
        if stale is not None and stale.exists():
            first = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
            print(f"warning: rebuilding the FMU of {model} failed ({first}); using the existing FMU "
                  f"{stale}, which may be stale. Run `landinggear build {model}` for the full log.",
                  file=sys.stderr)
            return stale
        raise HarnessError(f"could not build the FMU of {model}: {exc}\n"
                           f"Run `landinggear build {model}` to see the full build log, or run the model with "
                           f"rumoca's simulator instead: --backend rumoca.") from exc
