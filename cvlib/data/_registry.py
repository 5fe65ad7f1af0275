"""The registry of seeded synthetic scenes (see :mod:`cvlib.data`)."""
from __future__ import annotations

import importlib
import pkgutil
from pathlib import Path

_SYNTHETIC: dict = {}
_SCANNED = False


def synthetic(func):
    """Register `func` as a synthetic scene generator, reachable as ``cvlib.data.<name>()``.

    The generator must be deterministic for a given ``seed`` (use ``np.random.default_rng(seed)``)
    and say in its docstring which book figure it stands in for.
    """
    name = func.__name__
    other = _SYNTHETIC.get(name)
    if other is not None and other.__module__ != func.__module__:
        raise ValueError(f"synthetic scene {name!r} is defined twice: in {other.__module__} and "
                         f"in {func.__module__}; rename one")
    _SYNTHETIC[name] = func
    return func


def generators() -> dict:
    """All registered generators, importing every public module of ``cvlib.data`` once."""
    global _SCANNED
    if not _SCANNED:
        for mod in pkgutil.iter_modules([str(Path(__file__).parent)]):
            if not mod.name.startswith("_"):
                importlib.import_module(f"cvlib.data.{mod.name}")
        _SCANNED = True
    return _SYNTHETIC
