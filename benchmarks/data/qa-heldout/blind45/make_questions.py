"""Write questions.jsonl of the blind45 held-out set (run from this folder).

Expectations follow docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*ids):
    """Whole-word match of every product ID anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = [
    # first_last
    ("first_last", "first op on tbu3?", {"all": ["Mount housing"]}),
    ("first_last", "tbu3 whats the last thing done", {"all": ["Stroke test"]}),
    ("first_last", "spa7 - which op starts it off", {"all": ["Load actuator body"]}),
    ("first_last", "final operation spa7 actuator", {"all": ["Leak test"]}),
    ("first_last", "dpv9 dump valve where do we begin", {"all": ["Clamp valve body"]}),
    ("first_last", "what op closes out the dpv9 build", {"all": ["Function test"]}),
    # product_tools
    ("product_tools", "list all tl needed for tbu3",
     {"all": ["assembly fixture", "piston press", "spring compressor", "torque wrench", "pin punch", "stroke gauge"]}),
    ("product_tools", "spring brake actuator spa7 tooling, every tool pls",
     {"all": ["assembly fixture", "grease gun", "spring compressor", "piston press", "torque wrench",
              "boot pliers", "leak test rig"]}),
    ("product_tools", "which tools do i need at the stn for dpv9",
     {"all": ["bench vice", "seating tool", "O-ring pick", "coil fitting jig", "torque wrench",
              "leak test rig", "WSP test unit"]}),
    ("product_tools", "tool for op 50 on spa7?", {"all": ["torque wrench"], "none": ["boot pliers"]}),
    ("product_tools", "tbu3 step 5 what tool", {"all": ["pin punch"], "none": ["torque wrench"]}),
    # product_parts
    ("product_parts", "all part numbers in tbu3",
     {"ids": ["p5001", "p5002", "p5003", "p5004", "p5005", "p5008", "p5009", "p5010", "p5011"]}),
    ("product_parts", "bill of parts spa7",
     {"ids": ["p5021", "p5022", "p5023", "p5007", "p5024", "p5025", "p5026", "p5005", "p5027"]}),
    ("product_parts", "what parts go in to the dpv9 valve",
     {"ids": ["p5041", "p5042", "p5007", "p5043", "p5044", "p5045", "p5046"]}),
    ("product_parts", "parts used at op 50 of spa7", {"ids": ["p5024", "p5025", "p5026"]}),
    # before_after
    ("before_after", "tbu3 step 6, what has to be done right before it",
     {"all": ["Fit return spring", "Mount brake block holder"], "none": ["Stroke test"]}),
    ("before_after", "tbu3 after piston is in whats next",
     {"all": ["Fit return spring"], "none": ["Install adjuster spindle", "Mount brake block holder", "Mount housing"]}),
    ("before_after", "everything that must be finished before the block holder gets mounted on tbu3",
     {"all": ["Mount housing", "Install adjuster spindle"], "none": ["Insert piston", "Fit return spring",
                                                                     "Bolt cylinder cover"]}),
    ("before_after", "spa7 which ops must be complete b4 closing the end cap",
     {"all": ["Fit spring piston", "Assemble release mechanism"], "none": ["Fit dust boot", "Leak test"]}),
    ("before_after", "spa7 right after loading the body, what can follow",
     {"all": ["Grease body bore", "Assemble release mechanism"], "none": ["Insert parking spring", "Leak test"]}),
    ("before_after", "on spa7 does the parking spring have to go in before the release mechanism is assembled",
     {"yes": False}),
    ("before_after", "dpv9 what op comes directly before screwing the cover on",
     {"all": ["Mount solenoid coils"], "none": ["Connect plug", "Leak test"]}),
    # times
    ("times", "how long is step 4 on tbu3", {"pattern": r"\b120\b|\b2 min"}),
    ("times", "tbu3 total time all steps", {"pattern": r"\b585\b|\b9\.75 min|\b9 min 45"}),
    ("times", "cycle time for bolting the cyl cover tbu3", {"pattern": r"\b90\b|\b1\.5 min"}),
    ("times", "tbu3 stroke test duration?", {"pattern": r"\b180\b|\b3 min"}),
    ("times", "spa7 op 30 time", {"pattern": r"\b70\b"}),
    ("times", "spa7 how many secs for the whole actuator", {"pattern": r"\b390\b|\b6\.5 min"}),
    ("times", "how long does the leak tst take on the spring brake actuator", {"pattern": r"\b90\b|\b1\.5 min"}),
    # counts
    ("counts", "how many steps tbu3", {"pattern": r"\b7\b"}),
    ("counts", "no. of ops in spa7 routing", {"pattern": r"\b8\b"}),
    ("counts", "dpv9 step count?", {"pattern": r"\b8\b"}),
    ("counts", "how many diffrent tools on tbu3", {"pattern": r"\b6\b"}),
    ("counts", "number of distinct tools for spa7", {"pattern": r"\b7\b"}),
    ("counts", "how many different part numbers does dpv9 have", {"pattern": r"\b7\b"}),
    # products_using
    ("products_using", "which products use the torque wrench", {"pattern": both("tbu3", "spa7", "dpv9")}),
    ("products_using", "where else is the spring compressor used, what products",
     {"pattern": both("tbu3", "spa7"), "none": ["dpv9"]}),
    ("products_using", "leak test rig - which products need it", {"pattern": both("spa7", "dpv9"), "none": ["tbu3"]}),
    ("products_using", "what products take p5005", {"pattern": both("tbu3", "spa7"), "none": ["dpv9"]}),
    ("products_using", "p5007 o-ring shows up in which products", {"pattern": both("spa7", "dpv9"), "none": ["tbu3"]}),
    ("products_using", "which products need the piston press", {"pattern": both("tbu3", "spa7"), "none": ["dpv9"]}),
    # loose_step
    ("loose_step", "tbu3 the bit where the piston and seal get pushed into the bore, which step",
     {"all": ["Insert piston"]}),
    ("loose_step", "dpv9 which step is rolling the oring into the cover groove", {"all": ["Fit O-ring"]}),
    ("loose_step", "spa7 the greasing of the bore, what tool", {"all": ["grease gun"]}),
    ("loose_step", "spa7 how long to pull the boot over the push rod", {"pattern": r"\b30\b"}),
    ("loose_step", "dpv9 clipping the connector on the coil pins is which step no", {"pattern": r"\b6\b|connect plug"}),
    ("loose_step", "tbu3 where the spindle gets screwd into the housing nose - tool?", {"all": ["torque wrench"]}),
    # part_ref
    ("part_ref", "what is p5045 for", {"all": ["cover screw"]}),
    ("part_ref", "qty of p5005 on tbu3", {"pattern": r"\b4\b"}),
    ("part_ref", "p5022 what part is that", {"all": ["parking spring"]}),
    ("part_ref", "how many p5043 go in dpv9", {"pattern": r"\b2\b"}),
    ("part_ref", "which op fits p5010", {"all": ["Mount brake block holder"]}),
    # refuse
    ("refuse", "how long does the dpv9 leak test take", {"refuse": True}),
    ("refuse", "total assembly time dpv9", {"refuse": True}),
    ("refuse", "torque spec for the cyl cover bolts on tbu3", {"refuse": True}),
    ("refuse", "who supplies the parking spring for spa7", {"refuse": True}),
    ("refuse", "what test pressure on the spa7 leak test", {"refuse": True}),
    ("refuse", "brake block material for tbu3?", {"refuse": True}),
    ("refuse", "unit cost of a spa7 actuator", {"refuse": True}),
    ("refuse", "which shift builds the dpv9 valves", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
