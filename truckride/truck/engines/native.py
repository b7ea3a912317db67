"""MuJoCo's C side as the compiled kernels see it, checked once per process before first use.

The compiled engine calls ``mj_step`` straight from ``libmujoco`` inside a numba loop, on the
``mjModel``/``mjData`` of the Python objects, and reads mjData's arrays and warning counters
through their addresses.  Three things it relies on are not public API of the ``mujoco`` package:

* ``MjModel._address`` / ``MjData._address`` — the C struct pointers;
* ``libmujoco.so*`` beside the package, exporting ``mj_step``;
* the warning counters' layout: ``MjData.warning.number`` a strided int32 view of mjData's
  ``mjWarningStat`` array (``lastinfo``, ``number``), one struct per warning kind.

:func:`status` checks all three on a one-body model — the kernel's ``mj_step`` must give the
Python binding's state bit for bit, and a counter written through the binding must be read back
at its address — and gives ``(True, "")`` or ``(False, reason)``.  A ``mujoco`` whose layout
changed then gets a clear message (:func:`require`), and ``engine="auto"`` takes the Python loop,
instead of a crash inside the kernel.  ``mujoco`` is pinned below its next major version in
``pyproject.toml`` for the same reason.
"""

from __future__ import annotations

import functools
import os

import numpy as np

from truckride.errors import InputError

__all__ = ["status", "available", "require", "mj_step", "f64_ptr", "i32_ptr"]

_PROBE = """<mujoco><option timestep="0.002"/><worldbody><body><joint name="z" type="slide" axis="0 0 1"/>
<geom size="0.1" mass="1"/></body></worldbody><actuator><motor joint="z"/></actuator></mujoco>"""


def _library() -> str | None:
    """Path of the ``libmujoco`` shared library the ``mujoco`` package loads, or None."""
    import mujoco

    here = os.path.dirname(mujoco.__file__)
    libs = sorted(f for f in os.listdir(here) if f.startswith("libmujoco.so") or f.startswith("libmujoco.")
                  and f.endswith(".dylib"))
    return os.path.join(here, libs[0]) if libs else None


@functools.cache
def _symbols():
    """(mj_step external function, f64 pointer intrinsic, i32 pointer intrinsic), or a reason (str)."""
    try:
        import llvmlite.binding as llvm
        from numba import types
        from numba.extending import intrinsic
    except ImportError:
        return "numba is not installed (pip install numba)"
    lib = _library()
    if lib is None:
        return "the mujoco package ships no libmujoco shared library"
    llvm.load_library_permanently(lib)
    step = types.ExternalFunction("mj_step", types.void(types.intp, types.intp))

    def pointer(elem, doc):
        def ptr(typingctx, addr):
            ptype = types.CPointer(elem)

            def codegen(context, builder, signature, args):
                return builder.inttoptr(args[0], context.get_value_type(ptype))

            return ptype(types.intp), codegen

        ptr.__doc__ = doc
        return intrinsic(ptr)

    return step, pointer(types.float64, "An address as a ``double*``."), pointer(types.int32, "An address as an ``int*``.")


@functools.cache
def status() -> tuple[bool, str]:
    """``(True, "")`` where the compiled kernels can run on this ``mujoco``, else ``(False, why)``."""
    sym = _symbols()
    if isinstance(sym, str):
        return False, sym
    import mujoco

    why = _check_layout(mujoco)
    return (why is None), (why or "")


def _check_layout(mujoco) -> str | None:
    """None if the private layout holds on a probe model; else what differs (one line).  Checked
    through ``ctypes`` on the library numba links (the same symbol, no compile at start-up)."""
    import ctypes

    version = getattr(mujoco, "__version__", "?")
    m = mujoco.MjModel.from_xml_string(_PROBE)
    d1, d2 = mujoco.MjData(m), mujoco.MjData(m)
    for obj, name in ((m, "MjModel"), (d1, "MjData")):
        if not isinstance(getattr(obj, "_address", None), int):
            return f"mujoco {version}: {name}._address (the C struct pointer) is missing"
    for d in (d1, d2):
        d.qvel[0] = 0.3
        d.ctrl[0] = 2.0
    lib = ctypes.CDLL(_library())
    lib.mj_step.argtypes = [ctypes.c_void_p, ctypes.c_void_p]
    lib.mj_step.restype = None
    for _ in range(2):
        lib.mj_step(m._address, d2._address)
    mujoco.mj_step(m, d1, 2)
    if d2.qpos[0] != d1.qpos[0] or d2.qpos[0] == 0.0:
        return f"mujoco {version}: libmujoco's mj_step on the struct pointers does not step the Python objects"
    wnum = d2.warning.number
    if wnum.dtype != np.int32 or wnum.strides[0] % 4:
        return f"mujoco {version}: MjData.warning.number is not an int32 view of mjWarningStat"
    w = int(mujoco.mjtWarning.mjWARN_BADQACC)
    d2.warning[w].number = 7
    if ctypes.c_int32.from_address(wnum.ctypes.data + w * wnum.strides[0]).value != 7:
        return f"mujoco {version}: the warning counters are not at MjData.warning.number's address"
    return None


def available() -> bool:
    """Whether the compiled kernels can run here (numba, libmujoco's symbols, the layout check)."""
    return status()[0]


def require(what: str = "engine 'compiled'") -> None:
    """Raise InputError with the reason unless :func:`available`."""
    ok, why = status()
    if not ok:
        raise InputError(f"{what} cannot run here: {why}; use engine 'python-loop'")


def mj_step():
    """The ``mj_step(m, d)`` external function for numba kernels (after :func:`available`)."""
    return _symbols()[0]


def f64_ptr():
    """Intrinsic: an address (int) as a ``double*`` (``carray`` then views it)."""
    return _symbols()[1]


def i32_ptr():
    """Intrinsic: an address (int) as an ``int*``."""
    return _symbols()[2]
