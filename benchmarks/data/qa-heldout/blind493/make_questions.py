"""Write questions.jsonl of the blind493 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

FPB3_TOOLS = ["bracket fixture", "arbor press", "soft-face mallet", "spring hook", "torque wrench",
              "circlip pliers", "return gauge"]
SHL7_TOOLS = ["lever fixture", "arbor press", "open-end wrench", "vernier caliper", "torque wrench",
              "grease gun", "throw gauge"]
PFB5_TOOLS = ["bracket fixture", "soft-face mallet", "spring hook", "circlip pliers", "torque wrench",
              "return gauge"]
RSL4_TOOLS = ["lever fixture", "arbor press", "open-end wrench", "torque wrench", "grease gun",
              "dial indicator"]

FPB3_PARTS = [f"p{n}" for n in range(13560, 13569)]
SHL7_PARTS = [f"p{n}" for n in range(13569, 13578)]
PFB5_PARTS = ["p13578", "p13562", "p13563", "p13564", "p13567", "p13568"]
RSL4_PARTS = ["p13579", "p13570", "p13571", "p13572", "p13574"]

Q = [
    # first_last
    ("first_last", "whats the first thing u do on FPB3?", {"all": ["Clamp bracket plate"]}),
    ("first_last", "last step for the shifter linkage SHL7", {"all": ["Check shift throw"]}),
    ("first_last", "how does PFB5 start", {"all": ["Clamp passenger bracket"]}),
    ("first_last", "what do we finsh RSL4 with?", {"all": ["Check free play"]}),
    ("first_last", "rsl4 first op?", {"all": ["Clamp bellcrank"]}),
    ("first_last", "final job on the passenger peg bracket PFB5", {"all": ["Check peg fold"]}),
    # product_tools
    ("product_tools", "what tools do i need for FPB3", {"all": FPB3_TOOLS}),
    ("product_tools", "tool list for shl7 pls", {"all": SHL7_TOOLS}),
    ("product_tools", "which tools get used building PFB5?", {"all": PFB5_TOOLS, "none": ["arbor press"]}),
    ("product_tools", "what tooling do i need at the bench for RSL4",
     {"all": RSL4_TOOLS, "none": ["throw gauge", "vernier caliper"]}),
    ("product_tools", "do i need circlip pliers for shl7?", {"yes": False}),
    # product_parts
    ("product_parts", "what parts go into FPB3?", {"ids": FPB3_PARTS}),
    ("product_parts", "parts list shifter linkage SHL7", {"ids": SHL7_PARTS}),
    ("product_parts", "which parts does the PFB5 need", {"ids": PFB5_PARTS}),
    ("product_parts", "all the bits that make up rsl4?", {"ids": RSL4_PARTS}),
    # before_after
    ("before_after", "what has to be done before the circlip goes on, FPB3?",
     {"all": ["Hook return spring", "Mount heel guard"], "none": ["Torque mounting bolts", "Check peg return"]}),
    ("before_after", "fpb3: what comes right after the heel guard is on",
     {"all": ["Fit pin circlip"], "none": ["Torque mounting bolts", "Hook return spring"]}),
    ("before_after", "on SHL7 what needs finishing before the rod gets connected to the lever?",
     {"all": ["Press lever bushing", "Set rod length"],
      "none": ["Attach shifter arm", "Grease pivots", "Check shift throw"]}),
    ("before_after", "does pressing the lever bushing have to wait for the rod length to be set on SHL7?",
     {"yes": False}),
    ("before_after", "what steps come after the mounting bolts on PFB5",
     {"all": ["Check peg fold"], "none": ["Fit pin circlip", "Hook return spring", "Fit footpeg"]}),
    ("before_after", "PFB5 - everything that must be done before the peg fold check, all of it",
     {"all": ["Clamp passenger bracket", "Fit footpeg", "Hook return spring", "Fit pin circlip",
              "Fit mounting bolts"]}),
    ("before_after", "on RSL4 what do i do after greasing", {"all": ["Check free play"], "none": ["Attach shift rod"]}),
    # times
    ("times", "how long does step 7 take on FPB3", {"pattern": r"\b120\b|\b2 ?min"}),
    ("times", "time for pressing the bushing in, fpb3?", {"pattern": r"\b45\b"}),
    ("times", "total time to build one FPB3", {"pattern": r"\b430\b|\b7 ?min\w* (and )?10 ?s"}),
    ("times", "how long is op 40 on shl7", {"pattern": r"\b70\b|\b1 ?min\w* (and )?10 ?s"}),
    ("times", "whats the total assembly time for the SHL7 linkage", {"pattern": r"\b305\b|\b5 ?min\w* (and )?5 ?s"}),
    ("times", "how long to check the free play on rsl4", {"pattern": r"\b90\b|\b1[.,]5 ?min"}),
    ("times", "RSL4 whole thing, how many seconds?", {"pattern": r"\b260\b"}),
    # counts
    ("counts", "how many steps in FPB3", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "how many operations are on the shl7 routing", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "number of steps for PFB5?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how many diferent tools does RSL4 use", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how many different part numbers are in SHL7", {"pattern": r"\b9\b|\bnine\b"}),
    ("counts", "how many tools does fpb3 need", {"pattern": r"\b7\b|\bseven\b"}),
    # products_using
    ("products_using", "which products use the torque wrench", {"all": ["FPB3", "SHL7", "PFB5", "RSL4"]}),
    ("products_using", "where is the arbor press used?", {"all": ["FPB3", "SHL7", "RSL4"], "none": ["PFB5"]}),
    ("products_using", "which products need p13568", {"all": ["FPB3", "PFB5"], "none": ["SHL7", "RSL4"]}),
    ("products_using", "what products have the rod ends p13572 in them", {"all": ["SHL7", "RSL4"], "none": ["FPB3", "PFB5"]}),
    ("products_using", "who uses the grease gun", {"all": ["SHL7", "RSL4"], "none": ["FPB3", "PFB5"]}),
    ("products_using", "dial indicator - which product is that for?", {"all": ["RSL4"], "none": ["FPB3", "SHL7", "PFB5"]}),
    # loose_step
    ("loose_step", "the bit where the little spring goes on the peg, fpb3?", {"all": ["Hook return spring"]}),
    ("loose_step", "which step on SHL7 is where you measure the rod to length", {"all": ["Set rod length"]}),
    ("loose_step", "fpb3 the step where the guard for your heel gets screwed on, which one is it",
     {"pattern": r"Mount heel guard|step 5\b"}),
    ("loose_step", "whats the step on shl7 where the bottom end gets bolted to the arm", {"all": ["Attach shifter arm"]}),
    ("loose_step", "RSL4 which step pushes the bush into the bellcrank", {"all": ["Press bellcrank bushing"]}),
    ("loose_step", "passenger bracket PFB5: where does the peg get tapped on with the mallet", {"all": ["Fit footpeg"]}),
    # part_ref
    ("part_ref", "what is p13565 for?", {"all": ["heel guard"]}),
    ("part_ref", "how many of p13566 go on the FPB3?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "p13573 - what step uses it", {"all": ["Set rod length"]}),
    ("part_ref", "what part is p13579", {"all": ["bellcrank"]}),
    ("part_ref", "how many p13572 in the shl7?", {"pattern": r"\b2\b|\btwo\b"}),
    # refuse
    ("refuse", "how long does fitting the footpeg take on PFB5?", {"refuse": True}),
    ("refuse", "what torque do i put on the shoulder bolt on SHL7", {"refuse": True}),
    ("refuse", "who supplies the footpegs", {"refuse": True}),
    ("refuse", "what colour is the heel guard on fpb3", {"refuse": True}),
    ("refuse", "how many FPB3 do we build per shift?", {"refuse": True}),
    ("refuse", "which grease do we use on the shl7 pivots", {"refuse": True}),
    ("refuse", "whats the part number of the kickstand spring", {"refuse": True}),
    ("refuse", "how long does the paint take to dry on RSL4", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
