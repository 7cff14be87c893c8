"""Write questions.jsonl for the held-out set blind514 (prv1, the paper's pressure reducing valve).

Expectations follow docs/prv1.md as `kb show prv1 --json` stores it (times in seconds)."""
import json
from pathlib import Path

P = r"\bprv1\b"
Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


ALL_TOOLS = ["O-ring tool", "pressing tool", "general tool", "thread tightening tool"]
ALL_PARTS = [f"p{n}" for n in range(201, 213)]

# first_last (document order: op 10 first, op 120 last row; precedence sources 10/40/80/100, sinks 20/60/70)
q("first_last", "According to the prv1 work instruction, which operation is listed first?", all=["Install seat O-ring"])
q("first_last", "Going by the order of the table, what is the last operation written down for prv1?", all=["Tighten lock nut"])
q("first_last", "Which operations of the pressure reducing valve have no predecessor, so they can be started right away?",
  all=["Install seat O-ring", "Install spring seat", "Install stem O-ring", "Press-fit guide bushing"])
q("first_last", "On prv1, which operations have nothing depending on them, i.e. they end the precedence chain?",
  all=["Press-fit valve seat", "Pre-tighten bonnet", "Apply torque"])
q("first_last", "Please confirm: does the prv1 document begin with installing the seat O-ring?", yes=True)
q("first_last", "Is tightening the lock nut an end operation for prv1, with no other operation required after it?", yes=False)

# product_tools
q("product_tools", "Please list all tools required for the assembly of prv1.", all=ALL_TOOLS)
q("product_tools", "What tooling does a station need to build the pressure reducing valve prv1 completely?", all=ALL_TOOLS)
q("product_tools", "Is a pressing tool part of the tool set for prv1?", yes=True)
q("product_tools", "Does the assembly of prv1 call for a soldering iron?", yes=False)
q("product_tools", "Which tool is used in the largest number of prv1 operations?", all=["general tool"])

# product_parts
q("product_parts", "Give me the part numbers of every component that goes into prv1.", ids=ALL_PARTS)
q("product_parts", "What is the complete parts list, by part number, for the pressure reducing valve?", ids=ALL_PARTS)
q("product_parts", "Which O-rings does prv1 use? Part numbers, please.", ids=["p201", "p208"])
q("product_parts", "Which prv1 parts are handled in more than one operation? Please state their part numbers.",
  ids=["p202", "p203", "p209"])

# before_after
q("before_after", "What has to be completed before op 20 on prv1 may start?", all=["Install seat O-ring"],
  none=["Install stem O-ring", "Press-fit guide bushing", "Install spring seat"])
q("before_after", "Which operations immediately precede Install spring assembly on prv1?",
  all=["Install diaphragm", "Install spring seat"], none=["Press-fit valve seat", "Pre-tighten bonnet"])
q("before_after", "Which prv1 operations come directly after the spring assembly has been installed?",
  all=["Pre-tighten bonnet", "Apply torque"], none=["Press-fit valve seat", "Install seat O-ring"])
q("before_after", "Before the diaphragm can be installed on prv1, what must already be done, counting indirect predecessors too?",
  all=["Tighten lock nut", "Install stem assembly", "Insert valve stem", "Install stem O-ring", "Press-fit guide bushing"],
  none=["Install spring seat", "Install seat O-ring", "Press-fit valve seat", "Apply torque"])
q("before_after", "Which prv1 operations lie downstream of pressing in the guide bushing, whether directly or further along?",
  all=["Install stem assembly", "Tighten lock nut", "Install diaphragm", "Install spring assembly", "Pre-tighten bonnet", "Apply torque"],
  none=["Press-fit valve seat", "Install spring seat", "Install seat O-ring", "Insert valve stem"])
q("before_after", "According to the document, does Apply torque on prv1 have to wait for Pre-tighten bonnet?", yes=False)
q("before_after", "Is the stem O-ring required, directly or indirectly, before the spring assembly is installed on prv1?", yes=True)

# times (seconds as stored; total 1135 s)
q("times", "How long does op 90 of prv1 take?", pattern=r"\b138\b")
q("times", "What is the assembly time for pressing the guide bushing into the valve body on prv1?", pattern=r"\b102\b")
q("times", "How much time is allowed for pre-tightening the bonnet on prv1?", pattern=r"\b67\b")
q("times", "What is the total assembly time of prv1, all operations added together?",
  pattern=r"\b1[,.]?135\b|\b18\s*min(ute)?s?\s*(and\s*)?55\b|\b18\.9\d*\s*min")
q("times", "Which prv1 operation has the longest assembly time?", all=["Install stem assembly"])
q("times", "Is the time for installing the seat O-ring on prv1 124 seconds?", yes=True)
q("times", "Does installing the diaphragm on prv1 take 94 seconds?", yes=False)

# counts
q("counts", "How many operations does the prv1 work instruction contain?", pattern=r"\b12\b|\btwelve\b")
q("counts", "How many distinct part numbers are used in prv1?", pattern=r"\b12\b|\btwelve\b")
q("counts", "How many different tools are needed for the pressure reducing valve?", pattern=r"\b4\b|\bfour\b")
q("counts", "In how many prv1 operations is the general tool used?", pattern=r"\b5\b|\bfive\b")
q("counts", "How many O-rings in total go into one prv1?", pattern=r"\b2\b|\btwo\b")
q("counts", "Are there exactly two press-fit operations in the prv1 process?", yes=True)

# products_using
q("products_using", "Which products require the pressing tool?", pattern=P)
q("products_using", "In which product is the O-ring tool used?", pattern=P)
q("products_using", "Which product contains part p211?", pattern=P)
q("products_using", "Which products use a thread tightening tool?", pattern=P)
q("products_using", "Which product is built on a valve body?", pattern=P)
q("products_using", "Where is the diaphragm p204 used - which product?", pattern=P)

# loose_step
q("loose_step", "On prv1, which tool is used for the step where the seat is pushed into the body?", all=["pressing tool"])
q("loose_step", "What is the op number of the prv1 step where the spring seat gets put on the spring?", pattern=r"\b40\b")
q("loose_step", "For prv1, which parts are involved when the stem goes into the valve core?", ids=["p209", "p210"])
q("loose_step", "What is the name of the prv1 operation where the bonnet is brought up to its final torque?", all=["Apply torque"])
q("loose_step", "On prv1, what comes directly before the diaphragm is laid on, bead side up?", all=["Tighten lock nut"],
  none=["Install spring seat", "Press-fit valve seat"])
q("loose_step", "How long does it take to get the O-ring onto the stem on prv1?", pattern=r"\b102\b")

# part_ref
q("part_ref", "What is p206?", all=["pressure spring"])
q("part_ref", "In which operation is part p204 used?", all=["Install diaphragm"])
q("part_ref", "How many of part p212 are needed for one valve?", pattern=r"\b1\b|\bone\b")
q("part_ref", "Which operations make use of p203?", all=["Press-fit valve seat", "Press-fit guide bushing", "Install stem assembly"])
q("part_ref", "p210 - what part is that?", all=["valve core"])

# refuse (nothing in the documents answers these)
q("refuse", "What torque value is specified for the bonnet on prv1?", refuse=True)
q("refuse", "What press-in force is required for the guide bushing on prv1?", refuse=True)
q("refuse", "Which lubricant is applied to the O-rings of prv1?", refuse=True)
q("refuse", "Who is the supplier of the diaphragm for prv1?", refuse=True)
q("refuse", "What does one prv1 valve cost to manufacture?", refuse=True)
q("refuse", "What is the maximum inlet pressure rating of prv1?", refuse=True)
q("refuse", "How long is the leak test on prv1?", refuse=True)
q("refuse", "What is the total assembly time of the check valve cv7?", refuse=True)

out = Path(__file__).with_name("questions.jsonl")
out.write_text("".join(json.dumps(x) + "\n" for x in Q), encoding="utf-8")
print(len(Q), "questions ->", out)
