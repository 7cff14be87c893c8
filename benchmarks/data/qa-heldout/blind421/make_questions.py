"""Write questions.jsonl of the blind421 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(yes, no):
    """Whole-word pattern: every product in `yes` named, none in `no`."""
    look = "".join(rf"(?=.*\b{p}\b)" for p in yes) + "".join(rf"(?!.*\b{p}\b)" for p in no)
    return {"pattern": "(?s)^" + look}


KEM4_TOOLS = ["motor fixture", "bearing press", "rotor guide", "crimping pliers", "torque driver",
              "impeller press", "motor test bench"]
DCE7_TOOLS = ["flange nest", "stator press", "torque driver", "rotor guide", "soldering station", "snap fixture",
              "motor test bench"]
MGF5_TOOLS = ["filter fixture", "rivet gun", "edge folding press", "latch pliers", "inspection lamp"]
BGF2_TOOLS = ["filter fixture", "rivet gun", "torque driver", "deburring tool", "inspection lamp"]

Q = [
    # first_last
    ("first_last", "You'll be on the KEM4 extractor fan motors from tomorrow. What's the very first thing you do on one?",
     {"all": ["Mount stator"]}),
    ("first_last", "We're moving you to the DCE7 EC motor cell this week. Which operation closes out its routing?",
     {"all": ["Function test"]}),
    ("first_last", "The MGF5 mesh filters arrive as a kit of loose parts. Where does the build actually start?",
     {"all": ["Place frame"]}),
    ("first_last", "On the BGF2 baffle filters, what's the last job done before a filter is packed?",
     {"all": ["Final inspection"]}),
    ("first_last", "quick one about KEM4 - which step finishes the motor off?",
     {"all": ["Run test"]}),
    ("first_last", "When a fresh DCE7 comes to your bench, what do you do first?",
     {"all": ["Load motor flange"]}),
    # product_tools
    ("product_tools", "I need you to lay out the kit at the KEM4 station before the shift. Which tools does the whole KEM4 "
     "job use?", {"all": KEM4_TOOLS}),
    ("product_tools", "The DCE7 cell is being moved to another hall next month. What tooling has to go with it?",
     {"all": DCE7_TOOLS}),
    ("product_tools", "You're covering the mesh grease filter bench today. Which tools will you need there?",
     {"all": MGF5_TOOLS}),
    ("product_tools", "For the BGF2 baffle filter, can you list every tool the assembly calls for?",
     {"all": BGF2_TOOLS}),
    ("product_tools", "One thing I noticed on the MGF5: a tool gets picked up in more than one step. Which tool is it?",
     {"all": ["filter fixture"], "none": ["rivet gun", "edge folding press", "latch pliers", "inspection lamp"]}),
    # product_parts
    ("product_parts", "Stores want the full parts list for a KEM4 motor. Which part numbers go into it?",
     {"ids": ["p12360", "p12361", "p12362", "p12363", "p12364", "p12365", "p12366", "p12367"]}),
    ("product_parts", "I'm checking the DCE7 kanban cards. What parts does one DCE7 consume?",
     {"ids": ["p12368", "p12369", "p12370", "p12365", "p12371", "p12362", "p12372"]}),
    ("product_parts", "Which components make up an MGF5 filter?",
     {"ids": ["p12373", "p12374", "p12375", "p12376", "p12377"]}),
    ("product_parts", "We're setting up the line-side rack for the baffle filters. What parts does BGF2 need?",
     {"ids": ["p12378", "p12379", "p12376", "p12375", "p12365"]}),
    # before_after
    ("before_after", "Before the end shields go onto a KEM4, which operations have to be done immediately beforehand?",
     {"all": ["Insert rotor", "Fit thermal fuse"], "none": ["Press impeller", "Run test", "Connect run capacitor"]}),
    ("before_after", "For KEM4, list everything that has to be done, directly or further back, before the run test "
     "can start.", {"all": ["Mount stator", "Press rotor bearings", "Insert rotor", "Fit thermal fuse",
                            "Mount end shields", "Connect run capacitor", "Press impeller"]}),
    ("before_after", "On DCE7 the phase wires get soldered at some point. What needs to be finished before that?",
     {"all": ["Fit control board", "Insert outer rotor"], "none": ["Snap board cover", "Function test"]}),
    ("before_after", "Say the stator has just been pressed on a DCE7. Which operations still depend on it, all the way "
     "to the end?", {"all": ["Insert outer rotor", "Solder phase wires", "Snap board cover", "Function test"],
                     "none": ["Fit control board"]}),
    ("before_after", "The spring latch on the MGF5 - what must be done before it goes in?",
     {"all": ["Rivet pull handle", "Fold frame edges"], "none": ["Visual inspection"]}),
    ("before_after", "The mesh layers are in on an MGF5. What comes straight after that?",
     {"all": ["Fold frame edges"], "none": ["Rivet pull handle"]}),
    ("before_after", "The blades on a BGF2 have just been riveted. What's the next operation?",
     {"all": ["Fit pull handle"], "none": ["Insert baffle blades"]}),
    # times
    ("times", "I'm redoing the line balance. How long is step 5 on the KEM4 planned for?",
     {"pattern": r"\b90\b|1\.5 min"}),
    ("times", "What's the total work content of one KEM4 motor, all steps added up?",
     {"pattern": r"\b500\b|8 min(utes?)? (and )?20"}),
    ("times", "How much time is allowed for soldering the phase wires on the DCE7?",
     {"pattern": r"\b55\b"}),
    ("times", "Add up the whole DCE7 routing for me - how long does one motor take?",
     {"pattern": r"\b325\b|5 min(utes?)? (and )?25"}),
    ("times", "On the baffle filter BGF2, how long does riveting the blades take?",
     {"pattern": r"\b120\b|\b2 min"}),
    ("times", "Total assembly time for a BGF2, please.",
     {"pattern": r"\b385\b|6 min(utes?)? (and )?25"}),
    ("times", "The DCE7 sheet uses op codes. What's the standard time for op 30?",
     {"pattern": r"\b60\b|\b1 min"}),
    # counts
    ("counts", "How many steps are in the KEM4 routing?",
     {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "For DCE7, how many different part numbers are used?",
     {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different tools does the MGF5 need altogether?",
     {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "The baffle filter BGF2 - how many operations does it have?",
     {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many M4 screws go into one KEM4?",
     {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "We're pricing a tool crib for the DCE7 cell. How many distinct tools does it use?",
     {"pattern": r"\b7\b|\bseven\b"}),
    # products_using
    ("products_using", "The torque driver is due for calibration. Which products will be held up while it's away?",
     products(["KEM4", "DCE7", "BGF2"], ["MGF5"])),
    ("products_using", "Our rivet gun is broken. Which products need it?",
     products(["MGF5", "BGF2"], ["KEM4", "DCE7"])),
    ("products_using", "Part p12362 is on a supplier hold. Which products use it?",
     products(["KEM4", "DCE7"], ["MGF5", "BGF2"])),
    ("products_using", "There's a quality alert on p12365. What products is it built into?",
     products(["KEM4", "DCE7", "BGF2"], ["MGF5"])),
    ("products_using", "The motor test bench is down for maintenance on Friday. Which products can't be finished then?",
     products(["KEM4", "DCE7"], ["MGF5", "BGF2"])),
    ("products_using", "We're changing the design of the pull handle. Which products does that affect?",
     products(["MGF5", "BGF2"], ["KEM4", "DCE7"])),
    # loose_step
    ("loose_step", "On the KEM4, what tool do we use for the bit where the impeller goes onto the shaft?",
     {"all": ["impeller press"]}),
    ("loose_step", "The step on DCE7 where the cover gets clicked over the electronics - which tool is that?",
     {"all": ["snap fixture"]}),
    ("loose_step", "When the frame hem gets bent over the mesh on an MGF5, what's the tool for it?",
     {"all": ["edge folding press"]}),
    ("loose_step", "On the baffle filter, which operation takes the burrs off, and how long does it get?",
     {"all": ["Deburr edges"], "pattern": r"\b60\b|\b1 min"}),
    ("loose_step", "On a KEM4, when the capacitor gets hooked up, which part goes in?",
     {"ids": ["p12366"]}),
    ("loose_step", "In the DCE7 routing, which operation is it where the rotor bell slides on?",
     {"all": ["Insert outer rotor"]}),
    # part_ref
    ("part_ref", "I found a bag of p12377 on the bench. What is it for?",
     {"all": ["spring latch", "MGF5"]}),
    ("part_ref", "How many of part p12374 go into one MGF5?",
     {"pattern": r"\b5\b|\bfive\b"}),
    ("part_ref", "Where does p12369 get fitted?",
     {"all": ["Press stator"]}),
    ("part_ref", "How many p12376 does one BGF2 take?",
     {"pattern": r"\b12\b|\btwelve\b"}),
    ("part_ref", "What is p12364 on the KEM4?",
     {"all": ["end shield"]}),
    # refuse
    ("refuse", "I'm filling in the balance sheet for the MGF5. How long does one filter take in total?",
     {"refuse": True}),
    ("refuse", "How many seconds are planned for folding the frame edges on the MGF5?",
     {"refuse": True}),
    ("refuse", "What torque do the end shield screws on the KEM4 get tightened to?",
     {"refuse": True}),
    ("refuse", "Which supplier do we get the EC control boards for DCE7 from?",
     {"refuse": True}),
    ("refuse", "At the KEM4 run test, what speed does the motor have to reach to pass?",
     {"refuse": True}),
    ("refuse", "What solder alloy is used for the phase wire joints on the DCE7?",
     {"refuse": True}),
    ("refuse", "We also build a charcoal filter, the CCF3. What's its first operation?",
     {"refuse": True}),
    ("refuse", "How many BGF2 filters does one shift turn out?",
     {"refuse": True}),
]


def main() -> None:
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
    print(len(Q), "questions")


if __name__ == "__main__":
    main()
