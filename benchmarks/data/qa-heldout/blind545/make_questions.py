"""Write questions.jsonl of the blind545 held-out set (run from this folder).

    /work/wt/lead/.venv/bin/python make_questions.py

Expectations follow docs/ as `kb show <ID> --json` reads them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*ids: str) -> str:
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


YBA36_TOOLS = ["caliper fixture", "seal pick", "piston press", "torque wrench", "rubber mallet",
               "hydraulic test bench", "pin punch"]
PLS84_TOOLS = ["cleaning station", "spring hook", "grease gun", "bore gauge", "seal press", "torque wrench",
               "air leak tester"]
YBS52_TOOLS = ["caliper fixture", "spring compressor", "piston press", "torque wrench", "pad fork",
               "feeler gauge", "hydraulic test bench"]
PSS47_TOOLS = ["bonding jig", "adhesive dispenser", "spring hook", "grease gun", "seal press", "torque wrench",
               "feeler gauge"]

Q = [
    # first_last
    ("first_last", "What's the very first thing done when building a YBA36 caliper?",
     {"all": ["Clamp caliper housing"]}),
    ("first_last", "Which operation closes out the YBA36 routing?",
     {"all": ["Fit pad retainer"]}),
    ("first_last", "On the PLS84 lip seal, where does the job start?",
     {"all": ["Clean seal carrier"]}),
    ("first_last", "last op on pls84?",
     {"all": ["Leak check"]}),
    ("first_last", "What do the YBS52 instructions finish with?",
     {"all": ["Release test"]}),
    ("first_last", "Which step opens the PSS47 split seal routing?",
     {"all": ["Lay out seal segments"]}),
    # product_tools
    ("product_tools", "I'm doing a tool check for the YBA36 cell. List every tool the caliper routing calls for.",
     {"all": YBA36_TOOLS}),
    ("product_tools", "Which tools have to be available to build the pitch bearing lip seal PLS84?",
     {"all": PLS84_TOOLS}),
    ("product_tools", "Give me the full tool list for the spring-applied caliper YBS52.",
     {"all": YBS52_TOOLS}),
    ("product_tools", "what equipment gets used across all the PSS47 steps?",
     {"all": PSS47_TOOLS}),
    ("product_tools", "Does anybody need a seal press at any point while assembling YBS52?",
     {"yes": False}),
    # product_parts
    ("product_parts", "Which parts go into a YBA36? I need all the part numbers.",
     {"ids": ["p14420", "p14421", "p14422", "p14423", "p14424", "p14425", "p14426", "p14427"]}),
    ("product_parts", "List the components for the PLS84 lip seal build.",
     {"ids": ["p14432", "p14433", "p14434", "p14435", "p14436", "p14437"]}),
    ("product_parts", "What parts does the YBS52 caliper consume, with their numbers?",
     {"ids": ["p14428", "p14429", "p14430", "p14431", "p14424", "p14425"]}),
    ("product_parts", "Bill of materials for PSS47 please",
     {"ids": ["p14438", "p14439", "p14434", "p14435", "p14436", "p14437"]}),
    # before_after
    ("before_after", "Before anyone pressurises YBA36 on the pressure test, which steps have to be completely "
     "done? I mean all of them, not only the one right before.",
     {"all": ["Clamp caliper housing", "Fit piston seals", "Insert brake pistons", "Mount bleed screw",
              "Bolt caliper halves"], "none": ["Insert brake pads", "Fit pad retainer"]}),
    ("before_after", "On YBA36, what are the steps immediately ahead of fitting the pad retainer?",
     {"all": ["Insert brake pads", "Pressure test"], "none": ["Bolt caliper halves", "Clamp caliper housing"]}),
    ("before_after", "Once the bleed screw is mounted on YBA36, which step directly follows it?",
     {"all": ["Bolt caliper halves"], "none": ["Insert brake pistons", "Fit piston seals"]}),
    ("before_after", "For PLS84, what has to be finished right before the lip seal is pressed in?",
     {"all": ["Grease seal lip", "Check carrier bore"], "none": ["Fit clamping ring", "Leak check"]}),
    ("before_after", "Which PLS84 operations depend on the carrier bore check, directly or further down the line?",
     {"all": ["Press in lip seal", "Fit clamping ring", "Leak check"],
      "none": ["Fit garter spring", "Grease seal lip", "Clean seal carrier"]}),
    ("before_after", "On PSS47, what can be started right after the segment joints are bonded?",
     {"all": ["Insert garter spring", "Grease sealing lips"],
      "none": ["Tighten clamping screws", "Lay out seal segments"]}),
    ("before_after", "In YBS52, which operation comes just before the release test?",
     {"all": ["Set air gap"], "none": ["Insert brake pads", "Close spring chamber"]}),
    # times
    ("times", "How long is step 3 of YBA36 supposed to take?",
     {"pattern": r"\b120\b|\b2(\.0)? ?min"}),
    ("times", "What's the total work content for one YBA36 caliper, all steps added up?",
     {"pattern": r"\b795\b"}),
    ("times", "How much time is allowed for putting the clamping ring on the PLS84 seal?",
     {"pattern": r"\b150\b|\b2\.5 ?min"}),
    ("times", "Add up the PLS84 step times for me - what's the total?",
     {"pattern": r"\b525\b"}),
    ("times", "PSS47 step 3, how long?",
     {"pattern": r"\b45\b|\b0\.75 ?min"}),
    ("times", "How many seconds does it take in total to assemble one PSS47?",
     {"pattern": r"\b615\b"}),
    ("times", "How long does the YBA36 pressure test run?",
     {"pattern": r"\b240\b|\b4(\.0)? ?min"}),
    # counts
    ("counts", "How many operations are on the YBA36 routing?",
     {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "Number of steps in the YBS52 instruction?",
     {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different part numbers does PLS84 use?",
     {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many M8 screws go into one PSS47?",
     {"pattern": r"\b16\b|\bsixteen\b"}),
    ("counts", "How many distinct tools does the YBA36 caliper need?",
     {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "In how many YBA36 steps is the torque wrench used?",
     {"pattern": r"\b2\b|\btwo\b"}),
    # products_using
    ("products_using", "Which of our products need a torque wrench somewhere in the build?",
     {"pattern": both("YBA36", "PLS84", "YBS52", "PSS47")}),
    ("products_using", "Where do we use a feeler gauge? Which products?",
     {"pattern": both("YBS52", "PSS47"), "none": ["YBA36", "PLS84"]}),
    ("products_using", "Which products are built with the M16 caliper bolts p14424?",
     {"pattern": both("YBA36", "YBS52"), "none": ["PLS84", "PSS47"]}),
    ("products_using", "Which assemblies have a garter spring in them?",
     {"pattern": both("PLS84", "PSS47"), "none": ["YBA36", "YBS52"]}),
    ("products_using", "The hydraulic test bench is going out for calibration. Which products does that hit?",
     {"pattern": both("YBA36", "YBS52"), "none": ["PLS84", "PSS47"]}),
    ("products_using", "Is the pin punch used on more than one product? Which ones need it?",
     {"pattern": both("YBA36"), "none": ["PLS84", "YBS52", "PSS47"]}),
    # loose_step
    ("loose_step", "On YBA36, when the pistons get pushed into their bores, what tool is that done with?",
     {"all": ["piston press"]}),
    ("loose_step", "For YBS52, what do they use when stacking the springs into the chamber?",
     {"all": ["spring compressor"]}),
    ("loose_step", "PLS84: the step where the spring gets snapped onto the lip seal - which parts are handled there?",
     {"ids": ["p14433", "p14434"]}),
    ("loose_step", "What tool is used for gluing the segment joints on PSS47?",
     {"all": ["adhesive dispenser"]}),
    ("loose_step", "When the retainer plate goes on at the end of YBA36, which parts are used?",
     {"ids": ["p14426", "p14427"]}),
    ("loose_step", "On the PLS84 seal, what is the bore measured with?",
     {"all": ["bore gauge"]}),
    # part_ref
    ("part_ref", "What is p14438?",
     {"all": ["seal segment"]}),
    ("part_ref", "How many pieces of p14437 does a PSS47 take?",
     {"pattern": r"\b16\b|\bsixteen\b"}),
    ("part_ref", "Which YBA36 step is p14423 fitted in?",
     {"all": ["Mount bleed screw"]}),
    ("part_ref", "p14439 - what is it and which product uses it?",
     {"all": ["joint adhesive", "PSS47"]}),
    ("part_ref", "how many of part p14429 go into one YBS52?",
     {"pattern": r"\b8\b|\beight\b"}),
    # refuse
    ("refuse", "How long does the release test on YBS52 take?", {"refuse": True}),
    ("refuse", "What torque are the caliper bolts tightened to on YBA36?", {"refuse": True}),
    ("refuse", "Who supplies the seal grease used on PLS84?", {"refuse": True}),
    ("refuse", "What does a set of brake pads cost?", {"refuse": True}),
    ("refuse", "What PPE do operators have to wear at the PLS84 leak check?", {"refuse": True}),
    ("refuse", "How many operators are assigned to the YBA36 line per shift?", {"refuse": True}),
    ("refuse", "At what air pressure is the PLS84 leak check carried out?", {"refuse": True}),
    ("refuse", "What is the first step for the yaw drive gearbox YDG9?", {"refuse": True}),
]


def main() -> None:
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, question, expect in Q:
            fh.write(json.dumps({"category": cat, "question": question, "expect": expect}) + "\n")


if __name__ == "__main__":
    main()
