"""Write questions.jsonl of the blind533 held-out set (run from this folder).

Expectations follow docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

KBH26_TOOLS = ["arbor press", "blade fixture", "insert press", "riveting machine", "cap press", "balancing machine"]
DGH19_TOOLS = ["arbor press", "insert press", "blade fixture", "riveting machine", "cap press", "inspection lamp"]
LIX41_TOOLS = ["housing nest", "plunger insertion tool", "spring hook", "ESD tweezers", "soldering iron",
               "torque driver", "continuity tester"]
SLT62_TOOLS = ["assembly fixture", "lever pliers", "arbor press", "spring hook", "ESD tweezers", "torque driver",
               "continuity tester"]
KBH26_PARTS = ["p14220", "p14221", "p14222", "p14223", "p14224", "p14225", "p14226"]
DGH19_PARTS = ["p14235", "p14221", "p14224", "p14236", "p14225", "p14226"]
LIX41_PARTS = ["p14228", "p14229", "p14230", "p14231", "p14232", "p14233", "p14234"]
SLT62_PARTS = ["p14237", "p14238", "p14239", "p14230", "p14231", "p14227", "p14234"]

HUBS = ["KBH26", "DGH19"]
LIDS = ["LIX41", "SLT62"]

Q = [
    # first_last
    ("first_last", "What's the very first thing done when building KBH26?", {"all": ["Press hub bushing"]}),
    ("first_last", "Which operation closes out the KBH26 routing?", {"all": ["Balance check"]}),
    ("first_last", "Where does assembly of the dough blade hub DGH19 start?", {"all": ["Press hub bushing"]}),
    ("first_last", "last step on dgh19?", {"all": ["Final inspection"]}),
    ("first_last", "What op do we begin the LIX41 actuator with?", {"all": ["Load actuator housing"]}),
    ("first_last", "What's the final operation for the lid latch module SLT62?", {"all": ["Function check"]}),
    # product_tools
    ("product_tools", "Which tools do I need to build KBH26?", {"all": KBH26_TOOLS}),
    ("product_tools", "List the equipment used for the dough blade hub.", {"all": DGH19_TOOLS}),
    ("product_tools", "What tooling does LIX41 call for?", {"all": LIX41_TOOLS}),
    ("product_tools", "tools for SLT62 please", {"all": SLT62_TOOLS}),
    ("product_tools", "What do I need to have at the bench to put together a chopping blade hub?", {"all": KBH26_TOOLS}),
    # product_parts
    ("product_parts", "Which parts go into KBH26?", {"ids": KBH26_PARTS}),
    ("product_parts", "Give me the parts list for the dough blade hub.", {"ids": DGH19_PARTS}),
    ("product_parts", "What components is the LIX41 made of?", {"ids": LIX41_PARTS}),
    ("product_parts", "bill of materials for SLT62?", {"ids": SLT62_PARTS}),
    # before_after
    ("before_after", "Which steps feed directly into the riveting of the blades on KBH26?",
     {"all": ["Mount upper blade", "Fit drive insert"], "none": ["Fit hub cap", "Balance check"]}),
    ("before_after", "On KBH26, what can start right after the bushing has been pressed in?",
     {"all": ["Mount lower blade", "Fit drive insert"], "none": ["Mount upper blade", "Rivet blades", "Fit hub cap", "Balance check"]}),
    ("before_after", "Everything that has to be done before Close housing on LIX41, all the way back to the start?",
     {"all": ["Load actuator housing", "Insert plunger", "Fit return spring", "Insert microswitch", "Solder leads"],
      "none": ["Switching test"]}),
    ("before_after", "On LIX41, which step comes straight after soldering the leads?",
     {"all": ["Close housing"], "none": ["Insert plunger", "Fit return spring", "Insert microswitch"]}),
    ("before_after", "What needs to be done before the microswitch goes in on SLT62?",
     {"all": ["Mount latch frame"], "none": ["Insert latch lever", "Press pivot pin", "Fit return spring"]}),
    ("before_after", "For SLT62, which steps all have to be complete before the latch cover can be screwed on?",
     {"all": ["Mount latch frame", "Insert latch lever", "Press pivot pin", "Fit return spring", "Insert microswitch"],
      "none": ["Function check"]}),
    ("before_after", "What do we do on DGH19 once the blade has been riveted?",
     {"all": ["Fit hub cap"], "none": ["Mount dough blade", "Fit drive insert", "Press hub bushing"]}),
    # times
    ("times", "How long does step 5 on KBH26 take?", {"pattern": r"\b90\b|1\.5 ?min"}),
    ("times", "If I add up all the step times on KBH26, what do I get?", {"pattern": r"\b405\b|6\.75 ?min"}),
    ("times", "How much time is the soldering of the leads on LIX41 given?", {"pattern": r"\b45\b"}),
    ("times", "What's the total work content of LIX41 in seconds?", {"pattern": r"\b190\b"}),
    ("times", "How long is planned for riveting the blade on the dough blade hub?", {"pattern": r"\b75\b|1\.25 ?min"}),
    ("times", "What is the summed time of all DGH19 operations?", {"pattern": r"\b255\b|4\.25 ?min"}),
    ("times", "time allowed for the balance check on KBH26?", {"pattern": r"\b120\b|\b2 ?min"}),
    # counts
    ("counts", "How many steps are in the KBH26 routing?", {"pattern": r"\b(7|seven)\b"}),
    ("counts", "How many operations does DGH19 have?", {"pattern": r"\b(6|six)\b"}),
    ("counts", "How many different tools does LIX41 need?", {"pattern": r"\b(7|seven)\b"}),
    ("counts", "How many rivets does one KBH26 hub take?", {"pattern": r"\b(3|three)\b"}),
    ("counts", "How many different part numbers appear on SLT62?", {"pattern": r"\b(7|seven)\b"}),
    ("counts", "How many lead wires get soldered on an LIX41?", {"pattern": r"\b(2|two)\b"}),
    # products_using
    ("products_using", "Which products use the arbor press?",
     {"all": ["KBH26", "DGH19", "SLT62"], "none": ["LIX41"]}),
    ("products_using", "Which products is the bronze bushing p14221 used in?",
     {"all": HUBS, "none": LIDS}),
    ("products_using", "Which assemblies need a torque driver?", {"all": LIDS, "none": HUBS}),
    ("products_using", "What products is the return spring part of?", {"all": LIDS, "none": HUBS}),
    ("products_using", "Which of our products take the hub cap?", {"all": HUBS, "none": LIDS}),
    ("products_using", "On which products does the riveting machine get used?", {"all": HUBS, "none": LIDS}),
    # loose_step
    ("loose_step", "On KBH26, which step is the one where the hub gets spun to see if it runs true?",
     {"all": ["Balance check"]}),
    ("loose_step", "In DGH19, what's the step where the cap goes on top?", {"all": ["Fit hub cap"]}),
    ("loose_step", "On LIX41, which operation puts the spring in behind the plunger?", {"all": ["Fit return spring"]}),
    ("loose_step", "Which SLT62 step is the one where the pin gets pushed through the lever?",
     {"all": ["Press pivot pin"]}),
    ("loose_step", "KBH26: which step is where the second blade goes on over the first one?",
     {"all": ["Mount upper blade"]}),
    ("loose_step", "What tool do I use for the bit where the switch gets pushed into its pocket on SLT62?",
     {"all": ["ESD tweezers"]}),
    # part_ref
    ("part_ref", "What is p14236 for?", {"all": ["dough blade"]}),
    ("part_ref", "How many of p14225 go into a KBH26?", {"pattern": r"\b(3|three)\b"}),
    ("part_ref", "Which step uses part p14232?", {"all": ["Solder leads"]}),
    ("part_ref", "what's p14239?", {"all": ["pivot pin"]}),
    ("part_ref", "In which step of KBH26 is p14224 fitted?", {"all": ["Fit drive insert"]}),
    # refuse
    ("refuse", "How long does it take to assemble one SLT62?", {"refuse": True}),
    ("refuse", "What torque are the cover screws on LIX41 tightened to?", {"refuse": True}),
    ("refuse", "Who supplies the bronze bushings?", {"refuse": True}),
    ("refuse", "What does a KBH26 hub cost to make?", {"refuse": True}),
    ("refuse", "What's the maximum residual imbalance allowed at the KBH26 balance check?", {"refuse": True}),
    ("refuse", "At what temperature is the soldering iron set for LIX41?", {"refuse": True}),
    ("refuse", "How many DGH19 hubs do we build per shift?", {"refuse": True}),
    ("refuse", "Which grease goes on the latch lever pivot of SLT62?", {"refuse": True}),
]


def main() -> None:
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, exp in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")


if __name__ == "__main__":
    main()
