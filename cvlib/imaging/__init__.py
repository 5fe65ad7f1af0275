"""Image formation: Ballard & Brown §2.2.1-§2.2.3.

The package's modules:

* :mod:`cvlib.imaging.projection` - perspective projection, parallel and convergent stereo (§2.2.2);
* :mod:`cvlib.imaging.radiometry` - photometry and radiometry (§2.2.3);
* :mod:`cvlib.imaging.reflectance` - reflectance functions and maps (§2.2.3, §3.5);
* :mod:`cvlib.imaging.signals` - image functions and elementary signals (§2.2.1).

Every public name is importable from ``cvlib.imaging`` directly.
"""
from .projection import (depth_from_disparity, depth_sensitivity, disparity, fixation_depth,
                         perspective, perspective_matrix, project, stereo_project,
                         stereo_project_converged, to_camera_depth, triangulate_converged,
                         triangulate_parallel, vanishing_point)
from .radiometry import (brdf, cos4_falloff, cosine_emitter, flatfield_correct,
                         hemisphere_integral,
                         image_irradiance, irradiance, lambertian_brdf, lens_irradiance,
                         off_axis_angle, radiance, radiant_intensity, render_through_lens,
                         solid_angle)
from .reflectance import (angles, angles_from_pq, gradient_grid, lambert, lommel_seeliger,
                          matte_specular, normal_from_pq, plane_gradient, pq_from_normal,
                          reflectance_map, render, source_direction, specular_cosine,
                          specular_peak)
from .signals import (as_float, as_ubyte, cosines, delta_n, image_axes, IMAGE_KINDS,
                      plane_wave, rect, sift, sift_error_bound, step, tri, tri_of_width)

__all__ = ['perspective', 'project', 'perspective_matrix', 'vanishing_point', 'to_camera_depth',
           'stereo_project', 'disparity', 'depth_from_disparity', 'triangulate_parallel',
           'depth_sensitivity', 'stereo_project_converged', 'triangulate_converged',
           'fixation_depth', 'solid_angle', 'radiant_intensity', 'irradiance', 'radiance', 'brdf',
           'lambertian_brdf', 'cosine_emitter', 'hemisphere_integral', 'image_irradiance',
           'lens_irradiance',
           'off_axis_angle', 'cos4_falloff', 'render_through_lens', 'flatfield_correct',
           'lambert', 'specular_cosine', 'matte_specular', 'lommel_seeliger', 'angles',
           'angles_from_pq', 'plane_gradient', 'normal_from_pq', 'pq_from_normal',
           'source_direction', 'gradient_grid', 'reflectance_map', 'specular_peak', 'render',
           'IMAGE_KINDS', 'image_axes', 'as_float', 'as_ubyte', 'rect', 'tri', 'tri_of_width',
           'cosines', 'plane_wave', 'step', 'delta_n', 'sift', 'sift_error_bound']
