"""Exercise-level forbidden calls: wrappers of the functions that answer an exercise fail it."""
import importlib
import re
import shutil
import types
from pathlib import Path

import numpy as np
import pytest

import cvlib
from cvlib.checks import _forbid
from cvlib.grading import grade as grading
from cvlib.grading.sandbox import Limits

ROOT = Path(__file__).resolve().parents[2]

# Each kind of wrapper, appended to the solution (a later def replaces the solution's):
WRAPPERS = '''
import cvlib as _cv
from cvlib.regions.rag import junction_degrees as _jd   # bound at import, a module's own name
from scipy import ndimage as _ndi


def junction_degrees(labels):                  # a package re-export, looked up at call time
    return dict(_cv.regions.junction_degrees(labels))


def blob_labels(mask):                          # the library function that does the algorithm
    return _ndi.label(mask)[0]


def histogram_modes(hist, smooth_sigma=2.0, min_prominence=0.02):
    import scipy.signal                         # imported inside the call
    p = scipy.signal.find_peaks(hist)[0]
    return p, p


def neighbour_lists(labels):                    # a name bound at import, from the defining module
    return {1: [int(_jd is None)]}
'''


def test_every_declared_name_exists_and_is_callable():
    for exercise, spec in _forbid.registry().items():
        assert re.fullmatch(r"\d\.\d", exercise) and spec["reason"].startswith(
            f"Exercise {exercise} asks you to")
        for dotted in spec["names"]:
            if dotted.startswith("cv2."):
                continue  # OpenCV is a benchmark peer only, not in the grading sandbox
            assert callable(_forbid._resolve(dotted)), dotted


def test_cvlib_functions_are_declared_for_the_exercises_that_label_them():
    declared = {n for s in _forbid.registry().values() for n in s["names"]}
    for dotted in ("cvlib.texture.segmentation.texture_region_grow",
                   "cvlib.texture.plane.rectify_plane",
                   "cvlib.texture.gradient.texture_gradient_from_texels",
                   "cvlib.regions.rag.junction_degrees", "cvlib.regions.cracks.crack_perimeters",
                   "cvlib.filtering.histograms.histogram_modes",
                   "cvlib.hough.circles.circle_template", "cvlib.sampling.grids.hex_distance",
                   "cvlib.imaging.projection.fixation_depth",
                   "cvlib.edges.volume.zucker_hummel_kernels", "cvlib.shading.shape_from_shading",
                   "cvlib.regions.rag.region_adjacency_graph"):
        assert dotted in declared
        doc = _forbid._resolve(dotted).__doc__
        # the texel horizon is §6.5's method, not labelled with the exercise that asks for it
        assert "Exercise" in doc or "§6.5" in doc


@pytest.fixture(scope="module")
def wrapped(tmp_path_factory):
    sub = tmp_path_factory.mktemp("wrapped")
    (sub / "ch05.py").write_text((ROOT / "solutions" / "ch05.py").read_text() + WRAPPERS)
    return grading.grade(sub, tmp_path_factory.mktemp("out"), chapters=[5])


@pytest.mark.parametrize("exercise, reason", [
    ("5.5", "Exercise 5.5 asks you to count the junctions yourself "
            "(cvlib.regions.rag.junction_degrees may not be called here)"),
    ("5.1", "Exercise 5.1 asks you to write blob colouring yourself "
            "(scipy.ndimage.label may not be called here)"),
    ("5.3", "Exercise 5.3 asks you to write the histogram peak and valley finder yourself "
            "(scipy.signal.find_peaks may not be called here)")])
def test_a_wrapper_fails_its_exercise_with_the_reason(wrapped, exercise, reason):
    calls = {"5.5": "junction_degrees", "5.1": "blob_labels", "5.3": "histogram_modes"}
    hit = [t for t in wrapped.tests if t.exercise == exercise
           and f"ch05.{calls[exercise]}() raised ForbiddenCall: {reason}" in t.message]
    assert hit, [t.message for t in wrapped.tests if t.exercise == exercise]
    assert not any(t.passed for t in hit)


def test_other_exercises_still_use_the_same_functions(wrapped):
    # neighbour_lists (5.4) holds cvlib.regions.rag.junction_degrees from import: outside 5.5
    # that is allowed, and the rest of the solution passes
    for t in wrapped.tests:
        if t.exercise in ("5.2", "5.6", "5.7"):
            assert t.passed, (t.title, t.message)


def test_the_solutions_pass_with_every_forbidden_call_in_place(tmp_path):
    # (generous limits: this is about the forbidden calls, not speed on a loaded machine)
    r = grading.grade(ROOT / "solutions", tmp_path / "out", chapters=[2, 3, 4, 5, 6],
                      limits=Limits(time=60.0, budget=1800.0))
    failed = [(t.exercise, t.title, t.message) for t in r.tests if not t.passed]
    assert failed == [] and r.score == r.max_score


def test_cvlib_check_forbids_too_and_then_restores():
    student = types.ModuleType("ch05")
    student.junction_degrees = lambda labels: dict(cvlib.regions.junction_degrees(labels))
    report = cvlib.check("5.5", module=student)
    assert not report
    assert "Exercise 5.5 asks you to count the junctions yourself" in repr(report)
    lab = np.array([[1, 1, 2], [3, 4, 2], [3, 4, 4]])
    assert cvlib.regions.junction_degrees(lab) == cvlib.regions.rag.junction_degrees(lab)
    assert cvlib.regions.junction_degrees.__name__ == "junction_degrees"
    assert cvlib.regions.junction_degrees.__module__ == "cvlib.regions.rag"


LEFTOVERS = """
import importlib.util, sys
import numpy as np
import cvlib
from cvlib.checks import _forbid
for exercise in sorted(_forbid.registry()):
    name = f"ch{int(exercise.split('.')[0]):02d}"
    spec = importlib.util.spec_from_file_location(name, sys.argv[1] + f"/{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    cvlib.check(exercise, module=module)
left = sorted(f"{m}.{k}" for m, mod in list(sys.modules.items())
              for k, v in list(getattr(mod, "__dict__", {}).items())
              if type(v).__name__ == "function" and v.__module__ == _forbid.__name__
              and v.__code__.co_name == "forbidden")
print("LEFT", left)
image = np.zeros((32, 32))
image[16, :] = 1.0
from skimage.transform import hough_line
votes = cvlib.hough.hough_lines(image)[0]
print("VOTES", int(np.max(votes)), int(np.max(hough_line(image)[0])))
"""


def test_no_forbidden_function_outlives_its_check():
    # A fresh interpreter: a module first imported during a check (``from .lines import
    # hough_lines`` while that is replaced) must not keep the replacement afterwards.
    import subprocess
    import sys
    r = subprocess.run([sys.executable, "-c", LEFTOVERS, str(ROOT / "solutions")],
                       capture_output=True, text=True, cwd=ROOT, timeout=600)
    assert r.returncode == 0, r.stderr[-3000:]
    assert "LEFT []" in r.stdout, r.stdout
    assert "VOTES 32 32" in r.stdout, r.stdout  # the book's Hough transform works afterwards


@pytest.mark.parametrize("exercise, function, call, reason", [
    ("2.2", "opponent", "cvlib.color.spaces.rgb2opponent",
     "Exercise 2.2 asks you to compute the opponent-process components yourself"),
    ("2.3", "hex_distance", "cvlib.sampling.grids.hex_distance",
     "Exercise 2.3 asks you to compute the hexagonal cell centres and distances yourself"),
    ("3.3", "relax_gradient_edges", "cvlib.edges.relaxation.relax",
     "Exercise 3.3 asks you to write the edge relaxation yourself"),
    ("4.3", "dp_cycle", "cvlib.dynprog.serial.eliminate",
     "Exercise 4.3 asks you to write the dynamic programming around the cycle yourself"),
    ("2.6", "fixation_depth", "cvlib.imaging.projection.fixation_depth",
     "Exercise 2.6 asks you to derive the convergent-stereo depths yourself"),
    ("6.6", "mask_spectral_distribution", "cvlib.texture.spectral.fourier_ring_features",
     "Exercise 6.6 asks you to compute the ring and sector distributions yourself")])
def test_a_one_line_wrapper_of_a_new_entry_fails_its_check(exercise, function, call, reason):
    # the solution, with one function replaced by a one-line wrapper of a declared call
    module, _, attr = call.rpartition(".")
    name = f"ch0{exercise[0]}"
    student = types.ModuleType(name)
    exec(compile((ROOT / "solutions" / f"{name}.py").read_text(), name, "exec"), student.__dict__)
    assert cvlib.check(exercise, module=student)  # the solution itself passes
    student.__dict__[function] = (
        lambda *a, **k: getattr(importlib.import_module(module), attr)(*a, **k))
    report = cvlib.check(exercise, module=student)
    assert not report
    assert f"{reason} ({call} may not be called here)" in repr(report)
    assert getattr(importlib.import_module(module), attr).__module__ == module  # restored


def test_a_module_imported_later_is_covered_and_nothing_is_imported_for_it():
    import builtins
    import sys
    name = "colorsys"
    sys.modules.pop(name, None)
    real = builtins.__import__
    state = _forbid.install({"exercise": "9.9", "reason": "Exercise 9.9 asks you to convert "
                             "colours yourself", "names": [f"{name}.rgb_to_hsv"]})
    try:
        assert name not in sys.modules  # installing imported nothing
        from colorsys import rgb_to_hsv  # noqa: PLC0415 - imported while the check runs
        with pytest.raises(_forbid.ForbiddenCall, match="convert colours yourself"):
            rgb_to_hsv(1, 0, 0)
    finally:
        _forbid.restore(state)
    assert builtins.__import__ is real
    assert sys.modules[name].rgb_to_hsv(1, 0, 0) == (0.0, 1.0, 1.0)


def test_the_workers_guards_raise_only_inside_the_exercises_that_forbid():
    # (the grader's worker guards every exercise's functions once, cvlib/checks/_forbid.py
    # guard_all; the call's exercise decides, including for a module imported later)
    import builtins
    import inspect
    import json
    import sys
    sys.modules.pop("colorsys", None)
    real, dumps = builtins.__import__, json.dumps
    specs = {"9.8": {"exercise": "9.8", "reason": "Exercise 9.8 asks you to write JSON yourself",
                     "names": ["json.dumps"]},
             "9.9": {"exercise": "9.9", "reason": "Exercise 9.9 asks you to convert colours "
                     "yourself", "names": ["colorsys.rgb_to_hsv", "json.dumps"]}}
    state = _forbid.guard_all(specs)
    try:
        assert "colorsys" not in sys.modules  # guarding imported nothing
        from colorsys import rgb_to_hsv  # noqa: PLC0415 - imported after the guards
        assert json.dumps([1]) == "[1]" and rgb_to_hsv(1, 0, 0) == (0.0, 1.0, 1.0)
        assert inspect.signature(json.dumps) == inspect.signature(dumps)
        state["current"] = "9.8"
        with pytest.raises(_forbid.ForbiddenCall, match=r"write JSON yourself \(json.dumps"):
            json.dumps([1])
        assert rgb_to_hsv(1, 0, 0) == (0.0, 1.0, 1.0)  # 9.8 forbids only json.dumps
        state["current"] = "9.9"
        for call in (lambda: json.dumps([1]), lambda: rgb_to_hsv(1, 0, 0)):
            with pytest.raises(_forbid.ForbiddenCall, match="convert colours yourself"):
                call()
        state["current"] = "2.1"
        assert json.dumps([1]) == "[1]"
    finally:
        _forbid.restore(state)
    assert builtins.__import__ is real and json.dumps is dumps
    assert sys.modules["colorsys"].rgb_to_hsv is not rgb_to_hsv  # the real one is back
