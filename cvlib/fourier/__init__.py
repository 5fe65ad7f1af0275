"""Fourier transforms and filtering: Ballard & Brown §2.2.4, Appendix 1 and §3.2.

The package's modules:

* :mod:`cvlib.fourier.transform` - the discrete transform, convolution and correlation by FFT;
* :mod:`cvlib.fourier.filters` - frequency-domain filters (low, high, band pass; homomorphic);
* :mod:`cvlib.fourier.tables` - Tables 2.1 and 2.2: transform pairs and theorems, checked numerically.

Every public name is importable from ``cvlib.fourier`` directly.
"""
from .transform import (cft, cft2, convolve, correlate, grid, icft, shift)
from .filters import (airy_psf, blur, gaussian_psf, high_emphasis, highpass, lowpass,
                      orientation_energy, power_spectrum, radial_frequency, transfer_function)
from .tables import (Pair, pair_error, PAIRS, printed_errors, property_errors, symmetry_label,
                     SYMMETRY_ROWS, transform_symmetry)

__all__ = ['grid', 'cft', 'icft', 'cft2', 'shift', 'convolve', 'correlate', 'radial_frequency',
           'power_spectrum', 'transfer_function', 'lowpass', 'highpass', 'high_emphasis',
           'gaussian_psf', 'airy_psf', 'blur', 'orientation_energy', 'Pair', 'PAIRS',
           'pair_error', 'SYMMETRY_ROWS', 'symmetry_label', 'transform_symmetry',
           'property_errors', 'printed_errors']
