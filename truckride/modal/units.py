"""The units of an articulated pitch-plane model: each unit's flexible frame, the couplings
between them, and the static loads of the assembled model.

Model
-----
Every unit (the lead truck or tractor, each trailer of :attr:`VehicleParams.trailers`) has its own
frame: rigid bounce + pitch + ``n_modes`` bending modes of *its* loaded free-free beam (its bare
frame and the items welded to it, :func:`truckride.modal.pitch_plane.frame_modes`), the modal
coordinates of unit ``u`` named ``<u>_frame_<mode>`` (the lead's plain ``frame_<mode>``).  Stations
are on the vehicle's one station axis; unit ``u``'s beam coordinate is ``ξ = x − x₀(u)`` with
``x₀`` its ``frame_start``.

A fifth wheel couples a trailer to the unit towing it at the coupling station ``x_c``: pitch free,
vertical displacement common — the articulated pitch-plane vehicle of Cole & Cebon
(D. J. Cole and D. Cebon, "Validation of an articulated vehicle simulation", *Vehicle System
Dynamics* 21 (1992) 197–223: tractor and semitrailer each a heave/pitch body, the fifth wheel a
pin).  Here the pin is held **by elimination**: the constraint

    g·q = w_trailer(x_c) − w_towing(x_c) = 0                                            (1)

is solved for the trailer's rigid bounce coordinate (its bounce shape is 1 along the frame), so
the trailer keeps its pitch (about its loaded centre of mass) and bending coordinates and rides on
the towing frame at the kingpin (:meth:`truckride.modal.system.SystemBuilder.constrain`:
``q = T q_r``, the model ``Tᵀ M T`` ...).  The pin's load is the Lagrange multiplier of (1),
recovered from the full equations ``λ = (M q̈ + C q̇ + K q − E u)_e`` at the eliminated DOF: the
output ``<trailer>_coupling_force`` [N] (load on the plate +; about static equilibrium; in
:func:`~truckride.modal.pitch_plane.static_deflections` its static value, as the tire forces',
since there ``q̈ = g r`` stands for the weight) and :func:`static_loads`.  ``coupling=k`` [N/m]
replaces the pin by a vertical spring of rate ``k`` between the two frames (a compliant plate:
its stiff limit is the pin, its soft limit two separate bodies).

The coupling's roll stiffness acts out of this plane; its pitch friction moment is left out (a
free pivot, linear model).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from types import SimpleNamespace

import numpy as np

from truckride.errors import InputError
from truckride.params import GRAVITY
from truckride.params.vehicle import LEAD_UNIT

__all__ = ["UnitFrame", "unit_view", "add_unit_frame", "add_couplings", "static_loads", "StaticLoads"]


@dataclass(frozen=True)
class UnitFrame:
    """One unit's frame in a :class:`~truckride.modal.system.SystemBuilder`.

    Attributes
    ----------
    name : str
        Unit name (``"lead"`` or the trailer's).
    prefix : str
        Prefix of its DOF and output names (``""`` for the lead unit, ``"<name>_"`` else).
    x0 : float
        Station of its frame's front end [m].
    length : float
        Frame length [m].
    modes, beam :
        :class:`truckride.flex_chassis.Modes` of the loaded frame and its
        :class:`~truckride.flex_chassis.BeamProperties`.
    dofs : slice
        Its modal coordinates in the builder.
    """

    name: str
    prefix: str
    x0: float
    length: float
    modes: object
    beam: object
    dofs: slice

    def pt(self, x: float) -> np.ndarray:
        """Map from ``q`` (DOFs up to this frame's) to the frame's displacement at station ``x`` [m]."""
        v = np.zeros(self.dofs.stop)
        v[self.dofs] = self.modes.shapes(np.array([x - self.x0]))[:, 0]
        return v

    def slope(self, x: float) -> np.ndarray:
        """Map from ``q`` to the frame's slope ``w'`` at station ``x`` [rad]."""
        v = np.zeros(self.dofs.stop)
        v[self.dofs] = self.modes.shapes(np.array([x - self.x0]), 1)[:, 0]
        return v

    @property
    def bounce(self) -> str:
        """Name of its rigid bounce DOF."""
        return f"{self.prefix}frame_{self.modes.names[0]}"

    def on_frame(self, x: float) -> bool:
        return self.x0 - 1e-12 <= x <= self.x0 + self.length + 1e-12


def unit_view(params, unit: str):
    """What :func:`~truckride.modal.pitch_plane.frame_modes` reads of one unit (``frame`` and
    ``lumped``, the items' stations on the unit's own beam axis) and its frame start [m].

    The lead unit is ``params`` itself (stations already from its frame's front end).
    """
    if unit == LEAD_UNIT:
        return params, 0.0
    t = params.trailer(unit)
    x0 = t.frame_start
    lumped = tuple(dataclasses.replace(m, x=m.x - x0) for m in t.lumped)
    return SimpleNamespace(frame=t.frame, lumped=lumped, name=t.name), x0


def add_unit_frame(sb, unit: str, x0: float, length: float, modes, beam) -> UnitFrame:
    """Add unit ``unit``'s frame modes to ``sb`` (mass ``diag(m_n)``, stiffness ``diag(m_n ω_n²)``,
    Kelvin–Voigt damping ``τ K``, thesis eqs. 3.12–3.15 and 2.38) and return its :class:`UnitFrame`.

    ``modes, beam``: :func:`~truckride.modal.pitch_plane.frame_modes` of :func:`unit_view`'s view;
    ``x0``, ``length``: the frame's front-end station and length [m].
    """
    prefix = "" if unit == LEAD_UNIT else f"{unit}_"
    names = [f"{prefix}frame_{n}" for n in modes.names]
    sl = sb.add_body(names, np.diag(modes.modal_mass), np.diag(modes.modal_stiffness),
                     np.diag(beam.mu_I * modes.modal_stiffness))
    return UnitFrame(unit, prefix, float(x0), float(length), modes, beam, sl)


def add_couplings(sb, params, frames: dict, coupling="pin") -> dict:
    """Couple every trailer to the unit towing it at its kingpin, eq. (1).

    Parameters
    ----------
    sb : SystemBuilder
    params : VehicleParams
    frames : dict
        Unit name -> :class:`UnitFrame`.
    coupling : "pin" or float
        ``"pin"``: the constraint (1) by elimination of the trailer's bounce; a rate [N/m] (>= 0):
        a vertical spring ``<trailer>_coupling`` between the frames (compression: trailer down on
        the towing frame).

    Returns
    -------
    dict
        Trailer name -> ``"pin"`` or the spring rate [N/m] (the model's ``meta["couplings"]``).
    """
    if isinstance(coupling, str):
        if coupling != "pin":
            raise InputError(f"coupling = {coupling!r}; allowed: 'pin' or a vertical rate >= 0 N/m")
        rate = None
    else:
        rate = float(coupling)
        if not rate >= 0.0 or not np.isfinite(rate):
            raise InputError(f"coupling rate = {coupling!r} N/m; allowed: a finite rate >= 0 N/m, or 'pin'")
    out = {}
    for t in params.trailers:
        xc = t.coupling.x
        tow, trl = frames[t.towed_by], frames[t.name]
        if rate is None:
            # the trailer's bounce shape is 1 along its frame: eliminable wherever the kingpin is
            sb.constrain(f"{t.name}_coupling", sb.pad(trl.pt(xc)) - sb.pad(tow.pt(xc)), trl.bounce)
            out[t.name] = "pin"
        else:
            sb.spring(f"{t.name}_coupling", trl.pt(xc), tow.pt(xc), rate, 0.0)  # the trailer on top
            out[t.name] = rate
    return out


@dataclass(frozen=True)
class StaticLoads:
    """Static loads of a pitch-plane model (:func:`static_loads`).

    Attributes
    ----------
    axle_loads : dict
        Axle name -> static spring load [N] (what the axle carries from above: its tire load
        less its own weight), ``params.axles`` order.
    coupling_loads : dict
        Trailer name -> vertical load of its coupling [N] (down on the towing unit, up on the
        trailer).
    tire_loads : dict
        Axle name -> static tire load [N].
    weight : float
        Total weight ``g Σ m`` the model carries [N].
    """

    axle_loads: dict
    coupling_loads: dict
    tire_loads: dict
    weight: float


def static_loads(model, g: float = GRAVITY, *, unsprung_weight: bool = True) -> StaticLoads:
    """Static axle, tire and coupling loads of a model from
    :func:`~truckride.modal.pitch_plane.build_pitch_plane` under gravity ``g`` [m/s²].

    ``q = K⁻¹ f`` with ``f = −g M r`` (the model's rigid translation ``r``); a pin's load is the
    multiplier of its constraint (:meth:`~truckride.modal.system.SystemBuilder.constraint_forces`),
    a coupling spring's its force.  ``unsprung_weight=False`` leaves the axles' own weight out of
    ``f`` (their tires then carry the spring loads alone): the load case of
    :func:`truckride.params.statics.static_solution`, whose series leaf–tire supports carry only
    the sprung weight — with it, each axle's own weight settles its tires by ``m_u g / k_t``,
    which shifts the shares of a unit on more than two supports slightly.
    """
    p = model.meta.get("params_object")
    sb = model.builder
    if p is None or sb is None:
        raise InputError("static_loads needs a model from build_pitch_plane (its params and builder)")
    r_full = np.array(model.meta.get("rigid_translation_full", model.meta["rigid_translation"]), float)
    if not unsprung_weight:
        for a in p.axles:
            r_full[sb.dofs.index(f"{a.name}_axle")] = 0.0
    M, K, _, _, _ = sb.assemble()
    M = 0.5 * (M + M.T)
    f_full = -g * M @ r_full
    if sb.constraints:
        T, keep = sb.reduction()
    else:
        T, keep = np.eye(sb.n), list(range(sb.n))
    f_r = T.T @ f_full
    q_r = np.zeros(len(keep))
    free = np.all(model.K == 0.0, axis=1) & (f_r == 0.0)  # a surge held only by its damper
    q_r[~free] = np.linalg.solve(model.K[np.ix_(~free, ~free)], f_r[~free])
    x = np.concatenate([q_r, np.zeros_like(q_r)])
    y = dict(zip(model.outputs, model.C @ x, strict=True))
    tire = {a.name: float(y[f"{a.name}_tire_force"]) for a in p.axles}
    axle = {a.name: tire[a.name] - (g * a.unsprung_mass if unsprung_weight else 0.0) for a in p.axles}
    coup = {}
    if sb.constraints:
        lam = sb.constraint_forces(q_r, f_full)
        coup.update({t.name: lam[f"{t.name}_coupling"] for t in p.trailers if f"{t.name}_coupling" in lam})
    for t in p.trailers:
        if t.name not in coup:
            coup[t.name] = float(y[f"{t.name}_coupling_force"])
    return StaticLoads(axle, coup, tire, float(g * r_full @ M @ r_full))
