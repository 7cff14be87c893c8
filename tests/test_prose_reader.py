"""The prose reader (unnumbered 'Operation: description.' steps, roles in prose)."""

from __future__ import annotations

import pytest

from assemplanner.errors import InputError
from assemplanner.knowledge.readers import prose


def _usage(step, number=None, name=None):
    for u in step.parts:
        if (number and u.part_number == number) or (name and u.name == name):
            return u
    raise AssertionError(f"no usage {number or name} in {step.parts}")


@pytest.fixture
def connector(paper_dir):
    text = (paper_dir / "QA" / "data_connector.txt").read_text(encoding="utf-8")
    return {p.id: p for p in prose.read(text, "data_connector.txt")}


def test_paper_document_products_and_step_counts(connector):
    assert len(connector) == 19
    counts = {pid: len(p.steps) for pid, p in connector.items()}
    assert counts["cm1"] == 9 and counts["cm4"] == 9 and counts["cm16"] == 28 and counts["cm19"] == 23
    cm1 = connector["cm1"]
    assert (cm1.kind, cm1.title, cm1.line) == ("connector", "Assembly process for connector cm1", 1)
    assert [s.index for s in cm1.steps] == list(range(1, 10))


def test_step_fields_line_text_operation(connector):
    s1 = connector["cm1"].steps[0]
    assert s1.operation == "Install socket part"
    assert s1.description.startswith("single positive sheet-type socket part p44")
    assert s1.line == 3 and s1.text.startswith("Install socket part: single")
    assert s1.op_type == "insertion"
    last = connector["cm1"].steps[-1]
    assert (last.operation, last.description, last.op_type) == ("High-pressure air blow", "", "air_blow")
    assert connector["cm4"].steps[0].operation == "Laser marking"


def test_names_roles_and_base_part(connector):
    s1 = connector["cm1"].steps[0]
    assert [(u.part_number, u.name, u.role) for u in s1.parts] == [
        ("p44", "positive sheet-type socket part", "assembly"),
        ("p76", "insulator core", "base"),
    ]
    s8 = connector["cm1"].steps[7]
    assert _usage(s8, "p65").name == "screw bottoming tooling"
    assert _usage(s8, "p65").role == "base"  # stated, although named "tooling"
    assert _usage(s8, "p17").name == "M4 composite slot screw"
    assert s8.tools == ["electric screwdriver"]


def test_quantities(connector):
    assert _usage(connector["cm1"].steps[3], "p2").quantity == 2
    assert _usage(connector["cm7"].steps[1], "p29").quantity == 6
    assert _usage(connector["cm7"].steps[1], "p29").name == "positioning springs"
    assert _usage(connector["cm1"].steps[0], "p44").quantity == 1  # "single positive sheet-type socket part p44"
    assert _usage(connector["cm1"].steps[0], "p76").quantity is None


def test_previous_assembly_and_idless_parts(connector):
    s3 = connector["cm1"].steps[2]
    prev = next(u for u in s3.parts if u.previous_assembly)
    assert prev.role == "base" and prev.part_number is None
    s4 = connector["cm1"].steps[3]
    socket = _usage(s4, name="socket parts")
    assert socket.part_number is None and socket.role == "base"
    # "the positioning plate and contacts are the assembly parts": two subjects
    s3b = connector["cm2"].steps[2]
    assert _usage(s3b, "p44").role == "assembly"
    assert _usage(s3b, name="contacts").role == "assembly"
    assert _usage(s3b, "p52").role == "base"
    # "The connector is the product"
    assert _usage(connector["cm9"].steps[4], name="connector").role == "product"


def test_unstated_roles_stay_none(connector):
    s7 = connector["cm1"].steps[6]
    assert _usage(s7, "p46").role is None
    cm5 = connector["cm5"].steps[2]
    assert [(u.part_number, u.role) for u in cm5.parts] == [("p52", None), ("p43", None)]  # named twice, one usage each
    assert _usage(connector["cm15"].steps[1], "p24").role is None


def test_using_parts_are_tooling_and_tools_in_prose(connector):
    s2 = connector["cm7"].steps[1]
    assert _usage(s2, "p68").role == "tooling" and _usage(s2, "p67").role == "tooling"
    assert _usage(s2, "p68").name == "foolproof positioning post"
    s4 = connector["cm9"].steps[3]
    assert _usage(s4, "p13").role == "tooling" and _usage(s4, "p13").name == "flat rivet punch"
    assert s4.tools == ["hand press"]
    s12 = connector["cm18"].steps[11]
    assert s12.tools == ["hand press"]
    assert (_usage(s12, "p80").name, _usage(s12, "p80").role) == ("contact press-fit tooling", "tooling")
    assert connector["cm18"].steps[1].tools == ["0.5 mm feeler gauge", "1.6 mm feeler gauge"]
    assert connector["cm16"].steps[2].tools == ["press-fit fixture", "hand press"]
    assert _usage(connector["cm4"].steps[7], "p4").role == "tooling"  # "the inspection plate" = round hole inspection plate


def test_other_family_crlf_unicode_and_preamble():
    text = (
        "Plant 3 work instruction\r\n\r\n"
        "Assembly process for pump PX-7\r\n"
        "Fit seal: press the O-ring p3 onto shaft p2 using a hand press. The shaft is the base part.\r\n"
        "Mount impeller: slide impeller p9 (Ø 40 mm) onto the previous step assembly. "
        "The previous step assembly is the base part, and the impeller is the assembly part.\r\n"
        "Leak test.\r\n"
    )
    assert prose.detect(text) > 0.5
    [pump] = prose.read(text, "pump.txt")
    assert (pump.kind, pump.id, len(pump.steps)) == ("pump", "PX-7", 3)
    s1, s2, s3 = pump.steps
    assert s1.line == 4 and s1.tools == ["hand press"]
    assert _usage(s1, "p2").role == "base" and _usage(s1, "p3").role is None
    assert _usage(s2, "p9").name == "impeller" and _usage(s2, "p9").role == "assembly"
    assert (s3.operation, s3.op_type) == ("Leak test", "inspection")


def test_several_families_in_one_document():
    text = "Assembly Process for check valve cv3\nInstall spring: spring p4 into body p1.\n\nAssembly process for connector x9\nLaser marking.\n"
    products = prose.read(text, "mixed.txt")
    assert [(p.kind, p.id, len(p.steps)) for p in products] == [("check valve", "cv3", 1), ("connector", "x9", 1)]


def test_no_heading_is_an_input_error_with_location():
    with pytest.raises(InputError) as err:
        prose.read("\nInstall socket part: p44 into p76.\n", "bad.txt")
    assert err.value.where == "bad.txt:2"
    assert prose.detect("Install socket part: p44 into p76.") == 0.0


def test_detect_prefers_other_layouts_for_numbered_text(paper_dir):
    valve = (paper_dir / "QA" / "data_valve.txt").read_text(encoding="utf-8")
    connector = (paper_dir / "QA" / "data_connector.txt").read_text(encoding="utf-8")
    assert prose.detect(valve) < 0.5 < prose.detect(connector)


def test_bullets_reference_part_and_ids_in_role_sentences():
    text = (
        "## Assembly process for motor m-7\n"
        "- Press bearing: press bearing p12 into end shield p11. The end shield p11 is the reference part, and the bearing is the assembly part.\n"
        "• Fit rotor: fit rotor p13 using rotor jig p14 and a soft mallet. The rotor jig is the fixture.\n"
    )
    [motor] = prose.read(text, "motor.md")
    assert (motor.kind, motor.id) == ("motor", "m-7")
    s1, s2 = motor.steps
    assert s1.operation == "Press bearing" and s1.text.startswith("- Press bearing")
    assert _usage(s1, "p11").role == "base" and _usage(s1, "p12").role == "assembly"
    assert _usage(s2, "p14").role == "tooling" and _usage(s2, "p13").role is None
    assert s2.tools == ["soft mallet"]


def test_role_verbs_and_tools_named_with_a():
    text = (
        "Assembly process for gearbox g2\n"
        "Tighten cover: tighten cover screws p7 with a torque wrench. The housing serves as the base part.\n"
        "Seat bearing: press bearing p8 flush with the housing face. The bearing is used as the assembly part.\n"
    )
    [g2] = prose.read(text, "g2.txt")
    s1, s2 = g2.steps
    assert s1.tools == ["torque wrench"] and _usage(s1, name="housing").role == "base"
    assert s2.tools == [] and _usage(s2, "p8").role == "assembly"


def test_heading_with_a_full_stop_and_a_sentence_that_is_not_a_heading():
    text = "Assembly process for the connector is described below.\nAssembly process for connector k5.\nLaser marking.\n"
    [k5] = prose.read(text, "k5.txt")
    assert (k5.kind, k5.id, len(k5.steps), k5.line) == ("connector", "k5", 1, 2)
