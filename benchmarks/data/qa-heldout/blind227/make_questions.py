"""Write questions.jsonl of the blind227 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID>` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def every(*ids: str) -> str:
    """A pattern that needs each product ID as a whole word, in any order."""
    return "".join(rf"(?=[\s\S]*\b{i}\b)" for i in ids)


Q = [
    # first_last
    ("first_last", "What's the very first job when building up an ABC3 axle box cover?", {"all": ["Clean axle box face"]}),
    ("first_last", "Which operation wraps up the ABC3?", {"all": ["Seal check"]}),
    ("first_last", "On the buffer plunger BPL5, what do we start with?", {"all": ["Clamp buffer casing"]}),
    ("first_last", "last thing done on BPL5 before it leaves the bench?", {"all": ["Stroke test"]}),
    ("first_last", "handbrake lever HBL2 - first op?", {"all": ["Mount lever bracket"]}),
    ("first_last", "How does the sander nozzle SNZ7 routing end, what's the final step?", {"all": ["Blow-through test"]}),
    # product_tools
    ("product_tools", "Which tools do I need to stage at the bogie bench for the ABC3 cover job?",
     {"all": ["cleaning brush", "gasket roller", "brush press", "lifting aid", "torque wrench", "hex key", "leak tester"]}),
    ("product_tools", "List every tool the buffer plunger BPL5 routing calls for, I'm putting in the tool crib order.",
     {"all": ["buffer fixture", "spring compressor", "grease brush", "torque wrench", "riveting tool", "buffer test press"]}),
    ("product_tools", "what tooling has to be at the station to build a handbrake lever HBL2",
     {"all": ["bench vice", "bush press", "spring hook", "torque wrench", "pliers", "pull gauge"]}),
    ("product_tools", "Tools needed for the SNZ7 sander nozzle, all of them please.",
     {"all": ["nozzle fixture", "hex key", "feeler gauge", "pliers", "torque wrench", "air test bench"]}),
    ("product_tools", "Does the sander nozzle SNZ7 need a torque wrench at any point?", {"yes": True}),
    # product_parts
    ("product_parts", "Give me the full parts list for one ABC3 axle box cover.",
     {"ids": ["p8280", "p8281", "p8282", "p8283", "p8284", "p8285"]}),
    ("product_parts", "Which part numbers do I have to kit for a BPL5 buffer?",
     {"ids": ["p8286", "p8287", "p8288", "p8289", "p8290", "p8291", "p8284"]}),
    ("product_parts", "What parts go into the HBL2 handbrake lever?",
     {"ids": ["p8292", "p8293", "p8294", "p8295", "p8296", "p8297"]}),
    ("product_parts", "parts for SNZ7?", {"ids": ["p8298", "p8299", "p8297", "p8284"]}),
    # before_after
    ("before_after", "On ABC3, which operations have to be finished immediately before the cover can be mounted?",
     {"all": ["Fit cover gasket", "Insert earthing brush"], "none": ["Seal check", "Tighten cover bolts", "Fit inspection plug"]}),
    ("before_after", "ABC3: once the cover is sitting on the housing (step 4), what can be done straight after it?",
     {"all": ["Tighten cover bolts", "Fit inspection plug"], "none": ["Clean axle box face", "Fit cover gasket", "Insert earthing brush"]}),
    ("before_after", "Does greasing the plunger on BPL5 have to wait until the ring spring stack is in?", {"yes": False}),
    ("before_after", "What does op 40 (putting the plunger in) on the BPL5 wait on directly?",
     {"all": ["Insert ring spring stack", "Grease plunger"], "none": ["Fit buffer plate", "Rivet wear plate", "Stroke test"]}),
    ("before_after", "In HBL2, what comes next once the split pin is secured?",
     {"all": ["Function test"], "none": ["Fit pivot bush", "Hook return spring"]}),
    ("before_after", "Everything that has to be done on the handbrake lever before the split pin can go in, counting all the upstream steps?",
     {"all": ["Mount lever bracket", "Fit pivot bush", "Hook return spring", "Mount hand lever"], "none": ["Function test"]}),
    ("before_after", "On SNZ7, which step comes right before the mounting bracket gets bolted on?",
     {"all": ["Lock adjuster nut"], "none": ["Blow-through test"]}),
    # times
    ("times", "How long does step 5 on the ABC3 take?", {"pattern": r"\b120\b|\b2(\.0)? ?min"}),
    ("times", "Total build time for one ABC3 cover, all steps added up?", {"pattern": r"\b405\b|\b6\.75 ?min"}),
    ("times", "What's the time allowed for the stroke test on the buffer plunger?", {"pattern": r"\b120\b|\b2(\.0)? ?min"}),
    ("times", "How many seconds does the whole BPL5 routing come to?", {"pattern": r"\b455\b"}),
    ("times", "How long is the bit where the jet gap gets set on the SNZ7?", {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "for the shift plan: total work content of a sander nozzle SNZ7?", {"pattern": r"\b355\b"}),
    ("times", "How long should op 50 on the BPL5 take?", {"pattern": r"\b75\b"}),
    # counts
    ("counts", "How many operations are there in the ABC3 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many steps does the handbrake lever HBL2 have?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different tools does the sander nozzle need?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many distinct part numbers go into a BPL5?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many M12 hex bolts does one ABC3 cover take?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "Count of different tools on the BPL5 routing?", {"pattern": r"\b6\b|\bsix\b"}),
    # products_using
    ("products_using", "Which products use the torque wrench?", {"pattern": every("ABC3", "BPL5", "HBL2", "SNZ7")}),
    ("products_using", "Which of our assemblies need a hex key?", {"pattern": every("ABC3", "SNZ7"), "none": ["BPL5", "HBL2"]}),
    ("products_using", "where are pliers used - which products?", {"pattern": every("HBL2", "SNZ7"), "none": ["ABC3", "BPL5"]}),
    ("products_using", "Which products are the M12 hex bolts p8284 fitted on?", {"pattern": every("ABC3", "BPL5", "SNZ7"), "none": ["HBL2"]}),
    ("products_using", "Which products take the split pin?", {"pattern": every("HBL2", "SNZ7"), "none": ["ABC3", "BPL5"]}),
    ("products_using", "What products call for the spring compressor?", {"pattern": r"\bBPL5\b", "none": ["ABC3", "HBL2", "SNZ7"]}),
    # loose_step
    ("loose_step", "On ABC3, which step is the one where the rubber seal gets rolled into the groove?", {"all": ["Fit cover gasket"]}),
    ("loose_step", "BPL5 - which op is it where the plunger sleeve gets its grease?", {"all": ["Grease plunger"]}),
    ("loose_step", "What tool do they use when the wear plate gets fixed on the BPL5?", {"all": ["riveting tool"]}),
    ("loose_step", "HBL2: which part goes on where the spring gets hooked to the lug?", {"ids": ["p8294"]}),
    ("loose_step", "SNZ7, the check where compressed air is blown through to look at the sand spray - what tool is that?", {"all": ["air test bench"]}),
    ("loose_step", "Which step number on the ABC3 is the leak check of the pressurised box?", {"pattern": r"\b7\b"}),
    # part_ref
    ("part_ref", "What is p8282 for?", {"all": ["earthing brush"]}),
    ("part_ref", "How many of p8284 go into one BPL5?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "Which step of the sander nozzle uses p8299?", {"all": ["Screw in air jet"]}),
    ("part_ref", "p8291 - what is that part and which product is it on?", {"all": ["wear plate"], "pattern": r"\bBPL5\b"}),
    ("part_ref", "how many p8284 does the sander nozzle take", {"pattern": r"\b2\b|\btwo\b"}),
    # refuse
    ("refuse", "How long does it take to fit the pivot bush on the HBL2?", {"refuse": True}),
    ("refuse", "What's the total assembly time of the handbrake lever HBL2?", {"refuse": True}),
    ("refuse", "What torque do the ABC3 cover bolts get tightened to?", {"refuse": True}),
    ("refuse", "What test pressure is used for the ABC3 seal check?", {"refuse": True}),
    ("refuse", "Who supplies the ring spring stack for the BPL5?", {"refuse": True}),
    ("refuse", "What feeler gauge setting in mm is the SNZ7 jet gap set to?", {"refuse": True}),
    ("refuse", "How many steps does the coupler pin assembly CPA9 have?", {"refuse": True}),
    ("refuse", "What does the wear plate on the BPL5 cost?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")
