"""The docstring examples of the experiments package run and give what they print."""

import doctest
import importlib

import pytest


@pytest.mark.parametrize("module", ["truckride.experiments", "truckride.params.paths"])
def test_docstring_examples(module):
    result = doctest.testmod(importlib.import_module(module), optionflags=doctest.ELLIPSIS)
    assert result.attempted > 0 and result.failed == 0
