"""The grader: hidden tests run against student code in a sandbox (``cvlib grade``).

Modules: :mod:`~cvlib.grading.grade` (the command: one submission or a parallel batch),
:mod:`~cvlib.grading.runner` (one pytest session grading many submissions),
:mod:`~cvlib.grading.remote` (the ``impl`` the hidden tests call),
:mod:`~cvlib.grading.sandbox` and ``_child.py`` (the isolated worker process),
:mod:`~cvlib.grading.staging` (isolation level, limits, what a worker is given),
:mod:`~cvlib.grading.protocol` (plain data across the boundary),
:mod:`~cvlib.grading.submissions` (reading submissions, never changing them),
:mod:`~cvlib.grading.results` (results.json, feedback.md, gradebook.csv),
:mod:`~cvlib.grading.release` (the student bundle) and :mod:`~cvlib.grading.corpus` (the hostile
submissions as a batch folder). ``README.md`` beside this file says what the sandbox guarantees
at each isolation level.

This package is the instructor's: ``cvlib release`` leaves it out of the students' copy.
"""
import os as _os

# One BLAS thread per grading process, as in each worker (staging.py): a batch runs about one
# grading process per core, and OpenBLAS's threads on the hidden tests' small problems spin
# against each other (3.7's reference minimiser: 0.83 s with two threads, 0.06 s with one).
# Set before numpy is imported (``cvlib grade`` imports this package first); a batch's grading
# processes inherit it.
for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    _os.environ.setdefault(_var, "1")
