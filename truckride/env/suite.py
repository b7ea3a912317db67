"""The environment suite: task names and :func:`load`, dm_control's way of making an environment.

``truckride.env`` hands these on; the Gymnasium adapter (:mod:`truckride.env.gym`) builds its
environment through :func:`load` too.
"""

from __future__ import annotations

from truckride.errors import InputError

__all__ = ["TASKS", "ENVIRONMENT_KWARGS", "load", "check_kwargs"]

#: Task names of :func:`load`.
TASKS = ("ride",)
#: Keys accepted in ``environment_kwargs``.
ENVIRONMENT_KWARGS = ("flat_observation",)


def load(task_name: str = "ride", task_kwargs: dict | None = None, environment_kwargs: dict | None = None):
    """The dm_control environment of a task.

    Parameters
    ----------
    task_name : str
        One of :data:`TASKS`.
    task_kwargs : dict, optional
        ``random`` (seed) and the task's arguments (:data:`truckride.env.ride.RIDE_DEFAULTS`).
    environment_kwargs : dict, optional
        ``flat_observation`` (bool).

    Returns
    -------
    dm_control.rl.control.Environment

    Raises
    ------
    InputError (a ValueError)
        Unknown task or argument (the message lists the allowed), bad values.
    """
    from dm_control.rl import control

    from truckride.env.physics import TruckPhysics
    from truckride.env.ride import Ride

    if not isinstance(task_name, str) or task_name not in TASKS:
        raise InputError(f"unknown task {task_name!r}; choose one of: {', '.join(TASKS)}")
    tkw = check_kwargs("task_kwargs", task_kwargs)
    ekw = check_kwargs("environment_kwargs", environment_kwargs)
    bad = sorted(set(ekw) - set(ENVIRONMENT_KWARGS))
    if bad:
        raise InputError(f"unknown environment argument(s) {', '.join(map(repr, bad))}; "
                         f"allowed: {', '.join(ENVIRONMENT_KWARGS)}")
    task = Ride(**tkw)
    init = task.initial_setup()
    physics = TruckPhysics.from_setup(init, task.dampers, task._make_sensors(0))
    # legacy_step=False: plain mj_step, as every truckride engine steps (the legacy step's extra
    # mj_step1 would refresh the position sensors after integration)
    return control.Environment(physics, task, n_sub_steps=task.action_repeat, legacy_step=False,
                               flat_observation=bool(ekw.get("flat_observation", False)))


def check_kwargs(name: str, kw) -> dict:
    """``kw`` (None or a dict with string keys) as a new dict, else InputError naming ``name``."""
    if kw is None:
        return {}
    if not isinstance(kw, dict) or not all(isinstance(k, str) for k in kw):
        raise InputError(f"{name} must be a dict of argument name -> value (or None), got {kw!r}")
    return dict(kw)
