"""Write questions.jsonl of the blind541 held-out set (run from this folder).

Expectations follow the committed documents as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def w(*ids):
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


ALL = ["SRL4", "RGR2", "FTS6", "HST5"]


def others(*ids):
    return [p for p in ALL if p not in ids]


Q = [
    # first_last
    ("first_last", "what is first operation on SRL4?", {"all": ["Mount roller hub"]}),
    ("first_last", "rail guide roller RGR2, which step we do in the end?", {"all": ["Check rail play"]}),
    ("first_last", "FTS6 start with what operation", {"all": ["Cut webbing"]}),
    ("first_last", "Last thing to do for heel strap HST5?", {"all": ["Buckle check"]}),
    ("first_last", "how do we begin the RGR2 assembly, first step please", {"all": ["Clamp roller body"]}),
    ("first_last", "footrest strap is finish with which step?", {"all": ["Pull test"]}),
    # product_tools
    ("product_tools", "which tools i need for the seat roller SRL4?",
     {"all": ["hub fixture", "bearing press", "tyre cone", "rubber mallet", "torque driver", "runout gauge"]}),
    ("product_tools", "Give me all tool for RGR2 please",
     {"all": ["bench vise", "bearing press", "brass drift", "open-end wrench", "torque driver", "rubber mallet",
              "feeler gauge"]}),
    ("product_tools", "what tools are used to make FTS6",
     {"all": ["hot knife", "sewing machine", "rivet press", "torque driver", "label printer", "pull tester"]}),
    ("product_tools", "tools list for heel strap HST5?",
     {"all": ["sewing jig", "sewing machine", "rivet press", "hot knife", "torque driver", "buckle test jig"]}),
    ("product_tools", "For the footrest strap which equipments we must have at the station?",
     {"all": ["hot knife", "sewing machine", "rivet press", "torque driver", "label printer", "pull tester"]}),
    # product_parts
    ("product_parts", "what parts go in SRL4?",
     {"ids": ["p14360", "p14361", "p14362", "p14363", "p14364", "p14365"]}),
    ("product_parts", "all the part numbers of rail guide roller RGR2",
     {"ids": ["p14362", "p14365", "p14366", "p14367", "p14368", "p14369"]}),
    ("product_parts", "FTS6 need which parts?",
     {"ids": ["p14372", "p14373", "p14374", "p14375", "p14376", "p14377", "p14378", "p14379"]}),
    ("product_parts", "Parts list for the HST5 heel strap",
     {"ids": ["p14370", "p14371", "p14373", "p14375", "p14378"]}),
    # before_after
    ("before_after", "On SRL4, what must be done before the axle bolt is put in? all steps",
     {"all": ["Press bearings", "Mount roller hub"], "none": ["Stretch tyre", "Tighten axle nut", "Spin test"]}),
    ("before_after", "FTS6 after fit D-ring what is next step?",
     {"all": ["Rivet anchor plate"], "none": ["Cut webbing", "Apply size label", "Pull test"]}),
    ("before_after", "which steps has to be finish before op 50 of FTS6, also the indirect ones?",
     {"all": ["Cut webbing", "Sew hook-and-loop patches", "Fit D-ring", "Rivet anchor plate"],
      "none": ["Apply size label", "Pull test"]}),
    ("before_after", "HST5: must the cam buckle riveting be done before trim threads?", {"yes": False}),
    ("before_after", "heel strap, what step comes after sewing the hook-and-loop patch?",
     {"all": ["Trim threads"], "none": ["Place heel pad", "Buckle check"]}),
    ("before_after", "RGR2 which step is just before fit dust cap?",
     {"all": ["Tighten nut"], "none": ["Check rail play", "Clamp roller body"]}),
    ("before_after", "in RGR2 after we press the bearing, what we do?",
     {"all": ["Fit eccentric bushing"], "none": ["Clamp roller body", "Check rail play"]}),
    # times
    ("times", "how long take step 2 on SRL4?", {"pattern": r"\b60\b|\b1(\.0)? ?min"}),
    ("times", "total time of seat roller SRL4 assembly?", {"pattern": r"\b270\b|\b4\.5 ?min"}),
    ("times", "RGR2 - time for put the roller on the rail plate?", {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "whole rail guide roller, how much time all together", {"pattern": r"\b325\b"}),
    ("times", "How many seconds is the last check on RGR2?", {"pattern": r"\b120\b|\b2 ?min"}),
    ("times", "op 20 of FTS6 time?", {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "what is the sum of all times for footrest strap FTS6", {"pattern": r"\b310\b"}),
    # counts
    ("counts", "SRL4 has how many steps?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how many different tool for RGR2?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "number of different part numbers in FTS6?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "count of operations for heel strap HST5", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How much steps is in the footrest strap routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "HST5 use how many tools total?", {"pattern": r"\b6\b|\bsix\b"}),
    # products_using
    ("products_using", "which products use the torque driver?", {"pattern": w(*ALL)}),
    ("products_using", "bearing press is used for what products",
     {"pattern": w("SRL4", "RGR2"), "none": others("SRL4", "RGR2")}),
    ("products_using", "where do we need the hot knife? which product",
     {"pattern": w("FTS6", "HST5"), "none": others("FTS6", "HST5")}),
    ("products_using", "p14362 goes in which products?",
     {"pattern": w("SRL4", "RGR2"), "none": others("SRL4", "RGR2")}),
    ("products_using", "what products have part p14378 inside",
     {"pattern": w("FTS6", "HST5"), "none": others("FTS6", "HST5")}),
    ("products_using", "rubber mallet, in which product it is used?",
     {"pattern": w("SRL4", "RGR2"), "none": others("SRL4", "RGR2")}),
    # loose_step
    ("loose_step", "on seat roller, the part where the tyre is pulled over the hub - what tool?",
     {"all": ["tyre cone"]}),
    ("loose_step", "RGR2 the step where bearing is pushed in the body, which step number is it?",
     {"pattern": r"\b2\b|Press bearing"}),
    ("loose_step", "in FTS6 when the metal ring goes on the webbing, how long it take?",
     {"pattern": r"\b60\b|\b1(\.0)? ?min"}),
    ("loose_step", "heel strap: where we cut loose threads, what operation is that called?",
     {"all": ["Trim threads"]}),
    ("loose_step", "SRL4 the step where nut is screwed on the axle, tool?", {"all": ["torque driver"]}),
    ("loose_step", "footrest strap, the test where strap is pulled hard, which tool they use",
     {"all": ["pull tester"]}),
    # part_ref
    ("part_ref", "what is p14371 for?", {"all": ["cam buckle"]}),
    ("part_ref", "how many of p14362 in the seat roller SRL4?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "p14369 is used in what step?", {"all": ["Mount on rail plate"]}),
    ("part_ref", "FTS6 need how many pieces of p14378?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "What is part p14360?", {"all": ["roller hub"]}),
    # refuse
    ("refuse", "what torque for the axle nut on SRL4?", {"refuse": True}),
    ("refuse", "how long does the heel strap HST5 take to assemble?", {"refuse": True}),
    ("refuse", "which colour of thread for heel strap?", {"refuse": True}),
    ("refuse", "who is supplier of the polyurethane tyre?", {"refuse": True}),
    ("refuse", "how much force is used in the buckle check on HST5?", {"refuse": True}),
    ("refuse", "what revision is the RGR2 instruction?", {"refuse": True}),
    ("refuse", "how long the glue need to dry on the footrest strap?", {"refuse": True}),
    ("refuse", "what is price of one 608 ball bearing?", {"refuse": True}),
]


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, exp in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": exp}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
