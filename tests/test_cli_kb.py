"""The kb commands as a process engineer runs them: the real console script, real stores."""

from __future__ import annotations

import json

from kbtools import cli, cli_json, write


def test_paper_documents_end_to_end(tmp_path, paper_dir):
    kb = str(tmp_path / "kb")
    res = cli("kb", "ingest", str(paper_dir / "QA" / "data_connector.txt"), str(paper_dir / "QA" / "data_valve.txt"), "--kb", kb)
    assert res.returncode == 0, res.stderr
    assert "added" in res.stdout
    count = cli_json("kb", "query", "SELECT ?family (COUNT(DISTINCT ?p) AS ?n) WHERE { ?p a ap:Product ; ap:productKind ?kind "
                     "BIND(IF(STRENDS(?kind, 'valve'), 'valve', ?kind) AS ?family) } GROUP BY ?family ORDER BY ?family", "--kb", kb)
    counts = {b["family"]["value"]: int(b["n"]["value"]) for b in count["results"]["bindings"]}
    assert counts == {"connector": 19, "valve": 19}
    cm1 = cli_json("kb", "show", "cm1", "--kb", kb)
    assert len(cm1["steps"]) == 9 and cm1["kind"] == "connector"
    step1 = cm1["steps"][0]
    assert step1["operation"] == "Install socket part"
    roles = {p["part_number"]: p.get("role") for p in step1["parts"]}
    assert roles == {"p44": "assembly", "p76": "base"}
    screws = cm1["steps"][7]
    assert "electric screwdriver" in screws["tools"]
    assert {p.get("part_number"): p.get("role") for p in screws["parts"]} == {"p65": "base", "p17": "assembly"}
    assert cm1["steps"][8]["operation"] == "High-pressure air blow"
    cn10 = cli_json("kb", "show", "cn10", "--kb", kb)
    assert len(cn10["steps"]) == 12 and all(s.get("tools") for s in cn10["steps"])
    text = cli("kb", "show", "cm1", "--kb", kb).stdout
    for needle in ("Install socket part", "p76", "base (reference) part", "electric screwdriver", "High-pressure air blow"):
        assert needle in text


def test_query_formats_and_file(tmp_path):
    kb = tmp_path / "kb"
    write(kb / "pump.txt", "Assembly Process for pump pm1\n1. Insert shaft: x. Tool: general tool. Time: 10 s.\n2. Fit seal: y. Time: 5 s.\n")
    rq = write(tmp_path / "q.rq", "SELECT ?i ?op WHERE { ?s ap:stepIndex ?i ; ap:operationName ?op } ORDER BY ?i")
    res = cli("kb", "query", f"@{rq}", "--kb", str(kb), "--format", "csv")
    assert res.returncode == 0 and res.stdout.splitlines() == ["i,op", "1,Insert shaft", "2,Fit seal"]
    table = cli("kb", "query", f"@{rq}", "--kb", str(kb)).stdout
    assert "Insert shaft" in table and "2 rows" in table
    ask = cli_json("kb", "query", "ASK { ?s ap:duration 10.0 }", "--kb", str(kb))
    assert ask == {"head": {}, "boolean": True}
    bad = cli("kb", "query", "SELECT WHERE {", "--kb", str(kb))
    assert bad.returncode == 2 and "SPARQL syntax error" in bad.stderr and "Traceback" not in bad.stderr
    missing = cli("kb", "query", "@nope.rq", "--kb", str(kb))
    assert missing.returncode == 2 and "nope.rq" in missing.stderr


def test_bad_documents_summary_and_exit_code(tmp_path):
    kb = str(tmp_path / "kb")
    good = write(tmp_path / "docs" / "good.md", "# Assembly process for fan f1\n\n| Operation | Time |\n|---|---|\n| Mount | 3 |\n")
    write(tmp_path / "docs" / "empty.csv", "")
    (tmp_path / "docs" / "blob.txt").write_bytes(b"\x00\x01\x02binary")
    res = cli("kb", "ingest", str(tmp_path / "docs"), "--kb", kb, "--json")
    assert res.returncode == 2
    data = json.loads(res.stdout)
    status = {r["name"]: r["status"] for r in data["results"]}
    assert status == {"good.md": "added", "empty.csv": "failed", "blob.txt": "failed"}
    errors = {r["name"]: r["error"] for r in data["results"] if r["status"] == "failed"}
    assert errors["blob.txt"].startswith(f"{tmp_path / 'docs' / 'blob.txt'}:1") and "binary" in errors["blob.txt"]
    res = cli("kb", "ingest", str(tmp_path / "docs"), "--kb", kb)
    assert res.returncode == 2 and "unchanged" in res.stdout and "error:" in res.stderr
    assert cli("kb", "ingest", str(tmp_path / "nothing-here"), "--kb", kb).returncode == 2
    unknown = cli("kb", "show", "zz9", "--kb", kb)
    assert unknown.returncode == 2 and "zz9" in unknown.stderr and "Traceback" not in unknown.stderr
    assert cli("kb", "ingest", str(good), "--format", "pdf", "--kb", kb).returncode == 2


def test_validate_reports_conflicts_and_export_remove(tmp_path, paper_dir):
    kb = str(tmp_path / "kb")
    cli("kb", "ingest", str(paper_dir / "QA" / "data_connector.txt"), "--kb", kb)
    res = cli("kb", "validate", "--kb", kb, "--json")
    assert res.returncode == 1
    findings = json.loads(res.stdout)["findings"]
    p44 = [f for f in findings if f["code"] == "part-names" and "part number p44 " in f["message"]]
    assert p44 and "socket part" in p44[0]["message"] and "positioning plate" in p44[0]["message"]
    assert any(f["code"] == "no-time" for f in findings)
    out = tmp_path / "kb.trig"
    assert cli("kb", "export", "-o", str(out), "--kb", kb).returncode == 0
    assert out.read_bytes().count(b"https://assemplanner.org/graph/data_connector.txt") >= 1
    assert cli_json("kb", "remove", "data_connector.txt", "--kb", kb)["removed"]["name"] == "data_connector.txt"
    assert cli_json("kb", "stats", "--kb", kb)["triples"] == 0
    clean = cli("kb", "validate", "--kb", kb)
    assert clean.returncode == 0 and "0 errors, 0 conflicts" in clean.stdout


def test_default_kb_from_any_directory(tmp_path):
    shown = cli_json("kb", "show", "prv1", cwd=tmp_path)
    times = [s["duration"] for s in shown["steps"]]
    assert times == [124, 82, 71, 94, 72, 67, 78, 102, 138, 102, 147, 58]
    pairs = {tuple(p) for p in shown["precedence"]}
    assert pairs == {(1, 2), (12, 3), (3, 5), (4, 5), (5, 6), (5, 7), (8, 9), (9, 11), (10, 11), (11, 12)}
    tools = {t for s in shown["steps"] for t in s["tools"]}
    assert tools == {"O-ring tool", "general tool", "pressing tool", "thread tightening tool"}
    env_kb = tmp_path / "mine"
    write(env_kb / "fan.txt", "Assembly Process for fan f7\n1. Mount: m.\n")
    assert cli_json("kb", "show", "f7", env={"ASSEMPLANNER_KB": str(env_kb)})["id"] == "f7"


def test_help_everywhere():
    for args in ([], ["kb"], ["kb", "ingest"], ["kb", "query"], ["kb", "export"], ["kb", "show"]):
        res = cli(*args, "--help")
        assert res.returncode == 0 and "Usage" in res.stdout, args
