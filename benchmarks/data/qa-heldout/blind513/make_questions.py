"""Write questions.jsonl of the blind513 held-out set (run from this folder). Expectations follow the
documents in docs/ as `kb show <ID>` prints them (times in seconds as stored)."""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent
ALL = ["KFA3", "TDV8", "PDV6", "LAM5"]


def q(category, question, **expect):
    return {"category": category, "question": question, "expect": expect}


def using(*names):
    return {"all": list(names), "none": [p for p in ALL if p not in names]}


QUESTIONS = [
    # first_last 6
    q("first_last", "what do u do first on the kfa3?", all=["Clamp aerator body"]),
    q("first_last", "last step for TDV8?", all=["Leak test"]),
    q("first_last", "How does the pdv6 job start", all=["Clamp spray head"]),
    q("first_last", "whats the final operaton on lam5", all=["Flow test"]),
    q("first_last", "first thing to do on the three way diverter valve", all=["Load valve housing"]),
    q("first_last", "which step finishes off the pull-down sprayer?", all=["Spray test"]),
    # product_tools 5
    q("product_tools", "what tools do i need for kfa3",
      all=["nest fixture", "arbor press", "tweezers", "O-ring cone", "torque wrench", "flow test rig"]),
    q("product_tools", "list the tooling for the tdv8 valve",
      all=["valve fixture", "spool guide", "O-ring cone", "arbor press", "spring hook", "torque wrench",
           "screwdriver", "leak test bench"]),
    q("product_tools", "Tools used on PDV6?",
      all=["nest fixture", "button pliers", "O-ring cone", "torque wrench", "tweezers", "flow test rig"]),
    q("product_tools", "which tools should be at the bench for the laminar aerater",
      all=["nest fixture", "arbor press", "tweezers", "aerator key", "flow test rig"]),
    q("product_tools", "every tool for the dual spray aerator please",
      all=["nest fixture", "arbor press", "tweezers", "O-ring cone", "torque wrench", "flow test rig"]),
    # product_parts 4
    q("product_parts", "what parts go into kfa3", ids=["p13900", "p13901", "p13902", "p13903", "p13904", "p13905"]),
    q("product_parts", "parts list for the three-way diverter",
      ids=["p13910", "p13911", "p13905", "p13912", "p13913", "p13914", "p13915", "p13916"]),
    q("product_parts", "which components do I need to build a pdv6",
      ids=["p13917", "p13918", "p13905", "p13919", "p13902"]),
    q("product_parts", "all the bits for lam5?", ids=["p13906", "p13907", "p13902", "p13901", "p13908", "p13909"]),
    # before_after 7
    q("before_after", "on kfa3 what has to be done right before the spray face gets screwed on?",
      all=["Fit mesh screens", "Seat O-ring"], none=["Flow test"]),
    q("before_after", "tdv8 - once the bonnet is on, what's next", all=["Attach handle lever"],
      none=["Install return spring", "Press seat insert"]),
    q("before_after", "lam5: everything that must be finished before the sealing washer can go on",
      all=["Clamp aerator housing", "Press honeycomb insert", "Fit mesh screens", "Press flow restrictor"],
      none=["Screw outer shell", "Flow test"]),
    q("before_after", "can i put the return spring in on the tdv8 before the seat insert is pressed?", yes=True),
    q("before_after", "pdv6 what comes after the o ring", all=["Screw hose connector"],
      none=["Clamp spray head", "Insert diverter button"]),
    q("before_after", "kfa3, which steps all have to wait for the ball joint to be mounted?",
      all=["Seat O-ring", "Screw spray face", "Flow test"], none=["Insert flow restrictor"]),
    q("before_after", "does the flow restrictor on lam5 go in before the mesh screens?", yes=False),
    # times 7
    q("times", "how long is step 4 on kfa3", pattern=r"\b60\b|\b1 ?min"),
    q("times", "total time for tdv8?", pattern=r"\b310\b"),
    q("times", "how long does the leak test take on the diverter valve", pattern=r"\b90\b|1\.5 ?min"),
    q("times", "time to screw the outer shell on lam5", pattern=r"\b30\b|0\.5 ?min"),
    q("times", "whats the whole cycle time of kfa3", pattern=r"\b385\b"),
    q("times", "how many secs to fit the spool o-rings", pattern=r"\b45\b"),
    q("times", "LAM5 total assembly time", pattern=r"\b285\b"),
    # counts 6
    q("counts", "how many steps in tdv8", pattern=r"\b8\b"),
    q("counts", "how many mesh screens go in a lam5?", pattern=r"\b3\b"),
    q("counts", "number of different tools on kfa3", pattern=r"\b6\b"),
    q("counts", "how many parts does the pdv6 have", pattern=r"\b5\b"),
    q("counts", "how many o rings does one tdv8 take", pattern=r"\b2\b"),
    q("counts", "how many tools for the laminar aerator", pattern=r"\b5\b"),
    # products_using 6
    q("products_using", "which products use the arbor press", **using("KFA3", "TDV8", "LAM5")),
    q("products_using", "where do we need the o-ring cone", **using("KFA3", "TDV8", "PDV6")),
    q("products_using", "what products get mesh screens?", **using("KFA3", "LAM5", "PDV6")),
    q("products_using", "which jobs go on the flow test rig", **using("KFA3", "PDV6", "LAM5")),
    q("products_using", "torque wrench is used for which products", **using("KFA3", "TDV8", "PDV6")),
    q("products_using", "what uses a flow restricter", **using("KFA3", "LAM5")),
    # loose_step 6
    q("loose_step", "kfa3 whats the tool for the bit where the little rubber ring goes in the groove",
      all=["O-ring cone"]),
    q("loose_step", "tdv8 which step puts the spring on", all=["Install return spring"]),
    q("loose_step", "lam5 how long does pushing the honeycomb thing in take", pattern=r"\b40\b"),
    q("loose_step", "on pdv6, what tool when screwing the hose on", all=["torque wrench"]),
    q("loose_step", "what parts go on when you put the lever onto the tdv8", ids=["p13915", "p13916"]),
    q("loose_step", "kfa3 the water check at the end, how long is it", pattern=r"\b120\b|\b2 ?min"),
    # part_ref 5
    q("part_ref", "what is p13918 for", all=["diverter button"]),
    q("part_ref", "how many of p13902 go into the lam5", pattern=r"\b3\b"),
    q("part_ref", "p13905 - which products use it?", **using("KFA3", "TDV8", "PDV6")),
    q("part_ref", "whats part p13912", all=["seat insert"]),
    q("part_ref", "in which step does p13909 get fitted", all=["Screw outer shell"]),
    # refuse 8
    q("refuse", "how long does the spray test on the pdv6 take", refuse=True),
    q("refuse", "total time for the pulldown sprayer?", refuse=True),
    q("refuse", "what torque do i set the wrench to for the spray face on kfa3", refuse=True),
    q("refuse", "what's the flow rate of the lam5 in litres per minute", refuse=True),
    q("refuse", "who supplies the honeycomb insert", refuse=True),
    q("refuse", "how much does the tdv8 handle lever cost", refuse=True),
    q("refuse", "what colour is the spray face on kfa3", refuse=True),
    q("refuse", "which grease goes on the o-rings on the tdv8", refuse=True),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for item in QUESTIONS:
            f.write(json.dumps(item, ensure_ascii=False) + "\n")
    print(len(QUESTIONS), "questions")
