"""Write questions.jsonl for held-out set blind182 (written blind; expectations from the documents and `kb show`)."""
import json
from pathlib import Path


def products(*yes, no=()):
    """Whole-word pattern: every product in `yes` named, none in `no`."""
    pos = "".join(rf"(?=[\s\S]*\b{p}\b)" for p in yes)
    neg = "".join(rf"(?![\s\S]*\b{p}\b)" for p in no)
    return "^" + pos + neg


CM = [f"cm{i}" for i in range(1, 20)]

Q = [
    # first_last (connectors: document order, a chain in the KB)
    ("first_last", "What's the very first thing that happens on connector cm19 (the opening operation)?",
     {"pattern": r"break[- ]?off"}),
    ("first_last", "Which operation is the final one for cm13?", {"all": ["Withstand voltage test"]}),
    ("first_last", "cm1 - which op do you start with?", {"all": ["socket part"]}),
    ("first_last", "What does connector cm5 finish with (last step)?", {"all": ["air blow"]}),
    ("first_last", "For cm4, what's the opening operation on the list?", {"all": ["Laser marking"]}),
    ("first_last", "And cm14, where does it end - what's the closing operation?", {"all": ["Withstand voltage test"]}),
    # product_tools
    ("product_tools", "Which tools (all of them) are needed to build the pressure reducing valve prv1?",
     {"all": ["O-ring tool", "pressing tool", "general tool", "thread tightening tool"]}),
    ("product_tools", "What equipment/tools does the cm13 process call for?",
     {"all": ["electric screwdriver", "withstand voltage fixture"]}),
    ("product_tools", "which tool (if any) do I need for cm1?", {"all": ["electric screwdriver"]}),
    ("product_tools", "For connector cm14, list the tools used (wrench and so on, all of them).",
     {"all": ["electric screwdriver", "withstand voltage fixture", "wrench"]}),
    ("product_tools", "What tools and tooling go into cm2 (press-fit and inspection included)?",
     {"all": ["automation equipment", "inspection plate"]}),
    # product_parts
    ("product_parts", "Which parts (part numbers please) make up prv1?",
     {"ids": [f"p{n}" for n in range(201, 213)]}),
    ("product_parts", "Give me every part number in the cm13 process.", {"ids": ["p12", "p56", "p2", "p84"]}),
    ("product_parts", "All p-numbers that show up in cm1's process, tooling included?",
     {"ids": ["p44", "p76", "p23", "p54", "p55", "p2", "p30", "p53", "p46", "p65", "p17"]}),
    ("product_parts", "what part numbers (parts and tooling both) does cm14 use?",
     {"ids": ["p83", "p7", "p57", "p3", "p84", "p72", "p71", "p70"]}),
    # before_after
    ("before_after", "On prv1, what has to be done directly before the spring assembly gets installed (op 50)?",
     {"all": ["Install diaphragm", "Install spring seat"], "none": ["Press-fit valve seat", "Install seat O-ring"]}),
    ("before_after", "prv1: once the stem assembly is in (op 110), what comes next (directly)?",
     {"all": ["Tighten lock nut"], "none": ["Apply torque", "Pre-tighten bonnet"]}),
    ("before_after", "Before the diaphragm can go on in prv1, which operations have to be finished (all of them, not just the last one)?",
     {"all": ["Tighten lock nut", "Install stem assembly", "Insert valve stem", "Press-fit guide bushing", "Install stem O-ring"],
      "none": ["Install seat O-ring", "Press-fit valve seat", "Install spring seat"]}),
    ("before_after", "Everything downstream of inserting the valve stem on prv1 - which ops depend on it, directly or indirectly?",
     {"all": ["Install stem assembly", "Tighten lock nut", "Install diaphragm", "Install spring assembly", "Pre-tighten bonnet", "Apply torque"],
      "none": ["Install seat O-ring", "Press-fit valve seat", "Install spring seat", "Press-fit guide bushing", "Install stem O-ring"]}),
    ("before_after", "cm7: after the snap-fit, what's the next operation?",
     {"all": ["Post-snap claw check"], "none": ["Pre-snap"]}),
    ("before_after", "What is done right before the plug TPA insulator goes in on cm15?",
     {"all": ["CCD inspection"], "none": ["Laser marking", "air blow"]}),
    ("before_after", "On cm14, what follows immediately after the part is dipped in the electronic oil?",
     {"all": ["socket part"], "none": ["Snap-fit", "Laser marking"]}),
    # times (prv1 only: the connectors state no times)
    ("times", "How long is step 9 on prv1 (in seconds)?", {"pattern": r"\b138\b"}),
    ("times", "What's the total assembly time for prv1, all twelve ops added up?",
     {"pattern": r"\b1135\b|\b18\.9\d*\b|\b18 ?min\w* (and )?55"}),
    ("times", "How much time does pushing the stem assembly through the bushing into the body take on prv1?",
     {"pattern": r"\b147\b"}),
    ("times", "prv1 - the lock nut tightening, how many seconds?", {"pattern": r"\b58\b"}),
    ("times", "Time for op 40 on the pressure reducing valve?", {"pattern": r"\b94\b"}),
    ("times", "how long does it take to pre-tighten the bonnet (prv1)?", {"pattern": r"\b67\b"}),
    ("times", "On prv1, what's the time for pressing the valve seat into the body?", {"pattern": r"\b82\b"}),
    # counts
    ("counts", "How many steps (in total) does prv1 have?", {"pattern": r"\b12\b|\btwelve\b"}),
    ("counts", "How many operations are listed for connector cm19?", {"pattern": r"\b23\b"}),
    ("counts", "cm16 - how many steps is that process, all told?", {"pattern": r"\b28\b"}),
    ("counts", "How many different tools does the prv1 work instruction use?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "Number of steps for cm6?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many distinct parts (by part number) are in prv1?", {"pattern": r"\b12\b|\btwelve\b"}),
    # products_using
    ("products_using", "Which connectors use an electric screwdriver?",
     {"pattern": products("cm1", "cm13", "cm14", no=[c for c in CM if c not in ("cm1", "cm13", "cm14")])}),
    ("products_using", "Where is inspection plate p60 used (which products)?",
     {"pattern": products("cm2", "cm3", no=[c for c in CM if c not in ("cm2", "cm3")])}),
    ("products_using", "Which products need the foolproof base p67?",
     {"pattern": products("cm7", "cm10", "cm11", no=[c for c in CM if c not in ("cm7", "cm10", "cm11")])}),
    ("products_using", "the M2x16 pan head screws p84 - which connectors take them?",
     {"pattern": products("cm13", "cm14", no=[c for c in CM if c not in ("cm13", "cm14")])}),
    ("products_using", "Which products is inspection plate p63 used on?",
     {"pattern": products("cm8", "cm9", no=[c for c in CM if c not in ("cm8", "cm9")])}),
    ("products_using", "Is the O-ring tool used on any product, and which one(s)?",
     {"pattern": products("prv1", no=CM)}),
    # loose_step
    ("loose_step", "What tool is used for the bit where the guide bushing gets pushed into the valve body (prv1)?",
     {"all": ["pressing tool"]}),
    ("loose_step", "On prv1, the step where the seal goes onto the stem - which parts (part numbers) are involved?",
     {"ids": ["p208", "p209"]}),
    ("loose_step", "cm7, where the springs get put in with the foolproof post: how many springs is that?",
     {"pattern": r"\b6\b|\bsix\b"}),
    ("loose_step", "What temperature is the heat-shrink equipment preheated to on cm19?", {"pattern": r"\b290\b"}),
    ("loose_step", "When the stripped wires get tinned on cm16, at what temperature?", {"pattern": r"\b420\b"}),
    ("loose_step", "For the laser marking on cm2 - how tall should the characters be?", {"pattern": r"\b1\.8\b"}),
    # part_ref
    ("part_ref", "what is p17 for?", {"all": ["screw"], "pattern": r"\bM4\b|\bcm1\b"}),
    ("part_ref", "How many of part p28 go into cm15?", {"pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "What's p83 (which product, what is it)?", {"all": ["electronic oil"], "pattern": r"\bcm14\b"}),
    ("part_ref", "p212 - what is it and in which step is it fitted?", {"all": ["lock nut"]}),
    ("part_ref", "What is p12, and how many of them are used (cm13)?", {"all": ["threaded pin"], "pattern": r"\b12\b"}),
    # refuse (the documents give no answer)
    ("refuse", "How long does the laser marking take on cm4?", {"refuse": True}),
    ("refuse", "What is the total assembly time for connector cm7?", {"refuse": True}),
    ("refuse", "Cycle time (seconds) of the snap-fit on cm12?", {"refuse": True}),
    ("refuse", "How long does the withstand voltage test on cm13 last?", {"refuse": True}),
    ("refuse", "What torque value (in Nm) is the bonnet tightened to on prv1?", {"refuse": True}),
    ("refuse", "Who supplies the diaphragm for prv1?", {"refuse": True}),
    ("refuse", "How many operators are needed on the cm1 line?", {"refuse": True}),
    ("refuse", "What air pressure (bar) is used for the high-pressure air blow on cm7?", {"refuse": True}),
]

out = Path(__file__).with_name("questions.jsonl")
with out.open("w", encoding="utf-8") as f:
    for cat, q, e in Q:
        f.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
print(len(Q), "questions ->", out)
