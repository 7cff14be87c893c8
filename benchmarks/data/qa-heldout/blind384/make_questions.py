"""Write questions.jsonl of the blind384 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
Products: BJP5 (bottle jack pump piston, Markdown), FPP8 (floor jack pump piston, prose text, no
times, document order), RVK3 (jack release valve, xlsx, op codes 10-80), SRV6 (overload relief
valve, PDF, minutes).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*ids):
    """Whole-word pattern: every product ID named, in any order."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# ---- first_last (6)
q("first_last", "I have a fitter rebuilding a BJP5 bottle jack pump piston. Before he picks anything up, "
  "what's the very first operation on the routing?", all=["Clamp piston body"])
q("first_last", "Caller is nearly done with a BJP5 piston. What is the last thing on the list before it "
  "can go back in the jack?", all=["Leak test"])
q("first_last", "Got a workshop building the RVK3 release valve off the spreadsheet. Which op do they kick off with?",
  all=["Load valve body"])
q("first_last", "Someone assembling the floor jack pump piston FPP8 wants to know how the job finishes - "
  "what's the final step?", all=["Visual check"])
q("first_last", "An installer has the SRV6 overload relief valve parts laid out. Where does he start?",
  all=["Clamp valve body"])
q("first_last", "For the SRV6 relief valve, what operation closes out the assembly?",
  all=["Apply locking lacquer"])

# ---- product_tools (5)
q("product_tools", "Technician is getting his bench ready for the BJP5 pump piston. Can you list every tool "
  "he'll need for the whole job?",
  all=["soft-jaw vice", "seal pick", "arbor press", "magnetic pick-up", "torque wrench", "oil brush", "leak test rig"],
  none=["pin punch", "circlip pliers", "valve fixture"])
q("product_tools", "A customer is quoting tooling for the RVK3 jack release valve line. Which tools does the "
  "routing call for, start to finish?",
  all=["valve fixture", "O-ring cone", "grease brush", "magnetic pick-up", "spring tweezers", "torque wrench",
       "pin punch", "leak test rig"],
  none=["arbor press", "seal pick", "lacquer pen"])
q("product_tools", "Fitter doing FPP8 floor jack pistons asks what tools he has to have on hand for the whole build.",
  all=["soft-jaw vice", "seal pick", "pin punch", "circlip pliers", "oil brush", "inspection lamp"],
  none=["torque wrench", "arbor press", "leak test rig"])
q("product_tools", "We're setting up a station for SRV6 overload valves. What tools go on the board for that product?",
  all=["valve fixture", "poppet guide", "spring tweezers", "O-ring cone", "torque wrench", "leak test rig", "lacquer pen"],
  none=["arbor press", "grease brush", "circlip pliers"])
q("product_tools", "On the BJP5 piston the installer thinks one of the tools gets used on more than one step. "
  "Which tool is that?", all=["seal pick"], none=["arbor press", "leak test rig"])

# ---- product_parts (4)
q("product_parts", "Stores is kitting BJP5 pump pistons. Which part numbers go in the kit?",
  ids=["p11740", "p11741", "p11742", "p11743", "p11744", "p11745", "p11746"])
q("product_parts", "The customer wants the full parts list for one RVK3 jack release valve, part numbers please.",
  ids=["p11750", "p11751", "p11752", "p11744", "p11753", "p11754", "p11755"])
q("product_parts", "What parts does a floor jack pump piston FPP8 use? Just need the numbers.",
  ids=["p11756", "p11757", "p11741", "p11758", "p11759"])
q("product_parts", "Purchasing asks which components make up the SRV6 relief valve.",
  ids=["p11747", "p11748", "p11753", "p11751", "p11749"])

# ---- before_after (7)
q("before_after", "On the BJP5, the installer is about to drop the check ball and spring in. Which steps have to be "
  "finished immediately before that one?",
  all=["Fit back-up ring", "Press check valve seat"], none=["Tighten retainer plug", "Oil piston wall", "Leak test"])
q("before_after", "On the BJP5 routing, which operation follows once the check valve seat has been pressed in?",
  all=["Insert check ball and spring"], none=["Leak test", "Oil piston wall"])
q("before_after", "RVK3 release valve: before the release screw gets tightened at op 60, what has to be done? "
  "He wants everything back to the start, not just the ops right before it.",
  all=["Load valve body", "Fit screw O-ring", "Grease screw thread", "Insert valve ball", "Fit seat spring"],
  none=["Fit handle adapter", "Function test"])
q("before_after", "The valve ball is sitting in the seat on an RVK3. What's the next operation after that?",
  all=["Fit seat spring"], none=["Fit screw O-ring", "Function test"])
q("before_after", "Caller has just tightened the adjusting screw on an SRV6. Which step comes straight after?",
  all=["Set opening pressure"], none=["Clamp valve body", "Insert poppet"])
q("before_after", "SRV6 question: does the O-ring on the adjusting screw (step 4) have to wait until the poppet "
  "has been put in?", yes=False)
q("before_after", "FPP8 floor jack piston - the pivot pin is in. What's still left to do from here until it's finished?",
  all=["Fit circlips", "Oil piston", "Visual check"],
  none=["Clamp pump piston", "Fit wiper seal", "Fit U-cup seal"])

# ---- times (7)
q("times", "How long should it take to do the retainer plug tightening on the BJP5?",
  pattern=r"\b90\b|\b1[.,]5 ?min")
q("times", "The planner wants the total assembly time for one BJP5 pump piston, all steps added up.",
  pattern=r"\b430\b|\b7 ?min(ute)?s?,? (and )?10\b")
q("times", "On the RVK3 sheet, how long is op 70 allowed?", pattern=r"\b40\b")
q("times", "What's the total work content for an RVK3 release valve?",
  pattern=r"\b260\b|\b4 ?min(ute)?s?,? (and )?20\b")
q("times", "For SRV6, the bit where they dial in the opening pressure on the rig - how much time is that?",
  pattern=r"\b120\b|\b2 ?min")
q("times", "Customer asks how long a complete SRV6 relief valve takes to put together.",
  pattern=r"\b420\b|\b7 ?min")
q("times", "How much time is budgeted for pressing the check valve seat into the BJP5 piston?",
  pattern=r"\b60\b|\b1 ?min")

# ---- counts (6)
q("counts", "How many steps are there on the BJP5 bottle jack piston routing?", pattern=r"\b8\b|\beight\b")
q("counts", "Installer asks how many operations the FPP8 floor jack piston has.", pattern=r"\b7\b|\bseven\b")
q("counts", "How many different tools does the RVK3 release valve need?", pattern=r"\b8\b|\beight\b")
q("counts", "Count of parts in an SRV6, please - how many are listed?", pattern=r"\b5\b|\bfive\b")
q("counts", "For the FPP8, how many different part numbers are there on the instruction?", pattern=r"\b5\b|\bfive\b")
q("counts", "How many separate tools does someone need to build a BJP5?", pattern=r"\b7\b|\bseven\b")

# ---- products_using (6)
q("products_using", "A customer is asking which of our products are built with a soft-jaw vice.",
  pattern=both("BJP5", "FPP8"), none=["RVK3", "SRV6"])
q("products_using", "Which assemblies need the torque wrench somewhere in the process?",
  pattern=both("BJP5", "RVK3", "SRV6"), none=["FPP8"])
q("products_using", "The steel ball p11744 is on back-order. Which products does that hold up?",
  pattern=both("BJP5", "RVK3"), none=["FPP8", "SRV6"])
q("products_using", "Which products go in with the seat spring p11753?",
  pattern=both("RVK3", "SRV6"), none=["BJP5", "FPP8"])
q("products_using", "Our pin punch is out for repair. Which products can't be built without it?",
  pattern=both("RVK3", "FPP8"), none=["BJP5", "SRV6"])
q("products_using", "Quality flagged a batch of U-cup seals, p11741. Where is that part used?",
  pattern=both("BJP5", "FPP8"), none=["RVK3", "SRV6"])

# ---- loose_step (6)
q("loose_step", "On the BJP5, for the bit where the little ball and the spring get dropped in, what tool do they use?",
  all=["magnetic pick-up"])
q("loose_step", "RVK3 - when they put the handle adapter on and pin it, which parts go in at that step?",
  ids=["p11754", "p11755"])
q("loose_step", "SRV6: the step where they dab lacquer over the screw head - what do they do it with?",
  all=["lacquer pen"])
q("loose_step", "FPP8: the installer is at the point where the wiper goes onto the piston neck. Which step number is that?",
  pattern=r"\b(2|two)\b|\bsecond\b")
q("loose_step", "For the job on the BJP5 where the cup seal gets stretched into the groove, which tool is needed?",
  all=["seal pick"])
q("loose_step", "On the RVK3, the spring that sits on top of the ball - what's that step called and what's the spring's part number?",
  all=["Fit seat spring"], ids=["p11753"])

# ---- part_ref (5)
q("part_ref", "Installer has a bag labelled p11743 for the BJP5. What is that part?", all=["check valve seat"])
q("part_ref", "How many of p11759 go into one FPP8?", pattern=r"\b2\b|\btwo\b")
q("part_ref", "Which step on the RVK3 sheet lists p11752?", all=["Fit screw O-ring"])
q("part_ref", "What is p11749?", all=["adjusting screw"])
q("part_ref", "Caller has p11756 in his FPP8 kit. Is that the base part?", yes=True)

# ---- refuse (8)
q("refuse", "How long does it take to assemble a whole FPP8 floor jack piston?", refuse=True)
q("refuse", "On the FPP8, how many seconds are allowed for fitting the circlips?", refuse=True)
q("refuse", "What torque figure should the retainer plug on the BJP5 be done up to?", refuse=True)
q("refuse", "At what pressure is the SRV6 relief valve supposed to open?", refuse=True)
q("refuse", "Which grade of hydraulic oil should be brushed on the BJP5 piston wall?", refuse=True)
q("refuse", "Who supplies the release screw for the RVK3?", refuse=True)
q("refuse", "Customer wants the assembly steps for the XJ9 trolley jack saddle. Can you send them?", refuse=True)
q("refuse", "What size is the O-ring on the SRV6 adjusting screw - inner diameter and cross-section?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(r["category"] for r in Q)))
