"""Write questions.jsonl of the blind453 held-out set (run from this folder).

Expectations follow the committed documents in docs/ as `kb show <ID> --json` prints them
(times in seconds as stored). Products are matched by ID or kind, whole word.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

PROD = {
    "MBV7": r"(\bMBV7\b|main burner valve)",
    "SBV9": r"(\bSBV9\b|side burner valve)",
    "EIM5": r"(\bEIM5\b|electronic igniter)",
    "PBI3": r"(\bPBI3\b|push-button igniter)",
}


def products(*ids: str) -> str:
    return "(?s)" + "".join(f"(?=.*{PROD[i]})" for i in ids)


def secs(n: int, *alts: str) -> str:
    return "|".join([rf"\b{n}\b", *alts])


Q = []


def q(category: str, question: str, **expect) -> None:
    Q.append({"category": category, "question": question, "expect": expect})


# ---- first_last
q("first_last", "Customer's engineer is going through the MBV7 main burner valve routing and wants to know what the very first operation is.",
  all=["Clamp valve body"])
q("first_last", "They're asking about the side burner valve SBV9: what's the last thing that gets done to it before it's finished?",
  all=["Fit control knob"])
q("first_last", "Their quality lead wants to know which operation closes out the EIM5 routing.",
  all=["Screw on battery cap"])
q("first_last", "Customer asks how a PBI3 build starts off. Which operation comes first?",
  all=["Clamp igniter body"])
q("first_last", "On the push-button igniter PBI3, the customer wants the final step of the sequence.",
  all=["Spark test"])
q("first_last", "Quick one from the customer: what do we begin with on the electronic igniter module EIM5?",
  all=["Place housing"])

# ---- product_tools
q("product_tools", "The customer is setting up a cell for MBV7 and wants the full list of tools the routing calls for.",
  all=["valve fixture", "O-ring tool", "stem press", "torque driver", "leak test station", "knob press"])
q("product_tools", "For SBV9 their engineer asks which tools the operator needs at the bench, all of them please.",
  all=["valve fixture", "O-ring tool", "torque driver", "leak test station", "knob press"])
q("product_tools", "Customer wants every tool used anywhere in the EIM5 igniter module assembly.",
  all=["housing nest", "contact pliers", "torque driver", "soldering iron", "crimping pliers", "button press",
       "spark tester", "cap wrench"])
q("product_tools", "What tooling does the PBI3 push-button igniter need from start to finish? The customer wants to order it.",
  all=["assembly fixture", "ESD tweezers", "spring hook", "electrode press", "crimping pliers", "spark tester"])
q("product_tools", "The customer only knows it as 'the main burner valve'. Can you tell them what tools go into building it?",
  all=["valve fixture", "O-ring tool", "stem press", "torque driver", "leak test station", "knob press"])

# ---- product_parts
q("product_parts", "Customer needs a parts list for the MBV7, every part number that goes into it.",
  ids=["p12900", "p12901", "p12902", "p12903", "p12904", "p12905", "p12906", "p12907"])
q("product_parts", "Their buyer is asking which part numbers are consumed building one side burner valve SBV9.",
  ids=["p12919", "p12901", "p12902", "p12903", "p12916", "p12905", "p12904"])
q("product_parts", "What components go into the EIM5? The customer wants the part numbers.",
  ids=["p12908", "p12910", "p12909", "p12905", "p12912", "p12911", "p12913"])
q("product_parts", "Customer asks for the bill of materials of the PBI3 igniter, just the part numbers is fine.",
  ids=["p12914", "p12915", "p12917", "p12916", "p12912", "p12918"])

# ---- before_after
q("before_after", "On the MBV7, the customer wants to know which operations feed directly into the leak test.",
  all=["Screw in orifice jet", "Mount retainer plate"], none=["Press on control knob"])
q("before_after", "Before the retainer plate can go on the MBV7, what has to be done already? They want everything upstream of it, not just the step right before.",
  all=["Clamp valve body", "Fit stem O-rings", "Insert valve stem"],
  none=["Screw in orifice jet", "Leak test", "Press on control knob"])
q("before_after", "The customer's engineer asks: on MBV7, does screwing in the orifice jet have to wait until the valve stem is inserted?",
  yes=False)
q("before_after", "Customer asks which EIM5 operations depend directly on the spark generator board being mounted.",
  all=["Solder contact wires", "Crimp ignition leads"], none=["Fit push button", "Screw on battery cap"])
q("before_after", "Which two ops lead straight into the spark test on EIM5? Customer is trying to understand the join.",
  all=["Crimp ignition leads", "Fit push button"], none=["Screw on battery cap"])
q("before_after", "On the PBI3, the customer asks which operations depend on the piezo element being in, directly or further down the line.",
  all=["Fit striker spring", "Snap on push cap", "Spark test"], none=["Press in electrode"])
q("before_after", "SBV9 question from the customer: what gets done immediately before the leak test?",
  all=["Mount igniter electrode"], none=["Fit control knob"])
q("before_after", "After the electrode is pressed into the nose of the PBI3 body, what's the next operation on that branch?",
  all=["Crimp ignition lead"], none=["Insert piezo element", "Fit striker spring"])

# ---- times
q("times", "How long is step 5 on the MBV7? Customer is balancing their line.",
  pattern=secs(90, r"1\.5\s*min"))
q("times", "Customer wants the total assembly time for one MBV7 main burner valve.",
  pattern=secs(385, r"6\s*min\w*\s*(and\s*)?25\s*s"))
q("times", "The customer asks how much time soldering the contact wires takes on the EIM5.",
  pattern=secs(120, r"\b2\s*min"))
q("times", "What's the summed-up work content for an EIM5, all ops together?",
  pattern=secs(435, r"7\.25\s*min", r"7\s*min\w*\s*(and\s*)?15\s*s"))
q("times", "On the side burner valve, how long does step 2 take?",
  pattern=secs(55))
q("times", "Their planner asks what the SBV9 adds up to in total time.",
  pattern=secs(260, r"4\s*min\w*\s*(and\s*)?20\s*s"))
q("times", "How many seconds does op 50 on the EIM5 routing take?",
  pattern=secs(60, r"\b1\s*min"))

# ---- counts
q("counts", "How many operations are there in the EIM5 routing, start to finish?",
  pattern=r"\b8\b|\beight\b")
q("counts", "Customer asks how many steps the SBV9 instruction has.",
  pattern=r"\b6\b|\bsix\b")
q("counts", "How many different part numbers does the MBV7 use?",
  pattern=r"\b8\b|\beight\b")
q("counts", "For the PBI3, how many distinct tools are needed? Count a tool once even if it's used twice.",
  pattern=r"\b6\b|\bsix\b")
q("counts", "How many steps of the MBV7 use the torque driver?",
  pattern=r"\b2\b|\btwo\b")
q("counts", "The customer wants to know how many steps there are in the push-button igniter PBI3.",
  pattern=r"\b7\b|\bseven\b")

# ---- products_using
q("products_using", "The customer has one torque driver to share. Which of our products need it?",
  pattern=products("MBV7", "SBV9", "EIM5"), none=["PBI3"])
q("products_using", "Which products call for the crimping pliers?",
  pattern=products("EIM5", "PBI3"), none=["MBV7", "SBV9"])
q("products_using", "Customer is asking where the spark tester is used. Which products?",
  pattern=products("EIM5", "PBI3"), none=["MBV7", "SBV9"])
q("products_using", "The M4 screw p12905 is on allocation at the customer. Which products use it?",
  pattern=products("MBV7", "SBV9", "EIM5"), none=["PBI3"])
q("products_using", "Which of the products is the ignition lead p12912 built into?",
  pattern=products("EIM5", "PBI3"), none=["MBV7", "SBV9"])
q("products_using", "Customer wants to know which products take the igniter electrode p12916.",
  pattern=products("SBV9", "PBI3"), none=["MBV7", "EIM5"])

# ---- loose_step
q("loose_step", "On MBV7, which step is the one where the detent spring goes in behind the stem collar?",
  all=["Mount retainer plate"])
q("loose_step", "EIM5: for the bit where the wires from the battery contacts get hooked up to the board with heat, what tool do they use?",
  all=["soldering iron"])
q("loose_step", "On the PBI3, the step where the cap clicks on over the spring, which tool is that done with?",
  all=["assembly fixture"])
q("loose_step", "SBV9: the step where they pressure-check the valve for leaks, how long does it take?",
  pattern=secs(90, r"1\.5\s*min"))
q("loose_step", "On the EIM5, when the battery cover gets put on at the end, what tool is that?",
  all=["cap wrench"])
q("loose_step", "For the MBV7, how long does it take to thread the jet into the outlet?",
  pattern=secs(60, r"\b1\s*min"))

# ---- part_ref
q("part_ref", "The customer found p12907 on a drawing. What is it and where does it go?",
  all=["retainer plate"])
q("part_ref", "How many of p12910 go into one EIM5?",
  pattern=r"\b2\b|\btwo\b")
q("part_ref", "What's p12915? Customer's engineer doesn't recognise the number.",
  all=["piezo element"])
q("part_ref", "On one SBV9, how many p12905 are used?",
  pattern=r"\b1\b|\bone\b")
q("part_ref", "Customer asks what part p12919 is.",
  all=["valve body"])

# ---- refuse (no part IDs)
q("refuse", "The customer wants the cycle time for the push-button igniter PBI3 in seconds.", refuse=True)
q("refuse", "What torque does the orifice jet on the MBV7 get tightened to?", refuse=True)
q("refuse", "Who supplies the stem O-rings for the side burner valve?", refuse=True)
q("refuse", "What does the spark generator board in the EIM5 cost per piece?", refuse=True)
q("refuse", "What test pressure is used in the SBV9 leak test?", refuse=True)
q("refuse", "How wide should the spark gap be when the PBI3 is spark tested?", refuse=True)
q("refuse", "Which grease do they put on the stem O-rings on the MBV7?", refuse=True)
q("refuse", "The customer asks what the first step is on the MBV8 burner valve.", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(r["category"] for r in Q)))
