"""The OpenModelica path: build an FMI 2.0 ME+CS FMU with omc's buildModelFMU."""

from __future__ import annotations

import re
import shutil
import subprocess
import tempfile
from pathlib import Path


class OmcError(RuntimeError):
    """omc failed; the message holds omc's own messages."""


def omc_path() -> str | None:
    return shutil.which("omc")


def omc_version() -> str:
    exe = omc_path()
    if not exe:
        return "absent"
    r = subprocess.run([exe, "--version"], capture_output=True, text=True, timeout=60)
    return (r.stdout or r.stderr).strip().splitlines()[0] if (r.stdout or r.stderr) else "unknown"


def mos_script(model: str, library_file: Path, work_dir: Path, user_file: Path | None = None) -> str:
    lines = [
        f'loadFile("{Path(library_file).as_posix()}"); getErrorString();',
    ]
    if user_file is not None:
        lines.append(f'loadFile("{Path(user_file).as_posix()}"); getErrorString();')
    lines += [
        f'cd("{Path(work_dir).as_posix()}"); getErrorString();',
        f'res := buildModelFMU({model}, version="2.0", fmuType="me_cs", fileNamePrefix="{model}", '
        'platforms={"static"});',
        'print("LG_RESULT=" + res + "\\n");',
        'print("LG_ERRORS=" + getErrorString() + "\\n");',
    ]
    return "\n".join(lines) + "\n"


def build_omc_fmu(model: str, fmu_path: Path, library_file: Path, user_file: Path | None = None,
                  timeout: float = 1800) -> tuple[Path, str]:
    """Run omc on a generated .mos script; returns (fmu path, omc messages)."""
    exe = omc_path()
    if not exe:
        raise OmcError("omc is not on PATH (install OpenModelica or use --compiler rumoca)")
    fmu_path = Path(fmu_path)
    with tempfile.TemporaryDirectory(prefix="lgomc_") as tmp:
        tmp = Path(tmp)
        mos = tmp / "build.mos"
        mos.write_text(mos_script(model, library_file, tmp, user_file))
        r = subprocess.run([exe, str(mos)], capture_output=True, text=True, cwd=tmp, timeout=timeout)
        out = (r.stdout or "") + (r.stderr or "")
        m = re.search(r'LG_RESULT=(.*)', out)
        result = m.group(1).strip() if m else ""
        errs = re.search(r'LG_ERRORS=(.*)', out, re.S)
        messages = errs.group(1).strip() if errs else out.strip()
        built = Path(result) if result else tmp / f"{model}.fmu"
        if r.returncode != 0 or not result or not built.exists():
            raise OmcError(f"{model}: omc buildModelFMU failed:\n{messages or out}")
        fmu_path.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(built, fmu_path)
    return fmu_path, messages
