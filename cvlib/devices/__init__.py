"""Imaging devices (§2.3.1), simulated: film, scanners, satellite scanners, television tubes,
solid-state sensors and analog-to-digital conversion.

The book describes devices in words; here each gets a small computable model (labelled as a
teaching model where the numbers are ours, not the book's), so a notebook can expose film,
scan a negative, interlace a TV frame or clock charge out of a CCD and look at the result.

Submodules: :mod:`~cvlib.devices.film`, :mod:`~cvlib.devices.scanners`,
:mod:`~cvlib.devices.television`, :mod:`~cvlib.devices.solid_state`, :mod:`~cvlib.devices.analog_digital`;
their public functions are also available here (``cvlib.devices.hd_curve``).

Ballard & Brown §2.3, §2.3.1.
"""
from __future__ import annotations

from .analog_digital import *  # noqa: F401,F403
from .film import *         # noqa: F401,F403
from .scanners import *     # noqa: F401,F403
from .solid_state import *  # noqa: F401,F403
from .television import *   # noqa: F401,F403
from . import analog_digital, film, scanners, solid_state, television

__all__ = [*film.__all__, *scanners.__all__, *television.__all__, *solid_state.__all__,
           *analog_digital.__all__]
