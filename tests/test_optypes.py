"""Operation types from names and descriptions written the way plants write them (knowledge/optypes.py)."""

from __future__ import annotations

import json

import pytest
from kbtools import cli, cli_json, write

from assemplanner.knowledge.optypes import classify, types


@pytest.mark.parametrize("operation,description,op_type", [
    # the name's own verb names the work; a word deep in the description does not override it
    ("Clamp valve body", "Clamp the brass valve body in the vice, then blow the chips off the ports.", "fixturing"),
    ("Clamp latch plate", "clamp the stainless latch plate in the latch fixture.", "fixturing"),
    ("Press guide bushing", "Press the bushing into the bore and blow out the chips.", "press_fit"),
    ("Pot electronics", "fill the housing with potting compound up to the fill mark.", "bonding"),
    ("Cure bond", "Cure the adhesive bead under the UV lamp.", "bonding"),
    ("Dispense adhesive", "Run an adhesive bead around the window rebate.", "bonding"),
    ("Solder motor leads", "solder the leads to the board and check the joints.", "soldering"),
    # a name ending in the work: the last word says it ("Thread check" is no screwing)
    ("Thread check", "Run the thread gauge through both nuts.", "inspection"),
    ("High-pressure air blow", "", "air_blow"),
    ("Laser marking", "Mark the type code on the cover.", "laser_marking"),
    # after a verb that only says a part goes in, the part named decides, not a word qualifying it
    ("Install lock nut", "", "screw_tightening"),
    ("Press in O-rings", "Press the two O-rings into the grooves.", "oring_fitting"),
    ("Fit grease nipple", "", "insertion"),
    ("Install pressure roller", "Set the roller into the frame slots.", "insertion"),
    # ... and the description says how: its clause's leading verb or a phrase stating the method
    ("Mount discharge valve", "screw the discharge valve into the side port.", "screw_tightening"),
    ("Fit lens holder", "put the holder over the board and drive in the two screws.", "screw_tightening"),
    ("Fit coin rail", "Slide the coin rail into the housing guides until it clicks.", "snap_fit"),
    ("Load pump housing", "Set the pump housing in the pump nest.", "fixturing"),
    ("Install valve sleeve", "press valve sleeve into main valve seat.", "press_fit"),
    # ... but only a method: a check or a part's name in the description leaves it an insertion
    ("Insert nozzle needle", "Insert the needle into the nozzle body and check that it moves freely.", "insertion"),
    ("Insert sensor probe", "Slide the probe with its O-ring into the sleeve to the depth mark.", "insertion"),
    ("Route flex cable", "lead the flex cable through the cable clip.", "insertion"),
    ("Fit height clamp", "Clamp the height clamp on the column.", "insertion"),
    # a name that says nothing about the work: the description does
    ("Prepare housing", "Clamp the housing in the holding fixture.", "fixturing"),
    ("Deburr holes", "deburr both mounting holes.", "other"),
])
def test_the_name_says_the_work_and_the_description_only_how(operation, description, op_type):
    assert classify(operation, description) == op_type


def test_a_description_word_does_not_override_the_name():
    # The same description under three names: each name's own work wins.
    desc = "Clamp the part in the fixture, press the pin in and blow off the dust."
    assert classify("Inspect part", desc) == "inspection"
    assert classify("Solder part", desc) == "soldering"
    assert classify("Laser mark part", desc) == "laser_marking"
    # Without a name that names work, the description's first stated method decides.
    assert classify("Insert part", desc) == "fixturing"


def test_lone_words_go_by_the_patterns():
    # The QA engine classifies single words from questions: a lone noun is not read as a verb.
    for word in ("wire", "plug", "drive", "set", "load", "hold", "label", "pressure", "seal"):
        assert classify(word) in ("other", "insertion") and classify(word) == classify(word.upper()), word
    assert classify("wire") == classify("drive") == classify("pressure") == "other"
    assert classify("test") == "inspection" and classify("press") == "press_fit" and classify("glue") == "bonding"


def test_every_type_has_a_standard_time_and_a_skill():
    from assemplanner.plan.times import table
    from assemplanner.skills.rules import load_rules

    times, rules = table(), load_rules()
    for op_type in types():
        assert op_type in times, op_type
        facts = {"action": "process", "kind": None, "op_type": op_type, "operation": "", "tool": None}
        assert (rules.find(facts) is None) == (op_type == "other"), op_type
    assert {"fixturing", "bonding"} <= set(types())


LAMP = """# Assembly routing — lamp module LMP2

| Step | Operation | Description | Tool | Parts | Time | After |
|---|---|---|---|---|---|---|
| 1 | Clamp lamp base | Clamp the lamp base in the base fixture; blow off the dust. | | 1 lamp base p8001 (base) | 20 s | |
| 2 | Insert LED board | Slide the LED board into the base rails. | | 1 LED board p8002 | 20 s | 1 |
| 3 | Dispense adhesive | Run an adhesive bead around the lens rebate. | dispensing gun | | 30 s | 2 |
| 4 | Insert lens | Set the lens p8003 on the bead. | | 1 lens p8003 | 20 s | 3 |
| 5 | Cure bond | Cure the adhesive bead under the UV lamp. | dispensing gun | | 40 s | 4 |
"""


def test_a_product_with_fixturing_and_bonding_steps_plans_maps_replays_and_reports(tmp_path):
    kb = tmp_path / "plant"
    write(kb / "lmp2-routing.md", LAMP)
    assert cli("kb", "ingest", str(kb), "--kb", str(kb)).returncode == 0
    shown = cli_json("kb", "show", "LMP2", "--kb", str(kb))
    steps = shown.get("steps") or shown["product"]["steps"]
    assert [s["op_type"] for s in steps] == ["fixturing", "insertion", "bonding", "insertion", "bonding"]
    (kb / "scenes").mkdir()
    res = cli("scene", "generate", "-m", "2", "--kb", str(kb), "-o", str(kb / "scenes" / "cell.ttl"))
    assert res.returncode == 0, res.stderr
    plan_file, program_file, page = tmp_path / "PLAN.json", tmp_path / "PROGRAM.json", tmp_path / "report.html"
    res = cli("plan", "assemble one LMP2 on 2 stations", "--kb", str(kb), "-o", str(plan_file),
              "--program", str(program_file), "--html", str(page))
    assert res.returncode == 0, res.stdout + res.stderr
    assert cli("check", str(plan_file), "--kb", str(kb)).returncode == 0
    program = json.loads(program_file.read_text())
    skills = {s["step"]: (s["skill"], s["rule"]) for s in program["subtasks"] if s["action"] == "process"}
    assert skills[1] == ("fixture_part", "fixture") and skills[3] == skills[5] == ("bond", "bond")
    waits = [i for st in program["stations"] for i in st["instructions"] if i["op"] == "wait"]
    assert {i["params"]["process"] for i in waits} == {"clamp", "bond"}
    res = cli("replay", str(plan_file), "--json", timeout=300)
    assert res.returncode == 0, res.stdout + res.stderr
    assert "fixturing" in page.read_text() and "bonding" in page.read_text()
