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


# ------------------------------------------------ the order, the notes' places and unchanged rows, as the user sees them

NUMBERED = ("Assembly process for pump pm1\nNote: wear gloves.\n"
            "1. Insert shaft: x. Time: 10 s.\n2. Fit seal: y. Time: 5 s.\n3. Close cover: z. Time: 4 s.\n")


def _xlsx(path, rows):
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    for row in rows:
        ws.append(row)
    path.parent.mkdir(parents=True, exist_ok=True)
    wb.save(path)
    return path


def test_show_gives_the_order_of_a_document_order_product_as_json_does(tmp_path):
    kb = str(tmp_path / "kb")
    write(tmp_path / "docs" / "pump.txt", NUMBERED)
    _xlsx(tmp_path / "docs" / "fan.xlsx", [["Fan assembly FN3"], ["Op", "Operation", "Time (s)"],
                                            [10, "Mount hub", 20], [20, "Fit blades", 30]])
    write(tmp_path / "docs" / "valve.txt", "Assembly process for valve vx2\n1. Place body: a. Time: 3 s.\n"
          "2. Fit stem: b. Time: 4 s. After: 1.\n3. Fit seat: c. Time: 2 s. After: 1.\n")
    assert cli("kb", "ingest", str(tmp_path / "docs"), "--kb", kb).returncode == 0
    for pid in ("pm1", "FN3", "vx2"):
        shown = cli_json("kb", "show", pid, "--kb", kb)
        after: dict[int, list[int]] = {}
        for before, step in shown["precedence"]:
            after.setdefault(step, []).append(before)
        text = cli("kb", "show", pid, "--kb", kb).stdout
        steps = [ln for ln in text.splitlines() if "after:" in ln]
        assert len(steps) == len(shown["steps"]), text
        for s, ln in zip(shown["steps"], steps):
            expected = ", ".join(map(str, sorted(after.get(s["index"], [])))) or "start"
            assert ln.rstrip().endswith(f"after: {expected}"), (pid, ln)
        assert ("document order" in text.splitlines()[0]) == (pid != "vx2"), text
    pump = cli("kb", "show", "pm1", "--kb", kb).stdout
    assert "after: start" in pump and "after: 2" in pump


def test_validate_cites_a_note_where_the_note_is(tmp_path):
    import docx

    kb = str(tmp_path / "kb")
    write(tmp_path / "docs" / "pump.txt", NUMBERED)
    write(tmp_path / "docs" / "fan.md", "# Assembly process for fan fn4\n\nRevision B, station 2.\n\n"
          "| Operation | Time |\n|---|---|\n| Mount | 3 |\n")
    _xlsx(tmp_path / "docs" / "hub.xlsx", [["Hub assembly HB5"], ["Line: station 4, released."], [],
                                            ["Op", "Operation", "Time (s)"], [10, "Mount hub", 20]])
    d = docx.Document()
    d.add_paragraph("Seal kit SK6")
    d.add_paragraph("Note: keep the seals bagged.")
    d.add_paragraph("1. Fit seal: fit it. Time: 20 s.")
    d.save(tmp_path / "docs" / "sk6.docx")
    assert cli("kb", "ingest", str(tmp_path / "docs"), "--kb", kb).returncode == 0
    res = cli("kb", "validate", "--kb", kb, "--json")
    notes = {f["where"]: f["message"] for f in json.loads(res.stdout)["findings"] if "read as a note" in f["message"]}
    assert sorted(notes) == ["fan.md:3", "hub.xlsx:Routing!A2", "pump.txt:2", "sk6.docx:paragraph 2"], notes
    assert "line 3 above" in notes["fan.md:3"] and "cell Routing!A2 above" in notes["hub.xlsx:Routing!A2"]
    assert "line 2 above" in notes["pump.txt:2"] and "paragraph 2 above" in notes["sk6.docx:paragraph 2"]
    # The text view says the same place once, before the message.
    assert "warning pump.txt:2: product pm1: line 2 above the first step" in cli("kb", "validate", "--kb", kb).stdout


def test_unchanged_rows_say_what_the_store_holds_for_every_kind_of_document(tmp_path):
    import docx

    from kbtools import dump_nquads

    kb = tmp_path / "kb"
    write(tmp_path / "docs" / "pump.txt", NUMBERED)
    write(tmp_path / "docs" / "fan.md", "# Assembly process for fan fn4\n\n| Operation | Time |\n|---|---|\n| Mount | 3 |\n")
    _xlsx(tmp_path / "docs" / "hub.xlsx", [["Hub assembly HB5"], ["Op", "Operation", "Time (s)"], [10, "Mount hub", 20]])
    d = docx.Document()
    d.add_paragraph("Seal kit SK6")
    d.add_paragraph("1. Fit seal: fit it. Time: 20 s.")
    d.save(tmp_path / "docs" / "sk6.docx")
    first = cli_json("kb", "ingest", str(tmp_path / "docs"), "--kb", str(kb))["results"]
    assert {r["status"] for r in first} == {"added"}
    before = dump_nquads(kb)
    again = cli_json("kb", "ingest", str(tmp_path / "docs"), "--kb", str(kb))["results"]
    assert dump_nquads(kb) == before  # still writes nothing
    assert {r["status"] for r in again} == {"unchanged"}
    keys = ("name", "reader", "products", "steps", "warnings")
    assert [{k: r.get(k) for k in keys} for r in again] == [{k: r.get(k) for k in keys} for r in first]
    assert all(r["steps"] > 0 and r["products"] and r["reader"] for r in again)
    assert all(r["triples"] > 0 for r in first) and all(r["triples"] == 0 for r in again)  # written: none
