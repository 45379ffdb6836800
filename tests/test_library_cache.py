"""library.parsed_classes keeps the parsed library on disk per library stamp and parser source:
the cached classes are those a fresh parse gives, and a damaged cache file is parsed again."""

from __future__ import annotations

from landinggear import library, mosource


def test_cached_classes_are_a_fresh_parse(tmp_path, monkeypatch):
    monkeypatch.setattr(library, "PARSE_CACHE", tmp_path)
    monkeypatch.setattr(library, "_PARSED", {})
    first = library.parsed_classes()
    files = list(tmp_path.glob("classes-*.pickle"))
    assert len(files) == 1
    monkeypatch.setattr(library, "_PARSED", {})
    monkeypatch.setattr(mosource, "parse_library", lambda root: (_ for _ in ()).throw(AssertionError("parsed again")))
    cached = library.parsed_classes()
    assert cached == first and len(cached) > 300
    assert list(cached["LandingGear.Tests.Harness.Surface"].enumeration) == ["dry", "wet", "ice"]


def test_a_damaged_cache_is_parsed_again(tmp_path, monkeypatch):
    monkeypatch.setattr(library, "PARSE_CACHE", tmp_path)
    monkeypatch.setattr(library, "_PARSED", {})
    fresh = library.parsed_classes()
    path = next(tmp_path.glob("classes-*.pickle"))
    path.write_bytes(b"\x80\x05 cut")
    monkeypatch.setattr(library, "_PARSED", {})
    assert library.parsed_classes() == fresh
