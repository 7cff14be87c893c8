"""Write questions.jsonl of the blind334 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(a: str, b: str) -> str:
    """Whole-word pattern: both products named, anywhere in the answer."""
    return rf"(?s)(?=.*\b{a}\b)(?=.*\b{b}\b)"


Q = [
    # first_last (6)
    ("first_last", "I'm setting up the PSL3 strainer lid station this morning. What's the very first thing the operator does?",
     {"all": ["Load lid"]}),
    ("first_last", "On the twist-lock lid TLK2, which job closes out the build?", {"all": ["Leak check"]}),
    ("first_last", "Where does the MSC4 shaft seal routing begin?", {"all": ["Load gland plate"]}),
    ("first_last", "What's the last thing done to an MSC4 seal cartridge before it leaves the cell?",
     {"all": ["Air decay test"]}),
    ("first_last", "New guy on the lip seal line asks what he starts an LSS5 with. What do I tell him?",
     {"all": ["Load seal case"]}),
    ("first_last", "psl3 - final operation?", {"all": ["Pressure test"]}),
    # product_tools (5)
    ("product_tools", "I'm stocking the bench for PSL3 lids. Which tools do I need over the whole job?",
     {"all": ["lid fixture", "O-ring pick", "insert press", "torque driver", "leak test bench"]}),
    ("product_tools", "List every tool that gets used building the TLK2 twist-lock lid.",
     {"all": ["lid fixture", "window press", "O-ring pick", "snap pliers", "rubber mallet", "leak test bench"]}),
    ("product_tools", "What tooling does the MSC4 mechanical seal call for from start to finish?",
     {"all": ["seal fixture", "seal press", "sleeve mandrel", "torque driver", "snap pliers", "seal test rig"]}),
    ("product_tools", "Our LSS5 station is being moved. Which tools have to go with it?",
     {"all": ["seal fixture", "seal press", "marking stamp", "spring cone", "inspection magnifier"]}),
    ("product_tools", "Does anybody on the TLK2 lid need the torque driver at any point?", {"yes": False}),
    # product_parts (4)
    ("product_parts", "Give me the full parts list for one PSL3 lid, with part numbers.",
     {"ids": ["p10920", "p10921", "p10922", "p10923", "p10924", "p10925"]}),
    ("product_parts", "What parts go into a TLK2?",
     {"ids": ["p10926", "p10927", "p10921", "p10928", "p10929"]}),
    ("product_parts", "Which part numbers do I have to kit for a single MSC4 seal?",
     {"ids": ["p10930", "p10931", "p10932", "p10933", "p10934", "p10935", "p10925", "p10936"]}),
    ("product_parts", "Stores wants the bill of parts for the LSS5 lip seal. What's on it?",
     {"ids": ["p10937", "p10938", "p10939"]}),
    # before_after (7)
    ("before_after", "On PSL3, the clamp knobs are next. Which operations have to be done before I can put them on?",
     {"all": ["Set threaded inserts", "Mount locking ring"], "none": ["Pressure test"]}),
    ("before_after", "If the brass inserts on a PSL3 haven't been set yet, which later operations are held up, directly or down the line?",
     {"all": ["Fit clamp knobs", "Pressure test"], "none": ["Fit lid O-ring"]}),
    ("before_after", "MSC4, op 50 where the sleeve goes into the gland: what does that step wait for?",
     {"all": ["Press stationary seat", "Mount rotating head"], "none": ["Fit collar screws", "Air decay test"]}),
    ("before_after", "On the MSC4, does pressing the stationary seat have to wait until the sleeve O-ring is fitted?",
     {"yes": False}),
    ("before_after", "Before anyone inspects the lip on an LSS5, what all has to be finished?",
     {"all": ["Load seal case", "Bond rubber lip", "Stamp date code", "Fit garter spring"]}),
    ("before_after", "TLK2: the bayonet lugs are snapped on. What's the next job?",
     {"all": ["Clip turning handle"], "none": ["Press viewing window"]}),
    ("before_after", "Once the garter spring is in on the LSS5, what comes after it?",
     {"all": ["Inspect lip"], "none": ["Load seal case"]}),
    # times (7)
    ("times", "How long does heat-setting the brass inserts take on the PSL3?", {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "What's the total assembly time for one PSL3 lid, all steps added up?",
     {"pattern": r"\b385\b|\b6 ?min\w*,? (and )?25 ?s"}),
    ("times", "MSC4 op 40, mounting the rotating head: how many seconds is that?", {"pattern": r"\b45\b"}),
    ("times", "How long is step 5 on the MSC4 sheet?", {"pattern": r"\b40\b"}),
    ("times", "If I add up every operation on the MSC4 routing, how much time is that?",
     {"pattern": r"\b300\b|\b5 ?min"}),
    ("times", "On the LSS5, how long do we hold for bonding the rubber lip?", {"pattern": r"\b120\b|\b2 ?min"}),
    ("times", "What does one LSS5 lip seal take in total, start to finish?",
     {"pattern": r"\b245\b|\b4 ?min\w*,? (and )?5 ?s"}),
    # counts (6)
    ("counts", "How many operations are on the PSL3 routing?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "Number of steps on the MSC4 sheet?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many different tools are needed to build a PSL3?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many separate tools does the MSC4 use?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "Counting every knob, insert and screw, how many individual pieces go into one PSL3 lid?",
     {"pattern": r"\b9\b|\bnine\b"}),
    ("counts", "How many steps is the LSS5 instruction?", {"pattern": r"\b5\b|\bfive\b"}),
    # products_using (6)
    ("products_using", "The torque driver is going out for calibration. Which products will that hold up?",
     {"pattern": both("PSL3", "MSC4"), "none": ["TLK2", "LSS5"]}),
    ("products_using", "Which of our products need the seal press?",
     {"pattern": both("MSC4", "LSS5"), "none": ["PSL3", "TLK2"]}),
    ("products_using", "The lid O-ring p10921 is on back order. Which products does it go into?",
     {"pattern": both("PSL3", "TLK2"), "none": ["MSC4", "LSS5"]}),
    ("products_using", "We're short of the stainless screws p10925. What products use them?",
     {"pattern": both("PSL3", "MSC4"), "none": ["TLK2", "LSS5"]}),
    ("products_using", "Which products go through the leak test bench?",
     {"pattern": both("PSL3", "TLK2"), "none": ["MSC4", "LSS5"]}),
    ("products_using", "Somebody lost the snap pliers. Which products can't be built without them?",
     {"pattern": both("TLK2", "MSC4"), "none": ["PSL3", "LSS5"]}),
    # loose_step (6)
    ("loose_step", "On PSL3, which step is the one where the brass bits get melted into the knob bosses?",
     {"all": ["Set threaded inserts"]}),
    ("loose_step", "TLK2: the step where the clear window gets pushed into the shell. What's it called and what tool does it use?",
     {"all": ["Press viewing window", "window press"]}),
    ("loose_step", "MSC4: at which operation does the carbon head go onto the sleeve together with its spring?",
     {"all": ["Mount rotating head"]}),
    ("loose_step", "On the LSS5, where in the instruction does the date get put on the case?",
     {"all": ["Stamp date code"]}),
    ("loose_step", "For the MSC4, what tool do I use when the ceramic seat gets pushed into the gland?",
     {"all": ["seal press"]}),
    ("loose_step", "LSS5: the bit where the spring is stretched over the cone and snaps into the groove. Which step is that?",
     {"all": ["Fit garter spring"]}),
    # part_ref (5)
    ("part_ref", "What is p10928 for?", {"all": ["bayonet lug"]}),
    ("part_ref", "How many of p10936 go into one MSC4?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "Part p10922, what is it and in which step is it used?",
     {"all": ["brass insert", "Set threaded inserts"]}),
    ("part_ref", "Found a bag of p10939 on the bench. Where does that part go?", {"all": ["garter spring"]}),
    ("part_ref", "Which MSC4 step uses p10933?", {"all": ["Fit sleeve O-ring"]}),
    # refuse (8)
    ("refuse", "How long does the leak check on the TLK2 take?", {"refuse": True}),
    ("refuse", "What torque do the screws on the PSL3 clamp knobs get tightened to?", {"refuse": True}),
    ("refuse", "What test pressure do we hold during the PSL3 pressure test?", {"refuse": True}),
    ("refuse", "Which brand of grease goes on the MSC4 seal faces?", {"refuse": True}),
    ("refuse", "How long is the air decay test on the KSP9 seal cartridge?", {"refuse": True}),
    ("refuse", "What's the shelf life of the rubber lip rings used on the LSS5?", {"refuse": True}),
    ("refuse", "Who supplies the ceramic seat for the MSC4?", {"refuse": True}),
    ("refuse", "What pressure drop is allowed in the MSC4 air decay test before a seal is rejected?",
     {"refuse": True}),
]


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(c for c, _, _ in Q)))
