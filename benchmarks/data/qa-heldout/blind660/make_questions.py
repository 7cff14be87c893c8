"""Write questions.jsonl for held-out set blind660 (docs/data_valve.txt, products cn1-cn19).

Expectations follow the document and what `kb show cnN --json` stores: steps in document order
(precedence is the linear chain 1->2->...), no times anywhere (time questions are refusals)."""
import json
from pathlib import Path

ALL = [f"cn{i}" for i in range(1, 20)]


def prods(yes):
    """Whole-word pattern: every product in `yes` named, no other cnN named (cn1 must not match cn13)."""
    pos = "".join(rf"(?=.*\b{p}\b)" for p in yes)
    neg = "".join(rf"(?!.*\b{p}\b)" for p in ALL if p not in yes)
    return "(?s)^" + pos + neg


def num(n):
    return rf"\b{n}\b"


Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# first_last (6)
q("first_last", "what do i start with on cn10?", all=["O-ring"], none=["set screw", "steel ball"])
q("first_last", "Last thing we do to a cn9?", all=["lock nut"])
q("first_last", "cn14 - which job comes first", all=["spring"], none=["steel ball", "pin"])
q("first_last", "how does cn8 end, what's the final op", all=["valve seat"], none=["O-ring"])
q("first_last", "whats step one for the cn3 valve", all=["steel ball"], none=["O-ring"])
q("first_last", "On cn18 what do you finish off with?", all=["torque"], none=["plug", "conical valve core"])

# product_tools (5)
q("product_tools", "what tools do i need to build cn1",
  all=["O-ring tool", "O-ring installation tool", "general tool", "thread tightening tool"], none=["pressing tool"])
q("product_tools", "tools for cn5?",
  all=["general tool", "pressing tool", "O-ring installation tool"], none=["thread tightening tool", "O-ring tool"])
q("product_tools", "Which tools get used on the cn12 check valve",
  all=["O-ring tool", "general tool", "thread tool"], none=["thread tightening tool", "pressing tool", "installation tool"])
q("product_tools", "list every tool for cn18 please",
  all=["O-ring tool", "general tool", "thread tightening tool"], none=["pressing tool", "installation tool"])
q("product_tools", "what kit do i grab for the cn10 relief valve",
  all=["O-ring installation tool", "pressing tool", "general tool", "thread tightening tool"], none=["O-ring tool", "thread tool"])

# product_parts (4)
q("product_parts", "what parts go into cn5", ids=["p118", "p122", "p116", "p120", "p178"])
q("product_parts", "Give me the parts list for cn7", ids=["p93", "p152", "p147", "p129", "p101"])
q("product_parts", "which parts does cn18 take?", ids=["p94", "p148", "p92", "p95", "p100", "p146"])
q("product_parts", "all the bits needed for a cn19", ids=["p174", "p126", "p180", "p163", "p173", "p164"])

# before_after (7), document order is the only order the KB stores
q("before_after", "on cn10 what comes right after the torque step?", all=["adjusting pin"], none=["Component assembly", "set screw"])
q("before_after", "cn9: what do I do just before fitting the lock nut", all=["adjusting screw seat"], none=["Component assembly", "retaining ring"])
q("before_after", "after pressing the threaded plug in on cn5, what's next?", all=["O-ring"], none=["Install valve seat", "Install valve core"])
q("before_after", "cn14, everything that has to be done before the pin goes in",
  all=["spring", "steel ball", "valve body"])
q("before_after", "once the valve core is in on cn7, what steps are left?",
  all=["valve seat", "valve sleeve"], none=["O-ring", "Install spring"])
q("before_after", "cn18 - what follows putting the conical valve core in", all=["plug"], none=["O-ring"])
q("before_after", "does the spring seat go in before the plug on cn16?", yes=True)

# times (7): the document gives no times at all
q("times", "how long does the set screw step take on cn10?", refuse=True)
q("times", "total build time for a cn9?", refuse=True)
q("times", "How many minutes to assemble cn1", refuse=True)
q("times", "what's the time for step 3 on cn5", refuse=True)
q("times", "how long is the torque-up on cn18", refuse=True)
q("times", "cn14 cycle time?", refuse=True)
q("times", "how many seconds does fitting the first o-ring take on cn19", refuse=True)

# counts (6)
q("counts", "how many steps in cn10", pattern=num(12))
q("counts", "cn9 has how many operations?", pattern=num(10) + r"|\bten\b")
q("counts", "how many steps is cn14", pattern=num(4) + r"|\bfour\b")
q("counts", "number of different tools used on cn10?", pattern=num(4) + r"|\bfour\b")
q("counts", "how many o-rings go on a cn18", pattern=num(3) + r"|\bthree\b")
q("counts", "how many parts in cn5", pattern=num(5) + r"|\bfive\b")

# products_using (6)
q("products_using", "which valves use the pressing tool", pattern=prods(["cn5", "cn6", "cn7", "cn8", "cn10", "cn14", "cn15"]))
q("products_using", "which valves get plug p110", pattern=prods(["cn2", "cn17"]))
q("products_using", "where is p175 used?", pattern=prods(["cn1", "cn9", "cn11", "cn12", "cn13", "cn16"]))
q("products_using", "which products have conical spring p122 in them", pattern=prods(["cn5", "cn8"]))
q("products_using", "what valves take O-ring p172", pattern=prods(["cn2", "cn16", "cn17"]))
q("products_using", "which product has a retaining ring", pattern=prods(["cn9"]))

# loose_step (6): a step found by loose words for its operation
q("loose_step", "on cn10 which step is where we torque it to 3-5 Nm", pattern=num(8), all=["torque"])
q("loose_step", "cn9, at what step does the circlip thing go on", pattern=num(4), all=["retaining ring"])
q("loose_step", "when do the two grub screws go into the plug on cn10, which step", pattern=num(12), all=["set screw"])
q("loose_step", "cn5 - which step squeezes the threaded plug into place", pattern=num(3), all=["threaded plug"])
q("loose_step", "what tool for knocking the pin into the valve body on cn14?", all=["pressing tool"], none=["general tool"])
q("loose_step", "on cn10 what step screws the connecting rod into the core", pattern=num(7), all=["connecting rod"])

# part_ref (5): a part asked about by number
q("part_ref", "what is p165 for", all=["retaining ring"], pattern=r"\bcn9\b")
q("part_ref", "how many p157 do i need", pattern=num(2) + r"|\btwo\b")
q("part_ref", "p181 - what is it and where does it go", all=["steel ball"], pattern=r"\bcn10\b")
q("part_ref", "what's p100", all=["conical valve core"], pattern=r"\bcn18\b")
q("part_ref", "which step uses p130?", all=["threaded plug"], pattern=r"\bcn8\b")

# refuse (8): the document does not answer these (no part ID in any of them)
q("refuse", "what torque value for the apply torque step on cn1?", refuse=True)
q("refuse", "what colour are the O-rings on cn2", refuse=True)
q("refuse", "who's the supplier for the springs on cn13", refuse=True)
q("refuse", "what grease do I put on the o-rings for cn16?", refuse=True)
q("refuse", "what's the cracking pressure of the cn9 relief valve", refuse=True)
q("refuse", "what material is the valve body on cn15 made of", refuse=True)
q("refuse", "how many cn12 do we build per shift", refuse=True)
q("refuse", "first step for cn20?", refuse=True)

out = Path(__file__).with_name("questions.jsonl")
out.write_text("".join(json.dumps(r) + "\n" for r in Q))
if __name__ == "__main__":
    from collections import Counter
    print(len(Q), Counter(r["category"] for r in Q))
