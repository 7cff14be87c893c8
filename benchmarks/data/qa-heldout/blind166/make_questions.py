"""Write questions.jsonl of the blind166 held-out set (run from this folder).

Expectations follow docs/ as `kb show <ID> --json` stores them (times in seconds).
Products: DCC4 drip chamber clamp, RCL5 roller clamp, IPC2 IV pole clamp (no times), FSH6 flow sensor housing.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*ids):
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


ALL_P = ["DCC4", "RCL5", "IPC2", "FSH6"]


def others(*ids):
    return [p for p in ALL_P if p not in ids]


Q = [
    # first_last
    ("first_last", "What's the very first thing done when building the DCC4 drip chamber clamp?",
     {"all": ["Load clamp frame"]}),
    ("first_last", "Which operation closes out the FSH6 routing?", {"all": ["Leak test"]}),
    ("first_last", "how does assembly of the IV pole clamp begin", {"all": ["Mount clamp jaw"]}),
    ("first_last", "Last op on the roller clamp?", {"all": ["Flow stop check"]}),
    ("first_last", "On RCL5, which operation do you start with?", {"all": ["Load clamp body"]}),
    ("first_last", "What is the final step of the IPC2 work instruction?", {"all": ["Load test"]}),
    # product_tools
    ("product_tools", "Which tools does the drip chamber clamp assembly need?",
     {"all": ["welding nest", "lever jig", "spring hook", "guide press", "ultrasonic welder", "torque driver",
              "leak tester"]}),
    ("product_tools", "list all the tooling for IPC2",
     {"all": ["bench vise", "arbor press", "spindle wrench", "soft mallet", "torque driver", "load tester"]}),
    ("product_tools", "What equipment do I have to have at the station to build a flow sensor housing?",
     {"all": ["sensor fixture", "ESD tweezers", "adhesive dispenser", "soldering iron", "O-ring pick",
              "torque driver", "leak tester"]}),
    ("product_tools", "Give me every tool used across the RCL5 routing.",
     {"all": ["clamp fixture", "roller press", "arbor press", "retainer pliers", "ultrasonic welder",
              "electric screwdriver", "laser marker", "flow bench"]}),
    ("product_tools", "What tool welds the end cap onto the roller clamp?", {"all": ["ultrasonic welder"]}),
    # product_parts
    ("product_parts", "What parts make up a DCC4?",
     {"ids": ["p9960", "p9961", "p9962", "p9963", "p9964", "p9965", "p9966"]}),
    ("product_parts", "Bill of materials for the flow sensor housing, please",
     {"ids": ["p9990", "p9991", "p9992", "p9966", "p9993", "p9967"]}),
    ("product_parts", "which components go into the IV pole clamp?",
     {"ids": ["p9980", "p9981", "p9982", "p9985", "p9983", "p9967", "p9984"]}),
    ("product_parts", "Name all the part numbers consumed by one RCL5.",
     {"ids": ["p9970", "p9971", "p9972", "p9973", "p9974", "p9975", "p9967"]}),
    # before_after
    ("before_after", "What has to be finished before the cover plate gets welded on the DCC4?",
     {"all": ["Load clamp frame", "Insert pinch lever", "Fit lever spring", "Seat tubing guide"],
      "none": ["Mount thumb knob", "Leak and grip test"]}),
    ("before_after", "On the drip chamber clamp, which step comes directly after seating the tubing guide?",
     {"all": ["Weld cover plate"], "none": ["Mount thumb knob", "Leak and grip test", "Fit lever spring"]}),
    ("before_after", "Does fitting the tube retainers on RCL5 have to wait until the roller wheel is in?",
     {"yes": False}),
    ("before_after", "Which ops feed straight into the end cap weld on the roller clamp?",
     {"all": ["Press axle pin", "Fit tube retainers"],
      "none": ["Fix luer hook", "Mark lot number", "Flow stop check"]}),
    ("before_after", "Must the sensor board be placed before the transducers are bonded on FSH6?",
     {"yes": False}),
    ("before_after", "After the transducer leads are soldered on the flow sensor housing, what is still left to do?",
     {"all": ["Insert O-ring", "Close lid", "Leak test"],
      "none": ["Place sensor board", "Bond transducers", "Load housing base"]}),
    ("before_after", "IPC2: what's the next step once the pressure pad is on?",
     {"all": ["Attach pump bracket"], "none": ["Fit star knob", "Load test", "Screw in clamping spindle"]}),
    # times
    ("times", "How long does welding the cover plate take on DCC4?", {"pattern": r"\b90\b|\b1\.5 min"}),
    ("times", "What's the total build time for one drip chamber clamp?",
     {"pattern": r"\b375\b|\b6\.25 min|\b6 min\w* (and )?15"}),
    ("times", "Which step of the flow sensor housing takes the longest?", {"all": ["Bond transducers"]}),
    ("times", "what is the quickest operation on the roller clamp", {"all": ["Load clamp body"]}),
    ("times", "Is step 4 on FSH6 longer than step 2?", {"yes": True}),
    ("times", "Which drip chamber clamp steps run over a minute?",
     {"all": ["Weld cover plate", "Leak and grip test"],
      "none": ["Mount thumb knob", "Seat tubing guide", "Insert pinch lever", "Fit lever spring",
               "Load clamp frame"]}),
    ("times", "Add up the work content of RCL5 for me — how many seconds is it?", {"pattern": r"\b275\b"}),
    # counts
    ("counts", "How many operations are in the RCL5 routing?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "Of the four products, which one has the most steps?",
     {"pattern": r"\brcl5\b"}),
    ("counts", "how many tube retainers does one roller clamp take", {"pattern": r"\b2\b|\btwo\b"}),
    ("counts", "How many different part numbers does the flow sensor housing use?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many distinct tools are used to assemble the IV pole clamp?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many screws go into a single IPC2?", {"pattern": r"\b4\b|\bfour\b"}),
    # products_using
    ("products_using", "Which products use the torque driver?",
     {"pattern": prods("dcc4", "ipc2", "fsh6"), "none": others("DCC4", "IPC2", "FSH6")}),
    ("products_using", "Where is the leak tester needed?",
     {"pattern": prods("dcc4", "fsh6"), "none": others("DCC4", "FSH6")}),
    ("products_using", "which assemblies need the arbor press",
     {"pattern": prods("rcl5", "ipc2"), "none": others("RCL5", "IPC2")}),
    ("products_using", "Which products contain p9967?",
     {"pattern": prods("rcl5", "ipc2", "fsh6"), "none": others("RCL5", "IPC2", "FSH6")}),
    ("products_using", "What products is the silicone O-ring fitted to?",
     {"pattern": prods("dcc4", "fsh6"), "none": others("DCC4", "FSH6")}),
    ("products_using", "On which products do we run the ultrasonic welder?",
     {"pattern": prods("dcc4", "rcl5"), "none": others("DCC4", "RCL5")}),
    # loose_step
    ("loose_step", "On DCC4, which step is the one where the spring gets hooked on?",
     {"all": ["Fit lever spring"]}),
    ("loose_step", "In the flow sensor housing, what tool is used for the bit where the piezo elements get glued down?",
     {"all": ["adhesive dispenser"]}),
    ("loose_step", "RCL5 — how long is the part where the wheel gets snapped into its track?",
     {"pattern": r"\b30\b"}),
    ("loose_step", "which step on the pole clamp is the one where the brass insert is pressed in?",
     {"all": ["Press thread insert"]}),
    ("loose_step", "What parts go in when the lid is screwed shut on FSH6?", {"ids": ["p9993", "p9967"]}),
    ("loose_step", "On the roller clamp, which tool fastens the luer hook?", {"all": ["electric screwdriver"]}),
    # part_ref
    ("part_ref", "What is p9963 for?", {"all": ["tubing guide"]}),
    ("part_ref", "How many of p9967 does one FSH6 need?", {"pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "Where does part p9975 get used?", {"all": ["luer hook"], "pattern": r"\brcl5\b"}),
    ("part_ref", "what's p9992", {"all": ["piezo transducer"]}),
    ("part_ref", "Is p9985 part of the IV pole clamp?", {"yes": True}),
    # refuse
    ("refuse", "What torque is the thumb knob on the drip chamber clamp tightened to?", {"refuse": True}),
    ("refuse", "Who supplies the roller wheels for RCL5?", {"refuse": True}),
    ("refuse", "How long does the load test on the IV pole clamp take?", {"refuse": True}),
    ("refuse", "What's the total assembly time of an IPC2?", {"refuse": True}),
    ("refuse", "What is the cycle time of the pump cassette PCS8?", {"refuse": True}),
    ("refuse", "Which adhesive brand is used to bond the transducers on the flow sensor housing?", {"refuse": True}),
    ("refuse", "What weld amplitude is set for the cover plate on DCC4?", {"refuse": True}),
    ("refuse", "How much does one roller clamp cost to make?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
