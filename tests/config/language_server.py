"""A minimal Language Server Protocol client over stdio, to ask a real YAML language server what
an editor would show: the diagnostics of a file, the completions and the hover at a position."""

from __future__ import annotations

import json
import queue
import subprocess
import threading
import time
from pathlib import Path
from typing import Any

SETTINGS = {"validate": True, "completion": True, "hover": True, "schemaStore": {"enable": False}}
TIMEOUT = 60.0  # [s] for one answer of the server


class LanguageServer:
    """A language server process spoken to over its stdin/stdout; `close()` ends it."""

    def __init__(self, command: list[str], root: Path) -> None:
        self.process = subprocess.Popen(
            command, stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL
        )
        self.answers: queue.Queue[dict[str, Any]] = queue.Queue()
        self.diagnostics: dict[str, list[dict[str, Any]]] = {}
        self.next_id = 0
        threading.Thread(target=self._read_all, daemon=True).start()
        capabilities = {"workspace": {"configuration": True}}
        self.request(
            "initialize",
            {"processId": None, "rootUri": root.as_uri(), "capabilities": capabilities},
        )
        self.notify("initialized", {})
        self.notify("workspace/didChangeConfiguration", {"settings": {"yaml": SETTINGS}})

    def _send(self, message: dict[str, Any]) -> None:
        body = json.dumps({"jsonrpc": "2.0", **message}).encode()
        assert self.process.stdin is not None
        self.process.stdin.write(b"Content-Length: %d\r\n\r\n" % len(body) + body)
        self.process.stdin.flush()

    def _read_one(self) -> dict[str, Any] | None:
        assert self.process.stdout is not None
        length = 0
        while line := self.process.stdout.readline():
            if line in (b"\r\n", b"\n"):
                return json.loads(self.process.stdout.read(length))
            name, _, value = line.decode().partition(":")
            length = int(value) if name.strip().lower() == "content-length" else length
        return None

    def _read_all(self) -> None:
        while (message := self._read_one()) is not None:
            if "method" in message and "id" in message:  # the server asks for the settings
                items = message.get("params", {}).get("items", [])
                self._send({"id": message["id"], "result": [SETTINGS] * len(items)})
            elif message.get("method") == "textDocument/publishDiagnostics":
                self.diagnostics[message["params"]["uri"]] = message["params"]["diagnostics"]
            elif "id" in message:
                self.answers.put(message)

    def request(self, method: str, params: dict[str, Any]) -> Any:
        """The server's result for one request."""
        self.next_id += 1
        self._send({"id": self.next_id, "method": method, "params": params})
        while (answer := self.answers.get(timeout=TIMEOUT))["id"] != self.next_id:
            pass
        return answer.get("result")

    def notify(self, method: str, params: dict[str, Any]) -> None:
        self._send({"method": method, "params": params})

    def open(self, path: Path) -> list[dict[str, Any]]:
        """Open `path` as an editor does; its diagnostics once the server has published them."""
        uri = path.resolve().as_uri()
        document = {"uri": uri, "languageId": "yaml", "version": 1, "text": path.read_text()}
        self.notify("textDocument/didOpen", {"textDocument": document})
        deadline = time.monotonic() + TIMEOUT
        while uri not in self.diagnostics and time.monotonic() < deadline:
            time.sleep(0.05)
        return self.diagnostics[uri]

    def at(self, method: str, path: Path, line: int, character: int) -> Any:
        """A position request (textDocument/completion, /hover) at 0-based line and character."""
        where = {"line": line, "character": character}
        return self.request(
            method, {"textDocument": {"uri": path.resolve().as_uri()}, "position": where}
        )

    def close(self) -> None:
        self.process.kill()
        self.process.wait()
