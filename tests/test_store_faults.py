"""Faults and concurrency on real stores: kills at each point of a write, concurrent first use,
a killed writer's log, concurrent writers and readers. Kills are real SIGKILLs, placed by
ASSEMPLANNER_KILL_AT (store._kill_point) so each point is hit every time."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from assemplanner.knowledge.ingest import ingest_paths
from assemplanner.knowledge.rdf import document_triples
from assemplanner.knowledge.store import COMMIT_LOCK_NAME, STAGING_PREFIX, SWAP_THRESHOLD, WAL_RECOVER_BYTES, LocalKnowledgeBase, wal_bytes
from kbtools import EXE, dump_nquads, write

PUMP = """Assembly Process for pump pm1

1. Insert shaft: insert the shaft. Tool: general tool. Part: 1 shaft p1. Time: 10 s.
2. Fit seal: fit the seal. Tool: O-ring tool. Part: 1 seal p2. Time: 5 s. After: 1.
"""

INGEST = (
    "import sys; from pathlib import Path; from assemplanner.knowledge.store import LocalKnowledgeBase;"
    "from assemplanner.knowledge.ingest import ingest_paths;"
    "kb = LocalKnowledgeBase(Path(sys.argv[1]), write=True);"
    "r = ingest_paths(kb, [Path(p) for p in sys.argv[2:]]); kb.close(); print(' '.join(x.status for x in r))"
)


def big_document(path: Path, products: int, tag: str = "z") -> Path:
    # About 880 statements per product: 30 products pass the swap threshold.
    return write(path, "\n".join(
        f"Assembly Process for pump {tag}{i}\n" + "".join(
            f"{k}. Step {k}: work on it. Tool: general tool. Part: 1 part {tag}{i}x{k}, 1 base b{i}. Time: {k} s.\n"
            for k in range(1, 31))
        for i in range(products)))


def run_ingest(kb_dir: Path, *docs: Path, kill_at: str | None = None, timeout: float = 300):
    env = dict(os.environ)
    env.pop("ASSEMPLANNER_KILL_AT", None)
    if kill_at:
        env["ASSEMPLANNER_KILL_AT"] = kill_at
    return subprocess.run([sys.executable, "-c", INGEST, str(kb_dir), *map(str, docs)],
                          capture_output=True, text=True, env=env, timeout=timeout)


def ingest(kb_dir: Path, *paths: Path):
    with LocalKnowledgeBase(kb_dir, write=True) as kb:
        return {r.name: r for r in ingest_paths(kb, list(paths))}


def leftovers(kb_dir: Path) -> list[str]:
    return sorted(p.name for p in kb_dir.glob(STAGING_PREFIX + "*"))


def test_a_large_document_takes_the_swap_and_reads_back_whole(tmp_path):
    kb_dir = tmp_path / "kb"
    ingest(kb_dir, write(tmp_path / "pump.txt", PUMP))
    big = big_document(tmp_path / "big.txt", 40)
    res = ingest(kb_dir, big)["big.txt"]
    assert res.status == "added" and res.triples >= SWAP_THRESHOLD
    with LocalKnowledgeBase(kb_dir) as kb:
        assert {d.name: d.triples for d in kb.documents()}["big.txt"] == res.triples
        assert len(kb.products()) == 41 and kb.load_product("z7").steps[29].parts[0].part_number == "z7x30"
    assert leftovers(kb_dir) == []
    # Replaced by a changed version (the old graph is removed in the copy), then unchanged.
    big_document(big, 35, tag="y")
    assert ingest(kb_dir, big)["big.txt"].status == "replaced"
    with LocalKnowledgeBase(kb_dir) as kb:
        ids = {p["id"] for p in kb.products()}
        assert len(ids) == 36 and "pm1" in ids and not any(i.startswith("z") for i in ids)
    before = dump_nquads(kb_dir)
    assert ingest(kb_dir, big)["big.txt"].status == "unchanged"
    assert dump_nquads(kb_dir) == before


@pytest.mark.parametrize("point", ["bulk-slice", "staged", "exchanged"])
def test_a_killed_large_ingest_leaves_the_store_as_it_was_or_whole(tmp_path, point):
    kb_dir = tmp_path / "kb"
    ingest(kb_dir, write(tmp_path / "pump.txt", PUMP))
    before = dump_nquads(kb_dir)
    big = big_document(tmp_path / "big.txt", 40)
    res = run_ingest(kb_dir, big, kill_at=point)
    assert res.returncode == -9, res.stderr
    after = dump_nquads(kb_dir)
    if point == "exchanged":  # killed after the one atomic step: the document is in, whole
        assert before < after
        assert len(after - before) == ingest(tmp_path / "fresh", big)["big.txt"].triples
    else:
        assert after == before
    # The next writer clears what the killed one left; the document then goes in normally.
    res = run_ingest(kb_dir, big)
    assert res.returncode == 0 and res.stdout.split() == ["unchanged" if point == "exchanged" else "added"]
    assert leftovers(kb_dir) == []
    with LocalKnowledgeBase(kb_dir) as kb:
        assert len(kb.products()) == 41


def test_a_killed_small_commit_is_whole_and_its_log_is_recovered_once(tmp_path):
    kb_dir = tmp_path / "kb"
    ingest(kb_dir, write(tmp_path / "pump.txt", PUMP))
    # Killed after its commit, before the flush: the transaction is in the write-ahead log.
    doc = write(tmp_path / "mid.txt", "\n".join(
        f"Assembly Process for fan f{i}\n" + "".join(f"{k}. Step {k}: work. Part: 1 part f{i}x{k}. Time: 1 s.\n" for k in range(1, 21))
        for i in range(30)))
    assert ingest(tmp_path / "probe", doc)["mid.txt"].triples < SWAP_THRESHOLD  # one transaction, not the swap
    res = run_ingest(kb_dir, doc, kill_at="committed")
    assert res.returncode == -9
    left = wal_bytes(kb_dir / "store")
    assert left > 1 << 20  # the unflushed log of the commit
    with LocalKnowledgeBase(kb_dir) as kb:  # the commit is whole
        assert len(kb.products()) == 31
    if left > WAL_RECOVER_BYTES:
        assert wal_bytes(kb_dir / "store") < WAL_RECOVER_BYTES  # the first reader recovered it, as a writer


def test_a_large_leftover_log_is_recovered_by_the_first_reader(tmp_path):
    kb_dir = tmp_path / "kb"
    ingest(kb_dir, write(tmp_path / "pump.txt", PUMP))
    # A writer killed after a commit of ~100,000 statements, before anything flushed its log.
    script = (
        "import sys, os, signal; import pyoxigraph as ox; s = ox.Store(sys.argv[1]);"
        "s.update('INSERT DATA { GRAPH <https://assemplanner.org/graph/extra> { ' + "
        "' '.join(f'<urn:s{i}> <urn:p> \"value {i}\" .' for i in range(100000)) + ' } }');"
        "os.kill(os.getpid(), signal.SIGKILL)"
    )
    assert subprocess.run([sys.executable, "-c", script, str(kb_dir / "store")]).returncode == -9
    assert wal_bytes(kb_dir / "store") > WAL_RECOVER_BYTES
    with LocalKnowledgeBase(kb_dir) as kb:
        assert kb.select("SELECT (COUNT(*) AS ?n) WHERE { GRAPH ?g { ?s <urn:p> ?o } }")[0]["n"].value == "100000"
    assert wal_bytes(kb_dir / "store") < WAL_RECOVER_BYTES  # recovered once; later readers replay nothing


def test_killed_while_creating_leaves_no_store_and_the_next_open_builds_it(tmp_path):
    kb_dir = tmp_path / "plant"
    write(kb_dir / "pump.txt", PUMP)
    code = ("import sys; from pathlib import Path; from assemplanner.knowledge.opening import open_knowledge_base;"
            "open_knowledge_base(kb_dir=Path(sys.argv[1])).close()")
    env = dict(os.environ, ASSEMPLANNER_KILL_AT="creating")
    assert subprocess.run([sys.executable, "-c", code, str(kb_dir)], env=env).returncode == -9
    assert not (kb_dir / "store").exists() and leftovers(kb_dir)
    env.pop("ASSEMPLANNER_KILL_AT")
    assert subprocess.run([sys.executable, "-c", code, str(kb_dir)], env=env).returncode == 0
    assert (kb_dir / "store" / "CURRENT").exists() and leftovers(kb_dir) == []


def _stats_concurrently(n: int, env: dict, *args: str) -> list[subprocess.CompletedProcess]:
    procs = [subprocess.Popen([EXE, "kb", "stats", "--json", *args], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                              text=True, env=env) for _ in range(n)]
    return [subprocess.CompletedProcess(p.args, p.wait(timeout=300), *p.communicate()) for p in procs]


def test_concurrent_first_use_of_the_default_store(tmp_path):
    for attempt in range(3):
        env = dict(os.environ, ASSEMPLANNER_HOME=str(tmp_path / f"home{attempt}"), ASSEMPLANNER_LOCK_TIMEOUT="120")
        runs = _stats_concurrently(4, env)
        for r in runs:
            assert r.returncode == 0 and "Traceback" not in r.stderr, r.stderr
        counts = {json.loads(r.stdout)["triples"] for r in runs}
        assert len(counts) == 1 and counts.pop() > 0


def test_concurrent_first_use_of_a_folder(tmp_path):
    for attempt in range(3):
        kb_dir = tmp_path / f"plant{attempt}"
        write(kb_dir / "pump.txt", PUMP)
        big_document(kb_dir / "big.txt", 30)
        runs = _stats_concurrently(3, dict(os.environ, ASSEMPLANNER_LOCK_TIMEOUT="120"), "--kb", str(kb_dir))
        for r in runs:
            assert r.returncode == 0 and "Traceback" not in r.stderr, r.stderr
        assert [json.loads(r.stdout)["products"] for r in runs] == [31, 31, 31]


def test_readers_during_a_large_ingest_see_before_or_after_never_between(tmp_path):
    kb_dir = tmp_path / "kb"
    ingest(kb_dir, write(tmp_path / "pump.txt", PUMP))
    big = big_document(tmp_path / "big.txt", 60)
    writer = subprocess.Popen([sys.executable, "-c", INGEST, str(kb_dir), str(big)], stdout=subprocess.PIPE, text=True,
                              env=dict(os.environ, ASSEMPLANNER_LOCK_TIMEOUT="120"))
    seen = set()
    reader = (
        "import sys, os; from pathlib import Path; from assemplanner.knowledge.store import LocalKnowledgeBase;"
        "kb = LocalKnowledgeBase(Path(sys.argv[1])); print(len(kb.products()), sum(d.triples for d in kb.documents()))"
    )
    env = dict(os.environ, ASSEMPLANNER_LOCK_TIMEOUT="120")
    while writer.poll() is None:
        r = subprocess.run([sys.executable, "-c", reader, str(kb_dir)], capture_output=True, text=True, env=env)
        assert r.returncode == 0, r.stderr
        seen.add(tuple(map(int, r.stdout.split())))
    assert writer.wait() == 0 and writer.stdout.read().split() == ["added"]
    with LocalKnowledgeBase(kb_dir) as kb:
        final = (len(kb.products()), sum(d.triples for d in kb.documents()))
    small = (1, ingest(tmp_path / "p", tmp_path / "pump.txt")["pump.txt"].triples)
    assert seen <= {small, final}


def test_a_reader_holds_commits_back_only_while_open(tmp_path, monkeypatch):
    from assemplanner.errors import StoreBusy

    kb_dir = tmp_path / "kb"
    ingest(kb_dir, write(tmp_path / "pump.txt", PUMP))
    monkeypatch.setenv("ASSEMPLANNER_LOCK_TIMEOUT", "0.3")
    reader = LocalKnowledgeBase(kb_dir)
    try:
        with LocalKnowledgeBase(kb_dir, write=True) as kb:  # a writer can open beside a reader
            with pytest.raises(StoreBusy, match="in use by another process"):
                kb.remove_document("pump.txt")  # but not commit under it
    finally:
        reader.close()
    with LocalKnowledgeBase(kb_dir, write=True) as kb:
        kb.remove_document("pump.txt")
    assert (kb_dir / COMMIT_LOCK_NAME).exists()


def test_statements_are_unique_without_a_final_pass(tmp_path):
    from assemplanner.knowledge.ingest import read_document

    doc = write(tmp_path / "dup.md", "# Assembly process for pump pm9\n\n| Op | Operation | Tool | Parts |\n|---|---|---|---|\n"
                "| 10 | Press | press; Press; press | 2 pin P1 ; pin p1; bolt b2 |\n| 20 | Fit | press | bolt b2 |\n")
    _doc, graphs = read_document(doc)
    (statements,) = graphs.values()
    assert len(statements) == len(set(statements))
    assert statements == list(dict.fromkeys(document_triples(_doc)))


def test_a_read_only_open_retries_when_a_writer_rotated_its_log_away(tmp_path):
    """The race behind a once-flaky concurrent first use: a writer's open deletes the log a reader's open
    listed a moment before, and RocksDB reports it as FileNotFoundError, not as corruption."""
    import pyoxigraph as ox

    from assemplanner.knowledge.store import _open_read_only

    ingest(tmp_path / "kb", write(tmp_path / "pump.txt", PUMP))
    where = str(tmp_path / "kb" / "store")
    failures = [FileNotFoundError(f"IO error: No such file or directory: While opening a file for sequentially reading: {where}/000008.log: No such file or directory")]

    class RacingOx:
        class Store:
            @staticmethod
            def read_only(path):
                if failures:
                    raise failures.pop()
                return ox.Store.read_only(path)

    store = _open_read_only(RacingOx, where)
    assert not failures and len(store) > 0
    failures.extend([FileNotFoundError("IO error: No such file or directory")] * 5)
    with pytest.raises(FileNotFoundError):
        _open_read_only(RacingOx, where)
