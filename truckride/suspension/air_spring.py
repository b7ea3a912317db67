"""Air spring: polytropic gas in a bag, an auxiliary reservoir through a pipe, a levelling valve.

Convention: ``x`` is the **compression** of the bag from its design (ride) height [m], positive in
bump (``x = z0 − z`` with the bag height ``z``), as the leaf deflection δ of
:mod:`truckride.leaf_friction`; forces are positive pushing the axle and the frame apart; pressures
``p`` are absolute [Pa] unless a name says *gauge*; ``p_atm`` = :data:`P_ATM`.

**Geometry.**  The effective area (force per unit gauge pressure) varies linearly with height about
the design height (a rolling lobe on a shaped piston: the area grows or shrinks with the piston's
profile as the bag rolls on it)::

    A_e(x) = A0 + a1 x                        a1 = dA_e/dx  (per unit compression)          (1)

and the bag volume follows, by choice, the **same** area (an ideal piston: the volume swept is the
area the pressure acts on)::

    V(x) = V0 − ∫0^x A_e dx' = V0 − A0 x − a1 x²/2                                          (2)

or, where a data sheet gives a separate volume slope A_v = −dV/dx (a real bellows sweeps a volume
that differs from its effective area), ``V(x) = V0 − A_v x`` (``volume_slope``).

**Gas.**  Each chamber (bag b, reservoir r) is polytropic with one index ``n`` (1 isothermal: slow;
1.4 adiabatic: fast; measured effective indices lie between, and their values are themselves a
subject of study — J. Vib. Control 2017, doi:10.1177/1077546317730243, "measured polytropic indexes
that contradict the traditional assumptions"), about a reference (charge) state (p_ref, ρ_ref =
p_ref / (R T))::

    p = p_ref (ρ / ρ_ref)^n,   ρ = m / V;    closed bag: p V^n = const                        (3)
    F = (p_b − p_atm) A_e(x)                                                                 (4)

The gas entering a chamber takes that chamber's state on the same polytrope (one "entropy" for
both chambers: the simplification that makes the chambers two polytropic springs, as in the
linearised models cited below; with n = 1 it is exact for isothermal air).

**Static rate** (closed bag, derived from (2)–(4): the gas term and the area-change term)::

    k = dF/dx = n p_b A_e A_v / V + (p_b − p_atm) a1          (A_v = A_e with (2))           (5)

natural frequency of a mass M on it: f = √(k/M) / 2π.

**Reservoir through a pipe, linearised.**  The system of Nieto, Morales, González, Chicharro &
Pintado, "An analytical model of pneumatic suspensions based on an experimental characterization",
J. Sound Vib. 313 (2008) 290–307 (air spring, auxiliary tank and connecting pipe; a nonlinear fluid
model, then linearised: stiffness, damping and transmissibility strongly depend on the three
parts' sizes) and of Quaglia & Sorli, "Air suspension dimensionless analysis and design procedure",
Veh. Syst. Dyn. 35 (2001); Berg, "A three-dimensional airspring model with friction and orifice
damping", Veh. Syst. Dyn. 33 suppl. (1999) 528–539, superposes elastic, friction and viscous forces,
the latter from the flow in the surge pipe — the element below in its parallel form (spring ∥
(spring + damper in series)).  Only the abstracts of Nieto and Berg and the title of Quaglia &
Sorli could be read in the stored sources: eqs. (6)–(8) are derived here, not copied.  A mass flow
ṁ = G (p_b − p_r) from bag to reservoir (G [kg/(s·Pa)]: a laminar pipe, Hagen–Poiseuille
G = ρ π d⁴ / (128 μ L), valid below Re ≈ 2300) and (3) linearised about p0, ρ0 give, with the
transferred gas written as an equivalent displacement y = δm_r / (ρ0 A_v)::

    k_bag = n p0 A_e A_v / V_b,   k_res = n p0 A_e A_v / V_r,   c = ρ0 A_e A_v / G           (6)
    k_bag (x − y) = k_res y + c ẏ,     F = k_bag (x − y) + k_a x,   k_a = (p0 − p_atm) a1

a Zener (standard linear solid) element: the bag's spring in series with (reservoir spring ∥
damper), the area term in parallel.  Its complex stiffness::

    K(ω) = k_a + k_bag (k_res + iωc) / (k_bag + k_res + iωc)                                 (7)
    ω → ∞:  k_a + k_bag                       (bag alone: the pipe is shut by its resistance)
    ω → 0:  k_a + n p0 A_e A_v / (V_b + V_r)  (bag + reservoir volume)

and its loss factor η = Im K / Re K = k_bag² ωc / (α + β ω²c²), α = (k_bag + k_res)(k_bag k_res +
k_a (k_bag + k_res)), β = k_bag + k_a, peaks at::

    ω* = √(α/β) / c,    η_max = k_bag² / (2 √(αβ))                                          (8)

(k_a = 0: ω* = √(k_res (k_bag + k_res)) / c, η_max = k_bag / (2 √(k_res (k_bag + k_res)))).

**Nonlinear per-step law** (:func:`air_spring_step`): the gas masses (m_b, m_r) are the state; a
step sets the bag volume at the new compression, exchanges gas through the pipe with the laminar
law or the ISO 6358 compressible orifice law (ISO 6358-1: q_m = C p_up ρ_0 √(T_0/T) for p_dn/p_up ≤
b, times √(1 − ((p_dn/p_up − b)/(1 − b))²) above b; ρ_0 = 1.185 kg/m³, T_0 = 293.15 K, the ISO 8778
reference atmosphere — the standard's well-known form, its text not read here; the 2013 edition's
subsonic exponent m is 0.5 here and its laminar zone near p_dn → p_up is not modelled), then lets the levelling valve fill or exhaust, and returns the force (4).
The exchange is the exact solution of the linearised relaxation with its coefficients frozen over
the step (a secant conductance G_s = q_m/|Δp| for the orifice law)::

    Δm = Δm_eq (1 − exp(−G_s s dt)),   Δm_eq = (m_b V_r − m_r V_b)/(V_b + V_r),   s = Δp/Δm_eq  (9)

(Δm_eq: the transfer that equalises the pressures, equal densities on one polytrope; s → n p_b/m_b
+ n p_r/m_r for a small Δp), which moves towards equal pressures and never past them:
**unconditionally stable** in the gas.  The force is a stiff spring for the mechanical integrator
that calls it (rate (5), up to k_a + k_bag): that integrator's own limit (dt < 2/ω for an explicit
one) is the only one.  The law is first order in dt (operator splitting: volume, then flow, then
valve).

**Levelling valve** (Altair MotionSolve *AirSpring* entity: a dead band about the ride height,
filling from the supply below it, exhausting to atmosphere above it).  Outside ±d for longer than
the delay, the valve passes a constant mass flow q [kg/s] (a choked supply orifice) into the bag
while p_b < p_supply (x > d, the body has sunk) or out of it while p_b > p_atm (x < −d).  After a
load step W0 → W1 from the design height, the body settles with the valve closing at the band's
edge x_e = ±d; the gas to add (both chambers, equal pressures at the end) and the levelling time::

    Δm = ρ(p1) (V_b(x_e) + V_r) − ρ(p0) (V_b(0) + V_r),   p1 = p_atm + W1/A_e(x_e),
    p0 = p_atm + W0/A0,   ρ(p) = ρ_ref (p/p_ref)^(1/n),     t = delay + |Δm| / q             (10)

(quasi-static: the body's and the reservoir's lags add a fraction of a second).

Every function here takes plain floats; :func:`air_spring_step` does scalar float arithmetic on a
packed float tuple (:func:`pack`) only, so ``numba.extending.register_jitable`` can wrap it as is
(:func:`register_jitable_kernels` registers it and the flow law it calls).
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

__all__ = [
    "FLOW_LAWS",
    "N_PACKED",
    "P_ATM",
    "R_AIR",
    "AirSpringZener",
    "air_spring_step",
    "bag_volume",
    "closed_bag_force",
    "closed_bag_pressure",
    "closed_bag_work",
    "complex_stiffness",
    "equalise_bags",
    "effective_area",
    "gas_mass",
    "initial_state",
    "iso6358_mass_flow",
    "laminar_pipe_conductance",
    "levelling_mass",
    "levelling_time",
    "natural_frequency",
    "pack",
    "packed_pressure",
    "peak_loss_factor",
    "register_jitable_kernels",
    "step",
    "static_rate",
    "zener_model",
]

P_ATM = 101325.0  #: standard atmosphere [Pa]
R_AIR = 287.05  #: specific gas constant of dry air [J/(kg·K)]
MU_AIR = 1.81e-5  #: dynamic viscosity of air at 20 °C [Pa·s]
RHO_ANR = 1.185  #: ISO 8778 standard reference atmosphere density (20 °C, 100 kPa, 65 % RH) [kg/m³]
T_ANR = 293.15  #: ISO 8778 reference temperature [K]

#: flow laws of the pipe between bag and reservoir, by their code in :func:`pack`
FLOW_LAWS = {"none": 0.0, "laminar": 1.0, "iso6358": 2.0}

# positions in the packed parameter tuple (see pack)
_A0, _A1, _V0, _AV0, _AV1, _VR, _N, _PREF, _RREF, _PATM = range(10)
_LAW, _G, _C, _B, _T, _VALVE, _BAND, _Q, _PSUP, _DELAY = range(10, 20)
N_PACKED = 20


# ---------------------------------------------------------------------------------------- geometry
def effective_area(x, area, area_slope=0.0):
    """Effective area A_e [m²] at compression ``x`` [m], eq. (1)."""
    return area + area_slope * x


def bag_volume(x, volume, area, area_slope=0.0, volume_slope=None):
    """Bag volume [m³] at compression ``x`` [m], eq. (2): V0 − ∫A_e dx (``volume_slope`` None) or
    V0 − A_v x with a separately given volume slope A_v [m²]."""
    if volume_slope is None:
        return volume - (area + 0.5 * area_slope * x) * x
    return volume - volume_slope * x


def closed_bag_pressure(x, p0, volume, area, area_slope=0.0, n=1.0, volume_slope=None):
    """Absolute pressure [Pa] of a closed bag charged to ``p0`` [Pa abs] at x = 0: p0 (V0/V)^n."""
    return p0 * (volume / bag_volume(x, volume, area, area_slope, volume_slope)) ** n


def closed_bag_force(x, p0, volume, area, area_slope=0.0, n=1.0, volume_slope=None, p_atm=P_ATM):
    """Force [N] of a closed bag, eq. (4): (p − p_atm) A_e."""
    p = closed_bag_pressure(x, p0, volume, area, area_slope, n, volume_slope)
    return (p - p_atm) * effective_area(x, area, area_slope)


def closed_bag_work(x, p0, volume, area, area_slope=0.0, n=1.0, p_atm=P_ATM):
    """Work [J] done on a closed bag compressed from 0 to ``x``, ∫F dx with the volume (2)
    (A_v = A_e): −∫(p − p_atm) dV = (p V − p0 V0)/(n − 1) + p_atm (V − V0), or
    p0 V0 ln(V0/V) + p_atm (V − V0) for n = 1.  A potential: no loss over a closed cycle."""
    v = bag_volume(x, volume, area, area_slope)
    p = p0 * (volume / v) ** n
    if abs(n - 1.0) < 1e-12:
        gas = p0 * volume * np.log(volume / v)
    else:
        gas = (p * v - p0 * volume) / (n - 1.0)
    return gas + p_atm * (v - volume)


def static_rate(p_abs, area, volume, area_slope=0.0, n=1.0, volume_slope=None, p_atm=P_ATM):
    """Static (closed-bag, tangent) rate [N/m] at pressure ``p_abs`` [Pa abs], eq. (5):
    n p A_e A_v / V + (p − p_atm) a1, with A_v = A_e unless ``volume_slope`` is given."""
    av = area if volume_slope is None else volume_slope
    return n * p_abs * area * av / volume + (p_abs - p_atm) * area_slope


def natural_frequency(rate, mass):
    """Undamped natural frequency [Hz] of a mass [kg] on a rate [N/m]: √(k/M)/2π."""
    return np.sqrt(rate / mass) / (2.0 * math.pi)


# ------------------------------------------------------------------------- reservoir, linearised
class AirSpringZener(NamedTuple):
    """The linearised bag + reservoir + pipe, eq. (6): k_bag, k_res, k_area [N/m], c [N·s/m]."""

    k_bag: float
    k_res: float
    c: float
    k_area: float


def laminar_pipe_conductance(diameter, length, density, viscosity=MU_AIR):
    """Mass-flow conductance G [kg/(s·Pa)] of a laminar (Hagen–Poiseuille) pipe: ρ π d⁴/(128 μ L)."""
    return density * math.pi * diameter ** 4 / (128.0 * viscosity * length)


def zener_model(p_abs, area, bag_volume, reservoir_volume, conductance, n=1.0, area_slope=0.0,
                volume_slope=None, temperature=T_ANR, p_atm=P_ATM, density=None) -> AirSpringZener:
    """The Zener element (6) of a bag at ``p_abs`` [Pa abs] with a reservoir through a pipe of
    linear mass-flow conductance ``conductance`` [kg/(s·Pa)]; the gas density is p/(R T) unless
    ``density`` [kg/m³] is given."""
    av = area if volume_slope is None else volume_slope
    rho = p_abs / (R_AIR * temperature) if density is None else density
    return AirSpringZener(
        k_bag=n * p_abs * area * av / bag_volume,
        k_res=n * p_abs * area * av / reservoir_volume,
        c=rho * area * av / conductance,
        k_area=(p_abs - p_atm) * area_slope,
    )


def complex_stiffness(omega, z: AirSpringZener):
    """Complex stiffness K(ω) [N/m] of eq. (7) at circular frequencies ``omega`` [rad/s]."""
    w = np.asarray(omega, dtype=float)
    jwc = 1j * w * z.c
    return z.k_area + z.k_bag * (z.k_res + jwc) / (z.k_bag + z.k_res + jwc)


def peak_loss_factor(z: AirSpringZener):
    """``(omega_peak [rad/s], eta_max)`` of the loss factor Im K / Re K, eq. (8)."""
    kb, kr, ka, c = z.k_bag, z.k_res, z.k_area, z.c
    alpha = (kb + kr) * (kb * kr + ka * (kb + kr))
    beta = kb + ka
    return math.sqrt(alpha / beta) / c, kb * kb / (2.0 * math.sqrt(alpha * beta))


# ---------------------------------------------------------------------------------- flow laws
def iso6358_mass_flow(p_up, p_dn, sonic_conductance, critical_ratio, temperature=T_ANR):
    """Mass flow [kg/s] from ``p_up`` to ``p_dn`` [Pa abs] through a component of ISO 6358 sonic
    conductance C [m³/(s·Pa), ANR] and critical pressure ratio b (exponent m = 0.5); 0 if
    p_dn ≥ p_up.  Scalar floats (numba-compilable)."""
    if p_dn >= p_up:
        return 0.0
    choked = sonic_conductance * p_up * RHO_ANR * math.sqrt(T_ANR / temperature)
    r = p_dn / p_up
    if r <= critical_ratio:
        return choked
    s = (r - critical_ratio) / (1.0 - critical_ratio)
    return choked * math.sqrt(1.0 - s * s)


# --------------------------------------------------------------------------- per-step nonlinear law
def pack(area, volume, *, area_slope=0.0, volume_slope=None, reservoir_volume=0.0, n=1.0,
         charge_pressure=P_ATM + 6.0e5, temperature=T_ANR, p_atm=P_ATM, flow_law="laminar",
         conductance=0.0, sonic_conductance=0.0, critical_ratio=0.5, valve=False, dead_band=0.0,
         valve_flow=0.0, supply_pressure=P_ATM + 8.0e5, valve_delay=0.0) -> tuple:
    """The parameters of :func:`air_spring_step` as one tuple of :data:`N_PACKED` floats.

    Geometry (1)–(2); ``n`` the polytropic index; the reference state of (3) is
    ``charge_pressure`` [Pa abs] with ρ_ref = p/(R T) at ``temperature`` [K]; ``flow_law`` one of
    :data:`FLOW_LAWS` with ``conductance`` [kg/(s·Pa)] (laminar) or ``sonic_conductance``
    [m³/(s·Pa)] and ``critical_ratio`` (ISO 6358); ``reservoir_volume`` 0 or flow law ``none``: no
    reservoir.  The valve (``valve=True``): ``dead_band`` [m], ``valve_flow`` [kg/s],
    ``supply_pressure`` [Pa abs], ``valve_delay`` [s].
    """
    if volume_slope is None:
        av0, av1 = area, area_slope
    else:
        av0, av1 = volume_slope, 0.0
    law = FLOW_LAWS[flow_law]
    if reservoir_volume <= 0.0:
        law = 0.0
    rho_ref = charge_pressure / (R_AIR * temperature)
    return (float(area), float(area_slope), float(volume), float(av0), float(av1),
            float(reservoir_volume), float(n), float(charge_pressure), float(rho_ref), float(p_atm),
            law, float(conductance), float(sonic_conductance), float(critical_ratio),
            float(temperature), 1.0 if valve else 0.0, float(dead_band), float(valve_flow),
            float(supply_pressure), float(valve_delay))


def gas_mass(p_abs, volume, params):
    """Gas mass [kg] in ``volume`` [m³] at ``p_abs`` on the polytrope (3) of ``params`` (:func:`pack`):
    ρ_ref (p/p_ref)^(1/n) V."""
    return params[_RREF] * (p_abs / params[_PREF]) ** (1.0 / params[_N]) * volume


def _bag_volume_packed(x, P):
    return P[_V0] - (P[_AV0] + 0.5 * P[_AV1] * x) * x


def packed_pressure(mb, x, params):
    """Absolute bag pressure [Pa] of gas mass ``mb`` [kg] at compression ``x`` [m], eq. (3) with
    the packed ``params`` (:func:`pack`): p_ref (m_b / (V(x) ρ_ref))^n."""
    P = params
    return P[_PREF] * (mb / (_bag_volume_packed(x, P) * P[_RREF])) ** P[_N]


def initial_state(params, gauge_pressure=None, x=0.0):
    """``(m_b, m_r, t_out)``: both chambers at one pressure (the charge pressure, or
    ``gauge_pressure`` [Pa] above p_atm) with the bag at compression ``x``; valve timer 0."""
    p = params[_PREF] if gauge_pressure is None else params[_PATM] + gauge_pressure
    mb = gas_mass(p, _bag_volume_packed(x, params), params)
    mr = gas_mass(p, params[_VR], params) if params[_VR] > 0.0 else 0.0
    return (mb, mr, 0.0)


def air_spring_step(mb, mr, t_out, x, dt, P):
    """One step of the nonlinear air spring: ``(m_b, m_r, t_out, force)`` after ``dt`` [s].

    Parameters
    ----------
    mb, mr : float
        Gas masses [kg] of bag and reservoir at the start of the step (:func:`initial_state`).
    t_out : float
        Time [s] the height has been outside the valve's dead band (0 inside it).
    x : float
        Compression [m] of the bag at the end of the step (keep V(x) > 0: no check here).
    dt : float
        Step [s], any length (the gas exchange (9) is unconditionally stable).
    P : tuple of float
        :func:`pack`'s tuple.

    Returns
    -------
    mb, mr, t_out, force : float
        The state at the end of the step and the force (4) [N] with it.

    Scalar float arithmetic and tuple indexing only: ``numba.extending.register_jitable`` can wrap
    it (and :func:`iso6358_mass_flow`, which it calls) unchanged.
    """
    n = P[_N]
    pref = P[_PREF]
    rref = P[_RREF]
    pa = P[_PATM]
    area = P[_A0] + P[_A1] * x
    vb = P[_V0] - (P[_AV0] + 0.5 * P[_AV1] * x) * x
    pb = pref * (mb / (vb * rref)) ** n
    law = P[_LAW]
    if law > 0.5:
        vr = P[_VR]
        pr = pref * (mr / (vr * rref)) ** n
        dp = pb - pr
        # equal pressures on one polytrope are equal densities: the transfer that equalises
        dm_eq = (mb * vr - mr * vb) / (vb + vr)
        if dp * dm_eq > 0.0:  # (both 0 at equal pressures; opposite signs only by round-off)
            if law < 1.5:
                g = P[_G]
            elif dp > 0.0:
                g = iso6358_mass_flow(pb, pr, P[_C], P[_B], P[_T]) / dp
            else:
                g = iso6358_mass_flow(pr, pb, P[_C], P[_B], P[_T]) / (-dp)
            s = dp / dm_eq  # secant of Δp against the transfer (> 0): n p_b/m_b + n p_r/m_r when small
            dm = -dm_eq * math.expm1(-g * s * dt)
            mb -= dm
            mr += dm
            pb = pref * (mb / (vb * rref)) ** n
    if P[_VALVE] > 0.5:
        band = P[_BAND]
        if x > band or x < -band:
            t_out += dt
        else:
            t_out = 0.0
        if t_out > 0.0 and t_out >= P[_DELAY]:
            q = P[_Q] * dt
            if x > band and pb < P[_PSUP]:
                m_max = rref * (P[_PSUP] / pref) ** (1.0 / n) * vb
                mb = mb + q if mb + q < m_max else m_max
                pb = pref * (mb / (vb * rref)) ** n
            elif x < -band and pb > pa:
                m_min = rref * (pa / pref) ** (1.0 / n) * vb
                mb = mb - q if mb - q > m_min else m_min
                pb = pref * (mb / (vb * rref)) ** n
    return mb, mr, t_out, (pb - pa) * area


def equalise_bags(mi, xi, Pi, mj, xj, Pj):
    """Two bags joined into one chamber (an air bogie's pipe of unbounded conductance): the gas
    masses ``(m_i, m_j)`` [kg] at one pressure and the forces (4) ``(F_i, F_j)`` [N] of the two bags
    at compressions ``x_i``, ``x_j`` [m] (packed parameters ``Pi``, ``Pj`` of :func:`pack`, one
    polytropic index ``n``; the reference states may differ).

    On each bag's polytrope (3) ρ_k = c_k p^(1/n), c_k = ρ_ref,k p_ref,k^(−1/n); the total mass
    M = m_i + m_j then fixes the common pressure::

        p = (M / (c_i V_i + c_j V_j))^n,   m_i = c_i p^(1/n) V_i,   m_j = M − m_i           (11)

    — the limit of the exchange (9) for G → ∞, mass conserved to round-off.  Scalar floats and
    tuple or array indexing only (``register_jitable``)."""
    n = Pi[_N]
    vi = Pi[_V0] - (Pi[_AV0] + 0.5 * Pi[_AV1] * xi) * xi
    vj = Pj[_V0] - (Pj[_AV0] + 0.5 * Pj[_AV1] * xj) * xj
    ci = Pi[_RREF] * Pi[_PREF] ** (-1.0 / n)
    cj = Pj[_RREF] * Pj[_PREF] ** (-1.0 / n)
    total = mi + mj
    p = (total / (ci * vi + cj * vj)) ** n
    mi = ci * p ** (1.0 / n) * vi
    return mi, total - mi, (p - Pi[_PATM]) * (Pi[_A0] + Pi[_A1] * xi), (p - Pj[_PATM]) * (Pj[_A0] + Pj[_A1] * xj)


def register_jitable_kernels():
    """Register :func:`air_spring_step`, the :func:`iso6358_mass_flow` it calls and
    :func:`equalise_bags` with
    ``numba.extending.register_jitable`` (in place: the functions stay the same Python objects,
    now also callable from numba-compiled code) and return the step.  Imports numba only here;
    without numba the plain function is returned."""
    try:
        from numba.extending import register_jitable
    except ImportError:  # pragma: no cover - numba is a dependency
        return air_spring_step
    register_jitable(iso6358_mass_flow)
    register_jitable(air_spring_step)
    register_jitable(equalise_bags)
    return air_spring_step


def step(state, x, xdot, dt, params):
    """``(state, force)``: :func:`air_spring_step` on a state tuple ``(m_b, m_r, t_out)``.

    ``xdot`` [m/s] is accepted for the common step interface and unused: the gas law depends on
    the compression only (the pipe's flow, not the bag's speed, makes the loss).
    """
    mb, mr, t_out, f = air_spring_step(state[0], state[1], state[2], x, dt, params)
    return (mb, mr, t_out), f


# ------------------------------------------------------------------------------------ levelling
def levelling_mass(params, load_before, load_after):
    """Gas mass [kg] the valve adds (> 0) or exhausts (< 0) after a load step ``load_before`` →
    ``load_after`` [N] from the design height, eq. (10): the valve closes at the band's edge
    (+d after a load increase, −d after a decrease), both chambers at one pressure then."""
    P = params
    edge = P[_BAND] if load_after > load_before else -P[_BAND]
    vr = P[_VR] if P[_LAW] > 0.5 else 0.0
    p0 = P[_PATM] + load_before / P[_A0]
    p1 = P[_PATM] + load_after / (P[_A0] + P[_A1] * edge)
    return (gas_mass(p1, _bag_volume_packed(edge, P) + vr, P)
            - gas_mass(p0, _bag_volume_packed(0.0, P) + vr, P))


def levelling_time(params, load_before, load_after):
    """Levelling time [s] after a load step, eq. (10): delay + |Δm| / q (constant-flow valve)."""
    return params[_DELAY] + abs(levelling_mass(params, load_before, load_after)) / params[_Q]
