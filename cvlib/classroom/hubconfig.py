"""JupyterHub's configuration for the course, from the settings ``cvlib hub start`` wrote.

The hub's ``jupyterhub_config.py`` is two lines that call :func:`configure`. What it sets:

* everything on loopback: the proxy's public side on ``127.0.0.1:PORT`` (``[hub] ip`` to
  change), the hub, the proxy's API and the exchange service on free ports next to it;
* **logins**: NativeAuthenticator. A student signs up at ``/hub/signup`` with a password of
  their own (at least 8 characters, not a common one); names on the class list are approved
  at once, anyone else waits for an instructor at ``/hub/authorize``; 5 wrong passwords block
  a name for 10 minutes. Instructors are the hub's admins;
* **servers**: as root, each user's own Unix account (see :mod:`.hub`), JupyterLab from the
  students' environment, opening on ``course/book/index.ipynb``; not root, the hub's own user;
* **roles**: users may reach the exchange service (so their servers can hand in); a
  ``cvlib-admin`` service token (``STATE/hub/admin-token``) manages users and servers for the
  instructor's commands and the tests.
"""
from __future__ import annotations

import asyncio
import json
import sys
import os
from pathlib import Path

from . import hub


_PORTS: dict = {}  # port -> the spawner holding it, for servers started by this hub


def spawner_classes():
    from jupyterhub.spawner import LocalProcessSpawner, SimpleLocalProcessSpawner
    from jupyterhub.utils import random_port

    class DistinctPorts:
        """A port no other server of this hub holds. JupyterHub's own pick (a free port at the
        time) can hand two servers spawning at once the same port: measured here, 2 of 21."""

        async def start(self):
            self.port = next(p for p in iter(random_port, None) if p not in _PORTS)
            _PORTS[self.port] = self
            try:
                return await super().start()
            except BaseException:
                _PORTS.pop(self.port, None)
                raise

        async def stop(self, now=False):
            try:
                return await super().stop(now=now)
            finally:
                if _PORTS.get(self.port) is self:
                    del _PORTS[self.port]

    class CourseSpawner(DistinctPorts, LocalProcessSpawner):
        """One Unix account per user; the hook has made it and its home."""

    class SharedAccountSpawner(DistinctPorts, SimpleLocalProcessSpawner):
        """Not root: every server runs as the hub's user, in STATE/homes/NAME."""

    return CourseSpawner, SharedAccountSpawner


def configure(c, settings: dict | None = None) -> None:
    if settings is None:
        with open(os.environ["CVLIB_HUB_SETTINGS"]) as fh:
            settings = json.load(fh)
    s = settings
    import nativeauthenticator

    state = Path(s["state"]) / "hub"
    course = s["course"]
    c.JupyterHub.ip = s["ip"]
    c.JupyterHub.port = s["port"]
    c.JupyterHub.hub_ip = "127.0.0.1"
    c.JupyterHub.hub_port = s["hub_port"]
    c.ConfigurableHTTPProxy.command = [s["proxy"]]
    c.ConfigurableHTTPProxy.api_url = f"http://127.0.0.1:{s['proxy_api_port']}"
    c.ConfigurableHTTPProxy.pid_file = str(state / "proxy.pid")
    c.JupyterHub.db_url = f"sqlite:///{state / 'jupyterhub.sqlite'}"
    c.JupyterHub.cookie_secret_file = str(state / "cookie_secret")
    c.JupyterHub.pid_file = str(state / "jupyterhub.pid")
    c.JupyterHub.log_level = "INFO"
    c.JupyterHub.template_vars = {"announcement_login": course["name"]}
    if course["hub"].get("ssl_cert"):
        c.JupyterHub.ssl_cert = course["hub"]["ssl_cert"]
        c.JupyterHub.ssl_key = course["hub"]["ssl_key"]

    c.JupyterHub.authenticator_class = "nativeauthenticator.NativeAuthenticator"
    c.JupyterHub.template_paths = [str(Path(nativeauthenticator.__file__).parent / "templates")]
    c.NativeAuthenticator.open_signup = False
    c.NativeAuthenticator.minimum_password_length = 8
    c.NativeAuthenticator.check_common_password = True
    c.NativeAuthenticator.allowed_failed_logins = 5
    c.NativeAuthenticator.seconds_before_next_try = 600
    c.Authenticator.admin_users = set(course["instructors"])
    c.Authenticator.allowed_users = set(course["students"]) | set(course["instructors"])
    c.Authenticator.allow_existing_users = True   # users the instructor adds in the admin page
    c.Authenticator.username_pattern = hub.USERNAME.pattern

    course_spawner, shared_spawner = spawner_classes()
    env_bin = Path(s["env"]) / "bin"
    if s["root"]:
        c.JupyterHub.spawner_class = course_spawner
    else:
        c.JupyterHub.spawner_class = shared_spawner
        c.SimpleLocalProcessSpawner.home_dir_template = str(Path(s["home_root"]) / "{username}")
    c.Spawner.cmd = [str(env_bin / "python"), "-m", "jupyterhub.singleuser"]
    # Lab's terminals run a plain bash: a login shell would reset PATH (Debian's /etc/profile)
    c.Spawner.args = ["--ServerApp.terminals_enabled=True",
                      "--ServerApp.terminado_settings=shell_command=/bin/bash"]
    c.Spawner.notebook_dir = "~"
    c.Spawner.default_url = s["front_page"]
    c.Spawner.environment = {
        "PATH": f"{env_bin}:/usr/local/bin:/usr/bin:/bin",
        "CVLIB_EXCHANGE_URL": f"http://127.0.0.1:{s['service_port']}/services/{hub.SERVICE}/",
        "PYDEVD_DISABLE_FILE_VALIDATION": "1",
        "PYTHONDONTWRITEBYTECODE": "1",
    }
    c.Spawner.start_timeout = 180
    c.Spawner.http_timeout = 180
    # accounts and homes are made in a thread: copying the release must not stall the hub
    c.Spawner.pre_spawn_hook = lambda spawner: asyncio.to_thread(hub.prepare_home,
                                                                 spawner.user.name, s)
    service_access = f"access:services!service={hub.SERVICE}"
    c.Spawner.server_token_scopes = ["users:activity!user", "access:servers!user",
                                     service_access]

    c.JupyterHub.services = [
        {"name": hub.SERVICE, "url": f"http://127.0.0.1:{s['service_port']}",
         "command": [sys.executable, "-m",
                     "cvlib.classroom.service"],
         "environment": {"CVLIB_HUB_SETTINGS": os.environ["CVLIB_HUB_SETTINGS"]}
         if "CVLIB_HUB_SETTINGS" in os.environ else {},
         "display": False},
        {"name": "cvlib-admin", "api_token": (state / "admin-token").read_text().strip()},
    ]
    c.JupyterHub.load_roles = [
        {"name": "user", "scopes": ["self", service_access]},
        {"name": "cvlib-admin", "services": ["cvlib-admin"],
         "scopes": ["admin:users", "admin:servers", "tokens", "list:users", "read:users",
                    "access:servers", service_access]},
    ]
