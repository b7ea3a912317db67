"""The physics step chosen from the linearised truck (truckride.truck.timestep).

References: the linear stability limit by bisection on MuJoCo's one-step map (measured 1.375 ms for
the 10-segment trucks, 0.654 ms for 20 segments), and the accuracy gate of issue 9: seat a_w in x,
y, z at the chosen step within 0.3 % of Euler at 0.25 ms on class C and D at 60 and 90 km/h
(realistic set; measured ≤ 0.22 % with the linear seat).  The seat's Coulomb friction (issue 11:
friction loss on ``seat_z``, regularised over 2h) converges at first order in the step through its
stick–slip switches: seat z a_w at 1 ms −0.50 % of 0.25 ms on class C at 60 km/h (−0.19 % at
0.5 ms; −0.43 % with a step-independent 2 ms regularisation; the same with the Newton solver), so z
has 0.6 % — halving the step for 0.3 % would double the cost of every drive (issue 9).
"""

import dataclasses
from pathlib import Path

import pytest

from truckride.comfort import evaluate
from truckride.errors import InputError
from truckride.params import load_params
from truckride.terrain import generate_road, to_heightfield
from truckride.terrain.convert import hfield_length
from truckride.truck.options import BuildOptions
from truckride.truck.simulate import TruckSimulation
from truckride.truck.timestep import MARGIN, check_timestep, choose_timestep

P = load_params("realistic")
#: the realistic set with its box body welded to the frame as a spread payload (before issue 11 item 1):
#: the tests below that were measured on it keep its numbers
WELDED = load_params(str(Path(__file__).resolve().parents[1] / "data" / "realistic_welded_payload.toml"))


def test_default_truck_runs_at_one_millisecond_with_margin():
    c = choose_timestep(P, BuildOptions(), 1e-3)
    assert c.timestep == 1e-3 and c.source == "model" and c.margin >= MARGIN
    assert c.spectral_radius <= 1 + 1e-9 and "stable at" in c.reason


def test_stiffer_trucks_fall_back_to_smaller_steps():
    # 20 segments: ω_max ~ N², stable only to 0.654 ms, so 1 ms is refused and 0.5 ms taken
    assert choose_timestep(P, BuildOptions(n_segments=20), 1e-3).timestep == pytest.approx(5e-4)
    # thesis set: stable at 1 ms but its stiffly damped mount mode is 38 % off there (rule 4)
    c = choose_timestep(load_params("thesis"), BuildOptions(), 1e-3)
    assert c.timestep < 5e-4 and "rejected 1 ms" in c.reason
    # a control period of 2 ms still gets a step <= 1 ms that divides it
    assert choose_timestep(P, BuildOptions(), 2e-3).timestep == pytest.approx(1e-3)


@pytest.mark.parametrize("bad, msg", [
    (0.0, "finite number > 0"), (-1e-3, "finite number > 0"), (float("nan"), "finite number > 0"),
    (3e-4, "must divide the control period"), (2e-3, "must divide the control period"),
])
def test_bad_explicit_steps_are_refused(bad, msg):
    with pytest.raises(InputError, match=msg):
        check_timestep(P, BuildOptions(), 1e-3, bad)


def test_unstable_explicit_step_is_refused():
    with pytest.raises(InputError, match="unstable for this truck"):
        check_timestep(P, BuildOptions(n_segments=20), 1e-3, 1e-3)
    assert check_timestep(P, BuildOptions(), 1e-3, 5e-4).source == "explicit"


def _seat_aw(params, cls, kmh, h, T=10.0):
    """Seat a_w (x, y, z) at the chosen step (``h`` None, 1 ms control period) or of the reference
    at step ``h`` with its control period equal to the step, decimated to 1 kHz (anti-alias FIR).

    Why the reference's period is its step: the engines record each period's sensors at the start
    of its *last* step, t_k + T_c − h.  The seat's x and y accelerations carry a direct feedthrough
    of the held (zero-order-hold) tire controls — a tire force on an axle whose roll centre is off
    its centre of mass, or along the rigid fore-aft chain, jerks the whole tree at once — so within a
    held period the seat's x/y acceleration has a ramp, and a point sample 0.75 ms into it differs
    from the 1 ms run's sample at the period's start by far more than the step's error (measured,
    class C 60 km/h, realistic set, 1 ms against a 0.25 ms run on the 1 ms period: seat y +0.46 % with
    the last sub-step sampled, −0.27 % with the first, +0.10 % with the period's mean; C 90 km/h
    +0.62 / −0.53 / +0.05 %).  With the road and the hooks at the reference's own step the
    reference is the band-limited response itself: seat y −0.002 % (C 60), −0.04 % (D 90)."""
    V = kmh / 3.6
    road = to_heightfield(generate_road(cls, length=hfield_length(V, T, vehicle_length=params.frame.length,
                                                                  margin=4.0), dx=0.05, seed=1), cell_y=0.25)
    s = TruckSimulation(params, road, speed=V, duration=T, control_period=1e-3 if h is None else h,
                        options=BuildOptions(timestep=h)).run(leaf_forces=False, output_rate=1000.0).after(2.0)
    return [evaluate(s[f"seat_acc_{a}"], s.fs, axis=a, location="seat", spectrum=False).a_w for a in "xyz"]


@pytest.mark.parametrize("cls, kmh", [
    ("C", 60),
    pytest.param("C", 90, marks=pytest.mark.slow),
    pytest.param("D", 60, marks=pytest.mark.slow),
    pytest.param("D", 90, marks=pytest.mark.slow),
])
def test_accuracy_gate_chosen_step_vs_quarter_millisecond(cls, kmh):
    """On the welded-payload set, where the gate above was measured.  The built-in set (cargo body on
    mounts) has its own test below: its seat z converges more slowly in the step."""
    chosen = _seat_aw(WELDED, cls, kmh, None)
    ref = _seat_aw(WELDED, cls, kmh, 2.5e-4)
    for axis, a, b in zip("xyz", chosen, ref, strict=True):
        assert a == pytest.approx(b, rel=6e-3 if axis == "z" else 3e-3), axis


@pytest.mark.parametrize("driver, tol_z", [("patil1977", 5e-3), ("occupant", 2e-2)])
def test_accuracy_of_the_chosen_step_with_the_cargo_body_on_mounts(driver, tol_z):
    """The built-in set (cargo body on four subframe mount pairs, rolling tires with lateral freedom,
    Fancher leaves) at its chosen 1 ms against 0.25 ms (:func:`_seat_aw`), class C 60 km/h.

    With the 7-DOF driver, measured: seat x +0.18 %, y +0.01 %, z −0.35 % (C 90: +0.13 / +0.02 /
    −0.65; D 60: +0.18 / −0.04 / −0.51; D 90: +0.14 / −0.07 / −1.27).  The former "+0.50 % in y, the
    contact patches' explicit carcass spring" was the reference's sampling instant (see
    :func:`_seat_aw`), not the patches; seat x was +0.32 % while the Fancher hook read the leaf
    lengths of the step's starting state (one step late; TruckSetup.fancher_step now takes the new
    state's).  Seat z on the rough, fast roads is the open item: the linearised truck shows it
    11–13 % low in the 4–16 Hz bands at 1 ms (Euler's explicit velocity terms, not yet traced).
    With Coulomb leaves seat z was −1.4 % (their stick–slip converges at first order through its
    switches).  Asserted at 0.3 / 0.3 / 0.5 %.

    With the multibody occupant (the set's driver), measured: x +0.18 %, y 0.00 %, z +1.71 % at 1 ms
    (+0.08 % at 0.5 ms; −3.4 % at 1 ms with the seat's friction off; +1.3 to +2.1 % in every posture).
    The occupant's own modes are accurate at 1 ms on the rig (one-step eigenvalues within 2.5 % below
    12 Hz). Traced to the seat's 2 kg cushion between the occupant's buttock tissue (1.0e5 N/m,
    3.1e3 N s/m) and the foam (6e4 N/m): an overdamped mode near −1.5e3 1/s, which Euler's implicit
    damping integrates stably, while the accelerometer on the cushion reads MuJoCo's qacc, computed
    before the implicit damping correction. Measured on a rig (platform, the 2 kg cushion, the
    occupant; 5 Hz): at 1 ms the cushion's accelerometer reads +16 % (10 Hz: +89 %) while the
    velocity change over each step is within 0.5 % of a 0.1 ms run — the motion is right, the sensor
    is not. With a 4× cushion mass the truck's error is +0.06 %. ``--timestep 5e-4`` removes it at half
    the speed; the fix is a seat channel differenced from velocities (not yet built).
    Asserted at 0.3 / 0.3 / 2 %."""
    p = P.replace(driver=dataclasses.replace(P.driver, model=driver))
    chosen = _seat_aw(p, "C", 60, None)
    ref = _seat_aw(p, "C", 60, 2.5e-4)
    for axis, a, b in zip("xyz", chosen, ref, strict=True):
        assert a == pytest.approx(b, rel={"x": 3e-3, "y": 3e-3, "z": tol_z}[axis]), axis
