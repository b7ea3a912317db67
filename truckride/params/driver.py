"""Which seated driver model rides the truck: :class:`DriverParams`.
"""

from __future__ import annotations

from dataclasses import dataclass

from truckride.errors import InputError

__all__ = ["DRIVER_MODELS", "DriverParams"]

#: Driver parameter sets known to :mod:`truckride.driver` (``PatilDriver.<name>()``).
DRIVER_MODELS = ("thesis", "patil1977")


@dataclass(frozen=True)
class DriverParams:
    """Which 7-DOF Patil driver sits on the seat.

    Attributes
    ----------
    model : str
        Name of a :class:`truckride.driver.PatilDriver` set: ``thesis`` (Table 3.3 as printed,
        corrected where garbled by the driver module) or ``patil1977`` (meant to be the original paper's values; until they are
        checked against Patil et al. 1977/1978 it returns the thesis reading, marked UNVERIFIED).
    """

    model: str = "patil1977"

    def __post_init__(self):
        if self.model not in DRIVER_MODELS:
            raise InputError(f"unknown driver model {self.model!r}; allowed: {', '.join(DRIVER_MODELS)}")

    def build(self):
        """The :class:`truckride.driver.PatilDriver` of this set."""
        from truckride.driver import PatilDriver

        return getattr(PatilDriver, self.model)()
