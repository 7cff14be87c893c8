"""Write questions.jsonl of the blind652 held-out set (run from this folder).

Every expectation follows the documents in docs/ as `kb show <ID> --json` prints them
(times in seconds as stored). Questions are written as a shift lead talks to a voice assistant.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def w(*ids: str) -> str:
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = [
    # ---------------------------------------------------------------- first_last (6)
    ("first_last", "okay so on rlv7 what's the very first thing we do",
     {"all": ["Load lever arm"]}),
    ("first_last", "um how does the rlh3 end like what's the last op on it",
     {"all": ["Pull force check"]}),
    ("first_last", "where do we start on hsl4",
     {"all": ["Load sleeve body"]}),
    ("first_last", "so the hgs9 sleeve what's the final step before it leaves the station",
     {"all": ["Gauge check"]}),
    ("first_last", "uh first operation for hgs9",
     {"all": ["Seat sleeve tube"]}),
    ("first_last", "okay what do we finish the recliner lever rlv7 off with",
     {"all": ["Release force test"]}),
    # ---------------------------------------------------------------- product_tools (5)
    ("product_tools", "okay so what tools do i need laid out for rlv7",
     {"all": ["lever fixture", "arbor press", "spring hook", "grip press", "rivet gun", "label printer",
              "force gauge"]}),
    ("product_tools", "um which tools go on the rack for the recliner handle",
     {"all": ["handle fixture", "arbor press", "rod guide", "spring hook", "snap fixture", "force gauge"]}),
    ("product_tools", "give me every tool the hsl4 needs",
     {"all": ["sleeve nest", "plunger press", "spring hook", "snap fixture", "clip pliers", "sleeve gauge"]}),
    ("product_tools", "what tooling is used on hgs9 start to finish",
     {"all": ["sleeve nest", "arbor press", "clip pliers", "snap fixture", "grease brush", "sleeve gauge"]}),
    ("product_tools", "okay if we run both headrest sleeves today hsl4 and hgs9 which tools have to be out",
     {"all": ["sleeve nest", "plunger press", "spring hook", "snap fixture", "clip pliers", "sleeve gauge",
              "arbor press", "grease brush"]}),
    # ---------------------------------------------------------------- product_parts (4)
    ("product_parts", "what parts go into rlv7 all of them",
     {"ids": ["p16220", "p16221", "p16222", "p16223", "p16224", "p16225", "p16226"]}),
    ("product_parts", "um so i need the full parts list for rlh3",
     {"ids": ["p16227", "p16221", "p16228", "p16222", "p16229"]}),
    ("product_parts", "which part numbers do we have to stock for hsl4",
     {"ids": ["p16230", "p16231", "p16232", "p16233", "p16234"]}),
    ("product_parts", "okay what components make up the hgs9",
     {"ids": ["p16235", "p16236", "p16234", "p16237", "p16238"]}),
    # ---------------------------------------------------------------- before_after (8)
    ("before_after", "on rlv7 which steps feed straight into riveting the cable anchor",
     {"all": ["Fit return spring", "Clip grip cover"], "none": ["Apply part label", "Release force test"]}),
    ("before_after", "okay so everything that has to be done on rlv7 before the label goes on",
     {"all": ["Load lever arm", "Press pivot bushing", "Fit return spring", "Clip grip cover",
              "Rivet cable anchor"], "none": ["Release force test"]}),
    ("before_after", "um what's gotta be done right before fitting the return spring on rlh3",
     {"all": ["Press pivot bushings"], "none": ["Insert release rod", "Snap handle cover", "Pull force check"]}),
    ("before_after", "on rlh3 do we have to press the pivot bushings before we can slide the release rod in",
     {"yes": False}),
    ("before_after", "hsl4 the gauge check at op sixty what two ops does it wait on",
     {"all": ["Snap push button", "Fit retaining clips"]}),
    ("before_after", "so once the sleeve body is loaded on hsl4 what can we do right after that",
     {"all": ["Insert lock plunger", "Fit retaining clips"], "none": ["Snap push button", "Gauge check"]}),
    ("before_after", "on hgs9 what comes right before we grease the bore",
     {"all": ["Snap trim collar"], "none": ["Gauge check"]}),
    ("before_after", "hgs9 after the friction insert is pressed in what's next",
     {"all": ["Install retaining clips"], "none": ["Seat sleeve tube", "Lubricate bore"]}),
    # ---------------------------------------------------------------- times (7)
    ("times", "how long does step five take on rlv7",
     {"pattern": r"\b60\b|\b(1|one)\s*min"}),
    ("times", "okay what's the total time to build one rlv7",
     {"pattern": r"\b285\b|\b4\.75\b"}),
    ("times", "um how long is the pull force check on the recliner handle",
     {"pattern": r"\b120\b|\b(2|two)(\.0)?\s*min"}),
    ("times", "on rlh3 how much time for sliding the release rod in",
     {"pattern": r"\b45\b|\b0\.75\b"}),
    ("times", "what's rlh3 add up to all the steps together",
     {"pattern": r"\b345\b|\b5\.75\b"}),
    ("times", "so how many seconds does the whole hgs9 take",
     {"pattern": r"\b165\b"}),
    ("times", "hgs9 the bit where the collar snaps on how long is that",
     {"pattern": r"\b35\b"}),
    # ---------------------------------------------------------------- counts (6)
    ("counts", "how many steps on rlv7",
     {"pattern": r"\b(7|seven)\b"}),
    ("counts", "okay so how many ops does hsl4 have",
     {"pattern": r"\b(6|six)\b"}),
    ("counts", "um how many different tools for rlh3",
     {"pattern": r"\b(6|six)\b"}),
    ("counts", "hgs9 how many tools is that in total",
     {"pattern": r"\b(6|six)\b"}),
    ("counts", "how many different part numbers are on the rlv7",
     {"pattern": r"\b(7|seven)\b"}),
    ("counts", "on the recliner handle how many pivot bushings go in",
     {"pattern": r"\b(2|two)\b"}),
    # ---------------------------------------------------------------- products_using (6)
    ("products_using", "which products need the arbor press",
     {"pattern": w("rlv7", "rlh3", "hgs9"), "none": ["hsl4"]}),
    ("products_using", "okay so who uses the spring hook what products",
     {"pattern": w("rlv7", "rlh3", "hsl4"), "none": ["hgs9"]}),
    ("products_using", "um the snap fixture which products is that on",
     {"pattern": w("rlh3", "hsl4", "hgs9"), "none": ["rlv7"]}),
    ("products_using", "what do we build that needs the force gauge",
     {"pattern": w("rlv7", "rlh3"), "none": ["hsl4", "hgs9"]}),
    ("products_using", "which products take part p16234",
     {"pattern": w("hsl4", "hgs9"), "none": ["rlv7", "rlh3"]}),
    ("products_using", "the return spring which products have that in them",
     {"pattern": w("rlv7", "rlh3"), "none": ["hsl4", "hgs9"]}),
    # ---------------------------------------------------------------- loose_step (6)
    ("loose_step", "um on rlv7 which step number is it where the cable thing gets riveted on",
     {"pattern": r"\b(5|five)\b"}),
    ("loose_step", "on rlv7 when the soft grip goes over the end of the handle what tool is that",
     {"all": ["grip press"]}),
    ("loose_step", "what do i use on the recliner handle when the cover gets snapped over",
     {"all": ["snap fixture"]}),
    ("loose_step", "okay so on hsl4 what do they push the plunger in with",
     {"all": ["plunger press"]}),
    ("loose_step", "hsl4 the part where the little clips go in the side slots which tool",
     {"all": ["clip pliers"]}),
    ("loose_step", "on hgs9 when we put the grease inside the tube what do we use for that",
     {"all": ["grease brush"]}),
    # ---------------------------------------------------------------- part_ref (5)
    ("part_ref", "what is p16225 for",
     {"all": ["rivet"]}),
    ("part_ref", "how many of part p16234 go into one hgs9",
     {"pattern": r"\b(2|two)\b"}),
    ("part_ref", "um p16231 what is that part",
     {"all": ["lock plunger"]}),
    ("part_ref", "which step uses p16238",
     {"all": ["Lubricate bore"]}),
    ("part_ref", "okay how many p16221 does the rlh3 take",
     {"pattern": r"\b(2|two)\b"}),
    # ---------------------------------------------------------------- refuse (8)
    ("refuse", "how long does it take to build one hsl4",
     {"refuse": True}),
    ("refuse", "on hsl4 how many seconds is fitting the plunger spring",
     {"refuse": True}),
    ("refuse", "what's the release force limit we're checking against on the rlv7 test",
     {"refuse": True}),
    ("refuse", "um who supplies the grip cover for rlv7",
     {"refuse": True}),
    ("refuse", "what colour is the trim collar on hgs9",
     {"refuse": True}),
    ("refuse", "okay how many grams of grease go in the hgs9 bore",
     {"refuse": True}),
    ("refuse", "who signed off revision b of the rlv7 routing",
     {"refuse": True}),
    ("refuse", "whats the target output per shift for the recliner handle",
     {"refuse": True}),
]


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(c for c, _, _ in Q)))
