"""SUNDIALS CVODE for the Co-Simulation solver of our FMUs (linked statically).

The CS FMUs embed CVODE (BDF, modified Newton, Jacobian reuse; BSD-3-Clause) as OpenModelica's
CS FMUs do. The FMU's shared library links ``libsundials_cvode.a`` statically (it carries the
serial vector, the dense matrix, the dense LU solver and the Newton solver), so the FMU needs only
libc and libm. Cached under ``build/sundials/``:

- the headers come from Debian's ``libsundials-dev`` (6.4.1; ``apt-get download`` + ``dpkg -x``,
  no root install and none of the package's heavy dependencies): they carry the configured
  ``sundials_config.h``;
- the archive is compiled here with ``-O2 -fPIC`` from the same release's source, Debian's
  ``sundials_6.4.1+dfsg1.orig.tar.xz`` from the archive's pool (checked against the SHA-256 of
  its ``.dsc``). The package's own archive is built without optimisation (``-O0``: every
  variable through the stack); the results are the same to the bit, CVODE's own work about 1.5x
  cheaper. When the source cannot be fetched or compiled, the package's archive is used and the
  reason is printed and kept in ``SOURCE.txt``.

``LG_SUNDIALS_DIR`` points at another prefix with ``include/cvode/cvode.h`` and
``lib/libsundials_cvode.a`` (or ``lib/<multiarch>/``).
"""

from __future__ import annotations

import concurrent.futures
import contextlib
import fcntl
import functools
import hashlib
import os
import shutil
import subprocess
import sys
import tarfile
import tempfile
import urllib.request
from dataclasses import dataclass
from pathlib import Path

from .. import library

CACHE = library.REPO_ROOT / "build" / "sundials"
PACKAGE = "libsundials-dev"
ARCHIVE = "libsundials_cvode.a"
# the release the headers of PACKAGE configure, and its source in Debian's pool (SHA-256 from the .dsc)
SOURCE_VERSION = "6.4.1"
SOURCE_URL = "http://deb.debian.org/debian/pool/main/s/sundials/sundials_6.4.1+dfsg1.orig.tar.xz"
SOURCE_SHA256 = "c61157f1d4be06c704bea40cb131eb63ba2dada161989071604d0a0959cdf04a"
# the members of Debian's libsundials_cvode.a (CVODE, the SUNDIALS core, the vectors, matrices and solvers)
SOURCE_FILES = tuple(
    [f"src/cvode/{n}.c" for n in ("cvode", "cvode_bandpre", "cvode_bbdpre", "cvode_diag", "cvode_direct",
                                  "cvode_io", "cvode_ls", "cvode_nls", "cvode_proj", "cvode_spils")]
    + [f"src/sundials/sundials_{n}.c" for n in ("band", "context", "dense", "direct", "iterative",
                                                "linearsolver", "logger", "math", "matrix", "memory",
                                                "nonlinearsolver", "nvector", "nvector_senswrapper",
                                                "version", "futils")]
    + ["src/sunmemory/system/sundials_system_memory.c", "src/nvector/serial/nvector_serial.c"]
    + [f"src/sunmatrix/{n}/sunmatrix_{n}.c" for n in ("band", "dense", "sparse")]
    + [f"src/sunlinsol/{n}/sunlinsol_{n}.c" for n in ("band", "dense", "spbcgs", "spfgmr", "spgmr",
                                                      "sptfqmr", "pcg")]
    + [f"src/sunnonlinsol/{n}/sunnonlinsol_{n}.c" for n in ("newton", "fixedpoint")])
SOURCE_CFLAGS = ("-O2", "-fPIC")
# first line of SOURCE.txt; a cache with another first line was made by an older recipe and is made again
RECIPE = "recipe 2: headers from libsundials-dev, archive compiled with -O2 from the release source"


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
    return Sundials(inc, libs[0], _find_version(inc))


def _apt_download(tmp: Path) -> subprocess.CompletedProcess:
    """`apt-get download`; on a fresh machine (no package lists yet) as root, `apt-get update` once and retry."""
    r = subprocess.run(["apt-get", "download", PACKAGE], cwd=tmp, capture_output=True, text=True)
    if r.returncode != 0 and hasattr(os, "geteuid") and os.geteuid() == 0:
        subprocess.run(["apt-get", "update", "-qq"], capture_output=True, text=True)
        r = subprocess.run(["apt-get", "download", PACKAGE], cwd=tmp, capture_output=True, text=True)
    return r


def _download_source(tmp: Path) -> Path:
    """The release source tarball from Debian's pool, checked against its SHA-256."""
    url = os.environ.get("LG_SUNDIALS_SOURCE_URL", SOURCE_URL)
    dest = tmp / url.rsplit("/", 1)[-1]
    with urllib.request.urlopen(url, timeout=120) as r, open(dest, "wb") as fh:
        shutil.copyfileobj(r, fh)
    digest = hashlib.sha256(dest.read_bytes()).hexdigest()
    if digest != SOURCE_SHA256:
        raise SundialsError(f"{dest.name}: SHA-256 {digest} is not the pinned {SOURCE_SHA256}")
    return dest


def _unpack_source(tarball: Path, into: Path) -> Path:
    """Unpack only SOURCE_FILES, the private headers beside them and include/; returns the source root."""
    with tarfile.open(tarball) as tar:
        members = [m for m in tar.getmembers()
                   if (m.isfile() or m.isdir()) and "/" in m.name
                   and m.name.split("/", 1)[1].startswith(("src/", "include/"))]
        if hasattr(tarfile, "data_filter"):  # Python >= 3.11.4
            tar.extractall(into, members=members, filter="data")
        else:
            tar.extractall(into, members=members)
    roots = sorted(p.parent for p in into.glob("*/src"))
    if not roots:
        raise SundialsError(f"{tarball.name} holds no src/")
    return roots[0]


def _compile_archive(root: Path, include: Path, out: Path) -> None:
    """Compile SOURCE_FILES with SOURCE_CFLAGS against the package's configured headers into ``out``."""
    cc = os.environ.get("CC", "gcc")
    objs = root / "objs"
    objs.mkdir()

    def compile_one(rel: str) -> Path:
        obj = objs / (Path(rel).name + ".o")
        # __FILE__ (in SUNDIALS' error messages) without the temporary directory: the same archive every time
        cmd = [cc, *SOURCE_CFLAGS, f"-ffile-prefix-map={root}=sundials-{SOURCE_VERSION}", "-I", str(include), "-I", str(root / "include"),
               "-I", str(root / "src" / "sundials"), "-I", str(root / "src" / "cvode"),
               "-c", str(root / rel), "-o", str(obj)]
        r = subprocess.run(cmd, capture_output=True, text=True)
        if r.returncode != 0:
            raise SundialsError(f"{cc} failed on {rel}: {r.stderr.strip()[-600:]}")
        return obj

    with concurrent.futures.ThreadPoolExecutor(max_workers=os.cpu_count() or 1) as pool:
        built = list(pool.map(compile_one, SOURCE_FILES))
    r = subprocess.run(["ar", "rcs", str(out), *map(str, built)], capture_output=True, text=True)
    if r.returncode != 0:
        raise SundialsError(f"ar failed: {r.stderr.strip()}")


def _optimised_archive(include: Path, tmp: Path, out: Path) -> str | None:
    """Build the -O2 archive into ``out``; None when done, else the reason it could not be."""
    version = _find_version(include)
    if version != SOURCE_VERSION:
        return f"the headers are SUNDIALS {version}, the pinned source is {SOURCE_VERSION}"
    try:
        tarball = _download_source(tmp)
        root = _unpack_source(tarball, tmp / "src")
        _compile_archive(root, include, out)
    except (OSError, SundialsError, tarfile.TarError) as exc:
        return f"{type(exc).__name__}: {exc}"
    return None


def _find_version(include: Path) -> str:
    cfg = include / "sundials" / "sundials_config.h"
    if cfg.is_file():
        for line in cfg.read_text(errors="replace").splitlines():
            if line.startswith("#define SUNDIALS_VERSION "):
                return line.split()[-1].strip('"')
    return "?"


def _fetch(dest: Path) -> None:
    """apt-get download the package for the headers; compile the archive from the release source
    (else take the package's); write both into dest with SOURCE.txt saying which."""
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
        why_not = _optimised_archive(part / "include", tmp, part / "lib" / ARCHIVE)
        if why_not is None:
            how = (f"{ARCHIVE}: compiled with {' '.join(SOURCE_CFLAGS)} from {SOURCE_URL.rsplit('/', 1)[-1]} "
                   f"(sha256 {SOURCE_SHA256})\nheaders: {debs[0].name} (apt-get download {PACKAGE}; dpkg -x)\n")
        else:
            print(f"SUNDIALS: the optimised archive could not be built ({why_not}); using the package's "
                  f"own {ARCHIVE} (built -O0: CVODE's work about 1.5x dearer, results the same)", file=sys.stderr)
            shutil.copy2(found.archive, part / "lib" / ARCHIVE)
            how = (f"{ARCHIVE} and headers: {debs[0].name} (apt-get download {PACKAGE}; dpkg -x)\n"
                   f"not compiled from source: {why_not}\n")
        (part / "SOURCE.txt").write_text(f"{RECIPE}\n{how}SUNDIALS is BSD-3-Clause: https://github.com/LLNL/sundials\n")
        shutil.rmtree(dest, ignore_errors=True)
        part.rename(dest)


def _current(cache: Path) -> bool:
    """The cache was made by this recipe (SOURCE.txt's first line)."""
    stamp = cache / "SOURCE.txt"
    return stamp.is_file() and stamp.read_text(errors="replace").splitlines()[:1] == [RECIPE]


def archive_digest() -> str:
    """SHA-256 of the CVODE archive the FMUs link (part of their build key; fetched if missing)."""
    archive = locate().archive
    return _digest(str(archive), archive.stat().st_mtime_ns)


@functools.lru_cache(maxsize=4)
def _digest(path: str, mtime_ns: int) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


@contextlib.contextmanager
def _fetch_lock():
    """One fetch at a time (parallel FMU builds may all find the cache missing or stale)."""
    CACHE.parent.mkdir(parents=True, exist_ok=True)
    with open(CACHE.parent / ".sundials.lock", "w") as fh:
        fcntl.flock(fh, fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(fh, fcntl.LOCK_UN)


def locate(fetch: bool = True) -> Sundials:
    """CVODE's headers and static archive: LG_SUNDIALS_DIR, else build/sundials/ (fetched once)."""
    env = os.environ.get("LG_SUNDIALS_DIR")
    if env:
        found = _find(Path(env))
        if found is None:
            raise SundialsError(f"LG_SUNDIALS_DIR={env} has no include/cvode/cvode.h and lib/{ARCHIVE}")
        return found
    found = _find(CACHE)
    if fetch and (found is None or not _current(CACHE)):
        with _fetch_lock():
            if _find(CACHE) is None or not _current(CACHE):
                _fetch(CACHE)
        found = _find(CACHE)
    if found is None:
        raise SundialsError(f"SUNDIALS CVODE not found under {CACHE}")
    return found


if __name__ == "__main__":  # make setup: fetch once
    s = locate()
    print(f"SUNDIALS {s.version}: {s.archive}")
