"""Write questions.jsonl of the blind152 held-out set (run from this folder)."""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*ids):
    return {"pattern": "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)}


Q = [
    # first_last
    ("first_last", "whats the very first thing i do on the torsion spring bracket GSB3?", {"all": ["Clamp bracket plate"]}),
    ("first_last", "Last op on grc6 before it goes out the door?", {"all": ["Spin check"]}),
    ("first_last", "where do I start with the lock handle glh5", {"all": ["Place housing"]}),
    ("first_last", "GCD2 cable drum - what's the final step?", {"all": ["Apply drum label"]}),
    ("first_last", "what do we finish the gsb3 bracket off with", {"all": ["Load test"]}),
    ("first_last", "first job on the roller carrier grc6?", {"all": ["Load carrier body"]}),
    # product_tools
    ("product_tools", "what tools do i need at my bench to build the GSB3 spring bracket",
     {"all": ["bracket fixture", "arbor press", "rivet gun", "socket wrench", "hex key", "torque test rig"]}),
    ("product_tools", "list every tool for grc6 pls",
     {"all": ["carrier nest", "arbor press", "socket wrench", "circlip pliers", "grease gun", "spin gauge"]}),
    ("product_tools", "Which tools does the lock handle GLH5 call for?",
     {"all": ["handle fixture", "rubber mallet", "hex key", "spring hook", "pin punch", "cordless screwdriver", "test key"]}),
    ("product_tools", "gonna set up for the cable drum gcd2, what tooling do I have to grab",
     {"all": ["drum mandrel", "arbor press", "hex key", "crimping tool", "cable guide", "snap fixture", "label roller"]}),
    ("product_tools", "Do I need a hex key for the roller carrier GRC6?", {"yes": False}),
    # product_parts
    ("product_parts", "what parts go into the gsb3 bracket, all of them",
     {"ids": ["p5670", "p5671", "p5672", "p5673", "p5674", "p5675", "p5676", "p5677"]}),
    ("product_parts", "parts list for the GRC6 roller carrier?",
     {"ids": ["p5678", "p5679", "p5680", "p5681", "p5682", "p5683", "p5675", "p5684"]}),
    ("product_parts", "What do I need to pull from stores to build one lock handle glh5?",
     {"ids": ["p5685", "p5686", "p5687", "p5677", "p5688", "p5689", "p5690", "p5691", "p5692"]}),
    ("product_parts", "which components make up the cable drum GCD2",
     {"ids": ["p5693", "p5694", "p5677", "p5695", "p5696", "p5697", "p5698"]}),
    # before_after
    ("before_after", "on gsb3, what comes right after I press the flange bearing in?",
     {"all": ["Fit anchor bolts"], "none": ["Rivet support arm"]}),
    ("before_after", "GSB3: what all has to be done before I can mount the winding cone?",
     {"all": ["Clamp bracket plate", "Press flange bearing", "Rivet support arm", "Fit anchor bolts"], "none": ["Load test"]}),
    ("before_after", "Is it ok to bolt the hinge plate on the grc6 before the roller stem goes in?", {"yes": True}),
    ("before_after", "grc6 - what needs finishing before i mount the roller?",
     {"all": ["Load carrier body", "Press roller bearing", "Insert roller stem", "Bolt hinge plate"],
      "none": ["Grease roller", "Spin check"]}),
    ("before_after", "what do i do after crimping the cable end on the cable drum",
     {"all": ["Wind cable"], "none": ["Press shaft sleeve"]}),
    ("before_after", "Which steps have to be done before the set screws get tightened on gcd2?",
     {"all": ["Mount drum body", "Press shaft sleeve"], "none": ["Crimp cable end", "Wind cable"]}),
    ("before_after", "on the lock handle, what's next once the cam plate is fitted?",
     {"all": ["Install return spring"], "none": ["Insert lock cylinder", "Place housing"]}),
    # times
    ("times", "how long does one gsb3 bracket take start to finish", {"pattern": r"\b370\b"}),
    ("times", "how long does mounting the winding cone take on GSB3?", {"pattern": r"\b90\b|1\.5 ?min"}),
    ("times", "total build time for the roller carrier grc6?", {"pattern": r"\b190\b"}),
    ("times", "How long is op 40 on the roller carrier?", {"pattern": r"\b50\b"}),
    ("times", "whats the total time on the cable drum GCD2", {"pattern": r"\b390\b|6\.5 ?min"}),
    ("times", "how much time for crimping the cable on gcd2", {"pattern": r"\b90\b|1\.5 ?min"}),
    ("times", "time for step 2 of the gcd2 drum?", {"pattern": r"\b60\b|\b1 ?min"}),
    # counts
    ("counts", "how many steps is the GSB3 bracket", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different parts go into a grc6?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "how many tools r used on the lock handle glh5", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "number of operations for the cable drum gcd2?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "GSB3 - how many diffrent tools do i need", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how many different part numbers are on the glh5 lock handle", {"pattern": r"\b9\b|\bnine\b"}),
    # products_using
    ("products_using", "which products get built with the arbor press?", {**prods("gsb3", "grc6", "gcd2"), "none": ["GLH5"]}),
    ("products_using", "what do we use a hex key on", {**prods("gsb3", "glh5", "gcd2"), "none": ["GRC6"]}),
    ("products_using", "Which products need the socket wrench?", {**prods("gsb3", "grc6"), "none": ["GLH5", "GCD2"]}),
    ("products_using", "where do the set screws p5677 get used, which products", prods("gsb3", "glh5", "gcd2")),
    ("products_using", "which assemblies take the flange nuts p5675?", {**prods("gsb3", "grc6"), "none": ["GLH5", "GCD2"]}),
    ("products_using", "what product uses a grease gun", {**prods("grc6"), "none": ["GSB3", "GLH5", "GCD2"]}),
    # loose_step
    ("loose_step", "the bit where the pop rivets go in on the spring bracket, which step is that?", {"all": ["Rivet support arm"]}),
    ("loose_step", "on the roller carrier which step is the greasing one and what do i use for it",
     {"all": ["Grease roller", "grease gun"]}),
    ("loose_step", "lock handle: when I knock the roll pin in, what tool is that?", {"all": ["pin punch"]}),
    ("loose_step", "cable drum - which step is it where the cable gets wrapped into the grooves", {"all": ["Wind cable"]}),
    ("loose_step", "gsb3 the part where we wind it a quarter turn to check for flex, how long is that",
     {"pattern": r"\b120\b|\b2 ?min"}),
    ("loose_step", "what tool for the step where the clip goes on, roller carrier grc6", {"all": ["circlip pliers"]}),
    # part_ref
    ("part_ref", "what is p5696", {"all": ["ferrule"]}),
    ("part_ref", "how many p5673 do i need per bracket", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "whats part p5688 for?", {"all": ["return spring"]}),
    ("part_ref", "How many of p5683 go on one grc6?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "p5694 - which step is that used in", {"all": ["Press shaft sleeve"]}),
    # refuse
    ("refuse", "what torque do the set screws on the winding cone get?", {"refuse": True}),
    ("refuse", "what spring wire size goes with the gsb3 bracket", {"refuse": True}),
    ("refuse", "how many grams of grease go into the grc6 roller?", {"refuse": True}),
    ("refuse", "how long does the lock handle glh5 take to build in total?", {"refuse": True}),
    ("refuse", "who supplies the nylon rollers for the roller carrier", {"refuse": True}),
    ("refuse", "how long is the lift cable on the gcd2 drum, in feet?", {"refuse": True}),
    ("refuse", "whats the max door weight the GRC6 carrier is rated for", {"refuse": True}),
    ("refuse", "How long does the function test on the lock handle take?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
