"""Digital images: sampling, quantization and pixel grids, Ballard & Brown §2.2.6.

The package's modules:

* :mod:`cvlib.sampling.digital` - sampling, resolution, grey-level quantization and storage;
* :mod:`cvlib.sampling.theorem` - the sampling theorem: spectral replication, reconstruction, aliasing;
* :mod:`cvlib.sampling.grids` - tessellations of the image plane, neighbourhoods, connectivity and distances.

Every public name is importable from ``cvlib.sampling`` directly.
"""
from .digital import (downsample, quantize, quantize_codes, replicate, resample_to, sample,
                      sample2d, storage_bytes)
from .theorem import (alias_frequency, dtft, energy_above, fft_interpolate, ideal_lowpass,
                      reconstructed_spectrum, replicate_spectrum, sinc_interpolate)
from .grids import (axial_to_offset, count_holes, distance, distance_map, euler_number,
                    hex_centers, hex_distance, label, metric_axioms_hold, neighbors,
                    offset_to_axial, paradox_pattern, path_distance_map, tessellation_polygons,
                    tri_neighbors)

__all__ = ['sample', 'sample2d', 'downsample', 'replicate', 'resample_to', 'quantize_codes',
           'quantize', 'storage_bytes', 'replicate_spectrum', 'ideal_lowpass',
           'reconstructed_spectrum', 'dtft', 'sinc_interpolate', 'fft_interpolate',
           'alias_frequency', 'energy_above', 'neighbors', 'tri_neighbors', 'hex_centers',
           'axial_to_offset', 'offset_to_axial', 'hex_distance', 'tessellation_polygons', 'label',
           'paradox_pattern', 'count_holes', 'euler_number', 'distance', 'distance_map',
           'path_distance_map', 'metric_axioms_hold']
