"""The server survives what a client or a user can throw at it: requests before initialize,
malformed JSON-RPC (bad headers, bodies that are not JSON or not objects), unknown methods,
bad parameters and a document with 100 000 errors; it exits 0 only after shutdown."""

import json
import queue
import subprocess
import sys
import threading
import time

TIMEOUT_S = 60


class RawClient:
    """Bytes on the server's stdin, framed messages from its stdout: no library between."""

    def __init__(self, aethc):
        self.process = subprocess.Popen(
            [aethc, "lsp"], stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE
        )
        self.messages = queue.Queue()
        threading.Thread(target=self._read, daemon=True).start()
        threading.Thread(target=self.process.stderr.read, daemon=True).start()

    def _read(self):
        out = self.process.stdout
        while True:
            length = None
            while True:
                line = out.readline()
                if not line:
                    return
                line = line.strip()
                if not line:
                    break
                name, _, value = line.partition(b":")
                if name.lower() == b"content-length":
                    length = int(value)
            self.messages.put(json.loads(out.read(length)))

    def raw(self, data):
        self.process.stdin.write(data)
        self.process.stdin.flush()

    def send(self, message):
        body = json.dumps(message).encode()
        self.raw(b"Content-Length: %d\r\n\r\n" % len(body) + body)

    def request(self, id, method, params=None):
        self.send({"jsonrpc": "2.0", "id": id, "method": method, "params": params or {}})

    def notify(self, method, params=None):
        self.send({"jsonrpc": "2.0", "method": method, "params": params or {}})

    def next(self, what=lambda m: True):
        """The next message that `what` accepts; messages before it are dropped."""
        deadline = time.monotonic() + TIMEOUT_S
        while True:
            message = self.messages.get(timeout=max(0.1, deadline - time.monotonic()))
            if what(message):
                return message

    def response(self, id):
        return self.next(lambda m: m.get("id") == id and "method" not in m)

    def error_code(self, id):
        message = self.response(id)
        assert "error" in message, message
        return message["error"]["code"]


def initialize(client):
    client.request(1, "initialize", {"processId": None, "rootUri": None, "capabilities": {}})
    assert "capabilities" in client.response(1)["result"]
    client.notify("initialized")


def test_protocol_abuse(aethc):
    c = RawClient(aethc)
    c.request(100, "textDocument/hover", {})
    assert c.error_code(100) == -32002  # not initialized
    initialize(c)

    body = b'{"jsonrpc": "2.0", "id": 7, "method":'
    c.raw(b"Content-Length: %d\r\n\r\n" % len(body) + body)
    assert c.error_code(None) == -32700
    c.raw(b"Content-Type: application/json\r\n\r\n")  # a header without Content-Length
    assert c.error_code(None) == -32700
    c.raw(b"Content-Length: banana\r\n\r\n")
    assert c.error_code(None) == -32700
    for body in (b"[1, 2, 3]", b"42", b'"text"'):
        c.raw(b"Content-Length: %d\r\n\r\n" % len(body) + body)
        assert c.error_code(None) == -32600
    c.send({"jsonrpc": "2.0", "id": {"not": "an id"}, "method": "shutdown"})
    assert c.error_code(None) == -32600

    c.request(2, "textDocument/unheardOf", {"x": 1})
    assert c.error_code(2) == -32601
    c.notify("$/unheardOfNotification", {"x": 1})
    c.request(3, "textDocument/hover", {"textDocument": {"uri": "file:///nowhere.aeth"},
                                        "position": {"line": 0, "character": 0}})
    assert c.error_code(3) == -32602  # not an open document
    c.request(4, "textDocument/hover", {"textDocument": {"uri": 17}})
    assert c.error_code(4) == -32602
    c.notify("textDocument/didOpen", {"textDocument": {"uri": "file:///tmp/x.aeth"}})  # no text

    # Still in step: a well-formed document is checked and answered.
    c.notify("textDocument/didOpen", {"textDocument": {
        "uri": "file:///tmp/ok.aeth", "languageId": "aeth", "version": 1,
        "text": "strategy coin() -> float {\n    return uniform();\n}\n"}})
    published = c.next(lambda m: m.get("method") == "textDocument/publishDiagnostics"
                       and m["params"]["uri"] == "file:///tmp/ok.aeth")
    assert published["params"]["diagnostics"] == []
    c.request(5, "textDocument/hover", {"textDocument": {"uri": "file:///tmp/ok.aeth"},
                                        "position": {"line": 0, "character": 10}})
    assert "strategy coin" in c.response(5)["result"]["contents"]["value"]

    c.request(6, "shutdown")
    assert c.response(6)["result"] is None
    c.request(8, "textDocument/hover", {})
    assert c.error_code(8) == -32600  # after shutdown
    c.notify("exit")
    assert c.process.wait(TIMEOUT_S) == 0


def test_many_errors(aethc):
    c = RawClient(aethc)
    initialize(c)
    # One error per line ('#' is no token of the language): `aethc check --error-limit 0`
    # reports 100 000 of them.
    text = "".join(f"fn f_{i}() -> float {{ return missing_{i} # 1; }}\n" for i in range(100_000))
    started = time.monotonic()
    c.notify("textDocument/didOpen", {"textDocument": {
        "uri": "file:///tmp/errors.aeth", "languageId": "aeth", "version": 1, "text": text}})
    published = c.next(lambda m: m.get("method") == "textDocument/publishDiagnostics")
    seconds = time.monotonic() - started
    diagnostics = published["params"]["diagnostics"]
    # As `aethc check`: 20 errors, then the note that it stopped.
    assert 1 <= len(diagnostics) <= 21, len(diagnostics)
    assert any("too many errors" in d["message"] for d in diagnostics), diagnostics[-1]
    c.request(2, "textDocument/documentSymbol", {"textDocument": {"uri": "file:///tmp/errors.aeth"}})
    assert isinstance(c.response(2)["result"], list)
    print(f"100 000 errors: {len(diagnostics)} diagnostics in {seconds:.2f} s")
    c.request(3, "shutdown")
    c.response(3)
    c.notify("exit")
    assert c.process.wait(TIMEOUT_S) == 0


def test_exit_codes(aethc):
    c = RawClient(aethc)
    initialize(c)
    c.notify("exit")  # without shutdown
    assert c.process.wait(TIMEOUT_S) == 1
    c = RawClient(aethc)
    initialize(c)
    c.process.stdin.close()  # the client went away
    assert c.process.wait(TIMEOUT_S) == 1


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(f"usage: {sys.argv[0]} AETHC")
    for test in (test_protocol_abuse, test_many_errors, test_exit_codes):
        test(sys.argv[1])
        print(f"{test.__name__}: ok")
