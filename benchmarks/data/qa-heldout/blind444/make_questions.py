"""Write questions.jsonl of the blind444 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*ids):
    """A pattern that needs every product ID as a whole word, in any order."""
    return "".join(rf"(?=[\s\S]*\b{i}\b)" for i in ids)


Q = [
    # ------------------------------------------------------------------ first_last
    ("first_last", "I'm about to set up the bench for the quick-release prop mounts. On QPM2, what's the very first thing I do?",
     {"all": ["Clamp mount base"]}),
    ("first_last", "ok so the outrunner bell OMB6 is nearly done on my side, which operation closes the routing out?",
     {"all": ["Final inspection"]}),
    ("first_last", "Building a batch of the folding prop mounts today. What's the last step on FPM4 before it goes in the bin?",
     {"all": ["Check blade swing"]}),
    ("first_last", "New to the vented bells. Where does VMB5 start, what's op one?",
     {"all": ["Load bell shell"]}),
    ("first_last", "for VMB5, what do we wrap up with at the end?",
     {"all": ["Runout check"]}),
    ("first_last", "Quick one on the OMB6 routing sheet - what's the opening operation, the one everything hangs off?",
     {"all": ["Load bell housing"]}),

    # ------------------------------------------------------------------ product_tools
    ("product_tools", "I'm laying out a tool board for the QPM2 station. Can you give me every tool the quick-release mount needs?",
     {"all": ["soft-jaw vise", "arbor press", "tweezers", "collet wrench", "circlip pliers", "torque driver", "go/no-go gauge"]}),
    ("product_tools", "Setting up a cart for FPM4. Which tools do I need over the whole build?",
     {"all": ["assembly fixture", "arbor press", "alignment pin", "torque driver", "blade gauge"]}),
    ("product_tools", "We're moving the OMB6 line to another cell, list all the tooling it uses please",
     {"all": ["press nest", "magnet placement jig", "curing oven", "arbor press", "circlip pliers", "balancing stand",
              "torque driver", "dial indicator"]}),
    ("product_tools", "What equipment has to be at the station to build a VMB5 vented bell start to finish?",
     {"all": ["bell fixture", "magnet placement jig", "bearing press", "arbor press", "curing oven", "balancing stand",
              "dial indicator"]}),
    ("product_tools", "On the folding mount FPM4 one tool seems to come back twice in the steps. Which one is it?",
     {"all": ["assembly fixture"]}),

    # ------------------------------------------------------------------ product_parts
    ("product_parts", "Doing the kitting for QPM2. Which part numbers go into one quick-release mount?",
     {"ids": ["p12740", "p12741", "p12742", "p12743", "p12744", "p12745", "p12746"]}),
    ("product_parts", "stores wants the full parts list for the folding prop mount FPM4, part numbers please",
     {"ids": ["p12747", "p12748", "p12749", "p12757", "p12756"]}),
    ("product_parts", "I'm ordering for the OMB6 bells next month. What parts (with numbers) does that bell use?",
     {"ids": ["p12750", "p12751", "p12752", "p12753", "p12745", "p12754", "p12755", "p12756"]}),
    ("product_parts", "Which components go into the vented motor bell? Give me the part numbers.",
     {"ids": ["p12758", "p12751", "p12759", "p12753", "p12754"]}),

    # ------------------------------------------------------------------ before_after
    ("before_after", "On QPM2 I'm waiting to put the release sleeve in. What has to be finished right before that?",
     {"all": ["Fit spring washer", "Thread shaft collet"], "none": ["Tighten set screws", "Check release action"]}),
    ("before_after", "Once the mount base is clamped on QPM2, which operations can I go to next?",
     {"all": ["Press locking pins", "Thread shaft collet"], "none": ["Install release sleeve", "Tighten set screws"]}),
    ("before_after", "On the QPM2, does threading the shaft collet have to wait until the locking pins are pressed in?",
     {"yes": False}),
    ("before_after", "For the OMB6 bell, what needs to be done before I can put it on the balancing stand (op 60)?",
     {"all": ["Cure magnet adhesive", "Fit shaft circlip"], "none": ["Mount prop adapter", "Final inspection"]}),
    ("before_after", "VMB5: everything that has to happen before the shaft gets pressed in, all of it, not only the step right before.",
     {"all": ["Load bell shell", "Press bearing"], "none": ["Glue magnets", "Cure adhesive", "Balance bell"]}),
    ("before_after", "I just glued the magnets into a VMB5 shell. What comes directly after that?",
     {"all": ["Cure adhesive"], "none": ["Press bearing", "Press shaft"]}),
    ("before_after", "Folding mount FPM4, the blades are hung on the bushings now. What's next?",
     {"all": ["Fit upper plate"], "none": ["Place hub plate", "Press pivot bushings", "Check blade swing"]}),

    # ------------------------------------------------------------------ times
    ("times", "How long is step 4 on QPM2 supposed to take?",
     {"pattern": r"\b60\b|\b1(\.0)? ?min"}),
    ("times", "what's the total work content of one QPM2 mount, all steps added up?",
     {"pattern": r"\b300\b|\b5(\.0)? ?min"}),
    ("times", "Timing the QPM2 line: how much time is allowed for doing up the set screws?",
     {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "On the OMB6 routing sheet, how long does op 30 run?",
     {"pattern": r"\b240\b|\b4(\.0)? ?min"}),
    ("times", "Adding up every operation of the outrunner bell OMB6, what total do you get?",
     {"pattern": r"\b652\b"}),
    ("times", "VMB5 - how much time for putting the magnets in the shell?",
     {"pattern": r"\b180\b|\b3(\.0)? ?min"}),
    ("times", "If one person builds a whole vented bell VMB5 alone, how long is that in total?",
     {"pattern": r"\b720\b|\b12(\.0)? ?min"}),

    # ------------------------------------------------------------------ counts
    ("counts", "How many steps are there in the QPM2 routing?",
     {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "just counting ops on the OMB6 sheet, how many are there?",
     {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many operations does the folding mount FPM4 have?",
     {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different tools do I need for the VMB5?",
     {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "For OMB6, how many distinct part numbers are on it?",
     {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many different tools does FPM4 call for, counting each tool once?",
     {"pattern": r"\b5\b|\bfive\b"}),

    # ------------------------------------------------------------------ products_using
    ("products_using", "Our arbor press is going in for service next week. Which products will that hold up?",
     {"pattern": prods("QPM2", "FPM4", "OMB6", "VMB5")}),
    ("products_using", "Which of our builds need the torque driver?",
     {"pattern": prods("QPM2", "FPM4", "OMB6"), "none": ["VMB5"]}),
    ("products_using", "Lost the circlip pliers somewhere. What products can't we build without them?",
     {"pattern": prods("QPM2", "OMB6"), "none": ["FPM4", "VMB5"]}),
    ("products_using", "the balancing stand is booked all day for R&D, which products does that affect?",
     {"pattern": prods("OMB6", "VMB5"), "none": ["QPM2", "FPM4"]}),
    ("products_using", "We got a bad lot of p12756. Which products use that part?",
     {"pattern": prods("OMB6", "FPM4"), "none": ["QPM2", "VMB5"]}),
    ("products_using", "Supplier says p12745 is on backorder. Where do we use it?",
     {"pattern": prods("QPM2", "OMB6"), "none": ["FPM4", "VMB5"]}),

    # ------------------------------------------------------------------ loose_step
    ("loose_step", "On QPM2 there's the bit where the wavy washer gets dropped over the pins. What tool do I use for that?",
     {"all": ["tweezers"]}),
    ("loose_step", "QPM2 - which step is the one where the sleeve goes on and gets locked with the ring?",
     {"all": ["Install release sleeve"]}),
    ("loose_step", "When we stick the magnets into the OMB6 bell wall, what do we hold them with?",
     {"all": ["magnet placement jig"]}),
    ("loose_step", "How long do we get on OMB6 for the spin-it-and-add-putty step?",
     {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("loose_step", "On the vented bell, where you measure how much the rim wobbles, which tool is that?",
     {"all": ["dial indicator"]}),
    ("loose_step", "For FPM4, which step is it where the screws go through both plates?",
     {"all": ["Drive pivot screws"]}),

    # ------------------------------------------------------------------ part_ref
    ("part_ref", "Found a bag labelled p12743 at the QPM2 station. What is it?",
     {"all": ["collet"]}),
    ("part_ref", "how many p12741 go into one QPM2?",
     {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "On the OMB6 bell, how many of p12756 do I put in?",
     {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "What's p12759 on the vented bell?",
     {"all": ["ball bearing"]}),
    ("part_ref", "Which OMB6 operation uses p12752?",
     {"all": ["Bond arc magnets"]}),

    # ------------------------------------------------------------------ refuse
    ("refuse", "I need to plan the FPM4 shift. How long does one folding mount take to build?",
     {"refuse": True}),
    ("refuse", "What torque do the set screws on QPM2 get tightened to?",
     {"refuse": True}),
    ("refuse", "What temperature should the curing oven be at for the OMB6 magnets?",
     {"refuse": True}),
    ("refuse", "How much does a finished VMB5 bell weigh?",
     {"refuse": True}),
    ("refuse", "Which brand of glue goes on the VMB5 magnets?",
     {"refuse": True}),
    ("refuse", "What does it cost us in parts to make one QPM2?",
     {"refuse": True}),
    ("refuse", "Who supplies the folding blades for FPM4?",
     {"refuse": True}),
    ("refuse", "Can you walk me through assembling the gimbal GMB3?",
     {"refuse": True}),
]


def main() -> None:
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, expect in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": expect}, ensure_ascii=False) + "\n")
    counts = {}
    for cat, _, _ in Q:
        counts[cat] = counts.get(cat, 0) + 1
    print(len(Q), counts)


if __name__ == "__main__":
    main()
