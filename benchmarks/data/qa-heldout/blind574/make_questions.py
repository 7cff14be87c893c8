"""Write questions.jsonl for held-out set blind574 (one product: prv1, docs/prv1.md = kb/prv1.md unchanged).

Facts used (from the document and `kb show prv1 --json`):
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
  total 1135 s; sources 10, 40, 80, 100; sinks 20, 60, 70.
"""
import json
from pathlib import Path

NAMES = {10: "Install seat O-ring", 20: "Press-fit valve seat", 30: "Install diaphragm", 40: "Install spring seat",
         50: "Install spring assembly", 60: "Pre-tighten bonnet", 70: "Apply torque", 80: "Install stem O-ring",
         90: "Insert valve stem", 100: "Press-fit guide bushing", 110: "Install stem assembly", 120: "Tighten lock nut"}


def op(n: int) -> str:
    """The op named by its name or its number."""
    return rf"(?:{NAMES[n]}|\b{n}\b)"


def every(*ops: int) -> str:
    """Every op of the list named (by name or number), in any order."""
    return "(?s)^" + "".join(f"(?=.*{op(n)})" for n in ops)


def secs(n: int) -> str:
    """n seconds, or the same as minutes (2 min 18 s, 2.3 min)."""
    m, s = divmod(n, 60)
    alts = [rf"\b{n}\b"]
    if m:
        alts.append(rf"\b{m}\s*min(?:ute)?s?,?\s*(?:and\s*)?{s}\s*s")
        alts.append(rf"\b{n / 60:.1f}\d*\s*min".replace(".", "[.,]", 1))
    return "|".join(alts)


ALL_TOOLS = ["O-ring tool", "pressing tool", "general tool", "thread tightening tool"]


def only_tool(t: str) -> dict:
    return {"all": [t], "none": [x for x in ALL_TOOLS if x != t]}


PRV1 = {"pattern": r"\bprv1\b"}

Q = [
    # first_last
    ("first_last", "prv1 - first op on the sheet?", {"all": ["seat O-ring"]}),
    ("first_last", "what's the last row in the prv1 routing table", {"all": ["lock nut"]}),
    ("first_last", "which prv1 ops have nothing in front of them, so the robot can start on any of them?",
     {"pattern": every(10, 40, 80, 100), "none": ["Install diaphragm", "Tighten lock nut", "Install stem assembly"]}),
    ("first_last", "prv1 end points: which ops does nothing else wait on?",
     {"pattern": every(20, 60, 70), "none": ["Tighten lock nut", "Install diaphragm"]}),
    ("first_last", "Is op 10 the only place to start prv1?", {"yes": False}),
    ("first_last", "does any op on prv1 have to wait for op 20?", {"yes": False}),
    # product_tools
    ("product_tools", "Tools for prv1?", {"all": ALL_TOOLS}),
    ("product_tools", "setting up the cell for the pressure reducing valve - which tools have to be on the rack to cover every op?",
     {"all": ALL_TOOLS}),
    ("product_tools", "which tool do I pick for op 100 on prv1", only_tool("pressing tool")),
    ("product_tools", "prv1: what tool runs the lock nut step?", only_tool("thread tightening tool")),
    ("product_tools", "Op 80, prv1 - which tool?", only_tool("O-ring tool")),
    # product_parts
    ("product_parts", "full parts list for prv1 please",
     {"ids": [f"p{n}" for n in range(201, 213)]}),
    ("product_parts", "which parts are handled in op 10 of prv1?", {"ids": ["p201", "p202"]}),
    ("product_parts", "Parts going into op 90?", {"ids": ["p209", "p210"]}),
    ("product_parts", "prv1 op 100, what parts do I need to feed?", {"ids": ["p203", "p211"]}),
    # before_after
    ("before_after", "what has to be finished directly before op 50 on prv1?",
     {"pattern": every(30, 40), "none": ["Press-fit valve seat", "Pre-tighten bonnet", "Apply torque", "Install seat O-ring"]}),
    ("before_after", "Before the diaphragm can go in on prv1, what all has to be done first, counting indirect predecessors too?",
     {"pattern": every(120, 110, 90, 100, 80),
      "none": ["Install seat O-ring", "Press-fit valve seat", "Install spring seat", "Pre-tighten bonnet", "Apply torque"]}),
    ("before_after", "prv1: op 110 is done, which op comes straight after it?",
     {"pattern": op(120), "none": ["Install seat O-ring", "Press-fit valve seat", "Install spring seat"]}),
    ("before_after", "once the spring assembly is in, which ops can go?",
     {"pattern": every(60, 70), "none": ["Tighten lock nut", "Press-fit valve seat", "Insert valve stem"]}),
    ("before_after", "everything downstream of tightening the lock nut on prv1, direct or not?",
     {"pattern": every(30, 50, 60, 70),
      "none": ["Install seat O-ring", "Press-fit valve seat", "Install stem O-ring", "Press-fit guide bushing",
               "Insert valve stem", "Install spring seat"]}),
    ("before_after", "does op 50 on prv1 depend on op 80, even through other ops?", {"yes": True}),
    ("before_after", "Per the prv1 sheet, does op 70 have to wait for op 60?", {"yes": False}),
    # times
    ("times", "how many seconds is op 90 on prv1", {"pattern": secs(138)}),
    ("times", "How long does it take to push the stem assembly through the bushing into the body?", {"pattern": secs(147)}),
    ("times", "total work content for one prv1, all ops added up?",
     {"pattern": r"\b1,?135\b|\b18\s*min(?:ute)?s?,?\s*(?:and\s*)?55\s*s|\b18[.,]9\d*\s*min"}),
    ("times", "quickest op on prv1 and its time?", {"all": ["lock nut"], "pattern": secs(58)}),
    ("times", "time for pressing in the guide bushing", {"pattern": secs(102)}),
    ("times", "prv1: how long is fitting the O-ring into the seat groove?", {"pattern": secs(124)}),
    ("times", "Op 70 duration?", {"pattern": secs(78)}),
    # counts
    ("counts", "how many ops does prv1 have", {"pattern": r"\b(?:12|twelve)\b"}),
    ("counts", "How many different part numbers appear on prv1?", {"pattern": r"\b(?:12|twelve)\b"}),
    ("counts", "number of distinct tools prv1 needs?", {"pattern": r"\b(?:4|four)\b"}),
    ("counts", "how many prv1 steps use the general tool", {"pattern": r"\b(?:5|five)\b"}),
    ("counts", "How many ops on the pressure reducing valve run with the thread tightening tool?", {"pattern": r"\b(?:3|three)\b"}),
    ("counts", "how many O-rings go into one prv1?", {"pattern": r"\b(?:2|two)\b"}),
    # products_using
    ("products_using", "which products use the pressing tool?", PRV1),
    ("products_using", "What products need the O-ring tool", PRV1),
    ("products_using", "p203 is used in which product?", PRV1),
    ("products_using", "any product that has a guide bushing in it?", PRV1),
    ("products_using", "Which product takes a diaphragm?", PRV1),
    ("products_using", "products that call for the thread tightening tool", PRV1),
    # loose_step
    ("loose_step", "on prv1, which op is the one where the bushing gets pressed into the body?",
     {"pattern": r"press-fit guide bushing|\b100\b"}),
    ("loose_step", "the step that torques the bonnet down to spec - which one is it?", {"all": ["Apply torque"]}),
    ("loose_step", "where does the stem get shoved into the core?", {"all": ["Insert valve stem"]}),
    ("loose_step", "which op pushes the seat into the body until it bottoms out?", {"all": ["Press-fit valve seat"]}),
    ("loose_step", "what tool for the bit where the spring seat gets sat on the spring?", only_tool("general tool")),
    ("loose_step", "op number for laying the diaphragm on bead side up?", {"pattern": r"\b30\b"}),
    # part_ref
    ("part_ref", "what is p211", {"all": ["guide bushing"]}),
    ("part_ref", "p212 gets fitted at which op?", {"pattern": op(120)}),
    ("part_ref", "Which steps handle p203?", {"pattern": every(20, 100, 110),
                                             "none": ["Insert valve stem", "Install diaphragm", "Install seat O-ring"]}),
    ("part_ref", "p209 shows up in what ops?", {"pattern": every(80, 90), "none": ["Install stem assembly"]}),
    ("part_ref", "how many of p206 per valve?", {"pattern": r"\b(?:1|one|a single)\b"}),
    # refuse
    ("refuse", "what torque value is the bonnet tightened to in op 70?", {"refuse": True}),
    ("refuse", "How much press force does the valve seat press-fit need?", {"refuse": True}),
    ("refuse", "which products use a soldering iron?", {"refuse": True}),
    ("refuse", "what grease goes on the O-rings?", {"refuse": True}),
    ("refuse", "Who supplies the lock nuts for prv1?", {"refuse": True}),
    ("refuse", "how long does the leak test on prv1 take", {"refuse": True}),
    ("refuse", "takt time for the prv1 line?", {"refuse": True}),
    ("refuse", "What thread size is the lock nut?", {"refuse": True}),
]

if __name__ == "__main__":
    out = Path(__file__).with_name("questions.jsonl")
    with out.open("w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    print(len(Q), "questions ->", out)
