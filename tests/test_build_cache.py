"""The code cache of the FMU build (landinggear.fmu.codecache): one rumoca compile per model and source
state, shared by the FMI 2.0 and 3.0 FMUs and by later builds; a change of a source file compiles again;
an FMU built from the cache is the FMU a fresh build gives."""

from __future__ import annotations

import zipfile
from pathlib import Path

import pytest

pytest.importorskip("rumoca")

from landinggear import build  # noqa: E402
from landinggear.fmu import RUMOCA_RENDERS, codecache  # noqa: E402

LIB = '''package TinyLib "a tiny library next to the model"
  function decay "rate of an exponential decay"
    input Real x;
    input Real k;
    output Real r;
  algorithm
    r := -k*x;
  end decay;
end TinyLib;
'''
MODEL = '''model Tiny "exponential decay"
  parameter Real k = 2 "rate";
  Real x(start = 1, fixed = true);
  output Real y;
equation
  der(x) = TinyLib.decay(x, k);
  y = 3*x;
end Tiny;
'''


@pytest.fixture
def tiny(tmp_path, monkeypatch):
    """A model file and a library file in one directory; the cache in a folder of its own."""
    src = tmp_path / "src"
    src.mkdir()
    (src / "TinyLib.mo").write_text(LIB)
    (src / "Tiny.mo").write_text(MODEL)
    monkeypatch.setenv(codecache.ENV, str(tmp_path / "cache"))
    codecache._MEMO.clear()
    return src / "Tiny.mo", tmp_path


def _build(file, out, fmi=2, **kw):
    """(FMU path, rumoca lowerings this build did)."""
    before = RUMOCA_RENDERS[0]
    path = build.build_fmu("Tiny", out_dir=out, file=file, compiler="rumoca", opt="-O0", fmi=fmi, **kw)
    return path, RUMOCA_RENDERS[0] - before


def _members(fmu: Path) -> dict[str, bytes]:
    with zipfile.ZipFile(fmu) as z:
        return {n: z.read(n) for n in z.namelist()}


def _start_of_k(fmu: Path) -> str:
    md = _members(fmu)["modelDescription.xml"].decode()
    at = md.index('name="k"')
    return md[at:md.index("/>", at)]


def test_fmi2_and_fmi3_share_one_compile_and_a_rebuild_does_none(tiny):
    file, tmp = tiny
    _, n2 = _build(file, tmp / "a", fmi=2)
    _, n3 = _build(file, tmp / "a", fmi=3)
    assert n2 >= 1 and n3 == 0
    assert len(list((tmp / "cache").glob("Tiny-*.pkl"))) == 1
    # fmus/ removed, the cache kept: the FMUs are built again (gcc) without rumoca
    codecache._MEMO.clear()
    _, again = _build(file, tmp / "b", fmi=2)
    assert again == 0 and (tmp / "b" / "Tiny.fmu").exists()


def test_a_changed_source_file_compiles_again(tiny):
    file, tmp = tiny
    fmu, n = _build(file, tmp / "a")
    assert n >= 1 and 'start="2' in _start_of_k(fmu)
    # the model file: the new default reaches the FMU
    file.write_text(MODEL.replace("parameter Real k = 2", "parameter Real k = 5"))
    fmu, n = _build(file, tmp / "a")
    assert n >= 1 and 'start="5' in _start_of_k(fmu)
    # another file of the directory (the library the model calls): compiled again too
    lib = file.parent / "TinyLib.mo"
    lib.write_text(LIB.replace("r := -k*x;", "r := -k*x*x;"))
    _, n = _build(file, tmp / "a")
    assert n >= 1
    assert len(list((tmp / "cache").glob("Tiny-*.pkl"))) == 3  # three source states, three entries


def test_the_key_follows_the_sources_rumoca_and_the_generator(tiny, monkeypatch):
    file, _ = tiny
    k0 = codecache.key("Tiny", file)
    assert codecache.key("Tiny", file) == k0
    assert codecache.key("Tiny", file, {"k": 3.0}) != k0  # a variant
    monkeypatch.setattr(codecache, "generator_hash", lambda: "another generator")
    assert codecache.key("Tiny", file) != k0
    monkeypatch.undo()
    import rumoca

    monkeypatch.setattr(rumoca, "version", lambda: "0.0.0-other")
    assert codecache.key("Tiny", file) != k0


def test_fmu_from_the_cache_equals_a_fresh_build(tiny, monkeypatch):
    file, tmp = tiny
    _build(file, tmp / "warm")  # fills the cache
    codecache._MEMO.clear()
    cached, n = _build(file, tmp / "cached")
    assert n == 0
    monkeypatch.setenv(codecache.ENV, "off")
    fresh, n = _build(file, tmp / "fresh")
    assert n >= 1
    a, b = _members(cached), _members(fresh)
    assert sorted(a) == sorted(b)
    strip = lambda xml: b"".join(x for x in xml.split(b" ") if not x.startswith(b"generationDateAndTime="))  # noqa: E731
    assert strip(a.pop("modelDescription.xml")) == strip(b.pop("modelDescription.xml"))
    assert a == b  # model.c, the runtime, the structural table and the binary, byte for byte


def test_forced_build_compiles_again(tiny):
    file, tmp = tiny
    _build(file, tmp / "a")
    _, n = _build(file, tmp / "a", force=True)
    assert n >= 1
