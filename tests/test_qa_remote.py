"""`qa` against a real SPARQL 1.1 server (`oxigraph serve` on 127.0.0.1): the queries are portable."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

from assemplanner.knowledge.ingest import ingest_paths
from assemplanner.knowledge.qa import QAEngine
from assemplanner.knowledge.store import RemoteKnowledgeBase

from oxigraph_server import endpoint  # noqa: F401


def test_questions_through_the_endpoint(endpoint, paper_dir):
    kb = RemoteKnowledgeBase(endpoint)
    [result] = ingest_paths(kb, [paper_dir / "QA" / "data_connector.txt"])
    assert result.status == "added"
    engine = QAEngine(kb)
    assert "p44" in engine.ask("What is step 1 of connector cm1?").text
    assert engine.ask("What is the next step after step 9 of connector cm1 assembly?").text.startswith("There is no next step")
    assert "insulator core p76" in engine.ask("Which part is the reference part in step 1 of cm1?").text
    assert engine.ask("Does the assembly of connector cm2 require laser marking?").text.startswith("Yes")
    assert engine.ask("Does the assembly of connector cm1 require laser marking?").text.startswith("No")
    assert "9 steps" in engine.ask("What is the complete assembly process of connector cm1?").text
    assert engine.ask("Which products require a hand press?").entities["products"] == ["cm9", "cm16", "cm18", "cm19"]


def test_cli_qa_with_endpoint_and_explain(endpoint, paper_dir, tmp_path):
    exe = Path(sys.executable).with_name("assemplanner")
    env = {**os.environ, "ASSEMPLANNER_HOME": str(tmp_path / "home"), "COLUMNS": "200"}
    run = lambda *a: subprocess.run([str(exe), *a], capture_output=True, text=True, env=env, timeout=120)  # noqa: E731
    assert run("kb", "ingest", str(paper_dir / "QA" / "data_connector.txt"), "--endpoint", endpoint).returncode == 0
    r = run("qa", "What parts and tools are needed for step 8 of connector cm1 assembly?", "--endpoint", endpoint, "--json", "--explain")
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)
    assert "p17" in d["answer"] and "p65" in d["answer"] and d["retrieval"]["hits"]
    assert list((tmp_path / "home" / "indexes").glob("*/meta.json"))  # the index of a remote store lives under home
