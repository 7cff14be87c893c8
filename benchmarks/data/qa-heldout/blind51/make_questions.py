"""Write questions.jsonl of the blind51 held-out set (run from this folder).

Expectations follow docs/ as `kb show` prints them (times in seconds as stored). Rules: HELDOUT_RULES
in assemplanner/bench/qa.py.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

SDC4_PARTS = [f"p54{n:02d}" for n in range(1, 10)]
PTG8_PARTS = [f"p54{n}" for n in range(21, 30)] + ["p5404"]
DBH5_PARTS = [f"p54{n}" for n in range(41, 48)]
TNH6_PARTS = [f"p54{n}" for n in range(61, 67)] + ["p5404"]


def q(category, question, **expect):
    return {"category": category, "question": question, "expect": expect}


Q = [
    # first_last (6)
    q("first_last", "SDC4: which op do we start with?", all=["Mount coulter arm"]),
    q("first_last", "last thing done on the PTO gearbox PTG8 before it leaves the line?", all=["Run-in test"]),
    q("first_last", "DBH5 - what's the opening step", all=["Clamp drawbar beam"]),
    q("first_last", "name the final operation for TNH6", all=["Preload check"]),
    q("first_last", "ptg8: first job on the line, please", all=["Load gearbox housing"]),
    q("first_last", "What wraps up the swivel drawbar routing?", all=["Load test"]),
    # product_tools (5)
    q("product_tools", "list every tool SDC4 needs",
      all=["arm fixture", "bearing press", "torque wrench", "impact wrench", "spring hook", "depth gauge"]),
    q("product_tools", "PTG8: planning the tool trolley, what tools does the gearbox take?",
      all=["assembly fixture", "bearing press", "shaft lifter", "dial gauge", "torque wrench", "oil dispenser",
           "gearbox test bench"]),
    q("product_tools", "give me the tools for the drawbar DBH5",
      all=["assembly fixture", "bearing press", "soft-face hammer", "torque wrench", "pin pliers", "grease gun",
           "pull tester"]),
    q("product_tools", "TNH6 tooling - all of it",
      all=["tine fixture", "spring hook", "torque wrench", "rivet press", "clip pliers", "spring force gauge"]),
    q("product_tools", "PTG8: do we need an impact wrench for it at all?", yes=False),
    # product_parts (4)
    q("product_parts", "SDC4: give me the full parts list", ids=SDC4_PARTS),
    q("product_parts", "kitting the PTO gearbox - which part numbers go in it?", ids=PTG8_PARTS),
    q("product_parts", "DBH5 parts?", ids=DBH5_PARTS),
    q("product_parts", "Need the bill of parts for the spring tine holder TNH6.", ids=TNH6_PARTS),
    # before_after (7)
    q("before_after", "SDC4: which ops feed directly into mounting the scraper blade?",
      all=["Fit coulter disc", "Attach press spring"],
      none=["Press bearing bushes", "Install depth wheel", "Depth check"]),
    q("before_after", "PTG8: everything that has to be finished before the backlash gets shimmed",
      all=["Load gearbox housing", "Press input bearing", "Insert input shaft", "Install output shaft"],
      none=["Fit cover", "Fill oil", "Run-in test"]),
    q("before_after", "DBH5 once the swivel bush is pressed in, what comes next?",
      all=["Insert pivot pin"], none=["Fit drawbar eye", "Load test"]),
    q("before_after", "Does the drawbar eye on DBH5 have to wait for the pivot pin to go in?", yes=False),
    q("before_after", "TNH6: what's done just before the safety clip goes on?",
      all=["Attach wear point"], none=["Preload check", "Mount clamp bracket"]),
    q("before_after", "SDC4 - can the depth wheel go on before the bearing bushes are pressed?", yes=True),
    q("before_after", "PTG8 op 60, what follows it (all the way to the end)?",
      all=["Fill oil", "Run-in test"], none=["Shim backlash", "Load gearbox housing", "Insert input shaft"]),
    # times (7)
    q("times", "SDC4: how long is the disc fitting?", pattern=r"\b90\b|\b1[.,]5\s*min"),
    q("times", "total time for PTG8?", pattern=r"\b495\b"),
    q("times", "TNH6 step 4 time", pattern=r"\b50\b"),
    q("times", "how many seconds does the run-in on the gearbox PTG8 take", pattern=r"\b120\b|\b2\s*min"),
    q("times", "TNH6: add up all the step times for me", pattern=r"\b275\b"),
    q("times", "whole SDC4 coulter, how long start to finish if done one step after another?",
      pattern=r"\b420\b|\b7\s*min"),
    q("times", "PTG8 op 50 duration?", pattern=r"\b90\b"),
    # counts (6)
    q("counts", "How many steps in SDC4?", pattern=r"\b7\b|\bseven\b"),
    q("counts", "PTG8: number of operations on the routing", pattern=r"\b8\b|\beight\b"),
    q("counts", "how many different tools does DBH5 use", pattern=r"\b7\b|\bseven\b"),
    q("counts", "count the distinct tools on the coulter SDC4", pattern=r"\b6\b|\bsix\b"),
    q("counts", "how many part numbers are listed for TNH6", pattern=r"\b7\b|\bseven\b"),
    q("counts", "DBH5: how many M16 bolts hold the drawbar eye?", pattern=r"\b4\b|\bfour\b"),
    # products_using (6)
    q("products_using", "which products need the bearing press", all=["SDC4", "PTG8", "DBH5"], none=["TNH6"]),
    q("products_using", "torque wrench - where is it used? which products", all=["SDC4", "PTG8", "DBH5", "TNH6"]),
    q("products_using", "who uses the spring hook?", all=["SDC4", "TNH6"], none=["PTG8", "DBH5"]),
    q("products_using", "list the products that take p5404", all=["SDC4", "PTG8", "TNH6"], none=["DBH5"]),
    q("products_using", "assembly fixture: which products is it on?", all=["PTG8", "DBH5"], none=["SDC4", "TNH6"]),
    q("products_using", "which product needs a grease gun", all=["DBH5"], none=["SDC4", "PTG8", "TNH6"]),
    # loose_step (6)
    q("loose_step", "SDC4: the step where the spring gets hooked between the arm and the wheel bracket, which one is it?",
      all=["Attach press spring"]),
    q("loose_step", "PTG8: when the gear oil goes in, what tool do we use?", all=["oil dispenser"]),
    q("loose_step", "DBH5: the bit where grease is pumped into the bush - which parts are used?", ids=["p5447"]),
    q("loose_step", "TNH6 which tool for riveting the tip on?", all=["rivet press"]),
    q("loose_step", "SDC4 checking disc run-out on the gauge plate, how long does that take", pattern=r"\b120\b|\b2\s*min"),
    q("loose_step", "PTG8: setting the gear backlash, which parts are used there", ids=["p5426"]),
    # part_ref (5)
    q("part_ref", "what is p5462 for?", all=["spring tine"]),
    q("part_ref", "how many of p5404 go into PTG8?", pattern=r"\b8\b|\beight\b"),
    q("part_ref", "p5426 - which product and which step?", all=["PTG8", "Shim backlash"]),
    q("part_ref", "SDC4: qty of p5402?", pattern=r"\b2\b|\btwo\b"),
    q("part_ref", "where does p5446 get fitted", all=["Secure pivot pin"]),
    # refuse (8)
    q("refuse", "how long does DBH5 take in total?", refuse=True),
    q("refuse", "SDC4: what torque do the hub bolts get?", refuse=True),
    q("refuse", "PTG8: which oil grade goes in the gearbox?", refuse=True),
    q("refuse", "who supplies the spring tine for TNH6?", refuse=True),
    q("refuse", "DBH5 - what is the rated drawbar load in kN for the load test?", refuse=True),
    q("refuse", "what does one TNH6 holder cost us?", refuse=True),
    q("refuse", "Which shift runs the SDC4 coulter line?", refuse=True),
    q("refuse", "how many operators staff the PTG8 line?", refuse=True),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for row in Q:
            f.write(json.dumps(row, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(r["category"] for r in Q)))
