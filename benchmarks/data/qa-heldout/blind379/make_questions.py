"""Write questions.jsonl of the blind379 held-out set (run from this folder).

    python make_questions.py

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
Products are matched by whole-word lookaheads accepting the ID or the kind; products that do not use an
item are listed under `none`.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

KIND = {
    "WRP4": "window regulator pulley",
    "CEC7": "cable end clip",
    "CIP5": "cable idler pulley",
    "CRC3": "cable retaining clip",
}


def products(*ids):
    look = "".join(rf"(?=.*\b({i}|{KIND[i]})\b)" for i in ids)
    return {"pattern": "(?s)" + look, "none": [i for i in KIND if i not in ids]}


WRP4_TOOLS = ["pulley nest", "arbor press", "circlip pliers", "sleeve mandrel", "grease dispenser",
              "torque wrench", "spin tester"]
CEC7_TOOLS = ["clip fixture", "spring inserter", "arbor press", "crimping tool", "grease dispenser",
              "pull tester", "laser marker"]
CIP5_TOOLS = ["bracket fixture", "arbor press", "sleeve mandrel", "torque wrench", "spring hook",
              "dial gauge", "label printer"]
CRC3_TOOLS = ["clip fixture", "spring inserter", "spring hook", "pressure roller", "closing pliers",
              "label printer"]

Q = [
    # first_last
    ("first_last", "whats the very first thing i do when i start building a WRP4?", {"all": ["Load pulley hub"]}),
    ("first_last", "And on the WRP4, what's the job right at the end?", {"all": ["Spin test"]}),
    ("first_last", "last thing we do to a CEC7 clip on this line?", {"all": ["Mark lot code"]}),
    ("first_last", "Where do I begin on the idler pulley CIP5?", {"all": ["Clamp pulley bracket"]}),
    ("first_last", "CIP5 - which step wraps it up?", {"all": ["Stick inspection label"]}),
    ("first_last", "What's step one for the retaining clip CRC3?", {"all": ["Load clip base"]}),
    # product_tools
    ("product_tools", "Which tools do I need laid out for the whole WRP4 job?", {"all": WRP4_TOOLS}),
    ("product_tools", "what tools get used on the CEC7 cable end clip", {"all": CEC7_TOOLS}),
    ("product_tools", "I'm setting up the CIP5 bench tomorrow. What tools should be there?", {"all": CIP5_TOOLS}),
    ("product_tools", "tool list for CRC3 please", {"all": CRC3_TOOLS}),
    ("product_tools", "On the CRC3, what do I use to squeeze the lid shut?", {"all": ["closing pliers"]}),
    # product_parts
    ("product_parts", "Which parts go into one WRP4? Part numbers please.",
     {"ids": ["p11660", "p11661", "p11662", "p11663", "p11664", "p11665", "p11666", "p11667"]}),
    ("product_parts", "give me every part number I have to pick for a CEC7",
     {"ids": ["p11668", "p11669", "p11670", "p11671", "p11664"]}),
    ("product_parts", "What bits and pieces make up the CIP5?",
     {"ids": ["p11672", "p11673", "p11661", "p11674", "p11665", "p11666", "p11675", "p11676"]}),
    ("product_parts", "parts for the cable retaining clip CRC3?",
     {"ids": ["p11677", "p11678", "p11669", "p11679", "p11676"]}),
    # before_after
    ("before_after", "On WRP4, what has to be finished just before the bolt goes through the bearing?",
     {"all": ["Fit retaining ring", "Grease cable groove"], "none": ["Press dust cap", "Spin test"]}),
    ("before_after", "WRP4: once the groove is greased, what's the next step?",
     {"all": ["Install shoulder bolt"], "none": ["Press dust cap", "Spin test"]}),
    ("before_after", "Is it ok to crimp the ferrule on a CEC7 before the release button has been put on?",
     {"yes": True}),
    ("before_after", "For CEC7, what all has to be done before we can do the pull check?",
     {"all": ["Load clip body", "Insert locking springs", "Fit release button", "Crimp cable ferrule",
              "Seat ferrule", "Grease ferrule seat"], "none": ["Mark lot code"]}),
    ("before_after", "CIP5: right after the spacer goes in between the bearings, what do I do?",
     {"all": ["Bolt wheel to bracket"], "none": ["Hook tension spring", "Measure runout", "Stick inspection label"]}),
    ("before_after", "what do I have to get done on the CRC3 before I'm allowed to shut the lid?",
     {"all": ["Hook locking spring", "Apply foam pad"], "none": ["Function check", "Apply inspection label"]}),
    ("before_after", "Does the foam pad on CRC3 need to be on before the function check is done?", {"yes": True}),
    # times
    ("times", "How long does pressing the bearing into the WRP4 hub take?", {"pattern": r"\b45\b"}),
    ("times", "time for step 6 on WRP4?", {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "If I add up the times of every WRP4 step, what do I get?", {"pattern": r"\b405\b|\b6\.75\s*min"}),
    ("times", "how many seconds is op 40 on the CEC7", {"pattern": r"\b50\b"}),
    ("times", "Sum of all the step times on CEC7?", {"pattern": r"\b207\b|\b3\.45\s*min"}),
    ("times", "How long should checking the wobble of the CIP5 wheel with the gauge take?", {"pattern": r"\b45\b"}),
    ("times", "whats the total time to build one CIP5 start to finish", {"pattern": r"\b295\b|\b4\.9\d*\s*min"}),
    # counts
    ("counts", "how many steps does the WRP4 have", {"pattern": r"\b(8|eight)\b"}),
    ("counts", "Number of operations on the CEC7 routing sheet?", {"pattern": r"\b(8|eight)\b"}),
    ("counts", "How many different tools does the CIP5 need?", {"pattern": r"\b(7|seven)\b"}),
    ("counts", "how many steps are in the CRC3 instruction?", {"pattern": r"\b(7|seven)\b"}),
    ("counts", "How many locking springs go into one CEC7?", {"pattern": r"\b(2|two)\b"}),
    ("counts", "How many different part numbers does a CRC3 use?", {"pattern": r"\b(5|five)\b"}),
    # products_using
    ("products_using", "Which products use the arbor press?", products("WRP4", "CEC7", "CIP5")),
    ("products_using", "where do we use the grease dispenser", products("WRP4", "CEC7")),
    ("products_using", "Which of our products need a spring hook?", products("CIP5", "CRC3")),
    ("products_using", "what products is the label printer needed for?", products("CIP5", "CRC3")),
    ("products_using", "Part p11669, which products is it in?", products("CEC7", "CRC3")),
    ("products_using", "p11661 - what assemblies use that one?", products("WRP4", "CIP5")),
    # loose_step
    ("loose_step", "On the WRP4, which step is the one where the plastic collar slides over the edge of the hub?",
     {"pattern": r"mount guide sleeve|\bstep\s*4\b"}),
    ("loose_step", "WRP4 - at what point do we check how easily the pulley turns?",
     {"pattern": r"spin test|\bstep\s*8\b"}),
    ("loose_step", "CEC7, what tool do I use to squash the little metal end onto the cable?",
     {"all": ["crimping tool"]}),
    ("loose_step", "in which CEC7 step do we yank on the cable to see whether the clip lets go?",
     {"pattern": r"pull test|\bop(eration)?\s*70\b"}),
    ("loose_step", "On CIP5 what tool is for putting on the spring that goes between the bracket and the arm?",
     {"all": ["spring hook"]}),
    ("loose_step", "the sticky pad underneath the CRC3 - which step is that?",
     {"pattern": r"apply foam pad|\bstep\s*4\b"}),
    # part_ref
    ("part_ref", "what is p11663 for?", {"all": ["guide sleeve"]}),
    ("part_ref", "How many of p11661 go into one CIP5?", {"pattern": r"\b(2|two)\b"}),
    ("part_ref", "p11679 - what is that part?", {"all": ["foam pad"]}),
    ("part_ref", "what's p11670? which step uses it", {"all": ["release button"]}),
    ("part_ref", "In which step is p11674 fitted?", {"pattern": r"insert spacer sleeve|\bstep\s*3\b"}),
    # refuse
    ("refuse", "How long does shutting the lid take on the CRC3?", {"refuse": True}),
    ("refuse", "What's the total build time of a CRC3?", {"refuse": True}),
    ("refuse", "What torque do I set on the wrench for the WRP4 bolt?", {"refuse": True}),
    ("refuse", "what's the most runout the CIP5 wheel is allowed to have?", {"refuse": True}),
    ("refuse", "Who supplies the ball bearings we use?", {"refuse": True}),
    ("refuse", "What laser power do we mark the CEC7 lot code with?", {"refuse": True}),
    ("refuse", "How many WRP4 pulleys are we supposed to make per shift?", {"refuse": True}),
    ("refuse", "how long does painting the CIP5 bracket take?", {"refuse": True}),
]


def main() -> None:
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, question, expect in Q:
            fh.write(json.dumps({"category": cat, "question": question, "expect": expect}) + "\n")
    counts = {}
    for cat, _, _ in Q:
        counts[cat] = counts.get(cat, 0) + 1
    print(len(Q), counts)


if __name__ == "__main__":
    main()
