"""Write questions.jsonl of the blind524 held-out set (run from this folder).

Facts checked against `kb show TMX4 / LTN6 / BSX2` on the ingested docs/.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

TMX4_TOOLS = ["tuner fixture", "gear tweezers", "arbor press", "torque screwdriver", "torque gauge"]
LTN6_TOOLS = ["tuner fixture", "gear tweezers", "pin pusher", "arbor press", "thumb wheel key",
              "torque screwdriver", "spring scale"]
BSX2_TOOLS = ["saddle vise", "slot file", "hex key", "arbor press", "buffing wheel", "height gauge", "bag sealer"]
TMX4_PARTS = ["p14080", "p14081", "p14082", "p14083", "p14084", "p14085", "p14086", "p14087"]
LTN6_PARTS = ["p14080", "p14081", "p14088", "p14089", "p14090", "p14086", "p14087"]
BSX2_PARTS = ["p14091", "p14092", "p14093", "p14094", "p14095", "p14096", "p14097"]

Q = [
    # first_last
    ("first_last", "what operation is first for TMX4?", {"all": ["Mount housing"]}),
    ("first_last", "BSX2 the last thing we do is what?", {"all": ["Bag saddle"]}),
    ("first_last", "on the LTN6 which step is the end one", {"all": ["Lock test"]}),
    ("first_last", "how we begin the roller saddle, wich operation?", {"all": ["Clamp saddle blank"]}),
    ("first_last", "TMX4 finish with what step?", {"all": ["Turning test"]}),
    ("first_last", "locking machine head - start op please", {"all": ["Mount housing"]}),
    # product_tools
    ("product_tools", "which tools I need for TMX4, all of them", {"all": TMX4_TOOLS}),
    ("product_tools", "tool list for LTN6 ?", {"all": LTN6_TOOLS}),
    ("product_tools", "BSX2 what tools are use", {"all": BSX2_TOOLS}),
    ("product_tools", "give me every tool of the locking machine head", {"all": LTN6_TOOLS}),
    ("product_tools", "sealed tuning head needs which tools at the station", {"all": TMX4_TOOLS}),
    # product_parts
    ("product_parts", "all parts for TMX4?", {"ids": TMX4_PARTS}),
    ("product_parts", "LTN6 part list with numbers", {"ids": LTN6_PARTS}),
    ("product_parts", "what parts goes in the roller saddle BSX2", {"ids": BSX2_PARTS}),
    ("product_parts", "for sealed tuning head which components i must have ready", {"ids": TMX4_PARTS}),
    # before_after
    ("before_after", "TMX4: what must be finish before press string post?",
     {"all": ["Insert worm gear", "Press post bushing"], "none": ["Turning test", "Screw gear cover", "Fit tuner button"]}),
    ("before_after", "in TMX4 what come right after insert worm gear",
     {"all": ["Press string post", "Fit tuner button"], "none": ["Mount housing", "Screw gear cover", "Turning test"]}),
    ("before_after", "TMX4 which steps depend on press post bushing, also the later ones",
     {"all": ["Press string post", "Screw gear cover", "Turning test"],
      "none": ["Fit tuner button"]}),
    ("before_after", "LTN6 before lock test, what all steps must be done?",
     {"all": ["Mount housing", "Insert worm gear", "Insert locking pin", "Press post into housing",
              "Screw thumb wheel", "Fit tuner button"]}),
    ("before_after", "LTN6, the step after screw thumb wheel?",
     {"all": ["Lock test"], "none": ["Insert worm gear", "Insert locking pin"]}),
    ("before_after", "what I need done before pressing the post into housing on LTN6",
     {"all": ["Insert worm gear", "Insert locking pin"], "none": ["Screw thumb wheel", "Lock test", "Fit tuner button"]}),
    ("before_after", "BSX2 which op is just before polish saddle",
     {"all": ["Press roller"], "none": ["Check saddle height", "Bag saddle"]}),
    # times
    ("times", "TMX4 step 4 how long it take", {"pattern": r"\b60\b|\b1 min"}),
    ("times", "how much time is the turning test on TMX4", {"pattern": r"\b90\b|\b1[.,]5 min"}),
    ("times", "total time of TMX4 for one piece?", {"pattern": r"\b320\b"}),
    ("times", "BSX2 all ops together, how many seconds", {"pattern": r"\b225\b"}),
    ("times", "filing the string slot on the BSX2 take how many second", {"pattern": r"\b50\b"}),
    ("times", "BSX2 op 50 time?", {"pattern": r"\b40\b"}),
    ("times", "time for screw the gear cover, TMX4", {"pattern": r"\b45\b"}),
    # counts
    ("counts", "how many steps TMX4 has", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "BSX2 number of operations?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "how many different tools LTN6 use", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "count of tools for TMX4", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "how many height screws go in one BSX2", {"pattern": r"\b2\b|\btwo\b"}),
    ("counts", "LTN6 - how many part numbers there are?", {"pattern": r"\b7\b|\bseven\b"}),
    # products_using
    ("products_using", "which products use the arbor press", {"all": ["TMX4", "LTN6", "BSX2"]}),
    ("products_using", "torque screwdriver is in what products?", {"all": ["TMX4", "LTN6"], "none": ["BSX2"]}),
    ("products_using", "who uses part p14080", {"all": ["TMX4", "LTN6"], "none": ["BSX2"]}),
    ("products_using", "where do we need the hex key, which product", {"all": ["BSX2"], "none": ["TMX4", "LTN6"]}),
    ("products_using", "products with the button screw p14087?", {"all": ["TMX4", "LTN6"], "none": ["BSX2"]}),
    ("products_using", "spring scale is needed on which product", {"all": ["LTN6"], "none": ["TMX4", "BSX2"]}),
    # loose_step
    ("loose_step", "TMX4, the bit where the brass bush go in the top hole - which step is it?",
     {"pattern": r"press post bushing|\bstep 3\b"}),
    ("loose_step", "BSX2 when we make the saddle shiny, what tool?", {"all": ["buffing wheel"]}),
    ("loose_step", "LTN6 where the string is pulled to check it hold, which tool for that", {"all": ["spring scale"]}),
    ("loose_step", "in BSX2 when the little roller get its axle, what parts?", {"ids": ["p14095", "p14096"]}),
    ("loose_step", "TMX4 the cover goes on with screws, which step number is that", {"pattern": r"\b5\b"}),
    ("loose_step", "LTN6 putting the pin in the post cross hole, what must happen before it",
     {"all": ["Mount housing"], "none": ["Press post into housing", "Lock test"]}),
    # part_ref
    ("part_ref", "what is p14089", {"all": ["locking pin"]}),
    ("part_ref", "how many p14085 in TMX4?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "p14093 is used in which step", {"all": ["Insert intonation screw"]}),
    ("part_ref", "what is part p14083 for", {"all": ["string post"]}),
    ("part_ref", "p14097 what it is?", {"all": ["poly bag"]}),
    # refuse
    ("refuse", "how long is the lock test on LTN6?", {"refuse": True}),
    ("refuse", "what is total cycle time of the locking machine head", {"refuse": True}),
    ("refuse", "what torque in Nm for the cover screws on TMX4?", {"refuse": True}),
    ("refuse", "which supplier make the saddle roller", {"refuse": True}),
    ("refuse", "how many TMX4 we build in one shift", {"refuse": True}),
    ("refuse", "what colour is the tuner button", {"refuse": True}),
    ("refuse", "who is the operator for polishing the BSX2", {"refuse": True}),
    ("refuse", "price of one LTN6 in euro?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
