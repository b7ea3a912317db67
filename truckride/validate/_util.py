"""Small helpers shared by the check modules (data files, figures, module availability, sine fits)."""

from __future__ import annotations

import importlib
from pathlib import Path

import numpy as np

from truckride import data as _data
from truckride.validate.core import NotAvailable

__all__ = ["DATA_DIR", "data_path", "data_rows", "require_module", "plt", "sine_amplitude"]

#: Reference data shipped inside the package (``truckride/data``; each file names its source in its header).
DATA_DIR = Path(str(_data.path("README.md"))).parent


def data_path(name: str) -> Path:
    """Path of the shipped reference file ``name`` (:mod:`truckride.data`).

    A file missing from the package is a broken installation, not a missing feature: the
    FileNotFoundError propagates and the runner reports the check as failed.
    """
    return _data.path(name)


def data_rows(name: str) -> list[dict]:
    """Rows of a shipped reference CSV (``#`` comment lines skipped), as dicts of strings."""
    return _data.rows(name)


def require_module(name: str, why: str):
    """Import ``name`` or raise :class:`NotAvailable` saying what is missing and why it matters."""
    try:
        return importlib.import_module(name)
    except ModuleNotFoundError as exc:
        if exc.name and (name == exc.name or name.startswith(exc.name + ".")):
            raise NotAvailable(f"{name} is not in the code base yet ({why})") from None
        raise


def plt():
    """matplotlib.pyplot on the Agg back-end (no display needed)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as _plt

    return _plt


def sine_amplitude(y, t, f: float, t0: float) -> float:
    """Amplitude of the ``f`` [Hz] component of ``y`` over ``t >= t0`` [s] (units of ``y``).

    Least-squares fit of ``a sin(2πft) + b cos(2πft)`` to the samples after ``t0`` (past the
    transient), returning ``hypot(a, b)``: the steady-state sine response of a linear system
    driven at ``f``, exact for a pure sine and insensitive to the window length.
    """
    m = t >= t0
    basis = np.column_stack([np.sin(2 * np.pi * f * t[m]), np.cos(2 * np.pi * f * t[m])])
    c, *_ = np.linalg.lstsq(basis, y[m], rcond=None)
    return float(np.hypot(*c))
