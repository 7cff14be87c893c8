"""Quantities, sizes and places as the readers read them (issue 12 §1/§2: a document read wrongly is answered wrongly).

One rule for every reader (common.split_count / is_count): a quantity is a leading count; a number
that a unit follows ("100 mm", "24 V") or that is part of a size ("M4 x 12", "4 x 12") belongs to
the part's name. A numbered step without a Part field has the parts its description names by ID.
A fixture, nest, jig, rig or press named as the place of the work ("into the assembly fixture") is a tool.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from assemplanner.knowledge.readers import detect_format, read_products
from assemplanner.knowledge.readers import numbered, prose
from assemplanner.knowledge.readers.common import parse_part, split_count

PAPER = Path(__file__).resolve().parent.parent / "benchmarks" / "data" / "assemplanner-paper" / "QA"

CUTTER = """Assembly process for cutter ct1

Fit blade: place 100 mm cutting blade p3766 onto the spindle.
Fasten cover: fasten the cover p3700 with 4 M4 x 12 Torx screws p3709 using a T20 screwdriver.
Fasten base: fasten 5 M4 x 12 Torx screws p3709 onto the base plate p3701.
Fit motor: install 24 V motor p3720 and 2 3x20 dowel pins p3721 into the frame p3702.
Fit springs: install 6 springs p3730, then press-fit two M5 square nuts.
Fit guard: install 100 mm guard plate and 4 x M4 washers p3740.
Fit pins: insert 2x guide pin p3750 and 3 pcs spacer p3751 into the frame p3702.
Fit rods: insert 2 4 x 12 rods p3760 into the frame p3702.
Place housing: lay the housing p3710 into the assembly fixture.
Place housing again: place the housing p3710 in the assembly nest.
Insert core: insert the core p3711 into the insulator p3712.
Insert tooling: put the housing p3710 into screw tooling p3790.
Test: place the product in the withstand voltage continuity tester.
Calibrate: calibrate the sensor p3795 on the calibration rig.
"""


@pytest.fixture(scope="module")
def cutter():
    (product,) = prose.read(CUTTER, "cutter.txt")
    return product


def _parts(step):
    return [(u.name, u.part_number, u.quantity) for u in step.parts]


def test_a_size_before_the_name_is_no_quantity(cutter):
    assert _parts(cutter.steps[0]) == [("100 mm cutting blade", "p3766", None)]
    assert ("M4 x 12 Torx screws", "p3709", 4) in _parts(cutter.steps[1])
    assert ("M4 x 12 Torx screws", "p3709", 5) in _parts(cutter.steps[2])


def test_units_and_sizes_stay_in_the_name(cutter):
    parts = _parts(cutter.steps[3])
    assert ("24 V motor", "p3720", None) in parts
    assert ("3x20 dowel pins", "p3721", 2) in parts
    assert ("4 x 12 rods", "p3760", 2) in _parts(cutter.steps[7])


def test_counts_in_the_forms_documents_write_them(cutter):
    parts = _parts(cutter.steps[4])
    assert ("springs", "p3730", 6) in parts
    assert ("M5 square nuts", None, 2) in parts  # an ID-less object of a fitting verb
    assert ("M4 washers", "p3740", 4) in _parts(cutter.steps[5])  # "4 x M4 washers": 4 of them
    pins = _parts(cutter.steps[6])
    assert ("guide pin", "p3750", 2) in pins and ("spacer", "p3751", 3) in pins


def test_an_idless_object_with_a_size_has_no_count(cutter):
    assert ("100 mm guard plate", None, None) in _parts(cutter.steps[5])


@pytest.mark.parametrize(
    "text, count, rest",
    [
        ("4 M4 x 12 Torx screws", 4, "M4 x 12 Torx screws"),
        ("5 M4 x 12 Torx screws", 5, "M4 x 12 Torx screws"),
        ("100 mm cutting blade", None, "100 mm cutting blade"),
        ("24 V motor", None, "24 V motor"),
        ("0.5 mm shim", None, "0.5 mm shim"),
        ("2 100 mm blades", 2, "100 mm blades"),
        ("4 x 12 screws", None, "4 x 12 screws"),
        ("2x spring", 2, "spring"),
        ("2 x spring", 2, "spring"),
        ("3 pcs washer", 3, "washer"),
        ("two O-rings", 2, "O-rings"),
        ("6 springs", 6, "springs"),
        ("2 a", 2, "a"),
        ("3x20 pins", None, "3x20 pins"),
        ("12", None, "12"),
    ],
)
def test_the_one_quantity_rule(text, count, rest):
    assert split_count(text) == (count, rest)


@pytest.mark.parametrize(
    "item, name, number, qty",
    [
        ("4 M4 x 12 Torx screws p3709", "M4 x 12 Torx screws", "p3709", 4),
        ("100 mm cutting blade p3766", "100 mm cutting blade", "p3766", None),
        ("1 O-ring p175", "O-ring", "p175", 1),
        ("2x spring p91", "spring", "p91", 2),
    ],
)
def test_part_lists_take_the_same_reading(item, name, number, qty):
    u = parse_part(item)
    assert (u.name, u.part_number, u.quantity) == (name, number, qty)


def test_the_table_and_the_prose_reader_agree():
    table = """# Work instruction: cutter ct2

| Step | Operation | Description | Tool | Parts | Time (s) |
|---|---|---|---|---|---|
| 1 | Fit blade | Place the blade onto the spindle | | 100 mm cutting blade p3766 | 20 |
| 2 | Fasten cover | Fasten the cover | T20 screwdriver | 4 M4 x 12 Torx screws p3709 | 30 |
"""
    text = """Assembly process for cutter ct2

Fit blade: place 100 mm cutting blade p3766 onto the spindle.
Fasten cover: fasten 4 M4 x 12 Torx screws p3709 using a T20 screwdriver.
"""
    assert detect_format(table, "ct2.md") == "markdown" and detect_format(text, "ct2.txt") == "prose"
    (a,) = read_products(table, "ct2.md", "markdown")
    (b,) = read_products(text, "ct2.txt", "prose")
    for sa, sb in zip(a.steps, b.steps):
        assert [(u.name, u.part_number, u.quantity) for u in sa.parts] == _parts(sb)


def test_a_fixture_or_nest_as_the_place_is_a_tool(cutter):
    assert cutter.steps[8].tools == ["assembly fixture"]
    assert cutter.steps[9].tools == ["assembly nest"]
    assert cutter.steps[13].tools == ["calibration rig"]


def test_places_that_are_parts_give_no_tool_and_a_tester_is_one(cutter):
    assert cutter.steps[10].tools == []  # into the insulator p3712: a part
    assert cutter.steps[11].tools == []  # into screw tooling p3790: a part with an ID
    assert [u.part_number for u in cutter.steps[11].parts] == ["p3710", "p3790"]
    # "in the withstand voltage continuity tester": the tester is the step's tool (cm4 step 6 reads the same)
    assert cutter.steps[12].tools == ["withstand voltage continuity tester"]


VALVE = """Assembly Process for check valve cv9

1. Install O-ring: push O-ring p901 along guide sleeve into the valve housing groove. Tool: O-ring tool.
2. Install 2 springs: place 2 springs p902 into valve housing p903. Tool: general tool.
3. Install seat: press the valve seat p904 into valve housing p903. Tool: hand press. Part: 1 valve seat p904.
"""


def test_a_numbered_step_without_a_part_field_has_the_ids_of_its_description():
    (product,) = numbered.read(VALVE, "cv9.txt")
    assert _parts(product.steps[0]) == [("O-ring", "p901", None)]
    assert _parts(product.steps[1]) == [("springs", "p902", 2), ("valve housing", "p903", None)]
    # With a Part field that list is the step's: the housing the description names is the work piece.
    assert _parts(product.steps[2]) == [("valve seat", "p904", 1)]


def test_the_paper_valves_keep_their_last_o_ring():
    products = {p.id: p for p in numbered.read((PAPER / "data_valve.txt").read_text(encoding="utf-8"), "data_valve.txt")}
    for pid, step, part in [("cn6", 4, "p170"), ("cn11", 7, "p169"), ("cn12", 7, "p169"), ("cn13", 7, "p168"),
                            ("cn16", 8, "p172"), ("cn17", 7, "p172")]:
        usages = products[pid].steps[step - 1].parts
        assert [(u.name, u.part_number) for u in usages] == [("O-ring", part)], (pid, step)
