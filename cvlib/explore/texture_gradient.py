"""Explorer for §6.5: the bins and constants of the two-stage Hough for vanishing points."""
from __future__ import annotations

import numpy as np

from . import interact


def vanishing_point_hough(segments, truths=()):
    """Kender's two-stage Hough (Eqs. 6.14-6.19): the number of theta' and r' bins, the
    inversion constant k (as a multiple of the default) and the nearest vanishing point
    sought; the figure shows the accumulator and the error of each recovered point."""
    import ipywidgets as w
    from ..plot.texture_gradient import second_stage
    from ..texture.vanishing import vanishing_points

    from .. import _validate as v
    segments = v.as_float_array(segments, "segments", ndim=2, min_shape=(1, 4))
    rho = float(np.max(np.linalg.norm(segments[:, :2], axis=1)))

    finite = [t for t in truths if t is not None]

    def plot(n_theta, n_r, k_scale, rho_min, refine, fig=None):
        out = vanishing_points(segments, k=k_scale * rho ** 2, n_peaks=max(len(truths), 2),
                               rho_min=rho_min, n_theta=n_theta, n_r=n_r, refine=refine)
        errs = []
        for p, inf in zip(out["points"], out["at_infinity"]):
            if inf:
                errs.append("inf")
                continue
            e = min(np.linalg.norm(p - t) / np.linalg.norm(t) for t in finite) if finite else np.nan
            errs.append(f"{100 * e:.1f}%")
        title = f"recovered: {np.round(out['points'], 1).tolist()}  errors {errs}"
        if fig is None:
            fig = second_stage(out, truths=finite)
            fig.suptitle(title, fontsize=9)
            return fig
        left, right = fig.axes[:2]        # the b points, predicted lines, accumulator, peaks
        b, k = out["b"], out["k"]
        ok = np.all(np.isfinite(b), axis=1)
        left.lines[0].set_data(b[ok, 0], b[ok, 1])
        lim = 2.5 * np.sqrt(k)
        s = np.linspace(-lim, lim, 2)
        for line, xv in zip(left.lines[1:], finite):
            n = np.asarray(xv, float) / np.linalg.norm(xv)
            foot = k / np.linalg.norm(xv) * n
            line.set_data(foot[0] - s * n[1], foot[1] + s * n[0])
        left.set_xlim(-lim, lim)
        left.set_ylim(-lim, lim)
        shown = right.images[0]
        shown.set_data(np.sqrt(out["acc"]))
        shown.set_extent((0, 180, out["rs"][0], out["rs"][-1]))
        shown.autoscale()
        for line in list(right.lines):
            line.remove()
        for (rp, tp), inf in zip(out["peaks"], out["at_infinity"]):
            right.plot(np.degrees(tp), rp, "c+" if not inf else "gx", markersize=14, mew=2)
        right.set_xlim(0, 180)
        right.set_ylim(out["rs"][0], out["rs"][-1])
        fig.suptitle(title, fontsize=9)
        return fig

    return interact(plot, n_theta=w.IntSlider(value=360, min=36, max=720, step=36,
                                              description="θ' bins"),
                    n_r=w.IntSlider(value=401, min=51, max=801, step=50, description="r' bins"),
                    k_scale=w.FloatLogSlider(value=1.0, base=10, min=-1, max=1,
                                             description="k / k0"),
                    rho_min=w.FloatSlider(value=rho / 4, min=10, max=2 * rho,
                                          description="nearest VP"),
                    refine=w.Checkbox(value=True, description="refine"))
