"""Write questions.jsonl of the blind219 held-out set (run from this folder).

Expectations follow docs/ as `kb show <ID>` prints them: times in seconds as stored (minute forms
allowed where a minute answer is natural), part lists as exact ID sets, products as whole words.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(*want: str, absent: tuple[str, ...] = ()) -> dict:
    look = "".join(rf"(?=.*\b{p}\b)" for p in want)
    rule: dict = {"pattern": rf"(?s)^{look}"}
    if absent:
        rule["none"] = list(absent)
    return rule


GNH6_TOOLS = ["bench vise", "arbor press", "nozzle wrench", "cartridge pusher", "micro screwdriver",
              "torque driver", "pressure test rig"]
FRB3_TOOLS = ["assembly fixture", "arbor press", "soft-face mallet", "torque driver", "spring hook",
              "circlip pliers", "dial indicator"]
CGR7_TOOLS = ["assembly fixture", "arbor press", "adhesive dispenser", "hand roller", "circlip pliers",
              "vacuum gauge"]
SJC5_TOOLS = ["bench vise", "cartridge pusher", "micro screwdriver", "jaw alignment gauge", "torque driver",
              "crimping pliers", "thermal camera"]

Q = [
    # first_last
    ("first_last", "Where do I start on a GNH6? What's op one?", {"all": ["Clamp holder block"]}),
    ("first_last", "Last thing done to an FRB3 bracket before it leaves the bench?", {"all": ["Spin check"]}),
    ("first_last", "Some CGR7 pads are turning up at the line untested. What is the final step supposed to be?",
     {"all": ["Vacuum test"]}),
    ("first_last", "first job on the sealing jaw carrier SJC5?", {"all": ["Clamp jaw carrier"]}),
    ("first_last", "What does the FRB3 routing open with?", {"all": ["Place bracket plate"]}),
    ("first_last", "whats the closing operation for the glue nozzle holder", {"all": ["Leak test"]}),
    # product_tools
    ("product_tools", "Setting up a bench for GNH6, which tools do I need to lay out?", {"all": GNH6_TOOLS}),
    ("product_tools", "tool list for the film roller bracket please", {"all": FRB3_TOOLS}),
    ("product_tools", "What tooling goes into building a CGR7 gripper pad?", {"all": CGR7_TOOLS}),
    ("product_tools", "Our tool crib is half empty today. Which tools does the SJC5 take, start to finish?",
     {"all": SJC5_TOOLS}),
    ("product_tools", "Do I need a torque driver for the CGR7?", {"yes": False}),
    # product_parts
    ("product_parts", "Kitting a GNH6: which part numbers do I pull?",
     {"ids": ["p6380", "p6382", "p6383", "p6384", "p6385", "p6386", "p6387"]}),
    ("product_parts", "List every part that goes into the FRB3.",
     {"ids": ["p6380", "p6388", "p6389", "p6390", "p6391", "p6392", "p6393", "p6394"]}),
    ("product_parts", "what parts are in a carton gripper pad CGR7", {"ids": ["p6391", "p6395", "p6396", "p6398"]}),
    ("product_parts", "Stores wants the SJC5 bill of parts, which ones are they?",
     {"ids": ["p6380", "p6381", "p6385", "p6386", "p6397", "p6399"]}),
    # before_after
    ("before_after", "I'm about to bolt the clamp plate onto a GNH6. Which steps have to be finished before that, "
     "all the way back to the start?",
     {"all": ["Clamp holder block", "Press guide bushing", "Insert glue nozzle", "Fit heater cartridge",
              "Mount thermocouple"], "none": ["Leak test"]}),
    ("before_after", "On the GNH6, does fitting the heater cartridge have to wait until the glue nozzle is in?",
     {"yes": False}),
    ("before_after", "FRB3: what has to be done directly before the film roller is slid on?",
     {"all": ["Insert roller shaft", "Hook return spring"], "none": ["Fit circlips", "Spin check"]}),
    ("before_after", "Once the tension arm is mounted on FRB3, what's the next step?",
     {"all": ["Hook return spring"], "none": ["Insert roller shaft", "Spin check", "Fit circlips"]}),
    ("before_after", "The harness plug is waiting. On SJC5, everything that has to be done before the cable harness "
     "gets connected?",
     {"all": ["Clamp jaw carrier", "Insert heater cartridges", "Mount thermocouple", "Fit sealing jaw",
              "Tighten jaw screws"], "none": ["Heat test"]}),
    ("before_after", "what comes straight after fitting the sealing jaw on SJC5",
     {"all": ["Tighten jaw screws"], "none": ["Mount thermocouple", "Heat test", "Connect cable harness"]}),
    ("before_after", "On CGR7, what gets done just before the suction pad is bonded?",
     {"all": ["Apply adhesive"], "none": ["Fit circlip", "Vacuum test"]}),
    # times
    ("times", "How long is step 6 on GNH6?", {"pattern": r"\b120\b|\b2(\.0)?\s*min"}),
    ("times", "Planning the shift: total build time for one GNH6?",
     {"pattern": r"\b430\b|\b7\s*min\w*,?\s*(and\s*)?10\s*s"}),
    ("times", "how long does the leak test on the glue nozzle holder take", {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "Time allowed for op 40 on the FRB3?", {"pattern": r"\b55\b"}),
    ("times", "What's the whole FRB3 routing add up to, time-wise?",
     {"pattern": r"\b270\b|\b4\.5\s*min|\b4\s*min\w*,?\s*(and\s*)?30\s*s"}),
    ("times", "How long should pressing the rubber pad down onto the glue take on a CGR7?",
     {"pattern": r"\b120\b|\b2(\.0)?\s*min"}),
    ("times", "total time to build a CGR7 gripper pad?",
     {"pattern": r"\b315\b|\b5\s*min\w*,?\s*(and\s*)?15\s*s|\b5\.25\s*min"}),
    # counts
    ("counts", "How many steps in the FRB3 routing?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "how many operations does a GNH6 take", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different parts go into a CGR7?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "Packing a tool kit for CGR7, how many tools is that?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "SJC5, how many steps altogether?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different tools does the FRB3 use?", {"pattern": r"\b7\b|\bseven\b"}),
    # products_using
    ("products_using", "The torque driver is going out for calibration. Which products does that hold up?",
     products("GNH6", "FRB3", "SJC5", absent=("CGR7",))),
    ("products_using", "which products need the arbor press", products("GNH6", "FRB3", "CGR7", absent=("SJC5",))),
    ("products_using", "We're short of the M4 socket screws p6380. What products use them?",
     products("GNH6", "FRB3", "SJC5", absent=("CGR7",))),
    ("products_using", "Which of our products are built with circlip pliers?",
     products("FRB3", "CGR7", absent=("GNH6", "SJC5"))),
    ("products_using", "Where is the thermocouple p6386 used?", products("GNH6", "SJC5", absent=("FRB3", "CGR7"))),
    ("products_using", "The bench vise jaws are cracked. Which assemblies need the vise?",
     products("GNH6", "SJC5", absent=("FRB3", "CGR7"))),
    # loose_step
    ("loose_step", "GNH6: what tool do I use when the heater goes into the side bore?", {"all": ["cartridge pusher"]}),
    ("loose_step", "On the film roller bracket, what's the step called where the spring goes on?",
     {"all": ["Hook return spring"]}),
    ("loose_step", "Which part goes on when we glue the rubber pad down on CGR7?", {"ids": ["p6398"]}),
    ("loose_step", "for the SJC5, which tool is used when the leads get crimped into the plug?",
     {"all": ["crimping pliers"]}),
    ("loose_step", "How long is the bit on FRB3 where the shaft gets knocked through the bearings?",
     {"pattern": r"\b30\b"}),
    ("loose_step", "On SJC5, what parts go in at the step where the jaw screws are done up crosswise?",
     {"ids": ["p6380"]}),
    # part_ref
    ("part_ref", "what is p6393 for?", {"all": ["return spring"]}),
    ("part_ref", "How many p6389 go into one FRB3?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "How many of p6380 does one SJC5 take?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "Which CGR7 step uses p6396?", {"all": ["Press vacuum fitting"]}),
    ("part_ref", "what's p6399?", {"all": ["cable harness"]}),
    # refuse
    ("refuse", "How long does it take to build an SJC5?", {"refuse": True}),
    ("refuse", "What torque do the screws on the GNH6 clamp plate get tightened to?", {"refuse": True}),
    ("refuse", "Who supplies the ball bearings for the FRB3?", {"refuse": True}),
    ("refuse", "Heat test on SJC5, how many minutes should that take?", {"refuse": True}),
    ("refuse", "What temperature does the hot melt need to be for the GNH6 leak test?", {"refuse": True}),
    ("refuse", "Purchasing is asking: what does a CGR7 suction pad cost?", {"refuse": True}),
    ("refuse", "How long does the contact adhesive on a CGR7 have to cure before the vacuum test?", {"refuse": True}),
    ("refuse", "What grease goes into the FRB3 roller bearings?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for cat, q, expect in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": expect}) + "\n")
    print(len(Q), "questions")
