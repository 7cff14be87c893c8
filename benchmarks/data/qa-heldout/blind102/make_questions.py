"""Write questions.jsonl of the blind102 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

DLC4_TOOLS = ["pinning fixture", "plug follower", "pin tweezers", "arbor press", "circlip pliers", "test key"]
KDB7_TOOLS = ["assembly nest", "spring hook", "torque driver", "arbor press", "connector pliers",
              "polarity checker", "lock tester"]
MTL3_TOOLS = ["case fixture", "spring hook", "lever gauge", "torque driver", "test key"]
SDH5_TOOLS = ["hinge fixture", "arbor press", "bearing tweezers", "pin punch", "torque driver", "feeler gauge"]

DLC4_PARTS = [f"p88{n:02d}" for n in range(1, 10)]
KDB7_PARTS = [f"p88{n}" for n in range(20, 30)]
MTL3_PARTS = [f"p88{n}" for n in range(60, 69)] + ["p8824", "p8847"]
SDH5_PARTS = [f"p88{n}" for n in range(40, 48)] + ["p8806"]

Q = [
    # first_last
    ("first_last", "DLC4 - first op?", {"all": ["Fix cylinder body"]}),
    ("first_last", "What's the very last thing done when building the keypad deadbolt?",
     {"all": ["Function test"], "none": ["Key function test"]}),
    ("first_last", "how does the MTL3 routing finish", {"all": ["Key and handle test"]}),
    ("first_last", "Which operation starts off the safe door hinge?", {"all": ["Clamp frame leaf"]}),
    ("first_last", "final step sdh5", {"all": ["Swing check"]}),
    ("first_last", "kdb7 opening operation", {"all": ["Load bolt housing"]}),
    # product_tools
    ("product_tools", "list tools for DLC4", {"all": DLC4_TOOLS, "none": ["torque driver"]}),
    ("product_tools", "What tooling do I have to put at the station that builds the mortise lock?",
     {"all": MTL3_TOOLS, "none": ["arbor press"]}),
    ("product_tools", "KDB7: tools", {"all": KDB7_TOOLS, "none": ["pin tweezers"]}),
    ("product_tools", "Which tools does the safe hinge SDH5 call for?", {"all": SDH5_TOOLS, "none": ["spring hook"]}),
    ("product_tools", "do I need a torque driver anywhere on the DLC4 cylinder?", {"yes": False}),
    # product_parts
    ("product_parts", "DLC4 parts", {"ids": DLC4_PARTS}),
    ("product_parts", "Give me the bill of materials for the mortise lock.", {"ids": MTL3_PARTS}),
    ("product_parts", "what goes into a KDB7, part numbers please", {"ids": KDB7_PARTS}),
    ("product_parts", "parts list, safe door hinge", {"ids": SDH5_PARTS}),
    # before_after
    ("before_after", "Which steps feed directly into closing the pin chambers on DLC4?",
     {"all": ["Press anti-drill pins", "Load driver pins and springs"], "none": ["Mount cam", "Key function test"]}),
    ("before_after", "KDB7 op after the return spring is hooked",
     {"all": ["Press drive cam"], "none": ["Mount keypad board", "Connect harness", "Function test"]}),
    ("before_after", "DLC4: does pressing the anti-drill pins depend on the plug being inserted?", {"yes": False}),
    ("before_after", "SDH5 - what comes right after the leaves are joined?",
     {"all": ["Fit grease nipple", "Secure pin cap"], "none": ["Swing check", "Clamp frame leaf"]}),
    ("before_after", "Everything that has to be done before the swing check on the safe door hinge?",
     {"all": ["Clamp frame leaf", "Press bronze bushing", "Seat thrust bearing", "Press security pins",
              "Join the leaves", "Fit grease nipple", "Secure pin cap"]}),
    ("before_after", "mortise lock: step right before the case gets closed",
     {"all": ["Place throw bolt"], "none": ["Fit forend", "Key and handle test"]}),
    ("before_after", "On KDB7, has op 40 got to be done before the batteries go in?", {"yes": True}),
    # times
    ("times", "time of op 40 on KDB7", {"pattern": r"\b90\b|1\.5 ?min"}),
    ("times", "How long does it take to load the driver pins and springs in DLC4?",
     {"pattern": r"\b120\b|\b2 ?min"}),
    ("times", "DLC4 total assembly time", {"pattern": r"\b440\b|7 ?min(utes)?,? (and )?20"}),
    ("times", "what's the full cycle time of the keypad deadbolt, all ops added up?",
     {"pattern": r"\b540\b|\b9 ?min"}),
    ("times", "seconds needed to fit the forend on MTL3", {"pattern": r"\b35\b"}),
    ("times", "Total time for the mortise lock?", {"pattern": r"\b460\b|7 ?min(utes)?,? (and )?40"}),
    ("times", "How long is the third step of KDB7?", {"pattern": r"\b30(\.0)? ?s(ec|econds)?\b|0\.5 ?min"}),
    # counts
    ("counts", "How many steps in DLC4?", {"pattern": r"\b(8|eight)\b"}),
    ("counts", "number of operations on the keypad deadbolt", {"pattern": r"\b(9|nine)\b"}),
    ("counts", "How many different part numbers does MTL3 use?", {"pattern": r"\b(11|eleven)\b"}),
    ("counts", "how many key pins go in the DLC4 plug", {"pattern": r"\b(5|five)\b"}),
    ("counts", "KDB7: M3 screws needed in total?", {"pattern": r"\b(6|six)\b"}),
    ("counts", "How many tools does the SDH5 hinge need altogether?", {"pattern": r"\b(6|six)\b"}),
    # products_using
    ("products_using", "Which products use the torque driver?", {"all": ["KDB7", "MTL3", "SDH5"], "none": ["DLC4"]}),
    ("products_using", "where is the arbor press used", {"all": ["DLC4", "KDB7", "SDH5"], "none": ["MTL3"]}),
    ("products_using", "products that need a spring hook", {"all": ["KDB7", "MTL3"], "none": ["DLC4", "SDH5"]}),
    ("products_using", "Which assemblies take the M3 screws p8824?", {"all": ["KDB7", "MTL3"], "none": ["DLC4", "SDH5"]}),
    ("products_using", "what do we build with the hardened steel pins?", {"all": ["DLC4", "SDH5"], "none": ["KDB7", "MTL3"]}),
    ("products_using", "test key - which products?", {"all": ["DLC4", "MTL3"], "none": ["KDB7", "SDH5"]}),
    # loose_step
    ("loose_step", "DLC4: the step where the little springs go in", {"all": ["Load driver pins and springs"]}),
    ("loose_step", "on the keypad deadbolt, which op plugs the wires in?", {"all": ["Connect harness"]}),
    ("loose_step", "the bit on SDH5 where the dog bolts get pressed into the door leaf", {"all": ["Press security pins"]}),
    ("loose_step", "MTL3 step where the cover gets screwed on", {"all": ["Close case"], "none": ["Fit forend"]}),
    ("loose_step", "Which KDB7 operation bolts the motor down?", {"all": ["Mount geared motor"]}),
    ("loose_step", "when does the circlip go on in the cylinder DLC4?", {"pattern": r"Mount cam|\bstep 7\b"}),
    # part_ref
    ("part_ref", "what is p8865 for", {"all": ["lever"]}),
    ("part_ref", "how many of part p8803 does DLC4 take?", {"pattern": r"\b(5|five)\b"}),
    ("part_ref", "p8829?", {"all": ["front cover"]}),
    ("part_ref", "Which step of SDH5 uses p8844?", {"all": ["Join the leaves"]}),
    ("part_ref", "part p8847: what is it and where does it go", {"all": ["M4 screw", "SDH5", "MTL3"]}),
    # refuse
    ("refuse", "How long does the swing check take on SDH5?", {"refuse": True}),
    ("refuse", "total assembly time of the safe door hinge", {"refuse": True}),
    ("refuse", "What torque do the KDB7 motor screws get?", {"refuse": True}),
    ("refuse", "unit cost of the keypad board?", {"refuse": True}),
    ("refuse", "What material is the DLC4 cam made of?", {"refuse": True}),
    ("refuse", "How many DLC4 cylinders come off the line per shift?", {"refuse": True}),
    ("refuse", "Which grease goes on the SDH5 bearing surfaces?", {"refuse": True}),
    ("refuse", "list the steps of the rim lock RML2", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, exp in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": exp}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
