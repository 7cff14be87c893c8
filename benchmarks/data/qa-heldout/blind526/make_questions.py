"""Write questions.jsonl for the held-out set blind526 (one product: prv1, from docs/prv1.md).

Expectations follow docs/prv1.md as `kb show prv1 --json` stores it (times in seconds).
Precedence as stored: 10->20, 120->30, 30->50, 40->50, 50->60, 50->70, 80->90, 90->110, 100->110, 110->120.
Starts (no predecessor): ops 10, 40, 80, 100.  Ends (no successor): ops 20, 60, 70.
"""
import json
from pathlib import Path

O10, O20, O30, O40 = "Install seat O-ring", "Press-fit valve seat", "Install diaphragm", "Install spring seat"
O50, O60, O70, O80 = "Install spring assembly", "Pre-tighten bonnet", "Apply torque", "Install stem O-ring"
O90, O100, O110, O120 = "Insert valve stem", "Press-fit guide bushing", "Install stem assembly", "Tighten lock nut"
TOOLS = ["O-ring tool", "pressing tool", "general tool", "thread tightening tool"]
ALL_PARTS = [f"p{n}" for n in range(201, 213)]
PRV = r"\bprv ?1\b"
ONE = r"\b1\b|\bone\b|\bsingle\b"

Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# first_last (6)
q("first_last", "whats the very first op on prv1", all=[O10])
q("first_last", "prv1 - which step do i kick off with", all=[O10])
q("first_last", "on the prv1 which ops have nothing before them, i can just start them", all=[O10, O40, O80, O100])
q("first_last", "which prv1 ops does nothing else come after, the ones that finish it off", all=[O20, O60, O70])
q("first_last", "last line in the prv1 work instruction, what op is it", all=[O120])
q("first_last", "prv1 end steps? the ones no other op is waiting on", all=[O20, O60, O70])

# product_tools (5)
q("product_tools", "what tools do i need to build a prv1", all=TOOLS)
q("product_tools", "list every tool for the pressure reducing vavle", all=TOOLS)
q("product_tools", "tooling for prv1 at my station, all of it pls", all=TOOLS)
q("product_tools", "which tool is used on op 100 of prv1", all=["pressing tool"], none=["O-ring tool", "thread tightening tool"])
q("product_tools", "prv1 op 80 what tool", all=["O-ring tool"], none=["pressing tool", "thread tightening tool"])

# product_parts (4)
q("product_parts", "give me all the part numbers that go into prv1", ids=ALL_PARTS)
q("product_parts", "full parts list for the pressure reducing valve", ids=ALL_PARTS)
q("product_parts", "prv1 op 20, what parts", ids=["p202", "p203"])
q("product_parts", "which parts are used in op 90 on the prv1", ids=["p209", "p210"])

# before_after (7)
q("before_after", "what has to be done right before op 50 on prv1", all=[O30, O40],
  none=[O10, O20, O60, O70])
q("before_after", "everything that must be finsihed before the stem assembly gets installed (prv1)", all=[O80, O90, O100],
  none=[O10, O20, O30, O40, O60, O70, O120])
q("before_after", "after tightening the lock nut on prv1 whats next", all=[O30], none=[O10, O20, O100])
q("before_after", "prv1 what follows op 10", all=[O20], none=[O30, O50, O90, O110, O120])
q("before_after", "can i pre tighten the bonnet before the spring assembly is in? prv1", yes=False)
q("before_after", "all the ops that come after op 110 on prv1, directly or later", all=[O120, O30, O50, O60, O70],
  none=[O10, O20, O40, O80, O100])
q("before_after", "for prv1 what all needs doing before i apply torque, the whole chain", all=[O50, O30, O40, O120, O110, O90, O80, O100],
  none=[O10, O20, O60])

# times (7)
q("times", "how long is op 90 on prv1", pattern=r"\b138\b")
q("times", "prv1 lock nut tightning time?", pattern=r"\b58\b")
q("times", "time for op 110 prv1 in seconds", pattern=r"\b147\b")
q("times", "how many secs to press the valve seat into the body", pattern=r"\b82\b")
q("times", "total assembly time for one prv1, all ops added up", pattern=r"\b1,?135\b|\b18\.9\d* ?min|\b18 ?min(ute)?s?,? (and )?55|\b19 ?min")
q("times", "putting the diaphram on, how long does that take", pattern=r"\b71\b")
q("times", "prv1 pretightening the bonnet how many seconds", pattern=r"\b67\b")

# counts (6)
q("counts", "how many ops in the prv1 process", pattern=r"\b12\b|\btwelve\b")
q("counts", "how many different tools does prv1 need", pattern=r"\b4\b|\bfour\b")
q("counts", "number of distinct part numbers on prv1", pattern=r"\b12\b|\btwelve\b")
q("counts", "how many steps use the general tool on prv1", pattern=r"\b5\b|\bfive\b")
q("counts", "count of ops on prv1 done with the thread tightening tool", pattern=r"\b3\b|\bthree\b")
q("counts", "how many o-rings go in one prv1", pattern=r"\b2\b|\btwo\b")

# products_using (6)
q("products_using", "wich products use the pressing tool", pattern=PRV)
q("products_using", "what product needs the o ring tool", pattern=PRV)
q("products_using", "where is the thread tightening tool used, which product", pattern=PRV)
q("products_using", "which products is p211 in", pattern=PRV)
q("products_using", "what products use a lock nut", pattern=PRV)
q("products_using", "which products have a diaphragm in them", pattern=PRV)

# loose_step (6)
q("loose_step", "the bit where the bushng gets pressed into the body, which op is that", all=[O100])
q("loose_step", "which step puts the o ring onto the stem on prv1", all=[O80], none=[O10])
q("loose_step", "when the diaphragm goes on (bead up), what tool do i use", all=["general tool"],
  none=["O-ring tool", "pressing tool", "thread tightening tool"])
q("loose_step", "the one where the seat gets pushed in till it bottoms, which parts", ids=["p202", "p203"])
q("loose_step", "torquing the bonnet to spec, how long is that", pattern=r"\b78\b")
q("loose_step", "prv1 step where the stem goes into the core", all=[O90])

# part_ref (5)
q("part_ref", "what is p211", all=["guide bushing"])
q("part_ref", "whats p204 for", all=["diaphragm"])
q("part_ref", "which ops use p209", all=[O80, O90], none=[O10, O20, O100, O110])
q("part_ref", "p203 which steps is it in", all=[O20, O100, O110], none=[O10, O80, O90])
q("part_ref", "how many of p212 per valve", pattern=ONE)

# refuse (8)
q("refuse", "what torque value in nm for the bonnet on prv1", refuse=True)
q("refuse", "who supplies the diaphragm for the prv", refuse=True)
q("refuse", "what material is the valve body made of", refuse=True)
q("refuse", "what outlet pressure is the prv1 set to", refuse=True)
q("refuse", "which grease do we put on the o rings", refuse=True)
q("refuse", "press force for pushing in the guide bushing?", refuse=True)
q("refuse", "how long does the leak test take on the prv1", refuse=True)
q("refuse", "first op on the gate valve gv3", refuse=True)

out = Path(__file__).with_name("questions.jsonl")
with open(out, "w", encoding="utf-8") as fh:
    for row in Q:
        fh.write(json.dumps(row, ensure_ascii=False) + "\n")
print(len(Q), "questions ->", out)
