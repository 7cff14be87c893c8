"""Write questions.jsonl of the blind292 held-out set (run from this folder). Expectations follow
the documents in docs/ and what `kb show <ID> --json` prints (times in seconds as stored)."""

import json
from pathlib import Path

CDO8_ALL_BEFORE_TEST = ["Mount base plate", "Fit gear motor", "Press drive pulley", "Mount idler pulley",
                        "Route toothed belt", "Attach hanger brackets", "Connect door controller"]

Q = [
    # first_last
    ("first_last", "Setting up a CDO8 car door operator on the bench - which operation do I begin with?",
     {"all": ["Mount base plate"]}),
    ("first_last", "What's the very last thing done on the CDO8 before it leaves the bench?", {"all": ["Cycle test"]}),
    ("first_last", "On the TRU3 roller unit, what's step one?", {"all": ["Clamp carriage body"]}),
    ("first_last", "How does the TRU3 track roller assembly finish up?", {"all": ["Rolling check"]}),
    ("first_last", "I'm rebuilding a VCP2 vane coupler. Where do I start?", {"all": ["Fix coupler base"]}),
    ("first_last", "final op on the vane coupler vcp2?", {"all": ["Stroke test"]}),
    # product_tools
    ("product_tools", "Packing a tool bag for the CDO8 operator build - which tools will I need overall?",
     {"all": ["torque wrench", "arbor press", "hex key set", "belt tension gauge", "ESD screwdriver", "force gauge"]}),
    ("product_tools", "What tooling does the TRU3 roller unit call for, start to finish?",
     {"all": ["roller fixture", "arbor press", "hex key set", "torque wrench", "feeler gauge", "test track"]}),
    ("product_tools", "list the tools used on VCP2",
     {"all": ["bench fixture", "hex key set", "spring hook", "torque wrench", "force gauge"]}),
    ("product_tools", "Do I need to bring the arbor press for a vane coupler VCP2 job?", {"yes": False}),
    ("product_tools", "For the CDO8, apart from the torque wrench, what other tools are on the list?",
     {"all": ["arbor press", "hex key set", "belt tension gauge", "ESD screwdriver", "force gauge"]}),
    # product_parts
    ("product_parts", "Give me the full parts list for the CDO8 car door operator, with part numbers.",
     {"ids": ["p10220", "p10221", "p10222", "p10223", "p10224", "p10225", "p10226", "p10227", "p10228"]}),
    ("product_parts", "Which parts go into a TRU3 roller unit?",
     {"ids": ["p10230", "p10231", "p10232", "p10233", "p10234", "p10221"]}),
    ("product_parts", "Parts for VCP2 please - every part number.",
     {"ids": ["p10235", "p10236", "p10237", "p10238", "p10239", "p10221"]}),
    ("product_parts", "What's the base part the whole vane coupler is built on?",
     {"ids": ["p10235"], "all": ["coupler base plate"]}),
    # before_after
    ("before_after", "On the CDO8, the belt can't go on until what's been done?",
     {"all": ["Press drive pulley", "Mount idler pulley"], "none": ["Cycle test", "Attach hanger brackets"]}),
    ("before_after", "Once the gear motor is bolted on (CDO8), which operations does that free up directly?",
     {"all": ["Press drive pulley", "Connect door controller"], "none": ["Attach hanger brackets", "Cycle test"]}),
    ("before_after", "Before the CDO8 cycle test can start, what has to be finished - everything, not just the last step?",
     {"all": CDO8_ALL_BEFORE_TEST}),
    ("before_after", "Does mounting the idler pulley on a CDO8 have to wait for the gear motor to be fitted?",
     {"yes": False}),
    ("before_after", "TRU3: which steps feed straight into setting the roller clearance?",
     {"all": ["Fit eccentric counter roller", "Bolt main rollers"], "none": ["Rolling check"]}),
    ("before_after", "Does fitting the eccentric counter roller on the TRU3 have to wait until the roller bearings are pressed in?",
     {"yes": False}),
    ("before_after", "VCP2 - what comes right after hooking the return spring?",
     {"all": ["Fit coupler rollers"], "none": ["Fix coupler base", "Mount vane arms"]}),
    # times
    ("times", "How long does pressing the drive pulley take on the CDO8?", {"pattern": r"\b45\b"}),
    ("times", "Step 2 of the CDO8 - what's its time?", {"pattern": r"\b120\b|\b2(\.0)? min"}),
    ("times", "Total assembly time for one CDO8 operator, all steps added up?",
     {"pattern": r"\b655\b|\b10\.9\d* min|\b10 min 55"}),
    ("times", "how many seconds is the belt routing on the car door operator", {"pattern": r"\b90\b"}),
    ("times", "What's the TRU3's total work content in time?", {"pattern": r"\b280\b|\b4\.6\d* min|\b4 min 40"}),
    ("times", "How long is TRU3 step 2?", {"pattern": r"\b75\b|\b1\.25 min|\b1 min 15"}),
    ("times", "Time allowed for running the track roller unit along the test track at the end?",
     {"pattern": r"\b60\b|\b1(\.0)? min"}),
    # counts
    ("counts", "How many steps are in the CDO8 routing?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many operations does the TRU3 instruction have?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "number of steps on the VCP2?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many M8 hex bolts go into one CDO8 altogether?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many different tools does the vane coupler need?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many different part numbers are on the CDO8 parts list?", {"pattern": r"\b9\b|\bnine\b"}),
    # products_using
    ("products_using", "Which of our products use the M8 hex bolts?", {"all": ["CDO8", "TRU3", "VCP2"]}),
    ("products_using", "Where is the arbor press used, product-wise?", {"all": ["CDO8", "TRU3"], "none": ["VCP2"]}),
    ("products_using", "Which products need a force gauge at some point?", {"all": ["CDO8", "VCP2"], "none": ["TRU3"]}),
    ("products_using", "Which assemblies call for the hex key set?", {"all": ["CDO8", "TRU3", "VCP2"]}),
    ("products_using", "What product is the spring hook used on?", {"all": ["VCP2"], "none": ["CDO8", "TRU3"]}),
    ("products_using", "I've got a box of p10221 here - which products will eat into it?",
     {"all": ["CDO8", "TRU3", "VCP2"]}),
    # loose_step
    ("loose_step", "On the CDO8, which step is the one where the belt gets tensioned, and with what tool?",
     {"all": ["Route toothed belt", "belt tension gauge"]}),
    ("loose_step", "The bit on the CDO8 where the door hangers get clamped onto the belt - what step number is that?",
     {"pattern": r"\b6\b"}),
    ("loose_step", "TRU3 - the step where you check the gap to the track with a feeler gauge, what's it called?",
     {"all": ["Set roller clearance"]}),
    ("loose_step", "When the bearings go into the wheels on the TRU3, which tool do I use?", {"all": ["arbor press"]}),
    ("loose_step", "VCP2: what parts go in at the step where the arms go onto their pins?",
     {"ids": ["p10236", "p10237"]}),
    ("loose_step", "In the CDO8 routing, how long is the part where the controller gets screwed on and the cable tied down?",
     {"pattern": r"\b60\b|\b1(\.0)? min"}),
    # part_ref
    ("part_ref", "What is p10233?", {"all": ["eccentric counter roller"]}),
    ("part_ref", "How many of p10226 does a CDO8 need?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "what's part p10238 and where does it go", {"all": ["return spring"]}),
    ("part_ref", "Which step uses p10232?", {"all": ["Press roller bearings"]}),
    ("part_ref", "How many p10239 per VCP2?", {"pattern": r"\b2\b|\btwo\b"}),
    # refuse
    ("refuse", "What torque should the M8 bolts on the CDO8 be tightened to?", {"refuse": True}),
    ("refuse", "What's the maximum closing force allowed in the CDO8 cycle test?", {"refuse": True}),
    ("refuse", "How long does the VCP2 stroke test take?", {"refuse": True}),
    ("refuse", "Roughly how long does it take to put a whole vane coupler together?", {"refuse": True}),
    ("refuse", "Which supplier do we buy the toothed belts from?", {"refuse": True}),
    ("refuse", "What grease goes on the TRU3 rollers?", {"refuse": True}),
    ("refuse", "What's the spring rate of the return spring in the vane coupler?", {"refuse": True}),
    ("refuse", "How many CDO8 units can one fitter build in a shift?", {"refuse": True}),
]

if __name__ == "__main__":
    out = Path(__file__).resolve().parent / "questions.jsonl"
    with out.open("w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
