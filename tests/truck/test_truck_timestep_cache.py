"""The time-step choice: cached by the model-structure key, computed on private models."""

from __future__ import annotations

import dataclasses

import pytest

from truckride.params import load_params
from truckride.truck import timestep as ts
from truckride.truck.options import BuildOptions, compiled_structure_key, structure_key

P = load_params("realistic")


def test_structure_key_ignores_only_the_step():
    a = structure_key(P, BuildOptions(), 1e-3)
    assert a == structure_key(P, BuildOptions(timestep=5e-4), 1e-3) == structure_key(P, None, 1e-3)
    assert hash(a) == hash(structure_key(P, BuildOptions(timestep=2.5e-4), 1e-3))
    assert a != structure_key(P, BuildOptions(n_segments=12), 1e-3)
    assert a != structure_key(P, BuildOptions(), 2e-3)
    assert a != structure_key(load_params("thesis"), BuildOptions(), 1e-3)


def test_the_cache_holds_choices_not_models():
    c = ts.choose_timestep(P, BuildOptions(), 1e-3)
    assert ts.choose_timestep(P, BuildOptions(timestep=5e-4), 1e-3) is c  # one key, one entry
    # lru_cache keeps keys and results only: parameters, options, floats, TimestepChoice
    assert isinstance(c, ts.TimestepChoice)
    params, opt, period = structure_key(P, BuildOptions(), 1e-3)
    assert opt.timestep is None and period == 1e-3 and params is P
    assert not any(isinstance(getattr(ts, n), ts._Linearised) for n in dir(ts))


def test_eigenvalues_leave_the_model_step_alone():
    m, d = ts.linear_truck(P, BuildOptions())
    before = m.opt.timestep
    r = ts.spectral_radius(m, d, 7e-4)
    assert m.opt.timestep == before
    assert r == pytest.approx(ts.spectral_radius(m, d, 7e-4), rel=0, abs=0)  # a copy each time, same map


def test_studies_share_the_timestep_functions():
    from truckride.truck import studies

    assert studies.one_step_eigenvalues is ts.one_step_eigenvalues
    assert studies.spectral_radius is ts.spectral_radius


def test_compiled_structure_key():
    class M:  # a model's sizes
        nq, nv, nu, na, nsensordata, nbody, njnt, ntendon = 1, 2, 3, 0, 5, 6, 7, 8

    k = compiled_structure_key(M, ["a", "b"], 2, 1e-3)
    assert k == ((1, 2, 3, 0, 5, 6, 7, 8), ("a", "b"), 2, 1e-3)
    assert k != compiled_structure_key(M, ["a", "b"], 4, 1e-3)
    assert dataclasses.is_dataclass(BuildOptions)
