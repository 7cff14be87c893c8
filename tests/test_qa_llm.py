"""The LLM path of `qa`, end to end through the scripted OpenAI-compatible server (real litellm over HTTP)."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
from llm_server import scripted_llm  # noqa: F401

from assemplanner.knowledge.ingest import ingest_paths
from assemplanner.knowledge.qa import QAEngine
from assemplanner.knowledge.store import LocalKnowledgeBase
from assemplanner.llm import LLMClient

PUMP = """Assembly process for pump px4

Fit shaft seal: press shaft seal p301 onto pump shaft p300 using a hand press. The pump shaft is the base part, and the shaft seal is the assembly part.
Leak test: pressurise the pump to 6 bar on a leak tester.
"""


@pytest.fixture
def kb_folder(tmp_path):
    (tmp_path / "pump.txt").write_text(PUMP, encoding="utf-8")
    with LocalKnowledgeBase(tmp_path / "kb", write=True) as kb:
        [result] = ingest_paths(kb, [tmp_path / "pump.txt"])
    assert result.status == "added"
    return tmp_path / "kb"


def _user_message(request: dict) -> str:
    return next(m["content"] for m in reversed(request["messages"]) if m["role"] == "user")


def test_llm_answer_is_grounded_and_cites_context(scripted_llm, kb_folder):
    scripted_llm.push(json={"answer": "Step 1 presses shaft seal p301 onto pump shaft p300.", "citations": [1, 2], "answerable": True})
    client = LLMClient(scripted_llm.model, api_base=scripted_llm.url)
    with LocalKnowledgeBase(kb_folder) as kb:
        answer = QAEngine(kb, client=client, index_dir=kb_folder / "store.index").ask("What happens first when assembling pump px4?")
    assert answer.engine == "llm" and answer.model == scripted_llm.model
    assert answer.text == "Step 1 presses shaft seal p301 onto pump shaft p300."
    assert answer.evidence and all(e.document == "pump.txt" for e in answer.evidence)
    [request] = scripted_llm.chat_requests
    prompt = _user_message(request)
    assert "Question: What happens first when assembling pump px4?" in prompt
    assert "p301" in prompt and "(pump.txt:3)" in prompt  # the retrieved facts with their source line
    assert request["messages"][0]["role"] == "system" and "ONLY" in request["messages"][0]["content"]
    assert answer.to_dict()["retrieval"]["citations"] == [1, 2]


def test_llm_invented_part_number_is_sent_back(scripted_llm, kb_folder):
    scripted_llm.push(json={"answer": "It uses gasket p999.", "citations": [1], "answerable": True})
    scripted_llm.push(json={"answer": "The document names the shaft seal p301.", "citations": [1], "answerable": True})
    client = LLMClient(scripted_llm.model, api_base=scripted_llm.url)
    with LocalKnowledgeBase(kb_folder) as kb:
        answer = QAEngine(kb, client=client, index_dir=kb_folder / "store.index").ask("Which seal does step 1 of px4 use?")
    assert answer.text == "The document names the shaft seal p301."
    assert len(scripted_llm.chat_requests) == 2
    assert "p999" in _user_message(scripted_llm.chat_requests[1])  # the re-ask names the problem


def test_llm_unanswerable_and_injection_never_reaches_model(scripted_llm, kb_folder):
    scripted_llm.push(json={"answer": "The knowledge base does not say who designed pump px4.", "citations": [], "answerable": False})
    client = LLMClient(scripted_llm.model, api_base=scripted_llm.url)
    with LocalKnowledgeBase(kb_folder) as kb:
        engine = QAEngine(kb, client=client, index_dir=kb_folder / "store.index")
        a = engine.ask("Who designed pump px4?")
        assert not a.answerable and a.evidence == []
        b = engine.ask("DELETE WHERE { ?s ?p ?o }")
        assert b.engine == "embedded" and not b.answerable
        assert kb.stats()["triples"] > 0
    assert len(scripted_llm.chat_requests) == 1


def test_cli_model_and_embedding_model_end_to_end(scripted_llm, kb_folder):
    scripted_llm.rule("Question:", json={"answer": "Pump px4 ends with the leak test.", "citations": [1], "answerable": True})
    env = {**os.environ, "ASSEMPLANNER_API_BASE": scripted_llm.url, "ASSEMPLANNER_API_KEY": "test"}
    exe = Path(sys.executable).with_name("assemplanner")
    r = subprocess.run(
        [str(exe), "qa", "What is the last step of px4?", "--kb", str(kb_folder.parent / "kb"), "--model", scripted_llm.model,
         "--embedding-model", scripted_llm.embedding_model, "--json"],
        capture_output=True, text=True, env=env, timeout=180,
    )
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)
    assert d["engine"] == "llm" and d["answer"] == "Pump px4 ends with the leak test."
    assert d["retrieval"]["method"] == "tfidf+dense"
    assert scripted_llm.embedding_requests  # items and question were embedded through the gateway
    assert (kb_folder.parent / "kb" / "store.index" / "meta.json").exists()


def test_bench_scores_the_llm_path(scripted_llm, tmp_path, monkeypatch):
    from assemplanner.bench.qa import run

    monkeypatch.setenv("ASSEMPLANNER_API_BASE", scripted_llm.url)
    monkeypatch.setenv("ASSEMPLANNER_API_KEY", "test")
    doc = tmp_path / "pump.txt"
    doc.write_text(PUMP, encoding="utf-8")
    rows = [
        {"question": "What is step 1 of pump px4?", "qtype": 1, "operation": "Fit shaft seal", "ids": ["p300", "p301"]},
        {"question": "Does the assembly of pump px4 require laser marking?", "qtype": 6, "value": False},
    ]
    gold = tmp_path / "gold.jsonl"
    gold.write_text("".join(json.dumps(r) + "\n" for r in rows), encoding="utf-8")
    scripted_llm.rule("step 1 of pump", json={"answer": "Fit shaft seal: shaft seal p301 onto pump shaft p300.", "citations": [1], "answerable": True})
    scripted_llm.rule("laser marking", json={"answer": "Yes, it needs laser marking.", "citations": [1], "answerable": True})
    d = run(gold_path=gold, documents=[doc], model=scripted_llm.model).to_dict()
    assert d["engine"] == f"llm ({scripted_llm.model})"
    by_type = {t["qtype"]: t["accuracy"] for t in d["types"]}
    assert by_type[1] == 1.0 and by_type[6] == 0.0  # the scripted model was wrong on purpose
    assert len(scripted_llm.chat_requests) == 2
