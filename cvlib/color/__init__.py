"""Colour: Ballard & Brown §2.2.5.

The package's modules:

* :mod:`cvlib.color.measurement` - sensor integration, colour-matching functions, chromaticity (Eqs. 2.32-2.33);
* :mod:`cvlib.color.spaces` - IHS, the opponent basis and YIQ (Eqs. 2.34-2.36).

Every public name is importable from ``cvlib.color`` directly.
"""
from .measurement import (chromaticity_diagram, cie1931_cmf, cone_sensitivities, LOCUS_RANGE,
                          metamer, primary_weights, rgb2chromaticity, sensor_response,
                          spectral_locus, WAVELENGTHS, xyz2srgb)
from .spaces import (hue, hue_as_printed, ihs2rgb, opponent2rgb, OPPONENT_MATRICES, rgb2ihs,
                     rgb2opponent, rgb2yiq, saturation, saturation_distance, yiq2rgb, YIQ_MATRICES)

__all__ = ['WAVELENGTHS', 'LOCUS_RANGE', 'cone_sensitivities', 'cie1931_cmf', 'sensor_response',
           'metamer', 'rgb2chromaticity', 'spectral_locus', 'primary_weights', 'xyz2srgb',
           'chromaticity_diagram', 'rgb2ihs', 'ihs2rgb', 'hue', 'hue_as_printed', 'saturation',
           'saturation_distance', 'OPPONENT_MATRICES', 'rgb2opponent', 'opponent2rgb',
           'YIQ_MATRICES', 'rgb2yiq', 'yiq2rgb']
