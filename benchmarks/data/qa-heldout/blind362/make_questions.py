"""Write questions.jsonl of the blind362 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` reads them (times in seconds
as stored; a minute form is accepted where an answer in minutes is natural).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

FDS82_TOOLS = ["spool fixture", "grease brush", "washer tweezers", "circlip pliers", "torque driver", "drag scale"]
BAR15_TOOLS = ["bail fixture", "bearing press", "roller tweezers", "spring hook", "torque driver", "grease brush",
               "bail trip gauge"]
SDK6_TOOLS = ["gear fixture", "grease brush", "bearing press", "washer tweezers", "circlip pliers", "torque driver",
              "drag scale"]
BTR4_TOOLS = ["rotor fixture", "fine tweezers", "spring hook", "torque driver", "bail trip gauge"]

FDS82_PARTS = ["p11380", "p11381", "p11382", "p11383", "p11384", "p11385", "p11386"]
BAR15_PARTS = ["p11387", "p11388", "p11389", "p11390", "p11391", "p11392", "p11383"]
SDK6_PARTS = ["p11393", "p11394", "p11383", "p11398", "p11382", "p11385", "p11397", "p11396"]
BTR4_PARTS = ["p11395", "p11399", "p11392", "p11391"]

Q = [
    # first_last
    ("first_last", "whats the first thing we do on fds82", {"all": ["Clamp spool"]}),
    ("first_last", "last op on the bail arm bar15?", {"all": ["Trip test"]}),
    ("first_last", "sdk6 which step kicks it off", {"all": ["Seat main gear"]}),
    ("first_last", "how does btr4 finish, whats the final operation", {"all": ["Trip test"]}),
    ("first_last", "star drag stack sdk6 - what do we wrap up with", {"all": ["Drag check"]}),
    ("first_last", "starting a btr4 now, what goes first", {"all": ["Load trip housing"]}),
    # product_tools
    ("product_tools", "which tools do i need for fds82", {"all": FDS82_TOOLS}),
    ("product_tools", "tools list for bar15 pls", {"all": BAR15_TOOLS}),
    ("product_tools", "what tooling does the sdk6 stack take, all steps", {"all": SDK6_TOOLS}),
    ("product_tools", "btr4 - every tool on the bench for it?", {"all": BTR4_TOOLS}),
    ("product_tools", "front drag stack, what tools go into building one",
     {"all": FDS82_TOOLS, "none": ["gear fixture", "bail fixture", "bearing press"]}),
    # product_parts
    ("product_parts", "all the part numbers for fds82", {"ids": FDS82_PARTS}),
    ("product_parts", "bar15 parts list with numbers", {"ids": BAR15_PARTS}),
    ("product_parts", "what parts go in the star drag stack sdk6", {"ids": SDK6_PARTS}),
    ("product_parts", "which parts do i pull from the shelf for a btr4", {"ids": BTR4_PARTS}),
    # before_after
    ("before_after", "what has to be done before the knob spring goes in on fds82",
     {"all": ["Clamp spool"], "none": ["Grease drag washers", "Stack drag washers", "Fit retaining clip"]}),
    ("before_after", "fds82 done greasing the drag washers, whats next",
     {"all": ["Stack drag washers"], "none": ["Insert knob spring"]}),
    ("before_after", "everything that has to be finished before screwing on the drag knob, fds82",
     {"all": ["Clamp spool", "Grease drag washers", "Stack drag washers", "Fit retaining clip", "Insert knob spring"],
      "none": ["Drag test"]}),
    ("before_after", "bar15 which ops must be complete b4 attaching the bail wire",
     {"all": ["Clamp bail arm", "Press roller bearing", "Fit line roller", "Insert bail spring"],
      "none": ["Grease roller", "Trip test"]}),
    ("before_after", "on bar15 what does insert bail spring wait on",
     {"all": ["Clamp bail arm"], "none": ["Press roller bearing", "Fit line roller"]}),
    ("before_after", "bar15 - does press roller bearing have to be done before the bail spring goes in", {"yes": False}),
    ("before_after", "sdk6 what comes right after press gear bushing",
     {"all": ["Stack drag washers"], "none": ["Fit retaining clip", "Mount star drag"]}),
    ("before_after", "btr4 what do i do after hooking the bail spring",
     {"all": ["Drive housing screws"], "none": ["Insert trip lever", "Load trip housing"]}),
    # times
    ("times", "how long is step 2 on fds82", {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "total time to build one fds82", {"pattern": r"\b390\b|\b6\.5 ?min"}),
    ("times", "how long does fitting the line roller take on bar15", {"pattern": r"\b25\b"}),
    ("times", "bar15 all ops added up, how many sec", {"pattern": r"\b285\b|\b4\.75 ?min"}),
    ("times", "whole btr4 build time?", {"pattern": r"\b245\b"}),
    ("times", "op 50 bar15 duration", {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "btr4 the screw tightening bit, how long", {"pattern": r"\b60\b|\b1 ?min"}),
    # counts
    ("counts", "how many steps in fds82", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "number of operations for the btr4", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "how many diff tools does sdk6 use", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many carbon washers go into the fds82 drag", {"pattern": r"\b3\b|\bthree\b"}),
    ("counts", "qty of keyed washers on sdk6", {"pattern": r"\b3\b|\bthree\b"}),
    ("counts", "bar15 how many bail screws", {"pattern": r"\b2\b|\btwo\b"}),
    # products_using
    ("products_using", "which products use the grease brush",
     {"all": ["FDS82", "BAR15", "SDK6"], "none": ["BTR4"]}),
    ("products_using", "wheres the spring hook used, which products", {"all": ["BAR15", "BTR4"], "none": ["FDS82", "SDK6"]}),
    ("products_using", "what products need p11382", {"all": ["FDS82", "SDK6"], "none": ["BAR15", "BTR4"]}),
    ("products_using", "which builds have the bail spring in them", {"all": ["BAR15", "BTR4"], "none": ["FDS82", "SDK6"]}),
    ("products_using", "bearing press - which products is it for", {"all": ["BAR15", "SDK6"], "none": ["FDS82", "BTR4"]}),
    ("products_using", "torque driver gets used on what products", {"all": ["FDS82", "BAR15", "SDK6", "BTR4"]}),
    # loose_step
    ("loose_step", "fds82 which step is the one where the little cone spring drops in the middle",
     {"all": ["Insert knob spring"]}),
    ("loose_step", "bar15 when the bearing gets pushed into the roller seat what tool do i grab",
     {"all": ["bearing press"]}),
    ("loose_step", "sdk6 the bit where the bronze bushing goes into the hub, what step no is that",
     {"all": ["Press gear bushing"], "pattern": r"\b3\b"}),
    ("loose_step", "btr4 putting the lever in the housing slot - which tool", {"all": ["fine tweezers"]}),
    ("loose_step", "bar15 flipping the bail shut on the gauge ten times, which op is that",
     {"all": ["Trip test"], "pattern": r"\b(7|70)\b"}),
    ("loose_step", "sdk6 when the belleville washers go on, what parts do i need there",
     {"ids": ["p11397", "p11396"]}),
    # part_ref
    ("part_ref", "what is p11386", {"all": ["knob spring"]}),
    ("part_ref", "how many of p11394 on sdk6", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "p11390 whats that for", {"all": ["roller bearing"]}),
    ("part_ref", "which step uses p11399", {"all": ["Insert trip lever"]}),
    ("part_ref", "p11397 how many needed", {"pattern": r"\b2\b|\btwo\b"}),
    # refuse
    ("refuse", "what torque do i set for the bail screws on bar15", {"refuse": True}),
    ("refuse", "how long does an sdk6 take to build", {"refuse": True}),
    ("refuse", "what grade of grease is the reel grease, brand?", {"refuse": True}),
    ("refuse", "who supplies the carbon drag washers", {"refuse": True}),
    ("refuse", "sdk6 step 4 time", {"refuse": True}),
    ("refuse", "whats the max drag in kg the fds82 has to hit on the drag test", {"refuse": True}),
    ("refuse", "what colour is the bail wire on bar15", {"refuse": True}),
    ("refuse", "how many fds82 are we supposed to build per shift", {"refuse": True}),
]


def main() -> None:
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")
    counts: dict[str, int] = {}
    for cat, _, _ in Q:
        counts[cat] = counts.get(cat, 0) + 1
    print(len(Q), counts)


if __name__ == "__main__":
    main()
