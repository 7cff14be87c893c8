"""A scripted OpenAI-compatible HTTP server for the LLM paths, and its pytest fixture.

Tests drive real litellm over real HTTP to this server instead of patching litellm
(issue 3, "The LLM gateway"). It implements the two endpoints the gateway uses:

- ``POST /v1/chat/completions`` (non-streaming): plain text, JSON and tool-call replies;
- ``POST /v1/embeddings``: deterministic vectors (or scripted ones).

Replies come from a script: a FIFO queue (`push`) consulted first, then rules (`rule`)
matched against the last user message. A request nothing in the script answers gets
HTTP 400 "unscripted" (never retried by the gateway, so a test fails fast and clearly).
Every request body is recorded in `requests`; `fail(...)` makes the next N requests
answer with an HTTP error (500, 429, ...), `delay(...)` makes them answer late (to test
timeouts). Usage tokens are reported as whitespace-separated word counts, so tests can
check that usage reaches the gateway's trace.

Usage in a test module::

    from llm_server import scripted_llm  # noqa: F401

    def test_something(scripted_llm):
        scripted_llm.push(json={"stations": [[1, 2], [3]]})
        client = LLMClient(scripted_llm.model, api_base=scripted_llm.url)
        ...
        assert len(scripted_llm.chat_requests) == 1
"""

from __future__ import annotations

import base64
import hashlib
import json
import re
import struct
import threading
import time
from collections import deque
from dataclasses import dataclass, field
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from typing import Any, Callable, Optional, Union

import pytest

Matcher = Union[str, "re.Pattern[str]", Callable[[str], bool]]


@dataclass
class ScriptedReply:
    """One scripted answer. Exactly one of text / json / tool_calls / embeddings is used."""

    text: Optional[str] = None
    json: Any = None
    tool_calls: Optional[list[dict]] = None  # [{"name": ..., "arguments": dict | str}]
    embeddings: Optional[list[list[float]]] = None
    status: int = 200
    usage: Optional[dict] = None  # overrides the word-count usage

    def content(self) -> Optional[str]:
        if self.json is not None:
            return json.dumps(self.json)
        return self.text


@dataclass
class _Rule:
    match: Matcher
    reply: ScriptedReply
    times: Optional[int] = None  # None = any number of times

    def matches(self, message: str) -> bool:
        if callable(self.match):
            return bool(self.match(message))
        if isinstance(self.match, re.Pattern):
            return bool(self.match.search(message))
        return self.match.lower() in message.lower()


@dataclass
class _Fault:
    status: int
    times: int
    message: str = "scripted failure"


@dataclass
class ScriptedLLM:
    """The server state. Start with `start()`, stop with `stop()` (the fixture does both)."""

    model: str = "openai/scripted"
    embedding_model: str = "openai/scripted-embedding"
    embedding_dim: int = 16
    requests: list[dict] = field(default_factory=list)  # every body, plus "_path"
    unscripted: list[dict] = field(default_factory=list)  # bodies nothing in the script answered

    def __post_init__(self) -> None:
        self._queue: deque[ScriptedReply] = deque()
        self._rules: list[_Rule] = []
        self._faults: deque[_Fault] = deque()
        self._delays: deque[list] = deque()  # [seconds, remaining]
        self._lock = threading.Lock()
        self._stopping = threading.Event()
        self._httpd: Optional[ThreadingHTTPServer] = None
        self._thread: Optional[threading.Thread] = None
        self.url = ""

    # ------------------------------------------------------------------ scripting

    def push(
        self,
        text: Optional[str] = None,
        *,
        json: Any = None,
        tool_calls: Optional[list[dict]] = None,
        embeddings: Optional[list[list[float]]] = None,
        usage: Optional[dict] = None,
    ) -> "ScriptedLLM":
        """Queue one reply; queued replies are used first, in order, one per request."""
        self._queue.append(ScriptedReply(text=text, json=json, tool_calls=tool_calls, embeddings=embeddings, usage=usage))
        return self

    def rule(
        self,
        match: Matcher,
        text: Optional[str] = None,
        *,
        json: Any = None,
        tool_calls: Optional[list[dict]] = None,
        times: Optional[int] = None,
    ) -> "ScriptedLLM":
        """Answer chat requests whose last user message matches (substring, regex or callable)."""
        self._rules.append(_Rule(match, ScriptedReply(text=text, json=json, tool_calls=tool_calls), times))
        return self

    def fail(self, status: int = 500, times: int = 1, message: str = "scripted failure") -> "ScriptedLLM":
        """The next `times` requests get HTTP `status` (checked before the script)."""
        self._faults.append(_Fault(status, times, message))
        return self

    def delay(self, seconds: float, times: Optional[int] = 1) -> "ScriptedLLM":
        """The next `times` requests (None: all) are answered `seconds` late."""
        self._delays.append([seconds, times])
        return self

    @property
    def chat_requests(self) -> list[dict]:
        return [r for r in self.requests if r["_path"].endswith("/chat/completions")]

    @property
    def embedding_requests(self) -> list[dict]:
        return [r for r in self.requests if r["_path"].endswith("/embeddings")]

    @property
    def env(self) -> dict[str, str]:
        """Environment variables that point `client_from_env` (and the CLI) at this server."""
        return {"ASSEMPLANNER_MODEL": self.model, "ASSEMPLANNER_API_BASE": self.url}

    @property
    def pending(self) -> int:
        """Queued replies not used yet (a test can assert the script was consumed)."""
        return len(self._queue)

    # ------------------------------------------------------------------ lifecycle

    def start(self) -> "ScriptedLLM":
        server = self

        class Handler(BaseHTTPRequestHandler):
            protocol_version = "HTTP/1.1"

            def log_message(self, *args: Any) -> None:  # keep pytest output clean
                pass

            def do_POST(self) -> None:  # noqa: N802 (http.server API)
                length = int(self.headers.get("Content-Length") or 0)
                raw = self.rfile.read(length) if length else b""
                try:
                    body = json.loads(raw or b"{}")
                except ValueError:
                    body = {"_raw": raw.decode("utf-8", "replace")}
                body["_path"] = self.path
                status, payload = server._answer(self.path, body)
                data = json.dumps(payload).encode()
                try:
                    self.send_response(status)
                    self.send_header("Content-Type", "application/json")
                    self.send_header("Content-Length", str(len(data)))
                    if status == 429:
                        self.send_header("Retry-After", "0")
                    self.end_headers()
                    self.wfile.write(data)
                except (BrokenPipeError, ConnectionResetError):
                    pass  # the client gave up (a timeout test); nothing to answer

            def do_GET(self) -> None:  # noqa: N802
                data = json.dumps({"error": {"message": f"no GET {self.path}"}}).encode()
                self.send_response(404)
                self.send_header("Content-Type", "application/json")
                self.send_header("Content-Length", str(len(data)))
                self.end_headers()
                self.wfile.write(data)

        self._httpd = ThreadingHTTPServer(("127.0.0.1", 0), Handler)
        self._httpd.daemon_threads = True
        port = self._httpd.server_address[1]
        self.url = f"http://127.0.0.1:{port}/v1"
        self._thread = threading.Thread(target=self._httpd.serve_forever, name="scripted-llm", daemon=True)
        self._thread.start()
        return self

    def stop(self) -> None:
        self._stopping.set()  # wakes handlers sleeping in a delay
        if self._httpd is not None:
            self._httpd.shutdown()
            self._httpd.server_close()
        if self._thread is not None:
            self._thread.join(timeout=5)

    # ------------------------------------------------------------------ answering

    def _answer(self, path: str, body: dict) -> tuple[int, dict]:
        with self._lock:
            self.requests.append(body)
            wait = 0.0
            if self._delays:
                seconds, remaining = self._delays[0]
                wait = seconds
                if remaining is not None:
                    self._delays[0][1] -= 1
                    if self._delays[0][1] <= 0:
                        self._delays.popleft()
            fault = None
            if self._faults:
                fault = self._faults[0]
                fault.times -= 1
                if fault.times <= 0:
                    self._faults.popleft()
        if wait:
            self._stopping.wait(wait)
        if fault is not None:
            return fault.status, {"error": {"message": fault.message, "type": "scripted", "code": fault.status}}
        if body.get("stream"):
            return 400, {"error": {"message": "the scripted server does not stream", "type": "invalid_request_error"}}
        if path.endswith("/chat/completions"):
            return self._chat(body)
        if path.endswith("/embeddings"):
            return self._embeddings(body)
        return 404, {"error": {"message": f"no endpoint {path}", "type": "invalid_request_error"}}

    def _next_reply(self, last_user: str, kind: str) -> Optional[ScriptedReply]:
        with self._lock:
            if self._queue and (kind == "embeddings") == (self._queue[0].embeddings is not None):
                return self._queue.popleft()
            if kind != "chat":
                return None
            for rule in self._rules:
                if rule.times != 0 and rule.matches(last_user):
                    if rule.times is not None:
                        rule.times -= 1
                    return rule.reply
        return None

    def _chat(self, body: dict) -> tuple[int, dict]:
        messages = body.get("messages") or []
        last_user = next((_text(m.get("content")) for m in reversed(messages) if m.get("role") == "user"), "")
        reply = self._next_reply(last_user, "chat")
        if reply is None:
            with self._lock:
                self.unscripted.append(body)
            return 400, {"error": {"message": f"unscripted request (last user message: {last_user[:200]!r})", "type": "invalid_request_error"}}
        message: dict[str, Any] = {"role": "assistant", "content": reply.content()}
        finish = "stop"
        completion_words = len((reply.content() or "").split())
        if reply.tool_calls:
            calls = []
            for i, call in enumerate(reply.tool_calls):
                args = call.get("arguments", {})
                args_text = args if isinstance(args, str) else json.dumps(args)
                completion_words += len(args_text.split())
                calls.append({"id": call.get("id", f"call_{len(self.requests)}_{i}"), "type": "function", "function": {"name": call["name"], "arguments": args_text}})
            message["tool_calls"] = calls
            finish = "tool_calls"
        prompt_words = sum(len(_text(m.get("content")).split()) for m in messages)
        usage = reply.usage or {
            "prompt_tokens": prompt_words,
            "completion_tokens": max(completion_words, 1),
            "total_tokens": prompt_words + max(completion_words, 1),
        }
        return reply.status, {
            "id": f"chatcmpl-scripted-{len(self.requests)}",
            "object": "chat.completion",
            "created": int(time.time()),
            "model": body.get("model", "scripted"),
            "choices": [{"index": 0, "message": message, "finish_reason": finish}],
            "usage": usage,
        }

    def _embeddings(self, body: dict) -> tuple[int, dict]:
        texts = body.get("input")
        if isinstance(texts, str):
            texts = [texts]
        texts = [t if isinstance(t, str) else json.dumps(t) for t in (texts or [])]
        reply = self._next_reply("", "embeddings")
        vectors = reply.embeddings if reply is not None else [self.vector(t) for t in texts]
        base64_wanted = body.get("encoding_format") == "base64"
        data = []
        for i, vec in enumerate(vectors):
            emb: Any = vec
            if base64_wanted:  # the openai SDK may ask for packed float32 and decode it itself
                emb = base64.b64encode(struct.pack(f"<{len(vec)}f", *vec)).decode()
            data.append({"object": "embedding", "index": i, "embedding": emb})
        tokens = sum(len(t.split()) for t in texts)
        return 200, {"object": "list", "data": data, "model": body.get("model", "scripted"), "usage": {"prompt_tokens": tokens, "total_tokens": tokens}}

    def vector(self, text: str) -> list[float]:
        """The deterministic embedding of `text` (unit length), so tests can compute expectations."""
        digest = hashlib.sha256(text.encode()).digest()
        raw = [(digest[i % len(digest)] - 127.5) / 127.5 for i in range(self.embedding_dim)]
        norm = sum(x * x for x in raw) ** 0.5 or 1.0
        return [x / norm for x in raw]


def _text(content: Any) -> str:
    """Message content as text (OpenAI allows a list of parts)."""
    if content is None:
        return ""
    if isinstance(content, str):
        return content
    if isinstance(content, list):
        return " ".join(p.get("text", "") for p in content if isinstance(p, dict))
    return str(content)


@pytest.fixture
def scripted_llm():
    """A running scripted server for one test: `.url`, `.model`, `.push(...)`, `.requests`."""
    server = ScriptedLLM().start()
    try:
        yield server
    finally:
        server.stop()
