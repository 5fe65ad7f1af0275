"""Edge following as graph searching (§4.4): the gradient graph, the A algorithm, alternatives.

* :mod:`cvlib.graph_search.graph` - the gradient image as a graph (Fig. 4.10), arc costs and
  heuristics (§4.4.1);
* :mod:`cvlib.graph_search.search` - the A algorithm (Algorithm 4.4);
* :mod:`cvlib.graph_search.alternatives` - the alternatives of §4.4.3: pruning, modified
  depth-first, branch and bound, negative costs, least maximum cost;
* :mod:`cvlib.graph_search.polar` - closed boundaries across a polar unwrap (Fig. 4.14);
* :mod:`cvlib.graph_search.streaks` - Ramer's streaks and prime streaks (§4.4.2).

Everything public is importable from ``cvlib.graph_search`` directly.
"""
from .graph import (arc_allowed, front_neighbors, gradient_graph, make_cost, make_heuristic,
                    pixel_successors)

__all__ = ["arc_allowed", "front_neighbors", "gradient_graph", "make_cost", "make_heuristic",
           "pixel_successors"]
from .search import astar, edge_path, search_frontier
from .alternatives import (beam_search, branch_and_bound, depth_first, least_max_cost_path,
                           negative_cost_search)
from .polar import polar_boundary

__all__ += ["astar", "edge_path", "beam_search", "branch_and_bound", "depth_first", "least_max_cost_path",
            "negative_cost_search", "polar_boundary", "search_frontier"]
from .streaks import (delete_short, fit_segments, join_collinear, prime_streaks, ramer_streaks,
                      split_at_corners, streak_direction, stroke_mask, suppress_parallel)

__all__ += ["delete_short", "fit_segments", "join_collinear", "prime_streaks", "ramer_streaks",
            "split_at_corners", "streak_direction", "stroke_mask", "suppress_parallel"]
