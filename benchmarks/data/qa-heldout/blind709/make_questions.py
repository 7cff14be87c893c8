"""Write questions.jsonl of the blind709 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*ids):
    """Whole-word match of every product ID, in any order."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = [
    # first_last
    ("first_last", "okay so whats the very first thing you do on krs5", {"all": ["Clamp kickstand leg"]}),
    ("first_last", "um what do we wrap up fpj7 with at the end", {"all": ["Fold test"]}),
    ("first_last", "last operation on the ksc2 spring pack", {"all": ["Check preload"]}),
    ("first_last", "how does ppa6 start off whats step one", {"all": ["Clamp bracket"]}),
    ("first_last", "okay and the final step for krs5 is what", {"all": ["Snap-back test"]}),
    ("first_last", "uh which op kicks off the fpj7 routing", {"all": ["Load peg body"]}),
    # product_tools
    ("product_tools", "what tools do i need to have at the station for krs5",
     {"all": ["leg fixture", "arbor press", "grease gun", "pin punch", "spring puller", "torque wrench", "snap-back gauge"]}),
    ("product_tools", "um give me every tool that the fpj7 footpeg pin uses",
     {"all": ["peg nest", "magnetic pick", "arbor press", "alignment drift", "circlip pliers", "grease gun", "detent force gauge"]}),
    ("product_tools", "okay so for ksc2 which tools are we using all of them",
     {"all": ["leg fixture", "rivet press", "spring puller", "sleeve cone", "spring scale"]}),
    ("product_tools", "list the tooling for ppa6 please",
     {"all": ["bench vise", "hand reamer", "alignment drift", "washer cone", "circlip pliers", "feeler gauge"]}),
    ("product_tools", "so the kickstand return spring set what tools does that whole job take",
     {"all": ["leg fixture", "arbor press", "grease gun", "pin punch", "spring puller", "torque wrench", "snap-back gauge"]}),
    # product_parts
    ("product_parts", "what parts go into krs5 all the part numbers",
     {"ids": ["p17160", "p17161", "p17162", "p17163", "p17164", "p17165", "p17166"]}),
    ("product_parts", "um which parts does fpj7 need from start to finish",
     {"ids": ["p17170", "p17171", "p17172", "p17161", "p17173", "p17174", "p17162"]}),
    ("product_parts", "okay whats the parts list for the ksc2 spring pack",
     {"ids": ["p17167", "p17168", "p17169", "p17175", "p17176"]}),
    ("product_parts", "give me the part numbers i have to kit for ppa6",
     {"ids": ["p17177", "p17173", "p17178", "p17179"]}),
    # before_after
    ("before_after", "okay what has to be finished right before the return springs get hooked on krs5",
     {"all": ["Grease bushing bore", "Drive spring hanger pin"], "none": ["Tighten pivot bolt", "Snap-back test"]}),
    ("before_after", "on krs5 can the guy drive the hanger pin in before the pivot bushing has been pressed",
     {"yes": True}),
    ("before_after", "so ppa6 once the wave washers are on whats the next thing",
     {"all": ["Fit circlips"], "none": ["Clamp bracket", "Ream pin bore"]}),
    ("before_after", "um what needs to be done before the pivot pin goes in on fpj7",
     {"all": ["Fit detent spring", "Press pivot bushings"], "none": ["Fit retaining clip", "Grease pivot", "Fold test"]}),
    ("before_after", "fpj7 everything that has to be done before the retaining clip not just the one right before all of it",
     {"all": ["Load peg body", "Insert detent ball", "Fit detent spring", "Press pivot bushings", "Insert pivot pin"],
      "none": ["Grease pivot", "Fold test"]}),
    ("before_after", "whats the very next step after pressing the bushings in on fpj7",
     {"all": ["Insert pivot pin"], "none": ["Insert detent ball", "Fit detent spring", "Load peg body"]}),
    ("before_after", "ksc2 uh after the inner spring is hooked what do you do next",
     {"all": ["Hook outer spring"], "none": ["Mount spring plate", "Rivet hanger post"]}),
    # times
    ("times", "how long does pressing in the bushing take on krs5", {"pattern": r"\b90\b|1\.5 ?min"}),
    ("times", "okay step three on krs5 how many seconds is that", {"pattern": r"\b25\b"}),
    ("times", "whats the total time for krs5 all the steps added up", {"pattern": r"\b420\b|\b7 ?min"}),
    ("times", "op fifty on fpj7 how long does that one take", {"pattern": r"\b30\b"}),
    ("times", "um total cycle time for fpj7 start to end", {"pattern": r"\b185\b"}),
    ("times", "the check where they measure the play on the pin for ppa6 how long is that",
     {"pattern": r"\b120\b|\b2 ?min"}),
    ("times", "how much time does ppa6 take in total", {"pattern": r"\b340\b|5 ?min\w* (and )?40"}),
    # counts
    ("counts", "how many steps are there in krs5", {"pattern": r"\b(7|seven)\b"}),
    ("counts", "okay so how many operations does ksc2 have", {"pattern": r"\b(6|six)\b"}),
    ("counts", "how many different part numbers go into fpj7", {"pattern": r"\b(7|seven)\b"}),
    ("counts", "um how many tools does ppa6 use", {"pattern": r"\b(6|six)\b"}),
    ("counts", "how many return springs do we put on one krs5", {"pattern": r"\b(2|two)\b"}),
    ("counts", "ksc2 how many different tools is that", {"pattern": r"\b(5|five)\b"}),
    # products_using
    ("products_using", "which products use the arbor press", {"pattern": both("KRS5", "FPJ7"), "none": ["KSC2", "PPA6"]}),
    ("products_using", "okay what jobs need the spring puller", {"pattern": both("KRS5", "KSC2"), "none": ["FPJ7", "PPA6"]}),
    ("products_using", "um where do we use circlip pliers which products",
     {"pattern": both("FPJ7", "PPA6"), "none": ["KRS5", "KSC2"]}),
    ("products_using", "which products is part p17161 used in", {"pattern": both("KRS5", "FPJ7"), "none": ["KSC2", "PPA6"]}),
    ("products_using", "what products take p17173", {"pattern": both("FPJ7", "PPA6"), "none": ["KRS5", "KSC2"]}),
    ("products_using", "so the leg fixture which products is that for", {"pattern": both("KRS5", "KSC2"), "none": ["FPJ7", "PPA6"]}),
    # loose_step
    ("loose_step", "on krs5 the bit where the springs get stretched over to the frame bracket what tool is that",
     {"all": ["spring puller"]}),
    ("loose_step", "fpj7 the part where you drop the little ball in what do they use for it", {"all": ["magnetic pick"]}),
    ("loose_step", "ksc2 when the rubber thing slides over the springs which tool", {"all": ["sleeve cone"]}),
    ("loose_step", "ppa6 the step where you bring the bore up to size what tool do i grab", {"all": ["hand reamer"]}),
    ("loose_step", "krs5 the one where you torque it down to forty newton meters what parts go in there",
     {"ids": ["p17165", "p17166"]}),
    ("loose_step", "um on fpj7 the step where they flip the peg up and down ten times whats that called",
     {"all": ["Fold test"]}),
    # part_ref
    ("part_ref", "what is p17164 for", {"all": ["return spring"]}),
    ("part_ref", "how many of p17161 go into fpj7", {"pattern": r"\b(2|two)\b"}),
    ("part_ref", "okay whats p17178", {"all": ["wave washer"]}),
    ("part_ref", "p17168 which step uses that one", {"all": ["hanger post"]}),
    ("part_ref", "um how many of part p17179 in ppa6", {"pattern": r"\b(2|two)\b"}),
    # refuse
    ("refuse", "who supplies the return springs for krs5", {"refuse": True}),
    ("refuse", "whats the spring rate on the ksc2 inner spring", {"refuse": True}),
    ("refuse", "how long does the preload check take on ksc2", {"refuse": True}),
    ("refuse", "okay total time for ksc2 all the steps", {"refuse": True}),
    ("refuse", "what colour is the footpeg body on fpj7", {"refuse": True}),
    ("refuse", "um how many krs5 units do we build per shift", {"refuse": True}),
    ("refuse", "what diameter is the hand reamer on ppa6", {"refuse": True}),
    ("refuse", "how much does the footpeg pivot pin cost", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
