"""Write questions.jsonl of the blind438 held-out set (run from this folder).

    /work/wt/lead/.venv/bin/python make_questions.py

Expectations follow the documents in docs/ as `kb show <ID> --json` reads them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

# Product names as whole words: the ID or the product kind.
NAME = {
    "MDB5": r"(\bMDB5\b|motori[sz]ed deadbolt)",
    "KPH3": r"(\bKPH3\b|keypad housing)",
    "KES8": r"(\bKES8\b|escutcheon)",
    "ITU6": r"(\bITU6\b|thumbturn)",
}
NOT_NAME = {
    "MDB5": ["MDB5", "motorised deadbolt", "motorized deadbolt"],
    "KPH3": ["KPH3", "keypad housing"],
    "KES8": ["KES8", "escutcheon"],
    "ITU6": ["ITU6", "thumbturn"],
}


def products(*ids):
    pattern = "(?s)" + "".join(f"(?=.*{NAME[i]})" for i in ids)
    none = [s for p in NAME if p not in ids for s in NOT_NAME[p]]
    return {"pattern": pattern, "none": none}


MDB5_TOOLS = ["chassis fixture", "grease syringe", "motor clip tool", "arbor press", "ESD tweezers",
              "torque driver", "throw test stand"]
KPH3_TOOLS = ["keypad nest", "key mat roller", "ESD tweezers", "torque driver", "gasket roller", "snap press",
              "label printer", "keypad tester", "leak tester"]
KES8_TOOLS = ["escutcheon fixture", "arbor press", "spring hook", "torque driver", "gasket roller", "keypad tester"]
ITU6_TOOLS = ["assembly fixture", "knob press", "spring hook", "soldering iron", "torque gauge", "pairing tester"]

Q = [
    # first_last
    ("first_last", "What's the very first thing done when building the MDB5 deadbolt?", {"all": ["Load chassis"]}),
    ("first_last", "Which operation closes out the KPH3 routing?", {"all": ["Leak test"]}),
    ("first_last", "On the exterior escutcheon KES8, what do you start with?", {"all": ["Load escutcheon plate"]}),
    ("first_last", "last step for ITU6?", {"all": ["Pairing test"]}),
    ("first_last", "What is the final operation on the motorised deadbolt before it leaves the line?",
     {"all": ["Throw test"]}),
    ("first_last", "Where does the keypad housing job begin - which op comes first?", {"all": ["Load front shell"]}),
    # product_tools
    ("product_tools", "Which tools do I need at the bench for the whole MDB5 build?", {"all": MDB5_TOOLS}),
    ("product_tools", "list every tool used on kph3", {"all": KPH3_TOOLS}),
    ("product_tools", "What tooling does the exterior keypad escutcheon call for?", {"all": KES8_TOOLS}),
    ("product_tools", "I'm setting up a station for ITU6. What tools should be there?", {"all": ITU6_TOOLS}),
    ("product_tools", "Give me all the equipment needed to put a keypad housing together, start to finish.",
     {"all": KPH3_TOOLS}),
    # product_parts
    ("product_parts", "What parts go into the MDB5? I need the full list of part numbers.",
     {"ids": ["p12640", "p12641", "p12642", "p12643", "p12644", "p12645", "p12646"]}),
    ("product_parts", "Bill of materials for KPH3 please",
     {"ids": ["p12650", "p12651", "p12652", "p12653", "p12645", "p12654", "p12655", "p12656"]}),
    ("product_parts", "Which part numbers are used on the KES8 escutcheon?",
     {"ids": ["p12657", "p12658", "p12659", "p12652", "p12645", "p12654"]}),
    ("product_parts", "What components does the interior thumbturn unit consist of?",
     {"ids": ["p12647", "p12648", "p12659", "p12649"]}),
    # before_after
    ("before_after", "On MDB5, which steps does Connect motor leads wait on directly?",
     {"all": ["Press worm gear", "Fit sensor board"], "none": ["Close cover", "Throw test"]}),
    ("before_after", "Everything that has to be finished before the cover goes on the MDB5 - list all of it, "
     "not just the step right before.",
     {"all": ["Load chassis", "Insert bolt slide", "Mount gear motor", "Press worm gear", "Fit sensor board",
              "Connect motor leads"], "none": ["Throw test"]}),
    ("before_after", "Once the front shell is loaded on KPH3, which ops can follow straight away?",
     {"all": ["Insert key mat", "Fit light pipe"], "none": ["Mount keypad PCB", "Leak test"]}),
    ("before_after", "What comes right after the back plate is attached on the keypad housing?",
     {"all": ["Apply rating label", "Backlight test"], "none": ["Leak test", "Seat rear gasket"]}),
    ("before_after", "Which operations have to be done immediately before the KPH3 leak test?",
     {"all": ["Apply rating label", "Backlight test"], "none": ["Attach back plate", "Load front shell"]}),
    ("before_after", "For ITU6, what all needs to be done before checking the knob return? Include the earlier "
     "steps too.",
     {"all": ["Load thumbturn housing", "Fit thumbturn knob", "Hook return spring", "Insert battery tray",
              "Solder battery leads"], "none": ["Pairing test"]}),
    ("before_after", "On the KES8, what's the next step after the return spring goes in?",
     {"all": ["Mount keypad PCB"], "none": ["Function test", "Load escutcheon plate"]}),
    # times
    ("times", "How long does step 3 on MDB5 take?", {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "What's the total assembly time for one motorised deadbolt?",
     {"pattern": r"\b435\b|\b7\.25\s*min"}),
    ("times", "How much time is given on KPH3 for pressing the gasket into the groove?", {"pattern": r"\b35\b"}),
    ("times", "total time to build one KPH3?", {"pattern": r"\b335\b"}),
    ("times", "How long is op 80 on the keypad housing?", {"pattern": r"\b60\b|\b1\s*min"}),
    ("times", "How long does the function test on KES8 run?", {"pattern": r"\b120\b|\b2\s*min"}),
    ("times", "If I add up all the KES8 steps, how long does one escutcheon take?",
     {"pattern": r"\b315\b|\b5\.25\s*min"}),
    # counts
    ("counts", "How many steps are in the MDB5 routing?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many operations does KPH3 have?", {"pattern": r"\b9\b|\bnine\b"}),
    ("counts", "How many distinct part numbers does the KES8 use?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different tools does the ITU6 instruction call for?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many steps does the interior thumbturn unit have?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many separate part numbers are on the MDB5?", {"pattern": r"\b7\b|\bseven\b"}),
    # products_using
    ("products_using", "Which products use the torque driver?", products("MDB5", "KPH3", "KES8")),
    ("products_using", "Where is part p12652 used - in which products?", products("KPH3", "KES8")),
    ("products_using", "Which assemblies need the arbor press?", products("MDB5", "KES8")),
    ("products_using", "Which products is the return spring p12659 built into?", products("KES8", "ITU6")),
    ("products_using", "what products need a gasket roller", products("KPH3", "KES8")),
    ("products_using", "Do any of our products use ESD tweezers? Which ones?", products("MDB5", "KPH3")),
    # loose_step
    ("loose_step", "On MDB5, which step is the one where the little gear gets pushed onto the motor shaft?",
     {"all": ["Press worm gear"]}),
    ("loose_step", "KPH3: at which op does the rubber keypad go into the shell?", {"all": ["Insert key mat"]}),
    ("loose_step", "For the escutcheon, what's the step called where the seal is rolled into the groove?",
     {"all": ["Press in weather seal"]}),
    ("loose_step", "ITU6 - which step is the soldering of the battery wires?", {"all": ["Solder battery leads"]}),
    ("loose_step", "Which MDB5 step is the one where the bolt gets greased and slid in?",
     {"all": ["Insert bolt slide"]}),
    ("loose_step", "What step on the keypad housing is where you check that the keys light up?",
     {"all": ["Backlight test"]}),
    # part_ref
    ("part_ref", "What is p12643 for?", {"all": ["worm gear"]}),
    ("part_ref", "How many of part p12645 go into one KPH3?", {"pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "Which step of ITU6 uses p12649?", {"all": ["Insert battery tray"]}),
    ("part_ref", "what's p12656", {"all": ["rating label"]}),
    ("part_ref", "How many p12645 screws does the MDB5 need?", {"pattern": r"\b4\b|\bfour\b"}),
    # refuse
    ("refuse", "How long does it take to assemble the ITU6?", {"refuse": True}),
    ("refuse", "What torque are the cover screws on the MDB5 tightened to?", {"refuse": True}),
    ("refuse", "Who supplies the DC gear motor for the deadbolt?", {"refuse": True}),
    ("refuse", "How long does the pairing test on the thumbturn unit take?", {"refuse": True}),
    ("refuse", "What colour is the silicone key mat on KPH3?", {"refuse": True}),
    ("refuse", "What's the cycle time for the smart lock strike plate SPL2?", {"refuse": True}),
    ("refuse", "Which grease goes in the syringe for the bolt slide?", {"refuse": True}),
    ("refuse", "What firmware version gets flashed onto the keypad PCB?", {"refuse": True}),
]


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for category, question, expect in Q:
            fh.write(json.dumps({"category": category, "question": question, "expect": expect}) + "\n")
    print(len(Q), "questions")
