"""Filtering the image: Ballard & Brown §3.2 (grey-level operations that keep the image format).

The package's modules:

* :mod:`cvlib.filtering.histograms` - grey-level histograms and equalisation (§3.2.2);
* :mod:`cvlib.filtering.background` - background subtraction (§3.2.3);
* :mod:`cvlib.filtering.enhance` - edge emphasis, homomorphic filtering, lightness (§3.2.4).

Every public name is importable from ``cvlib.filtering`` directly.
"""
from .histograms import (cumulative_histogram, equalize, equalize_map, histogram, histogram_modes,
                         quantize)
from .background import (fit_constant, fit_lowpass, fit_plane, fit_spline, subtract_background)
from .enhance import (density, emphasis_response, frequency_filter, high_emphasis, homomorphic,
                      lightness_1d, lightness_2d, radial_frequency)

__all__ = ['quantize', 'histogram', 'cumulative_histogram', 'equalize_map', 'equalize',
           'histogram_modes', 'fit_constant', 'fit_plane', 'fit_lowpass', 'fit_spline',
           'subtract_background', 'radial_frequency', 'frequency_filter', 'emphasis_response',
           'high_emphasis', 'density', 'homomorphic', 'lightness_1d', 'lightness_2d']
