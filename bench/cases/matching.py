"""Template matching and interest points (Ballard & Brown §3.2.1): correlation, normalised
correlation (Eqs. 3.3-3.6) against scipy.signal and skimage.feature.match_template; the Moravec
operator (Eqs. 3.9-3.12) against skimage.feature.corner_moravec (a different variant)."""
import numpy as np

from bench.cases._images import gray
from bench.harness import Case, max_abs

T = 32  # template side


def _image_and_template(n):
    f = gray("camera", n)
    r, c = int(0.35 * n), int(0.45 * n)      # the cameraman's head
    return f, f[r:r + T, c:c + T].copy()


def _ncc(method):
    def run(inputs):
        from cvlib.matching import ncc_map
        return ncc_map(*inputs, method=method)
    return run


def _match_template(inputs):
    from skimage.feature import match_template
    return match_template(*inputs)


def _correlate_fft(inputs):
    from cvlib.matching import correlate_map
    return correlate_map(*inputs, method="fft")


def _fftconvolve(inputs):
    from scipy.signal import fftconvolve
    f, t = inputs
    return fftconvolve(f, t[::-1, ::-1], mode="valid")


def _moravec(f):
    from cvlib.matching import moravec
    return moravec(f, suppress=False)


def _corner_moravec(f):
    from skimage.feature import corner_moravec
    return corner_moravec(f, window_size=1)


def _pearson(a, b):
    return float(np.corrcoef(np.ravel(a), np.ravel(b))[0, 1])


CASES = [
    Case("matching.ncc_map (direct)", "skimage.feature.match_template", _image_and_template,
         _ncc("direct"), _match_template, max_abs, "max abs diff", tolerance=1e-6, chapter="3",
         smoke_size=64, note="32 x 32 template; direct = shift-multiply-add over the template",
         plan="The direct route makes one pass over the image per template pixel (1024 for 32 x "
              "32), the book's O(n² m²); match_template uses the FFT. Use method='fft' for "
              "templates larger than about 8 x 8 (it is a parameter, and the notebook shows "
              "both)."),
    Case("matching.ncc_map (fft)", "skimage.feature.match_template", _image_and_template,
         _ncc("fft"), _match_template, max_abs, "max abs diff", tolerance=1e-6, chapter="3",
         smoke_size=64, plan="The FFT route of correlate_map (see below) dominated: 2.8x "
         "before, 0.9x with real FFTs at fast sizes."),
    Case("matching.correlate_map (fft)", "scipy.signal.fftconvolve (flipped template)",
         _image_and_template, _correlate_fft, _fftconvolve, max_abs, "max abs diff",
         tolerance=1e-6, chapter="3", smoke_size=64,
         plan="cvlib transformed the zero-padded (H + h - 1, W + w - 1) arrays with complex "
              "np.fft.fft2 at whatever size that is (0.042 s, 5.6x). correlation._periodic_fft "
              "now uses real transforms (rfft2, half the work) at scipy.fft.next_fast_len "
              "sizes, as fftconvolve: 0.006 s, 1.0x, F conj(T) still in plain view."),
    Case("matching.moravec (classic)", "skimage.feature.corner_moravec", lambda n: gray("camera", n),
         _moravec, _corner_moravec, _pearson, "correlation of the response maps",
         chapter="3", note="different variants: Moravec's four directions against skimage's "
                           "eight neighbour shifts; timing only"),
]
