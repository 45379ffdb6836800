"""How build/sundials/ gets its CVODE archive (landinggear.fmu.sundials).

- The archive is compiled with -O2 from the release source that Debian's headers configure: the
  source tarball is checked against its pinned SHA-256, and headers of another release are not
  mixed with it.
- A cache made by an older recipe (the package's -O0 archive) is made again; a new archive
  changes the FMUs' build key, so no FMU keeps linking the old one.
- The archive in the cache is optimised code: its N_VLinearSum_Serial keeps its arguments in
  registers (at -O0 every argument is stored to the stack frame first).
"""

from __future__ import annotations

import shutil
import subprocess

import pytest

from landinggear import build
from landinggear.fmu import sundials


def test_source_with_another_checksum_is_refused(tmp_path, monkeypatch):
    fake = tmp_path / "sundials.tar.xz"
    fake.write_bytes(b"not the release")
    monkeypatch.setenv("LG_SUNDIALS_SOURCE_URL", fake.as_uri())
    dl = tmp_path / "dl"
    dl.mkdir()
    with pytest.raises(sundials.SundialsError, match=sundials.SOURCE_SHA256):
        sundials._download_source(dl)


def test_headers_of_another_release_keep_the_package_archive(tmp_path, monkeypatch):
    inc = tmp_path / "include" / "sundials"
    inc.mkdir(parents=True)
    (inc / "sundials_config.h").write_text('#define SUNDIALS_VERSION "7.1.0"\n')

    def no_download(_):
        raise AssertionError("the source of another release must not be fetched")

    monkeypatch.setattr(sundials, "_download_source", no_download)
    why = sundials._optimised_archive(tmp_path / "include", tmp_path, tmp_path / "lib.a")
    assert why is not None and "7.1.0" in why and sundials.SOURCE_VERSION in why
    assert not (tmp_path / "lib.a").exists()


def test_cache_of_an_older_recipe_is_made_again(tmp_path, monkeypatch):
    cache = tmp_path / "sundials"
    (cache / "include" / "cvode").mkdir(parents=True)
    (cache / "include" / "cvode" / "cvode.h").write_text("")
    (cache / "lib").mkdir()
    (cache / "lib" / sundials.ARCHIVE).write_bytes(b"!<arch>\n")
    (cache / "SOURCE.txt").write_text("libsundials-dev_6.4.1+dfsg1-3_amd64.deb (apt-get download; dpkg -x)\n")
    fetched = []
    monkeypatch.delenv("LG_SUNDIALS_DIR", raising=False)
    monkeypatch.setattr(sundials, "CACHE", cache)
    monkeypatch.setattr(sundials, "_fetch", lambda dest: fetched.append(dest))
    sundials.locate()
    assert fetched == [cache]
    (cache / "SOURCE.txt").write_text(sundials.RECIPE + "\n")
    sundials.locate()
    assert fetched == [cache]  # current: not fetched again


def test_a_new_archive_changes_the_build_key(monkeypatch):
    model = "LandingGear.Tests.Hybrid.BouncingBall"
    monkeypatch.setattr(sundials, "archive_digest", lambda: "a" * 64)
    first = build.source_hash(model, None, "rumoca", "-O2")
    monkeypatch.setattr(sundials, "archive_digest", lambda: "b" * 64)
    assert build.source_hash(model, None, "rumoca", "-O2") != first


def _linear_sum_disassembly(archive, tmp_path) -> str:
    subprocess.run(["ar", "x", str(archive), "nvector_serial.c.o"], cwd=tmp_path, check=True)
    out = subprocess.run(["objdump", "-d", "--no-show-raw-insn", "nvector_serial.c.o"], cwd=tmp_path,
                         capture_output=True, text=True, check=True).stdout
    body = out.split("<N_VLinearSum_Serial>:", 1)[1]
    return body.split("\n\n", 1)[0]


def test_cached_archive_is_optimised(tmp_path):
    if shutil.which("objdump") is None or shutil.which("ar") is None:
        pytest.skip("binutils (ar, objdump) not on PATH")
    sun = sundials.locate()
    stamp = sun.archive.parent.parent / "SOURCE.txt"
    if not stamp.is_file() or "compiled with -O2" not in stamp.read_text():
        pytest.skip(f"the archive in use is not compiled here ({stamp.read_text().strip() if stamp.is_file() else sun.archive})")
    code = _linear_sum_disassembly(sun.archive, tmp_path)
    # -O0 opens with: push %rbp; mov %rsp,%rbp; movsd %xmm0,-0x58(%rbp); mov %rdi,-0x60(%rbp); ...
    spills = [ln for ln in code.splitlines()[:12] if "(%rbp)" in ln and ("%rdi" in ln or "%xmm0" in ln)]
    assert not spills, "N_VLinearSum_Serial stores its arguments to the stack (unoptimised):\n" + "\n".join(spills)
