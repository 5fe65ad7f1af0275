"""Edges: the local edge operators and boundary detection of Ballard & Brown §3.3.

The package's modules:

* :mod:`cvlib.edges.operators` - Sobel, Prewitt, Roberts, magnitude and direction, difference gradients, the Laplacian, thresholds, non-maximum suppression (§3.3.1);
* :mod:`cvlib.edges.templates` - compass masks, Kirsch and Frei-Chen (§3.3.1);
* :mod:`cvlib.edges.models` - edge models: the step and its fitted parameters (§3.3.2);
* :mod:`cvlib.edges.evaluation` - Pratt's figure of merit and edge-detector evaluation (§3.3.4);
* :mod:`cvlib.edges.relaxation` - edge relaxation on crack edges (§3.3.5, Algorithm 3.1);
* :mod:`cvlib.edges.volume` - the Zucker-Hummel three-dimensional surface operator (§3.3.3);
* :mod:`cvlib.edges.cracks` - crack edges between 4-adjacent pixels (§3.3.1, Fig. 3.12).

Every public name is importable from ``cvlib.edges`` directly.
"""
from .operators import (difference_gradient, gradient, gradient_laplacian_edges, laplacian_bb,
                        magnitude_direction, MASKS, nonmax_suppression, prewitt, roberts, sobel,
                        threshold)
from .templates import (compass_templates, frei_chen, frei_chen_basis, frei_chen_edges, kirsch,
                        kirsch_masks, KIRSCH_RING, template_edges)
from .models import (line_band, model_directed, sobel_orientation_abdou)
from .evaluation import (best_threshold_fom, crack_precision_recall, edge_magnitude, fom_vs_snr,
                         ideal_step_map, OPERATORS, pratt_fom)
from .relaxation import (edge_types, relax, relax_step, TABLE_3_1, thin_cracks, UPDATE,
                         vertex_confidences, vertex_neighbours, vertex_type)
from .volume import (surface_elements, surface_normals, zucker_hummel_kernels)
from .cracks import (crack_edges, render_cracks)

__all__ = ['MASKS', 'sobel', 'prewitt', 'roberts', 'magnitude_direction', 'gradient',
           'difference_gradient', 'laplacian_bb', 'gradient_laplacian_edges', 'threshold',
           'nonmax_suppression', 'KIRSCH_RING', 'kirsch_masks', 'kirsch', 'compass_templates',
           'template_edges', 'frei_chen_basis', 'frei_chen', 'frei_chen_edges',
           'sobel_orientation_abdou', 'model_directed', 'line_band', 'pratt_fom',
           'best_threshold_fom', 'OPERATORS', 'edge_magnitude', 'ideal_step_map', 'fom_vs_snr',
           'crack_precision_recall', 'TABLE_3_1', 'UPDATE', 'vertex_confidences', 'vertex_type',
           'vertex_neighbours', 'edge_types', 'relax_step', 'relax', 'thin_cracks',
           'zucker_hummel_kernels', 'surface_normals', 'surface_elements', 'crack_edges',
           'render_cracks']
