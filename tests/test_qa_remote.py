"""`qa` against a real SPARQL 1.1 server (`oxigraph serve` on 127.0.0.1): the queries are portable."""

from __future__ import annotations

import json
import os
import shutil
import socket
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

import pytest

from assemplanner.knowledge.ingest import ingest_paths
from assemplanner.knowledge.qa import QAEngine
from assemplanner.knowledge.store import RemoteKnowledgeBase

OXIGRAPH = shutil.which("oxigraph", path=os.path.dirname(sys.executable)) or shutil.which("oxigraph")


@pytest.fixture
def endpoint(tmp_path):
    if not OXIGRAPH:
        pytest.fail("the oxigraph server (PyPI package 'oxigraph', a test dependency) is not installed")
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    proc = subprocess.Popen(
        [OXIGRAPH, "serve", "--location", str(tmp_path / "server"), "--bind", f"127.0.0.1:{port}"],
        stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
    )
    url = f"http://127.0.0.1:{port}"
    deadline = time.monotonic() + 20
    while True:
        try:
            urllib.request.urlopen(url + "/query?query=ASK%7B%7D", timeout=1).read()
            break
        except OSError:
            if time.monotonic() > deadline or proc.poll() is not None:
                proc.kill()
                pytest.fail(f"oxigraph serve did not start: {proc.stderr.read().decode()[:500]}")
            time.sleep(0.1)
    yield url
    proc.terminate()
    proc.wait(timeout=10)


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
