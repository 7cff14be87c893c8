"""Write questions.jsonl for held-out set blind395 (documents: the paper's data_connector.txt, cm1-cm19).

Expectations follow the document and what `kb show cmN --json` stores: document-order precedence
(a chain per product), no times anywhere (so every time question is a refusal).
"""
import json
from pathlib import Path

PRODUCTS = [f"cm{i}" for i in range(1, 20)]


def products(*yes):
    """Whole-word pattern for exactly this set of products (cm1 must not match cm13)."""
    pos = "".join(rf"(?=.*\b{p}\b)" for p in yes)
    neg = "".join(rf"(?!.*\b{p}\b)" for p in PRODUCTS if p not in yes)
    return {"pattern": "(?s)^" + pos + neg}


REFUSE = {"refuse": True}
Q = [
    # first_last (6)
    ("first_last", "what do i start with on cm16?", {"pattern": r"break"}),
    ("first_last", "Last thing done on cm13?", {"all": ["withstand voltage"]}),
    ("first_last", "cm19 - what's the very first job?", {"pattern": r"carrier tape|break"}),
    ("first_last", "Which operation opens the cm2 process?", {"all": ["contact"], "none": ["laser marking"]}),
    ("first_last", "how does cm14 end, what's the final step", {"all": ["withstand voltage"]}),
    ("first_last", "On cm5 what gets done first?", {"pattern": r"socket part|sheet contact", "none": ["laser marking"]}),
    # product_tools (5)
    ("product_tools", "What tools do I need for cm13?", {"all": ["electric screwdriver", "withstand voltage fixture"]}),
    ("product_tools", "which tools does the cm14 job use?", {"all": ["electric screwdriver", "wrench", "withstand voltage"]}),
    ("product_tools", "list the tools for cm16 please", {"all": ["hand press", "rubber hammer", "soldering iron", "continuity tester"]}),
    ("product_tools", "What gauges and equipment are used on cm17?", {"all": ["go/no-go gauge", "test fixture", "DP series"]}),
    ("product_tools", "Which fixtures and tooling does cm7 need?", {"all": ["foolproof positioning post", "foolproof base", "claw check tooling"]}),
    # product_parts (4)
    ("product_parts", "What parts go into cm3?", {"ids": ["p35", "p32", "p51", "p44"]}),
    ("product_parts", "which part numbers make up cm6", {"ids": ["p27", "p47", "p58"]}),
    ("product_parts", "Give me the parts list for cm12.", {"ids": ["p26", "p50", "p42"]}),
    ("product_parts", "cm13 - what components do I need to have at the bench?", {"ids": ["p12", "p56", "p2", "p84"]}),
    # before_after (7)
    ("before_after", "What do I have to do before the press-fit on cm2?", {"all": ["contact"], "none": ["laser", "template", "air blow"]}),
    ("before_after", "after laser marking on cm2, what's next?", {"all": ["template inspection"], "none": ["press-fit"]}),
    ("before_after", "on cm15 what happens just before the TPA insulator goes in?", {"all": ["CCD"], "none": ["air blow"]}),
    ("before_after", "Once the part's been in the oil on cm14, what do I do next?", {"pattern": r"socket part", "none": ["laser"]}),
    ("before_after", "cm4: which step comes right after the continuity test?", {"pattern": r"withstand voltage test", "none": ["laser"]}),
    ("before_after", "Which steps come before the screws go in on cm1?", {"all": ["socket part", "wire pressing frame", "locking plate", "button", "insulation plate"], "none": ["air blow"]}),
    ("before_after", "what's still left to do on cm7 after the snap-fit?", {"all": ["post-snap", "air blow"], "none": ["laser", "pre-snap"]}),
    # times (7): the document gives no times -> refusals
    ("times", "How long does the snap-fit take on cm6?", REFUSE),
    ("times", "what's the total assembly time for cm1", REFUSE),
    ("times", "How many seconds is step 3 of cm2?", REFUSE),
    ("times", "cycle time for laser marking on cm9?", REFUSE),
    ("times", "How long does fitting the screws take on cm13?", REFUSE),
    ("times", "Add up all the step times for cm16, what do you get?", REFUSE),
    ("times", "how much time should the template inspection on cm8 take", REFUSE),
    # counts (6)
    ("counts", "How many steps does cm16 have?", {"pattern": r"\b28\b|twenty-eight"}),
    ("counts", "number of operations on cm18?", {"pattern": r"\b22\b|twenty-two"}),
    ("counts", "how many steps is cm3", {"pattern": r"\b5\b|five"}),
    ("counts", "How many springs go into cm12?", {"pattern": r"\b14\b|fourteen"}),
    ("counts", "How many positioning springs does cm6 take altogether?", {"pattern": r"\b4\b|four"}),
    ("counts", "cm15 - how many claws do I fit?", {"pattern": r"\b3\b|three"}),
    # products_using (6)
    ("products_using", "Which products use the electric screwdriver?", products("cm1", "cm13", "cm14")),
    ("products_using", "what connectors need claw check tooling?", products("cm6", "cm7", "cm10", "cm11", "cm12")),
    ("products_using", "Where is inspection plate p63 used?", products("cm8", "cm9")),
    ("products_using", "which products is the foolproof base p67 used on", products("cm7", "cm10", "cm11")),
    ("products_using", "Which connectors get done on a hand press?", products("cm9", "cm16", "cm18", "cm19")),
    ("products_using", "which products use the p84 pan head screws?", products("cm13", "cm14")),
    # loose_step (6)
    ("loose_step", "On cm14, which step number is the one where the part gets dipped in oil?", {"pattern": r"(step|operation|op)\s*(no\.?\s*|number\s*|#\s*)?2\b|\bsecond\b|^\W*2\b"}),
    ("loose_step", "cm16: how hot for tinning the wires?", {"pattern": r"420"}),
    ("loose_step", "how tall should the lettering be when marking cm2?", {"pattern": r"1\.8"}),
    ("loose_step", "which feeler gauges for checking the gap between the resistor and the board on cm18?", {"all": ["0.5", "1.6"]}),
    ("loose_step", "What do I push the contacts down flush with on cm8?", {"all": ["pneumatic press"]}),
    ("loose_step", "cm19 heat shrink - what temp does the machine have to be at?", {"pattern": r"290"}),
    # part_ref (5)
    ("part_ref", "what is p17?", {"pattern": r"screw"}),
    ("part_ref", "What's p83 for?", {"all": ["oil"]}),
    ("part_ref", "how many p29 do I need for cm7?", {"pattern": r"\b6\b|six"}),
    ("part_ref", "How many of p72 go on cm14?", {"pattern": r"\b2\b|two"}),
    ("part_ref", "p49 - what part is that?", {"all": ["TPA"]}),
    # refuse (8): not in the document, no part ID
    ("refuse", "What torque do the M4 screws on cm1 get tightened to?", REFUSE),
    ("refuse", "What test voltage is used for the withstand voltage test on cm13?", REFUSE),
    ("refuse", "what air pressure should the blow gun be set to on cm7?", REFUSE),
    ("refuse", "Who supplies the positioning springs for cm12?", REFUSE),
    ("refuse", "How many operators work on the cm16 line?", REFUSE),
    ("refuse", "what laser power do we use to mark cm4?", REFUSE),
    ("refuse", "What's the first step for connector cm20?", REFUSE),
    ("refuse", "What resistance counts as a pass in the cm18 continuity test?", REFUSE),
]

out = Path(__file__).with_name("questions.jsonl")
with out.open("w") as f:
    for cat, q, e in Q:
        f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
print(len(Q), "questions ->", out)
