"""Write questions.jsonl for held-out set blind317 (written blind, from docs/prv1.md and `kb show prv1`)."""
import json
from pathlib import Path

PRV = r"\bprv1\b"
ALL_IDS = [f"p{n}" for n in range(201, 213)]
SOURCES = ["Install seat O-ring", "Install spring seat", "Install stem O-ring", "Press-fit guide bushing"]

Q = [
    # first_last
    ("first_last", "Which operation is listed first in the prv1 work instruction?", {"all": ["Install seat O-ring"]}),
    ("first_last", "On the prv1 sheet, what's the last operation in the table?", {"all": ["Tighten lock nut"]}),
    ("first_last", "prv1 - which operations have no predecessor at all, so the line could start on any of them?",
     {"all": SOURCES, "none": ["Press-fit valve seat", "Install stem assembly", "Tighten lock nut"]}),
    ("first_last", "Which steps on the pressure reducing valve are end points, i.e. nothing else has to come after them?",
     {"all": ["Press-fit valve seat", "Pre-tighten bonnet", "Apply torque"],
      "none": ["Install spring seat", "Press-fit guide bushing", "Install stem O-ring"]}),
    ("first_last", "what's the very first thing we do to the valve stem on prv1", {"all": ["Install stem O-ring"]}),
    ("first_last", "Highest op number on the prv1 routing - which operation is that?", {"all": ["Tighten lock nut"]}),
    # product_tools
    ("product_tools", "What tools do I need to stage at the station to build a complete prv1?",
     {"all": ["O-ring tool", "pressing tool", "general tool", "thread tightening tool"]}),
    ("product_tools", "List every tool the pressure reducing valve instruction calls for.",
     {"all": ["O-ring tool", "pressing tool", "general tool", "thread tightening tool"]}),
    ("product_tools", "Is an O-ring tool on the tool list for prv1?", {"yes": True}),
    ("product_tools", "Do we need a soldering iron anywhere on prv1?", {"yes": False}),
    ("product_tools", "Apart from the general tool, which tools get used on prv1?",
     {"all": ["O-ring tool", "pressing tool", "thread tightening tool"]}),
    # product_parts
    ("product_parts", "Give me the full parts list for prv1 with part numbers.", {"ids": ALL_IDS}),
    ("product_parts", "Which O-rings go into the prv1? part numbers please", {"ids": ["p201", "p208"]}),
    ("product_parts", "Which parts serve as the base (reference) part in at least one prv1 step?",
     {"ids": ["p202", "p203", "p206", "p209", "p210"]}),
    ("product_parts", "What parts are handled in the steps done with the pressing tool on prv1?",
     {"ids": ["p202", "p203", "p211"]}),
    # before_after
    ("before_after", "What has to be finished immediately before the spring assembly goes on (prv1 op 50)?",
     {"all": ["Install diaphragm", "Install spring seat"],
      "none": ["Install seat O-ring", "Press-fit valve seat", "Pre-tighten bonnet", "Apply torque"]}),
    ("before_after", "Everything that must be done, all the way back, before op 30 on prv1 can start?",
     {"all": ["Tighten lock nut", "Install stem assembly", "Insert valve stem", "Press-fit guide bushing",
              "Install stem O-ring"],
      "none": ["Install seat O-ring", "Press-fit valve seat", "Pre-tighten bonnet", "Apply torque"]}),
    ("before_after", "Once the bonnet is on with the spring assembly (op 50), what comes next?",
     {"all": ["Pre-tighten bonnet", "Apply torque"], "none": ["Install seat O-ring", "Press-fit valve seat"]}),
    ("before_after", "Which operations depend, directly or further down the line, on the guide bushing being pressed in?",
     {"all": ["Install stem assembly", "Tighten lock nut", "Install diaphragm", "Install spring assembly",
              "Pre-tighten bonnet", "Apply torque"],
      "none": ["Install seat O-ring", "Press-fit valve seat"]}),
    ("before_after", "Can we run op 120 before op 110 on the prv1?", {"yes": False}),
    ("before_after", "Does the valve seat press-fit on prv1 have to wait for another operation? If so which?",
     {"yes": True, "all": ["Install seat O-ring"]}),
    ("before_after", "what's the next op directly after the valve stem goes into the core",
     {"all": ["Install stem assembly"], "none": ["Press-fit valve seat", "Install seat O-ring", "Pre-tighten bonnet"]}),
    # times
    ("times", "How long is op 90 on prv1?", {"pattern": r"\b138\b"}),
    ("times", "What's the time for pressing the guide bushing into the body?", {"pattern": r"\b102\b"}),
    ("times", "Total assembly time for one prv1, all operations added up?",
     {"pattern": r"\b1,?135\b|18\.9\d*\s*min|18\s*min(ute)?s?,?\s*(and\s*)?55"}),
    ("times", "Is tightening the lock nut a 58 second job?", {"yes": True}),
    ("times", "Fitting the stem O-ring takes 124 s, right?", {"yes": False}),
    ("times", "Pre-tighten plus final torque on the bonnet (ops 60 and 70): how much time is that together?",
     {"pattern": r"\b145\b"}),
    ("times", "Which single operation on prv1 takes longest, and how long is it?",
     {"all": ["Install stem assembly"], "pattern": r"\b147\b"}),
    # counts
    ("counts", "How many operations does the prv1 have?", {"pattern": r"\b12\b|twelve"}),
    ("counts", "How many different tools are used across prv1?", {"pattern": r"\b4\b|four"}),
    ("counts", "In how many prv1 steps is the general tool used?", {"pattern": r"\b5\b|five"}),
    ("counts", "how many ops need the thread tightening tool", {"pattern": r"\b3\b|three"}),
    ("counts", "How many O-rings does one pressure reducing valve take?", {"pattern": r"\b2\b|two"}),
    ("counts", "How many distinct part numbers are there in the prv1 instruction?", {"pattern": r"\b12\b|twelve"}),
    # products_using
    ("products_using", "Which product uses the O-ring tool?", {"pattern": PRV}),
    ("products_using", "What do we build that needs part p211?", {"pattern": PRV}),
    ("products_using", "Is the thread tightening tool used on any product? Which one?", {"pattern": PRV}),
    ("products_using", "Which assemblies take a diaphragm?", {"pattern": PRV}),
    ("products_using", "p203 - which product is that part used in?", {"pattern": PRV}),
    ("products_using", "Which of our products has a lock nut in it?", {"pattern": PRV}),
    # loose_step
    ("loose_step", "Which op number is the one where the O-ring goes onto the stem?", {"pattern": r"\b80\b"}),
    ("loose_step", "the bit where the nut gets screwed down on the stem - what tool is that done with?",
     {"all": ["thread tightening tool"]}),
    ("loose_step", "When the diaphragm goes on, which way up does it have to sit?", {"pattern": r"bead side up"}),
    ("loose_step", "For the step where the seat gets pushed into the body, how far do we press it?",
     {"pattern": r"bottom"}),
    ("loose_step", "The step where the spring seat gets put on the spring - what's its op number?",
     {"pattern": r"\b40\b"}),
    ("loose_step", "How long is the step where the whole stem assembly goes through the bushing into the body?",
     {"pattern": r"\b147\b"}),
    # part_ref
    ("part_ref", "what is p206?", {"all": ["pressure spring"]}),
    ("part_ref", "How many p212 per valve?", {"pattern": r"\b(1|one|a single)\b"}),
    ("part_ref", "Which steps is p203 used in?",
     {"all": ["Press-fit valve seat", "Press-fit guide bushing", "Install stem assembly"]}),
    ("part_ref", "In which operation does p204 get fitted?", {"all": ["Install diaphragm"]}),
    ("part_ref", "Is p201 the O-ring that goes on the valve stem?", {"yes": False}),
    # refuse (no part ID in these)
    ("refuse", "What torque value is specified for the bonnet?", {"refuse": True}),
    ("refuse", "Who supplies the diaphragm for the prv1?", {"refuse": True}),
    ("refuse", "What does one prv1 cost to build?", {"refuse": True}),
    ("refuse", "What outlet pressure is the prv1 set to?", {"refuse": True}),
    ("refuse", "What material is the valve body made of?", {"refuse": True}),
    ("refuse", "Which grease do we put on the O-rings before fitting?", {"refuse": True}),
    ("refuse", "How long does the leak test on the prv1 take?", {"refuse": True}),
    ("refuse", "What thread size is the lock nut?", {"refuse": True}),
]

if __name__ == "__main__":
    out = Path(__file__).with_name("questions.jsonl")
    with open(out, "w", encoding="utf-8") as fh:
        for cat, q, e in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    print(len(Q), "questions ->", out)
