"""numba's cache of a kernel follows the modules it inlines (truckride._jit.refresh_cache)."""

from truckride._jit import refresh_cache


def test_a_kernels_cache_is_dropped_when_a_module_it_inlines_changes(tmp_path):
    mod, dep = tmp_path / "engine.py", tmp_path / "laws.py"
    mod.write_text("x = 1\n")
    dep.write_text("def law(): return 1\n")
    cache = tmp_path / "__pycache__"
    cache.mkdir()
    entry, other = cache / "engine.kernel-10.py311.nbi", cache / "laws.law-1.py311.nbi"
    entry.write_text("cached")
    other.write_text("cached")
    assert refresh_cache(str(mod), [str(dep)])  # no fingerprint yet: dropped, fingerprint kept
    assert not entry.exists() and other.exists()
    entry.write_text("cached again")
    assert not refresh_cache(str(mod), [str(dep)]) and entry.exists()  # same sources: kept
    dep.write_text("def law(): return 2\n")
    assert refresh_cache(str(mod), [str(dep)]) and not entry.exists()  # the law changed: dropped
    assert other.exists()  # the dependency's own cache is numba's to judge
