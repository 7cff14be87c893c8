"""Write questions.jsonl of the blind698 held-out set (run from this folder).

    python make_questions.py

Every question is written by hand; the expectations follow the documents in docs/ as
`kb show <ID> --json` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(yes, no=()):
    """A whole-word pattern that needs every product in yes; the ones in no must not be named."""
    pat = "(?s)" + "".join(rf"(?=.*\b{p}\b)" for p in yes)
    e = {"pattern": pat}
    if no:
        e["none"] = list(no)
    return e


Q = [
    # ---------------------------------------------------------------- first_last (6)
    ("first_last", "I've got a tech on the winch drum bench building TWD4s. He's new and wants to know what the very first job is when he starts one.",
     {"all": ["Mount drum shell"]}),
    ("first_last", "Caller is finishing off a trailer winch drum TWD4 and asks what the last operation on the routing is before it goes in the tote.",
     {"all": ["Spin test"]}),
    ("first_last", "Technician at station W2, two-speed drum wdx2. He says he's got the kit from the rack, where does he begin?",
     {"all": ["Mount drum hub"]}),
    ("first_last", "For the BRB8 roller bunk bracket, he wants to know which operation closes out the routing sheet.",
     {"all": ["Final inspection"]}),
    ("first_last", "Someone on the bracket line is starting a keel carrier bracket KCB5 for the first time. What's step one for him?",
     {"all": ["Mount bracket base"]}),
    ("first_last", "KCB5 again - the guy says he's nearly done and asks what the final step in the instruction is.",
     {"all": ["Check side play"]}),
    # ---------------------------------------------------------------- product_tools (5)
    ("product_tools", "He's setting up a bench for TWD4 drums and wants the complete list of tools he'll need on it for the whole job.",
     {"all": ["drum fixture", "arbor press", "rivet gun", "soft mallet", "grease gun", "spin test stand"], "none": ["pin punch", "torque gauge"]}),
    ("product_tools", "Tool crib question: the technician is going to build the two-speed winch drum WDX2 and asks which tools he should sign out.",
     {"all": ["drum fixture", "arbor press", "rivet gun", "soft mallet", "pin punch", "torque gauge"], "none": ["spin test stand", "grease gun"]}),
    ("product_tools", "Caller from line 4 says they're short of tools for the roller bunk bracket BRB8. Can you list every tool that routing calls for?",
     {"all": ["bracket fixture", "arbor press", "soft mallet", "torque wrench", "circlip pliers", "grease gun", "bracket gauge"], "none": ["feeler gauge"]}),
    ("product_tools", "New starter on the bracket line - he wants to know what tools he needs to put a KCB5 keel carrier bracket together, start to finish.",
     {"all": ["bracket fixture", "arbor press", "soft mallet", "circlip pliers", "torque wrench", "feeler gauge"], "none": ["bracket gauge", "grease gun"]}),
    ("product_tools", "He's on the WDX2 and his torque wrench has gone missing. He asks: does anything on that drum actually call for a torque wrench?",
     {"yes": False}),
    # ---------------------------------------------------------------- product_parts (4)
    ("product_parts", "Stores wants to pick a full kit for one TWD4 winch drum. Which part numbers go into it?",
     {"ids": ["p16980", "p16981", "p16982", "p16983", "p16984", "p16985", "p16986", "p16997"]}),
    ("product_parts", "The kit rack K-14 is empty; he needs to know all the parts that make up a WDX2, with their numbers.",
     {"ids": ["p16998", "p16982", "p16983", "p16984", "p16981", "p16999", "p16986"]}),
    ("product_parts", "Purchasing asked me for the bill of parts of the BRB8 bracket - every part number on the routing sheet, please.",
     {"ids": ["p16987", "p16990", "p16988", "p16989", "p16991", "p16995", "p16996", "p16992", "p16997"]}),
    ("product_parts", "He's building keel carrier brackets and wants to check he has everything: what parts does the KCB5 use?",
     {"ids": ["p16993", "p16994", "p16988", "p16989", "p16992", "p16995", "p16996"]}),
    # ---------------------------------------------------------------- before_after (7)
    ("before_after", "On the TWD4 he's about to knock the ratchet gear on. He asks which operations have to be finished immediately before that one.",
     {"all": ["Press flange bearings", "Rivet strap anchor"], "none": ["Grease bearings", "Spin test"]}),
    ("before_after", "TWD4 tech wants to grease the bearings now. He asks what all has to be done on the drum before greasing is allowed, all the way back to the start.",
     {"all": ["Mount drum shell", "Press drum shaft", "Press flange bearings", "Rivet strap anchor", "Fit ratchet gear"], "none": ["Spin test"]}),
    ("before_after", "Two-speed drum WDX2: before the drum shaft can be slid in, what needs to be done directly beforehand?",
     {"all": ["Press flange bearings", "Rivet strap anchor"], "none": ["Mount gear set", "Crank test"]}),
    ("before_after", "He's just pinned the gear set on a WDX2 and wants to know what comes next.",
     {"all": ["Crank test"], "none": ["Rivet strap anchor", "Press flange bearings"]}),
    ("before_after", "BRB8 question: the roller axle isn't in yet. He wants to know if he has to wait for the axle before bolting on the swivel arm.",
     {"yes": False}),
    ("before_after", "On the roller bunk bracket BRB8, greasing the pivot - which ops must be complete right before that?",
     {"all": ["Bolt swivel arm", "Fit axle clips"], "none": ["Final inspection"]}),
    ("before_after", "KCB5 line: he's holding the axle clips. What has to be done on the bracket before he fits them?",
     {"all": ["Mount bracket base", "Press roller bushes", "Insert roller axle"], "none": ["Bolt to cross-member", "Check side play"]}),
    # ---------------------------------------------------------------- times (7)
    ("times", "Industrial engineering is re-timing TWD4. How long is step 3 supposed to take?",
     {"pattern": r"\b90\b|1\.5 ?min"}),
    ("times", "The supervisor wants the total work content for one TWD4 trailer winch drum, all steps added up.",
     {"pattern": r"\b445\b|7 ?min\w*,? (and )?25"}),
    ("times", "On the two-speed drum, the operator says fitting the gears and pinning them takes him ages. What's the standard time for that step on WDX2?",
     {"pattern": r"\b150\b|2\.5 ?min"}),
    ("times", "The planner on station W2 asks how long a whole WDX2 should take to assemble if you add up every operation.",
     {"pattern": r"\b415\b|6 ?min\w*,? (and )?55"}),
    ("times", "For BRB8, op 40 - the tech wants to know the allowed time.",
     {"pattern": r"\b60(\.0)? ?(s\b|sec)|\b1 ?min"}),
    ("times", "Line 4 lead asks what the total time for one roller bunk bracket BRB8 comes to.",
     {"pattern": r"\b240\b|\b4 ?min"}),
    ("times", "TWD4 again: the check at the end where the drum is turned on the stand, how much time is planned for it?",
     {"pattern": r"\b120\b|\b2 ?min"}),
    # ---------------------------------------------------------------- counts (6)
    ("counts", "A trainer is putting together a skills matrix for the winch drum bench and asks how many steps the TWD4 routing has.",
     {"pattern": r"\b7\b|seven"}),
    ("counts", "He's printing the KCB5 instruction and asks how many operations it has in total.",
     {"pattern": r"\b6\b|six"}),
    ("counts", "Tool crib wants a number: how many different tools does the BRB8 routing use?",
     {"pattern": r"\b7\b|seven"}),
    ("counts", "Stores is setting up bins for the two-speed drum. They want to know how many different part numbers a WDX2 has.",
     {"pattern": r"\b7\b|seven"}),
    ("counts", "Caller is laying out a shadow board for the KCB5 station and asks how many separate tools the bracket needs.",
     {"pattern": r"\b6\b|six"}),
    ("counts", "Roller bunk bracket BRB8 - he'd like to know how many distinct parts are listed on it.",
     {"pattern": r"\b9\b|nine"}),
    # ---------------------------------------------------------------- products_using (6)
    ("products_using", "The arbor press on the bench is going out for repair. Which of our products use an arbor press somewhere?",
     prods(["TWD4", "WDX2", "BRB8", "KCB5"])),
    ("products_using", "Maintenance is rebuilding the grease gun. He wants to know which products need it.",
     prods(["TWD4", "BRB8"], ["WDX2", "KCB5"])),
    ("products_using", "The cell only has one pair of circlip pliers left, and the lead wants to know which products call for them.",
     prods(["BRB8", "KCB5"], ["TWD4", "WDX2"])),
    ("products_using", "The rivet gun broke this morning. Which assemblies are affected, i.e. which ones use a rivet gun?",
     prods(["TWD4", "WDX2"], ["BRB8", "KCB5"])),
    ("products_using", "Supplier says the nylon bushes p16988 are late. He asks which products use that part.",
     prods(["BRB8", "KCB5"], ["TWD4", "WDX2"])),
    ("products_using", "There's a quality hold on flange bearing p16982. Which products have that part in them?",
     prods(["TWD4", "WDX2"], ["BRB8", "KCB5"])),
    # ---------------------------------------------------------------- loose_step (6)
    ("loose_step", "On the TWD4, there's a step where the hook point for the strap gets fixed onto the drum wall. He wants to know what tool that takes.",
     {"all": ["rivet gun"]}),
    ("loose_step", "WDX2: the bit where the shaft gets pushed through both bearings - which tool is used for it?",
     {"all": ["soft mallet"]}),
    ("loose_step", "BRB8, where the clips go on the ends of the axle: what parts does he need there and how many?",
     {"ids": ["p16992"], "pattern": r"\b2\b|two"}),
    ("loose_step", "On the bunk bracket BRB8, the step where the plastic bushes get pressed into the roller - what's that operation called?",
     {"all": ["Press roller bushes"]}),
    ("loose_step", "KCB5: at the end they measure how much the roller can move sideways. What do they measure it with?",
     {"all": ["feeler gauge"]}),
    ("loose_step", "The two-speed drum has a test where you turn the crank in both speeds. He's asking what instrument goes with that test.",
     {"all": ["torque gauge"]}),
    # ---------------------------------------------------------------- part_ref (5)
    ("part_ref", "He found a bag labelled p16985 on the TWD4 bench. What is that part?",
     {"all": ["ratchet gear"]}),
    ("part_ref", "Kitting is counting out hardware for the TWD4 and asked me how many of p16984 go into one drum.",
     {"pattern": r"\b2\b|two"}),
    ("part_ref", "Tech asks what p16999 is and where it goes on the WDX2.",
     {"all": ["gear set"]}),
    ("part_ref", "On the KCB5, how many p16995 does one bracket need?",
     {"pattern": r"\b4\b|four"}),
    ("part_ref", "He says the WDX2 instruction mentions p16986 - how many of them per drum?",
     {"pattern": r"\b2\b|two"}),
    # ---------------------------------------------------------------- refuse (8)
    ("refuse", "On the BRB8, what torque should the nylock nuts on the swivel arm be tightened to? He needs the Nm figure.",
     {"refuse": True}),
    ("refuse", "For the TWD4 drum, how long is the winch strap that gets wound on, and what's its breaking strength?",
     {"refuse": True}),
    ("refuse", "He's planning a shift of KCB5 keel carrier brackets and wants to know how long one takes to assemble in total.",
     {"refuse": True}),
    ("refuse", "A dealer called about the WDX2 two-speed drum; he wants to know what gear ratio the low speed has.",
     {"refuse": True}),
    ("refuse", "KCB5 side play check: what's the maximum play allowed before the bracket is rejected?",
     {"refuse": True}),
    ("refuse", "The grease gun has a dose counter now, so he wants to know how many grams of marine grease go into the TWD4 bearings.",
     {"refuse": True}),
    ("refuse", "Purchasing wants to know who the supplier of the bunk roller on BRB8 is, and the lead time.",
     {"refuse": True}),
    ("refuse", "What diameter are the blind rivets for the strap anchor on the WDX2, and what drill size does he use?",
     {"refuse": True}),
]


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, e in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(c for c, _, _ in Q)))
