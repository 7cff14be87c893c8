"""Write questions.jsonl for held-out set blind199 (written blind against docs/data_connector.txt)."""
import json
from pathlib import Path

R = {"refuse": True}


def both(*names):
    return "(?s)" + "".join(rf"(?=.*\b{n}\b)" for n in names)


Q = [
    # first_last
    ("first_last", "What's the very first thing done when building connector cm1?", {"all": ["socket part"]}),
    ("first_last", "cm13 - which operation closes out the process?", {"all": ["withstand voltage"]}),
    ("first_last", "how does the cm16 assembly start", {"pattern": r"break"}),
    ("first_last", "First step for cm19?", {"pattern": r"carrier tape|break"}),
    ("first_last", "What is the final operation on connector cm14?", {"all": ["withstand voltage"]}),
    ("first_last", "Which operation does cm3 end with?", {"pattern": r"air blow"}),
    # product_tools
    ("product_tools", "What tool is needed to do the screws on cm1?", {"all": ["electric screwdriver"]}),
    ("product_tools", "Which tools and tooling does the cm9 line need?", {"all": ["hand press", "rivet punch"]}),
    ("product_tools", "list the equipment used for cm17", {"all": ["go/no-go", "DP series"]}),
    ("product_tools", "What tools do I need on hand for connector cm14?", {"all": ["electric screwdriver", "wrench", "withstand voltage fixture"]}),
    ("product_tools", "Give me every tool used across the cm16 process.", {"all": ["rubber hammer", "soldering iron", "continuity tester"]}),
    # product_parts
    ("product_parts", "Which part numbers go into connector cm13?", {"ids": ["p12", "p56", "p2", "p84"]}),
    ("product_parts", "what parts are used on cm4", {"ids": ["p37", "p34", "p16", "p4", "p45"]}),
    ("product_parts", "List all the parts named in the cm1 process.", {"ids": ["p44", "p76", "p23", "p54", "p55", "p2", "p30", "p53", "p46", "p65", "p17"]}),
    ("product_parts", "For cm3, which components get assembled (leave out the inspection plate)?", {"ids": ["p35", "p32", "p51", "p44"]}),
    # before_after (document order)
    ("before_after", "On cm7, what comes right after the snap-fit?", {"all": ["post-snap"]}),
    ("before_after", "cm2: what's the next step once the press-fit is done?", {"all": ["laser marking"], "none": ["template"]}),
    ("before_after", "What happens immediately before the plug TPA insulator goes in on cm15?", {"all": ["CCD"], "none": ["laser marking"]}),
    ("before_after", "For cm4, which steps have to be finished before the continuity test?", {"all": ["laser marking", "pin part", "positioning plate"], "none": ["air blow", "template inspection"]}),
    ("before_after", "After the snap-fit on cm13, what's still left to do?", {"all": ["fastener", "air blow", "withstand"], "none": ["laser marking"]}),
    ("before_after", "In cm12, once the 14 springs are in, what's the next operation?", {"all": ["check"], "none": ["snap-fit", "air blow"]}),
    ("before_after", "cm8 - what do we do just before the template inspection?", {"all": ["press"], "none": ["laser marking", "air blow"]}),
    # times (the document states no times: refusals)
    ("times", "How long does the press-fit on cm2 take?", R),
    ("times", "What's the total assembly time for connector cm16?", R),
    ("times", "cycle time of step 4 in cm1?", R),
    ("times", "How many seconds does laser marking take on cm6?", R),
    ("times", "overall build time for cm13 in minutes", R),
    ("times", "How long is the snap-fit on cm10?", R),
    ("times", "What's the duration of the withstand voltage test for cm4?", R),
    # counts
    ("counts", "How many steps are in the cm16 process?", {"pattern": r"\b28\b"}),
    ("counts", "number of operations for cm1", {"pattern": r"\b9\b|\bnine\b"}),
    ("counts", "How many positioning springs go into cm12?", {"pattern": r"\b14\b"}),
    ("counts", "cm13 uses how many threaded pins?", {"pattern": r"\b12\b"}),
    ("counts", "How many steps does connector cm19 have in total?", {"pattern": r"\b23\b"}),
    ("counts", "How many steps does cm18 take from start to finish?", {"pattern": r"\b22\b"}),
    # products_using
    ("products_using", "Which connectors use p84?", {"pattern": both("cm13", "cm14")}),
    ("products_using", "What products is part p44 used in?", {"pattern": both("cm1", "cm2", "cm3")}),
    ("products_using", "where do the p25 springs get used", {"pattern": both("cm10", "cm11")}),
    ("products_using", "Which connectors need the foolproof base p67?", {"pattern": both("cm7", "cm10", "cm11")}),
    ("products_using", "Inspection plate p63 - which products is it used for?", {"pattern": both("cm8", "cm9")}),
    ("products_using", "Which products need an electric screwdriver?", {"pattern": both("cm1", "cm13", "cm14")}),
    # loose_step
    ("loose_step", "On cm14, which step number is the one where the part gets dunked in oil?", {"pattern": r"\b2\b"}),
    ("loose_step", "cm19: at which step do they turn the pin part barb round 180 degrees?", {"pattern": r"\b15\b"}),
    ("loose_step", "In cm16, which step is where the insulation plate gets knocked flush with a hammer?", {"pattern": r"\b17\b"}),
    ("loose_step", "for cm18, what step number is the GAP value check", {"pattern": r"\b21\b"}),
    ("loose_step", "What character height is specified for the marking on cm2?", {"pattern": r"1\.8"}),
    ("loose_step", "How is the air blow done at the end of cm7?", {"pattern": r"rotat|downward|below the work surface"}),
    # part_ref
    ("part_ref", "what is p17?", {"all": ["M4"]}),
    ("part_ref", "What's p83 used for?", {"all": ["oil"]}),
    ("part_ref", "how many of p28 are fitted in cm15", {"pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "What is p72 on cm14?", {"all": ["guide pin"]}),
    ("part_ref", "p66 - what is that?", {"all": ["pneumatic press"]}),
    # refuse (nothing in the document answers these)
    ("refuse", "What torque are the M4 screws on cm1 tightened to?", R),
    ("refuse", "What laser power is used for the marking on cm6?", R),
    ("refuse", "How many operators staff the cm8 station?", R),
    ("refuse", "Who supplies the sheet contacts for cm3?", R),
    ("refuse", "What is the first step for connector cm25?", R),
    ("refuse", "How much does one cm10 cost to make?", R),
    ("refuse", "What air pressure does the blow-off on cm7 use?", R),
    ("refuse", "How many cm12 units does the line make per shift?", R),
]

if __name__ == "__main__":
    out = Path(__file__).with_name("questions.jsonl")
    with out.open("w") as f:
        for c, q, e in Q:
            f.write(json.dumps({"category": c, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
