"""Write questions.jsonl of the blind110 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def uses(yes, no):
    """Whole-word pattern that all products in `yes` appear; `none` for the others."""
    pat = "(?s)" + "".join(rf"(?=.*\b{p}\b)" for p in yes)
    return {"pattern": pat, "none": list(no)}


Q = [
    # first_last 6
    ("first_last", "What's the opening operation on the GTP4 ground terminal?", {"all": ["Load housing"]}),
    ("first_last", "Which op closes out the REB5 routing?", {"all": ["Bag end stop"]}),
    ("first_last", "fuse holder FHX2 - what is the very first thing the operator does?", {"all": ["Load base"]}),
    ("first_last", "Final operation in the PDB3 sequence?", {"all": ["Continuity check"]}),
    ("first_last", "On the push-in ground terminal, which step is performed last?", {"all": ["Continuity test"]}),
    ("first_last", "Where does the rail end stop sequence begin - which operation comes first?",
     {"all": ["Load clamp body"]}),
    # product_tools 5
    ("product_tools", "Give me the complete tool list for building one GTP4.",
     {"all": ["assembly nest", "insertion press", "bar gripper", "snap fixture", "torque driver",
              "marker clip tool", "continuity tester"]}),
    ("product_tools", "Which tools and equipment does the REB5 end stop routing call for, all operations?",
     {"all": ["assembly nest", "insertion press", "jaw pliers", "torque driver", "end plate fixture",
              "label printer", "pull tester", "bagging machine"]}),
    ("product_tools", "what tooling do I need at the station to put together the FHX2 fuse holder",
     {"all": ["assembly fixture", "insertion press", "riveting press", "soldering iron", "hipot tester"]}),
    ("product_tools", "List every tool referenced in the power distribution block work instruction.",
     {"all": ["block fixture", "busbar press", "torque driver", "snap fixture", "label printer",
              "continuity tester"]}),
    ("product_tools", "Which tools show up in both the GTP4 routing and the REB5 routing?",
     {"all": ["assembly nest", "insertion press", "torque driver"],
      "none": ["bar gripper", "jaw pliers", "pull tester", "continuity tester"]}),
    # product_parts 4
    ("product_parts", "Bill of materials for GTP4: which part numbers go into it?",
     {"ids": ["p9701", "p9702", "p9703", "p9704", "p9705", "p9706", "p9707"]}),
    ("product_parts", "Parts consumed by the rail end stop REB5, all of them please.",
     {"ids": ["p9711", "p9712", "p9713", "p9705", "p9714", "p9715", "p9716"]}),
    ("product_parts", "Which components make up the FHX2 fuse holder?",
     {"ids": ["p9721", "p9722", "p9723", "p9724", "p9725", "p9726"]}),
    ("product_parts", "What part numbers do I have to kit for one PDB3 distribution block?",
     {"ids": ["p9731", "p9732", "p9733", "p9734", "p9735", "p9736"]}),
    # before_after 7
    ("before_after", "REB5 operation 50: what is its direct predecessor set?",
     {"all": ["Fit clamp jaw", "Drive clamp screws"], "none": ["Pull test", "Bag end stop", "Apply marker label"]}),
    ("before_after", "On GTP4, does Mount foot latch have to be finished before Fit current bar can start?",
     {"yes": False}),
    ("before_after", "PDB3: everything that has to be complete, directly or transitively, before the cover is snapped on?",
     {"all": ["Clamp insulating base", "Press busbar", "Tighten busbar screws", "Press tunnel terminals"],
      "none": ["Label outlets", "Continuity check"]}),
    ("before_after", "FHX2 - which operation immediately follows the LED soldering?",
     {"all": ["Mount fuse carrier"], "none": ["Rivet cable terminals", "Insert fuse clips"]}),
    ("before_after", "Which GTP4 operations depend on the foot latch step, directly or indirectly?",
     {"all": ["Screw ground contact", "Clip marker carrier", "Continuity test"],
      "none": ["Fit current bar", "Insert push-in springs"]}),
    ("before_after", "REB5: does op 40 need to wait for op 30?", {"yes": False}),
    ("before_after", "For PDB3, is Tighten busbar screws a prerequisite of Label outlets, even if not a direct one?",
     {"yes": True}),
    # times 7
    ("times", "GTP4 step 5, how many seconds?", {"pattern": r"\b60\b|\b1\s*min"}),
    ("times", "Total assembly time of the ground terminal GTP4, all steps summed?", {"pattern": r"\b330\b|5\.5\s*min"}),
    ("times", "How long is op 70 on the REB5?", {"pattern": r"\b45\b"}),
    ("times", "What does the whole REB5 end stop add up to in work content?", {"pattern": r"\b220\b"}),
    ("times", "PDB3: time allowed for pressing the busbar into the base?", {"pattern": r"\b90\b|1\.5\s*min"}),
    ("times", "sum of all step times for the power distribution block", {"pattern": r"\b480\b|\b8\s*min"}),
    ("times", "On GTP4, how long does it take to get the push-in springs in?", {"pattern": r"\b40\b"}),
    # counts 6
    ("counts", "How many operations are on the REB5 routing sheet?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "Number of distinct part numbers in GTP4?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different tools does FHX2 need (count each tool once)?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "Step count for PDB3?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many M4 screws per PDB3 block?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "fuse holder FHX2: how many steps in the instruction?", {"pattern": r"\b6\b|\bsix\b"}),
    # products_using 6
    ("products_using", "Which products need the torque driver?", uses(["GTP4", "REB5", "PDB3"], ["FHX2"])),
    ("products_using", "Where is the insertion press used - which products?", uses(["GTP4", "REB5", "FHX2"], ["PDB3"])),
    ("products_using", "Which assemblies consume the M3 screw?", uses(["GTP4", "REB5"], ["FHX2", "PDB3"])),
    ("products_using", "Which of our products have a step on the label printer?", uses(["REB5", "PDB3"], ["GTP4", "FHX2"])),
    ("products_using", "continuity tester - which products is it needed for?", uses(["GTP4", "PDB3"], ["REB5", "FHX2"])),
    ("products_using", "What products get built with the snap fixture?", uses(["GTP4", "PDB3"], ["REB5", "FHX2"])),
    # loose_step 6
    ("loose_step", "On REB5, which op is the one where the stop gets yanked on a test rail?", {"all": ["Pull test"]}),
    ("loose_step", "GTP4: the step where the copper bar is slid in under the springs, which step number is that?",
     {"pattern": r"\b3\b"}),
    ("loose_step", "FHX2: what tool do they use when the little indicator light gets soldered on?", {"all": ["soldering iron"]}),
    ("loose_step", "PDB3, the bit where the see-through lid is clicked on: what part goes in there?", {"ids": ["p9735"]}),
    ("loose_step", "REB5: which tool seals the finished end stop in its bag?", {"all": ["bagging machine"]}),
    ("loose_step", "On the fuse holder, in which operation does the high-voltage check happen?", {"all": ["Insulation test"]}),
    # part_ref 5
    ("part_ref", "what is p9714 for?", {"all": ["end plate"], "pattern": r"\bREB5\b"}),
    ("part_ref", "How many of part p9734 go into one PDB3?", {"pattern": r"\b6\b|\bsix\b"}),
    ("part_ref", "Which operation consumes p9724?", {"all": ["Rivet cable terminals"]}),
    ("part_ref", "p9702 - what is it and what quantity per unit?", {"all": ["push-in spring"], "pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "In which step is p9716 used?", {"all": ["Bag end stop"]}),
    # refuse 8
    ("refuse", "What torque value are the PDB3 busbar screws tightened to?", {"refuse": True}),
    ("refuse", "What's the cycle time of the riveting step on FHX2?", {"refuse": True}),
    ("refuse", "Who supplies the copper current bar for the GTP4?", {"refuse": True}),
    ("refuse", "What rated current is the FHX2 fuse holder designed for?", {"refuse": True}),
    ("refuse", "What test voltage is applied in the FHX2 insulation test?", {"refuse": True}),
    ("refuse", "What pull-out force does the REB5 have to withstand in the pull test?", {"refuse": True}),
    ("refuse", "What's the first-pass yield at the GTP4 continuity test?", {"refuse": True}),
    ("refuse", "Which tools does the DRA3 rail adapter need?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, exp in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
