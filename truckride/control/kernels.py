"""Every semi-active law's arithmetic, once: a scalar function per law and the registry of them.

A law is one function on floats, ``f(P, p, S, s, a, w, d, r, v, wv, fl) -> F`` [N]:

=======  ===================================================================================
``P``    flat parameter array; the law's row starts at ``P[p]`` (its entries: the registry's
         ``params``, SI units)
``S``    flat state array; this corner's state starts at ``S[s]`` (``state`` entries, written
         in place: integrators, filters, an H∞ state vector)
``a``    body acceleration ``ẍ1`` [m/s²]        ``w``   wheel acceleration ``ẍ2`` [m/s²]
``d``    extension ``x1 - x2`` [m]              ``r``   extension rate ``v = ẋ1 - ẋ2`` [m/s]
``v``    body velocity ``ẋ1`` [m/s]            ``wv``  wheel velocity ``ẋ2`` [m/s]
``fl``   force commanded at the previous instant [N]
=======  ===================================================================================

(sign conventions: :mod:`truckride.control.base`). The functions are plain Python that
`numba <https://numba.pydata.org>`_ compiles (:func:`truckride._jit.jitted`; the plain functions
where numba is missing) on first use, :func:`jit_all` (importing this module does not import
numba). Both evaluators call them:

* the law classes (:mod:`truckride.control.laws`, :mod:`truckride.control.robust`), through
  :class:`KernelLaw`: ``force(m)`` packs the law's parameter row once and evaluates every corner in
  one compiled loop (:func:`law_forces`); the Python ECU (:class:`truckride.control.ECU`) evaluates
  law, projection and inverse of a memoryless damper in one compiled call (:func:`ecu_forces`), the
  law and the projection for an MR damper (:func:`ecu_project`);
* the compiled ECU (:func:`truckride.control.compiled.ecu_period`), whose kernel calls the dispatch
  :func:`law_force` per corner and term, and :func:`memoryless_command`.

A composite law (PID-H∞, PID-double-H∞) is a weighted sum of terms, each a registered law with
its own row and state, summed in the order ``w0 f0 + w1 f1 + w2 f2``.

Registry (:data:`LAWS`, name → :class:`LawKernel`; ``KIND`` ids as in the packed ECU's
``term_kind``):

==================  ====  ============================================  ===============================
name                kind  parameter row ``P``                           state per corner ``S``
==================  ====  ============================================  ===============================
passive             0     c                                             –
sky-onoff           1     c_min, c_max                                  –
gnd-onoff           2     c_min, c_max                                  –
bal-onoff           3     c_min, c_max                                  –
strecker            4     c_min, c_max                                  –
skyhook             5     c_sky                                         –
groundhook          6     −c_gnd                                        –
balance             7     −k_s                                          –
bakar               8     c_ms, α, 1 − α                                –
kashem              9     c_smooth, c_rough, v_smooth, v_rough, k       mean square of ``v``
hybrid              10    sh, sl, gh, gl, bh, bl, has_balance           –
sh-add              11    α², c_min, c_max                              –
pid                 12    kp, ki, kd, p, q, da, db                      y, prev, d, e_prev, started
hinf                13    c0, order k, Cd (k), Dd (2), Adᵀ (k²), Bdᵀ    x (k)
lqr                 14    K0..K3, k_s, m_u, k_t                         –
==================  ====  ============================================  ===============================

Numba caches each compiled function keyed by its own source file only: after editing a law here,
the compiled callers in other modules (:func:`truckride.control.compiled._ecu_kernel`, the compiled
truck engine) keep their cached copy until their cache is cleared (``__pycache__/*.nbi``, ``*.nbc``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from types import SimpleNamespace

import numpy as np

from truckride._jit import jitted
from truckride.control.base import Controller, Measured
from truckride.errors import InputError

__all__ = ["LawKernel", "LAWS", "KIND", "KernelLaw", "LawPack", "pack_law", "jit_all", "law_force",
           "corner_force", "law_forces", "semi_active_project", "memoryless_command", "ecu_forces", "ecu_project"]


@dataclass(frozen=True)
class LawKernel:
    """One registered law: its kind id, its scalar function and the layout of its rows.

    Attributes
    ----------
    name : str
        Registry name (the kernel's, e.g. ``"sky-onoff"``; not the controller name).
    kind : int
        Id in the packed ECU's ``term_kind`` and in :func:`law_force`'s dispatch.
    py : callable
        The plain Python function (:meth:`fn`: its compiled form).
    params : tuple of str
        Names of the parameter row's entries (a trailing ``"..."``: a variable-length tail).
    state : int
        State entries per corner (``-1``: depends on the parameters, the H∞ order).
    """

    name: str
    kind: int
    py: object
    params: tuple
    state: int

    def fn(self):
        """The compiled scalar function (the plain one without numba)."""
        return getattr(jit_all(), self.py.__name__)


#: name -> LawKernel, in kind order
LAWS: dict[str, LawKernel] = {}
#: name -> kind id
KIND: dict[str, int] = {}
#: module functions compiled by jit_all, callees first
_ORDER: list[str] = []
_JIT: list = []


def _law(name: str, kind: int, params: tuple, state: int = 0):
    def register(fn):
        if name in LAWS or kind in KIND.values():
            raise ValueError(f"law kernel {name!r} / kind {kind} registered twice")
        LAWS[name] = LawKernel(name, kind, fn, tuple(params), state)
        KIND[name] = kind
        _ORDER.append(fn.__name__)
        return fn

    return register


# ---------------------------------------------------------------- the laws (one function each)
@_law("passive", 0, ("c",))
def passive(P, p, S, s, a, w, d, r, v, wv, fl):
    """Passive reference ``F = c v`` (thesis Fig. 4.1 a)."""
    return P[p] * r


@_law("sky-onoff", 1, ("c_min", "c_max"))
def skyhook_onoff(P, p, S, s, a, w, d, r, v, wv, fl):
    """On-off skyhook, thesis eq. 4.9: ``c_max v`` if ``ẋ1 v >= 0``, else ``c_min v``."""
    return (P[p + 1] if v * r >= 0.0 else P[p]) * r


@_law("gnd-onoff", 2, ("c_min", "c_max"))
def groundhook_onoff(P, p, S, s, a, w, d, r, v, wv, fl):
    """On-off groundhook, thesis eq. 4.28: ``c_max v`` if ``-ẋ2 v >= 0`` (tested as ``ẋ2 v <= 0``:
    IEEE products are sign-symmetric, the same test with one operation less)."""
    return (P[p + 1] if wv * r <= 0.0 else P[p]) * r


@_law("bal-onoff", 3, ("c_min", "c_max"))
def balance_onoff(P, p, S, s, a, w, d, r, v, wv, fl):
    """On-off balance, thesis eq. 4.16: ``c_max v`` if ``(x1 - x2) v <= 0``."""
    return (P[p + 1] if d * r <= 0.0 else P[p]) * r


@_law("strecker", 4, ("c_min", "c_max"))
def strecker_groundhook(P, p, S, s, a, w, d, r, v, wv, fl):
    """Strecker et al. (2015) modified groundhook, thesis eq. 1.4: ``c_max v`` if ``ẍ2 v >= 0``."""
    return (P[p + 1] if w * r >= 0.0 else P[p]) * r


@_law("skyhook", 5, ("c_sky",))
def skyhook(P, p, S, s, a, w, d, r, v, wv, fl):
    """Continuous skyhook, wanted ``F = c_sky ẋ1`` (thesis eqs. 4.2–4.7)."""
    return P[p] * v


@_law("groundhook", 6, ("-c_gnd",))
def groundhook(P, p, S, s, a, w, d, r, v, wv, fl):
    """Continuous groundhook, wanted ``F = -c_gnd ẋ2`` (thesis eqs. 4.21–4.26, sign corrected)."""
    return P[p] * wv


@_law("balance", 7, ("-k_s",))
def balance(P, p, S, s, a, w, d, r, v, wv, fl):
    """Continuous balance, wanted ``F = -k_s (x1 - x2)`` (thesis eqs. 4.17–4.19)."""
    return P[p] * d


@_law("bakar", 8, ("c_ms", "alpha", "1 - alpha"))
def bakar_skyhook(P, p, S, s, a, w, d, r, v, wv, fl):
    """Bakar et al. (2015) modified skyhook (thesis eq. 1.6, sign corrected): ``c_ms [α v + (1 - α) ẋ1]``."""
    return P[p] * (P[p + 1] * r + P[p + 2] * v)


@_law("kashem", 9, ("c_sky_smooth", "c_sky_rough", "v_smooth", "v_rough", "k"), state=1)
def kashem_skyhook(P, p, S, s, a, w, d, r, v, wv, fl):
    """Kashem et al. (2015) adaptive skyhook (thesis eq. 1.10, bounds corrected): the mean square
    ``ms ← ms + k (v² − ms)`` of the extension rate schedules ``C_sky`` linearly from ``c_sky_smooth``
    at ``√ms <= v_smooth`` to ``c_sky_rough`` at ``√ms >= v_rough``; ``F = C_sky ẋ1``."""
    ms = S[s] + P[p + 4] * (r**2 - S[s])
    S[s] = ms
    vs, vr = P[p + 2], P[p + 3]
    q = (math.sqrt(ms) - vs) / (vr - vs)
    q = q if q > 0.0 else 0.0
    q = q if q < 1.0 else 1.0
    return (P[p] + q * (P[p + 1] - P[p])) * v


@_law("hybrid", 10, ("sky c_max", "sky c_min", "gnd c_max", "gnd c_min", "bal c_max", "bal c_min", "has_balance"))
def hybrid(P, p, S, s, a, w, d, r, v, wv, fl):
    """Hybrid of the on-off skyhook, groundhook and balance forces (thesis eqs. 4.29–4.32):
    ``(w_sky c_sky(on) + w_gnd c_gnd(on) + w_bal c_bal(on)) v``, the weighted coefficients packed."""
    c = (P[p] if v * r >= 0.0 else P[p + 1]) + (P[p + 2] if wv * r <= 0.0 else P[p + 3])
    if P[p + 6] != 0.0:
        c = c + (P[p + 4] if d * r <= 0.0 else P[p + 5])
    return c * r


@_law("sh-add", 11, ("alpha^2", "c_min", "c_max"))
def skyhook_add(P, p, S, s, a, w, d, r, v, wv, fl):
    """Mixed skyhook-ADD (Savaresi & Spelta 2007): ``c_max v`` if ``ẋ1 v > 0`` where
    ``ẍ1² − α² ẋ1² <= 0``, or ``ẍ1 v > 0`` elsewhere; else ``c_min v``."""
    if a * a - P[p] * v * v <= 0.0:
        on = v * r > 0.0
    else:
        on = a * r > 0.0
    return (P[p + 2] if on else P[p + 1]) * r


@_law("pid", 12, ("kp", "ki", "kd", "p", "q", "da", "db"), state=5)
def pid(P, p, S, s, a, w, d, r, v, wv, fl):
    """PID on the body acceleration, thesis eq. 4.39: ``K_P ẍ1 + K_I ∫ẍ1 + K_D d ẍ1/dt`` with the
    trapezoidal leaky integrator ``y ← p y + q (e + e_prev)`` and the Tustin-filtered derivative
    ``d ← da d + db (e − e_prev)`` (the first call takes ``e_prev = e``)."""
    if S[s + 4] == 0.0:
        S[s + 3] = a
        S[s + 4] = 1.0
    dd = P[p + 5] * S[s + 2] + P[p + 6] * (a - S[s + 3])
    S[s + 2] = dd
    S[s + 3] = a
    y = P[p + 3] * S[s] + P[p + 4] * (a + S[s + 1])
    S[s] = y
    S[s + 1] = a
    return P[p] * a + P[p + 1] * y + P[p + 2] * dd


@_law("hinf", 13, ("c0", "k", "Cd", "Dd", "Ad^T", "Bd^T", "..."), state=-1)
def hinf(P, p, S, s, a, w, d, r, v, wv, fl):
    """Discrete H∞ output feedback (thesis §4.5): ``u = Cd x + Dd y``, ``x ← Ad x + Bd y`` with
    ``y = [x1 − x2, ẋ1]``; wanted ``F = c0 v + u``."""
    k = int(P[p + 1])
    cd = p + 2
    dv = cd + k
    adt = dv + 2
    bdt = adt + k * k
    u = 0.0
    for j in range(k):
        u += S[s + j] * P[cd + j]
    u = u + (d * P[dv] + v * P[dv + 1])
    xn = np.empty(k)
    for i in range(k):
        acc = 0.0
        for j in range(k):
            acc += S[s + j] * P[adt + j * k + i]
        xn[i] = acc + (d * P[bdt + i] + v * P[bdt + k + i])
    for i in range(k):
        S[s + i] = xn[i]
    return P[p] * r + u


@_law("lqr", 14, ("K0", "K1", "K2", "K3", "k_s", "m_u", "k_t"))
def lqr(P, p, S, s, a, w, d, r, v, wv, fl):
    """Clipped-optimal LQR (Tseng & Hedrick 1994): ``F = −(K0 (x1−x2) + K1 ẋ1 + K2 (x2−x_r) + K3 ẋ2)``
    with the tire deflection ``(k_s (x1−x2) + F_last − m_u ẍ2) / k_t``."""
    tdef = (P[p + 4] * d + fl - P[p + 5] * w) / P[p + 6]
    return -(P[p] * d + P[p + 1] * v + P[p + 2] * tdef + P[p + 3] * wv)


# ---------------------------------------------------------------- dispatch and evaluation
def law_force(kind, P, p, S, s, a, w, d, r, v, wv, fl):
    """One term's wanted force [N] at one corner: the registered function of ``kind``."""
    if kind == 0:
        return passive(P, p, S, s, a, w, d, r, v, wv, fl)
    if kind == 1:
        return skyhook_onoff(P, p, S, s, a, w, d, r, v, wv, fl)
    if kind == 2:
        return groundhook_onoff(P, p, S, s, a, w, d, r, v, wv, fl)
    if kind == 3:
        return balance_onoff(P, p, S, s, a, w, d, r, v, wv, fl)
    if kind == 4:
        return strecker_groundhook(P, p, S, s, a, w, d, r, v, wv, fl)
    if kind == 5:
        return skyhook(P, p, S, s, a, w, d, r, v, wv, fl)
    if kind == 6:
        return groundhook(P, p, S, s, a, w, d, r, v, wv, fl)
    if kind == 7:
        return balance(P, p, S, s, a, w, d, r, v, wv, fl)
    if kind == 8:
        return bakar_skyhook(P, p, S, s, a, w, d, r, v, wv, fl)
    if kind == 9:
        return kashem_skyhook(P, p, S, s, a, w, d, r, v, wv, fl)
    if kind == 10:
        return hybrid(P, p, S, s, a, w, d, r, v, wv, fl)
    if kind == 11:
        return skyhook_add(P, p, S, s, a, w, d, r, v, wv, fl)
    if kind == 12:
        return pid(P, p, S, s, a, w, d, r, v, wv, fl)
    if kind == 13:
        return hinf(P, p, S, s, a, w, d, r, v, wv, fl)
    return lqr(P, p, S, s, a, w, d, r, v, wv, fl)


def corner_force(term_kind, term_p0, term_s0, term_ns, term_w, t0, nt, k_in, P, S, a, w, d, r, v, wv, fl):
    """A law's wanted force [N] at one corner: its terms ``t0 … t0 + nt − 1`` summed in order
    (``w0 f0 + w1 f1 + …``; a single term unweighted). The corner's state in term ``j`` is at
    ``term_s0[j] + k_in * term_ns[j]``."""
    fw = 0.0
    for j in range(t0, t0 + nt):
        s = term_s0[j] + k_in * term_ns[j]
        fj = law_force(term_kind[j], P, term_p0[j], S, s, a, w, d, r, v, wv, fl)
        fw = fj if nt == 1 else (fw + term_w[j] * fj if j > t0 else term_w[j] * fj)
    return fw


def law_forces(T, W, P, S, a, w, d, r, v, wv, fl, out):
    """Every corner's wanted force into ``out`` [N]: ``T`` rows kind, p0, s0, ns per term (returns
    nothing: boxing a returned array costs as much as the loop)."""
    nt = T.shape[1]
    kind, p0, s0, ns = T[0], T[1], T[2], T[3]
    for i in range(out.shape[0]):
        out[i] = corner_force(kind, p0, s0, ns, W, 0, nt, i, P, S, a[i], w[i], d[i], r[i], v[i], wv[i], fl[i])


# ---------------------------------------------------------------- the ECU's projection and inverse
def semi_active_project(fw, r, lo, hi):
    """The wanted force ``fw`` [N] projected onto ``[lo, hi] ∩ {F r >= 0}`` (the envelope end nearest
    zero where that set is empty): :func:`~truckride.control.constraint.semi_active_clip_floats`'s
    comparisons (NaN handling included), in its order."""
    lo_d = lo if r < 0 else (0.0 if 0.0 > lo else lo)
    hi_d = hi if r > 0 else (0.0 if 0.0 < hi else hi)
    f = lo_d if (lo_d > fw or lo_d != lo_d) else fw
    f = hi_d if (hi_d < f or hi_d != hi_d) else f
    if lo_d > hi_d:
        f = lo if abs(lo) < abs(hi) else hi
    return f


def memoryless_command(dk, cl, ch, r, fw):
    """``(f, u)``: the wanted force ``fw`` [N] projected onto the memoryless damper's envelope
    ``[min, max] of (cl r, ch r)`` ∩ ``{F r >= 0}`` at the extension rate ``r`` [m/s], and the
    damper's command for it: ``dk`` 0 ideal (``u = (f/r − cl)/(ch − cl)`` saturated to [0, 1]), 1
    on-off (1 where ``ch r`` is nearer ``f`` than ``cl r``). The comparisons of
    :func:`~truckride.control.constraint.semi_active_clip_floats` and of the dampers'
    ``command_for_force_floats`` (NaN handling included), in their order."""
    f0, f1 = cl * r, ch * r
    lo, hi = (f1, f0) if f1 < f0 else (f0, f1)
    f = semi_active_project(fw, r, lo, hi)
    if dk == 0:
        cdf = ch - cl
        u = (f / r - cl) / cdf if r != 0.0 else math.nan
        flo, fhi = cl * r, ch * r
        sg = 1.0 if fhi >= flo else -1.0
        if sg * (f - flo) <= 0:
            u = 0.0
        elif sg * (f - fhi) >= 0:
            u = 1.0
        elif u != u:
            u = 0.0
        else:
            u = u if u > 0.0 else 0.0
            u = u if u < 1.0 else 1.0
    else:
        u = 1.0 if abs(ch * r - f) < abs(cl * r - f) else 0.0
    return f, u


def ecu_forces(T, W, P, S, a, w, d, r, v, wv, fl, dk, c_lo, c_hi, out, clipped):
    """One ECU instant on every corner for a memoryless damper: ``out`` rows wanted force, target
    force [N] and command; ``clipped`` where they differ. Returns the number of corners whose
    envelope is not finite (the caller raises)."""
    nt = T.shape[1]
    kind, p0, s0, ns = T[0], T[1], T[2], T[3]
    bad = 0
    for i in range(r.shape[0]):
        fw = corner_force(kind, p0, s0, ns, W, 0, nt, i, P, S, a[i], w[i], d[i], r[i], v[i], wv[i], fl[i])
        cl, ch, ri = c_lo[i], c_hi[i], r[i]
        e0, e1 = cl * ri, ch * ri
        if e0 - e0 != 0.0 or e1 - e1 != 0.0:
            bad += 1
        f, u = memoryless_command(dk, cl, ch, ri, fw)
        out[0, i] = fw
        out[1, i] = f
        out[2, i] = u
        clipped[i] = f != fw
    return bad


def ecu_project(T, W, P, S, a, w, d, r, v, wv, fl, env, out, clipped):
    """Every corner's wanted force (``out[0]``) and its projection onto the damper's envelope
    ``env`` (rows low, high) [N] (``out[1]``; ``clipped`` where they differ): the ECU's step for a
    damper whose envelope and inverse are its own (the MR models)."""
    nt = T.shape[1]
    kind, p0, s0, ns = T[0], T[1], T[2], T[3]
    for i in range(r.shape[0]):
        fw = corner_force(kind, p0, s0, ns, W, 0, nt, i, P, S, a[i], w[i], d[i], r[i], v[i], wv[i], fl[i])
        f = semi_active_project(fw, r[i], env[0, i], env[1, i])
        out[0, i] = fw
        out[1, i] = f
        clipped[i] = f != fw


_ORDER += ["law_force", "corner_force", "law_forces", "semi_active_project", "memoryless_command", "ecu_forces",
           "ecu_project"]
#: the functions called from Python (the others are inlined where they are called)
_ENTRY = {"law_forces", "ecu_forces", "ecu_project", "law_force"}


def jit_all() -> SimpleNamespace:
    """The compiled functions of this module (numba; the plain ones without it), made once.

    Each module-level function is replaced by its compiled form, callees first, so the compiled
    callers (the dispatch, the evaluators, :func:`truckride.control.compiled._ecu_kernel`) call
    compiled code; the laws and the ECU helpers are inlined into their callers, the dispatch
    :func:`law_force` and the three evaluators called from Python (:func:`law_forces`,
    :func:`ecu_forces`, :func:`ecu_project`) are compiled functions of their own. Returns them by name (``law_force``, ``corner_force``, ``law_forces``,
    ``memoryless_command``, ``ecu_forces`` and each law's function).
    """
    if not _JIT:
        try:
            from numba import njit
        except ImportError:  # pragma: no cover - numba is a dependency
            njit = None
        g = globals()
        for name in _ORDER:
            if name in _ENTRY or njit is None:
                g[name] = jitted(g[name])
            else:  # inlined into their compiled callers (numba IR): no call per corner and term
                g[name] = njit(cache=True, nogil=True, inline="always")(g[name])
        _JIT.append(SimpleNamespace(**{name: g[name] for name in _ORDER}))
    return _JIT[0]


# ---------------------------------------------------------------- the law classes' common part
@dataclass
class LawPack:
    """A law's terms as flat arrays (what :func:`law_forces` and the packed ECU read).

    Attributes
    ----------
    T : ndarray of int64, shape (4, nt)
        Per term: kind, offset of its row in :attr:`P`, offset of its state in :attr:`S`, state
        entries per corner.
    W : ndarray, shape (nt,)
        Term weights.
    P : ndarray
        Parameter rows, one after another.
    S : ndarray
        State: per term, ``n`` corners × its state entries, corner-major (written by the laws).
    n : int
        Corners the state is sized for (``-1`` for a stateless law: any number).
    """

    T: np.ndarray
    W: np.ndarray
    P: np.ndarray
    S: np.ndarray
    n: int


def pack_law(law: KernelLaw, n: int) -> LawPack:
    """The :class:`LawPack` of ``law`` for ``n`` corners, its state from :meth:`KernelLaw._state0`."""
    kinds, p0, s0, ns, ws, rows, states = [], [], [], [], [], [], []
    po = so = 0
    stateful = False
    for wt, term in law._terms():
        k = LAWS[term.kernel]
        row = np.array(term._row(), dtype=float)
        st = np.asarray(term._state0(n), dtype=float)
        m = st.shape[1] if st.ndim == 2 else 0
        stateful = stateful or m > 0
        kinds.append(k.kind)
        p0.append(po)
        s0.append(so)
        ns.append(m)
        ws.append(float(wt))
        rows.append(row)
        states.append(st.ravel())
        po += row.size
        so += st.size
    return LawPack(T=np.array([kinds, p0, s0, ns], dtype=np.int64).reshape(4, len(kinds)), W=np.array(ws),
                   P=np.concatenate(rows), S=np.concatenate(states), n=n if stateful else -1)


class KernelLaw(Controller):
    """A control law whose arithmetic is a registered scalar function (:data:`LAWS`).

    Subclasses set :attr:`kernel` (the registry name) and :meth:`_row` (the parameter row from
    their attributes); stateful ones :meth:`_state0`; composites :meth:`_terms`. :meth:`force`
    evaluates the function on every corner in one compiled loop. The parameter row is formed at
    :meth:`reset` (and at the first :meth:`force` of a stateless law), and again after a public
    attribute is set; the state lives in the pack, created at :meth:`reset`.
    """

    kernel: str = ""
    _pk: LawPack | None = None
    _stale = True
    _composite = False  #: True where :meth:`_terms` names other laws (their rows are checked every call)

    def __setattr__(self, key, value):
        object.__setattr__(self, key, value)
        if key[0] != "_":
            object.__setattr__(self, "_stale", True)

    def _row(self) -> list:  # pragma: no cover - interface
        raise NotImplementedError

    def _state0(self, n: int) -> np.ndarray:
        """Initial state, shape ``(n, state)`` (default: none)."""
        return np.zeros((n, 0))

    def _terms(self) -> list:
        """``[(weight, law), …]``: the terms of a composite; a plain law is its own single term."""
        return [(1.0, self)]

    def reset(self, n, dt):
        self._prepare(n, dt)
        self._pk = pack_law(self, int(n))
        for _, t in self._terms():
            object.__setattr__(t, "_stale", False)

    def _prepare(self, n: int, dt: float) -> None:
        """What a stateful law derives from the control period before its state is packed."""

    def _pack(self, n: int) -> LawPack:
        pk = self._pk
        if pk is None:
            if any(LAWS[t.kernel].state for _, t in self._terms()):
                raise InputError(f"controller {self.name!r} keeps state: reset it before the first force")
            pk = self._pk = pack_law(self, 0)
        elif self._stale or any(t._stale for _, t in self._terms() if t is not self):
            pk.P = np.concatenate([np.array(t._row(), dtype=float) for _, t in self._terms()])
        self._stale = False
        for _, t in self._terms():
            if t is not self:
                object.__setattr__(t, "_stale", False)
        if pk.n >= 0 and n != pk.n:
            raise InputError(f"controller {self.name!r} was reset for {pk.n} corners, got {n}")
        return pk

    def _current(self, n: int) -> LawPack:
        """The pack to evaluate ``n`` corners with (its row refreshed after a parameter change)."""
        pk = self._pk
        if pk is None or self._stale or (pk.n >= 0 and n != pk.n) or self._composite:
            pk = self._pack(n)
        return pk

    def force(self, m: Measured) -> np.ndarray:
        """Wanted tension per corner [N] (the registered function of :attr:`kernel` on each corner)."""
        r = m.v_rel
        n = r.shape[0]
        pk = self._pk
        if pk is None or self._stale or (pk.n >= 0 and n != pk.n) or self._composite:
            pk = self._pack(n)
        out = np.empty(n)
        (_JIT[0] if _JIT else jit_all()).law_forces(pk.T, pk.W, pk.P, pk.S, m.body_acc, m.wheel_acc, m.defl, r,
                                                    m.body_vel, m.wheel_vel, m.f_last, out)
        return out
