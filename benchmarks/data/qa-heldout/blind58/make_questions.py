"""Write questions.jsonl of the blind58 held-out set (run from this folder).

Expectations follow docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def w(*ids):
    """Whole-word pattern requiring every product ID."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


def sec(n):
    return rf"\b{n}(\.0)?\s*(s\b|sec)"


Q = [
    # first_last 6
    ("first_last", "whats the very first thing u do on kcd3", {"all": ["Clamp chuck body"]}),
    ("first_last", "kcd3 chuck. which op closes it out at the end", {"all": ["Runout test"]}),
    ("first_last", "agx6 guard first op pls", {"all": ["Place guard shell"]}),
    ("first_last", "wat is the final step on the agx6", {"all": ["Clamping test"]}),
    ("first_last", "new guy on the jigsaw clamp line. where does jbk2 start", {"all": ["Mount plunger rod"]}),
    ("first_last", "last operaton for jbk2?", {"all": ["Blade retention test"]}),
    # product_tools 5
    ("product_tools", "list every tool i need at the bench for kcd3",
     {"all": ["chuck fixture", "assembly tweezers", "nut tongs", "arbor press", "torque driver", "runout gauge"]}),
    ("product_tools", "setting up agx6 tomorow. what tools does it take",
     {"all": ["guard nest", "rivet press", "assembly tweezers", "spring hook", "torque driver",
              "label applicator", "force gauge"]}),
    ("product_tools", "jbk2 all the tooling pls",
     {"all": ["soft-jaw vise", "arbor press", "spring hook", "sleeve mandrel", "magnetic pick",
              "torque driver", "label applicator", "force gauge"]}),
    ("product_tools", "kcd3 step 3 what tool do they use", {"all": ["nut tongs"]}),
    ("product_tools", "on agx6 the clamping test, whats the tool for that", {"all": ["force gauge"]}),
    # product_parts 4
    ("product_parts", "what parts go into kcd3, need the full list w part numbers",
     {"ids": ["p5901", "p5902", "p5903", "p5904", "p5905", "p5906"]}),
    ("product_parts", "agx6 bill of parts?",
     {"ids": ["p5911", "p5912", "p5913", "p5914", "p5915", "p5916", "p5917", "p5918"]}),
    ("product_parts", "kitting for jbk2. which parts do i pull",
     {"ids": ["p5921", "p5922", "p5923", "p5924", "p5925", "p5926", "p5906", "p5918"]}),
    ("product_parts", "jbk2 step 6 which parts r needed", {"ids": ["p5926", "p5906"]}),
    # before_after 7
    ("before_after", "kcd3. what has to be finished right before the rear sleeve gets pressed",
     {"all": ["Fit split nut", "Press thrust bearing"], "none": ["Runout test", "Drive retaining screw"]}),
    ("before_after", "on kcd3 what comes directly after the thrust bearing is presed",
     {"all": ["Press rear sleeve"], "none": ["Insert jaws", "Fit split nut", "Runout test"]}),
    ("before_after", "kcd3 question. does the split nut have to wait til the thrust bearing is pressed on",
     {"yes": False}),
    ("before_after", "agx6 what needs doing before op 50 can start",
     {"all": ["Fit locking lever", "Insert coding spring"], "none": ["Apply warning label", "Clamping test"]}),
    ("before_after", "agx6 once the guard shell is placed whats next, what can start right after",
     {"all": ["Rivet clamp band", "Insert coding spring"], "none": ["Tighten clamp screw", "Clamping test"]}),
    ("before_after", "jbk2 whats the step right after the clamp spring goes in",
     {"all": ["Fit clamp sleeve"], "none": ["Insert locking balls", "Press guide bushing"]}),
    ("before_after", "everything that must be done on kcd3 before the retaining screw gets driven in",
     {"all": ["Clamp chuck body", "Insert jaws", "Fit split nut", "Press thrust bearing", "Press rear sleeve"],
      "none": ["Runout test"]}),
    # times 7
    ("times", "how long is step 4 on kcd3", {"pattern": r"\b60\b|\b1(\.0)?\s*min"}),
    ("times", "kcd3 total assembly time start to finish?", {"pattern": r"\b365\b"}),
    ("times", "runout tst on the chuck kcd3 how long does it take", {"pattern": r"\b120\b|\b2(\.0)?\s*min"}),
    ("times", "agx6 riveting the clamp band, how many sec", {"pattern": r"\b35\b"}),
    ("times", "whole agx6 guard takes how long all steps added up", {"pattern": r"\b175\b"}),
    ("times", "agx6. time for op 50?", {"pattern": sec(30)}),
    ("times", "how much time for inserting the jaws kcd3", {"pattern": r"\b45\b"}),
    # counts 6
    ("counts", "how many steps in the kcd3 routing", {"pattern": r"\b(7|seven)\b"}),
    ("counts", "jbk2 number of operations?", {"pattern": r"\b(8|eight)\b"}),
    ("counts", "how many diffrent tools does agx6 need", {"pattern": r"\b(7|seven)\b"}),
    ("counts", "kcd3 how many seperate tools r used", {"pattern": r"\b(6|six)\b"}),
    ("counts", "chuck kcd3. how many jaws go in", {"pattern": r"\b(3|three)\b"}),
    ("counts", "agx6 how many rivets per guard", {"pattern": r"\b(2|two)\b"}),
    # products_using 6
    ("products_using", "which products use the torque driver", {"pattern": w("KCD3", "AGX6", "JBK2")}),
    ("products_using", "arbor press is down for repair. what products does that hit",
     {"pattern": w("KCD3", "JBK2"), "none": ["AGX6"]}),
    ("products_using", "who else uses the spring hook, which products",
     {"pattern": w("AGX6", "JBK2"), "none": ["KCD3"]}),
    ("products_using", "assembly tweezers are used on what products",
     {"pattern": w("KCD3", "AGX6"), "none": ["JBK2"]}),
    ("products_using", "we r short on m4 screws p5906. which products need them",
     {"pattern": w("KCD3", "JBK2"), "none": ["AGX6"]}),
    ("products_using", "p5918 warning label goes on which products",
     {"pattern": w("AGX6", "JBK2"), "none": ["KCD3"]}),
    # loose_step 6
    ("loose_step", "jbk2 the bit where the little balls get dropped in the windows, what tool", {"all": ["magnetic pick"]}),
    ("loose_step", "kcd3 when they check the wobble on the test arbor, which step number is that",
     {"pattern": r"\b7\b|runout test"}),
    ("loose_step", "agx6 the step where the band gets riveted onto the collar, how long", {"pattern": r"\b35\b"}),
    ("loose_step", "on jbk2 where the sleeve is slid over the spring til it snaps, what tool", {"all": ["sleeve mandrel"]}),
    ("loose_step", "kcd3 the left hand screw step, what part goes in there", {"ids": ["p5906"]}),
    ("loose_step", "agx6 sticker step. what has to be done right before it",
     {"all": ["Tighten clamp screw"], "none": ["Clamping test", "Place guard shell"]}),
    # part_ref 5
    ("part_ref", "what is p5904 for", {"all": ["thrust bearing"]}),
    ("part_ref", "how many of p5925 per jbk2", {"pattern": r"\b(2|two)\b"}),
    ("part_ref", "p5913 what is that part", {"all": ["rivet"]}),
    ("part_ref", "qty of p5902 needed on one chuck", {"pattern": r"\b(3|three)\b"}),
    ("part_ref", "which step uses p5915", {"all": ["Insert coding spring"]}),
    # refuse 8 (no part IDs)
    ("refuse", "whats the torque setting for the retaining screw on kcd3", {"refuse": True}),
    ("refuse", "how long does the whole jbk2 take to build", {"refuse": True}),
    ("refuse", "agx6 clamping test, whats the minimum force it has to pass", {"refuse": True}),
    ("refuse", "who supplies the chuck jaws for kcd3", {"refuse": True}),
    ("refuse", "what grease goes on the jaw threads of the chuck", {"refuse": True}),
    ("refuse", "how many jbk2 do we build per shift", {"refuse": True}),
    ("refuse", "whats the unit cost of an agx6 guard", {"refuse": True}),
    ("refuse", "jbk2 locking balls step how many seconds", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    print(len(Q))
