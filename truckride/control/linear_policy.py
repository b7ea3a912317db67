"""A small learned semi-active policy: a linear force law in the ECU's sensor signals, clipped.

The law and its file format only; the truck plugin that runs it at each corner is
:class:`truckride.truck.semi_active.PolicyPlugin` (:func:`~truckride.truck.semi_active.policy_plugin`).

Per corner ``c`` of axle ``a``, from the sensor model's outputs (:data:`FEATURES`, extension
positive, each scaled to a velocity [m/s] so one gain scale fits all):

    f = (body_acc/ω_b, wheel_acc/ω_w, defl·ω_b, v_rel, body_vel, wheel_vel)
    F* = c_s,a (v_rel + θ_a · f)                               desired damper tension [N]
    c* = F* v_rel / (v_rel² + ε²)                             the coefficient that would give it
    u  = clip((c* − c_min,a) / (c_max,a − c_min,a), 0, 1)      the normalised command

with ω_b = 2π·1.5 rad/s (body modes), ω_w = 2π·10 rad/s (wheel hop), ε = 1 mm/s.  θ = 0 is the
passive damper (up to the ε regularisation near v_rel = 0); a continuous skyhook is
``θ_body_vel = c_sky/c_s``, a clipped linear state feedback any θ — the policy is the family of
"clipped-optimal" laws (Karnopp 1974; Tseng & Hedrick 1994) with gains learned on the truck.
The semi-active projection (c* → [c_min, c_max]) keeps the constraint by construction.

Files are JSON (plain numbers, never pickle): ``format``, ``version``, ``features``, ``axles``,
``theta`` (n_axles × n_features), ``damper``, ``params`` (name), ``training`` (what made it).
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np

from truckride.errors import InputError

__all__ = ["FEATURES", "POLICY_DAMPERS", "LinearPolicy", "act_in_env", "FORMAT"]

#: Damper models a normalised command maps onto (the envelope a policy is trained for).
POLICY_DAMPERS = ("ideal", "spencer", "boucwen")
FORMAT = "truckride-linear-policy"
FEATURES = ("body_acc", "wheel_acc", "defl", "v_rel", "body_vel", "wheel_vel")
_SCALE = np.array([1 / (2 * math.pi * 1.5), 1 / (2 * math.pi * 10.0), 2 * math.pi * 1.5, 1.0, 1.0, 1.0])
_EPS = 1e-3  # [m/s] regularises c* = F*/v_rel at the velocity reversals
#: keys of a policy file (:meth:`LinearPolicy.to_dict`)
_KEYS = ("format", "version", "features", "axles", "theta", "damper", "params", "feature_scale", "epsilon_m_per_s",
         "training")


def _short(v, n: int = 60) -> str:
    """``repr(v)``, cut to ``n`` characters (a policy file may hold anything)."""
    r = repr(v)
    return r if len(r) <= n else r[:n - 3] + "..."


def _no_constant(name):
    raise ValueError(f"{name} is not a number a policy file may hold")


def _is_number(v) -> bool:
    return isinstance(v, int | float | np.integer | np.floating) and not isinstance(v, bool | np.bool_)


def _same_numbers(v, want) -> bool:
    a = v if isinstance(v, list) else [v]
    b = want if isinstance(want, list) else [want]
    return (len(a) == len(b) and all(_is_number(x) for x in a)
            and all(math.isclose(float(x), y, rel_tol=1e-12) for x, y in zip(a, b, strict=True)))


def _axles(axles) -> list:
    if (not isinstance(axles, list | tuple) or not axles or not all(isinstance(a, str) and a for a in axles)
            or len(set(axles)) != len(axles)):
        raise InputError(f"policy axles must be a list of distinct axle names (e.g. ['front', 'rear']), "
                         f"got {_short(axles)}")
    return list(axles)


def _theta(theta, axles) -> np.ndarray:
    shape = (len(axles), len(FEATURES))
    what = (f"policy theta must be finite with shape {shape} (axles {', '.join(axles)} x features "
            f"{', '.join(FEATURES)})")
    if isinstance(theta, np.ndarray):
        rows = theta.tolist() if theta.ndim == 2 else None
    else:
        rows = theta
    if not isinstance(rows, list | tuple) or not all(isinstance(r, list | tuple) for r in rows):
        raise InputError(f"{what}: a list of {shape[0]} rows of {shape[1]} numbers, got {_short(theta)}")
    if len(rows) != shape[0] or any(len(r) != shape[1] for r in rows):
        raise InputError(f"{what}, got rows of lengths {[len(r) for r in rows][:8]}")
    bad = [x for r in rows for x in r if not _is_number(x)]
    if bad:
        raise InputError(f"{what}: every gain a number, got {_short(bad[0])}")
    th = np.array(rows, dtype=float)
    if not np.all(np.isfinite(th)):
        raise InputError(f"{what}, got a non-finite gain")
    return th


def _damper(damper) -> str:
    if not isinstance(damper, str) or damper not in POLICY_DAMPERS:
        raise InputError(f"policy damper must be one of {', '.join(POLICY_DAMPERS)}, got {_short(damper)}")
    return damper


class LinearPolicy:
    """θ per axle (module docstring), with the axles' damper envelope.

    Parameters
    ----------
    theta : array_like, shape (n_axles, 6)
        Gains [-] per axle on :data:`FEATURES`.
    axles : list of str
        Axle names in the truck's order.
    damper : str
        Envelope model the policy was trained for (:data:`POLICY_DAMPERS`).
    training : dict, optional
        Provenance (budget, roads, scores) written to the file.
    """

    def __init__(self, theta, axles, *, damper: str = "ideal", params: str = "realistic", training=None):
        self.axles = _axles(axles)
        self.theta = _theta(theta, self.axles)
        self.damper = _damper(damper)
        if not isinstance(params, str):
            raise InputError(f"policy params must be the name of the parameter set it was trained on, got {params!r}")
        self.params = params
        if training is not None and not isinstance(training, dict):
            raise InputError(f"policy training must be a dict (what made the policy), got {_short(training)}")
        self.training = dict(training or {})

    # ------------------------------------------------------------------ files
    def to_dict(self) -> dict:
        return {"format": FORMAT, "version": 1, "features": list(FEATURES), "axles": self.axles,
                "theta": self.theta.tolist(), "damper": self.damper, "params": self.params,
                "feature_scale": _SCALE.tolist(), "epsilon_m_per_s": _EPS, "training": self.training}

    def save(self, path) -> Path:
        """Write the policy as JSON; returns the path."""
        p = Path(path)
        p.write_text(json.dumps(self.to_dict(), indent=1))
        return p

    @classmethod
    def load(cls, path, axles=None) -> LinearPolicy:
        """Read a policy file: the one validated reader of the format (``truckride drive --controller
        policy:FILE``, ``truckride learn --compare-only``, campaigns).

        At most :data:`truckride._io.MAX_TEXT_BYTES` (256 MiB, as parameter files), UTF-8 JSON, every
        key checked: ``format``, ``version`` 1, ``features`` (this layout), ``axles`` (names),
        ``theta`` (n_axles × 6 finite numbers), ``damper``, ``params``, ``training`` (a dict),
        ``feature_scale`` and ``epsilon_m_per_s`` (this law's constants); ``axles`` given: the truck's.

        Raises
        ------
        InputError
            One line naming the file, the key, the value and what is allowed.
        """
        from truckride._io import read_text

        p = Path(path)
        if not str(path).strip():
            raise InputError("policy file path is empty; give the JSON file written by truckride learn")
        text = read_text(p, "policy file")
        try:
            d = json.loads(text, parse_constant=_no_constant)
        except RecursionError:
            raise InputError(f"policy file {str(p)!r} is nested too deeply to be a policy file") from None
        except ValueError as exc:  # json.JSONDecodeError, NaN/Infinity, integers beyond the digit limit
            raise InputError(f"policy file {str(p)!r} is not JSON: {str(exc).splitlines()[0]}") from None
        if not isinstance(d, dict) or d.get("format") != FORMAT:
            raise InputError(f"policy file {str(p)!r} is not a {FORMAT} file (key 'format')")
        where = f"policy file {str(p)!r}"
        unknown = sorted(set(d) - set(_KEYS))
        if unknown:
            raise InputError(f"{where}: unknown key(s) {', '.join(map(repr, unknown))}; allowed: {', '.join(_KEYS)}")
        if d.get("version", 1) != 1 or isinstance(d.get("version"), bool):
            raise InputError(f"{where}: version {_short(d.get('version'))} is not read by this truckride (version 1)")
        feats = d.get("features")
        if not isinstance(feats, list) or feats != list(FEATURES):
            raise InputError(f"{where} uses the observation layout {_short(feats)}, this version reads {list(FEATURES)}")
        for key, want in (("feature_scale", _SCALE.tolist()), ("epsilon_m_per_s", _EPS)):
            if key in d and not _same_numbers(d[key], want):
                raise InputError(f"{where}: {key} {_short(d[key])} is not this law's {want} (another policy law)")
        try:
            pol = cls(d.get("theta"), d.get("axles"), damper=d.get("damper", "ideal"),
                      params=d.get("params", "realistic"), training=d.get("training"))
        except InputError as exc:
            raise InputError(f"{where}: {exc}") from None
        if axles is not None and pol.axles != list(axles):
            raise InputError(f"{where} is for axles {pol.axles}, the truck has {list(axles)}")
        return pol

    # ------------------------------------------------------------------ law
    @staticmethod
    def command(theta_c, c_s, c_min, span, body_acc, wheel_acc, defl, v_rel, body_vel, wheel_vel):
        """u per corner from per-corner gains ``theta_c`` (n, 6) and the sensor outputs (module law)."""
        f = np.stack([body_acc, wheel_acc, defl, v_rel, body_vel, wheel_vel], axis=1) * _SCALE
        F = c_s * (v_rel + np.einsum("ij,ij->i", theta_c, f))
        c = F * v_rel / (v_rel * v_rel + _EPS * _EPS)
        return np.clip((c - c_min) / span, 0.0, 1.0)


def act_in_env(policy: LinearPolicy, task, obs) -> np.ndarray:
    """The policy's command for a ``ride`` task's observation (uses the task's damper envelope:
    ``task.dampers``, a :class:`truckride.truck.semi_active.CornerDampers`)."""
    d = task.dampers
    th = policy.theta[d.axle_index]
    return LinearPolicy.command(th, d.c_s, d.c_min, d.span, *(np.asarray(obs[k]) for k in FEATURES))
