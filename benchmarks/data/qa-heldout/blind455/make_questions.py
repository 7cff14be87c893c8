"""Write questions.jsonl for the held-out set blind455 (written blind, facts from docs/prv1.md and `kb show prv1`)."""
import json
from pathlib import Path

OPS = {  # op code -> operation name, as the document and the KB state them
    10: "Install seat O-ring", 20: "Press-fit valve seat", 30: "Install diaphragm", 40: "Install spring seat",
    50: "Install spring assembly", 60: "Pre-tighten bonnet", 70: "Apply torque", 80: "Install stem O-ring",
    90: "Insert valve stem", 100: "Press-fit guide bushing", 110: "Install stem assembly", 120: "Tighten lock nut",
}
ALL_PARTS = [f"p{n}" for n in range(201, 213)]
PRV1 = r"\bprv1\b"
TOTAL = r"\b1,?135\b|\b18[.,]9\d*\s*min|\b18\s*min(ute)?s?\W+(and\s+)?55\b"

Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (6) -- prv1 has a precedence graph: four operations without predecessors (10, 40, 80, 100),
# three without successors (20, 60, 70); "first"/"last" is asked only in table order or as these sets.
q("first_last", "Going by the order of the table, which operation opens the prv1 work instruction?", all=[OPS[10]])
q("first_last", "What is the last operation listed in the prv1 routing table?", all=[OPS[120]])
q("first_last", "Which prv1 operations have no predecessor at all, so they could be started straight away?",
  all=[OPS[10], OPS[40], OPS[80], OPS[100]])
q("first_last", "Which operations of the pressure reducing valve close out the precedence graph, with no other operation waiting on them?",
  all=[OPS[20], OPS[60], OPS[70]])
q("first_last", "Audit check: is op 120, tightening the lock nut, a final operation in prv1 that nothing else depends on?", yes=False)
q("first_last", "Can Install spring seat be one of the starting operations of prv1, i.e. does it have no predecessor?", yes=True)

# product_tools (5)
q("product_tools", "List all the tools needed to assemble the prv1 valve.",
  all=["O-ring tool", "pressing tool", "general tool", "thread tightening tool"])
q("product_tools", "Is a torque wrench listed among the tools for prv1?", yes=False)
q("product_tools", "Does the prv1 process call for a pressing tool anywhere?", yes=True)
q("product_tools", "Apart from the general tool, which other tools show up on the pressure reducing valve?",
  all=["O-ring tool", "pressing tool", "thread tightening tool"])
q("product_tools", "Which tool gets used in the largest number of prv1 operations?", all=["general tool"])

# product_parts (4)
q("product_parts", "Give me every part number that goes into prv1.", ids=ALL_PARTS)
q("product_parts", "Which O-rings (part numbers) does the prv1 valve use?", ids=["p201", "p208"])
q("product_parts", "Which prv1 parts only ever appear in a base role and are never the part being assembled?",
  ids=["p203", "p206", "p210"])
q("product_parts", "Which part numbers on prv1 are used in more than one operation?", ids=["p202", "p203", "p209"])

# before_after (7) -- edges: 10>20, 80>90, 90>110, 100>110, 110>120, 120>30, 30>50, 40>50, 50>60, 50>70
q("before_after", "What has to be finished directly before op 110 can start on prv1?",
  all=[OPS[90], OPS[100]], none=[OPS[120]])
q("before_after", "By the After column, which operation is waiting directly on the lock nut being tightened?", all=[OPS[30]], none=[OPS[40]])
q("before_after", "Does any prv1 operation have to wait for Apply torque to be done?", yes=False)
q("before_after", "Is the stem O-ring (op 80) needed, directly or through other steps, before the diaphragm can be installed?", yes=True)
q("before_after", "Must Press-fit valve seat be completed before Install spring assembly on prv1?", yes=False)
q("before_after", "Which operations can only start after Install spring assembly is done?", all=[OPS[60], OPS[70]])
q("before_after", "List everything that must be completed, directly or indirectly, before op 50 may begin.",
  all=[OPS[30], OPS[40], OPS[120], OPS[110], OPS[90], OPS[100], OPS[80]], none=[OPS[20]])

# times (7) -- seconds as the KB stores them; total 1135 s
q("times", "How long does op 90 take on prv1?", pattern=r"\b138\b")
q("times", "What assembly time is given for pressing the guide bushing in?", pattern=r"\b102\b")
q("times", "What is the total assembly time of prv1 if you add up all twelve operations?", pattern=TOTAL)
q("times", "Is the pre-tightening of the bonnet specified at more than 60 seconds?", yes=True)
q("times", "Ops 60 and 70 both work on the bonnet thread. What is their combined time?", pattern=r"\b145\b")
q("times", "Which single operation on the pressure reducing valve takes the longest?", all=[OPS[110]])
q("times", "How many seconds are budgeted for fitting the O-ring into the valve seat groove?", pattern=r"\b124\b")

# counts (6)
q("counts", "How many operations does the prv1 work instruction contain?", pattern=r"\b(12|twelve)\b")
q("counts", "How many distinct tools are used across prv1?", pattern=r"\b(4|four)\b")
q("counts", "Count the different part numbers in the prv1 bill of materials, please.", pattern=r"\b(12|twelve)\b")
q("counts", "In how many prv1 operations is the general tool used?", pattern=r"\b(5|five)\b")
q("counts", "Number of steps on prv1 that use the thread tightening tool?", pattern=r"\b(3|three)\b")
q("counts", "How many O-rings go into one prv1 valve in total?", pattern=r"\b(2|two)\b")

# products_using (6) -- one product in the set
q("products_using", "Which product uses the pressing tool?", pattern=PRV1)
q("products_using", "What products need part p212?", pattern=PRV1)
q("products_using", "Which assemblies call for a thread tightening tool?", pattern=PRV1)
q("products_using", "Which product has a diaphragm in it?", pattern=PRV1)
q("products_using", "Name the product where the valve core p210 gets installed.", pattern=PRV1)
q("products_using", "On which products is the O-ring tool used?", pattern=PRV1)

# loose_step (6)
q("loose_step", "Which step is the one where the bushing gets pushed into the body?",
  pattern=r"press-fit guide bushing|\b100\b")
q("loose_step", "What tool do I need for the bit where the stem is slid into the core?", all=["general tool"])
q("loose_step", "How long is the step where the bonnet is brought up to its final torque?", pattern=r"\b78\b")
q("loose_step", "Which parts are handled when the seal ring goes onto the stem?", ids=["p208", "p209"])
q("loose_step", "What has to be done before the step where the nut is screwed onto the stem?", all=[OPS[110]])
q("loose_step", "On prv1, which op number is the one where the seat is pressed into the valve body until it bottoms?",
  pattern=r"\b20\b|press-fit valve seat")

# part_ref (5)
q("part_ref", "What is p211 for?", all=["guide bushing"])
q("part_ref", "How many of part p207 does one prv1 need?", pattern=r"\b(1|one|a single)\b")
q("part_ref", "In which operations is p203 used?", all=[OPS[20], OPS[100], OPS[110]])
q("part_ref", "Is p206 the pressure spring?", yes=True)
q("part_ref", "Which step uses p210, and in what role?", all=[OPS[90], "base"])

# refuse (8) -- not stated in the document; no part ID in these questions
q("refuse", "What torque value, in Nm, is the bonnet tightened to?", refuse=True)
q("refuse", "Who supplies the diaphragm for the pressure reducing valve?", refuse=True)
q("refuse", "Which grease or lubricant is put on the O-rings before fitting?", refuse=True)
q("refuse", "What outlet pressure range is the prv1 valve rated for?", refuse=True)
q("refuse", "What material is the valve body made from?", refuse=True)
q("refuse", "What does one lock nut cost?", refuse=True)
q("refuse", "What press force is used when the valve seat is press-fitted?", refuse=True)
q("refuse", "Which leak test is run on the finished prv1, and at what test pressure?", refuse=True)

out = Path(__file__).with_name("questions.jsonl")
out.write_text("".join(json.dumps(r) + "\n" for r in Q), encoding="utf-8")
if __name__ == "__main__":
    from collections import Counter
    print(len(Q), dict(Counter(r["category"] for r in Q)))
