"""Every reader on the paper's layouts and on awkward documents the tests write themselves."""

from __future__ import annotations

from pathlib import Path

import pytest

from assemplanner.errors import InputError
from assemplanner.knowledge.ingest import read_document
from kbtools import write


def products(path: Path, fmt: str = "auto"):
    doc, _ = read_document(path, fmt)
    return doc, {p.id: p for p in doc.products}


def test_numbered_paper_valves(paper_dir):
    doc, ps = products(paper_dir / "QA" / "data_valve.txt")
    assert doc.reader == "numbered"
    assert len(ps) == 19 and ps["cn1"].kind == "check valve"
    s1 = ps["cn1"].steps[0]
    assert (s1.index, s1.operation, s1.op_type, s1.tools) == (1, "Install O-ring", "oring_fitting", ["O-ring tool"])
    assert [(u.name, u.part_number, u.quantity) for u in s1.parts] == [("O-ring", "p175", 1), ("plug", "p111", 1)]
    assert s1.line == 3
    assert ps["cn1"].precedence() == [(i, i + 1) for i in range(1, 7)]


def test_numbered_fields_time_after_continuation_crlf_unicode(tmp_path):
    text = (
        "Assembly Process for gear pump gp7\n\n"
        "1. Insert shaft: insert the drive shaft. Tool: general tool. Part: 1 shaft S-100. Time: 31 s.\n"
        "2. Fit bearing: press bearing onto shaft,\n"
        "   keeping the seal side out. Tool: pressing tool. Part: 2 bearings B7 (assembly), 1 shaft S-100 (base). Time: 1.5 min. After: 1.\n"
        "3. Mark: laser mark the housing «GP7». Tool: laser marker. Time: 12s. After: 1\n"
        "4. Close housing: Tool: thread tightening tool, torque wrench. Part: 4x M5 screw SC5. Time: 0:45. After: 2, 3.\n"
    )
    path = write(tmp_path / "pump.txt", text, newline="\r\n")
    doc, ps = products(path)
    p = ps["gp7"]
    assert p.kind == "gear pump" and len(p.steps) == 4
    s2 = p.steps[1]
    assert s2.description.startswith("press bearing onto shaft, keeping the seal side out")
    assert s2.duration == 90 and s2.predecessors == [1]
    assert [(u.name, u.part_number, u.quantity, u.role) for u in s2.parts] == [
        ("bearings", "B7", 2, "assembly"),
        ("shaft", "S-100", 1, "base"),
    ]
    assert p.steps[2].description == "laser mark the housing «GP7»." and p.steps[2].op_type == "laser_marking"
    s4 = p.steps[3]
    assert s4.tools == ["thread tightening tool", "torque wrench"] and s4.duration == 45
    assert s4.parts[0].quantity == 4 and s4.parts[0].part_number == "SC5"
    assert p.precedence() == [(1, 2), (1, 3), (2, 4), (3, 4)]


@pytest.mark.parametrize(
    "body, message, line",
    [
        ("1. A: x.\n2. B: y. After: 5.\n", "step 5, which does not exist", 4),
        ("1. A: x. After: 2.\n2. B: y. After: 1.\n", "precedence cycle", 3),
        ("1. A: x.\n1. B: y.\n", "numbered twice", 4),
        ("1. A: x. Time: soon.\n", "cannot read the time", 3),
    ],
)
def test_numbered_rejects_with_line(tmp_path, body, message, line):
    path = write(tmp_path / "bad.txt", "Assembly Process for pump pq1\n\n" + body)
    with pytest.raises(InputError) as err:
        read_document(path)
    assert message in err.value.message
    assert err.value.where == f"{path}:{line}"


def test_markdown_table_header_variants_and_op_codes(tmp_path):
    text = """# Work instruction

Some words before the tables.

## Assembly process for hydraulic valve hv2

| No. | Operation | Details | Tool(s) | Parts | Duration (s) | Predecessors |
|---|---|---|---|---|---|---|
| 1 | Install O-ring | Fit ring \\| carefully | O-ring tool | 1 O-ring p9; 1 plug p8 (base) | 20 | |
| 2 | Press-fit: press the seat in | | pressing tool | seat p7 | 15 s | 1 |
| 3 | Inspect | visual check | | | | 1; 2 |

## Assembly process for hydraulic valve hv3

| Op | Task | Equipment | Material | Time | After |
|----|------|-----------|----------|------|-------|
| op 10 | Place body | general tool | body q1 | 5 | |
| OP20 | Screw cover | screwdriver | 3 screws q2 | 7 | 10 |
| 030 | Blow | air gun | | 2 | op 20 |
"""
    path = write(tmp_path / "valves.md", text)
    doc, ps = products(path)
    assert doc.reader == "markdown" and list(ps) == ["hv2", "hv3"]
    hv2 = ps["hv2"]
    assert hv2.steps[0].description == "Fit ring | carefully"
    assert [(u.name, u.part_number, u.role) for u in hv2.steps[0].parts] == [("O-ring", "p9", None), ("plug", "p8", "base")]
    assert (hv2.steps[1].operation, hv2.steps[1].description, hv2.steps[1].duration) == ("Press-fit", "press the seat in", 15)
    assert hv2.steps[2].predecessors == [1, 2] and hv2.steps[2].duration is None
    hv3 = ps["hv3"]
    assert [s.op_code for s in hv3.steps] == ["op 10", "op 20", "op 30"]
    assert hv3.precedence() == [(1, 2), (2, 3)]
    assert hv3.steps[1].parts[0].quantity == 3


def test_markdown_errors(tmp_path):
    empty = write(tmp_path / "e.md", "# Assembly process for valve v1\n\n| Operation | Time |\n|---|---|\n")
    with pytest.raises(InputError, match="empty"):
        read_document(empty)
    nocol = write(tmp_path / "n.md", "# Assembly process for valve v1\n\n| Foo | Bar |\n|---|---|\n| a | b |\n")
    with pytest.raises(InputError, match="no operation column") as err:
        read_document(nocol)
    assert err.value.where.endswith("n.md:3")
    badref = write(tmp_path / "r.md", "# Assembly process for valve v1\n\n| Op | Operation | After |\n|---|---|---|\n| 10 | A | 30 |\n")
    with pytest.raises(InputError, match="operation 30, which does not exist") as err:
        read_document(badref)
    assert err.value.where.endswith("r.md:5")


def test_csv_routing_sheet_products_column_quotes_missing_cells_crlf(tmp_path):
    text = (
        "Product,Type,Step,Operation,Description,Tools,Parts,Time (s),After\n"
        'pm1,pump,1,Insert impeller,"Insert the impeller, vanes up",general tool,1 impeller p301; 1 housing p300 (base),40,\n'
        "pm1,pump,2,Tighten cover,,thread tightening tool;torque wrench,4 screws p302,25,1\n"
        "pm2,pump,1,Insert impeller\n"
        "pm2,pump,2,Test,Leak test — 2 bar,tester,,60,1\n"
    )
    path = write(tmp_path / "routing.csv", text, newline="\r\n")
    doc, ps = products(path)
    assert doc.reader == "table" and list(ps) == ["pm1", "pm2"]
    s1 = ps["pm1"].steps[0]
    assert s1.description == "Insert the impeller, vanes up" and s1.line == 2
    assert [(u.name, u.part_number, u.role) for u in s1.parts] == [("impeller", "p301", None), ("housing", "p300", "base")]
    assert ps["pm1"].steps[1].tools == ["thread tightening tool", "torque wrench"]
    assert ps["pm2"].steps[0].duration is None and ps["pm2"].steps[1].description == "Leak test — 2 bar"
    assert ps["pm2"].kind == "pump"


def test_tsv_product_from_heading_and_from_file_name(tmp_path):
    tsv = write(tmp_path / "sheet.tsv", "# Assembly process for fan f9\nOperation\tTime\tTools\nMount motor\t30\tgeneral tool\nFit blade\t20\t\n")
    _, ps = products(tsv)
    assert list(ps) == ["f9"] and ps["f9"].kind == "fan" and ps["f9"].steps[1].duration == 20
    named = write(tmp_path / "mx4.csv", "Operation;Time\nA;1\nB;2\n")
    _, ps = products(named)
    assert list(ps) == ["mx4"] and [s.operation for s in ps["mx4"].steps] == ["A", "B"]
    bad = write(tmp_path / "x9.csv", 'Operation,Time\nA,1\nB,2,3,4\n')
    with pytest.raises(InputError, match="4 cells but the header has 2") as err:
        read_document(bad)
    assert err.value.where.endswith("x9.csv:3")


def test_json_and_yaml(tmp_path):
    js = write(tmp_path / "p.json", '{"products": [{"id": "j1", "kind": "pump", "steps": [{"operation": "A", "duration": 3}, '
               '{"operation": "B", "predecessors": [1], "parts": [{"name": "x", "part_number": "p1", "role": "base"}]}]}]}')
    _, ps = products(js)
    assert ps["j1"].steps[1].parts[0].role == "base" and ps["j1"].precedence() == [(1, 2)]
    ym = write(tmp_path / "p.yaml", "products:\n  - id: y1\n    steps:\n      - operation: Screw lid\n        duration: 4\n")
    _, ps = products(ym)
    assert ps["y1"].steps[0].op_type == "screw_tightening"
    bad = write(tmp_path / "b.json", '{"products": [{"id": "j1", "steps": [{"operation": "A", "role": 3}]}]}')
    with pytest.raises(InputError, match="products/0/steps/0"):
        read_document(bad)
    broken = write(tmp_path / "c.json", '{"products": [\n  {"id": "j1",,}\n]}')
    with pytest.raises(InputError, match="invalid JSON") as err:
        read_document(broken)
    assert err.value.where.endswith("c.json:2")


def test_rdf_loaded_as_is_and_syntax_errors(tmp_path):
    ttl = write(tmp_path / "extra.ttl", "@prefix ex: <http://example.org/> .\nex:a ex:b \"c\" .\n")
    doc, graphs = read_document(ttl)
    assert doc.reader == "rdf"
    statements = next(iter(graphs.values()))
    assert any("http://example.org/a" in s for s in statements)
    bad = write(tmp_path / "bad.ttl", "@prefix ex: <http://example.org/> .\n\nex:a ex:b .\n")
    with pytest.raises(InputError) as err:
        read_document(bad)
    assert err.value.where == f"{bad}:3"


def test_binary_empty_undecodable_and_no_heading(tmp_path):
    with pytest.raises(InputError, match="binary"):
        read_document(write(tmp_path / "bin.txt", "x") if False else _bytes(tmp_path / "bin.txt", b"\x89PNG\r\n\x1a\n\x00\x00"))
    with pytest.raises(InputError, match="not UTF-8") as err:
        read_document(_bytes(tmp_path / "latin.txt", "Assembly Process for pump p1\n1. Mont\xe9e: x.\n".encode("latin-1")))
    assert err.value.where.endswith("latin.txt:2")
    with pytest.raises(InputError, match="layout|empty"):
        read_document(_bytes(tmp_path / "empty.txt", b""))
    with pytest.raises(InputError):
        read_document(write(tmp_path / "words.txt", "Just some words about assembly.\nNothing else.\n"))


def _bytes(path: Path, data: bytes) -> Path:
    path.write_bytes(data)
    return path


@pytest.mark.parametrize("operation,op_type", [
    ("Insert bimetal strip", "insertion"),  # a strip is a part here, not a stripping operation
    ("Place sealing strip", "insertion"),
    ("Strip wire ends", "separation"),
    ("Stripping the insulation", "separation"),
    ("Install O-ring", "oring_fitting"),
])
def test_operation_types_follow_what_is_done(operation, op_type):
    from assemplanner.knowledge.optypes import classify

    assert classify(operation) == op_type


def test_knowledge_base_extends_the_operation_type_table(tmp_path):
    from assemplanner.knowledge.ingest import ingest_paths
    from assemplanner.knowledge.store import LocalKnowledgeBase

    kb_dir = tmp_path / "plant"
    write(kb_dir / "operation_types.json", '{"types": [{"type": "gluing", "patterns": ["glue", "adhesive"]}]}')
    doc = write(tmp_path / "lamp.txt", "Assembly Process for lamp l1\n1. Glue lens: apply adhesive.\n2. Insert bulb: x.\n")
    with LocalKnowledgeBase(kb_dir, write=True) as kb:
        assert ingest_paths(kb, [doc])[0].status == "added"
        types = [s.op_type for s in kb.load_product("l1").steps]
    assert types == ["gluing", "insertion"]
    # Without that table the step falls back to the packaged types.
    plain, _ = read_document(doc)
    assert plain.products[0].steps[0].op_type != "gluing"
