"""Simulation of the thesis chapter-5 rig: carriage on leaf spring + MR damper, wheel on a cam.

Frame and signs (stated once for the rig): heights positive up [m], measured from static
equilibrium under the dead weight; the suspension *extension* ``x = z_s − z_u`` and the tension
forces of :mod:`truckride.damper.base`; the tire force is compression (the cam pushing the wheel
up), its channel the dynamic part (static load ``dead_weight + m_u g`` not included).

Equations (thesis §5.6 bond graph, Fig. 5.17, written as two masses)::

    m_s z̈_s = −F_leaf(x) − F_d(x, ẋ, i)
    m_u z̈_u = +F_leaf + F_d + F_tire,        F_tire = max(0, F_0 + k_t(z_c − z_u) + c_t(ż_c − ż_u)) − F_0

with the leaf of :mod:`truckride.rig.leaf`, the MR damper of thesis eqs. 5.1–5.2
(:class:`truckride.damper.BoucWenMRDamper`, Table 5.7), the cam ``z_c`` of :mod:`truckride.rig.cam`
and a unilateral tire (it can leave the cam; ``F_0`` the static tire load).

Integration: the linear part — masses, leaf rate, tire, and the damper's viscous ``c_0(i) ẋ`` and
stiffness ``k_0 x`` at the (constant) test current — is stepped by its exact zero-order-hold
discretisation (:meth:`truckride.modal.LinearModel.discretize`), so the stiff viscous term
(``c_0 = 30 kN·s/m`` at 0.38 A on a 34 kg reduced mass) costs no accuracy or stability. Only the
rest — the Bouc–Wen hysteretic force ``α z`` (≤ 41 N at 0.38 A, 83 N at 1 A), the leaf friction (≤ F_f) and the tire's
lift-off correction — is evaluated by the stateful elements once per step and held over it (as
:func:`truckride.modal.simulate_cosim` does). The cam height is held at the step's midpoint,
which makes the hold second-order accurate.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from truckride._validate import non_negative, positive
from truckride.errors import InputError, UnstableSimulationError
from truckride.modal.system import LinearModel, SystemBuilder
from truckride.rig.cam import cam_lift
from truckride.rig.leaf import LeafSpring
from truckride.rig.params import RigParams, load_rig
from truckride.signals import Signals

__all__ = ["build_rig_model", "simulate_rig", "simulate_rig_batch", "linear_part", "rig_psd", "RigPSD",
           "THESIS_FREQUENCIES", "THESIS_CURRENTS"]

#: bytes per rig step and run (state, the recorded channels, the PSD work): the memory check of a
#: rig run (:func:`truckride._memory.check_size`)
BYTES_PER_STEP = 160

#: Cam frequencies of the three test conditions, thesis §5.7 [Hz].
THESIS_FREQUENCIES = (5.0, 5.85, 6.68)
#: Damper currents of each condition, thesis §5.7 [A] (the text once says 0.002 A for the first;
#: it says 0.025 A twice, which is used).
THESIS_CURRENTS = (0.025, 0.15, 0.38)


def linear_part(damper, current: float) -> tuple[float, float]:
    """``(c, k)`` of the damper that is linear at a constant command (stepped exactly).

    :class:`~truckride.damper.BoucWenMRDamper`: ``(c0a + c0b i, k0)`` (thesis eq. 5.1);
    :class:`~truckride.damper.ViscousDamper`: ``(c, 0)``; anything else ``(0, 0)`` (the whole
    force is then held per step: keep ``fs`` high against ``c/m``).
    """
    from truckride.damper import BoucWenMRDamper, ViscousDamper

    if type(damper) is BoucWenMRDamper:
        p = damper.params
        if p.eta is not None:  # a current lag makes c0 time-varying: hold all of it
            return 0.0, 0.0
        return p.c0a + p.c0b * current, p.k0
    if type(damper) is ViscousDamper:
        return damper.c_lo, 0.0
    return 0.0, 0.0


def build_rig_model(params: RigParams | str = "thesis", *, damping: float = 0.0,
                    stiffness: float = 0.0) -> LinearModel:
    """The rig's linear part as a named :class:`~truckride.modal.LinearModel`.

    Parameters
    ----------
    params : RigParams or str
    damping, stiffness : float
        Linear damper coefficient [N·s/m] and stiffness [N/m] added in parallel with the leaf rate.

    Returns
    -------
    LinearModel
        DOFs ``sprung``, ``unsprung``; inputs ``cam_z`` [m], ``cam_v`` [m/s], ``susp_force`` [N]
        (tension, between the masses), ``tire_release`` [N] (tension between wheel and ground:
        the lift-off correction); outputs ``body_acc``, ``wheel_acc`` [m/s²], ``body_disp``,
        ``wheel_disp`` [m], ``tire_force`` [N] (linear dynamic compression).
    """
    p = load_rig(params)
    sb = SystemBuilder()
    sb.add_body(["sprung"], [[p.sprung_mass]])
    sb.add_body(["unsprung"], [[p.unsprung_mass]])
    body, wheel = sb.unit("sprung"), sb.unit("unsprung")
    sb.spring("susp", body, wheel, p.suspension_rate + non_negative("stiffness", stiffness, "N/m"),
              non_negative("damping", damping, "N s/m"))
    sb.tire("tire", wheel, "cam", p.effective_tire_stiffness, p.tire_damping)
    sb.force_input("susp_force", body, wheel)
    sb.force_input("tire_release", wheel, np.zeros(2))
    sb.output("body_acc", "acc", body, unit="m/s^2")
    sb.output("wheel_acc", "acc", wheel, unit="m/s^2")
    sb.output("body_disp", "disp", body, unit="m")
    sb.output("wheel_disp", "disp", wheel, unit="m")
    sb.output("tire_force", "force", "tire", unit="N")
    return sb.build({"model": "rig", "params": p.name, "axle_x": [0.0], "axles": ["cam"]})


def simulate_rig(params: RigParams | str = "thesis", frequency: float = 5.0, current: float = 0.15,
                 *, duration: float = 12.0, fs: float = 5000.0, damper=None,
                 friction: bool = True, unilateral_tire: bool = True) -> Signals:
    """Run the rig at one cam frequency and damper current.

    Parameters
    ----------
    params : RigParams or str
        Rig parameters (default the thesis set).
    frequency : float
        Cam speed [Hz] (thesis: 5, 5.85, 6.68).
    current : float
        Constant damper command (coil current [A] for the MR models).
    duration : float
        Simulated time [s], starting at rest in static equilibrium.
    fs : float
        Step rate [Hz].
    damper : Damper, optional
        Any :class:`truckride.damper.Damper`; default a fresh
        :class:`~truckride.damper.BoucWenMRDamper` (thesis Table 5.7).
    friction : bool
        Include the leaf's inter-leaf friction (False: linear leaf rate only).
    unilateral_tire : bool
        Let the tire leave the cam (False: a linear, bilateral tire).

    Returns
    -------
    Signals
        ``body_acc``, ``wheel_acc`` [m/s²], ``body_disp``, ``wheel_disp``, ``cam_z``,
        ``susp_ext`` [m], ``body_vel``, ``wheel_vel``, ``cam_v``, ``susp_rate`` [m/s], ``damper_force``, ``leaf_force`` (tension, dynamic),
        ``tire_force`` (dynamic compression) [N], ``contact`` [1/0]; meta with the conditions.

    Raises
    ------
    InputError
        Bad frequency, current, duration or rate (one line).
    UnstableSimulationError
        Non-finite state.
    """
    from truckride.damper import BoucWenMRDamper

    p = load_rig(params)
    d = BoucWenMRDamper() if damper is None else damper
    f, i, T, fs = _check_case(p, frequency, current, duration, fs, d)
    d.reset()
    c_lin, k_lin = linear_part(d, i)
    model = build_rig_model(p, damping=c_lin, stiffness=k_lin)
    dt = 1.0 / fs
    n = int(round(T * fs)) + 1
    t = np.arange(n) * dt
    z_c, v_c, z_m, v_m = _cam_inputs(p, f, t, dt)
    Ad, Bd = model.discretize(dt)
    leaf = LeafSpring(0.0, p.leaf.friction_force if friction else 0.0, p.leaf.friction_length)
    F0 = p.static_tire_load
    kt, ct = p.effective_tire_stiffness, p.tire_damping

    X = np.zeros((n, 4))  # [z_s, z_u, v_s, v_u]
    Fd = np.zeros(n)
    Ffr = np.zeros(n)
    Frel = np.zeros(n)
    x = np.zeros(4)
    for k in range(n):
        X[k] = x
        ext, rate = x[0] - x[1], x[2] - x[3]
        f_damp = d.step(ext, rate, dt, i)
        Fd[k] = f_damp
        Ffr[k] = leaf.friction(ext)
        if unilateral_tire:
            f_tot = F0 + kt * (z_c[k] - x[1]) + ct * (v_c[k] - x[3])
            Frel[k] = min(0.0, f_tot)
        u = (z_m[k], v_m[k], f_damp - c_lin * rate - k_lin * ext + Ffr[k], Frel[k])
        x = Ad @ x + Bd @ u
        if not (abs(x[0]) < 10.0 and abs(x[1]) < 10.0):
            raise UnstableSimulationError(f"rig simulation went unstable at t = {t[k]:.4g} s "
                                          f"(f = {f:g} Hz, i = {i:g} A); raise fs")
    return _signals(p, model, t, X, Fd, Ffr, Frel, z_c, v_c, c_lin, k_lin, f, i, d, friction, unilateral_tire, fs)


def simulate_rig_batch(cases, *, duration: float = 12.0, fs: float = 5000.0, friction: bool = True,
                       unilateral_tire: bool = True) -> list[Signals]:
    """Run several rig conditions in one time loop, each as :func:`simulate_rig` would.

    Every case is a rig of its own (parameters, cam frequency, current) with the default
    :class:`~truckride.damper.BoucWenMRDamper`; the cases share the duration and step rate, so
    they can be stepped together: one damper object with one entry per case (its float path
    for up to :data:`~truckride.damper.base.SMALL` entries, which is why larger batches are
    cut into chunks of that size), one leaf friction element per case and one batched
    product ``Ad[j] @ x[j]`` for the exact linear part of every case at once. The per-step
    Python cost is then shared by all cases instead of paid by each (9 thesis conditions:
    about 8 times faster than 9 calls of :func:`simulate_rig`).

    The arithmetic is the scalar path's, element by element, in the same order: the Bouc–Wen
    float path is bit-identical to its array path (``tests/damper``), and NumPy's stacked
    ``matmul`` of ``(4, 4) @ (4,)`` blocks equals the single products bit for bit, so every
    run equals its :func:`simulate_rig` twin bit for bit on this machine
    (``tests/rig/test_rig_batch.py`` checks it at ``rtol=1e-12``, the tolerance the CLI test
    already uses against the library).

    Parameters
    ----------
    cases : sequence of (params, frequency, current)
        Rig parameters (:class:`~truckride.rig.params.RigParams` or a set name), cam frequency
        [Hz] and constant damper current [A] of each run.
    duration, fs, friction, unilateral_tire
        As :func:`simulate_rig`, shared by all cases.

    Returns
    -------
    list of Signals
        One per case, in order, with the channels and meta of :func:`simulate_rig`.

    Raises
    ------
    InputError
        Bad frequency, current, duration or rate of any case (one line, before any stepping).
    UnstableSimulationError
        Non-finite state in any case (the message names it).
    """
    from truckride.damper import BoucWenMRDamper
    from truckride.damper.base import SMALL

    cases = [(load_rig(c[0]), c[1], c[2]) for c in cases]
    if not cases:
        return []
    probe = BoucWenMRDamper()
    checked = [(p, *_check_case(p, f, i, duration, fs, probe)) for p, f, i in cases]
    out = []
    for j0 in range(0, len(checked), SMALL):
        out.extend(_batch(checked[j0:j0 + SMALL], friction, unilateral_tire))
    return out


def _batch(cases, friction, unilateral_tire) -> list[Signals]:
    """Step up to SMALL checked cases ``(p, f, i, T, fs)`` of one duration and rate together."""
    from truckride.damper import BoucWenMRDamper

    T, fs = cases[0][3], cases[0][4]
    m = len(cases)
    d = BoucWenMRDamper()
    d.reset()
    currents = np.array([c[2] for c in cases])
    lin = [linear_part(d, i) for _, _, i, _, _ in cases]
    c_lin = np.array([c for c, _ in lin])
    k_lin = np.array([k for _, k in lin])
    models = [build_rig_model(p, damping=c, stiffness=k) for (p, *_), (c, k) in zip(cases, lin, strict=True)]
    dt = 1.0 / fs
    n = int(round(T * fs)) + 1
    t = np.arange(n) * dt
    cams = [_cam_inputs(p, f, t, dt) for p, f, *_ in cases]
    # (n, m) inputs: row k holds every case's cam at step k
    z_c, v_c, z_m, v_m = (np.column_stack([c[q] for c in cams]) for q in range(4))
    zoh = [mdl.discretize(dt) for mdl in models]
    Ad = np.stack([a for a, _ in zoh])
    Bd = np.stack([b for _, b in zoh])
    leaves = [LeafSpring(0.0, p.leaf.friction_force if friction else 0.0, p.leaf.friction_length)
              for p, *_ in cases]
    F0 = np.array([p.static_tire_load for p, *_ in cases])
    kt = np.array([p.effective_tire_stiffness for p, *_ in cases])
    ct = np.array([p.tire_damping for p, *_ in cases])

    X = np.zeros((n, m, 4))
    Fd = np.zeros((n, m))
    Ffr = np.zeros((n, m))
    Frel = np.zeros((n, m))
    x = np.zeros((m, 4))
    friction_of = [lf.friction for lf in leaves]  # bound methods, looked up once
    u = np.empty((m, 4, 1))  # the inputs as column vectors: matmul then pairs (4,4) @ (4,1) per case
    uv = u[:, :, 0]
    for k in range(n):
        X[k] = x
        ext, rate = x[:, 0] - x[:, 1], x[:, 2] - x[:, 3]
        f_damp = d.step(ext, rate, dt, currents)
        Fd[k] = f_damp
        # one Dahl element per case, on floats as in the scalar path (math.exp, not np.exp)
        Ffr[k] = [fr(e) for fr, e in zip(friction_of, ext.tolist(), strict=True)]
        if unilateral_tire:
            f_tot = F0 + kt * (z_c[k] - x[:, 1]) + ct * (v_c[k] - x[:, 3])
            Frel[k] = np.minimum(0.0, f_tot)
        uv[:, 0], uv[:, 1] = z_m[k], v_m[k]
        uv[:, 2] = f_damp - c_lin * rate - k_lin * ext + Ffr[k]
        uv[:, 3] = Frel[k]
        x = (np.matmul(Ad, x[:, :, None]) + np.matmul(Bd, u))[:, :, 0]
        if not np.abs(x[:, :2]).max() < 10.0:  # one reduction; NaN fails the test as in the scalar path
            j = int(np.argmax(~((np.abs(x[:, 0]) < 10.0) & (np.abs(x[:, 1]) < 10.0))))
            raise UnstableSimulationError(f"rig simulation went unstable at t = {t[k]:.4g} s "
                                          f"(f = {cases[j][1]:g} Hz, i = {cases[j][2]:g} A); raise fs")
    return [_signals(p, models[j], t, np.ascontiguousarray(X[:, j]), Fd[:, j].copy(), Ffr[:, j].copy(),
                     Frel[:, j].copy(), cams[j][0], cams[j][1], float(c_lin[j]), float(k_lin[j]), f, i, d,
                     friction, unilateral_tire, fs)
            for j, (p, f, i, _, _) in enumerate(cases)]


def _check_case(p: RigParams, frequency, current, duration, fs, damper):
    """Validated ``(frequency, current, duration, fs)`` of one run (one-line InputError)."""
    f = positive("cam frequency", frequency, "Hz")
    T = positive("duration", duration, "s")
    fs = positive("sampling rate fs", fs, "Hz")
    i = non_negative("damper current", current, "A")
    if fs < 40 * f:
        raise InputError(f"sampling rate fs must be >= 40 x the cam frequency = {40 * f:g} Hz, got {fs:g}")
    if i > damper.command_max:
        raise InputError(f"damper current must be in [0, {damper.command_max:g}] {damper.command_unit}, got {i:g}")
    return f, i, T, fs


def _cam_inputs(p: RigParams, f: float, t, dt: float):
    """Cam height and rate at the samples and at the step midpoints (the held input)."""
    kw = {"duty": p.cam_duty, "shape": p.cam_shape}
    z_c, v_c = cam_lift(t, f, p.cam_lift, **kw)
    z_m, v_m = cam_lift(t + 0.5 * dt, f, p.cam_lift, **kw)  # midpoint hold of the cam input
    return z_c, v_c, z_m, v_m


def _signals(p, model, t, X, Fd, Ffr, Frel, z_c, v_c, c_lin, k_lin, f, i, d, friction, unilateral_tire, fs):
    """The :func:`simulate_rig` record from the stepped states and held forces of one run."""
    F0 = p.static_tire_load
    U = np.column_stack([z_c, v_c, Fd - c_lin * (X[:, 2] - X[:, 3]) - k_lin * (X[:, 0] - X[:, 1]) + Ffr,
                         Frel])
    Y = X @ model.C.T + U @ model.D.T
    out = dict(zip(model.outputs, Y.T, strict=True))
    tire = np.maximum(F0 + out["tire_force"], 0.0) - F0 if unilateral_tire else out["tire_force"]
    ch = {
        "body_acc": out["body_acc"], "wheel_acc": out["wheel_acc"],
        "body_disp": out["body_disp"], "wheel_disp": out["wheel_disp"],
        "body_vel": X[:, 2], "wheel_vel": X[:, 3], "cam_z": z_c, "cam_v": v_c,
        "susp_ext": X[:, 0] - X[:, 1], "susp_rate": X[:, 2] - X[:, 3],
        "damper_force": Fd, "leaf_force": p.suspension_rate * (X[:, 0] - X[:, 1]) + Ffr,
        "tire_force": tire, "contact": (F0 + out["tire_force"] > 0).astype(float),
    }
    units = {"body_acc": "m/s^2", "wheel_acc": "m/s^2", "body_disp": "m", "wheel_disp": "m",
             "body_vel": "m/s", "wheel_vel": "m/s", "cam_z": "m", "cam_v": "m/s", "susp_ext": "m", "susp_rate": "m/s", "damper_force": "N",
             "leaf_force": "N", "tire_force": "N", "contact": "-"}
    meta = {"model": "rig", "params": p.name, "frequency_hz": f, "current_a": i,
            "dead_weight_n": p.dead_weight, "cam_lift_m": p.cam_lift, "cam_shape": p.cam_shape,
            "cam_duty": p.cam_duty, "damper": type(d).__name__, "friction": bool(friction),
            "unilateral_tire": bool(unilateral_tire), "fs": fs}
    return Signals(t, ch, units, meta).check_finite("rig simulation")


@dataclass(frozen=True)
class RigPSD:
    """Welch PSD of the sprung-mass acceleration of one rig run.

    Attributes
    ----------
    f : ndarray
        Frequencies [Hz].
    psd : ndarray
        One-sided PSD [(m/s²)²/Hz].
    frequency_hz, current_a : float
        Test condition.
    peak_psd : float
        Largest PSD within ±0.5 Hz (at least one bin) of the cam frequency [(m/s²)²/Hz].
    rms : float
        r.m.s. sprung acceleration of the analysed record [m/s²].
    peak_acc : float
        Largest |sprung acceleration| of the analysed record [m/s²].
    a_w : float
        ISO 2631-1 W_k-weighted r.m.s. of the record [m/s²].
    contact_loss : float
        Fraction of the record with the tire off the cam [-].
    damper_travel : float
        Largest |suspension extension| [m] (RD-8040-1 stroke ±27.5 mm, thesis Table 5.2).
    """

    f: np.ndarray
    psd: np.ndarray
    frequency_hz: float
    current_a: float
    peak_psd: float
    rms: float
    peak_acc: float
    a_w: float
    contact_loss: float
    damper_travel: float

    def to_dict(self) -> dict:
        return {k: float(getattr(self, k)) for k in ("frequency_hz", "current_a", "peak_psd", "rms",
                                                     "peak_acc", "a_w", "contact_loss", "damper_travel")}


def rig_psd(sig: Signals, *, run_in: float = 2.0, window: float = 4.0) -> RigPSD:
    """Welch PSD (:func:`scipy.signal.welch`, Hann, 50 % overlap) of ``body_acc`` after ``run_in``.

    Parameters
    ----------
    sig : Signals
        From :func:`simulate_rig`.
    run_in : float
        Transient discarded [s].
    window : float
        Welch segment length [s] (resolution 1/window Hz).
    """
    from scipy.signal import welch

    from truckride.comfort import weight

    positive("window", window, "s")
    rec = sig.after(non_negative("run_in", run_in, "s"))
    if rec.t.size * rec.dt < window:
        raise InputError(f"record after run-in ({rec.t.size * rec.dt:.3g} s) is shorter than the "
                         f"Welch window {window:g} s; simulate longer")
    a = rec["body_acc"]
    nper = int(round(window * rec.fs))
    f, P = welch(a, fs=rec.fs, window="hann", nperseg=nper, noverlap=nper // 2, detrend="constant")
    fc = float(sig.meta["frequency_hz"])
    band = np.abs(f - fc) <= max(0.5, f[1] - f[0])  # at least one bin, however short the window
    aw = weight(a - a.mean(), rec.fs, "Wk")
    return RigPSD(f=f, psd=P, frequency_hz=fc, current_a=float(sig.meta["current_a"]),
                  peak_psd=float(P[band].max()), rms=float(np.sqrt(np.mean((a - a.mean()) ** 2))),
                  peak_acc=float(np.abs(a).max()), a_w=float(np.sqrt(np.mean(aw**2))),
                  contact_loss=float(1.0 - rec["contact"].mean()),
                  damper_travel=float(np.abs(rec["susp_ext"]).max()))
