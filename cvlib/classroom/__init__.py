"""The course on a JupyterHub: hand-ins from the student's server, collection, grading, return.

Students (in their hub server; this part ships in the student release)::

    cvlib.submit("2")         # in an exercise notebook: hand in ch02.py
    cvlib submit 2 3          # in a terminal: hand in ch02.py and ch03.py
    cvlib.feedback()          # the returned feedback.md, shown in the notebook

Instructors (on the hub's machine, see the README's "Instructors" section)::

    cvlib hub start --course course.toml      # the hub for the class (make hub)
    cvlib hub collect OUT                     # latest hand-in of each student, batch layout
    cvlib hub return GRADED                   # each student's feedback.md into their home
    cvlib hub stop | cvlib hub remove-users

Modules: :mod:`.course` (the course file: class list, instructors, due dates), :mod:`.exchange`
(the hand-in store: time stamps, lateness, latest per student, returned feedback),
:mod:`.client` (the student's side), :mod:`.service` (the hub service that receives hand-ins
and knows who sends them), :mod:`.hub` (users, homes, the student environment, the hub's
processes), ``jupyterhub_config.py`` (the hub's configuration, generated from the course file).
"""
from __future__ import annotations


def submit(*chapters, folder=None):
    """Hand in chapter files (``submit("2")`` hands in ``ch02.py``); see :func:`.client.submit`."""
    from .client import submit as _submit
    return _submit(*chapters, folder=folder)


def feedback():
    """The feedback the instructor returned (Markdown in a notebook); see :func:`.client.feedback`."""
    from .client import feedback as _feedback
    return _feedback()
