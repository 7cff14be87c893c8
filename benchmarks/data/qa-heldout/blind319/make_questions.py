"""Write questions.jsonl of the blind319 held-out set (run from this folder).

Facts come from docs/ as `kb show <ID> --json` prints them (times in seconds):
GMT5 total 560 s, GMR3 425 s, QRP8 227 s, QPA6 no times.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*ids):
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


GMT5_TOOLS = ["bearing press", "adhesive dispenser", "soldering iron", "air gun", "rotor fixture",
              "torque driver", "motor test bench"]
GMR3_TOOLS = ["assembly nest", "bearing press", "adhesive dispenser", "soldering iron", "rotor fixture",
              "torque driver", "balancing machine"]
QRP8_TOOLS = ["plate fixture", "adhesive dispenser", "screw inserter", "crimping pliers", "torque driver",
              "laser marker", "reference clamp"]
QPA6_TOOLS = ["assembly nest", "soft mallet", "torque driver", "grease syringe", "knob driver", "force gauge"]

Q = [
    # first_last
    ("first_last", "What's the very first thing done on the GMT5 pitch motor?", {"all": ["Press bearings"]}),
    ("first_last", "How does the QRP8 plate routing end - which op is the last one?", {"all": ["Fit test"]}),
    ("first_last", "GMR3 roll motor: what's the final operation before it leaves the line?",
     {"all": ["Balance check"]}),
    ("first_last", "Where does assembly of the QPA6 clamp start?", {"all": ["Load clamp body"]}),
    ("first_last", "For GMT5 and GMR3, what's the last step on each of them?",
     {"all": ["Run-in test", "Balance check"]}),
    ("first_last", "which operation opens the roll motor job, GMR3", {"all": ["Load roll base"]}),
    # product_tools
    ("product_tools", "List every tool the QPA6 line needs.", {"all": QPA6_TOOLS}),
    ("product_tools", "What tooling do I have to stock to build QRP8 plates?", {"all": QRP8_TOOLS}),
    ("product_tools", "Which tools are used on GMT5?", {"all": GMT5_TOOLS}),
    ("product_tools", "Which tools do GMT5 and GMR3 have in common?",
     {"all": ["bearing press", "adhesive dispenser", "soldering iron", "rotor fixture", "torque driver"],
      "none": ["air gun", "motor test bench", "balancing machine", "assembly nest"]}),
    ("product_tools", "what equipment goes into assembling the GMR3 roll motor?", {"all": GMR3_TOOLS}),
    # product_parts
    ("product_parts", "Give me the full parts list for GMT5.",
     {"ids": ["p10660", "p10661", "p10662", "p10663", "p10664", "p10665", "p10666", "p10667"]}),
    ("product_parts", "Which part numbers go into a QPA6 clamp?", {"ids": ["p10677", "p10678", "p10676", "p10679"]}),
    ("product_parts", "What parts is the QRP8 plate made of?",
     {"ids": ["p10672", "p10673", "p10674", "p10675", "p10676"]}),
    ("product_parts", "Which parts are shared between the GMT5 and the GMR3 motors?",
     {"ids": ["p10661", "p10663", "p10666", "p10667"]}),
    # before_after
    ("before_after", "On GMT5, what has to be finished before Fit rotor can start?",
     {"all": ["Solder phase wires", "Prepare rotor bell"], "none": ["Screw back cover", "Run-in test"]}),
    ("before_after", "QRP8: which op comes right after Drive safety stops?",
     {"all": ["Laser-mark scale"], "none": ["Bond rubber pad", "Insert camera screw", "Fit D-ring"]}),
    ("before_after", "On the QRP8, does the laser marking of the scale depend on the rubber pad being bonded first?",
     {"yes": False}),
    ("before_after", "What does threading the lock knob on the QPA6 have to wait for?",
     {"all": ["Drive safety stops", "Grease spindle"], "none": ["Clamp force test"]}),
    ("before_after", "Everything that must be done before the QPA6 clamp force test, please.",
     {"all": ["Load clamp body", "Fit clamp jaw", "Drive safety stops", "Grease spindle", "Thread lock knob"]}),
    ("before_after", "In the GMT5 routing, what follows directly once Bond stator is done?",
     {"all": ["Solder phase wires"], "none": ["Prepare rotor bell", "Press bearings"]}),
    ("before_after", "GMR3 - what comes just before the hall sensor board goes on?",
     {"all": ["Bond stator"], "none": ["Fit rotor", "Screw back cover", "Balance check"]}),
    # times
    ("times", "How long does step 3 on GMT5 take?", {"pattern": r"\b120\b|\b2(\.0)?\s*min"}),
    ("times", "Total assembly time for one QRP8 plate?", {"pattern": r"\b227\b"}),
    ("times", "What's the combined work content of one GMT5 plus one GMR3?", {"pattern": r"\b985\b"}),
    ("times", "how much time does the laser marking take on the QRP8", {"pattern": r"\b60\b|\b1(\.0)?\s*min"}),
    ("times", "GMR3, how long is the balance check?", {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "How long does it take to glue the stator in on the GMT5?", {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "If I add up the bearing pressing on GMT5 and on GMR3, how many seconds is that?",
     {"pattern": r"\b85\b"}),
    # counts
    ("counts", "How many steps are on the GMT5 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different part numbers does the GMR3 use?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many tools does the QPA6 need in total?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "Between QRP8 and QPA6, how many operations are there altogether?",
     {"pattern": r"\b13\b|\bthirteen\b"}),
    ("counts", "How many different part numbers are on the QRP8 bill?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many different tools do GMT5 and GMR3 need between them?", {"pattern": r"\b9\b|\bnine\b"}),
    # products_using
    ("products_using", "Which products use the torque driver?", {"pattern": prods("GMT5", "GMR3", "QRP8", "QPA6")}),
    ("products_using", "Where is the adhesive dispenser needed?",
     {"pattern": prods("GMT5", "GMR3", "QRP8"), "none": ["QPA6"]}),
    ("products_using", "Which products take part p10676?", {"pattern": prods("QRP8", "QPA6"), "none": ["GMT5", "GMR3"]}),
    ("products_using", "What products is the bearing press used on?",
     {"pattern": prods("GMT5", "GMR3"), "none": ["QRP8", "QPA6"]}),
    ("products_using", "which of our products have the ball bearings p10661 in them",
     {"pattern": prods("GMT5", "GMR3"), "none": ["QRP8", "QPA6"]}),
    ("products_using", "Who needs the assembly nest - which products?",
     {"pattern": prods("GMR3", "QPA6"), "none": ["GMT5", "QRP8"]}),
    # loose_step
    ("loose_step", "On GMT5, which step is the one where the magnets get blown clean?",
     {"all": ["Prepare rotor bell"]}),
    ("loose_step", "QRP8: the step where they put the length markings on the side of the plate - what's it called?",
     {"all": ["Laser-mark scale"]}),
    ("loose_step", "On the QPA6, which operation is the one where the thread gets lubed?", {"all": ["Grease spindle"]}),
    ("loose_step", "What tool do they use on GMR3 when the hall board gets soldered on?", {"all": ["soldering iron"]}),
    ("loose_step", "how long does crimping the little ring onto the QRP8 screw take?", {"pattern": r"\b25\b"}),
    ("loose_step", "What part goes in on the QPA6 when the knob gets screwed on?", {"ids": ["p10679"]}),
    # part_ref
    ("part_ref", "What is p10674 used for?", {"pattern": r"camera (mounting )?screw"}),
    ("part_ref", "How many of p10667 go into one GMR3?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "what's p10670", {"all": ["hall sensor board"]}),
    ("part_ref", "Which step of the QPA6 uses p10678?", {"all": ["Fit clamp jaw"]}),
    ("part_ref", "Tell me what part p10663 is.", {"all": ["retaining adhesive"]}),
    # refuse
    ("refuse", "What torque is the driver set to for the GMT5 back cover screws?", {"refuse": True}),
    ("refuse", "Who supplies the rubber pads for the QRP8?", {"refuse": True}),
    ("refuse", "What's the hourly output target for the QPA6 line?", {"refuse": True}),
    ("refuse", "How long does the clamp force test on the QPA6 take?", {"refuse": True}),
    ("refuse", "What minimum holding force does a QPA6 have to reach in the force test?", {"refuse": True}),
    ("refuse", "What does a GMR3 roll motor cost us to build?", {"refuse": True}),
    ("refuse", "Which operators are certified to run the laser marker?", {"refuse": True}),
    ("refuse", "How many grams of grease go on the QPA6 spindle?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
    print(len(Q), "questions")
