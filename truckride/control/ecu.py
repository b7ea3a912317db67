"""The ECU: sensor model → control law → semi-active projection → inverse damper model.

One :class:`ECU` per vehicle (all corners at once, arrays). At each control instant the plant
hands it the true signals; it returns the damper command that a real ECU would send, and keeps
what it wanted (``f_wanted``), what the damper can do (``f_target``, after
:func:`~truckride.control.constraint.semi_active_clip`, the one place the constraint lives),
whether that was a clip, and the command. Between control instants the command is held (zero-
order hold); the plant steps the physical damper with it and reports the delivered force.

Adapters connect the same ECU to each plant:

* :func:`cosim_commands` — :func:`truckride.modal.simulate_cosim` (``commands=`` callable);
* :class:`TruckPlugin` — the MuJoCo truck's plugin hook
  (:class:`truckride.truck.simulate.TruckSimulation`, ``plugin=``);
* the quarter-car loops of :mod:`truckride.studies.quarter_car` call :meth:`ECU.update` directly.
"""

from __future__ import annotations

import numpy as np

from truckride._validate import positive
from truckride.control.base import Controller
from truckride.control.constraint import semi_active_clip, semi_active_clip_floats
from truckride.control.kernels import KernelLaw, jit_all
from truckride.control.sensors import SensorModel
from truckride.damper import Damper, IdealVariableDamper, OnOffDamper, inverse_command
from truckride.damper.base import SMALL
from truckride.errors import InputError, UnstableSimulationError

#: memoryless damper types whose envelope and inverse the compiled ECU step evaluates (kind id)
_MEMORYLESS = {IdealVariableDamper: 0, OnOffDamper: 1}

__all__ = ["ECU", "cosim_commands", "TruckPlugin"]


class ECU:
    """A semi-active suspension ECU for ``n`` corners.

    Parameters
    ----------
    controller : Controller
        The control law.
    damper : Damper
        The damper model the ECU inverts (envelope and inverse); the plant steps the same object.
    control_rate : float
        [Hz], default 1 kHz.
    sensors : SensorModel, optional
        Default: noise-free, no latency, integrated velocities.
    """

    def __init__(self, controller: Controller, damper: Damper, *, control_rate: float = 1000.0,
                 sensors: SensorModel | None = None):
        self.controller = controller
        self.damper = damper
        self.control_rate = positive("control_rate", control_rate, "Hz")
        self.dt = 1.0 / self.control_rate
        self.sensors = sensors or SensorModel()
        # inverse_command(method="auto") uses the model's closed form where it has one: call it directly
        self._inverse = getattr(damper, "command_for_force", None)
        # float kernels for a few corners (truckride.damper.base), where the model has both
        env = getattr(damper, "force_envelope_floats", None)
        inv = getattr(damper, "command_for_force_floats", None)
        self._floats = (env, inv) if env is not None and inv is not None else None
        self.n = 0

    def reset(self, n: int) -> None:
        """Reset controller, sensors and damper for a run of ``n`` corners."""
        self.n = int(n)
        self.controller.reset(self.n, self.dt)
        self.sensors.reset(self.n, self.dt)
        self.damper.reset()
        z = np.zeros(self.n)
        self.f_wanted, self.f_target, self.command = z.copy(), z.copy(), z.copy()
        self.clipped = np.zeros(self.n, dtype=bool)
        self._shape = (self.n,)
        self._small = self.n <= SMALL
        # a registered law and a memoryless damper: law, projection and inverse in one compiled call
        d = self.damper
        kind = _MEMORYLESS.get(type(d))
        self._fused = None
        self._own = isinstance(self.controller, KernelLaw)
        self._project = jit_all().ecu_project if self._own else None
        if kind is not None and self._own:
            lo = np.array(np.broadcast_to(np.asarray(d.c_lo, dtype=float), self._shape))
            hi = np.array(np.broadcast_to(np.asarray(d.c_hi, dtype=float), self._shape))
            self._fused = (kind, lo, hi, jit_all().ecu_forces)

    def update(self, t: float, body_acc, wheel_acc, defl, v_rel, body_vel_true=None) -> np.ndarray:
        """One control instant: true plant signals in, damper command out (held until the next).

        After the call, :attr:`f_wanted`, :attr:`f_target`, :attr:`clipped` and :attr:`command`
        are new arrays (safe to keep without copying).

        A registered law (:class:`~truckride.control.kernels.KernelLaw`) with the ideal or on-off
        damper runs law, projection and inverse in one compiled call
        (:func:`~truckride.control.kernels.ecu_forces`, the compiled ECU's own arithmetic). Otherwise,
        for up to :data:`~truckride.damper.base.SMALL` corners and a damper with float kernels
        (``force_envelope_floats``, ``command_for_force_floats``), the envelope, the projection
        (:func:`~truckride.control.constraint.semi_active_clip_floats`) and the inverse run on
        Python floats, ~5 times cheaper than NumPy for 4 corners; all three are bit-identical.

        Parameters
        ----------
        body_acc, wheel_acc : array_like
            [m/s²] per corner.
        defl, v_rel : array_like
            Suspension extension [m] and extension rate [m/s] per corner.
        body_vel_true : array_like, optional
            Exact body velocity, used only by ``SensorModel(velocity="true")``.
        """
        m = self.sensors.measure(t, body_acc, wheel_acc, defl, v_rel, body_vel_true)
        fu = self._fused
        if fu is not None and m.v_rel.shape == self._shape:
            pk = self.controller._current(self.n)
            out = np.empty((3, self.n))
            clipped = np.empty(self.n, dtype=np.bool_)
            if fu[3](pk.T, pk.W, pk.P, pk.S, m.body_acc, m.wheel_acc, m.defl, m.v_rel, m.body_vel,
                          m.wheel_vel, m.f_last, fu[0], fu[1], fu[2], out, clipped):
                raise UnstableSimulationError("damper force is not finite (diverged or invalid input)")
            self.f_wanted, self.f_target, self.command, self.clipped = out[0], out[1], out[2], clipped
            self.sensors.applied(out[1])
            return out[2]
        fl = self._floats
        if self._own and fl is not None and self._small and m.v_rel.shape == self._shape:
            # a registered law and a damper with float kernels: envelope, then law and projection in
            # one compiled call, then the inverse
            vl = m.v_rel.tolist()
            xl = m.defl.tolist()
            env = np.array(fl[0](vl, xl))
            law = self.controller
            pk = law._pk
            if pk is None or law._stale or law._composite or pk.n not in (-1, self.n):
                pk = law._current(self.n)
            out = np.empty((2, self.n))
            clipped = np.empty(self.n, dtype=np.bool_)
            self._project(pk.T, pk.W, pk.P, pk.S, m.body_acc, m.wheel_acc, m.defl, m.v_rel, m.body_vel, m.wheel_vel,
                          m.f_last, env, out, clipped)
            f = out[1]
            self.command = cmd = np.array(fl[1](f.tolist(), xl, vl))
            self.f_wanted, self.f_target, self.clipped = out[0], f, clipped
            self.sensors.applied(f)
            return cmd
        fw = self.controller.force(m)
        if not self._own:  # a registered law returns a new float array; others are copied
            fw = np.array(fw, dtype=float)
        if fl is not None and self._small and fw.shape == self._shape:
            vl = m.v_rel.tolist()
            xl = m.defl.tolist()
            lo, hi = fl[0](vl, xl)
            fs, cl = semi_active_clip_floats(fw.tolist(), vl, lo, hi)
            self.command = np.array(fl[1](fs, xl, vl))
            f = np.array(fs)
            clipped = np.array(cl)
        else:
            lo, hi = self.damper.force_envelope(m.v_rel, m.defl)
            f, clipped = semi_active_clip(fw, m.v_rel, lo, hi)
            inv = self._inverse
            self.command = np.array(inv(f, m.defl, m.v_rel) if inv is not None else
                                    inverse_command(self.damper, f, m.defl, m.v_rel), dtype=float)
        self.f_wanted, self.f_target, self.clipped = fw, f, clipped
        self.sensors.applied(f)
        return self.command


def cosim_commands(ecu: ECU, axles, log: dict | None = None):
    """A ``commands(k, y)`` callable for :func:`truckride.modal.simulate_cosim`, one ECU corner per axle.

    ``axles`` are the keys of the ``dampers`` mapping given to ``simulate_cosim`` (which resolves
    each to a force input, :func:`truckride.modal.response.damper_input`: ``"front"`` on the
    pitch-plane model, ``"susp"`` on the quarter car). Per axle ``a`` the ECU reads the first of
    these outputs that the model has: the body accelerometer ``frame_<a>_acc`` (pitch-plane model)
    or ``body_acc`` (quarter car), the wheel accelerometer ``<a>_axle_acc`` or ``wheel_acc``, and
    the height sensor ``<a>_susp_defl``/``<a>_susp_rate`` or ``susp_defl``/``susp_rate``
    (compression positive there, negated into extension). ``simulate_cosim`` hands over the outputs
    with the damper forces held from the previous sample, which is what the accelerometers read
    just before the update, so they are used as they come.

    The names are resolved from the outputs at the first call of each run; ``.bind(model)``
    resolves them at once instead (and fails early on a model without them).

    Parameters
    ----------
    ecu : ECU
    axles : str or sequence of str
        Damper keys, in the order of the ECU's corners.
    log : dict, optional
        Filled with per-step ``f_wanted``, ``f_target``, ``clipped`` arrays.
    """
    axles = [axles] if isinstance(axles, str) else list(axles)
    st: dict = {}

    def resolve(outputs):
        def pick(*cands):
            for c in cands:
                if c in outputs:
                    return c
            raise InputError(f"model has none of the outputs {', '.join(cands)}")

        return ([pick(f"frame_{a}_acc", "body_acc") for a in axles],
                [pick(f"{a}_axle_acc", "wheel_acc") for a in axles],
                [pick(f"{a}_susp_defl", "susp_defl") for a in axles],
                [pick(f"{a}_susp_rate", "susp_rate") for a in axles])

    def commands(k, y):
        if k == 0:
            if not st.get("bound"):
                st["names"] = resolve(y)
            ecu.reset(len(axles))
        body, wheel, defl_n, rate_n = st["names"]
        ba = np.array([y[n] for n in body])
        wa = np.array([y[n] for n in wheel])
        defl = -np.array([y[n] for n in defl_n])
        rate = -np.array([y[n] for n in rate_n])
        u = ecu.update(k * ecu.dt, ba, wa, defl, rate)
        if log is not None:
            for key in ("f_wanted", "f_target", "clipped"):
                log.setdefault(key, []).append(getattr(ecu, key))  # new arrays every update
        return {a: float(u[i]) for i, a in enumerate(axles)}

    def bind(model):
        st["names"] = resolve(model.outputs)
        st["bound"] = True
        return commands

    commands.bind = bind
    return commands


class TruckPlugin:
    """Plugs an :class:`ECU` into the MuJoCo truck (:class:`truckride.truck.simulate.DamperPlugin`).

    Per corner ``<axle>_<side>``, the body accelerometer is the frame site above the axle
    (``frame_<axle>``), the wheel accelerometer the axle site (``axle_<axle>``), z components;
    the truck's leaf compression and its rate are negated into extension. The plugin steps the
    damper model itself (the truck has none) and returns its tension, which is the truck's
    compression-direction force convention (a passive damper returns ``-c · compression rate``).

    The accelerometer views of ``meas.acc`` (updated in place by the truck) are looked up once per
    run, not per step.

    Parameters
    ----------
    ecu : ECU
    log : bool
        Keep per-step ``t``, ``f_wanted``, ``f_target``, ``f_delivered``, ``clipped`` in :attr:`log`.
    """

    def __init__(self, ecu: ECU, *, log: bool = True):
        self.ecu = ecu
        self.keep_log = bool(log)
        self.log: dict[str, list] = {}

    def reset(self, info) -> None:
        corners = list(info.corners)
        self._axle = [c.rsplit("_", 1)[0] for c in corners]
        self.ecu.reset(len(corners))
        self._dt = float(info.control_period)
        self._acc_of = None  # (meas.acc dict, body views, wheel views), found at the first step
        self.log = {"t": [], "f_wanted": [], "f_target": [], "f_delivered": [], "clipped": []}

    def _views(self, acc: dict):
        body = [acc.get(f"frame_{a}") for a in self._axle]
        wheel = [acc.get(f"axle_{a}") for a in self._axle]
        self._acc_of = (acc, body, wheel)
        return self._acc_of

    def step(self, t: float, meas):
        ba = getattr(meas, "body_acc_z", None)
        if ba is not None:  # per-corner readings from the engine (the batch engine has no site views)
            ba = np.array(ba, dtype=float)
            wa = np.array(meas.wheel_acc_z, dtype=float)
        else:
            src = self._acc_of
            if src is None or src[0] is not meas.acc:
                src = self._views(meas.acc)
            ba = np.array([0.0 if s is None else float(s[2]) for s in src[1]])
            wa = np.array([0.0 if s is None else float(s[2]) for s in src[2]])
        defl = -np.asarray(meas.deflection, dtype=float)
        vel = -np.asarray(meas.deflection_rate, dtype=float)
        ecu = self.ecu
        vt = getattr(meas, "body_vel_z", None)  # the truck's exact ẋ1, for SensorModel(velocity="true") only
        cmd = ecu.update(t, ba, wa, defl, vel, None if vt is None else np.asarray(vt, dtype=float))
        f = np.array(ecu.damper.step(defl, vel, self._dt, cmd), dtype=float)
        if self.keep_log:
            lg = self.log  # the ECU's arrays are new every update: no copies needed
            lg["t"].append(t)
            lg["f_wanted"].append(ecu.f_wanted)
            lg["f_target"].append(ecu.f_target)
            lg["f_delivered"].append(f)
            lg["clipped"].append(ecu.clipped)
        return f
