"""Write questions.jsonl of the blind540 held-out set (run from this folder).

Expectations follow docs/ as `kb show` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*names: str) -> str:
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{n}\b)" for n in names)


NTR6_TOOLS = ["trigger fixture", "O-ring pick", "seal press", "arbor press", "spring hook",
              "needle-nose pliers", "leak test station"]
MFS3_TOOLS = ["follower nest", "arbor press", "pawl tweezers", "spring hook", "torque driver",
              "grease dispenser", "follower gauge"]
CTV9_TOOLS = ["trigger fixture", "O-ring pick", "spring hook", "arbor press", "leak test station", "label printer"]
NTR6_PARTS = [f"p{n}" for n in range(14340, 14348)]
MFS3_PARTS = [f"p{n}" for n in range(14348, 14355)]
CTV9_PARTS = [f"p{n}" for n in range(14355, 14360)] + ["p14342", "p14345"]

Q = [
    # first_last
    ("first_last", "I'm setting up the NTR6 trigger line. Which operation does the operator start with?",
     {"all": ["Clamp trigger housing"]}),
    ("first_last", "What's the final thing done to an NTR6 before it leaves the station?", {"all": ["Leak test"]}),
    ("first_last", "On the MFS3 follower, what's the opening op?", {"all": ["Load follower body"]}),
    ("first_last", "last op on the MFS3 routing sheet pls", {"all": ["Slide test"]}),
    ("first_last", "For the CTV9 trigger valve, what gets done first on the bench?", {"all": ["Mount valve body"]}),
    ("first_last", "CTV9 - what's the very last step in the instruction?", {"all": ["date code label"]}),
    # product_tools
    ("product_tools", "I'm kitting a bench for NTR6 trigger assembly. Which tools need to be there?",
     {"all": NTR6_TOOLS}),
    ("product_tools", "What tools go into putting an NTR6 trigger together, start to finish?", {"all": NTR6_TOOLS}),
    ("product_tools", "Full tool list for building the MFS3 magazine follower?", {"all": MFS3_TOOLS}),
    ("product_tools", "We're moving the MFS3 to another cell. What equipment has to come along with it?",
     {"all": MFS3_TOOLS}),
    ("product_tools", "What tooling does the CTV9 valve build call for?", {"all": CTV9_TOOLS}),
    # product_parts
    ("product_parts", "What parts go into one NTR6 trigger? Part numbers please.", {"ids": NTR6_PARTS}),
    ("product_parts", "Bill of materials for the MFS3 follower - which part numbers?", {"ids": MFS3_PARTS}),
    ("product_parts", "Which parts do I have to pull from stores to build a CTV9?", {"ids": CTV9_PARTS}),
    ("product_parts", "Which part numbers make up the nail gun trigger?", {"ids": NTR6_PARTS}),
    # before_after
    ("before_after", "On the NTR6, what has to be finished before the contact arm link can go in?",
     {"all": ["Press valve seal", "Fit return spring"]}),
    ("before_after", "Everything that has to be done on an NTR6 before the return spring can be hooked in?",
     {"all": ["Clamp trigger housing", "Mount trigger lever"], "none": ["Insert valve stem", "Press valve seal"]}),
    ("before_after", "NTR6 question: does pressing the valve seal have to wait until the trigger lever is mounted?",
     {"yes": False}),
    ("before_after", "MFS3: which ops does the pusher shoe have to wait for?",
     {"all": ["Fit feed pawl", "constant-force spring"]}),
    ("before_after", "On the MFS3, does the feed pawl need to be on before the constant-force spring goes in?",
     {"yes": False}),
    ("before_after", "For the MFS3, what comes straight after greasing the slide rail?", {"all": ["Slide test"]}),
    ("before_after", "CTV9: what's done just before the leak test?",
     {"all": ["Press end cap"], "none": ["date code label"]}),
    # times
    ("times", "How long does the leak test on the NTR6 take?", {"pattern": r"\b120\b|\b2\s*min"}),
    ("times", "Step 4 on the NTR6, how much time is allowed for that?", {"pattern": r"\b60\b|\b1\s*min"}),
    ("times", "What's the total assembly time for one NTR6 trigger?",
     {"pattern": r"\b340\b|5\s*min\w*\s*(and\s*)?40\s*s"}),
    ("times", "How long is op 40 on the MFS3?", {"pattern": r"\b50\s*s"}),
    ("times", "What's the standard time to grease the rail on an MFS3?", {"pattern": r"\b20\s*s"}),
    ("times", "How long does a complete MFS3 take to build, all ops added up?",
     {"pattern": r"\b215\b|3\s*min\w*\s*(and\s*)?35\s*s"}),
    ("times", "How many seconds for getting the valve stem and its O-rings in on the NTR6?", {"pattern": r"\b45\b"}),
    # counts
    ("counts", "How many steps are there in the NTR6 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many steps does the CTV9 instruction have?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many O-rings go into one CTV9 valve?", {"pattern": r"\b3\b|\bthree\b"}),
    ("counts", "How many different tools does the MFS3 need?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Number of distinct part numbers in an NTR6?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many screws hold the pusher shoe on the MFS3?", {"pattern": r"\b2\b|\btwo\b"}),
    # products_using
    ("products_using", "Which of our products need the arbor press?", {"pattern": both("NTR6", "MFS3", "CTV9")}),
    ("products_using", "We only have the one spring hook. Which products need it?", {"pattern": both("NTR6", "MFS3", "CTV9")}),
    ("products_using", "Which builds go through the leak test station?",
     {"pattern": both("NTR6", "CTV9"), "none": ["MFS3"]}),
    ("products_using", "Which assemblies take the O-rings p14342?", {"pattern": both("NTR6", "CTV9"), "none": ["MFS3"]}),
    ("products_using", "Roll pin p14345 - which products is it fitted on?",
     {"pattern": both("NTR6", "CTV9"), "none": ["MFS3"]}),
    ("products_using", "The trigger fixture is going out for repair. Which products does that hold up?",
     {"pattern": both("NTR6", "CTV9"), "none": ["MFS3"]}),
    # loose_step
    ("loose_step", "On the NTR6, which step is the one where the seal gets pushed down flush with the housing?",
     {"pattern": r"Press valve seal|step 3\b"}),
    ("loose_step", "On the MFS3, what tool do I use for the job where the spring is wound onto its drum?",
     {"all": ["spring hook"]}),
    ("loose_step", "CTV9: at which step does the plunger get its spring?", {"pattern": r"Fit plunger spring|step 3\b"}),
    ("loose_step", "NTR6: which step is it where the pin gets pressed through the lever?",
     {"pattern": r"Mount trigger lever|step 4\b"}),
    ("loose_step", "Which MFS3 op is where the pawl gets hung on its pin?",
     {"pattern": r"Fit feed pawl|op\s*30\b|step 3\b"}),
    ("loose_step", "Which CTV9 step hooks the valve up to shop air?", {"pattern": r"Leak test|step 5\b"}),
    # part_ref
    ("part_ref", "What is p14346 for?", {"all": ["return spring"]}),
    ("part_ref", "How many p14353 go into one MFS3?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "Where does p14350 get fitted?", {"all": ["feed pawl"]}),
    ("part_ref", "Got a bin labelled p14358 - what is it?", {"all": ["end cap"]}),
    ("part_ref", "How many of p14342 does one NTR6 use?", {"pattern": r"\b2\b|\btwo\b"}),
    # refuse
    ("refuse", "How long does the leak test take on the CTV9?", {"refuse": True}),
    ("refuse", "What torque are the MFS3 pusher shoe screws tightened to?", {"refuse": True}),
    ("refuse", "What's the total build time for a CTV9?", {"refuse": True}),
    ("refuse", "Who supplies the trigger lever for the NTR6?", {"refuse": True}),
    ("refuse", "What's the spring rate of the NTR6 return spring?", {"refuse": True}),
    ("refuse", "Which product uses the crimping tool?", {"refuse": True}),
    ("refuse", "How long does fitting the plunger spring on the CTV9 take?", {"refuse": True}),
    ("refuse", "What's the first step for the coil magazine follower CMF5?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(c for c, _, _ in Q)))
