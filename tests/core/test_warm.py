"""The numba warm-up of ``make setup`` (``python -m truckride._warm``): what it covers, how it fails."""

import pytest

from truckride import _warm


def test_every_variant_is_listed():
    from truckride.control import controller_names
    from truckride.truck.setup import TIRE_MODELS

    names = [n for n, _ in _warm.cases()]
    assert len(names) == len(set(names))
    for t in TIRE_MODELS:
        assert f"drive realistic tire={t}" in names
    for c in controller_names():
        assert c == "passive" or f"drive realistic controller={c}" in names
    assert {"drive realistic leaf=tendon", "drive thesis (default)", "batch realistic passive",
            "batch realistic controller=skyhook", "fancher_series"} <= set(names)


def test_a_failing_variant_is_reported_not_raised(monkeypatch):
    def bad():
        raise RuntimeError("no such kernel\nsecond line")

    monkeypatch.setattr(_warm, "cases", lambda: [("bad", bad), ("good", lambda: None)])
    rows = _warm.warm(out=None)
    assert [(n, e) for n, _, e in rows] == [("bad", "RuntimeError: no such kernel"), ("good", None)]
    assert _warm.main(["--quiet"]) == 0
    with pytest.raises(RuntimeError):
        _warm.warm(strict=True, out=None)
