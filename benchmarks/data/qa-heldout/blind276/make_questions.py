"""Writes questions.jsonl for blind276 (paper documents data_valve.txt / data_connector.txt, unchanged)."""
import json
from pathlib import Path


def allof(*ids):
    """whole-word, order-free, multi-line pattern: every product ID must be named."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


REF = {"refuse": True}
Q = [
    # first_last (6)
    ("first_last", "what do we start cn5 with", {"all": ["valve core"]}),
    ("first_last", "cn9 last op?", {"all": ["lock nut"]}),
    ("first_last", "whats the final step on cn10", {"all": ["set screw"], "none": ["connecting rod"]}),
    ("first_last", "cm16 very first thing we do", {"all": ["break off"]}),
    ("first_last", "which operation finishes off cn7", {"all": ["valve sleeve"]}),
    ("first_last", "first opration for cm1", {"all": ["socket part"]}),
    # product_tools (5)
    ("product_tools", "tools needed for cn5", {"all": ["general tool", "pressing tool", "O-ring installation tool"], "none": ["thread tightening"]}),
    ("product_tools", "what tooling do i need to build a cn10, all of it", {"all": ["O-ring installation tool", "pressing tool", "general tool", "thread tightening tool"]}),
    ("product_tools", "list the tools for cn18 pls", {"all": ["O-ring tool", "general tool", "thread tightening tool"], "none": ["pressing tool"]}),
    ("product_tools", "which tools on cm13", {"all": ["electric screwdriver", "withstand voltage fixture"]}),
    ("product_tools", "cn12 tools?", {"all": ["O-ring tool", "general tool", "thread tool"], "none": ["pressing tool", "thread tightening"]}),
    # product_parts (4)
    ("product_parts", "all the parts that go into cn5", {"ids": ["p118", "p122", "p116", "p120", "p178"]}),
    ("product_parts", "parts list for cn7", {"ids": ["p93", "p152", "p147", "p129", "p101"]}),
    ("product_parts", "what parts do i need for a cn18", {"ids": ["p94", "p148", "p92", "p95", "p100", "p146"]}),
    ("product_parts", "bom for cn1?", {"ids": ["p175", "p111", "p113", "p109", "p115", "p167"]}),
    # before_after (7), document order (the KB stores a chain in document order)
    ("before_after", "cn5 what comes after pressing the threaded plug", {"all": ["O-ring"], "none": ["valve core"]}),
    ("before_after", "on cn7 what do i do right before the valve seat goes in", {"all": ["valve core"], "none": ["valve sleeve"]}),
    ("before_after", "cn10 after the torque step whats next", {"all": ["adjusting pin"], "none": ["set screw"]}),
    ("before_after", "everything that has to be done before the lock nut on cn9", {"all": ["retaining ring", "component assembly", "adjusting screw seat"]}),
    ("before_after", "cm14 what needs doing before the guide pins go in", {"all": ["laser marking", "snap-fit", "fastener"], "none": ["withstand"]}),
    ("before_after", "cm15 next step after the ccd check", {"all": ["TPA"], "none": ["positioning claw"]}),
    ("before_after", "on cm13 what's left to do once the snap fit is done", {"all": ["fastener", "air blow", "withstand voltage"], "none": ["positioning spring"]}),
    # times (7): the documents state no times -> refusals
    ("times", "how long does step 3 take on cn5", REF),
    ("times", "total assy time for cn10", REF),
    ("times", "how many secs is the laser marking on cm4", REF),
    ("times", "cm16 cycle time in minutes?", REF),
    ("times", "how long to press the valve sleeve in on cn7", REF),
    ("times", "whats the takt for cn9", REF),
    ("times", "time for the air blow on cm1", REF),
    # counts (6)
    ("counts", "how many steps in cn10", {"pattern": r"\b12\b|twelve"}),
    ("counts", "no. of operations for cm16", {"pattern": r"\b28\b"}),
    ("counts", "how many positioning springs go in cm12", {"pattern": r"\b14\b|fourteen"}),
    ("counts", "cn9 how many steps total", {"pattern": r"\b10\b|\bten\b"}),
    ("counts", "how many diffrent tools does cn10 need", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "number of parts in cn5", {"pattern": r"\b5\b|\bfive\b"}),
    # products_using (6)
    ("products_using", "which valves use the pressing tool", {"pattern": allof("cn5", "cn6", "cn7", "cn8", "cn10", "cn14", "cn15")}),
    ("products_using", "what products use the thread tool", {"pattern": r"\bcn12\b"}),
    ("products_using", "where is p175 used", {"pattern": allof("cn1", "cn9", "cn11", "cn12", "cn13", "cn16")}),
    ("products_using", "which connectors need the electric screwdriver", {"pattern": allof("cm1", "cm13", "cm14")}),
    ("products_using", "p178 o-ring goes in which products", {"pattern": allof("cn5", "cn8")}),
    ("products_using", "what uses spring p161", {"pattern": allof("cn14", "cn15")}),
    # loose_step (6)
    ("loose_step", "on cn10 which step is the one where the pin goes in the connecting rod side hole", {"pattern": r"\b10\b"}),
    ("loose_step", "what tool when putting the retaining ring in on cn9", {"all": ["O-ring installation tool"]}),
    ("loose_step", "cm15 the bit where the claws get looked at under the camera, what do they use", {"all": ["CCD inspection device"]}),
    ("loose_step", "cn7 which step number is pressing the sleeve into the main seat", {"all": ["valve sleeve"], "pattern": r"\b5\b"}),
    ("loose_step", "cm14 the oil dip, what do they dip it in", {"all": ["electronic oil"]}),
    ("loose_step", "torque for when we torque the valve core on cn10", {"pattern": r"3\s*(-|to|–)\s*5"}),
    # part_ref (5)
    ("part_ref", "what is p17 for", {"all": ["screw"], "pattern": r"\bM4\b"}),
    ("part_ref", "how many p157 on cn10", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "p122 what part is that", {"all": ["conical spring"]}),
    ("part_ref", "qty of p25 in cm10", {"pattern": r"\b6\b|\bsix\b"}),
    ("part_ref", "p84 screw size?", {"pattern": r"M2\s*[x×]\s*16"}),
    # refuse (8): no answer in the documents, no part ID in the question
    ("refuse", "torque spec for the apply torque step on cn1", REF),
    ("refuse", "who supplies the o-rings for cn3", REF),
    ("refuse", "what colour is the socket insulator on cm8", REF),
    ("refuse", "test voltage for the withstand voltage test on cm13", REF),
    ("refuse", "which grease goes on the cn18 o-rings", REF),
    ("refuse", "how many operators on the cm16 line", REF),
    ("refuse", "unit cost of a cn14", REF),
    ("refuse", "first step of cn20", REF),
]

out = Path(__file__).with_name("questions.jsonl")
with open(out, "w", encoding="utf-8") as fh:
    for c, q, e in Q:
        fh.write(json.dumps({"category": c, "question": q, "expect": e}, ensure_ascii=False) + "\n")
print(len(Q), "questions")
