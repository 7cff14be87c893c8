"""Write questions.jsonl of the blind239 held-out set (run from this folder).

Every expectation was checked by hand against the documents in docs/ and `kb show <ID> --json`
(times in seconds as the store keeps them).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

Q = [
    # first_last
    ("first_last", "Name the operation that opens the PGB3 gearbox routing.", {"all": ["Seat ring gear housing"]}),
    ("first_last", "What is the very last thing done on the keyless chuck KLC6?", {"all": ["Check jaw runout"]}),
    ("first_last", "State the first work step for the SDS-plus holder SDS2.", {"all": ["Mount spindle tube"]}),
    ("first_last", "Which operation closes out the AGH5 gear head?", {"all": ["Noise test"]}),
    ("first_last", "With what step does an apprentice begin on KLC6?", {"all": ["Clamp chuck body"]}),
    ("first_last", "Name the final operation in the PGB3 routing.", {"all": ["Run-in test"]}),
    # product_tools
    ("product_tools", "Name every tool an apprentice needs to build the PGB3 gearbox.",
     {"all": ["gearbox fixture", "planet tweezers", "grease dispenser", "arbor press", "assembly pliers",
              "torque driver", "gearbox test stand"]}),
    ("product_tools", "Which tools are called for in the KLC6 chuck instruction?",
     {"all": ["chuck vise", "jaw gauge", "nut pliers", "grease dispenser", "arbor press", "dial gauge"]}),
    ("product_tools", "List the tools for the SDS2 tool holder, please.",
     {"all": ["assembly fixture", "ball tweezers", "circlip pliers", "cap mandrel", "SDS test bit"]}),
    ("product_tools", "State all the equipment used on the angle grinder gear head AGH5.",
     {"all": ["gearbox fixture", "arbor press", "circlip pliers", "grease dispenser", "torque driver",
              "gearbox test stand"]}),
    ("product_tools", "What tooling does the keyless drill chuck need from start to finish?",
     {"all": ["chuck vise", "jaw gauge", "nut pliers", "grease dispenser", "arbor press", "dial gauge"]}),
    # product_parts
    ("product_parts", "Name all the parts that go into PGB3.",
     {"ids": ["p1940", "p1941", "p1942", "p1943", "p1944", "p1945", "p1946", "p1947"]}),
    ("product_parts", "Which components make up the KLC6 chuck?",
     {"ids": ["p1948", "p1949", "p1950", "p1946", "p1951"]}),
    ("product_parts", "Give the full parts list of the SDS-plus tool holder.",
     {"ids": ["p1952", "p1953", "p1954", "p1955", "p1956", "p1957"]}),
    ("product_parts", "What parts are consumed when building one AGH5 gear head?",
     {"ids": ["p1958", "p1943", "p1959", "p1956", "p1946", "p1945"]}),
    # before_after
    ("before_after", "On PGB3, which steps have to be finished before the speed selector can be fitted?",
     {"all": ["Grease gear stage", "Press output bearing"], "none": ["Screw gearbox cover", "Run-in test"]}),
    ("before_after", "What comes straight after the gearbox cover is screwed down on PGB3?",
     {"all": ["Run-in test"], "none": ["Fit speed selector", "Grease gear stage"]}),
    ("before_after", "Is it right that on AGH5 the gear chamber may only be greased once the bevel gear is set?",
     {"yes": False}),
    ("before_after", "Which AGH5 operations must be complete before the bearing flange is closed?",
     {"all": ["Set bevel gear", "Grease gear chamber"], "none": ["Noise test"]}),
    ("before_after", "On the KLC6 chuck, what is done right after the split nut goes on?",
     {"all": ["Grease jaw thread"], "none": ["Check jaw runout", "Clamp chuck body"]}),
    ("before_after", "For SDS2, do the locking balls have to be in before the retaining ring is set?",
     {"yes": True}),
    ("before_after", "Which step follows once the output bearing of PGB3 has been pressed in?",
     {"all": ["Fit speed selector"], "none": ["Run-in test", "Insert planet carrier"]}),
    # times
    ("times", "How long does step 2 of PGB3 take?", {"pattern": r"\b45\b"}),
    ("times", "State the total assembly time of the PGB3 gearbox.", {"pattern": r"\b365\b"}),
    ("times", "How much time is allowed for measuring the jaw runout on KLC6?", {"pattern": r"\b90\b|1\.5 min"}),
    ("times", "What is the complete time for one KLC6 chuck, all steps together?", {"pattern": r"\b225\b"}),
    ("times", "How long is the noise run on the angle grinder gear head?", {"pattern": r"\b150\b|2\.5 min"}),
    ("times", "State the overall work content of AGH5 in seconds.", {"pattern": r"\b510\b"}),
    ("times", "Time for greasing the planet gears on PGB3?", {"pattern": r"\b30\b"}),
    # counts
    ("counts", "How many operations does the PGB3 routing have?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many steps are in the SDS2 instruction?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different tools does AGH5 call for?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many distinct part numbers are on the KLC6 chuck?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many planet gears go into one PGB3?", {"pattern": r"\b3\b|\bthree\b"}),
    ("counts", "How many different parts does the SDS-plus tool holder use?", {"pattern": r"\b6\b|\bsix\b"}),
    # products_using
    ("products_using", "Which products use the grease dispenser?",
     {"all": ["PGB3", "KLC6", "AGH5"], "none": ["SDS2"]}),
    ("products_using", "Name the products that need circlip pliers.",
     {"all": ["SDS2", "AGH5"], "none": ["PGB3", "KLC6"]}),
    ("products_using", "On which products is the gearbox fixture used?",
     {"all": ["PGB3", "AGH5"], "none": ["KLC6", "SDS2"]}),
    ("products_using", "Which products is part p1943 built into?",
     {"all": ["PGB3", "AGH5"], "none": ["KLC6", "SDS2"]}),
    ("products_using", "State every product that goes through the arbor press.",
     {"all": ["PGB3", "KLC6", "AGH5"], "none": ["SDS2"]}),
    ("products_using", "Which products take the retaining ring p1956?",
     {"all": ["SDS2", "AGH5"], "none": ["PGB3", "KLC6"]}),
    # loose_step
    ("loose_step", "On PGB3, which step is the one where the carrier with the planets goes into the ring gear?",
     {"all": ["Insert planet carrier"]}),
    ("loose_step", "What tool is used on KLC6 when the sleeve is pressed on over the nut?",
     {"all": ["arbor press"]}),
    ("loose_step", "On SDS2, which step is it where the rubber cap goes onto the nose?",
     {"all": ["Push on dust cap"]}),
    ("loose_step", "For AGH5, what part is fitted when the bearing goes onto the spindle seat?",
     {"ids": ["p1943"]}),
    ("loose_step", "On the KLC6 chuck, which tool is used for putting the jaws in?",
     {"all": ["jaw gauge"]}),
    ("loose_step", "How long does the bit take on AGH5 where the chamber gets filled with grease?",
     {"pattern": r"\b60\b|\b1 min"}),
    # part_ref
    ("part_ref", "What is p1950?", {"all": ["split nut"]}),
    ("part_ref", "How many of p1945 does one PGB3 need?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "Which part is p1959 and in which step is it fitted?", {"all": ["bevel gear", "Set bevel gear"]}),
    ("part_ref", "State the quantity of p1953 per SDS2.", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "What is part p1958 used for?", {"all": ["gear head housing"]}),
    # refuse
    ("refuse", "What torque are the gearbox cover screws on PGB3 tightened to?", {"refuse": True}),
    ("refuse", "How many grams of grease go into the AGH5 gear chamber?", {"refuse": True}),
    ("refuse", "How long does the lock test on SDS2 take?", {"refuse": True}),
    ("refuse", "State the total assembly time of the SDS2 tool holder.", {"refuse": True}),
    ("refuse", "Who is the supplier of the chuck jaws for KLC6?", {"refuse": True}),
    ("refuse", "What runout limit must the KLC6 jaws meet to pass?", {"refuse": True}),
    ("refuse", "How many operators work on the PGB3 line?", {"refuse": True}),
    ("refuse", "What does one AGH5 gear head cost to build?", {"refuse": True}),
]


def main() -> None:
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
    print(len(Q), "questions")


if __name__ == "__main__":
    main()
