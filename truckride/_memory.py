"""The memory a run may plan to allocate, checked before it allocates (one place for every command).

A run's arrays are sized from its inputs (duration × rate × bytes per step); :func:`check_size`
refuses, with one line naming those inputs, a run that would need more than :func:`memory_limit`
— before anything is allocated or written.
"""

from __future__ import annotations

import math
import os

from truckride.errors import InputError

__all__ = ["MAX_BYTES", "memory_limit", "check_size", "format_bytes"]

#: the most memory one command may plan to allocate [bytes] (also at most half the machine's memory)
MAX_BYTES = 16 * 2**30


def memory_limit() -> int:
    """The most memory one command may plan to allocate [bytes]: :data:`MAX_BYTES`, at most half the RAM."""
    try:
        ram = os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES")
    except (ValueError, OSError, AttributeError):
        ram = 2 * MAX_BYTES
    return int(min(MAX_BYTES, ram // 2))


def format_bytes(n: float) -> str:
    """``n`` bytes in kB, MB, GB or TB, three significant digits."""
    for unit, f in (("TB", 1e12), ("GB", 1e9), ("MB", 1e6)):
        if n >= f:
            return f"{n / f:.3g} {unit}"
    return f"{n / 1e3:.3g} kB"


def check_size(what: str, nbytes: float) -> None:
    """Refuse, before allocating, a run whose arrays need more than :func:`memory_limit`.

    ``what`` names the inputs that set the size (``"--duration 1e+09 s at 1 kHz"``).
    """
    lim = memory_limit()
    if not math.isfinite(nbytes) or nbytes > lim:
        need = format_bytes(nbytes) if math.isfinite(nbytes) else "unbounded"
        raise InputError(f"{what} needs about {need} of memory; at most {format_bytes(lim)} is allowed "
                         "(shorten the run or coarsen the sampling)")
