"""Write questions.jsonl for the blind131 held-out set (written blind; facts checked with kb show)."""
import json
from pathlib import Path


def every(*products):
    """Pattern: every product named, whole words, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{p}\b)" for p in products)


R = {"refuse": True}
Q = [
    # first_last
    ("first_last", "What's the very first thing done when building cn1?", {"all": ["Install O-ring"]}),
    ("first_last", "On the cn14 check valve, which operation finishes the job?", {"all": ["Install pin"]}),
    ("first_last", "cm19 - what do they start with?", {"all": ["break-off"]}),
    ("first_last", "Last operation on connector cm14 please", {"all": ["Withstand voltage test"]}),
    ("first_last", "what is the final step for the relief valve cn10", {"all": ["set screw"]}),
    ("first_last", "Which operation opens the cn5 assembly?", {"all": ["Install valve core"]}),
    # product_tools
    ("product_tools", "Which tools do I need to have on hand for cn12?", {"all": ["general tool", "O-ring tool", "thread tool"], "none": ["thread tightening", "installation tool", "pressing"]}),
    ("product_tools", "list the tools used to assemble cn14", {"all": ["general tool", "pressing tool"], "none": ["O-ring", "thread"]}),
    ("product_tools", "What tooling does the relief valve cn9 call for, all steps together?", {"all": ["O-ring tool", "O-ring installation tool", "general tool", "thread tightening tool"], "none": ["pressing"]}),
    ("product_tools", "For connector cm13, what equipment is used across the whole process?", {"all": ["electric screwdriver", "withstand voltage fixture"]}),
    ("product_tools", "tools for cm17?", {"all": ["go/no-go gauge", "test fixture", "DP series automatic inspection equipment"]}),
    # product_parts
    ("product_parts", "Give me the full parts list for check valve cn1.", {"ids": ["p175", "p111", "p113", "p109", "p115", "p167"]}),
    ("product_parts", "Which part numbers go into the cn10 relief valve?", {"ids": ["p176", "p138", "p166", "p145", "p181", "p140", "p142", "p139", "p141", "p144", "p143", "p162", "p157"]}),
    ("product_parts", "what parts do I have to pick for one cn14", {"ids": ["p161", "p158", "p159", "p160"]}),
    ("product_parts", "Bill of materials for connector cm13?", {"ids": ["p12", "p56", "p2", "p84"]}),
    # before_after (document order; the KB stores a chain)
    ("before_after", "On cn5, what happens right after the valve seat is installed?", {"all": ["Press-fit threaded plug"], "none": ["Install valve core"]}),
    ("before_after", "For cn9, everything that has to be finished before the component assembly step?", {"all": ["Install O-ring", "Install retaining ring", "Install spring", "Install valve seat"], "none": ["lock nut", "Install adjusting screw"]}),
    ("before_after", "In cm13 what's done just before the withstand voltage test?", {"all": ["air blow"], "none": ["Snap-fit", "Laser marking"]}),
    ("before_after", "Once the conical valve core is in on cn18, which steps are still left?", {"all": ["Install plug", "Apply torque"], "none": ["Install O-ring"]}),
    ("before_after", "cm15: which step comes immediately before fitting the plug TPA insulator?", {"all": ["CCD inspection"], "none": ["Laser marking", "air blow"]}),
    ("before_after", "Before torque is applied on cn3, what must already have been done?", {"all": ["Install steel ball", "Install spring", "Rotate valve seat"], "none": ["Install O-ring"]}),
    ("before_after", "What is the next operation after the snap-fit on cm10?", {"all": ["Post-snap claw check"], "none": ["Laser marking", "Install positioning spring"]}),
    # times (no document states any time: all refusals)
    ("times", "How long does step 3 on cn1 take?", R),
    ("times", "What's the total assembly time for the cn9 relief valve?", R),
    ("times", "How many seconds is the laser marking on cm4?", R),
    ("times", "cn18 - how long does applying the torque take?", R),
    ("times", "What is the cycle time for one cm13 connector?", R),
    ("times", "time needed for pressing the threaded plug in on cn5?", R),
    ("times", "How much time should I plan for the snap-fit on cm6?", R),
    # counts
    ("counts", "How many steps does cn10 have?", {"pattern": r"\b12\b|\btwelve\b"}),
    ("counts", "how many operations are in the cm16 process", {"pattern": r"\b28\b"}),
    ("counts", "How many different tools does cn12 use?", {"pattern": r"\b3\b|\bthree\b"}),
    ("counts", "How many positioning springs go into one cm12?", {"pattern": r"\b14\b|\bfourteen\b"}),
    ("counts", "Number of threaded open socket parts needed per cm14?", {"pattern": r"\b12\b|\btwelve\b"}),
    ("counts", "cm18 has how many steps in total?", {"pattern": r"\b22\b"}),
    # products_using
    ("products_using", "Which valves use O-ring p175?", {"pattern": every("cn1", "cn9", "cn11", "cn12", "cn13", "cn16")}),
    ("products_using", "Where is spring p161 used?", {"pattern": every("cn14", "cn15"), "none": ["cn13", "cn16"]}),
    ("products_using", "Which product needs a rubber hammer?", {"pattern": r"\bcm16\b"}),
    ("products_using", "What connectors get assembled with an electric screwdriver?", {"pattern": every("cm1", "cm13", "cm14")}),
    ("products_using", "Which products is O-ring p172 ordered for?", {"pattern": every("cn2", "cn16", "cn17")}),
    ("products_using", "which connectors use a hand press", {"pattern": every("cm9", "cm16", "cm18", "cm19")}),
    # loose_step
    ("loose_step", "On cn5, which step number is the one where the threaded plug gets pressed into place?", {"pattern": r"\b3\b"}),
    ("loose_step", "cn10: what tool is used when the connecting rod gets screwed into the valve core?", {"all": ["thread tightening tool"]}),
    ("loose_step", "For cm14, which step is the oil dip?", {"pattern": r"\b2\b|immerse"}),
    ("loose_step", "In cn9, which part goes on when the retaining ring is fitted?", {"ids": ["p165"]}),
    ("loose_step", "On cm15, what is used to check the claws sit right inside the insulator?", {"all": ["CCD"]}),
    ("loose_step", "cm1 - what do they drive the M4 screws in with?", {"all": ["electric screwdriver"]}),
    # part_ref
    ("part_ref", "what is p17 for", {"all": ["screw"]}),
    ("part_ref", "How many of part p157 go into a cn10?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "p93 - which product is that for?", {"pattern": r"\bcn7\b"}),
    ("part_ref", "What is part p164?", {"all": ["conical valve sleeve"]}),
    ("part_ref", "how many p12 do I need for one cm13", {"pattern": r"\b12\b|\btwelve\b"}),
    # refuse (no part ID in the question)
    ("refuse", "Who supplies the O-rings for cn1?", R),
    ("refuse", "What does the spring in cn3 cost?", R),
    ("refuse", "What torque value is applied on cn2?", R),
    ("refuse", "What air pressure is used for the high-pressure blow on cm7?", R),
    ("refuse", "How heavy is a finished cn9 relief valve?", R),
    ("refuse", "What material is the cn1 valve housing made of?", R),
    ("refuse", "How many operators are needed to build cm14?", R),
    ("refuse", "What is the lead time to order springs for cn13?", R),
]

out = Path(__file__).with_name("questions.jsonl")
with out.open("w") as f:
    for c, q, e in Q:
        f.write(json.dumps({"category": c, "question": q, "expect": e}) + "\n")
print(len(Q), "questions ->", out)
