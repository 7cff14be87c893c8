"""The one gateway to language models: every LLM call in AssemPlanner goes through here.

This module owns the only import of litellm (lazily, inside functions: the import takes
seconds and must never happen when the CLI starts), and with it the policies issue 3
("The LLM gateway") asks of every model call:

- temperature 0 by default, a per-request timeout and bounded retries on transient
  failures (timeouts, connection errors, HTTP 429 and 5xx), nothing retried otherwise;
- structured output (`complete_json`) and tool calls (`complete_tools`) validated against
  a JSON schema with `jsonschema`, with a bounded re-ask that shows the model its error;
- an on-disk response cache keyed by the sha256 of (model, messages, tools, schema,
  temperature), so benchmark runs can be replayed without a provider;
- a trace of every call (model, messages hash, token usage, latency, cached, retries).

Every failure becomes `ExternalError` with one sentence naming the model and endpoint.
The knowledge agent (paper §3.3), the LLM planner policy and the reflexion balancer
(paper §3.4, eq. 9-11) are built on this client; none of them talks to litellm directly.
"""

from __future__ import annotations

import hashlib
import json
import os
import re
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any, Callable, Optional

from assemplanner.errors import ExternalError

if TYPE_CHECKING:  # numpy is cheap, but keep the annotation import-free anyway
    import numpy

__all__ = ["LLMReply", "LLMClient", "client_from_env", "parse_json_reply"]

# Where ExternalError points: the configuration of the model, not a file.
WHERE = "llm"

# A check beyond the schema (e.g. "every part number occurs in the text"): returns an
# error sentence to show the model in the re-ask, or None when the data is acceptable.
Check = Callable[[Any], Optional[str]]


@dataclass
class LLMReply:
    """What a model answered.

    `data` is the validated JSON of `complete_json` (None otherwise); `tool_calls` is a list
    of {"id", "name", "arguments"} with arguments already parsed (a dict). `usage` holds
    prompt_tokens / completion_tokens / total_tokens of the request(s) that produced the reply
    (for a cache hit: those of the original request; the trace records 0 spent).
    """

    text: str
    data: Any | None
    tool_calls: list[dict]
    usage: dict
    cached: bool
    model: str


def _import_litellm():
    # Without this, importing litellm fetches a price map from the network; with no
    # network the interpreter aborts at exit (exit code 134 seen on this machine).
    os.environ.setdefault("LITELLM_LOCAL_MODEL_COST_MAP", "True")
    import litellm

    litellm.suppress_debug_info = True  # litellm prints "Give Feedback" banners; the library never prints
    litellm.telemetry = False
    return litellm


class LLMClient:
    """A model behind litellm, with the gateway's policies. Not thread-safe for `trace` order only."""

    # Seconds before the first retry; doubles each retry (capped). Tests may lower it.
    backoff: float = 0.5
    max_backoff: float = 8.0

    def __init__(
        self,
        model: str,
        *,
        api_base: str | None = None,
        api_key: str | None = None,
        temperature: float = 0.0,
        timeout: float = 60.0,
        max_retries: int = 2,
        cache_dir: Path | None = None,
    ):
        if not model:
            raise ExternalError("no model given (use --model or $ASSEMPLANNER_MODEL)", "--model")
        self.model = model
        self.api_base = api_base.rstrip("/") if api_base else None
        self.api_key = api_key
        self.temperature = temperature
        self.timeout = timeout
        self.max_retries = max(0, int(max_retries))
        self.cache_dir = Path(cache_dir) if cache_dir is not None else None
        self.trace: list[dict] = []

    # ------------------------------------------------------------------ description

    @property
    def endpoint(self) -> str:
        """The model and where it lives, as error messages name it."""
        return f"model {self.model} at {self.api_base}" if self.api_base else f"model {self.model}"

    def __repr__(self) -> str:
        return f"LLMClient({self.model!r}, api_base={self.api_base!r})"

    # ------------------------------------------------------------------ public calls

    def complete(self, messages: list[dict], *, tools: list[dict] | None = None) -> LLMReply:
        """A chat completion. With `tools`, the same as `complete_tools(messages, tools)`:
        tool-call arguments are validated against each tool's schema (bounded re-ask)."""
        if tools:
            return self.complete_tools(messages, tools)
        key = self._key("complete", messages)
        hit = self._cache_get(key)
        if hit is not None:
            return self._hit("complete", messages, hit)
        raw = self._request(messages, kind="complete")
        reply = LLMReply(raw["text"], None, raw["tool_calls"], raw["usage"], False, self.model)
        self._cache_put(key, reply)
        return reply

    def complete_json(
        self,
        messages: list[dict],
        schema: dict,
        *,
        max_reasks: int = 2,
        check: Check | None = None,
    ) -> LLMReply:
        """A reply whose `.data` is JSON valid against `schema`.

        The schema is put into a system message and JSON mode is requested. An answer that
        is not JSON, fails the schema, or fails `check` (a callable returning an error sentence
        or None) is sent back with the error, at most `max_reasks` times; then ExternalError.
        """
        validator = _validator(schema)
        max_reasks = max(0, int(max_reasks))
        key = self._key("json", messages, schema=schema)
        hit = self._cache_get(key)
        # Re-checked because `check` is not part of the key (a callable cannot be hashed).
        if hit is not None and _json_problem(hit.data, validator, check) is None:
            return self._hit("json", messages, hit)
        convo = _with_schema(messages, schema)
        usage = _zero_usage()
        problem = "no answer"
        for attempt in range(max_reasks + 1):
            raw = self._request(convo, kind="json", reask=attempt, response_format={"type": "json_object"})
            _add_usage(usage, raw["usage"])
            try:
                data = parse_json_reply(raw["text"])
            except ValueError as exc:
                problem = f"the reply is not JSON ({exc})"
            else:
                problem = _json_problem(data, validator, check)
                if problem is None:
                    reply = LLMReply(raw["text"], data, [], usage, False, self.model)
                    self._cache_put(key, reply)
                    return reply
            convo = [
                *convo,
                {"role": "assistant", "content": raw["text"]},
                {
                    "role": "user",
                    "content": f"Your reply was rejected: {problem}. Answer again with only a JSON object that follows the schema.",
                },
            ]
        raise ExternalError(
            f"{self.endpoint} did not return valid JSON after {max_reasks + 1} tries: {problem}", WHERE
        )

    def complete_tools(self, messages: list[dict], tools: list[dict], *, max_reasks: int = 2,
                       validate: bool = True) -> LLMReply:
        """A completion that may call `tools` (OpenAI format); every call is checked.

        A call to an unknown tool, or arguments that are not a JSON object valid against the
        tool's `parameters` schema, is answered with a tool message stating the error and the
        model is asked again, at most `max_reasks` times; then ExternalError. A reply with no
        tool call is returned as it is (the model chose to answer in text).

        `validate=False` returns the calls as the model made them (arguments None when they
        are not JSON), for an agent that answers bad calls with error observations itself.
        """
        if not validate:
            key = self._key("tools-raw", messages, tools=tools)
            hit = self._cache_get(key)
            if hit is not None:
                return self._hit("tools", messages, hit)
            raw = self._request(list(messages), kind="tools", tools=tools)
            reply = LLMReply(raw["text"], None, raw["tool_calls"], raw["usage"], False, self.model)
            self._cache_put(key, reply)
            return reply
        max_reasks = max(0, int(max_reasks))
        schemas = {}
        for tool in tools:
            fn = tool.get("function", tool)
            schemas[fn["name"]] = _validator(fn.get("parameters") or {"type": "object"})
        key = self._key("tools", messages, tools=tools)
        hit = self._cache_get(key)
        if hit is not None and not any(_tool_problem(c, schemas) for c in hit.tool_calls):
            return self._hit("tools", messages, hit)
        convo = list(messages)
        usage = _zero_usage()
        problems: list[str] = []
        for attempt in range(max_reasks + 1):
            raw = self._request(convo, kind="tools", reask=attempt, tools=tools)
            _add_usage(usage, raw["usage"])
            problems = [p for p in (_tool_problem(c, schemas) for c in raw["tool_calls"]) if p]
            if not problems:
                reply = LLMReply(raw["text"], None, raw["tool_calls"], usage, False, self.model)
                self._cache_put(key, reply)
                return reply
            # OpenAI requires one tool message per tool call after an assistant message with calls.
            assistant = {
                "role": "assistant",
                "content": raw["text"] or None,
                "tool_calls": [
                    {"id": c["id"], "type": "function", "function": {"name": c["name"], "arguments": c["raw_arguments"]}}
                    for c in raw["tool_calls"]
                ],
            }
            answers = []
            for c in raw["tool_calls"]:
                problem = _tool_problem(c, schemas)
                content = (
                    f"Error: {problem}. Call the tool again with arguments that follow its schema."
                    if problem
                    else "Not run: another call in this turn was invalid. Repeat it if it is still needed."
                )
                answers.append({"role": "tool", "tool_call_id": c["id"], "content": content})
            convo = [*convo, assistant, *answers]
        raise ExternalError(
            f"{self.endpoint} made invalid tool calls after {max_reasks + 1} tries: {problems[0]}", WHERE
        )

    def embed(self, texts: list[str]) -> "numpy.ndarray":
        """Embeddings of `texts` as a float array of shape (len(texts), dim), via litellm.embedding."""
        import numpy as np

        if not texts:
            return np.zeros((0, 0), dtype=np.float32)
        key = self._key("embed", [{"role": "user", "content": t} for t in texts])
        path = self._cache_path(key)
        started = time.perf_counter()
        if path is not None and path.exists():
            try:
                vectors = json.loads(path.read_text(encoding="utf-8"))["embeddings"]
            except (OSError, ValueError, KeyError):
                vectors = None
            if vectors is not None and len(vectors) == len(texts):
                self._record("embed", key, _zero_usage(), started, cached=True, retries=0)
                return np.asarray(vectors, dtype=np.float32)
        litellm = _import_litellm()
        response, retries = self._with_retries(
            lambda: litellm.embedding(
                model=self.model, input=list(texts), timeout=self.timeout, max_retries=0, **self._connection()
            )
        )
        rows = sorted(response.data, key=lambda d: _get(d, "index", 0))
        vectors = [list(_get(d, "embedding")) for d in rows]
        usage = _usage(getattr(response, "usage", None))
        self._record("embed", key, usage, started, cached=False, retries=retries)
        if path is not None:
            _write_atomic(path, {"model": self.model, "embeddings": vectors})
        return np.asarray(vectors, dtype=np.float32)

    # ------------------------------------------------------------------ transport

    def _connection(self) -> dict:
        kwargs: dict[str, Any] = {}
        if self.api_base:
            kwargs["api_base"] = self.api_base
        key = self.api_key
        if key is None and self.api_base and self.model.startswith("openai/") and not os.environ.get("OPENAI_API_KEY"):
            # Local OpenAI-compatible servers need no key, but the openai SDK refuses to start without one.
            key = "no-key"
        if key is not None:
            kwargs["api_key"] = key
        return kwargs

    def _request(self, messages: list[dict], *, kind: str, reask: int = 0, tools: list[dict] | None = None,
                 response_format: dict | None = None) -> dict:
        """One completion (with retries) -> {"text", "tool_calls", "usage"}; traced."""
        litellm = _import_litellm()
        kwargs: dict[str, Any] = dict(
            model=self.model,
            messages=messages,
            temperature=self.temperature,
            timeout=self.timeout,
            stream=False,  # the gateway needs usage and whole replies
            max_retries=0,  # retries are ours, so they are counted and bounded in one place
            **self._connection(),
        )
        if tools:
            kwargs["tools"] = tools
        if response_format:
            kwargs["response_format"] = response_format
            kwargs["drop_params"] = True  # providers without JSON mode still get the schema in the prompt
        started = time.perf_counter()
        response, retries = self._with_retries(lambda: litellm.completion(**kwargs))
        try:
            message = response.choices[0].message
        except (AttributeError, IndexError) as exc:
            raise ExternalError(f"{self.endpoint} returned a reply with no message", WHERE) from exc
        text = _get(message, "content") or ""
        calls = []
        for i, call in enumerate(_get(message, "tool_calls") or []):
            fn = _get(call, "function")
            raw_args = _get(fn, "arguments") or ""
            try:
                args: Any = json.loads(raw_args) if raw_args.strip() else {}
            except ValueError:
                args = None  # reported by _tool_problem, so the model can be told
            calls.append({"id": _get(call, "id") or f"call_{i}", "name": _get(fn, "name") or "", "arguments": args,
                          "raw_arguments": raw_args})
        usage = _usage(getattr(response, "usage", None))
        self._record(kind, _hash(messages), usage, started, cached=False, retries=retries, reask=reask)
        return {"text": text, "tool_calls": calls, "usage": usage}

    def _with_retries(self, call: Callable[[], Any]) -> tuple[Any, int]:
        litellm = _import_litellm()
        transient = tuple(
            getattr(litellm, name)
            for name in ("Timeout", "APIConnectionError", "RateLimitError", "InternalServerError",
                         "ServiceUnavailableError", "BadGatewayError")
            if hasattr(litellm, name)
        )
        tries = self.max_retries + 1
        last: Exception | None = None
        for attempt in range(tries):
            if attempt:
                time.sleep(min(self.backoff * 2 ** (attempt - 1), self.max_backoff))
            try:
                return call(), attempt
            except transient as exc:
                last = exc
            except Exception as exc:  # noqa: BLE001 - any other provider error is final, and external
                raise ExternalError(f"{self.endpoint} refused the request: {_short(exc)}", WHERE) from exc
        assert last is not None
        what = "try" if tries == 1 else "tries"
        if isinstance(last, getattr(litellm, "Timeout", ())):
            message = f"{self.endpoint} did not answer within {self.timeout:g} s ({tries} {what})"
        elif isinstance(last, getattr(litellm, "RateLimitError", ())):
            message = f"{self.endpoint} kept refusing with 'rate limited' ({tries} {what})"
        elif (refused := _connection_failure(last)) is not None:
            message = f"{self.endpoint} could not be reached ({tries} {what}): {refused}"
        else:
            status = getattr(last, "status_code", None)
            message = f"{self.endpoint} failed" + (f" with HTTP {status}" if status else "") + f" ({tries} {what}): {_short(last)}"
        raise ExternalError(message, WHERE) from last

    # ------------------------------------------------------------------ trace and cache

    def _record(self, kind: str, messages_hash: str, usage: dict, started: float, *, cached: bool, retries: int,
                reask: int = 0) -> None:
        self.trace.append(
            {
                "kind": kind,
                "model": self.model,
                "messages_sha256": messages_hash,
                "prompt_tokens": usage.get("prompt_tokens", 0),
                "completion_tokens": usage.get("completion_tokens", 0),
                "usage": dict(usage),
                "latency_s": round(time.perf_counter() - started, 4),
                "cached": cached,
                "retries": retries,
                "reask": reask,
            }
        )

    def _key(self, kind: str, messages: list[dict], *, tools: list[dict] | None = None, schema: dict | None = None) -> str:
        payload = {"kind": kind, "model": self.model, "messages": messages, "tools": tools, "schema": schema,
                   "temperature": self.temperature}
        return hashlib.sha256(_canonical(payload).encode()).hexdigest()

    def _cache_path(self, key: str) -> Path | None:
        return self.cache_dir / key[:2] / f"{key}.json" if self.cache_dir is not None else None

    def _cache_get(self, key: str) -> LLMReply | None:
        path = self._cache_path(key)
        if path is None or not path.exists():
            return None
        try:
            d = json.loads(path.read_text(encoding="utf-8"))
            return LLMReply(d["text"], d.get("data"), d.get("tool_calls", []), d.get("usage", {}), True,
                            d.get("model", self.model))
        except (OSError, ValueError, KeyError, TypeError):
            return None  # a damaged entry is a miss; the new answer overwrites it

    def _hit(self, kind: str, messages: list[dict], reply: LLMReply) -> LLMReply:
        self._record(kind, _hash(messages), _zero_usage(), time.perf_counter(), cached=True, retries=0)
        return reply

    def _cache_put(self, key: str, reply: LLMReply) -> None:
        path = self._cache_path(key)
        if path is None:
            return
        _write_atomic(path, {"model": reply.model, "text": reply.text, "data": reply.data,
                             "tool_calls": reply.tool_calls, "usage": reply.usage})


def client_from_env(model: str | None) -> LLMClient | None:
    """The client the user configured, or None when no model is configured (the embedded engines run).

    model: the argument, else $ASSEMPLANNER_MODEL. api base: $ASSEMPLANNER_API_BASE, else
    litellm's own environment (OPENAI_API_BASE, ...). api key: $ASSEMPLANNER_API_KEY, else
    litellm's own environment. cache: $ASSEMPLANNER_LLM_CACHE (default: no cache).
    $ASSEMPLANNER_LLM_TIMEOUT (seconds) overrides the 60 s timeout.
    """
    model = model or os.environ.get("ASSEMPLANNER_MODEL") or None
    if not model:
        return None
    timeout_text = os.environ.get("ASSEMPLANNER_LLM_TIMEOUT")
    timeout = 60.0
    if timeout_text:
        try:
            timeout = float(timeout_text)
        except ValueError:
            from assemplanner.errors import InputError

            raise InputError(f"is not a number of seconds: {timeout_text!r}", "$ASSEMPLANNER_LLM_TIMEOUT") from None
    cache = os.environ.get("ASSEMPLANNER_LLM_CACHE")
    return LLMClient(
        model,
        api_base=os.environ.get("ASSEMPLANNER_API_BASE") or None,
        api_key=os.environ.get("ASSEMPLANNER_API_KEY") or None,
        timeout=timeout,
        cache_dir=Path(cache).expanduser() if cache else None,
    )


# ---------------------------------------------------------------------------- helpers

_FENCE = re.compile(r"```(?:json)?\s*(.*?)```", re.S | re.I)


def parse_json_reply(text: str) -> Any:
    """The JSON value in a model's reply: the whole text, a ```json fence, or the outermost {...}/[...]."""
    text = (text or "").strip()
    if not text:
        raise ValueError("the reply is empty")
    try:
        return json.loads(text)
    except ValueError:
        pass
    fence = _FENCE.search(text)
    if fence:
        try:
            return json.loads(fence.group(1))
        except ValueError:
            pass
    # Models often wrap JSON in a sentence; take the outermost object or array.
    for opener, closer in (("{", "}"), ("[", "]")):
        start, end = text.find(opener), text.rfind(closer)
        if start != -1 and end > start:
            try:
                return json.loads(text[start : end + 1])
            except ValueError:
                continue
    raise ValueError("no JSON value found in the reply")


def _validator(schema: dict):
    import jsonschema

    cls = jsonschema.validators.validator_for(schema, default=jsonschema.Draft202012Validator)
    try:
        cls.check_schema(schema)
    except jsonschema.SchemaError as exc:
        # A bad schema is a programming error in the caller, not the model's fault.
        raise ValueError(f"invalid JSON schema: {exc.message}") from exc
    return cls(schema)


def _schema_problem(data: Any, validator) -> str | None:
    errors = sorted(validator.iter_errors(data), key=lambda e: (len(list(e.absolute_path)), list(map(str, e.absolute_path))))
    if not errors:
        return None
    err = errors[0]
    path = "/".join(str(p) for p in err.absolute_path) or "(top level)"
    return f"at {path}: {err.message}"


def _json_problem(data: Any, validator, check: Check | None) -> str | None:
    problem = _schema_problem(data, validator)
    if problem is None and check is not None:
        problem = check(data)
    return problem


def _tool_problem(call: dict, schemas: dict) -> str | None:
    name = call.get("name")
    if name not in schemas:
        return f"there is no tool named {name!r} (tools: {', '.join(sorted(schemas))})"
    args = call.get("arguments")
    if not isinstance(args, dict):
        return f"the arguments of {name} are not a JSON object: {call.get('raw_arguments', '')[:200]!r}"
    problem = _schema_problem(args, schemas[name])
    return f"arguments of {name} {problem}" if problem else None


def _with_schema(messages: list[dict], schema: dict) -> list[dict]:
    """The messages with the schema instruction in the system message (merged: some providers take only one)."""
    instruction = ("Answer with a single JSON object, no prose, that follows this JSON schema:\n"
                   + json.dumps(schema, sort_keys=True))
    if messages and messages[0].get("role") == "system" and isinstance(messages[0].get("content"), str):
        first = {**messages[0], "content": messages[0]["content"] + "\n\n" + instruction}
        return [first, *messages[1:]]
    return [{"role": "system", "content": instruction}, *messages]


def _get(obj: Any, name: str, default: Any = None) -> Any:
    """litellm returns pydantic-like objects or dicts depending on the path; read either."""
    if isinstance(obj, dict):
        return obj.get(name, default)
    return getattr(obj, name, default)


def _usage(usage: Any) -> dict:
    prompt = int(_get(usage, "prompt_tokens", 0) or 0) if usage is not None else 0
    completion = int(_get(usage, "completion_tokens", 0) or 0) if usage is not None else 0
    return {"prompt_tokens": prompt, "completion_tokens": completion, "total_tokens": prompt + completion}


def _zero_usage() -> dict:
    return {"prompt_tokens": 0, "completion_tokens": 0, "total_tokens": 0}


def _add_usage(total: dict, more: dict) -> None:
    for k in ("prompt_tokens", "completion_tokens", "total_tokens"):
        total[k] = total.get(k, 0) + more.get(k, 0)


def _canonical(value: Any) -> str:
    return json.dumps(value, sort_keys=True, ensure_ascii=False, separators=(",", ":"), default=str)


def _hash(messages: list[dict]) -> str:
    return hashlib.sha256(_canonical(messages).encode()).hexdigest()


def _short(exc: Exception) -> str:
    """The provider's message without litellm's class-name prefixes, on one line."""
    text = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
    text = re.sub(r"^(litellm\.\w+:\s*)+", "", text)
    text = re.sub(r"^(\w+Error:\s*)+", "", text)
    text = re.sub(r"^\w+Exception - ", "", text)
    return text[:300]


def _connection_failure(exc: BaseException) -> str | None:
    """The network error under a provider error, if any.

    litellm reports a refused connection as InternalServerError (HTTP 500) "Connection
    error."; the socket error is further down the exception chain.
    """
    found: str | None = None
    current: BaseException | None = exc
    for _ in range(12):  # bounded: chains can be cyclic
        if current is None:
            break
        if isinstance(current, OSError):
            return str(current) or type(current).__name__
        if type(current).__name__ in ("ConnectError", "APIConnectionError"):
            found = str(current)
        current = current.__cause__ or current.__context__
    return found


def _write_atomic(path: Path, data: dict) -> None:
    # Several processes (benchmark runs, engineers) may share one cache folder.
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    tmp.write_text(json.dumps(data, ensure_ascii=False), encoding="utf-8")
    os.replace(tmp, path)
