"""Linear mechanical systems with named degrees of freedom, inputs and outputs.

A model is assembled as ``M q̈ + C q̇ + K q = E u`` from rigid bodies / modal coordinates and
spring–damper *elements* between points, then written in first-order form ``ẋ = A x + B u``,
``y = C x + D u`` with ``x = [q; q̇]``. Everything is named (states, inputs, outputs): users read
``model.frf(f)["seat_acc", "road_front_z"]``-style by name, never by index.

Why scipy and not python-control for the core: python-control is an optional extra of truckride
(``pip install truckride[control]``) and the models here need only matrix algebra, ZOH
discretisation (:func:`scipy.signal.cont2discrete`) and eigenvalues; :meth:`LinearModel.to_control`
hands the same model to python-control (named signals) for control design.

Sign conventions: displacements positive up [m]; an element's *deflection* is
``z_bottom − z_top`` (compression positive) and its force is ``k·deflection + c·rate``
(positive = compressed, pushing the bodies apart).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import scipy.linalg

from truckride.errors import InputError

__all__ = ["Element", "SystemBuilder", "LinearModel", "Mode"]


@dataclass(frozen=True)
class Element:
    """A linear spring–damper between two points (or a point and a road input).

    Attributes
    ----------
    name : str
    top, bottom : ndarray, shape (n_dof,)
        Maps from ``q`` to the vertical displacement of the upper / lower attachment [m];
        ``bottom`` is zero when the lower end is a road input.
    k, c : float
        Rate [N/m] and damping [N·s/m].
    road : int or None
        Index of the road input driving the lower end (tires), else None.
    """

    name: str
    top: np.ndarray
    bottom: np.ndarray
    k: float
    c: float
    road: int | None = None


@dataclass(frozen=True)
class Mode:
    """One eigenmode of a linear model: frequency [Hz], damping ratio [-], dominant DOF, shape."""

    frequency: float
    damping_ratio: float
    dominant_dof: str
    shape: np.ndarray = field(repr=False)
    participation: dict = field(default_factory=dict, repr=False)

    def to_dict(self) -> dict:
        return {
            "frequency_hz": float(self.frequency),
            "damping_ratio": float(self.damping_ratio),
            "dominant_dof": self.dominant_dof,
        }


class SystemBuilder:
    """Collects masses, elements, inputs and outputs of ``M q̈ + C q̇ + K q = E u``."""

    def __init__(self):
        self.dofs: list[str] = []
        self._M_blocks: list[tuple[slice, np.ndarray]] = []
        self._K_blocks: list[tuple[slice, np.ndarray, np.ndarray]] = []
        self.elements: list[Element] = []
        self.road_inputs: list[str] = []
        self.force_inputs: list[tuple[str, tuple[np.ndarray, np.ndarray]]] = []
        self.outputs: list[tuple[str, str, tuple]] = []
        self.units: dict[str, str] = {}
        #: holonomic constraints ``g·q = 0``: (name, row g over q, index of the DOF eliminated)
        self.constraints: list[tuple[str, np.ndarray, int]] = []

    # -- structure ------------------------------------------------------------------------
    def add_body(self, names, mass, stiffness=None, damping=None) -> slice:
        """Add DOFs ``names`` with mass matrix ``mass`` (and internal K, C). Returns their slice."""
        names = list(names)
        dup = set(names) & set(self.dofs)
        if dup:
            raise InputError(f"degree of freedom {sorted(dup)[0]!r} defined twice")
        n0 = len(self.dofs)
        s = slice(n0, n0 + len(names))
        self.dofs += names
        m = np.atleast_2d(np.asarray(mass, dtype=float))
        self._M_blocks.append((s, m))
        if stiffness is not None or damping is not None:
            k = np.zeros_like(m) if stiffness is None else np.atleast_2d(np.asarray(stiffness, float))
            c = np.zeros_like(m) if damping is None else np.atleast_2d(np.asarray(damping, float))
            self._K_blocks.append((s, k, c))
        return s

    def add_coupling(self, stiffness, damping) -> None:
        """Add full-size (n × n, over the DOFs defined so far) stiffness and damping matrices."""
        k = np.asarray(stiffness, float)
        c = np.asarray(damping, float)
        if k.shape != (self.n, self.n) or c.shape != (self.n, self.n):
            raise InputError(f"coupling matrices must be {self.n}x{self.n}, got {k.shape} and {c.shape}")
        self._K_blocks.append((slice(0, self.n), k, c))

    @property
    def n(self) -> int:
        return len(self.dofs)

    def unit(self, dof: str) -> np.ndarray:
        """Point vector of one DOF."""
        v = np.zeros(self.n)
        v[self.dofs.index(dof)] = 1.0
        return v

    def pad(self, vec: np.ndarray) -> np.ndarray:
        """Zero-extend a point vector defined before later DOFs were added."""
        out = np.zeros(self.n)
        out[: len(vec)] = vec
        return out

    def carried_mass(self, mass: float, levers, surge=None) -> None:
        """A mass carried rigidly at heights above rotating coordinates (fore-aft inertia, gravity).

        ``levers`` is a list of ``(r, h)``: ``r`` maps ``q`` to the rotation [rad] of one link of
        the chain carrying the mass, ``h`` [m] the height of the next joint (or of the mass) above
        that link's pivot. The mass moves fore-aft by ``u = (s + Σ h r)·q`` (``s``: the ``surge``
        map of a fore-aft degree of freedom of the whole vehicle, or none when the fore-aft
        position is held; a common sign for all masses) and sinks by ``½ Σ h (r·q)²``, so it adds

        * ``M += m u uᵀ`` (kinetic energy ½ m u̇²: the parallel-axis m·h² of a body above the axis),
        * ``K −= m g Σ h r rᵀ`` (the weight of a mass above its pivot is destabilising: potential
          ``m g Σ h cos θ``, the inverted-pendulum term; *g* = :data:`truckride.params.GRAVITY`).

        Its vertical motion is not touched (that is the mass's own DOF or the link's).
        """
        from truckride.params import GRAVITY

        m = float(mass)
        if not m >= 0.0:
            raise InputError(f"carried mass must be >= 0 kg, got {mass!r}")
        n = self.n
        u = np.zeros(n) if surge is None else self.pad(np.asarray(surge, float))[:n]
        Kg = np.zeros((n, n))
        for r, h in levers:
            r = self.pad(np.asarray(r, float))[:n]
            u += float(h) * r
            Kg -= m * GRAVITY * float(h) * np.outer(r, r)
        s = slice(0, n)
        self._M_blocks.append((s, m * np.outer(u, u)))
        self._K_blocks.append((s, Kg, np.zeros((n, n))))

    def add_mass(self, mass) -> None:
        """Add a full-size (n × n over the DOFs defined so far) mass matrix [kg, kg·m, kg·m²]."""
        m = np.asarray(mass, float)
        if m.shape != (self.n, self.n):
            raise InputError(f"mass matrix must be {self.n}x{self.n}, got {m.shape}")
        self._M_blocks.append((slice(0, self.n), m))

    def add_stiffness(self, stiffness) -> None:
        """Add a full-size (n × n over the DOFs defined so far) stiffness matrix [N/m, N·m/rad]."""
        k = np.asarray(stiffness, float)
        if k.shape != (self.n, self.n):
            raise InputError(f"stiffness matrix must be {self.n}x{self.n}, got {k.shape}")
        self._K_blocks.append((slice(0, self.n), k, np.zeros_like(k)))

    def spring(self, name: str, top, bottom, k: float, c: float) -> Element:
        """Spring–damper between two points (vectors over q)."""
        e = Element(name, np.asarray(top, float), np.asarray(bottom, float), float(k), float(c))
        self.elements.append(e)
        return e

    def tire(self, name: str, top, road_name: str, k: float, c: float) -> Element:
        """Spring–damper between a point and a road input (displacement + velocity)."""
        self.road_inputs.append(road_name)
        e = Element(name, np.asarray(top, float), np.zeros(0), float(k), float(c), len(self.road_inputs) - 1)
        self.elements.append(e)
        return e

    def force_input(self, name: str, top, bottom) -> None:
        """A force input ``F`` [N] acting as an element between ``top`` and ``bottom``.

        Positive ``F`` is tension (pulls the two points together: the damper convention of
        :mod:`truckride.damper`), so ``F`` pushes ``top`` down and ``bottom`` up.
        """
        self.force_inputs.append((name, (np.asarray(top, float), np.asarray(bottom, float))))

    def output(self, name: str, kind: str, *args, unit: str = "") -> None:
        """Declare an output: ``kind`` in acc, disp, vel, deflection, rate, force, or
        ``constraint`` (the force [N] of the constraint named ``args[0]``, :meth:`constrain`:
        its Lagrange multiplier from the full equations of motion)."""
        if any(o[0] == name for o in self.outputs):
            raise InputError(f"output {name!r} defined twice")
        self.outputs.append((name, kind, args))
        self.units[name] = unit

    def constrain(self, name: str, row, eliminate: str) -> None:
        """Hold ``g·q = 0`` (a pin between two bodies: ``row`` the difference of the two points'
        vertical-displacement maps) by eliminating the DOF ``eliminate``.

        Elimination (not a Lagrange multiplier): with the rows ``G`` of all constraints and ``e``
        the eliminated DOFs, ``q_e = −G_e⁻¹ G_r q_r``, so ``q = T q_r`` and the model is
        ``Tᵀ M T``, ``Tᵀ C T``, ``Tᵀ K T``, ``Tᵀ E`` over the kept DOFs ``q_r`` (the constrained
        Lagrangian, e.g. Cole & Cebon's articulated vehicle, written in independent coordinates);
        every point map ``p`` becomes ``p T``.  The constraint force follows from the full
        equations, :meth:`constraint_forces`.
        """
        if eliminate not in self.dofs:
            raise InputError(f"constraint {name!r} eliminates unknown DOF {eliminate!r}; available: {', '.join(self.dofs)}")
        j = self.dofs.index(eliminate)
        g = self.pad(np.asarray(row, float))
        if any(j == c[2] for c in self.constraints) or g[j] == 0.0:
            raise InputError(f"constraint {name!r} cannot eliminate {eliminate!r} (already eliminated, or not in the constraint)")
        self.constraints.append((name, g, j))

    def reduction(self) -> tuple[np.ndarray, list[int]]:
        """``(T, keep)``: ``q = T q_r`` over the kept DOF indices ``keep`` (:meth:`constrain`)."""
        n = self.n
        e = [c[2] for c in self.constraints]
        keep = [i for i in range(n) if i not in e]
        G = np.array([self.pad(c[1]) for c in self.constraints]).reshape(len(e), n)
        T = np.zeros((n, len(keep)))
        T[keep, np.arange(len(keep))] = 1.0
        if e:
            T[e] = -np.linalg.solve(G[:, e], G[:, keep])
        return T, keep

    def assemble(self):
        """``(M, K, C, E, inputs)`` over every DOF, before any constraint is applied (``M`` as
        summed, not yet symmetrised; ``inputs`` the input names)."""
        n = self.n
        M = np.zeros((n, n))
        K = np.zeros((n, n))
        C = np.zeros((n, n))
        for s, m in self._M_blocks:
            M[s, s] += m
        for s, k, c in self._K_blocks:
            K[s, s] += k
            C[s, s] += c
        n_road = len(self.road_inputs)
        inputs = []
        for r in self.road_inputs:
            inputs += [f"{r}_z", f"{r}_v"]
        inputs += [f for f, _ in self.force_inputs]
        m_in = len(inputs)
        E = np.zeros((n, m_in))
        for e in self.elements:
            top = self.pad(e.top)
            if e.road is None:
                d = self.pad(e.bottom) - top  # deflection = d @ q
                K += e.k * np.outer(d, d)
                C += e.c * np.outer(d, d)
            else:
                K += e.k * np.outer(top, top)
                C += e.c * np.outer(top, top)
                E[:, 2 * e.road] += e.k * top
                E[:, 2 * e.road + 1] += e.c * top
        for i, (_, (top, bottom)) in enumerate(self.force_inputs):
            E[:, 2 * n_road + i] = self.pad(bottom) - self.pad(top)
        return M, K, C, E, inputs

    def constraint_forces(self, q_r, load) -> dict[str, float]:
        """Static force [N] of each constraint at the state ``q_r`` (over the kept DOFs) under the
        generalised ``load`` (over every DOF, eliminated ones too).

        The full equations ``K q − f = Gᵀ λ``, ``q = T q_r``, read at the eliminated DOFs give the
        multipliers ``λ`` (for a pin whose row is ``w_trailer − w_towing`` at the coupling, ``λ``
        is the force up on the trailer and down on the towing unit).
        """
        M, K, C, E, _ = self.assemble()
        T, keep = self.reduction()
        e = [c[2] for c in self.constraints]
        G = np.array([self.pad(c[1]) for c in self.constraints]).reshape(len(e), self.n)
        res = K @ (T @ np.asarray(q_r, float)) - np.asarray(load, float)
        lam = np.linalg.solve(G[:, e].T, res[e])
        return {c[0]: float(v) for c, v in zip(self.constraints, lam, strict=True)}

    def _constraint_rows(self, name: str, full, Aq, Bq):
        """(C row, D row) of constraint ``name``'s force: ``λ = S (M q̈ + C q̇ + K q − E u)_e``
        over the full coordinates ``q = T q_r`` read at the eliminated DOFs ``e``
        (``S = G_eᵀ⁻¹``), with ``q̈ = Aq x + Bq u`` the model's accelerations: the force's change
        about static equilibrium.  At a static state (``K q = −g M r``, no velocity, no input) the
        model's ``q̈ = g r`` makes ``M q̈ = −f``, so the row then reads the whole static force."""
        names = [c[0] for c in self.constraints]
        if name not in names:
            raise InputError(f"unknown constraint {name!r}; available: {', '.join(names)}")
        Mf, Kf, Cf, Ef, T = full
        e = [c[2] for c in self.constraints]
        G = np.array([self.pad(c[1]) for c in self.constraints]).reshape(len(e), self.n)
        s = np.linalg.inv(G[:, e].T)[names.index(name)]
        P = s @ (Mf @ T)[e]
        c_row = P @ Aq + np.concatenate([s @ (Kf @ T)[e], s @ (Cf @ T)[e]])
        d_row = P @ Bq - s @ Ef[e]
        return c_row, d_row

    # -- assembly -------------------------------------------------------------------------
    def build(self, meta: dict | None = None) -> LinearModel:
        M, K, C, E, inputs = self.assemble()
        m_in = len(inputs)
        if self.constraints:
            T, keep = self.reduction()
            full = (0.5 * (M + M.T), K, C, E, T)  # for the constraint forces
            M, K, C, E = T.T @ M @ T, T.T @ K @ T, T.T @ C @ T, T.T @ E
            dofs = [self.dofs[i] for i in keep]

            def red(v):
                return self.pad(v) @ T
        else:
            dofs = list(self.dofs)
            red = self.pad
        n = len(dofs)
        M = 0.5 * (M + M.T)
        Minv = np.linalg.inv(M)
        A = np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ K, -Minv @ C]])
        B = np.vstack([np.zeros((n, m_in)), Minv @ E])
        rows_C, rows_D, names = [], [], []
        elements = {e.name: e for e in self.elements}
        for name, kind, args in self.outputs:
            c_row = np.zeros(2 * n)
            d_row = np.zeros(m_in)
            if kind in ("acc", "disp", "vel"):
                p = red(args[0])
                if kind == "disp":
                    c_row[:n] = p
                elif kind == "vel":
                    c_row[n:] = p
                else:
                    c_row = p @ A[n:]
                    d_row = p @ B[n:]
            elif kind in ("deflection", "rate", "force"):
                e = elements[args[0]]
                top = red(e.top)
                if e.road is None:
                    d = red(e.bottom) - top
                    dz, dv = d, d
                else:
                    dz = dv = -top
                if kind in ("deflection", "force"):
                    c_row[:n] += (e.k if kind == "force" else 1.0) * dz
                    if e.road is not None:
                        d_row[2 * e.road] += e.k if kind == "force" else 1.0
                if kind in ("rate", "force"):
                    c_row[n:] += (e.c if kind == "force" else 1.0) * dv
                    if e.road is not None:
                        d_row[2 * e.road + 1] += e.c if kind == "force" else 1.0
            elif kind == "constraint" and self.constraints:
                c_row, d_row = self._constraint_rows(args[0], full, A[n:], B[n:])
            else:
                raise InputError(f"unknown output kind {kind!r}")
            rows_C.append(c_row)
            rows_D.append(d_row)
            names.append(name)
        states = [f"{d}_q" for d in dofs] + [f"{d}_qd" for d in dofs]
        elements_out = tuple(self.elements)
        if self.constraints:  # the model's elements over its own (kept) coordinates
            elements_out = tuple(Element(e.name, red(e.top), red(e.bottom) if e.road is None else np.zeros(0), e.k,
                                         e.c, e.road) for e in self.elements)
        model = LinearModel(
            A=A, B=B, C=np.array(rows_C).reshape(len(names), 2 * n), D=np.array(rows_D).reshape(len(names), m_in),
            states=tuple(states), inputs=tuple(inputs), outputs=tuple(names), units=dict(self.units),
            M=M, Cd=C, K=K, E=E, dofs=tuple(dofs), elements=elements_out,
            road_inputs=tuple(self.road_inputs), meta=dict(meta or {}),
        )
        model.builder = self
        return model

    def with_damping(self, extra: dict) -> SystemBuilder:
        """A copy whose elements named in ``extra`` get ``extra[name]`` [N·s/m] more damping."""
        import copy

        unknown = sorted(set(extra) - {e.name for e in self.elements})
        if unknown:
            raise InputError(f"unknown element {unknown[0]!r}; available: {', '.join(e.name for e in self.elements)}")
        sb = copy.copy(self)
        sb.elements = [Element(e.name, e.top, e.bottom, e.k, e.c + float(extra.get(e.name, 0.0)), e.road)
                       for e in self.elements]
        return sb


@dataclass(eq=False)
class LinearModel:
    """``ẋ = A x + B u``, ``y = C x + D u`` with named states, inputs and outputs.

    Also carries the second-order matrices (``M``, ``Cd``, ``K``, ``E``), the DOF names and the
    elements it was built from. Inputs are, per road contact ``r``, ``r_z`` [m] and ``r_v``
    [m/s], then the force inputs [N].
    """

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    states: tuple[str, ...]
    inputs: tuple[str, ...]
    outputs: tuple[str, ...]
    units: dict
    M: np.ndarray
    Cd: np.ndarray
    K: np.ndarray
    E: np.ndarray
    dofs: tuple[str, ...]
    elements: tuple[Element, ...]
    road_inputs: tuple[str, ...]
    meta: dict = field(default_factory=dict)
    builder: SystemBuilder | None = field(default=None, repr=False)

    def with_damping(self, extra: dict) -> LinearModel:
        """The same model with extra viscous damping [N·s/m] on the named elements.

        Used for equivalent linearisations (e.g. inter-leaf friction as ``c_eq`` on
        ``<axle>_susp``, :func:`truckride.modal.spectral.equivalent_friction`).
        """
        if self.builder is None:
            raise InputError("this model was not built by a SystemBuilder; cannot add element damping")
        return self.builder.with_damping(extra).build(dict(self.meta))

    # -- names ----------------------------------------------------------------------------
    def _idx(self, names, pool, what) -> list[int]:
        if names is None:
            return list(range(len(pool)))
        if isinstance(names, str):
            names = [names]
        out = []
        for n in names:
            if n not in pool:
                raise InputError(f"unknown {what} {n!r}; available: {', '.join(pool)}")
            out.append(pool.index(n))
        return out

    def output_index(self, names) -> list[int]:
        return self._idx(names, self.outputs, "output")

    def input_index(self, names) -> list[int]:
        return self._idx(names, self.inputs, "input")

    @property
    def n_states(self) -> int:
        return self.A.shape[0]

    # -- analysis -------------------------------------------------------------------------
    def frf(self, f, outputs=None, inputs=None) -> np.ndarray:
        """Frequency response ``H(j2πf) = C (j2πf I − A)⁻¹ B + D``.

        Parameters
        ----------
        f : array_like
            Frequencies [Hz].
        outputs, inputs : str or list of str, optional
            Names (default all).

        Returns
        -------
        ndarray, complex, shape (n_f, n_outputs, n_inputs)
        """
        f = np.atleast_1d(np.asarray(f, dtype=float))
        io, ii = self.output_index(outputs), self.input_index(inputs)
        Cs, Bs, Ds = self.C[io], self.B[:, ii], self.D[np.ix_(io, ii)]
        s = 2j * np.pi * f
        lam, V = self._eig()
        if V is not None:
            # modal form: H = (C V) diag(1/(s − λ)) (V⁻¹ B) + D, exact for a diagonalisable A
            CV, WB = Cs @ V, self._Vinv @ Bs
            return np.einsum("ok,fk,ki->foi", CV, 1.0 / (s[:, None] - lam[None]), WB) + Ds[None]
        n = self.n_states
        lhs = s[:, None, None] * np.eye(n)[None] - self.A[None]
        X = np.linalg.solve(lhs, np.broadcast_to(Bs.astype(complex), (f.size,) + Bs.shape))
        return np.einsum("oj,fji->foi", Cs, X) + Ds[None]

    def _eig(self):
        """Cached eigen-decomposition of ``A``; ``V`` is None when ill-conditioned (> 1e8)."""
        if not hasattr(self, "_eig_cache"):
            lam, V = np.linalg.eig(self.A)
            if np.linalg.cond(V) > 1e8:
                self._eig_cache = (lam, None)
            else:
                self._eig_cache = (lam, V)
                self._Vinv = np.linalg.inv(V)
        return self._eig_cache

    def poles(self) -> np.ndarray:
        """Eigenvalues of ``A`` [1/s]."""
        return np.linalg.eigvals(self.A)

    def modes(self) -> list[Mode]:
        """Damped eigenmodes (one per complex pair), sorted by frequency.

        Frequency is ``|λ|/2π`` (the undamped natural frequency of the pair), damping ratio
        ``−Re λ/|λ|``, dominant DOF the one with the largest share of kinetic energy
        ``|v_i|² M_ii`` in the mode.
        """
        lam, V = np.linalg.eig(self.A)
        n = len(self.dofs)
        out = []
        for k in np.argsort(np.abs(lam)):
            lk = lam[k]
            if lk.imag < 0 or (abs(lk.imag) < 1e-9 * max(abs(lk), 1.0)):
                continue  # keep one of each pair; drop overdamped real poles
            shape = V[:n, k]
            energy = np.abs(shape) ** 2 * np.diag(self.M)
            share = energy / energy.sum()
            dom = self.dofs[int(np.argmax(share))]
            part = {self.dofs[i]: float(share[i]) for i in np.argsort(share)[::-1][:3]}
            out.append(Mode(abs(lk) / (2 * np.pi), -lk.real / abs(lk), dom, shape, part))
        return out

    def undamped_frequencies(self) -> np.ndarray:
        """Natural frequencies [Hz] of ``K φ = ω² M φ`` (damping removed)."""
        w2 = scipy.linalg.eigh(self.K, self.M, eigvals_only=True)
        return np.sqrt(np.clip(w2, 0, None)) / (2 * np.pi)

    def static_response(self, load) -> dict[str, float]:
        """Outputs for a static load: ``q = K⁻¹ load``, inputs zero (a DOF with no stiffness and
        no load, e.g. a surge held only by a damper, stays at 0).

        ``load`` [N] is a generalised force vector over the DOFs (e.g. :meth:`gravity_load`).
        """
        load = np.asarray(load, float)
        free = np.all(self.K == 0.0, axis=1) & (load == 0.0)  # unrestrained, unloaded (a surge DOF)
        q = np.zeros_like(load)
        keep = ~free
        q[keep] = np.linalg.solve(self.K[np.ix_(keep, keep)], load[keep])
        x = np.concatenate([q, np.zeros_like(q)])
        y = self.C @ x
        return dict(zip(self.outputs, map(float, y), strict=True))

    def gravity_load(self, g: float = 9.81) -> np.ndarray:
        """Generalised gravity force ``−g M r`` with ``r`` a unit rigid upward translation.

        ``r`` is taken from ``meta["rigid_translation"]`` (the model knows which of its
        coordinates move by 1 when everything rises by 1 m).
        """
        r = np.asarray(self.meta["rigid_translation"], float)
        return -g * self.M @ r

    def discretize(self, dt: float) -> tuple[np.ndarray, np.ndarray]:
        """Exact zero-order-hold discretisation ``(Ad, Bd)`` (:func:`scipy.signal.cont2discrete`)."""
        from scipy.signal import cont2discrete

        Ad, Bd, *_ = cont2discrete((self.A, self.B, self.C, self.D), dt, method="zoh")
        return Ad, Bd

    def to_control(self):
        """The model as a python-control ``StateSpace`` with named states, inputs and outputs."""
        try:
            import control
        except ImportError:  # pragma: no cover - optional extra
            raise InputError("python-control is not installed; pip install 'truckride[control]'") from None
        return control.ss(self.A, self.B, self.C, self.D, states=list(self.states),
                          inputs=list(self.inputs), outputs=list(self.outputs))
