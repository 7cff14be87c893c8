"""Write questions.jsonl of the blind616 held-out set (run from this folder).

Expectations follow docs/ as `kb show` reads them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def every(*ids: str) -> str:
    """A pattern matching an answer that names every product ID as a whole word."""
    return "^" + "".join(rf"(?=[\s\S]*\b{i}\b)" for i in ids)


CKB4_TOOLS = ["carrier nest", "arbor press", "burr gauge", "ring wrench", "spring tweezers", "torque driver",
              "dial indicator"]
SDL2_TOOLS = ["lid fixture", "arbor press", "seal roller", "torque driver", "leak tester"]
LHL6_TOOLS = ["lid fixture", "slider jig", "spring tweezers", "arbor press", "torque driver", "badge roller",
              "lock test gauge"]
CKB4_PARTS = [f"p{n}" for n in range(15620, 15628)]
SDL2_PARTS = [f"p{n}" for n in range(15628, 15633)] + ["p15627"]
LHL6_PARTS = [f"p{n}" for n in range(15633, 15639)] + ["p15627"]

Q = [
    # first_last
    ("first_last", "what do u start with on ckb4", {"all": ["Load carrier body"]}),
    ("first_last", "last thing done on the ceramic burr carrier?", {"all": ["Runout check"]}),
    ("first_last", "sdl2 frist op", {"all": ["Load lid shell"]}),
    ("first_last", "whats the final step for sdl2", {"all": ["Leak test"]}),
    ("first_last", "lhl6 - which step comes first", {"all": ["Load lid body"]}),
    ("first_last", "how does the locking lid finish, what's the very last operation", {"all": ["Function check"]}),
    # product_tools
    ("product_tools", "list all tools for ckb4", {"all": CKB4_TOOLS}),
    ("product_tools", "what tools do i need to build sdl2", {"all": SDL2_TOOLS}),
    ("product_tools", "tools on lhl6 pls", {"all": LHL6_TOOLS}),
    ("product_tools", "gimme the tool list for the single-dose lid", {"all": SDL2_TOOLS}),
    ("product_tools", "what equipment has to be at the station for the locking hopper lid", {"all": LHL6_TOOLS}),
    # product_parts
    ("product_parts", "all parts for ckb4", {"ids": CKB4_PARTS}),
    ("product_parts", "which parts go into sdl2", {"ids": SDL2_PARTS}),
    ("product_parts", "parts list lhl6", {"ids": LHL6_PARTS}),
    ("product_parts", "what components does the ceramic burr carrier need", {"ids": CKB4_PARTS}),
    # before_after
    ("before_after", "on ckb4 what comes directly before screwing the burr clamp",
     {"all": ["Seat ceramic burr", "Insert detent spring"], "none": ["Runout check"]}),
    ("before_after", "ckb4 after fit adjustment ring whats next",
     {"all": ["Insert detent spring"], "none": ["Seat ceramic burr", "Press thrust bearing"]}),
    ("before_after", "does the thrust bearing have to be pressed before the detent spring goes in on ckb4",
     {"yes": False}),
    ("before_after", "sdl2 everything that must be done before fit hinge bracket, all of it",
     {"all": ["Load lid shell", "Press hinge pins", "Insert bellows seal", "Mount bellows cap"],
      "none": ["Leak test"]}),
    ("before_after", "sdl2 what directly follows insert bellows seal",
     {"all": ["Mount bellows cap"], "none": ["Press hinge pins"]}),
    ("before_after", "lhl6 what comes after press lock button", {"all": ["Attach cover plate"],
                                                                 "none": ["Fit return spring"]}),
    ("before_after", "on lhl6 before i hook in the return spring what has to be done already",
     {"all": ["Load lid body", "Insert lock slider"], "none": ["Press lock button", "Attach cover plate"]}),
    # times
    ("times", "how long is step 6 on ckb4", {"pattern": r"\b120\b|\b2 min"}),
    ("times", "total time ckb4", {"pattern": r"\b415\b"}),
    ("times", "runout check time?", {"pattern": r"\b90\b|\b1\.5 min"}),
    ("times", "sdl2 total cycle time", {"pattern": r"\b480\b|\b8 min"}),
    ("times", "hw long does it take to get the bellows seal in on sdl2", {"pattern": r"\b120\b|\b2 min"}),
    ("times", "sdl2 step 1 time", {"pattern": r"\b30\b|\b0\.5 min"}),
    ("times", "ckb4 pressing the thrust bearing, how many secs", {"pattern": r"\b45\b"}),
    # counts
    ("counts", "how many steps in ckb4", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "number of ops sdl2", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how many screws go in the locking lid", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "how many different tools does sdl2 use", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "how many different part numbers on lhl6", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many hinge pins does sdl2 take", {"pattern": r"\b2\b|\btwo\b|\bboth\b"}),
    # products_using
    ("products_using", "which products use the torque driver", {"pattern": every("ckb4", "sdl2", "lhl6")}),
    ("products_using", "where is the arbor press used", {"pattern": every("ckb4", "sdl2", "lhl6")}),
    ("products_using", "which products need the lid fixture", {"pattern": every("sdl2", "lhl6"), "none": ["CKB4"]}),
    ("products_using", "spring tweezers - used on what products",
     {"pattern": every("ckb4", "lhl6"), "none": ["SDL2"]}),
    ("products_using", "the m3 screws, which products take them", {"pattern": every("ckb4", "sdl2", "lhl6")}),
    ("products_using", "what product uses teh dial indicator",
     {"pattern": every("ckb4"), "none": ["SDL2", "LHL6"]}),
    # loose_step
    ("loose_step", "ckb4 the bit where the burr gets set on the pins, what tool", {"all": ["burr gauge"]}),
    ("loose_step", "which step is it where the silicone seal gets pushed into the groove, sdl2",
     {"all": ["Insert bellows seal"]}),
    ("loose_step", "on lhl6 the step where you stick the badge on, what tool", {"all": ["badge roller"]}),
    ("loose_step", "ckb4 when the ring gets screwed onto the thread what do i use for it", {"all": ["ring wrench"]}),
    ("loose_step", "lhl6 the test where you push the button 10 times, tool?", {"all": ["lock test gauge"]}),
    ("loose_step", "sdl2 the check where air is blown thru the bellows how long", {"pattern": r"\b120\b|\b2 min"}),
    # part_ref
    ("part_ref", "what is p15622", {"all": ["ceramic burr"]}),
    ("part_ref", "how many of p15627 in ckb4", {"pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "p15630 what is it for", {"all": ["bellows seal"]}),
    ("part_ref", "which step uses p15636", {"all": ["Press lock button"]}),
    ("part_ref", "qty of p15629?", {"pattern": r"\b2\b|\btwo\b"}),
    # refuse
    ("refuse", "what torque do the clamp plate screws on ckb4 get", {"refuse": True}),
    ("refuse", "whats the takt time for the sdl2 line", {"refuse": True}),
    ("refuse", "who supplies the ceramic burrs", {"refuse": True}),
    ("refuse", "how long does the function check take on lhl6", {"refuse": True}),
    ("refuse", "how many minutes to build one locking hopper lid", {"refuse": True}),
    ("refuse", "which grease goes on the thrust bearing", {"refuse": True}),
    ("refuse", "leak test pressure on sdl2?", {"refuse": True}),
    ("refuse", "what colour is the logo badge", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for cat, q, exp in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")
    print(len(Q))
