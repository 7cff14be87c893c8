"""Write questions.jsonl of the blind180 held-out set (run from this folder). Expectations follow docs/."""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

Q = [
    # first_last
    ("first_last", "What's the very first thing done when building the FZL27 latch?", {"all": ["Mount latch housing"]}),
    ("first_last", "Which operation closes out the stem clamp SKC51?", {"all": ["Clamp slip test"]}),
    ("first_last", "kst44 - where does the operator start?", {"all": ["Clamp stand bracket"]}),
    ("first_last", "What is the last job on the kickstand KST44 before it leaves the station?", {"all": ["Swing test"]}),
    ("first_last", "First op on the thumb throttle THL63?", {"all": ["Mount throttle housing"]}),
    ("first_last", "What does the THL63 throttle finish with?", {"all": ["Signal test"]}),
    # product_tools
    ("product_tools", "What tools does the operator handle on FZL27?",
     {"all": ["folding fixture", "arbor press", "soft-jaw pliers", "spring hook", "torque driver", "fold cycle tester"]}),
    ("product_tools", "List every tool needed for the stem clamp SKC51.",
     {"all": ["clamp fixture", "rubber mallet", "sleeve mandrel", "torque driver", "heat gun", "paint marker",
              "slip test rig"]}),
    ("product_tools", "Which tools come into play on the kickstand KST44?",
     {"all": ["bench vise", "arbor press", "torque driver", "spring hook", "rubber mallet", "detent force gauge"]}),
    ("product_tools", "what equipment is used across the THL63 routing",
     {"all": ["throttle nest", "ESD tweezers", "arbor press", "spring hook", "torque driver", "heat gun",
              "throttle tester"]}),
    ("product_tools", "Does the kickstand KST44 need a heat gun anywhere?", {"yes": False}),
    # product_parts
    ("product_parts", "Which parts go into the FZL27 folding latch?",
     {"ids": ["p6340", "p6341", "p6342", "p6343", "p6344", "p6345", "p6346"]}),
    ("product_parts", "Give me the full parts list for SKC51.",
     {"ids": ["p6350", "p6351", "p6352", "p6345", "p6353", "p6354"]}),
    ("product_parts", "What parts are fitted on the kickstand KST44?",
     {"ids": ["p6360", "p6361", "p6362", "p6363", "p6364", "p6365"]}),
    ("product_parts", "Which components does the THL63 thumb throttle consume?",
     {"ids": ["p6370", "p6371", "p6372", "p6373", "p6343", "p6374", "p6375", "p6354"]}),
    # before_after
    ("before_after", "On FZL27, what must be finished right before the pivot pin gets driven in?",
     {"all": ["Insert latch hook", "Fit return spring"], "none": ["Mount lever cover", "Fold cycle test"]}),
    ("before_after", "Which steps can start immediately after step 1 of the FZL27 latch?",
     {"all": ["Press hinge bushing", "Fit return spring"],
      "none": ["Insert latch hook", "Drive pivot pin", "Mount lever cover"]}),
    ("before_after", "On SKC51, what needs to be done before the clamp screws are tightened?",
     {"all": ["Insert clamp wedge", "Fit shim sleeve"],
      "none": ["Shrink grip sleeve", "Mark screw heads", "Clamp slip test"]}),
    ("before_after", "Everything that has to be complete, directly or indirectly, before the slip test on the stem clamp can begin?",
     {"all": ["Place clamp body", "Insert clamp wedge", "Fit shim sleeve", "Tighten clamp screws",
              "Shrink grip sleeve", "Mark screw heads"]}),
    ("before_after", "Once the screws are tightened on the stem clamp SKC51, what comes next?",
     {"all": ["Shrink grip sleeve", "Mark screw heads"],
      "none": ["Place clamp body", "Insert clamp wedge", "Fit shim sleeve"]}),
    ("before_after", "On the kickstand KST44, what's done right after the pivot bushing is pressed in?",
     {"all": ["Attach stand leg"], "none": ["Clamp stand bracket"]}),
    ("before_after", "Before the cover can be closed on THL63, which steps have to be done?",
     {"all": ["Insert hall sensor", "Hook paddle spring"], "none": ["Seal cable exit", "Signal test"]}),
    # times
    ("times", "How long does pressing the hinge bushing take on FZL27?", {"pattern": r"\b40\b"}),
    ("times", "What's the total assembly time for the folding latch FZL27?", {"pattern": r"\b340\b"}),
    ("times", "time for step 5 on the stem clamp SKC51?", {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "How many seconds does the whole SKC51 take to build?", {"pattern": r"\b305\b"}),
    ("times", "How long is the heat gun step on the throttle THL63?", {"pattern": r"\b120\b|\b2(\.0)? ?min"}),
    ("times", "Total cycle time of THL63?", {"pattern": r"\b480\b|\b8(\.0)? ?min"}),
    ("times", "How long does the fold test on FZL27 run?", {"pattern": r"\b120\b|\b2(\.0)? ?min"}),
    # counts
    ("counts", "How many steps does FZL27 have?", {"pattern": r"\b7\b"}),
    ("counts", "How many operations are there on the kickstand KST44?", {"pattern": r"\b6\b"}),
    ("counts", "How many different parts go into the stem clamp SKC51?", {"pattern": r"\b6\b"}),
    ("counts", "How many M3 screws go into the THL63 cover?", {"pattern": r"\b3\b"}),
    ("counts", "How many distinct tools does the THL63 line need in total?", {"pattern": r"\b7\b"}),
    ("counts", "number of tools used on the KST44 kickstand", {"pattern": r"\b6\b"}),
    # products_using
    ("products_using", "Which products use a heat gun?",
     {"all": ["SKC51", "THL63"], "none": ["FZL27", "KST44"]}),
    ("products_using", "Where is the arbor press used - which products?",
     {"all": ["FZL27", "KST44", "THL63"], "none": ["SKC51"]}),
    ("products_using", "Which products need the torque driver?",
     {"all": ["FZL27", "SKC51", "KST44", "THL63"]}),
    ("products_using", "Which of our scooter assemblies call for the spring hook?",
     {"all": ["FZL27", "KST44", "THL63"], "none": ["SKC51"]}),
    ("products_using", "Which products is part p6345 used in?",
     {"all": ["FZL27", "SKC51"], "none": ["KST44", "THL63"]}),
    ("products_using", "What products have the return spring p6343 in them?",
     {"all": ["FZL27", "THL63"], "none": ["SKC51", "KST44"]}),
    # loose_step
    ("loose_step", "Which step uses the heat gun on the stem clamp?", {"all": ["Shrink grip sleeve"]}),
    ("loose_step", "On FZL27, which is the bit where the bronze bushing gets pressed in?", {"all": ["Press hinge bushing"]}),
    ("loose_step", "Which steps on FZL27 involve a press?",
     {"all": ["Press hinge bushing", "Drive pivot pin"], "none": ["Mount lever cover", "Fold cycle test"]}),
    ("loose_step", "On KST44, in which step does the rubber foot get pushed on, and with what tool?",
     {"all": ["Fit rubber foot", "rubber mallet"]}),
    ("loose_step", "Is there a test at the end of the stem clamp SKC51?", {"yes": True, "all": ["slip test"]}),
    ("loose_step", "On SKC51, which step is the one where witness marks get painted on the screws?",
     {"all": ["Mark screw heads"]}),
    # part_ref
    ("part_ref", "What is p6344 for?", {"all": ["pivot pin"]}),
    ("part_ref", "How many of p6375 are needed?", {"pattern": r"\b3\b"}),
    ("part_ref", "Which step fits part p6364?", {"all": ["Hook detent spring"]}),
    ("part_ref", "What is part p6354 and which products use it?", {"all": ["shrink sleeve", "SKC51", "THL63"]}),
    ("part_ref", "how many p6353 does the stem clamp take", {"pattern": r"\b2\b"}),
    # refuse
    ("refuse", "What torque are the clamp screws on SKC51 tightened to?", {"refuse": True}),
    ("refuse", "What temperature should the heat gun be set to on the THL63?", {"refuse": True}),
    ("refuse", "What PPE does the operator need on the folding latch FZL27?", {"refuse": True}),
    ("refuse", "What is the total assembly time of the kickstand KST44?", {"refuse": True}),
    ("refuse", "How much force does the arbor press apply on the kickstand?", {"refuse": True}),
    ("refuse", "What locking force must the FZL27 latch reach in the fold cycle test?", {"refuse": True}),
    ("refuse", "How many operators staff the stem clamp station?", {"refuse": True}),
    ("refuse", "What's the maximum rider weight the KST44 kickstand is rated for?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
