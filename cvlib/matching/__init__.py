"""Template matching and interest operators: Ballard & Brown §3.2.1 and §3.7.

The package's modules:

* :mod:`cvlib.matching.correlation` - SSD, correlation and normalised correlation (§3.2.1);
* :mod:`cvlib.matching.interest` - the Moravec interest operator (§3.2.1);
* :mod:`cvlib.matching.pyramid_search` - coarse-to-fine search in resolution pyramids (§3.7, Algorithms 3.6-3.7).

Every public name is importable from ``cvlib.matching`` directly.
"""
from .correlation import (argbest, best_matches, correlate_map, expected_ncc, local_mean_std,
                          ncc_map, ssd_map)
from .interest import (interest_points, moravec)
from .pyramid_search import (binary_search_correlation, edge_operator, hierarchical_edges,
                             match_scores)

__all__ = ['ssd_map', 'correlate_map', 'ncc_map', 'local_mean_std', 'argbest', 'best_matches',
           'expected_ncc', 'moravec', 'interest_points', 'match_scores',
           'binary_search_correlation', 'edge_operator', 'hierarchical_edges']
