"""Write questions.jsonl of the blind542 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent
PRODUCTS = ("DLH4", "RSP7", "FDL6", "TTR5")


def using(*ids: str) -> dict:
    """Products named as whole words (every one of ids), the others not."""
    pattern = "".join(rf"(?=[\s\S]*\b{i}\b)" for i in ids)
    return {"pattern": pattern, "none": [p for p in PRODUCTS if p not in ids]}


Q = [
    # first_last
    ("first_last", "What's the very first thing done on a DLH4 handle?", {"all": ["Clamp lever body"]}),
    ("first_last", "Which operation closes out the FDL6 fire door lever?", {"all": ["Apply fire label"]}),
    ("first_last", "How does the RSP7 routing start?", {"all": ["Load base plate"]}),
    ("first_last", "last job on the thumb-turn rosette TTR5 before it leaves the station?", {"all": ["Turn test"]}),
    ("first_last", "For DLH4 and TTR5, what's the final step on each one?", {"all": ["Function check", "Turn test"]}),
    ("first_last", "What do the operators begin with on FDL6, and what on RSP7?",
     {"all": ["Mount lever blank", "Load base plate"]}),
    # product_tools
    ("product_tools", "List every tool I need to build a DLH4.",
     {"all": ["handle fixture", "arbor press", "spring pliers", "hex key", "torque driver", "torque gauge"]}),
    ("product_tools", "What equipment does the RSP7 rosette plate routing call for?",
     {"all": ["plate nest", "arbor press", "riveting machine", "torque driver", "snap press", "pull gauge"]}),
    ("product_tools", "tools for the fire door lever FDL6?",
     {"all": ["handle fixture", "arbor press", "spindle gauge", "pad applicator", "hex key", "torque driver",
              "label applicator"]}),
    ("product_tools", "If I set up a bench for TTR5, which tools have to be on it?",
     {"all": ["plate nest", "arbor press", "tweezers", "snap press", "hex key", "torque gauge"]}),
    ("product_tools", "Which tools do DLH4 and TTR5 have in common?",
     {"all": ["arbor press", "hex key", "torque gauge"],
      "none": ["spring pliers", "tweezers", "handle fixture", "plate nest", "snap press", "torque driver"]}),
    # product_parts
    ("product_parts", "Give me the complete parts list for DLH4.",
     {"ids": ["p14380", "p14381", "p14382", "p14383", "p14384", "p14385", "p14386"]}),
    ("product_parts", "What parts go into the rosette plate RSP7?",
     {"ids": ["p14387", "p14388", "p14389", "p14380", "p14390"]}),
    ("product_parts", "Which components does an FDL6 consume?",
     {"ids": ["p14391", "p14382", "p14392", "p14393", "p14394", "p14385", "p14380", "p14395"]}),
    ("product_parts", "Bill of materials for TTR5, please.",
     {"ids": ["p14396", "p14397", "p14398", "p14399", "p14385"]}),
    # before_after
    ("before_after", "What has to be finished before the spring housing can go on a DLH4?",
     {"all": ["Press spindle bush", "Insert return spring"],
      "none": ["Tighten grub screw", "Screw rose cover", "Function check"]}),
    ("before_after", "Once the spring housing is fitted on DLH4, which operations follow directly?",
     {"all": ["Tighten grub screw", "Screw rose cover"],
      "none": ["Clamp lever body", "Press spindle bush", "Insert return spring", "Function check"]}),
    ("before_after", "After the return spring is in (DLH4), what's still left to do, all the way to the end?",
     {"all": ["Fit spring housing", "Tighten grub screw", "Screw rose cover", "Function check"],
      "none": ["Clamp lever body", "Press spindle bush"]}),
    ("before_after", "In FDL6, everything that must already be done before the steel rose is mounted?",
     {"all": ["Mount lever blank", "Press spindle bush", "Insert square spindle", "Lay intumescent pad"],
      "none": ["Tighten grub screw", "Drive fixing screws", "Apply fire label"]}),
    ("before_after", "Which steps have to be done right before the fire label goes on the FDL6?",
     {"all": ["Tighten grub screw", "Drive fixing screws"],
      "none": ["Mount lever blank", "Lay intumescent pad", "Insert square spindle"]}),
    ("before_after", "On RSP7, what comes right after riveting the bolt sleeves?",
     {"all": ["Insert fixing screws"], "none": ["Snap cover ring", "Pull test", "Press bearing ring"]}),
    ("before_after", "Is it OK to mount the thumb-turn knob on TTR5 before the indicator disc is in?", {"yes": False}),
    # times
    ("times", "How long does step 3 on the DLH4 take?", {"pattern": r"\b60\b|\b1(\.0)? ?min"}),
    ("times", "total assembly time for one DLH4?", {"pattern": r"\b310\b"}),
    ("times", "How many seconds is op 30 on the RSP7 sheet?", {"pattern": r"\b45\b"}),
    ("times", "What does the whole RSP7 routing add up to, time-wise?", {"pattern": r"\b167\b"}),
    ("times", "How long do they spend putting the indicator disc into TTR5?",
     {"pattern": r"\b30\b|\b0\.5 ?min|half a minute"}),
    ("times", "What's the total work content of TTR5?", {"pattern": r"\b190\b"}),
    ("times", "If we build one DLH4 and one TTR5, how much assembly time is that combined?", {"pattern": r"\b500\b"}),
    # counts
    ("counts", "How many steps are in the FDL6 instruction?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "number of operations on RSP7?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different tools does the FDL6 need?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many distinct part numbers are on the DLH4?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Count the steps of DLH4 and TTR5 together - how many is that?", {"pattern": r"\b13\b|\bthirteen\b"}),
    ("counts", "How many tools does TTR5 use?", {"pattern": r"\b6\b|\bsix\b"}),
    # products_using
    ("products_using", "Which products need the arbor press?", using("DLH4", "RSP7", "FDL6", "TTR5")),
    ("products_using", "Where do we use the torque driver?", using("DLH4", "RSP7", "FDL6")),
    ("products_using", "Which assemblies call for a hex key?", using("DLH4", "FDL6", "TTR5")),
    ("products_using", "What products are built in the plate nest?", using("RSP7", "TTR5")),
    ("products_using", "Which products use the fixing screws p14380?", using("DLH4", "RSP7", "FDL6")),
    ("products_using", "p14382 shows up in which products?", using("DLH4", "FDL6")),
    # loose_step
    ("loose_step", "On DLH4, which step is the one where the spring gets hooked in?", {"all": ["Insert return spring"]}),
    ("loose_step", "FDL6: what tool do they use when the fireproof pad goes on?", {"all": ["pad applicator"]}),
    ("loose_step", "How long does RSP7 spend clicking the chrome ring on?", {"pattern": r"\b20\b"}),
    ("loose_step", "TTR5 - which part goes in when they put the red/white flag behind the window?",
     {"pattern": r"\bp14398\b"}),
    ("loose_step", "Which DLH4 step is it where the cover over the spring housing gets screwed down?",
     {"all": ["Screw rose cover"]}),
    ("loose_step", "For FDL6, when the square bar is pushed through the bush, what tool is that done with?",
     {"all": ["spindle gauge"]}),
    # part_ref
    ("part_ref", "What is p14393 used for?", {"all": ["intumescent pad", "FDL6"]}),
    ("part_ref", "How many p14380 does one FDL6 take?", {"pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "How many of part p14389 go into an RSP7?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "Which step installs p14399, and on which product?", {"all": ["Mount thumb-turn knob", "TTR5"]}),
    ("part_ref", "Is p14388 part of the TTR5?", {"yes": False}),
    # refuse
    ("refuse", "What torque is the driver set to for the DLH4 rose cover screws?", {"refuse": True}),
    ("refuse", "What's the unit cost of an FDL6?", {"refuse": True}),
    ("refuse", "Which supplier delivers the chrome cover rings for RSP7?", {"refuse": True}),
    ("refuse", "How long does it take to assemble one FDL6?", {"refuse": True}),
    ("refuse", "What fire rating does the FDL6 lever reach, EI 30 or EI 60?", {"refuse": True}),
    ("refuse", "How many TTR5 rosettes do we make per shift?", {"refuse": True}),
    ("refuse", "What size is the square spindle on the TTR5?", {"refuse": True}),
    ("refuse", "Who signed off revision B of the DLH4 routing?", {"refuse": True}),
]


def main() -> None:
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for category, question, expect in Q:
            fh.write(json.dumps({"category": category, "question": question, "expect": expect}) + "\n")


if __name__ == "__main__":
    main()
