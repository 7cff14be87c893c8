"""Write questions.jsonl for the held-out set blind689 (prv1, written blind).

Facts from docs/prv1.md as `kb show prv1 --json` stores them: 12 steps (op 10-120), times in
seconds (total 1135 s), predecessors from the After column (op 30 after op 120).
"""
import json
from pathlib import Path

ALL_TOOLS = ["O-ring tool", "pressing tool", "general tool", "thread tightening tool"]
ALL_PARTS = [f"p{n}" for n in range(201, 213)]
PRV1 = r"\bprv1\b"


def step(name, op, idx):
    return rf"{name}|\bop(eration)?\.? ?{op}\b|\bstep {idx}\b"


Q = [
    # first_last
    ("first_last", "what is first operation on prv1?", {"all": ["Install seat O-ring"]}),
    ("first_last", "With which step the prv1 work instruction is begin?", {"all": ["Install seat O-ring"]}),
    ("first_last", "the last row in prv1 table, which operation is it", {"all": ["Tighten lock nut"]}),
    ("first_last", "prv1: highest op number is what operation?", {"all": ["Tighten lock nut"]}),
    ("first_last", "Which operations of prv1 can start at the beginning, nothing must be done before them?",
     {"all": ["Install seat O-ring", "Install spring seat", "Install stem O-ring", "Press-fit guide bushing"],
      "none": ["Install diaphragm", "Press-fit valve seat"]}),
    ("first_last", "in prv1 which steps are at the end, no other step come after them?",
     {"all": ["Press-fit valve seat", "Pre-tighten bonnet", "Apply torque"],
      "none": ["Tighten lock nut", "Install diaphragm"]}),
    # product_tools
    ("product_tools", "which tools I need for build prv1?", {"all": ALL_TOOLS}),
    ("product_tools", "give me all the tool for the pressure reducing valve", {"all": ALL_TOOLS}),
    ("product_tools", "op 70 on prv1 need what tool?",
     {"all": ["thread tightening tool"], "none": ["pressing tool", "O-ring tool"]}),
    ("product_tools", "What tool we use when the guide bushing go into the body?",
     {"all": ["pressing tool"], "none": ["O-ring tool", "thread tightening tool"]}),
    ("product_tools", "for putting the o-ring on valve seat, which tool?",
     {"all": ["O-ring tool"], "none": ["pressing tool", "thread tightening tool"]}),
    # product_parts
    ("product_parts", "what parts go in prv1?", {"ids": ALL_PARTS}),
    ("product_parts", "all part numbers of the pressure reducing valve, list please", {"ids": ALL_PARTS}),
    ("product_parts", "Which parts are in op 20 of prv1?", {"ids": ["p202", "p203"]}),
    ("product_parts", "parts for the stem o-ring step?", {"ids": ["p208", "p209"]}),
    # before_after
    ("before_after", "before op 110 what must be finish directly?",
     {"all": ["Insert valve stem", "Press-fit guide bushing"], "none": ["Tighten lock nut", "Install diaphragm"]}),
    ("before_after", "After Install spring assembly, what come next?",
     {"all": ["Pre-tighten bonnet", "Apply torque"], "none": ["Install diaphragm", "Tighten lock nut"]}),
    ("before_after", "install diaphragm - what has to be done just before it?",
     {"all": ["Tighten lock nut"], "none": ["Press-fit valve seat", "Install spring seat"]}),
    ("before_after", "all operations that has to be done before Tighten lock nut, also the indirect ones",
     {"all": ["Install stem assembly", "Insert valve stem", "Press-fit guide bushing", "Install stem O-ring"],
      "none": ["Install seat O-ring", "Press-fit valve seat", "Install spring seat", "Install diaphragm"]}),
    ("before_after", "what is coming after the seat o-ring is fitted?",
     {"all": ["Press-fit valve seat"], "none": ["Install diaphragm", "Install spring seat"]}),
    ("before_after", "Which steps must wait for Install stem O-ring, direct or not direct?",
     {"all": ["Insert valve stem", "Install stem assembly", "Tighten lock nut", "Install diaphragm",
              "Install spring assembly", "Pre-tighten bonnet", "Apply torque"],
      "none": ["Install seat O-ring", "Press-fit valve seat", "Install spring seat", "Press-fit guide bushing"]}),
    ("before_after", "do I need finish press-fit valve seat before install stem assembly?", {"yes": False}),
    # times
    ("times", "how long op 90 take?", {"pattern": r"\b138\b"}),
    ("times", "time for install the stem assembly on prv1?", {"pattern": r"\b147\b"}),
    ("times", "total time for one prv1, all steps together?",
     {"pattern": r"\b1,?135\b|\b18[.,]9\d*\s*min|\b18\s*min(utes?)?\s*(and\s*)?55"}),
    ("times", "lock nut tightening is how many seconds", {"pattern": r"\b58\b"}),
    ("times", "How much time is the 3rd step of prv1?", {"pattern": r"\b71\b"}),
    ("times", "pre-tighten the bonnet and then the torque step, both together how long?",
     {"pattern": r"\b145\b"}),
    ("times", "which step of prv1 take the longest time?", {"all": ["Install stem assembly"], "pattern": r"\b147\b"}),
    # counts
    ("counts", "how many steps prv1 have?", {"pattern": r"\b12\b|\btwelve\b"}),
    ("counts", "number of different tools for prv1?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "In how many steps is the general tool used?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "how many o-rings go in one prv1", {"pattern": r"\b2\b|\btwo\b"}),
    ("counts", "thread tightening tool - how many operations use it?", {"pattern": r"\b3\b|\bthree\b"}),
    ("counts", "how many different part numbers has the pressure reducing valve?",
     {"pattern": r"\b12\b|\btwelve\b"}),
    # products_using
    ("products_using", "which product use the O-ring tool?", {"pattern": PRV1}),
    ("products_using", "guide bushing, in which product it is?", {"pattern": PRV1}),
    ("products_using", "Which valve needs the pressing tool?", {"pattern": PRV1}),
    ("products_using", "p207 is used in what product?", {"pattern": PRV1}),
    ("products_using", "what products have a lock nut in them", {"pattern": PRV1}),
    ("products_using", "thread tightening tool is needed for which products?", {"pattern": PRV1}),
    # loose_step
    ("loose_step", "the step where spring seat goes on the pressure spring, which one?",
     {"pattern": step("install spring seat", 40, 4), "none": ["Install spring assembly"]}),
    ("loose_step", "in which step we screw the nut on the stem?", {"pattern": step("tighten lock nut", 120, 12)}),
    ("loose_step", "bead side up - which operation is that?", {"pattern": step("install diaphragm", 30, 3)}),
    ("loose_step", "the one where bonnet is screwed only a bit, not full torque yet?",
     {"pattern": step("pre-tighten bonnet", 60, 6)}),
    ("loose_step", "which step the o ring go onto the stem", {"pattern": step("install stem o-ring", 80, 8),
                                                               "none": ["Install seat O-ring"]}),
    ("loose_step", "what is the step that push stem assembly thru the bushing into the body?",
     {"pattern": step("install stem assembly", 110, 11)}),
    # part_ref
    ("part_ref", "what is p209?", {"all": ["valve stem"]}),
    ("part_ref", "p203 used in which steps?",
     {"all": ["Press-fit valve seat", "Press-fit guide bushing", "Install stem assembly"]}),
    ("part_ref", "p212 what part is it and how many I need?", {"all": ["lock nut"], "pattern": r"\b1\b|\bone\b"}),
    ("part_ref", "p204 goes in which step?", {"all": ["Install diaphragm"]}),
    ("part_ref", "what p211 is for?", {"all": ["guide bushing"]}),
    # refuse (no part ID in these)
    ("refuse", "what torque value for the bonnet?", {"refuse": True}),
    ("refuse", "how much force to press the valve seat in?", {"refuse": True}),
    ("refuse", "the diaphragm is made from what material?", {"refuse": True}),
    ("refuse", "how much cost one prv1?", {"refuse": True}),
    ("refuse", "who is the supplier for the lock nut", {"refuse": True}),
    ("refuse", "Which grease we put on the o-rings?", {"refuse": True}),
    ("refuse", "how long take the leak test of prv1?", {"refuse": True}),
    ("refuse", "what is max outlet pressure this valve can be set to?", {"refuse": True}),
]

if __name__ == "__main__":
    out = Path(__file__).with_name("questions.jsonl")
    with open(out, "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")
    print(len(Q), "questions ->", out)
