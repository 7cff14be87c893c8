"""Write questions.jsonl of the blind210 held-out set (run from this folder).

Every expectation follows the committed documents in docs/ as `kb show <ID> --json` prints them
(times in seconds as stored). Written blind: no engine answer was seen.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*ids: str) -> str:
    """A pattern that needs every product ID as a whole word, in any order."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


HHC4_TOOLS = ["bench vise", "nut driver", "assembly pin", "hex key", "spanner", "dosing pen", "test pull rod"]
TPV5_TOOLS = ["bench vise", "guide press", "spring hook", "torque screwdriver", "assembly pin", "valve test casing"]
CLG6_TOOLS = ["forming mandrel", "arbor press", "torque screwdriver", "plate pliers", "polishing wheel", "test mouthpiece"]
VCR9_TOOLS = ["padded cradle", "dosing pen", "hex key", "chin rest key", "test violin body"]

HHC4_PARTS = ["p9680", "p9681", "p9682", "p9689", "p9683", "p9685", "p9686"]
TPV5_PARTS = ["p9687", "p9688", "p9690", "p9691", "p9692", "p9689", "p9693", "p9694"]
CLG6_PARTS = ["p9695", "p9696", "p9683", "p9697"]
VCR9_PARTS = ["p9698", "p9699", "p9684", "p9696", "p9686"]

Q = [
    # first_last
    ("first_last", "HHC4 - what's the very first thing we do on it?", {"all": ["Clamp clutch body"]}),
    ("first_last", "what does the hi-hat clutch finish with?", {"all": ["Slide test"]}),
    ("first_last", "Last operation on the trumpet valve TPV5, thanks", {"all": ["Action test"]}),
    ("first_last", "where does the CLG6 ligature job start", {"all": ["Mount ligature band"]}),
    ("first_last", "CLG6: what's the final step before it leaves the bench?", {"all": ["Reed hold check"]}),
    ("first_last", "what's the wrap-up operation on chin rest VCR9?", {"all": ["Fit check"]}),
    # product_tools
    ("product_tools", "Can you list every tool the HHC4 build needs?", {"all": HHC4_TOOLS}),
    ("product_tools", "TPV5 tooling - what do I need on the bench for the whole valve?", {"all": TPV5_TOOLS}),
    ("product_tools", "which tools are used across the clarinet ligature, thanks", {"all": CLG6_TOOLS}),
    ("product_tools", "For the VCR9 chin rest, what tools does the operator use?", {"all": VCR9_TOOLS}),
    ("product_tools", "full tool list for the trumpet piston valve please", {"all": TPV5_TOOLS}),
    # product_parts
    ("product_parts", "What parts go into the hi-hat clutch HHC4?", {"ids": HHC4_PARTS}),
    ("product_parts", "TPV5 - give me all the part numbers, thanks", {"ids": TPV5_PARTS}),
    ("product_parts", "which parts does the CLG6 ligature take", {"ids": CLG6_PARTS}),
    ("product_parts", "parts list for VCR9?", {"ids": VCR9_PARTS}),
    # before_after
    ("before_after", "On HHC4, what has to be done right before the wing nut goes on?",
     {"all": ["Stack felts", "Insert thumb screw"], "none": ["Lock lower nut", "Slide test"]}),
    ("before_after", "HHC4 step 6 - everything that has to be finished before it, all the way back to the start?",
     {"all": ["Clamp clutch body", "Run on lower nut", "Stack felts", "Insert thumb screw", "Set wing nut"],
      "none": ["Slide test"]}),
    ("before_after", "on the hi-hat clutch can the thumb screw go in before the lower nut is run on?", {"yes": True}),
    ("before_after", "TPV5: once the valve guide is pressed in, what's the next op?",
     {"all": ["Seat valve spring"], "none": ["Screw in valve stem", "Fit top cap"]}),
    ("before_after", "what needs to be done directly before the top cap goes on the trumpet valve?",
     {"all": ["Seat valve spring", "Screw in valve stem"],
      "none": ["Add felt washer", "Screw on finger button", "Action test"]}),
    ("before_after", "Does op 40 on TPV5 have to wait for the valve guide?", {"yes": False}),
    ("before_after", "VCR9, which steps feed directly into the fit check?",
     {"all": ["Glue cork pads", "Secure barrels"], "none": ["Fit mounting bracket", "Place cup"]}),
    ("before_after", "CLG6 - after the thumb screws are in, what comes next?",
     {"all": ["Fit pressure plate"], "none": ["Polish band", "Press screw barrels"]}),
    # times
    ("times", "how long is step 4 on HHC4?", {"pattern": r"\b60\b|\b1 ?min"}),
    ("times", "HHC4: what do all the step times add up to?", {"pattern": r"\b330\b|\b5\.5 ?min"}),
    ("times", "how much time is allowed for checking the clutch on the test rod? thanks", {"pattern": r"\b120\b|\b2 ?min"}),
    ("times", "TPV5 op 40, what's the time on that one", {"pattern": r"\b45\b"}),
    ("times", "total of the step times for the trumpet piston valve?", {"pattern": r"\b300\b|\b5 ?min"}),
    ("times", "On the chin rest, how long does gluing the corks on take?", {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "VCR9 all steps together - how many seconds?", {"pattern": r"\b335\b"}),
    # counts
    ("counts", "how many steps in the HHC4 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "TPV5 has how many operations, thanks", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "number of steps for the clarinet ligature?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different tools does VCR9 need?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "how many distinct tools are used on the trumpet valve", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "VCR9 - how many different part numbers are there?", {"pattern": r"\b5\b|\bfive\b"}),
    # products_using
    ("products_using", "which products use the bench vise?",
     {"pattern": both("HHC4", "TPV5"), "none": ["CLG6", "VCR9"]}),
    ("products_using", "Where else is the dosing pen used, which products?",
     {"pattern": both("HHC4", "VCR9"), "none": ["CLG6", "TPV5"]}),
    ("products_using", "what products need a torque screwdriver? thanks",
     {"pattern": both("TPV5", "CLG6"), "none": ["HHC4", "VCR9"]}),
    ("products_using", "p9689 - which products is it in?",
     {"pattern": both("HHC4", "TPV5"), "none": ["CLG6", "VCR9"]}),
    ("products_using", "which of our products take thumb screw p9683",
     {"pattern": both("HHC4", "CLG6"), "none": ["TPV5", "VCR9"]}),
    ("products_using", "Screw barrels p9696 show up in which products?",
     {"pattern": both("CLG6", "VCR9"), "none": ["HHC4", "TPV5"]}),
    # loose_step
    ("loose_step", "HHC4, which step is it where the tension gets set with the wing nut?", {"all": ["Set wing nut"]}),
    ("loose_step", "on TPV5 which op is the one where the pearl button gets screwed on the end?",
     {"all": ["Screw on finger button"]}),
    ("loose_step", "What tool do we use on the trumpet valve where it gets oiled and checked for air tightness?",
     {"all": ["valve test casing"]}),
    ("loose_step", "VCR9 - the bit where the corks get stuck on, what tool is that?", {"all": ["dosing pen"]}),
    ("loose_step", "on the ligature, the step where the band is buffed up - which tool?", {"all": ["polishing wheel"]}),
    ("loose_step", "which step on the chin rest is the one where the barrels get a drop of locker?",
     {"all": ["Secure barrels"]}),
    # part_ref
    ("part_ref", "what is p9697 for?", {"all": ["pressure plate"]}),
    ("part_ref", "how many p9699 go on the chin rest?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "p9694 - at which step does that get used?", {"all": ["Action test"]}),
    ("part_ref", "How many felt washers p9689 go into one HHC4? thanks", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "what's p9684?", {"all": ["mounting bracket"]}),
    # refuse
    ("refuse", "How long does the CLG6 ligature take to put together?", {"refuse": True}),
    ("refuse", "what torque do the finger buttons on TPV5 get tightened to?", {"refuse": True}),
    ("refuse", "who supplies the cork pads for the chin rest?", {"refuse": True}),
    ("refuse", "What does an HHC4 clutch body cost us?", {"refuse": True}),
    ("refuse", "CLG6 step 3 - what's its cycle time?", {"refuse": True}),
    ("refuse", "which station is the VCR9 chin rest built on?", {"refuse": True}),
    ("refuse", "what's the first operation on the snare throw-off ST7?", {"refuse": True}),
    ("refuse", "What grit do we use on the polishing wheel for the ligature, thanks", {"refuse": True}),
]


def main() -> None:
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}, ensure_ascii=False) + "\n")


if __name__ == "__main__":
    main()
