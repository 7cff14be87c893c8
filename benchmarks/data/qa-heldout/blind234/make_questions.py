"""Write questions.jsonl for held-out set blind234 (written blind; docs: data_connector.txt, prv1.md)."""
import json
from pathlib import Path


def has(*prods, absent=()):
    """Whole-word pattern: every product in prods named, none of absent named."""
    pos = "".join(rf"(?=[\s\S]*\b{p}\b)" for p in prods)
    neg = "".join(rf"(?![\s\S]*\b{p}\b)" for p in absent)
    return "^" + pos + neg


Q = [
    # first_last (connectors: document order)
    ("first_last", "whats the very first thing we do on cm4", {"all": ["laser marking"]}),
    ("first_last", "cm13 last op?", {"all": ["withstand voltage test"]}),
    ("first_last", "how do we start off cm16", {"all": ["break off"]}),
    ("first_last", "what step finishes cm14", {"all": ["withstand voltage"]}),
    ("first_last", "first step for connector cm2 pls", {"all": ["install contact"], "none": ["laser marking"]}),
    ("first_last", "cm15 what's the final operation", {"all": ["air blow"]}),
    # product_tools
    ("product_tools", "which tools do i need for the whole prv1 valve",
     {"all": ["o-ring tool", "pressing tool", "general tool", "thread tightening tool"]}),
    ("product_tools", "tools for cm14?", {"all": ["electric screwdriver", "wrench", "withstand voltage fixture"]}),
    ("product_tools", "wat tooling is used on cm7", {"all": ["foolproof positioning post", "foolproof base", "claw check"]}),
    ("product_tools", "list the equipment for building cm4", {"all": ["press", "continuity tester"]}),
    ("product_tools", "cm1 what tools do i need", {"all": ["electric screwdriver"]}),
    # product_parts
    ("product_parts", "all the part numbers in prv1",
     {"ids": ["p201", "p202", "p203", "p204", "p205", "p206", "p207", "p208", "p209", "p210", "p211", "p212"]}),
    ("product_parts", "every part number on cm4", {"ids": ["p37", "p34", "p16", "p4", "p45"]}),
    ("product_parts", "parts list for cm3 without the tooling", {"ids": ["p35", "p32", "p51", "p44"]}),
    ("product_parts", "what components make up cm13", {"ids": ["p12", "p56", "p2", "p84"]}),
    # before_after
    ("before_after", "on prv1 what has to be finished right before install spring assembly",
     {"all": ["install diaphragm", "install spring seat"], "none": ["tighten lock nut", "install seat o-ring"]}),
    ("before_after", "prv1 after the stem assembly goes in, whats next", {"all": ["tighten lock nut"], "none": ["install diaphragm"]}),
    ("before_after", "everything that must be done before op 30 on prv1, all the way back",
     {"all": ["tighten lock nut", "install stem assembly", "insert valve stem", "install stem o-ring", "press-fit guide bushing"],
      "none": ["install seat o-ring", "press-fit valve seat", "install spring seat"]}),
    ("before_after", "prv1 press-fit valve seat needs which op done first",
     {"all": ["install seat o-ring"], "none": ["install stem o-ring", "press-fit guide bushing"]}),
    ("before_after", "what can start once op 50 on the valve is done",
     {"all": ["pre-tighten bonnet", "apply torque"], "none": ["tighten lock nut"]}),
    ("before_after", "cm7 what comes after the snap fit", {"all": ["post-snap claw check"]}),
    ("before_after", "cm15 step after the ccd inspection", {"all": ["plug tpa insulator"]}),
    # times (prv1 only; seconds as stored)
    ("times", "how long is op 90 on prv1", {"pattern": r"\b138\b"}),
    ("times", "time for installing the stem assembly prv1", {"pattern": r"\b147\b"}),
    ("times", "total assembly time prv1 all ops added up", {"pattern": r"\b1135\b|\b18\s*min\w*\s*(and\s*)?55\b"}),
    ("times", "secs to tighten the lock nut on the valve", {"pattern": r"\b58\b"}),
    ("times", "prv1 torque step how many seconds", {"pattern": r"\b78\b"}),
    ("times", "how long does step 4 of prv1 take", {"pattern": r"\b94\b"}),
    ("times", "pressing the guide bushing into the body, duration?", {"pattern": r"\b102\b"}),
    # counts
    ("counts", "how many ops in the prv1 routing", {"pattern": r"\b12\b|\btwelve\b"}),
    ("counts", "number of steps for cm16", {"pattern": r"\b28\b"}),
    ("counts", "how many positioning springs go in cm12", {"pattern": r"\b14\b|\bfourteen\b"}),
    ("counts", "cm15 how many positioning claws", {"pattern": r"\b3\b|\bthree\b"}),
    ("counts", "how many different tools does prv1 use", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "cm4 step count", {"pattern": r"\b9\b|\bnine\b"}),
    # products_using
    ("products_using", "which connectors use the electric screwdriver",
     {"pattern": has("cm1", "cm13", "cm14", absent=("cm2", "cm7", "cm10", "prv1"))}),
    ("products_using", "where is the withstand voltage fixture used",
     {"pattern": has("cm13", "cm14", absent=("cm1", "cm4", "cm16", "cm19"))}),
    ("products_using", "what products need foolproof base p67",
     {"pattern": has("cm7", "cm10", "cm11", absent=("cm6", "cm12"))}),
    ("products_using", "which products have inspection plate p60 in them",
     {"pattern": has("cm2", "cm3", absent=("cm4", "cm5", "cm8", "cm9"))}),
    ("products_using", "the pan head screws p84, used in which connectors",
     {"pattern": has("cm13", "cm14", absent=("cm1", "cm15"))}),
    ("products_using", "who uses the thread tightening tool", {"pattern": has("prv1", absent=("cm1", "cm13", "cm14"))}),
    # loose_step
    ("loose_step", "prv1 the bit where the seat gets pushed into the body, which op", {"pattern": r"press-fit valve seat|\b(op\s*)?20\b"}),
    ("loose_step", "which step puts the o ring on the stem", {"all": ["install stem o-ring"]}),
    ("loose_step", "cm14 when do we dip the part in oil", {"all": ["immerse"]}),
    ("loose_step", "on cm15 where do the claws get looked at under the camera", {"all": ["ccd inspection"]}),
    ("loose_step", "the one where the bonnet gets torqued to spec, prv1", {"all": ["apply torque"]}),
    ("loose_step", "cm19 heat shrink step what temp", {"pattern": r"\b290\b"}),
    # part_ref
    ("part_ref", "what is p17 for", {"all": ["screw"]}),
    ("part_ref", "p211 what is it", {"all": ["guide bushing"]}),
    ("part_ref", "how many of p72 on cm14", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "what's p85", {"all": ["ccd"]}),
    ("part_ref", "whats p209 in the valve", {"all": ["valve stem"]}),
    # refuse (no times for connectors, facts not in the documents)
    ("refuse", "how long does laser marking take on cm2", {"refuse": True}),
    ("refuse", "cycle time for cm3", {"refuse": True}),
    ("refuse", "what torque value do we tighten the prv1 bonnet to", {"refuse": True}),
    ("refuse", "air pressure for the blow off on cm7?", {"refuse": True}),
    ("refuse", "who supplies the o-rings for the valve", {"refuse": True}),
    ("refuse", "how much force on the pneumatic press for cm8", {"refuse": True}),
    ("refuse", "seconds for the snap fit on cm10", {"refuse": True}),
    ("refuse", "what does one prv1 valve cost", {"refuse": True}),
]

out = Path(__file__).with_name("questions.jsonl")
with out.open("w") as f:
    for cat, q, exp in Q:
        f.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")
print(len(Q), "questions ->", out)
