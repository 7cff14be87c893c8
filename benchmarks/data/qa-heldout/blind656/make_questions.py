"""Write questions.jsonl of the blind656 held-out set (run from this folder).

Expectations follow docs/ as `kb show <ID> --json` stores them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

# products by ID or kind, whole word (IBH9's kind is a tail of BIH5's, so IBH9 by ID only)
GBV4 = r"(\bGBV4\b|griddle burner valve)"
SMV3 = r"(\bSMV3\b|smoker box burner valve)"
IBH9 = r"\bIBH9\b"
BIH5 = r"(\bBIH5\b|battery igniter button housing)"


def both(*pats: str) -> str:
    return "".join(f"(?=[\\s\\S]*{p})" for p in pats)


Q = [
    # first_last
    ("first_last", "What's the very first thing done on GBV4?", {"all": ["Clamp valve body"]}),
    ("first_last", "Where does the SMV3 routing end, what's the last op?", {"all": ["Leak test"]}),
    ("first_last", "New operator on IBH9 - which operation does she start with?", {"all": ["Seat housing shell"]}),
    ("first_last", "last job on the BIH5 before it goes in the box?", {"all": ["Spark test"]}),
    ("first_last", "The griddle burner valve: what do we finish it with?", {"all": ["Leak test"]}),
    ("first_last", "BIH5 first step please", {"all": ["Place battery housing"]}),
    # product_tools
    ("product_tools", "Setting up a bench for GBV4. Which tools do I need there?",
     {"all": ["valve fixture", "grease brush", "spring hook", "torque screwdriver", "knob press", "leak tester"]}),
    ("product_tools", "list all tools for the smoker box burner valve SMV3",
     {"all": ["valve fixture", "O-ring cone", "arbor press", "torque screwdriver", "open-end wrench",
              "knob press", "leak tester"]}),
    ("product_tools", "What tooling has to be at the IBH9 station?",
     {"all": ["housing nest", "insertion pliers", "spring hook", "wire tweezers", "snap press", "bezel wrench",
              "spark gap gauge"]}),
    ("product_tools", "We're moving the BIH5 line to cell 3 - what tools have to come along?",
     {"all": ["housing nest", "contact pliers", "spring hook", "snap press", "torque screwdriver",
              "spark gap gauge"]}),
    ("product_tools", "does the BIH5 need a torque screwdriver at all?", {"yes": True}),
    # product_parts
    ("product_parts", "Kitting GBV4: which part numbers go into one valve?",
     {"ids": ["p16280", "p16281", "p16282", "p16283", "p16284", "p16285", "p16286"]}),
    ("product_parts", "What parts does SMV3 consume?",
     {"ids": ["p16283", "p16285", "p16286", "p16287", "p16288", "p16289", "p16290", "p16291"]}),
    ("product_parts", "give me the bill of parts for the IBH9 housing",
     {"ids": ["p16292", "p16293", "p16294", "p16295", "p16296", "p16297"]}),
    ("product_parts", "Which components do I have to stock for BIH5?",
     {"ids": ["p16285", "p16294", "p16296", "p16298", "p16299"]}),
    # before_after
    ("before_after", "Bonnet station on GBV4 is waiting. What has to be finished directly before the bonnet goes on?",
     {"all": ["return spring", "orifice"], "none": ["Leak test", "Press control knob"]}),
    ("before_after", "On SMV3, everything that has to be done before the control knob can be pressed on?",
     {"all": ["Clamp valve body", "O-ring", "Insert valve stem", "orifice", "bonnet"],
      "none": ["thermocouple", "Leak test"]}),
    ("before_after", "SMV3 op 50 just finished. Which operations can start now?",
     {"all": ["thermocouple", "control knob"], "none": ["Install orifice", "Insert valve stem"]}),
    ("before_after", "IBH9: piezo elements are late. Can we route the ground wire before the piezo goes in?",
     {"yes": True}),
    ("before_after", "what all must be done on IBH9 before the bezel ring is put on?",
     {"all": ["housing shell", "piezo", "button spring", "ground wire", "push button"], "none": ["Spark test"]}),
    ("before_after", "After fitting the button spring on BIH5, what's next?",
     {"all": ["Snap push button"], "none": ["Insert battery contact"]}),
    ("before_after", "orifice is screwed in on the GBV4 - which step follows?",
     {"all": ["Mount valve bonnet"], "none": ["Insert valve plug"]}),
    ("before_after", "Before the ground screw goes into BIH5, which steps have to be complete?",
     {"all": ["battery housing", "battery contact", "button spring", "push button"], "none": ["Spark test"]}),
    # times
    ("times", "How long does step 4 of GBV4 take?", {"pattern": r"(\b60\b|\b1 min)"}),
    ("times", "What's the total assembly time for one GBV4?", {"pattern": r"(\b335\b|5 min\w* 35)"}),
    ("times", "the leak test on the smoker box valve, how long is it?", {"pattern": r"(\b90\b|1\.5 min)"}),
    ("times", "Add up all the step times of SMV3 for me", {"pattern": r"(\b325\b|5 min\w* 25)"}),
    ("times", "SMV3 op 20, standard time?", {"pattern": r"\b35\b"}),
    ("times", "How much time does a whole BIH5 take to build?", {"pattern": r"(\b165\b|2 min\w* 45)"}),
    ("times", "How long do they spend sparking the BIH5 at the end?", {"pattern": r"(\b60\b|\b1 min)"}),
    # counts
    ("counts", "how many operations are in the SMV3 routing?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many different tools does IBH9 use?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Screws are running low. How many M4 screws does one GBV4 take?", {"pattern": r"\b2\b|\btwo\b"}),
    ("counts", "Number of steps to build a BIH5?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how many parts go into one BIH5?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many distinct tools for the griddle burner valve GBV4?", {"pattern": r"\b6\b|\bsix\b"}),
    # products_using
    ("products_using", "Our spring hook broke. Which products can't we build without it?",
     {"pattern": both(GBV4, IBH9, BIH5), "none": ["SMV3"]}),
    ("products_using", "The torque screwdriver is going out for calibration. What products use it?",
     {"pattern": both(GBV4, SMV3, BIH5), "none": ["IBH9"]}),
    ("products_using", "Which products go through the leak tester?",
     {"pattern": both(GBV4, SMV3), "none": ["IBH9", "BIH5"]}),
    ("products_using", "which products is the button spring p16294 used in?",
     {"pattern": both(IBH9, BIH5), "none": ["GBV4", "SMV3"]}),
    ("products_using", "If we run out of p16285, which products stop?",
     {"pattern": both(GBV4, SMV3, BIH5), "none": ["IBH9"]}),
    ("products_using", "Where is the spark gap gauge needed?",
     {"pattern": both(IBH9, BIH5), "none": ["GBV4", "SMV3"]}),
    # loose_step
    ("loose_step", "On SMV3, what do we use to roll the rings onto the stem?", {"all": ["O-ring cone"]}),
    ("loose_step", "GBV4, the plug that gets greased and pushed in - what's its part number?", {"ids": ["p16281"]}),
    ("loose_step", "how long does hooking up the thermocouple take on the smoker box valve?",
     {"pattern": r"\b50\b"}),
    ("loose_step", "IBH9: what tool is used for clipping the ground lead into the channel?",
     {"all": ["wire tweezers"]}),
    ("loose_step", "What tool presses the contact into the slot on BIH5?", {"all": ["contact pliers"]}),
    ("loose_step", "On GBV4, what is the step called where the spring gets hooked into the body slot?",
     {"all": ["Fit return spring"]}),
    # part_ref
    ("part_ref", "what is p16289?", {"all": ["valve stem"]}),
    ("part_ref", "How many p16288 per SMV3?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "Where does p16293 go in?", {"all": ["piezo"], "pattern": IBH9}),
    ("part_ref", "p16299 - what is that part for?", {"all": ["battery contact"]}),
    ("part_ref", "At which GBV4 step is p16284 fitted?", {"all": ["Mount valve bonnet"]}),
    # refuse
    ("refuse", "How long does the bezel ring step take on IBH9?", {"refuse": True}),
    ("refuse", "What torque do we set for the bonnet screws on GBV4?", {"refuse": True}),
    ("refuse", "What test pressure does the SMV3 leak test use?", {"refuse": True}),
    ("refuse", "Who supplies the piezo elements for IBH9?", {"refuse": True}),
    ("refuse", "What gap should the spark gauge be set to for BIH5?", {"refuse": True}),
    ("refuse", "How many griddle valves is the GBV4 line supposed to make per shift?", {"refuse": True}),
    ("refuse", "What's the first operation on the infrared side burner IRB7?", {"refuse": True}),
    ("refuse", "What colour is the control knob on the SMV3?", {"refuse": True}),
]


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
