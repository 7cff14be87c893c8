"""Product identification by content (issue 12 §1) and the reader items of issue 14 (6, 7)."""

from __future__ import annotations

import base64
import json
import os

import pytest

from assemplanner.errors import InputError
from assemplanner.knowledge.ingest import ingest_paths, read_document
from assemplanner.knowledge.readers import prose
from assemplanner.knowledge.readers.naming import name_from_file, name_line, split_name
from assemplanner.knowledge.store import LocalKnowledgeBase
from assemplanner.knowledge.validate import validate
from kbtools import cli, write

TABLE = "| Op | Operation | Tools | Time (s) | After |\n|---|---|---|---|---|\n| 10 | Insert piston | general tool | 31 | |\n| 20 | Fit seal | O-ring tool | 12 | 10 |\n"
STEPS = "1. Insert piston: push the piston p1 into the barrel p2. Tool: general tool. Time: 31 s.\n2. Fit seal: fit seal p3. Tool: O-ring tool. Time: 12 s. After: 1.\n"
PROSE = "Insert piston: push piston p1 into barrel p2. The barrel is the base part.\nFit seal: fit seal p3 onto the previous step assembly.\n"


def one(path):
    doc, _ = read_document(path)
    assert len(doc.products) == 1, [p.id for p in doc.products]
    return doc.products[0]


HEADINGS = [
    ("# Work instruction: hydraulic cylinder HC2", "HC2", "hydraulic cylinder"),
    ("## HC2 — double-acting hydraulic cylinder", "HC2", "double-acting hydraulic cylinder"),
    ("# Ball valve bv40 (rev. C)", "bv40", "ball valve"),
    ("Product: HC2", "HC2", "product"),
    ("Hydraulic cylinder HC2\nProduct family: hydraulic cylinders", "HC2", "hydraulic cylinder"),
    ("# Assembly process for check valve cn1", "cn1", "check valve"),
    ("Assembly Process for pump 4711", "4711", "pump"),
    ("**Gear pump GP7** — issue 3, 2026-03-01", "GP7", "gear pump"),
]


@pytest.mark.parametrize("heading, pid, kind", HEADINGS)
def test_markdown_headings_by_content(tmp_path, heading, pid, kind):
    p = one(write(tmp_path / "wi.md", f"{heading}\n\n{TABLE}"))
    assert (p.id, p.kind) == (pid, kind)
    assert [s.op_code for s in p.steps] == ["op 10", "op 20"] and p.steps[1].predecessors == [1]


@pytest.mark.parametrize("heading, pid, kind", HEADINGS)
def test_numbered_headings_by_content(tmp_path, heading, pid, kind):
    p = one(write(tmp_path / "wi.txt", f"{heading}\n\n{STEPS}"))
    assert (p.id, p.kind, len(p.steps)) == (pid, kind, 2)
    assert p.steps[1].predecessors == [1] and p.steps[0].duration == 31


@pytest.mark.parametrize("heading, pid, kind", HEADINGS)
def test_prose_headings_by_content(heading, pid, kind):
    [p] = prose.read(f"{heading}\n{PROSE}", "wi.txt")
    assert (p.id, p.kind, len(p.steps)) == (pid, kind, 2)
    assert p.steps[0].operation == "Insert piston"


@pytest.mark.parametrize("heading, pid, kind", HEADINGS)
def test_routing_sheet_heading_lines(tmp_path, heading, pid, kind):
    lines = "\n".join(line.replace(": ", ":,", 1) if line.startswith("Product") else line for line in heading.splitlines())
    csv = f"{lines}\nOp,Operation,Tools,Time (s),After\n10,Insert piston,general tool,31,\n20,Fit seal,O-ring tool,12,10\n"
    p = one(write(tmp_path / "routing.csv", csv))
    assert (p.id, p.kind) == (pid, kind)


def test_product_column_splits_kind_and_id_case_insensitively(tmp_path):
    csv = (
        "Product,Operation,Time\n"
        "ball valve bv40,Place body,5\n"
        "BV40,Insert ball,6\n"
        "bv40,Screw cover,7\n"
        "Gate valve GV1 (rev. B),Place body,4\n"
    )
    doc, _ = read_document(write(tmp_path / "routing.csv", csv))
    assert [(p.id, p.kind, len(p.steps)) for p in doc.products] == [("bv40", "ball valve", 3), ("GV1", "gate valve", 1)]
    # A heading and the column name the same product in different spellings.
    md = write(tmp_path / "v.md", "# Ball valve BV40\n\n| Product | Operation | Time |\n|---|---|---|\n| bv40 | Place body | 5 |\n")
    p = one(md)
    assert (p.id, p.kind, p.title, p.notes) == ("BV40", "ball valve", "Ball valve BV40", [])


def test_file_name_names_the_product(tmp_path):
    p = one(write(tmp_path / "ball_valve_bv40.csv", "Operation;Time\nPlace body;5\nInsert ball;6\n"))
    assert (p.id, p.kind) == ("bv40", "ball valve")
    assert one(write(tmp_path / "HC2-routing.tsv", "Operation\tTime\nA\t1\n")).id == "HC2"
    assert one(write(tmp_path / "cy9.md", TABLE)).id == "cy9"
    assert one(write(tmp_path / "pm7.txt", STEPS)).id == "pm7"
    assert name_from_file("routing.csv") is None and name_from_file("Sheet1.xlsx") is None


def test_splitting_is_the_same_everywhere():
    assert split_name("ball valve bv40") == ("ball valve", "bv40")
    assert split_name("BV40") == (None, "BV40")
    assert split_name("Widget") == (None, "Widget")
    heading = name_line("# Ball valve bv40 (rev. C)")
    assert (heading.kind, heading.id) == split_name("Ball valve bv40")
    assert name_from_file("ball valve bv40.xlsx") == ("ball valve", "bv40")
    # Not names: sentences, steps, sections, measures.
    for line in ("Install socket part: p44 into p76.", "## Safety notes", "Step 10", "Torque to 5Nm.", "Page 1 of 3",
                 "Assembly process for the connector is described below.", "1. Fit seal: p3."):
        assert name_line(line) is None, line


def test_no_product_says_where_and_how(tmp_path):
    with pytest.raises(InputError) as err:
        read_document(write(tmp_path / "routing.csv", "Plant 3\nOperation,Time\nA,1\nB,2\n"))
    assert err.value.where.endswith("routing.csv:3")
    assert "Product: bv40" in err.value.message and "Product column" in err.value.message
    with pytest.raises(InputError) as err:
        read_document(write(tmp_path / "steps.txt", "Some notes\n\n1. A: x. Tool: t.\n"))
    assert err.value.where.endswith("steps.txt:3") and "'Product: bv40'" in err.value.message
    with pytest.raises(InputError) as err:
        prose.read("Install socket part: p44 into p76.\n", "bad.txt")
    assert err.value.where == "bad.txt:1" and "name" in err.value.message


def test_two_readings_are_noted_and_validate_warns(tmp_path):
    two_ids = write(tmp_path / "docs" / "kit.md", "# Seal kit SK4 for hydraulic cylinder HC2\n\n" + TABLE)
    column = write(tmp_path / "docs" / "col.md", "# Ball valve bv40\n\n| Product | Operation |\n|---|---|\n| bv41 | A |\n")
    label = write(tmp_path / "docs" / "lab.md", "# Gear pump GP7\nProduct: GP8\n\n" + TABLE)
    assert one(two_ids).id == "SK4" and "SK4 and HC2" in one(two_ids).notes[0]
    assert one(column).id == "bv41" and "names bv40" in one(column).notes[0]
    assert one(label).id == "GP8" and one(label).notes
    legacy = write(tmp_path / "docs" / "old.json", json.dumps({"products": [{"id": "ball valve bv42", "steps": [{"operation": "A"}]}]}))
    with LocalKnowledgeBase(tmp_path / "kb", write=True) as kb:
        results = ingest_paths(kb, [two_ids, column, label, legacy])
        assert [r.status for r in results] == ["added"] * 4, [r.error for r in results]
        warnings = [f for f in validate(kb) if f.code == "product-reading"]
    assert len(warnings) == 4
    assert all(f.level == "warning" for f in warnings)
    where = {f.where.split(":")[0] for f in warnings}
    assert where == {"kit.md", "col.md", "lab.md", "old.json"}
    assert any(f.where == "kit.md:1" for f in warnings)


def test_one_product_in_two_spellings_across_documents_is_defined_twice(tmp_path):
    a = write(tmp_path / "a.md", "# Ball valve BV40\n\n" + TABLE)
    b = write(tmp_path / "b.csv", "Product,Operation\nball valve bv40,A\n")
    with LocalKnowledgeBase(tmp_path / "kb", write=True) as kb:
        ingest_paths(kb, [a, b])
        errors = [f for f in validate(kb) if f.code == "product-twice"]
    assert len(errors) == 1 and "a.md, b.csv" in errors[0].message


def test_show_finds_the_product_by_any_spelling(tmp_path):
    kb = tmp_path / "kb"
    write(kb / "valve.md", "# Ball valve bv40 (rev. C)\n\n" + TABLE)
    for name in ("bv40", "BV40", "ball valve bv40"):
        res = cli("kb", "show", name, "--kb", str(kb), "--json")
        assert res.returncode == 0, res.stderr
        shown = json.loads(res.stdout)
        assert (shown["id"], shown["kind"]) == ("bv40", "ball valve")
    missing = cli("kb", "show", "ball valve bv41", "--kb", str(kb))
    assert missing.returncode == 2 and "bv41" in missing.stderr


# ---------------------------------------------------------------------------- issue 14, items 6 and 7


def test_markdown_duplicate_op_codes_are_refused(tmp_path):
    text = (
        "# Assembly process for valve v1\n\n| Op | Operation | After |\n|---|---|---|\n"
        "| 10 | A | |\n| 10 | B | |\n| 20 | C | 10 |\n| 30 | D | 2 |\n"
    )
    with pytest.raises(InputError, match="operation code op 10 of v1 is given twice") as err:
        read_document(write(tmp_path / "dup.md", text))
    assert err.value.where.endswith("dup.md:6")


def test_after_that_is_no_operation_code_is_an_error_never_a_position(tmp_path):
    text = "# Assembly process for valve v1\n\n| Op | Operation | After |\n|---|---|---|\n| 10 | A | |\n| 20 | B | 10 |\n| 30 | C | 2 |\n"
    with pytest.raises(InputError, match="after operation 2, which does not exist") as err:
        read_document(write(tmp_path / "pos.md", text))
    assert err.value.where.endswith("pos.md:7") and "codes here: 10, 20, 30" in err.value.message
    csv = "Product,Op,Operation,After\nv2,OP10,A,\nv2,OP20,B,1\n"
    with pytest.raises(InputError, match="after operation 1"):
        read_document(write(tmp_path / "pos.csv", csv))
    dup_csv = "Product,Op,Operation\nv2,10,A\nv2,op 10,B\n"
    with pytest.raises(InputError, match="given twice") as err:
        read_document(write(tmp_path / "dup.csv", dup_csv))
    assert err.value.where.endswith("dup.csv:3")


def test_document_model_refuses_duplicate_op_codes(tmp_path):
    doc = {"products": [{"id": "j1", "steps": [{"operation": "A", "op_code": "op 10", "line": 3},
                                               {"operation": "B", "op_code": "OP 10", "line": 4}]}]}
    with pytest.raises(InputError, match="given twice") as err:
        read_document(write(tmp_path / "dup.json", json.dumps(doc)))
    assert err.value.where.endswith("dup.json:4")


def test_prose_refuses_a_line_with_nothing_of_a_step(tmp_path):
    blob = base64.encodebytes(os.urandom(75_000)).decode()  # 100 kB of base64, 76 characters a line
    text = "Assembly process for connector cm1\n" + blob
    with pytest.raises(InputError, match="nothing of a step") as err:
        prose.read(text, "blob.txt")
    assert err.value.where == "blob.txt:2"
    one_line = "Assembly process for connector cm1\nInstall socket part: p44 into p76.\n" + blob.replace("\n", "") + "\n"
    with pytest.raises(InputError) as err:
        prose.read(one_line, "blob.txt")
    assert err.value.where == "blob.txt:3" and len(err.value.message) < 200
    # Separator lines, short real steps and steps in other scripts are fine.
    [cn] = prose.read("Assembly process for connector cm3\n安装插座部件：将插座部件p44装入绝缘芯p76。\nO-ring.\n", "cn.txt")
    assert cn.steps[0].operation == "安装插座部件" and [u.part_number for u in cn.steps[0].parts] == ["p44", "p76"]
    assert len(cn.steps) == 2
    [p] = prose.read("Assembly process for connector cm2\n-----\nBlow.\nPress-fit: press p4 into p5.\n", "ok.txt")
    assert [s.operation for s in p.steps] == ["Blow", "Press-fit"]
    # Through ingest, the same.
    path = write(tmp_path / "blob.txt", text)
    with pytest.raises(InputError) as err:
        read_document(path, "prose")
    assert err.value.where == f"{path}:2"
