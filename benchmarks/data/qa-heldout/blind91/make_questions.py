"""Write questions.jsonl of the blind91 held-out set (run from this folder). Expectations follow docs/ and
`kb show <ID> --json` (times in seconds as stored)."""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*ids: str) -> str:
    """A whole-word pattern that needs every product ID (in any order, across lines)."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = [
    # first_last (6)
    ("first_last", "What's the very first station on the router collet nut RCN3?", {"all": ["Clamp collet body"]}),
    ("first_last", "rcn3 routing - which task closes it out?", {"all": ["Runout check"]}),
    ("first_last", "Where does the CSG6 saw guard routing start, which operation?", {"all": ["Load guard housing"]}),
    ("first_last", "Last thing we do on the circular saw blade guard before it leaves the line?", {"all": ["Swing test"]}),
    ("first_last", "For the planer drum PLD5, what do I begin with?", {"all": ["Mount drum shaft"]}),
    ("first_last", "Which station is the final one in the PLD5 process?", {"all": ["Balance check"]}),
    # product_tools (5)
    ("product_tools", "Give me all the equipment I need to build RCN3.",
     {"all": ["collet fixture", "arbor press", "circlip pliers", "torque wrench", "grease gun", "dial gauge"]}),
    ("product_tools", "What fixtures and tools does the CSG6 blade guard routing call for, the complete list please",
     {"all": ["guard fixture", "arbor press", "spring hook", "circlip pliers", "torque wrench", "label applicator",
              "guard swing tester"]}),
    ("product_tools", "list the tooling used across the whole planer blade drum assembly",
     {"all": ["V-block", "arbor press", "soft mallet", "blade setting gauge", "torque wrench", "hex key",
              "balancing stand"]}),
    ("product_tools", "On CSG6, what tool is used at the station where the pivot pin goes in?", {"all": ["circlip pliers"]}),
    ("product_tools", "Which tool do I need for task 5 of the planer drum?", {"all": ["blade setting gauge"]}),
    # product_parts (4)
    ("product_parts", "What components make up the router collet nut? I need the part numbers.",
     {"ids": ["p8101", "p8102", "p8103", "p8104", "p8105", "p8106"]}),
    ("product_parts", "Bill of materials for CSG6 - every part number please",
     {"ids": ["p8111", "p8112", "p8113", "p8114", "p8115", "p8104", "p8117", "p8107", "p8118"]}),
    ("product_parts", "which components get consumed building one PLD5?",
     {"ids": ["p8121", "p8122", "p8123", "p8124", "p8125", "p8107", "p8126", "p8127"]}),
    ("product_parts", "Which parts are fitted at op 50 on the saw guard?", {"ids": ["p8115", "p8104"]}),
    # before_after (7)
    ("before_after", "On RCN3, what has to be finished directly before the clamping nut can be screwed on?",
     {"all": ["Insert collet cone", "Fit retaining ring"], "none": ["Grease thread", "Runout check"]}),
    ("before_after", "Once the collet body is clamped on RCN3, which tasks can follow straight after it?",
     {"all": ["Press bearing sleeve", "Fit retaining ring"], "none": ["Grease thread", "Runout check"]}),
    ("before_after", "Do I have to fit the retaining ring before pressing the bearing sleeve in on the collet nut?",
     {"yes": False}),
    ("before_after", "For the saw guard CSG6, which stations feed directly into inserting the pivot pin?",
     {"all": ["Mount lower guard", "Hook return spring"], "none": ["Attach retract lever", "Swing test"]}),
    ("before_after", "csg6: is the pivot bushing required to be in place before the retract lever gets attached?",
     {"yes": True}),
    ("before_after", "PLD5 - after the blades are set, what is the next task?",
     {"all": ["Tighten wedge screws"], "none": ["Mount drum shaft", "Press drive bearing"]}),
    ("before_after", "What station comes immediately ahead of fitting the drive pulley on the planer drum?",
     {"all": ["Tighten wedge screws"], "none": ["Balance check"]}),
    # times (7)
    ("times", "How long does step 2 on RCN3 take?", {"pattern": r"\b60\b|\b1(\.0)? ?min"}),
    ("times", "What's the time allowed for the runout check on the collet nut?", {"pattern": r"\b120\b|\b2(\.0)? ?min"}),
    ("times", "total work content of the RCN3 routing, all stations added up?", {"pattern": r"\b350\b"}),
    ("times", "How many seconds do we spend greasing the thread on RCN3?", {"pattern": r"\b20\b"}),
    ("times", "CSG6 op 40, how long?", {"pattern": r"\b25\b"}),
    ("times", "If I add up every operation on the circular saw blade guard, what is the total time?", {"pattern": r"\b265\b"}),
    ("times", "How much time is budgeted for swinging the guard to test it on CSG6?", {"pattern": r"\b60\b|\b1(\.0)? ?min"}),
    # counts (6)
    ("counts", "How many stations does the RCN3 routing have?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "number of operations for the saw guard CSG6?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many tasks are in the planer blade drum instruction?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many different tools does the CSG6 routing need?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many distinct part numbers go into the router collet nut?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different pieces of equipment are used on PLD5?", {"pattern": r"\b7\b|\bseven\b"}),
    # products_using (6)
    ("products_using", "Which of our products need a torque wrench somewhere in the routing?", {"pattern": prods("RCN3", "CSG6", "PLD5")}),
    ("products_using", "Where else are circlip pliers used - which products?", {"pattern": prods("RCN3", "CSG6"), "none": ["PLD5"]}),
    ("products_using", "Which products consume the M5 screws p8107?", {"pattern": prods("CSG6", "PLD5"), "none": ["RCN3"]}),
    ("products_using", "The retaining ring p8104 - which products is it built into?", {"pattern": prods("RCN3", "CSG6"), "none": ["PLD5"]}),
    ("products_using", "Which products go through the arbor press?", {"pattern": prods("RCN3", "CSG6", "PLD5")}),
    ("products_using", "Is the dial gauge used on any product? Which one?", {"pattern": prods("RCN3"), "none": ["CSG6", "PLD5"]}),
    # loose_step (6)
    ("loose_step", "On RCN3, which station is the one where the sleeve gets pushed in with the press?", {"all": ["Press bearing sleeve"]}),
    ("loose_step", "saw guard: which task is it where the spring gets hooked on?", {"all": ["Hook return spring"]}),
    ("loose_step", "In the PLD5 process, what's the step where the knives go in against the wedges called?", {"all": ["Set planer blades"]}),
    ("loose_step", "What tool is used when the threads get lubricated on the collet nut?", {"all": ["grease gun"]}),
    ("loose_step", "On CSG6, at which op does the sticker go on?", {"pattern": r"\b70\b|Stick warning label"}),
    ("loose_step", "What number is the step where the pulley is put on the planer drum?", {"pattern": r"\b7\b"}),
    # part_ref (5)
    ("part_ref", "what is p8125?", {"all": ["reversible blade"]}),
    ("part_ref", "How many p8107 go into one PLD5?", {"pattern": r"\b6\b|\bsix\b"}),
    ("part_ref", "Where is p8114 used?", {"all": ["Hook return spring"]}),
    ("part_ref", "quantity of p8124 needed per drum?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "Which station takes part p8102?", {"all": ["Press bearing sleeve"]}),
    # refuse (8)
    ("refuse", "How long does the balance check on the planer drum take?", {"refuse": True}),
    ("refuse", "What is the total cycle time of the PLD5 routing?", {"refuse": True}),
    ("refuse", "What torque value do we tighten the clamping nut on RCN3 to?", {"refuse": True}),
    ("refuse", "Who supplies the upper guard housing for the saw guard?", {"refuse": True}),
    ("refuse", "What does one router collet nut cost to build?", {"refuse": True}),
    ("refuse", "How many CSG6 guards do we make per shift?", {"refuse": True}),
    ("refuse", "What is the maximum allowed imbalance on the PLD5 drum?", {"refuse": True}),
    ("refuse", "Which operator qualification is required for the swing test station?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, e in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
