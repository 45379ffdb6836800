"""SUNDIALS CVODE for the Co-Simulation solver of our FMUs (linked statically).

The CS FMUs embed CVODE (BDF, modified Newton, Jacobian reuse; BSD-3-Clause) as OpenModelica's
CS FMUs do. The FMU's shared library links ``libsundials_cvode.a`` statically (it carries the
serial vector, the dense matrix, the dense LU solver and the Newton solver), so the FMU needs only
libc and libm. The headers and the archive come from Debian's ``libsundials-dev`` (6.4.1):
``apt-get download`` + ``dpkg -x``, no root install and none of the package's heavy dependencies,
cached under ``build/sundials/``. ``LG_SUNDIALS_DIR`` points at another prefix with
``include/cvode/cvode.h`` and ``lib/libsundials_cvode.a`` (or ``lib/<multiarch>/``).
"""

from __future__ import annotations

import os
import shutil
import subprocess
import tempfile
from dataclasses import dataclass
from pathlib import Path

from .. import library

CACHE = library.REPO_ROOT / "build" / "sundials"
PACKAGE = "libsundials-dev"
ARCHIVE = "libsundials_cvode.a"


class SundialsError(RuntimeError):
    """CVODE's headers or static archive cannot be found or fetched."""


@dataclass(frozen=True)
class Sundials:
    include: Path
    archive: Path
    version: str

    def cflags(self) -> list[str]:
        return ["-DLG_USE_CVODE", "-I", str(self.include)]

    def libs(self) -> list[str]:
        # the archive's symbols stay local to the FMU (no clash with another SUNDIALS in the process)
        return [str(self.archive), "-Wl,--exclude-libs,ALL"]


def _find(prefix: Path) -> Sundials | None:
    inc = prefix / "include"
    if not (inc / "cvode" / "cvode.h").is_file():
        return None
    libs = sorted(prefix.glob(f"lib/{ARCHIVE}")) + sorted(prefix.glob(f"lib/*/{ARCHIVE}"))
    if not libs:
        return None
    version = "?"
    cfg = inc / "sundials" / "sundials_config.h"
    if cfg.is_file():
        for line in cfg.read_text(errors="replace").splitlines():
            if line.startswith("#define SUNDIALS_VERSION "):
                version = line.split()[-1].strip('"')
    return Sundials(inc, libs[0], version)


def _apt_download(tmp: Path) -> subprocess.CompletedProcess:
    """`apt-get download`; on a fresh machine (no package lists yet) as root, `apt-get update` once and retry."""
    r = subprocess.run(["apt-get", "download", PACKAGE], cwd=tmp, capture_output=True, text=True)
    if r.returncode != 0 and hasattr(os, "geteuid") and os.geteuid() == 0:
        subprocess.run(["apt-get", "update", "-qq"], capture_output=True, text=True)
        r = subprocess.run(["apt-get", "download", PACKAGE], cwd=tmp, capture_output=True, text=True)
    return r


def _fetch(dest: Path) -> None:
    """apt-get download the package and unpack headers + the CVODE archive into dest."""
    for tool in ("apt-get", "dpkg"):
        if shutil.which(tool) is None:
            raise SundialsError(
                f"SUNDIALS CVODE is needed for the Co-Simulation solver and {tool} is not available to fetch "
                f"{PACKAGE}: install SUNDIALS >= 6 (headers and static {ARCHIVE}) and set LG_SUNDIALS_DIR "
                "to its prefix")
    with tempfile.TemporaryDirectory(prefix="lg_sundials_") as tmp:
        tmp = Path(tmp)
        r = _apt_download(tmp)
        debs = sorted(tmp.glob(f"{PACKAGE}_*.deb"))
        if r.returncode != 0 or not debs:
            raise SundialsError(
                f"cannot fetch SUNDIALS CVODE: `apt-get download {PACKAGE}` failed "
                f"({(r.stderr or r.stdout).strip().splitlines()[-1] if (r.stderr or r.stdout).strip() else r.returncode}). "
                f"Run `apt-get update` first, or install SUNDIALS >= 6 with the static {ARCHIVE} and set "
                "LG_SUNDIALS_DIR to its prefix")
        x = tmp / "x"
        subprocess.run(["dpkg", "-x", str(debs[0]), str(x)], check=True, capture_output=True)
        found = _find(x / "usr")
        if found is None:
            raise SundialsError(f"{debs[0].name} holds no include/cvode/cvode.h or {ARCHIVE}")
        part = dest.with_name(dest.name + ".part")
        shutil.rmtree(part, ignore_errors=True)
        (part / "lib").mkdir(parents=True)
        shutil.copytree(found.include, part / "include")
        shutil.copy2(found.archive, part / "lib" / ARCHIVE)
        (part / "SOURCE.txt").write_text(f"{debs[0].name} (apt-get download {PACKAGE}; dpkg -x)\n"
                                        "SUNDIALS is BSD-3-Clause: https://github.com/LLNL/sundials\n")
        shutil.rmtree(dest, ignore_errors=True)
        part.rename(dest)


def locate(fetch: bool = True) -> Sundials:
    """CVODE's headers and static archive: LG_SUNDIALS_DIR, else build/sundials/ (fetched once)."""
    env = os.environ.get("LG_SUNDIALS_DIR")
    if env:
        found = _find(Path(env))
        if found is None:
            raise SundialsError(f"LG_SUNDIALS_DIR={env} has no include/cvode/cvode.h and lib/{ARCHIVE}")
        return found
    found = _find(CACHE)
    if found is None and fetch:
        _fetch(CACHE)
        found = _find(CACHE)
    if found is None:
        raise SundialsError(f"SUNDIALS CVODE not found under {CACHE}")
    return found


if __name__ == "__main__":  # make setup: fetch once
    s = locate()
    print(f"SUNDIALS {s.version}: {s.archive}")
