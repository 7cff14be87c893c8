"""Write questions.jsonl of the blind245 held-out set (run from this folder). Expectations follow docs/."""

import json
from pathlib import Path


def allof(*ids):
    """A whole-word pattern that needs every product ID (any order, across lines)."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = [
    # first_last
    ("first_last", "the tech on the brake line wants to know what the very first job on the WBK4 wheel lock is", {"all": ["Mount lock bracket"]}),
    ("first_last", "he's asking what the last thing they do on the caster swivel head CSH8 is before it ships", {"all": ["Swivel check"]}),
    ("first_last", "Tech asks: on DBL2, where do I start?", {"all": ["Clamp lever housing"]}),
    ("first_last", "what's the final operation on the drum brake lever DBL2? the tech needs it for his checklist", {"all": ["Pull test"]}),
    ("first_last", "the technician would like to know which operation opens the CHA6 hub routing", {"all": ["Load wheel hub"]}),
    ("first_last", "CHA6 - he says what is the closing step on that one", {"all": ["Stamp lot number"]}),
    # product_tools
    ("product_tools", "the tech is setting up a bench for WBK4, which tools will he need for the whole job?",
     {"all": ["brake fixture", "torque wrench", "arbor press", "spring hook", "grip mandrel", "feeler gauge", "test wheel rig"]}),
    ("product_tools", "he wants a list of every tool used building the CSH8 swivel head",
     {"all": ["fork nest", "bearing press", "stem guide", "torque wrench", "hex key", "play gauge"]}),
    ("product_tools", "could you tell the technician what tooling the DBL2 lever assembly calls for",
     {"all": ["bench vice", "cable threader", "spring hook", "crimping pliers", "grip mandrel", "torque wrench", "cable tension gauge"]}),
    ("product_tools", "tech asks which tools go into making the CHA6 caster hub",
     {"all": ["hub fixture", "bearing press", "tyre lever", "wheel balancer", "hand stamp"]}),
    ("product_tools", "on WBK4 step 3, what tool is he supposed to use?", {"all": ["arbor press"], "none": ["spring hook", "feeler gauge"]}),
    # product_parts
    ("product_parts", "the tech needs all the parts for one WBK4 wheel lock, can you list them", {"ids": ["p2280", "p2281", "p2282", "p2283", "p2284", "p2285", "p2286"]}),
    ("product_parts", "what parts does the CSH8 caster swivel head take? he's picking the kit", {"ids": ["p2285", "p2287", "p2288", "p2289", "p2290", "p2291", "p2292"]}),
    ("product_parts", "he asks for the full bill of parts on DBL2", {"ids": ["p2283", "p2293", "p2294", "p2295", "p2296"]}),
    ("product_parts", "which components go into a CHA6 hub?", {"ids": ["p2292", "p2297", "p2298", "p2299"]}),
    # before_after
    ("before_after", "on WBK4 the tech wants to know which steps feed directly into adjusting the shoe gap",
     {"all": ["Bolt brake shoe", "Fit lever grip"], "none": ["Function test", "Hook return spring"]}),
    ("before_after", "he asks what all has to be finished on WBK4 before the lever grip can go on",
     {"all": ["Mount lock bracket", "Insert pivot pin", "Hook return spring"], "none": ["Bolt brake shoe", "Adjust shoe gap", "Function test"]}),
    ("before_after", "CSH8: tech says before he bolts the mounting flange, what needs to be done already?",
     {"all": ["Load caster fork", "Press stem bearings", "Insert swivel stem", "Tighten locknut", "Fit axle bolt"], "none": ["Press dust cap", "Swivel check"]}),
    ("before_after", "once the locknut is tightened on the CSH8, what's the very next operation?",
     {"all": ["Bolt mounting flange"], "none": ["Press dust cap", "Swivel check", "Fit axle bolt"]}),
    ("before_after", "the tech just hooked the return spring on a DBL2, what does he do next",
     {"all": ["Crimp cable clamps"], "none": ["Tension cable", "Pull test", "Thread brake cable"]}),
    ("before_after", "for CHA6 he'd like to know everything that must be complete before the runout check",
     {"all": ["Load wheel hub", "Press hub bearings", "Fit PU tyre", "Press dust caps"], "none": ["Stamp lot number"]}),
    ("before_after", "on the CHA6, which step comes right after pressing in the hub bearings?",
     {"all": ["Press dust caps"], "none": ["Fit PU tyre", "Runout check", "Stamp lot number"]}),
    # times
    ("times", "how long does a whole WBK4 wheel lock take to build? the tech is planning his shift", {"pattern": r"\b390\b|\b6\.5 ?min"}),
    ("times", "tech asks how much time is allowed for step 6 on WBK4", {"pattern": r"\b120\b|\b2 ?min"}),
    ("times", "on WBK4, how long should the function test at the end run?", {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "what's the total assembly time for the CSH8 swivel head", {"pattern": r"\b210\b|\b3\.5 ?min"}),
    ("times", "he wants the time for op 40 on the CSH8 sheet", {"pattern": r"\b35\b"}),
    ("times", "the tech asks for the overall time to put together one CHA6", {"pattern": r"\b420\b|\b7 ?min"}),
    ("times", "how long is the step where the tyre goes on the CHA6 hub?", {"pattern": r"\b120\b|\b2 ?min"}),
    # counts
    ("counts", "how many steps are in the WBK4 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "tech wants to know how many different part numbers the CSH8 uses", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many different tools does he need for CHA6", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "DBL2 - how many operations is that in total?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "he's asking how many distinct tools are used on the DBL2 lever", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "number of different tools on the CSH8 swivel head?", {"pattern": r"\b6\b|\bsix\b"}),
    # products_using
    ("products_using", "the torque wrench at station 2 is out for calibration, the tech wants to know which products use one",
     {"pattern": allof("WBK4", "CSH8", "DBL2"), "none": ["CHA6"]}),
    ("products_using", "which of our products need the bearing press?", {"pattern": allof("CSH8", "CHA6"), "none": ["WBK4", "DBL2"]}),
    ("products_using", "he asks what products a spring hook is used on", {"pattern": allof("WBK4", "DBL2"), "none": ["CSH8", "CHA6"]}),
    ("products_using", "we're short on the M6 hex bolts p2285, which products are affected?", {"pattern": allof("WBK4", "CSH8"), "none": ["DBL2", "CHA6"]}),
    ("products_using", "tech asks which assemblies the dust cap p2292 goes into", {"pattern": allof("CSH8", "CHA6"), "none": ["WBK4", "DBL2"]}),
    ("products_using", "where else is the return spring p2283 used, he wants every product", {"pattern": allof("WBK4", "DBL2"), "none": ["CSH8", "CHA6"]}),
    # loose_step
    ("loose_step", "on the WBK4, the bit where they set how far the shoe sits off the tyre, what tool is that done with?", {"all": ["feeler gauge"]}),
    ("loose_step", "CSH8 - the step where the little cap gets pushed onto the top of the stem, how long is it?", {"pattern": r"\b15\b"}),
    ("loose_step", "for DBL2 he's asking what tool is used when they squeeze the clamps onto the cable ends", {"all": ["crimping pliers"]}),
    ("loose_step", "when the tyre is stretched over the rim on CHA6, which tool does the tech use?", {"all": ["tyre lever"]}),
    ("loose_step", "which step on WBK4 is the one where the spring gets hooked between the lever and the bracket?", {"pattern": r"hook return spring|\bstep 4\b"}),
    ("loose_step", "on CSH8, when the stem is slid up through the bearings, what part goes in there?", {"ids": ["p2289"]}),
    # part_ref
    ("part_ref", "tech found a bag labelled p2291, what is it for?", {"all": ["axle bolt"]}),
    ("part_ref", "how many p2298 go into one CHA6?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "he asks how many of p2285 are needed per WBK4", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "what exactly is part p2294?", {"all": ["brake cable"]}),
    ("part_ref", "what is p2299 and where does it go?", {"all": ["PU tyre"]}),
    # refuse
    ("refuse", "what torque should the M6 bolts on the WBK4 brake shoe be tightened to?", {"refuse": True}),
    ("refuse", "how long does it take to build one DBL2 drum brake lever?", {"refuse": True}),
    ("refuse", "the tech wants the time allowed for threading the brake cable on DBL2", {"refuse": True}),
    ("refuse", "which grease goes on the CSH8 stem bearings?", {"refuse": True}),
    ("refuse", "what's the maximum runout allowed at the CHA6 runout check?", {"refuse": True}),
    ("refuse", "who supplies the hub bearings for CHA6?", {"refuse": True}),
    ("refuse", "what is the set tension the DBL2 cable should be adjusted to, in newtons?", {"refuse": True}),
    ("refuse", "how much does a PU tyre cost us per piece?", {"refuse": True}),
]

if __name__ == "__main__":
    with (Path(__file__).resolve().parent / "questions.jsonl").open("w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
