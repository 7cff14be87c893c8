"""Write questions.jsonl for held-out set blind121 (written blind, on docs/prv1.md only)."""
import json
from pathlib import Path

N = {
    10: "Install seat O-ring", 20: "Press-fit valve seat", 30: "Install diaphragm", 40: "Install spring seat",
    50: "Install spring assembly", 60: "Pre-tighten bonnet", 70: "Apply torque", 80: "Install stem O-ring",
    90: "Insert valve stem", 100: "Press-fit guide bushing", 110: "Install stem assembly", 120: "Tighten lock nut",
}
TIME = {10: 124, 20: 82, 30: 71, 40: 94, 50: 72, 60: 67, 70: 78, 80: 102, 90: 138, 100: 102, 110: 147, 120: 58}
AFTER = {20: [10], 30: [120], 50: [30, 40], 60: [50], 70: [50], 90: [80], 110: [90, 100], 120: [110]}
TOOLS = ["O-ring tool", "pressing tool", "general tool", "thread tightening tool"]
ALL_PARTS = [f"p{n}" for n in range(201, 213)]
assert sum(TIME.values()) == 1135


def ancestors(op):
    out = set()
    for p in AFTER.get(op, []):
        out |= {p} | ancestors(p)
    return out


def descendants(op):
    return {o for o in N if op in ancestors(o)}


def names(ops):
    return [N[o] for o in sorted(ops)]


assert ancestors(60) == {50, 30, 40, 120, 110, 90, 100, 80}
assert descendants(80) == {90, 110, 120, 30, 50, 60, 70}

Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# first_last (document order for "first"/"last listed"; precedence for sources / end points)
q("first_last", "What's the first operation listed for the prv1 pressure reducing valve?", all=[N[10]])
q("first_last", "prv1 - which step opens the work instruction?", all=[N[10]])
q("first_last", "Which operation is at the bottom of the prv1 table, the one with the highest op number?", all=[N[120]])
q("first_last", "what's the last op written down in the prv1 routing", all=[N[120]])
q("first_last", "Which prv1 operations have no predecessor at all, so they could be started straight away?",
  all=names([10, 40, 80, 100]), none=[N[20], N[30], N[110], N[120]])
q("first_last", "On prv1, which operations have nothing that has to come after them - the end points of the precedence?",
  all=names([20, 60, 70]), none=[N[80], N[100], N[40]])

# product_tools
q("product_tools", "Which tools do I need to build a prv1?", all=TOOLS)
q("product_tools", "Give me the complete tool list for the pressure reducing valve.", all=TOOLS)
q("product_tools", "What tool is used to press the guide bushing in on prv1?", all=["pressing tool"],
  none=["O-ring tool", "thread tightening tool"])
q("product_tools", "For the bonnet tightening on prv1, ops 60 and 70, what tool do they call for?",
  all=["thread tightening tool"], none=["pressing tool", "O-ring tool"])
q("product_tools", "Which tools are needed across ops 80 to 110 on prv1?",
  all=["O-ring tool", "general tool", "pressing tool"], none=["thread tightening tool"])

# product_parts
q("product_parts", "List every part number that goes into prv1.", ids=ALL_PARTS)
q("product_parts", "What's the full bill of materials for the prv1 valve, with part numbers?", ids=ALL_PARTS)
q("product_parts", "Which parts get handled in the two O-ring operations on prv1?", ids=["p201", "p202", "p208", "p209"])
q("product_parts", "what parts are involved in the press-fit operations of prv1", ids=["p202", "p203", "p211"])

# before_after
q("before_after", "On prv1, which operation has to be done immediately before the diaphragm goes in?",
  all=[N[120]], none=[N[10], N[20], N[40], N[60], N[70]])
q("before_after", "Everything that must be finished, all the way back, before op 60 on prv1 can start?",
  all=names(ancestors(60)), none=[N[10], N[20], N[70]])
q("before_after", "Once the spring assembly is on the prv1, what comes directly after it?",
  all=[N[60], N[70]], none=[N[10], N[20], N[80], N[100]])
q("before_after", "Which prv1 steps depend, directly or indirectly, on fitting the O-ring onto the valve stem?",
  all=names(descendants(80)), none=[N[10], N[20], N[40], N[100]])
q("before_after", "Does the lock nut have to be tightened before the diaphragm is installed on prv1?", yes=True)
q("before_after", "Does prv1 require the seat O-ring to be fitted before the guide bushing is pressed in?", yes=False)
q("before_after", "Must the valve stem be inserted before the spring assembly goes on (prv1)?", yes=True)

# times (seconds as stored; minute forms accepted where natural)
q("times", "How long does tightening the lock nut take on prv1?", pattern=r"\b58\b")
q("times", "time for op 90 on prv1?", pattern=r"\b138\b|2\s*min\w*\s*(and\s*)?18\s*s|\b2\.3\s*min")
q("times", "What's the standard time for seating the spring seat on the prv1?", pattern=r"\b94\b")
q("times", "prv1: the two press-fit jobs added together, how many seconds is that?",
  pattern=r"\b184\b|3\s*min\w*\s*(and\s*)?4\s*s")
q("times", "If I add up the seat O-ring and the stem O-ring steps, what's the combined time on prv1?",
  pattern=r"\b226\b|3\s*min\w*\s*(and\s*)?46\s*s")
q("times", "Total assembly time for one prv1?", pattern=r"\b1,?135\b|18\s*min\w*\s*(and\s*)?55|\b18\.9\d*\s*min")
q("times", "Which operation on prv1 takes the longest, and how long is it?", all=[N[110]], pattern=r"\b147\b")

# counts
q("counts", "How many operations make up the prv1 process?", pattern=r"\b12\b|\btwelve\b")
q("counts", "how many different tools does prv1 use", pattern=r"\b4\b|\bfour\b")
q("counts", "How many distinct part numbers are there on the prv1?", pattern=r"\b12\b|\btwelve\b")
q("counts", "On how many of the prv1 steps is the general tool used?", pattern=r"\b5\b|\bfive\b")
q("counts", "How many O-rings does one prv1 take?", pattern=r"\b2\b|\btwo\b")
q("counts", "Number of prv1 operations done with the thread tightening tool?", pattern=r"\b3\b|\bthree\b")

# products_using
q("products_using", "Which products use the pressing tool?", pattern=r"\bprv1\b")
q("products_using", "Where is the O-ring tool needed - which product?", pattern=r"\bprv1\b")
q("products_using", "what products call for a thread tightening tool", pattern=r"\bprv1\b")
q("products_using", "Which product has a diaphragm in it?", pattern=r"\bprv1\b")
q("products_using", "Which products is p211 used in?", pattern=r"\bprv1\b")
q("products_using", "Is a lock nut used in any of our products? Which one?", pattern=r"\bprv1\b")

# loose_step
q("loose_step", "On prv1, which step is the one where the O-ring goes onto the stem?", all=[N[80]], none=[N[10]])
q("loose_step", "prv1 - what's the operation where the seat gets pushed into the body till it bottoms out?", all=[N[20]])
q("loose_step", "The bit where the bonnet is brought up to the specified torque on prv1 - which op is that and how long does it take?",
  all=[N[70]], pattern=r"\b78\b")
q("loose_step", "How long does it take on the prv1 to lay the diaphragm on, bead side up?", pattern=r"\b71\b")
q("loose_step", "Which tool do they use when the nut gets screwed onto the stem and tightened, on prv1?",
  all=["thread tightening tool"], none=["pressing tool", "O-ring tool"])
q("loose_step", "What op number is the step on prv1 where the stem assembly is pushed through the bushing into the body?",
  all=[N[110]], pattern=r"\b110\b")

# part_ref
q("part_ref", "What is p204 on the prv1?", all=["diaphragm"])
q("part_ref", "Which operation uses p211?", all=[N[100]])
q("part_ref", "where does p209 show up in the prv1 process", all=[N[80], N[90]])
q("part_ref", "How many of p212 go into one prv1?", pattern=r"\b1\b|\bone\b|\bsingle\b")
q("part_ref", "What is part p207, and in which step is it fitted?", all=["bonnet", N[50]])

# refuse (nothing in the document answers these; no part IDs in the questions)
q("refuse", "What torque value is the bonnet tightened to on prv1?", refuse=True)
q("refuse", "What press force is used when the valve seat is pressed into the body?", refuse=True)
q("refuse", "Which grease or lubricant goes on the prv1 O-rings?", refuse=True)
q("refuse", "How long does the leak test on the prv1 take?", refuse=True)
q("refuse", "What's the outlet pressure setting range of the prv1?", refuse=True)
q("refuse", "Who supplies the diaphragm for prv1?", refuse=True)
q("refuse", "How long does op 130 take on prv1?", refuse=True)
q("refuse", "What's the total assembly time of prv2?", refuse=True)

assert len(Q) == 60
out = Path(__file__).with_name("questions.jsonl")
out.write_text("".join(json.dumps(r, ensure_ascii=False) + "\n" for r in Q), encoding="utf-8")
print(len(Q), "questions ->", out)
