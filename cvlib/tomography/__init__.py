"""Reconstruction from projections (§2.3.3), in three modules:

* :mod:`cvlib.tomography.projection` - the Radon transform and back-projection (summation);
* :mod:`cvlib.tomography.frequency` - the Fourier slice theorem and direct Fourier
  reconstruction;
* :mod:`cvlib.tomography.filtered` - the book's filter, the Ram-Lak and Shepp-Logan kernels
  and filtered back-projection.

Everything public is importable from ``cvlib.tomography`` directly.

Conventions (those of ``skimage.transform.radon``, so results compare directly): a square
image of side N has its centre at pixel (N//2, N//2); image coordinates are x = col - N//2
(right) and y = N//2 - row (up). The projection at angle theta integrates along the direction
(-sin theta, cos theta) and is indexed by s = x cos theta + y sin theta at detector bin
N//2 + s. A sinogram is ``(n_det, n_angles)``, angles in degrees (``theta_deg``).
With ``circle=True`` the image must vanish outside its inscribed circle.

Ballard & Brown §2.3.3, Eqs. (2.47)-(2.55), Figs. 2.28-2.30.
"""
from .filtered import (book_filter, book_filter_kernel, compare, fbp, filter_projections,
                       ramlak_kernel, shepp_logan_kernel)
from .frequency import direct_fourier, fourier_slice
from .projection import backproject, radon

__all__ = ["radon", "backproject", "fourier_slice", "direct_fourier", "book_filter",
           "book_filter_kernel", "ramlak_kernel", "shepp_logan_kernel", "filter_projections",
           "fbp", "compare"]
