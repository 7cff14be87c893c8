"""Write questions.jsonl of the blind394 held-out set (run from this folder).

    /path/to/.venv/bin/python make_questions.py

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# ---------------------------------------------------------------- first_last (6)
q("first_last", "I've got a bucket hinge pin set XBP7 on the bench, nothing done yet. What's the first job?",
  pattern=r"clean\w*\s+(both\s+)?(the\s+)?hinge bores")
q("first_last", "xbp7 - which operation closes out the routing?",
  all=["Grease and check play"])
q("first_last", "Starting a fresh HQC6 hydraulic coupler. Where do I begin?",
  pattern=r"load\w*\s+(the\s+)?(coupler\s+)?frame")
q("first_last", "On the mechanical coupler MQC9, what's the last thing that gets done before it's finished?",
  all=["warning decal"])
q("first_last", "For the H-link HLP5, what's step one?",
  pattern=r"fix\w*\s+(the\s+)?H-link")
q("first_last", "What does the HLP5 job end with?",
  all=["Swing test"])

# ---------------------------------------------------------------- product_tools (5)
q("product_tools", "I'm loading the tool cart for an XBP7 pin set job. Which tools will I need altogether?",
  all=["deburring tool", "hydraulic bushing press", "feeler gauge", "seal driver", "pin driver",
       "torque wrench", "grease gun"])
q("product_tools", "Give me every tool used across the HQC6 routing.",
  all=["assembly fixture", "hydraulic bushing press", "mallet", "torque wrench", "latch spring tool",
       "open-end spanner", "hydraulic test bench", "decal roller"])
q("product_tools", "What tooling does the MQC9 mechanical quick coupler call for, start to finish?",
  all=["assembly fixture", "mallet", "spindle wrench", "torque wrench", "pin punch", "grease gun",
       "decal roller"])
q("product_tools", "Heading out to do an H-link HLP5 assembly - list the tools I should bring.",
  all=["link fixture", "seal driver", "alignment bar", "pin driver", "torque wrench", "grease gun",
       "swing test stand"])
q("product_tools", "Does any step of the XBP7 pin set need a spindle wrench?",
  yes=False)

# ---------------------------------------------------------------- product_parts (4)
q("product_parts", "Which part numbers make up a complete XBP7 bucket hinge pin set?",
  ids=["p11920", "p11921", "p11922", "p11923", "p11924", "p11925", "p11926", "p11927"])
q("product_parts", "I need to pull stock for one HQC6 coupler. What parts go into it?",
  ids=["p11928", "p11921", "p11929", "p11930", "p11931", "p11932", "p11933", "p11924", "p11934"])
q("product_parts", "Bill of materials for the MQC9, please - all the parts.",
  ids=["p11935", "p11936", "p11937", "p11926", "p11938", "p11924", "p11934"])
q("product_parts", "What parts are consumed when building an HLP5 H-link?",
  ids=["p11939", "p11927", "p11923", "p11925", "p11926"])

# ---------------------------------------------------------------- before_after (7)
q("before_after", "On XBP7, before the hinge pin can be driven in, what has to be done already? Everything, not just the last step.",
  all=["Clean hinge bores", "Press bushings", "Set shims", "Fit dirt seals"],
  none=["cross bolt", "Screw in grease nipple", "Grease and check play"])
q("before_after", "Working on an XBP7: do the dirt seals have to wait until the bushings are pressed in?",
  yes=False)
q("before_after", "On the HQC6, which operations are waiting directly on the pivot bushings being pressed?",
  all=["safety latch", "grease nipples"],
  none=["Mount locking cylinder", "Connect hoses", "Insert locking wedge"])
q("before_after", "The HQC6 pressure test - which operations does it directly wait on?",
  all=["Fit safety latch", "Connect hoses", "Fit grease nipples"],
  none=["Load frame", "Insert locking wedge"])
q("before_after", "I can't connect the hoses on HQC6 yet. What's the full chain of work that has to be finished first?",
  all=["Mount locking cylinder", "Insert locking wedge", "Load frame"],
  none=["Press pivot bushings", "safety latch", "Fit grease nipples"])
q("before_after", "HLP5: the link pins are in. What are the next operations that follow directly?",
  all=["Fit cross bolts", "Grease link pins"],
  none=["Align link eyes", "Fit dirt seals"])
q("before_after", "MQC9 coupler - which step has to be done right before the safety pin goes in?",
  all=["Lock spindle"],
  none=["Grease jaw guides"])

# ---------------------------------------------------------------- times (7)
q("times", "How long should driving the hinge pin take on XBP7?",
  pattern=r"\b150\b|\b2[.,]5\s*min")
q("times", "What's the total assembly time for one XBP7, all steps added up?",
  pattern=r"\b710\b|\b11\s*min\w*\s*(and\s*)?50")
q("times", "Time allowed for the pressure test on HQC6?",
  pattern=r"\b210\b|\b3[.,]5\s*min")
q("times", "On HQC6, how many seconds are planned for hooking the hoses up?",
  pattern=r"\b95\b")
q("times", "Sum of all operation times for the HQC6 coupler?",
  pattern=r"\b680\b|\b11\s*min\w*\s*(and\s*)?20")
q("times", "What's the duration of step 6 on the HLP5?",
  pattern=r"\b75\b")
q("times", "If I build one HLP5 H-link, how much work time is that in total?",
  pattern=r"\b825\b|\b13\s*min\w*\s*(and\s*)?45")

# ---------------------------------------------------------------- counts (6)
q("counts", "How many steps are in the XBP7 routing?",
  pattern=r"\b8\b|\beight\b")
q("counts", "HQC6 - how many operations does the routing have?",
  pattern=r"\b9\b|\bnine\b")
q("counts", "How many different tools does the MQC9 need?",
  pattern=r"\b7\b|\bseven\b")
q("counts", "How many distinct part numbers are in the HLP5?",
  pattern=r"\b5\b|\bfive\b")
q("counts", "How many shims get stacked into one XBP7 pin set?",
  pattern=r"\b4\b|\bfour\b")
q("counts", "Count the distinct tools on the HQC6 routing for me - how many?",
  pattern=r"\b8\b|\beight\b")

# ---------------------------------------------------------------- products_using (6)
q("products_using", "Our torque wrench is out for calibration. Which products can't be built without it?",
  all=["XBP7", "HQC6", "MQC9", "HLP5"])
q("products_using", "Which of our products need the grease gun?",
  all=["XBP7", "MQC9", "HLP5"], none=["HQC6"])
q("products_using", "The hydraulic bushing press is down. Which products does that hold up?",
  all=["XBP7", "HQC6"], none=["MQC9", "HLP5"])
q("products_using", "We're short on lock nuts p11926 - which products use them?",
  all=["XBP7", "MQC9", "HLP5"], none=["HQC6"])
q("products_using", "Which assemblies take the warning decal p11934?",
  all=["HQC6", "MQC9"], none=["XBP7", "HLP5"])
q("products_using", "Where is hinge pin p11923 used - which products?",
  all=["XBP7", "HLP5"], none=["HQC6", "MQC9"])

# ---------------------------------------------------------------- loose_step (6)
q("loose_step", "On XBP7, what's the step where the spacers get stacked up to take out the end play called?",
  pattern=r"set\w*\s+(the\s+)?shims")
q("loose_step", "Which HQC6 operation is the one where the hydraulic lines get hooked onto the cylinder?",
  pattern=r"connect\w*\s+(the\s+)?(both\s+)?(hydraulic\s+)?hoses")
q("loose_step", "HQC6: when the wedge gets knocked into its guide, what tool is used for that?",
  all=["mallet"])
q("loose_step", "On the MQC9, for the bit where the screw shaft is run through the jaw nut - which tool?",
  all=["spindle wrench"])
q("loose_step", "How long does lining the H-link up with the bucket bosses take on HLP5?",
  pattern=r"\b120\b|\b2\s*min")
q("loose_step", "MQC9: which part goes in at the step where a tab gets bent over?",
  ids=["p11938"])

# ---------------------------------------------------------------- part_ref (5)
q("part_ref", "What is p11936 for?",
  all=["hook jaw"], pattern=r"\bMQC9\b")
q("part_ref", "How many of p11925 go into one HLP5?",
  pattern=r"\b2\b|\btwo\b")
q("part_ref", "Found a bag of p11931 on the shelf - what is it and where is it fitted?",
  all=["cylinder pin"], pattern=r"\bHQC6\b")
q("part_ref", "How many p11924 does a single HQC6 take?",
  pattern=r"\b3\b|\bthree\b")
q("part_ref", "What's p11920?",
  all=["ear plate"])

# ---------------------------------------------------------------- refuse (8)
q("refuse", "What torque should the cross bolt lock nut on the XBP7 be tightened to?", refuse=True)
q("refuse", "How long does it take to assemble one MQC9 start to finish?", refuse=True)
q("refuse", "Which grease grade is specified for the HLP5 link pins?", refuse=True)
q("refuse", "Who supplies the hydraulic hoses for the HQC6?", refuse=True)
q("refuse", "What does a finished HQC6 coupler weigh?", refuse=True)
q("refuse", "How many seconds is the safety pin step on the MQC9 supposed to take?", refuse=True)
q("refuse", "Which shift runs the HQC6 pressure test?", refuse=True)
q("refuse", "In the field, how often should the XBP7 hinge pin be re-greased?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(r["category"] for r in Q)))
