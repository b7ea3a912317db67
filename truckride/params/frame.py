"""The ladder frame: :class:`FrameParams` (units and conventions: :mod:`truckride.params.vehicle`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from truckride._validate import in_range, positive
from truckride.errors import InputError
from truckride.params._checks import _max_mass, _nonneg, _pos

__all__ = ["FrameParams"]


@dataclass(frozen=True)
class FrameParams:
    """The ladder frame as a uniform free-free beam (thesis §2.2, Table 2.1).

    Attributes
    ----------
    length : float
        Frame length [m].
    mass : float
        Bare frame mass, uniformly distributed [kg].
    EI : float
        Vertical bending rigidity of the frame (both rails) [N·m²].
    GJ : float
        Torsional rigidity of the frame [N·m²] (3-D model only).
    structural_damping : float
        Kelvin–Voigt internal damping coefficient μ_I [Pa·s] (thesis eq. 2.29): stress
        σ = E ε + μ_I ε̇, which gives the stiffness-proportional modal damping
        ζ_i = μ_I ω_i / (2 E). 0 = undamped.
    youngs_modulus : float
        E of the rail material [Pa] (steel 210 GPa); with EI it gives the second moment I.
    pitch_inertia : float or None
        Pitch inertia of the bare frame about its centre [kg·m²]. ``None`` (default) means the
        uniform-beam value m L²/12. The thesis prints 24 000 kg·m², which is *not* m L²/12 of its
        own beam (36 250 kg·m²); the thesis set keeps it to reproduce its figures.
    rail_height, rail_flange_width, rail_web_thickness, rail_flange_thickness : float
        C-section of one side rail [m] (3-D model, rotary inertia of the Rayleigh beam).
    rail_spacing : float
        Lateral distance between the two rails' webs [m].
    roll_inertia_per_length : float or None
        Roll (polar) mass moment of inertia of the frame per length [kg·m²/m] (3-D model).
        ``None`` (default): all frame mass in the two rails, ρA((s/2)² + h²/12)
        (:attr:`rail_roll_inertia_per_length`); give a value where cross members, brackets or a
        subframe put mass elsewhere.
    height_above_axles : float
        Ride height: height of the frame's neutral axis above the axle centres at static
        equilibrium [m] (3-D model: hanger geometry; sets the roll lever arms and where the axle
        and leaves are drawn; not in the pitch-plane model).
    """

    length: float
    mass: float
    EI: float
    GJ: float
    structural_damping: float = 0.0
    youngs_modulus: float = 210e9
    pitch_inertia: float | None = None
    rail_height: float = 0.27
    rail_flange_width: float = 0.08
    rail_web_thickness: float = 0.007
    rail_flange_thickness: float = 0.007
    rail_spacing: float = 0.86
    roll_inertia_per_length: float | None = None
    height_above_axles: float = 0.35

    def __post_init__(self):
        _pos(self, "length", "mass", "EI", "GJ", "youngs_modulus", "rail_height", "rail_flange_width",
             "rail_web_thickness", "rail_flange_thickness", "rail_spacing")
        _nonneg(self, "structural_damping")
        _max_mass(self, "frame mass")
        object.__setattr__(self, "height_above_axles", in_range("height_above_axles", self.height_above_axles,
                                                                0.05, 2.0, "m"))
        if self.roll_inertia_per_length is not None:
            object.__setattr__(self, "roll_inertia_per_length",
                               positive("roll_inertia_per_length", self.roll_inertia_per_length, "kg m^2/m"))
        if self.pitch_inertia is not None:
            object.__setattr__(self, "pitch_inertia", positive("pitch_inertia", self.pitch_inertia, "kg m^2"))
        if 2 * self.rail_flange_thickness >= self.rail_height:
            raise InputError(
                f"rail_flange_thickness must be < rail_height/2 = {self.rail_height / 2:g} m, "
                f"got {self.rail_flange_thickness:g}"
            )
        if self.rail_web_thickness >= self.rail_flange_width:
            raise InputError(
                f"rail_web_thickness must be < rail_flange_width = {self.rail_flange_width:g} m, "
                f"got {self.rail_web_thickness:g}"
            )

    @property
    def second_moment(self) -> float:
        """Area second moment of the frame I = EI / E [m⁴]."""
        return self.EI / self.youngs_modulus

    @property
    def mass_per_length(self) -> float:
        """ρA [kg/m]."""
        return self.mass / self.length

    @property
    def rail_area(self) -> float:
        """Cross-section area of one C rail [m²]."""
        h, b, tw, tf = self.rail_height, self.rail_flange_width, self.rail_web_thickness, self.rail_flange_thickness
        return h * tw + 2 * (b - tw) * tf

    @property
    def rail_second_moment(self) -> float:
        """Second moment of one C rail about its horizontal axis [m⁴] (b h³ − (b − t_w)(h − 2t_f)³)/12."""
        h, b, tw, tf = self.rail_height, self.rail_flange_width, self.rail_web_thickness, self.rail_flange_thickness
        return (b * h**3 - (b - tw) * (h - 2 * tf) ** 3) / 12.0

    @property
    def radius_of_gyration(self) -> float:
        """r = sqrt(I/A) of the rail section [m]: the rotary-inertia length of the Rayleigh beam."""
        return math.sqrt(self.rail_second_moment / self.rail_area)

    @property
    def rail_roll_inertia_per_length(self) -> float:
        """ρA((s/2)² + h²/12) [kg·m²/m]: all frame mass in two rails of height h at ±s/2 (the rails'
        own flange width adds < 1 % and is neglected)."""
        return self.mass_per_length * ((self.rail_spacing / 2) ** 2 + self.rail_height**2 / 12.0)

    @property
    def frame_roll_inertia_per_length(self) -> float:
        """The roll inertia per length used: :attr:`roll_inertia_per_length` or the rails' [kg·m²/m]."""
        if self.roll_inertia_per_length is None:
            return self.rail_roll_inertia_per_length
        return self.roll_inertia_per_length

    @property
    def uniform_pitch_inertia(self) -> float:
        """m L² / 12 of the bare uniform frame [kg·m²]."""
        return self.mass * self.length**2 / 12.0

    @property
    def frame_pitch_inertia(self) -> float:
        """The pitch inertia used: :attr:`pitch_inertia` or the uniform value [kg·m²]."""
        return self.uniform_pitch_inertia if self.pitch_inertia is None else self.pitch_inertia
