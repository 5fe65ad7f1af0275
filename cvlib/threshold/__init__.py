"""Region growing by thresholding: histogram valleys, two-Gaussian fits, Chow-Kaneko (§5.3).

The simplest global region grower splits object from background with one threshold:
x is object iff f(x) > T (§5.3). T is taken at the valley between the two peaks of the grey-level
histogram (:func:`valley`), or where two fitted normal densities cross (:func:`fit_two_gaussians`,
:func:`gaussian_mixture_threshold`, after Chow and Kaneko 1972). A background that varies across
the image defeats any single T; the two remedies of §5.3 are a high-pass filter before
thresholding (:func:`highpass_threshold`) and a threshold that varies over the image, computed
per subimage and interpolated (:func:`chow_kaneko`). :func:`histogram_modes` finds the peaks and
valleys of a histogram (Exercise 5.3). Thresholding in a space of several colour features,
recursively (Algorithm 5.2, :func:`ohlander`) or with a 3-D histogram (:func:`histogram3d_segment`),
is §5.3.1; hierarchical refinement on a pyramid (:func:`hierarchical_refine`) is §5.3.2.

The package's modules: ``valleys`` (histograms, peaks, valley and Otsu thresholds), ``mixture``
(two-normal fits), ``varying`` (Chow-Kaneko, high-pass), ``recursive`` (Algorithm 5.2 and the 3-D
RGB histogram), ``pyramid`` (hierarchical refinement).

Histograms: integer images get one bin per integer value (as in ``skimage.exposure.histogram``);
float images get `nbins` bins over their value range. Thresholds are bin *centres*, in grey
levels, never bin indices.
"""
from .mixture import fit_two_gaussians, gaussian_mixture_threshold
from .pyramid import hierarchical_refine
from .recursive import FEATURES, colour_features, histogram3d_segment, ohlander
from .valleys import apply, histogram, histogram_modes, otsu, valley
from .varying import chow_kaneko, highpass_threshold

__all__ = ["histogram", "histogram_modes", "valley", "otsu", "apply", "fit_two_gaussians",
           "gaussian_mixture_threshold", "chow_kaneko", "highpass_threshold", "FEATURES",
           "colour_features", "ohlander", "histogram3d_segment", "hierarchical_refine"]
