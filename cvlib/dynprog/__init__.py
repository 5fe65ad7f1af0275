"""Edge following as dynamic programming (§4.5).

* :mod:`cvlib.dynprog.serial` - serial DP with the worked example of Tables 4.2-4.3, parts and
  relations (§4.5.3), and DP on general interaction graphs (§4.5.4, Fig. 4.18);
* :mod:`cvlib.dynprog.curves` - DP edge finding on the image grid (Algorithm 4.5, Eq. 4.22);
* :mod:`cvlib.dynprog.polar` - closed boundaries around a cue in polar coordinates (Fig. 4.16);
* :mod:`cvlib.dynprog.keypoints` - the Chien-Fu lung key points (Fig. 4.17).

Everything public is importable from ``cvlib.dynprog`` directly.
"""
from .serial import (BOOK_TABLE_4_2, brute_force, eliminate, interaction_graph,
                     parts_and_relations, serial_dp)

__all__ = ["BOOK_TABLE_4_2", "brute_force", "eliminate", "interaction_graph",
           "parts_and_relations", "serial_dp"]
from .curves import allowed_steps, dp_edge

__all__ += ["allowed_steps", "dp_edge"]
from .polar import dp_closed_contour, dp_columns, polar_unwrap

__all__ += ["dp_closed_contour", "dp_columns", "polar_unwrap"]
from .keypoints import keypoint_templates, locate_keypoints, relation_angles, template_score

__all__ += ["keypoint_templates", "locate_keypoints", "relation_angles", "template_score"]
