"""Write questions.jsonl of the blind401 held-out set (run from this folder).

Expectations follow docs/ as `kb show <ID>` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def P(*ids):
    """Whole-word pattern naming every product in ids (any order, across lines)."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = [
    # first_last 6
    ("first_last", "okay so what's the very first thing we do on the wall reel hrw2", {"all": ["Mount wall bracket"]}),
    ("first_last", "um on hrw2 what's the last operation before it leaves the bench", {"all": ["Leak test"]}),
    ("first_last", "the coupling qcf8 where do we start", {"all": ["Load coupling body"]}),
    ("first_last", "what do we finish off the qcf8 coupling with", {"all": ["Pressure test"]}),
    ("first_last", "okay hose trolley htw3 first step please", {"all": ["Mount frame"]}),
    ("first_last", "so what's the final job on the htw3 trolley", {"all": ["Leak test"]}),
    # product_tools 5
    ("product_tools", "okay so what tools do i need for the whole hrw2 reel", {"all": ["torque wrench", "rubber mallet", "circlip pliers", "spring winder", "crimping pliers", "pressure test rig"]}),
    ("product_tools", "um list me every tool on the qcf8 coupling line", {"all": ["coupling fixture", "seal press", "assembly tweezers", "ball feeder", "circlip pliers", "O-ring cone", "pressure test rig"]}),
    ("product_tools", "what tooling does the garden hose trolley take", {"all": ["assembly stand", "circlip pliers", "torque wrench", "crimping pliers", "pressure test rig"]}),
    ("product_tools", "which tools get used putting together htw3", {"all": ["assembly stand", "circlip pliers", "torque wrench", "crimping pliers", "pressure test rig"], "none": ["rubber mallet", "spring winder"]}),
    ("product_tools", "hey i'm setting up the station for the push fit coupling qcf8 what tools should be there", {"all": ["coupling fixture", "seal press", "assembly tweezers", "ball feeder", "circlip pliers", "O-ring cone", "pressure test rig"]}),
    # product_parts 4
    ("product_parts", "okay what parts go into the hrw2 hose reel all of them", {"ids": ["p12040", "p12041", "p12042", "p12043", "p12044", "p12045", "p12046", "p12047", "p12048", "p12049"]}),
    ("product_parts", "give me the parts list for qcf8", {"ids": ["p12050", "p12051", "p12052", "p12053", "p12054", "p12055", "p12056", "p12057", "p12047"]}),
    ("product_parts", "um which parts do i have to pull for the hose trolley htw3", {"ids": ["p12058", "p12059", "p12044", "p12043", "p12041", "p12049"]}),
    ("product_parts", "what components make up the coupling the qcf8 one", {"ids": ["p12050", "p12051", "p12052", "p12053", "p12054", "p12055", "p12056", "p12057", "p12047"]}),
    # before_after 7
    ("before_after", "okay on hrw2 what has to be finished right before we connect the swivel inlet", {"all": ["Mount reel drum", "Install rewind spring"], "none": ["Attach hose", "Leak test"]}),
    ("before_after", "so once the wall bracket is mounted on hrw2 what can we do next", {"all": ["Fit drum axle", "Install rewind spring"], "none": ["Connect swivel inlet", "Attach hose"]}),
    ("before_after", "on the wall reel does the rewind spring have to wait for the drum axle", {"yes": False}),
    ("before_after", "qcf8 what needs to be done before we slide the locking sleeve on", {"all": ["Fit valve stem", "Insert locking balls"], "none": ["Snap retaining ring", "Pressure test"]}),
    ("before_after", "um for the coupling what comes right after the retaining ring gets snapped in", {"all": ["Fit O-ring"], "none": ["Load coupling body", "Press valve seal"]}),
    ("before_after", "everything that has to be done before the hose goes on the hrw2 reel like all of it not just the one before", {"all": ["Mount wall bracket", "Fit drum axle", "Mount reel drum", "Install rewind spring", "Connect swivel inlet"], "none": ["Leak test"]}),
    ("before_after", "on the hose trolley what's the step straight after fitting the wheels", {"all": ["Bolt reel drum"], "none": ["Leak test"]}),
    # times 7
    ("times", "how long does step three take on hrw2", {"pattern": r"\b90\b|1\.5 min|one and a half"}),
    ("times", "okay what's the total time for the whole wall reel hrw2", {"pattern": r"\b520\b|8 min\w* (and )?40"}),
    ("times", "um how many seconds for putting the rewind spring in on hrw2", {"pattern": r"\b120\b"}),
    ("times", "qcf8 how long all together start to finish", {"pattern": r"\b170\b|2 min\w* (and )?50"}),
    ("times", "how long is op forty on the coupling", {"pattern": r"\b30\b"}),
    ("times", "the leak test on the wall reel how long does that one run", {"pattern": r"\b75\b|1 min\w* (and )?15"}),
    ("times", "how much time for rolling the o ring on for qcf8", {"pattern": r"\b10\b"}),
    # counts 6
    ("counts", "how many steps are there on the hrw2 reel", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "okay how many locking balls go in one qcf8 coupling", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "um how many different tools does the qcf8 routing call for", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many operations is the garden hose trolley", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "how many m eight bolts on the wall bracket for hrw2", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "how many steps in the coupling routing", {"pattern": r"\b8\b|\beight\b"}),
    # products_using 6
    ("products_using", "which products use the circlip pliers", {"pattern": P("HRW2", "QCF8", "HTW3")}),
    ("products_using", "okay what products need the torque wrench", {"pattern": P("HRW2", "HTW3"), "none": ["QCF8"]}),
    ("products_using", "um where else is the pressure test rig used which products", {"pattern": P("HRW2", "QCF8", "HTW3")}),
    ("products_using", "which products is the o ring p12047 in", {"pattern": P("HRW2", "QCF8"), "none": ["HTW3"]}),
    ("products_using", "what products take the reel drum p12043", {"pattern": P("HRW2", "HTW3"), "none": ["QCF8"]}),
    ("products_using", "the crimping pliers which products are they on", {"pattern": P("HRW2", "HTW3"), "none": ["QCF8"]}),
    # loose_step 6
    ("loose_step", "on the coupling the bit where the seal gets pressed in what tool is that", {"all": ["seal press"]}),
    ("loose_step", "okay for hrw2 the step where they wind the spring into the cassette which step is that", {"all": ["Install rewind spring"]}),
    ("loose_step", "hrw2 where they squeeze the clamps onto the hose what tool do they use", {"all": ["crimping pliers"]}),
    ("loose_step", "the part on qcf8 where the little balls get dropped in the holes how long is it", {"pattern": r"\b30\b"}),
    ("loose_step", "on the trolley when the wheels go on what tool", {"all": ["circlip pliers"]}),
    ("loose_step", "um the wall reel the step where the drum gets locked on the axle what parts go in there", {"ids": ["p12043", "p12044"]}),
    # part_ref 5
    ("part_ref", "what is p12054 for", {"all": ["locking ball"]}),
    ("part_ref", "how many of part p12041 go on the hrw2", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "okay which step uses p12057", {"all": ["Snap retaining ring"]}),
    ("part_ref", "what's part p12045", {"all": ["rewind spring"]}),
    ("part_ref", "um p12059 what is that and how many", {"all": ["wheel"], "pattern": r"\b2\b|\btwo\b"}),
    # refuse 8
    ("refuse", "how long does the hose trolley take in total", {"refuse": True}),
    ("refuse", "what torque do the m eight bolts on the wall reel get tightened to", {"refuse": True}),
    ("refuse", "um who's the supplier for the brass coupling body", {"refuse": True}),
    ("refuse", "how many seconds is the leak test on the htw3 trolley", {"refuse": True}),
    ("refuse", "what grease do we put on the o ring on the coupling", {"refuse": True}),
    ("refuse", "okay what does one wall reel sell for", {"refuse": True}),
    ("refuse", "which operator is signed off to run the spring winder", {"refuse": True}),
    ("refuse", "what colour is the hose trolley frame painted", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    print(len(Q))
