# Ballard & Brown, executable. The two commands of the README:
#   make lab    set up .venv (first time) and open the book in JupyterLab
#   make test   set up .venv (first time) and run the whole test suite
SHELL := /bin/bash
.DEFAULT_GOAL := help

PYTHON ?= $(shell command -v python3.11 || command -v python3)
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.environment-installed
EDIT   := $(VENV)/.cvlib-installed
CACHE  := $(CURDIR)/.cache

# Tests keep every cache inside the project, never in the user's home.
TEST_ENV := MPLCONFIGDIR=$(CACHE)/matplotlib IPYTHONDIR=$(CACHE)/ipython \
            JUPYTER_CONFIG_DIR=$(CACHE)/jupyter/config JUPYTER_DATA_DIR=$(CACHE)/jupyter/data \
            JUPYTER_RUNTIME_DIR=$(CACHE)/jupyter/runtime JUPYTER_PLATFORM_DIRS=1 \
            PYTHONDONTWRITEBYTECODE=1 PYDEVD_DISABLE_FILE_VALIDATION=1
# Notebooks in 2 workers, one notebook per worker at a time: 74 s against 138 s serial for book/
# on this 2-core machine (measured 2026-12-13, quiet machine). tests/nbval_numeric.py compares
# the numbers in text outputs with a tolerance (per cell where its metadata says so).
NBVAL  := --nbval --nbval-sanitize-with tests/nbval_sanitize.cfg --nbval-current-env -n 2 --dist loadfile \
          -p tests.nbval_numeric
NOTEBOOKS = book $(wildcard solutions/*.ipynb)

.PHONY: help venv lab lab-edit reset-book test test-lib test-book test-perturbed test-browser hub test-hub site doctor coverage exercises notebooks bench mutation wrong-answers clean

help:
	@echo "make lab    open the book in JupyterLab (creates .venv on first use)"
	@echo "make reset-book   forget the notebooks Lab saved (my-notebooks/): the book as committed"
	@echo "make test   run the whole test suite (creates .venv on first use)"
	@echo "make bench  benchmarks against scikit-image/scipy/OpenCV"
	@echo "make notebooks NB='book/ch01_*.ipynb'   re-execute notebooks, storing outputs"
	@echo "make exercises   regenerate exercises/ from solutions/"
	@echo "make mutation    mutation testing of the hidden tests: tests/exercises/MUTATION.md"
	@echo "make wrong-answers   class-style answers graded: tests/exercises/WRONG_ANSWERS.md"
	@echo "make site   the static HTML edition in site/_build/html (from stored outputs)"
	@echo "make test-browser   the book in JupyterLab and the site, in headless Chromium"
	@echo "make test-perturbed   nbval under other threads/SIMD/BLAS kernels, notebooks reversed"
	@echo "make hub COURSE=course.toml   the course's JupyterHub for a class (see README, Instructors)"
	@echo "make test-hub   a class of 21 on the hub, end to end (root; CI runs it)"

# The environment: rebuilt from scratch whenever environment.txt is newer than it.
$(STAMP): environment.txt
	@test -n "$(PYTHON)" || { echo "Python 3.11 is needed (python3.11 not found)"; exit 1; }
	@$(PYTHON) -c 'import sys; sys.exit(sys.version_info[:2] != (3, 11))' || \
	  { echo "Python 3.11 is needed; $(PYTHON) is $$($(PYTHON) --version)"; exit 1; }
	rm -rf $(VENV)
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --disable-pip-version-check "$$(grep '^pip==' environment.txt)"
	$(BIN)/python -m pip install --quiet --disable-pip-version-check -r environment.txt
	mkdir -p $(VENV)/share/jupyter/lab/settings
	cp tools/lab-overrides.json $(VENV)/share/jupyter/lab/settings/overrides.json
	touch $@

# cvlib itself, editable, without touching the pinned dependencies.
$(EDIT): $(STAMP) pyproject.toml
	$(BIN)/python -m pip install --quiet --disable-pip-version-check --no-deps \
	  --no-build-isolation -e .
	touch $@

# Bytecode for cvlib and the hidden tests (this environment never writes it by itself): the
# grader's processes and its workers' template read it instead of compiling ~200 modules at
# every start (0.3 s each). Up-to-date files are skipped; a stale one is ignored by Python.
venv: $(EDIT)
	@$(BIN)/python -m compileall -q cvlib tests/exercises

# Lab saves the book's notebooks (and the exercise notebooks) into my-notebooks/, never into the
# files git tracks (tools/lab.py); reset-book forgets those copies. lab-edit saves in place.
lab: venv
	@$(BIN)/python tools/lab.py

lab-edit: venv
	@$(BIN)/python tools/lab.py --edit-book --all-extensions

reset-book:
	rm -rf my-notebooks

test: venv
	@mkdir -p $(CACHE)
	$(TEST_ENV) $(BIN)/python -m pytest tests cvlib --doctest-modules
	$(TEST_ENV) $(BIN)/python -m pytest $(NBVAL) $(NOTEBOOKS) -p no:cacheprovider
	$(MAKE) --no-print-directory test-browser

test-lib: venv
	$(TEST_ENV) $(BIN)/python -m pytest tests cvlib --doctest-modules

test-book: venv
	$(TEST_ENV) $(BIN)/python -m pytest $(NBVAL) $(NOTEBOOKS) -p no:cacheprovider

# nbval again, with other thread counts, numpy's SIMD dispatch narrowed to its baseline and other
# OpenBLAS kernels, notebooks in reverse order: a stored output that only this machine's rounding
# reproduces fails here, not on a user's CPU. CI runs it after `make test`.
test-perturbed: venv
	$(TEST_ENV) $(BIN)/python -m pytest $(NBVAL) --nbval-perturb $(NOTEBOOKS) -p no:cacheprovider

# JupyterLab and the static site in Debian's Chromium (installed here where missing; never a
# browser download). Screenshots in test-output/.
test-browser: venv
	tools/install-chromium.sh
	$(TEST_ENV) $(BIN)/python -m pytest tests/browser -p no:cacheprovider

# The course's JupyterHub (cvlib.classroom): the proxy from npm (pinned, tools/hub/), then
# `cvlib hub start`, in the foreground (Ctrl-C stops it). As root: one Unix account per student.
COURSE ?= course.toml
hub: venv
	tools/hub/install.sh
	$(BIN)/cvlib hub start --course $(COURSE)

# A class on the hub, end to end (needs root, as in CI): 20 students through the REST API, one
# in Chromium, hand-ins, collection, sandboxed grading, return; measurements in bench/HUB.md.
test-hub: venv
	tools/hub/install.sh --chromium
	$(TEST_ENV) $(BIN)/python -m pytest tests/hub -p no:cacheprovider

site: venv
	$(TEST_ENV) $(BIN)/python tools/build_site.py

doctor: venv
	$(BIN)/cvlib doctor

coverage: venv
	$(BIN)/cvlib coverage

exercises: venv
	$(BIN)/cvlib generate

NB ?= book/*.ipynb solutions/*.ipynb
notebooks: venv
	$(TEST_ENV) $(BIN)/cvlib run-notebooks $(NB)

bench: venv
	$(TEST_ENV) $(BIN)/python -m bench

# Mutants of the SOLUTION blocks against the hidden tests (2 workers, <= 30 mutants per exercise,
# seeded): writes tests/exercises/MUTATION.md. About 20 min on 2 cores.
mutation: venv
	$(TEST_ENV) $(BIN)/python tools/mutate.py --cap 30 --jobs 2

# The corpus of class-style wrong answers and right answers written differently
# (tools/wrong_answers/chNN.toml), graded by the sandboxed grader and self-checked: writes
# tests/exercises/WRONG_ANSWERS.md. A few variants per chapter are in make test.
wrong-answers: venv
	$(TEST_ENV) $(BIN)/python tools/wrong_answers.py --jobs 2

clean:
	rm -rf $(CACHE) .pytest_cache .hypothesis build *.egg-info
