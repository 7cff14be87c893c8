"""Write questions.jsonl of the blind354 held-out set (run from this folder).

    python make_questions.py

Every question is written out by hand below; the expectations follow the documents in docs/
as `kb show <ID> --json` reads them (times in seconds as stored, minute forms also accepted).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

KIND = {
    "LGH5": "lever group head",
    "SGH9": "saturated group head",
    "CTW3": "cool-touch steam wand",
    "BJW7": "ball-joint steam wand",
}


def products(*ids: str) -> str:
    """A pattern that needs every product, by whole-word ID or by its kind."""
    return "(?s)" + "".join(rf"(?=.*(\b{i}\b|{KIND[i]}))" for i in ids)


def count(n: int, word: str) -> str:
    """A tolerant count pattern: the number or its word, but not a step number ("step 6")."""
    return rf"(?<!step )(?<!op )\b({n}|{word})\b"


N8 = count(8, "eight")
N6 = count(6, "six")
TWO = count(2, "two")

Q = [
    # ------------------------------------------------------------------ first_last (6)
    ("first_last", "I've got a fitter on the phone who is finishing lever group heads, the LGH5. "
     "He wants to know which operation closes out the job on that one.",
     {"pattern": r"pressure test"}),
    ("first_last", "Caller is starting a batch of saturated group heads (SGH9) this morning. "
     "What's the first thing done on the routing sheet?",
     {"pattern": r"mount(ing)? (the )?(saturated )?group body"}),
    ("first_last", "Technician on the SGH9 line asks: once everything else is done, what is the final operation "
     "before the group head leaves the station?",
     {"pattern": r"flush(ing)? (the )?group", "none": ["Mount group body"]}),
    ("first_last", "New starter on the cool-touch steam wand CTW3 bench. Where does he begin, which step is number one?",
     {"pattern": r"clamp(ing)? (the )?(double-wall )?wand tube"}),
    ("first_last", "Someone's building the ball-joint steam wand, BJW7. What do they start with?",
     {"pattern": r"clamp(ing)? (the )?ball joint", "none": ["Fix panel screws"]}),
    ("first_last", "For BJW7 steam wands, the tech wants to know what the last step in the instruction is.",
     {"pattern": r"swivel(ling)? leak check"}),

    # ------------------------------------------------------------------ product_tools (5)
    ("product_tools", "A line lead is kitting out a bench for the LGH5 lever group head and wants the full tool "
     "list for the whole build so nothing is missing. Can you give me every tool?",
     {"all": ["group fixture", "O-ring pick", "piston guide", "spring compressor", "pin press", "gasket press",
              "screen installer", "leak test rig"]}),
    ("product_tools", "Customer is setting up to assemble SGH9 saturated group heads. Which tools will they need "
     "across all operations?",
     {"all": ["flange fixture", "torque wrench", "arbor press", "gasket press", "screen installer",
              "open-end spanner", "leak test rig", "flow meter"]}),
    ("product_tools", "What tooling does the CTW3 steam wand instruction call for, start to finish?",
     {"all": ["soft-jaw vice", "liner pusher", "O-ring pick", "torque wrench", "heat gun", "steam test rig"]}),
    ("product_tools", "Tech building the ball-joint wand BJW7 asks which tools he should have at hand for it.",
     {"all": ["joint fixture", "O-ring pick", "torque wrench", "tip spanner", "steam test rig"]}),
    ("product_tools", "On the SGH9 sheet, just ops 10, 20 and 30 - which tools do those three use?",
     {"all": ["flange fixture", "torque wrench", "arbor press"], "none": ["gasket press", "open-end spanner"]}),

    # ------------------------------------------------------------------ product_parts (4)
    ("product_parts", "Stores wants to pick a complete kit for one LGH5 lever group head. "
     "Which part numbers go into it?",
     {"ids": ["p11240", "p11241", "p11242", "p11243", "p11244", "p11245", "p11246"]}),
    ("product_parts", "Could you list all the parts, with their numbers, that the saturated group head SGH9 uses?",
     {"ids": ["p11240", "p11241", "p11247", "p11248", "p11249", "p11250", "p11251"]}),
    ("product_parts", "Planner asks for the bill of parts of the cool-touch wand CTW3, part numbers please.",
     {"ids": ["p11252", "p11253", "p11254", "p11255", "p11256"]}),
    ("product_parts", "What parts go into a BJW7 ball-joint steam wand? I need the part numbers.",
     {"ids": ["p11249", "p11252", "p11253", "p11257", "p11258", "p11259"]}),

    # ------------------------------------------------------------------ before_after (7)
    ("before_after", "Fitter on LGH5 is about to hang the lever arm. What has to be done immediately before that?",
     {"pattern": r"fit(ting)? (the )?lever spring", "none": ["Press group gasket", "Fit shower screen"]}),
    ("before_after", "On the lever group head LGH5, the tech wants to snap the shower screen in early. "
     "Which operations must already be complete before he can fit the shower screen?",
     {"all": ["Clamp group casting", "Press group gasket"],
      "none": ["Fit piston seals", "Insert piston", "Fit lever spring", "Mount lever arm"]}),
    ("before_after", "Working through a CTW3 wand: the PTFE liner has just gone in. What's the next step?",
     {"pattern": r"tip o-ring"}),
    ("before_after", "SGH9 group head. The leak test is next on the sheet - which operations feed straight into it, "
     "i.e. its direct predecessors?",
     {"pattern": r"(?s)(?=.*shower screen)(?=.*temperature probe)", "none": ["Flush group"]}),
    ("before_after", "Once the solenoid valve is mounted on an SGH9, which operation is waiting directly on that one?",
     {"pattern": r"temperature probe", "none": ["Install dispersion block", "Press group gasket"]}),
    ("before_after", "Caller on SGH9 asks: does the group gasket pressing have to wait for the solenoid valve "
     "to be fitted?",
     {"yes": False}),
    ("before_after", "Ball-joint wand BJW7 - before the steam tip can be screwed on, what all has to be finished "
     "beforehand?",
     {"all": ["Clamp ball joint", "Fit joint seals", "Insert wand tube"],
      "none": ["Fix panel screws", "Swivel leak check"]}),

    # ------------------------------------------------------------------ times (7)
    ("times", "Time study question from the LGH5 cell: how long is step 4 allowed to take?",
     {"pattern": r"\b120\b|\b2 ?min"}),
    ("times", "What's the total assembly time for one lever group head LGH5, all steps added up?",
     {"pattern": r"\b640\b|10:40|10 ?min(ute)?s?,? (and )?40 ?s"}),
    ("times", "On LGH5, how much time is given for pushing the piston into the bore?",
     {"pattern": r"\b90\b|1\.5 ?min|one and a half min"}),
    ("times", "For SGH9, op 60 - what's the time on the sheet?",
     {"pattern": r"\b45\b"}),
    ("times", "Supervisor wants the sum of all operation times for one SGH9 saturated group head.",
     {"pattern": r"\b455\b|7:35|7 ?min(ute)?s?,? (and )?35 ?s"}),
    ("times", "Adding up every step, how long does a BJW7 ball-joint wand take to build?",
     {"pattern": r"\b390\b|6\.5 ?min|6:30|6 ?min(ute)?s?,? (and )?30 ?s"}),
    ("times", "BJW7 again: how long is the check where they swing the wand around looking for leaks?",
     {"pattern": r"\b120\b|\b2 ?min"}),

    # ------------------------------------------------------------------ counts (6)
    ("counts", "How many steps are there in the LGH5 lever group head instruction?",
     {"pattern": N8}),
    ("counts", "Tooling budget for SGH9: how many different tools does that routing use?",
     {"pattern": N8}),
    ("counts", "Caller wants a quick count - how many operations does the cool-touch steam wand CTW3 have?",
     {"pattern": N6}),
    ("counts", "For the BJW7 wand, how many distinct tools are involved (count each tool once)?",
     {"pattern": count(5, "five")}),
    ("counts", "How many different part numbers does one BJW7 need?",
     {"pattern": N6}),
    ("counts", "LGH5 lever group head: how many distinct part numbers are on it?",
     {"pattern": count(7, "seven")}),

    # ------------------------------------------------------------------ products_using (6)
    ("products_using", "We're sending one O-ring pick out for repair. Which products use an O-ring pick?",
     {"pattern": products("LGH5", "CTW3", "BJW7"), "none": ["SGH9"]}),
    ("products_using", "Which of our assemblies need the torque wrench somewhere in their process?",
     {"pattern": products("SGH9", "CTW3", "BJW7"), "none": ["LGH5"]}),
    ("products_using", "Purchasing asks which products consume the group gasket p11240.",
     {"pattern": products("LGH5", "SGH9"), "none": ["CTW3", "BJW7"]}),
    ("products_using", "The M4 screws, p11249 - which products are they used in?",
     {"pattern": products("SGH9", "BJW7"), "none": ["LGH5", "CTW3"]}),
    ("products_using", "The steam test rig is down for calibration tomorrow. Which products can't be finished "
     "without it?",
     {"pattern": products("CTW3", "BJW7"), "none": ["LGH5", "SGH9"]}),
    ("products_using", "There's a supplier problem with the four-hole steam tip. Which products use it?",
     {"pattern": products("CTW3", "BJW7"), "none": ["LGH5", "SGH9"]}),

    # ------------------------------------------------------------------ loose_step (6)
    ("loose_step", "On the LGH5, the bit where the rubber seal gets pressed into the groove under the group - "
     "what tool does the tech use for that?",
     {"all": ["gasket press"]}),
    ("loose_step", "SGH9: when they screw the temperature sensor into its well, which tool is that done with?",
     {"all": ["open-end spanner"]}),
    ("loose_step", "CTW3 wand - the step where the rubber handle is warmed up and pushed over the tube. "
     "What part number goes on there?",
     {"ids": ["p11256"]}),
    ("loose_step", "For BJW7, when the joint gets bolted onto the machine's front panel plate, which parts are used "
     "and how many?",
     {"ids": ["p11249"], "pattern": TWO}),
    ("loose_step", "On the saturated group head, the operation where the water spreader block is pushed in until "
     "it bottoms - what tool is used?",
     {"all": ["arbor press"]}),
    ("loose_step", "LGH5: the step where they hang the handle in the yoke and press the pin in - "
     "what is that operation called on the instruction?",
     {"pattern": r"mount(ing)? (the )?lever arm"}),

    # ------------------------------------------------------------------ part_ref (5)
    ("part_ref", "A tech found a bag labelled p11255 on his bench. What is that part and what's it for?",
     {"all": ["PTFE liner"], "pattern": products("CTW3")}),
    ("part_ref", "How many of part p11244 go into one LGH5?",
     {"pattern": TWO}),
    ("part_ref", "For the SGH9, how many pieces of p11249 per group head?",
     {"pattern": TWO}),
    ("part_ref", "Stores has p11251 on a shortage list and wants to know which operation it is fitted in.",
     {"pattern": r"temperature probe"}),
    ("part_ref", "On BJW7, which step uses p11253?",
     {"pattern": r"fit(ting)? (the )?steam tip|step 5"}),

    # ------------------------------------------------------------------ refuse (8)
    ("refuse", "Planner wants to balance the CTW3 cool-touch wand line. What is the total build time for one wand?",
     {"refuse": True}),
    ("refuse", "On the CTW3, the steam tip is tightened 'to torque' - what torque value in Nm is that?",
     {"refuse": True}),
    ("refuse", "For the BJW7 swivel leak check, what steam pressure should the rig be set to?",
     {"refuse": True}),
    ("refuse", "Who is the supplier of the group gasket used on the lever group head?",
     {"refuse": True}),
    ("refuse", "How many LGH5 lever group heads is one operator expected to finish per shift?",
     {"refuse": True}),
    ("refuse", "What coil voltage does the solenoid valve on the SGH9 run on?",
     {"refuse": True}),
    ("refuse", "A customer asks about the portafilter PFW2: what's the first assembly step for that one?",
     {"refuse": True}),
    ("refuse", "What material is the shower screen on the SGH9 made of?",
     {"refuse": True}),
]


def main() -> None:
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for category, question, expect in Q:
            fh.write(json.dumps({"category": category, "question": question, "expect": expect}) + "\n")
    counts: dict[str, int] = {}
    for category, _, _ in Q:
        counts[category] = counts.get(category, 0) + 1
    print(len(Q), counts)


if __name__ == "__main__":
    main()
