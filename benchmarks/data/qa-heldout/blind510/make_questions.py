"""Write questions.jsonl of the blind510 held-out set (run from this folder).

Expectations follow docs/ as `kb show` reads them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*names: str) -> str:
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{n}\b)" for n in names)


WBL3_TOOLS = ["brake fixture", "arbor press", "pin punch", "spring hook", "rivet press", "torque wrench",
              "rubber mallet", "brake test ramp"]
FHS9_TOOLS = ["hanger fixture", "arbor press", "rivet press", "pin punch", "torque wrench", "clip pliers",
              "swing test jig"]
WLK8_TOOLS = ["brake fixture", "plunger guide", "pin punch", "torque wrench", "brake test ramp"]
WBL3_PARTS = [f"p{n}" for n in range(13840, 13850)]
FHS9_PARTS = ["p13850", "p13851", "p13852", "p13846", "p13853", "p13854", "p13855", "p13848", "p13856"]
WLK8_PARTS = ["p13857", "p13858", "p13859", "p13843", "p13848"]

Q = [
    # first_last
    ("first_last", "wbl3 what is first thing to do?", {"all": ["Clamp lever base"]}),
    ("first_last", "Last step of WBL3 please", {"all": ["Lock test"]}),
    ("first_last", "how we start the FHS9 hanger?", {"all": ["Clamp hanger tube"]}),
    ("first_last", "FHS9 - which operation is in the end?", {"all": ["Swing test"]}),
    ("first_last", "With which step we begin WLK8?", {"all": ["Place clamp body"]}),
    ("first_last", "what is final operation for the WLK8 brake", {"all": ["Lock test"]}),
    # product_tools
    ("product_tools", "Which tools I need for WBL3?", {"all": WBL3_TOOLS}),
    ("product_tools", "give me all tool for footrest hanger FHS9", {"all": FHS9_TOOLS}),
    ("product_tools", "WLK8 tools list?", {"all": WLK8_TOOLS}),
    ("product_tools", "what tools are used on the swing-away footrest hanger", {"all": FHS9_TOOLS}),
    ("product_tools", "for wheelchair brake lever, what tooling we must have at the station?", {"all": WBL3_TOOLS}),
    # product_parts
    ("product_parts", "Which parts go in WBL3?", {"ids": WBL3_PARTS}),
    ("product_parts", "all part numbers for the FHS9 hanger", {"ids": FHS9_PARTS}),
    ("product_parts", "what parts has WLK8", {"ids": WLK8_PARTS}),
    ("product_parts", "parts list of the push-to-lock wheel brake", {"ids": WLK8_PARTS}),
    # before_after
    ("before_after", "In WBL3, what need to be finish before Rivet toggle link?",
     {"all": ["Mount lever arm", "Hook toggle spring"], "none": ["Fit brake shoe", "Fit grip cap", "Lock test"]}),
    ("before_after", "WBL3 step 4, which step comes directly before it?",
     {"all": ["Clamp lever base"], "none": ["Press pivot bushing", "Mount lever arm"]}),
    ("before_after", "on FHS9 what step follow after Rivet footplate bracket?",
     {"all": ["Mount footplate"], "none": ["Insert swing pin", "Press swivel bushings"]}),
    ("before_after", "FHS9: all steps that must be done before mount footplate, also the indirect ones",
     {"all": ["Clamp hanger tube", "Press swivel bushings", "Rivet footplate bracket", "Insert swing pin"],
      "none": ["Fit heel loop", "Swing test"]}),
    ("before_after", "Can I do Hook toggle spring before Press pivot bushing on WBL3?", {"yes": True}),
    ("before_after", "what comes after step 3 in WLK8?",
     {"all": ["Tighten clamp screws"], "none": ["Insert lock plunger", "Place clamp body"]}),
    ("before_after", "FHS9 what is next after the swivel bushings are pressed?",
     {"all": ["Insert swing pin"], "none": ["Rivet footplate bracket"]}),
    ("before_after", "everything that is done before the lock test on WBL3?",
     {"all": ["Clamp lever base", "Press pivot bushing", "Mount lever arm", "Hook toggle spring",
              "Rivet toggle link", "Fit brake shoe", "Fit grip cap"]}),
    # times
    ("times", "how long is step 5 on WBL3?", {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "WBL3 total time of all steps?", {"pattern": r"\b425\b"}),
    ("times", "time for pressing the bushing in WBL3", {"pattern": r"\b35\b"}),
    ("times", "WLK8 whole time how much", {"pattern": r"\b235\b"}),
    ("times", "how many seconds takes the lock test of WLK8", {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "WLK8 step 3, time?", {"pattern": r"\b60\b|\b1\s*min"}),
    ("times", "the step with rubber mallet on WBL3, how long it is?", {"pattern": r"\b15\b"}),
    # counts
    ("counts", "how many steps WBL3 has", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "number of steps in FHS9?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "WLK8 how many operations there are", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "how many different tools for FHS9", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many rivets go in one WBL3", {"pattern": r"\b2\b|\btwo\b"}),
    ("counts", "how much distinct part numbers in WLK8?", {"pattern": r"\b5\b|\bfive\b"}),
    # products_using
    ("products_using", "which products use the torque wrench?", {"pattern": prods("WBL3", "FHS9", "WLK8")}),
    ("products_using", "where is rivet press used", {"pattern": prods("WBL3", "FHS9"), "none": ["WLK8"]}),
    ("products_using", "which product need the brake test ramp", {"pattern": prods("WBL3", "WLK8"), "none": ["FHS9"]}),
    ("products_using", "p13848 is used in what products?", {"pattern": prods("WBL3", "FHS9", "WLK8")}),
    ("products_using", "what products have the pivot pin p13843 inside",
     {"pattern": prods("WBL3", "WLK8"), "none": ["FHS9"]}),
    ("products_using", "arbor press - for which products?", {"pattern": prods("WBL3", "FHS9"), "none": ["WLK8"]}),
    # loose_step
    ("loose_step", "WBL3 - when we put the brake shoe on with the screws, what tool?", {"all": ["torque wrench"]}),
    ("loose_step", "In FHS9 the step where the heel loop is clipped on, which tool is used?", {"all": ["clip pliers"]}),
    ("loose_step", "what step is it where the pin goes thru the bushings, FHS9?", {"all": ["Insert swing pin"]}),
    ("loose_step", "WLK8 the oiling of the plunger, which tool?", {"all": ["plunger guide"]}),
    ("loose_step", "on WBL3 when the rubber cap is pushed on the lever end, which part number?", {"ids": ["p13849"]}),
    ("loose_step", "which step of WBL3 is the riveting one, and how long it take",
     {"all": ["Rivet toggle link"], "pattern": r"\b90\b|\b1\.5\s*min"}),
    # part_ref
    ("part_ref", "what is p13851 for?", {"all": ["swivel bushing"]}),
    ("part_ref", "how many p13846 in FHS9?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "p13858 what part is that", {"all": ["lock plunger"]}),
    ("part_ref", "which step use part p13845 in WBL3?", {"all": ["Hook toggle spring"]}),
    ("part_ref", "p13843 how many per WBL3", {"pattern": r"\b1\b|\bone\b"}),
    # refuse
    ("refuse", "How long does FHS9 take to build?", {"refuse": True}),
    ("refuse", "What torque for the M5 screws on the brake shoe of WBL3?", {"refuse": True}),
    ("refuse", "who is supplier of the rubber grip cap?", {"refuse": True}),
    ("refuse", "which color is the footplate of FHS9?", {"refuse": True}),
    ("refuse", "How many WBL3 we make in one shift?", {"refuse": True}),
    ("refuse", "What grease we put on the swing pin in FHS9?", {"refuse": True}),
    ("refuse", "What is the weight of the WLK8 brake?", {"refuse": True}),
    ("refuse", "which kind of oil for the lock plunger on WLK8?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, e in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
