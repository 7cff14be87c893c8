"""Write questions.jsonl of the blind321 held-out set (run from this folder).

    python make_questions.py

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def every(*ids: str) -> str:
    """A pattern that needs every product ID as a whole word, in any order."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


RTP4_PARTS = ["p10700", "p10701", "p10702", "p10703", "p10704", "p10705", "p10706", "p10718"]
SBA2_PARTS = ["p10707", "p10708", "p10709", "p10710", "p10711", "p10712", "p10713", "p10718"]
TTP6_PARTS = ["p10714", "p10715", "p10716", "p10717", "p10718", "p10719"]

Q = [
    # first_last (6)
    ("first_last", "What's the very first thing you do when building a race toe piece RTP4?",
     {"all": ["Mount toe housing"]}),
    ("first_last", "Which operation finishes off RTP4?", {"all": ["Release value check"]}),
    ("first_last", "On the ski brake arm SBA2, which op starts the assembly?", {"all": ["Clamp brake pedal"]}),
    ("first_last", "what is the last step of SBA2", {"all": ["Brake function test"]}),
    ("first_last", "I'm starting a TTP6 touring toe piece. What do I do first?", {"all": ["Mount base plate"]}),
    ("first_last", "Which step closes out the TTP6 assembly?", {"all": ["Step-in test"]}),
    # product_tools (5)
    ("product_tools", "Which tools do I need to put together an RTP4?",
     {"all": ["toe fixture", "pin press", "wing jig", "spring compressor", "torque driver", "release tester"]}),
    ("product_tools", "List all the tooling for the SBA2 brake arm, please.",
     {"all": ["brake fixture", "pin press", "arm jig", "spring hook", "circlip pliers", "torque driver",
              "cap press", "brake test rig"]}),
    ("product_tools", "What equipment has to be at the station for TTP6?",
     {"all": ["toe fixture", "pin press", "jaw jig", "spring compressor", "torque driver", "test boot"]}),
    ("product_tools", "Which tools do the RTP4 and the TTP6 have in common?",
     {"all": ["toe fixture", "pin press", "spring compressor", "torque driver"],
      "none": ["wing jig", "jaw jig", "release tester", "test boot"]}),
    ("product_tools", "Is there a tool on RTP4 that gets used in more than one step? Which one?",
     {"all": ["torque driver"], "none": ["wing jig", "release tester"]}),
    # product_parts (4)
    ("product_parts", "Give me the parts list for RTP4.", {"ids": RTP4_PARTS}),
    ("product_parts", "What parts go into one SBA2?", {"ids": SBA2_PARTS}),
    ("product_parts", "which components does the touring toe piece TTP6 consist of?", {"ids": TTP6_PARTS}),
    ("product_parts", "What is the base part of the RTP4?", {"ids": ["p10700"], "all": ["toe housing"]}),
    # before_after (8)
    ("before_after", "On RTP4, what all has to be done before I can close the top cover?",
     {"all": ["Mount toe housing", "Insert wing pivots", "Fit toe wings", "Load release spring",
              "Set DIN adjuster"]}),
    ("before_after", "RTP4: which steps have to be finished before the toe wings can go on?",
     {"all": ["Mount toe housing", "Insert wing pivots"], "none": ["Load release spring", "Set DIN adjuster"]}),
    ("before_after", "After the release spring is loaded on RTP4, what's the next operation?",
     {"all": ["Set DIN adjuster"], "none": ["Insert wing pivots"]}),
    ("before_after", "Can I set the DIN adjuster on an RTP4 before the toe wings are fitted?", {"yes": True}),
    ("before_after", "For SBA2, what needs to be done before op 50, the axle clips?",
     {"all": ["Clamp brake pedal", "Insert arm axle", "Mount brake arms"], "none": ["Fit torsion spring"]}),
    ("before_after", "Which operations feed directly into attaching the mounting plate on SBA2?",
     {"all": ["Fit torsion spring", "Secure axle clips"], "none": ["Push on arm caps", "Brake function test"]}),
    ("before_after", "On the brake arm SBA2, which steps can only happen once the torsion spring is in?",
     {"all": ["Attach mounting plate", "Push on arm caps", "Brake function test"],
      "none": ["Insert arm axle", "Mount brake arms", "Secure axle clips"]}),
    ("before_after", "TTP6 - once the toe jaws are fitted, what do I do next?",
     {"all": ["Insert U-spring"], "none": ["Step-in test"]}),
    # times (7)
    ("times", "How long does step 3 on RTP4 take?", {"pattern": r"\b90\b|\b1[.,]5 min"}),
    ("times", "What's the total assembly time of one RTP4?", {"pattern": r"\b590\b|9 min\w* (and )?50"}),
    ("times", "How much time is planned for checking the release value on the RTP4?",
     {"pattern": r"\b180\b|\b3 min"}),
    ("times", "RTP4: how long does loading the release spring take?", {"pattern": r"\b120\b|\b2 min"}),
    ("times", "What's the time for op 40 on SBA2?", {"pattern": r"\b45\b"}),
    ("times", "Adding up all the operations, how long does an SBA2 brake arm take to build?",
     {"pattern": r"\b305\b|5 min\w* (and )?5 s"}),
    ("times", "how many seconds for pushing the rubber caps on the SBA2 arms?", {"pattern": r"\b25\b"}),
    # counts (6)
    ("counts", "How many steps are there in the RTP4 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many operations does SBA2 have?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "Number of steps for the TTP6?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different tools does the RTP4 need?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many distinct part numbers are on the TTP6?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many brake arms go into a single SBA2?", {"pattern": r"\b2\b|\btwo\b"}),
    # products_using (6)
    ("products_using", "Which products use the torque driver?", {"pattern": every("RTP4", "SBA2", "TTP6")}),
    ("products_using", "Where do we need the pin press — which products?", {"pattern": every("RTP4", "SBA2", "TTP6")}),
    ("products_using", "Which products is the spring compressor used on?",
     {"pattern": every("RTP4", "TTP6"), "none": ["SBA2"]}),
    ("products_using", "What products get clamped in the toe fixture?",
     {"pattern": every("RTP4", "TTP6"), "none": ["SBA2"]}),
    ("products_using", "Which of our products take the Torx screws p10718?",
     {"pattern": every("RTP4", "SBA2", "TTP6")}),
    ("products_using", "Is the spring hook used on any product? Which?",
     {"pattern": every("SBA2"), "none": ["RTP4", "TTP6"]}),
    # loose_step (6)
    ("loose_step", "On RTP4, which step is the one where the big spring gets squeezed into the tube?",
     {"all": ["Load release spring"]}),
    ("loose_step", "In the SBA2 build, where do the rubber bits go onto the ends of the arms?",
     {"all": ["Push on arm caps"]}),
    ("loose_step", "TTP6: what's the operation where you click a boot in and out?", {"all": ["Step-in test"]}),
    ("loose_step", "Which SBA2 step puts the little clips on the axle ends?", {"all": ["Secure axle clips"]}),
    ("loose_step", "RTP4 - the bit where the lid goes on and gets screwed down, which step is that?",
     {"all": ["Close top cover"]}),
    ("loose_step", "On TTP6, which step is where the axles for the jaws get pressed into the plate?",
     {"all": ["Press jaw axles"]}),
    # part_ref (5)
    ("part_ref", "What is part p10705 for?", {"pattern": r"DIN adjust"}),
    ("part_ref", "How many p10718 screws go into one RTP4?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "Which step of SBA2 uses p10711?", {"all": ["Secure axle clips"]}),
    ("part_ref", "what's p10717?", {"pattern": r"U-spring"}),
    ("part_ref", "How many of p10709 does an SBA2 need?", {"pattern": r"\b2\b|\btwo\b"}),
    # refuse (8)
    ("refuse", "What torque should the cover screws on the RTP4 be tightened to?", {"refuse": True}),
    ("refuse", "How long does the step-in test on TTP6 take?", {"refuse": True}),
    ("refuse", "Who supplies the torsion spring for the SBA2?", {"refuse": True}),
    ("refuse", "What material are the SBA2 brake arms made of?", {"refuse": True}),
    ("refuse", "What's the last step for the heel piece HLP3?", {"refuse": True}),
    ("refuse", "How many SBA2 units do we build per shift?", {"refuse": True}),
    ("refuse", "What release torque counts as a pass in the RTP4 release value check?", {"refuse": True}),
    ("refuse", "What colour is the locking lever on the TTP6?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}, ensure_ascii=False) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(c for c, _, _ in Q)))
