"""Write questions.jsonl of the blind303 held-out set (run from this folder).

Facts from docs/ as `kb show` prints them: GDO4 (7 steps, 555 s, branch after 1 into 2-3 and 4,
join at 5), TSA2 (7 steps, 225 s, branch after 1 into 2-3 and 4, join at 5), SDO3 (6 steps,
no times, document order).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(*want, absent=()):
    pat = "(?s)" + "".join(rf"(?=.*\b{p}\b)" for p in want)
    e = {"pattern": pat}
    if absent:
        e["none"] = list(absent)
    return e


GDO4_TOOLS = ["assembly fixture", "torque wrench", "arbor press", "nut driver", "crimping pliers",
              "cordless screwdriver", "force gauge"]
TSA2_TOOLS = ["welding fixture", "arbor press", "rubber mallet", "torque wrench", "hex key", "cable tie gun"]
SDO3_TOOLS = ["assembly fixture", "grease gun", "torque wrench", "rubber mallet", "nut driver", "force gauge"]
GDO4_PARTS = [f"p104{n:02d}" for n in range(0, 9)]
TSA2_PARTS = [f"p104{n:02d}" for n in range(10, 16)] + ["p10402"]
SDO3_PARTS = ["p10416", "p10417", "p10418", "p10402", "p10419", "p10404"]

Q = [
    # first_last
    ("first_last", "What's the very first thing done when building a GDO4?", {"all": ["Mount chassis"]}),
    ("first_last", "Which operation closes out the TSA2 anchor?", {"all": ["Torque check"]}),
    ("first_last", "How does assembly of SDO3 start?", {"all": ["gearbox housing"]}),
    ("first_last", "last step on the chain drive opener?", {"all": ["cycle test"]}),
    ("first_last", "What do we begin the torsion spring anchor with?", {"all": ["anchor plate"]}),
    ("first_last", "When SDO3 is nearly done, what's the final operation?", {"all": ["Function test"]}),
    # product_tools
    ("product_tools", "What tools do I need to build GDO4?", {"all": GDO4_TOOLS}),
    ("product_tools", "Can you list all the tooling for TSA2?", {"all": TSA2_TOOLS}),
    ("product_tools", "Which tools does the screw drive opener SDO3 call for?", {"all": SDO3_TOOLS}),
    ("product_tools", "Does SDO3 need the arbor press at any point?", {"yes": False}),
    ("product_tools", "Is a torque wrench used on TSA2?", {"yes": True}),
    # product_parts
    ("product_parts", "Which parts go into the GDO4 opener?", {"ids": GDO4_PARTS}),
    ("product_parts", "Give me the bill of materials for TSA2.", {"ids": TSA2_PARTS}),
    ("product_parts", "what parts does SDO3 use", {"ids": SDO3_PARTS}),
    ("product_parts", "On TSA2, which parts are fitted two at a time (quantity 2)?",
     {"ids": ["p10413", "p10414", "p10402"]}),
    # before_after
    ("before_after", "On GDO4, what has to be finished before the wiring harness can be connected?",
     {"all": ["Install sprocket", "Mount logic board"], "none": ["Fit cover", "Run cycle test"]}),
    ("before_after", "What comes right after Mount chassis on GDO4?",
     {"all": ["Fit drive motor", "Mount logic board"], "none": ["Fit cover", "Run cycle test"]}),
    ("before_after", "On TSA2, which step directly follows Tighten set screws?",
     {"all": ["Attach warning tag"], "none": ["Press bearing", "Fit winding cone", "Clamp anchor plate"]}),
    ("before_after", "Everything that must be done before the torque check on TSA2, all the way back to the start?",
     {"all": ["Clamp anchor plate", "Press bearing", "Fit winding cone", "Insert mounting bolts",
              "Tighten set screws", "Attach warning tag"]}),
    ("before_after", "Can the mounting bolts go into TSA2 before the bearing has been pressed?", {"yes": True}),
    ("before_after", "In SDO3, which operation comes immediately before fitting the trolley carriage?",
     {"all": ["Couple screw rail"], "none": ["Mount logic board", "Function test"]}),
    ("before_after", "Once the sprocket is installed on GDO4, which steps are still to follow?",
     {"all": ["Connect wiring harness", "Fit cover", "Run cycle test"], "none": ["Mount chassis", "Fit drive motor"]}),
    # times
    ("times", "How long does step 4 of GDO4 take?", {"pattern": r"\b120\b|\b2 min"}),
    ("times", "What's the total assembly time for a GDO4?", {"pattern": r"\b555\b|9\.25 min|9 min 15"}),
    ("times", "How many seconds is the torque check on TSA2?", {"pattern": r"\b60\b|\b1 min"}),
    ("times", "total work content of the torsion spring anchor TSA2?", {"pattern": r"\b225\b|3\.75 min"}),
    ("times", "How long does pressing the sprocket onto the motor shaft take on GDO4?", {"pattern": r"\b45\b"}),
    ("times", "On TSA2, how much time is allowed for tying on the warning tag?", {"pattern": r"\b15\b"}),
    ("times", "GDO4 step 2 - how long?", {"pattern": r"\b90\b|1\.5 min"}),
    # counts
    ("counts", "How many steps does GDO4 have?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many operations are there in SDO3?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many cover screws go on a GDO4?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different tools are used on TSA2?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different part numbers make up SDO3?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how many M6 hex bolts does the TSA2 anchor take", {"pattern": r"\b2\b|\btwo\b"}),
    # products_using
    ("products_using", "Which products use the torque wrench?", products("gdo4", "tsa2", "sdo3")),
    ("products_using", "Where is the arbor press used - which products?", products("gdo4", "tsa2", absent=["sdo3"])),
    ("products_using", "Which products need the M6 hex bolts?", products("gdo4", "tsa2", "sdo3")),
    ("products_using", "What products is the logic board fitted to?", products("gdo4", "sdo3", absent=["tsa2"])),
    ("products_using", "Which of our products need a rubber mallet?", products("tsa2", "sdo3", absent=["gdo4"])),
    ("products_using", "Which products is a force gauge needed for?", products("gdo4", "sdo3", absent=["tsa2"])),
    # loose_step
    ("loose_step", "On GDO4, in which step does the motor get bolted on?", {"pattern": r"Fit drive motor|\bstep 2\b"}),
    ("loose_step", "Which TSA2 step is the one where the bearing goes into the plate?",
     {"pattern": r"Press bearing|\bstep 2\b"}),
    ("loose_step", "On SDO3, what's the step where the gear gets greased?", {"pattern": r"Insert worm gear|\bstep 2\b"}),
    ("loose_step", "On GDO4, which step is the one where the lid goes on?", {"pattern": r"Fit cover|\bstep 6\b"}),
    ("loose_step", "The bit on TSA2 where the tension tag is tied on - which step number is that?",
     {"pattern": r"\b6\b"}),
    ("loose_step", "On SDO3, the step that threads the carriage onto the rail: which tool does it use?",
     {"all": ["rubber mallet"]}),
    # part_ref
    ("part_ref", "What is p10412 for?", {"all": ["winding cone"]}),
    ("part_ref", "How many of p10408 does a GDO4 need?", {"pattern": r"\b6\b|\bsix\b"}),
    ("part_ref", "what is part p10417", {"all": ["worm gear"]}),
    ("part_ref", "Which step of TSA2 uses p10414?", {"pattern": r"Tighten set screws|\bstep 5\b"}),
    ("part_ref", "How many p10402 bolts go into one SDO3?", {"pattern": r"\b4\b|\bfour\b"}),
    # refuse
    ("refuse", "How long does SDO3 take to assemble in total?", {"refuse": True}),
    ("refuse", "What torque should the set screws on TSA2 be tightened to?", {"refuse": True}),
    ("refuse", "Who supplies the drive motor for GDO4?", {"refuse": True}),
    ("refuse", "What force limit in newtons does the GDO4 cycle test check against?", {"refuse": True}),
    ("refuse", "How long is the function test on SDO3?", {"refuse": True}),
    ("refuse", "What spring wire diameter is the TSA2 anchor built for?", {"refuse": True}),
    ("refuse", "How much does a finished GDO4 weigh?", {"refuse": True}),
    ("refuse", "What colour is the housing cover on the chain drive opener?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
