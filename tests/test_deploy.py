"""What can be checked of the Zero to JupyterHub path (deploy/) without a cluster: the Helm
values parse, say the same as the one-machine hub's configuration, and agree with the images
and the exchange service they name."""
from __future__ import annotations

import re
from pathlib import Path
from urllib.parse import urlparse

import pytest
import yaml
from traitlets.config import Config

from cvlib.classroom import hub, hubconfig
from cvlib.classroom.course import Course

ROOT = Path(__file__).resolve().parents[1]
DEPLOY = ROOT / "deploy"
if not DEPLOY.is_dir():  # the student release has no deploy/
    pytest.skip("no deploy/ here", allow_module_level=True)


@pytest.fixture(scope="module")
def values():
    return yaml.safe_load((DEPLOY / "config.yaml").read_text())


@pytest.fixture(scope="module")
def one_machine(tmp_path_factory):
    """The configuration `cvlib hub start` gives JupyterHub, for a course like config.yaml's."""
    state = tmp_path_factory.mktemp("state")
    (state / "hub").mkdir()
    (state / "hub" / "admin-token").write_text("x" * 64)
    course = Course(instructors=["teach"], students=["ada", "alan"])
    s = hub.make_settings(course, state, port=18000)
    c = Config()
    hubconfig.configure(c, s)
    return c


@pytest.mark.filterwarnings("ignore:.*getdefaultlocale:DeprecationWarning")  # nativeauthenticator
def test_same_logins_and_roles_as_on_one_machine(values, one_machine):
    c, cfg = one_machine, values["hub"]["config"]
    assert cfg["JupyterHub"]["authenticator_class"] == c.JupyterHub.authenticator_class
    assert cfg["NativeAuthenticator"] == dict(c.NativeAuthenticator)
    assert cfg["Authenticator"]["username_pattern"] == c.Authenticator.username_pattern
    assert cfg["Authenticator"]["allow_existing_users"] == c.Authenticator.allow_existing_users
    user_role = next(r for r in c.JupyterHub.load_roles if r["name"] == "user")
    assert values["hub"]["loadRoles"]["user"]["scopes"] == user_role["scopes"]
    k8s = Config()
    exec(values["hub"]["extraConfig"]["cvlib"], {"c": k8s})
    assert k8s.Spawner.server_token_scopes == c.Spawner.server_token_scopes
    assert k8s.JupyterHub.template_paths == c.JupyterHub.template_paths
    assert values["singleuser"]["defaultUrl"] == c.Spawner.default_url == hub.FRONT_PAGE


def test_the_course_file_matches_the_class_list(values):
    course = Course.from_text(values["hub"]["extraFiles"]["course"]["stringData"])
    auth = values["hub"]["config"]["Authenticator"]
    assert set(auth["admin_users"]) == set(course.instructors)
    assert set(auth["allowed_users"]) == set(course.students) | set(course.instructors)


def test_the_exchange_service_is_reachable_as_configured(values):
    svc = values["hub"]["services"][hub.SERVICE]
    port = urlparse(svc["url"]).port
    student_url = urlparse(values["singleuser"]["extraEnv"]["CVLIB_EXCHANGE_URL"])
    assert student_url.port == port and student_url.path == f"/services/{hub.SERVICE}/"
    assert [p["port"] for p in values["hub"]["service"]["extraPorts"]] == [port]
    assert values["hub"]["networkPolicy"]["ingress"][0]["ports"] == [{"port": port}]
    assert svc["command"][-1] == "cvlib.classroom.service"
    assert (ROOT / "cvlib" / "classroom" / "service.py").is_file()
    # the store lies on the hub's volume, which the chart mounts at /srv/jupyterhub
    assert svc["environment"]["CVLIB_STORE"].startswith("/srv/jupyterhub/")
    assert svc["environment"]["CVLIB_COURSE"] == values["hub"]["extraFiles"]["course"]["mountPath"]
    hub_image = (DEPLOY / "hub.Dockerfile").read_text()
    assert f"COPY release/cvlib {svc['environment']['PYTHONPATH']}/cvlib" in hub_image


def test_the_images_are_built_from_the_pins(values):
    pins = dict(line.split("==") for line in (ROOT / "environment.txt").read_text().splitlines()
                if "==" in line and not line.startswith("#"))
    hub_image = (DEPLOY / "hub.Dockerfile").read_text()
    auth = re.search(r"jupyterhub-nativeauthenticator==(\S+)", hub_image).group(1)
    assert auth == pins["jupyterhub-nativeauthenticator"]
    single = (DEPLOY / "singleuser.Dockerfile").read_text()
    assert "-r /tmp/environment.txt" in single and "COPY release/ /opt/course/" in single
    assert "/opt/course" in values["singleuser"]["lifecycleHooks"]["postStart"]["exec"]["command"][-1]
    build = (DEPLOY / "build.sh").read_text()
    assert "environment.txt" in build and 'release "$OUT/release"' in build
