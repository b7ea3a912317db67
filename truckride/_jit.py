"""One numba-compiled form of a plain-loop function, made on first use.

The physics kernels that run outside the compiled engines (the tandem cam's dilation, the Fancher
law over a long history) are written as plain loops on arrays; :func:`jitted` compiles them with
numba (cached on disk, GIL released) and falls back to the plain function where numba is missing.

Numba's on-disk cache of a function is keyed by its own source file only: a cached kernel that
calls or inlines functions of other modules keeps its old machine code when only those modules
change.  :func:`refresh_cache` drops such a module's cache when a module it depends on changed.
"""

from __future__ import annotations

import functools
import glob
import hashlib
import os

__all__ = ["jitted", "refresh_cache"]


def refresh_cache(module_file: str, depends_on) -> bool:
    """Drop numba's cache of ``module_file``'s functions (``__pycache__/<module>.*.nbi|nbc``) when the
    source of a module in ``depends_on`` (files) differs from the one they were cached with.

    Call it at the top of a module whose ``cache=True`` kernels call or inline functions defined in
    ``depends_on``, before the kernels are compiled or loaded.  The sources' fingerprint is kept in
    ``__pycache__/<module>.deps``.  Returns whether the cache was dropped.  With ``NUMBA_CACHE_DIR``
    set, numba's cache is elsewhere and is left alone (clear it after editing a kernel).
    """
    here = os.path.join(os.path.dirname(os.path.abspath(module_file)), "__pycache__")
    stem = os.path.splitext(os.path.basename(module_file))[0]
    h = hashlib.sha256()
    for f in depends_on:
        with open(f, "rb") as fh:
            h.update(fh.read())
    now = h.hexdigest()
    stamp = os.path.join(here, f"{stem}.deps")
    try:
        with open(stamp, encoding="ascii") as fh:
            if fh.read() == now:
                return False
    except OSError:
        pass
    for f in glob.glob(os.path.join(here, f"{stem}.*.nb[ic]")):
        try:
            os.remove(f)
        except OSError:  # another process removed it first
            pass
    try:
        os.makedirs(here, exist_ok=True)
        tmp = f"{stamp}.{os.getpid()}"
        with open(tmp, "w", encoding="ascii") as fh:
            fh.write(now)
        os.replace(tmp, stamp)
    except OSError:  # a read-only install: numba then cannot cache there either
        pass
    return True


@functools.cache
def jitted(fn):
    """``fn`` numba-compiled (``cache=True, nogil=True``), once per function; ``fn`` itself without numba."""
    try:
        from numba import njit
    except ImportError:  # pragma: no cover - numba is a dependency
        return fn
    return njit(cache=True, nogil=True)(fn)
