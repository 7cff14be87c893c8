"""Write questions.jsonl for held-out set blind624 (one product: prv1, docs/prv1.md, copied unchanged from kb/).

Facts as `kb show prv1 --json` stores them (op code -> step index):
  op 10 Install seat O-ring      124 s  O-ring tool             p201, p202(base)   after -
  op 20 Press-fit valve seat      82 s  pressing tool           p203(base), p202   after 10
  op 30 Install diaphragm         71 s  general tool            p204               after 120
  op 40 Install spring seat       94 s  general tool            p206(base), p205   after -
  op 50 Install spring assembly   72 s  general tool            p207               after 30, 40
  op 60 Pre-tighten bonnet        67 s  thread tightening tool  -                  after 50
  op 70 Apply torque              78 s  thread tightening tool  -                  after 50
  op 80 Install stem O-ring      102 s  O-ring tool             p208, p209(base)   after -
  op 90 Insert valve stem        138 s  general tool            p210(base), p209   after 80
  op 100 Press-fit guide bushing 102 s  pressing tool           p203(base), p211   after -
  op 110 Install stem assembly   147 s  general tool            p203(base)         after 90, 100
  op 120 Tighten lock nut         58 s  thread tightening tool  p212               after 110
Total 1135 s (18 min 55 s). Start ops (no predecessor): 10, 40, 80, 100. End ops (no successor): 20, 60, 70.
Op 120 is the last row but not an end op (op 30 comes after it), so "last step" is not asked plainly.
"""

import json
from pathlib import Path

ALL_TOOLS = ["O-ring tool", "pressing tool", "general tool", "thread tightening tool"]
ALL_PARTS = [f"p{n}" for n in range(201, 213)]
PRV1 = r"\bprv1\b"

Q = [
    # first_last (6)
    ("first_last", "whats the first op on prv1", {"all": ["Install seat O-ring"]}),
    ("first_last", "prv1 - which ops can we start on straight away, ones with no prereqs at all",
     {"all": ["Install seat O-ring", "Install spring seat", "Install stem O-ring", "Press-fit guide bushing"],
      "none": ["Press-fit valve seat", "Install diaphragm", "Tighten lock nut"]}),
    ("first_last", "on prv1 which steps does nothing else wait on? the end-of-the-line ones",
     {"all": ["Press-fit valve seat", "Pre-tighten bonnet", "Apply torque"], "none": ["Tighten lock nut"]}),
    ("first_last", "last row on the prv1 work instruction, highest op no - what is it",
     {"all": ["Tighten lock nut"]}),
    ("first_last", "do we open prv1 with the seat o-ring?", {"yes": True}),
    ("first_last", "kicking off a prv1, whats op 1 and how long does it take",
     {"all": ["Install seat O-ring"], "pattern": r"\b124\b"}),
    # product_tools (5)
    ("product_tools", "what tools do i need on the bench for prv1", {"all": ALL_TOOLS}),
    ("product_tools", "prv1 tool list pls", {"all": ALL_TOOLS}),
    ("product_tools", "apart from the general tool what else do we need kit-wise for the pressure reducing valve",
     {"all": ["O-ring tool", "pressing tool", "thread tightening tool"]}),
    ("product_tools", "does prv1 need a press at any point", {"yes": True}),
    ("product_tools", "any soldering iron needed for prv1?", {"yes": False}),
    # product_parts (4)
    ("product_parts", "full parts list for prv1 w/ part nos", {"ids": ALL_PARTS}),
    ("product_parts", "which part numbers go into a pressure reducing valve", {"ids": ALL_PARTS}),
    ("product_parts", "prv1 bom - just gimme the part numbers", {"ids": ALL_PARTS}),
    ("product_parts", "how many o-rings on prv1 and what are their part nos", {"ids": ["p201", "p208"]}),
    # before_after (7)
    ("before_after", "prv1: what's the step right before the bonnet gets pre-tightened",
     {"all": ["Install spring assembly"], "none": ["Apply torque"]}),
    ("before_after", "what comes straight after install stem assembly on prv1",
     {"all": ["Tighten lock nut"], "none": ["Press-fit guide bushing", "Insert valve stem"]}),
    ("before_after", "everything that has to be finished before the diaphragm goes in on prv1, indirect stuff too",
     {"all": ["Tighten lock nut", "Install stem assembly", "Insert valve stem", "Press-fit guide bushing",
              "Install stem O-ring"],
      "none": ["Install seat O-ring", "Press-fit valve seat", "Install spring seat", "Install spring assembly"]}),
    ("before_after", "once the spring assembly is in on prv1 what can we do next",
     {"all": ["Pre-tighten bonnet", "Apply torque"], "none": ["Install diaphragm", "Install spring seat"]}),
    ("before_after", "which ops feed directly into op 110 on prv1",
     {"all": ["Insert valve stem", "Press-fit guide bushing"], "none": ["Tighten lock nut", "Install stem O-ring"]}),
    ("before_after", "does the lock nut have to be tightened before the diaphragm goes on, prv1?", {"yes": True}),
    ("before_after", "prv1 - does pressing the valve seat in have to wait for the lock nut", {"yes": False}),
    # times (7)
    ("times", "how long is op 90 on prv1", {"pattern": r"\b138\b"}),
    ("times", "secs for the bit where the stem assy goes thru the guide bushing into the body?",
     {"pattern": r"\b147\b"}),
    ("times", "total assembly time for one prv1?",
     {"pattern": r"\b1,?135\b|\b18[.,]9\d*\s*min|\b18\s*min\w*\s*(and\s*)?55\b"}),
    ("times", "how long does torquing the bonnet up to spec take", {"pattern": r"\b78\b"}),
    ("times", "lock nut step time on the prv1?", {"pattern": r"\b58\b"}),
    ("times", "which op on prv1 takes longest and how long",
     {"all": ["Install stem assembly"], "pattern": r"\b147\b"}),
    ("times", "how many seconds to press the guide bushing in", {"pattern": r"\b102\b"}),
    # counts (6)
    ("counts", "how many steps in the prv1 process", {"pattern": r"\b12\b|\btwelve\b"}),
    ("counts", "how many different tools does prv1 use", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "no. of distinct parts in prv1?", {"pattern": r"\b12\b|\btwelve\b"}),
    ("counts", "on prv1 how many ops use the general tool", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "how many steps need the thread tightening tool, prv1", {"pattern": r"\b3\b|\bthree\b"}),
    ("counts", "how many ops on prv1 have no predecessor", {"pattern": r"\b4\b|\bfour\b"}),
    # products_using (6)
    ("products_using", "which products use the pressing tool", {"pattern": PRV1}),
    ("products_using", "what do we build that needs the o-ring tool", {"pattern": PRV1}),
    ("products_using", "which product has a guide bushing in it", {"pattern": PRV1}),
    ("products_using", "any products using the thread tightening tool?", {"pattern": PRV1}),
    ("products_using", "where does a diaphragm get fitted, which product", {"pattern": PRV1}),
    ("products_using", "which products have a lock nut", {"pattern": PRV1}),
    # loose_step (6)
    ("loose_step", "which step is the o-ring going onto the stem", {"all": ["Install stem O-ring"]}),
    ("loose_step", "prv1 - the one where the seat gets pressed into the body, what op is that",
     {"all": ["Press-fit valve seat"], "none": ["Press-fit guide bushing"]}),
    ("loose_step", "what tool for screwing the lock nut down", {"all": ["thread tightening tool"]}),
    ("loose_step", "the step where the diaphragm goes on the stem assy, which part no does it use",
     {"ids": ["p204"]}),
    ("loose_step", "what op no is cranking the bonnet to spec torque", {"pattern": r"Apply torque|\b70\b|\bstep\s*7\b"}),
    ("loose_step", "when the spring seat gets sat on the spring, what parts are involved", {"ids": ["p205", "p206"]}),
    # part_ref (5)
    ("part_ref", "what is p211", {"all": ["guide bushing"]}),
    ("part_ref", "whats p207 for on prv1", {"all": ["bonnet"]}),
    ("part_ref", "which steps use p203",
     {"all": ["Press-fit valve seat", "Press-fit guide bushing", "Install stem assembly"]}),
    ("part_ref", "where's p209 used", {"all": ["Install stem O-ring", "Insert valve stem"]}),
    ("part_ref", "p201 - what is it and which op", {"all": ["O-ring", "Install seat O-ring"],
                                                   "none": ["Install stem O-ring"]}),
    # refuse (8)
    ("refuse", "whats the torque spec in Nm for the prv1 bonnet", {"refuse": True}),
    ("refuse", "who supplies the diaphragms for prv1", {"refuse": True}),
    ("refuse", "how long is op 130 on prv1", {"refuse": True}),
    ("refuse", "what press force do we set for pressing the valve seat in", {"refuse": True}),
    ("refuse", "which grease goes on the prv1 o-rings", {"refuse": True}),
    ("refuse", "how much does a prv1 bonnet cost", {"refuse": True}),
    ("refuse", "first op on the gv7 gate valve?", {"refuse": True}),
    ("refuse", "what's the valve body made of, brass or steel", {"refuse": True}),
]


def main() -> None:
    out = Path(__file__).with_name("questions.jsonl")
    with open(out, "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")
    print(f"{len(Q)} questions -> {out}")


if __name__ == "__main__":
    main()
