"""Write questions.jsonl of the blind63 held-out set (run from this folder)."""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def every(*ids):
    """A whole-word pattern that needs every product ID, in any order."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = [
    # first_last
    ("first_last", "Good morning, I am setting up the new gearbox cell on line 3 and need to brief the operator at the first station. "
     "Could you tell me which operation the SMG4 stand mixer gearbox starts with?", {"all": ["Mount gearbox housing"]}),
    ("first_last", "Hello, we are planning the end-of-line station for the mixer gearboxes. For SMG4, what is the very last "
     "operation carried out before the unit leaves the cell?", {"all": ["Run-in test"]}),
    ("first_last", "Hi team, the burr set for the coffee grinder is new to us. When an operator picks up a CGB2 job, "
     "what is the first thing they do?", {"all": ["Clamp burr carrier"]}),
    ("first_last", "Dear colleagues, I need to know where the CGB2 burr set routing finishes, since we want the final "
     "check close to the packing bench. Which operation closes it out?", {"all": ["Grind test"]}),
    ("first_last", "Hello, quick one about the blender jar base. Our kitting list has to match the opening operation, "
     "so which step comes first on BJB7?", {"all": ["Place jar base"]}),
    ("first_last", "Hi, we are moving the water supply for the blender line. On the BJB7 jar base, what do the operators do "
     "at the very end of the sequence?", {"all": ["Leak test"]}),
    # product_tools
    ("product_tools", "Good afternoon, I am preparing the tool board for the mixer gearbox cell. Could you list every tool "
     "the SMG4 routing calls for, from start to finish?",
     {"all": ["housing fixture", "arbor press", "shaft guide", "gear tweezers", "grease dispenser", "torque driver", "gearbox test stand"]}),
    ("product_tools", "Hello, purchasing asked me which tools we need to buy or borrow for the coffee grinder burr set. "
     "What tools are used anywhere in the CGB2 assembly?",
     {"all": ["burr fixture", "arbor press", "burr wrench", "grease dispenser", "torque driver", "feeler gauge", "grind test rig"]}),
    ("product_tools", "Hi, we are laying out the blender jar base bench next week. Which tools does an operator need over "
     "the whole BJB7 job?",
     {"all": ["base nest", "seal press", "blade holder", "torque driver", "gasket roller", "leak test rig"]}),
    ("product_tools", "Dear all, the test stands are booked separately from the hand tools. On SMG4, the run-in at the end: "
     "what equipment does that step use?", {"all": ["gearbox test stand"]}),
    ("product_tools", "Hello, on the CGB2 burr set there is a step where the grind gap is set. Which tool do they use for it?",
     {"all": ["feeler gauge"]}),
    # product_parts
    ("product_parts", "Good morning, logistics wants a complete parts list with part numbers for the stand mixer gearbox. "
     "Which parts go into SMG4?", {"ids": ["p6201", "p6202", "p6203", "p6204", "p6205", "p6206", "p6207", "p6208"]}),
    ("product_parts", "Hello, I am filling in the kanban cards for the coffee grinder burr set. Could you give me all the "
     "part numbers used on CGB2?", {"ids": ["p6220", "p6221", "p6222", "p6223", "p6224", "p6206", "p6208"]}),
    ("product_parts", "Hi, our supermarket for the blender line needs every component of the jar base. What parts, with "
     "their numbers, does BJB7 consume?", {"ids": ["p6240", "p6241", "p6242", "p6243", "p6244", "p6245", "p6208"]}),
    ("product_parts", "Dear colleagues, on the mixer gearbox there is the step where the planet gears are fitted. "
     "Which parts are needed at that step of SMG4?", {"ids": ["p6204", "p6205"]}),
    # before_after
    ("before_after", "Hello, I am checking the precedence for the gearbox line balance. On SMG4, which operations feed "
     "directly into applying the gear grease, i.e. are its immediate predecessors?",
     {"all": ["Insert worm shaft", "Fit planetary gears"], "none": ["Close gearbox cover", "Run-in test"]}),
    ("before_after", "Hi, on the SMG4 gearbox we would like to start the planetary gears at a second station. "
     "What has to be completed before fitting the planetary gears can begin?",
     {"all": ["Mount gearbox housing"], "none": ["Press input bearing", "Insert worm shaft"]}),
    ("before_after", "Good afternoon, a question about SMG4. Once the input bearing has been pressed in, which operation "
     "follows immediately after that step?", {"all": ["Insert worm shaft"], "none": ["Fit planetary gears"]}),
    ("before_after", "Hello, for the coffee grinder burr set I need the full chain, not just the neighbours. "
     "Which operations on CGB2 must all be finished before the burr halves are joined?",
     {"all": ["Clamp burr carrier", "Press carrier bearing", "Fit conical burr", "Mount ring burr", "Lubricate adjustment thread"],
      "none": ["Set grind gap", "Grind test"]}),
    ("before_after", "Hi, in the CGB2 routing the ring burr gets mounted into the collar. What is the next operation "
     "directly after that one?", {"all": ["Lubricate adjustment thread"], "none": ["Fit conical burr", "Press carrier bearing"]}),
    ("before_after", "Dear team, we want to run two operators in parallel on the burr set. On CGB2, does fitting the "
     "conical burr have to wait until the ring burr has been mounted?", {"yes": False}),
    ("before_after", "Hello, the blender jar base has no branches as far as I can tell. On BJB7, which step comes right "
     "before the base gasket is fitted?", {"all": ["Screw drive coupling"], "none": ["Fix base plate", "Leak test"]}),
    # times
    ("times", "Good morning, I am entering standard times into the balancing sheet. How long is step 4 of SMG4 supposed to take?",
     {"pattern": r"\b90\b"}),
    ("times", "Hello, for the takt calculation of the gearbox cell I need the sum of all operation times on SMG4. "
     "What is the total?", {"pattern": r"\b415\b"}),
    ("times", "Hi, on the stand mixer gearbox, the worm shaft goes in early on. How much time is allowed for that?",
     {"pattern": r"\b60\b|\b1 min"}),
    ("times", "Dear colleagues, what is the overall work content of one blender jar base BJB7, adding up every step?",
     {"pattern": r"\b340\b"}),
    ("times", "Hello, the leak test on the blender jar base looks like our bottleneck. How long does it take on BJB7?",
     {"pattern": r"\b120\b|\b2 min"}),
    ("times", "Hi, quick time check on BJB7. The second step of the jar base, how many seconds is it planned at?",
     {"pattern": r"\b40\b"}),
    ("times", "Good afternoon, on SMG4 the cover is closed and screwed down near the end. What is the time for that step?",
     {"pattern": r"\b50\b"}),
    # counts
    ("counts", "Hello, I am sizing the gearbox cell. How many steps are there in the SMG4 routing altogether?",
     {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Hi, the burr set instruction seems longer than the others. How many operations does CGB2 have?",
     {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "Dear team, for the tool budget of the blender line: how many different tools does the BJB7 jar base use?",
     {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "Hello, same question for the coffee grinder burr set. How many distinct tools appear in the CGB2 assembly?",
     {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Good morning, logistics is counting bin locations for the mixer gearbox. How many different part numbers "
     "does SMG4 need?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "Hi, and for the blender jar base: how many distinct part numbers are used on BJB7?",
     {"pattern": r"\b7\b|\bseven\b"}),
    # products_using
    ("products_using", "Hello, we only have a few calibrated torque drivers. Which of our products need a torque driver "
     "somewhere in their assembly?", {"pattern": every("smg4", "cgb2", "bjb7")}),
    ("products_using", "Hi, the arbor press is going in for maintenance next week. Which products will be affected "
     "because they use it?", {"pattern": every("smg4", "cgb2"), "none": ["bjb7"]}),
    ("products_using", "Dear colleagues, we want to share one grease dispenser between cells. Which products call for "
     "the grease dispenser?", {"pattern": every("smg4", "cgb2"), "none": ["bjb7"]}),
    ("products_using", "Hello, our supplier of M4 screws announced a delay. Which products use part p6208?",
     {"pattern": every("smg4", "cgb2", "bjb7")}),
    ("products_using", "Hi, the food-grade grease p6206 has a new batch and quality wants to know where it goes. "
     "Which products is it used in?", {"pattern": every("smg4", "cgb2"), "none": ["bjb7"]}),
    ("products_using", "Good afternoon, we are thinking of moving the seal press to another hall. Which products would "
     "that affect?", {"pattern": every("bjb7"), "none": ["smg4", "cgb2"]}),
    # loose_step
    ("loose_step", "Hello, on the blender jar base there is the bit where the seal gets pressed into the middle of the "
     "base. Which operation is that?", {"all": ["Press shaft seal"]}),
    ("loose_step", "Hi, on the mixer gearbox, near the end they put the lid on and screw it shut. What is that operation "
     "called in the routing?", {"all": ["Close gearbox cover"]}),
    ("loose_step", "Dear team, on the burr set there is the part where somebody adjusts the distance between the two "
     "burrs. Which tool do they use for it?", {"all": ["feeler gauge"]}),
    ("loose_step", "Hello, on CGB2 someone greases the thread of the collar. What is that step called?",
     {"all": ["Lubricate adjustment thread"]}),
    ("loose_step", "Hi, on the blender base an operator stretches a rubber ring around the rim. Which part number is "
     "used there?", {"ids": ["p6244"]}),
    ("loose_step", "Good morning, on the stand mixer gearbox, where the worm gear shaft is pushed through the bearing, "
     "how long does that take?", {"pattern": r"\b60\b|\b1 min"}),
    # part_ref
    ("part_ref", "Hello, I found a bin labelled p6243 on the blender line and nobody knows what it is. What is that "
     "part and what is it for?", {"all": ["drive coupling"]}),
    ("part_ref", "Hi, for the mixer gearbox kit: how many pieces of p6204 go into one SMG4?", {"pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "Dear colleagues, the burr set BOM lists p6224. What is this part?", {"all": ["adjustment collar"]}),
    ("part_ref", "Hello, on the blender jar base, how many of p6208 are fitted per unit of BJB7?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "Hi, on CGB2, in which operation does p6221 get fitted?", {"all": ["Press carrier bearing"]}),
    # refuse
    ("refuse", "Hello, marketing asked about the gearbox. What gear ratio does the SMG4 stand mixer gearbox have?", {"refuse": True}),
    ("refuse", "Hi, I need to put the burr set into the balancing sheet. How long does it take to set the grind gap on CGB2?", {"refuse": True}),
    ("refuse", "Dear team, what is the total assembly time of one CGB2 coffee grinder burr set?", {"refuse": True}),
    ("refuse", "Hello, on the blender jar base, to what torque in Nm is the drive coupling tightened?", {"refuse": True}),
    ("refuse", "Hi, purchasing wants to know: who supplies the shaft seal for the blender jar base?", {"refuse": True}),
    ("refuse", "Good morning, how many grams of grease are dosed on the mixer gearbox gears?", {"refuse": True}),
    ("refuse", "Hello, what hourly output does the blender jar base line reach with two operators?", {"refuse": True}),
    ("refuse", "Hi, we may take on a toaster carriage next year. What is the first operation of the toaster carriage TCR9?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
