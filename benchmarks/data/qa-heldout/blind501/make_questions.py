"""Write questions.jsonl of the blind501 held-out set (run from this folder).

Expectations follow the committed documents in docs/ as `kb show <ID> --json` prints them
(times in seconds as stored). Product IDs are matched as whole words.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def words(*ids: str) -> str:
    """A pattern that needs every ID as a whole word, in any order."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


DPL5_TOOLS = ["bushing press", "spring hook", "lever fixture", "pin press", "torque wrench", "hex key",
              "pad roller", "lever test rig"]
CCX3_TOOLS = ["clamp nest", "heat staking press", "insert pusher", "torque wrench", "label printer", "go/no-go"]
DLR9_TOOLS = ["assembly fixture", "bushing press", "bearing press", "hex key", "torque wrench", "lever test rig"]
CGC6_TOOLS = ["clamp nest", "insert pusher", "latch press", "label printer", "force gauge", "go/no-go"]

Q = [
    # first_last
    ("first_last", "whats the first thing done on DPL5?", {"all": ["Press pivot bushings"]}),
    ("first_last", "CCX3 - which op closes it out", {"all": ["Final inspection"]}),
    ("first_last", "how does the DLR9 build start", {"all": ["Mount housing"]}),
    ("first_last", "last step on the dlr9 remote?", {"all": ["Lever action test"]}),
    ("first_last", "What do we open CGC6 with and what's the last job on it", {"all": ["Load clamp shell", "Final check"]}),
    ("first_last", "dpl5 final operation", {"all": ["Function check"]}),
    # product_tools
    ("product_tools", "Which tools do I need for the whole DPL5 lever?", {"all": DPL5_TOOLS}),
    ("product_tools", "tools for ccx3?", {"all": CCX3_TOOLS}),
    ("product_tools", "what tooling goes into building a DLR9", {"all": DLR9_TOOLS}),
    ("product_tools", "List the tools on CGC6 please", {"all": CGC6_TOOLS}),
    ("product_tools", "on CCX3 which tool gets used in more than one op", {"all": ["clamp nest"]}),
    # product_parts
    ("product_parts", "what parts go into DPL5", {"ids": ["p13700", "p13701", "p13702", "p13703", "p13704", "p13705",
                                                          "p13706", "p13708", "p13709"]}),
    ("product_parts", "Parts list for the CCX3 clamp?", {"ids": ["p13710", "p13711", "p13712", "p13713", "p13714", "p13706"]}),
    ("product_parts", "which part numbers does dlr9 take", {"ids": ["p13715", "p13701", "p13716", "p13717", "p13708", "p13718"]}),
    ("product_parts", "CGC6 parts", {"ids": ["p13719", "p13711", "p13707", "p13714"]}),
    # before_after
    ("before_after", "which steps feed straight into Drive pivot pin on DPL5",
     {"all": ["Insert return spring", "Fit lever blade"], "none": ["Mount clamp band", "Function check"]}),
    ("before_after", "DPL5: everything that has to be finished before the thumb pad goes on?",
     {"all": ["Press pivot bushings", "Insert return spring", "Fit lever blade", "Drive pivot pin"],
      "none": ["Mount clamp band", "Fit cable anchor screw", "Function check"]}),
    ("before_after", "what can start right after the pivot bushings are pressed in on dpl5",
     {"all": ["Insert return spring", "Fit lever blade", "Mount clamp band"],
      "none": ["Fit cable anchor screw", "Apply thumb pad", "Function check"]}),
    ("before_after", "ccx3, can I stick the batch label on before the cover is placed?", {"yes": False}),
    ("before_after", "Which ops follow Place clamp cover directly on CCX3",
     {"all": ["Drive clamp bolts", "Apply batch label"], "none": ["Final inspection"]}),
    ("before_after", "DLR9 - what's done just before fitting the paddle",
     {"all": ["Press cartridge bearing"], "none": ["Set cable anchor", "Lever action test"]}),
    ("before_after", "what all has to happen before the pull test on CGC6?",
     {"all": ["Load clamp shell", "Fit cable inserts", "Snap in latch", "Close shell"],
      "none": ["Apply batch label", "Final check"]}),
    # times
    ("times", "how long is step 4 on DPL5", {"pattern": r"\b45\b"}),
    ("times", "time for the function check on dpl5?", {"pattern": r"\b90\b|\b1\.5\b"}),
    ("times", "Total time for one DPL5?", {"pattern": r"\b325\b|\b5 ?min(ute)?s? (and )?25\b|\b5:25\b"}),
    ("times", "ccx3 how long does heat pressing the insert take", {"pattern": r"\b35\b"}),
    ("times", "what's the total cycle for CCX3 and how long is op 50", {"pattern": words("147", "30")}),
    ("times", "CGC6 snap latch step, how many seconds?", {"pattern": r"\b30\b"}),
    ("times", "whole cgc6 clamp, how long start to finish", {"pattern": r"\b168\b|\b2 ?min(ute)?s? (and )?48\b|\b2:48\b"}),
    # counts
    ("counts", "how many steps in DPL5", {"pattern": r"\b(8|eight)\b"}),
    ("counts", "Number of ops on CCX3?", {"pattern": r"\b(7|seven)\b"}),
    ("counts", "how many different part numbers does CGC6 use", {"pattern": r"\b(4|four)\b"}),
    ("counts", "how many steps has DLR9 got and how many different tools", {"pattern": words("(7|seven)", "(6|six)")}),
    ("counts", "DPL5 - how many distinct tools?", {"pattern": r"\b(8|eight)\b"}),
    ("counts", "how many M4 clamp bolts go in a CCX3", {"pattern": r"\b(2|two)\b"}),
    # products_using
    ("products_using", "which products use the torque wrench", {"pattern": words("DPL5", "CCX3", "DLR9"), "none": ["CGC6"]}),
    ("products_using", "What products need the clamp nest?", {"pattern": words("CCX3", "CGC6"), "none": ["DPL5", "DLR9"]}),
    ("products_using", "p13701, which products is that in", {"pattern": words("DPL5", "DLR9"), "none": ["CCX3", "CGC6"]}),
    ("products_using", "who uses the lever test rig", {"pattern": words("DPL5", "DLR9"), "none": ["CCX3", "CGC6"]}),
    ("products_using", "batch label p13714 goes on which products", {"pattern": words("CCX3", "CGC6"), "none": ["DPL5", "DLR9"]}),
    ("products_using", "Which products take the M3 set screw?", {"pattern": words("DPL5", "DLR9"), "none": ["CCX3", "CGC6"]}),
    # loose_step
    ("loose_step", "the bit where the rubber pad gets rolled onto the blade, which step is that on DPL5", {"all": ["Apply thumb pad"]}),
    ("loose_step", "on dpl5 when do we hook the spring in", {"all": ["Insert return spring"]}),
    ("loose_step", "The heat staking one on CCX3 - what's it called and what part goes in",
     {"all": ["Press threaded insert", "p13713"]}),
    ("loose_step", "which DLR9 step puts the bearing on", {"all": ["Press cartridge bearing"]}),
    ("loose_step", "step where we yank on the cable channels on cgc6, what tool is that", {"all": ["force gauge"]}),
    ("loose_step", "where does the shell get folded shut on CGC6 and how long does it take",
     {"all": ["Close shell"], "pattern": r"\b15\b"}),
    # part_ref
    ("part_ref", "what is p13717 for", {"all": ["cartridge bearing"]}),
    ("part_ref", "how many of p13711 does CCX3 take?", {"pattern": r"\b(2|two)\b"}),
    ("part_ref", "p13706 - what is it and where does it get used", {"all": ["M4 clamp bolt"], "pattern": words("DPL5", "CCX3")}),
    ("part_ref", "Which step uses p13709", {"all": ["Apply thumb pad"]}),
    ("part_ref", "p13700 is the base part of which product?", {"pattern": r"\bDPL5\b"}),
    # refuse
    ("refuse", "how long does the mount adapter step take on DLR9", {"refuse": True}),
    ("refuse", "what torque does the DPL5 clamp band bolt get", {"refuse": True}),
    ("refuse", "Who supplies the rubber cable inserts?", {"refuse": True}),
    ("refuse", "what colour is the CGC6 shell", {"refuse": True}),
    ("refuse", "how many DPL5 levers do we build per shift", {"refuse": True}),
    ("refuse", "which grease goes on the DLR9 pivot?", {"refuse": True}),
    ("refuse", "what pull force is the CCX3 clamp tested at", {"refuse": True}),
    ("refuse", "what revision is the DLR9 instruction on", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, exp in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
