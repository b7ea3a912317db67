"""The ECU compiled: sensor model, law, semi-active projection, inverse and damper in one kernel.

The Python ECU (:class:`truckride.control.ECU` through :class:`~truckride.control.TruckPlugin`)
costs tens of microseconds per control period, more than the truck's own MuJoCo step at 1 ms.
This module packs a reset :class:`~truckride.truck.semi_active.SemiActivePlugin`'s ECUs into
flat arrays (:func:`pack_plugin`: one :class:`CompiledECU`) and evaluates a whole period for every
corner in one `numba <https://numba.pydata.org>`_ function (:func:`ecu_period`), which the
compiled engine (:mod:`truckride.truck.engines.compiled`) calls inside its own stepping loop and
the plugin calls once per period on the other engines.

The laws are not transcribed: the kernel calls the very functions the Python laws evaluate
(:mod:`truckride.control.kernels`, one scalar function per law, dispatched by kind), on the very
parameter rows and state the law packed for itself (:meth:`~truckride.control.kernels.KernelLaw._pack`).
``tests/control/test_control_compiled.py`` runs every law of the registry through the kernel and
through the Python ECU on random signals and requires equal forces bit for bit. Whatever has no
registered function (the MR models' internal state, a learned policy) is refused by
:func:`pack_plugin` with the reason, and the engines then keep the Python path — never a silent
approximation.

Sensor noise is drawn in Python from each axle ECU's own generator, a block of periods at a time
(:meth:`CompiledECU.draw_noise`): one ``standard_normal((K, 4, n))`` call gives the same numbers
as ``K`` calls of ``(4, n)``, so the noise equals the Python ECU's draw for draw.

Law kinds (``KIND``), their parameter rows ``P`` and state ``S``: the registry table of
:mod:`truckride.control.kernels`. A composite law (PID-H∞, PID-double-H∞) is a weighted sum of
terms, evaluated in the order ``w0 f0 + w1 f1 + w2 f2``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

import truckride.control.kernels as _kernels_module
from truckride._jit import refresh_cache
from truckride.control.kernels import KIND, KernelLaw, jit_all
from truckride.errors import InputError

# the registered laws' compiled functions (the kernel below calls them; law_force re-exported)
_K = jit_all()
law_force, memoryless_command = _K.law_force, _K.memoryless_command

__all__ = ["available", "CompiledECU", "pack_plugin", "empty_ecu", "ecu_period", "NotCompilable", "KIND", "law_force"]

_DAMPER = {"IdealVariableDamper": 0, "OnOffDamper": 1}


class NotCompilable(Exception):
    """The plugin has a part the kernel does not transcribe (the message says which)."""


def available() -> bool:
    """Whether numba is importable (the compiled paths are optional)."""
    try:
        import numba  # noqa: F401
    except ImportError:  # pragma: no cover - numba is a dependency
        return False
    return True


# ---------------------------------------------------------------- packing (Python, once per run)
@dataclass
class CompiledECU:
    """Every array the kernel needs for ``nc`` corners (built by :func:`pack_plugin`).

    Attributes
    ----------
    icfg : ndarray of int64
        ``[noisy, delay_steps, true_velocity, has_delay]``.
    fcfg : ndarray of float
        ``[p, q, delay_fraction]`` of the leaky velocity integrator and the latency.
    sig : ndarray, shape (4, nc)
        Noise standard deviation per raw channel and corner.
    term_kind, term_p0, term_s0 : ndarray of int64
        Per term: law kind, offset in :attr:`P`, offset in :attr:`S` (per corner: ``+ corner * ns``).
    term_w : ndarray
        Weight of each term in its law's sum.
    corner_t0 : ndarray of int64
        First term of each corner's law.
    corner_nt : ndarray of int64, shape (2, nc)
        Number of terms of each corner's law, and the corner's index inside its axle's block (its
        state's place in the terms' per-corner state).
    P, S : ndarray
        Flat parameters and state.
    damper_kind : ndarray of int64
        0 ideal (``c = c_lo + u (c_hi − c_lo)``), 1 on-off (``c_hi`` for ``u >= 0.5``).
    c_lo, c_hi, c_passive : ndarray
        Damper coefficients and the built-in passive tendon damping per corner [N s/m].
    """

    icfg: np.ndarray
    fcfg: np.ndarray
    sig: np.ndarray
    term_kind: np.ndarray
    term_p0: np.ndarray
    term_s0: np.ndarray
    term_ns: np.ndarray
    term_w: np.ndarray
    corner_t0: np.ndarray
    corner_nt: np.ndarray
    P: np.ndarray
    S: np.ndarray
    damper_kind: np.ndarray
    c_lo: np.ndarray
    c_hi: np.ndarray
    c_passive: np.ndarray
    sens: np.ndarray  #: (3, nc): integrated velocity, previous acceleration, last commanded force
    dbuf: np.ndarray  #: (delay + 2, 4, nc) ring buffer of the raw channels
    vbuf: np.ndarray  #: (delay + 2, nc) ring buffer of the true velocity
    head: np.ndarray  #: ring-buffer head (int64, 1)
    groups: list  #: (slice, generator or None) per axle ECU, for the noise
    nc: int

    @property
    def all_corners(self) -> np.ndarray:
        """Indices 0 … nc − 1 (the kernel's corner list for a whole truck or fleet)."""
        a = getattr(self, "_all", None)
        if a is None or a.size != self.nc:
            a = self._all = np.arange(self.nc, dtype=np.int64)
        return a

    def draw_noise(self, k: int) -> np.ndarray:
        """Standard-normal draws of the next ``k`` periods, (k, 4, nc), each axle from its own generator."""
        z = np.zeros((k, 4, self.nc))
        if self.icfg[0]:
            for sl, rng in self.groups:
                z[:, :, sl] = rng.standard_normal((k, 4, sl.stop - sl.start))
        return z

    def outputs(self) -> dict:
        """Scratch output arrays of one period (the kernel writes them in place)."""
        n = self.nc
        return {"f_out": np.zeros(n), "f_del": np.zeros(n), "clipped": np.zeros(n, dtype=np.bool_),
                "scratch": np.zeros((8, n))}


def empty_ecu(nc: int) -> CompiledECU:
    """A :class:`CompiledECU` of ``nc`` corners with no law (the compiled engine's placeholder for a
    passive run, whose kernel never calls it)."""
    z, zi = np.zeros(nc), np.zeros(nc, np.int64)
    return CompiledECU(icfg=np.zeros(4, np.int64), fcfg=np.zeros(3), sig=np.zeros((4, nc)),
                       term_kind=np.zeros(0, np.int64), term_p0=np.zeros(0, np.int64), term_s0=np.zeros(0, np.int64),
                       term_ns=np.zeros(0, np.int64), term_w=np.zeros(0), corner_t0=zi,
                       corner_nt=np.zeros((2, nc), np.int64),
                       P=np.zeros(0), S=np.zeros(0), damper_kind=zi.copy(), c_lo=z, c_hi=z.copy(),
                       c_passive=z.copy(), sens=np.zeros((3, nc)), dbuf=np.zeros((2, 4, nc)),
                       vbuf=np.zeros((2, nc)), head=np.zeros(1, np.int64), groups=[], nc=nc)


def _law_terms(law, n: int):
    """[(kind id, weight, parameter row, initial state (n, ns))] of a reset law's terms: its own
    :class:`~truckride.control.kernels.LawPack`, the rows and state its ``force`` uses."""
    if not isinstance(law, KernelLaw):
        raise NotCompilable(f"law {getattr(law, 'name', type(law).__name__)!r} has no compiled form")
    try:
        pk = law._pack(n)
    except InputError as exc:
        raise NotCompilable(str(exc)) from None
    T, nt = pk.T, pk.T.shape[1]
    out = []
    for j in range(nt):
        kind, p0, s0, ns = (int(x) for x in T[:, j])
        p1 = int(T[1, j + 1]) if j + 1 < nt else pk.P.size
        st0 = pk.S[s0:s0 + n * ns].reshape(n, ns).copy()
        if kind == KIND["pid"] and np.any(st0[:, 4] != 0.0):
            raise NotCompilable("the PID law has run already (reset it first)")
        out.append((kind, float(pk.W[j]), pk.P[p0:p1].copy(), st0))
    return out


def pack_plugin(plugin) -> CompiledECU:
    """The compiled form of a reset :class:`~truckride.truck.semi_active.SemiActivePlugin`.

    Raises
    ------
    NotCompilable
        A damper, sensor model or law the kernel does not transcribe (MR models, a damper
        delay, a learned policy), or axle ECUs with different sensor settings.
    """
    from truckride.control.sensors import SensorModel

    groups = getattr(plugin, "groups", None)
    slices = getattr(plugin, "_slices", None)
    if not groups or slices is None:
        raise NotCompilable("only a reset SemiActivePlugin has a compiled form")
    nc = sum(sl.stop - sl.start for sl in slices)
    ecus = [tp.ecu for _, tp in groups]
    sens = [e.sensors for e in ecus]
    if any(type(s) is not SensorModel for s in sens):
        raise NotCompilable("a custom sensor model has no compiled form")
    key = {(s.latency, s.cutoff, s.velocity, tuple(sorted(s.noise.items()))) for s in sens}
    if len(key) != 1 or len({e.dt for e in ecus}) != 1:
        raise NotCompilable("axle ECUs with different sensor settings or rates")
    s0 = sens[0]
    kinds, p0, s0s, ns_l, ws, P, S_parts = [], [], [], [], [], [], []
    t0, nt, kin = (np.zeros(nc, np.int64) for _ in range(3))
    dk = np.zeros(nc, np.int64)
    lo, hi = np.zeros(nc), np.zeros(nc)
    s_off = 0
    for sl, ecu in zip(slices, ecus, strict=True):
        d = ecu.damper
        name = type(d).__name__
        if name not in _DAMPER:
            raise NotCompilable(f"damper {name} has no compiled form")
        dk[sl] = _DAMPER[name]
        lo[sl], hi[sl] = d.c_lo, d.c_hi
        n = sl.stop - sl.start
        terms = _law_terms(ecu.controller, n)
        t0[sl] = len(kinds)
        kin[sl] = np.arange(n)
        nt[sl] = len(terms)
        for kind, w, par, st0 in terms:
            kinds.append(kind)
            ws.append(float(w))
            p0.append(sum(len(x) for x in P))
            P.append(np.array(par, dtype=float))
            ns = st0.shape[1]
            # state of this term: corner-major block of the axle's corners, offset by the corner
            # index inside the axle (the kernel adds (corner - first corner of the axle) * ns)
            s0s.append(s_off)
            ns_l.append(ns)
            S_parts.append(np.array(st0, dtype=float).ravel())
            s_off += n * ns
    fl0 = np.concatenate([np.array(e.sensors._f_last, dtype=float) for e in ecus])
    v0 = np.concatenate([np.array(e.sensors._v, dtype=float) for e in ecus])
    a0 = np.concatenate([np.array(e.sensors._a_prev, dtype=float) for e in ecus])
    sens_state = np.stack([v0, a0, fl0])
    delay = s0._delay
    nd = delay._n if delay is not None else 0
    frac = delay._frac if delay is not None else 0.0
    if delay is not None and delay._buf is not None:
        raise NotCompilable("the sensor delay line has run already (reset the plugin first)")
    sig = np.concatenate([e.sensors._sig * np.ones((4, sl.stop - sl.start)) for e, sl in zip(ecus, slices, strict=True)],
                         axis=1)
    noisy = bool(s0._noisy)
    rngs = [(sl, e.sensors._rng if noisy else None) for e, sl in zip(ecus, slices, strict=True)]
    return CompiledECU(
        icfg=np.array([int(noisy), nd, int(s0._true_vel), int(delay is not None)], dtype=np.int64),
        fcfg=np.array([s0._p, s0._q, frac]), sig=np.ascontiguousarray(sig),
        term_kind=np.array(kinds, np.int64), term_p0=np.array(p0, np.int64), term_s0=np.array(s0s, np.int64),
        term_ns=np.array(ns_l, np.int64), term_w=np.array(ws), corner_t0=t0, corner_nt=np.stack([nt, kin]),
        P=np.concatenate(P) if P else np.zeros(0), S=np.concatenate(S_parts) if S_parts else np.zeros(0),
        damper_kind=dk, c_lo=lo, c_hi=hi, c_passive=np.array(plugin._c, dtype=float),
        sens=np.ascontiguousarray(sens_state), dbuf=np.zeros((nd + 2, 4, nc)), vbuf=np.zeros((nd + 2, nc)),
        head=np.zeros(1, np.int64), groups=rngs, nc=nc)


# ---------------------------------------------------------------- the kernel (numba)
# the kernel calls the laws of truckride.control.kernels: numba's cache of this module follows them
refresh_cache(__file__, [_kernels_module.__file__])

try:
    from numba import njit
except ImportError:  # pragma: no cover - numba is a dependency; the engines fall back
    def njit(*a, **k):
        return (lambda f: f) if not a or not callable(a[0]) else a[0]


@njit(cache=True, nogil=True)
def _ecu_kernel(idx, ba, wa, defl_c, rate_c, vt, z, icfg, fcfg, sig, term_kind, term_p0, term_s0, term_ns,
               term_w, corner_t0, corner_nt, P, S, damper_kind, c_lo, c_hi, c_passive, sens, dbuf, vbuf,
               head, f_out, f_del, clipped, scratch):
    """One control period for the corners ``idx``: the truck's compression-convention inputs in, the
    damper actuators' force (``f_out``) out.  ``scratch`` rows: a, w, d, r, v (measured), f
    wanted, f target, command.  Corners are independent (each its own sensor, law and delay state),
    so disjoint ``idx`` sets (with their own ``head``) may run in parallel threads."""
    noisy, nd, true_vel, has_delay = icfg[0], icfg[1], icfg[2], icfg[3]
    p, q, frac = fcfg[0], fcfg[1], fcfg[2]
    size = nd + 2
    if has_delay:
        head[0] = (head[0] + 1) % size
    h = head[0]
    ia = (h - nd) % size
    ib = (h - nd - 1) % size
    for ii in range(idx.shape[0]):
        i = idx[ii]
        # TruckPlugin: extension = −compression; SensorModel.measure: noise, delay
        raw0, raw1, raw2, raw3 = ba[i], wa[i], -defl_c[i], -rate_c[i]
        if noisy:
            raw0 = raw0 + sig[0, i] * z[0, i]
            raw1 = raw1 + sig[1, i] * z[1, i]
            raw2 = raw2 + sig[2, i] * z[2, i]
            raw3 = raw3 + sig[3, i] * z[3, i]
        if has_delay:
            dbuf[h, 0, i], dbuf[h, 1, i], dbuf[h, 2, i], dbuf[h, 3, i] = raw0, raw1, raw2, raw3
            if frac == 0.0:
                raw0, raw1, raw2, raw3 = dbuf[ia, 0, i], dbuf[ia, 1, i], dbuf[ia, 2, i], dbuf[ia, 3, i]
            else:
                g = 1.0 - frac
                raw0 = g * dbuf[ia, 0, i] + frac * dbuf[ib, 0, i]
                raw1 = g * dbuf[ia, 1, i] + frac * dbuf[ib, 1, i]
                raw2 = g * dbuf[ia, 2, i] + frac * dbuf[ib, 2, i]
                raw3 = g * dbuf[ia, 3, i] + frac * dbuf[ib, 3, i]
        if true_vel:
            vv = vt[i]
            if has_delay:
                vbuf[h, i] = vv
                vv = vbuf[ia, i] if frac == 0.0 else (1.0 - frac) * vbuf[ia, i] + frac * vbuf[ib, i]
            sens[0, i] = vv
        else:
            vv = p * sens[0, i] + q * (raw0 + sens[1, i])
            sens[0, i] = vv
            sens[1, i] = raw0
        wv = vv - raw3
        # the law: a weighted sum of terms (Python order: w0 f0 + w1 f1 + ...)
        t0, nt, k_in = corner_t0[i], corner_nt[0, i], corner_nt[1, i]
        # corner_force's weighted sum of the terms, spelled out: measured 1.5x faster here than the
        # inlined call (the state of corner i: its index inside its axle's block of corners)
        fw = 0.0
        for j in range(t0, t0 + nt):
            s = term_s0[j] + k_in * term_ns[j]
            fj = law_force(term_kind[j], P, term_p0[j], S, s, raw0, raw1, raw2, raw3, vv, wv, sens[2, i])
            fw = fj if nt == 1 else (fw + term_w[j] * fj if j > t0 else term_w[j] * fj)
        # envelope of the memoryless damper, the semi-active projection, the inverse (the Python ECU's)
        cl, ch = c_lo[i], c_hi[i]
        f, u = memoryless_command(damper_kind[i], cl, ch, raw3, fw)
        clipped[i] = f != fw
        # the plant's damper: true extension rate
        if damper_kind[i] == 0:
            fd = (cl + u * (ch - cl)) * (-rate_c[i])
        else:
            fd = (ch if u >= 0.5 else cl) * (-rate_c[i])
        sens[2, i] = f
        f_del[i] = fd
        f_out[i] = fd + c_passive[i] * rate_c[i]
        scratch[0, i], scratch[1, i], scratch[2, i], scratch[3, i], scratch[4, i] = raw0, raw1, raw2, raw3, vv
        scratch[5, i], scratch[6, i], scratch[7, i] = fw, f, u
    return 0


def ecu_period(c: CompiledECU, ba, wa, defl_c, rate_c, vt, z, out: dict) -> None:
    """One period of :func:`pack_plugin`'s ECU: compression-convention truck signals in (per
    corner: body and wheel dynamic z acceleration [m/s²], leaf compression [m] and its rate
    [m/s], exact body velocity [m/s]), ``out["f_out"]`` the damper actuators' forces [N]."""
    _ecu_kernel(c.all_corners, ba, wa, defl_c, rate_c, vt, z, c.icfg, c.fcfg, c.sig, c.term_kind, c.term_p0, c.term_s0, c.term_ns,
      c.term_w, c.corner_t0, c.corner_nt, c.P, c.S, c.damper_kind, c.c_lo, c.c_hi, c.c_passive, c.sens,
      c.dbuf, c.vbuf, c.head, out["f_out"], out["f_del"], out["clipped"], out["scratch"])
