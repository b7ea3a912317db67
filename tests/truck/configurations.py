"""Test vehicles of other layouts, built from the realistic set (not the shipped sets, so that the
builder's tests do not move when a shipped set's values are revised): a 6x4 rigid on a rear tandem
and a 4x2 tractor with a three-axle semitrailer."""

from __future__ import annotations

import dataclasses as dc

from truckride.params import load_params
from truckride.params.vehicle import BogieParams, CouplingParams, LumpedMass, TrailerParams


def rigid_6x4(kind: str = "walking_beam", **bogie):
    """The realistic truck with its rear axle split into a tandem (1.35 m spread about x = 6.4 m)."""
    p = load_params("realistic")
    f, r = p.axles
    r1 = dc.replace(r, name="rear1", x=5.725, driven=True)
    r2 = dc.replace(r, name="rear2", x=7.075, driven=True)
    return p.replace(name=f"test-6x4-{kind}", axles=(f, r1, r2),
                     bogies=(BogieParams(kind=kind, axles=("rear1", "rear2"), **bogie),))


def tractor_semitrailer(ei_factor: float = 5.0):
    """The realistic truck as a 4x2 tractor (no body, no subframe) with a 13.6 m semitrailer (its
    frame ``ei_factor`` times the realistic frame's EI), a 20 t spread payload, the kingpin at
    x = 4.4 m (2.0 m ahead of the tractor's rear axle at 6.4 m) and three single axles."""
    p = load_params("realistic")
    f, r = p.axles
    fr = dc.replace(p.frame, length=13.6, mass=1800.0, EI=ei_factor * p.frame.EI, GJ=2 * p.frame.GJ)
    ax = tuple(dc.replace(r, name=f"trailer{i + 1}", x=x, unit="semitrailer", driven=False, unsprung_mass=800.0)
               for i, x in enumerate((13.0, 14.31, 15.62)))
    pay = LumpedMass(name="trailer_payload", mass=20000.0, x=10.5, length=12.0, z=1.0, pitch_inertia=2.6e5,
                     roll_inertia=1.5e4)
    t = TrailerParams(name="semitrailer", frame=fr, frame_start=3.2, coupling=CouplingParams(x=4.4), lumped=(pay,))
    return p.replace(name="test-tractor-semitrailer", body=None,
                     lumped=tuple(m for m in p.lumped if m.name != "subframe"), axles=(f, r) + ax, trailers=(t,))


def tire_loads(ts, m, d) -> dict:
    """Vertical tire force per axle [N] (both sides) in ``d``."""
    return {a.name: sum(float(d.actuator_force[m.actuator(f"tire_{a.name}_{s}").id]) for s in ("L", "R"))
            for a in ts.params.axles}
