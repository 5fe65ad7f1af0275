"""`cvlib gradescope`: the autograder zip runs in a Gradescope-shaped folder layout."""
import json
import os
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

from cvlib.grading import gradescope

ROOT = Path(__file__).resolve().parents[2]

CONFIG = """[assignment]
name = "Chapter 2"
exercises = ["2.1", "2.7"]
due = 2026-12-20T23:59:00Z

[points]
"2.1" = 6
"2.7" = 4

[late]
per_day = 0.25
"""


@pytest.fixture(scope="module")
def autograder(tmp_path_factory):
    """The zip unpacked where Gradescope puts it, with a temporary folder for /autograder."""
    tmp = tmp_path_factory.mktemp("gs")
    (tmp / "a.toml").write_text(CONFIG)
    run = subprocess.run([sys.executable, "-m", "cvlib", "gradescope", "--out",
                          tmp / "autograder.zip", "--config", tmp / "a.toml"],
                         capture_output=True, text=True, timeout=300, cwd=ROOT)
    assert run.returncode == 0, run.stderr
    ag = tmp / "autograder"
    with zipfile.ZipFile(tmp / "autograder.zip") as zf:
        names = zf.namelist()
        zf.extractall(ag / "source")  # as Gradescope does, then it copies run_autograder up
        modes = {i.filename: i.external_attr >> 16 for i in zf.infolist()}
    shutil.copy(ag / "source" / "run_autograder", ag / "run_autograder")
    return ag, names, modes


def _run(ag: Path, files: dict, created_at="2026-12-20T12:00:00Z"):
    for sub in ("submission", "results"):
        shutil.rmtree(ag / sub, ignore_errors=True)
    (ag / "submission").mkdir()
    for name, text in files.items():
        (ag / "submission" / name).write_text(text)
    (ag / "submission_metadata.json").write_text(json.dumps({"created_at": created_at}))
    env = dict(os.environ, AUTOGRADER=str(ag), CVLIB_PYTHON=sys.executable)
    done = subprocess.run(["bash", ag / "run_autograder"], env=env,
                          capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr
    return json.loads((ag / "results" / "results.json").read_text())


def test_the_zip_has_the_scripts_at_its_top_and_no_solutions(autograder):
    _, names, modes = autograder
    assert {"setup.sh", "run_autograder", "assignment.toml", "tests/exercises/test_ch02.py",
            "cvlib/grading/grade.py", "environment.txt", "pyproject.toml"} <= set(names)
    assert not [n for n in names if n.startswith("solutions") or "__pycache__" in n]
    assert modes["run_autograder"] & 0o111 and modes["setup.sh"] & 0o111
    check = subprocess.run(["bash", "-n", "/dev/stdin"], input=gradescope.SETUP, text=True)
    assert check.returncode == 0


def test_run_autograder_grades_a_submission_with_the_assignments_points(autograder):
    ag, _, _ = autograder
    r = _run(ag, {"ch02.py": (ROOT / "solutions" / "ch02.py").read_text()})
    assert {t["number"] for t in r["tests"]} == {"2.1", "2.7"}
    assert r["score"] == 10 and sum(t["max_score"] for t in r["tests"]) == pytest.approx(10)
    assert r["extra_data"]["isolation"] in ("full", "userns")


def test_a_late_renamed_submission_is_graded_with_its_penalty(autograder):
    ag, _, _ = autograder
    r = _run(ag, {"ch02 (1).py": (ROOT / "solutions" / "ch02.py").read_text()},
             created_at="2026-12-22T08:00:00Z")  # 32 h late: 2 days at 25 %
    assert r["score"] == 5
    assert "ch02 (1).py was graded as ch02.py" in r["output"] and "hours late" in r["output"]


def test_a_grader_failure_still_writes_a_result(autograder, monkeypatch):
    ag, _, _ = autograder
    monkeypatch.setenv("CVLIB_PYTHON", "/bin/false")
    shutil.rmtree(ag / "results", ignore_errors=True)
    env = dict(os.environ, AUTOGRADER=str(ag))
    subprocess.run(["bash", ag / "run_autograder"], env=env, timeout=60, check=True)
    r = json.loads((ag / "results" / "results.json").read_text())
    assert r["score"] == 0 and "could not grade this submission" in r["output"]
