"""Write questions.jsonl of the blind287 held-out set (run from this folder).

Expectations follow docs/ as `kb show` reads them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*ids: str) -> str:
    """A pattern that needs every product ID as a whole word, in any order."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


RGW5_TOOLS = ["register fixture", "gear tweezers", "pointer press", "coupling jig", "torque driver", "lens press",
              "leak tester"]
HSB2_TOOLS = ["housing nest", "strainer press", "straightener insertion tool", "chamber gripper", "O-ring cone",
              "torque driver", "leak tester", "label printer"]
DRM7_TOOLS = ["register fixture", "ESD tweezers", "soldering iron", "gear tweezers", "torque driver", "pulse counter"]
RGW5_PARTS = ["p10140", "p10141", "p10142", "p10143", "p10144", "p10145", "p10146", "p10147"]
HSB2_PARTS = ["p10148", "p10149", "p10150", "p10151", "p10152", "p10147", "p10153", "p10145", "p10154"]
DRM7_PARTS = ["p10155", "p10156", "p10157", "p10158", "p10159", "p10145"]

Q = [
    # first_last
    ("first_last", "Please confirm which operation opens the RGW5 register routing.", {"all": ["Mount register base"]}),
    ("first_last", "What is the final operation on the HSB2 housing before it leaves the line?",
     {"all": ["Apply type label"]}),
    ("first_last", "I'd like to verify where DRM7 begins - what is its first step?", {"all": ["Clamp module frame"]}),
    ("first_last", "Which step closes out the RGW5 routing?", {"all": ["Leak test"]}),
    ("first_last", "For the housing HSB2, what gets done first of all?", {"all": ["Load housing body"]}),
    ("first_last", "What is the last thing done on the dry-dial module DRM7?", {"all": ["Pulse output check"]}),
    # product_tools
    ("product_tools", "Please list every tool the RGW5 routing calls for.", {"all": RGW5_TOOLS}),
    ("product_tools", "Which tools have to be at the stations for HSB2? Complete list, please.", {"all": HSB2_TOOLS}),
    ("product_tools", "Give me the full set of tools used to build DRM7.", {"all": DRM7_TOOLS}),
    ("product_tools", "Does the DRM7 register module need a soldering iron anywhere in its assembly?", {"yes": True}),
    ("product_tools", "Is it correct that a leak tester is among the tools for DRM7?", {"yes": False}),
    # product_parts
    ("product_parts", "Please give the complete list of part numbers fitted on RGW5.", {"ids": RGW5_PARTS}),
    ("product_parts", "Which parts go into HSB2? I need every part number.", {"ids": HSB2_PARTS}),
    ("product_parts", "List all parts, with their IDs, that the DRM7 module consumes.", {"ids": DRM7_PARTS}),
    ("product_parts", "What parts does the brass water meter housing take, all of them?", {"ids": HSB2_PARTS}),
    # before_after
    ("before_after", "What has to be finished directly before the dial plate is screwed on in RGW5?",
     {"all": ["Press pointers", "Insert magnetic coupling"], "none": ["Fit lens", "Leak test"]}),
    ("before_after", "Which operation comes right after Fit lens on RGW5?",
     {"all": ["Leak test"], "none": ["Mount register base"]}),
    ("before_after", "Please confirm everything that must be completed before the leak test can start on RGW5.",
     {"all": ["Mount register base", "Fit gear train", "Press pointers", "Insert magnetic coupling",
              "Screw dial plate", "Fit lens"]}),
    ("before_after", "On HSB2, which step must precede installing the measuring chamber?",
     {"all": ["Load housing body"], "none": ["Press inlet strainer", "Insert flow straightener"]}),
    ("before_after", "What does Mount clamp ring wait on directly in the HSB2 routing?",
     {"all": ["Insert flow straightener", "Seat chamber O-ring"], "none": ["Leak test", "Apply type label"]}),
    ("before_after", "Is it correct that the type label is applied only after the leak test on HSB2?", {"yes": True}),
    ("before_after", "In DRM7, what is done immediately after the reed switch is inserted?",
     {"all": ["Solder pulse cable"], "none": ["Fit number drums"]}),
    # times
    ("times", "Please state the time allowed for step 6 of RGW5.", {"pattern": r"\b120\b|\b2\s*min"}),
    ("times", "What is the total assembly time of RGW5 across all its steps?", {"pattern": r"\b435\b|\b7\.25\s*min"}),
    ("times", "How long does the leak test on HSB2 take?", {"pattern": r"\b60\b|\b1\s*min"}),
    ("times", "Confirm the standard time for pressing the pointers on the register RGW5.", {"pattern": r"\b40\b"}),
    ("times", "What's the sum of all the step times for HSB2?", {"pattern": r"\b270\b|\b4\.5\s*min"}),
    ("times", "How many seconds are booked for op 50 on HSB2?", {"pattern": r"\b35\b"}),
    ("times", "Is it correct that the RGW5 leak test takes 90 seconds?", {"yes": True}),
    # counts
    ("counts", "How many operations are in the RGW5 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Number of steps for HSB2, please.", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many steps does the DRM7 instruction have?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many distinct tools does HSB2 need altogether?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many M2 screws go into one HSB2 housing?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "How many different part numbers does DRM7 use?", {"pattern": r"\b6\b|\bsix\b"}),
    # products_using
    ("products_using", "Which products use the torque driver?", {"pattern": both("rgw5", "hsb2", "drm7")}),
    ("products_using", "Where is the register fixture used - on which products?",
     {"pattern": both("rgw5", "drm7"), "none": ["HSB2"]}),
    ("products_using", "Please confirm which products need the leak tester.",
     {"pattern": both("rgw5", "hsb2"), "none": ["DRM7"]}),
    ("products_using", "Which products consume part p10147?", {"pattern": both("rgw5", "hsb2"), "none": ["DRM7"]}),
    ("products_using", "List every product that has the M2 screws p10145 in its bill of materials.",
     {"pattern": both("rgw5", "hsb2", "drm7")}),
    ("products_using", "Which products are built using gear tweezers?",
     {"pattern": both("rgw5", "drm7"), "none": ["HSB2"]}),
    # loose_step
    ("loose_step", "On RGW5, which step is the one where the glass goes into the cup, and what tool does it use?",
     {"all": ["Fit lens", "lens press"]}),
    ("loose_step", "What tool is used for the bit where the O-ring gets rolled into its groove on HSB2?",
     {"all": ["O-ring cone"]}),
    ("loose_step", "For DRM7, what is the operation called where the drums are turned by hand and the pulses counted?",
     {"all": ["Pulse output check"]}),
    ("loose_step", "On the HSB2 housing, what's the name of the operation where the impeller goes in?",
     {"all": ["Install measuring chamber"]}),
    ("loose_step", "RGW5: how long is the job of pushing the magnet coupling into the base?", {"pattern": r"\b45\b"}),
    ("loose_step", "Which parts are added on DRM7 at the step where the lid goes on?", {"ids": ["p10159", "p10145"]}),
    # part_ref
    ("part_ref", "What is p10143 used for?", {"all": ["magnetic coupling"]}),
    ("part_ref", "How many of part p10142 does RGW5 take?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "Please confirm the quantity of p10158 in DRM7.", {"pattern": r"\b8\b|\beight\b"}),
    ("part_ref", "What is part p10152 and in which operation is it fitted?",
     {"all": ["impeller", "Install measuring chamber"]}),
    ("part_ref", "How many p10145 screws are fitted on RGW5?", {"pattern": r"\b2\b|\btwo\b"}),
    # refuse
    ("refuse", "What torque setting is specified for the dial plate screws on RGW5?", {"refuse": True}),
    ("refuse", "Who supplies the brass housing body for HSB2?", {"refuse": True}),
    ("refuse", "What is the target cycle time for the DRM7 line?", {"refuse": True}),
    ("refuse", "How long does soldering the pulse cable on DRM7 take?", {"refuse": True}),
    ("refuse", "What test pressure is used for the RGW5 leak test?", {"refuse": True}),
    ("refuse", "Which adhesive bonds the lens on RGW5?", {"refuse": True}),
    ("refuse", "What's the total assembly time for DRM7?", {"refuse": True}),
    ("refuse", "How many housings per shift does the HSB2 line produce?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
