"""`scene import` of the paper's scene layout and `scene generate` over the paper's 38 products."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from kbtools import cli, cli_json

from assemplanner.errors import InputError
from assemplanner.scene.importer import CatalogueEntry, Mapper, import_file, load_synonyms, name_key
from assemplanner.scene.rdf import read

REPO = Path(__file__).resolve().parents[1]
PAPER = REPO / "benchmarks" / "data" / "assemplanner-paper"
LAYOUT = PAPER / "React" / "scene_graph.json"

# What the paper's 14 part names and 4 tool names become against the packaged prv1.
PRV1_MAPPED = {"General Tool": "general tool", "Press Tool": "pressing tool", "Thread Tightening Tool": "thread tightening tool",
               "O-ring Tool": "O-ring tool", "Valve Core": "p210", "Valve Seat": "p202", "Lock Nut": "p212"}
PRV1_UNMAPPED = {"Valve Housing", "Valve Sleeve", "Plug", "Spring", "Adjusting Screw", "Adjusting Screw Seat", "Steel Ball",
                 "Connecting Rod", "Pin", "Set Screw"}


@pytest.fixture(autouse=True)
def _no_scene_env(monkeypatch):
    monkeypatch.delenv("ASSEMPLANNER_SCENE", raising=False)


@pytest.fixture(scope="module")
def paper_kb(tmp_path_factory) -> Path:
    """The paper's two documents (38 products) in a knowledge base of their own."""
    kb = tmp_path_factory.mktemp("paper-kb")
    res = cli("kb", "ingest", str(PAPER / "QA" / "data_valve.txt"), str(PAPER / "QA" / "data_connector.txt"), "--kb", str(kb), "--json")
    assert res.returncode == 0, res.stderr
    assert len(cli_json("kb", "list", "--kb", str(kb))["products"]) == 38
    return kb


def test_import_the_paper_layout_against_prv1(tmp_path):
    out = tmp_path / "paper.ttl"
    report = cli_json("scene", "import", str(LAYOUT), "-o", str(out))
    assert {e["name"]: e["item"] for e in report["mapped"]} == PRV1_MAPPED
    assert next(e["by"] for e in report["mapped"] if e["name"] == "Press Tool") == "synonym"
    (oring,) = report["ambiguous"]
    assert oring["name"] == "O-ring" and [c["item"] for c in oring["candidates"]] == ["p201", "p208"]
    assert {e["name"] for e in report["unmapped"]} == PRV1_UNMAPPED
    assert next(e for e in report["unmapped"] if e["name"] == "Spring")["near"]  # hints, not a mapping
    assert report["counts"] == {"mapped": 7, "ambiguous": 1, "unmapped": 10}
    assert [r["as"] for r in report["renamed"]] == ["Tool Storage 1", "Tool Storage 2", "Parts Storage 1", "Parts Storage 2"]
    assert any("category" in n for n in report["notes"])

    scene = read(out)
    assert [r.name for r in scene.rooms] == ["Tool Storage 1", "Tool Storage 2", "Parts Storage 1", "Parts Storage 2"]
    assert [(s.name, scene.room(s.room).name) for s in scene.shelves] == [
        ("Shelf 1", "Tool Storage 1"), ("Shelf 2", "Tool Storage 2"), ("Shelf 3", "Parts Storage 1"),
        ("Shelf 4", "Parts Storage 2"), ("Shelf 5", "Parts Storage 2")]
    assert len(scene.workstations) == 5 and all(w.robot for w in scene.workstations)
    assert sorted(s.item for s in scene.stock) == sorted(PRV1_MAPPED.values())  # nothing guessed is stocked
    assert all(s.quantity is None for s in scene.stock)
    # The paper keeps the press tool in the first tool room, the O-ring tool in the second.
    loc = cli_json("scene", "locate", "pressing tool", "--scene", str(out))
    assert (loc["room"], loc["shelf"], loc["quantity"]) == ("Tool Storage 1", "Shelf 1", None)
    assert cli_json("scene", "locate", "o-ring tool", "--scene", str(out))["room"] == "Tool Storage 2"
    assert cli_json("scene", "locate", "p212", "--scene", str(out))["shelf"] == "Shelf 3"


def test_the_imported_scene_lacks_what_prv1_needs(tmp_path):
    out = tmp_path / "paper.ttl"
    cli_json("scene", "import", str(LAYOUT), "-o", str(out))
    res = cli("scene", "validate", "-p", "prv1", "--scene", str(out), "--json")
    assert res.returncode == 1
    (check,) = json.loads(res.stdout)["products"]
    assert {m["item"] for m in check["missing"]} == {"p201", "p203", "p204", "p205", "p206", "p207", "p208", "p209", "p211"}
    assert set(check["unknown_quantity"]) == set(PRV1_MAPPED.values())


def test_import_text_report_and_no_output_file(tmp_path):
    res = cli("scene", "import", str(LAYOUT))
    assert res.returncode == 0, res.stderr
    for text in ("Mapped: 7", "Ambiguous", "Unmapped", "Connecting Rod", "not written"):
        assert text in res.stdout


def test_import_against_the_papers_38_products(paper_kb, tmp_path):
    out = tmp_path / "paper38.ttl"
    report = cli_json("scene", "import", str(LAYOUT), "--kb", str(paper_kb), "-o", str(out))
    mapped = {e["name"]: e["item"] for e in report["mapped"]}
    assert {k: mapped[k] for k in ("General Tool", "Press Tool", "Thread Tightening Tool", "O-ring Tool")} == {
        "General Tool": "general tool", "Press Tool": "pressing tool", "Thread Tightening Tool": "thread tightening tool",
        "O-ring Tool": "O-ring tool"}
    ambiguous = {e["name"]: e for e in report["ambiguous"]}
    assert len(ambiguous["O-ring"]["candidates"]) > 10  # the paper's "O-ring" is a dozen part numbers
    assert all(c["products"] for c in ambiguous["O-ring"]["candidates"])
    assert {"Valve Core", "Valve Seat", "Spring", "Steel Ball"} <= set(ambiguous)
    # cn10's "connecting rod p144 and ..." is split at "and" (readers), so every scene part is mapped
    assert report["unmapped"] == [] and mapped["Connecting Rod"] == "p144"
    # A part named once in the 38 products is mapped ("Set Screw" = "set screws": plural folded).
    assert mapped["Set Screw"].startswith("p")
    scene = read(out)
    assert {s.item for s in scene.stock} == set(mapped.values())


def test_import_for_one_product(paper_kb):
    report = cli_json("scene", "import", str(LAYOUT), "--kb", str(paper_kb), "--product", "cn1")
    mapped = {e["name"]: e["item"] for e in report["mapped"]}
    assert mapped["Valve Core"] == "p113" and mapped["Plug"] == "p111" and mapped["Spring"] == "p115"
    assert {e["name"] for e in report["ambiguous"]} == {"O-ring"}  # cn1 uses two: p175 and p167


def test_synonyms_extend_from_a_file_and_the_kb_folder(tmp_path):
    extra = tmp_path / "more.json"
    extra.write_text(json.dumps({"part": {"Spring": ["pressure spring"]}, "_comment": "site names"}))
    report = cli_json("scene", "import", str(LAYOUT), "--synonyms", str(extra))
    assert {e["name"]: e["item"] for e in report["mapped"]}["Spring"] == "p206"
    kb = tmp_path / "kb"
    kb.mkdir()
    (kb / "prv1.md").write_text((REPO / "kb" / "prv1.md").read_text())
    (kb / "scenes").mkdir()
    (kb / "scenes" / "synonyms.json").write_text(json.dumps({"part": {"valve housing": "valve body"}}))
    report = cli_json("scene", "import", str(LAYOUT), "--kb", str(kb))
    assert {e["name"]: e["item"] for e in report["mapped"]}["Valve Housing"] == "p203"


def test_a_synonym_that_names_two_items_is_ambiguous():
    catalogue = [CatalogueEntry("O-ring tool", "tool", "O-ring tool"),
                 CatalogueEntry("O-ring installation tool", "tool", "O-ring installation tool")]
    table = load_synonyms()
    table["tool"][name_key("ring tool")] = ["O-ring tool", "O-ring installation tool"]
    m = Mapper(catalogue, table).match("Ring Tool", "tool")
    assert m.status == "ambiguous" and m.items == ["O-ring installation tool", "O-ring tool"]
    assert Mapper(catalogue, table).match("O_RING  tool", "tool").items == ["O-ring tool"]
    assert Mapper(catalogue, table).match("pressing tool", "tool").status == "unmapped"
    assert Mapper(catalogue, table).match("O-ring tool", "part").status == "unmapped"  # kinds are not mixed


def test_plural_folding_keeps_words_that_end_in_s():
    assert name_key("Set Screws") == name_key("set screw")
    assert name_key("press") == "press" and name_key("glass") == "glass"
    assert name_key("Hand  Press") == "hand press"


@pytest.mark.parametrize("text,message", [
    ("", "empty"),
    ("{not json", "not valid JSON"),
    ("[1, 2]", "a JSON object"),
    ('{"edges": []}', 'no "nodes"'),
    ('{"nodes": [{"id": "r", "type": "Room", "name": "R"}]}', 'no "edges"'),
    ('{"nodes": [{"id": "r", "type": "Room", "name": "R"}], "edges": [{"source": "r", "target": "x", "relation": "located_in"}]}',
     "'x', which the nodes do not define"),
    ('{"nodes": [{"id": "r", "type": "Room", "name": "R"}, {"id": "r", "type": "Room", "name": "S"}], "edges": []}', "used twice"),
    ('{"nodes": [{"type": "Room"}], "edges": []}', 'with an "id"'),
])
def test_broken_layouts_are_exit_2(tmp_path, text, message):
    path = tmp_path / "bad.json"
    path.write_text(text)
    res = cli("scene", "import", str(path))
    assert res.returncode == 2, res.stdout
    assert message in res.stderr and str(path) in res.stderr and "Traceback" not in res.stderr


def test_invalid_json_names_the_line(tmp_path):
    path = tmp_path / "bad.json"
    path.write_text('{\n  "nodes": [\n    {"id": "r",, }\n  ]\n}\n')
    with pytest.raises(InputError) as exc:
        import_file(path, [])
    assert exc.value.where == f"{path}:3"


def test_items_without_a_shelf_are_reported_not_stocked(tmp_path):
    path = tmp_path / "small.json"
    path.write_text(json.dumps({
        "nodes": [{"id": "r", "type": "Room", "name": "Store"}, {"id": "s", "type": "shelves", "name": "S"},
                  {"id": "t", "type": "Tool", "name": "Press Tool"}, {"id": "u", "type": "Tool", "name": "general tool"},
                  {"id": "w", "type": "Widget", "name": "?"}],
        "edges": [{"source": "s", "target": "r", "relation": "located_in"},
                  {"source": "t", "target": "r", "relation": "located_in"},
                  {"source": "u", "target": "s", "relation": "located_in"},
                  {"source": "u", "target": "r", "relation": "next_to"}]}))
    catalogue = [CatalogueEntry("pressing tool", "tool", "pressing tool"), CatalogueEntry("general tool", "tool", "general tool")]
    scene, report = import_file(path, catalogue, stations=2)
    assert [s.item for s in scene.stock] == ["general tool"]
    assert any("on no shelf" in n for n in report.notes)
    assert any("Widget" in n for n in report.notes) and any("next_to" in n for n in report.notes)
    assert [r.name for r in scene.rooms] == ["Store"] and report.renamed == []


def test_generate_is_deterministic_and_complete_for_the_38_products(paper_kb, tmp_path):
    a, b = tmp_path / "a.ttl", tmp_path / "b.ttl"
    info = cli_json("scene", "generate", "--kb", str(paper_kb), "--stations", "6", "-o", str(a))
    cli_json("scene", "generate", "--kb", str(paper_kb), "--stations", "6", "-o", str(b))
    assert a.read_bytes() == b.read_bytes()
    assert len(info["products"]) == 38 and info["tools"] == 26  # cm4's "withstand voltage continuity tester" is read as a tool
    res = cli("scene", "validate", "--kb", str(paper_kb), "--scene", str(a), "--json")
    assert res.returncode == 0, res.stdout[-2000:]
    data = json.loads(res.stdout)
    assert len(data["products"]) == 38 and all(p["ok"] for p in data["products"])
    assert data["unknown_stock"] == [] and not [f for f in data["findings"] if f["level"] == "error"]
    scene = read(a)
    assert len(scene.workstations) == 6
    # Every tool of the KB is there in one copy per workstation.
    tools = cli_json("kb", "query", "SELECT DISTINCT ?t WHERE { ?x a ap:Tool ; rdfs:label ?t }", "--kb", str(paper_kb))
    for row in tools["results"]["bindings"]:
        assert scene.quantity(row["t"]["value"], "tool") == 6


def test_generate_for_chosen_products(paper_kb, tmp_path):
    out = tmp_path / "two.ttl"
    info = cli_json("scene", "generate", "--kb", str(paper_kb), "-p", "cm1", "-p", "cn3", "-p", "cm1", "--stations", "3", "-o", str(out))
    assert info["products"] == ["cm1", "cn3"]
    assert cli("scene", "validate", "--kb", str(paper_kb), "--scene", str(out), "-p", "cm1", "-p", "cn3").returncode == 0
    res = cli("scene", "validate", "--kb", str(paper_kb), "--scene", str(out), "-p", "cm2", "--json")
    assert res.returncode == 1
    # Turtle on stdout without -o, the same as the file.
    res = cli("scene", "generate", "--kb", str(paper_kb), "-p", "cm1", "-p", "cn3", "--stations", "3")
    assert res.returncode == 0 and res.stdout == out.read_text()


@pytest.mark.parametrize("args,message", [
    (("--stations", "0"), "--stations"),
    (("--stations", "3", "-p", "nosuch"), "nosuch"),
    ((), "--stations"),
])
def test_generate_bad_options(args, message):
    res = cli("scene", "generate", *args)
    assert res.returncode == 2
    assert message in res.stderr
