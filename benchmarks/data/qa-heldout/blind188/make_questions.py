"""Write questions.jsonl for held-out set blind188 (written blind; facts from the docs and `kb show`)."""
import json
from pathlib import Path


def only(*keep, drop=()):
    """Whole-word product pattern: every ID in keep named, none in drop."""
    pos = "".join(rf"(?=[\s\S]*\b{k}\b)" for k in keep)
    neg = "".join(rf"(?![\s\S]*\b{d}\b)" for d in drop)
    return "^" + neg + pos


Q = [
    # first_last 6
    ("first_last", "what's the very first thing done on cm4?", {"all": ["Laser marking"]}),
    ("first_last", "Which operation closes out the cm13 routing?", {"all": ["Withstand voltage test"]}),
    ("first_last", "how does cm16 start", {"all": ["Break off"]}),
    ("first_last", "what are the first and the last operations for connector cm1", {"all": ["Install socket part", "High-pressure air blow"]}),
    ("first_last", "cm19 - what do we begin with?", {"all": ["break-off"]}),
    ("first_last", "For cm14, what's step one and what's the final step?", {"all": ["Laser marking", "Withstand voltage test"]}),
    # product_tools 5
    ("product_tools", "list every tool needed to build prv1", {"all": ["O-ring tool", "pressing tool", "general tool", "thread tightening tool"]}),
    ("product_tools", "Which tools does cm13 call for?", {"all": ["electric screwdriver", "withstand voltage fixture"]}),
    ("product_tools", "what equipment is used on cm17 and how many steps does it have", {"all": ["go/no-go gauge", "DP series automatic inspection equipment"], "pattern": r"\b6\b|\bsix\b"}),
    ("product_tools", "tools on the cm4 line?", {"all": ["press", "withstand voltage continuity tester"]}),
    ("product_tools", "What tool is used in step 4 of cm9 and what's that step called", {"all": ["hand press", "Press-fit"]}),
    # product_parts 4
    ("product_parts", "give me all the part numbers that go into prv1", {"ids": ["p201", "p202", "p203", "p204", "p205", "p206", "p207", "p208", "p209", "p210", "p211", "p212"]}),
    ("product_parts", "Which parts make up cm13?", {"ids": ["p12", "p56", "p2", "p84"]}),
    ("product_parts", "what parts are handled in op 10 and op 20 of prv1", {"ids": ["p201", "p202", "p203"]}),
    ("product_parts", "parts used in the second step of cm12 and in its snap-fit", {"ids": ["p26", "p50", "p42"]}),
    # before_after 7
    ("before_after", "What has to be finished right before Install spring assembly can start on prv1?", {"all": ["Install diaphragm", "Install spring seat"], "none": ["Apply torque", "Tighten lock nut"]}),
    ("before_after", "on prv1, everything that must be done (directly or indirectly) before the diaphragm goes in", {"all": ["Tighten lock nut", "Install stem assembly", "Insert valve stem", "Install stem O-ring", "Press-fit guide bushing"], "none": ["Install seat O-ring", "Press-fit valve seat", "Install spring seat", "Apply torque"]}),
    ("before_after", "prv1: which operation comes directly after installing the stem assembly?", {"all": ["Tighten lock nut"], "none": ["Install seat O-ring", "Press-fit valve seat"]}),
    ("before_after", "Which prv1 operations can only begin once op 50 is done?", {"all": ["Pre-tighten bonnet", "Apply torque"], "none": ["Tighten lock nut", "Install seat O-ring"]}),
    ("before_after", "does the valve seat press-fit on prv1 have to wait for the lock nut to be tightened?", {"yes": False}),
    ("before_after", "In prv1, is inserting the valve stem a prerequisite, even indirectly, for applying torque?", {"yes": True}),
    ("before_after", "what comes next after laser marking on cm2", {"all": ["Template inspection"]}),
    # times 7
    ("times", "how long does op 90 on prv1 take", {"pattern": r"\b138\b"}),
    ("times", "What's the total assembly time for prv1 and how many operations is that?", {"pattern": r"(?=[\s\S]*(\b1,?135\b|\b18\.9))(?=[\s\S]*(\b12\b|twelve))"}),
    ("times", "step 3 of prv1 - how many seconds, and with what tool?", {"pattern": r"\b71\b", "all": ["general tool"]}),
    ("times", "time to press in the guide bushing on prv1?", {"pattern": r"\b102\b"}),
    ("times", "How long is the torquing step on prv1", {"pattern": r"\b78\b"}),
    ("times", "which prv1 operation takes the longest and how long is it", {"all": ["Install stem assembly"], "pattern": r"\b147\b"}),
    ("times", "prv1: times for op 10 and op 20?", {"pattern": r"(?=[\s\S]*\b124\b)(?=[\s\S]*\b82\b)"}),
    # counts 6
    ("counts", "How many operations does prv1 have?", {"pattern": r"\b12\b|\btwelve\b"}),
    ("counts", "how many steps in cm16 and which one is the last", {"pattern": r"\b28\b", "all": ["High-pressure air blow"]}),
    ("counts", "how many threaded pins go into cm13", {"pattern": r"\b12\b|\btwelve\b"}),
    ("counts", "number of positioning springs fitted on cm12?", {"pattern": r"\b14\b|\bfourteen\b"}),
    ("counts", "How many different tools are used on prv1?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "count of steps for cm18", {"pattern": r"\b22\b"}),
    # products_using 6
    ("products_using", "Which products use the thread tightening tool?", {"pattern": only("prv1", drop=[f"cm{i}" for i in range(1, 20)])}),
    ("products_using", "what products need an electric screwdriver", {"pattern": only("cm1", "cm13", "cm14", drop=["cm2", "cm3", "cm4", "cm9", "cm16", "prv1"])}),
    ("products_using", "which connectors use part p84?", {"pattern": only("cm13", "cm14", drop=["cm1", "cm12", "cm16"])}),
    ("products_using", "where is p25 used", {"pattern": only("cm10", "cm11", drop=["cm12", "cm7", "cm1"])}),
    ("products_using", "Which products use the withstand voltage fixture?", {"pattern": only("cm13", "cm14", drop=["cm4", "cm16", "cm19", "cm1"])}),
    ("products_using", "p63 shows up in which products", {"pattern": only("cm8", "cm9", drop=["cm2", "cm3", "cm1"])}),
    # loose_step 6
    ("loose_step", "in cm14, which step is the one where it gets dipped in oil", {"all": ["Immerse in electronic oil"], "pattern": r"\b2\b|second"}),
    ("loose_step", "cm15: the step where they look at the claws under the camera - what's it called?", {"all": ["CCD inspection"]}),
    ("loose_step", "prv1, the op where the o-ring is put on the stem - which op number is it and what tool", {"all": ["Install stem O-ring", "O-ring tool"], "pattern": r"\b80\b|\b8\b"}),
    ("loose_step", "On cm13, when the screws go in, what do they use?", {"all": ["electric screwdriver"]}),
    ("loose_step", "what step number is the guide pin fitting on cm14 and what tools does it need", {"pattern": r"\b6\b|sixth", "all": ["wrench"]}),
    ("loose_step", "prv1: how long does pressing the valve seat into the body take and what tool does it use", {"pattern": r"\b82\b", "all": ["pressing tool"]}),
    # part_ref 5
    ("part_ref", "what is p17?", {"all": ["screw"]}),
    ("part_ref", "how many p84 screws go into cm13", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "What's p83 and what is it used for?", {"all": ["electronic oil"]}),
    ("part_ref", "p211 - what part is it and in which operation is it fitted", {"all": ["guide bushing", "Press-fit guide bushing"]}),
    ("part_ref", "how many of p26 are needed and for which product", {"pattern": r"(?=[\s\S]*(\b14\b|fourteen))(?=[\s\S]*\bcm12\b)"}),
    # refuse 8
    ("refuse", "How long does the snap-fit take on cm10?", {"refuse": True}),
    ("refuse", "what's the total cycle time for cm2", {"refuse": True}),
    ("refuse", "what torque value is specified for the apply torque step on prv1", {"refuse": True}),
    ("refuse", "who supplies the bonnet for prv1?", {"refuse": True}),
    ("refuse", "how many operators are needed on the cm7 line", {"refuse": True}),
    ("refuse", "what does one prv1 cost to build", {"refuse": True}),
    ("refuse", "how many seconds does laser marking take on cm6", {"refuse": True}),
    ("refuse", "What revision of the cm8 work instruction is this, and who approved it?", {"refuse": True}),
]

out = Path(__file__).with_name("questions.jsonl")
with out.open("w") as f:
    for c, q, e in Q:
        f.write(json.dumps({"category": c, "question": q, "expect": e}) + "\n")
print(len(Q), "questions")
