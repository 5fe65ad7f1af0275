"""Semantic region growing: merging guided by interpretations (Ballard & Brown §5.5).

Feldman and Yakimovsky's region grower (Algorithm 5.6) starts like Brice and Fennema's
(weak boundaries, then size and shape) and then merges by *meaning*: each region has
probabilities of being SKY, ROAD, CAR ..., each boundary probabilities of lying between each
pair of interpretations, and two regions merge when their boundary is probably false
(Eqs. 5.13-5.14). Interpretations are then assigned greedily by confidence (Eq. 5.15), each
assignment updating the neighbours' probabilities (Eq. 5.16). The probabilities come from
classification trees over quantised measurements (Figs. 5.10-5.11).

The package's modules: ``rules`` (Eqs. 5.13-5.16, the step-2 score, the evaluation function),
``trees`` (classification trees and the book-shaped example trees), ``growing`` (measurements,
training samples, and Algorithm 5.6).
"""
from .growing import (fit_trees, measure_boundary, measure_region, semantic_region_growing,
                      training_samples, tree_models)
from .rules import confidence, evaluate_labeling, p_false, shape_merge_score, update_neighbor
from .trees import (BOOK_BOUNDARY_TREE, BOOK_REGION_TREE, SCENE_BOUNDARY_TREE, SCENE_REGION_TREE,
                    ClassificationTree, pair_classes)

__all__ = ["p_false", "confidence", "update_neighbor", "shape_merge_score", "evaluate_labeling",
           "ClassificationTree", "BOOK_REGION_TREE", "BOOK_BOUNDARY_TREE", "SCENE_REGION_TREE",
           "SCENE_BOUNDARY_TREE", "pair_classes", "measure_region", "measure_boundary",
           "training_samples", "fit_trees", "tree_models",
           "semantic_region_growing"]
