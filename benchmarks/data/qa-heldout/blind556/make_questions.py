"""Write questions.jsonl for the held-out set blind556 (written blind; see README.md).

Facts from docs/data_valve.txt (the paper's valve document, copied unchanged) as `kb show` stores them:
no times anywhere (times are asked only as refusals), precedence = document order (a chain per product).
"""
import json
import re
from pathlib import Path

HERE = Path(__file__).resolve().parent
CN = [f"cn{i}" for i in range(1, 20)]


def products(*names: str) -> str:
    """Whole-word pattern: every named product, and no other cnN (prv1 or others not excluded)."""
    keep = [n[2:] for n in names]
    pos = "".join(rf"(?=.*\b{n}\b)" for n in names)
    neg = r"(?!.*\bcn(?!(?:%s)\b)\d+\b)" % "|".join(keep)
    return r"(?s)^" + pos + neg


def num(n: int, word: str) -> str:
    return rf"\b{n}\b|\b{word}\b"


REFUSE = {"refuse": True}

Q = [
    # first_last (6)
    ("first_last", "cn3 - 1st op?", {"all": ["Install steel ball"]}),
    ("first_last", "what do they start cn5 with", {"all": ["Install valve core"]}),
    ("first_last", "CN14 opening step pls", {"all": ["Install spring"], "none": ["Install pin"]}),
    ("first_last", "last op on the relief valve cn9?", {"all": ["Install lock nut"]}),
    ("first_last", "cn10 final step, what is it", {"all": ["Install set screw"]}),
    ("first_last", "what op closes out cn18", {"all": ["Apply torque"]}),
    # product_tools (5)
    ("product_tools", "tool list cn5", {"all": ["general tool", "pressing tool", "O-ring installation tool"], "none": ["thread"]}),
    ("product_tools", "all tooling needed to build cn12?", {"all": ["O-ring tool", "general tool", "thread tool"], "none": ["thread tightening", "pressing", "installation tool"]}),
    ("product_tools", "cn7 which tools at the stn", {"all": ["O-ring installation tool", "general tool", "pressing tool"], "none": ["thread", "O-ring tool"]}),
    ("product_tools", "tools req'd for relief valve cn10, full list", {"all": ["O-ring installation tool", "pressing tool", "general tool", "thread tightening tool"], "none": ["O-ring tool"]}),
    ("product_tools", "Cn18 - what tools do i need to stage", {"all": ["O-ring tool", "general tool", "thread tightening tool"], "none": ["pressing", "installation tool"]}),
    # product_parts (4)
    ("product_parts", "pn list for cn5", {"ids": ["p118", "p122", "p116", "p120", "p178"]}),
    ("product_parts", "all parts going into cn3?", {"ids": ["p105", "p103", "p91", "p107", "p11"]}),
    ("product_parts", "cn19 bom - every part no.", {"ids": ["p174", "p126", "p180", "p163", "p173", "p164"]}),
    ("product_parts", "what parts do I pull for a cn7 build", {"ids": ["p93", "p152", "p147", "p129", "p101"]}),
    # before_after (7) - document order
    ("before_after", "cn7: after the valve core goes in, next op?", {"all": ["Install valve seat"], "none": ["Install valve sleeve", "Install O-ring"]}),
    ("before_after", "cn9 op right before lock nut install", {"all": ["Install adjusting screw seat"], "none": ["Component assembly", "Install retaining ring", "Install valve seat"]}),
    ("before_after", "on cn10 what's done just ahead of sticking the dia 2 pin into the connecting rod", {"all": ["Install adjusting pin"], "none": ["Apply torque", "Component assembly", "Install set screw"]}),
    ("before_after", "cn18 everything that has to be finished before torque is applied", {"all": ["Install O-ring", "Install conical valve core", "Install plug"]}),
    ("before_after", "cn19 which ops come before the plug gets screwed in", {"all": ["Install O-ring", "Install conical valve sleeve"], "none": ["Pre-tighten plug", "Apply torque"]}),
    ("before_after", "CN16 - whats left to do after spring seat install", {"all": ["Install plug", "Pre-tighten valve housing", "Apply torque", "Install O-ring"], "none": ["Install valve core"]}),
    ("before_after", "cn5 what follows press-fit of the threaded plug", {"all": ["Install O-ring"], "none": ["Install valve core", "Install valve seat"]}),
    # times (7) - the document states no times: refusals
    ("times", "cycle time cn9 op 4?", REFUSE),
    ("times", "total assy time for cn10, secs", REFUSE),
    ("times", "how long is the torque op on cn18", REFUSE),
    ("times", "cn5 press-fit threaded plug - duration?", REFUSE),
    ("times", "mins to build one cn1", REFUSE),
    ("times", "cn19 step 2 time (the 2nd o-ring)", REFUSE),
    ("times", "longest op on cn16 by time?", REFUSE),
    # counts (6)
    ("counts", "qty of steps cn10", {"pattern": num(12, "twelve")}),
    ("counts", "how many ops in the cn9 routing", {"pattern": num(10, "ten")}),
    ("counts", "cn1 - number of different tools used?", {"pattern": num(4, "four")}),
    ("counts", "how many o-rings go on cn18", {"pattern": num(3, "three")}),
    ("counts", "set screw qty on cn10?", {"pattern": num(2, "two")}),
    ("counts", "cn5 how many parts total", {"pattern": num(5, "five")}),
    # products_using (6)
    ("products_using", "which valves take p178", {"pattern": products("cn5", "cn8")}),
    ("products_using", "p175 used on what products?", {"pattern": products("cn1", "cn9", "cn11", "cn12", "cn13", "cn16")}),
    ("products_using", "who uses the 'thread tool' (not thread tightening)?", {"pattern": products("cn12")}),
    ("products_using", "where does o-ring p172 go - products", {"pattern": products("cn2", "cn16", "cn17")}),
    ("products_using", "products that need the pressing tool", {"pattern": products("cn5", "cn6", "cn7", "cn8", "cn10", "cn14", "cn15")}),
    ("products_using", "p173 shows up in which units", {"pattern": products("cn9", "cn19")}),
    # loose_step (6)
    ("loose_step", "cn10 the bit where the little ball gets pressed into the spring seat side hole - step #?", {"all": ["steel ball"], "pattern": r"\b3\b"}),
    ("loose_step", "cn9 when the retaining ring goes in the groove, what tool", {"all": ["O-ring installation tool"]}),
    ("loose_step", "cn5 pressing the threaded plug home - which tool", {"all": ["pressing tool"]}),
    ("loose_step", "cn10 two screws into the plug sides, what step no", {"all": ["set screw"], "pattern": r"\b12\b"}),
    ("loose_step", "cn18 cone core into the seat step - pns?", {"ids": ["p100", "p148"]}),
    ("loose_step", "cn10 screwing the rod into the core by hand, which pn is the rod", {"ids": ["p144"]}),
    # part_ref (5)
    ("part_ref", "how many p157 per cn10", {"pattern": num(2, "two")}),
    ("part_ref", "what is p165", {"all": ["retaining ring"], "pattern": r"\bcn9\b"}),
    ("part_ref", "p164 - what part, which product", {"all": ["conical valve sleeve"], "pattern": r"\bcn19\b"}),
    ("part_ref", "p181 what is it for", {"all": ["steel ball"], "pattern": r"\bcn10\b"}),
    ("part_ref", "which op on cn7 uses p152", {"all": ["Install spring"]}),
    # refuse (8) - the document cannot answer; no part ID in the question
    ("refuse", "torque spec (N-m) for the apply torque op on cn1?", REFUSE),
    ("refuse", "supplier of the valve housing on cn2", REFUSE),
    ("refuse", "cracking / set pressure of relief valve cn9?", REFUSE),
    ("refuse", "which stn runs cn13 step 5", REFUSE),
    ("refuse", "how many operators on the cn17 line", REFUSE),
    ("refuse", "leak test spec at end of cn19?", REFUSE),
    ("refuse", "steps for cn20", REFUSE),
    ("refuse", "what grease goes on the o-rings for cn11", REFUSE),
]


def main() -> None:
    for cat, q, e in Q:
        if "pattern" in e:
            re.compile(e["pattern"])
        if e.get("refuse"):
            assert not re.search(r"\bp\d+\b", q, re.I), q
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, e in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    counts = {}
    for cat, _, _ in Q:
        counts[cat] = counts.get(cat, 0) + 1
    print(len(Q), counts)


if __name__ == "__main__":
    main()
