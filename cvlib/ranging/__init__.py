"""Range sensing: Ballard & Brown §2.3.2.

The package's modules:

* :mod:`cvlib.ranging.stripes` - light striping: triangulation, stripe segmentation, surfaces;
* :mod:`cvlib.ranging.spot` - spot ranging by time of flight or phase;
* :mod:`cvlib.ranging.ultrasound` - ultrasonic pulse-echo ranging;
* :mod:`cvlib.ranging.raycast` - ray casting of polygonal scenes for the range sensors.

Every public name is importable from ``cvlib.ranging`` directly.
"""
from .stripes import (fit_plane, group_surfaces, render_stripes, segment_stripes, stripe_centres,
                      stripe_points, stripe_triangulate)
from .spot import (ambiguity_interval, C_LIGHT, phase_of_range, phase_range, range_image,
                   round_trip_time, tof_range)
from .ultrasound import (bmode, echo_amplitudes, pulse_echo, reflection_coefficients,
                         SPEED_OF_SOUND)
from .raycast import (box, camera_rays, cast, pixel_to_image, polygon_planes, quad)

__all__ = ['stripe_triangulate', 'render_stripes', 'stripe_centres', 'stripe_points',
           'segment_stripes', 'fit_plane', 'group_surfaces', 'C_LIGHT', 'tof_range',
           'round_trip_time', 'phase_range', 'phase_of_range', 'ambiguity_interval',
           'range_image', 'SPEED_OF_SOUND', 'reflection_coefficients', 'echo_amplitudes',
           'pulse_echo', 'bmode', 'polygon_planes', 'cast', 'camera_rays', 'pixel_to_image',
           'box', 'quad']
