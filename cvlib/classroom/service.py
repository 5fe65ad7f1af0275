"""The exchange service: a JupyterHub-managed service that receives hand-ins.

The hub starts it (``c.JupyterHub.services``, see ``jupyterhub_config.py``) and it listens on
loopback behind the hub's proxy at ``/services/cvlib-exchange/``. Every request carries a hub
token (the student server's ``$JUPYTERHUB_API_TOKEN``); the service asks the hub whose it is,
so a student can hand in only as themselves, and it stamps the time with its own clock.

    POST api/handin    {"files": {"ch02.py": "text"}}  -> the receipt (time, sha256, late)
    GET  api/handins                                    -> your hand-ins, oldest first
    GET  api/feedback                                   -> your returned feedback files
    GET  api/health                                     -> {"ok": true} (no token needed)

Run as ``python -m cvlib.classroom.service`` by the hub, with ``CVLIB_HUB_SETTINGS`` naming the
settings file that ``cvlib hub start`` wrote (the store's folder and the course), or, where no
``cvlib hub start`` ran (Zero to JupyterHub, deploy/), with ``CVLIB_COURSE`` (a course file),
``CVLIB_STORE`` (the store's folder) and ``CVLIB_EXCHANGE_BIND`` (the address to listen on,
e.g. the pod's ``0.0.0.0``; by default the host of the service's URL).
"""
from __future__ import annotations

import json
import os
import sys
from urllib.parse import urlparse

from .course import Course
from .exchange import HandinError, Store

MAX_BODY = 16 * 1_000_000


def make_app(store: Store, prefix: str):
    from jupyterhub.services.auth import HubAuth, HubAuthenticated
    from tornado import web

    auth = HubAuth(api_token=os.environ["JUPYTERHUB_API_TOKEN"], cache_max_age=60)

    class Base(HubAuthenticated, web.RequestHandler):
        hub_auth = auth

        def write_error(self, status_code, **kwargs):
            exc = kwargs.get("exc_info", (None, None))[1]
            message = exc.log_message if isinstance(exc, web.HTTPError) and exc.log_message \
                else self._reason
            self.finish({"error": message})

        def student(self) -> str:
            user = self.current_user
            if not user or user.get("kind", "user") != "user":
                raise web.HTTPError(403, "hand-ins come from a user's server")
            return user["name"]

    class Handin(Base):
        @web.authenticated
        def post(self):
            name = self.student()
            if len(self.request.body) > MAX_BODY:
                raise web.HTTPError(413, "hand-in too large")
            try:
                body = json.loads(self.request.body)
                files = {str(k): v.encode("utf-8", errors="surrogateescape")
                         for k, v in dict(body["files"]).items() if isinstance(v, str)}
                if len(files) != len(body["files"]):
                    raise HandinError("file contents must be text")
                meta = store.record(name, files)
            except HandinError as exc:
                raise web.HTTPError(400, str(exc)) from None
            except (ValueError, KeyError, TypeError, AttributeError):
                raise web.HTTPError(400, 'expected {"files": {"chNN.py": "text"}}') from None
            self.log_handin(name, meta)
            self.finish(meta)

        def log_handin(self, name, meta):
            print(f"cvlib-exchange: {name} handed in {', '.join(meta['files'])} at "
                  f"{meta['time']}" + (f" (late: {', '.join(meta['late'])})"
                                       if meta["late"] else ""), flush=True)

    class Handins(Base):
        @web.authenticated
        def get(self):
            self.set_header("Content-Type", "application/json")
            self.finish(json.dumps(store.history(self.student())))

    class Feedback(Base):
        @web.authenticated
        def get(self):
            files = store.feedback(self.student())
            self.finish({n: d.decode("utf-8", errors="replace") for n, d in files.items()})

    class Health(web.RequestHandler):
        def get(self):
            self.finish({"ok": True})

    return web.Application([
        (prefix + "api/handin", Handin),
        (prefix + "api/handins", Handins),
        (prefix + "api/feedback", Feedback),
        (prefix + "api/health", Health),
    ], max_body_size=MAX_BODY)


def main() -> None:
    import asyncio
    if "CVLIB_HUB_SETTINGS" in os.environ:
        with open(os.environ["CVLIB_HUB_SETTINGS"]) as fh:
            settings = json.load(fh)
        store = Store(settings["store"], Course.from_json(settings["course"]))
    else:
        store = Store(os.environ["CVLIB_STORE"], Course.load(os.environ["CVLIB_COURSE"]))
    prefix = os.environ.get("JUPYTERHUB_SERVICE_PREFIX", "/services/cvlib-exchange/")
    url = urlparse(os.environ["JUPYTERHUB_SERVICE_URL"])
    address = os.environ.get("CVLIB_EXCHANGE_BIND", url.hostname)
    os.umask(0o027)  # hand-ins readable by the instructors' group, never by students
    app = make_app(store, prefix)
    app.listen(url.port, address=address)
    print(f"cvlib-exchange: store {store.root}, listening on {address}:{url.port}", flush=True)
    asyncio.get_event_loop_policy().get_event_loop().run_forever()


if __name__ == "__main__":
    sys.exit(main())
