"""Write questions.jsonl of the blind385 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
Products: DSA4 (desk lamp spring arm), LSJ7 (lamp shade joint), SWJ5 (lamp head swivel),
ABK9 (desk lamp base knuckle, no times).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def has(*ids: str) -> str:
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "^" + "".join(rf"(?=[\s\S]*\b{i}\b)" for i in ids)


Q = [
    # first_last (6)
    ("first_last", "Which operation starts off the DSA4 spring arm?", {"all": ["Clamp lower arm tube"]}),
    ("first_last", "what's the very last thing done on LSJ7", {"all": ["Clip on shade"]}),
    ("first_last", "For SWJ5, what is the first operation and what is the last one?",
     {"all": ["Seat swivel housing", "Swivel torque test"]}),
    ("first_last", "What do we finish the ABK9 knuckle with?", {"all": ["Tilt return test"]}),
    ("first_last", "How does assembly of the shade joint LSJ7 begin?", {"all": ["Mount joint yoke"]}),
    ("first_last", "Final operation on DSA4, and the final one on ABK9?", {"all": ["Balance check", "Tilt return test"]}),
    # product_tools (5)
    ("product_tools", "List every tool I need to build DSA4.",
     {"all": ["arm fixture", "spring hook", "rivet press", "torque driver", "cable pull wire", "balance test rig"],
      "none": ["torque wrench", "arbor press"]}),
    ("product_tools", "what tooling goes on the bench for the LSJ7 shade joint?",
     {"all": ["yoke fixture", "tweezers", "arbor press", "torque driver", "torque wrench", "shade clip pliers"],
      "none": ["swivel nest", "spring hook"]}),
    ("product_tools", "Tools for the lamp head swivel SWJ5, please.",
     {"all": ["swivel nest", "arbor press", "tweezers", "torque wrench", "socket spanner", "torque gauge"],
      "none": ["torque driver", "yoke fixture"]}),
    ("product_tools", "Which tools do ABK9 and DSA4 have in common?",
     {"all": ["spring hook", "rivet press", "torque driver", "cable pull wire"],
      "none": ["arm fixture", "base fixture", "balance test rig", "spring scale"]}),
    ("product_tools", "If I set up one cell for LSJ7 and SWJ5, which tools would both of them use?",
     {"all": ["tweezers", "arbor press", "torque wrench"],
      "none": ["torque driver", "yoke fixture", "swivel nest", "torque gauge", "socket spanner", "shade clip pliers"]}),
    # product_parts (4)
    ("product_parts", "Give me the complete parts list for DSA4.",
     {"ids": ["p11760", "p11761", "p11762", "p11763", "p11764", "p11765", "p11766"]}),
    ("product_parts", "Which part numbers do I have to kit for one LSJ7?",
     {"ids": ["p11767", "p11768", "p11769", "p11770", "p11765", "p11771", "p11772", "p11773"]}),
    ("product_parts", "what parts go into the SWJ5 swivel",
     {"ids": ["p11774", "p11775", "p11768", "p11776", "p11777"]}),
    ("product_parts", "Which parts are used in both the spring arm DSA4 and the base knuckle ABK9?",
     {"ids": ["p11761", "p11763", "p11765", "p11766"]}),
    # before_after (7)
    ("before_after", "On DSA4, what has to be finished immediately before the springs can be preloaded?",
     {"all": ["Hook tension springs", "Rivet spring bracket"], "none": ["Thread lamp cable", "Fit elbow hinge"]}),
    ("before_after", "Everything that must already be done on DSA4 before the elbow hinge can go on?",
     {"all": ["Clamp lower arm tube", "Hook tension springs", "Rivet spring bracket", "Preload springs"],
      "none": ["Thread lamp cable", "Balance check"]}),
    ("before_after", "Does the lamp cable have to be threaded through DSA4 before the elbow hinge is fitted?",
     {"yes": False}),
    ("before_after", "LSJ7: once the joint friction is set, what's next?",
     {"all": ["Clip on shade"], "none": ["Fit wave washer", "Join shade bracket"]}),
    ("before_after", "Which steps feed directly into joining the shade bracket on LSJ7?",
     {"all": ["Insert friction discs", "Press pivot bushing"], "none": ["Mount joint yoke", "Fit wave washer"]}),
    ("before_after", "What needs to be done on ABK9 before anyone hooks the counter spring, going all the way back?",
     {"all": ["Clamp base plate", "Rivet knuckle bracket"], "none": ["Route lamp cable", "Fit knuckle screw"]}),
    ("before_after", "On SWJ5, which operation follows inserting the friction disc?",
     {"all": ["Torque retaining cap"], "none": ["Mount lamp socket", "Press in ball stud"]}),
    # times (7)
    ("times", "How long does step 6 on DSA4 take?", {"pattern": r"\b120\b|\b2 min"}),
    ("times", "What's the total assembly time of LSJ7?", {"pattern": r"\b285\b|\b4 min\w* (and )?45\b"}),
    ("times", "Time for op 40 on SWJ5?", {"pattern": r"\b90\b|\b1\.5 min"}),
    ("times", "how many seconds is the balance check on the DSA4 arm", {"pattern": r"\b40\b"}),
    ("times", "If we build one DSA4 and one LSJ7, how much assembly time is that in total?",
     {"pattern": r"\b710\b|\b11 min\w* (and )?50\b"}),
    ("times", "Add up all the step times for SWJ5 for me.", {"pattern": r"\b390\b|\b6\.5 min"}),
    ("times", "On LSJ7, how long does pressing the pivot bushing take?", {"pattern": r"\b40\b"}),
    # counts (6)
    ("counts", "How many steps are in the DSA4 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Number of operations for LSJ7 and for SWJ5?",
     {"pattern": r"^(?=[\s\S]*(\b7\b|\bseven\b))(?=[\s\S]*(\b6\b|\bsix\b))"}),
    ("counts", "How many different tools does LSJ7 need?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how many distinct part numbers are there on DSA4", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many parts does SWJ5 have?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "Blind rivets: how many do one DSA4 and one ABK9 take altogether?", {"pattern": r"\b5\b|\bfive\b"}),
    # products_using (6)
    ("products_using", "Which products use the torque driver?",
     {"pattern": has("DSA4", "LSJ7", "ABK9"), "none": ["SWJ5"]}),
    ("products_using", "Where does the shoulder screw p11765 get used?",
     {"pattern": has("DSA4", "LSJ7", "ABK9"), "none": ["SWJ5"]}),
    ("products_using", "which assemblies need the arbor press",
     {"pattern": has("LSJ7", "SWJ5"), "none": ["DSA4", "ABK9"]}),
    ("products_using", "What products call for friction discs?",
     {"pattern": has("LSJ7", "SWJ5"), "none": ["DSA4", "ABK9"]}),
    ("products_using", "Which of our lamp products need a spring hook at the station?",
     {"pattern": has("DSA4", "ABK9"), "none": ["LSJ7", "SWJ5"]}),
    ("products_using", "The blind rivets p11763 — which products take them?",
     {"pattern": has("DSA4", "ABK9"), "none": ["LSJ7", "SWJ5"]}),
    # loose_step (6)
    ("loose_step", "What do I grab for snapping the shade onto its bracket on LSJ7?", {"all": ["shade clip pliers"]}),
    ("loose_step", "On DSA4, which step is the one where the springs are stretched and hooked onto the bracket?",
     {"all": ["Preload springs"]}),
    ("loose_step", "SWJ5: what part goes on where the cap gets screwed down over the ball?", {"ids": ["p11776"]}),
    ("loose_step", "Which tool is used to feed the cable up through the base on ABK9?", {"all": ["cable pull wire"]}),
    ("loose_step", "how long does adjusting the joint friction take on LSJ7",
     {"pattern": r"\b60\b|\b1 min|\bone minute"}),
    ("loose_step", "What do we use to screw the elbow onto the DSA4 arm?", {"all": ["torque driver"]}),
    # part_ref (5)
    ("part_ref", "What is p11770?", {"all": ["pivot bushing"]}),
    ("part_ref", "How many of p11763 does one ABK9 need?", {"pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "what's p11777 and which product is it in", {"all": ["lamp socket"], "pattern": r"\bSWJ5\b"}),
    ("part_ref", "How many p11761 go into one DSA4?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "At which step is p11779 fitted?", {"all": ["Rivet knuckle bracket"]}),
    # refuse (8)
    ("refuse", "How long does it take to assemble one ABK9?", {"refuse": True}),
    ("refuse", "What torque is the retaining cap on SWJ5 tightened to?", {"refuse": True}),
    ("refuse", "What spring rate do the tension springs in DSA4 have?", {"refuse": True}),
    ("refuse", "Who supplies the lamp shade for LSJ7?", {"refuse": True}),
    ("refuse", "What's the cycle time of the tilt return test on ABK9?", {"refuse": True}),
    ("refuse", "What colour is the shade that goes on LSJ7?", {"refuse": True}),
    ("refuse", "How many DSA4 arms do we build per shift?", {"refuse": True}),
    ("refuse", "What's the first step on the floor lamp FLP2?", {"refuse": True}),
]


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
