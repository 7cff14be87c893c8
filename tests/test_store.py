"""The store on real on-disk pyoxigraph databases in temporary folders."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from assemplanner.errors import InputError, StoreBusy
from assemplanner.knowledge.ingest import ingest_paths
from assemplanner.knowledge.opening import open_knowledge_base
from assemplanner.knowledge.store import LocalKnowledgeBase
from kbtools import dump_nquads, write

PUMP = """Assembly Process for pump pm1

1. Insert shaft: insert the shaft. Tool: general tool. Part: 1 shaft p1. Time: 10 s.
2. Fit seal: fit the seal. Tool: O-ring tool. Part: 1 seal p2. Time: 5 s. After: 1.
"""


def ingest(kb_dir: Path, *paths: Path):
    with LocalKnowledgeBase(kb_dir, write=True) as kb:
        return {r.name: r for r in ingest_paths(kb, list(paths))}


def test_reingest_unchanged_changes_nothing(tmp_path, paper_dir):
    kb_dir = tmp_path / "kb"
    first = ingest(kb_dir, paper_dir / "QA" / "data_valve.txt")
    assert first["data_valve.txt"].status == "added"
    before = dump_nquads(kb_dir)
    second = ingest(kb_dir, paper_dir / "QA" / "data_valve.txt")
    assert second["data_valve.txt"].status == "unchanged"
    assert dump_nquads(kb_dir) == before and len(before) == first["data_valve.txt"].triples


def test_changed_document_replaces_its_graph_only(tmp_path, paper_dir):
    kb_dir = tmp_path / "kb"
    doc = write(tmp_path / "docs" / "pump.txt", PUMP)
    ingest(kb_dir, doc, paper_dir / "QA" / "data_valve.txt")
    write(doc, PUMP.replace("Time: 5 s", "Time: 7 s").replace("Part: 1 seal p2", "Part: 1 lip seal p3"))
    res = ingest(kb_dir, doc)
    assert res["pump.txt"].status == "replaced"
    with LocalKnowledgeBase(kb_dir) as kb:
        p = kb.load_product("pm1")
        assert p.steps[1].duration == 7 and [u.part_number for u in p.steps[1].parts] == ["p3"]
        assert not kb.select("PREFIX ap: <https://assemplanner.org/ns#> SELECT ?u WHERE { GRAPH ?g { ?u ap:part ?p . ?p ap:partNumber \"p2\" } }")
        assert len(kb.products()) == 20  # the valves are untouched


def test_remove_document(tmp_path, paper_dir):
    kb_dir = tmp_path / "kb"
    doc = write(tmp_path / "pump.txt", PUMP)
    ingest(kb_dir, doc)
    alone = dump_nquads(kb_dir)
    ingest(kb_dir, paper_dir / "QA" / "data_valve.txt")
    with LocalKnowledgeBase(kb_dir, write=True) as kb:
        kb.remove_document("data_valve.txt")
        with pytest.raises(InputError, match="no document named"):
            kb.remove_document("data_valve.txt")
    assert dump_nquads(kb_dir) == alone


def test_failed_document_leaves_store_exactly_as_it_was(tmp_path):
    kb_dir = tmp_path / "kb"
    good = write(tmp_path / "pump.txt", PUMP)
    ingest(kb_dir, good)
    before = dump_nquads(kb_dir)
    # A changed version of the same document that is broken: step 2 comes after a step that does not exist.
    write(good, PUMP.replace("After: 1.", "After: 9."))
    other_bad = write(tmp_path / "cycle.txt", "Assembly Process for fan f1\n1. A: a. After: 2.\n2. B: b. After: 1.\n")
    fine = write(tmp_path / "fan.txt", "Assembly Process for fan f2\n1. A: a.\n")
    res = ingest(kb_dir, good, other_bad, fine)
    assert res["pump.txt"].status == "failed" and "step 9, which does not exist" in res["pump.txt"].error
    assert res["pump.txt"].error.startswith(f"{good}:4")
    assert res["cycle.txt"].status == "failed" and "cycle" in res["cycle.txt"].error
    assert res["fan.txt"].status == "added"
    after = dump_nquads(kb_dir)
    assert before <= after
    with LocalKnowledgeBase(kb_dir) as kb:
        assert sorted(d.name for d in kb.documents()) == ["fan.txt", "pump.txt"]
        assert kb.load_product("pm1").steps[1].predecessors == [1]  # the old, good version


def test_second_writer_gets_a_clear_in_use_error(tmp_path, monkeypatch):
    kb_dir = tmp_path / "kb"
    holder = subprocess.Popen(
        [sys.executable, "-c",
         "import sys, time; from pathlib import Path; from assemplanner.knowledge.store import LocalKnowledgeBase;"
         f"kb = LocalKnowledgeBase(Path({str(kb_dir)!r}), write=True); print('held', flush=True); time.sleep(30)"],
        stdout=subprocess.PIPE, text=True,
    )
    try:
        assert holder.stdout.readline().strip() == "held"
        monkeypatch.setenv("ASSEMPLANNER_LOCK_TIMEOUT", "0.3")
        with pytest.raises(StoreBusy, match=rf"in use by another process \(pid {holder.pid}\)"):
            LocalKnowledgeBase(kb_dir, write=True)
    finally:
        holder.kill()
        holder.wait()
    # Once the holder is gone (even killed), the lock is free again.
    with LocalKnowledgeBase(kb_dir, write=True):
        pass


def test_two_concurrent_writers_both_land(tmp_path):
    kb_dir = tmp_path / "kb"
    docs = []
    for k in range(2):
        text = "\n".join([f"Assembly Process for pump q{k}{i}\n1. A: a. Time: 1 s.\n2. B: b. Time: 2 s.\n" for i in range(150)])
        docs.append(write(tmp_path / f"batch{k}.txt", text))
    script = (
        "import sys; from pathlib import Path; from assemplanner.knowledge.store import LocalKnowledgeBase;"
        "from assemplanner.knowledge.ingest import ingest_paths;"
        "kb = LocalKnowledgeBase(Path(sys.argv[1]), write=True);"
        "r = ingest_paths(kb, [Path(sys.argv[2])]); kb.close(); print(r[0].status)"
    )
    env = dict(os.environ, ASSEMPLANNER_LOCK_TIMEOUT="60")
    procs = [subprocess.Popen([sys.executable, "-c", script, str(kb_dir), str(d)], stdout=subprocess.PIPE, text=True, env=env) for d in docs]
    outs = [p.communicate(timeout=120)[0].strip() for p in procs]
    assert outs == ["added", "added"]
    with LocalKnowledgeBase(kb_dir) as kb:
        assert len(kb.products()) == 300


def test_kill_during_ingest_loses_nothing_committed(tmp_path):
    kb_dir = tmp_path / "kb"
    first = write(tmp_path / "pump.txt", PUMP)
    ingest(kb_dir, first)
    committed = dump_nquads(kb_dir)
    big = write(tmp_path / "big.txt", "\n".join(
        f"Assembly Process for pump z{i}\n" + "".join(f"{k}. Step {k}: work. Part: 1 part p{i}x{k}. Time: 1 s.\n" for k in range(1, 30))
        for i in range(400)))
    proc = subprocess.Popen(
        [sys.executable, "-c",
         "import sys; from pathlib import Path; from assemplanner.knowledge.store import LocalKnowledgeBase;"
         "from assemplanner.knowledge.ingest import ingest_paths;"
         "kb = LocalKnowledgeBase(Path(sys.argv[1]), write=True); print('go', flush=True);"
         "ingest_paths(kb, [Path(sys.argv[2])])", str(kb_dir), str(big)],
        stdout=subprocess.PIPE, text=True,
    )
    assert proc.stdout.readline().strip() == "go"
    time.sleep(0.5)
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    after = dump_nquads(kb_dir)
    assert committed <= after  # what was committed before is still there
    with LocalKnowledgeBase(kb_dir) as kb:
        names = {d.name for d in kb.documents()}
        assert "pump.txt" in names
        if "big.txt" in names:  # the write finished before the kill: then it is whole
            assert len(kb.products()) == 401


def test_export_reimports_to_the_same_graph(tmp_path, paper_dir):
    import rdflib
    from rdflib.compare import isomorphic

    kb_dir = tmp_path / "kb"
    ingest(kb_dir, paper_dir / "QA" / "data_valve.txt", write(tmp_path / "pump.txt", PUMP))
    with LocalKnowledgeBase(kb_dir) as kb:
        trig = kb.dump("trig")
        nquads = kb.dump("nquads")
        turtle = kb.dump("turtle")
        jsonld = kb.dump("jsonld")
    original = rdflib.Dataset()
    original.parse(data=nquads, format="nquads")
    # Restore the TriG export into a fresh knowledge base: the same documents, the same quads.
    restored_dir = tmp_path / "restored"
    export = tmp_path / "backup.trig"
    export.write_bytes(trig)
    ingest(restored_dir, export)
    with LocalKnowledgeBase(restored_dir) as kb:
        assert sorted(d.name for d in kb.documents()) == ["data_valve.txt", "pump.txt"]
        again = kb.dump("nquads")
    back = rdflib.Dataset()
    back.parse(data=again, format="nquads")
    for g in original.graphs():
        if len(g) == 0:
            continue
        assert isomorphic(g, back.graph(g.identifier)), g.identifier
    union = rdflib.Graph()
    for s, p, o, _ in original.quads((None, None, None, None)):
        union.add((s, p, o))
    for data, fmt in ((turtle, "turtle"), (jsonld, "json-ld")):
        assert isomorphic(union, rdflib.Graph().parse(data=data, format=fmt)), fmt


def test_reading_a_folder_kb_builds_its_store_from_the_documents(tmp_path):
    kb_dir = tmp_path / "plant"
    write(kb_dir / "pump.txt", PUMP)
    with open_knowledge_base(kb_dir=kb_dir) as kb:
        assert kb.load_product("PM1").steps[0].operation == "Insert shaft"
    assert (kb_dir / "store" / "CURRENT").exists()


def test_hostile_strings_stay_data(tmp_path):
    kb_dir = tmp_path / "kb"
    nasty = 'x" } ; DROP ALL ; INSERT DATA { <urn-b> <urn-d> "e \\'
    doc = write(tmp_path / "evil.txt", f"Assembly Process for pump e1\n1. Install {nasty}: {nasty}\\n \u0007?. Tool: {nasty}. Part: 1 {nasty} p1.\n")
    assert ingest(kb_dir, doc)["evil.txt"].status == "added"
    with LocalKnowledgeBase(kb_dir) as kb:
        step = kb.load_product("e1").steps[0]
        assert step.operation == f"Install {nasty}" and any("INSERT DATA" in t for t in step.tools)
        assert kb.select("SELECT ?s WHERE { GRAPH ?g { ?s ?p ?o } FILTER(CONTAINS(STR(?o), ?x)) }", x=nasty)
        assert not kb.select("SELECT ?s WHERE { GRAPH ?g { ?s ?p ?o } FILTER(CONTAINS(STR(?o), ?x)) }", x=nasty + "!")
