"""Write questions.jsonl of the blind160 held-out set (run from this folder).

Expectations follow docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

EGH4_TOOLS = ["assembly fixture", "torque wrench", "gasket press", "shower screen tool", "bearing press",
              "O-ring pick", "leak tester"]
SWV8_TOOLS = ["valve vise", "O-ring pick", "spring hook", "torque wrench", "hex key", "leak tester"]
VPM3_TOOLS = ["assembly fixture", "damper insertion tool", "torque wrench", "hose clip pliers",
              "open-end spanner", "vibration meter"]
BBL5_TOOLS = ["boiler cradle", "torque wrench", "gasket press", "open-end spanner", "screwdriver", "leak tester"]

Q = [
    # first_last
    ("first_last", "For the espresso group head EGH4, which is the operation we make at the very beginning?",
     {"all": ["Clamp group casting"]}),
    ("first_last", "what is the last operation of the steam wand valve swv8, the one that closes the routing?",
     {"all": ["Steam leak test"]}),
    ("first_last", "On VPM3 by what operation do we start?", {"all": ["Place mount bracket"]}),
    ("first_last", "The final operation for the vibration pump mount, which one is it please", {"all": ["Vibration check"]}),
    ("first_last", "BBL5 brew boiler lid: with which step does the assembly finish?", {"all": ["Pressure test"]}),
    ("first_last", "Tell me the first operation to do on the boiler lid BBL5", {"all": ["Clamp boiler shell"]}),
    # product_tools
    ("product_tools", "Which are all the tools necessary for to assemble the group head EGH4?", {"all": EGH4_TOOLS}),
    ("product_tools", "give me the list of the tooling used on SWV8, complete", {"all": SWV8_TOOLS}),
    ("product_tools", "What tools does the operator need for the vibration pump mount VPM3 ?", {"all": VPM3_TOOLS}),
    ("product_tools", "For the brew boiler lid, which equipments and tools are employed in the whole process?",
     {"all": BBL5_TOOLS}),
    ("product_tools", "the tool necessary to mount the steam wand tube on SWV8, what is it?",
     {"all": ["torque wrench"], "none": ["O-ring pick", "valve vise"]}),
    # product_parts
    ("product_parts", "Which are the pieces that enter in the group head EGH4? all of them with their numbers",
     {"ids": ["p9560", "p9561", "p9562", "p9563", "p9564", "p9565", "p9566", "p9567", "p9568", "p9575"]}),
    ("product_parts", "list the components of steam wand valve SWV8",
     {"ids": ["p9570", "p9571", "p9572", "p9573", "p9574", "p9575", "p9576", "p9577", "p9578", "p9579"]}),
    ("product_parts", "What parts are consumed in the VPM3 assembly?",
     {"ids": ["p9580", "p9581", "p9582", "p9583", "p9565", "p9584", "p9585", "p9586", "p9587"]}),
    ("product_parts", "the brew boiler lid BBL5 is made of which pieces?",
     {"ids": ["p9590", "p9591", "p9592", "p9593", "p9594", "p9595", "p9596", "p9597", "p9587", "p9598"]}),
    # before_after
    ("before_after", "On EGH4, what must be done directly before we can mount the shower screen?",
     {"all": ["Fit dispersion block", "Press group gasket"], "none": ["Press cam bearing", "Mount lever arm"]}),
    ("before_after", "Before to mount the lever arm on the group head, which operations must be finished, all of them "
     "and not only the last one?",
     {"all": ["Press cam bearing", "Clamp group casting"],
      "none": ["Fit dispersion block", "Press group gasket", "Mount shower screen"]}),
    ("before_after", "SWV8: once the valve body is clamped, which operations can follow immediately?",
     {"all": ["Insert valve stem", "Fit return spring", "Fit ball joint"],
      "none": ["Screw bonnet", "Mount steam wand", "Attach control knob"]}),
    ("before_after", "Is it obligatory to fit the return spring before the steam wand is mounted, on the steam wand valve?",
     {"yes": False}),
    ("before_after", "brew boiler lid: the operations which follow directly the bolting of the lid, which are they?",
     {"all": ["Fit safety valve", "Mount thermostat"], "none": ["Clamp boiler shell", "Fit heating element"]}),
    ("before_after", "For VPM3, after the vibration pump is seated on the dampers, what is the operation which follows?",
     {"all": ["Fasten pump clamp"], "none": ["Insert rubber dampers", "Screw outlet fitting"]}),
    ("before_after", "On BBL5 must the lid gasket be pressed before we can do the pressure test?", {"yes": True}),
    # times
    ("times", "What is the duration of the step 6 of EGH4?", {"pattern": r"\b120\b|\b2 min"}),
    ("times", "how much time in total takes the group head EGH4 for one piece", {"pattern": r"\b585\b"}),
    ("times", "steam wand valve, operation 40: its time is how much?", {"pattern": r"\b70\b"}),
    ("times", "What is the total assembly time of SWV8?", {"pattern": r"\b400\b"}),
    ("times", "the pressure test of the brew boiler lid dures how long?", {"pattern": r"\b180\b|\b3 min"}),
    ("times", "Sum of all the times of the operations of BBL5?", {"pattern": r"\b570\b|\b9\.5 min"}),
    ("times", "On the group head, how long for pressing the gasket into its groove?", {"pattern": r"\b45\b"}),
    # counts
    ("counts", "how many of operations there are in the routing of EGH4?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "The steam wand valve needs how many different tools?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many rubber dampers go in the pump mount VPM3?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "Number of lid bolts to put on the brew boiler lid?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "VPM3 counts how many steps in total?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many distinct tools for the group head EGH4", {"pattern": r"\b7\b|\bseven\b"}),
    # products_using
    ("products_using", "Which products are using the torque wrench?",
     {"all": ["EGH4", "SWV8", "VPM3", "BBL5"]}),
    ("products_using", "In which products do we employ the leak tester?",
     {"all": ["EGH4", "SWV8", "BBL5"], "none": ["VPM3"]}),
    ("products_using", "the gasket press, it serves for which products?",
     {"all": ["EGH4", "BBL5"], "none": ["SWV8", "VPM3"]}),
    ("products_using", "Which products contain the O-ring 8x1.5 p9575?",
     {"all": ["EGH4", "SWV8"], "none": ["VPM3", "BBL5"]}),
    ("products_using", "the PTFE washer p9587 is mounted in what products?",
     {"all": ["VPM3", "BBL5"], "none": ["EGH4", "SWV8"]}),
    ("products_using", "Where is the assembly fixture used, for which products?",
     {"all": ["EGH4", "VPM3"], "none": ["SWV8", "BBL5"]}),
    # loose_step
    ("loose_step", "On the group head, the moment where the cam bearing of the lever gets pushed into the side bore: "
     "with which tool?", {"all": ["bearing press"]}),
    ("loose_step", "SWV8 - when the knob is put on the stem and the little screw tightened, which pieces are used?",
     {"ids": ["p9578", "p9579"]}),
    ("loose_step", "For the pump mount, the operation where one pushes the hose on the inlet and crimps the clip, "
     "what tool is needed?", {"all": ["hose clip pliers"]}),
    ("loose_step", "brew boiler lid: how long is the operation where the heating element is put in with its gasket?",
     {"pattern": r"\b120\b|\b2 min"}),
    ("loose_step", "EGH4, the bit where the screen is laid on the dispersion block and screwed: which are the pieces?",
     {"ids": ["p9563", "p9564"]}),
    ("loose_step", "On the steam wand valve, the stage where the wand tube is screwed into the ball joint - "
     "what is this operation called and with which tool?", {"all": ["Mount steam wand", "torque wrench"]}),
    # part_ref
    ("part_ref", "what is p9581 for?", {"all": ["rubber damper"]}),
    ("part_ref", "How many of part p9565 are needed on the group head EGH4?", {"pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "p9595, in which operation is it mounted?", {"all": ["Bolt boiler lid"]}),
    ("part_ref", "on SWV8 which step uses the part p9572 and in what quantity?",
     {"all": ["Insert valve stem"], "pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "What is the piece p9590?", {"all": ["boiler shell"]}),
    # refuse
    ("refuse", "What is the total time for assembling the vibration pump mount VPM3?", {"refuse": True}),
    ("refuse", "How long lasts the vibration check on VPM3?", {"refuse": True}),
    ("refuse", "To which torque must the lid bolts of BBL5 be tightened, in Nm?", {"refuse": True}),
    ("refuse", "Who is the supplier of the heating element for the brew boiler lid?", {"refuse": True}),
    ("refuse", "What does cost the steam wand tube of SWV8?", {"refuse": True}),
    ("refuse", "At which temperature switches the thermostat of the boiler lid BBL5?", {"refuse": True}),
    ("refuse", "What is the first operation of the grinder burr carrier GBC7?", {"refuse": True}),
    ("refuse", "How many group heads EGH4 are produced per shift on the line?", {"refuse": True}),
]


def main() -> None:
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}, ensure_ascii=False) + "\n")


if __name__ == "__main__":
    main()
