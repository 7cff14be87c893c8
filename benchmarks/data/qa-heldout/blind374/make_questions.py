"""Write questions.jsonl of the blind374 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
import re
from collections import Counter
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(*ids):
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# first_last
q("first_last", "Which operation opens the assembly routing of spray arm hub SAH7?", all=["Place hub housing"])
q("first_last", "Is the leak test the concluding operation for the SAH7 hub?", yes=True)
q("first_last", "What is done first when building the upper spray arm hub USH2?", all=["Load hub body"])
q("first_last", "Name the final operation performed on USH2.", all=["Visual inspection"])
q("first_last", "The door latch module DLM5: with which step does its instruction end?", all=["Switch test"])
q("first_last", "What does the operator start with on the magnetic door latch MDL3?", all=["Place striker plate"])

# product_tools
q("product_tools", "Please list every tool needed to assemble spray arm hub SAH7.",
  all=["hub fixture", "arbor press", "shaft guide", "seal driver", "circlip pliers", "torque screwdriver", "leak tester"])
q("product_tools", "Which tools and fixtures does the USH2 routing call for, in full?",
  all=["hub fixture", "arbor press", "tube inserter", "O-ring cone", "bayonet wrench", "torque screwdriver",
       "flow test rig", "inspection lamp"])
q("product_tools", "What equipment has to be at the station to build a DLM5 door latch module?",
  all=["latch fixture", "bolt inserter", "spring hook", "ESD tweezers", "torque screwdriver", "continuity tester"])
q("product_tools", "Give me the complete tool list for MDL3.",
  all=["latch fixture", "magnet gripper", "spring hook", "arbor press", "torque screwdriver", "force gauge"])
q("product_tools", "Does the DLM5 procedure call for a force gauge at any step?", yes=False)

# product_parts
q("product_parts", "Which part numbers make up the bill of material of SAH7?",
  ids=["p11580", "p11581", "p11582", "p11583", "p11584", "p11585", "p11586"])
q("product_parts", "List all parts, with their numbers, that go into the upper spray arm hub.",
  ids=["p11587", "p11581", "p11588", "p11589", "p11590", "p11591", "p11586"])
q("product_parts", "What components are consumed in the assembly of door latch module DLM5?",
  ids=["p11592", "p11593", "p11594", "p11595", "p11596", "p11586"])
q("product_parts", "Enumerate the parts of the magnetic door latch MDL3.",
  ids=["p11597", "p11598", "p11594", "p11599", "p11586"])

# before_after
q("before_after", "Which operations directly precede fastening the cover plate on SAH7?",
  all=["Insert drive shaft", "Clip retaining ring"], none=["Leak test"])
q("before_after", "On SAH7, which steps have to be finished, directly or indirectly, before the leak test may begin?",
  all=["Place hub housing", "Press bearing bushing", "Insert drive shaft", "Fit lip seal", "Clip retaining ring",
       "Fasten cover plate"])
q("before_after", "What operation immediately follows op 30 on USH2?", all=["Fit O-rings"], none=["Press bearing bushing"])
q("before_after", "On USH2, may the bayonet ring be mounted before the bearing bushing has been pressed in?", yes=False)
q("before_after", "Which steps of DLM5 must be done before the housing cover is snapped on?",
  all=["Fit bolt spring", "Install microswitch"], none=["Drive cover screws", "Switch test"])
q("before_after", "For DLM5, does installing the microswitch depend on the latch bolt having been inserted?", yes=False)
q("before_after", "In the MDL3 sequence, which operation comes right after the return spring is fitted?",
  all=["Mount catch lever"], none=["Place striker plate"])

# times
q("times", "How long does step 4 of SAH7 take?", pattern=r"\b60\b|\b1 min")
q("times", "What is the total assembly time for spray arm hub SAH7?", pattern=r"\b390\b|\b6\.5 min")
q("times", "How much time is allotted to the flow check on USH2?", pattern=r"\b90\b|\b1\.5 min")
q("times", "State the overall work content of USH2 in seconds.", pattern=r"\b375\b")
q("times", "Is mounting the catch lever on MDL3 specified at 45 seconds?", yes=True)
q("times", "What do all the MDL3 step times add up to?", pattern=r"\b205\b")
q("times", "How long is pressing the bearing bushing into the upper hub body of USH2 supposed to take?",
  pattern=r"\b30\b|\b0\.5 min|half a minute")

# counts
q("counts", "How many steps does the USH2 routing comprise?", pattern=r"\b8\b|\beight\b")
q("counts", "How many different tools are needed for DLM5?", pattern=r"\b6\b|\bsix\b")
q("counts", "How many different part numbers does the MDL3 latch use?", pattern=r"\b5\b|\bfive\b")
q("counts", "Count the operations in the magnetic door latch MDL3 instruction.", pattern=r"\b6\b|\bsix\b")
q("counts", "How many O-rings are fitted on one USH2?", pattern=r"\b2\b|\btwo\b")
q("counts", "How many distinct parts are listed for the SAH7 spray arm hub?", pattern=r"\b7\b|\bseven\b")

# products_using
q("products_using", "Which products use the arbor press?", pattern=products("SAH7", "USH2", "MDL3"), none=["DLM5"])
q("products_using", "Where in our products is the torque screwdriver needed?", pattern=products("SAH7", "USH2", "DLM5", "MDL3"))
q("products_using", "Which assemblies contain part p11594?", pattern=products("DLM5", "MDL3"), none=["SAH7", "USH2"])
q("products_using", "Which products take a bearing bushing?", pattern=products("SAH7", "USH2"), none=["DLM5", "MDL3"])
q("products_using", "On which products is a spring hook used?", pattern=products("DLM5", "MDL3"), none=["SAH7", "USH2"])
q("products_using", "Which of the products are built in the hub fixture?", pattern=products("SAH7", "USH2"), none=["DLM5", "MDL3"])

# loose_step
q("loose_step", "On SAH7, which step is the one where the seal gets put in, and with what tool?",
  all=["Fit lip seal", "seal driver"])
q("loose_step", "Which USH2 operation covers getting the water inlet tube in place?", all=["Insert feed tube"])
q("loose_step", "For DLM5, what is the number of the step where the switch gets clipped on?",
  all=["microswitch"], pattern=r"\b4\b")
q("loose_step", "Which MDL3 step has the operator checking how strongly the magnets hold?", pattern=r"pull.?force test")
q("loose_step", "On USH2, when the locking ring is twisted on, which tool is used?", all=["bayonet wrench"])
q("loose_step", "In the DLM5 instruction, which operation is the one where the spring goes in behind the bolt?",
  all=["Fit bolt spring"])

# part_ref
q("part_ref", "What is part p11590 used for?", all=["bayonet ring"])
q("part_ref", "How many of p11598 are needed per MDL3?", pattern=r"\b2\b|\btwo\b")
q("part_ref", "Which step installs p11583, and in which product?", all=["Fit lip seal", "SAH7"])
q("part_ref", "How many p11586 screws go into the cover plate of one SAH7?", pattern=r"\b3\b|\bthree\b")
q("part_ref", "Tell me what p11587 is.", all=["upper hub body"])

# refuse
q("refuse", "How long does the switch test on DLM5 take?", refuse=True)
q("refuse", "What tightening torque is specified for the DLM5 cover screws?", refuse=True)
q("refuse", "Which supplier delivers the neodymium magnets for MDL3?", refuse=True)
q("refuse", "At what water temperature is the SAH7 leak test run?", refuse=True)
q("refuse", "What is the total assembly time of the door latch module DLM5?", refuse=True)
q("refuse", "What is the first step of the rinse-aid dispenser RAD4?", refuse=True)
q("refuse", "Which operator qualification is required for the USH2 flow check?", refuse=True)
q("refuse", "What material is the SAH7 drive shaft made of?", refuse=True)

if __name__ == "__main__":
    for row in Q:
        if "pattern" in row["expect"]:
            re.compile(row["expect"]["pattern"])
        if row["category"] == "refuse":
            assert not re.search(r"\bp\d+\b", row["question"], re.I), row
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    print(len(Q), dict(Counter(r["category"] for r in Q)))
