"""Write questions.jsonl of the blind669 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*ids):
    """Every product ID as a whole word, in any order."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# ---------------------------------------------------------------- first_last (6)
q("first_last", "I'm setting up the bench for the CRK4 chin rest clamp. Which operation does the routing start with?",
  all=["Mount clamp cup"])
q("first_last", "Before I pack anything away I'd like to know what the very last operation on the fine tuner lever FTL7 is.",
  all=["Bag and label"])
q("first_last", "We're loading the E-string fine tuner EST3 for the first time tomorrow. What is the first thing the operator does?",
  all=["Clamp lever body"])
q("first_last", "For the side-mount chin rest bracket SMB5, which operation closes out the process?",
  all=["Final inspection"])
q("first_last", "Where does assembly of FTL7 begin, i.e. which operation comes first on the sheet?",
  all=["Load tuner body"])
q("first_last", "I need to place the end-of-line check station for EST3. What's the final step of that instruction?",
  all=["Travel check"])

# ---------------------------------------------------------------- product_tools (5)
q("product_tools", "I'm writing the tool list for the CRK4 clamp cell. Which tools and fixtures does the whole routing call for?",
  all=["holding fixture", "glue dispenser", "press weight", "barrel key", "bracket jig", "gap gauge"],
  none=["nut driver", "torque screwdriver", "pin press"])
q("product_tools", "Could you give me every tool used across all operations of the fine tuner lever FTL7?",
  all=["lever nest", "pin press", "riveting hammer", "torque screwdriver", "crimping pliers", "travel gauge", "bag sealer"],
  none=["washer tweezers", "barrel key"])
q("product_tools", "Our tool crib wants to kit out the EST3 station. What tools does that fine tuner need from start to finish?",
  all=["lever nest", "pin press", "torque screwdriver", "crimping pliers", "washer tweezers", "travel gauge"],
  none=["riveting hammer", "bag sealer", "gap gauge"])
q("product_tools", "Which tools will an operator pick up while building the side-mount bracket SMB5?",
  all=["holding fixture", "glue dispenser", "barrel key", "nut driver", "torque screwdriver", "gap gauge"],
  none=["press weight", "bracket jig", "pin press"])
q("product_tools", "I only have one riveting hammer on the floor. Is it needed anywhere in the E-string fine tuner EST3 process?",
  yes=False)

# ---------------------------------------------------------------- product_parts (4)
q("product_parts", "To order a first batch, I need all the part numbers that go into the chin rest clamp CRK4.",
  ids=["p16500", "p16501", "p16502", "p16503", "p16504"])
q("product_parts", "Which parts does the FTL7 fine tuner lever consume over its whole routing? Part numbers please.",
  ids=["p16505", "p16506", "p16507", "p16508", "p16509", "p16510", "p16511", "p16512"])
q("product_parts", "List the parts, with their numbers, that end up in one E-string fine tuner EST3.",
  ids=["p16513", "p16507", "p16514", "p16515", "p16511"])
q("product_parts", "What components do I have to stage at the line for the SMB5 side-mount bracket?",
  ids=["p16516", "p16501", "p16502", "p16517", "p16518", "p16519"])

# ---------------------------------------------------------------- before_after (7)
q("before_after", "On CRK4, step 6 sets the barrel tension. Which operations have to be finished immediately before it can start?",
  all=["Cure glue", "Fit upper bracket"], none=["Final inspection"])
q("before_after", "Once the clamp cup of CRK4 is mounted in the fixture, what can the operator go on to next?",
  all=["Glue cork pad", "Thread barrels"], none=["Set barrel tension", "Final inspection"])
q("before_after", "I want to start fitting the upper bracket on CRK4 as early as possible. Which operations must be completed before that, counting everything upstream?",
  all=["Mount clamp cup", "Thread barrels"], none=["Glue cork pad", "Cure glue", "Set barrel tension"])
q("before_after", "In the FTL7 routing, which operations feed directly into op 50, where the string hook is fitted?",
  all=["Rivet pivot pin", "Insert thumbscrew"], none=["Fit clamp screw", "Function check"])
q("before_after", "On the fine tuner lever FTL7, does the thumbscrew insertion have to wait until the pivot pin has been pressed?",
  yes=False)
q("before_after", "For the E-string fine tuner EST3, what is the next operation after the adjuster screw has been screwed in?",
  all=["Fit E-string hook"], none=["Travel check", "Clamp lever body"])
q("before_after", "On SMB5, what does the operator do right before mounting the chin cup?",
  all=["Fit locking nut"], none=["Final inspection", "Place bracket plate"])

# ---------------------------------------------------------------- times (7)
q("times", "The glue on CRK4 seems to hold things up. How long is step 3 allowed to take?",
  pattern=r"\b120\b|\b2\s*min")
q("times", "What is the total work content of the chin rest clamp CRK4 if I add up all its steps?",
  pattern=r"\b410\b|6\s*min\w*\s*(and\s*)?50")
q("times", "How many seconds does pressing the pivot pin take on the FTL7 lever?",
  pattern=r"\b35\b")
q("times", "For line balancing I need the summed time of all FTL7 operations. What does it come to?",
  pattern=r"\b220\b|3\s*min\w*\s*(and\s*)?40")
q("times", "On the side-mount bracket SMB5, how long does it take to fasten the chin cup onto the bracket?",
  pattern=r"\b90\b|1\.5\s*min")
q("times", "What's the total assembly time of one SMB5 bracket?",
  pattern=r"\b290\b|4\s*min\w*\s*(and\s*)?50")
q("times", "How much time is planned for step 4 of CRK4?",
  pattern=r"\b90\b|1\.5\s*min")

# ---------------------------------------------------------------- counts (6)
q("counts", "How many steps are there in the CRK4 chin rest clamp routing?", pattern=r"\b(7|seven)\b")
q("counts", "I'm sizing a shadow board for FTL7. How many different tools does that lever need?", pattern=r"\b(7|seven)\b")
q("counts", "How many operations does the E-string fine tuner EST3 instruction have?", pattern=r"\b(6|six)\b")
q("counts", "How many different part numbers go into the side-mount bracket SMB5?", pattern=r"\b(6|six)\b")
q("counts", "Counting each tool once, how many distinct tools are used on the chin rest clamp CRK4?", pattern=r"\b(6|six)\b")
q("counts", "How many operations make up the FTL7 routing from start to end?", pattern=r"\b(8|eight)\b")

# ---------------------------------------------------------------- products_using (6)
q("products_using", "We have only a couple of barrel keys. Which products need one?",
  pattern=both("CRK4", "SMB5"), none=["FTL7", "EST3"])
q("products_using", "The torque screwdriver is due for calibration next week. Which products would that affect?",
  pattern=both("FTL7", "EST3", "SMB5"), none=["CRK4"])
q("products_using", "If the pin press goes down, which of our products can't be built?",
  pattern=both("FTL7", "EST3"), none=["CRK4", "SMB5"])
q("products_using", "Our cork supplier is late with p16501. Which products use that part?",
  pattern=both("CRK4", "SMB5"), none=["FTL7", "EST3"])
q("products_using", "Which products take the fibre washer p16511?",
  pattern=both("FTL7", "EST3"), none=["CRK4", "SMB5"])
q("products_using", "Where is the gap gauge used? I mean which products call for it.",
  pattern=both("CRK4", "SMB5"), none=["FTL7", "EST3"])

# ---------------------------------------------------------------- loose_step (6)
q("loose_step", "On CRK4 there's a stage where the pad adhesive is left to set. What tool is used for that one?",
  all=["press weight"])
q("loose_step", "On the FTL7 lever, what tool does the operator use when the ends of the pivot pin get peened over?",
  all=["riveting hammer"])
q("loose_step", "How long is the bit at the end of FTL7 where the lever gets sealed into its bag?",
  pattern=r"\b10(\.0)?\s*(s\b|sec)")
q("loose_step", "On SMB5, what tool is used where the nut gets run down onto the barrel?",
  all=["nut driver"])
q("loose_step", "On EST3, which part is used at the point where the little washer is slipped over the stud?",
  ids=["p16511"])
q("loose_step", "For the CRK4 step where the upper bracket slides over the barrels, which parts are needed?",
  ids=["p16503", "p16504"])

# ---------------------------------------------------------------- part_ref (5)
q("part_ref", "I found a bin labelled p16504. What is that part and what is it used for?",
  all=["cork lining"])
q("part_ref", "How many of part p16519 go into one SMB5 bracket?", pattern=r"\b(2|two)\b")
q("part_ref", "On the FTL7 lever, how many p16511 are fitted?", pattern=r"\b(2|two)\b")
q("part_ref", "The stores list shows p16513 with no description next to it. What is that part, and where does it go?",
  all=["lever body"])
q("part_ref", "In which operation does p16508 get installed?", all=["Insert thumbscrew"])

# ---------------------------------------------------------------- refuse (8)
q("refuse", "For the takt plan I need the total assembly time of the E-string fine tuner EST3. What is it?", refuse=True)
q("refuse", "How long does pressing the pivot pin take on the E-string fine tuner EST3?", refuse=True)
q("refuse", "What torque should the wood screws on the side-mount bracket SMB5 be tightened to?", refuse=True)
q("refuse", "What does one ebony chin cup cost us?", refuse=True)
q("refuse", "Which supplier delivers the clamp barrels for the chin rest clamps?", refuse=True)
q("refuse", "What is the first operation of the viola fine tuner VFT2?", refuse=True)
q("refuse", "How many operators are staffed on the FTL7 line per shift?", refuse=True)
q("refuse", "What nominal gap in millimetres does the gap gauge check on CRK4?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(r["category"] for r in Q)))
