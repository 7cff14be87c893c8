"""Write questions.jsonl for held-out set blind164 (written blind; see README.md)."""
import json
from pathlib import Path


def allp(*products):
    """Pattern: every product named as a whole word (cm1 does not match cm13)."""
    return "(?s)" + "".join(rf"(?=.*\b{p}\b)" for p in products)


Q = [
    # first_last (6) - connectors are one line in document order
    ("first_last", "line 2 running cm4 today. what's the very first thing done to it?",
     {"all": ["Laser marking"]}),
    ("first_last", "cm13 lot almost through, shift ending. which op closes out the routing on cm13, the last one?",
     {"all": ["Withstand voltage test"]}),
    ("first_last", "new operator starting on cm2 this morning. what does she start with on that connector? pls advise",
     {"all": ["Install contact"], "none": ["Laser marking"]}),
    ("first_last", "cm16 kits staged at station 1. need to know the opening operation for cm16.",
     {"all": ["Break off"]}),
    ("first_last", "reel of carrier tape loaded for cm19. is there anything before it, i.e. what is step one on cm19?",
     {"all": ["Carrier tape break-off"]}),
    ("first_last", "cm17 gauges calibrated. what's the final op on cm17 before it leaves the cell?",
     {"all": ["High-pressure air blow"]}),
    # product_tools (5)
    ("product_tools", "prv1 build paused at bonnet. tool crib wants the full list of tools the valve needs, all ops.",
     {"all": ["O-ring tool", "pressing tool", "general tool", "thread tightening tool"]}),
    ("product_tools", "cm4 moving to line 3 next week. which tools/equipment go with it?",
     {"all": ["press", "continuity tester"]}),
    ("product_tools", "cm17 audit tomorrow. list every tool or tester the cm17 process calls for pls",
     {"all": ["go/no-go gauge", "test fixture", "DP series"]}),
    ("product_tools", "cm13 cell being set up from scratch. what tools do we need at the bench for cm13?",
     {"all": ["electric screwdriver", "withstand voltage fixture"]}),
    ("product_tools", "cm3 running on the auto line. what equipment does cm3 use?",
     {"all": ["automation equipment"]}),
    # product_parts (4) - exact sets of part IDs
    ("product_parts", "prv1 kitting short this shift. give me every part number that goes into the valve.",
     {"ids": ["p201", "p202", "p203", "p204", "p205", "p206", "p207", "p208", "p209", "p210", "p211", "p212"]}),
    ("product_parts", "cm1 BOM check before restart. which part numbers does cm1 use, all steps?",
     {"ids": ["p44", "p76", "p23", "p54", "p55", "p2", "p30", "p53", "p46", "p65", "p17"]}),
    ("product_parts", "cm13 material staged at line 4. need the complete parts list for cm13 with part nos.",
     {"ids": ["p12", "p56", "p2", "p84"]}),
    ("product_parts", "cm4 picking list got lost. what parts (numbers) are needed to build one cm4?",
     {"ids": ["p37", "p34", "p16", "p4", "p45"]}),
    # before_after (7) - prv1 by its After column, connectors by document order
    ("before_after", "prv1 build paused at bonnet. before the spring assembly goes on, which ops have to be finished right before it?",
     {"all": ["Install diaphragm", "Install spring seat"], "none": ["Pre-tighten bonnet", "Apply torque"]}),
    ("before_after", "prv1: torque wrench station waiting. what op directly precedes apply torque?",
     {"all": ["Install spring assembly"], "none": ["Pre-tighten bonnet"]}),
    ("before_after", "prv1 stem sub-assy backed up. everything that must be done (all the way back) before the stem assembly can be installed into the body?",
     {"all": ["Install stem O-ring", "Insert valve stem", "Press-fit guide bushing"],
      "none": ["Install seat O-ring", "Press-fit valve seat", "Tighten lock nut", "Install diaphragm"]}),
    ("before_after", "prv1 spring assembly done on 3 units. which ops can follow it directly?",
     {"all": ["Pre-tighten bonnet", "Apply torque"], "none": ["Tighten lock nut"]}),
    ("before_after", "prv1 diaphragms arrived. what has to happen immediately before the diaphragm is put in?",
     {"all": ["Tighten lock nut"], "none": ["Install spring seat"]}),
    ("before_after", "cm7 snap-fit station running. what's the next step after snap-fit on cm7?",
     {"all": ["Post-snap claw check"]}),
    ("before_after", "cm4 hipot tester free now. which step comes right before the withstand voltage test on cm4?",
     {"all": ["Continuity test"], "none": ["Template inspection"]}),
    # times (7) - prv1 only (the connectors state no times), seconds as stored
    ("times", "prv1 line balancing today. how long is op 90?",
     {"pattern": r"\b138\b|2\.3 min"}),
    ("times", "prv1 last op keeps overrunning. what's the standard time for tightening the lock nut?",
     {"pattern": r"\b58\b"}),
    ("times", "prv1 quote for customer. total assembly time for one valve, all ops added up?",
     {"pattern": r"\b1,?135\b|18\.9\d* min"}),
    ("times", "prv1 bonnet station. how many seconds for the step where the bonnet gets torqued up to spec?",
     {"pattern": r"\b78\b"}),
    ("times", "prv1 op 40 operator asking. what time is allowed for op 40?",
     {"pattern": r"\b94\b"}),
    ("times", "prv1 slow at op 110. need to know the time for op 110.",
     {"pattern": r"\b147\b"}),
    ("times", "prv1 press cell. how long does pressing the guide bushing into the body take?",
     {"pattern": r"\b102\b"}),
    # counts (6)
    ("counts", "prv1 traveller being printed. how many operations does the valve have in total?",
     {"pattern": r"\b12\b"}),
    ("counts", "cm16 new hire training. how many steps is the cm16 process?",
     {"pattern": r"\b28\b"}),
    ("counts", "cm19 work instruction reprint. number of steps on cm19?",
     {"pattern": r"\b23\b"}),
    ("counts", "prv1 tool board being made. how many different tools does prv1 need?",
     {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "cm12 spring bin low. how many positioning springs go in one cm12?",
     {"pattern": r"\b14\b"}),
    ("counts", "cm15 claws short. how many positioning claws per cm15?",
     {"pattern": r"\b3\b|\bthree\b"}),
    # products_using (6)
    ("products_using", "electric screwdriver battery died on line 1. which products need the electric screwdriver?",
     {"pattern": allp("cm1", "cm13", "cm14")}),
    ("products_using", "screw supplier late with p84. which connectors does that hit?",
     {"pattern": allp("cm13", "cm14")}),
    ("products_using", "automation cell down for maintenance. which products are run on the automation equipment?",
     {"pattern": allp("cm2", "cm3")}),
    ("products_using", "foolproof base cracked, spare on order. which connectors use the foolproof base?",
     {"pattern": allp("cm7", "cm10", "cm11")}),
    ("products_using", "thread tightening tool out for repair. what product(s) use it?",
     {"pattern": r"\bprv1\b"}),
    ("products_using", "inspection plate p63 sent to metrology. which products get inspected with it?",
     {"pattern": allp("cm8", "cm9")}),
    # loose_step (6)
    ("loose_step", "prv1 o-rings in. for the bit where the o-ring goes onto the stem, what tool do they use?",
     {"all": ["O-ring tool"]}),
    ("loose_step", "prv1 press cell. the step where the bushing gets pushed into the body, which parts are involved?",
     {"ids": ["p203", "p211"]}),
    ("loose_step", "cm15 camera station. at the step where they look at the claws under the camera, what device is that?",
     {"all": ["CCD"]}),
    ("loose_step", "cm14 oil bath topped up. the step where the part gets dunked in oil, what's it dipped in?",
     {"all": ["electronic oil"]}),
    ("loose_step", "cm8 pressing contacts flush with the insulator. what press is used for that?",
     {"all": ["pneumatic press"]}),
    ("loose_step", "cm13 fastening step (screws and nuts). which screw part goes in there?",
     {"ids": ["p84"]}),
    # part_ref (5)
    ("part_ref", "prv1 kit has a p211 left over. what is p211?",
     {"all": ["guide bushing"]}),
    ("part_ref", "cm1 line asking. how many of p2 go into one cm1?",
     {"all": ["wire pressing frame"], "pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "found a bag of p17 on line 1. what is p17 for?",
     {"all": ["screw"]}),
    ("part_ref", "drum of p83 delivered. what is p83 and where is it used?",
     {"all": ["electronic oil"]}),
    ("part_ref", "cm10 running. how many p25 per unit?",
     {"pattern": r"\b6\b|\bsix\b"}),
    # refuse (8) - no part ID in any of these
    ("refuse", "cm7 line balance. how long does the snap-fit take on cm7?", {"refuse": True}),
    ("refuse", "cm2 customer wants a cycle time. what's the total assembly time for cm2?", {"refuse": True}),
    ("refuse", "prv1 torque wrench needs setting. what torque value (Nm) for the bonnet?", {"refuse": True}),
    ("refuse", "prv1 bonnets low. who is the supplier for the bonnet?", {"refuse": True}),
    ("refuse", "cm4 marking faint. what laser power setting is specified for the marking?", {"refuse": True}),
    ("refuse", "cm3 staffing plan. how many operators are assigned to the cm3 line?", {"refuse": True}),
    ("refuse", "cm16 solder joints cold. how many seconds should the soldering take per wire?", {"refuse": True}),
    ("refuse", "cm20 samples arrived from the customer. what's the first step on cm20?", {"refuse": True}),
]

out = Path(__file__).with_name("questions.jsonl")
with out.open("w") as f:
    for cat, q, e in Q:
        f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
print(len(Q), "questions ->", out)
