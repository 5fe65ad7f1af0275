"""The command line: doctor, coverage, where, generate --check, and python -m cvlib."""
import subprocess
import sys

import pytest

from cvlib import cli, doctor


def test_doctor_reports_the_test_environment_clean(capsys):
    # make test runs in the .venv built from environment.txt: it must match exactly
    assert doctor.diagnose() == []
    assert cli.main(["doctor"]) == 0
    assert "matches environment.txt" in capsys.readouterr().out


def test_doctor_names_each_difference(tmp_path, capsys):
    env = tmp_path / "environment.txt"
    env.write_text("# a comment\nnumpy==0.0.1\nno-such-package==1.0\n")
    problems = doctor.diagnose(env)
    assert any(p.startswith("differs   numpy: installed") for p in problems)
    assert "missing   no-such-package==1.0" in problems
    assert any(p.startswith("extra     scipy==") for p in problems)
    assert cli.main(["doctor", "--environment", str(env)]) == 1
    assert "difference(s) from environment.txt" in capsys.readouterr().out


def test_doctor_rejects_a_pin_that_is_not_exact(tmp_path):
    env = tmp_path / "environment.txt"
    env.write_text("numpy>=2\n")
    with pytest.raises(ValueError, match=r"environment.txt:1: not an exact pin"):
        doctor.read_pins(env)


def test_coverage_and_where(capsys):
    assert cli.main(["coverage"]) == 0
    out = capsys.readouterr().out
    assert out.splitlines()[0].split() == ["chapter", "sections", "figures", "tables",
                                           "algorithms", "exercises"]
    assert cli.main(["coverage", "--chapter", "1", "--strict"]) == 0
    assert cli.main(["where", "fig-1.1"]) == 0
    assert "book/ch01_computer_vision.ipynb" in capsys.readouterr().out
    assert cli.main(["where", "fig-9.9"]) == 2
    assert "unknown item" in capsys.readouterr().err


def test_python_dash_m_cvlib_is_the_same_command():
    proc = subprocess.run([sys.executable, "-m", "cvlib", "--help"], capture_output=True,
                          text=True, timeout=60)
    assert proc.returncode == 0
    for command in ("doctor", "coverage", "where", "generate", "run-notebooks", "grade", "release"):
        assert command in proc.stdout
    assert cli.main([]) == 2  # no command: help, and a usage exit status
