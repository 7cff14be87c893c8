"""Write questions.jsonl of the blind220 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID>` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*ids):
    """A pattern that needs every product ID as a whole word, in any order."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


RCX6_TOOLS = ["deck fixture", "arbor press", "spring hook", "pin punch", "torque wrench", "gasket roller", "load tester"]
FBK3_TOOLS = ["block fixture", "arbor press", "torque wrench", "soft mallet", "grease gun", "load tester"]
CMC2_TOOLS = ["cleat nest", "arbor press", "spring hook", "circlip pliers", "countersink bit", "hex key", "spring balance"]
DOS5_TOOLS = ["bench fixture", "bearing press", "soft mallet", "torque wrench", "gasket roller", "feeler gauge"]

Q = [
    # first_last
    ("first_last", "Right, first job when you start a RCX6 rope clutch?", {"all": ["Clamp housing"]}),
    ("first_last", "What's the last thing done to the FBK3 fairlead block before she's fit to go to sea?", {"all": ["Proof load test"]}),
    ("first_last", "which op kicks off the cam cleat CMC2", {"all": ["Place base plate"]}),
    ("first_last", "On the deck organiser DOS5, what step do we finish up with?", {"all": ["sheave play"]}),
    ("first_last", "How does the RCX6 end, what's the closing operation?", {"all": ["Load test"]}),
    ("first_last", "DOS5 - what do I do first?", {"all": ["Position base"]}),
    # product_tools
    ("product_tools", "What tools do I need laid out at the station to build the RCX6?", {"all": RCX6_TOOLS}),
    ("product_tools", "Give me every tool that gets used on the FBK3 block.", {"all": FBK3_TOOLS}),
    ("product_tools", "What gear do I fetch from the tool locker for the CMC2 cam cleat?", {"all": CMC2_TOOLS}),
    ("product_tools", "tools for the deck organiser DOS5, all of them please", {"all": DOS5_TOOLS}),
    ("product_tools", "Do I need a torque wrench anywhere on the CMC2?", {"yes": False}),
    # product_parts
    ("product_parts", "Which parts make up a rope clutch RCX6? Part numbers please.",
     {"ids": ["p6880", "p6881", "p6882", "p6883", "p6884", "p6885", "p6886", "p6887"]}),
    ("product_parts", "What's the bill of parts for the FBK3?",
     {"ids": ["p6880", "p6888", "p6889", "p6890", "p6891", "p6892", "p6893"]}),
    ("product_parts", "List the part numbers that go into one CMC2 cleat.",
     {"ids": ["p6880", "p6886", "p6894", "p6895", "p6896"]}),
    ("product_parts", "What parts do I draw from the bosun's stores for a DOS5 organiser?",
     {"ids": ["p6881", "p6890", "p6897", "p6898", "p6899"]}),
    # before_after
    ("before_after", "On the RCX6, what has to be done before I can mount the cam jaw?",
     {"all": ["Press cam bushing", "Fit jaw springs"], "none": ["Install lever handle", "Seal deck face", "Load test"]}),
    ("before_after", "FBK3: what comes straight after greasing the sheave?",
     {"all": ["Close cheeks"], "none": ["Insert sheave"]}),
    ("before_after", "Can I slip the torsion springs on the CMC2 before the cam axles are pressed in?", {"yes": False}),
    ("before_after", "On the cam cleat, does countersinking the mounting holes have to wait till the cams are mounted?", {"yes": False}),
    ("before_after", "FBK3 - is it ok to bolt the becket on before the sheave bearing has been pressed?", {"yes": True}),
    ("before_after", "DOS5, once the cover plate's made fast, what's next?",
     {"all": ["Apply deck gasket"], "none": ["Press bearings", "Position base", "Insert sheaves"]}),
    ("before_after", "Everything that must be finished on the RCX6 before the deck face gets sealed, all the way back to the start?",
     {"all": ["Clamp housing", "Press cam bushing", "Fit jaw springs", "Mount cam jaw", "Install lever handle"], "none": ["Load test"]}),
    # times
    ("times", "How long does the load test on the RCX6 take?", {"pattern": r"\b180\b|\b3(\.0)?\s*min"}),
    ("times", "Step 4 on the rope clutch RCX6, how much time is that?", {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "total time to put together one FBK3 fairlead block?", {"pattern": r"\b330\b|\b5\.5\s*min"}),
    ("times", "What's the time allowed for op 20 on the FBK3?", {"pattern": r"\b50\b"}),
    ("times", "On the CMC2, how long for getting the torsion springs on?", {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "All up, how many seconds does one CMC2 cam cleat take?", {"pattern": r"\b345\b"}),
    ("times", "What's the whole build time of the RCX6 clutch, start to finish?", {"pattern": r"\b565\b"}),
    # counts
    ("counts", "Aye, how many steps are there in the RCX6 instruction?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many operations has the deck organiser DOS5 got", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different tools does the FBK3 need?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many distinct part numbers go into a CMC2?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "Count of tools on the cam cleat CMC2?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many needle bearings does one DOS5 swallow?", {"pattern": r"\b4\b|\bfour\b"}),
    # products_using
    ("products_using", "Which of our deck fittings go through the arbor press?",
     {"pattern": prods("rcx6", "fbk3", "cmc2"), "none": ["DOS5"]}),
    ("products_using", "What products need the torque wrench?",
     {"pattern": prods("rcx6", "fbk3", "dos5"), "none": ["CMC2"]}),
    ("products_using", "Where do the M6 cap screws p6880 get used? Which products?",
     {"pattern": prods("rcx6", "fbk3", "cmc2"), "none": ["DOS5"]}),
    ("products_using", "Which builds does the gasket roller get hauled out for?",
     {"pattern": prods("rcx6", "dos5"), "none": ["FBK3", "CMC2"]}),
    ("products_using", "Which products take needle bearing p6890?",
     {"pattern": prods("fbk3", "dos5"), "none": ["RCX6", "CMC2"]}),
    ("products_using", "What gets tested on the load tester, which products?",
     {"pattern": prods("rcx6", "fbk3"), "none": ["CMC2", "DOS5"]}),
    # loose_step
    ("loose_step", "RCX6 - the bit where the pin gets knocked through the jaw, what tool do I use for that?", {"all": ["pin punch"]}),
    ("loose_step", "On the fairlead block FBK3, what do I squirt the grease into the bearing with?", {"all": ["grease gun"]}),
    ("loose_step", "CMC2, the step where you check the cams flick back by themselves, what's it called?", {"all": ["Spring check"]}),
    ("loose_step", "DOS5: when the sheaves get tapped home into their pockets, which tool?", {"all": ["soft mallet"]}),
    ("loose_step", "In the RCX6 build, how long is the job where the handle gets bolted on?", {"pattern": r"\b120\b|\b2\s*min"}),
    ("loose_step", "FBK3, the op where the top cheek plate goes on and gets screwed down - which parts go in there?",
     {"ids": ["p6893", "p6880"]}),
    # part_ref
    ("part_ref", "what's p6887 for?", {"all": ["lever handle"]}),
    ("part_ref", "How many of p6884 go into one RCX6 clutch?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "At which step does part p6892 go into the FBK3?", {"all": ["Insert sheave"]}),
    ("part_ref", "how many p6898 on a DOS5", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "What is part p6895?", {"all": ["toothed cam"]}),
    # refuse
    ("refuse", "What torque do the lever handle screws on the RCX6 get done up to?", {"refuse": True}),
    ("refuse", "What load is the FBK3 proof tested to, in kN?", {"refuse": True}),
    ("refuse", "Who supplies the torsion springs for the CMC2?", {"refuse": True}),
    ("refuse", "How long does it take to build a DOS5 deck organiser?", {"refuse": True}),
    ("refuse", "Which grease goes in the FBK3 sheave bearing?", {"refuse": True}),
    ("refuse", "What does a rope clutch RCX6 cost us to make?", {"refuse": True}),
    ("refuse", "What's the max line diameter the CMC2 cleat will hold?", {"refuse": True}),
    ("refuse", "First step on the genoa car GC4?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, e in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(c for c, _, _ in Q)))
