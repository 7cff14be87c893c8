"""Write questions.jsonl for the held-out set blind713 (one document: docs/prv1.md, a copy of kb/prv1.md).

Expectations follow the document as `kb show prv1 --json` stores it: op codes 10-120 are steps 1-12, times in
seconds (total 1135 s), predecessors from the After column (op 30 comes after op 120, so the table order is not
the precedence order: ops 10, 40, 80, 100 have no predecessor; ops 20, 60, 70 have no successor).
"""
import json
from pathlib import Path

ALL_PARTS = [f"p{n}" for n in range(201, 213)]
PRV1 = r"\bprv1\b"

Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (6)
q("first_last", "Which operation opens the prv1 work instruction?", all=["Install seat O-ring"])
q("first_last", "Name the operation listed last in the prv1 operation table.", all=["Tighten lock nut"])
q("first_last", "Which prv1 operations have no predecessor, so an operator can start on them straight away?",
  all=["Install seat O-ring", "Install spring seat", "Install stem O-ring", "Press-fit guide bushing"],
  none=["Press-fit valve seat", "Insert valve stem", "Install diaphragm"])
q("first_last", "Name the prv1 operations that nothing else waits on, i.e. the end points of the precedence.",
  all=["Press-fit valve seat", "Pre-tighten bonnet", "Apply torque"],
  none=["Tighten lock nut", "Install spring assembly"])
q("first_last", "Fill in the blank: the prv1 sheet starts with op 10, called ____.", all=["Install seat O-ring"])
q("first_last", "Can Install spring seat on prv1 be done at the very start, with nothing required before it?",
  yes=True)

# product_tools (5)
TOOLS = ["O-ring tool", "pressing tool", "general tool", "thread tightening tool"]
q("product_tools", "List every tool needed to build a prv1.", all=TOOLS)
q("product_tools", "What tools should be laid out at the station before starting on the pressure reducing valve?",
  all=TOOLS)
q("product_tools", "Which tools appear anywhere in the prv1 instruction?", all=TOOLS)
q("product_tools", "State the tool used when pre-tightening the bonnet on prv1.", all=["thread tightening tool"])
q("product_tools", "Which tool goes with op 20 of prv1?", all=["pressing tool"])

# product_parts (4)
q("product_parts", "List all part numbers that go into prv1.", ids=ALL_PARTS)
q("product_parts", "Give me the complete bill of materials for the pressure reducing valve, with part numbers.",
  ids=ALL_PARTS)
q("product_parts", "Which parts serve as the base (reference) part in at least one prv1 operation?",
  ids=["p202", "p203", "p206", "p209", "p210"])
q("product_parts", "What parts are handled in op 90 of prv1?", ids=["p209", "p210"])

# before_after (7)
q("before_after", "What has to be done directly before Install stem assembly on prv1?",
  all=["Insert valve stem", "Press-fit guide bushing"], none=["Install stem O-ring"])
q("before_after", "Once the spring assembly is installed on prv1, which operations come straight after it?",
  all=["Pre-tighten bonnet", "Apply torque"], none=["Install diaphragm", "Install spring seat"])
q("before_after", "Which operation must be finished immediately before the diaphragm can be installed?",
  all=["Tighten lock nut"], none=["Install stem assembly", "Install spring seat"])
q("before_after", "List every prv1 operation that has to be complete, directly or further back, before Install diaphragm.",
  all=["Tighten lock nut", "Install stem assembly", "Insert valve stem", "Install stem O-ring",
       "Press-fit guide bushing"],
  none=["Install seat O-ring", "Press-fit valve seat", "Install spring seat"])
q("before_after", "What follows Install seat O-ring in the prv1 precedence?", all=["Press-fit valve seat"],
  none=["Install diaphragm"])
q("before_after", "Which operations depend, directly or indirectly, on pressing in the guide bushing?",
  all=["Install stem assembly", "Tighten lock nut", "Install diaphragm", "Install spring assembly",
       "Pre-tighten bonnet", "Apply torque"],
  none=["Install seat O-ring", "Press-fit valve seat", "Install spring seat", "Install stem O-ring",
        "Insert valve stem"])
q("before_after", "According to the prv1 precedence, must Pre-tighten bonnet be finished before Apply torque may start?",
  yes=False)

# times (7)
q("times", "How long does op 90 on prv1 take?", pattern=r"\b138\b")
q("times", "State the time allowed for pressing the guide bushing into the valve body.", pattern=r"\b102\b")
q("times", "What is the total assembly time of one prv1?", pattern=r"\b1[,.]?135\b|\b18[.,]9")
q("times", "How many seconds does tightening the lock nut take?", pattern=r"\b58\b")
q("times", "What's the time for op 110 on the prv1?", pattern=r"\b147\b|\b2[.,]45\b")
q("times", "Fill in: the third operation in the prv1 list takes ___ seconds.", pattern=r"\b71\b")
q("times", "How much time do the two press-fit operations of prv1 add up to?", pattern=r"\b184\b")

# counts (6)
q("counts", "How many operations make up the prv1 assembly?", pattern=r"\b12\b|\btwelve\b")
q("counts", "How many different tools does prv1 need?", pattern=r"\b4\b|\bfour\b")
q("counts", "How many distinct part numbers are there in prv1?", pattern=r"\b12\b|\btwelve\b")
q("counts", "In how many prv1 operations is the general tool used?", pattern=r"\b5\b|\bfive\b")
q("counts", "Count the prv1 operations done with the thread tightening tool.", pattern=r"\b3\b|\bthree\b")
q("counts", "How many prv1 operations have no predecessor at all?", pattern=r"\b4\b|\bfour\b")

# products_using (6)
q("products_using", "Which product uses the O-ring tool?", pattern=PRV1)
q("products_using", "Name the products that need a pressing tool.", pattern=PRV1)
q("products_using", "Which product is the bonnet p207 fitted to?", pattern=PRV1)
q("products_using", "What product has a diaphragm in it?", pattern=PRV1)
q("products_using", "Which products call for the thread tightening tool?", pattern=PRV1)
q("products_using", "Which product does the lock nut go on?", pattern=PRV1)

# loose_step (6)
q("loose_step", "Which step is the one where the seat gets pushed into the body until it bottoms out?",
  all=["Press-fit valve seat"])
q("loose_step", "What's the operation where the bonnet is brought up to its specified torque?", all=["Apply torque"])
q("loose_step", "Name the bit where the diaphragm goes onto the stem assembly, bead up.", all=["Install diaphragm"])
q("loose_step", "What do we call the step where the stem gets pushed into the core?", all=["Insert valve stem"])
q("loose_step", "Which op number is it where the nut is screwed onto the stem and done up?", pattern=r"\b120\b")
q("loose_step", "Which parts are involved when the spring seat is put onto the pressure spring?",
  ids=["p205", "p206"])

# part_ref (5)
q("part_ref", "What is p204 for?", all=["diaphragm"])
q("part_ref", "How many of part p212 go into one prv1?", pattern=r"\b1\b|\bone\b|\bsingle\b")
q("part_ref", "Which operations use p203?",
  all=["Press-fit valve seat", "Press-fit guide bushing", "Install stem assembly"])
q("part_ref", "p209: what part is that, and which operations handle it?",
  all=["valve stem", "Install stem O-ring", "Insert valve stem"])
q("part_ref", "At which operation does p211 get fitted?", all=["Press-fit guide bushing"])

# refuse (8): nothing in the document answers these
for text in [
    "What torque, in newton metres, is the bonnet tightened to?",
    "Who supplies the diaphragm for the pressure reducing valve?",
    "What material is the prv1 valve body made of?",
    "How long does the leak test on prv1 take?",
    "What press force is used when the valve seat is press-fitted?",
    "Which grease goes on the O-rings before fitting?",
    "How many prv1 units are built per shift?",
    "What set pressure is the prv1 pressure spring rated for?",
]:
    q("refuse", text, refuse=True)

out = Path(__file__).with_name("questions.jsonl")
out.write_text("".join(json.dumps(r, ensure_ascii=False) + "\n" for r in Q), encoding="utf-8")
print(len(Q), "questions ->", out)
