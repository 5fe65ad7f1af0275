"""Public self-checks for the Chapter 5 exercises: properties only, never the hidden answers."""
import numpy as np

from . import public_check


@public_check("5.1", hint="x_C takes x_L's colour first, then x_U's; a new colour only when "
                          "neither neighbour is 1")
def check_first_pass_shapes(ch05):
    """blob_first_pass colours exactly the 1-pixels and a straight bar gets one colour"""
    mask = np.array([[0, 1, 1, 0], [0, 0, 0, 0], [1, 0, 0, 1]])
    prov, eq = ch05.blob_first_pass(mask)
    prov = np.asarray(prov)
    assert prov.shape == mask.shape, f"provisional colours must have shape {mask.shape}"
    assert np.all((prov > 0) == (mask > 0)), "every 1-pixel, and only those, gets a colour"
    assert prov[0, 1] == prov[0, 2], "two 1-pixels side by side must share the colour"
    assert len(set(prov[mask > 0].tolist())) == 3, "three separate blobs need three colours"
    assert len(eq) == 0, "no blob here needs an equivalence"


@public_check("5.1", hint="union the equivalent colours, then renumber the classes")
def check_blob_labels_simple(ch05):
    """blob_labels counts separate blobs and joins a staircase of 4-neighbours"""
    lab = np.asarray(ch05.blob_labels(np.array([[1, 1, 0], [0, 1, 1], [1, 0, 0]])))
    assert lab[0, 0] == lab[1, 2] != 0, "a 4-connected staircase is one blob"
    assert lab[2, 0] not in (0, lab[0, 0]), "a pixel touching only at a corner is another blob"
    assert lab[0, 2] == 0, "background stays 0"


@public_check("5.2", hint="count cracks between different labels, border cracks included")
def check_crack_statistics_two_pixels(ch05):
    """crack_statistics on a 1 x 2 image: perimeters 4, one common crack"""
    got = ch05.crack_statistics(np.array([[1, 2]]), np.array([[0.0, 0.1]]), 0.5)
    assert {int(k): int(v) for k, v in got["perimeters"].items()} == {1: 4, 2: 4}, \
        "each pixel has 4 cracks, all on its region's boundary"
    assert {tuple(map(int, k)): int(v) for k, v in got["common"].items()} == {(1, 2): 1}, \
        "the two pixels share one crack"
    assert {tuple(map(int, k)): int(v) for k, v in got["weak"].items()} == {(1, 2): 1}, \
        "|0.0 - 0.1| < 0.5, so the crack is weak"


@public_check("5.2", hint="the common cracks were counted once in each perimeter")
def check_merged_perimeter_symmetry(ch05):
    """merged_perimeter is symmetric and a bound that decreases as T2 grows"""
    assert ch05.merged_perimeter(10, 6, 2) == ch05.merged_perimeter(6, 10, 2)
    assert ch05.phagocyte_bound(4, 20, 0.6) < ch05.phagocyte_bound(4, 20, 0.4), \
        "a stricter phagocyte threshold must give a tighter bound"
    assert 0 < ch05.critical_T2() < 1, "T2 is a fraction between 0 and 1"


@public_check("5.3", hint="smooth, find local maxima, keep the prominent ones; valleys lie "
                          "between consecutive peaks")
def check_modes_basic(ch05):
    """histogram_modes: one bump gives one peak, valleys = peaks - 1, a flat histogram none"""
    x = np.arange(100)
    peaks, valleys = ch05.histogram_modes(np.exp(-0.5 * ((x - 40) / 6.0) ** 2) * 1000)
    assert len(peaks) == 1 and abs(int(peaks[0]) - 40) <= 1, "one bump at bin 40: one peak"
    assert len(valleys) == 0, "one peak has no valley"
    two = np.exp(-0.5 * ((x - 25) / 5.0) ** 2) + np.exp(-0.5 * ((x - 70) / 5.0) ** 2)
    peaks, valleys = ch05.histogram_modes(two * 1000)
    assert len(peaks) == 2 and len(valleys) == 1, "two bumps: two peaks and one valley"
    assert int(peaks[0]) < int(valleys[0]) < int(peaks[1]), "the valley lies between the peaks"
    assert len(ch05.histogram_modes(np.full(50, 3.0))[0]) == 0, "a flat histogram has no peak"


@public_check("5.4", hint="j's neighbours point to i instead; i's list is the union minus i, j")
def check_merge_three_regions(ch05):
    """neighbour_lists and merge_regions on a row of three regions"""
    lists = ch05.neighbour_lists(np.array([[1, 2, 3]]))
    assert {int(k): sorted(map(int, v)) for k, v in lists.items()} == {1: [2], 2: [1, 3],
                                                                       3: [2]}
    new, touched = ch05.merge_regions(lists, 1, 2)
    new = {int(k): sorted(map(int, v)) for k, v in new.items()}
    assert 2 not in new, "the merged region j must disappear"
    assert new[1] == [3] and new[3] == [1], "1 and 3 are now neighbours, and 1 is not its own"
    assert int(touched) >= 1, "region 3's list had to change, so touched is at least 1"


@public_check("5.5", hint="look at the 2 x 2 pixels around every interior lattice vertex")
def check_junctions_none(ch05):
    """junction_degrees: a single region or a straight boundary has no junction"""
    for lab in (np.ones((4, 4), int), np.repeat([[1, 1, 2, 2]], 4, axis=0)):
        got = {int(k): int(v) for k, v in ch05.junction_degrees(lab).items() if v}
        assert got == {}, "there is no vertex where three or more boundary cracks meet"


@public_check("5.6", hint="volumes, faces between volumes, curves where >= 3 volumes meet, "
                          "points where curves meet")
def check_cell_complex_two_halves(ch05):
    """cell_complex_3d of a volume cut in two: 2 volumes, 1 face, no curve, no point"""
    vol = np.ones((4, 4, 4), int)
    vol[:, :, 2:] = 2
    got = {k: int(v) for k, v in ch05.cell_complex_3d(vol).items()}
    assert got == {"volumes": 2, "faces": 1, "curves": 0, "points": 0}, f"got {got}"


@public_check("5.7", hint="count voxel faces between different labels along each axis")
def check_volume_adjacency_two_blocks(ch05):
    """volume_adjacency and merge_volumes on two blocks"""
    vol = np.ones((3, 3, 4), int)
    vol[:, :, 2:] = 2
    adj = {tuple(map(int, k)): int(v) for k, v in ch05.volume_adjacency(vol).items()}
    assert adj == {(1, 2): 9}, "the two blocks share a 3 x 3 wall of voxel faces"
    assert dict(ch05.merge_volumes(adj, 1, 2)) == {}, "after merging nothing is adjacent"


# --- properties the first checks left open (found with a corpus of class-style wrong answers) --


@public_check("5.1", hint="when x_L and x_U are both 1 with different colours, x_C takes x_L's "
                          "colour and the pair (colour(x_L), colour(x_U)) is recorded")
def check_first_pass_records_a_u_shape(ch05):
    """a U-shaped blob: the first pass meets two colours and records them as equivalent"""
    mask = np.array([[1, 0, 1], [1, 1, 1]])
    prov, eq = ch05.blob_first_pass(mask)
    assert np.asarray(prov).tolist() == [[1, 0, 2], [1, 1, 1]], \
        "the colours after the scan of a U-shaped blob are not those of the stated rule"
    assert [tuple(map(int, p)) for p in eq] == [(1, 2)], \
        "the pair (colour(x_L), colour(x_U)) met at the U's bottom right is not recorded"


@public_check("5.1", hint="after resolving, the blobs are numbered 1..K without gaps")
def check_labels_are_consecutive(ch05):
    """blob_labels of a U, a bar and a dot: three blobs labelled 1, 2, 3"""
    mask = np.array([[1, 0, 1, 0, 1], [1, 1, 1, 0, 0], [0, 0, 0, 0, 1], [1, 1, 1, 0, 1]])
    lab = np.asarray(ch05.blob_labels(mask))
    assert sorted(set(lab[mask > 0].tolist())) == [1, 2, 3, 4], \
        "four blobs must get the labels 1, 2, 3 and 4"
    assert len(set(lab[:2, :3][mask[:2, :3] > 0].tolist())) == 1, "the U is one blob"


@public_check("5.2", hint="P(R_i U R_j) = P_i + P_j minus the common cracks, which each "
                          "perimeter counted once")
def check_merged_perimeter_against_the_union(ch05):
    """merged_perimeter agrees with crack_statistics of the merged partition"""
    lab = np.array([[1, 1, 2, 2], [1, 3, 3, 2], [1, 1, 3, 2]])
    f = np.zeros(lab.shape)
    stats = ch05.crack_statistics(lab, f, 0.5)
    P = {int(k): int(v) for k, v in stats["perimeters"].items()}
    common = {tuple(map(int, k)): int(v) for k, v in stats["common"].items()}
    merged = ch05.crack_statistics(np.where(lab == 3, 1, lab), f, 0.5)["perimeters"]
    union = {int(k): int(v) for k, v in merged.items()}[1]
    got = ch05.merged_perimeter(P[1], P[3], common[(1, 3)])
    assert int(got) == union, (f"merged_perimeter(P_1, P_3, I_13) = {got}, but crack_statistics "
                               f"of the merged partition gives the union a perimeter of {union}")


@public_check("5.3", hint="a peak's bin is the centre of its plateau; smooth first, then keep "
                          "only maxima whose prominence is at least min_prominence of the top")
def check_modes_of_a_rippled_bump(ch05):
    """a bump centred on a bin peaks there, and ripples on it are not peaks"""
    x = np.arange(120)
    bump = np.exp(-0.5 * ((x - 60) / 9.0) ** 2) * 1000
    peaks, _ = ch05.histogram_modes(bump)
    assert [int(p) for p in peaks] == [60], "a bump centred on bin 60 must peak at bin 60"
    rippled = bump * (1 + 0.04 * np.cos(2 * np.pi * x / 7)) \
        + 20 * np.random.default_rng(51).random(120)
    peaks, valleys = ch05.histogram_modes(rippled)
    assert len(peaks) == 1 and len(valleys) == 0, \
        f"a noisy, rippled single bump gives {len(peaks)} peaks instead of one"


@public_check("5.4", hint="4-adjacency: left-right and up-down neighbours; j disappears from "
                          "every list; touched counts only the lists of j's other neighbours")
def check_neighbour_lists_of_a_grid(ch05):
    """neighbour_lists and merge_regions on a 2 x 3 grid of regions"""
    lab = np.array([[1, 2, 3], [4, 5, 6]])
    lists = {int(k): sorted(map(int, v)) for k, v in ch05.neighbour_lists(lab).items()}
    assert lists == {1: [2, 4], 2: [1, 3, 5], 3: [2, 6], 4: [1, 5], 5: [2, 4, 6], 6: [3, 5]}, \
        "the 4-neighbours of a 2 x 3 grid of regions are not all listed"
    new, touched = ch05.merge_regions(lists, 1, 2)
    new = {int(k): sorted(map(int, v)) for k, v in new.items()}
    assert all(2 not in v for v in new.values()), "a list still names the merged region j"
    assert int(touched) == 2, ("merging 2 into 1 changes the lists of 3 and 5 only (besides 1's "
                               f"and 2's), but touched = {touched}")


@public_check("5.5", hint="at each interior vertex count the cracks (of four) between "
                          "different labels; exactly 3 or exactly 4")
def check_junctions_of_small_partitions(ch05):
    """junction_degrees of a T-junction and of a four-region corner"""
    for lab, want in ((np.array([[1, 2], [3, 3]]), {3: 1}),
                      (np.array([[1, 2], [3, 4]]), {4: 1})):
        got = {int(k): int(v) for k, v in ch05.junction_degrees(lab).items() if v}
        assert got == want, f"junction_degrees({lab.tolist()}) gives {got}"


@public_check("5.7", hint="merging adds the counts of the faces i and j both share with a "
                          "third volume")
def check_merge_volumes_against_the_merged_partition(ch05):
    """merge_volumes agrees with volume_adjacency of the merged partition"""
    vol = np.full((4, 4, 4), 3)
    vol[:2, :, :2], vol[:2, :, 2:] = 1, 2
    adj = {tuple(map(int, k)): int(v) for k, v in ch05.volume_adjacency(vol).items()}
    merged = {tuple(map(int, k)): int(v) for k, v in ch05.merge_volumes(adj, 1, 2).items()}
    want = {tuple(map(int, k)): int(v)
            for k, v in ch05.volume_adjacency(np.where(vol == 2, 1, vol)).items()}
    assert merged == want, ("merge_volumes(adjacency, 1, 2) differs from volume_adjacency of "
                            "the partition with 2 relabelled 1")
    assert adj == {(1, 2): 8, (1, 3): 8, (2, 3): 8}, \
        "two blocks beside a slab: the face counts of volume_adjacency are not right"
