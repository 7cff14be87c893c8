"""Write questions.jsonl of the blind155 held-out set (run from this folder). Expectations follow docs/ and `kb show`."""

import json
from pathlib import Path


def both(*ids):
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = [
    # first_last 6
    ("first_last", "Kindly tell me which operation we start with on the casement stay CSS4.", {"all": ["Clamp stay track"]}),
    ("first_last", "For CSS4, what is the final operation done before the stay leaves the bench?", {"all": ["Friction test"]}),
    ("first_last", "Please tell the very first op in the TTG8 gear box routing.", {"all": ["Load gear housing"]}),
    ("first_last", "TTG8 tilt-turn gear box is finished with which operation, kindly confirm.", {"all": ["Function test"]}),
    ("first_last", "What is the starting step for the sliding door roller SDR2?", {"all": ["Place roller carriage"]}),
    ("first_last", "Sir, on SDR2 what do we do last of all?", {"all": ["Roll test"]}),
    # product_tools 5
    ("product_tools", "Which all tools are required for assembling the casement stay CSS4?",
     {"all": ["stay fixture", "slider jig", "pad press", "riveting press", "torque driver", "force gauge"]}),
    ("product_tools", "Please list the tools the operator needs at the TTG8 station, all of them.",
     {"all": ["housing nest", "pinion press", "rack jig", "riveting press", "grease dispenser", "torque driver", "gear test rig"]}),
    ("product_tools", "Kindly tell which tooling is used over the whole SDR2 roller assembly.",
     {"all": ["carriage fixture", "bearing press", "axle press", "hex key", "torque driver", "test track"]}),
    ("product_tools", "In TTG8, op 50 is done with which tool?", {"all": ["grease dispenser"]}),
    ("product_tools", "What tool is used for step 4 of the sliding door roller?", {"all": ["hex key"]}),
    # product_parts 4
    ("product_parts", "Please give the complete parts list for CSS4 with part numbers.",
     {"ids": ["p9200", "p9201", "p9202", "p9203", "p9204", "p9205", "p9206", "p9207"]}),
    ("product_parts", "Which all parts go into the tilt-turn gear box TTG8?",
     {"ids": ["p9210", "p9211", "p9212", "p9213", "p9214", "p9215", "p9216", "p9204", "p9206"]}),
    ("product_parts", "Kindly share the bill of parts for SDR2, the same with IDs.",
     {"ids": ["p9220", "p9221", "p9222", "p9223", "p9224", "p9225", "p9206"]}),
    ("product_parts", "What parts are consumed in step 4 of CSS4?", {"ids": ["p9203", "p9204"]}),
    # before_after 7
    ("before_after", "Before the arms are pinned to the shoe on CSS4, which operations must be completed directly?",
     {"all": ["Insert friction pad", "Rivet arm links"], "none": ["Screw stop block", "Friction test"]}),
    ("before_after", "On the casement stay, what has to be finished before we can rivet the arm links?",
     {"all": ["Clamp stay track"], "none": ["Fit slider shoe", "Insert friction pad"]}),
    ("before_after", "Once the stop block is screwed on CSS4, what is the next operation?",
     {"all": ["Friction test"], "none": ["Pin arms to shoe"]}),
    ("before_after", "Kindly tell what must be done immediately prior to greasing the gearing in TTG8.",
     {"all": ["Fit rack slide", "Mount locking cam"], "none": ["Close cover", "Press spindle bush"]}),
    ("before_after", "For TTG8, does mounting the locking cam have to wait till the drive pinion is inserted?", {"yes": False}),
    ("before_after", "Is it correct that on TTG8 the drive pinion must go in before the cover is closed, even indirectly?", {"yes": True}),
    ("before_after", "After fitting the roller axles on SDR2, which operation comes immediately next?",
     {"all": ["Insert height adjuster"], "none": ["Roll test", "Press roller bearings"]}),
    # times 7
    ("times", "What is the total time taken for one CSS4 casement stay?", {"pattern": r"\b400\b|6 min(utes)? 40|6\.67"}),
    ("times", "Kindly tell the overall assembly time of TTG8.", {"pattern": r"\b275\b|4 min(utes)? 35|4\.58"}),
    ("times", "How much time does the riveting of the arm links take on CSS4?", {"pattern": r"\b90\b|1\.5 min"}),
    ("times", "Please tell the time taken for step 7 of the casement stay.", {"pattern": r"\b120\b|\b2 min"}),
    ("times", "What is the time for closing the cover on the gear box TTG8?", {"pattern": r"\b40\b"}),
    ("times", "Greasing in TTG8 takes how many seconds?", {"pattern": r"\b20\b"}),
    ("times", "How long is the friction pad insertion on CSS4?", {"pattern": r"\b40\b"}),
    # counts 6
    ("counts", "How many steps are there in the CSS4 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Total nos. of operations for TTG8 please.", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "SDR2 is done in how many steps?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different tools does the sliding door roller SDR2 need?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different part numbers are used in TTG8?", {"pattern": r"\b9\b|\bnine\b"}),
    ("counts", "Kindly count the distinct tools used for the casement stay CSS4.", {"pattern": r"\b6\b|\bsix\b"}),
    # products_using 6
    ("products_using", "Which all products use the torque driver?", {"pattern": both("css4", "ttg8", "sdr2")}),
    ("products_using", "The riveting press is needed on which products?", {"pattern": both("css4", "ttg8"), "none": ["SDR2"]}),
    ("products_using", "Please tell in which assemblies the rivets p9204 are fitted.", {"pattern": both("css4", "ttg8"), "none": ["SDR2"]}),
    ("products_using", "Where all do we consume the M4 countersunk screws?", {"pattern": both("css4", "ttg8", "sdr2")}),
    ("products_using", "Which product requires the bearing press?", {"pattern": r"\bsdr2\b", "none": ["CSS4", "TTG8"]}),
    ("products_using", "Kindly tell the products where the pinion press is used.", {"pattern": r"\bttg8\b", "none": ["CSS4", "SDR2"]}),
    # loose_step 6
    ("loose_step", "On CSS4, which operation is the one where the friction pad gets pushed into the shoe pocket?",
     {"all": ["Insert friction pad"]}),
    ("loose_step", "In the gear box, the bit where grease is put on the pinion and rack, which tool is used for the same?",
     {"all": ["grease dispenser"]}),
    ("loose_step", "What parts go in when the cover is shut and screwed down on TTG8?", {"ids": ["p9215", "p9206"]}),
    ("loose_step", "For the roller SDR2, the step where the axles are pushed through the rollers is done with which tool?",
     {"all": ["axle press"]}),
    ("loose_step", "When the stop block is fixed at the end of the stay track, which parts are used?", {"ids": ["p9205", "p9206"]}),
    ("loose_step", "On SDR2, which tool do we use where the height adjuster is screwed into the carriage?", {"all": ["hex key"]}),
    # part_ref 5
    ("part_ref", "What is part p9222 kindly?", {"all": ["ball bearing"]}),
    ("part_ref", "How many nos. of p9204 go into one CSS4?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "Please tell what p9213 is and in which operation it is fitted.", {"all": ["locking cam", "Mount locking cam"]}),
    ("part_ref", "For TTG8, quantity of p9206 required?", {"pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "p9221 — what is this part?", {"all": ["nylon roller"]}),
    # refuse 8
    ("refuse", "What is the time taken for the roll test on the sliding door roller?", {"refuse": True}),
    ("refuse", "Kindly tell the total assembly time for SDR2.", {"refuse": True}),
    ("refuse", "What torque should the stop block screws on CSS4 be tightened to?", {"refuse": True}),
    ("refuse", "Please tell the acceptable friction force limit in the CSS4 friction test.", {"refuse": True}),
    ("refuse", "How many grams of grease are applied in the TTG8 greasing step?", {"refuse": True}),
    ("refuse", "Which supplier provides the nylon rollers for SDR2?", {"refuse": True}),
    ("refuse", "Kindly tell the first operation for the lift-slide door bogie LSB5.", {"refuse": True}),
    ("refuse", "What is the rated load in kg of the SDR2 roller?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(Path(__file__).resolve().parent / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
