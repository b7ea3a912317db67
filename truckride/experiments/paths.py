"""Dotted parameter paths of campaign factors: re-exported from :mod:`truckride.params.paths`, where
they live (the CLI's ``--set`` and the campaigns share them)."""

from truckride.params.paths import MOVED_PREFIXES, ParamSpace, coerce, field_type, nearest

__all__ = ["ParamSpace", "nearest", "field_type", "coerce", "MOVED_PREFIXES"]
