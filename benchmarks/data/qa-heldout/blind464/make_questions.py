"""Write questions.jsonl of the blind464 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*words: str) -> str:
    """A pattern that needs every alternative group somewhere in the answer (any order)."""
    return "(?s)" + "".join(f"(?=.*(?:{w}))" for w in words)


Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# first_last
q("first_last", "What's the very first job on the TJW5 jack wheel?", all=["Clamp outer tube"])
q("first_last", "Which operation closes out the CRH8 crank handle routing?", all=["Check socket fit"])
q("first_last", "Last thing done on FCH6 before it leaves the bench?", all=["Fold test"])
q("first_last", "How does assembly of the twin jack wheel TWJ3 get started?", all=["Clamp twin fork"])
q("first_last", "For TJW5 and TWJ3, what's the final operation on each of them?", all=["Stroke test", "Spin check"])
q("first_last", "What do the operators begin with on the folding crank handle, and what on CRH8?",
  all=["Clamp folding arm", "Clamp crank arm"])

# product_tools
q("product_tools", "List every tool the TJW5 build needs.",
  all=["bench vice", "spindle wrench", "bearing press", "rubber mallet", "torque wrench", "pin punch", "stroke test rig"])
q("product_tools", "what tooling has to be at the station for crank handle CRH8",
  all=["handle fixture", "arbor press", "riveting machine", "pin punch", "spindle gauge"])
q("product_tools", "Tools for FCH6?",
  all=["handle fixture", "arbor press", "spring pliers", "pin punch", "riveting machine", "latch gauge"])
q("product_tools", "Which tools go into putting the twin jack wheel together?",
  all=["fork fixture", "bearing press", "rubber mallet", "torque wrench", "dial gauge"])
q("product_tools", "Which tools do CRH8 and FCH6 have in common?",
  all=["handle fixture", "arbor press", "riveting machine", "pin punch"],
  none=["spindle gauge", "spring pliers", "latch gauge"])

# product_parts
q("product_parts", "Give me the full parts list for TJW5 with part numbers.",
  ids=["p13080", "p13081", "p13082", "p13083", "p13084", "p13085", "p13086", "p13087", "p13088", "p13089"])
q("product_parts", "Which part numbers get used up building one CRH8?",
  ids=["p13090", "p13091", "p13092", "p13093", "p13089"])
q("product_parts", "what parts go into the twin jack wheel",
  ids=["p13098", "p13083", "p13084", "p13099", "p13086", "p13087"])
q("product_parts", "Which part numbers show up in both the TJW5 and the TWJ3 bill of materials?",
  ids=["p13083", "p13084", "p13086", "p13087"])

# before_after
q("before_after", "On TJW5, what has to be finished before the fork can be bolted to the tube?",
  all=["Insert spindle", "Mount wheel in fork"], none=["Fit winding handle", "Stroke test"])
q("before_after", "What comes right after Press drive socket on CRH8?",
  all=["Pin drive socket"], none=["Fit grip sleeve", "Rivet grip pin"])
q("before_after", "Does fitting the spacer tube on TWJ3 have to wait until the wheel bearings are pressed?",
  yes=False)
q("before_after", "Everything that must be done before the stroke test on TJW5, all the way back to the start?",
  all=["Clamp outer tube", "Insert spindle", "Press wheel bearings", "Mount wheel in fork", "Bolt fork to tube",
       "Fit winding handle"])
q("before_after", "FCH6: which step follows Insert detent spring?",
  all=["Pin hinge"], none=["Fit hinge knuckle", "Clamp folding arm"])
q("before_after", "Before op 60 on the crank handle CRH8 can start, what needs to be complete?",
  all=["Rivet grip pin", "Pin drive socket"])
q("before_after", "On the twin jack wheel, what's the next operation once the wheels are mounted?",
  all=["Bolt mounting plate"], none=["Fit spacer tube", "Clamp twin fork", "Press wheel bearings"])

# times
q("times", "How long does step 5 on TJW5 take?", pattern=r"\b90\b|\b1[.,]5\s*min")
q("times", "Total assembly time for one CRH8?", pattern=r"\b165\b|\b2\s*min(ute)?s?,?\s*(and\s*)?45")
q("times", "If we build one TJW5 and one FCH6, what's the combined assembly time?",
  pattern=r"\b665\b|\b11\s*min(ute)?s?,?\s*(and\s*)?5\s*s")
q("times", "how long is the fold test on the folding crank handle", pattern=r"\b90\b|\b1[.,]5\s*min")
q("times", "What's the time allowed for riveting the grip pin on CRH8?", pattern=r"\b25\b")
q("times", "Add up the work content of CRH8 and FCH6 for me.",
  pattern=r"\b425\b|\b7\s*min(ute)?s?,?\s*(and\s*)?5\s*s")
q("times", "What does the whole FCH6 instruction come to in time?",
  pattern=r"\b260\b|\b4\s*min(ute)?s?,?\s*(and\s*)?20")

# counts
q("counts", "How many operations are in the TJW5 routing?", pattern=r"\b7\b|\bseven\b")
q("counts", "Step count for CRH8 and FCH6 put together?", pattern=r"\b12\b|\btwelve\b")
q("counts", "How many different tools does the twin jack wheel need?", pattern=r"\b5\b|\bfive\b")
q("counts", "How many distinct part numbers are in FCH6?", pattern=r"\b7\b|\bseven\b")
q("counts", "how many parts does a CRH8 crank handle use", pattern=r"\b5\b|\bfive\b")
q("counts", "How many steps does TWJ3 have, and how many does TJW5 have?",
  pattern=both(r"\b6\b|\bsix\b", r"\b7\b|\bseven\b"))

# products_using
q("products_using", "Which products use the pin punch?",
  pattern=both(r"\btjw5\b", r"\bcrh8\b", r"\bfch6\b"), none=["twj3"])
q("products_using", "Where do we use part p13084?", pattern=both(r"\btjw5\b", r"\btwj3\b"), none=["crh8", "fch6"])
q("products_using", "Which products need the riveting machine?",
  pattern=both(r"\bcrh8\b", r"\bfch6\b"), none=["tjw5", "twj3"])
q("products_using", "What products is the roll pin p13089 fitted in?",
  pattern=both(r"\btjw5\b", r"\bcrh8\b", r"\bfch6\b"), none=["twj3"])
q("products_using", "Which of our assemblies call for the torque wrench?",
  pattern=both(r"\btjw5\b", r"\btwj3\b"), none=["crh8", "fch6"])
q("products_using", "The bearing press - which products is it used on?",
  pattern=both(r"\btjw5\b", r"\btwj3\b"), none=["crh8", "fch6"])

# loose_step
q("loose_step", "On TJW5, which step is the one where the handle gets pinned onto the spindle?",
  all=["Fit winding handle"])
q("loose_step", "CRH8: the bit where the hex socket is pushed into the arm, what step is that?",
  all=["Press drive socket"])
q("loose_step", "Which FCH6 operation puts the spring into the knuckle?", all=["Insert detent spring"])
q("loose_step", "On the twin wheel, what step is it where we check the wheels for wobble?", all=["Spin check"])
q("loose_step", "on the folding handle, which step is where the grip sleeve is slid on and riveted",
  all=["Mount grip"])
q("loose_step", "What tool is used when the wheel goes into the fork on TJW5?", all=["rubber mallet"])

# part_ref
q("part_ref", "What is p13093 for?", all=["drive socket"])
q("part_ref", "How many of p13084 does the twin jack wheel take?", pattern=r"\b4\b|\bfour\b")
q("part_ref", "what's part p13099", all=["spacer tube"])
q("part_ref", "How many p13087 bolts go into a TJW5?", pattern=r"\b2\b|\btwo\b")
q("part_ref", "p13097 - which step uses it?", all=["Insert detent spring"])

# refuse
q("refuse", "How long does it take to build one TWJ3?", refuse=True)
q("refuse", "What torque do the fork bolts on the TJW5 get tightened to?", refuse=True)
q("refuse", "Who supplies the jack wheels for TJW5?", refuse=True)
q("refuse", "What does a CRH8 cost to make?", refuse=True)
q("refuse", "How many TJW5 units do we build per shift?", refuse=True)
q("refuse", "Which grease is in the twin jack wheel bearings?", refuse=True)
q("refuse", "Which operators are certified on the riveting machine?", refuse=True)
q("refuse", "What press force does the arbor press use when fitting the hinge knuckle on FCH6?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(r["category"] for r in Q)))
