"""The LLM gateway (assemplanner.llm) end to end: real litellm, real HTTP, the scripted server."""

from __future__ import annotations

import json
import os
import subprocess
import sys

import pytest

from assemplanner.errors import ExternalError
from assemplanner.llm import LLMClient, client_from_env, parse_json_reply
from llm_server import ScriptedLLM, scripted_llm  # noqa: F401

USER = [{"role": "user", "content": "say hello"}]

PERSON = {
    "type": "object",
    "required": ["name", "age"],
    "properties": {"name": {"type": "string"}, "age": {"type": "integer", "minimum": 0}},
    "additionalProperties": False,
}

WEATHER_TOOL = {
    "type": "function",
    "function": {
        "name": "get_weather",
        "description": "Weather in a city",
        "parameters": {
            "type": "object",
            "required": ["city"],
            "properties": {"city": {"type": "string"}, "days": {"type": "integer", "minimum": 1}},
            "additionalProperties": False,
        },
    },
}


def make_client(server: ScriptedLLM, **kwargs) -> LLMClient:
    kwargs.setdefault("timeout", 10.0)
    client = LLMClient(server.model, api_base=server.url, **kwargs)
    client.backoff = 0.01  # retries are tested for their count, not their pacing
    return client


# ---------------------------------------------------------------------------- plain completion


def test_plain_completion_text_usage_and_trace(scripted_llm):
    scripted_llm.push("hello there, engineer")
    client = make_client(scripted_llm)
    reply = client.complete(USER)
    assert reply.text == "hello there, engineer"
    assert reply.data is None and reply.tool_calls == [] and reply.cached is False
    assert reply.model == scripted_llm.model
    # The server counts words: 2 prompt words, 3 completion words.
    assert reply.usage == {"prompt_tokens": 2, "completion_tokens": 3, "total_tokens": 5}
    [entry] = client.trace
    assert entry["prompt_tokens"] == 2 and entry["completion_tokens"] == 3
    assert entry["cached"] is False and entry["retries"] == 0 and entry["model"] == scripted_llm.model
    assert len(entry["messages_sha256"]) == 64 and entry["latency_s"] >= 0
    [request] = scripted_llm.chat_requests
    assert request["messages"] == USER
    assert request["temperature"] == 0
    assert not request.get("stream")


def test_temperature_is_passed_through(scripted_llm):
    scripted_llm.push("warm")
    make_client(scripted_llm, temperature=0.7).complete(USER)
    assert scripted_llm.chat_requests[0]["temperature"] == 0.7


def test_rules_answer_by_last_user_message(scripted_llm):
    scripted_llm.rule("weather", "sunny").rule("hello", "hi")
    client = make_client(scripted_llm)
    assert client.complete([{"role": "user", "content": "What is the weather?"}]).text == "sunny"
    assert client.complete(USER).text == "hi"


# ---------------------------------------------------------------------------- JSON


def test_json_reask_fixes_an_invalid_first_reply(scripted_llm):
    scripted_llm.push(json={"name": "Ada", "age": "thirty"})  # wrong type
    scripted_llm.push(json={"name": "Ada", "age": 36})
    client = make_client(scripted_llm)
    reply = client.complete_json([{"role": "user", "content": "who?"}], PERSON)
    assert reply.data == {"name": "Ada", "age": 36}
    first, second = scripted_llm.chat_requests
    # The schema goes to the model, and JSON mode is requested.
    assert first["messages"][0]["role"] == "system" and '"age"' in first["messages"][0]["content"]
    assert first["response_format"] == {"type": "json_object"}
    # The re-ask shows the model its own answer and the validation error.
    assert second["messages"][-2] == {"role": "assistant", "content": json.dumps({"name": "Ada", "age": "thirty"})}
    assert "at age" in second["messages"][-1]["content"] and "'thirty' is not of type 'integer'" in second["messages"][-1]["content"]
    assert [e["reask"] for e in client.trace] == [0, 1]
    # Usage of both requests is in the reply.
    assert reply.usage["total_tokens"] == sum(e["usage"]["total_tokens"] for e in client.trace)


def test_json_schema_joins_an_existing_system_message(scripted_llm):
    scripted_llm.push(json={"name": "Ada", "age": 36})
    make_client(scripted_llm).complete_json([{"role": "system", "content": "You are terse."}, *USER], PERSON)
    messages = scripted_llm.chat_requests[0]["messages"]
    assert [m["role"] for m in messages] == ["system", "user"]
    assert messages[0]["content"].startswith("You are terse.") and '"required": ["name", "age"]' in messages[0]["content"]


def test_json_reask_on_prose_and_fenced_json(scripted_llm):
    scripted_llm.push("I think the answer is Ada.")
    scripted_llm.push('Here you are:\n```json\n{"name": "Ada", "age": 36}\n```')
    reply = make_client(scripted_llm).complete_json(USER, PERSON)
    assert reply.data == {"name": "Ada", "age": 36}
    assert "not JSON" in scripted_llm.chat_requests[1]["messages"][-1]["content"]


def test_json_reask_budget_exhausted_raises(scripted_llm):
    for _ in range(2):
        scripted_llm.push(json={"name": "Ada"})  # age missing, every time
    scripted_llm.push(json={"name": "Ada", "age": 36})  # would be valid, but is past the budget
    with pytest.raises(ExternalError) as err:
        make_client(scripted_llm).complete_json(USER, PERSON, max_reasks=1)
    assert len(scripted_llm.chat_requests) == 2
    message = str(err.value)
    assert "did not return valid JSON after 2 tries" in message
    assert "'age' is a required property" in message
    assert scripted_llm.url in message


def test_json_extra_check_triggers_a_reask(scripted_llm):
    scripted_llm.push(json={"name": "Bob", "age": 3})
    scripted_llm.push(json={"name": "Ada", "age": 36})
    reply = make_client(scripted_llm).complete_json(
        USER, PERSON, check=lambda d: None if d["name"] == "Ada" else f"{d['name']} is not in the text"
    )
    assert reply.data["name"] == "Ada"
    assert "Bob is not in the text" in scripted_llm.chat_requests[1]["messages"][-1]["content"]


def test_parse_json_reply_forms():
    assert parse_json_reply('{"a": 1}') == {"a": 1}
    assert parse_json_reply('```json\n{"a": 1}\n```') == {"a": 1}
    assert parse_json_reply('Sure: {"a": [1, 2]} done') == {"a": [1, 2]}
    with pytest.raises(ValueError):
        parse_json_reply("no json here")
    with pytest.raises(ValueError):
        parse_json_reply("   ")


# ---------------------------------------------------------------------------- tool calls


def test_tool_call_arguments_validated_with_reask(scripted_llm):
    scripted_llm.push(tool_calls=[{"id": "c1", "name": "get_weather", "arguments": {"town": "Paris"}}])
    scripted_llm.push(tool_calls=[{"id": "c2", "name": "get_weather", "arguments": {"city": "Paris", "days": 2}}])
    client = make_client(scripted_llm)
    reply = client.complete_tools([{"role": "user", "content": "weather in Paris?"}], [WEATHER_TOOL])
    [call] = reply.tool_calls
    assert call["name"] == "get_weather" and call["arguments"] == {"city": "Paris", "days": 2} and call["id"] == "c2"
    first, second = scripted_llm.chat_requests
    assert first["tools"][0]["function"]["name"] == "get_weather"
    assistant, tool_answer = second["messages"][-2:]
    assert assistant["role"] == "assistant" and assistant["tool_calls"][0]["id"] == "c1"
    assert tool_answer["role"] == "tool" and tool_answer["tool_call_id"] == "c1"
    assert "'city' is a required property" in tool_answer["content"]


def test_complete_with_tools_validates_too(scripted_llm):
    scripted_llm.push(tool_calls=[{"name": "get_weather", "arguments": "{not json"}])
    scripted_llm.push(tool_calls=[{"name": "launch_rocket", "arguments": {}}])
    scripted_llm.push(tool_calls=[{"name": "get_weather", "arguments": {"city": "Oslo"}}])
    reply = make_client(scripted_llm).complete(USER, tools=[WEATHER_TOOL])
    assert reply.tool_calls[0]["arguments"] == {"city": "Oslo"}
    assert "not a JSON object" in scripted_llm.chat_requests[1]["messages"][-1]["content"]
    assert "no tool named 'launch_rocket'" in scripted_llm.chat_requests[2]["messages"][-1]["content"]


def test_tool_reask_budget_exhausted_raises(scripted_llm):
    for _ in range(3):
        scripted_llm.push(tool_calls=[{"name": "get_weather", "arguments": {"city": "Rome", "days": 0}}])
    with pytest.raises(ExternalError, match="invalid tool calls after 3 tries.*days"):
        make_client(scripted_llm).complete_tools(USER, [WEATHER_TOOL])
    assert len(scripted_llm.chat_requests) == 3


def test_text_reply_with_tools_is_returned(scripted_llm):
    scripted_llm.push("No tool needed: it is always sunny.")
    reply = make_client(scripted_llm).complete_tools(USER, [WEATHER_TOOL])
    assert reply.tool_calls == [] and reply.text.startswith("No tool needed")


# ---------------------------------------------------------------------------- retries, timeouts, errors


def test_retries_on_http_500_then_succeeds(scripted_llm):
    scripted_llm.fail(500, times=2)
    scripted_llm.push("finally")
    client = make_client(scripted_llm, max_retries=2)
    assert client.complete(USER).text == "finally"
    assert len(scripted_llm.chat_requests) == 3
    assert client.trace[0]["retries"] == 2


def test_retries_on_http_429(scripted_llm):
    scripted_llm.fail(429, times=1, message="slow down")
    scripted_llm.push("ok")
    client = make_client(scripted_llm, max_retries=1)
    assert client.complete(USER).text == "ok"
    assert client.trace[0]["retries"] == 1


def test_retries_exhausted_raises_external_error(scripted_llm):
    scripted_llm.fail(500, times=5, message="the GPU caught fire")
    with pytest.raises(ExternalError) as err:
        make_client(scripted_llm, max_retries=2).complete(USER)
    assert len(scripted_llm.chat_requests) == 3
    assert "HTTP 500" in str(err.value) and "(3 tries)" in str(err.value) and "GPU caught fire" in str(err.value)
    assert err.value.where == "llm"


def test_timeout_after_retries(scripted_llm):
    scripted_llm.delay(3.0, times=None)
    with pytest.raises(ExternalError) as err:
        make_client(scripted_llm, timeout=1.0, max_retries=1).complete(USER)
    assert str(err.value).endswith(
        f"model {scripted_llm.model} at {scripted_llm.url} did not answer within 1 s (2 tries)"
    )
    assert len(scripted_llm.chat_requests) == 2


def test_client_errors_are_not_retried(scripted_llm):
    # Nothing scripted: the server answers 400, which retrying cannot fix.
    with pytest.raises(ExternalError, match="refused the request: .*unscripted"):
        make_client(scripted_llm, max_retries=2).complete(USER)
    assert len(scripted_llm.chat_requests) == 1


def test_unreachable_server():
    server = ScriptedLLM().start()
    url = server.url
    server.stop()
    client = LLMClient("openai/scripted", api_base=url, timeout=2.0, max_retries=1)
    client.backoff = 0.01
    with pytest.raises(ExternalError, match=r"could not be reached \(2 tries\)"):
        client.complete(USER)


# ---------------------------------------------------------------------------- cache


def test_cache_hit_makes_no_request(scripted_llm, tmp_path):
    scripted_llm.push("cached answer")
    first = make_client(scripted_llm, cache_dir=tmp_path).complete(USER)
    assert first.cached is False and len(scripted_llm.requests) == 1
    # A fresh client (another run) on the same folder replays the answer without HTTP.
    again_client = make_client(scripted_llm, cache_dir=tmp_path)
    again = again_client.complete(USER)
    assert len(scripted_llm.requests) == 1
    assert again.cached is True and again.text == "cached answer" and again.usage == first.usage
    assert again_client.trace[0]["cached"] is True and again_client.trace[0]["prompt_tokens"] == 0
    # Another temperature, model request or message is another key.
    scripted_llm.push("hot answer")
    assert make_client(scripted_llm, cache_dir=tmp_path, temperature=0.5).complete(USER).text == "hot answer"
    assert len(scripted_llm.requests) == 2


def test_cache_of_json_and_tool_replies(scripted_llm, tmp_path):
    scripted_llm.push(json={"name": "Ada"})
    scripted_llm.push(json={"name": "Ada", "age": 36})
    scripted_llm.push(tool_calls=[{"name": "get_weather", "arguments": {"city": "Oslo"}}])
    a = make_client(scripted_llm, cache_dir=tmp_path)
    a.complete_json(USER, PERSON)
    a.complete_tools(USER, [WEATHER_TOOL])
    assert len(scripted_llm.requests) == 3
    b = make_client(scripted_llm, cache_dir=tmp_path)
    j = b.complete_json(USER, PERSON)
    t = b.complete_tools(USER, [WEATHER_TOOL])
    assert len(scripted_llm.requests) == 3
    assert j.cached and j.data == {"name": "Ada", "age": 36}
    assert t.cached and t.tool_calls[0]["arguments"] == {"city": "Oslo"}
    # The schema is part of the key: another schema for the same messages asks the model.
    scripted_llm.push(json={"name": "Ada"})
    other = b.complete_json(USER, {"type": "object", "required": ["name"]})
    assert not other.cached and len(scripted_llm.requests) == 4


# ---------------------------------------------------------------------------- embeddings


def test_embed_returns_vectors_and_caches(scripted_llm, tmp_path):
    client = LLMClient(scripted_llm.embedding_model, api_base=scripted_llm.url, cache_dir=tmp_path, timeout=10)
    texts = ["insert pin p44", "press the housing"]
    vectors = client.embed(texts)
    assert vectors.shape == (2, scripted_llm.embedding_dim)
    for row, text in zip(vectors, texts):
        assert row.tolist() == pytest.approx(scripted_llm.vector(text), abs=1e-6)
    assert scripted_llm.embedding_requests[0]["input"] == texts
    assert client.trace[0]["kind"] == "embed" and client.trace[0]["prompt_tokens"] == 6
    again = LLMClient(scripted_llm.embedding_model, api_base=scripted_llm.url, cache_dir=tmp_path).embed(texts)
    assert len(scripted_llm.requests) == 1 and again.tolist() == vectors.tolist()
    assert client.embed([]).shape == (0, 0)


# ---------------------------------------------------------------------------- configuration


def test_client_from_env(monkeypatch, tmp_path):
    for name in ("ASSEMPLANNER_MODEL", "ASSEMPLANNER_API_BASE", "ASSEMPLANNER_API_KEY", "ASSEMPLANNER_LLM_CACHE",
                 "ASSEMPLANNER_LLM_TIMEOUT"):
        monkeypatch.delenv(name, raising=False)
    assert client_from_env(None) is None
    monkeypatch.setenv("ASSEMPLANNER_MODEL", "openai/from-env")
    monkeypatch.setenv("ASSEMPLANNER_API_BASE", "http://127.0.0.1:9/v1")
    monkeypatch.setenv("ASSEMPLANNER_LLM_CACHE", str(tmp_path))
    client = client_from_env(None)
    assert client.model == "openai/from-env" and client.api_base == "http://127.0.0.1:9/v1"
    assert client.cache_dir == tmp_path and client.temperature == 0.0
    assert client_from_env("openai/explicit").model == "openai/explicit"


def test_cli_start_up_does_not_import_litellm():
    code = (
        "import sys, assemplanner.cli.main, assemplanner.llm\n"
        "print('litellm' in sys.modules)\n"
    )
    env = {k: v for k, v in os.environ.items() if not k.startswith("ASSEMPLANNER_")}
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, timeout=120)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "False"


def test_gateway_process_exits_cleanly_without_cost_map_setting(scripted_llm):
    # Without LITELLM_LOCAL_MODEL_COST_MAP, importing litellm on a machine with no route to
    # GitHub makes the interpreter abort at exit (code 134); the gateway must set it itself.
    scripted_llm.push("pong")
    code = (
        "import sys\n"
        "from assemplanner.llm import LLMClient\n"
        f"reply = LLMClient({scripted_llm.model!r}, api_base={scripted_llm.url!r}, timeout=10).complete("
        "[{'role': 'user', 'content': 'ping'}])\n"
        "print(reply.text)\n"
    )
    env = {k: v for k, v in os.environ.items() if k != "LITELLM_LOCAL_MODEL_COST_MAP"}
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, timeout=120)
    assert out.returncode == 0, out.stderr[-2000:]
    assert out.stdout.strip() == "pong"
    assert out.stderr == ""  # the library never prints, and litellm's banners are off


def test_client_from_env_talks_to_the_configured_server(scripted_llm, monkeypatch):
    for name, value in scripted_llm.env.items():
        monkeypatch.setenv(name, value)
    scripted_llm.push("configured")
    assert client_from_env(None).complete(USER).text == "configured"
    assert scripted_llm.chat_requests[0]["model"] == "scripted"  # litellm strips the provider prefix
