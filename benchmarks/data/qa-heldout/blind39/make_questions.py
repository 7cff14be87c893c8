"""Write questions.jsonl for the blind39 held-out set (expectations follow the committed docs/)."""
from __future__ import annotations

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

Q: list[tuple[str, str, dict]] = [
    # first_last
    ("first_last", "What's the very first thing we do when building the laser diode module LDM4?", {"all": ["Press in laser diode"]}),
    ("first_last", "Last operation on the LDM4 line?", {"all": ["Power and beam test"]}),
    ("first_last", "Which operation closes out the kinematic lens mount routing?", {"all": ["Tilt range check"]}),
    ("first_last", "On FCL7, what's the final step before it ships?", {"all": ["End-face inspection"]}),
    ("first_last", "How does the OIS5 isolator build start - what is step one?", {"all": ["Faraday rotator"]}),
    ("first_last", "What is the closing operation for the optical isolator?", {"all": ["Isolation test"]}),
    # product_tools
    ("product_tools", "What tooling do I need at the stations for the laser diode module?", {"all": ["arbor press", "soldering iron", "tweezers", "torque driver", "lens spanner", "UV curing lamp", "power meter"]}),
    ("product_tools", "List the tools used to assemble KLM2.", {"all": ["assembly fixture", "arbor press", "hex key", "spring hook", "tweezers", "lens spanner", "autocollimator"]}),
    ("product_tools", "Which equipment does the fibre connector FCL7 routing call for?", {"all": ["fibre stripper", "dispensing syringe", "tweezers", "UV curing lamp", "crimp tool", "polishing machine", "fibre microscope"]}),
    ("product_tools", "What tools go into building the optical isolator?", {"all": ["tweezers", "alignment jig", "UV curing lamp", "power meter"]}),
    ("product_tools", "What do we use to put the balls in on the lens mount, op 20?", {"all": ["arbor press"]}),
    # product_parts
    ("product_parts", "Give me the full parts list for the laser diode module.", {"ids": ["p4501", "p4502", "p4503", "p4504", "p4505", "p4506", "p4507", "p4508", "p4510", "p4511", "p4512"]}),
    ("product_parts", "Which part numbers make up KLM2?", {"ids": ["p4520", "p4521", "p4522", "p4523", "p4524", "p4525", "p4526", "p4527", "p4528"]}),
    ("product_parts", "What components does the LC fibre connector consist of?", {"ids": ["p4510", "p4540", "p4541", "p4542", "p4543", "p4544", "p4546"]}),
    ("product_parts", "Bill of materials for OIS5, please.", {"ids": ["p4560", "p4561", "p4562", "p4563", "p4564", "p4565", "p4566", "p4567"]}),
    # before_after
    ("before_after", "On LDM4, what has to be finished right before we attach the fibre pigtail?", {"all": ["Mount TEC", "Align and bond lens"], "none": ["Close cover", "Power and beam test"]}),
    ("before_after", "What comes directly after step 1 on the laser diode module?", {"all": ["Solder diode leads", "Fit thermistor"], "none": ["Mount TEC", "Close cover"]}),
    ("before_after", "Which ops must be done before op 50 on KLM2 can start?", {"all": ["Press ball contacts", "Fit adjustment screws"], "none": ["Insert lens", "Mount locking nuts", "Tilt range check"]}),
    ("before_after", "What follows op 50 on the kinematic mount?", {"all": ["Insert lens", "Mount locking nuts"], "none": ["Tilt range check", "Place mount base"]}),
    ("before_after", "Everything that has to happen before the tilt range check on KLM2 - all of it, not just the immediate ones?", {"all": ["Place mount base", "Press ball contacts", "Insert adjuster bushings", "Fit adjustment screws", "Hook extension springs", "Insert lens", "Fit retaining ring", "Mount locking nuts"]}),
    ("before_after", "On FCL7, which steps can only start once the adhesive is cured?", {"all": ["Crimp sleeve", "Cleave and polish end face"], "none": ["Strip fibre", "Fill ferrule"]}),
    ("before_after", "What needs to be done directly before inserting the fibre into the ferrule on the LC connector?", {"all": ["Thread boot and crimp sleeve", "Fill ferrule with adhesive"], "none": ["Strip fibre", "Cure adhesive"]}),
    ("before_after", "Which LDM4 steps come anywhere downstream of fitting the thermistor?", {"all": ["Mount TEC", "Attach fibre pigtail", "Close cover", "Power and beam test"], "none": ["Solder diode leads", "Install collimating lens", "Align and bond lens"]}),
    # times
    ("times", "How long does step 6 on the laser diode module take?", {"pattern": r"\b180\b\s*(s|sec)"}),
    ("times", "What's the time allowed for mounting the TEC on LDM4?", {"pattern": r"\b90\b\s*(s|sec)"}),
    ("times", "Total assembly time for the laser diode module?", {"pattern": r"\b765\b\s*(s|sec)"}),
    ("times", "How many seconds is op 40 on KLM2?", {"pattern": r"\b60\b\s*(s|sec)"}),
    ("times", "How long does it take to hook the extension springs on the lens mount?", {"pattern": r"\b60\b\s*(s|sec)"}),
    ("times", "What does the kinematic lens mount add up to in total time?", {"pattern": r"\b375\b\s*(s|sec)"}),
    ("times", "Polishing the end face on FCL7 - how long is that?", {"pattern": r"\b90\b\s*(s|sec)"}),
    ("times", "Sum of all step times on the LC fibre connector?", {"pattern": r"\b320\b\s*(s|sec)"}),
    # counts
    ("counts", "How many steps are in the LDM4 routing?", {"pattern": r"\b9\b.*(steps|operations)"}),
    ("counts", "How many different part numbers does the laser diode module use?", {"pattern": r"\b11\b.*(parts|part numbers|components)"}),
    ("counts", "How many operations does the optical isolator have?", {"pattern": r"\b6\b.*(steps|operations)"}),
    ("counts", "How many distinct tools does KLM2 need?", {"pattern": r"\b7\b.*(tools|tooling|equipment)"}),
    ("counts", "Number of components in OIS5?", {"pattern": r"\b8\b.*(parts|part numbers|components)"}),
    ("counts", "How many parts go into the LC connector FCL7?", {"pattern": r"\b7\b.*(parts|part numbers|components)"}),
    # products_using
    ("products_using", "Which products use the UV curing lamp?", {"all": ["LDM4", "FCL7", "OIS5"], "none": ["KLM2"]}),
    ("products_using", "Where else besides the lens mount do we need the lens spanner?", {"all": ["LDM4"], "none": ["FCL7", "OIS5"]}),
    ("products_using", "Which products is part p4510 built into?", {"all": ["LDM4", "FCL7"], "none": ["KLM2", "OIS5"]}),
    ("products_using", "Who uses the arbor press?", {"all": ["LDM4", "KLM2"], "none": ["FCL7", "OIS5"]}),
    ("products_using", "Which assemblies need a power meter?", {"all": ["LDM4", "OIS5"], "none": ["KLM2", "FCL7"]}),
    ("products_using", "What products call for tweezers?", {"all": ["LDM4", "KLM2", "FCL7", "OIS5"]}),
    ("products_using", "Which product is the hex key used on?", {"all": ["KLM2"], "none": ["LDM4", "FCL7", "OIS5"]}),
    # loose_step
    ("loose_step", "Where does the thermoelectric cooler get fitted on the laser module?", {"pattern": r"(step\s*4\b|Mount TEC)"}),
    ("loose_step", "Which step on KLM2 puts the lens in?", {"pattern": r"(step\s*6\b|op\s*60\b|Insert lens)"}),
    ("loose_step", "When do the springs go on the kinematic mount?", {"pattern": r"(step\s*5\b|op\s*50\b|Hook extension springs)"}),
    ("loose_step", "Which step handles the crimping on the fibre connector?", {"pattern": r"(step\s*6\b|(?<!and )Crimp sleeve)"}),
    ("loose_step", "Where does the outer housing go on, on the isolator?", {"pattern": r"(step\s*5\b|Slide on housing)"}),
    ("loose_step", "At which point is the ferrule filled with glue on FCL7?", {"pattern": r"(step\s*3\b|Fill ferrule)"}),
    # part_ref
    ("part_ref", "What is part p4505?", {"all": ["thermoelectric cooler"]}),
    ("part_ref", "What's p4527 and which product is it in?", {"all": ["retaining ring", "KLM2"]}),
    ("part_ref", "Which step uses p4544?", {"pattern": r"(step\s*6\b|(?<!and )Crimp sleeve)"}),
    ("part_ref", "How many of p4521 go into the lens mount?", {"pattern": r"(\b3\b|three)"}),
    ("part_ref", "What is p4560 used for?", {"all": ["Faraday rotator"]}),
    # refuse
    ("refuse", "What torque do the cover screws get on the laser module?", {"refuse": True}),
    ("refuse", "What colour is the strain relief boot on FCL7?", {"refuse": True}),
    ("refuse", "Who is the supplier of the Faraday rotator crystal?", {"refuse": True}),
    ("refuse", "What does a KLM2 lens mount cost to build?", {"refuse": True}),
    ("refuse", "What wavelength is the laser diode in LDM4?", {"refuse": True}),
    ("refuse", "What is the first step of the beam expander BEX3?", {"refuse": True}),
    ("refuse", "How long does step 12 of the optical isolator take?", {"refuse": True}),
    ("refuse", "Which grit of polishing film is used on the connector end face?", {"refuse": True}),
    ("refuse", "How many operators staff the lens mount line?", {"refuse": True}),
]

with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
    for cat, q, e in Q:
        f.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
