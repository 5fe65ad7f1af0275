"""Searching for a boundary near where it is expected (§4.2).

Three methods that use a prior: refine an approximate boundary by searching along its normals
(§4.2.1, Bolles; :mod:`cvlib.boundary_search.prior`), slide a rigid template of edge tests over
the image (§4.2.2; :mod:`cvlib.boundary_search.templates`), and split a chord between two known
boundary points recursively (§4.2.3; :mod:`cvlib.boundary_search.chords`). Points are
(row, col); gradient angles phi follow ``cvlib.edges`` (``arctan2(gy, gx)``, toward increasing
brightness). Everything public is importable from ``cvlib.boundary_search`` directly.

Ballard & Brown §4.2, Figs. 4.1-4.4.
"""
from .chords import divide_and_conquer
from .prior import adjust_prior, curve_support, fit_circle, resample_curve, sample_gradient
from .templates import edge_template_counts, edge_template_from_mask, edge_template_search

__all__ = ["adjust_prior", "curve_support", "divide_and_conquer", "edge_template_counts",
           "edge_template_from_mask", "edge_template_search", "fit_circle", "resample_curve",
           "sample_gradient"]
