"""The Hough family of Chapter 4: lines, circles, ellipses and the generalised transform.

Each edge point votes for every parameter vector consistent with it; peaks of the accumulator
are the curves (Ballard & Brown §4.3). The package is split by shape:

* :mod:`cvlib.hough.lines` - lines in normal form, their peaks and segments;
* :mod:`cvlib.hough.slope_intercept` - lines in slope-intercept form (Algorithm 4.1);
* :mod:`cvlib.hough.circles` - circles with and without the gradient, multi-radius detection;
* :mod:`cvlib.hough.ellipses` - axis-aligned ellipses (Algorithm 4.2) and the two-point method;
* :mod:`cvlib.hough.general` - the generalised Hough transform with an R-table (Algorithm 4.3);
* :mod:`cvlib.hough.peaks` - the one peak finder they share.

Everything public is importable from ``cvlib.hough`` directly.

Accumulator axis orders: ``hough_line_mc`` -> ``A[c, m]``; ``hough_lines`` -> ``H[rho, theta]``;
``hough_circle`` -> ``A[k_radius, row, col]``; ``hough_ellipse_aligned`` ->
``A[a, b, row, col]``; ``generalized_hough`` -> ``A[scale, rotation, row, col]``.
Votes that land outside the accumulator are dropped.
"""
from .circles import (bresenham_circle, circle_template, detect_circles, hough_circle,
                      hough_circle_by_convolution, hough_circle_gradient, ring_size)
from .ellipses import (ellipse_center_book_form, ellipse_center_from_gradient,
                       ellipse_from_two_points, ellipse_from_two_points_lsq, ellipses_from_pairs,
                       hough_ellipse_aligned, hough_ellipse_pairs)
from .general import RTable, build_rtable, generalized_hough, orientation_bin, place_model
from .lines import (clip_line, edge_points, hough_lines, line_peaks, line_segments,
                    theta_book_to_std)
from .peaks import accumulator_peaks
from .slope_intercept import hough_line_mc, line_mc_peaks

__all__ = [
    # lines
    "edge_points", "hough_lines", "line_peaks", "hough_line_mc", "line_mc_peaks",
    "theta_book_to_std", "clip_line", "line_segments",
    # circles
    "bresenham_circle", "ring_size", "circle_template", "hough_circle",
    "hough_circle_by_convolution", "hough_circle_gradient", "detect_circles",
    # ellipses
    "ellipse_center_from_gradient", "ellipse_center_book_form", "hough_ellipse_aligned",
    "ellipse_from_two_points", "ellipses_from_pairs", "ellipse_from_two_points_lsq",
    "hough_ellipse_pairs",
    # generalised
    "RTable", "orientation_bin", "build_rtable", "generalized_hough", "place_model",
    # peaks
    "accumulator_peaks",
]
