"""Write questions.jsonl of the blind693 held-out set (run from this folder).

Expectations follow docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

NPC4_TOOLS = ["holding fixture", "spring tweezers", "seal press", "O-ring pick", "torque wrench",
              "grease syringe", "leak test stand"]
ARR7_TOOLS = ["ring nest", "O-ring pick", "seal press", "clip pliers", "sleeve mandrel", "thread gauge",
              "laser marker"]
NPG2_TOOLS = ["soft-jaw vice", "seal press", "spring tweezers", "torque wrench", "clip pliers", "test needle"]
ABR5_TOOLS = ["holding fixture", "seal press", "O-ring pick", "spring tweezers", "pin punch", "air flow bench"]


def pat(*alts: str) -> dict:
    return {"pattern": "|".join(alts)}


Q = [
    # first_last
    ("first_last", "I'm setting up the NPC4 cartridge bench. What's the very first thing the operator does?",
     {"all": ["Place cartridge housing"]}),
    ("first_last", "On the ARR7 retaining ring, which op closes out the routing?", {"all": ["Laser mark"]}),
    ("first_last", "What's the last thing done to an NPG2 packing gland before it leaves the bench?",
     {"all": ["Check needle drag"]}),
    ("first_last", "ABR5 baffle ring - where does the assembly start?", {"all": ["Place baffle ring"]}),
    ("first_last", "Which operation finishes off the needle packing cartridge?", {"all": ["Leak test"]}),
    ("first_last", "For the air cap retaining ring, what does the operator begin with?", {"all": ["Load ring body"]}),
    # product_tools
    ("product_tools", "I'm kitting out a station for NPC4. Which tools do I need for the whole cartridge?",
     {"all": NPC4_TOOLS}),
    ("product_tools", "List every tool the ARR7 routing sheet calls for.", {"all": ARR7_TOOLS}),
    ("product_tools", "What tooling has to be on the bench to build the fluid needle packing gland?",
     {"all": NPG2_TOOLS}),
    ("product_tools", "Start to finish, which tools does the ABR5 work instruction use?", {"all": ABR5_TOOLS}),
    ("product_tools", "A new hire is building needle packing cartridges tomorrow - what tools should be laid out for them?",
     {"all": NPC4_TOOLS}),
    # product_parts
    ("product_parts", "Give me the full parts list for one NPC4 cartridge, with part numbers.",
     {"ids": ["p16900", "p16901", "p16902", "p16903", "p16904", "p16905"]}),
    ("product_parts", "Which part numbers do I need to pick for an ARR7 retaining ring?",
     {"ids": ["p16906", "p16907", "p16903", "p16908", "p16909", "p16910", "p16911"]}),
    ("product_parts", "What goes into the NPG2 gland? All the parts please.",
     {"ids": ["p16912", "p16913", "p16902", "p16914", "p16915", "p16916"]}),
    ("product_parts", "Bill of materials for the air cap baffle ring?",
     {"ids": ["p16917", "p16918", "p16903", "p16907", "p16919"]}),
    # before_after
    ("before_after", "Before the packing nut gets screwed into the NPC4 housing, what has to be done already?",
     {"all": ["Place cartridge housing", "Insert packing spring", "Press PTFE packings", "Fit outer O-rings"],
      "none": ["Grease needle bore", "Leak test"]}),
    ("before_after", "On NPC4, which step is directly waiting on the outer O-rings being fitted?",
     {"all": ["Screw packing nut"], "none": ["Grease needle bore", "Leak test", "Insert packing spring"]}),
    ("before_after", "Can the retaining clip on ARR7 be snapped in before the detent balls are pressed?",
     {"yes": False}),
    ("before_after", "The clip snap on the ARR7 ring - which operations feed straight into it?",
     {"all": ["Fit thread O-ring", "Press detent balls"], "none": ["Pull on grip sleeve", "Laser mark"]}),
    ("before_after", "ABR5: once the diffuser insert is pressed, what's the next step that depends on it?",
     {"all": ["Lay seal washer"], "none": ["Fit O-rings", "Drive locating pin"]}),
    ("before_after", "Does the ABR5 flow test have to wait until the locating pin is in?", {"yes": True}),
    ("before_after", "On the NPG2 gland, what must be finished before the lock ring goes on?",
     {"all": ["Clamp gland body", "Insert back-up ring", "Stack V-packings", "Fit gland follower",
              "Screw adjusting nut"], "none": ["Check needle drag"]}),
    # times
    ("times", "How long is the leak test on NPC4?", pat(r"\b120\b", r"\b2(\.0)? ?min")),
    ("times", "Step 3 on the NPC4 routing - how much time is allotted?", pat(r"\b60\b", r"\b1(\.0)? ?min")),
    ("times", "What's the total build time for one NPC4 cartridge, all steps added up?",
     pat(r"\b320\b", r"\b5 ?min(ute)?s?,? (and )?20")),
    ("times", "On ARR7, how long is the step where the rubber sleeve goes over the knurl?", pat(r"\b35\b")),
    ("times", "Add up the ARR7 routing for me: how many seconds per ring?", pat(r"\b230\b")),
    ("times", "How much time do I budget for fitting the O-rings on the ABR5 baffle ring?",
     pat(r"\b90\b", r"\b1\.5 ?min")),
    ("times", "Whole ABR5 baffle ring, what's the total assembly time?", pat(r"\b390\b", r"\b6\.5 ?min")),
    # counts
    ("counts", "How many steps are in the NPC4 routing?", pat(r"\b7\b", r"\bseven\b")),
    ("counts", "Count of operations on the ARR7 routing sheet?", pat(r"\b8\b", r"\beight\b")),
    ("counts", "How many different part numbers does the NPG2 gland use?", pat(r"\b6\b", r"\bsix\b")),
    ("counts", "How many distinct tools does the ABR5 instruction call for?", pat(r"\b6\b", r"\bsix\b")),
    ("counts", "How many PTFE V-packings get stacked into one NPG2 gland?", pat(r"\b4\b", r"\bfour\b")),
    ("counts", "For ARR7, how many separate part numbers are on the routing?", pat(r"\b7\b", r"\bseven\b")),
    # products_using
    ("products_using", "Which of our products need the seal press?", {"all": ["NPC4", "ARR7", "NPG2", "ABR5"]}),
    ("products_using", "Which products is the O-ring pick used on?",
     {"all": ["NPC4", "ARR7", "ABR5"], "none": ["NPG2"]}),
    ("products_using", "The clip pliers are out for repair. Which products does that hold up?",
     {"all": ["ARR7", "NPG2"], "none": ["NPC4", "ABR5"]}),
    ("products_using", "Viton O-ring p16903 - which assemblies is it fitted in?",
     {"all": ["NPC4", "ARR7", "ABR5"], "none": ["NPG2"]}),
    ("products_using", "We're short on seal washers p16907. Which products use them?",
     {"all": ["ARR7", "ABR5"], "none": ["NPC4", "NPG2"]}),
    ("products_using", "I've got a spare torque wrench; whose routings actually use one?",
     {"all": ["NPC4", "NPG2"], "none": ["ARR7", "ABR5"]}),
    # loose_step
    ("loose_step", "NPC4: what tool do they use when the spring gets dropped down into the housing?",
     {"all": ["spring tweezers"]}),
    ("loose_step", "On the retaining ring, the bit where the clip goes in so the cap can't drop out - which tool is that?",
     {"all": ["clip pliers"]}),
    ("loose_step", "ABR5: the operation where you tap a pin into the rim - what is it called in the instruction?",
     {"all": ["Drive locating pin"]}),
    ("loose_step", "On NPG2, when the packings are slid in on top of the back-up ring, which part number goes in?",
     {"ids": ["p16902"]}),
    ("loose_step", "ARR7, the check where the ring gets screwed onto a gauge by hand - how long is it?",
     pat(r"\b45\b")),
    ("loose_step", "NPC4: the step where the cartridge gets pressurised to check the packing - what equipment does it need?",
     {"all": ["leak test stand"]}),
    # part_ref
    ("part_ref", "What is p16913 used for?", {"all": ["back-up ring"]}),
    ("part_ref", "How many of p16908 go into one ARR7?", pat(r"\b2\b", r"\btwo\b")),
    ("part_ref", "p16918 - which step fits that one?", {"all": ["Press diffuser insert"]}),
    ("part_ref", "What's p16905 on the NPC4 sheet?", {"all": ["needle grease"]}),
    ("part_ref", "Quantity of p16902 per NPC4 cartridge?", pat(r"\b3\b", r"\bthree\b")),
    # refuse
    ("refuse", "What torque should the NPG2 adjusting nut be tightened to?", {"refuse": True}),
    ("refuse", "How long does the needle drag check take on NPG2?", {"refuse": True}),
    ("refuse", "What's the total cycle time for the fluid needle packing gland?", {"refuse": True}),
    ("refuse", "Which supplier do we buy the Viton O-rings from?", {"refuse": True}),
    ("refuse", "What's the shelf life of the needle grease once opened?", {"refuse": True}),
    ("refuse", "What flow rate does an ABR5 ring have to reach on the flow bench to pass?", {"refuse": True}),
    ("refuse", "What laser power setting is used to mark the size code on ARR7?", {"refuse": True}),
    ("refuse", "How many NPC4 cartridges are we supposed to build per shift?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
