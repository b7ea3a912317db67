"""Air spring of one suspension corner and its levelling valve: :class:`AirSpringParams`,
:class:`LevellingValveParams` (the laws: :mod:`truckride.suspension.air_spring`; its conventions:
compression ``x`` positive in bump, pressures gauge where a name says so).

Every field is a plain float or string, so a TOML table maps onto each class key by key
(:func:`truckride.params.io.build_dataclass`).

Sources of the defaults (a truck drive-axle bag):

* effective area 0.04545 m²: the Firestone 1T15M-6 reversible-sleeve air spring at its 13 in design
  height lifts 7 045 lbf at 100 psig (Firestone, *Airide design guide*, "Sample calculations",
  trailing-arm suspension for a 20 000 lb axle) ⇒ A_e = 70.45 in² = 0.04545 m²;
* design pressure 6.2 bar gauge: the same calculation runs the bag at 90 psig (6.21 bar), 6 340 lbf
  = 28.2 kN (2.87 t) per bag, below its 100 psig maximum static pressure;
* bag volume 25 L, reservoir 20 L, area slope 0, pipe 6 mm × 2 m, ISO 6358 conductance and critical
  ratio, polytropic index 1.35: ESTIMATE (no data sheet volume or measured index could be read in
  the stored sources; 15–30 L bags and 10–30 L reservoirs, n between 1 and 1.4 are the ranges
  commonly quoted; the index's measured values are disputed — J. Vib. Control 2017,
  doi:10.1177/1077546317730243);
* levelling valve: dead band ±5 mm, 5 g/s (≈ 250 NL/min), 8 bar supply, no delay: ESTIMATE.
"""

from __future__ import annotations

from dataclasses import dataclass

from truckride._validate import choice, in_range
from truckride.errors import InputError
from truckride.suspension import air_spring as law

__all__ = ["FLOW_LAWS", "AirSpringParams", "LevellingValveParams"]

FLOW_LAWS = tuple(law.FLOW_LAWS)


@dataclass(frozen=True)
class LevellingValveParams:
    """Height-control (levelling) valve of an air spring.

    Attributes
    ----------
    dead_band : float
        Half width d of the dead band about the design height [m], >= 0: the valve is shut while
        |x| <= d.  Default 0.005 (ESTIMATE).
    flow_rate : float
        Mass flow q of air [kg/s] while filling or exhausting (a constant-flow, choked valve;
        q = ρ_ANR Q_ANR for a rating Q_ANR in normal m³/s, ρ_ANR = 1.185 kg/m³).  Default 0.005
        (≈ 250 NL/min; ESTIMATE).
    supply_pressure : float
        Gauge pressure of the supply reservoir [Pa]; the valve fills only below it.  Default
        8.0e5 (ESTIMATE).
    delay : float
        Time [s] the height must stay outside the band before the valve acts (a damped valve that
        ignores road-frequency motion), >= 0.  Default 0 (ESTIMATE).
    """

    dead_band: float = 0.005
    flow_rate: float = 0.005
    supply_pressure: float = 8.0e5
    delay: float = 0.0

    def __post_init__(self):
        object.__setattr__(self, "dead_band", in_range("dead_band", self.dead_band, 0.0, 0.1, "m"))
        object.__setattr__(self, "flow_rate", in_range("flow_rate", self.flow_rate, 0.0, 1.0, "kg/s",
                                                       closed=False))
        object.__setattr__(self, "supply_pressure", in_range("supply_pressure", self.supply_pressure,
                                                             0.0, 2.0e6, "Pa (gauge)", closed=False))
        object.__setattr__(self, "delay", in_range("delay", self.delay, 0.0, 60.0, "s"))


@dataclass(frozen=True)
class AirSpringParams:
    """One air spring (bag) with its auxiliary reservoir and connecting pipe.

    Attributes
    ----------
    effective_area : float
        Effective area A0 at the design height [m²]: force per unit gauge pressure.
    design_pressure : float
        Gauge pressure at the design height under the nominal load [Pa]; the nominal load is
        ``design_pressure * effective_area`` (:attr:`design_load`).
    volume : float
        Bag volume V0 at the design height [m³], > 0.
    area_slope : float
        dA_e/dx [m²/m] per unit *compression*: > 0 when the area grows in bump (a flared piston,
        progressive).  A slope so negative that the static rate falls to or below zero at the design
        height is refused.
    volume_slope : float or None
        A_v = −dV/dx [m²], if the bag's swept volume differs from its effective area; None
        (default): V = V0 − ∫A_e dx.
    polytropic_index : float
        n in [1, 1.4] (1: isothermal, slow; 1.4: adiabatic, fast).
    reservoir_volume : float
        Auxiliary reservoir V_r [m³], > 0 (``flow_law = "none"``: shut off, the bag alone).
    flow_law : {"none", "laminar", "iso6358"}
        Flow between bag and reservoir: none, a laminar pipe (Hagen–Poiseuille, the linear model's
        conductance) or the ISO 6358 compressible orifice.
    pipe_diameter, pipe_length : float
        Inner diameter and length of the laminar pipe [m].
    sonic_conductance : float
        ISO 6358 sonic conductance C [m³/(s·Pa)] (ANR; 1 dm³/(s·bar) = 1e-8 m³/(s·Pa)).
    critical_ratio : float
        ISO 6358 critical pressure ratio b in [0, 1).
    temperature : float
        Air temperature [K] (the gas density p/(R T) at the charge).
    """

    effective_area: float = 0.04545
    design_pressure: float = 6.2e5
    volume: float = 0.025
    area_slope: float = 0.0
    volume_slope: float | None = None
    polytropic_index: float = 1.35
    reservoir_volume: float = 0.020
    flow_law: str = "laminar"
    pipe_diameter: float = 0.006
    pipe_length: float = 2.0
    sonic_conductance: float = 2.0e-8
    critical_ratio: float = 0.3
    temperature: float = 293.15

    def __post_init__(self):
        def put(name, lo, hi, unit, closed=False):
            object.__setattr__(self, name, in_range(name, getattr(self, name), lo, hi, unit, closed=closed))

        put("effective_area", 0.0, 1.0, "m²")
        put("design_pressure", 0.0, 2.0e6, "Pa (gauge)")
        put("volume", 0.0, 1.0, "m³")
        put("reservoir_volume", 0.0, 1.0, "m³")
        put("area_slope", -10.0, 10.0, "m²/m")
        if self.volume_slope is not None:
            put("volume_slope", 0.0, 1.0, "m²")
        put("polytropic_index", 1.0, 1.4, "", closed=True)
        choice("flow_law", self.flow_law, FLOW_LAWS)
        put("pipe_diameter", 0.0, 0.1, "m")
        put("pipe_length", 0.0, 100.0, "m")
        put("sonic_conductance", 0.0, 1e-5, "m³/(s·Pa)")
        put("critical_ratio", 0.0, 1.0, "", closed=True)
        if self.critical_ratio >= 1.0:
            raise InputError(f"critical_ratio must be in [0, 1), got {self.critical_ratio:g}")
        put("temperature", 200.0, 400.0, "K")
        k = self.static_rate(isothermal=True)
        if not k > 0.0:
            p = self.design_pressure + law.P_ATM
            av = self.effective_area if self.volume_slope is None else self.volume_slope
            lo = -p * self.effective_area * av / (self._slow_volume() * self.design_pressure)
            raise InputError(f"area_slope = {self.area_slope:g} m²/m is an area that makes the rate negative at the "
                             f"design height (slow static rate {k:.4g} N/m); allowed: area_slope > {lo:.4g} m²/m")

    # ------------------------------------------------------------------------------ derived values
    @property
    def design_load(self) -> float:
        """Nominal load [N] at the design height: p_gauge A0."""
        return self.design_pressure * self.effective_area

    @property
    def charge_pressure(self) -> float:
        """Absolute pressure at the design height [Pa]."""
        return self.design_pressure + law.P_ATM

    @property
    def density(self) -> float:
        """Air density at the charge [kg/m³]: p/(R T)."""
        return self.charge_pressure / (law.R_AIR * self.temperature)

    @property
    def conductance(self) -> float:
        """Mass-flow conductance of the laminar pipe at the charge [kg/(s·Pa)]."""
        return law.laminar_pipe_conductance(self.pipe_diameter, self.pipe_length, self.density)

    def _slow_volume(self) -> float:
        return self.volume + (self.reservoir_volume if self.flow_law != "none" else 0.0)

    def static_rate(self, *, isothermal: bool = False, with_reservoir: bool = True) -> float:
        """Rate [N/m] at the design height, eq. (5): with the polytropic index (or n = 1 with
        ``isothermal``), over the bag and reservoir volumes (the slow limit; the bag alone with
        ``with_reservoir=False``, the fast limit)."""
        n = 1.0 if isothermal else self.polytropic_index
        v = self._slow_volume() if with_reservoir else self.volume
        return law.static_rate(self.charge_pressure, self.effective_area, v, self.area_slope, n,
                               self.volume_slope)

    def zener(self) -> law.AirSpringZener:
        """The linearised bag + reservoir + laminar pipe at the design height, eq. (6)."""
        return law.zener_model(self.charge_pressure, self.effective_area, self.volume, self.reservoir_volume,
                               self.conductance, self.polytropic_index, self.area_slope, self.volume_slope,
                               self.temperature)

    def packed(self, valve: LevellingValveParams | None = None, *, bags: int = 1) -> tuple:
        """The float tuple of :func:`truckride.suspension.air_spring.air_spring_step`, charged at
        the design pressure; with ``valve``, its levelling valve.

        ``bags`` > 1: that many of these bags side by side at one compression (one corner of an
        axle, ``AxleParams.bags_per_side``), each with its reservoir, pipe and valve, as one
        chamber: areas, area slope, volumes, volume slope, pipe conductances and valve flow times
        ``bags`` (every bag's gas state is the same, so the sum is exact) — the force is the
        corner's, the pressures and the levelling time per bag's.

        Raises
        ------
        InputError
            The valve's supply pressure is not above the design pressure (it could never level), or
            ``bags`` is not a positive integer.
        """
        if isinstance(bags, bool) or not isinstance(bags, int) or bags < 1:
            raise InputError(f"bags = {bags!r} must be a positive integer (bags at one compression)")
        b = float(bags)
        kw = {}
        if valve is not None:
            if valve.supply_pressure <= self.design_pressure:
                raise InputError(f"supply_pressure = {valve.supply_pressure:g} Pa must be above the air spring's "
                                 f"design_pressure = {self.design_pressure:g} Pa (gauge)")
            kw = dict(valve=True, dead_band=valve.dead_band, valve_flow=b * valve.flow_rate,
                      supply_pressure=valve.supply_pressure + law.P_ATM, valve_delay=valve.delay)
        return law.pack(b * self.effective_area, b * self.volume, area_slope=b * self.area_slope,
                        volume_slope=None if self.volume_slope is None else b * self.volume_slope,
                        reservoir_volume=b * self.reservoir_volume,
                        n=self.polytropic_index, charge_pressure=self.charge_pressure,
                        temperature=self.temperature, flow_law=self.flow_law, conductance=b * self.conductance,
                        sonic_conductance=b * self.sonic_conductance, critical_ratio=self.critical_ratio, **kw)

    def natural_frequency(self, mass: float, *, with_reservoir: bool = True) -> float:
        """Natural frequency [Hz] of ``mass`` [kg] on the bag at the design height (slow limit with
        the reservoir; the bag alone with ``with_reservoir=False``)."""
        return float(law.natural_frequency(self.static_rate(with_reservoir=with_reservoir), mass))
