"""Reinforcement-learning environments of the truck, in dm_control suite conventions.

``truckride.env.load(task_name, task_kwargs=None, environment_kwargs=None)`` returns a
:class:`dm_control.rl.control.Environment` (a ``dm_env.Environment``) whose physics is
:class:`~truckride.env.physics.TruckPhysics` (a ``dm_control.mujoco.Physics`` on the truck's
compiled model: named indexing of its sensors, joints and actuators) and whose task is one of
:data:`TASKS`; seeded as in the suite with ``task_kwargs={"random": seed}``.

Example
-------
>>> from truckride import env
>>> e = env.load("ride", task_kwargs={"random": 1, "duration": 0.5})
>>> ts = e.reset()
>>> while not ts.last():
...     ts = e.step(e.task.passive_action)       # the passive truck, through the env
>>> sorted(ts.observation)[:2]
['body_acc', 'body_vel']

Also here: :class:`GymnasiumEnv` (``truckride/TruckRide-v0`` when gymnasium is installed),
:class:`VectorRide` (many trucks on ``mujoco.batch``), :class:`LinearPolicy` (the learned law,
:mod:`truckride.control.linear_policy`) and :func:`policy_plugin` (a learned policy as a truck
damper plugin, :mod:`truckride.truck.semi_active`).

Gymnasium id: gymnasium >= 1.0 reads no plugin entry points, so the id (an entry-point string,
nothing imported) is registered when this package is imported with gymnasium already imported,
and when :class:`GymnasiumEnv` is first used; ``truckride.env`` alone never imports gymnasium.
``gymnasium.make("truckride.env:truckride/TruckRide-v0")`` (gymnasium's ``module:id`` form) imports
this package for you, in a fresh interpreter too; ``import gymnasium`` before ``truckride.env``
makes the plain id work as well.

Rendering: nothing here renders, but ``dm_control.mujoco`` picks its OpenGL back-end when first
imported and, with ``MUJOCO_GL`` unset, tries GLFW, which warns "DISPLAY missing" on a headless
machine.  With neither ``MUJOCO_GL`` nor a display set, importing this package therefore sets
``MUJOCO_GL`` to a headless back-end (:func:`truckride.render.select_gl_backend`: OSMesa or EGL;
``disable`` when neither library exists); a user's own ``MUJOCO_GL`` is always kept.
"""

from __future__ import annotations

import os
import sys

from truckride.env.suite import ENVIRONMENT_KWARGS, TASKS, check_kwargs, load

__all__ = ["load", "TASKS", "ENVIRONMENT_KWARGS", "GymnasiumEnv", "VectorRide", "LinearPolicy", "policy_plugin",
           "GYM_ID", "check_kwargs"]

#: Gymnasium id of the default task.
GYM_ID = "truckride/TruckRide-v0"


def _headless_gl(environ=None) -> str | None:
    """Set ``MUJOCO_GL`` to a headless back-end where none is set and no display exists (module
    docstring); returns the value set, or None when nothing was changed."""
    env = os.environ if environ is None else environ
    if env.get("MUJOCO_GL") or env.get("DISPLAY") or env.get("WAYLAND_DISPLAY") or not sys.platform.startswith("linux"):
        return None
    if environ is None and "dm_control._render" in sys.modules:  # already chosen in this process
        return None
    from truckride.render import GLBackendError, select_gl_backend

    try:
        return select_gl_backend(env)
    except GLBackendError:
        env["MUJOCO_GL"] = "disable"
        return "disable"


def __getattr__(name):  # the heavier parts load on first use
    if name == "GymnasiumEnv":
        from truckride.env.gym import GymnasiumEnv

        _register_gymnasium()
        return GymnasiumEnv
    if name == "VectorRide":
        from truckride.env.vector import VectorRide

        return VectorRide
    if name == "LinearPolicy":
        from truckride.control.linear_policy import LinearPolicy

        return LinearPolicy
    if name == "policy_plugin":
        from truckride.truck.semi_active import policy_plugin

        return policy_plugin
    raise AttributeError(f"module 'truckride.env' has no attribute {name!r}")


def _register_gymnasium(*, imported_only: bool = False) -> None:
    """Register :data:`GYM_ID` with gymnasium if it is installed (the entry point is a string);
    ``imported_only``: only if gymnasium is imported already (this package's import never imports it)."""
    gymnasium = sys.modules.get("gymnasium")
    if gymnasium is None:
        if imported_only:
            return
        try:
            import gymnasium
        except ImportError:
            return
    if GYM_ID not in gymnasium.registry:
        gymnasium.register(id=GYM_ID, entry_point="truckride.env.gym:GymnasiumEnv")


_headless_gl()
_register_gymnasium(imported_only=True)
