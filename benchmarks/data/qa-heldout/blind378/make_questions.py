"""Write questions.jsonl of the blind378 held-out set (run from this folder).

    /work/wt/lead/.venv/bin/python make_questions.py

Every expectation follows the committed documents in docs/ as `kb show <ID> --json` prints them
(times in seconds as stored). The questions are written by hand, one by one.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def every(*words: str) -> str:
    """A pattern that needs each whole word somewhere in the answer, in any order."""
    return "(?s)" + "".join(rf"(?=.*\b{w}\b)" for w in words)


Q = []


def q(category: str, question: str, **expect) -> None:
    Q.append({"category": category, "question": question, "expect": expect})


# --- first_last
q("first_last", "I've got a tech setting up the PDX5 plunger bench for the first time. What's the very first "
  "thing they do when building one?", pattern=r"clamp\w*\s+(the\s+)?(stainless\s+)?plunger\s+rod")
q("first_last", "Caller is on the tip ejector sleeve line, TEJ4. What is the last operation before a unit "
  "is finished?", pattern=r"ejection\s+force\s+test")
q("first_last", "Someone new is starting on the EJY7 ejector yokes and wants to know how the job begins. "
  "Which step comes first?", pattern=r"mount\w*\s+(the\s+)?yoke\s+frame")
q("first_last", "Tech at the cartridge bench asks about PCK8: how does the build end, what's the final step?",
  pattern=r"leak\s+test")
q("first_last", "Tech on PDX5 says the unit goes off to packing once the last operation is signed. "
  "Which operation is that?", pattern=r"stroke\s+test")
q("first_last", "Quick one from the TEJ4 cell: what do they start with on every ejector sleeve?",
  pattern=r"load\w*\s+(the\s+)?ejector\s+body")

# --- product_tools
q("product_tools", "A technician is stocking the bench for the positive-displacement plunger PDX5 and needs "
  "the complete tool list for the whole build. What tools does it take?",
  all=["rod fixture", "seal expander", "arbor press", "spring guide", "torque screwdriver",
       "insertion sleeve", "stroke tester"])
q("product_tools", "We're moving the TEJ4 line to another room. Which tools have to go with it, all of them "
  "please?", all=["nest fixture", "arbor press", "spring guide", "snap fixture", "torque screwdriver",
                  "clip pliers", "label printer", "force gauge"])
q("product_tools", "What equipment does somebody need at hand to build an EJY7 multichannel ejector yoke "
  "start to finish?", all=["assembly fixture", "arbor press", "spring guide", "torque screwdriver",
                           "tip rack gauge"])
q("product_tools", "Listing the tools used on the plunger cartridge PCK8, every step included. Can you give "
  "me that list?", all=["rod fixture", "seal expander", "insertion sleeve", "spring guide",
                        "torque screwdriver", "leak tester"])
q("product_tools", "The arbor press is down for service today. Does the PCK8 cartridge build use it at all?",
  yes=False)

# --- product_parts
q("product_parts", "Stores wants every part number that goes into one PDX5 plunger. What are they?",
  ids=["p11640", "p11641", "p11642", "p11643", "p11644", "p11645", "p11646"])
q("product_parts", "Kitting the TEJ4 tip ejector sleeve: which part numbers do I put in the kit?",
  ids=["p11645", "p11647", "p11648", "p11649", "p11650", "p11651", "p11652", "p11653"])
q("product_parts", "The planner is building a bill of materials for EJY7. Which parts, by number, does the "
  "yoke consist of?", ids=["p11649", "p11654", "p11655", "p11656", "p11657"])
q("product_parts", "Which part numbers are used to put together the PCK8 plunger cartridge?",
  ids=["p11641", "p11643", "p11645", "p11658", "p11659"])

# --- before_after
q("before_after", "On PDX5, the tech is about to slide the plunger into the glass barrel. Which steps have to be "
  "finished directly before that one?", all=["seal retainer", "push-button"], none=["stroke test"])
q("before_after", "PDX5 again: the return spring is on. What operation follows straight after that?",
  all=["push-button"], none=["press seal retainer"])
q("before_after", "On the TEJ4 sleeve, before the sleeve gets coupled to the rod with the clips, which "
  "operations must all be done, counting everything upstream?",
  all=["ejector body", "ejector rod", "ejector spring", "ejector button"], pattern=r"mount\w*\s+(the\s+)?sleeve",
  none=["lot label", "force test"])
q("before_after", "A TEJ4 tech wants to snap the sleeve on before the ejector spring goes in. Is that allowed "
  "by the routing?", yes=True)
q("before_after", "EJY7: what needs to be completed right before the ejector plate can be laid on?",
  all=["guide bushings", "ejector springs"], none=["screw plate", "function check"])
q("before_after", "After the plate has been screwed to the frame on an EJY7, what's still left to do?",
  pattern=r"function\s+check", none=["press guide bushings"])
q("before_after", "On PCK8, once the piston has been pushed into the housing, what's the next operation?",
  pattern=r"fit\w*\s+(the\s+)?(return\s+)?spring", none=["fit seal", "leak test"])

# --- times
q("times", "The PDX5 line is running slow at the push-button. How long is that step supposed to take?",
  pattern=r"\b90\b|1[.,]5\s*min")
q("times", "Planning wants the total assembly time for one PDX5 plunger, all steps added up.",
  pattern=r"\b370\b|6\s*min\w*\s*(and\s*)?10\s*s")
q("times", "What time is allowed on TEJ4 for hooking the sleeve onto the rod coupling?",
  pattern=r"\b25\b")
q("times", "What does a full TEJ4 ejector sleeve add up to in work time?",
  pattern=r"\b240\b|\b4\s*min")
q("times", "For the plunger cartridge PCK8, how long does putting the piston into the housing take?",
  pattern=r"\b60\b|\b1\s*min")
q("times", "Total time to build one PCK8 cartridge, please, every step together.",
  pattern=r"\b315\b|5\s*min\w*\s*(and\s*)?15\s*s")
q("times", "Time study on TEJ4: how many seconds are allowed for op 30?", pattern=r"\b20\b")

# --- counts
q("counts", "Supervisor is sizing the PDX5 station and wants a quick number: how many steps does that routing have?", pattern=r"\b7\b|\bseven\b")
q("counts", "Looking at the TEJ4 routing sheet with a new hire. How many operations are on it altogether?", pattern=r"\b8\b|\beight\b")
q("counts", "A trainee on plunger cartridges wants to know how many separate steps a PCK8 goes through.", pattern=r"\b6\b|\bsix\b")
q("counts", "Setting up a second EJY7 bench. How many different tools will it need?", pattern=r"\b5\b|\bfive\b")
q("counts", "A tech on TEJ4 asked how many coupling clips go on one sleeve. Do you know?", pattern=r"\b2\b|\btwo\b")
q("counts", "Purchasing is checking the PDX5 plunger. How many different part numbers does one unit contain?", pattern=r"\b7\b|\bseven\b")

# --- products_using
q("products_using", "The torque screwdriver needs recalibrating. Which of our products use it?",
  pattern=every("PDX5", "TEJ4", "EJY7", "PCK8"))
q("products_using", "If the arbor press goes down, which products are affected?",
  pattern=every("PDX5", "TEJ4", "EJY7"), none=["PCK8"])
q("products_using", "There's a quality hold on the M2 set screws. Which products contain them?",
  pattern=every("PDX5", "TEJ4", "PCK8"), none=["EJY7"])
q("products_using", "Part p11649 is on backorder. Which products is it built into?",
  pattern=every("TEJ4", "EJY7"), none=["PDX5", "PCK8"])
q("products_using", "Our only seal expander cracked this morning. Which products is it used on?",
  pattern=every("PDX5", "PCK8"), none=["TEJ4", "EJY7"])
q("products_using", "We've found a bad batch of return springs. Which assemblies use a return spring?",
  pattern=every("PDX5", "PCK8"), none=["TEJ4", "EJY7"])

# --- loose_step
q("loose_step", "On the PDX5, when they push the plunger into the glass tube, what tool do they use?",
  all=["insertion sleeve"])
q("loose_step", "TEJ4 tech is asking about the bit where the sticker gets put on the body. What tool is "
  "that done with?", all=["label printer"])
q("loose_step", "For EJY7, which step is it where the four small screws go in to hold the plate down, and "
  "what tool does it use?", all=["torque screwdriver"], pattern=r"\b5\b|screw\s+plate\s+to\s+frame")
q("loose_step", "On PCK8 there's a step where the seal gets rolled onto the piston. How long is that "
  "supposed to take?", pattern=r"\b40\b")
q("loose_step", "Which parts are used on PDX5 where the button on top gets locked onto the rod?",
  ids=["p11644", "p11645"])
q("loose_step", "On TEJ4 there's the test where they knock a tip off ten times and write down the force. "
  "What's the step just before that?", pattern=r"lot\s+label")

# --- part_ref
q("part_ref", "A tech found a bag labelled p11652 on the bench. What is it and what is it used for?",
  all=["coupling clip"])
q("part_ref", "Kitting EJY7 yokes for tomorrow. How many of part p11657 go into one unit?", pattern=r"\b4\b|\bfour\b")
q("part_ref", "Receiving has a box of p11659 with no description. What is that part, and which product does it go into?", all=["piston", "PCK8"])
q("part_ref", "Engineering changed the drawing of p11642. Which step uses that part?", all=["seal retainer"], pattern=r"\bPDX5\b")
q("part_ref", "Line lead is counting stock for EJY7. How many p11655 does one yoke take?", pattern=r"\b2\b|\btwo\b|\bboth\b")

# --- refuse (the documents do not say; no part IDs in these questions)
q("refuse", "Someone timing the EJY7 line asks: how long does the function check normally take?", refuse=True)
q("refuse", "For a quote we need the total build time of one EJY7 multichannel ejector yoke. What is it?", refuse=True)
q("refuse", "PDX5 tech is setting up the torque screwdriver for the set screw. What torque should it be set to?", refuse=True)
q("refuse", "Purchasing is chasing the PTFE piston seals. Who supplies them?", refuse=True)
q("refuse", "The PCK8 leak tester was reset. What test pressure should the leak test run at?", refuse=True)
q("refuse", "Quality asked about TEJ4's force test: what is the pass limit for the ejection force, in newtons?", refuse=True)
q("refuse", "Finance is costing the PDX5. What does one glass barrel cost us?", refuse=True)
q("refuse", "A caller is asking about the EJY9 ejector yoke. What's its first step?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(r["category"] for r in Q)))
