"""Texture: Ballard & Brown Chapter 6.

The package's modules:

* :mod:`cvlib.texture.resolution` - texture resolution from repeating peaks (§6.2);
* :mod:`cvlib.texture.spectral` - power spectrum, ring and sector features (§6.4.1);
* :mod:`cvlib.texture.laws` - Laws' masks, texture energy, per-pixel classification (§6.4.1);
* :mod:`cvlib.texture.cooccurrence` - SGLD (co-occurrence) matrices and their features (§6.4.2);
* :mod:`cvlib.texture.segmentation` - region growing on texture features (§6.4, Exercise 6.8);
* :mod:`cvlib.texture.gradient` - texels, texture gradients and surface orientation (§6.5);
* :mod:`cvlib.texture.vanishing` - vanishing points from texel alignments (§6.5);
* :mod:`cvlib.texture.plane` - projecting and rectifying a textured plane (§6.5);
* :mod:`cvlib.texture.tessellations` - regular and semiregular tessellations and their duals (§6.3);
* :mod:`cvlib.texture.patrec` - the statistical pattern-recognition paradigm (§6.4).

Every public name is importable from ``cvlib.texture`` directly.
"""
from .resolution import (correlation_length, displacement_dissimilarity, reduce_lattice,
                         resolution_lattice)
from .spectral import (default_radii, default_sectors, fourier_bin_masks, fourier_ring_features,
                       fourier_sector_features, frequency_grid, power_spectrum)
from .laws import (classify_pixels, equalize, interior_mask, laws_bank, laws_energy,
                   LAWS_FIG_6_19, laws_mask, laws_training_samples, LAWS_VECTORS, LAWS_ZERO_SUM)
from .cooccurrence import (quantize, sgld, sgld_correlation, sgld_energy, sgld_entropy,
                           sgld_features, SGLD_FEATURES, sgld_homogeneity, sgld_inertia,
                           sgld_offset, sgld_stack)
from .segmentation import (block_features, grow_regions, texture_region_grow)
from .gradient import (fit_ellipse_moments, orientation_from_ellipse, orientation_from_ellipses,
                       region_texels, texel_feature_summary, texel_regions,
                       texture_gradient_from_texels)
from .vanishing import (hough_points, invert_rtheta, line_through, segment_endpoints,
                        segments_from_edges, segments_to_rtheta, vanishing_points)
from .plane import (focal_from_orthogonal_vps, normal_from_slant_tilt, plane_basis,
                    plane_from_vanishing_points, plane_homography, rectify_plane, slant_tilt,
                    warp_to_plane)
from .tessellations import (angle_sum, ARCHIMEDEAN, archimedean, canonical_configuration, dual,
                            REGULAR, SEMIREGULAR, vertex_configurations)
from .patrec import (confusion_matrix, fisher_ratio, GaussianBayes, kmeans, NearestPrototype)

__all__ = ['displacement_dissimilarity', 'correlation_length', 'resolution_lattice',
           'reduce_lattice', 'power_spectrum', 'frequency_grid', 'default_radii',
           'default_sectors', 'fourier_bin_masks', 'fourier_ring_features',
           'fourier_sector_features', 'LAWS_VECTORS', 'LAWS_FIG_6_19', 'LAWS_ZERO_SUM',
           'laws_mask', 'laws_bank', 'equalize', 'laws_energy', 'laws_training_samples',
           'classify_pixels', 'interior_mask', 'quantize', 'sgld_offset', 'sgld', 'sgld_stack',
           'sgld_energy', 'sgld_entropy', 'sgld_correlation', 'sgld_inertia', 'sgld_homogeneity',
           'sgld_features', 'SGLD_FEATURES', 'grow_regions', 'block_features',
           'texture_region_grow', 'fit_ellipse_moments', 'region_texels', 'texel_regions',
           'texel_feature_summary', 'texture_gradient_from_texels', 'orientation_from_ellipse',
           'orientation_from_ellipses', 'segments_to_rtheta', 'segment_endpoints', 'line_through',
           'invert_rtheta', 'hough_points', 'vanishing_points', 'segments_from_edges',
           'normal_from_slant_tilt', 'slant_tilt', 'plane_basis', 'plane_homography',
           'warp_to_plane', 'rectify_plane', 'plane_from_vanishing_points',
           'focal_from_orthogonal_vps', 'REGULAR', 'SEMIREGULAR', 'ARCHIMEDEAN',
           'canonical_configuration', 'angle_sum', 'archimedean', 'vertex_configurations', 'dual',
           'NearestPrototype', 'GaussianBayes', 'kmeans', 'fisher_ratio', 'confusion_matrix']
