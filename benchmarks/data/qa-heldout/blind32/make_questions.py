"""Write blind32/questions.jsonl (run from anywhere). Expectations follow the committed docs/.

Products: RSC5 rowing machine seat carriage (Markdown, Op 10-80), TMD7 treadmill motor deck
(CSV, steps 1-10), SBT3 direct-drive bike trainer (xlsx, Op 10-80, minutes), ADB9 adjustable
dumbbell (numbered work instruction, no times). Times are expected in seconds.
"""
from __future__ import annotations

import json
from pathlib import Path

OUT = Path(__file__).resolve().parent / "questions.jsonl"


def steps(n: int) -> str:
    return rf"\b{n}\b.*(step|operation|op)"


def parts(n: int) -> str:
    return rf"\b{n}\b.*(part|component|item|number)"


def tools(n: int) -> str:
    return rf"\b{n}\b.*(tool|fixture|equipment)"


def sec(n: int) -> str:
    return rf"\b{n}\b"


Q: list[tuple[str, str, dict]] = [
    # ---------------------------------------------------------------- first_last (7)
    ("first_last", "what's the very first thing we do on RSC5?", {"all": ["Place carriage frame"]}),
    ("first_last", "Last op on the rowing seat carriage before it ships?", {"all": ["Roll test"]}),
    ("first_last", "which operation starts the treadmill motor deck build", {"all": ["Position deck frame"]}),
    ("first_last", "TMD7 - what's the final step", {"all": ["Belt tracking test"]}),
    ("first_last", "What do we begin the bike trainer with?", {"all": ["Place base frame"]}),
    ("first_last", "first step on the adjustable dumbell?", {"all": ["Insert handle shaft"]}),
    ("first_last", "ADB9 wraps up with which step", {"all": ["Function check"]}),
    # ---------------------------------------------------------------- product_tools (6)
    ("product_tools", "What tooling do I need at the station for RSC5?",
     {"all": ["seat fixture", "arbor press", "hex key set", "electric screwdriver", "rubber mallet", "test rail"]}),
    ("product_tools", "list the tools for the treadmill deck",
     {"all": ["lifting aid", "torque wrench", "hex key set", "electric screwdriver", "crimping tool"]}),
    ("product_tools", "Which tools are used to build SBT3?",
     {"all": ["assembly jig", "torque wrench", "arbor press", "Torx screwdriver", "cassette tool"]}),
    ("product_tools", "tools for ADB9?", {"all": ["hex key set", "pin punch"], "none": ["torque wrench"]}),
    ("product_tools", "what tool is used at op 60 on the bike trainer", {"all": ["cassette tool"], "none": ["Torx"]}),
    ("product_tools", "TMD7 step 9, which tool does the operator need?", {"all": ["crimping tool"]}),
    # ---------------------------------------------------------------- product_parts (5)
    ("product_parts", "Give me all part numbers on the RSC5 BOM",
     {"ids": ["p4201", "p4202", "p4203", "p4204", "p4205", "p4206", "p4207", "p4215"]}),
    ("product_parts", "what parts go into the treadmill motor deck?",
     {"ids": ["p4221", "p4222", "p4223", "p4224", "p4225", "p4226", "p4227", "p4228", "p4229", "p4230",
              "p4231", "p4232", "p4215"]}),
    ("product_parts", "components of SBT3",
     {"ids": ["p4241", "p4242", "p4243", "p4244", "p4245", "p4246", "p4247", "p4248", "p4249", "p4250"]}),
    ("product_parts", "Which parts does the dumbbell ADB9 consist of?",
     {"ids": ["p4261", "p4262", "p4263", "p4264", "p4265", "p4266", "p4267", "p4268", "p4269"]}),
    ("product_parts", "what parts are fitted in step 2 of TMD7", {"ids": ["p4222", "p4223"]}),
    # ---------------------------------------------------------------- before_after (9)
    ("before_after", "RSC5: what comes right after op 20?",
     {"all": ["Mount top rollers", "Mount side rollers"], "none": ["Fit seat pad", "Install end stop bumpers"]}),
    ("before_after", "Everything that has to be finished before we clip on the side covers on RSC5?",
     {"all": ["Place carriage frame", "Press roller bearings", "Mount top rollers", "Mount side rollers",
              "Fit seat pad", "Install end stop bumpers"], "none": ["Roll test"]}),
    ("before_after", "On TMD7, what directly follows installing the drive motor?",
     {"all": ["Mount drive belt", "Connect motor controller"], "none": ["Belt tracking test"]}),
    ("before_after", "what all must be done before the deck board gets screwed down on the treadmill deck (incl. indirect)",
     {"all": ["Lay running belt", "Fit front roller", "Fit rear roller", "Position deck frame"],
      "none": ["Install drive motor", "Mount motor bracket", "Mount drive belt", "Connect motor controller"]}),
    ("before_after", "tmd7 - which steps feed directly into the belt tracking test",
     {"all": ["Mount drive belt", "Screw down deck board", "Connect motor controller"],
      "none": ["Lay running belt", "Install drive motor"]}),
    ("before_after", "Direct predecessors of op 40 on SBT3?",
     {"all": ["Mount leg assemblies", "Press flywheel bearings"], "none": ["Place base frame"]}),
    ("before_after", "bike trainer: what's next once the flywheel is installed",
     {"all": ["Fit resistance unit", "Mount cassette body"], "none": ["Connect control board", "Calibration run"]}),
    ("before_after", "ADB9 step 5, what has to happen just before it?",
     {"all": ["Install locking pins", "Stack weight plates"], "none": ["Fit selector dials", "Insert handle shaft"]}),
    ("before_after", "dumbbell: which steps come after stacking the weight plates, directly or later on",
     {"all": ["Seat handle in cradle", "Attach end caps", "Function check"],
      "none": ["Install locking pins", "Fit selector dials"]}),
    # ---------------------------------------------------------------- times (9)
    ("times", "how long is op 20 on RSC5?", {"pattern": sec(90)}),
    ("times", "Total assembly time for the rowing seat carriage?", {"pattern": sec(430)}),
    ("times", "how much time does the roll test take on RSC5", {"pattern": sec(120)}),
    ("times", "TMD7 step 9 time?", {"pattern": sec(110)}),
    ("times", "What's the standard time for the belt tracking test on the treadmill deck?", {"pattern": sec(150)}),
    ("times", "overall build time of TMD7, all steps added up", {"pattern": sec(755)}),
    ("times", "SBT3 op 50 - how many seconds?", {"pattern": sec(120)}),
    ("times", "time to mount the cassette body on the trainer", {"pattern": sec(45)}),
    ("times", "what's the total work content for SBT3", {"pattern": sec(690)}),
    # ---------------------------------------------------------------- counts (7)
    ("counts", "How many steps in the RSC5 routing?", {"pattern": steps(8)}),
    ("counts", "number of distinct part numbers on the treadmill motor deck", {"pattern": parts(13)}),
    ("counts", "how many different tools does SBT3 need", {"pattern": tools(5)}),
    ("counts", "How many operations does the adjustable dumbbell have?", {"pattern": steps(7)}),
    ("counts", "count of tools for the rowing seat carriage", {"pattern": tools(6)}),
    ("counts", "ADB9 - how many parts?", {"pattern": parts(9)}),
    ("counts", "how many work steps for TMD7", {"pattern": steps(10)}),
    # ---------------------------------------------------------------- products_using (8)
    ("products_using", "Which products use the hex key set?",
     {"all": ["RSC5", "TMD7", "ADB9"], "none": ["SBT3"]}),
    ("products_using", "where do we need a torque wrench?", {"all": ["TMD7", "SBT3"], "none": ["RSC5", "ADB9"]}),
    ("products_using", "what products get built using the arbor press",
     {"all": ["RSC5", "SBT3"], "none": ["TMD7", "ADB9"]}),
    ("products_using", "Which products is the electric screwdriver used on?",
     {"all": ["RSC5", "TMD7"], "none": ["SBT3", "ADB9"]}),
    ("products_using", "which products contain p4215", {"all": ["RSC5", "TMD7"], "none": ["SBT3", "ADB9"]}),
    ("products_using", "Who consumes the M6 button head screws? products pls", {"all": ["RSC5", "TMD7"], "none": ["SBT3", "ADB9"]}),
    ("products_using", "what do we assemble with the pin punch", {"all": ["ADB9"], "none": ["RSC5", "TMD7", "SBT3"]}),
    ("products_using", "which product needs the crimping tool?", {"all": ["TMD7"], "none": ["RSC5", "SBT3", "ADB9"]}),
    # ---------------------------------------------------------------- loose_step (7)
    ("loose_step", "where does the cushion / seat pad go on, RSC5?", {"all": ["Fit seat pad"]}),
    ("loose_step", "which step on the rowing seat puts the rubber stops in", {"all": ["Install end stop bumpers"]}),
    ("loose_step", "treadmill deck: which step handles the wiring?", {"all": ["Connect motor controller"]}),
    ("loose_step", "When does the running belt get pulled on over the rollers on TMD7?", {"all": ["Lay running belt"]}),
    ("loose_step", "at which operation is the cassette put on the bike trainer", {"all": ["Mount cassette body"]}),
    ("loose_step", "SBT3: where are the legs bolted on?", {"all": ["Mount leg assemblies"]}),
    ("loose_step", "which step loads the plates into the cradle on the dumbbell", {"all": ["Stack weight plates"]}),
    # ---------------------------------------------------------------- part_ref (6)
    ("part_ref", "what is p4224 and which step of which product is it fitted at?",
     {"all": ["drive motor", "TMD7"], "pattern": r"(Install drive motor|step 3)"}),
    ("part_ref", "p4247 - what product and operation?",
     {"all": ["SBT3"], "pattern": r"(Fit resistance unit|step 5|op 50)"}),
    ("part_ref", "In which RSC5 steps are the axle bolts p4204 used?",
     {"all": ["Mount top rollers", "Mount side rollers"]}),
    ("part_ref", "what's part p4264", {"all": ["locking pin"]}),
    ("part_ref", "How many of p4267 go into one ADB9?", {"pattern": r"\b14\b"}),
    ("part_ref", "p4215 qty on the treadmill deck?",
     {"pattern": r"\b8\s*([x×]\s*)?(M6|button|screws?|pcs|pieces|units|off)\b|(quantity|qty)\W+(of\W+)?8\b|[x×]\s*8\b"}),
    # ---------------------------------------------------------------- refuse (9)
    ("refuse", "What torque do the flange bolts on the TMD7 motor bracket get?", {"refuse": True}),
    ("refuse", "which colour is the seat pad on the rowing seat carriage", {"refuse": True}),
    ("refuse", "who is the supplier of the DC drive motor for the treadmill deck?", {"refuse": True}),
    ("refuse", "What does one SBT3 cost to build?", {"refuse": True}),
    ("refuse", "how long does it take to assemble ADB9 in total?", {"refuse": True}),
    ("refuse", "what's the first operation on the spin bike SPB2?", {"refuse": True}),
    ("refuse", "What happens at step 14 of TMD7?", {"refuse": True}),
    ("refuse", "what does the flywheel on the trainer weigh in kg", {"refuse": True}),
    ("refuse", "which grease goes on the roller bearings of RSC5?", {"refuse": True}),
]


def main() -> None:
    with open(OUT, "w", encoding="utf-8") as fh:
        for cat, q, e in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    counts: dict[str, int] = {}
    for cat, _, _ in Q:
        counts[cat] = counts.get(cat, 0) + 1
    print(len(Q), counts)


if __name__ == "__main__":
    main()
