"""Write questions.jsonl of the blind361 held-out set (run from this folder): python make_questions.py

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(*ids, absent=()):
    """Whole-word pattern for every product named; `absent` products must not be named."""
    rule = {"pattern": "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)}
    if absent:
        rule["none"] = list(absent)
    return rule


OBC4_TOOLS = ["coupler fixture", "arbor press", "soft-face hammer", "spring hook", "grease gun", "torque wrench",
              "test ball gauge"]
PHC5_TOOLS = ["hook fixture", "arbor press", "grease gun", "spring hook", "cotter pin pliers", "torque wrench",
              "number punch set", "go/no-go gauge"]
EBS3_TOOLS = ["switch nest", "spring tweezers", "crimping pliers", "soldering iron", "resin dispenser",
              "torque wrench", "pin insertion tool", "continuity tester"]

Q = [
    # first_last (6)
    ("first_last", "Please state the first operation performed in the OBC4 routing.",
     {"all": ["Clamp coupler body"]}),
    ("first_last", "Which operation opens the work on the pintle hook coupler PHC5?",
     {"all": ["Load hook frame"]}),
    ("first_last", "With which operation is the breakaway switch BKS7 completed?",
     {"all": ["Continuity test"]}),
    ("first_last", "What is the concluding operation of the OBC4 coupler routing?",
     {"all": ["Latch function check"]}),
    ("first_last", "Is it correct that assembly of EBS3 begins with fitting the contact spring?",
     {"yes": False}),
    ("first_last", "For the audit record: is the last operation on PHC5 the final inspection?",
     {"yes": True}),
    # product_tools (5)
    ("product_tools", "List every tool required to assemble OBC4.",
     {"all": OBC4_TOOLS, "none": ["hook fixture", "crimping pliers"]}),
    ("product_tools", "Which tools does the EBS3 assembly instruction call for, in full?",
     {"all": EBS3_TOOLS, "none": ["gland spanner", "plunger guide"]}),
    ("product_tools", "Identify the complete tool set needed for the PHC5 pintle hook coupler.",
     {"all": PHC5_TOOLS, "none": ["soft-face hammer", "coupler fixture"]}),
    ("product_tools", "Is a soldering iron among the tools used on PHC5?",
     {"yes": False}),
    ("product_tools", "Does the BKS7 process make use of a gland spanner?",
     {"yes": True}),
    # product_parts (4)
    ("product_parts", "Provide the complete parts list, with part numbers, for OBC4.",
     {"ids": ["p11360", "p11361", "p11362", "p11363", "p11364", "p11365", "p11366"]}),
    ("product_parts", "Which part numbers are consumed in building one BKS7 switch?",
     {"ids": ["p11372", "p11373", "p11374", "p11375", "p11376", "p11377", "p11378"]}),
    ("product_parts", "Enumerate all components of the sealed breakaway switch EBS3.",
     {"ids": ["p11379", "p11374", "p11377", "p11378", "p11375"]}),
    ("product_parts", "What parts go into PHC5?",
     {"ids": ["p11367", "p11368", "p11369", "p11370", "p11364", "p11371", "p11365", "p11366"]}),
    # before_after (7)
    ("before_after", "On OBC4, which operation directly follows the pressing of the ball socket?",
     {"all": ["Grease ball socket"], "none": ["Fit latch lever", "Hook in latch spring"]}),
    ("before_after", "Which operations immediately precede the torquing of the mounting bolts on OBC4?",
     {"all": ["Hook in latch spring", "Grease ball socket"], "none": ["Latch function check"]}),
    ("before_after", "For PHC5, is the cotter pin required to be in place before the mounting plate is bolted on?",
     {"yes": True}),
    ("before_after", "Does the PHC5 routing require the hook pivot to be greased before the safety latch is fitted?",
     {"yes": False}),
    ("before_after", "List all operations that must be completed, directly or indirectly, before the pull pin "
                     "goes into EBS3.",
     {"all": ["Clamp switch body", "Fit contact spring", "Crimp wire leads", "Solder leads", "Pot switch cavity",
              "Tighten cable gland"], "none": ["Continuity test"]}),
    ("before_after", "BKS7: what is done immediately after the leads have been soldered?",
     {"all": ["Fit cable gland"], "none": ["Insert pull pin", "Crimp wire leads"]}),
    ("before_after", "Which operation immediately precedes attaching the lanyard on BKS7?",
     {"all": ["Insert pull pin"], "none": ["Continuity test", "Fit cable gland"]}),
    # times (7)
    ("times", "What is the standard time for op 60 on PHC5?",
     {"pattern": r"\b90\b|\b1\.5 min"}),
    ("times", "What is the total assembly time of OBC4?",
     {"pattern": r"\b425\b"}),
    ("times", "How long does soldering the leads take on BKS7?",
     {"pattern": r"\b120\b|\b2 min"}),
    ("times", "Is it correct that step 7 of OBC4 takes two minutes?",
     {"yes": True}),
    ("times", "State the total work content of the BKS7 switch.",
     {"pattern": r"\b465\b"}),
    ("times", "How much time is allotted to stamping the serial number on PHC5?",
     {"pattern": r"\b35\b"}),
    ("times", "Is the greasing of the ball socket on OBC4 given 45 seconds?",
     {"yes": False}),
    # counts (6)
    ("counts", "How many operations does the EBS3 instruction contain?",
     {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "What is the number of steps in the BKS7 process?",
     {"pattern": r"\b9\b|\bnine\b"}),
    ("counts", "How many distinct tools are used on OBC4?",
     {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different part numbers appear in the PHC5 routing?",
     {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many different tools does BKS7 call for?",
     {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many wire leads are fitted in one EBS3?",
     {"pattern": r"\b3\b|\bthree\b"}),
    # products_using (6)
    ("products_using", "Which products require a torque wrench?",
     products("OBC4", "PHC5", "EBS3", absent=["BKS7"])),
    ("products_using", "In which products is part p11375 used?",
     products("BKS7", "EBS3", absent=["OBC4", "PHC5"])),
    ("products_using", "Which assemblies are built with the arbor press?",
     products("OBC4", "PHC5", absent=["BKS7", "EBS3"])),
    ("products_using", "Name the products that use the latch spring p11364.",
     products("OBC4", "PHC5", absent=["BKS7", "EBS3"])),
    ("products_using", "Which products call for a continuity tester?",
     products("BKS7", "EBS3", absent=["OBC4", "PHC5"])),
    ("products_using", "Which products use the lanyard cable p11376?",
     products("BKS7", absent=["EBS3", "OBC4", "PHC5"])),
    # loose_step (6)
    ("loose_step", "On OBC4, which step is the one where the socket liner gets pushed into the cup?",
     {"all": ["Press ball socket"]}),
    ("loose_step", "In PHC5, what tool is used when the latch pivot is secured with the split pin?",
     {"all": ["cotter pin pliers"]}),
    ("loose_step", "Which EBS3 operation fills the body with resin?",
     {"all": ["Pot switch cavity"]}),
    ("loose_step", "On BKS7, what tool is used for the step where terminals are put on the wires?",
     {"all": ["crimping pliers"]}),
    ("loose_step", "In the BKS7 process, which part is used where the cable is looped through the pin eye?",
     {"ids": ["p11376"]}),
    ("loose_step", "For OBC4, how long does the bit where the coupler is tried on a test ball take?",
     {"pattern": r"\b120\b|\b2 min"}),
    # part_ref (5)
    ("part_ref", "What is part p11369 used for on PHC5?",
     {"all": ["hook pin"]}),
    ("part_ref", "How many of part p11366 are required for one PHC5?",
     {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "Identify part p11373.",
     {"all": ["contact plunger"]}),
    ("part_ref", "Which operation of EBS3 installs p11378?",
     {"all": ["Tighten cable gland"]}),
    ("part_ref", "Is part p11360 the base part of OBC4?",
     {"yes": True}),
    # refuse (8)
    ("refuse", "What torque is specified for the cable gland on EBS3?", {"refuse": True}),
    ("refuse", "How long does the potting resin in EBS3 take to cure?", {"refuse": True}),
    ("refuse", "Who supplies the ball socket liner for OBC4?", {"refuse": True}),
    ("refuse", "What is the total assembly time of EBS3?", {"refuse": True}),
    ("refuse", "What is the rated towing capacity of the pintle hook coupler PHC5?", {"refuse": True}),
    ("refuse", "Which operator qualification is required for the soldering on BKS7?", {"refuse": True}),
    ("refuse", "What wire cross-section are the BKS7 leads?", {"refuse": True}),
    ("refuse", "How many PHC5 couplers are produced per shift?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, question, expect in Q:
            fh.write(json.dumps({"category": cat, "question": question, "expect": expect}, ensure_ascii=False) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(c for c, _, _ in Q)))
