"""Write questions.jsonl of the blind584 held-out set (run from this folder).

Every expectation follows the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*ids):
    """Whole-word pattern: every product ID in ids is named (anywhere in the answer)."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (6)
q("first_last", "I've got a technician on the phone who's about to start a batch of FGK27 fan guard clips. "
  "What's the very first operation he should be doing?", all=["Load clip body"])
q("first_last", "Caller from the bracket cell says his MBX63 is nearly finished. Which operation is the last one "
  "on that routing?", all=["Final inspection"])
q("first_last", "The lady building the FCL58 wire clips wants to know which step the job opens with.",
  all=["Load wire form"])
q("first_last", "For the slide rail motor bracket MMR41 - he's asking what the final thing on the list is before "
  "the bracket goes to packing.", all=["Check slide travel"])
q("first_last", "Quick one on the snap-on fan guard clip: which operation closes out the FGK27 routing?",
  all=["Pull test"])
q("first_last", "A new starter on the MMR41 line doesn't know where to begin. What does he do first?",
  all=["Position rail base"])

# product_tools (5)
q("product_tools", "Technician is setting up a station for FGK27 and wants a full list of the tools he'll need "
  "for the whole job.", all=["clip fixture", "clip press", "pad applicator", "crimping pliers",
                             "sleeve expander", "pull tester"])
q("product_tools", "He's building MBX63 motor brackets tomorrow and asked me which tools the routing calls for, "
  "all of them please.", all=["bracket fixture", "insert press", "torque driver", "isolator tool", "nut runner",
                              "label printer", "inspection mirror"])
q("product_tools", "The FCL58 clip: what tooling should be laid out at the bench to get through every step?",
  all=["bending fixture", "loop bender", "clip press", "pad applicator", "dip tank", "pull tester"])
q("product_tools", "Could you tell me every tool used to assemble MMR41? The guy doing the tool crib check is "
  "waiting on it.", all=["bracket fixture", "slot gauge", "torque driver", "nut runner", "feeler gauge"])
q("product_tools", "Someone in maintenance is asking what tools the snap-on fan guard clip needs from start to "
  "finish.", all=["clip fixture", "clip press", "pad applicator", "crimping pliers", "sleeve expander",
                  "pull tester"])

# product_parts (4)
q("product_parts", "Stores wants the full parts list for one FGK27 clip, part numbers included.",
  ids=["p15080", "p15081", "p15082", "p15083", "p15084", "p15085"])
q("product_parts", "He is kitting for the MBX63 and needs every part number that goes into it.",
  ids=["p15086", "p15087", "p15088", "p15089", "p15090", "p15091", "p15092", "p15093", "p15094"])
q("product_parts", "What parts go into the wire guard retaining clip FCL58? She'd like the numbers.",
  ids=["p15095", "p15081", "p15082", "p15096"])
q("product_parts", "Customer's technician asks which components he has to pull from the racks to build an MMR41.",
  ids=["p15097", "p15098", "p15099", "p15089", "p15092"])

# before_after (7)
q("before_after", "On FGK27 he's about to slide the grip sleeve on. What has to be finished directly before that "
  "step?", all=["Fit damping pad", "Crimp wire hooks"], none=["Pull test"])
q("before_after", "He's just stuck the damping pad on an FGK27 clip. Which operation has been waiting on that one, "
  "i.e. can only start once the pad is on?", all=["Slide on grip sleeve"], none=["Set retaining pin", "Insert spring tongue"])
q("before_after", "For the MBX63, the technician wants to know which operations must be done right before he "
  "can attach the motor cradle.", all=["Bolt side gusset", "Mount rubber isolators"],
  none=["Fit earth strap", "Apply type label"])
q("before_after", "MBX63 again: what needs doing, all the way back, before the rubber isolators can go in?",
  all=["Press threaded inserts", "Clamp base plate"], none=["Bolt side gusset"])
q("before_after", "On the FCL58, once the retaining loop is bent, what can he move on to straight after?",
  all=["Press spring tongue", "Fit damping pads"], none=["Load wire form"])
q("before_after", "She wants to know everything that has to be done on an FCL58 by the time she dips the wire "
  "ends.", all=["Load wire form", "Bend retaining loop", "Press spring tongue", "Fit damping pads"],
  none=["Pull test"])
q("before_after", "The MMR41 fitter has the slide nuts in. What does he do right after that?",
  all=["Fit tension screw"], none=["Position rail base"])

# times (7)
q("times", "How long is allowed for crimping the wire hooks on the FGK27?", pattern=r"\b90\b|\b1[.,]5 ?min")
q("times", "Planner is asking what the total assembly time of one FGK27 clip adds up to.",
  pattern=r"\b360\b|\b6 ?min")
q("times", "On the MBX63 routing, what's the standard time for op 40?", pattern=r"\b80\b")
q("times", "What does the whole MBX63 bracket take if you add up every operation?",
  pattern=r"\b455\b|\b7 ?min\w*,? (and )?35")
q("times", "He says the third step of the MMR41 is taking him ages - what time does the instruction give "
  "for it?", pattern=r"\b60\b|\b1 ?min")
q("times", "The customer wants the total build time for one MMR41 slide rail bracket.",
  pattern=r"\b300\b|\b5 ?min")
q("times", "On MMR41, how long should it take to run the flange nuts down on the rail clamps?",
  pattern=r"\b50\b")

# counts (6)
q("counts", "How many steps does the FGK27 instruction have in total?", pattern=r"\b7\b|\bseven\b")
q("counts", "Stores asks how many different part numbers the MBX63 bracket uses.", pattern=r"\b9\b|\bnine\b")
q("counts", "How many different tools are needed to build an FCL58?", pattern=r"\b6\b|\bsix\b")
q("counts", "Technician wants to know how many operations there are on the MMR41 from start to finish.",
  pattern=r"\b6\b|\bsix\b")
q("counts", "Number of distinct tools on the MBX63 routing? He's counting up the tool boards.",
  pattern=r"\b7\b|\bseven\b")
q("counts", "How many separate part numbers make up one MMR41?", pattern=r"\b5\b|\bfive\b")

# products_using (6)
q("products_using", "The clip press on line 2 has gone down. He wants to know which products need it.",
  pattern=both("FGK27", "FCL58"), none=["MBX63", "MMR41"])
q("products_using", "Which of our products use a torque driver somewhere in their assembly?",
  pattern=both("MBX63", "MMR41"), none=["FGK27", "FCL58"])
q("products_using", "Purchasing asks which assemblies part p15082 goes into.",
  pattern=both("FGK27", "FCL58"), none=["MBX63", "MMR41"])
q("products_using", "We're short of p15092. Which products would that hold up?",
  pattern=both("MBX63", "MMR41"), none=["FGK27", "FCL58"])
q("products_using", "The pull tester is off for calibration next week - which products get tested on it?",
  pattern=both("FGK27", "FCL58"), none=["MBX63", "MMR41"])
q("products_using", "He's asking which products are built with the M6 hex screws.",
  pattern=both("MBX63", "MMR41"), none=["FGK27", "FCL58"])

# loose_step (6)
q("loose_step", "On FGK27, for the bit where the PVC sleeve gets stretched and pushed over the shank, what tool "
  "does he use?", all=["sleeve expander"])
q("loose_step", "What does the FGK27 technician squeeze the two little hooks onto the front of the clip with?",
  all=["crimping pliers"])
q("loose_step", "MBX63 - the step where the rubber mounts get pushed into the plate. Which tool is that done "
  "with?", all=["isolator tool"])
q("loose_step", "On the MBX63, what's the operation called where they put the sticker on the gusset?",
  all=["Apply type label"])
q("loose_step", "For the FCL58, she wants to know what equipment is used when the ends of the wire get dunked "
  "in plastic.", all=["dip tank"])
q("loose_step", "On the MMR41, when he threads the long screw through the end block, which part number is that?",
  pattern=r"\bp15099\b")

# part_ref (5)
q("part_ref", "What is part p15084? He's found a bag of them at the clip station.", all=["wire hook"])
q("part_ref", "How many of p15087 go into one MBX63 bracket?", pattern=r"\b4\b|\bfour\b")
q("part_ref", "Technician asks what p15096 is used for.", all=["PVC coating"])
q("part_ref", "How many p15082 does a single FCL58 clip need?", pattern=r"\b2\b|\btwo\b")
q("part_ref", "At which operation on the MBX63 does p15093 get fitted?", all=["Fit earth strap"])

# refuse (8)
q("refuse", "What torque should the flange nuts on the MBX63 motor cradle be tightened to?", refuse=True)
q("refuse", "She asks how long the pull test on the FCL58 clip is supposed to take.", refuse=True)
q("refuse", "Who supplies the rubber isolators for the MBX63? Purchasing wants the vendor name.", refuse=True)
q("refuse", "Customer asks what the first step is on the FGK31 clip.", refuse=True)
q("refuse", "How long does the PVC coating on the FCL58 wire ends have to dry before the pull test?",
  refuse=True)
q("refuse", "Finance wants to know the unit cost of one FGK27 fan guard clip.", refuse=True)
q("refuse", "Which motor frame sizes can be mounted on the MMR41 slide rail bracket?", refuse=True)
q("refuse", "How many operators are supposed to staff the MMR41 station per shift?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for row in Q:
            f.write(json.dumps(row, ensure_ascii=False) + "\n")
    print(len(Q), "questions")
