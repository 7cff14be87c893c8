"""Write questions.jsonl of the blind11 held-out set (run from this folder: python3 make_questions.py).

Expectations follow the committed documents in docs/ as `kb show` reads them: times in seconds,
part lists as exact `ids`, before/after with `none` for steps that must not be named, counts with
a tolerant `pattern`. The questions are written the way a non-native engineer types them.
"""
from __future__ import annotations

import json
import re
from pathlib import Path

HERE = Path(__file__).resolve().parent


def secs(n: int) -> str:
    return rf"\b{n} ?(s|sec|secs|seconds)\b"


def count(n: int, nouns: str) -> str:
    return rf"\b{n}\s+(\w+\s+){{0,2}}({nouns})"


PARTS = "parts|part numbers|components|items"
STEPS = "steps|operations|work steps"
TOOLS = "tools|tooling|tool types"

IFP4_TOOLS = ["assembly fixture", "electric screwdriver", "arbor press", "ESD tweezers", "flow analyser"]
LDR7_TOOLS = ["solder carrier", "lead forming pliers", "wave soldering machine", "coating spray gun",
              "electric screwdriver", "potting dispenser", "hi-pot tester"]
OXM5_TOOLS = ["assembly nest", "ESD tweezers", "spring hook", "contact insertion tool", "SpO2 simulator"]
NBZ3_TOOLS = ["pneumatic screwdriver", "soldering iron", "hose clamp pliers"]

IFP4_PARTS = [f"p{n}" for n in range(2901, 2914)]
LDR7_PARTS = [f"p{n}" for n in range(2921, 2928)] + ["p2903"]
OXM5_PARTS = [f"p{n}" for n in range(2941, 2950)]
NBZ3_PARTS = [f"p{n}" for n in range(2961, 2972)]

Q: list[tuple[str, str, dict]] = [
    # first_last (7)
    ("first_last", "which is first operation for infusion pump IFP4?", {"all": ["Mount chassis"]}),
    ("first_last", "ldr7 - with what step they start the assembly", {"all": ["Place PCB in carrier"]}),
    ("first_last", "Last operation of oxm5 is which one?", {"all": ["Function check"]}),
    ("first_last", "For the nebulizer NBZ3 what is doing at the end", {"all": ["Pack accessory kit"]}),
    ("first_last", "in Ifp4 the final step, what it is?", {"all": ["Apply labels"]}),
    ("first_last", "how begins assembly of OXM5 oximeter, the first step please", {"all": ["Prepare bottom shell"]}),
    ("first_last", "LED driver: which operation come last on line?", {"all": ["Hi-pot test"]}),
    # product_tools (6)
    ("product_tools", "Which tools is needed for NBZ3?", {"all": NBZ3_TOOLS}),
    ("product_tools", "tool list of LDR7 please, all of them", {"all": LDR7_TOOLS}),
    ("product_tools", "what tooling we use on the oxm5 line", {"all": OXM5_TOOLS}),
    ("product_tools", "For infusion pump which equipments I must prepare at stations?", {"all": IFP4_TOOLS}),
    ("product_tools", "IFP4 op 90 - with which tool it is done?", {"all": ["flow analyser"]}),
    ("product_tools", "tools of the pulse oximeter in step 4?", {"all": ["spring hook"], "none": ["ESD tweezers"]}),
    # product_parts (5)
    ("product_parts", "which parts goes into nbz3?", {"ids": NBZ3_PARTS}),
    ("product_parts", "Part numbers for LED driver ldr7, give all", {"ids": LDR7_PARTS}),
    ("product_parts", "what components has OXM5 in total", {"ids": OXM5_PARTS}),
    ("product_parts", "ifp4 complete part list", {"ids": IFP4_PARTS}),
    ("product_parts", "parts at op 80 of Ifp4?", {"ids": ["p2912", "p2903"]}),
    # before_after (9)
    ("before_after", "in IFP4 what comes directly after the op 40?",
     {"all": ["Mount air-in-line sensor", "Connect battery pack"], "none": ["Assemble pump door", "Close housing"]}),
    ("before_after", "Which steps are immediately before Close housing on the infusion pump?",
     {"all": ["Connect battery pack", "Assemble pump door"],
      "none": ["Flow accuracy test", "Insert main board", "Mount chassis"]}),
    ("before_after", "LDR7 step 7 - all steps what must be finished before it?",
     {"all": ["Place PCB in carrier", "Insert transformer", "Insert bulk capacitors", "Wave solder",
              "Conformal coating", "Fit heat sink"], "none": ["Hi-pot test"]}),
    ("before_after", "ldr7: what follows direct after wave solder",
     {"all": ["Conformal coating", "Fit heat sink"], "none": ["Pot in housing", "Hi-pot test"]}),
    ("before_after", "OXM5 which steps are directly before of step 4?",
     {"all": ["Place sensor board", "Mount display"], "none": ["Prepare bottom shell", "Install battery contacts"]}),
    ("before_after", "On oxm5 everything that comes after the Install battery contacts, also indirect",
     {"all": ["Insert finger pads", "Function check"],
      "none": ["Fit hinge spring", "Mount display", "Place sensor board"]}),
    ("before_after", "NBZ3 after Connect power cord which step is next one?",
     {"all": ["Attach air hose"], "none": ["Close top cover"]}),
    ("before_after", "nbz3 - the step just before Install rocker switch?",
     {"all": ["Fit air filter"], "none": ["Connect power cord", "Mount compressor"]}),
    ("before_after", "IFP4: op 30 must be done before which operations? all of them, not only next",
     {"all": ["Assemble pump door", "Close housing", "Flow accuracy test", "Apply labels"],
      "none": ["Insert main board", "Connect battery pack", "Mount air-in-line sensor"]}),
    # times (9)
    ("times", "how long take op 70 on IFP4?", {"pattern": secs(75)}),
    ("times", "IFP4 flow accuracy test, the time for it?", {"pattern": secs(180)}),
    ("times", "total time of infusion pump, all steps together", {"pattern": secs(750)}),
    ("times", "ldr7 step 4 how much seconds?", {"pattern": secs(90)}),
    ("times", "duration for fitting the heat sink at LDR7", {"pattern": secs(45)}),
    ("times", "LED driver whole assembly time is how much", {"pattern": secs(485)}),
    ("times", "oxm5 step 3, what duration?", {"pattern": secs(50)}),
    ("times", "How long is function check of the oximeter", {"pattern": secs(60)}),
    ("times", "sum of the times for Oxm5", {"pattern": secs(245)}),
    # counts (7)
    ("counts", "how many steps has IFP4", {"pattern": count(10, STEPS)}),
    ("counts", "number of different part numbers in infusion pump?", {"pattern": count(13, PARTS)}),
    ("counts", "LDR7 how many tools there are", {"pattern": count(7, TOOLS)}),
    ("counts", "nbz3 count of part numbers?", {"pattern": count(11, PARTS)}),
    ("counts", "How many operations oxm5 have", {"pattern": count(7, STEPS)}),
    ("counts", "how many tools need for the nebulizer", {"pattern": count(3, TOOLS)}),
    ("counts", "oxm5 - different parts, how many?", {"pattern": count(9, PARTS)}),
    # products_using (8)
    ("products_using", "which products use the ESD tweezers?", {"all": ["IFP4", "OXM5"], "none": ["LDR7", "NBZ3"]}),
    ("products_using", "p2903 is in which product?", {"all": ["IFP4", "LDR7"], "none": ["OXM5", "NBZ3"]}),
    ("products_using", "Where we use electric screwdriver, in what products?",
     {"all": ["IFP4", "LDR7"], "none": ["OXM5", "NBZ3"]}),
    ("products_using", "what products need an arbor press", {"all": ["IFP4"], "none": ["LDR7", "OXM5", "NBZ3"]}),
    ("products_using", "which product contains P2945", {"all": ["OXM5"], "none": ["IFP4", "LDR7", "NBZ3"]}),
    ("products_using", "soldering iron is used for which of products?",
     {"all": ["NBZ3"], "none": ["IFP4", "LDR7", "OXM5"]}),
    ("products_using", "what products are built with the lead forming pliers",
     {"all": ["LDR7"], "none": ["IFP4", "OXM5", "NBZ3"]}),
    ("products_using", "the hinge pins p2911, which products consume them?",
     {"all": ["IFP4"], "none": ["LDR7", "OXM5", "NBZ3"]}),
    # loose_step (7)
    ("loose_step", "at which step the heatsink is screwed on in LED driver?", {"all": ["Fit heat sink"]}),
    ("loose_step", "IFP4 which step is handling the battery", {"all": ["Connect battery pack"]}),
    ("loose_step", "in OXM5 where the screen goes in?", {"all": ["Mount display"]}),
    ("loose_step", "nbz3, in what step the cord gets soldered", {"all": ["Connect power cord"]}),
    ("loose_step", "which operation checks the leakage current on ldr7", {"all": ["Hi-pot test"]}),
    ("loose_step", "infusion pump: the bubble sensor, which step puts it?", {"all": ["Mount air-in-line sensor"]}),
    ("loose_step", "for oximeter OXM5 where the spring is hooked", {"all": ["Fit hinge spring"]}),
    # part_ref (6)
    ("part_ref", "p2907 what is it?", {"all": ["air-in-line sensor"]}),
    ("part_ref", "P2925 - in which product and on which step it is used?",
     {"all": ["LDR7"], "pattern": r"Fit heat sink|step 6\b"}),
    ("part_ref", "how many of p2948 the oxm5 needs?", {"pattern": r"(\b2\b|\btwo\b)\s*(×|x\b|pcs|pieces|of\b|silicone|finger)|(quantity|qty)\W+(2|two)\b"}),
    ("part_ref", "p2963 at NBZ3 is used on which steps?", {"all": ["Mount compressor", "Close top cover"]}),
    ("part_ref", "What part is P2944", {"all": ["OLED display"]}),
    ("part_ref", "role of p2901 in ifp4?", {"all": ["base"]}),
    # refuse (10)
    ("refuse", "what torque for the M3 screws on infusion pump?", {"refuse": True}),
    ("refuse", "which colour has top cover of NBZ3?", {"refuse": True}),
    ("refuse", "who is supplier of flyback transformer in ldr7", {"refuse": True}),
    ("refuse", "cost of one OXM5 unit, how much is it?", {"refuse": True}),
    ("refuse", "which glue type for the finger pads in oxm5?", {"refuse": True}),
    ("refuse", "how many steps has the ECG monitor EKG2?", {"refuse": True}),
    ("refuse", "IFP4 op 110, what is done there?", {"refuse": True}),
    ("refuse", "what is step 9 of the oximeter OXM5?", {"refuse": True}),
    ("refuse", "which test voltage in kV is used at the hi-pot test of LDR7?", {"refuse": True}),
    ("refuse", "how many operators work at the NBZ3 line?", {"refuse": True}),
]

PART_ID = re.compile(r"\bp\d+\b", re.IGNORECASE)


def main() -> None:
    for cat, text, expect in Q:
        if cat == "refuse":
            assert not PART_ID.search(text), text
        if "pattern" in expect:
            re.compile(expect["pattern"])
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, text, expect in Q:
            fh.write(json.dumps({"category": cat, "question": text, "expect": expect}, ensure_ascii=False) + "\n")
    counts: dict[str, int] = {}
    for cat, _, _ in Q:
        counts[cat] = counts.get(cat, 0) + 1
    print(len(Q), counts)


if __name__ == "__main__":
    main()
