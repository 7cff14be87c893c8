"""The llm policy end to end: real litellm over real HTTP to the scripted server, real store and scene."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from llm_server import scripted_llm  # noqa: F401

from assemplanner.knowledge.store import open_knowledge_base, packaged_kb_dir
from assemplanner.llm import LLMClient
from assemplanner.plan.agent import Request, run
from assemplanner.plan.policy_llm import LLMPolicy
from assemplanner.plan.tools import Context
from assemplanner.scene import load_scene

CLI = str(Path(sys.executable).with_name("assemplanner"))
OPTIMUM = [[1, 8], [9, 10], [11, 12], [3, 4, 5], [2, 6, 7]]


@pytest.fixture
def kb(tmp_path, monkeypatch):
    monkeypatch.setenv("ASSEMPLANNER_HOME", str(tmp_path / "home"))
    with open_knowledge_base() as base:
        yield base


def script_valve(server, finish_stations):
    server.push(tool_calls=[{"name": "find_product", "arguments": {"query": "assemble one valve"}}])
    server.push(tool_calls=[{"name": "get_weather", "arguments": {"city": "Shanghai"}}])  # invented tool
    server.push(tool_calls=[{"name": "get_process", "arguments": {"product": "prv1"}}])
    server.push(tool_calls=[{"name": "locate", "arguments": {"item": 17}}])  # off the schema
    server.push(tool_calls=[{"name": "get_process", "arguments": {"product": "prv9"}}])  # a product the KB lacks
    server.push(tool_calls=[{"name": "workstations", "arguments": {}}])
    server.push(tool_calls=[{"name": "balance", "arguments": '{"product": "prv1", "stations": 5'}])  # not JSON
    server.push(tool_calls=[{"name": "balance", "arguments": {"product": "prv1", "stations": 5}}])
    server.push(tool_calls=[{"name": "finish", "arguments": {"product": "prv1", "stations": finish_stations}}])


def test_llm_policy_plans_through_the_tools_and_recovers_from_bad_calls(scripted_llm, kb):
    script_valve(scripted_llm, OPTIMUM)
    client = LLMClient(scripted_llm.model, api_base=scripted_llm.url)
    out = run(Request("assemble one valve"), Context(kb=kb, scene=load_scene()), LLMPolicy(client))
    plan = out.plan
    assert scripted_llm.pending == 0 and len(scripted_llm.chat_requests) == 9
    assert [e.tool for e in out.trace] == ["find_product", "get_weather", "get_process", "locate", "get_process",
                                           "workstations", "balance", "balance", "finish"]
    errors = [e for e in out.trace if e.error]
    assert [e.tool for e in errors] == ["get_weather", "locate", "get_process", "balance"]
    assert "unknown tool" in errors[0].observation["error"] and "prv9" in errors[2].observation["error"]
    assert plan["trace"]["errors"] == 4 and plan["policy"] == "llm"
    assert plan["status"] == "complete" and plan["check"]["valid"] and plan["optimal"] and plan["cycle_time"] == 240
    # the model saw the tool schemas and, after each call, the observation
    last = scripted_llm.chat_requests[-1]
    assert {t["function"]["name"] for t in last["tools"]} >= {"find_product", "balance", "locate", "finish"}
    tool_msgs = [m for m in last["messages"] if m["role"] == "tool"]
    assert len(tool_msgs) == 8 and "unknown tool" in tool_msgs[1]["content"]


def test_llm_allocation_that_breaks_precedence_is_checked_not_trusted(scripted_llm, kb):
    wrong = [OPTIMUM[4], OPTIMUM[1], OPTIMUM[2], OPTIMUM[3], OPTIMUM[0]]
    script_valve(scripted_llm, wrong)
    client = LLMClient(scripted_llm.model, api_base=scripted_llm.url)
    plan = run(Request("assemble one valve"), Context(kb=kb, scene=load_scene()), LLMPolicy(client)).plan
    assert not plan["check"]["valid"] and not plan["check"]["task"]
    assert any("precedence" in v["message"] for v in plan["check"]["violations"])


def test_shots_come_from_other_products_never_the_planned_one(scripted_llm, tmp_path, monkeypatch):
    folder = tmp_path / "kb"
    folder.mkdir()
    shutil.copy(packaged_kb_dir() / "prv1.md", folder / "prv1.md")
    (folder / "cn1.txt").write_text(
        "Assembly Process for check valve cn1\n\n"
        "1. Install O-ring: fit O-ring p175 into plug p111. Tool: O-ring tool. Part: 1 O-ring p175, 1 plug p111.\n"
        "2. Apply torque: apply torque to product. Tool: thread tightening tool.\n", encoding="utf-8")
    from assemplanner.plan.scenes import generate_scene

    with open_knowledge_base(kb_dir=folder) as base:
        scene = generate_scene([base.load_product("prv1"), base.load_product("cn1")], 5, "both")
        scripted_llm.push(tool_calls=[{"name": "finish", "arguments": {"product": "prv1", "stations": OPTIMUM}}])
        client = LLMClient(scripted_llm.model, api_base=scripted_llm.url)
        run(Request("prv1"), Context(kb=base, scene=scene, kb_dir=folder), LLMPolicy(client, shots=1))
    messages = scripted_llm.chat_requests[0]["messages"]
    examples = [m["content"] for m in messages if m["role"] == "user" and m["content"].startswith("Example")]
    assert len(examples) == 1 and "cn1" in examples[0] and "prv1" not in examples[0]


def test_plan_cli_with_llm_policy_and_trace(scripted_llm, tmp_path):
    script_valve(scripted_llm, OPTIMUM)
    env = {**os.environ, **scripted_llm.env, "ASSEMPLANNER_HOME": str(tmp_path / "home"), "LITELLM_LOCAL_MODEL_COST_MAP": "True"}
    trace = tmp_path / "trace.jsonl"
    r = subprocess.run([CLI, "plan", "assemble one valve", "--policy", "llm", "--trace", str(trace), "--json"],
                       capture_output=True, text=True, env=env)
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout)["cycle_time"] == 240
    entries = [json.loads(x) for x in trace.read_text().splitlines()]
    assert len(entries) == 9 and sum(e["error"] for e in entries) == 4 and entries[0]["tokens"] > 0
    # the recorded trace reproduces the plan offline, with no model
    env.pop("ASSEMPLANNER_MODEL")
    r2 = subprocess.run([CLI, "plan", "assemble one valve", "--replay-trace", str(trace), "--json"],
                        capture_output=True, text=True, env=env)
    assert r2.returncode == 0, r2.stderr
    assert json.loads(r2.stdout)["stations"] == json.loads(r.stdout)["stations"]


def test_llm_policy_without_a_model_is_bad_input(tmp_path):
    env = {k: v for k, v in os.environ.items() if k != "ASSEMPLANNER_MODEL"}
    env["ASSEMPLANNER_HOME"] = str(tmp_path)
    r = subprocess.run([CLI, "plan", "prv1", "--policy", "llm"], capture_output=True, text=True, env=env)
    assert r.returncode == 2 and "--model" in r.stderr


def test_a_reply_without_a_tool_call_is_an_error_the_model_is_told(scripted_llm, kb):
    scripted_llm.push(text="I think station 1 should do everything.")
    scripted_llm.push(tool_calls=[{"name": "balance", "arguments": {"product": "prv1", "stations": 5}}])
    scripted_llm.push(tool_calls=[{"name": "finish", "arguments": {"product": "prv1", "stations": OPTIMUM}}])
    client = LLMClient(scripted_llm.model, api_base=scripted_llm.url)
    out = run(Request("prv1"), Context(kb=kb, scene=load_scene()), LLMPolicy(client))
    assert out.trace[0].error and out.plan["check"]["valid"]
    second = scripted_llm.chat_requests[1]["messages"]
    assert second[-1]["role"] == "user" and "Call one of the tools" in second[-1]["content"]
    assert all(c["function"]["name"] != "(no tool call)" for m in second for c in m.get("tool_calls") or [])


def test_bench_plan_scores_the_llm_policy_through_the_scripted_server(scripted_llm, tmp_path, monkeypatch):
    from assemplanner.bench.plan import run

    monkeypatch.setenv("ASSEMPLANNER_HOME", str(tmp_path / "home"))
    for k, v in scripted_llm.env.items():
        monkeypatch.setenv(k, v)
    script_valve(scripted_llm, OPTIMUM)
    data = Path(__file__).resolve().parents[1] / "benchmarks" / "data" / "assemplanner-paper"
    result = run(data, policy="llm", model=scripted_llm.model, ablations=False, only=["prv1"], paper_scene=False,
                 work=tmp_path / "kb")
    row = result.rows[0]
    assert row["policy"] == "llm" and row["products"] == 1 and row["task"] == 1.0 and row["optimal"] == 1.0
    assert scripted_llm.pending == 0
