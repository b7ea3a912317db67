"""Semi-active dampers and controllers at each corner of the MuJoCo truck, at truck scale.

The controllers of :mod:`truckride.control` default to the thesis quarter car (Table 4.2,
Blanchard 2003: M_s = 365 kg, m_u = 40 kg, k_s = 19 960 N/m, k_t = 175 500 N/m, c_s = 1290 N s/m).
A truck corner carries tonnes, so the gains and the damper envelope are re-derived per corner
from the truck parameters by **keeping the dimensionless design of the reference quarter car**
(:func:`corner_quarter_cars`, :func:`scale_factors`):

=================  ======================================================================
quantity           truck corner value
=================  ======================================================================
M_s                static spring load of the side / g (frame rigid, driver included:
                   :func:`truckride.truck.builder.static_axle_loads`)
m_u, k_s, k_t      half the axle's unsprung mass, leaf rate per side, tire rate per side
c_s (passive)      ``params.axles[i].suspension.damping_per_side``
c_min, c_max       ``ρ_min c_s``, ``ρ_max c_s`` with the reference ratios ρ = c/c_s of
                   Table 4.2: 258/1290 = 0.2 and 2838/1290 = 2.2 (:data:`ENVELOPE`)
c_sky              ``ζ_sky · 2 sqrt(k_s M_s)``, ζ_sky = 1290 / (2 sqrt(19960 · 365)) = 0.239:
                   the same skyhook damping ratio on the body mode
c_gnd              ``ζ_gnd · 2 sqrt((k_s + k_t) m_u)``, ζ_gnd = 0.231: the same
                   groundhook damping ratio on the wheel-hop mode
k_s (balance)      the corner's own leaf rate (the balance law cancels the spring force)
PID k_P, k_I, k_D  ``k_P M_s/M_s,ref``; ``k_I`` like c_sky (an N s/m gain on ẋ1);
                   ``k_D (M_s/M_s,ref)(ω_ref/ω)`` with ω = sqrt(k_s/M_s) — each gain times
                   the same dimensionless group (k_P/M, k_I/(Mω), k_D ω/M)
H∞ weights         force tolerances f_tol, u_tol times λ_F = M_s g / (M_s,ref g), the
                   ratio of static wheel loads (RIDE_WEIGHTS puts f_tol at half the
                   reference's static load), sensor noise of HOLDING_WEIGHTS (see
                   :func:`truck_controller_defaults`); designed on the corner quarter car.
                   ``pid-double-hinf`` fixes its weights inside the law: refused
LQR weights        ``q_tire/λ_F²``, ``r/λ_F²`` (same cost in load-normalised forces);
                   the LQR is designed on the corner quarter car
=================  ======================================================================

Why 0.2…2.2 × c_s: the reference quarter car's damper spans 0.2…2.2 of its own passive
coefficient (an 11:1 turn-down, typical of MR dampers, whose off-state is 10–20 % of the
on-state), and the controllers' defaults are tuned for that span; keeping the ratios keeps
the passive damper inside the envelope (so ``passive`` is not clipped) and the authority of
each law the same. The realistic truck's passive ζ is 0.22 front and 0.15 rear on the body
mode (Blanchard: 0.24), so the reference's gains are a fair starting point. Other spans can be
given (``envelope=``).

MR models (``damper="spencer"`` or ``"boucwen"``): a larger MR damper is modelled as ``s``
identical dampers in parallel (each sees the same stroke), which multiplies every force
parameter (α, c0, c1, k0, k1) by ``s`` and leaves the kinematic ones (γ, β, A, n, x0, η):
both Spencer's and the thesis Bouc–Wen equations are then exactly ``s`` times the original
force with unchanged internal states (checked in the tests), which is why this scaling is
physically meaningful for any real s (a damper of s times the piston area and gap length
held has, to first order, the same behaviour). ``s`` is chosen per corner so that the MR
damper's secant coefficient at full command and ``V_REF`` = 0.1 m/s (the order of the RMS
damper speed of the realistic truck on class C at 60 km/h: 0.12–0.16 m/s) equals ``c_max``;
the turn-down is the model's own, and the on-off laws get the scaled MR envelope's secants at
``V_REF`` as c_min/c_max.  Realistic set: Spencer (a 3 kN prototype) becomes 2.2 (front) and
2.8 (rear) units, c = 4.6…26.4 and 5.8…33 kN s/m; the thesis Bouc–Wen (Ho et al. 2013,
already 68 kN s/m at 1 A) 0.39 and 0.48 units, c = 2.7…26.4 and 3.4…33 kN s/m.  Spencer's
accumulator preload ``-k1 x0`` (−71.5 N per unit) is a constant tension the static equilibrium
of the truck does not include: a ~200 N step per corner at t = 0 (0.7 % of the rear corner's
static load), which the run-in absorbs.  Hysteretic models are not dissipative at every
instant (F·v < 0 briefly after a reversal): :meth:`SemiActivePlugin.summary` reports the least
F·v rather than assuming it.

Coupling to the truck (:class:`SemiActivePlugin`)
------------------------------------------------
The truck's leaf tendon keeps its passive damper ``c_s`` (integrated implicitly by MuJoCo);
the plugin replaces it by the semi-active force ``F`` by writing the **correction**
``F − c_s v_k`` (tension convention, ``v_k`` the extension rate at the control instant, held
for the control period).  The force acting is ``F + c_s (v(t) − v_k)`` — ``F`` up to the same
O(Δt) hold error any ZOH damper command has — and ``passive`` through the ECU and an ideal
damper gives a correction of round-off size, i.e. the built-in passive run (tested; with an
on-off or MR damper ``passive`` gets the nearest force that damper can make instead).  So the
signals' ``damper_<c>_force`` channel is that correction; the semi-active force delivered is in
the plugin log (:meth:`SemiActivePlugin.summary`).  Each axle has its own ECU (the gains differ
front and rear); left and right of an axle share it.  Where the ECUs have a compiled form (every
registry law on the ideal or on-off damper) the plugin evaluates them in one call of the compiled
kernel per period, and the compiled engines run that kernel inside their own loop: a semi-active
truck at 1.23× the bare MuJoCo loop (``benchmarks/bench_truck.py``; the Python ECUs: 4.5×).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from types import SimpleNamespace

import numpy as np

from truckride._validate import choice, non_negative
from truckride.errors import InputError
from truckride.params import QuarterCarParams, load_quarter_car

__all__ = ["ENVELOPE", "V_REF", "DAMPERS", "CornerScale", "corner_quarter_cars", "scale_factors",
           "truck_controller_defaults", "make_corner_damper", "SemiActivePlugin", "make_truck_plugin",
           "parse_controller_params", "CornerDampers", "PolicyPlugin", "policy_plugin"]

GRAVITY = 9.81
#: c_min/c_s and c_max/c_s of the reference quarter car (thesis Table 4.2: 258/1290, 2838/1290).
ENVELOPE = (0.2, 2.2)
#: Reference damper speed for the MR secant coefficients [m/s].
V_REF = 0.1
#: Controllers designed on the quarter-car model (plant damping c_min), not switching between c_min/c_max.
_MODEL_BASED = ("hinf", "pid-hinf", "lqr")
#: Damper models available on the truck.
DAMPERS = ("ideal", "onoff", "spencer", "boucwen")


@dataclass(frozen=True)
class CornerScale:
    """Scale factors of one truck corner relative to the reference quarter car.

    Attributes
    ----------
    mass : float
        ``M_s / M_s,ref`` [-] (also the static wheel-load ratio λ_F).
    c_body : float
        ``sqrt(k_s M_s) / sqrt(k_s M_s)_ref`` [-]: critical damping of the body mode.
    c_wheel : float
        ``sqrt((k_s+k_t) m_u) / (...)_ref`` [-]: critical damping of the wheel-hop mode.
    time : float
        ``ω_ref / ω`` with ω = sqrt(k_s/M_s) [-].
    """

    mass: float
    c_body: float
    c_wheel: float
    time: float


def _axle_corner(params, a, load: float, ref: QuarterCarParams, envelope) -> QuarterCarParams:
    ms = 0.5 * load / GRAVITY
    mu = 0.5 * a.unsprung_mass
    ks = a.suspension.spring_rate_per_side
    kt = a.tire.stiffness * a.tire.count_per_side
    cs = a.suspension.damping_per_side
    if cs <= 0:
        raise InputError(f"axle {a.name!r} has no passive damping (suspension.damping = 0): "
                         "the semi-active envelope is derived from it")
    z_sky = ref.c_sky / (2 * math.sqrt(ref.spring_rate * ref.sprung_mass))
    z_gnd = ref.c_gnd / (2 * math.sqrt((ref.spring_rate + ref.tire_stiffness) * ref.unsprung_mass))
    return QuarterCarParams(
        name=f"truck corner {a.name}", sprung_mass=ms, unsprung_mass=mu, spring_rate=ks, tire_stiffness=kt,
        damping=cs, tire_damping=a.tire.damping * a.tire.count_per_side,
        c_min=envelope[0] * cs, c_max=envelope[1] * cs,
        c_sky=z_sky * 2 * math.sqrt(ks * ms), c_gnd=z_gnd * 2 * math.sqrt((ks + kt) * mu),
        description=f"{params.name} truck, one side of axle {a.name}, scaled from the reference quarter car")


def corner_quarter_cars(params, *, envelope=ENVELOPE, reference="thesis", driver: bool = True) -> dict:
    """The equivalent quarter car of each axle's corners, with truck-scale gains (module table).

    Parameters
    ----------
    params : truckride.params.VehicleParams
    envelope : (float, float)
        ``(c_min, c_max)`` as multiples of the passive coefficient per side [-], ``0 <= lo < 1 < hi``
        is not required, but ``lo < hi``.
    reference : QuarterCarParams or str
        Quarter car whose dimensionless design is kept (default thesis Table 4.2).
    driver : bool
        Include the seated driver's mass in the static loads (as the truck is built by default).

    Returns
    -------
    dict of str -> QuarterCarParams
        Keyed by axle name.
    """
    from truckride.truck.builder import static_axle_loads

    lo = non_negative("envelope c_min / c_s", envelope[0])
    hi = non_negative("envelope c_max / c_s", envelope[1])
    if not hi > lo:
        raise InputError(f"envelope c_max/c_s must exceed c_min/c_s, got {lo:g}, {hi:g}")
    ref = reference if isinstance(reference, QuarterCarParams) else load_quarter_car(reference)
    dm = 0.0
    if driver:
        from truckride.truck.driver import driver_model

        drv = driver_model(params)
        dm = drv.total_mass if drv is not None else 0.0
    loads = static_axle_loads(params, dm)
    return {a.name: _axle_corner(params, a, w, ref, (lo, hi)) for a, w in zip(params.axles, loads, strict=True)}


def scale_factors(corner: QuarterCarParams, reference="thesis") -> CornerScale:
    """Ratios of a corner quarter car to the reference one (:class:`CornerScale`)."""
    ref = reference if isinstance(reference, QuarterCarParams) else load_quarter_car(reference)
    w = math.sqrt(corner.spring_rate / corner.sprung_mass)
    w_ref = math.sqrt(ref.spring_rate / ref.sprung_mass)
    return CornerScale(
        mass=corner.sprung_mass / ref.sprung_mass,
        c_body=math.sqrt(corner.spring_rate * corner.sprung_mass) / math.sqrt(ref.spring_rate * ref.sprung_mass),
        c_wheel=math.sqrt((corner.spring_rate + corner.tire_stiffness) * corner.unsprung_mass)
        / math.sqrt((ref.spring_rate + ref.tire_stiffness) * ref.unsprung_mass),
        time=w_ref / w)


def truck_controller_defaults(name: str, corner: QuarterCarParams, reference="thesis") -> dict:
    """Keyword defaults, beyond the corner quarter car itself, that put a law at truck scale.

    The laws that take their gains from the quarter-car parameters (hooks, balance, on-off,
    hybrids, Bakar, Kashem, SH-ADD) need nothing here: :func:`truckride.control.get_controller`
    is called with the corner quarter car.  PID gains, H∞ force tolerances and LQR weights are
    scaled as in the module table.
    """
    from truckride.control import robust

    s = scale_factors(corner, reference)
    pid = {k: v for k, v in robust.TABLE_4_4["pid-hinf"].items() if k != "alpha"}
    scaled_pid = {"kp": pid["kp"] * s.mass, "ki": pid["ki"] * s.c_body, "kd": pid["kd"] * s.mass * s.time}
    w = robust.RIDE_WEIGHTS
    # the reference's sensor noise (1 cm, 0.1 m/s) leaves the truck corner's Riccati solutions
    # ill-conditioned (rcond ~1e-13 front and rear, realistic set); the holding set's 1 mm and
    # 0.01 m/s (a real height sensor's order) design with gamma 0.58 front, 0.66 rear
    hinf_w = replace(w, f_tol=w.f_tol * s.mass, u_tol=w.u_tol * s.mass,
                     sigma_defl=robust.HOLDING_WEIGHTS.sigma_defl, sigma_vel=robust.HOLDING_WEIGHTS.sigma_vel)
    if name == "pid":
        return scaled_pid
    if name == "hinf":
        return {"weights": hinf_w}
    if name == "pid-hinf":
        return {**scaled_pid, "weights": hinf_w}
    if name == "pid-double-hinf":
        raise InputError("controller 'pid-double-hinf' is not available on the truck: its two H-infinity weight "
                         "sets are fixed to the reference quarter car and cannot be scaled (use hinf or pid-hinf)")
    if name == "lqr":
        return {"q_tire": 1e-6 / s.mass**2, "r": 1e-8 / s.mass**2}
    return {}


def _scaled_mr(kind: str, c_max: float):
    """An MR damper of ``s`` parallel units with secant ``F_max(V_REF)/V_REF = c_max``; returns (damper, s)."""
    from truckride.damper import BoucWenMRDamper, BoucWenParams, SpencerMRDamper, SpencerParams

    if kind == "spencer":
        base, cls, keys = SpencerParams(), SpencerMRDamper, ("c0a", "c0b", "k0", "c1a", "c1b", "k1",
                                                               "alpha_a", "alpha_b")
    else:
        base, cls, keys = BoucWenParams(), BoucWenMRDamper, ("c0a", "c0b", "k0", "alpha_a", "alpha_b")
    _, hi = cls(base).force_envelope(np.array([V_REF]), np.array([0.0]))
    s = c_max * V_REF / float(hi[0])
    return cls(replace(base, **{k: getattr(base, k) * s for k in keys})), s


def make_corner_damper(kind: str, corner: QuarterCarParams):
    """The damper of one axle's corners: ``(damper, info)`` with its envelope at truck scale.

    ``ideal``: :class:`~truckride.damper.IdealVariableDamper` (c_min, c_max); ``onoff``:
    :class:`~truckride.damper.OnOffDamper` (c_min, c_max); ``spencer``/``boucwen``: the MR model
    as ``s`` parallel units (module notes). ``info`` holds ``c_min``, ``c_max`` (secants at
    :data:`V_REF` for MR models) and ``units_in_parallel``.
    """
    from truckride.damper import IdealVariableDamper, OnOffDamper

    choice("damper", kind, DAMPERS)
    if kind == "ideal":
        return IdealVariableDamper(corner.c_min, corner.c_max), {"c_min": corner.c_min, "c_max": corner.c_max}
    if kind == "onoff":
        return OnOffDamper(corner.c_min, corner.c_max), {"c_min": corner.c_min, "c_max": corner.c_max}
    d, s = _scaled_mr(kind, corner.c_max)
    lo, hi = d.force_envelope(np.array([V_REF]), np.array([0.0]))
    d.reset()
    return d, {"c_min": float(lo[0]) / V_REF, "c_max": float(hi[0]) / V_REF, "units_in_parallel": s}


def parse_controller_params(items) -> dict:
    """``["c_sky=20000", "alpha=0.3"]`` → ``{"c_sky": 20000.0, "alpha": 0.3}`` (values are numbers).

    Raises InputError for an item without ``=`` or a value that is not a number.
    """
    out = {}
    for it in items or ():
        key, sep, val = str(it).partition("=")
        key = key.strip()
        if not sep or not key:
            raise InputError(f"controller parameter {it!r} must be KEY=VALUE")
        try:
            out[key] = float(val)
        except ValueError:
            raise InputError(f"controller parameter {key!r} must be a number, got {val.strip()!r}") from None
    return out


class SemiActivePlugin:
    """Truck plugin: one :class:`truckride.control.ECU` per axle, the correction to the built-in damper.

    Parameters
    ----------
    groups : list of (axle name, ECU)
        In the truck's axle order; each ECU drives the left and right corner of its axle.
    passive : dict of str -> float
        Built-in passive coefficient per side of each axle [N s/m] (the leaf tendon's damping).
    log : bool
        Keep per-step delivered force, extension rate and clip flags (for :meth:`summary`).
    fuse : bool
        One fused ECU for a fleet's corners where that is exact (:meth:`_fuse`).
    compiled : bool
        Evaluate every corner's ECU in one call of the compiled kernel
        (:func:`truckride.control.compiled.ecu_period`) where the ECUs have a compiled form; the
        compiled engine (:mod:`truckride.truck.engines.compiled`) runs the same kernel in its loop.
    """

    def __init__(self, groups, passive: dict, *, log: bool = True, fuse: bool = True, compiled: bool = True):
        from truckride.control import TruckPlugin

        self.groups = [(a, TruckPlugin(ecu, log=log)) for a, ecu in groups]
        self.passive = dict(passive)
        self.keep_log = bool(log)
        self.fuse = bool(fuse)
        self.compiled = bool(compiled)
        self._fused = None
        self._cpl = None

    def reset(self, info) -> None:
        from truckride.truck.plugin import PluginInfo

        corners = list(info.corners)
        self.corners = corners
        self._slices = []
        for a, tp in self.groups:
            idx = [i for i, c in enumerate(corners) if c.rsplit("_", 1)[0] == a]
            if not idx or idx != list(range(idx[0], idx[-1] + 1)):
                raise InputError(f"axle {a!r} has no contiguous corners in {corners}")
            sl = slice(idx[0], idx[-1] + 1)
            tp.reset(PluginInfo([corners[i] for i in idx], info.control_period, info.speed, info.params))
            self._slices.append(sl)
        covered = sum(s.stop - s.start for s in self._slices)
        if covered != len(corners):
            raise InputError(f"the plugin's axles {[a for a, _ in self.groups]} do not cover the corners {corners}")
        self._c = np.array([self.passive[c.rsplit("_", 1)[0]] for c in corners])
        self._fused = self._fuse(info) if self.fuse else None
        self._cpl = None  # the last run's kernel state must not be packed again
        self._cpl = self._compile() if self.compiled else None
        self._meas = None
        self._f = np.zeros(len(corners))
        self.log = {"t": [], "f_delivered": [], "v_ext": [], "clipped": []}

    def _proxies(self, meas):
        self._meas = meas
        bz, wz = getattr(meas, "body_acc_z", None), getattr(meas, "wheel_acc_z", None)
        vz = getattr(meas, "body_vel_z", None)
        self._px = [SimpleNamespace(acc=meas.acc, deflection=meas.deflection[sl],
                                    deflection_rate=meas.deflection_rate[sl],
                                    body_acc_z=None if bz is None else bz[sl],
                                    wheel_acc_z=None if wz is None else wz[sl],
                                    body_vel_z=None if vz is None else vz[sl]) for sl in self._slices]

    def _fuse(self, info):
        """One ECU for every corner (all axles, all trucks), or None where that is not exact.

        The axles' laws side by side (:class:`truckride.control.stacking.StackedController`: each
        law's own ``force`` on its own block of corners), one damper bank with each corner's
        coefficients (:meth:`truckride.damper.IdealVariableDamper.corner_bank`), one sensor model
        (noise: one copy per axle block, so the draws are the per-axle ECUs'): the same element-wise
        arithmetic as an ECU per axle in one call instead of one per axle — equal to it to
        round-off on every law (``tests/truck/test_truck_semi_active.py``).  Only for memoryless
        ideal and on-off dampers of one kind with equal blocks of more than
        :data:`~truckride.damper.base.SMALL` corners (measured on 32 trucks: 1.5x faster than an ECU
        per axle; on one truck the per-axle float kernels are 1.3x faster); MR models keep an ECU
        per axle.
        """
        import dataclasses

        from truckride.control import ECU, TruckPlugin
        from truckride.control.stacking import StackedController, StackedSensors, needs_own_sensors
        from truckride.damper import IdealVariableDamper, OnOffDamper
        from truckride.damper.base import SMALL
        from truckride.truck.plugin import PluginInfo

        ecus = [tp.ecu for _, tp in self.groups]
        kinds = {type(e.damper) for e in ecus}
        sizes = [sl.stop - sl.start for sl in self._slices]
        # a few corners per axle take the ECU's float kernels (~5x cheaper than its array path): keep
        # those; fuse when an axle's block is too large for them (a fleet on the batch engine)
        if (len(ecus) < 2 or len(kinds) != 1 or kinds.pop() not in (IdealVariableDamper, OnOffDamper)
                or any(e.damper.bank for e in ecus) or len(set(sizes)) != 1 or sizes[0] <= SMALL
                or len({e.control_rate for e in ecus}) != 1):
            return None
        lo = np.concatenate([np.full(n, e.damper.c_lo) for e, n in zip(ecus, sizes, strict=True)])
        hi = np.concatenate([np.full(n, e.damper.c_hi) for e, n in zip(ecus, sizes, strict=True)])
        s0 = ecus[0].sensors
        sensors = StackedSensors(s0, sizes) if needs_own_sensors(s0) else dataclasses.replace(s0)
        ecu = ECU(StackedController([e.controller for e in ecus], sizes[0]), type(ecus[0].damper).corner_bank(lo, hi),
                  control_rate=ecus[0].control_rate, sensors=sensors)
        tp = TruckPlugin(ecu, log=False)
        tp.reset(PluginInfo(list(info.corners), info.control_period, info.speed, info.params))
        return tp

    def _compile(self):
        """The ECUs packed for the compiled kernel (:mod:`truckride.control.compiled`): (packed
        ECU, its output buffers, a zero noise block, the kernel's period function), or None (no
        numba, or a part without a compiled form).
        The compiled engines run the same packed ECU (:func:`~truckride.truck.engines.compiled.compiled_plugin`)."""
        from truckride.control.compiled import NotCompilable, available, ecu_period, pack_plugin

        if not available():
            return None
        try:
            cpl = pack_plugin(self)
        except NotCompilable:
            return None
        return cpl, cpl.outputs(), np.zeros((4, cpl.nc)), ecu_period

    def step(self, t: float, meas):
        f = self._f
        fused = self._fused
        if self._cpl is not None and meas.body_acc_z is not None and meas.body_vel_z is not None:
            # the whole ECU of every corner in one compiled call (equal to the per-axle Python
            # ECUs: tests/control/test_control_compiled.py)
            cpl, out, zeros, ecu_period = self._cpl
            z = cpl.draw_noise(1)[0] if cpl.icfg[0] else zeros
            ecu_period(cpl, meas.body_acc_z, meas.wheel_acc_z, meas.deflection, meas.deflection_rate,
                       meas.body_vel_z, z, out)
            if self.keep_log:
                lg = self.log
                lg["t"].append(t)
                lg["f_delivered"].append(out["f_del"].copy())
                lg["v_ext"].append(-meas.deflection_rate)
                lg["clipped"].append(out["clipped"].copy())
            return out["f_out"].copy()
        if fused is not None:
            f[:] = fused.step(t, meas)
            clipped = fused.ecu.clipped
        else:
            if meas is not self._meas:
                self._proxies(meas)
            for (_, tp), sl, px in zip(self.groups, self._slices, self._px, strict=True):
                f[sl] = tp.step(t, px)
            clipped = None
        if self.keep_log:
            lg = self.log
            lg["t"].append(t)
            lg["f_delivered"].append(f.copy())
            lg["v_ext"].append(-meas.deflection_rate)  # a new array (negation)
            lg["clipped"].append(clipped if clipped is not None else
                                 np.concatenate([tp.ecu.clipped for _, tp in self.groups]))
        # built-in tendon damper gives -c_s * compression rate = c_s v_ext: add what it lacks
        return f + self._c * meas.deflection_rate

    def summary(self) -> dict:
        """Per corner: share of clipped control steps, mean |F| and peak |F| of the delivered force [N],
        and the least F·v over the run [W] (>= 0 for a dissipative damper)."""
        f = np.array(self.log["f_delivered"])
        v = np.array(self.log["v_ext"])
        cl = np.array(self.log["clipped"])
        if f.size == 0:
            raise InputError("the plugin has no log (run it with log=True first)")
        p = f * v
        return {c: {"clipped_share": float(cl[:, i].mean()), "mean_abs_force_N": float(np.abs(f[:, i]).mean()),
                    "peak_abs_force_N": float(np.abs(f[:, i]).max()), "min_power_W": float(p[:, i].min())}
                for i, c in enumerate(self.corners)}


def make_truck_plugin(params, controller: str, *, damper: str = "ideal", overrides: dict | None = None,
                      envelope=ENVELOPE, sensors=None, log: bool = True, compiled: bool = True):
    """The semi-active truck plugin for a controller name, damper model and user overrides.

    Parameters
    ----------
    params : truckride.params.VehicleParams
    controller : str
        A :func:`truckride.control.controller_names` entry.
    damper : {"ideal", "onoff", "spencer", "boucwen"}
    overrides : dict, optional
        Controller keyword values (absolute, SI, the same on every axle), applied last.
    envelope : (float, float)
        Damper span as multiples of the passive coefficient (:data:`ENVELOPE`).
    sensors : callable, optional
        ``sensors() -> SensorModel`` for each ECU (default: noise-free, integrated velocities).
    compiled : bool
        Evaluate the ECUs through their compiled kernel where they have one
        (:mod:`truckride.control.compiled`; False: the Python ECUs every period, the reference).

    Returns
    -------
    plugin : SemiActivePlugin
    used : dict
        Per axle: the controller's description (parameters used), the damper and its envelope.

    Raises
    ------
    InputError
        Unknown controller or damper (one line listing the names), bad parameter values.
    """
    from truckride.control import ECU, SensorModel, controller_names, get_controller

    if str(controller).startswith("policy:"):
        return _policy_plugin(params, str(controller)[len("policy:"):], damper, overrides, envelope, sensors, log)
    names = controller_names()
    if controller not in names:
        raise InputError(f"unknown controller {controller!r}; choose one of: {', '.join(names)}, "
                         "or policy:FILE (a policy of truckride learn)")
    if damper not in DAMPERS:
        raise InputError(f"unknown damper {damper!r}; choose one of: {', '.join(DAMPERS)}")
    overrides = dict(overrides or {})
    corners = corner_quarter_cars(params, envelope=envelope)
    groups, used, passive = [], {}, {}
    for a in params.axles:
        qc = corners[a.name]
        dmp, dinfo = make_corner_damper(damper, qc)
        if damper in ("spencer", "boucwen") and controller not in _MODEL_BASED:
            # on-off laws switch between the MR model's own secants; the model-based designs keep the
            # corner quarter car (their plant's least damping c_min = 0.2 c_s: with the MR secant the
            # H-infinity Riccati solutions are ill-conditioned, rcond ~1e-16)
            qc = replace(qc, c_min=dinfo["c_min"], c_max=dinfo["c_max"])
        kw = {**truck_controller_defaults(controller, qc), **overrides}
        ctrl = get_controller(controller, params=qc, **kw)
        ecu = ECU(ctrl, dmp, sensors=sensors() if sensors is not None else SensorModel())
        groups.append((a.name, ecu))
        passive[a.name] = a.suspension.damping_per_side
        used[a.name] = {"controller": ctrl.describe(), "damper": damper, **dinfo,
                        "passive_c": a.suspension.damping_per_side, "sprung_mass_kg": qc.sprung_mass}
    return SemiActivePlugin(groups, passive, log=log, compiled=compiled), used


def _policy_plugin(params, path: str, damper: str, overrides, envelope, sensors, log: bool):
    """``policy:FILE``: a learned linear policy (:mod:`truckride.control.linear_policy`) as the truck's plugin."""
    if overrides:
        raise InputError(f"a policy has no controller parameters to override, got {', '.join(overrides)}")
    if tuple(envelope) != tuple(ENVELOPE):
        raise InputError(f"a policy keeps the damper envelope it was trained with {ENVELOPE}; drop --envelope")
    if damper != "ideal":
        raise InputError(f"a policy drives the damper it was trained with (ideal), got --damper {damper!r}")
    plug = policy_plugin(path, params, sensors=sensors, log=log)
    corners = corner_quarter_cars(params, envelope=envelope)
    used = {a.name: {"controller": {"name": "policy", "file": path}, "damper": plug.damper,
                     "c_min": corners[a.name].c_min, "c_max": corners[a.name].c_max,
                     "passive_c": a.suspension.damping_per_side, "sprung_mass_kg": corners[a.name].sprung_mass}
            for a in params.axles}
    return plug, used


# ----------------------------------------------------------------- the learned linear policy at each corner
class CornerDampers:
    """The semi-active damper of every corner, driven by a normalised command u ∈ [0, 1] per
    corner; the force it writes to the truck's damper actuator.

    Conventions (as :class:`SemiActivePlugin`): the truck's leaf tendon keeps its passive
    damper ``c_s`` (integrated implicitly by MuJoCo), so the actuator ``damper_<corner>`` receives the
    **correction** ``F − c_s v_ext`` where ``F`` is the semi-active damper's tension [N] and ``v_ext``
    the suspension extension rate [m/s] (= − the leaf compression rate the truck measures).

    Envelopes (per axle, both sides alike; :func:`corner_quarter_cars`):

    * ``ideal``: a continuously variable viscous damper, ``c(u) = c_s + (u − u_p)(c_max − c_min)``
      with ``u_p = (c_s − c_min)/(c_max − c_min)`` — the same straight line as ``c_min + u (c_max −
      c_min)``, written about the passive point so that ``u = u_p`` gives a correction of exactly
      zero, i.e. the built-in passive truck bit for bit;
    * ``spencer`` / ``boucwen``: the truck-scale MR model of :func:`make_corner_damper`
      driven by ``u`` times the model's largest command (``command_max``: voltage or current) (its own hysteresis and state; there is no exact passive
      point, :attr:`CornerDampers.passive_command` is the current whose secant at V_REF is c_s).

    Either way the force lies inside what the damper can make, so the semi-active constraint holds by
    construction (the ideal damper dissipates: ``F v_ext = c(u) v_ext² >= 0`` for ``c(u) >= c_min >= 0``).

    Parameters
    ----------
    params : truckride.params.VehicleParams
    corners : list of str
        ``<axle>_<side>`` in the truck's order (may repeat, e.g. for many trucks axle-major).
    kind : {"ideal", "spencer", "boucwen"}
    envelope : (float, float)
        ``(c_min, c_max)`` as multiples of the passive coefficient per side [-].

    Attributes
    ----------
    c_s, c_min, c_max : ndarray, shape (n_corners,)
        Passive coefficient and envelope per corner [N s/m] (MR: secants at V_REF).
    passive_command : ndarray, shape (n_corners,)
        The command equal to the passive truck (exact for ``ideal``).
    i_max : float or None
        MR command at u = 1 (the model's ``command_max``: Spencer's voltage [V], Bouc–Wen's
        current [A]).
    """

    def __init__(self, params, corners, kind: str = "ideal", envelope=None):
        from truckride.control.linear_policy import POLICY_DAMPERS

        self.kind = choice("damper", kind, POLICY_DAMPERS)
        qc = corner_quarter_cars(params, envelope=ENVELOPE if envelope is None else envelope)
        axles = [c.rsplit("_", 1)[0] for c in corners]
        self.corners = list(corners)
        self.axle_names = list(dict.fromkeys(axles))
        self.axle_index = np.array([self.axle_names.index(a) for a in axles], dtype=np.intp)
        self.c_s = np.array([qc[a].damping for a in axles])
        self._dampers = {}
        lo, hi = np.empty(len(axles)), np.empty(len(axles))
        for a in self.axle_names:
            dmp, info = make_corner_damper(kind, qc[a])
            self._dampers[a] = dmp
            sel = np.array([x == a for x in axles])
            lo[sel], hi[sel] = info["c_min"], info["c_max"]
        self.c_min, self.c_max = lo, hi
        self.span = hi - lo
        self.i_max = None
        if kind == "ideal":
            self.passive_command = (self.c_s - lo) / self.span
        else:
            self.i_max = float(self._dampers[self.axle_names[0]].command_max)
            self.passive_command = np.clip((self.c_s - lo) / self.span, 0.0, 1.0)
        self._sel = [np.nonzero(self.axle_index == j)[0] for j in range(len(self.axle_names))]

    def reset(self) -> None:
        """Reset the MR models' internal states (the ideal damper has none)."""
        for d in self._dampers.values():
            d.reset()

    def tension(self, u, defl_ext, v_ext, dt: float) -> np.ndarray:
        """Semi-active damper tension [N] per corner for command ``u`` at the plant's state now."""
        if self.kind == "ideal":
            return (self.c_s + (u - self.passive_command) * self.span) * v_ext
        f = np.empty(len(self.corners))
        for j, a in enumerate(self.axle_names):
            s = self._sel[j]
            f[s] = self._dampers[a].step(defl_ext[s], v_ext[s], dt, u[s] * self.i_max)
        return f

    def correction(self, u, defl_comp, rate_comp, dt: float) -> np.ndarray:
        """Actuator value ``F − c_s v_ext`` [N] from the leaf compression [m] and its rate [m/s].

        For the ideal damper this is ``−(u − u_p)(c_max − c_min) v_ext`` computed as such, so
        ``u = u_p`` writes ±0 exactly.
        """
        if self.kind == "ideal":
            return ((u - self.passive_command) * self.span) * (-rate_comp)
        return self.tension(u, -defl_comp, -rate_comp, dt) + self.c_s * rate_comp


class PolicyPlugin:
    """A truck damper plugin (:class:`truckride.truck.plugin.DamperPlugin`) running a linear policy.

    Works in the Python loop and in the batch engine (corners of many trucks, axle-major): the
    ECU's :class:`~truckride.control.SensorModel` over all corners, the policy, the ideal damper's
    correction ``F − c_s v_ext`` (:class:`CornerDampers`).

    Parameters
    ----------
    policy : truckride.control.linear_policy.LinearPolicy or None
        None with ``thetas``: one θ per truck (training populations).
    params : VehicleParams
    thetas : ndarray, shape (n_trucks, n_axles, 6), optional
    sensors : callable, optional
        ``sensors() -> SensorModel`` (default noise-free).
    """

    def __init__(self, policy, params, *, thetas=None, sensors=None, damper: str = "ideal", log: bool = False):
        self.policy = policy
        self.params = params
        self.keep_log = bool(log)
        self.thetas = None if thetas is None else np.asarray(thetas, dtype=float)
        self._sensors = sensors
        self.damper = policy.damper if policy is not None else damper

    def reset(self, info) -> None:
        from truckride.control import SensorModel
        from truckride.control.linear_policy import FEATURES, LinearPolicy

        corners = list(info.corners)
        self.dampers = CornerDampers(self.params, corners, self.damper)
        ai = self.dampers.axle_index
        n_trucks = int(getattr(info, "n_trucks", 1))
        if self.thetas is not None:
            if self.thetas.shape[0] != n_trucks or self.thetas.shape[1:] != (len(self.dampers.axle_names), len(FEATURES)):
                raise InputError(f"thetas must have shape ({n_trucks}, {len(self.dampers.axle_names)}, {len(FEATURES)}), "
                                 f"got {self.thetas.shape}")
            # axle-major order: within an axle's block, trucks follow each other with that axle's corners
            truck = np.empty(len(corners), dtype=np.intp)
            for j in range(len(self.dampers.axle_names)):
                idx = np.nonzero(ai == j)[0]
                truck[idx] = np.arange(idx.size) // (idx.size // n_trucks)
            self._theta_c = self.thetas[truck, ai]
        else:
            if list(self.policy.axles) != list(self.dampers.axle_names):
                raise InputError(f"the policy is for axles {self.policy.axles}, the truck has {self.dampers.axle_names}")
            self._theta_c = self.policy.theta[ai]
        self.sensors = self._sensors() if self._sensors is not None else SensorModel()
        self.sensors.reset(len(corners), info.control_period)
        self._dt = float(info.control_period)
        self._command = LinearPolicy.command
        self.corners = corners
        self.log = {"u": [], "f_delivered": [], "v_ext": []}

    def step(self, t: float, meas):
        d = self.dampers
        m = self.sensors.measure(t, meas.body_acc_z, meas.wheel_acc_z, -meas.deflection, -meas.deflection_rate)
        u = self._command(self._theta_c, d.c_s, d.c_min, d.span, m.body_acc, m.wheel_acc, m.defl, m.v_rel,
                                 m.body_vel, m.wheel_vel)
        f = d.tension(u, -meas.deflection, -meas.deflection_rate, self._dt)
        self.sensors.applied(f)
        if self.keep_log:
            lg = self.log
            lg["u"].append(u)
            lg["f_delivered"].append(np.array(f, dtype=float))
            lg["v_ext"].append(-meas.deflection_rate)
        return d.correction(u, meas.deflection, meas.deflection_rate, self._dt)

    def summary(self) -> dict:
        """Per corner as :meth:`SemiActivePlugin.summary`: the share of
        steps with the command at an end of [0, 1] ("clipped"), mean and peak |F| [N], least F·v [W]."""
        if not self.log["u"]:
            raise InputError("the policy plugin has no log (build it with log=True and run it first)")
        u, f, v = (np.array(self.log[k]) for k in ("u", "f_delivered", "v_ext"))
        p = f * v
        return {c: {"clipped_share": float(((u[:, i] <= 0.0) | (u[:, i] >= 1.0)).mean()),
                    "mean_abs_force_N": float(np.abs(f[:, i]).mean()), "peak_abs_force_N": float(np.abs(f[:, i]).max()),
                    "min_power_W": float(p[:, i].min())} for i, c in enumerate(self.corners)}


def policy_plugin(path, params, *, sensors=None, log: bool = False) -> PolicyPlugin:
    """The damper plugin of a policy file (``truckride drive --controller policy:FILE``).

    Parameters
    ----------
    path : str or Path
        JSON written by :meth:`~truckride.control.linear_policy.LinearPolicy.save` (``truckride learn``).
    params : VehicleParams
        The truck; its axles must match the policy's.

    Raises
    ------
    InputError
        Missing or malformed file, another observation layout or axle set (one line).
    """
    from truckride.control.linear_policy import LinearPolicy

    pol = LinearPolicy.load(path, axles=[a.name for a in params.axles])
    return PolicyPlugin(pol, params, sensors=sensors, log=log)
