"""Write questions.jsonl of the blind515 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*ids: str) -> str:
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = [
    # first_last
    ("first_last", "first op on wjb5?", {"all": ["Clamp jaw base"]}),
    ("first_last", "what does the robot do first on nfp8", {"all": ["Load pad carrier"]}),
    ("first_last", "last_step SPF6", {"all": ["Leak test"]}),
    ("first_last", "CJN3 finishes with which operation?", {"all": ["Engrave serial number"]}),
    ("first_last", "final op on the needle finger pad", {"all": ["Stroke test"]}),
    ("first_last", "opening step of the centring jaw, pls", {"all": ["Clamp jaw body"]}),
    # product_tools
    ("product_tools", "tool list for WJB5",
     {"all": ["jaw fixture", "arbor press", "slide pusher", "adhesive dispenser", "torque driver", "dial indicator"]}),
    ("product_tools", "which tools do I have to stage for nfp8",
     {"all": ["pad nest", "needle loading jig", "arbor press", "spring hook", "assembly pliers", "torque driver",
              "pneumatic test bench"]}),
    ("product_tools", "spf6 tooling?",
     {"all": ["jaw fixture", "torque driver", "assembly pliers", "micro tweezers", "leak tester"]}),
    ("product_tools", "every tool the centring jaw needs",
     {"all": ["jaw fixture", "arbor press", "assembly pliers", "adhesive dispenser", "torque driver", "dial indicator",
              "laser marker"]}),
    ("product_tools", "is a dial indicator used anywhere on nfp8?", {"yes": False}),
    # product_parts
    ("product_parts", "bom for wjb5", {"ids": ["p13920", "p13921", "p13922", "p13923", "p13924", "p13925", "p13926"]}),
    ("product_parts", "all part numbers going into NFP8",
     {"ids": ["p13926", "p13927", "p13928", "p13929", "p13930", "p13931", "p13932", "p13933"]}),
    ("product_parts", "parts_list spf6", {"ids": ["p13934", "p13935", "p13936", "p13937"]}),
    ("product_parts", "what parts does the centring jaw take",
     {"ids": ["p13921", "p13923", "p13924", "p13926", "p13938", "p13939"]}),
    # before_after
    ("before_after", "wjb5 step 5 waits directly on which ops?",
     {"all": ["Fit wedge hook", "Bond jaw pad"], "none": ["Check stroke"]}),
    ("before_after", "nfp8: everything that has to be done before op 50, all the way back",
     {"all": ["Load pad carrier", "Insert gripper needles", "Press needle plate", "Fit return spring"],
      "none": ["Fasten end cap", "Stroke test"]}),
    ("before_after", "on nfp8 does op 40 have to wait for the needles to be inserted?", {"yes": False}),
    ("before_after", "cjn3 - what comes right after press guide bushings",
     {"all": ["Insert centring pin", "Bond jaw pad"], "none": ["Check centring", "Engrave serial number"]}),
    ("before_after", "SPF6: step directly before install check valve?",
     {"all": ["Fit suction cup"], "none": ["Leak test"]}),
    ("before_after", "wjb5, can the jaw pad be bonded before the guide bushings are pressed?", {"yes": True}),
    ("before_after", "which cjn3 ops are downstream of Bond jaw pad",
     {"all": ["Fasten jaw screws", "Check centring", "Engrave serial number"],
      "none": ["Insert centring pin", "Clamp jaw body"]}),
    # times
    ("times", "wjb5 step 4 time?", {"pattern": r"\b120\b|\b2 min"}),
    ("times", "how long does fitting the wedge hook take on WJB5", {"pattern": r"\b60\b|\b1 min"}),
    ("times", "total cycle wjb5", {"pattern": r"\b385\b"}),
    ("times", "nfp8 op 20 duration", {"pattern": r"\b60\b|\b1 min"}),
    ("times", "sum of all op times for the needle finger pad", {"pattern": r"\b250\b"}),
    ("times", "cjn3 total work content", {"pattern": r"\b510\b|\b8\.5 min"}),
    ("times", "CJN3: seconds for checking the centring offset", {"pattern": r"\b120\b|\b2 min"}),
    # counts
    ("counts", "how many steps in wjb5", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "number of gripper needles per nfp8", {"pattern": r"\b24\b"}),
    ("counts", "spf6 step count", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "how many different tools does CJN3 use", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "nfp8: how many distinct part numbers", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "how many screws go into the wjb5 cover plate", {"pattern": r"\b4\b|\bfour\b"}),
    # products_using
    ("products_using", "which products need the dial indicator?",
     {"pattern": both("wjb5", "cjn3"), "none": ["NFP8", "SPF6"]}),
    ("products_using", "arbor press - used on which products",
     {"pattern": both("wjb5", "nfp8", "cjn3"), "none": ["SPF6"]}),
    ("products_using", "where else is p13926 used besides nfp8?",
     {"pattern": both("wjb5", "cjn3"), "none": ["SPF6"]}),
    ("products_using", "products_using jaw fixture",
     {"pattern": both("wjb5", "spf6", "cjn3"), "none": ["NFP8"]}),
    ("products_using", "who uses the assembly pliers",
     {"pattern": both("nfp8", "spf6", "cjn3"), "none": ["WJB5"]}),
    ("products_using", "list every product that has a torque driver step",
     {"pattern": both("wjb5", "nfp8", "spf6", "cjn3")}),
    # loose_step
    ("loose_step", "wjb5, the step where the hook slides into the t-slot: which tool?", {"all": ["slide pusher"]}),
    ("loose_step", "nfp8 - op code where the needles get dropped in?", {"pattern": r"\b20\b"}),
    ("loose_step", "spf6 pushing the silicone cup over the collar, what tool do I grab", {"all": ["assembly pliers"]}),
    ("loose_step", "how long is the laser marking on cjn3", {"pattern": r"\b30\b|\b0\.5 min"}),
    ("loose_step", "nfp8 the op where the spring gets hooked in - which part number goes in?", {"ids": ["p13930"]}),
    ("loose_step", "cjn3: putting the pin through the bushings, tool?", {"all": ["assembly pliers"]}),
    # part_ref
    ("part_ref", "what is p13922 for", {"all": ["wedge hook"]}),
    ("part_ref", "how many of p13928 per pad", {"pattern": r"\b24\b"}),
    ("part_ref", "p13937?", {"all": ["check valve"]}),
    ("part_ref", "qty of p13921 on cjn3", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "which op installs p13932", {"all": ["Mount piston"]}),
    # refuse
    ("refuse", "spf6 leak test cycle time?", {"refuse": True}),
    ("refuse", "torque spec for the cover plate screws on wjb5", {"refuse": True}),
    ("refuse", "what air pressure for the nfp8 stroke test", {"refuse": True}),
    ("refuse", "who supplies the silicone suction cups", {"refuse": True}),
    ("refuse", "cure time of the pad adhesive on cjn3", {"refuse": True}),
    ("refuse", "max grip force of the wedge jaw?", {"refuse": True}),
    ("refuse", "shore hardness of the jaw pad", {"refuse": True}),
    ("refuse", "how many needles does the agj2 angular jaw have", {"refuse": True}),
]


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    print(len(Q))
