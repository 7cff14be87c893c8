"""Every kb command against a real SPARQL 1.1 server: `oxigraph serve` on 127.0.0.1."""

from __future__ import annotations



from kbtools import cli, cli_json, write

from oxigraph_server import endpoint, free_port  # noqa: F401


def test_every_command_through_the_endpoint(endpoint, paper_dir, tmp_path):
    valve = paper_dir / "QA" / "data_valve.txt"
    res = cli_json("kb", "ingest", str(valve), "--endpoint", endpoint)
    assert res["results"][0]["status"] == "added" and res["location"] == endpoint
    assert cli_json("kb", "ingest", str(valve), "--endpoint", endpoint)["results"][0]["status"] == "unchanged"
    listed = cli_json("kb", "list", "--endpoint", endpoint)
    assert [d["name"] for d in listed["documents"]] == ["data_valve.txt"] and len(listed["products"]) == 19
    shown = cli_json("kb", "show", "cn3", "--endpoint", endpoint)
    assert [s["operation"] for s in shown["steps"]][:2] == ["Install steel ball", "Install spring"]
    q = cli_json("kb", "query", "SELECT (COUNT(DISTINCT ?p) AS ?n) WHERE { GRAPH ?g { ?p a ap:Product } }", "--endpoint", endpoint)
    assert q["results"]["bindings"][0]["n"]["value"] == "19"
    stats = cli_json("kb", "stats", "--endpoint", endpoint)
    assert stats["products"] == 19 and stats["documents"] == 1
    out = tmp_path / "export.nq"
    assert cli("kb", "export", "-f", "nquads", "-o", str(out), "--endpoint", endpoint).returncode == 0
    assert len(out.read_text().splitlines()) == stats["triples"]
    bad = write(tmp_path / "bad.txt", "Assembly Process for pump x1\n1. A: a. After: 3.\n")
    res = cli("kb", "ingest", str(bad), "--endpoint", endpoint)
    assert res.returncode == 2 and f"{bad}:2" in res.stderr
    assert cli_json("kb", "stats", "--endpoint", endpoint)["triples"] == stats["triples"]
    assert cli_json("kb", "remove", "data_valve.txt", "--endpoint", endpoint)["removed"]["name"] == "data_valve.txt"
    assert cli_json("kb", "stats", "--endpoint", endpoint)["triples"] == 0


def test_unreachable_endpoint_is_one_clear_error():
    res = cli("kb", "list", "--endpoint", f"http://127.0.0.1:{free_port()}")
    assert res.returncode == 3  # unavailable, not bad input
    assert "cannot reach the SPARQL server" in res.stderr and "Traceback" not in res.stderr
    res = cli("kb", "list", "--endpoint", "ftp://nowhere")
    assert res.returncode == 2 and "--endpoint" in res.stderr
