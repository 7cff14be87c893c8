"""Write questions.jsonl of the blind488 held-out set (run from this folder).

    python3 make_questions.py

Expectations follow docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
Products: FBC7 flat burr carrier (Markdown), BHL4 bean hopper lid (xlsx, op codes 10-70),
CBC9 conical burr carrier (docx, no times), VHL8 vented hopper lid (prose, document order).
"""
import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def has(*ids):
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


FBC7_TOOLS = ["burr fixture", "arbor press", "ring spanner", "torque screwdriver", "spring hook",
              "feeler gauge", "run-in motor"]
BHL4_TOOLS = ["lid fixture", "gasket roller", "hinge pin press", "torque screwdriver", "vacuum tester",
              "bag sealer"]
CBC9_TOOLS = ["burr fixture", "arbor press", "burr seating tool", "torque screwdriver", "dial indicator",
              "feeler gauge"]
VHL8_TOOLS = ["lid fixture", "valve press", "gasket roller", "snap tool", "vacuum tester"]

Q = [
    # first_last
    ("first_last", "What's the very first job on the flat burr carrier FBC7?", {"all": ["Clamp carrier housing"]}),
    ("first_last", "Last thing we do to a BHL4 lid?", {"all": ["Bag lid"]}),
    ("first_last", "CBC9: which step closes out the routing?", {"all": ["Set zero point"]}),
    ("first_last", "How does the conical burr carrier get started, what's op one?", {"all": ["Clamp carrier base"]}),
    ("first_last", "what does VHL8 finish with", {"all": ["Vent test"]}),
    ("first_last", "Which operation wraps up a flat burr carrier before it goes off the line?", {"all": ["Burr run-in"]}),
    # product_tools
    ("product_tools", "List every tool the FBC7 station needs.", {"all": FBC7_TOOLS}),
    ("product_tools", "What tooling do I have to stage for the bean hopper lid?", {"all": BHL4_TOOLS}),
    ("product_tools", "Which tools go on the cart for CBC9?", {"all": CBC9_TOOLS}),
    ("product_tools", "vhl8 tools, all of them please", {"all": VHL8_TOOLS}),
    ("product_tools", "Is a dial indicator used anywhere on FBC7?", {"yes": False}),
    # product_parts
    ("product_parts", "Which part numbers make up an FBC7?",
     {"ids": ["p13480", "p13481", "p13482", "p13483", "p13484", "p13485", "p13486", "p13487"]}),
    ("product_parts", "Give me the BHL4 bill of materials, part numbers are enough.",
     {"ids": ["p13480", "p13490", "p13491", "p13492", "p13493", "p13494", "p13495"]}),
    ("product_parts", "What parts go into the conical burr carrier?",
     {"ids": ["p13480", "p13482", "p13488", "p13489", "p13499"]}),
    ("product_parts", "Parts list for the vented lid VHL8?",
     {"ids": ["p13490", "p13494", "p13496", "p13497", "p13498"]}),
    # before_after
    ("before_after", "Which steps feed straight into setting the burr gap on FBC7?",
     {"all": ["Mount lower burr", "Press indexing pin"], "none": ["Burr run-in"]}),
    ("before_after", "Does pressing the indexing pin on FBC7 have to wait for the thrust bearing to go in?",
     {"yes": False}),
    ("before_after", "On BHL4, what has to be done before the knob gets snapped on?",
     {"all": ["Insert gasket", "Fit hinge bracket"], "none": ["Leak check", "Bag lid"]}),
    ("before_after", "Once op 10 is finished on BHL4, which ops can start?",
     {"all": ["Insert gasket", "Press hinge pin"], "none": ["Fit hinge bracket", "Snap lid knob", "Leak check", "Bag lid"]}),
    ("before_after", "Everything that has to be complete before the runout check on CBC9, the whole chain back to the start.",
     {"all": ["Clamp carrier base", "Press thrust bearing", "Seat outer burr", "Screw outer burr", "Mount inner burr"],
      "none": ["Set zero point"]}),
    ("before_after", "On the conical carrier, what follows once the outer burr is seated?",
     {"all": ["Screw outer burr"], "none": ["Mount inner burr"]}),
    ("before_after", "VHL8 - what's done just before the valve cap goes on?",
     {"all": ["Fit gasket"], "none": ["Snap lid knob", "Vent test"]}),
    # times
    ("times", "How long is step 4 on FBC7?", {"pattern": r"\b90\b|\b1\.5 min"}),
    ("times", "Total assembly time for one flat burr carrier?", {"pattern": r"\b430\b|\b7 min\w* (and )?10 s"}),
    ("times", "How many seconds does the BHL4 leak check take?", {"pattern": r"\b50\b"}),
    ("times", "BHL4 start to finish, how much work time is that altogether?", {"pattern": r"\b185\b|\b3 min\w* (and )?5 s"}),
    ("times", "How long does rolling the gasket into the vented lid take?", {"pattern": r"\b60\b|\b1 min"}),
    ("times", "what's the total build time on a VHL8", {"pattern": r"\b210\b|\b3\.5 min"}),
    ("times", "Time for op 30 on the bean hopper lid?", {"pattern": r"\b18\b"}),
    # counts
    ("counts", "How many steps are in the FBC7 routing?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many operations does the conical burr carrier have?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different tools does VHL8 call for?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many distinct part numbers are on the BHL4 BOM?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many screws go into one CBC9?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "Counting each tool once, how many tools does the flat burr carrier need?", {"pattern": r"\b7\b|\bseven\b"}),
    # products_using
    ("products_using", "Which products use the torque screwdriver?",
     {"pattern": has("FBC7", "BHL4", "CBC9"), "none": ["VHL8"]}),
    ("products_using", "Apart from FBC7, where else does the arbor press get used?",
     {"pattern": r"\bCBC9\b", "none": ["BHL4", "VHL8"]}),
    ("products_using", "Which lids need the gasket roller?",
     {"pattern": has("BHL4", "VHL8"), "none": ["FBC7", "CBC9"]}),
    ("products_using", "What products is p13480 built into?",
     {"pattern": has("FBC7", "BHL4", "CBC9"), "none": ["VHL8"]}),
    ("products_using", "Which of our products take p13494?",
     {"pattern": has("BHL4", "VHL8"), "none": ["FBC7", "CBC9"]}),
    ("products_using", "Who needs a feeler gauge, which products?",
     {"pattern": has("FBC7", "CBC9"), "none": ["BHL4", "VHL8"]}),
    # loose_step
    ("loose_step", "On FBC7, what do we use to drop the little ball and spring into the ring?", {"all": ["spring hook"]}),
    ("loose_step", "Which step number on BHL4 is the one where the lid gets bagged up?", {"pattern": r"\b7\b|\b70\b"}),
    ("loose_step", "CBC9: what tool pushes the inner cone onto the journal?", {"all": ["burr seating tool"]}),
    ("loose_step", "What part goes on in the step where the cap clips over the valve on VHL8?", {"ids": ["p13498"]}),
    ("loose_step", "How long does zeroing the burr gap take on the flat burr carrier?", {"pattern": r"\b120\b|\b2 min"}),
    ("loose_step", "When the hinge bracket gets screwed on for BHL4, which parts go in?", {"ids": ["p13480", "p13493"]}),
    # part_ref
    ("part_ref", "what is p13482", {"all": ["thrust bearing"]}),
    ("part_ref", "How many of p13480 go into one FBC7?", {"pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "What's p13497 on the vented lid?", {"all": ["vent valve"]}),
    ("part_ref", "Which step uses part p13489?", {"all": ["Mount inner burr"]}),
    ("part_ref", "BHL4 needs how many p13480?", {"pattern": r"\b2\b|\btwo\b"}),
    # refuse
    ("refuse", "How long does it take to build one CBC9?", {"refuse": True}),
    ("refuse", "What torque do the lower burr screws on FBC7 get?", {"refuse": True}),
    ("refuse", "Who supplies the silicone gasket for the hopper lids?", {"refuse": True}),
    ("refuse", "What burr gap in microns do we set on the flat burr carrier?", {"refuse": True}),
    ("refuse", "How many BHL4 lids are we supposed to build per shift?", {"refuse": True}),
    ("refuse", "What plastic is the VHL8 lid shell moulded from?", {"refuse": True}),
    ("refuse", "At what pressure should the VHL8 vent valve open?", {"refuse": True}),
    ("refuse", "How many seconds is the runout check on the conical burr carrier?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
