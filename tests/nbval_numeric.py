"""nbval with a numeric tolerance: stored text outputs that verify on any CPU.

nbval compares a cell's stored text output with the new one character by character, so a
different CPU, BLAS kernel, thread count or SIMD path that moves the 16th digit of a printed
float fails the book. This pytest plugin (``-p tests.nbval_numeric``, which the Makefile's
nbval targets pass) keeps nbval's execution and reporting and changes only the comparison of
text outputs (streams and every ``text/*`` MIME type):

* the numbers in the stored and the new text are compared with a relative and an absolute
  tolerance, ``|new - stored| <= atol + rtol * max(|new|, |stored|)``;
* everything else is compared exactly, except the amount of horizontal space and the length of
  table rules (runs of three or more ``-``, ``=``, ``─``), which follow the width of the numbers;
* the count of numbers must agree; integers (no ``.`` and no exponent) are compared exactly
  unless the cell sets its own tolerance.

Defaults (``--nbval-rtol``, ``--nbval-atol``): ``rtol = atol = 1e-9``. Round-off differences
between machines (summation order, FMA, SIMD width, BLAS kernels, thread counts) are about
1e-16 relative per operation and stay far below 1e-9 through the reductions, FFTs and solves
of a stable computation: between the Xeon that stored the book and an EPYC, and under
``--nbval-perturb``, every differing number was below 1e-15 absolute or came from an unstable
iteration. And every digit a pin may print is still compared: :func:`scan` allows at most
eight significant digits, and a change in the eighth is at least 1e-8 relative, ten times
``rtol``. ``atol`` makes round-off residuals equal (``2.2e-16`` against ``0.0``); nothing the
book prints is meant to be read below 1e-9, and :func:`scan` flags a stored float below the
absolute tolerance unless it is a bound (``< 1e-12``, ``agree to 1e-12``).

A cell that needs more (an iterative solver, a table of rounded results of a chaotic process)
sets its own tolerance in its metadata, with the reason::

    "metadata": {"nbval": {"rtol": 0.02, "atol": 0.001,
                           "reason": "lambda = 0.05 diverges: the last row depends on round-off"}}

A cell that prints a tiny or long float on purpose (float64's epsilon) opts out of :func:`scan`
with ``"nbval": {"full-precision": "<why>"}``.

``--nbval-perturb`` runs the notebooks in a perturbed floating-point environment (see
:func:`perturbed_environment`) and in reverse file order: a stored output that passes only
because of this machine's rounding, or because of the order notebooks ran in, fails there.
``--nbval-numeric-log FILE`` appends one JSON line per number whose text differed (cell, stored,
new, absolute and relative difference, whether it agreed), to measure how close the book runs to its tolerances.

``python -m tests.nbval_numeric scan book solutions`` prints the stored outputs :func:`scan`
flags, as ``notebook: cell index: offending text``.
"""
from __future__ import annotations

import copy
import json
import math
import os
import platform
import re
import sys
from dataclasses import dataclass
from pathlib import Path

import pytest

DEFAULT_RTOL = 1e-9
DEFAULT_ATOL = 1e-9
MAX_DIGITS = 8  # significant digits a stored float may print (scan)
METADATA_KEY = "nbval"
_KNOWN_KEYS = {"rtol", "atol", "reason", "full-precision"}

# A number that does not continue an identifier or another number: "0.587", "-2.2e-16", "1.",
# ".5", "3"; the digits of "float64" or "ch03_5" stay text.
NUMBER = re.compile(r"(?<![\w.])[-+]?(?:[0-9]+\.[0-9]*|\.[0-9]+|[0-9]+)(?:[eE][-+]?[0-9]+)?")
_INT = re.compile(r"[-+]?[0-9]+")
_SPACE = re.compile(r"[ \t]+")
_TRAILING = re.compile(r"[ \t]+$", re.M)
_RULE = re.compile(r"([-=─━])\1{2,}")
# What makes a tiny number a bound rather than a measurement: "< 1e-12", "agree to 1e-12".
# ("up to 2.1e-14" reports a measured maximum, so it is not a bound.)
_BOUND = re.compile(r"(?:<|<=|≤|<~|≲|(?<!up )\bto|\bbelow|\bwithin|\bunder|\btol\s*=)\s*$")
_UNCOMPARED_TAGS = {"nbval-ignore-output", "nbval-skip"}
_UNCOMPARED_COMMENTS = re.compile(r"^\s*#\s*NBVAL_(?:IGNORE_OUTPUT|SKIP)\s*$", re.M)


@dataclass(frozen=True)
class Tolerance:
    rtol: float = DEFAULT_RTOL
    atol: float = DEFAULT_ATOL
    exact_ints: bool = True
    reason: str | None = None


def split_numbers(text: str) -> tuple[list[str], list[str]]:
    """``(segments, numbers)``: the text between the numbers (one more than numbers) and them."""
    segments, numbers, last = [], [], 0
    for m in NUMBER.finditer(text):
        segments.append(text[last:m.start()])
        numbers.append(m.group())
        last = m.end()
    segments.append(text[last:])
    return segments, numbers


def _normalise(segment: str) -> str:
    return _SPACE.sub(" ", _RULE.sub(lambda m: m.group(1) * 3, segment))


def _is_int(token: str) -> bool:
    return _INT.fullmatch(token) is not None


def numbers_close(stored: str, new: str, tol: Tolerance) -> bool:
    """Whether two number tokens agree within `tol` (integers exactly when ``tol.exact_ints``)."""
    if stored == new:
        return True
    if tol.exact_ints and _is_int(stored) and _is_int(new):
        return int(stored) == int(new)
    a, b = float(stored), float(new)
    return abs(a - b) <= tol.atol + tol.rtol * max(abs(a), abs(b))


def compare_text(stored: str, new: str, tol: Tolerance = Tolerance(), log=None) -> list[str]:
    """What differs between a stored and a new text output beyond `tol` ([] when they agree).

    `log`, if given, is called as ``log(stored_number, new_number, agreed)`` for every pair of
    numbers whose text differs.
    """
    if stored == new:
        return []
    s_seg, s_num = split_numbers(_TRAILING.sub("", stored))
    n_seg, n_num = split_numbers(_TRAILING.sub("", new))
    if len(s_num) != len(n_num):
        return [f"the stored text has {len(s_num)} numbers, the new one {len(n_num)}"]
    problems = []
    for k, (a, b) in enumerate(zip(s_seg, n_seg)):
        if _normalise(a) != _normalise(b):
            where = ("" if not s_num else f" before number {k + 1}" if k < len(s_num)
                     else " after the last number")
            problems.append(f"the text{where} differs: {a[-40:]!r} stored, {b[-40:]!r} new")
            break
    for k, (a, b) in enumerate(zip(s_num, n_num)):
        if a == b:
            continue
        agreed = numbers_close(a, b, tol)
        if log is not None:
            log(a, b, agreed)
        if not agreed:
            if tol.exact_ints and _is_int(a) and _is_int(b):
                problems.append(f"number {k + 1}: {a} stored, {b} new (integers compare exactly)")
            else:
                x, y = float(a), float(b)
                problems.append(f"number {k + 1}: {a} stored, {b} new: |difference| "
                                f"{abs(x - y):.3g} > atol + rtol * |value| = "
                                f"{tol.atol:g} + {tol.rtol:g} * {max(abs(x), abs(y)):.3g}")
    return problems


def cell_tolerance(metadata, default: Tolerance = Tolerance()) -> Tolerance:
    """The tolerance a cell's metadata sets (``"nbval": {"rtol", "atol", "reason"}``), checked."""
    opts = metadata_options(metadata)
    if "rtol" not in opts and "atol" not in opts:
        return default
    return Tolerance(rtol=opts.get("rtol", default.rtol), atol=opts.get("atol", default.atol),
                     exact_ints=False, reason=opts["reason"])


def metadata_options(metadata) -> dict:
    """The cell's ``nbval`` metadata, validated: a ValueError says what is wrong."""
    opts = (metadata or {}).get(METADATA_KEY, {})
    if not isinstance(opts, dict):
        raise ValueError(f"cell metadata {METADATA_KEY!r} must be an object, got {opts!r}")
    unknown = set(opts) - _KNOWN_KEYS
    if unknown:
        raise ValueError(f"cell metadata {METADATA_KEY!r} has unknown keys {sorted(unknown)}; "
                         f"known: {sorted(_KNOWN_KEYS)}")
    for key in ("rtol", "atol"):
        if key in opts:
            value = opts[key]
            if isinstance(value, bool) or not isinstance(value, (int, float)) \
                    or not math.isfinite(value) or value < 0:
                raise ValueError(f"cell metadata {METADATA_KEY}.{key} must be a finite number "
                                 f">= 0, got {value!r}")
    for key in ("reason", "full-precision"):
        if key in opts and not (isinstance(opts[key], str) and opts[key].strip()):
            raise ValueError(f"cell metadata {METADATA_KEY}.{key} must be a non-empty string "
                             f"saying why, got {opts[key]!r}")
    if ("rtol" in opts or "atol" in opts) and "reason" not in opts:
        raise ValueError(f"cell metadata {METADATA_KEY} sets a tolerance without a 'reason'")
    return opts


# --- the scan of stored outputs ---------------------------------------------------------------

def significant_digits(token: str) -> int | None:
    """Significant digits a float token prints (``None`` for an integer token)."""
    if _is_int(token):
        return None
    mantissa = re.split("[eE]", token)[0].lstrip("+-")
    digits = mantissa.replace(".", "").lstrip("0")
    return max(len(digits), 1)


def text_outputs(cell) -> list[str]:
    """A code cell's text outputs: its streams and every ``text/*`` item of its data."""
    out = []
    for o in cell.get("outputs", []):
        if o.get("output_type") == "stream":
            out.append(_joined(o.get("text", "")))
        for mime, value in o.get("data", {}).items():
            if mime.startswith("text/"):
                out.append(_joined(value))
    return out


def _joined(value) -> str:
    return "".join(value) if isinstance(value, list) else str(value)


def offending_numbers(text: str, atol: float = DEFAULT_ATOL) -> list[tuple[str, str]]:
    """``(token, line)`` for each float printed below `atol` (not 0, not a bound like ``< 1e-12``)
    or with more than MAX_DIGITS significant digits."""
    found = []
    for m in NUMBER.finditer(text):
        token = m.group()
        digits = significant_digits(token)
        if digits is None:
            continue
        value = abs(float(token))
        line_start = text.rfind("\n", 0, m.start()) + 1
        before = text[line_start:m.start()]
        tiny = 0 < value < atol and not _BOUND.search(before)
        if tiny or digits > MAX_DIGITS:
            line_end = text.find("\n", m.end())
            found.append((token, text[line_start:None if line_end < 0 else line_end].strip()))
    return found


def compared(cell) -> bool:
    """Whether nbval compares this code cell's outputs (not tagged or marked to be ignored)."""
    tags = set((cell.get("metadata") or {}).get("tags", []))
    source = _joined(cell.get("source", ""))
    return not (tags & _UNCOMPARED_TAGS or _UNCOMPARED_COMMENTS.search(source))


def scan(paths) -> list[str]:
    """``notebook: cell index: offending text`` for every stored text output that prints noise.

    The cell index counts code cells from 0, as nbval's ``Cell N`` does. Skipped: cells whose
    outputs nbval does not compare (``nbval-ignore-output``, ``nbval-skip``) and cells whose
    metadata has ``"nbval": {"full-precision": "<why>"}``; a cell with its own ``atol`` is
    scanned against it. Invalid ``nbval`` metadata is reported too. A number that another text
    form of the same output already showed (``text/markdown`` beside ``text/plain``) is
    reported once.
    """
    problems = []
    for path in paths:
        nb = json.loads(Path(path).read_text())
        code = [c for c in nb["cells"] if c["cell_type"] == "code"]
        for k, cell in enumerate(code):
            where = f"{path}: cell {k}"
            try:
                opts = metadata_options(cell.get("metadata"))
                tol = cell_tolerance(cell.get("metadata"))
            except ValueError as e:
                problems.append(f"{where}: {e}")
                continue
            if "full-precision" in opts or not compared(cell):
                continue
            reported: set[str] = set()
            for text in text_outputs(cell):
                found = offending_numbers(text, tol.atol)
                lines = dict.fromkeys(line for token, line in found if token not in reported)
                problems += [f"{where}: {line[:160]}" for line in lines]
                reported |= {token for token, _ in found}
    return problems


# --- the perturbed environment ----------------------------------------------------------------

PERTURBED = "NBVAL_NUMERIC_PERTURBED"
_PERTURBED_VARS = (PERTURBED, "OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS",
                   "NPY_DISABLE_CPU_FEATURES", "OPENBLAS_CORETYPE")

def perturbed_environment(environ=None, cpu_count=None) -> dict[str, str]:
    """Environment variables under which float64 results round differently from a default run.

    * thread counts (OpenBLAS splits a product between threads and sums the parts in another
      order): 1 where the default run uses several threads, 2 where it uses one;
    * numpy's SIMD dispatch narrowed to its baseline (``NPY_DISABLE_CPU_FEATURES`` names every
      dispatched feature this CPU has, e.g. ``X86_V3`` on an AVX2 machine, ``X86_V4 AVX512_ICL``
      on AVX-512; a name the CPU lacks is never passed);
    * OpenBLAS's kernels of another core type (``OPENBLAS_CORETYPE=NEHALEM``, SSE4.2, which
      every CPU that runs numpy's x86-64-v2 baseline has), unless the environment already
      imposes one: a core type set for the machine is never overridden or removed.

    Python's string hash seed already differs between any two runs, so set iteration order is
    perturbed without help.
    """
    environ = os.environ if environ is None else environ
    if environ.get(PERTURBED):  # applied already: an xdist worker inherits the controller's
        return {k: environ[k] for k in _PERTURBED_VARS if k in environ}
    cpu_count = os.cpu_count() if cpu_count is None else cpu_count
    env = {PERTURBED: "1"}
    threads = environ.get("OPENBLAS_NUM_THREADS") or environ.get("OMP_NUM_THREADS")
    threads = int(threads) if threads and threads.isdigit() else (cpu_count or 1)
    other = "1" if threads > 1 else "2"
    for var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
        env[var] = other
    try:
        from numpy._core._multiarray_umath import __cpu_dispatch__, __cpu_features__
    except ImportError:  # another numpy layout: leave SIMD alone
        __cpu_dispatch__, __cpu_features__ = [], {}
    disable = [f for f in __cpu_dispatch__ if __cpu_features__.get(f)]
    already = environ.get("NPY_DISABLE_CPU_FEATURES", "").replace(",", " ").split()
    disable = already + [f for f in disable if f not in already]
    if disable:
        env["NPY_DISABLE_CPU_FEATURES"] = " ".join(disable)
    if "OPENBLAS_CORETYPE" not in environ and platform.machine().lower() in ("x86_64", "amd64"):
        env["OPENBLAS_CORETYPE"] = "NEHALEM"
    return env


# --- the pytest plugin ------------------------------------------------------------------------

def pytest_addoption(parser):
    group = parser.getgroup("nbval-numeric", "nbval with a numeric tolerance (tests/nbval_numeric.py)")
    group.addoption("--nbval-rtol", type=float, default=DEFAULT_RTOL,
                    help=f"relative tolerance for numbers in text outputs (default {DEFAULT_RTOL:g})")
    group.addoption("--nbval-atol", type=float, default=DEFAULT_ATOL,
                    help=f"absolute tolerance for numbers in text outputs (default {DEFAULT_ATOL:g})")
    group.addoption("--nbval-perturb", action="store_true",
                    help="run notebooks with other thread counts, numpy's SIMD dispatch narrowed "
                         "and other OpenBLAS kernels, in reverse file order")
    group.addoption("--nbval-numeric-log", default=None, metavar="FILE",
                    help="append a JSON line for every number whose text differed")


def pytest_configure(config):
    if config.getoption("nbval_perturb"):
        env = perturbed_environment()
        os.environ.update(env)  # the kernels nbval starts inherit it
        config._nbval_perturbed = env


def pytest_report_header(config):
    lines = [f"nbval-numeric: rtol={config.getoption('nbval_rtol'):g}, "
             f"atol={config.getoption('nbval_atol'):g}"]
    env = getattr(config, "_nbval_perturbed", None)
    if env is not None:
        lines.append("nbval-numeric: perturbed: " + " ".join(f"{k}={v}" for k, v in env.items()
                                                            if k != PERTURBED)
                     + "; notebooks in reverse order")
    return lines


def pytest_collection_modifyitems(session, config, items):
    """Under ``--nbval-perturb``, run the files in reverse order (cells keep their order)."""
    if not config.getoption("nbval_perturb"):
        return
    groups: dict = {}
    for item in items:
        groups.setdefault(str(item.path), []).append(item)
    items[:] = [item for key in reversed(list(groups)) for item in groups[key]]


@pytest.hookimpl(wrapper=True)
def pytest_collect_file(file_path, parent):
    """Replace nbval's notebook collector by one whose cells compare numbers with a tolerance."""
    result = yield
    try:
        from nbval.plugin import IPyNbFile
    except ImportError:
        return result
    return [NumericNbFile.from_parent(parent, path=file_path) if type(node) is IPyNbFile
            else node for node in (result or [])]


def _make_classes():
    from nbval.plugin import IPyNbCell, IPyNbFile

    class NumericNbCell(IPyNbCell):
        """nbval's cell, comparing text outputs with :func:`compare_text`."""

        def runtest(self):
            try:
                metadata_options(self.cell.metadata)
            except ValueError as e:
                self.raise_cell_error(str(e))
            super().runtest()

        def tolerance(self) -> Tolerance:
            config = self.config
            default = Tolerance(rtol=config.getoption("nbval_rtol"),
                                atol=config.getoption("nbval_atol"))
            return cell_tolerance(self.cell.metadata, default)

        def compare_outputs(self, test, ref, skip_compare=None):
            tol = self.tolerance()
            test = copy.deepcopy(test)
            self._numeric_problems = []
            new_texts, old_texts = _text_slots(test), _text_slots(ref)
            for key, new_slots in new_texts.items():
                old_slots = old_texts.get(key, [])
                for (container, field), (o_container, o_field) in zip(new_slots, old_slots):
                    new, old = self.sanitize(container[field]), self.sanitize(o_container[o_field])
                    if new == old:
                        continue
                    problems = compare_text(old, new, tol, self._logger(key))
                    if problems:
                        self._numeric_problems += [f"{key}: {p}" for p in problems]
                    else:  # equal within the tolerance: let nbval see the stored text
                        container[field] = o_container[o_field]
            same = super().compare_outputs(test, ref, skip_compare)
            if not same and self._numeric_problems:
                origin = (f"the cell's metadata ({tol.reason})" if tol.reason
                          else "the default")
                self.comparison_traceback.append(
                    f"numbers compared with rtol={tol.rtol:g}, atol={tol.atol:g} from {origin}:")
                self.comparison_traceback += ["  " + p for p in self._numeric_problems]
            return same

        def _logger(self, key):
            path = self.config.getoption("nbval_numeric_log")
            if not path:
                return None

            def log(stored, new, agreed):
                a, b = float(stored), float(new)
                scale = max(abs(a), abs(b))
                record = {"cell": f"{self.path.name}::{self.name}", "key": key,
                          "stored": stored, "new": new, "agreed": agreed,
                          "abs": abs(a - b), "rel": abs(a - b) / scale if scale else 0.0}
                with open(path, "a") as f:
                    f.write(json.dumps(record) + "\n")
            return log

    class NumericNbFile(IPyNbFile):
        """nbval's notebook collector, yielding :class:`NumericNbCell` items."""

        def collect(self):
            for item in super().collect():
                yield NumericNbCell.from_parent(self, name=item.name, cell_num=item.cell_num,
                                                cell=item.cell, options=item.options)

    return NumericNbCell, NumericNbFile


def _text_slots(outputs) -> dict[str, list]:
    """``{key: [(container, field), ...]}`` for the text values nbval compares, in its order.

    nbval pairs the outputs of a cell by key (a stream's name, a data MIME type) in order of
    appearance; the same pairing is kept here.
    """
    slots: dict[str, list] = {}
    for out in outputs:
        if out.get("output_type") == "stream" and isinstance(out.get("text"), str):
            slots.setdefault(out["name"], []).append((out, "text"))
        for mime, value in (out.get("data") or {}).items():
            if mime.startswith("text/") and isinstance(value, str):
                slots.setdefault(mime, []).append((out["data"], mime))
    return slots


try:
    NumericNbCell, NumericNbFile = _make_classes()
except ImportError:  # nbval is not installed: the comparison functions still work
    NumericNbCell = NumericNbFile = None


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    if not argv or argv[0] != "scan":
        print("usage: python -m tests.nbval_numeric scan PATH...", file=sys.stderr)
        return 2
    paths = []
    for p in map(Path, argv[1:] or ["book", "solutions"]):
        paths += sorted(p.glob("*.ipynb")) if p.is_dir() else [p]
    problems = scan(paths)
    print("\n".join(problems))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
