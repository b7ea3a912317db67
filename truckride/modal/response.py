"""Time responses of the modal models: exact zero-order hold, and an integrator for nonlinear dampers.

* :func:`simulate_zoh` — the linear model driven by sampled inputs held constant over each
  sample (exact ZOH discretisation by the matrix exponential, :func:`scipy.signal.cont2discrete`);
  the recursion ``x[k+1] = Ad x[k] + Bd u[k]`` runs per eigen-coordinate of ``Ad`` as a
  first-order IIR filter (:func:`scipy.signal.lfilter`), so a 60 s drive at 1 kHz takes
  milliseconds; no ODE solver, no truncation error.
* :func:`simulate_ivp` — the general path (:func:`scipy.integrate.solve_ivp`) with any
  memoryless suspension force law ``force(x, xdot) -> F`` (switched / nonlinear dampers), used
  also to check the ZOH path.
* :func:`simulate_cosim` — stateful :class:`truckride.damper.Damper` objects (hysteresis, MR
  dynamics, controllers) stepped at the sample rate, their forces held over each step and fed
  to the exact ZOH recursion (what an ECU at ``fs`` does).
* :func:`drive` — a road profile at a speed, the rear inputs delayed by their distance behind
  the front axle over the speed, results as :class:`truckride.signals.Signals`.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping

import numpy as np

from truckride._validate import finite_array, positive
from truckride.errors import InputError, UnstableSimulationError
from truckride.modal.system import LinearModel
from truckride.signals import Signals

__all__ = ["road_inputs", "simulate_zoh", "simulate_ivp", "simulate_cosim", "drive", "axle_offsets",
           "damper_input"]


def axle_offsets(model: LinearModel) -> np.ndarray:
    """Distance of each axle behind the front axle [m]."""
    x = np.asarray(model.meta["axle_x"], float)
    return x - x[0]


def road_inputs(model: LinearModel, wheel: Signals, side: str = "left") -> np.ndarray:
    """Input matrix ``U`` (n_t, n_inputs) from :func:`truckride.terrain.wheel_inputs` signals.

    Road inputs are the ``side`` track (single-track model); force inputs are zero.
    """
    U = np.zeros((wheel.t.size, len(model.inputs)))
    for i, _ in enumerate(model.road_inputs):
        U[:, 2 * i] = wheel[f"z_axle{i + 1}_{side}"]
        U[:, 2 * i + 1] = wheel[f"zdot_axle{i + 1}_{side}"]
    return U


def _check_U(model, t, U):
    t = finite_array("time t", t, ndim=1, min_len=2)
    U = np.asarray(U, float)
    if U.ndim == 1 and len(model.inputs) == 1:
        U = U[:, None]
    if U.shape != (t.size, len(model.inputs)):
        raise InputError(f"input matrix must have shape ({t.size}, {len(model.inputs)}) "
                         f"(time x inputs {', '.join(model.inputs)}), got {U.shape}")
    finite_array("inputs U", U.ravel())
    dt = np.diff(t)
    if not np.allclose(dt, dt[0], rtol=1e-6, atol=0) or dt[0] <= 0:
        raise InputError("time t must be uniformly spaced and increasing")
    return t, U, float(dt[0])


def _zoh_outputs(Ad, Bd, Cy, U, x0):
    """Outputs ``Cy x[k]`` of ``x[k+1] = Ad x[k] + Bd u[k]`` (x[0] = x0), by eigen-coordinates.

    With ``Ad = V Λ V⁻¹`` each coordinate ``z = V⁻¹ x`` obeys ``z[k] = λ z[k−1] + h[k]`` with
    ``h[0] = z0``, ``h[k] = (V⁻¹ Bd u)[k−1]``: one first-order IIR filter each. Of a complex-
    conjugate pair only one is filtered (the other is its conjugate: factor 2 on the real part).
    A nearly defective ``Ad`` (ill-conditioned ``V``) falls back to the plain recursion.
    """
    lam, V = np.linalg.eig(Ad)
    if np.linalg.cond(V) > 1e8:
        Y = np.empty((U.shape[0], Cy.shape[0]))
        x = np.array(x0, float)
        for k in range(U.shape[0]):
            Y[k] = Cy @ x
            x = Ad @ x + Bd @ U[k]
        return Y
    sel = lam.imag >= 0
    Vinv = np.linalg.inv(V)[sel]
    G = (Vinv @ Bd) @ U.T  # (n_sel, nt) modal forcing
    H = np.empty_like(G)
    H[:, 0] = Vinv @ x0
    H[:, 1:] = G[:, :-1]
    from scipy.signal import lfilter  # here, not at import: scipy.signal alone costs ~1 s to import

    Z = np.empty_like(H)
    for i, li in enumerate(lam[sel]):
        Z[i] = lfilter([1.0], [1.0, -li], H[i])
    W = (Cy @ V[:, sel]) * np.where(lam[sel].imag > 0, 2.0, 1.0)
    return (W @ Z).real.T


def simulate_zoh(model: LinearModel, t, U, x0=None, *, outputs=None, meta=None) -> Signals:
    """Exact zero-order-hold response to sampled inputs.

    Parameters
    ----------
    model : LinearModel
    t : array_like (n,)
        Uniform sample times [s].
    U : array_like (n, n_inputs)
        Inputs at the samples (held constant until the next sample), in the order of
        ``model.inputs``.
    x0 : array_like, optional
        Initial state (default 0: static equilibrium).
    outputs : list of str, optional
        Outputs to return (default all).

    Returns
    -------
    Signals
        The chosen outputs at the sample times, units from the model.
    """
    t, U, dt = _check_U(model, t, U)
    x0 = np.zeros(model.n_states) if x0 is None else np.asarray(x0, float)
    Ad, Bd = model.discretize(dt)
    io = model.output_index(outputs)
    Y = _zoh_outputs(Ad, Bd, model.C[io], U, x0) + U @ model.D[io].T
    names = [model.outputs[i] for i in io]
    sig = Signals(t, {n: Y[:, j] for j, n in enumerate(names)}, {n: model.units.get(n, "") for n in names},
                  {**{k: v for k, v in model.meta.items() if k in ("model", "params", "n_modes")}, **(meta or {}),
                   "method": "zoh"})
    return sig.check_finite("ZOH response")


def _element_rows(model: LinearModel, name: str):
    """(deflection row over x, rate row over x) of an element (compression +)."""
    e = {el.name: el for el in model.elements}.get(name)
    if e is None:
        raise InputError(f"unknown element {name!r}; available: {', '.join(el.name for el in model.elements)}")
    n = len(model.dofs)
    top = np.zeros(n)
    top[: e.top.size] = e.top
    bot = np.zeros(n)
    bot[: e.bottom.size] = e.bottom
    d = bot - top
    return np.concatenate([d, np.zeros(n)]), np.concatenate([np.zeros(n), d])


def damper_input(model: LinearModel, name: str) -> str:
    """The force input a damper called ``name`` drives (the rule of :func:`simulate_cosim`).

    ``name`` is the force input itself, or ``<name>_force``, or ``<name>_susp_force``: the first
    of these that is an input of ``model`` (so ``"susp"`` on :func:`~truckride.modal.build_quarter_car`,
    ``"front"`` / ``"rear"`` on :func:`~truckride.modal.build_pitch_plane`, or the full input name).
    Road inputs are never matched.

    Raises
    ------
    InputError
        No such force input; the message lists the allowed names.
    """
    forces = model.inputs[2 * len(model.road_inputs):]
    for cand in (name, f"{name}_force", f"{name}_susp_force"):
        if cand in forces:
            return cand
    raise InputError(f"model has no force input for damper {name!r}; allowed: {', '.join(forces) or '(none)'}")


def _stroke_rows(model: LinearModel, j: int):
    """(compression row over x, compression-rate row over x) of the force input in column ``j``.

    A tension ``F`` between two points enters ``M q̈ + … = E u`` as ``E[:, j] F`` with
    ``E[:, j] = ∂(compression)/∂q`` (virtual work: :meth:`SystemBuilder.force_input` sets it to
    ``bottom - top``), so the stroke the damper feels is ``E[:, j] @ q`` and its rate
    ``E[:, j] @ q̇``: the relative motion of exactly the points its force acts on, with no element
    name needed. For a suspension force input this equals the compression of the parallel spring
    element (``<axle>_susp_defl``).
    """
    n = len(model.dofs)
    d = np.asarray(model.E, float)[:n, j]
    return np.concatenate([d, np.zeros(n)]), np.concatenate([np.zeros(n), d])


def _force_map(model, dampers: Mapping):
    out = []
    for name, law in dampers.items():
        j = model.inputs.index(damper_input(model, name))
        dr, rr = _stroke_rows(model, j)
        out.append((j, dr, rr, law))
    return out


def simulate_ivp(model: LinearModel, t, U, *, dampers: Mapping[str, Callable] | None = None, x0=None,
                 method: str = "DOP853", rtol: float = 1e-9, atol: float = 1e-12, outputs=None) -> Signals:
    """Response by numerical integration, with optional nonlinear suspension forces.

    Inputs are held constant between samples (as in :func:`simulate_zoh`, so both paths solve the
    same problem); the integrator is restarted at every sample (no step across a jump).

    Parameters
    ----------
    dampers : mapping damper name -> callable, optional
        Names resolve to force inputs as in :func:`simulate_cosim` (:func:`damper_input`; an
        axle name ``a`` means ``a_susp_force``).
        ``force(x, xdot) -> F`` [N]: tension of the suspension damper of that axle for extension
        ``x`` [m] and extension rate ``xdot`` [m/s] (the :mod:`truckride.damper` convention). It
        acts *in addition* to the linear damper of the model: build the model with that axle's
        damping set to 0 to replace it.
    method, rtol, atol :
        Passed to :func:`scipy.integrate.solve_ivp`.
    """
    from scipy.integrate import solve_ivp

    t, U, dt = _check_U(model, t, U)
    laws = _force_map(model, dampers or {})
    A, B = model.A, model.B
    x = np.zeros(model.n_states) if x0 is None else np.asarray(x0, float)
    X = np.empty((t.size, model.n_states))

    def rhs(_, s, u):
        if laws:
            u = u.copy()
            for j, dr, rr, law in laws:
                u[j] = float(law(-(dr @ s), -(rr @ s)))  # extension = −compression
        return A @ s + B @ u

    for k in range(t.size):
        X[k] = x
        if k == t.size - 1:
            break
        sol = solve_ivp(rhs, (t[k], t[k + 1]), x, method=method, rtol=rtol, atol=atol, args=(U[k],))
        if not sol.success:
            raise UnstableSimulationError(f"integrator failed at t = {t[k]:.4g} s: {sol.message}")
        x = sol.y[:, -1]
    Uf = U.copy()
    for j, dr, rr, law in laws:
        Uf[:, j] = [float(law(-(dr @ s), -(rr @ s))) for s in X]
    io = model.output_index(outputs)
    Y = X @ model.C[io].T + Uf @ model.D[io].T
    names = [model.outputs[i] for i in io]
    return Signals(t, {n: Y[:, j] for j, n in enumerate(names)}, {n: model.units.get(n, "") for n in names},
                   {"model": model.meta.get("model"), "method": f"solve_ivp/{method}"}).check_finite("integrator")


def simulate_cosim(model: LinearModel, t, U, dampers: Mapping, *, commands: Mapping | Callable | None = None,
                   x0=None, outputs=None) -> Signals:
    """Exact ZOH recursion with stateful dampers stepped once per sample.

    Which input a damper drives: each key of ``dampers`` names a force input by the rule of
    :func:`damper_input` (the input itself, ``<key>_force`` or ``<key>_susp_force``), and the
    damper's stroke is the relative motion of the two points that input acts on
    (:func:`_stroke_rows`), so any model with force inputs works, e.g. ``{"susp": d}`` on
    :func:`~truckride.modal.build_quarter_car` or ``{"front": d1, "rear": d2}`` on
    :func:`~truckride.modal.build_pitch_plane`. The force columns of ``U`` that dampers drive are
    overwritten by the damper forces.

    Per sample ``k`` (time ``t_k``):

    1. the outputs ``y_k = C x_k + D u_k⁻`` are formed with the damper forces *held from the
       previous sample* (zero at ``k = 0``), i.e. what the sensors read at ``t_k`` just before
       the update, accelerations included; a callable ``commands(k, y)`` gets them as a dict
       (output name -> value) and returns ``{key: command}`` (a controller), else ``commands``
       is a constant mapping;
    2. each damper gets its present extension and rate (negated compression of the stroke),
       ``F = damper.step(x, xdot, dt, command)`` (see :class:`truckride.damper.Damper`);
    3. ``F`` is held over ``[t_k, t_k+1)``: ``x_k+1 = Ad x_k + Bd u_k``.

    The returned outputs at ``t_k`` include the new forces ``F`` (the values just after the
    update, as the closed-loop studies record them).
    """
    t, U, dt = _check_U(model, t, U)
    laws = _force_map(model, dampers)
    Ad, Bd = model.discretize(dt)
    x = np.zeros(model.n_states) if x0 is None else np.asarray(x0, float)
    X = np.empty((t.size, model.n_states))
    Uf = U.copy()
    for _, _, _, d in laws:
        d.reset()
    keys = list(dampers)
    cols = [j for j, _, _, _ in laws]
    held = np.zeros(len(laws))  # damper forces acting just before the sample
    C, D, names_out = model.C, model.D, model.outputs
    for k in range(t.size):
        X[k] = x
        Uf[k, cols] = held
        if callable(commands):
            y = C @ x + D @ Uf[k]
            cmd = commands(k, dict(zip(names_out, y, strict=True)))
        else:
            cmd = commands or {}
        for i, (a, (_, dr, rr, d)) in enumerate(zip(keys, laws, strict=True)):
            held[i] = float(d.step(-(dr @ x), -(rr @ x), dt, cmd.get(a, 0.0)))
        Uf[k, cols] = held
        x = Ad @ x + Bd @ Uf[k]
        if not np.all(np.isfinite(x)):
            raise UnstableSimulationError(f"co-simulation went unstable at t = {t[k]:.4g} s")
    io = model.output_index(outputs)
    Y = X @ model.C[io].T + Uf @ model.D[io].T
    names = [model.outputs[i] for i in io]
    return Signals(t, {n: Y[:, j] for j, n in enumerate(names)}, {n: model.units.get(n, "") for n in names},
                   {"model": model.meta.get("model"), "method": "zoh+damper"})


def drive(model: LinearModel, profile, speed: float, *, fs: float = 1000.0, duration: float | None = None,
          side: str = "left", outputs=None, interp: str = "linear") -> Signals:
    """Drive the linear model over a road profile at constant speed (exact ZOH).

    Parameters
    ----------
    model : LinearModel
        E.g. :func:`truckride.modal.build_pitch_plane`.
    profile : truckride.terrain.RoadProfile
    speed : float
        [m/s].
    fs : float
        Sampling rate [Hz].
    duration : float, optional
        [s]; default until the front axle reaches the road's end.
    side : {'left', 'right'}
        Which track the single-track model follows.  Tires on cams (``meta["tandem_cams"]``, the
        pitch-plane builder's when the parameter set's tires envelope) follow the cams' effective
        road (:func:`truckride.terrain.wheel_inputs` ``cams``).

    Returns
    -------
    Signals
        Outputs plus the road inputs ``road_<axle>_z`` [m], with meta (speed, road, seed).
    """
    from truckride.terrain import wheel_inputs

    v = positive("speed", speed, "m/s")
    wheel = wheel_inputs(profile, v, axle_offsets(model), fs, duration, interp=interp, cams=model.meta.get("tandem_cams"))
    U = road_inputs(model, wheel, side)
    meta = {**wheel.meta, **{k: profile.meta.get(k) for k in ("road_class", "seed") if k in profile.meta}}
    sig = simulate_zoh(model, wheel.t, U, outputs=outputs, meta=meta)
    for i, r in enumerate(model.road_inputs):
        sig.channels[f"{r}_z"] = U[:, 2 * i]
        sig.units[f"{r}_z"] = "m"
    return sig
