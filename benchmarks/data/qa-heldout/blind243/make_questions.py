"""Write questions.jsonl of the blind243 held-out set (run from this folder).

    python make_questions.py

Expectations follow the committed documents in docs/ (times in seconds as the knowledge base stores them).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

CBS8_TOOLS = ["carrier fixture", "bearing press", "burr alignment tool", "torque driver", "collar wrench", "test spindle"]
FBS3_TOOLS = ["plate nest", "burr alignment tool", "torque driver", "washer pliers", "carrier fixture",
              "grease brush", "dial gauge"]
HOP5_TOOLS = ["hopper fixture", "snap tool", "seal press", "pin punch", "label applicator"]
HDG6_TOOLS = ["gate fixture", "seal press", "slide guide", "torque driver", "cycle counter"]
CBS8_PARTS = ["p2080", "p2081", "p2082", "p2083", "p2084", "p2085"]
FBS3_PARTS = ["p2086", "p2087", "p2084", "p2088", "p2089", "p2090"]
HOP5_PARTS = ["p2091", "p2092", "p2093", "p2094", "p2095", "p2096"]
HDG6_PARTS = ["p2097", "p2098", "p2099", "p2084"]

CBS8_OPS = ["Clamp burr carrier", "Press carrier bearing", "Insert inner burr", "Seat outer burr ring",
            "Screw outer burr ring", "Mount adjustment collar", "Spin test"]
FBS3_OPS = ["Place burr plate", "Fit lower flat burr", "Screw lower burr", "Insert spring washers",
            "Mount upper burr carrier", "Grease adjustment thread", "Flatness check"]


def products(yes, no=()):
    """Whole-word match of every product in yes (any order), none of those in no."""
    pat = r"(?s)\A" + "".join(rf"(?=.*\b{p}\b)" for p in yes)
    if no:
        pat += "(?!.*\\b(?:" + "|".join(no) + ")\\b)"
    return {"pattern": pat}


def num(n, word=None, extra=None):
    alts = [rf"\b{n}\b"] + ([rf"\b{word}\b"] if word else []) + ([extra] if extra else [])
    return {"pattern": "|".join(alts)}


Q = [
    # first_last
    ("first_last", "What's the very first operation when building a CBS8 burr set?", {"all": ["Clamp burr carrier"]}),
    ("first_last", "Which op finishes off the flat burr set?", {"all": ["Flatness check"]}),
    ("first_last", "Where do I start on the bean hopper?", {"all": ["Clamp hopper body"]}),
    ("first_last", "And what's the last thing we do to a HOP5 before it's done?", {"all": ["Apply capacity label"]}),
    ("first_last", "First step for the hopper dosing gate HDG6?", {"all": ["Place gate housing"]}),
    ("first_last", "The conical burr set - what does it end with?", {"all": ["Spin test"]}),
    # product_tools
    ("product_tools", "Which tools will I need to build the conical burr set?", {"all": CBS8_TOOLS}),
    ("product_tools", "What tooling has to be at the bench for FBS3?", {"all": FBS3_TOOLS}),
    ("product_tools", "Can you list all the tools used on the bean hopper?", {"all": HOP5_TOOLS}),
    ("product_tools", "what equipment does the dosing gate assembly use", {"all": HDG6_TOOLS}),
    ("product_tools", "Which tool do we fit the hopper lid with on HOP5?", {"all": ["snap tool"]}),
    # product_parts
    ("product_parts", "What part numbers make up a CBS8?", {"ids": CBS8_PARTS}),
    ("product_parts", "Give me the full parts list for the flat burr set.", {"ids": FBS3_PARTS}),
    ("product_parts", "Which components go into the bean hopper HOP5?", {"ids": HOP5_PARTS}),
    ("product_parts", "What parts do I have to pick for one hopper dosing gate?", {"ids": HDG6_PARTS}),
    # before_after
    ("before_after", "On CBS8, which steps directly have to be done before the adjustment collar can be mounted?",
     {"all": ["Insert inner burr", "Screw outer burr ring"], "none": ["Spin test"]}),
    ("before_after", "List every step that has to be finished, all the way back, before the CBS8 spin test.",
     {"all": CBS8_OPS[:6]}),
    ("before_after", "What's the next operation right after op 30 on the flat burr set?",
     {"all": ["Mount upper burr carrier"], "none": ["Flatness check", "Place burr plate"]}),
    ("before_after", "Everything that must be complete before the adjustment thread gets greased on FBS3, including indirect prerequisites?",
     {"all": FBS3_OPS[:5], "none": ["Flatness check"]}),
    ("before_after", "For the bean hopper, what step comes immediately before inserting the throat seal?",
     {"all": ["Fit shutter slide"], "none": ["Attach lid hinge", "Fit hopper lid", "Apply capacity label"]}),
    ("before_after", "Once the lid hinge is attached on HOP5, which step follows directly?",
     {"all": ["Fit hopper lid"], "none": ["Insert throat seal", "Fit shutter slide"]}),
    ("before_after", "What gets done on HDG6 just before the function test?",
     {"all": ["Secure slide stop"], "none": ["Place gate housing", "Press gate seal"]}),
    # times
    ("times", "How long does the spin test on the conical burr set take?", num(90, extra=r"1\.5\s*min|1\s*min\w*\s*(and\s*)?30")),
    ("times", "What is the total assembly time for one CBS8?", num(425, extra=r"7\s*min\w*\s*(and\s*)?5\s*s")),
    ("times", "How many seconds is op 40 on FBS3?", num(20)),
    ("times", "Add up all the step times on the flat burr set - what do you get?", num(225, extra=r"3\s*min\w*\s*(and\s*)?45\s*s")),
    ("times", "On the dosing gate, how much time is allowed for pushing the dosing slide in?", num(60, extra=r"\b1\s*min")),
    ("times", "Total time to build a hopper dosing gate?", num(265, extra=r"4\s*min\w*\s*(and\s*)?25\s*s")),
    ("times", "What's the time on step 6 of CBS8?", num(120, extra=r"\b2\s*min")),
    # counts
    ("counts", "How many steps are there in the CBS8 routing?", num(7, "seven")),
    ("counts", "How many operations does the bean hopper go through?", num(6, "six")),
    ("counts", "How many different tools does the flat burr set need?", num(7, "seven")),
    ("counts", "How many distinct part numbers are used on HDG6?", num(4, "four")),
    ("counts", "How many different tools are used on HOP5?", num(5, "five")),
    ("counts", "How many steps does the dosing gate take?", num(5, "five")),
    # products_using
    ("products_using", "Which products need the torque driver?", products(["CBS8", "FBS3", "HDG6"], ["HOP5"])),
    ("products_using", "Which products is the seal press used on?", products(["HOP5", "HDG6"], ["CBS8", "FBS3"])),
    ("products_using", "Which products use part p2084?", products(["CBS8", "FBS3", "HDG6"], ["HOP5"])),
    ("products_using", "What products is the burr alignment tool used on?", products(["CBS8", "FBS3"], ["HOP5", "HDG6"])),
    ("products_using", "Which products use the carrier fixture?",
     products(["CBS8", "FBS3"], ["HOP5", "HDG6"])),
    ("products_using", "Is the dial gauge used on any product? Which one?", products(["FBS3"], ["CBS8", "HOP5", "HDG6"])),
    # loose_step
    ("loose_step", "On CBS8, which step is the one where the bearing gets pushed into the carrier?", {"all": ["Press carrier bearing"]}),
    ("loose_step", "In the flat burr set, when do the springy washers go in - which op is that?", {"all": ["Insert spring washers"]}),
    ("loose_step", "HOP5: which step is it where the seal ring gets pressed into the throat?", {"all": ["Insert throat seal"]}),
    ("loose_step", "For the dosing gate, what's the step where we open and shut the gate lots of times called?", {"all": ["Function test"]}),
    ("loose_step", "Which FBS3 step is the greasing one, and what do I use for it?", {"all": ["Grease adjustment thread", "grease brush"]}),
    ("loose_step", "On the conical set, which tool is used where the collar gets threaded on?", {"all": ["collar wrench"]}),
    # part_ref
    ("part_ref", "What is p2093 for?", {"all": ["seal ring"]}),
    ("part_ref", "How many of p2084 go into one FBS3?", num(3, "three")),
    ("part_ref", "What's part p2099?", {"all": ["dosing slide"]}),
    ("part_ref", "How many p2094 does a bean hopper need?", num(2, "two")),
    ("part_ref", "In which CBS8 step is p2083 fitted?", {"all": ["Seat outer burr ring"]}),
    # refuse
    ("refuse", "What torque should the screws on the outer burr ring be tightened to?", {"refuse": True}),
    ("refuse", "How long does it take to assemble one bean hopper HOP5?", {"refuse": True}),
    ("refuse", "Who supplies the conical inner burr?", {"refuse": True}),
    ("refuse", "What steel grade are the flat burrs made from?", {"refuse": True}),
    ("refuse", "How many CBS8 sets do we build per shift?", {"refuse": True}),
    ("refuse", "What runout tolerance does the FBS3 flatness check allow?", {"refuse": True}),
    ("refuse", "How many grams of beans does the HOP5 hopper hold?", {"refuse": True}),
    ("refuse", "What colour is the hopper lid?", {"refuse": True}),
]


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    print(len(Q), "questions")
