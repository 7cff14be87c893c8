"""Write questions.jsonl of the blind549 held-out set (run from this folder).

Expectations follow docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*yes, no=()):
    """Whole-word product pattern: every product in `yes` (by ID or kind), none of `no` by ID."""
    kinds = {
        "BEC3": "drive end cap",
        "HHS7": "handle hose swivel",
        "BIC2": "idler cap",
        "WSC6": "wand swivel coupling",
    }
    pat = "(?s)" + "".join(rf"(?=.*(\b{p.lower()}\b|{kinds[p]}))" for p in yes)
    e = {"pattern": pat}
    if no:
        e["none"] = list(no)
    return e


Q = [
    # first_last
    ("first_last", "what do i start with on bec3?", {"all": ["Seat bearing"]}),
    ("first_last", "last thing done on the BEC3 end cap before it leaves?", {"all": ["Spin test"]}),
    ("first_last", "whats the final step for the handle hose swivel", {"all": ["Vacuum leak test"]}),
    ("first_last", "Which job comes first when building BIC2?", {"all": ["Place idler cap shell"]}),
    ("first_last", "how does the idler cap BIC2 end, what's the last op", {"all": ["Check end play"]}),
    ("first_last", "first operation on wsc6 pls", {"all": ["Clamp coupling tube"]}),
    # product_tools
    ("product_tools", "what tools do i need to build BEC3?",
     {"all": ["bearing press", "assembly tweezers", "arbor press", "circlip pliers", "seal driver",
              "torque driver", "spin test rig"]}),
    ("product_tools", "list all the tooling for the handle hose swivel",
     {"all": ["swivel fixture", "O-ring cone", "grease brush", "bearing press", "circlip pliers",
              "torque driver", "vacuum leak tester"]}),
    ("product_tools", "Which tools are used on bic2",
     {"all": ["cap nest", "bearing press", "assembly tweezers", "arbor press", "circlip pliers", "feeler gauge"]}),
    ("product_tools", "tools for the wand swivel coupling WSC6?",
     {"all": ["swivel fixture", "O-ring cone", "assembly tweezers", "hand press", "circlip pliers", "pull tester"]}),
    ("product_tools", "on HHS7 which tool gets used in more than one step?", {"all": ["swivel fixture"]}),
    # product_parts
    ("product_parts", "what parts go into bec3",
     {"ids": ["p14500", "p14501", "p14502", "p14503", "p14504", "p14505", "p14506"]}),
    ("product_parts", "Give me the parts list for HHS7.",
     {"ids": ["p14506", "p14507", "p14508", "p14509", "p14510", "p14511", "p14512", "p14513"]}),
    ("product_parts", "which parts does the idler cap BIC2 need?",
     {"ids": ["p14514", "p14501", "p14502", "p14515", "p14504"]}),
    ("product_parts", "all components of wsc6?",
     {"ids": ["p14516", "p14508", "p14517", "p14518", "p14519", "p14512"]}),
    # before_after
    ("before_after", "on bec3 what has to be finished right before the lip seal is pressed in?",
     {"all": ["Insert felt washer", "Snap retaining clip"], "none": ["Drive cap screws", "Spin test"]}),
    ("before_after", "BEC3: after the stub shaft is pushed in, what's next?",
     {"all": ["Snap retaining clip"], "none": ["Drive cap screws", "Spin test"]}),
    ("before_after", "everything that must be done before the cap screws go in on BEC3?",
     {"all": ["Seat bearing", "Insert felt washer", "Fit stub shaft", "Snap retaining clip", "Press lip seal"],
      "none": ["Spin test"]}),
    ("before_after", "what needs to be done directly before we join the cuff to the body on hhs7",
     {"all": ["Grease O-rings", "Press sleeve bushing"], "none": ["Snap locking ring", "Vacuum leak test"]}),
    ("before_after", "HHS7 - once the o-rings are greased what do i do next?",
     {"all": ["Join cuff to body"], "none": ["Snap locking ring", "Vacuum leak test"]}),
    ("before_after", "on wsc6 can the collar be slid on before the release button is fitted?", {"yes": False}),
    ("before_after", "bic2, what comes after pressing the bearing in",
     {"all": ["Insert felt washer"], "none": ["Snap retaining clip", "Check end play"]}),
    # times
    ("times", "how long does it take to fit the stub shaft on bec3?", {"pattern": r"\b60\b|\b1(\.0)? ?min"}),
    ("times", "total time to build one BEC3?",
     {"pattern": r"\b285\b|\b4\.75\b|\b4 ?min(ute)?s?,? (and )?45"}),
    ("times", "time for op 40 on hhs7?", {"pattern": r"\b45\b"}),
    ("times", "How long is the whole HHS7 routing, all steps added up", {"pattern": r"\b248\b"}),
    ("times", "how much time is the pull tset on the wand coupling", {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "wsc6 total assembly time?", {"pattern": r"\b250\b"}),
    ("times", "how long is step 2 on BEC3 in seconds?", {"pattern": r"\b15\b"}),
    # counts
    ("counts", "how many steps does bec3 have", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "number of operations on HHS7?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many steps is the idler cap?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how many differnt parts in wsc6", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how many tools does BEC3 use all together?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many screws go in the bec3 cap?", {"pattern": r"\b2\b|\btwo\b"}),
    # products_using
    ("products_using", "which products use the bearing press?", prods("BEC3", "HHS7", "BIC2", no=["WSC6"])),
    ("products_using", "what products need the circlip pliers", prods("BEC3", "HHS7", "BIC2", "WSC6")),
    ("products_using", "Where is the torque driver used?", prods("BEC3", "HHS7", no=["BIC2", "WSC6"])),
    ("products_using", "which products is p14508 in?", prods("HHS7", "WSC6", no=["BEC3", "BIC2"])),
    ("products_using", "what products have a felt washer in them", prods("BEC3", "BIC2", no=["HHS7", "WSC6"])),
    ("products_using", "the assembly tweezers, which products are they used on?", prods("BEC3", "BIC2", "WSC6", no=["HHS7"])),
    # loose_step
    ("loose_step", "on bec3 which step is the one where the little felt ring goes in?",
     {"pattern": r"Insert felt washer"}),
    ("loose_step", "hhs7 - where do we put the grease on?", {"pattern": r"Grease O-rings"}),
    ("loose_step", "wsc6 which step puts the spring and the button in", {"pattern": r"Insert release button"}),
    ("loose_step", "bic2 the step where you measure the play of the pin?", {"pattern": r"Check end play"}),
    ("loose_step", "on the hose swivel HHS7 what tool for the bit where the cuff clicks onto the body",
     {"all": ["swivel fixture"]}),
    ("loose_step", "which step on BEC3 is where the shaft gets pushed thru the bearing?",
     {"pattern": r"Fit stub shaft"}),
    # part_ref
    ("part_ref", "what is p14505 for?", {"all": ["lip seal"]}),
    ("part_ref", "how many p14506 go into one BEC3?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "where does p14511 go", {"all": ["sleeve bushing"], "pattern": r"\bhhs7\b|handle hose swivel"}),
    ("part_ref", "whats p14518", {"all": ["button spring"]}),
    ("part_ref", "which step uses p14515?", {"all": ["Fit idler pin"]}),
    # refuse
    ("refuse", "how long does it take to build one BIC2?", {"refuse": True}),
    ("refuse", "what torque do i set the driver to for the bec3 cap screws?", {"refuse": True}),
    ("refuse", "how long must the grease sit on hhs7 before we join the cuff?", {"refuse": True}),
    ("refuse", "who supplies the ball bearings?", {"refuse": True}),
    ("refuse", "what colour is the swivel collar on wsc6", {"refuse": True}),
    ("refuse", "how many HHS7 do we build per shift?", {"refuse": True}),
    ("refuse", "what vacuum level is the hhs7 leak test run at?", {"refuse": True}),
    ("refuse", "what rpm is the spin test on BEC3 done at", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, e in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
