"""Write questions.jsonl of the blind167 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def only(yes, no=()):
    """A pattern: every product in `yes` named as a whole word, none of `no`."""
    look = "".join(rf"(?=.*\b{p}\b)" for p in yes) + "".join(rf"(?!.*\b{p}\b)" for p in no)
    return "(?s)^" + look


ALL = ["PMC4", "SLH2", "TCB8", "ACH3"]


def others(*yes):
    return only(yes, [p for p in ALL if p not in yes])


Q = [
    # first_last
    ("first_last", "What's the very first thing done on the PMC4 crank?", {"all": ["Clamp crank housing"]}),
    ("first_last", "Which operation closes out the signal lamp housing SLH2?", {"all": ["Light output test"]}),
    ("first_last", "tcb8 - where do we start?", {"all": ["Mount base plate"]}),
    ("first_last", "Last job on the track circuit box before it leaves the bench?", {"all": ["Insulation test"]}),
    ("first_last", "How does the ACH3 axle counter head assembly begin?", {"all": ["Load sensor housing"]}),
    ("first_last", "what's the final step for PMC4", {"all": ["Crank function test"]}),
    # product_tools
    ("product_tools", "List every tool I need at the station for the point machine crank PMC4.",
     {"all": ["machine vice", "arbor press", "soft mallet", "spring pliers", "torque wrench", "pin punch",
              "force gauge"]}),
    ("product_tools", "Which tools does SLH2 call for?",
     {"all": ["assembly fixture", "gasket roller", "suction lifter", "torque driver", "connector pliers",
              "torque wrench", "photometer"]}),
    ("product_tools", "What tooling goes into building a TCB8?",
     {"all": ["assembly fixture", "torque driver", "rail clip tool", "relay puller", "crimp tool", "gland spanner",
              "insulation tester"]}),
    ("product_tools", "tools for the axle counter head, all of them please",
     {"all": ["potting fixture", "coil gripper", "soldering iron", "dispensing gun", "torque wrench",
              "wheel simulator"]}),
    ("product_tools", "Is a torque wrench needed anywhere on the track circuit box TCB8?", {"yes": False}),
    # product_parts
    ("product_parts", "Which parts go into PMC4?",
     {"ids": ["p8060", "p8061", "p8062", "p8063", "p8064", "p8065", "p8066"]}),
    ("product_parts", "Give me the full parts list for the signal lamp housing.",
     {"ids": ["p8070", "p8071", "p8072", "p8073", "p8074", "p8075", "p8076", "p8077", "p8065"]}),
    ("product_parts", "what components does the TCB8 box need",
     {"ids": ["p8080", "p8081", "p8074", "p8082", "p8084", "p8083", "p8085", "p8086", "p8087", "p8088"]}),
    ("product_parts", "ACH3 bill of materials?",
     {"ids": ["p8090", "p8091", "p8092", "p8093", "p8094", "p8095", "p8065"]}),
    # before_after
    ("before_after", 'On PMC4, which steps have to be finished right before "Mount crank handle"?',
     {"all": ["Insert crank shaft", "Fit detent springs"], "none": ["Drive locking pin", "Crank function test"]}),
    ("before_after", "Once the crank bearing is pressed flush, what's the next operation?",
     {"all": ["Insert crank shaft"], "none": ["Clamp crank housing", "Fit detent springs"]}),
    ("before_after", 'Does the bearing press-in on the crank (step 2) have to be done before "Drive locking pin"?',
     {"yes": True}),
    ("before_after", "Which operations feed directly into op 60 Close rear cover on SLH2?",
     {"all": ["Seat signal lens", "Connect wiring loom"], "none": ["Clip sun hood", "Light output test"]}),
    ("before_after", 'Does "Roll in lens gasket" have to wait until the LED board is mounted?', {"yes": False}),
    ("before_after", "What do I need to have done before soldering the coil leads on the axle counter head?",
     {"all": ["Insert transmitter coil", "Insert receiver coil"],
      "none": ["Pot electronics", "Fit rail clamp", "Count pulse test"]}),
    ("before_after", 'ACH3: what follows "Pot electronics"?',
     {"all": ["Fit rail clamp"], "none": ["Solder coil leads", "Load sensor housing"]}),
    ("before_after", 'On TCB8, which step comes right after "Wire terminals"?',
     {"all": ["Fit cable glands"], "none": ["Mount base plate", "Snap terminal blocks"]}),
    # times
    ("times", "How long is step 4 on PMC4?", {"pattern": r"\b60\b|\b1 min"}),
    ("times", "Total assembly time for the signal lamp housing SLH2?", {"pattern": r"\b450\b|\b7\.5 min"}),
    ("times", 'How much time does the "Close rear cover" step take?', {"pattern": r"\b90\b|\b1\.5 min"}),
    ("times", "how long does the potting take on the axle counter head", {"pattern": r"\b120\b|\b2 min"}),
    ("times", "ACH3 overall cycle time, all steps added up?", {"pattern": r"\b455\b"}),
    ("times", "What's the standard time where it says \"Drive the locking pin through handle and shaft\"?",
     {"pattern": r"\b25\b"}),
    ("times", "How many seconds in total to build one point machine crank?", {"pattern": r"\b410\b"}),
    # counts
    ("counts", "How many steps in the PMC4 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many operations are there for TCB8?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many terminal blocks go into the track circuit box?", {"pattern": r"\b12\b|\btwelve\b"}),
    ("counts", "How many different tools does ACH3 use?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many distinct parts make up SLH2?", {"pattern": r"\b9\b|\bnine\b"}),
    ("counts", "How many M8 bolts does the signal lamp housing take?", {"pattern": r"\b4\b|\bfour\b"}),
    # products_using
    ("products_using", "Which products use the torque wrench?", {"pattern": others("PMC4", "SLH2", "ACH3")}),
    ("products_using", "Where is the torque driver used?", {"pattern": others("SLH2", "TCB8")}),
    ("products_using", "Which assemblies take part p8065?", {"pattern": others("PMC4", "SLH2", "ACH3")}),
    ("products_using", "which products need the M4 screws", {"pattern": others("SLH2", "TCB8")}),
    ("products_using", "What products is the assembly fixture used on?", {"pattern": others("SLH2", "TCB8")}),
    ("products_using", "Which products call for a soldering iron?", {"pattern": others("ACH3")}),
    # loose_step
    ("loose_step", "the bit where the lens gasket gets rolled in on SLH2 - which tool is that?",
     {"all": ["gasket roller"]}),
    ("loose_step", "On the crank, what is the step where the springs go into the pockets called?",
     {"all": ["Fit detent springs"]}),
    ("loose_step", "In ACH3 where it says fill the housing up to the fill mark, what material goes in?",
     {"all": ["potting compound"]}),
    ("loose_step", "TCB8: which step has me plugging the relay in?", {"all": ["Install track relay"]}),
    ("loose_step", "What do I use on SLH2 when plugging the loom into the LED board?", {"all": ["connector pliers"]}),
    ("loose_step", 'On PMC4, the step that says "tighten the four M8 bolts to spec" - which tool?',
     {"all": ["torque wrench"]}),
    # part_ref
    ("part_ref", "What is p8082 for?", {"all": ["terminal block"]}),
    ("part_ref", "How many of p8063 go into the crank?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "p8094 - which step uses it?", {"all": ["Pot electronics"]}),
    ("part_ref", "How many p8065 does one ACH3 need?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "what is part p8076", {"all": ["rear cover"]}),
    # refuse
    ("refuse", "What torque should the M8 bolts on the crank handle be tightened to?", {"refuse": True}),
    ("refuse", "How long does it take to build a TCB8?", {"refuse": True}),
    ("refuse", "What is the minimum insulation resistance for the TCB8 insulation test?", {"refuse": True}),
    ("refuse", "Who supplies the signal lens for SLH2?", {"refuse": True}),
    ("refuse", "How long does the potting compound on ACH3 have to cure?", {"refuse": True}),
    ("refuse", "How many steps are there in the balise housing BH7 routing?", {"refuse": True}),
    ("refuse", "What colour does the LED board of the signal lamp housing light?", {"refuse": True}),
    ("refuse", "What wire gauge is the TCB8 wire harness made of?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, exp in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": exp}, ensure_ascii=False) + "\n")
    print(len(Q))
