"""`cvlib release`: the student bundle is complete and holds no solution and no hidden test."""
import json
import re
import shutil
from pathlib import Path

import pytest

from cvlib import exercises
from cvlib.grading import release

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def bundle(tmp_path_factory):
    out = tmp_path_factory.mktemp("release") / "bundle"
    problems = release.release(out, mode="quick")  # builds, scans, runs tests and notebooks
    return out, problems


def test_the_release_verifies_cleanly(bundle):
    out, problems = bundle
    assert problems == []


def test_the_bundle_has_what_students_need_and_nothing_of_the_instructors(bundle):
    out, _ = bundle
    for needed in ("README.md", "Makefile", "environment.txt", "pyproject.toml",
                   "book/index.ipynb", "exercises/ch02.py", "exercises/ch02.ipynb",
                   "cvlib/checks/ch02.py", "tests/test_book_registry.py"):
        assert (out / needed).is_file(), needed
    for absent in ("solutions", "tests/exercises", "tests/grading", "cvlib/grading",
                   "tests/test_exercise_machinery.py", "CONTRIBUTING.md"):
        assert not (out / absent).exists(), absent
    assert not list(out.rglob("__pycache__"))


def test_the_readme_commands_are_makefile_targets(bundle):
    out, _ = bundle
    readme = (out / "README.md").read_text()
    targets = set(re.findall(r"^([a-z-]+):", (out / "Makefile").read_text(), re.M))
    assert {"lab", "test"} <= set(re.findall(r"\bmake ([a-z-]+)", readme)) <= targets
    assert "cvlib.check(" in readme and "exercises/chNN.py" in readme


def test_every_solution_line_would_be_caught(bundle, tmp_path):
    out, _ = bundle
    copy = tmp_path / "copy"
    shutil.copytree(out, copy)
    secret = sorted(line for line, src in release.secret_lines().items()
                    if src == "solutions/ch02.py")[0]
    with open(copy / "cvlib" / "geometry.py", "a") as fh:
        fh.write(f"\n# {secret}\n")  # even inside a comment
    hidden = sorted(line for line, src in release.secret_lines().items()
                    if src == "tests/exercises/test_ch02.py")[0]
    nb = json.loads((copy / "exercises" / "ch02.ipynb").read_text())
    nb["cells"][1]["source"] += "\n" + hidden
    (copy / "exercises" / "ch02.ipynb").write_text(json.dumps(nb))
    (copy / "tests" / "exercises").mkdir()
    found = release.verify(copy, mode="none")
    assert any(p.startswith("cvlib/geometry.py: text from solutions/ch02.py") for p in found)
    assert any(p.startswith("exercises/ch02.ipynb: a line from tests/exercises/test_ch02.py")
               for p in found)
    assert "tests/exercises is in the bundle" in found


def test_secrets_leave_out_what_public_files_share():
    secrets = release.secret_lines()
    assert "import numpy as np" not in secrets
    assert "for _ in range(n_iter):" not in secrets  # an idiom the library uses too
    assert "from __future__ import annotations" not in secrets
    assert any(src.startswith("solutions/") for src in secrets.values())
    assert any(src.startswith("tests/exercises/") for src in secrets.values())


def test_the_student_makefile_drops_maintainer_targets():
    text = release.student_makefile((ROOT / "Makefile").read_text())
    assert "solutions" not in text and "cvlib generate" not in text
    for kept in ("lab:", "test:", "venv:", "doctor:"):
        assert kept in text
    assert not re.search(r"^(exercises|bench|notebooks):", text, re.M)


def test_a_non_empty_folder_is_refused(tmp_path):
    (tmp_path / "x").write_text("keep me")
    with pytest.raises(ValueError, match="not empty"):
        release.build(tmp_path)
    assert (tmp_path / "x").read_text() == "keep me"


def test_instructor_commands_explain_themselves_in_the_bundle(bundle, tmp_path):
    import subprocess
    import sys
    out, _ = bundle
    env = release._env(out, tmp_path)
    run = subprocess.run([sys.executable, "-m", "cvlib", "grade", "exercises", "--out", "x"],
                         cwd=out, env=env, capture_output=True, text=True, timeout=120)
    assert run.returncode == 2 and "instructor's command" in run.stderr
    assert not (out / "x").exists()
