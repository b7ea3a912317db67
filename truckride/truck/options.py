"""Build and run options of the MuJoCo truck, with the defaults chosen by the studies.

The defaults come from ``benchmarks/study_frame.py`` (recorded in ``assets/truck_mjcf/README.md``):
10 equal frame segments put the first three bending modes within 0.2 % and the first torsion mode
within 0.5 % of the analytic free-free beam; 0.5 ms is inside the bare frame's linear stability
limit for ``euler`` and ``implicitfast`` alike (0.61 ms undamped, 1.07 ms with 2 % structural
damping on mode 1), while ``discrete`` (stable at any step) adds numerical damping ~hω/2 on every
mode.  ``euler`` (joint damping implicit, tendon damping explicit) rather than ``implicitfast``:
implicit damping of the driver's neck link (c h / m = 0.33 at 0.5 ms) cuts the seat-to-head
transmissibility at 4 Hz by 22 %, Euler is within 0.5 % of the lumped model there
(``tests/truck/test_truck_driver.py``) and the cheapest per step.
"""

from __future__ import annotations

from dataclasses import dataclass

from truckride._validate import choice, in_range
from truckride.errors import InputError

__all__ = ["ENVELOPING_TIRES", "tire_fx_on", "DEFAULT_SOLVER", "SOLVERS", "DEFAULT_SEGMENTS", "DEFAULT_SCHEME", "DEFAULT_FRAME_LAYOUT", "FRAME_LAYOUTS", "DEFAULT_TIMESTEP", "DEFAULT_INTEGRATOR",
           "DEFAULT_CONTROL_PERIOD", "INTEGRATORS", "LEAF_MODELS", "BuildOptions", "STRUCTURE_SIZES", "structure_key",
           "compiled_structure_key"]

DEFAULT_SEGMENTS = 10
DEFAULT_SCHEME = "equal"
DEFAULT_FRAME_LAYOUT = "equal"
FRAME_LAYOUTS = ("equal", "item_centred")
DEFAULT_TIMESTEP = 5e-4  #: [s] step of a bare build (modes, exports); runs choose theirs (truck.timestep)
DEFAULT_INTEGRATOR = "euler"
DEFAULT_CONTROL_PERIOD = 1e-3  #: [s] plugin and tire-road update period (1 kHz)
INTEGRATORS = ("euler", "implicitfast", "implicit", "rk4", "discrete")
LEAF_MODELS = ("tendon", "sae3")
#: PGS: the truck's only constraint rows are the 4 leaf friction losses; PGS solves them 1.1-1.2x
#: faster than Newton here, seat a_w equal to 7e-7 relative (tests/truck/test_truck_options.py)
DEFAULT_SOLVER = "pgs"
SOLVERS = ("pgs", "cg", "newton")


#: tire models that envelope the road (:class:`~truckride.truck.setup.TruckSetup` ``tire_model``): their
#: effective slope gives the longitudinal forces by default (``BuildOptions.tire_fx``)
ENVELOPING_TIRES = ("cam", "radial")


def tire_fx_on(tire_fx: bool | None, tire_model: str) -> bool:
    """Whether the truck gets longitudinal tire forces: ``tire_fx`` as given, or (None) where the
    tires envelope (:data:`ENVELOPING_TIRES`)."""
    return tire_model in ENVELOPING_TIRES if tire_fx is None else bool(tire_fx)


@dataclass(frozen=True)
class BuildOptions:
    """How the truck is discretised and integrated (not what truck it is: that is the params).

    Attributes
    ----------
    n_segments : int
        Rigid frame segments.
    scheme : {"equal", "half_end"}
        Segment layout (:mod:`truckride.flex_chassis.mjcf_frame`).
    frame_layout : {"equal", "item_centred"}
        ``equal``: the segments of ``scheme``.  ``item_centred``: every lumped item's station
        (``LumpedMass.x``; a spread payload's centre) is a segment centre, the gaps near-equal
        (:func:`truckride.flex_chassis.mjcf_frame.item_centred_edges`; needs ``scheme="equal"``).
        Pick it with ``n_segments=20`` where the loaded frame's modes above ~10 Hz matter: the
        realistic loaded frame's bending 1–3 are then within 1.2 % of the FE beam (equal
        segments at N = 20: 5.8 %; ``assets/truck_mjcf/README.md``, "Loaded frame").
    timestep : float or None
        Physics step [s].  None (default): a run chooses it from the linearised truck
        (:func:`truckride.truck.timestep.choose_timestep`: the largest divisor of the control
        period ≤ 1 ms with a stability margin); a bare build uses :data:`DEFAULT_TIMESTEP`.
    solver : {"pgs", "cg", "newton"}
        MuJoCo constraint solver (:data:`DEFAULT_SOLVER`).
    integrator : str
        MuJoCo integrator.
    seat_y : float
        Lateral position of the driver's seat (left-hand drive: > 0) [m].
    rotary_inertia : bool
        Give frame segments the rails' section rotary inertia (Rayleigh beam).
    leaf_model : {"tendon", "sae3"}
        ``tendon``: each leaf a vertical rate between the axle seat and the frame line between
        eye and shackle; ``sae3``: the SAE three-link leaf linearised (link-joint torsional
        springs, axle wind-up dof: :mod:`truckride.truck.leaf_sae`).  Both carry the inter-leaf
        friction and the damper on the vertical tendon.
    tire_fx : bool or None
        None (default): on where the tires envelope (the parameter set's ``TireParams.envelope``,
        or ``TruckSetup``'s ``tire_model``, is ``cam`` or ``radial``: the realistic set), off for a
        point follower (the thesis set).  True / False: give every tire a longitudinal force F_x = −F_z0 · s at its contact point (F_z0 the static
        tire load, s the slope of the road the tire follows — the effective road of an enveloping
        tire): the fore-aft component of the road's normal force on a slope, which excites the
        axles' wind-up and the body's fore-aft/pitch paths.  First order in the slope:
        the dynamic load's share, ΔF_z · s, is a product of two small terms and left out, so the
        force is known before the run (a column of the tire schedule).  Actuators
        ``tire_<corner>_fx`` on contact sites ``axle_<axle>_<side>_contact``.

    visual : bool or None
        Keep the geoms that only draw the truck (rails, wheels, cab, driver: they carry no mass,
        every body's inertia is given).  None (default): kept by a plain build (the committed XML,
        the viewer, exports), left out by a run's :class:`~truckride.truck.setup.TruckSetup`, whose
        video renders from a visual twin (:meth:`~truckride.truck.setup.TruckSetup.visual_model`):
        MuJoCo places every geom every step, 3 % of the truck's step (bit-identical otherwise,
        tested).  The road's heightfield geom stays (the tires read it).
    energy : bool
        A rolling truck's energy-audit sensors (:func:`truckride.truck.subsystems.sensors.add_energy_sensors`)
        and so its energy balance in every run's ``meta["energy"]`` (:mod:`truckride.truck.energy`);
        False: neither (a smaller record per period).

    The ride height, axle anti-roll rates, cab mount track, frame roll inertia and lateral
    positions of lumped masses are truck data: :mod:`truckride.params`
    (``FrameParams.height_above_axles``, ``SuspensionParams.anti_roll_rate``,
    ``CabParams.mount_track``, ``FrameParams.roll_inertia_per_length``, ``LumpedMass.y``).
    """

    n_segments: int = DEFAULT_SEGMENTS
    scheme: str = DEFAULT_SCHEME
    frame_layout: str = DEFAULT_FRAME_LAYOUT
    timestep: float | None = None
    integrator: str = DEFAULT_INTEGRATOR
    seat_y: float = 0.5
    rotary_inertia: bool = False
    leaf_model: str = "sae3"
    solver: str = DEFAULT_SOLVER
    tire_fx: bool | None = None
    visual: bool | None = None
    energy: bool = True

    def __post_init__(self):
        if isinstance(self.n_segments, bool) or not isinstance(self.n_segments, int) or self.n_segments < 1:
            raise InputError(f"n_segments must be an integer >= 1, got {self.n_segments!r}")
        choice("frame segmentation scheme", self.scheme, ("equal", "half_end"))
        choice("frame_layout", self.frame_layout, FRAME_LAYOUTS)
        if self.frame_layout == "item_centred" and self.scheme != "equal":
            raise InputError(f"frame_layout 'item_centred' needs scheme 'equal', got scheme {self.scheme!r}")
        if self.timestep is not None:
            in_range("timestep", self.timestep, 1e-6, 0.01, "s")
        choice("solver", self.solver, SOLVERS)
        choice("integrator", self.integrator, INTEGRATORS)
        choice("leaf_model", self.leaf_model, LEAF_MODELS)
        if not isinstance(self.energy, bool):
            raise InputError(f"energy must be true or false, got {self.energy!r}")
        for name in ("tire_fx", "visual"):
            v = getattr(self, name)
            if v is not None and not isinstance(v, bool):
                raise InputError(f"{name} must be true, false or unset, got {v!r}")
        in_range("seat_y", self.seat_y, -2.0, 2.0, "m")

    @property
    def step(self) -> float:
        """The step a build uses [s]: :attr:`timestep`, or :data:`DEFAULT_TIMESTEP` when unset."""
        return DEFAULT_TIMESTEP if self.timestep is None else self.timestep


#: the compiled model's sizes that fix its structure (what one fleet of the batch engine shares)
STRUCTURE_SIZES = ("nq", "nv", "nu", "na", "nsensordata", "nbody", "njnt", "ntendon")


def structure_key(params, options: BuildOptions | None = None, control_period: float | None = None) -> tuple:
    """The hashable key of what a truck's model-derived choices depend on: the parameters, the
    build options except the physics step, and the control period.

    Two builds with equal keys compile to the same model up to ``opt.timestep``, so whatever is
    derived from the model before its step is known (the step itself:
    :func:`truckride.truck.timestep.choose_timestep`) can be cached under this key.  The key holds
    only frozen values (parameters, options), never a compiled model.

    Parameters
    ----------
    params : truckride.params.VehicleParams
        Frozen, so hashable.
    options : BuildOptions, optional
        Default ``BuildOptions()``; its ``timestep`` is left out of the key.
    control_period : float, optional
        [s]; None where the choice does not depend on it.
    """
    import dataclasses

    opt = BuildOptions() if options is None else options
    if not isinstance(opt, BuildOptions):
        raise InputError(f"options must be BuildOptions, got {type(opt).__name__}")
    return params, dataclasses.replace(opt, timestep=None), None if control_period is None else float(control_period)


def compiled_structure_key(model, corners, nsub: int, control_period: float) -> tuple:
    """The hashable key of what trucks stepped together as one fleet must share (the batch engine):
    the compiled model's :data:`STRUCTURE_SIZES`, the corners, the physics sub-steps per control
    period and the control period.  Runs with equal keys differ only in roads, speeds and
    parameter values."""
    sizes = tuple(int(getattr(model, k)) for k in STRUCTURE_SIZES)
    return sizes, tuple(corners), int(nsub), float(control_period)
