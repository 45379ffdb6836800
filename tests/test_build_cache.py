"""The code cache of the FMU build (landinggear.fmu.codecache): one rumoca compile per model and source
state, shared by the FMI 2.0 and 3.0 FMUs and by later builds; a change of a source file compiles again;
an FMU built from the cache is the FMU a fresh build gives."""

from __future__ import annotations

import zipfile
from pathlib import Path

import pytest

pytest.importorskip("rumoca")

from landinggear import build  # noqa: E402
from landinggear.fmu import RUMOCA_RENDERS, codecache, sourcedeps  # noqa: E402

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


# ---- per-model dependency sets (fmu.sourcedeps) ------------------------------------------------

OTHER = '''package Other "a library next to the model that Tiny does not use"
  function grow "rate of an exponential growth"
    input Real x;
    output Real r;
  algorithm
    r := x;
  end grow;
end Other;
'''


def test_editing_a_file_the_model_does_not_use_keeps_its_entry(tiny):
    file, tmp = tiny
    other = file.parent / "Other.mo"
    other.write_text(OTHER)
    _, n = _build(file, tmp / "a")
    assert n >= 1
    k0 = codecache.key("Tiny", file)
    # Other.mo is on the model's library path, but no class of it is named by Tiny or TinyLib
    other.write_text(OTHER.replace("r := x;", "r := 2*x;"))
    assert codecache.key("Tiny", file) == k0
    codecache._MEMO.clear()
    _, n = _build(file, tmp / "a")
    assert n == 0
    assert len(list((tmp / "cache").glob("Tiny-*.pkl"))) == 1
    # TinyLib.mo declares TinyLib, which Tiny.mo names: its edit compiles again
    (file.parent / "TinyLib.mo").write_text(LIB.replace("r := -k*x;", "r := -2*k*x;"))
    assert codecache.key("Tiny", file) != k0
    _, n = _build(file, tmp / "a")
    assert n >= 1


def test_a_class_appearing_under_a_name_the_model_uses_changes_the_key(tiny):
    """A new top-level class ``decay`` next to the model could change what ``TinyLib.decay`` or a
    plain ``decay`` resolves to: the set follows names, so the new file joins it."""
    file, _ = tiny
    k0 = codecache.key("Tiny", file)
    (file.parent / "decay.mo").write_text('function decay\n  input Real x;\n  input Real k;\n  output Real r;\n'
                                          'algorithm\n  r := 0;\nend decay;\n')
    assert codecache.key("Tiny", file) != k0
    (file.parent / "Unrelated.mo").write_text("model Unrelated\n  Real y = 1;\nend Unrelated;\n")
    k1 = codecache.key("Tiny", file)
    (file.parent / "Unrelated.mo").write_text("model Unrelated\n  Real y = 2;\nend Unrelated;\n")
    assert codecache.key("Tiny", file) == k1


def test_without_a_dependency_set_every_source_counts(tiny, monkeypatch):
    file, _ = tiny
    other = file.parent / "Other.mo"
    other.write_text(OTHER)
    monkeypatch.setattr(sourcedeps, "dependencies", lambda model, file=None: None)
    k0 = codecache.key("Tiny", file)
    other.write_text(OTHER.replace("r := x;", "r := 2*x;"))
    assert codecache.key("Tiny", file) != k0
    monkeypatch.undo()
    # a library model that no file declares has no set either: the whole library counts
    assert sourcedeps.dependencies("LandingGear.NoSuchModel") is None
    assert sourcedeps.dependencies("LandingGear.Examples.DropTest") is not None


@pytest.fixture
def library_copy(tmp_path, monkeypatch):
    """The library copied to a folder of its own, which the build reads instead of modelica/."""
    import shutil

    from landinggear import library

    root = tmp_path / "modelica"
    shutil.copytree(library.MODELICA_ROOT, root, ignore=shutil.ignore_patterns("__pycache__"))
    monkeypatch.setattr(library, "MODELICA_ROOT", root)
    monkeypatch.setattr(library, "LIBRARY_DIR", root / "LandingGear")
    return root / "LandingGear"


def _labels(model):
    return {label for label, _ in sourcedeps.dependencies(model)}


def test_a_library_model_keeps_its_key_when_a_component_it_does_not_use_changes(library_copy):
    drop = "LandingGear.Examples.DropTest"
    labels = _labels(drop)
    # the model, the classes it instantiates and their packages (Examples/DropTest.mo: a strut,
    # the tyre's load-deflection law, sprung and unsprung masses, Units)
    for f in ("Examples/DropTest.mo", "Examples/DropTestData.mo", "Examples/package.mo", "package.mo",
              "ShockAbsorbers/OleoPneumaticStrut.mo", "Tyres/Vertical.mo", "Airframe/Vertical.mo", "Units.mo"):
        assert "lib:LandingGear/" + f in labels, f
    # not the brakes, the steering or the test models
    for f in ("Brakes/MultiDiscBrake.mo", "Steering.mo", "Tests/Hybrid.mo", "BrakeHydraulics/ServoValve.mo"):
        assert "lib:LandingGear/" + f not in labels, f
    d0 = codecache.sources_digest(drop)
    brake = library_copy / "Brakes" / "MultiDiscBrake.mo"
    brake.write_text(brake.read_text().replace("end MultiDiscBrake;", "  Real unused = 0;\nend MultiDiscBrake;"))
    assert codecache.sources_digest(drop) == d0
    strut = library_copy / "ShockAbsorbers" / "OleoPneumaticStrut.mo"
    strut.write_text(strut.read_text() + "\n")
    assert codecache.sources_digest(drop) != d0


def test_a_class_that_would_shadow_a_name_of_the_model_changes_its_key(library_copy):
    """DropTest (within LandingGear.Examples) names LandingGear.ShockAbsorbers.OleoPneumaticStrut:
    a class LandingGear.Examples.LandingGear would be found first (inner scopes first, MLS 5.3.1)
    and take that name over; its file joins the set. A class of the same name in a package the
    lookup does not pass through does not."""
    drop = "LandingGear.Examples.DropTest"
    d0 = codecache.sources_digest(drop)
    (library_copy / "Brakes" / "LandingGear.mo").write_text("within LandingGear.Brakes;\npackage LandingGear\n"
                                                            "end LandingGear;\n")
    assert codecache.sources_digest(drop) == d0
    (library_copy / "Examples" / "LandingGear.mo").write_text("within LandingGear.Examples;\npackage LandingGear\n"
                                                              "end LandingGear;\n")
    assert "lib:LandingGear/Examples/LandingGear.mo" in _labels(drop)
    assert codecache.sources_digest(drop) != d0


def test_every_file_the_build_reads_is_in_the_set():
    """Against the build's own resolution: the files of the classes fmu.algorithms finds a model
    uses (components, extends, redeclared choices), and for a few models the files rumoca compiled
    (each source of the IR matches a file of the set)."""
    from landinggear import library
    from landinggear.fmu import algorithms, make_locator, render_ir

    classes = library.parsed_classes()
    models = library.models("LandingGear.Examples") + library.models("LandingGear.Tests")
    sizes = []
    for model in models:
        deps = set(sourcedeps.dependency_files(model))
        used = {classes[c].file for c in algorithms._used_classes(classes, model) if c in classes}
        assert used <= deps, (model, sorted(map(str, used - deps)))
        sizes.append(len(deps))
    n_all = len(sourcedeps.library_sources())
    assert max(sizes) < n_all / 2  # (7 to 76 of 281 files)
    for model in ("LandingGear.Examples.DropTest", "LandingGear.Examples.AntiSkidLanding",
                  "LandingGear.Tests.Hybrid.BouncingBall"):
        deps = [f for f in sourcedeps.dependency_files(model) if f.suffix == ".mo"]
        ir = render_ir(library.load(model))
        locate = make_locator(ir, None, deps)
        spans = [(v.get("declaration") or {}).get("span") for v in ir["dae"]["variables"]]
        spans += [(f.get("declaration") or {}).get("span") for f in ir["dae"].get("functions", []) or []]
        for sp in filter(None, spans):
            assert locate(sp).startswith("modelica/"), (model, sp)  # found among the set's files


def test_the_scans_kept_between_processes_give_the_same_set(tiny, monkeypatch):
    """The per-file scans are kept next to the cache, keyed by file content: a new process (an empty
    memo in memory) reads them instead of scanning again and finds the same set; a damaged file is
    scanned again."""
    file, _ = tiny
    monkeypatch.setattr(sourcedeps, "_INFO", {})
    first = sourcedeps.dependencies("Tiny", file)
    memo = sourcedeps._memo_file()
    assert memo is not None and memo.exists()
    monkeypatch.setattr(sourcedeps, "_INFO", {})
    scanned = sourcedeps._SCANNED[0]
    assert sourcedeps.dependencies("Tiny", file) == first
    assert sourcedeps._SCANNED[0] == scanned  # nothing scanned again
    memo.write_bytes(b"not a pickle")
    monkeypatch.setattr(sourcedeps, "_INFO", {})
    assert sourcedeps.dependencies("Tiny", file) == first
    assert sourcedeps._SCANNED[0] > scanned
