"""Write questions.jsonl for the held-out set blind636 (docs/prv1.md, the paper's pressure reducing valve).

Expectations follow docs/prv1.md and what `kb show prv1 --json` stores (times in seconds)."""
import json
from pathlib import Path

P = r"\bprv1\b"
Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# first_last (document order and the After column)
q("first_last", "I'm setting up the first station for the prv1 valve. Which operation does its work instruction start with?",
  all=["Install seat O-ring"])
q("first_last", "Reading down the prv1 table, which operation sits in the very last row?",
  all=["Tighten lock nut"])
q("first_last", "For the pressure reducing valve, what is the name and op number of the operation listed first?",
  all=["Install seat O-ring"], pattern=r"\b10\b")
q("first_last", "Which prv1 operations have nothing in their After column, so an operator could start on them straight away?",
  all=["Install seat O-ring", "Install spring seat", "Install stem O-ring", "Press-fit guide bushing"])
q("first_last", "I want to know where the valve's process ends. Which operations of prv1 are not a prerequisite of any other operation?",
  all=["Press-fit valve seat", "Pre-tighten bonnet", "Apply torque"])
q("first_last", "What is the final operation written in the pressure reducing valve work instruction?",
  all=["Tighten lock nut"])

# product_tools
q("product_tools", "We are kitting the line for the pressure reducing valve. Which tools does the whole prv1 process need?",
  all=["O-ring tool", "pressing tool", "general tool", "thread tightening tool"])
q("product_tools", "Could you list every tool that appears anywhere in the prv1 routing?",
  all=["O-ring tool", "pressing tool", "general tool", "thread tightening tool"])
q("product_tools", "Which tool is used to fit the O-rings on the pressure reducing valve?",
  all=["O-ring tool"])
q("product_tools", "Which tool do I need for the lock nut operation on prv1?",
  all=["thread tightening tool"])
q("product_tools", "Apart from the general tool, which other tools must be at hand to build a prv1?",
  all=["O-ring tool", "pressing tool", "thread tightening tool"])

# product_parts
q("product_parts", "For the stock list I need every part that goes into prv1, with part numbers please.",
  ids=["p201", "p202", "p203", "p204", "p205", "p206", "p207", "p208", "p209", "p210", "p211", "p212"])
q("product_parts", "Which parts are handled in the stem side of the valve, that is operations 80, 90, 100 and 110 of prv1?",
  ids=["p208", "p209", "p210", "p203", "p211"])
q("product_parts", "Which part numbers of the pressure reducing valve show up in more than one operation?",
  ids=["p202", "p203", "p209"])
q("product_parts", "I am preparing the kit for operations 40 and 50 of prv1. Which parts does that kit need, counting both operations?",
  ids=["p205", "p206", "p207"])

# before_after (the After column)
q("before_after", "Before the diaphragm goes on in prv1, which operation has to be finished immediately beforehand?",
  all=["Tighten lock nut"], none=["Install spring seat", "Press-fit valve seat"])
q("before_after", "Which operations must be done right before I can install the spring assembly on the prv1 valve?",
  all=["Install diaphragm", "Install spring seat"], none=["Press-fit valve seat", "Install seat O-ring"])
q("before_after", "Once the spring assembly is installed on prv1, which operations follow directly?",
  all=["Pre-tighten bonnet", "Apply torque"], none=["Press-fit valve seat"])
q("before_after", "I need everything upstream of op 30 done first. Which operations are prerequisites of Install diaphragm, directly or through other steps?",
  all=["Tighten lock nut", "Install stem assembly", "Insert valve stem", "Press-fit guide bushing", "Install stem O-ring"],
  none=["Install seat O-ring", "Press-fit valve seat", "Install spring seat"])
q("before_after", "In the prv1 document, does Apply torque have to wait for Pre-tighten bonnet?",
  yes=False)
q("before_after", "Does the stem O-ring (op 80) have to be fitted before the lock nut is tightened in op 120, even if not directly?",
  yes=True)
q("before_after", "Which prv1 operations depend, directly or indirectly, on pressing in the guide bushing?",
  all=["Install stem assembly", "Tighten lock nut", "Install diaphragm", "Install spring assembly", "Pre-tighten bonnet", "Apply torque"],
  none=["Install seat O-ring", "Press-fit valve seat"])

# times (seconds as stored; total 1135 s)
q("times", "For balancing I need the time of op 90 on the pressure reducing valve. How long is it?",
  pattern=r"\b138\b")
q("times", "How many seconds does pressing the guide bushing into the prv1 valve body take?",
  pattern=r"\b102\b")
q("times", "What is the total assembly time of one prv1 if you add up all its operations?",
  pattern=r"\b1,?135\b|18\s*min\w*\s*(and\s*)?55")
q("times", "Which single operation of prv1 takes the longest, and how long is it?",
  all=["Install stem assembly"], pattern=r"\b147\b")
q("times", "Which is the quickest operation on the pressure reducing valve, and what is its time?",
  all=["Tighten lock nut"], pattern=r"\b58\b")
q("times", "How long does it take to put the O-ring into the groove of the valve seat on prv1?",
  pattern=r"\b124\b")
q("times", "The bonnet is tightened in two operations on prv1. How much time do those two take together?",
  pattern=r"\b145\b")

# counts
q("counts", "How many operations does the prv1 work instruction have?",
  pattern=r"\b(12|twelve)\b")
q("counts", "How many different tools are used across the pressure reducing valve process?",
  pattern=r"\b(4|four)\b")
q("counts", "In how many prv1 operations is the general tool used?",
  pattern=r"\b(5|five)\b")
q("counts", "How many O-rings in total go into one pressure reducing valve?",
  pattern=r"\b(2|two)\b")
q("counts", "How many operations of prv1 can start without any predecessor?",
  pattern=r"\b(4|four)\b")
q("counts", "How many operations on prv1 use the thread tightening tool?",
  pattern=r"\b(3|three)\b")

# products_using (one product in this set)
q("products_using", "Which product in our documents needs the pressing tool?",
  pattern=P)
q("products_using", "Is the O-ring tool used by any product, and if so in which of its operations?",
  pattern=P, all=["Install seat O-ring", "Install stem O-ring"])
q("products_using", "Which products have a guide bushing in them?",
  pattern=P)
q("products_using", "I'm checking where the thread tightening tool is needed. Which products use it?",
  pattern=P)
q("products_using", "Which product is built with part p206?",
  pattern=P)
q("products_using", "Which of our products contain a diaphragm?",
  pattern=P)

# loose_step
q("loose_step", "On prv1, what's the step where the bushing gets pushed into the body called?",
  all=["Press-fit guide bushing"])
q("loose_step", "Which operation on the pressure reducing valve is the one where the stem is pushed into the core?",
  all=["Insert valve stem"])
q("loose_step", "On prv1, which operation brings the bonnet up to its specified torque?",
  all=["Apply torque"])
q("loose_step", "What tool is used on prv1 for the bit where the seat is pressed into the body until it bottoms out?",
  all=["pressing tool"])
q("loose_step", "For the step on prv1 where the O-ring is put on the stem, which parts are involved?",
  ids=["p208", "p209"])
q("loose_step", "The operation where the diaphragm is laid on bead side up: what is it called and what's its op number on prv1?",
  all=["Install diaphragm"], pattern=r"\b30\b")

# part_ref
q("part_ref", "I found p211 in the stores list. What is that part and where is it used?",
  all=["guide bushing"])
q("part_ref", "How many of part p204 are fitted in one prv1?",
  pattern=r"\b(1|one)\b")
q("part_ref", "Which operations handle part p203?",
  all=["Press-fit valve seat", "Press-fit guide bushing", "Install stem assembly"])
q("part_ref", "What is p209, and in which operations does it appear?",
  all=["valve stem", "Install stem O-ring", "Insert valve stem"])
q("part_ref", "In which operation does p212 get fitted?",
  all=["Tighten lock nut"])

# refuse (the documents do not say)
q("refuse", "The torque step only says 'specified torque'. What torque value in newton metres should the bonnet get on prv1?",
  refuse=True)
q("refuse", "What press force should the pressing tool be set to for the prv1 press-fits?",
  refuse=True)
q("refuse", "Which lubricant is recommended for the O-rings of the pressure reducing valve?",
  refuse=True)
q("refuse", "Who supplies the pressure spring for prv1?",
  refuse=True)
q("refuse", "At what test pressure is the finished pressure reducing valve leak tested?",
  refuse=True)
q("refuse", "How many prv1 valves are we expected to build per shift?",
  refuse=True)
q("refuse", "What material are the O-rings on prv1 made of?",
  refuse=True)
q("refuse", "What does one prv1 valve body cost to buy?",
  refuse=True)

out = Path(__file__).with_name("questions.jsonl")
with open(out, "w", encoding="utf-8") as fh:
    for row in Q:
        fh.write(json.dumps(row, ensure_ascii=False) + "\n")
print(len(Q), "questions ->", out)
