"""Write questions.jsonl of the blind424 held-out set (run from this folder).

    python make_questions.py

Every question is written by hand; expectations follow docs/ as `kb show <ID> --json` prints them
(times in seconds as stored; GLS24 425 s, PHA9 395 s, FSC3 420 s, HLH5 has no times).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*yes, no=()):
    """A pattern naming every product in `yes` as a whole word, anywhere in a multi-line answer."""
    body = "".join(rf"(?=.*\b{p}\b)" for p in yes)
    e = {"pattern": "(?s)" + body}
    if no:
        e["none"] = list(no)
    return e


Q = [
    # first_last
    ("first_last", "gls24 - what do we kick off with?", {"all": ["Clamp stay stick"]}),
    ("first_last", "last thing done on PHA9 before it leaves the bench?", {"all": ["Lid gap check"]}),
    ("first_last", "hlh5 first op pls", {"all": ["Clamp hinge plate"]}),
    ("first_last", "whats the final step on the fsc3 stay", {"all": ["Closing speed test"]}),
    ("first_last", "new guy on pha9, which op does he start on", {"all": ["Lay out hinge leaves"]}),
    ("first_last", "GLS24 wraps up with what", {"all": ["Swing check"]}),
    # product_tools
    ("product_tools", "which tools do i need laid out for the whole HLH5 job",
     {"all": ["drill jig", "hand reamer", "washer tweezers", "pin press", "cordless driver", "swing test fixture"]}),
    ("product_tools", "tool list for fsc3? all of them",
     {"all": ["assembly fixture", "rod press", "crimping tool", "washer tweezers", "torque screwdriver", "stopwatch"]}),
    ("product_tools", "gls24 setting up the station tmrw, what tooling has to be there",
     {"all": ["stick fixture", "tip press", "glue applicator", "drill jig", "torque screwdriver", "clip pliers",
              "swing test fixture"]}),
    ("product_tools", "PHA9 tools needed, every one start to finish",
     {"all": ["knuckle fixture", "pin press", "peening hammer", "countersink drill", "torque screwdriver",
              "feeler gauge"]}),
    ("product_tools", "do we need a drill jig anywhere on pha9?", {"yes": False}),
    # product_parts
    ("product_parts", "parts list for gls24 pls, with part nos",
     {"ids": ["p12420", "p12421", "p12422", "p12423", "p12424", "p12425", "p12426", "p12427"]}),
    ("product_parts", "what part numbers go into a PHA9", {"ids": ["p12428", "p12429", "p12430", "p12424"]}),
    ("product_parts", "hlh5 - which parts do i pull from stores for one unit",
     {"ids": ["p12431", "p12432", "p12433", "p12434", "p12435"]}),
    ("product_parts", "bill of parts fsc3?", {"ids": ["p12436", "p12437", "p12438", "p12439", "p12432"]}),
    # before_after
    ("before_after", "on gls24 which ops feed straight into putting the pivot pin in",
     {"all": ["Glue leather pad", "Mount pivot bracket"], "none": ["Swing check"]}),
    ("before_after", "gls24: everything that has to be done before the leather pad gets glued?",
     {"all": ["Clamp stay stick", "Fit brass tip"],
      "none": ["Drill pivot hole", "Mount pivot bracket", "Insert pivot pin", "Swing check"]}),
    ("before_after", "HLH5 once the pin bore is reamed whats next",
     {"all": ["Press knuckle pin"], "none": ["Clamp hinge plate"]}),
    ("before_after", "fsc3 op 50 - which ops have to be done before it can start",
     {"all": ["Crimp end cap", "Prepare stay arm"], "none": ["Screw stay to fallboard", "Closing speed test"]}),
    ("before_after", "fsc3 can the stay arm prep be done before the end cap is crimped?", {"yes": True}),
    ("before_after", "pha9 after the pin ends are peened, what's still left to do",
     {"all": ["Countersink screw holes", "Screw hinge to lid", "Screw hinge to case", "Lid gap check"],
      "none": ["Lay out hinge leaves", "Insert hinge pin"]}),
    ("before_after", "what all has to be finished on hlh5 before the lid flap goes on",
     {"all": ["Clamp hinge plate", "Ream pin bore", "Fit felt washers", "Press knuckle pin"],
      "none": ["Swing test"]}),
    # times
    ("times", "how long is step 3 on gls24", {"pattern": r"\b120\b|\b2 ?min"}),
    ("times", "gls24 total time end to end?", {"pattern": r"\b425\b|7\.08|\b7 ?min\w* (and )?5\b"}),
    ("times", "PHA9 countersinking the holes, how long does that take", {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "pha9 whole job = how many secs", {"pattern": r"\b395\b"}),
    ("times", "fsc3 op 60 std time?", {"pattern": r"\b120\b|\b2 ?min"}),
    ("times", "total std time for one FSC3?", {"pattern": r"\b420\b|\b7 ?min(ute)?s?\b(?! ?(and )?\d)"}),
    ("times", "how long do we give the end cap crimp on fsc3", {"pattern": r"\b60\b|\b1 ?min"}),
    # counts
    ("counts", "how many steps in gls24", {"pattern": r"\b7\b"}),
    ("counts", "# of ops on hlh5?", {"pattern": r"\b6\b"}),
    ("counts", "how many different tools does pha9 need", {"pattern": r"\b6\b"}),
    ("counts", "hlh5 how many part numbers in total", {"pattern": r"\b5\b"}),
    ("counts", "GLS24 - count of distinct part nos?", {"pattern": r"\b8\b"}),
    ("counts", "fsc3 step count", {"pattern": r"\b7\b"}),
    # products_using
    ("products_using", "which products use the torque screwdriver", prods("GLS24", "PHA9", "FSC3", no=["HLH5"])),
    ("products_using", "pin press - what products is it on?", prods("PHA9", "HLH5", no=["GLS24", "FSC3"])),
    ("products_using", "who uses p12424, which products", prods("GLS24", "PHA9", no=["HLH5", "FSC3"])),
    ("products_using", "felt washers p12432 go in which products?", prods("HLH5", "FSC3", no=["GLS24", "PHA9"])),
    ("products_using", "which jobs need the swing test fixture", prods("GLS24", "HLH5", no=["PHA9", "FSC3"])),
    ("products_using", "drill jig, which products need it", prods("GLS24", "HLH5", no=["PHA9", "FSC3"])),
    # loose_step
    ("loose_step", "gls24 when the leather gets stuck on the tip, what tool is that", {"all": ["glue applicator"]}),
    ("loose_step", "pha9 the bit where the pin ends get hammered over - which step no.?", {"pattern": r"\b3\b"}),
    ("loose_step", "hlh5 when the pin gets pushed thru the knuckle, what part no. goes in", {"ids": ["p12433"]}),
    ("loose_step", "fsc3 snapping the damper onto the arm, how long is that step", {"pattern": r"\b60\b|\b1 ?min"}),
    ("loose_step", "pha9 where the hinge gets screwed onto the case rail - tool?", {"all": ["torque screwdriver"]}),
    ("loose_step", "on fsc3 what's the step called where we time the fallboard dropping shut",
     {"all": ["Closing speed test"]}),
    # part_ref
    ("part_ref", "whats p12429 for", {"all": ["hinge pin"]}),
    ("part_ref", "how many p12424 go into one PHA9 all up", {"pattern": r"\b12\b"}),
    ("part_ref", "p12432 qty on fsc3?", {"pattern": r"\b2\b"}),
    ("part_ref", "which step is p12438 used in", {"all": ["Crimp end cap"]}),
    ("part_ref", "p12422 - what is it", {"all": ["leather pad"]}),
    # refuse
    ("refuse", "what torque do the screws on gls24 get tightened to?", {"refuse": True}),
    ("refuse", "how long does one HLH5 take to build", {"refuse": True}),
    ("refuse", "whats the unit cost of a pha9", {"refuse": True}),
    ("refuse", "who's the supplier for the felt washers on hlh5", {"refuse": True}),
    ("refuse", "fsc3 closing test - how many secs is the fallboard supposed to take to shut?", {"refuse": True}),
    ("refuse", "how many GLS24s can we get out per shift", {"refuse": True}),
    ("refuse", "what brand of glue for the leather pad on gls24", {"refuse": True}),
    ("refuse", "pha9 lid gap check, what's the gap tolerance", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, e in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
    print(len(Q), "questions")
