"""Write questions.jsonl of the blind484 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def P(pid):
    return rf"\b{pid}\b"


KFL2_TOOLS = ["lid nest fixture", "seal press", "button arbor", "pin press", "spring hook", "torque driver",
              "lid cycle tester"]
KHP5_TOOLS = ["V-block fixture", "pin press", "knurling tool", "assembly tweezers", "circlip pliers",
              "grease dispenser", "dial gauge"]
KSV4_TOOLS = ["lid nest fixture", "valve inserter", "seal press", "snap fixture", "torque driver", "leak tester"]
LHB6_TOOLS = ["bracket fixture", "pin press", "snap fixture", "circlip pliers", "assembly tweezers", "swing gauge"]

KFL2_PARTS = ["p13420", "p13421", "p13422", "p13423", "p13424", "p13425", "p13426", "p13427", "p13428"]
KHP5_PARTS = ["p13430", "p13431", "p13425", "p13432", "p13433"]
KSV4_PARTS = ["p13434", "p13435", "p13421", "p13436", "p13429", "p13428"]
LHB6_PARTS = ["p13437", "p13424", "p13438", "p13432", "p13439"]

Q = [
    # first_last (6)
    ("first_last", "KFL2 first op?", {"all": ["Load lid shell"]}),
    ("first_last", "whats the last thing done on khp5 before it leaves the stn", {"all": ["Measure run-out"]}),
    ("first_last", "ksv4 - which op starts the job", {"all": ["Load lid frame"]}),
    ("first_last", "LHB6 final op?", {"all": ["Swing test"]}),
    ("first_last", "kfl2 routing ends w/ which step", {"all": ["Lid cycle test"]}),
    ("first_last", "starting step on the lid hinge bracket pls", {"all": ["Load hinge bracket"]}),
    # product_tools (5)
    ("product_tools", "tools needed for KFL2, full list", {"all": KFL2_TOOLS}),
    ("product_tools", "khp5 tooling list?", {"all": KHP5_TOOLS}),
    ("product_tools", "what tools does the KSV4 line need at the bench", {"all": KSV4_TOOLS}),
    ("product_tools", "LHB6 all tools used", {"all": LHB6_TOOLS}),
    ("product_tools", "tool list for the steam vent lid", {"all": KSV4_TOOLS}),
    # product_parts (4)
    ("product_parts", "pn list for kfl2", {"ids": KFL2_PARTS}),
    ("product_parts", "All parts going into KHP5?", {"ids": KHP5_PARTS}),
    ("product_parts", "ksv4 bom - every part no.", {"ids": KSV4_PARTS}),
    ("product_parts", "which parts are fitted on the lid hinge bracket", {"ids": LHB6_PARTS}),
    # before_after (7)
    ("before_after", "kfl2: what has to be done before screw inner cover",
     {"all": ["Press steam seal", "Fit push button"],
      "none": ["Insert hinge pin", "Fit torsion spring", "Lid cycle test"]}),
    ("before_after", "KFL2 what op follows directly after the hinge pin goes in",
     {"all": ["Fit torsion spring"], "none": ["Screw inner cover", "Press steam seal", "Fit push button"]}),
    ("before_after", "khp5 op 50 needs which ops done first (direct)",
     {"all": ["Knurl retaining end", "Fit spring washers"], "none": ["Grease bearing zone", "Measure run-out"]}),
    ("before_after", "everything that has to be finished before greasing on khp5, incl indirect",
     {"all": ["Load pin blank", "Press nylon bushing", "Knurl retaining end", "Fit spring washers", "Snap circlip"],
      "none": ["Measure run-out"]}),
    ("before_after", "ksv4 after clip vent cap whats next",
     {"all": ["Mount handle grip"], "none": ["Press steam seal", "Insert steam valve", "Load lid frame"]}),
    ("before_after", "KSV4 which steps depend on the steam seal press, directly or down the line",
     {"all": ["Mount handle grip", "Steam leak test"],
      "none": ["Insert steam valve", "Clip vent cap", "Load lid frame"]}),
    ("before_after", "lhb6 op right before fit circlip?",
     {"all": ["Clip lid damper"], "none": ["Push in rubber stops", "Swing test"]}),
    # times (7)
    ("times", "kfl2 step 6 time?", {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "how long does fitting the torsion spring take on KFL2", {"pattern": P(40)}),
    ("times", "KFL2 total cycle time all steps", {"pattern": r"\b405\b|\b6\.75\s*min|6 min 45"}),
    ("times", "KHP5 op 30 duration", {"pattern": P(35)}),
    ("times", "khp5 sum of op times", {"pattern": r"\b165\b|\b2\.75\s*min|2 min 45"}),
    ("times", "lhb6 how long to clip the damper on", {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "total std time lid hinge bracket LHB6", {"pattern": r"\b325\b|5 min 25"}),
    # counts (6)
    ("counts", "# of steps kfl2", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many ops on ksv4", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "KHP5 how many different tools", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "lhb6 - count of distinct part numbers", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "no. of tools for lhb6?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "kfl2 how many different pns in total", {"pattern": r"\b9\b|\bnine\b"}),
    # products_using (6)
    ("products_using", "which products use the pin press",
     {"all": ["KFL2", "KHP5", "LHB6"], "none": ["KSV4"]}),
    ("products_using", "seal press - what products run on it", {"all": ["KFL2", "KSV4"], "none": ["KHP5", "LHB6"]}),
    ("products_using", "which products call for p13428", {"all": ["KFL2", "KSV4"], "none": ["KHP5", "LHB6"]}),
    ("products_using", "products w/ circlip pliers?", {"all": ["KHP5", "LHB6"], "none": ["KFL2", "KSV4"]}),
    ("products_using", "P13425 used on which assemblies", {"all": ["KFL2", "KHP5"], "none": ["KSV4", "LHB6"]}),
    ("products_using", "what products need the snap fixture", {"all": ["KSV4", "LHB6"], "none": ["KFL2", "KHP5"]}),
    # loose_step (6)
    ("loose_step", "kfl2 the bit where the silicone seal gets pushed into the groove - which step",
     {"all": ["Press steam seal"]}),
    ("loose_step", "kfl2 which step hooks the spring over the pin", {"all": ["Fit torsion spring"]}),
    ("loose_step", "khp5 which op checks the pin for wobble", {"all": ["Measure run-out"]}),
    ("loose_step", "ksv4 where does the little cap get snapped on over the valve", {"all": ["Clip vent cap"]}),
    ("loose_step", "ksv4 what tool for pushing the valve into the vent hole", {"all": ["valve inserter"]}),
    ("loose_step", "LHB6 step that puts the rubber feet into the bracket foot", {"all": ["Push in rubber stops"]}),
    # part_ref (5)
    ("part_ref", "what is p13426 for", {"all": ["torsion spring"]}),
    ("part_ref", "how many of p13439 per lhb6", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "p13433 - what is it", {"all": ["grease"]}),
    ("part_ref", "qty p13428 on kfl2", {"pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "P13435 goes in at which step", {"all": ["Insert steam valve"]}),
    # refuse (8)
    ("refuse", "torque spec for the inner cover screws on kfl2?", {"refuse": True}),
    ("refuse", "ksv4 std time for the leak test", {"refuse": True}),
    ("refuse", "grease amount in grams on khp5 op 60", {"refuse": True}),
    ("refuse", "supplier of the nylon bushing", {"refuse": True}),
    ("refuse", "leak test pressure ksv4?", {"refuse": True}),
    ("refuse", "how many operators staff the kfl2 stn", {"refuse": True}),
    ("refuse", "which products use the ultrasonic welder", {"refuse": True}),
    ("refuse", "who signed off the kfl2 routing rev B", {"refuse": True}),
]


def main():
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
    print(len(Q), "questions")


if __name__ == "__main__":
    main()
