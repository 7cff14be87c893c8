"""`kb query` on the embedded store: no updates, no network unless asked, errors in the user's own positions."""

from __future__ import annotations

import json
import socket
import threading

import pytest

from kbtools import cli, dump_nquads, write

from oxigraph_server import endpoint, free_port  # noqa: F401

PUMP = "Assembly Process for pump pm1\n1. Insert shaft: insert it. Tool: press. Part: 1 shaft p1. Time: 10 s.\n"


@pytest.fixture
def kb_dir(tmp_path):
    folder = tmp_path / "plant"
    write(folder / "pump.txt", PUMP)
    assert cli("kb", "stats", "--kb", str(folder)).returncode == 0  # builds the store
    return folder


@pytest.mark.parametrize("update", [
    "DROP ALL",
    "INSERT DATA { GRAPH <urn:g> { <urn:a> <urn:b> <urn:c> } }",
    "LOAD <http://127.0.0.1:9/x.ttl>",
    "CLEAR ALL",
    "PREFIX ex: <urn:x#>\nDELETE WHERE { GRAPH ?g { ?s ?p ?o } }",
    "# a comment\nwith <urn:g> delete { ?s ?p ?o } where { ?s ?p ?o }",
])
def test_updates_are_refused_with_a_clear_message(kb_dir, update):
    before = dump_nquads(kb_dir)
    res = cli("kb", "query", update, "--kb", str(kb_dir))
    assert res.returncode == 2 and "Traceback" not in res.stderr
    assert "updates are not allowed here" in res.stderr and "kb ingest or kb remove" in res.stderr
    line = 2 if "\n" in update else 1
    assert f" at {line}:1)" in res.stderr
    assert dump_nquads(kb_dir) == before and before


def _listener():
    """A loopback socket that records whether anyone connected."""
    sock = socket.socket()
    sock.bind(("127.0.0.1", 0))
    sock.listen(5)
    sock.settimeout(0.2)
    hits = []
    stop = threading.Event()

    def run():
        while not stop.is_set():
            try:
                conn, _ = sock.accept()
                hits.append(1)
                conn.close()
            except OSError:
                pass

    threading.Thread(target=run, daemon=True).start()
    return sock.getsockname()[1], hits, lambda: (stop.set(), sock.close())


def test_service_does_not_reach_the_network_unless_allowed(kb_dir, endpoint):
    port, hits, stop = _listener()
    try:
        q = f"SELECT * WHERE {{ SERVICE <http://127.0.0.1:{port}/sparql> {{ ?s ?p ?o }} }}"
        res = cli("kb", "query", q, "--kb", str(kb_dir))
        assert res.returncode == 2 and "--allow-service" in res.stderr and "SERVICE at 1:18" in res.stderr
        assert hits == []
    finally:
        stop()
    # Asked for: the embedded store fetches from the named server (a real one here).
    q = (f"SELECT ?n WHERE {{ SERVICE <{endpoint}/query> {{ SELECT (COUNT(*) AS ?n) WHERE {{ ?s ?p ?o }} }} }}")
    res = cli("kb", "query", q, "--kb", str(kb_dir), "--allow-service", "--json")
    assert res.returncode == 0, res.stderr
    assert json.loads(res.stdout)["results"]["bindings"][0]["n"]["value"] == "0"
    # A dead server is an unavailable resource (exit 3), in one line.
    q = f"SELECT * WHERE {{ SERVICE <http://127.0.0.1:{free_port()}/sparql> {{ ?s ?p ?o }} }}"
    res = cli("kb", "query", q, "--kb", str(kb_dir), "--allow-service")
    assert res.returncode == 3 and "Traceback" not in res.stderr and len(res.stderr.splitlines()) == 1


def test_the_word_service_elsewhere_is_fine(kb_dir):
    q = 'SELECT ?service WHERE { ?service ap:operationName ?n FILTER(?n != "SERVICE") } # service'
    res = cli("kb", "query", q, "--kb", str(kb_dir), "--json")
    assert res.returncode == 0, res.stderr


def test_syntax_errors_point_into_the_users_text(kb_dir):
    res = cli("kb", "query", "SELECT * WHERE {\n  ?s ?p }", "--kb", str(kb_dir))
    assert res.returncode == 2 and "2:" in res.stderr and "Traceback" not in res.stderr
    # ap: and the other vocabulary prefixes are declared without moving the user's columns.
    res = cli("kb", "query", "SELECT ?x WHERE { ?x a ap:Product . ?x ap:bogus ?y ?z }", "--kb", str(kb_dir))
    assert res.returncode == 2 and "1:" in res.stderr.split("syntax error", 1)[1][:20]


def test_an_undeclared_prefix_is_named(kb_dir):
    res = cli("kb", "query", "SELECT ?s WHERE {\n  ?s a zz:Pump }", "--kb", str(kb_dir))
    assert res.returncode == 2
    assert "prefix zz: at 2:8 is not declared" in res.stderr and "ap:" in res.stderr
    assert len(res.stderr) < 400 and "\\u" not in res.stderr


def test_a_busy_store_exits_3(kb_dir):
    import subprocess
    import sys

    holder = subprocess.Popen(
        [sys.executable, "-c",
         "import sys, time; from pathlib import Path; from assemplanner.knowledge.store import LocalKnowledgeBase;"
         f"kb = LocalKnowledgeBase(Path({str(kb_dir)!r}), write=True); print('held', flush=True); time.sleep(60)"],
        stdout=subprocess.PIPE, text=True)
    try:
        assert holder.stdout.readline().strip() == "held"
        doc = write(kb_dir.parent / "fan.txt", "Assembly Process for fan f1\n1. A: a.\n")
        res = cli("kb", "ingest", str(doc), "--kb", str(kb_dir), env={"ASSEMPLANNER_LOCK_TIMEOUT": "0.3"})
        assert res.returncode == 3 and f"pid {holder.pid}" in res.stderr and "Traceback" not in res.stderr
    finally:
        holder.kill()
        holder.wait()


def test_qa_exit_codes(kb_dir):
    assert cli("qa", "", "--kb", str(kb_dir)).returncode == 2
    refused = cli("qa", "DROP ALL", "--kb", str(kb_dir))
    assert refused.returncode == 1 and refused.stdout.strip()
    assert cli("qa", "How many steps does pump pm1 have?", "--kb", str(kb_dir)).returncode == 0


def test_a_servers_syntax_error_points_into_the_users_text_too(kb_dir, endpoint):
    """The remote store declares the vocabulary's prefixes before the user's text on line 1; an error's
    position is still the user's own, the same as the embedded store gives (issue 14, item 10)."""
    for q in ("SELECT ?x WHERE { ?x a ap:Product . ?x ap:bogus ?y ?z }", "SELECT * WHERE {\n  ?s ?p }"):
        local = cli("kb", "query", q, "--kb", str(kb_dir))
        remote = cli("kb", "query", q, "--endpoint", endpoint)
        assert local.returncode == remote.returncode == 2 and "Traceback" not in remote.stderr
        assert "syntax error" in remote.stderr
        assert remote.stderr.split("syntax error", 1)[1] == local.stderr.split("syntax error", 1)[1]
