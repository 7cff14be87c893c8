"""Write questions.jsonl of the blind409 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*yes, no=()):
    """Whole-word product IDs that must all appear (any order, any line) and ones that must not."""
    e = {"pattern": "(?s)" + "".join(rf"(?=.*\b{p}\b)" for p in yes)}
    if no:
        e["none"] = list(no)
    return e


GLB6_TOOLS = ["profile fixture", "paste dispenser", "strip roller", "torque driver", "soldering iron", "lens press",
              "PAR meter"]
DRH4_TOOLS = ["housing nest", "board gripper", "pad applicator", "torque driver", "gland wrench", "gasket roller",
              "lid press", "hipot tester"]
GPN3_TOOLS = ["panel fixture", "pad applicator", "ESD tweezers", "torque driver", "crimping pliers", "suction lifter",
              "PAR meter"]
PDH5_TOOLS = ["potting fixture", "board gripper", "gland wrench", "dosing machine", "curing oven", "plug press",
              "hipot tester"]

Q = [
    # first_last
    ("first_last", "What's the very first thing done when building the GLB6 grow bar?", {"all": ["Clamp heat sink profile"]}),
    ("first_last", "Which operation closes out the DRH4 routing?", {"all": ["Hi-pot test"]}),
    ("first_last", "how does assembly of the GPN3 panel start", {"all": ["Place panel frame"]}),
    ("first_last", "What is the final step on PDH5?", {"all": ["Insulation test"]}),
    ("first_last", "Last operation for the grow light bar GLB6?", {"all": ["Light output test"]}),
    ("first_last", "Where do you begin on the potted driver enclosure PDH5?", {"all": ["Place potting shell"]}),
    # product_tools
    ("product_tools", "Which tools do I need to order for the GLB6 line?", {"all": GLB6_TOOLS}),
    ("product_tools", "List every tool used on DRH4.", {"all": DRH4_TOOLS}),
    ("product_tools", "What tooling does the GPN3 panel call for?", {"all": GPN3_TOOLS}),
    ("product_tools", "tools needed to put together a PDH5?", {"all": PDH5_TOOLS}),
    ("product_tools", "For the grow light driver housing, which tools show up in the routing?", {"all": DRH4_TOOLS}),
    # product_parts
    ("product_parts", "Which parts go into a GLB6?", {"ids": ["p12160", "p12161", "p12162", "p12163", "p12164", "p12165"]}),
    ("product_parts", "What do I need to buy to build one DRH4 housing? All the parts please.",
     {"ids": ["p12166", "p12167", "p12168", "p12164", "p12169", "p12170", "p12171"]}),
    ("product_parts", "Part list for the LED grow panel GPN3?",
     {"ids": ["p12172", "p12168", "p12173", "p12174", "p12164", "p12175", "p12176"]}),
    ("product_parts", "What components make up the PDH5 enclosure?",
     {"ids": ["p12177", "p12167", "p12169", "p12178", "p12179"]}),
    # before_after
    ("before_after", "What has to be finished right before the lens cover gets pressed on GLB6?",
     {"all": ["Fit end caps", "Solder strip leads"], "none": ["Light output test"]}),
    ("before_after", "On DRH4, what comes directly after the gasket is inserted?",
     {"all": ["Snap housing lid"], "none": ["Hi-pot test"]}),
    ("before_after", "Everything that has to happen before op 40 on DRH4, all the way back to the start?",
     {"all": ["Load housing base", "Insert driver board", "Apply thermal pad"], "none": ["Fit cable gland", "Insert gasket"]}),
    ("before_after", "GPN3: once the wiring harness is connected, what is left to do?",
     {"all": ["Fit diffuser plate", "Light test"], "none": ["Mount LED board", "Fit driver module"]}),
    ("before_after", "What needs to be done directly before the driver module is fitted on GPN3?",
     {"all": ["Place panel frame"], "none": ["Apply thermal pad", "Mount LED board"]}),
    ("before_after", "On the PDH5, which step follows the potting compound pour?",
     {"all": ["Cure compound"], "none": ["Press end plugs"]}),
    ("before_after", "List every GLB6 step that has to be done before soldering the strip leads, not just the one right before.",
     {"all": ["Clamp heat sink profile", "Apply thermal paste", "Mount LED strips"], "none": ["Fit end caps"]}),
    # times
    ("times", "How long does step 5 on GLB6 take?", {"pattern": r"\b120\b|\b2(\.0)? ?min"}),
    ("times", "total assembly time for one GLB6?", {"pattern": r"\b525\b|\b8\.75 ?min"}),
    ("times", "How many seconds does it take to fit the gasket on DRH4?", {"pattern": r"\b45\b"}),
    ("times", "What's the total work content of the DRH4 routing?", {"pattern": r"\b305\b"}),
    ("times", "How long is the cure on the PDH5?", {"pattern": r"\b1200\b|\b20 ?min"}),
    ("times", "PDH5 total time, all steps added up?", {"pattern": r"\b1485\b|\b24\.75 ?min"}),
    ("times", "Time for op 70 on DRH4?", {"pattern": r"\b50\b"}),
    # counts
    ("counts", "How many steps are in the GLB6 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many operations does DRH4 have", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many different tools does the GPN3 panel need?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many distinct part numbers are on the PDH5 instruction?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many M3 screws go into one GLB6?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "Number of tools used to build a DRH4?", {"pattern": r"\b8\b|\beight\b"}),
    # products_using
    ("products_using", "Which products use the torque driver?", prods("GLB6", "DRH4", "GPN3", no=["PDH5"])),
    ("products_using", "Which products need a PAR meter?", prods("GLB6", "GPN3", no=["DRH4", "PDH5"])),
    ("products_using", "Which assemblies take the M3 screws?", prods("GLB6", "DRH4", "GPN3", no=["PDH5"])),
    ("products_using", "What products is the thermal pad used in?", prods("DRH4", "GPN3", no=["GLB6", "PDH5"])),
    ("products_using", "which builds use the hipot tester", prods("DRH4", "PDH5", no=["GLB6", "GPN3"])),
    ("products_using", "Which products is the driver board fitted to?", prods("DRH4", "PDH5", no=["GLB6", "GPN3"])),
    # loose_step
    ("loose_step", "On the GLB6, which step is it where the LED strips get rolled down into the channel?",
     {"all": ["Mount LED strips"]}),
    ("loose_step", "In DRH4, what's the step where the lid gets clicked on?", {"all": ["Snap housing lid"]}),
    ("loose_step", "GPN3 - the bit where the diffuser goes in, which step is that?", {"all": ["Fit diffuser plate"]}),
    ("loose_step", "Which PDH5 operation is the one where the resin gets poured in?", {"all": ["Pour potting compound"]}),
    ("loose_step", "What tool do I use on DRH4 when putting the seal into the lid groove?", {"all": ["gasket roller"]}),
    ("loose_step", "On PDH5, which tool is used when the plugs get pushed into the ends?", {"all": ["plug press"]}),
    # part_ref
    ("part_ref", "What is p12179?", {"all": ["end plug"]}),
    ("part_ref", "How many of p12162 go into a GLB6?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "what's p12170 used for", {"all": ["gasket"]}),
    ("part_ref", "Which products need part p12169?", prods("DRH4", "PDH5", no=["GLB6", "GPN3"])),
    ("part_ref", "How many p12164 screws does the GPN3 panel use?", {"pattern": r"\b4\b|\bfour\b"}),
    # refuse
    ("refuse", "What torque are the end cap screws on the GLB6 tightened to?", {"refuse": True}),
    ("refuse", "How long does the diffuser step on the GPN3 take?", {"refuse": True}),
    ("refuse", "Who supplies the LED strips?", {"refuse": True}),
    ("refuse", "What's the unit price of the driver board?", {"refuse": True}),
    ("refuse", "What oven temperature is used to cure the PDH5 compound?", {"refuse": True}),
    ("refuse", "How many DRH4 housings does the line make per shift?", {"refuse": True}),
    ("refuse", "What voltage is the DRH4 hi-pot test run at?", {"refuse": True}),
    ("refuse", "What total time does the GPN3 panel take to assemble?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
    print(len(Q), "questions")
