"""Write questions.jsonl of the blind496 held-out set (run from this folder).

Facts are those of docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(yes, no=()):
    """Whole-word product IDs that must all appear, and ones that must not."""
    pat = "".join(rf"(?=[\s\S]*\b{p}\b)" for p in yes)
    e = {"pattern": pat}
    if no:
        e["none"] = list(no)
    return e


WGN47_TOOLS = ["soft-jaw vise", "seal installation cone", "wiper press", "O-ring pick", "band applicator",
               "grease brush", "plug gauge"]
RSP29_TOOLS = ["assembly nest", "seal installation cone", "sizing mandrel", "O-ring pick", "wiper press",
               "clip pliers", "label printer"]
SGN63_TOOLS = ["air gun", "seal installation cone", "pin punch", "torque wrench", "hook spanner", "paint marker"]
SRN52_TOOLS = ["soft-jaw vise", "O-ring pick", "wiper press", "snap ring pliers", "leak test rig", "paint marker"]

Q = [
    # first_last
    ("first_last", "What's the very first thing done on WGN47?", {"all": ["Clamp gland nut"]}),
    ("first_last", "Which operation closes out the RSP29 routing?", {"all": ["Bag and label"]}),
    ("first_last", "On the split gland nut SGN63, what do you start with?", {"all": ["Clean halves"]}),
    ("first_last", "last step for SGN63?", {"all": ["Mark position"]}),
    ("first_last", "How does the SRN52 work instruction finish - what's the final operation?",
     {"all": ["Paint torque stripe"]}),
    ("first_last", "What op opens the rod seal pack routing?", {"all": ["Load seal carrier"]}),
    # product_tools
    ("product_tools", "Which tools do I need to stage for the whole WGN47 job?", {"all": WGN47_TOOLS}),
    ("product_tools", "List the tooling used across the RSP29 routing.", {"all": RSP29_TOOLS}),
    ("product_tools", "what tools are called for in the SGN63 instruction", {"all": SGN63_TOOLS}),
    ("product_tools", "Tools for the seal retainer nut SRN52, all of them please.", {"all": SRN52_TOOLS}),
    ("product_tools", "Is a torque wrench needed anywhere on SRN52?", {"yes": False}),
    # product_parts
    ("product_parts", "Give me the full parts list for WGN47 with part numbers.",
     {"ids": ["p13620", "p13621", "p13622", "p13623", "p13624", "p13625"]}),
    ("product_parts", "What parts go into RSP29?",
     {"ids": ["p13626", "p13627", "p13628", "p13629", "p13622", "p13630", "p13631", "p13632"]}),
    ("product_parts", "Which part numbers does the split gland nut SGN63 consume?",
     {"ids": ["p13633", "p13621", "p13634", "p13635", "p13636"]}),
    ("product_parts", "bill of materials for SRN52?", {"ids": ["p13637", "p13623", "p13638", "p13639"]}),
    # before_after
    ("before_after", "On WGN47, what has to be finished before the seal lips can be greased?",
     {"all": ["Press wiper seal", "Fit guide bands"], "none": ["Gauge rod bore"]}),
    ("before_after", "What comes straight after op 10 on RSP29?",
     {"all": ["Insert step seal", "Insert buffer ring"], "none": ["Fit retaining clips", "Bag and label"]}),
    ("before_after", "Which step follows the leak test on SRN52?",
     {"all": ["Paint torque stripe"], "none": ["Clamp retainer nut", "Set snap ring"]}),
    ("before_after", "SGN63: what's the step right after Join halves?",
     {"all": ["Insert clamp screws"], "none": ["Clean halves", "Fit rod seal", "Mark position"]}),
    ("before_after", "Before the bore gets gauged on WGN47, which steps all need to be done?",
     {"all": ["Clamp gland nut", "Insert rod seal", "Press wiper seal", "Fit outer O-ring", "Fit guide bands",
              "Grease seal lips"]}),
    ("before_after", "On SRN52, does the face O-ring have to go in before the snap ring is set?", {"yes": False}),
    ("before_after", "For RSP29, what must be done before the wiper seal can be fitted?",
     {"all": ["Insert buffer ring"], "none": ["Insert step seal", "Size step seal", "Bag and label"]}),
    # times
    ("times", "How long is step 3 on WGN47?", {"pattern": r"\b60\b|\b1(\.0)? ?min"}),
    ("times", "total assembly time for WGN47?", {"pattern": r"\b340\b|5 ?min(utes)? (and )?40"}),
    ("times", "How much time does the pressure test for leaks take on SRN52?",
     {"pattern": r"\b180\b|\b3(\.0)? ?min"}),
    ("times", "What's the time allowed for putting the PTFE step seal in on RSP29?", {"pattern": r"\b50\b"}),
    ("times", "Add up all the op times on RSP29 for me.", {"pattern": r"\b235\b"}),
    ("times", "SRN52 cycle time overall?", {"pattern": r"\b420\b|\b7(\.0)? ?min"}),
    ("times", "How many seconds does op 60 take on the rod seal pack?", {"pattern": r"\b45\b"}),
    # counts
    ("counts", "How many steps are in the WGN47 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many operations has SRN52 got", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different parts are used on RSP29?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many distinct tools does SGN63 need?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many socket head screws go into one SGN63?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "Number of retaining clips on the RSP29 seal pack?", {"pattern": r"\b3\b|\bthree\b"}),
    # products_using
    ("products_using", "Which products use the seal installation cone?", prods(["WGN47", "RSP29", "SGN63"], ["SRN52"])),
    ("products_using", "Where is the wiper press used - which products?", prods(["WGN47", "RSP29", "SRN52"], ["SGN63"])),
    ("products_using", "Which products need the soft-jaw vise?", prods(["WGN47", "SRN52"], ["RSP29", "SGN63"])),
    ("products_using", "Which assemblies use part p13622?", prods(["WGN47", "RSP29"], ["SGN63", "SRN52"])),
    ("products_using", "What products is O-ring p13623 fitted to?", prods(["WGN47", "SRN52"], ["RSP29", "SGN63"])),
    ("products_using", "which products call for a paint marker", prods(["SGN63", "SRN52"], ["WGN47", "RSP29"])),
    # loose_step
    ("loose_step", "On WGN47, which step is the one where the wiper gets pushed into the counterbore?",
     {"all": ["Press wiper seal"]}),
    ("loose_step", "RSP29 - which op is where they bring the PTFE seal back to size after fitting it?",
     {"all": ["Size step seal"]}),
    ("loose_step", "In SGN63, which step has the two halves closed up around the rod?", {"all": ["Join halves"]}),
    ("loose_step", "SRN52: which operation is the pressure check for leakage?", {"all": ["Leak test"]}),
    ("loose_step", "The bit on RSP29 where the pack gets bagged up - what op number is that?",
     {"pattern": r"\b70\b|\bstep 7\b"}),
    ("loose_step", "On the wiper gland nut, which step lays the bands into the bore?", {"all": ["Fit guide bands"]}),
    # part_ref
    ("part_ref", "What is p13625 used for?", {"all": ["Fit guide bands"]}),
    ("part_ref", "How many of p13630 does the RSP29 routing use?", {"pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "What's part p13621 and which products does it go into?", {"all": ["rod seal"], **prods(["WGN47", "SGN63"], ["RSP29", "SRN52"])}),
    ("part_ref", "Which step of SRN52 uses p13639?", {"all": ["Set snap ring"]}),
    ("part_ref", "how many of part p13634 are needed?", {"pattern": r"\b2\b|\btwo\b"}),
    # refuse
    ("refuse", "What's the torque value for the lock ring on SGN63?", {"refuse": True}),
    ("refuse", "How long does tightening the lock ring take on SGN63?", {"refuse": True}),
    ("refuse", "What is the total assembly time for the split gland nut?", {"refuse": True}),
    ("refuse", "What test pressure is used for the SRN52 leak test?", {"refuse": True}),
    ("refuse", "Who supplies the wiper seal used on RSP29?", {"refuse": True}),
    ("refuse", "What does one RSP29 kit label cost?", {"refuse": True}),
    ("refuse", "How many operators work the WGN47 line?", {"refuse": True}),
    ("refuse", "What's the shelf life of the U-cup rod seal?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, e in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
