"""Two-layer retrieval: the TF-IDF vector index beside the store, its rebuild, the one-hop subgraph."""

from __future__ import annotations

import json

import numpy as np
import pytest
from llm_server import scripted_llm  # noqa: F401

from assemplanner.knowledge.ingest import ingest_paths
from assemplanner.knowledge.retrieval import Retriever, default_index_dir, features, format_context
from assemplanner.knowledge.store import LocalKnowledgeBase, RemoteKnowledgeBase
from assemplanner.llm import LLMClient

PUMP = """Assembly process for pump px4

Fit shaft seal: press shaft seal p301 onto pump shaft p300 using a hand press. The pump shaft is the base part, and the shaft seal is the assembly part.
Leak test: pressurise the pump to 6 bar on a leak tester.
"""


@pytest.fixture
def kb_folder(tmp_path, paper_dir):
    with LocalKnowledgeBase(tmp_path / "kb", write=True) as kb:
        results = ingest_paths(kb, [paper_dir / "QA" / "data_connector.txt"])
    assert results[0].status == "added"
    return tmp_path / "kb"


def test_index_lives_beside_the_store_and_covers_every_kind(kb_folder):
    with LocalKnowledgeBase(kb_folder) as kb:
        r = Retriever(kb)
        r.ensure()
        assert r.index_dir == kb_folder / "store.index" and r.rebuilt
        kinds = {it.kind for it in r.items}
        assert kinds == {"product", "step", "part", "tool"}
        assert sum(1 for it in r.items if it.kind == "step") == 176
        assert (kb_folder / "store.index" / "meta.json").exists()


def test_hits_for_part_numbers_names_and_typos(kb_folder):
    with LocalKnowledgeBase(kb_folder) as kb:
        r = Retriever(kb)
        top = r.search("insulator core p76", k=3)
        assert top[0].item.iri.endswith("/part/p76")
        assert any(h.item.iri.endswith("/cm1/step/1") for h in top)
        typo = r.search("electric screwdrivr", k=1)[0]
        assert typo.item.kind == "tool" and "electric screwdriver" in typo.item.text
        step = r.search("claw check tooling inspect positioning spring direction cm7", k=1)[0]
        assert step.item.iri.endswith("/cm7/step/5") and step.item.line == 67 and step.item.document == "data_connector.txt"


def test_one_hop_subgraph_has_sources(kb_folder):
    with LocalKnowledgeBase(kb_folder) as kb:
        result = Retriever(kb).retrieve("cm1 step 8: place 6 assemblies into the bottoming tooling and tighten each screw", k=1)
        [hit] = result.hits
        assert hit.item.iri.endswith("/cm1/step/8")
        names = {t.object for t in result.triples if t.predicate == "ap:partName"}
        assert {"screw bottoming tooling", "M4 composite slot screw"} <= names
        assert all(t.document == "data_connector.txt" for t in result.triples)
        assert {t.line for t in result.triples if t.predicate == "ap:partName"} == {10}
        lines = format_context(result)
        assert lines[0].startswith("[1] step product/cm1/step/8") and "(data_connector.txt:10)" in lines[0]
        assert result.queries and "VALUES ?hit" in result.queries[0][0]


def test_index_is_reused_then_rebuilt_when_documents_change(kb_folder, tmp_path):
    with LocalKnowledgeBase(kb_folder) as kb:
        Retriever(kb).ensure()
        again = Retriever(kb)
        again.ensure()
        assert not again.rebuilt and len(again.items) > 0
    (tmp_path / "pump.txt").write_text(PUMP, encoding="utf-8")
    with LocalKnowledgeBase(kb_folder, write=True) as kb:
        ingest_paths(kb, [tmp_path / "pump.txt"])
    with LocalKnowledgeBase(kb_folder) as kb:
        r = Retriever(kb)
        hits = r.search("shaft seal pump", k=2)
        assert r.rebuilt and hits[0].item.document == "pump.txt"
        assert len(list((kb_folder / "store.index").glob("index-*.npz"))) == 1  # the old arrays are gone


def test_a_damaged_index_is_rebuilt_not_trusted(kb_folder):
    with LocalKnowledgeBase(kb_folder) as kb:
        Retriever(kb).ensure()
        meta = kb_folder / "store.index" / "meta.json"
        data = json.loads(meta.read_text())
        (kb_folder / "store.index" / data["arrays"]).write_bytes(b"not an npz")
        r = Retriever(kb)
        assert r.search("insulator core p76", k=1)[0].item.iri.endswith("/part/p76")
        assert r.rebuilt


def test_features_match_word_starts_and_part_numbers():
    a, b = features("p44"), features("socket part p44")
    assert set(a) <= set(b)
    assert not set(features("p4")) >= set(features("p44"))


def test_remote_endpoint_index_goes_under_home(tmp_path, monkeypatch):
    monkeypatch.setenv("ASSEMPLANNER_HOME", str(tmp_path / "home"))
    kb = RemoteKnowledgeBase("http://127.0.0.1:9/")
    assert default_index_dir(kb).parent == tmp_path / "home" / "indexes"


def test_dense_embeddings_through_the_gateway(scripted_llm, kb_folder):
    client = LLMClient(scripted_llm.embedding_model, api_base=scripted_llm.url)
    with LocalKnowledgeBase(kb_folder) as kb:
        r = Retriever(kb, embedding_client=client, index_dir=kb_folder / "dense.index")
        result = r.retrieve("insulator core p76", k=3)
        assert result.method == "tfidf+dense"
        # The score is the mean of the TF-IDF cosine and the dense cosine (the scripted
        # server's vectors are deterministic, so the expectation can be computed here).
        plain = Retriever(kb, index_dir=kb_folder / "plain.index")
        plain.ensure()
        tfidf = plain._sparse.scores("insulator core p76")
        q = np.array(scripted_llm.vector("insulator core p76"))
        for h in result.hits:
            i = next(k for k, it in enumerate(plain.items) if it.iri == h.item.iri)
            dense = float(q @ np.array(scripted_llm.vector(h.item.text)))
            assert h.score == pytest.approx(0.5 * tfidf[i] + 0.5 * dense, abs=1e-4)
        items = len(r.items)
        texts = [t for req in scripted_llm.embedding_requests for t in (req["input"] if isinstance(req["input"], list) else [req["input"]])]
        assert len(texts) == items + 1  # every item once, then the question
        meta = json.loads((kb_folder / "dense.index" / "meta.json").read_text())
        assert meta["embedding_model"] == scripted_llm.embedding_model
