"""Write questions.jsonl of the blind373 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
Product patterns are whole-word and order-free: (?s) plus one look-ahead per product.
"""
from __future__ import annotations

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(*ids: str) -> str:
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


GKN3_TOOLS = ["knuckle fixture", "bushing press", "hand reamer", "torque wrench", "kingpin driver",
              "socket wrench", "grease gun"]
LSH7_TOOLS = ["shackle fixture", "bushing press", "sleeve pin", "alignment drift", "socket wrench",
              "torque wrench", "swing gauge"]
LHB5_TOOLS = ["bracket fixture", "arbor press", "sleeve pin", "socket wrench", "impact wrench", "grease gun",
              "marking stamp"]
GLK6_TOOLS = ["knuckle fixture", "bushing press", "torque wrench", "kingpin driver", "grease gun"]

Q = [
    # first_last
    ("first_last", "What's the very first thing done on the GKN3 knuckle?", {"all": ["Clamp knuckle casting"]}),
    ("first_last", "Which operation closes out the LSH7 shackle routing?", {"all": ["Check shackle swing"]}),
    ("first_last", "LHB5 - what's the last job in the work instruction?", {"all": ["Stamp batch code"]}),
    ("first_last", "Where does assembly of the GLK6 lift knuckle begin?", {"all": ["Fix knuckle forging"]}),
    ("first_last", "How does the GKN3 routing end, i.e. what is the final op?", {"all": ["Grease kingpin"]}),
    ("first_last", "On the hanger bracket LHB5, which step comes first?", {"all": ["Clamp hanger bracket"]}),
    # product_tools
    ("product_tools", "List every tool I need at the GKN3 station.", {"all": GKN3_TOOLS}),
    ("product_tools", "What tooling does the LSH7 shackle routing call for?", {"all": LSH7_TOOLS}),
    ("product_tools", "which tools are used to build an LHB5 bracket", {"all": LHB5_TOOLS}),
    ("product_tools", "Give me the complete tool list for GLK6.", {"all": GLK6_TOOLS, "none": ["hand reamer"]}),
    ("product_tools", "Does the LHB5 hanger bracket need a torque wrench anywhere?", {"yes": False}),
    # product_parts
    ("product_parts", "Which part numbers go into GKN3?",
     {"ids": [f"p{n}" for n in range(11560, 11569)]}),
    ("product_parts", "Parts list for the LSH7 shackle, please.",
     {"ids": ["p11569", "p11570", "p11571", "p11572", "p11573", "p11565", "p11574"]}),
    ("product_parts", "What parts does the LHB5 hanger bracket consume?",
     {"ids": ["p11575", "p11570", "p11571", "p11565", "p11576", "p11574"]}),
    ("product_parts", "Bill of materials for GLK6: all the part numbers, please.",
     {"ids": ["p11577", "p11561", "p11578", "p11563", "p11564", "p11579"]}),
    # before_after
    ("before_after", "On GKN3, what is everything that has to be done before the kingpin can go in?",
     {"all": ["Clamp knuckle casting", "Press kingpin bushings", "Ream bushings"],
      "none": ["Bolt steering arm", "Mount tie rod end", "Grease kingpin"]}),
    ("before_after", "What comes directly after the reaming on GKN3?",
     {"all": ["Insert kingpin"], "none": ["Bolt steering arm"]}),
    ("before_after", "Once the steering arm is bolted on GKN3, which operations are still downstream of it?",
     {"all": ["Mount tie rod end", "Grease kingpin"],
      "none": ["Insert kingpin", "Ream bushings", "Screw in grease nipple", "Press kingpin bushings"]}),
    ("before_after", "What does op 50 on LSH7 have to wait for?",
     {"all": ["Insert steel sleeves", "Insert shackle bolts"],
      "none": ["Screw in grease nipples", "Torque lock nuts", "Check shackle swing"]}),
    ("before_after", "List all the operations that come after the shackle bolts are put in on LSH7.",
     {"all": ["Fit inner side plate", "Screw in grease nipples", "Torque lock nuts", "Check shackle swing"],
      "none": ["Press urethane bushings", "Insert steel sleeves", "Load outer side plate"]}),
    ("before_after", "Before the brake backing plate goes onto GLK6, which steps need to be complete?",
     {"all": ["Bolt lift spacer", "Insert kingpin"], "none": ["Grease kingpin"]}),
    ("before_after", "In LHB5, what's done right after the grease nipple is screwed in?",
     {"all": ["Fit hanger bolt"], "none": ["Stamp batch code", "Insert steel sleeve"]}),
    # times
    ("times", "How long is step 4 on GKN3?", {"pattern": r"\b120\b|\b2(\.0)? ?min"}),
    ("times", "Total assembly time for one GKN3?", {"pattern": r"\b480\b|\b8(\.0)? ?min"}),
    ("times", "How much time does reaming the bushings take on the GKN3 knuckle?",
     {"pattern": r"\b75\b|\b1\.25 ?min"}),
    ("times", "what's the time for op 70 on LSH7", {"pattern": r"\b40\b"}),
    ("times", "If I add up all the op times on the LSH7 shackle, what do I get?",
     {"pattern": r"\b225\b|\b3\.75 ?min"}),
    ("times", "How long does bolting on the lift spacer take for GLK6?", {"pattern": r"\b150\b|\b2\.5 ?min"}),
    ("times", "What's the total work content of the GLK6 lift knuckle, all steps together?",
     {"pattern": r"\b425\b"}),
    # counts
    ("counts", "How many operations are in the GKN3 routing?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "Number of steps in the LHB5 work instruction?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different tools does LSH7 use?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many flange bolts go into one GLK6?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "How many distinct part numbers are on the GLK6 bill?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "Counting every single piece, how many parts does one LSH7 shackle take in total?",
     {"pattern": r"\b12\b|\btwelve\b"}),
    # products_using
    ("products_using", "Which products use the torque wrench?",
     {"pattern": products("GKN3", "LSH7", "GLK6"), "none": ["LHB5"]}),
    ("products_using", "Where is the grease gun needed - which assemblies?",
     {"pattern": products("GKN3", "LHB5", "GLK6"), "none": ["LSH7"]}),
    ("products_using", "Which products consume part p11565?",
     {"pattern": products("GKN3", "LSH7", "LHB5"), "none": ["GLK6"]}),
    ("products_using", "What do we build with the sleeve pin?",
     {"pattern": products("LSH7", "LHB5"), "none": ["GKN3", "GLK6"]}),
    ("products_using", "Which products go through the bushing press?",
     {"pattern": products("GKN3", "LSH7", "GLK6"), "none": ["LHB5"]}),
    ("products_using", "The urethane bushings p11570 are used in which products?",
     {"pattern": products("LSH7", "LHB5"), "none": ["GKN3", "GLK6"]}),
    # loose_step
    ("loose_step", "On GKN3, what tool is used for the bit where the bushings get opened up to size?",
     {"all": ["hand reamer"]}),
    ("loose_step", "How much time is allowed on GKN3 for putting the tie rod on?",
     {"pattern": r"\b60\b|\b1(\.0)? ?min"}),
    ("loose_step", "LSH7: what do we tighten the nuts down with?", {"all": ["torque wrench"]}),
    ("loose_step", "For LHB5, the step where the bracket gets marked with its batch, which tool is that?",
     {"all": ["marking stamp"]}),
    ("loose_step", "What part is fitted on GLK6 when the brake plate goes on?", {"ids": ["p11579"]}),
    ("loose_step", "On the LSH7 shackle, which gauge is used where the shackle's movement gets checked?",
     {"all": ["swing gauge"]}),
    # part_ref
    ("part_ref", "What is p11566 used for?", {"all": ["tie rod end"]}),
    ("part_ref", "How many of p11563 does a GLK6 take?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "p11578 - what is it and where does it go?", {"all": ["lift spacer"]}),
    ("part_ref", "In which LSH7 operation is p11572 installed?", {"all": ["Insert shackle bolts"]}),
    ("part_ref", "What quantity of p11561 does GKN3 need?", {"pattern": r"\b2\b|\btwo\b"}),
    # refuse
    ("refuse", "What is the total assembly time for LHB5?", {"refuse": True}),
    ("refuse", "How long does fitting the hanger bolt take on LHB5?", {"refuse": True}),
    ("refuse", "What torque value are the steering arm bolts on GKN3 tightened to?", {"refuse": True}),
    ("refuse", "Which supplier makes the kingpin bushings for GLK6?", {"refuse": True}),
    ("refuse", "How much does one urethane bushing cost?", {"refuse": True}),
    ("refuse", "How many LSH7 shackles do we build per shift?", {"refuse": True}),
    ("refuse", "What grade of grease goes into the GKN3 kingpin?", {"refuse": True}),
    ("refuse", "How many inches of lift does the GLK6 knuckle give the cart?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
