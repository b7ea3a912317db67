"""Lazy package namespaces (PEP 562): a public name is imported from its submodule on first use.

A package ``__init__`` lists which submodule defines each public name and hands the table to
:func:`lazy_exports`; ``from truckride.terrain import classify`` then imports
``truckride.terrain.analysis`` (and SciPy's signal package under it) only at that moment, so a
command pays only for what it uses.  ``__all__`` stays the list of public names and ``dir()``
(hence :func:`help`) lists them before any is loaded.

    from truckride._lazy import lazy_exports

    _EXPORTS = {"analysis": ("classify", "fit_psd"), "profile": ("RoadProfile",)}
    __all__ = [...]
    __getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)

A public name that is also a submodule's name (``truckride.experiments.optimise``) cannot be
lazy: importing the submodule binds the package attribute to the module.  Such names are
imported eagerly by their package, and :func:`lazy_exports` refuses them in the table.
"""

from __future__ import annotations

import importlib
import sys
from collections.abc import Iterable, Mapping

__all__ = ["lazy_exports"]


def lazy_exports(package: str, exports: Mapping[str, Iterable[str]]):
    """``(__getattr__, __dir__)`` for the package ``package`` (its ``__name__``).

    Parameters
    ----------
    package : str
        The package's ``__name__``.
    exports : mapping
        Submodule name (relative, e.g. ``"analysis"``) -> the public names it defines.

    Returns
    -------
    tuple of two functions
        The module-level ``__getattr__`` (imports the submodule, binds the name in the package
        so the next access is a plain lookup; a submodule's own name imports that submodule) and
        ``__dir__`` (the package's names plus the
        lazy ones).
    """
    where: dict[str, str] = {}
    for sub, names in exports.items():
        for name in names:
            if name == sub:
                raise ValueError(f"{package}.{name}: a public name equal to its submodule's name cannot be lazy")
            if name in where:
                raise ValueError(f"{package}.{name} listed twice ({where[name]}, {sub})")
            where[name] = sub

    def __getattr__(name: str):
        sub = where.get(name)
        if sub is None:  # a submodule not imported yet reads as an attribute, as with an eager package
            if not name.startswith("__"):
                try:
                    return importlib.import_module(f"{package}.{name}")
                except ModuleNotFoundError as exc:
                    if exc.name != f"{package}.{name}":
                        raise
            raise AttributeError(f"module {package!r} has no attribute {name!r}")
        value = getattr(importlib.import_module(f"{package}.{sub}"), name)
        setattr(sys.modules[package], name, value)
        return value

    def __dir__() -> list[str]:
        return sorted(set(vars(sys.modules[package])) | set(where))

    return __getattr__, __dir__
