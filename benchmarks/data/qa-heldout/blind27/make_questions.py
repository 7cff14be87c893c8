"""Write questions.jsonl of the blind27 held-out set (run from this folder).

    python3 make_questions.py

Every expectation follows the committed documents in docs/ (times in seconds as the knowledge
base stores them; see README.md). Scoring rules: HELDOUT_RULES in assemplanner/bench/qa.py.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def n(num: int, words: str) -> str:
    """A count pattern that takes the number before or after the noun."""
    return rf"(\b{num}\b.*({words}))|(({words}).*\b{num}\b)"


Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# ------------------------------------------------------------------ first_last (7)
q("first_last", "What's the very first thing we do when building the MFR4?", all=["Mount jug"])
q("first_last", "egg cooker EGC7 - which op starts the line?", all=["Load base housing"])
q("first_last", "Could you tell me which operation opens the assembly of the citrus juicer?", all=["Mount motor base"])
q("first_last", "Last step on the waffle maker?", all=["Safety check"])
q("first_last", "What does the EGC7 finish with before it leaves the cell?", all=["Boil test"])
q("first_last", "On the juicer, CJU5, what is the final operation?", all=["Run test"])
q("first_last", "I'm writing the end-of-line checklist for the milk frother. Which step closes out the process?",
  all=["Function test"])

# ------------------------------------------------------------------ product_tools (6)
q("product_tools", "Which tools do I need to stage at the MFR4 station?",
  all=["jug nest", "arbor press", "electric screwdriver", "crimping pliers", "ESD tweezers", "test bench"])
q("product_tools", "tooling list for the egg cooker please",
  all=["base fixture", "arbor press", "soldering iron", "snap-in fixture", "crimping pliers",
       "electrical safety tester"])
q("product_tools", "What equipment is used across the CJU5 citrus juicer routing?",
  all=["holding fixture", "torque screwdriver", "hand press", "seal installation sleeve", "test bench"])
q("product_tools", "For the waffle maker WFM3, list every tool the operators will handle.",
  all=["assembly nest", "electric screwdriver", "soldering iron", "hand press", "assembly pliers",
       "electrical safety tester"])
q("product_tools", "What tool is used at op 60 on the egg cooker?", all=["arbor press"])
q("product_tools", "When the mains cable is routed on WFM3, what do they use for it?", all=["assembly pliers"])

# ------------------------------------------------------------------ product_parts (5)
q("product_parts", "Give me the full parts list for MFR4.",
  ids=["p3901", "p3902", "p3903", "p3904", "p3905", "p3906", "p3907", "p3908", "p3909", "p3910"])
q("product_parts", "what part numbers go into the egg cooker",
  ids=[f"p39{k}" for k in range(21, 35)])
q("product_parts", "Which components does the citrus juicer consist of? Part numbers please.",
  ids=[f"p39{k}" for k in range(41, 50)])
q("product_parts", "I need the bill of materials for the WFM3 waffle maker.",
  ids=[f"p39{k}" for k in range(61, 71)] + ["p3905"])
q("product_parts", "Which parts are fitted in step 6 of the milk frother?", ids=["p3908", "p3905"])

# ------------------------------------------------------------------ before_after (9)
q("before_after", "On MFR4, which steps feed directly into step 5?",
  all=["Fit drive motor", "Connect thermostat"], none=["Mount jug", "Press in heating plate"])
q("before_after", "Everything that has to be complete before op 50 can start on the egg cooker?",
  all=["Load base housing", "Press heating plate", "Solder thermal fuse", "Fit rocker switch"],
  none=["Close bottom plate", "Place water bowl", "Boil test"])
q("before_after", "juicer: what comes straight after step 4",
  all=["Fit shaft seal"], none=["Insert filter and cones", "Run test"])
q("before_after", "Once the heating plate is pressed in on the milk frother, what's the next operation that depends on it?",
  all=["Connect thermostat"], none=["Wire control board", "Close base cover"])
q("before_after", "Which ops immediately precede op 50 on EGC7?",
  all=["Solder thermal fuse", "Fit rocker switch"], none=["Load base housing", "Press heating plate"])
q("before_after", "Before the juice container can be attached on the CJU5, which steps have to be done, all of them?",
  all=["Mount motor base", "Install gear motor", "Fit spout"], none=["Fit shaft seal", "Run test"])
q("before_after", "On the waffle maker, what follows mounting the hinge?",
  all=["Fit baking plates"], none=["Join upper housing"])
q("before_after", "Which steps of the MFR4 are downstream of step 3, directly or further down the line?",
  all=["Wire control board", "Close base cover", "Insert whisk and lid", "Function test"],
  none=["Connect thermostat", "Press in heating plate"])
q("before_after", "What is the step right before the boil test on the egg cooker?",
  all=["Add egg tray and lid"], none=["Place water bowl"])

# ------------------------------------------------------------------ times (9)
q("times", "How long is step 5 on the MFR4?", pattern=r"\b90\b")
q("times", "Time allowed for op 30 of the egg cooker?", pattern=r"\b75\b")
q("times", "How much time does fitting the shaft seal take on the juicer?", pattern=r"\b35\b")
q("times", "What is the total assembly time of the milk frother?", pattern=r"\b440\b")
q("times", "EGC7 total work content, please.", pattern=r"\b495\b")
q("times", "Add up all the step times for CJU5 - what do you get?", pattern=r"\b310\b")
q("times", "How many seconds is the boil test on EGC7?", pattern=r"\b180\b")
q("times", "citrus juicer step 3 duration", pattern=r"\b20\b")
q("times", "We're rebalancing the frother line. How long does the function test run?", pattern=r"\b120\b")

# ------------------------------------------------------------------ counts (7)
q("counts", "How many steps does the MFR4 routing have?", pattern=n(8, "steps?|operations?|tasks?"))
q("counts", "How many different part numbers are used on the egg cooker?",
  pattern=n(14, "parts?|part numbers?|components?"))
q("counts", "Number of distinct tools on the waffle maker?", pattern=n(6, "tools?|tooling|equipment"))
q("counts", "How many unique parts are in the CJU5?", pattern=n(9, "parts?|part numbers?|components?"))
q("counts", "How many operations are there on the EGC7 egg cooker?", pattern=n(9, "steps?|operations?|ops?|tasks?"))
q("counts", "Count the tools for the milk frother for me.", pattern=n(6, "tools?|tooling|equipment"))
q("counts", "How many rubber feet go onto each egg cooker?", pattern=r"\b4\b")

# ------------------------------------------------------------------ products_using (8)
q("products_using", "Which products use the arbor press?", all=["MFR4", "EGC7"], none=["CJU5", "WFM3"])
q("products_using", "Which products use the electric screwdriver? I know the frother does, but I need the full list.",
  all=["MFR4", "WFM3"], none=["EGC7", "CJU5"])
q("products_using", "Where is p3905 used?", all=["MFR4", "WFM3"], none=["EGC7", "CJU5"])
q("products_using", "Which of our products go over the test bench?", all=["MFR4", "CJU5"], none=["EGC7", "WFM3"])
q("products_using", "what gets soldered with the soldering iron - which products",
  all=["EGC7", "WFM3"], none=["MFR4", "CJU5"])
q("products_using", "Is the hand press shared between products? Which ones use it?",
  all=["CJU5", "WFM3"], none=["MFR4", "EGC7"])
q("products_using", "Which products are crimped with the crimping pliers?", all=["MFR4", "EGC7"], none=["CJU5", "WFM3"])
q("products_using", "Which product needs a seal installation sleeve?", all=["CJU5"], none=["MFR4", "EGC7", "WFM3"])

# ------------------------------------------------------------------ loose_step (7)
q("loose_step", "Where does the whisk go in on the frother?", all=["Insert whisk and lid"])
q("loose_step", "Which step handles the thermal fuse on the egg cooker?", all=["Solder thermal fuse"])
q("loose_step", "At what point are the reamer cones put on the juicer?", all=["Insert filter and cones"])
q("loose_step", "waffle maker - where is the strain relief done", all=["Route mains cable"])
q("loose_step", "Which operation puts the rubber feet on the EGC7?", all=["Close bottom plate"])
q("loose_step", "In which step is the motor screwed in on the CJU5?", all=["Install gear motor"])
q("loose_step", "On the MFR4, where does the control board get plugged in?", all=["Wire control board"])

# ------------------------------------------------------------------ part_ref (6)
q("part_ref", "What is p3927 and which product is it on?", all=["buzzer", "EGC7"])
q("part_ref", "p3946 - what is it and in which step does it go in?", all=["shaft seal", "Fit shaft seal"])
q("part_ref", "Which products and steps use part p3905?", all=["self-tapping screw", "MFR4", "WFM3"])
q("part_ref", "How many p3963 go into one waffle maker, and what are they?", all=["baking plate"], pattern=r"\b2\b")
q("part_ref", "Can you tell me what p3909 is and where it's fitted?", all=["magnetic whisk", "MFR4"])
q("part_ref", "In which operation is p3933 added?", all=["dome lid", "Add egg tray and lid"])

# ------------------------------------------------------------------ refuse (9)
q("refuse", "What torque do the gear motor screws on the citrus juicer get tightened to?", refuse=True)
q("refuse", "What colour is the base cover of the milk frother?", refuse=True)
q("refuse", "Who supplies the heating plate for the egg cooker?", refuse=True)
q("refuse", "What does one WFM3 waffle maker cost to build?", refuse=True)
q("refuse", "How long does the safety check on the waffle maker take?", refuse=True)
q("refuse", "What is the first step of the sandwich maker SWM2?", refuse=True)
q("refuse", "What happens in step 12 of the egg cooker?", refuse=True)
q("refuse", "How many operators staff the milk frother line?", refuse=True)
q("refuse", "What end temperature must the milk reach in the MFR4 function test?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    print(len(Q), "questions")
