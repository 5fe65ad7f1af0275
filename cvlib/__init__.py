"""cvlib: the library behind the executable edition of Ballard & Brown, *Computer Vision* (1982).

The algorithms of chapters 1-6, in readable numpy/scipy, packaged by topic (``cvlib.edges``,
``cvlib.hough``, ``cvlib.regions`` ...) and indexed by chapter in :mod:`cvlib.book`.
Submodules are imported on first use, so ``import cvlib`` is fast::

    >>> import cvlib
    >>> cvlib.data.camera().shape
    (512, 512)

Images are indexed ``f[row, col]``; the book's x is the column and its y the row.
"""
from __future__ import annotations

import importlib
import pkgutil

__version__ = "0.1.0"


def _submodules() -> list[str]:
    return sorted(m.name for m in pkgutil.iter_modules(__path__) if not m.name.startswith("_"))


def __getattr__(name: str):
    # Lazy import of topic modules: cvlib.edges, cvlib.data, cvlib.plot ...
    if name == "check":
        from .checks import check
        return check
    if name in ("submit", "feedback"):  # hand-ins on the course hub (cvlib.classroom)
        from . import classroom
        return getattr(classroom, name)
    if name in _submodules():
        module = importlib.import_module(f".{name}", __name__)
        globals()[name] = module
        return module
    raise AttributeError(f"module 'cvlib' has no attribute {name!r}")


def __dir__():
    return sorted(set(globals()) | set(_submodules()) | {"check", "submit", "feedback"})
