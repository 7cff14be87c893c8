"""Write questions.jsonl of the blind470 held-out set (run from this folder).

Every expectation follows the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
Products are matched as whole words (`products()`), so one product ID never matches inside another.
"""

import json
import re
from pathlib import Path

HERE = Path(__file__).resolve().parent
ALL = ["SRH3", "HAC7", "CBX4", "FRL2"]


def products(*want: str, allow: tuple = ()) -> dict:
    """A pattern naming every wanted product as a whole word and none of the others (but those in allow)."""
    ahead = "".join(rf"(?=.*\b{p}\b)" for p in want)
    not_ahead = "".join(rf"(?!.*\b{p}\b)" for p in ALL if p not in want and p not in allow)
    return {"pattern": rf"(?s)^{not_ahead}{ahead}"}


def count(n: int, word: str) -> dict:
    return {"pattern": rf"\b{n}\b|\b{word}\b"}


SRH3_TOOLS = ["rail fixture", "arbor press", "torque driver", "spring hook", "rubber mallet", "feeler gauge",
              "cycle test rig"]
HAC7_TOOLS = ["assembly nest", "arbor press", "spindle guide", "torque driver", "ESD tweezers", "crimping tool",
              "load test bench"]
CBX4_TOOLS = ["assembly fixture", "torque driver", "sealant dispenser", "crimping tool", "ESD tweezers",
              "function tester"]
FRL2_TOOLS = ["rail fixture", "arbor press", "torque driver", "spring hook", "rubber mallet", "cycle test rig"]

Q = [
    # first_last
    ("first_last", "What's the very first thing done when building the SRH3 side rail?", {"all": ["Clamp rail frame"]}),
    ("first_last", "Which operation closes out the HAC7 routing?", {"all": ["Load test"]}),
    ("first_last", "How does assembly of the control box CBX4 start?", {"all": ["Mount box base"]}),
    ("first_last", "last step on FRL2?", {"all": ["Swing test"]}),
    ("first_last", "what op comes first on the height actuator hac7", {"all": ["Load housing"]}),
    ("first_last", "Which job finishes off a CBX4 box?", {"all": ["Function test"]}),
    # product_tools
    ("product_tools", "Which tools do I need to put together an FRL2 foot rail?", {"all": FRL2_TOOLS}),
    ("product_tools", "list the tooling for the CBX4 control box", {"all": CBX4_TOOLS}),
    ("product_tools", "What equipment has to be at the stations to build the HAC7 actuator?", {"all": HAC7_TOOLS}),
    ("product_tools", "What tools show up anywhere in the SRH3 routing?", {"all": SRH3_TOOLS}),
    ("product_tools", "On HAC7, what tool is op 30 done with?", {"all": ["spindle guide"]}),
    # product_parts
    ("product_parts", "Give me the full parts list for SRH3.",
     {"ids": ["p13180", "p13181", "p13182", "p13183", "p13184", "p13185", "p13186", "p13187"]}),
    ("product_parts", "Which part numbers go into a HAC7 height actuator?",
     {"ids": ["p13188", "p13189", "p13190", "p13191", "p13186", "p13192", "p13193", "p13194", "p13195"]}),
    ("product_parts", "what parts does the CBX4 control box consist of",
     {"ids": ["p13196", "p13197", "p13186", "p13194", "p13198"]}),
    ("product_parts", "Parts needed for one FRL2, with numbers please",
     {"ids": ["p13199", "p13181", "p13182", "p13183", "p13184", "p13187"]}),
    # before_after
    ("before_after", "What has to be finished before the latch mechanism can be mounted on SRH3?",
     {"all": ["Fit pivot arms", "Insert gas spring"], "none": ["Snap on end caps", "Adjust latch", "Cycle test"]}),
    ("before_after", "Which steps directly follow clamping the rail frame on SRH3?",
     {"all": ["Press pivot bushings", "Insert gas spring", "Snap on end caps"],
      "none": ["Fit pivot arms", "Mount latch mechanism", "Adjust latch", "Cycle test"]}),
    ("before_after", "Can the end caps on SRH3 go on before the pivot arms are fitted?", {"yes": True}),
    ("before_after", "Can op 50 on the HAC7 be started before the drive motor is mounted?", {"yes": False}),
    ("before_after", "Everything that must be done, directly or indirectly, before the limit switches go into HAC7?",
     {"all": ["Load housing", "Press spindle bearing", "Insert lead screw", "Mount drive motor", "Engage worm gear"],
      "none": ["Connect motor cable", "Close cover", "Load test"]}),
    ("before_after", "What comes right after the control board is fitted in the CBX4?",
     {"all": ["Crimp motor cable", "Set address switches"], "none": ["Apply sealing bead", "Close lid", "Function test"]}),
    ("before_after", "On FRL2, which step is immediately before the end caps go on?",
     {"all": ["Hook in gas spring"], "none": ["Swing test", "Mount pivot arms"]}),
    # times
    ("times", "How long does the SRH3 cycle test take?", {"pattern": r"\b180\b|\b3 min"}),
    ("times", "total assembly time for one HAC7?", {"pattern": r"\b420\b|\b7 min"}),
    ("times", "What's the time on op 70 of the HAC7?", {"pattern": r"\b50\b"}),
    ("times", "If I add up pressing the bushings and mounting the pivot arms on FRL2, how many seconds is that?",
     {"pattern": r"\b165\b"}),
    ("times", "Work content of a whole SRH3 rail in seconds?", {"pattern": r"\b575\b"}),
    ("times", "how long is step 5 on SRH3", {"pattern": r"\b90\b|1\.5 min"}),
    ("times", "How many seconds do the HAC7 steps on the arbor press add up to?", {"pattern": r"\b80\b"}),
    # counts
    ("counts", "How many steps are in the SRH3 routing?", count(8, "eight")),
    ("counts", "How many different tools does HAC7 use?", count(7, "seven")),
    ("counts", "How many operations does the CBX4 instruction have?", count(7, "seven")),
    ("counts", "number of distinct part numbers on the FRL2", count(6, "six")),
    ("counts", "How many shoulder bolts go into one SRH3 rail?", count(4, "four")),
    ("counts", "How many screws go into one CBX4 in total?", count(8, "eight")),
    # products_using
    ("products_using", "Which products use the torque driver?", products("SRH3", "HAC7", "CBX4", "FRL2")),
    ("products_using", "Apart from SRH3, where else is the arbor press used?", products("HAC7", "FRL2", allow=("SRH3",))),
    ("products_using", "Which products is the crimping tool needed for?", products("HAC7", "CBX4")),
    ("products_using", "Which assemblies take the M5 screws p13186?", products("SRH3", "HAC7", "CBX4")),
    ("products_using", "which products share the gas spring", products("SRH3", "FRL2")),
    ("products_using", "What products is the motor cable p13194 fitted in?", products("HAC7", "CBX4")),
    # loose_step
    ("loose_step", "On SRH3, which step is the one where the little caps get knocked onto the tube ends?",
     {"all": ["Snap on end caps"]}),
    ("loose_step", "HAC7: which op is it where the worm gets meshed with the motor?", {"all": ["Engage worm gear"]}),
    ("loose_step", "CBX4 - what tool is used when the DIP switches get set?", {"all": ["ESD tweezers"]}),
    ("loose_step", "On the FRL2, how long is the bit where you hook the spring in?", {"pattern": r"\b50\b"}),
    ("loose_step", "What parts go in when the HAC7 cover is shut?", {"ids": ["p13195", "p13186"]}),
    ("loose_step", "In CBX4, what's the sealant job called and which step number is it?",
     {"all": ["Apply sealing bead"], "pattern": r"\b3\b"}),
    # part_ref
    ("part_ref", "what is p13185 for?", {"all": ["latch housing"], "pattern": r"\bSRH3\b"}),
    ("part_ref", "How many of part p13186 does one HAC7 need?", count(8, "eight")),
    ("part_ref", "Which step uses p13193?", {"all": ["Fit limit switches"]}),
    ("part_ref", "What is part p13199?", {"all": ["foot rail frame"]}),
    ("part_ref", "p13187 - how many per SRH3 rail?", count(4, "four")),
    # refuse
    ("refuse", "How long does the CBX4 function test take?", {"refuse": True}),
    ("refuse", "What is the total assembly time of the CBX4 control box?", {"refuse": True}),
    ("refuse", "What's the purchase price of the DC motor in the HAC7?", {"refuse": True}),
    ("refuse", "What torque in Nm are the shoulder bolts on SRH3 tightened to?", {"refuse": True}),
    ("refuse", "Who supplies the gas spring?", {"refuse": True}),
    ("refuse", "What is the stroke length of the HAC7 actuator?", {"refuse": True}),
    ("refuse", "Which grease goes on the HAC7 lead screw?", {"refuse": True}),
    ("refuse", "How many operators staff the CBX4 line?", {"refuse": True}),
]


def main() -> None:
    lines = []
    for cat, question, expect in Q:
        for key in ("pattern",):
            if key in expect:
                re.compile(expect[key])
        lines.append(json.dumps({"category": cat, "question": question, "expect": expect}, ensure_ascii=False))
    (HERE / "questions.jsonl").write_text("\n".join(lines) + "\n", encoding="utf-8")


if __name__ == "__main__":
    main()
