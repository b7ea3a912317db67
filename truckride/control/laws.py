"""Skyhook, groundhook and balance laws (on-off and continuous), their variants and hybrids.

All laws return the *wanted* damper tension [N] per corner (conventions in
:mod:`truckride.control.base`: ``v = ẋ1 - ẋ2`` extension rate, ``F = c v`` passive). The
continuous laws return the ideal hook force itself; the semi-active projection
(:func:`truckride.control.constraint.semi_active_clip`) onto ``[c_min v, c_max v]`` then yields
exactly the clipped laws of thesis eqs. 4.7, 4.19 and 4.26 (``F = 0`` requested in the "off"
condition becomes ``c_min v``), which ``tests/control`` checks against the equations written out.

Each class holds and checks its parameters and packs them into the parameter row of its law's
scalar function in :mod:`truckride.control.kernels` (the one place its arithmetic lives, shared
with the compiled ECU); ``force`` evaluates that function on every corner.

Thesis errors corrected here (checked against the original literature)
-----------------------------------------------------------------------
* Groundhook (eqs. 4.20, 4.21, 4.23): the thesis writes ``F = c_gnd ẋ2`` with the condition
  ``-ẋ2 (ẋ1 - ẋ2) >= 0``. A damper from the wheel to the ground exerts ``-c_gnd ẋ2`` on the
  wheel; the suspension tension acts on the wheel upward, so the tension that emulates it is
  ``F = -c_gnd ẋ2`` (Valášek et al. 1997), and that force is dissipative exactly under the
  printed condition, which confirms the sign. The printed on-off form (4.28) is right.
* HY-SH-GH-B (eq. 4.32) prints ``δ F_sky - μ F_gnd``: the minus compensates the sign error
  above; with on-off component forces ``c v`` (all dissipative) it would request an active
  force, so we use ``δ F_sky + μ F_gnd + (1 - δ - μ) F_bal``.
* Bakar's modified skyhook (eq. 1.6) prints ``c_ms[α(Ż_u - Ż_s) + (1-α) Ż_s]``: its passive
  term has the opposite sign of its skyhook term in any one convention. We use the blend of
  a passive and a skyhook damper that the text describes, ``F = c_ms[α v + (1-α) ẋ1]``.
* Kashem's adaptive skyhook (eq. 1.10) prints the switching bounds as ``C_sky/C_max`` and
  ``C_sky/C_min``; clipping ``C_sky ẋ1 / v`` to ``[C_min, C_max]`` gives ``C_max/C_sky`` and
  ``C_min/C_sky``, i.e. the law is the continuous skyhook (4.7) with a gain that adapts to the
  road. The adaptation rule of Kashem et al. (2015) (a table of 11 suspension parameter sets)
  is not in the thesis and not available to us: :class:`KashemAdaptiveSkyhook` schedules the
  gain on a running r.m.s. of the suspension rate, our documented interpretation.

References
----------
.. [1] Karnopp, D., Crosby, M. J., Harwood, R. A. (1974). Vibration control using semi-active
   force generators. J. Eng. Ind. 96(2), 619–626.
.. [2] Valášek, M., Novák, M., Šika, Z., Vaculín, O. (1997). Extended ground-hook — new concept
   of semi-active control of truck's suspension. Vehicle System Dynamics 27(5–6), 289–303.
   doi:10.1080/00423119708969333
.. [3] Liu, Y., Waters, T. P., Brennan, M. J. (2005). A comparison of semi-active damping
   control strategies for vibration isolation of harmonic disturbances. J. Sound Vib. 280,
   21–39 (on-off and continuous skyhook and balance).
.. [4] Strecker, Z. et al. (2015), Bakar, S. A. et al. (2015), Kashem, S. B. A. et al. (2015):
   as summarised in the thesis §1.2.3, eqs. 1.2–1.10.
.. [5] Savaresi, S. M., Spelta, C. (2007). Mixed sky-hook and ADD: approaching the filtering
   limits of a semi-active suspension. J. Dyn. Syst. Meas. Control 129(4), 382–392.
"""

from __future__ import annotations

import math

import numpy as np

from truckride._validate import positive
from truckride.control.base import (
    Measured,
    check_damping_range,
    check_gain,
    check_weight,
)
from truckride.control.kernels import KernelLaw
from truckride.errors import InputError

__all__ = [
    "Passive",
    "SkyhookOnOff",
    "SkyhookContinuous",
    "GroundhookOnOff",
    "GroundhookContinuous",
    "BalanceOnOff",
    "BalanceContinuous",
    "StreckerModifiedGroundhook",
    "BakarModifiedSkyhook",
    "KashemAdaptiveSkyhook",
    "Hybrid",
    "SkyhookADD",
    "on_skyhook",
    "on_groundhook",
    "on_balance",
]


# ---------------------------------------------------------------- condition functions
def on_skyhook(m: Measured) -> np.ndarray:
    """Skyhook "on" condition ``ẋ1 (ẋ1 - ẋ2) >= 0`` (thesis eq. 4.9)."""
    return m.body_vel * m.v_rel >= 0.0  # a float literal: NumPy compares ~2x faster than with int 0


def on_groundhook(m: Measured) -> np.ndarray:
    """Groundhook "on" condition ``-ẋ2 (ẋ1 - ẋ2) >= 0`` (thesis eq. 4.28).

    Evaluated as ``ẋ2 (ẋ1 - ẋ2) <= 0``: IEEE products are sign-symmetric, ``(-a) b = -(a b)``
    exactly, so this is the same test (signed zeros and NaN included) with one operation less.
    """
    return m.wheel_vel * m.v_rel <= 0.0


def on_balance(m: Measured) -> np.ndarray:
    """Balance "on" condition ``(x1 - x2)(ẋ1 - ẋ2) <= 0`` (thesis eq. 4.16)."""
    return m.defl * m.v_rel <= 0.0


class _OnOff(KernelLaw):
    """``F = c_max v`` where the condition holds, else ``c_min v``."""

    def __init__(self, c_min: float = 258.0, c_max: float = 2838.0):
        self.c_min, self.c_max = check_damping_range(c_min, c_max)

    def _row(self):
        return [self.c_min, self.c_max]


class Passive(KernelLaw):
    """Passive reference ``F = c v`` (thesis Fig. 4.1 a).

    Parameters
    ----------
    c : float
        Damping coefficient [N s/m].
    """

    name = "passive"
    kernel = "passive"
    linear = True

    def __init__(self, c: float = 1290.0):
        self.c = check_gain("passive damping c", c, "N s/m")

    def _row(self):
        return [self.c]


class SkyhookOnOff(_OnOff):
    """On-off skyhook, thesis eq. 4.9 (Karnopp et al. 1974): ``c_max`` if ``ẋ1 v >= 0``."""

    name = "skyhook-onoff"
    kernel = "sky-onoff"


class GroundhookOnOff(_OnOff):
    """On-off groundhook, thesis eq. 4.28 (Valášek et al. 1997): ``c_max`` if ``-ẋ2 v >= 0``."""

    name = "groundhook-onoff"
    kernel = "gnd-onoff"


class BalanceOnOff(_OnOff):
    """On-off balance, thesis eq. 4.16 (Liu et al. 2005): ``c_max`` if ``(x1 - x2) v <= 0``."""

    name = "balance-onoff"
    kernel = "bal-onoff"


class SkyhookContinuous(KernelLaw):
    """Continuous skyhook: wanted ``F = c_sky ẋ1`` (thesis eqs. 4.2–4.7, Karnopp 1974).

    After the semi-active projection this is eq. 4.7:
    ``c_d = max[c_min, min[c_sky ẋ1 / v, c_max]]`` when ``ẋ1 v >= 0``, else ``c_min``.

    Parameters
    ----------
    c_sky : float
        Skyhook coefficient [N s/m] (Table 4.2: 1290).
    """

    name = "skyhook"
    kernel = "skyhook"

    def __init__(self, c_sky: float = 1290.0):
        self.c_sky = check_gain("c_sky", c_sky, "N s/m")

    def _row(self):
        return [self.c_sky]


class GroundhookContinuous(KernelLaw):
    """Continuous groundhook: wanted ``F = -c_gnd ẋ2`` (thesis eqs. 4.21–4.26, sign corrected).

    After projection: eq. 4.26, ``c_d = max[c_min, min[-c_gnd ẋ2 / v, c_max]]`` when
    ``-ẋ2 v >= 0``, else ``c_min``.
    """

    name = "groundhook"
    kernel = "groundhook"

    def __init__(self, c_gnd: float = 1290.0):
        self.c_gnd = check_gain("c_gnd", c_gnd, "N s/m")

    def _row(self):
        return [-self.c_gnd]


class BalanceContinuous(KernelLaw):
    """Continuous balance: wanted ``F = -k_s (x1 - x2)`` (thesis eqs. 4.17–4.19, Liu et al. 2005).

    The damper cancels the spring force while that is dissipative; after projection: eq. 4.19.

    Parameters
    ----------
    k_s : float
        Suspension spring rate [N/m] (Table 4.2: 19960).
    """

    name = "balance"
    kernel = "balance"

    def __init__(self, k_s: float = 19960.0):
        self.k_s = check_gain("k_s", k_s, "N/m")

    def _row(self):
        return [-self.k_s]


class StreckerModifiedGroundhook(_OnOff):
    """Strecker et al. (2015) modified groundhook, thesis eq. 1.4: ``c_max`` if ``ẍ2 v >= 0``.

    The wheel acceleration replaces the wheel velocity of eq. 1.2 in the switching condition (as
    printed; it needs a wheel accelerometer and no integration).
    """

    name = "groundhook-strecker"
    kernel = "strecker"


class BakarModifiedSkyhook(KernelLaw):
    """Bakar et al. (2015) modified skyhook (thesis eq. 1.6, sign corrected).

    Wanted ``F = c_ms [α v + (1 - α) ẋ1]``: a passive damper ``α c_ms`` in parallel with a
    skyhook ``(1 - α) c_ms``, clipped to the semi-active set.

    Parameters
    ----------
    c_ms : float
        Modified-skyhook coefficient [N s/m]; default ``2 · 1290`` so that ``α = 0.5`` is the
        Table 4.2 passive damper plus the Table 4.2 skyhook (our default: the thesis gives none).
    alpha : float
        Passive-to-skyhook ratio in [0, 1].
    """

    name = "skyhook-bakar"
    kernel = "bakar"

    def __init__(self, c_ms: float = 2580.0, alpha: float = 0.5):
        self.c_ms = check_gain("c_ms", c_ms, "N s/m")
        self.alpha = check_weight("alpha (Bakar passive-to-skyhook ratio)", alpha)

    def _row(self):
        return [self.c_ms, self.alpha, 1 - self.alpha]


class KashemAdaptiveSkyhook(KernelLaw):
    """Kashem et al. (2015) continuous skyhook with a road-adaptive gain (thesis eq. 1.10).

    The law is eq. 1.10 with its bounds corrected (see the module notes): the continuous skyhook
    ``F = C_sky ẋ1`` projected onto ``[C_min v, C_max v]``. The gain adapts to the road: the
    r.m.s. of the measured suspension rate over the last ``window`` seconds (exponential
    average), ``s``, sets ``C_sky`` by linear interpolation from ``c_sky_smooth`` at
    ``s <= v_smooth`` to ``c_sky_rough`` at ``s >= v_rough`` — a high gain where the road is
    smooth (body motion dominates), a lower one where it is rough (harshness dominates). This
    schedule is our interpretation; the paper's own table is not available.

    Parameters
    ----------
    c_sky_smooth, c_sky_rough : float
        Gains [N s/m] on smooth and rough roads.
    v_smooth, v_rough : float
        Suspension-rate r.m.s. [m/s] that mark a smooth and a rough road (``v_smooth < v_rough``).
    window : float
        Averaging time of the r.m.s. [s].
    """

    name = "skyhook-kashem"
    kernel = "kashem"

    def __init__(self, c_sky_smooth: float = 2580.0, c_sky_rough: float = 1290.0,
                 v_smooth: float = 0.02, v_rough: float = 0.2, window: float = 1.0):
        self.c_sky_smooth = check_gain("c_sky_smooth", c_sky_smooth, "N s/m")
        self.c_sky_rough = check_gain("c_sky_rough", c_sky_rough, "N s/m")
        self.v_smooth = positive("v_smooth", v_smooth, "m/s")
        self.v_rough = positive("v_rough", v_rough, "m/s")
        if not self.v_rough > self.v_smooth:
            raise InputError(f"v_rough must exceed v_smooth, got v_smooth={v_smooth:g}, v_rough={v_rough:g} m/s")
        self.window = positive("window", window, "s")

    def _prepare(self, n, dt):
        self._k = 1.0 - math.exp(-dt / self.window)

    def _row(self):
        return [self.c_sky_smooth, self.c_sky_rough, self.v_smooth, self.v_rough, self._k]

    def _state0(self, n):
        return np.full((n, 1), self.v_smooth**2)

    @property
    def _ms(self) -> np.ndarray:
        """Running mean square of the extension rate per corner [m²/s²] (a view of the state)."""
        return self._pk.S

    def gain(self) -> np.ndarray:
        """Present skyhook gain per corner [N s/m] (the schedule of the law's function)."""
        s = np.sqrt(self._ms)
        r = np.minimum(np.maximum((s - self.v_smooth) / (self.v_rough - self.v_smooth), 0.0), 1.0)
        return self.c_sky_smooth + r * (self.c_sky_rough - self.c_sky_smooth)


#: Thesis Table 4.3 weights (hit-and-trial optimised on the Table 4.2 quarter car).
TABLE_4_3 = {"hy-sh-gh": {"sky": 0.85}, "hy-sh-b": {"sky": 0.4}, "hy-gh-b": {"gnd": 0.45},
             "hy-sh-gh-b": {"sky": 0.65, "gnd": 0.15}}


class Hybrid(KernelLaw):
    """Hybrid of on-off skyhook, groundhook and balance forces (thesis §4.4, Table 4.1).

    ``F = w_sky F_sky + w_gnd F_gnd + w_bal F_bal`` with each component the on-off force
    ``c_{max|min} v`` of its condition (Table 4.1) and ``w_bal = 1 - w_sky - w_gnd``:

    ===========  ======================================  ==========================
    HY-SH-GH     ``α F_sky + (1-α) F_gnd``  (eq. 4.29)     α = 0.85 (Table 4.3)
    HY-SH-B      ``β F_sky + (1-β) F_bal``  (eq. 4.30)     β = 0.4
    HY-GH-B      ``γ F_gnd + (1-γ) F_bal``  (eq. 4.31)     γ = 0.45
    HY-SH-GH-B   ``δ F_sky + μ F_gnd + (1-δ-μ) F_bal``     δ = 0.65, μ = 0.15 (eq. 4.32,
                                                           sign of μ corrected)
    ===========  ======================================  ==========================

    Parameters
    ----------
    sky, gnd : float
        Weights of the skyhook and groundhook forces in [0, 1], ``sky + gnd <= 1``.
    use_balance : bool
        False for HY-SH-GH, where the remainder ``1 - sky`` goes to the groundhook.
    """

    name = "hybrid"
    kernel = "hybrid"

    def __init__(self, sky: float = 0.0, gnd: float = 0.0, *, use_balance: bool = True,
                 c_min: float = 258.0, c_max: float = 2838.0, name: str | None = None):
        self.sky = check_weight("skyhook weight", sky)
        self.gnd = check_weight("groundhook weight", gnd)
        if self.sky + self.gnd > 1 + 1e-12:
            raise InputError(f"skyhook + groundhook weights must be <= 1, got {self.sky:g} + {self.gnd:g}")
        self.use_balance = bool(use_balance)
        if not self.use_balance:
            self.gnd = 1.0 - self.sky
        self.bal = 0.0 if not self.use_balance else 1.0 - self.sky - self.gnd
        self.c_min, self.c_max = check_damping_range(c_min, c_max)
        if name:
            self.name = name

    @classmethod
    def thesis(cls, name: str, **kw) -> Hybrid:
        """The Table 4.3 hybrid ``hy-sh-gh``, ``hy-sh-b``, ``hy-gh-b`` or ``hy-sh-gh-b``."""
        w = dict(TABLE_4_3[name])
        w.update({k: kw.pop(k) for k in ("sky", "gnd") if k in kw})
        if "weight" in kw:  # the single α, β or γ of eqs. 4.29-4.31
            key = "gnd" if name == "hy-gh-b" else "sky"
            w[key] = kw.pop("weight")
        return cls(use_balance=name != "hy-sh-gh", name=name, **w, **kw)

    def _row(self):
        # w * where(on, c_max, c_min) == where(on, w c_max, w c_min): the weighted coefficients are
        # packed (bit-identical to weighting the component forces, three multiplications fewer)
        c_hi, c_lo = self.c_max, self.c_min
        return [self.sky * c_hi, self.sky * c_lo, self.gnd * c_hi, self.gnd * c_lo,
                self.bal * c_hi, self.bal * c_lo, 1.0 if self.bal else 0.0]


class SkyhookADD(_OnOff):
    """Mixed skyhook / acceleration-driven damping, SH-ADD (Savaresi & Spelta 2007).

    ``c_max`` if ``(ẍ1² - α² ẋ1² <= 0`` and ``ẋ1 v > 0)`` or ``(ẍ1² - α² ẋ1² > 0`` and
    ``ẍ1 v > 0)``, else ``c_min``: skyhook where the body motion is slow (below the crossover
    ``α``), ADD (Savaresi et al. 2005, the optimal two-state law for body acceleration without
    preview) where it is fast. One accelerometer and the stroke rate, no model.

    Parameters
    ----------
    crossover : float
        Crossover frequency ``α/2π`` [Hz]; Savaresi & Spelta put it between the body mode and the
        invariant frequency, our default 2 Hz for the 1.17 Hz body mode of Table 4.2.
    """

    name = "sh-add"
    kernel = "sh-add"

    def __init__(self, crossover: float = 2.0, c_min: float = 258.0, c_max: float = 2838.0):
        super().__init__(c_min, c_max)
        self.crossover = positive("SH-ADD crossover", crossover, "Hz")
        self._alpha2 = (2 * math.pi * self.crossover) ** 2

    def _row(self):
        return [self._alpha2, self.c_min, self.c_max]
