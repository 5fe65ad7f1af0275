"""A student's server through the hub, as a program sees it: contents, kernels, terminals.

Everything goes through the hub's proxy (``http://127.0.0.1:PORT/user/NAME/...``) with the
student's own hub token, exactly the way Lab in the student's browser reaches the server.
"""
from __future__ import annotations

import json
import time
import urllib.error
import urllib.request
import uuid

import websocket  # websocket-client, already in environment.txt (jupyter's dependency)


def _recv(ws, deadline: float, what: str):
    """The next text message; control frames (the server's pings) count against `deadline`."""
    while True:
        left = deadline - time.monotonic()
        if left <= 0:
            raise TimeoutError(what)
        ws.settimeout(left)
        opcode, frame = ws.recv_data_frame(True)
        if opcode == websocket.ABNF.OPCODE_TEXT:
            return frame.data.decode()
        if opcode == websocket.ABNF.OPCODE_CLOSE:
            raise ConnectionError(f"{what}: the server closed the connection")


class Server:
    def __init__(self, base: str, name: str, token: str):
        self.base, self.name, self.token = base.rstrip("/"), name, token
        self.prefix = f"{self.base}/user/{name}"

    def call(self, path: str, method: str = "GET", body=None, timeout: float = 30,
             token: str | None = None):
        data = None if body is None else json.dumps(body).encode()
        req = urllib.request.Request(f"{self.prefix}/{path}", data=data, method=method,
                                     headers={"Authorization": f"token {token or self.token}",
                                              "Content-Type": "application/json"})
        with urllib.request.urlopen(req, timeout=timeout) as resp:
            raw = resp.read()
        return json.loads(raw) if raw else None

    def status(self, path: str, token: str | None = None) -> int:
        """The HTTP status of a GET (redirects not followed)."""
        class NoRedirect(urllib.request.HTTPRedirectHandler):
            def redirect_request(self, *a, **k):
                return None
        opener = urllib.request.build_opener(NoRedirect)
        req = urllib.request.Request(f"{self.prefix}/{path}",
                                     headers={"Authorization": f"token {token or self.token}"})
        try:
            with opener.open(req, timeout=30) as resp:
                return resp.status
        except urllib.error.HTTPError as exc:
            return exc.code

    # --- files -------------------------------------------------------------------------
    def put_text(self, path: str, text: str) -> None:
        self.call(f"api/contents/{path}", "PUT",
                  {"type": "file", "format": "text", "content": text})

    def get_text(self, path: str) -> str:
        return self.call(f"api/contents/{path}?type=file&format=text")["content"]

    # --- kernels -----------------------------------------------------------------------
    def start_kernel(self, path: str | None = None) -> str:
        body = {"name": "python3"}
        if path:  # a session: the kernel runs in the notebook's folder, as Lab starts it
            sess = self.call("api/sessions", "POST", {"path": path, "type": "notebook",
                                                      "name": path.split("/")[-1],
                                                      "kernel": body})
            return sess["kernel"]["id"]
        return self.call("api/kernels", "POST", body)["id"]

    def execute(self, kernel_id: str, code: str, timeout: float = 120) -> dict:
        """Run `code`; returns {"stdout", "stderr", "result", "error", "status"}."""
        ws_url = self.prefix.replace("http://", "ws://") + f"/api/kernels/{kernel_id}/channels"
        ws = websocket.create_connection(ws_url, timeout=timeout,
                                         header=[f"Authorization: token {self.token}"])
        msg_id = uuid.uuid4().hex
        ws.send(json.dumps({
            "header": {"msg_id": msg_id, "username": self.name, "session": uuid.uuid4().hex,
                       "msg_type": "execute_request", "version": "5.3", "date": ""},
            "parent_header": {}, "metadata": {}, "channel": "shell",
            "content": {"code": code, "silent": False, "store_history": False,
                        "user_expressions": {}, "allow_stdin": False, "stop_on_error": True}}))
        out = {"stdout": "", "stderr": "", "result": "", "error": None, "status": None}
        deadline, idle, replied = time.monotonic() + timeout, False, False
        try:
            while not (idle and replied):
                msg = json.loads(_recv(ws, deadline, f"{self.name}: no reply to {code[:60]!r} "
                                                     f"in {timeout} s"))
                if msg.get("parent_header", {}).get("msg_id") != msg_id:
                    continue
                kind, content = msg["msg_type"], msg["content"]
                if kind == "stream":
                    out[content["name"]] += content["text"]
                elif kind in ("execute_result", "display_data"):
                    out["result"] += content["data"].get("text/plain", "")
                elif kind == "error":
                    out["error"] = f"{content['ename']}: {content['evalue']}"
                elif kind == "status" and content["execution_state"] == "idle":
                    idle = True
                elif kind == "execute_reply":
                    out["status"], replied = content["status"], True
        finally:
            ws.close()
        return out

    # --- terminals ---------------------------------------------------------------------
    def terminal(self, command: str, expect: str, timeout: float = 60) -> str:
        """Type `command` in a new Lab terminal; return its screen once `expect` shows."""
        name = self.call("api/terminals", "POST")["name"]
        ws_url = self.prefix.replace("http://", "ws://") + f"/terminals/websocket/{name}"
        ws = websocket.create_connection(ws_url, timeout=timeout,
                                         header=[f"Authorization: token {self.token}"])
        screen, deadline = "", time.monotonic() + timeout
        try:
            ws.send(json.dumps(["stdin", command + "\r"]))
            while expect not in screen:
                msg = json.loads(_recv(ws, deadline, f"{self.name}: terminal showed "
                                                     f"{screen[-800:]!r}"))
                if msg[0] == "stdout":
                    screen += msg[1]
        finally:
            ws.close()
            self.call(f"api/terminals/{name}", "DELETE")
        return screen
