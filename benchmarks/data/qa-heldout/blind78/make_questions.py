"""Write questions.jsonl of the blind78 held-out set (run from this folder). Expectations follow
docs/ as `kb show` prints them (times in seconds as stored)."""

import json
from pathlib import Path


def both(*ids):
    """Whole-word match of every product ID, in any order."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = [
    # first_last
    ("first_last", "gtm4 whats the first thing u do", {"all": ["Press gear post"]}),
    ("first_last", "Last operation of the bass drum pedal BDP2?", {"all": ["Stroke test"]}),
    ("first_last", "with which step the piano key action is started", {"all": ["Clamp key lever"]}),
    ("first_last", "PKA8 final op pls", {"all": ["Regulate let-off"]}),
    ("first_last", "On snare strainer, what is doing first", {"all": ["Clamp strainer body"]}),
    ("first_last", "how does SNS5 end, which operation is at the end", {"all": ["Throw-off function test"]}),
    # product_tools
    ("product_tools", "which tools I need for the GTM4 tuner",
     {"all": ["bushing press", "shaft pliers", "grease syringe", "torque driver", "torque gauge"]}),
    ("product_tools", "tool list for bass drum pedal",
     {"all": ["pedal fixture", "arbor press", "torque driver", "chain tool", "spring hook", "drum key", "stroke tester"]}),
    ("product_tools", "What tooling is used to build PKA8?",
     {"all": ["key frame jig", "glue applicator", "arbor press", "capstan wrench", "torque driver", "flange spacer", "regulating tool"]}),
    ("product_tools", "sns5 all tools",
     {"all": ["strainer fixture", "pin press", "spring hook", "knob driver", "torque driver", "cord needle", "stroke tester"]}),
    ("product_tools", "for the guitar tuning machine, which equipment do we use over all steps",
     {"all": ["bushing press", "shaft pliers", "grease syringe", "torque driver", "torque gauge"]}),
    # product_parts
    ("product_parts", "Which parts go into GTM4?",
     {"ids": ["p7301", "p7302", "p7303", "p7304", "p7305", "p7306", "p7307", "p7308", "p7309"]}),
    ("product_parts", "bdp2 bill of material, all part numbers",
     {"ids": ["p7311", "p7312", "p7313", "p7314", "p7315", "p7316", "p7317", "p7318", "p7309"]}),
    ("product_parts", "give me every component of the piano key action",
     {"ids": ["p7321", "p7322", "p7323", "p7324", "p7325", "p7326", "p7327", "p7328"]}),
    ("product_parts", "what parts are needed for snare strainer SNS5",
     {"ids": ["p7331", "p7332", "p7333", "p7334", "p7335", "p7336", "p7337", "p7338", "p7309"]}),
    # before_after
    ("before_after", "GTM4: what has to be finished directly before attaching the tuning button",
     {"all": ["Grease gears", "Fit string post"], "none": ["Close cover plate", "Turning torque test"]}),
    ("before_after", "after pressing the gear post on gtm4, which steps can come next?",
     {"all": ["Insert worm shaft", "Fit string post"], "none": ["Close cover plate", "Turning torque test"]}),
    ("before_after", "Everything that must be done before closing the cover plate of GTM4",
     {"all": ["Press gear post", "Insert worm shaft", "Grease gears", "Fit string post", "Attach tuning button"],
      "none": ["Turning torque test"]}),
    ("before_after", "bdp2 chain drive connect - which ops right before it",
     {"all": ["Attach footboard", "Install drive shaft"], "none": ["Hook return spring", "Mount beater", "Stroke test"]}),
    ("before_after", "On the drum pedal, must the hinge axle be fitted before the drive shaft is installed?",
     {"yes": False}),
    ("before_after", "snare strainer: what comes before the butt plate is attached (direct)",
     {"all": ["Fit cam spring", "Mount tension knob"], "none": ["Thread snare cord", "Throw-off function test"]}),
    ("before_after", "PKA8 what's the step right after the key bushings are glued",
     {"all": ["Insert key weights"], "none": ["Regulate let-off"]}),
    # times
    ("times", "how long takes step 4 of GTM4", {"pattern": r"\b45\b"}),
    ("times", "Total time for guitar tuner GTM4?", {"pattern": r"\b370\b"}),
    ("times", "gtm4 time for putting the tuning button on", {"pattern": r"\b60\b|\b1 min"}),
    ("times", "BDP2 op 40 duration", {"pattern": r"\b50\b"}),
    ("times", "how much time is whole bass drum pedal assembly", {"pattern": r"\b335\b"}),
    ("times", "sns5 the butt plate step, how many seconds", {"pattern": r"\b120\b"}),
    ("times", "what is the total assembly time of the snare strainer", {"pattern": r"\b480\b|\b8 min"}),
    # counts
    ("counts", "how many steps in BDP2", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "number of operations for the piano key action?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "GTM4 how many different tools", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many tools does the snare strainer need", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many key weights go in one PKA8 key", {"pattern": r"\b3\b|\bthree\b"}),
    ("counts", "bdp2 how many shaft bearings are pressed in", {"pattern": r"\b2\b|\btwo\b"}),
    # products_using
    ("products_using", "which products use the torque driver",
     {"pattern": both("gtm4", "bdp2", "pka8", "sns5")}),
    ("products_using", "arbor press is needed for which products?",
     {"pattern": both("bdp2", "pka8"), "none": ["gtm4", "sns5"]}),
    ("products_using", "where do we use part p7309", {"pattern": both("gtm4", "bdp2", "sns5"), "none": ["pka8"]}),
    ("products_using", "spring hook - in which products", {"pattern": both("bdp2", "sns5"), "none": ["gtm4", "pka8"]}),
    ("products_using", "Which assemblies are tested on the stroke tester",
     {"pattern": both("bdp2", "sns5"), "none": ["gtm4", "pka8"]}),
    ("products_using", "what product needs a bushing press", {"pattern": both("gtm4"), "none": ["bdp2", "pka8", "sns5"]}),
    # loose_step
    ("loose_step", "gtm4 the bit where grease is put on the worm", {"all": ["Grease gears"]}),
    ("loose_step", "BDP2 which op is the one where the chain gets hooked up", {"all": ["Connect chain drive"]}),
    ("loose_step", "in the piano key, the step where lead weights are pushed into the key", {"all": ["Insert key weights"]}),
    ("loose_step", "snare strainer step where the cord is pulled thru the slots", {"all": ["Thread snare cord"]}),
    ("loose_step", "PKA8 which step glues the felt in", {"all": ["Glue key bushings"]}),
    ("loose_step", "the drum pedal operation where the beater goes into holder", {"all": ["Mount beater"]}),
    # part_ref
    ("part_ref", "what is p7316 for", {"pattern": r"chain"}),
    ("part_ref", "how many of p7328 are used", {"pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "p7309 what is it", {"pattern": r"M2 screw"}),
    ("part_ref", "in which step goes p7334", {"all": ["Fit cam spring"]}),
    ("part_ref", "how many p7322 needed", {"pattern": r"\b2\b|\btwo\b"}),
    # refuse
    ("refuse", "how long does attaching the hammer take on PKA8", {"refuse": True}),
    ("refuse", "total cycle time of the piano key action?", {"refuse": True}),
    ("refuse", "what torque for the button screw on the guitar tuner", {"refuse": True}),
    ("refuse", "how much does one bass drum pedal cost", {"refuse": True}),
    ("refuse", "who is the supplier of the snare cord", {"refuse": True}),
    ("refuse", "which brand of gear grease we should use in GTM4", {"refuse": True}),
    ("refuse", "how many operators are working on the BDP2 line", {"refuse": True}),
    ("refuse", "what colour is the footboard of the drum pedal", {"refuse": True}),
]

if __name__ == "__main__":
    with open(Path(__file__).resolve().parent / "questions.jsonl", "w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
