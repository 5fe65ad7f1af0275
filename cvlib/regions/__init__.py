"""Regions: partitions, homogeneity predicates and blob colouring (Ballard & Brown §5.1-§5.2).

A *region* is a set of pixels; a *partition* covers the image with disjoint, usually connected,
regions (Eqs. 5.1-5.4). A label image ``labels[row, col]`` holds one: pixels with the same label
form one region, so disjointness (5.4) is automatic and what remains to check is that every pixel
is labelled (5.3) and, optionally, that each region is connected (5.2). A *homogeneity
predicate* H (Eqs. 5.5-5.8) says whether a region is uniform enough to stand as one.

Conventions (Chapter 5): 4-connectivity unless a parameter says otherwise; label 0 means
"background" or "unassigned", and partition functions label every pixel 1..K, numbered in raster
order of each region's first pixel. A *crack* is the unit edge between two 4-adjacent pixels
(§3.1); region perimeters and common boundaries are counted in cracks, image-border cracks
included.

The package's modules: ``blobs`` (blob colouring, label images, connectivity and partitions),
``predicates`` (homogeneity predicates, Eqs. 5.5-5.8), ``cracks`` (common boundaries, crack
perimeters, and the greedy pair merging shared by the merging algorithms of §5.4-§5.5),
``split_merge`` (quadtree split and merge, Algorithm 5.3, and state-space merging),
``melting`` (the supergrid and Brice-Fennema boundary melting, Algorithm 5.4) and ``rag``
(region adjacency graphs and their duals, Figs. 5.8-5.9).

Blob colouring (Algorithm 5.1) is one raster scan with an L-shaped template plus an equivalence
table; :func:`blob_colouring` labels binary images and :func:`grey_blob_colouring` grows regions
of "approximately equal" grey levels.
"""
from .blobs import (blob_colouring, grey_blob_colouring, is_connected, is_partition,
                    relabel_raster, same_partition)
from .cracks import BoundaryStats, PairQueue, common_boundaries, crack_perimeters
from .predicates import H_pairs, H_peak, H_range, H_std, Predicate, check_partition

from .split_merge import (leaf_labels, quadtree, split_and_merge, state_space_merge)
from .melting import (boundary_melting, CRACK_BOUNDARY, CRACK_INTERIOR, CrackBoundary,
                      directed_cracks, PIXEL, supergrid, VERTEX, weak_counts)
from .rag import (boundary_cracks, dual_graph, junction_degrees, OUT, region_adjacency_graph,
                  RegionGraphs)

__all__ = ["blob_colouring", "grey_blob_colouring", "relabel_raster", "same_partition",
           "is_connected", "is_partition", "Predicate", "H_range", "H_pairs", "H_std", "H_peak",
           "check_partition", "common_boundaries", "crack_perimeters", "BoundaryStats",
           "PairQueue",
           "quadtree", "leaf_labels", "split_and_merge", "state_space_merge", "PIXEL",
           "CRACK_BOUNDARY", "CRACK_INTERIOR", "VERTEX", "supergrid", "directed_cracks",
           "CrackBoundary", "weak_counts", "boundary_melting", "OUT", "region_adjacency_graph",
           "boundary_cracks", "dual_graph", "junction_degrees", "RegionGraphs"]
