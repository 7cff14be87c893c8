"""Write questions.jsonl for the held-out set blind425 (the paper's connector document, written blind).

Expectations follow docs/data_connector.txt as the prose reader stores it (`kb show cmN --json`):
steps in document order (a chain), no times anywhere, so every time question is a refusal.
"""
import json
from pathlib import Path


def has(*products, absent=()):
    """A pattern: every product named as a whole word, none of `absent`."""
    look = "".join(rf"(?=[\s\S]*\b{p}\b)" for p in products)
    neg = "".join(rf"(?![\s\S]*\b{p}\b)" for p in absent)
    return "^" + look + neg


REFUSE = {"refuse": True}

Q = [
    # first_last
    ("first_last", "what's the very last thing done on cm13?", {"all": ["withstand voltage"]}),
    ("first_last", "cm16 - what do I start with?", {"pattern": r"break[ -]?off"}),
    ("first_last", "Which job comes first when building a cm19?", {"all": ["carrier tape"]}),
    ("first_last", "on the cm5 connector what's step one", {"all": ["install socket part"]}),
    ("first_last", "How does cm5 finish up, what's the final op?", {"all": ["air blow"]}),
    ("first_last", "first operation for connector cm2?", {"all": ["install contact"]}),
    # product_tools
    ("product_tools", "What tool do I need to have at hand for cm1?", {"all": ["electric screwdriver"]}),
    ("product_tools", "which tools get used over the whole cm13 build",
     {"all": ["electric screwdriver", "withstand voltage fixture"]}),
    ("product_tools", "Can you list all the tools for making cm16?",
     {"all": ["hand press", "press-fit fixture", "rubber hammer", "soldering iron", "continuity tester"]}),
    ("product_tools", "what equipment and gauges does cm17 need",
     {"all": ["go/no-go gauge", "test fixture", "DP series"]}),
    ("product_tools", "I'm setting up for cm14, what tools should be on the bench?",
     {"all": ["electric screwdriver", "withstand voltage fixture", "wrench"]}),
    # product_parts
    ("product_parts", "give me every part number used on cm1",
     {"ids": ["p44", "p76", "p23", "p54", "p55", "p2", "p30", "p53", "p46", "p65", "p17"]}),
    ("product_parts", "Which parts go into a cm13?", {"ids": ["p12", "p56", "p2", "p84"]}),
    ("product_parts", "What are all the p-numbers I'll handle on cm3, the inspection plate included?",
     {"ids": ["p35", "p51", "p32", "p44", "p60"]}),
    ("product_parts", "list the parts for cm12 including the check tooling",
     {"ids": ["p26", "p50", "p42", "p73"]}),
    # before_after (document order; the KB stores a chain)
    ("before_after", "on cm7, what do we do just before the snap-fit?",
     {"all": ["pre-snap"], "none": ["post-snap", "laser marking"]}),
    ("before_after", "Right before the screws go in on cm1, which step is it?",
     {"all": ["insulation plate"], "none": ["button", "locking plate"]}),
    ("before_after", "what has to be finished before the template inspection on cm3",
     {"all": ["install contact", "press-fit"], "none": ["air blow"]}),
    ("before_after", "Once the positioning claws are in on cm15, what's still left to do?",
     {"all": ["CCD", "TPA", "air blow"], "none": ["laser marking"]}),
    ("before_after", "cm14: what comes directly before putting in the guide pins?",
     {"all": ["fastener"], "none": ["snap-fit", "electronic oil"]}),
    ("before_after", "After the template inspection on cm5, what's the next step?",
     {"all": ["laser marking"], "none": ["press-fit"]}),
    ("before_after", "what's the very next step after the snap-fit on cm6?",
     {"all": ["claw check"], "none": ["laser marking"]}),
    # times (the document gives no times: refusals)
    ("times", "How long does the laser marking take on cm4?", REFUSE),
    ("times", "what's the total assembly time for a cm1", REFUSE),
    ("times", "How many seconds is step 3 on cm7?", REFUSE),
    ("times", "how long should the snap-fit take on cm12", REFUSE),
    ("times", "Roughly how many minutes to build one cm16 start to finish?", REFUSE),
    ("times", "what's the cycle time of the press-fit on cm2?", REFUSE),
    ("times", "How much time is allowed for the CCD check on cm15?", REFUSE),
    # counts
    ("counts", "how many steps are there in cm16?", {"pattern": r"\b28\b"}),
    ("counts", "How many operations does the cm19 routing have?", {"pattern": r"\b23\b"}),
    ("counts", "number of steps for cm18?", {"pattern": r"\b22\b"}),
    ("counts", "How many positioning springs go into one cm12?", {"pattern": r"\b(14|fourteen)\b"}),
    ("counts", "how many different tools does cm13 use", {"pattern": r"\b(2|two)\b"}),
    ("counts", "cm15 - how many positioning claws do I fit?", {"pattern": r"\b(3|three)\b"}),
    # products_using
    ("products_using", "Which connectors need the electric screwdriver?",
     {"pattern": has("cm1", "cm13", "cm14", absent=("cm16", "cm18"))}),
    ("products_using", "what products is the foolproof base used on",
     {"pattern": has("cm7", "cm10", "cm11", absent=("cm6", "cm12"))}),
    ("products_using", "Which ones get press-fitted with the automation equipment?",
     {"pattern": has("cm2", "cm3", absent=("cm5", "cm4"))}),
    ("products_using", "where do we use inspection plate p63?",
     {"pattern": has("cm8", "cm9", absent=("cm2", "cm3"))}),
    ("products_using", "Which connectors need the hand press?",
     {"pattern": has("cm9", "cm16", "cm18", "cm19", absent=("cm4", "cm8"))}),
    ("products_using", "which products take the M2x16 pan head screws?",
     {"pattern": has("cm13", "cm14", absent=("cm1",))}),
    # loose_step
    ("loose_step", "on cm14 there's a bit where the part gets dunked in oil - what oil is that?", {"ids": ["p83"]}),
    ("loose_step", "cm16, when you knock the insulation plate down flush, what do you hit it with?",
     {"all": ["rubber hammer"]}),
    ("loose_step", "What's the part number of the TPA piece that goes into cm15?", {"all": ["p49"]}),
    ("loose_step", "for cm7, when you check the claws after snapping it together, which tooling do you use?",
     {"all": ["p59"]}),
    ("loose_step", "which step number on cm18 is the one with the feeler gauges?",
     {"all": ["feeler"], "pattern": r"\b2\b"}),
    ("loose_step", "What temperature is the heat shrink machine preheated to on cm19?", {"pattern": r"\b290\b"}),
    # part_ref
    ("part_ref", "what's p17?", {"all": ["slot screw"], "pattern": r"\bcm1\b"}),
    ("part_ref", "How many of p25 go into a cm10?", {"pattern": r"\b(6|six)\b"}),
    ("part_ref", "what do we use p85 for", {"all": ["CCD"]}),
    ("part_ref", "which step is p30 fitted in?", {"all": ["locking plate"]}),
    ("part_ref", "p24 - what is it and where does it go?", {"all": ["pickup rod"]}),
    # refuse (no answer in the documents; no part ID in the question)
    ("refuse", "What torque do the screws on cm1 get tightened to?", REFUSE),
    ("refuse", "who supplies the rectangular insulators for cm3?", REFUSE),
    ("refuse", "How much does a cm8 connector cost?", REFUSE),
    ("refuse", "how many cm10 can one person build in a shift", REFUSE),
    ("refuse", "What air pressure should the blow gun be set to on cm2?", REFUSE),
    ("refuse", "Show me the assembly steps for connector cm20.", REFUSE),
    ("refuse", "what test voltage is used for the withstand voltage test on cm13?", REFUSE),
    ("refuse", "What colour is the insulation button on cm1?", REFUSE),
]

if __name__ == "__main__":
    out = Path(__file__).with_name("questions.jsonl")
    with open(out, "w", encoding="utf-8") as fh:
        for cat, q, e in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    print(len(Q), "questions ->", out)
