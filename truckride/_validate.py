"""Small input checks shared by every module: each raises :class:`InputError` with one line
that names the value and what is allowed."""

from __future__ import annotations

import math
from collections.abc import Iterable

import numpy as np

from truckride.errors import InputError

__all__ = ["positive", "non_negative", "in_range", "choice", "finite_array", "positive_int"]


def _fmt(value) -> str:
    return f"{value!r}" if isinstance(value, str) else f"{value:g}" if isinstance(value, float) else str(value)


def positive(name: str, value, unit: str = "") -> float:
    """Return ``float(value)`` if finite and > 0, else raise InputError."""
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise InputError(f"{name} must be a number > 0{' ' + unit if unit else ''}, got {value!r}") from None
    if not math.isfinite(v) or v <= 0:
        raise InputError(f"{name} must be a finite number > 0{' ' + unit if unit else ''}, got {_fmt(v)}")
    return v


def non_negative(name: str, value, unit: str = "") -> float:
    """Return ``float(value)`` if finite and >= 0, else raise InputError."""
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise InputError(f"{name} must be a number >= 0{' ' + unit if unit else ''}, got {value!r}") from None
    if not math.isfinite(v) or v < 0:
        raise InputError(f"{name} must be a finite number >= 0{' ' + unit if unit else ''}, got {_fmt(v)}")
    return v


def in_range(name: str, value, lo: float, hi: float, unit: str = "", *, closed: bool = True) -> float:
    """Return ``float(value)`` if inside [lo, hi] (or (lo, hi) when ``closed`` is False)."""
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise InputError(f"{name} must be a number in [{lo:g}, {hi:g}] {unit}".rstrip() + f", got {value!r}") from None
    ok = (lo <= v <= hi) if closed else (lo < v < hi)
    if not math.isfinite(v) or not ok:
        br = ("[", "]") if closed else ("(", ")")
        raise InputError(
            f"{name} must be in {br[0]}{lo:g}, {hi:g}{br[1]}{' ' + unit if unit else ''}, got {_fmt(v)}"
        )
    return v


def positive_int(name: str, value) -> int:
    """Return ``value`` if it is an integer >= 1 (a count: threads, workers, environments; a bool is
    not one), else raise InputError ``<name> must be an integer >= 1, got <value>``."""
    if isinstance(value, bool) or not isinstance(value, int) or value < 1:
        raise InputError(f"{name} must be an integer >= 1, got {value!r}")
    return int(value)


def choice(name: str, value: str, allowed: Iterable[str]) -> str:
    """Return ``value`` if it is one of ``allowed``, else raise InputError listing them."""
    allowed = list(allowed)
    if value not in allowed:
        raise InputError(f"unknown {name} {value!r}; allowed: {', '.join(map(str, allowed))}")
    return value


def finite_array(name: str, values, *, ndim: int | None = None, min_len: int = 1) -> np.ndarray:
    """Return ``values`` as a float array; raise InputError if empty, wrong rank, NaN or inf."""
    try:
        a = np.asarray(values, dtype=float)
    except (TypeError, ValueError):
        raise InputError(f"{name} must be numeric") from None
    if ndim is not None and a.ndim != ndim:
        raise InputError(f"{name} must be {ndim}-dimensional, got shape {a.shape}")
    n = a.shape[0] if a.ndim else 0
    if n < min_len:
        raise InputError(f"{name} must have at least {min_len} samples, got {n}")
    bad = ~np.isfinite(a)
    if bad.any():
        idx = np.argwhere(bad)[0]
        where = idx[0] if len(idx) == 1 else tuple(int(i) for i in idx)
        raise InputError(f"{name} has a non-finite sample ({a[tuple(idx)]}) at index {where}; all samples must be finite")
    return a
