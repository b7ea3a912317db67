"""One campaign run: a resolved spec in, one store row (and its signals, if asked) out.

:func:`execute` is the serial path of every backend (:mod:`truckride.experiments.runner`) and the
fallback of a batch group (:mod:`truckride.experiments.batching`); :func:`row` turns a run's
metrics, or its ``status``/``error``, into the row the result store keeps, so both paths write the
same columns.  A failing run is a row, never an exception: :func:`one_line` is its message.
"""

from __future__ import annotations

import io
import json
import os
import socket
import time

from truckride.errors import InputError, UnstableSimulationError

__all__ = ["execute", "row", "one_line"]


def one_line(exc: BaseException) -> str:
    """The first line of an exception's message (with its type, but for InputError and
    UnstableSimulationError, whose messages already say what went wrong)."""
    msg = str(exc).strip().splitlines()[0] if str(exc).strip() else ""
    if isinstance(exc, InputError | UnstableSimulationError):
        return msg or type(exc).__name__
    return f"{type(exc).__name__}: {msg}" if msg else type(exc).__name__


def execute(canonical: str, want_signals: bool = False) -> tuple[dict, bytes | None]:
    """Run one resolved spec (its canonical JSON) and return its store row and, if asked, its
    signals as NPZ bytes (``t`` and every channel, as ``truckride drive --out`` writes them).

    Never raises for a failing run: the row's ``status`` is ``ok``, ``failed`` or ``unstable``
    and ``error`` its one-line message.
    """
    from truckride.experiments.models import get_model, param_space

    t0 = time.perf_counter()
    spec = json.loads(canonical)
    try:
        model = get_model(spec["model"])
        params = param_space(spec["model"], spec["params"], spec.get("params_sha256")).apply(spec["overrides"])
        metrics, sig = model.evaluate(spec, params, want_signals)
    except UnstableSimulationError as exc:
        return row({"status": "unstable", "error": one_line(exc)}, None, time.perf_counter() - t0)
    except Exception as exc:  # noqa: BLE001 - a failing run is a row, not the end of the campaign
        return row({"status": "failed", "error": one_line(exc)}, None, time.perf_counter() - t0)
    return row(metrics, sig, time.perf_counter() - t0)


def row(metrics: dict, sig, wall_s: float) -> tuple[dict, bytes | None]:
    """A store row (and NPZ bytes of ``sig``) from a run's metrics, or from ``status``/``error``."""
    import numpy as np

    from truckride import __version__

    out = {"status": "ok", "error": None}
    out.update(metrics)
    blob = None
    if sig is not None:
        buf = io.BytesIO()
        np.savez(buf, t=sig.t, **sig.channels)
        blob = buf.getvalue()
    out["wall_s"] = wall_s
    out["truckride_version"] = __version__
    out["warnings"] = [str(w) for w in out.get("warnings") or []]
    out["worker"] = f"{socket.gethostname()}:{os.getpid()}"
    return out, blob
