"""Damper models for semi-active suspensions: MR (Spencer 1997, thesis Bouc–Wen), ideal, on-off.

Every model follows :class:`~truckride.damper.base.Damper` (``step``, ``force_at``,
``force_envelope``, ``reset``, ``state``), accepts one entry per damper (the 4 corners of
a truck at once), and is integrated so that a step of any length is stable; sign
conventions are in :mod:`truckride.damper.base`.

==========================  ==============================================================
:class:`SpencerMRDamper`    Spencer et al. (1997) modified Bouc–Wen, voltage 0…2.25 V
:class:`BoucWenMRDamper`    thesis eqs. 5.1–5.2 with Table 5.7 (Ho et al. 2013), 0…1 A
:class:`IdealVariableDamper`  ``c_min … c_max`` viscous, normalised command 0…1
:class:`OnOffDamper`        ``c_off`` / ``c_on`` viscous
:class:`ViscousDamper`      passive ``F = c ẋ``
:func:`inverse_command`     wanted force → command (saturated), any model
:class:`DelayedDamper`      pure command delay (1.5–20 ms, Strecker et al. 2015)
:func:`loops`               sinusoidal test: peak force, offset, energy per cycle
==========================  ==============================================================

For a few dampers (<= 16 in a 1-d float64 array, the corners of a vehicle) the models run on
Python floats, which is several times cheaper than NumPy on 4-element arrays and gives identical
results; the choice is made from the inputs' type and size (see :mod:`truckride.damper.base`,
"Few dampers: float loops").
"""

from truckride.damper.base import Damper
from truckride.damper.boucwen import BoucWenMRDamper, BoucWenParams
from truckride.damper.delay import CommandDelay, DelayedDamper
from truckride.damper.ideal import IdealVariableDamper, OnOffDamper, ViscousDamper
from truckride.damper.inverse import inverse_command
from truckride.damper.loops import LoopData, loops, plot_loops
from truckride.damper.spencer import SpencerMRDamper, SpencerParams

__all__ = [
    "Damper",
    "SpencerMRDamper",
    "SpencerParams",
    "BoucWenMRDamper",
    "BoucWenParams",
    "IdealVariableDamper",
    "OnOffDamper",
    "ViscousDamper",
    "inverse_command",
    "CommandDelay",
    "DelayedDamper",
    "LoopData",
    "loops",
    "plot_loops",
    "make_damper",
    "MODELS",
]

MODELS = ("spencer", "boucwen", "ideal", "onoff")


def make_damper(model: str) -> Damper:
    """A damper with default parameters by name: ``spencer``, ``boucwen``, ``ideal``, ``onoff``."""
    from truckride._validate import choice

    choice("damper model", model, MODELS)
    return {
        "spencer": SpencerMRDamper,
        "boucwen": BoucWenMRDamper,
        "ideal": IdealVariableDamper,
        "onoff": OnOffDamper,
    }[model]()
