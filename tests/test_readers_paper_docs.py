"""The paper's own documents read as they are written (issue 12 §1/§2: a document read wrongly is answered
and planned wrongly).

data_valve.txt (numbered): part lists that join two items with "and" ("1 conical spring p143 and
subassembly from Process 5") and the work piece of an earlier step ("subassembly from Process N").
The paper's data errors stay as they are: cn10 gives p145 to two parts, which kb validate reports.
data_connector.txt (prose): ID-less parts a fitting verb names ("assemble stainless steel I hexagon
nuts") and tools the product is placed on ("place the product on the test fixture").
"""

from __future__ import annotations

import pytest

from kbtools import cli, cli_json, write

from assemplanner.knowledge.readers import numbered, prose, read_products
from assemplanner.knowledge.readers.common import parse_part


@pytest.fixture
def valve(paper_dir):
    text = (paper_dir / "QA" / "data_valve.txt").read_text(encoding="utf-8")
    return {p.id: p for p in numbered.read(text, "data_valve.txt")}


@pytest.fixture
def connector(paper_dir):
    text = (paper_dir / "QA" / "data_connector.txt").read_text(encoding="utf-8")
    return {p.id: p for p in prose.read(text, "data_connector.txt")}


def _parts(step):
    return [(u.name, u.part_number, u.quantity, u.previous_assembly) for u in step.parts]


# ---------------------------------------------------------------------------- data_valve.txt


def test_cn10_stores_every_part_number_the_document_names(valve):
    numbers = {u.part_number for s in valve["cn10"].steps for u in s.parts if u.part_number}
    assert numbers == {"p176", "p138", "p166", "p145", "p181", "p140", "p142", "p139", "p141", "p143", "p144",
                       "p162", "p157"}


def test_cn10_part_lists_split_at_and_into_a_part_and_the_earlier_work_piece(valve):
    steps = valve["cn10"].steps
    assert _parts(steps[4]) == [("spring seat", None, 1, False), ("subassembly from Process 4", None, None, True)]
    assert _parts(steps[5]) == [("conical spring", "p143", 1, False), ("subassembly from Process 5", None, None, True)]
    assert _parts(steps[6]) == [("connecting rod", "p144", 1, False),
                                ("valve core subassembly from Process 4", None, None, True)]
    assert _parts(steps[8]) == [("adjusting pin", "p145", 1, False), ("subassembly from Process 8", None, None, True)]
    assert _parts(steps[9]) == [("pin", "p162", 1, False), ("subassembly from Process 9", None, None, True)]
    assert _parts(steps[11]) == [("set screws", "p157", 2, False)]


def test_split_parts_and_only_between_items():
    from assemplanner.knowledge.readers.common import split_parts

    assert split_parts("1 conical spring p143 and subassembly from Process 5") == [
        "1 conical spring p143", "subassembly from Process 5"]
    assert split_parts("1 spring seat and subassembly from Process 4") == ["1 spring seat", "subassembly from Process 4"]
    assert split_parts("1 nut p5 and 2 washers p6, 1 cover p7") == ["1 nut p5", "2 washers p6", "1 cover p7"]
    assert split_parts("1 nut and washer set p12") == ["1 nut and washer set p12"]  # one part with "and" in its name
    assert split_parts("1 tongue and groove plate p3; 1 pin p4") == ["1 tongue and groove plate p3", "1 pin p4"]


def test_kb_shows_the_cn10_part_numbers_and_flags_the_papers_p145(tmp_path, paper_dir):
    kb = str(tmp_path / "kb")
    res = cli("kb", "ingest", str(paper_dir / "QA" / "data_valve.txt"), "--kb", kb)
    assert res.returncode == 0, res.stderr
    cn10 = cli_json("kb", "show", "cn10", "--kb", kb)
    numbers = {p["part_number"] for s in cn10["steps"] for p in s.get("parts", []) if p.get("part_number")}
    assert len(numbers) == 13 and {"p143", "p144", "p162"} <= numbers
    prev = [p for p in cn10["steps"][5]["parts"] if p.get("previous_assembly")]
    assert [p["name"] for p in prev] == ["subassembly from Process 5"]
    # The paper's own error (p145 is the adjusting screw and the adjusting pin) is reported, not repaired.
    report = cli("kb", "validate", "--kb", kb).stdout
    assert "p145 has 2 names" in report


def test_the_papers_scene_finds_the_connecting_rod_of_cn10(tmp_path, paper_dir):
    kb = str(tmp_path / "kb")
    res = cli("kb", "ingest", str(paper_dir / "QA" / "data_valve.txt"), "--kb", kb)
    assert res.returncode == 0, res.stderr
    report = cli_json("scene", "import", str(paper_dir / "React" / "scene_graph.json"), "--kb", kb)
    assert {e["name"]: e["item"] for e in report["mapped"]}["Connecting Rod"] == "p144"
    pins = {e["name"]: e for e in report["ambiguous"]}["Pin"]
    assert {c["item"] for c in pins["candidates"]} == {"p160", "p162"}  # cn14's pin and cn10's pin


def test_cn9_subassemblies_are_earlier_work_pieces_not_parts(valve):
    steps = valve["cn9"].steps
    assert _parts(steps[2]) == [("O-ring", "p171", 1, False), ("subassembly from Process 2", None, 1, True)]
    assert _parts(steps[5]) == [("subassembly from Process 4", None, 1, True), ("valve core", "p136", 1, False)]
    assert _parts(steps[8]) == [("subassembly from Process 6", None, None, True)]
    # No predecessors are made up from "from Process N": the model's precedence is the document's order.
    assert not valve["cn9"].explicit_precedence and not valve["cn10"].explicit_precedence


@pytest.mark.parametrize("item, name, quantity", [
    ("subassembly from Process 2", "subassembly from Process 2", None),
    ("1 sub-assembly from step 3", "sub-assembly from step 3", 1),
    ("valve core subassembly from op 4", "valve core subassembly from op 4", None),
    ("the assembly from the previous step", "the assembly from the previous step", None),
    ("previous step assembly", "previous step assembly", None),
])
def test_an_earlier_work_piece_is_no_part(item, name, quantity):
    u = parse_part(item)
    assert (u.name, u.part_number, u.quantity, u.previous_assembly) == (name, None, quantity, True)


# A part named "... assembly", and an item that joins a part to the work piece, are not the work piece alone.
@pytest.mark.parametrize("item", ["1 spring assembly p40", "1 assembly tooling", "1 process plate p9",
                                  "1 spring seat and subassembly from Process 4"])
def test_a_part_named_assembly_stays_a_part(item):
    assert parse_part(item).previous_assembly is False


def test_a_routing_sheet_names_the_earlier_work_piece_too(tmp_path):
    text = "Step,Operation,Parts\n1,Fit seal,O-ring p3; shaft p2\n2,Fit cover,cover p9; subassembly from step 1\n"
    [product] = read_products(text, "pump_pm4.csv", "table")
    assert [(u.name, u.previous_assembly) for u in product.steps[1].parts] == [
        ("cover", False), ("subassembly from step 1", True)]


# ---------------------------------------------------------------------------- data_connector.txt


@pytest.mark.parametrize("pid, index", [("cm13", 4), ("cm14", 5)])
def test_hexagon_nuts_are_a_part_without_id(connector, pid, index):
    step = connector[pid].steps[index - 1]
    assert [(u.name, u.part_number, u.quantity, u.role) for u in step.parts] == [
        ("stainless steel cross recessed pan head screws", "p84", 2, None),
        ("stainless steel I hexagon nuts", None, None, None),
        ("previous step assembly", None, None, "base"),
    ]
    assert step.tools == ["electric screwdriver"]


def test_other_idless_parts_fitting_verbs_name(connector):
    cm18 = connector["cm18"].steps
    assert _parts(cm18[3]) == [("M5 square nuts", None, 2, False)]  # "press-fit two M5 square nuts"
    assert ("plug blocks", None, 2, False) in _parts(cm18[9])  # "install two plug blocks ... using tooling p7"
    assert _parts(connector["cm19"].steps[7]) == [("insulation plates", None, 2, False)]
    assert _parts(connector["cm16"].steps[6]) == [("AC contact 2", None, None, False)]  # "press-fit AC contact 2 gently"
    # "press-fit in place using a hand press", "press-fit using a hand press and ... fixture": no part
    assert connector["cm19"].steps[2].parts == [] and connector["cm18"].steps[13].parts == []


@pytest.mark.parametrize("pid, index", [("cm17", 4), ("cm19", 22)])
def test_the_test_fixture_the_product_is_placed_on_is_a_tool(connector, pid, index):
    assert connector[pid].steps[index - 1].tools == ["test fixture"]


def test_fitting_verbs_in_other_prose():
    text = (
        "Assembly process for pump px9\n"
        "Fit cover: fit the cover onto housing p1 and install two M4 hex nuts using a nut driver. The housing is the base part.\n"
        "Leak test: place the pump on the leak test fixture and start the test.\n"
        "Seat: press-fit using a hand press, then place the product on the bench.\n"
        "Insert shaft: insert shaft p4 into bearing p5. The bearing is the base part.\n"
    )
    [pump] = prose.read(text, "pump.txt")
    s1, s2, s3, s4 = pump.steps
    assert _parts(s1) == [("housing", "p1", None, False), ("cover", None, None, False), ("M4 hex nuts", None, 2, False)]
    assert s1.tools == ["nut driver"] and s1.parts[0].role == "base"
    assert s2.tools == ["leak test fixture"] and s2.parts == []
    assert s3.tools == ["hand press"] and s3.parts == []  # a bench is no tool, the product no part
    assert _parts(s4) == [("shaft", "p4", None, False), ("bearing", "p5", None, False)]


def test_ingested_connector_answers_the_nuts(tmp_path):
    kb = tmp_path / "kb"
    doc = write(tmp_path / "docs" / "fastener.txt", "Assembly process for connector cx1\n"
                "Install fastener: install 2 screws p84 and assemble hexagon nuts using an electric screwdriver.\n")
    res = cli("kb", "ingest", str(doc), "--kb", str(kb))
    assert res.returncode == 0, res.stderr
    shown = cli_json("kb", "show", "cx1", "--kb", str(kb))
    assert [p["name"] for p in shown["steps"][0]["parts"]] == ["screws", "hexagon nuts"]


def test_the_tester_the_product_is_placed_in_is_a_tool(connector):
    assert connector["cm4"].steps[5].tools == ["withstand voltage continuity tester"]
    assert connector["cm18"].steps[4].tools == []  # "into the corresponding insulator hole": no tool
