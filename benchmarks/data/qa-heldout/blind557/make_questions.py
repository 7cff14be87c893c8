"""Write questions.jsonl of the blind557 held-out set (run from this folder).

Every expectation follows the committed documents as `kb show <ID> --json` prints them (times in seconds
as stored). Products: CDL4 (cassette door latch), SLC7 (slide clamp), DLH3 (door latch handle, no times,
document order), PCM9 (pinch clamp).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*ids: str) -> str:
    """A pattern that needs every product ID as a whole word."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


CDL4_TOOLS = ["latch fixture", "pawl tweezers", "arbor press", "UV curing lamp", "spring hook", "torque driver",
              "force gauge"]
SLC7_TOOLS = ["clamp nest", "guide press", "deburring tool", "snap fixture", "spring hook", "ultrasonic welder",
              "label printer", "occlusion tester"]
DLH3_TOOLS = ["assembly fixture", "arbor press", "spring hook", "torque driver", "label printer", "torque gauge"]
PCM9_TOOLS = ["clamp nest", "guide press", "pawl tweezers", "spring hook", "ultrasonic welder", "occlusion tester"]

Q = [
    # first_last
    ("first_last", "Which operation opens the assembly routing of the cassette door latch CDL4?",
     {"all": ["Mount latch housing"]}),
    ("first_last", "Please state the final operation performed on the slide clamp SLC7.",
     {"all": ["Occlusion test"]}),
    ("first_last", "Is it correct that assembly of the door latch handle DLH3 is completed with the function check?",
     {"yes": True}),
    ("first_last", "For the pinch clamp PCM9, what is the very first thing done at the station?",
     {"all": ["Load clamp frame"]}),
    ("first_last", "With which operation does the CDL4 latch routing conclude?",
     {"all": ["Release force test"]}),
    ("first_last", "For the record: does the DLH3 handle assembly begin with inserting the handle shaft?",
     {"yes": False}),
    # product_tools
    ("product_tools", "List every tool required to assemble the cassette door latch CDL4.", {"all": CDL4_TOOLS}),
    ("product_tools", "What tooling does the SLC7 routing sheet call for across all of its operations?",
     {"all": SLC7_TOOLS}),
    ("product_tools", "Which tools have to be available at the bench to build the door latch handle DLH3 completely?",
     {"all": DLH3_TOOLS}),
    ("product_tools", "Enumerate the tools used over the whole pinch clamp PCM9 instruction.", {"all": PCM9_TOOLS}),
    ("product_tools", "Is it correct that a force gauge is among the tools listed for PCM9?", {"yes": False}),
    # product_parts
    ("product_parts", "Identify all part numbers consumed in assembling CDL4.",
     {"ids": ["p14620", "p14621", "p14622", "p14623", "p14624", "p14625", "p14626"]}),
    ("product_parts", "Which parts, by number, go into the slide clamp SLC7?",
     {"ids": ["p14627", "p14628", "p14629", "p14630", "p14631", "p14632"]}),
    ("product_parts", "I need the complete bill of parts for the door latch handle DLH3, with part numbers.",
     {"ids": ["p14633", "p14634", "p14635", "p14636", "p14625", "p14632"]}),
    ("product_parts", "What components make up the pinch clamp PCM9? Part numbers, please.",
     {"ids": ["p14637", "p14638", "p14639", "p14630"]}),
    # before_after
    ("before_after", "On CDL4, which operations must be finished immediately before the release button can be fitted?",
     {"all": ["Bond sensor magnet", "Hook torsion spring"], "none": ["Insert latch pawl", "Release force test"]}),
    ("before_after", "Taking all dependencies into account, what has to be completed before the torsion spring "
     "is hooked on the cassette door latch?",
     {"all": ["Mount latch housing", "Insert latch pawl", "Press pivot pin"],
      "none": ["Bond sensor magnet", "Fit release button"]}),
    ("before_after", "Which step directly follows the bonding of the sensor magnet in the CDL4 routing?",
     {"all": ["Fit release button"], "none": ["Press pivot pin", "Insert latch pawl"]}),
    ("before_after", "On the SLC7 sheet, what are the direct predecessors of op 50, the occlusion spring insertion?",
     {"all": ["Deburr slot edges", "Snap flow-stop tab"], "none": ["Weld cover", "Insert tubing guide"]}),
    ("before_after", "Is it correct that on the slide clamp the flow-stop tab may only be snapped on once the slot "
     "edges have been deburred?", {"yes": False}),
    ("before_after", "For DLH3, which operation is carried out right after the return spring has been fitted?",
     {"all": ["Attach handle grip"], "none": ["Apply lot label", "Insert handle shaft"]}),
    ("before_after", "In the PCM9 instruction, list everything that precedes closing the frame, directly or indirectly.",
     {"all": ["Load clamp frame", "Insert pinch roller", "Fit ratchet pawl", "Insert occlusion springs"],
      "none": ["Occlusion test"]}),
    # times
    ("times", "What time is stated for step 4 of the cassette door latch CDL4?", {"pattern": r"\b90\b|1\.5 min"}),
    ("times", "What is the total assembly time of CDL4 when all of its steps are summed?",
     {"pattern": r"\b390\b|6\.5 min"}),
    ("times", "How long is allowed for testing the release force of the CDL4 latch?",
     {"pattern": r"\b120\b|\b2 min"}),
    ("times", "According to the SLC7 routing sheet, how many seconds are allotted to deburring the slot edges?",
     {"pattern": r"\b45\b"}),
    ("times", "Please confirm the total work content of the slide clamp SLC7.", {"pattern": r"\b235\b"}),
    ("times", "How much time is planned for fitting the ratchet pawl on the pinch clamp?",
     {"pattern": r"\b30\b|0\.5 min"}),
    ("times", "Is it correct that the PCM9 operations add up to 270 seconds in total?", {"yes": True}),
    # counts
    ("counts", "How many operations does the cassette door latch CDL4 routing contain?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "What is the number of steps on the SLC7 routing sheet?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "Is it correct that the door latch handle DLH3 is assembled in six steps?", {"yes": True}),
    ("counts", "How many distinct tools does the pinch clamp PCM9 require?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different part numbers appear in the slide clamp SLC7?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many occlusion springs go into one pinch clamp PCM9?", {"pattern": r"\b2\b|\btwo\b"}),
    # products_using
    ("products_using", "Which products make use of the spring hook?",
     {"pattern": both("CDL4", "SLC7", "DLH3", "PCM9")}),
    ("products_using", "Across the documented products, where is the ultrasonic welder needed?",
     {"pattern": both("SLC7", "PCM9"), "none": ["CDL4", "DLH3"]}),
    ("products_using", "On which products is the torque driver used?",
     {"pattern": both("CDL4", "DLH3"), "none": ["SLC7", "PCM9"]}),
    ("products_using", "Which of the products contain part p14630?",
     {"pattern": both("SLC7", "PCM9"), "none": ["CDL4", "DLH3"]}),
    ("products_using", "Name every product whose assembly consumes the M2 screws p14625.",
     {"pattern": both("CDL4", "DLH3"), "none": ["SLC7", "PCM9"]}),
    ("products_using", "In which products' instructions does a label printer appear?",
     {"pattern": both("SLC7", "DLH3"), "none": ["CDL4", "PCM9"]}),
    # loose_step
    ("loose_step", "On CDL4, which tool is used for the bit where the magnet gets glued into its pocket?",
     {"all": ["UV curing lamp"]}),
    ("loose_step", "In the cassette door latch routing, which part goes in when the pin is pressed through the pawl?",
     {"ids": ["p14622"]}),
    ("loose_step", "What's the time allowance on SLC7 for the stage where the cover gets welded onto the body?",
     {"pattern": r"\b25\b"}),
    ("loose_step", "For the slide clamp, which tool is used when the little stop tab is clipped onto the tongue?",
     {"all": ["snap fixture"]}),
    ("loose_step", "On the door latch handle, what tool is used where the grip gets screwed onto the shaft?",
     {"all": ["torque driver"]}),
    ("loose_step", "At the PCM9 step where the roller is pushed into the axle slots, which tool is called for?",
     {"all": ["guide press"]}),
    # part_ref
    ("part_ref", "What is part p14624 used for?", {"all": ["sensor magnet", "CDL4"]}),
    ("part_ref", "How many of part p14630 are fitted in a single slide clamp SLC7?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "In which operation of DLH3 is part p14635 installed?", {"all": ["Fit return spring"]}),
    ("part_ref", "Which part is p14638, and in which product is it used?", {"all": ["pinch roller", "PCM9"]}),
    ("part_ref", "Is it correct that part p14632 is applied in the last operation of SLC7?", {"yes": False}),
    # refuse
    ("refuse", "What is the standard time for the function check on the door latch handle DLH3?", {"refuse": True}),
    ("refuse", "What tightening torque is specified for the M2 screws on the cassette door latch?", {"refuse": True}),
    ("refuse", "Which supplier delivers the occlusion springs for the slide clamp?", {"refuse": True}),
    ("refuse", "What is the acceptance limit for the release force of the CDL4 latch?", {"refuse": True}),
    ("refuse", "Which adhesive grade is specified for bonding the sensor magnet?", {"refuse": True}),
    ("refuse", "How many operators staff the pinch clamp PCM9 station?", {"refuse": True}),
    ("refuse", "What amplitude is the ultrasonic welder set to for the slide clamp cover?", {"refuse": True}),
    ("refuse", "Which tools does the roller clamp RCL2 require?", {"refuse": True}),
]


def main() -> None:
    lines = [json.dumps({"category": c, "question": q, "expect": e}, ensure_ascii=False) for c, q, e in Q]
    (HERE / "questions.jsonl").write_text("\n".join(lines) + "\n", encoding="utf-8")
    counts: dict[str, int] = {}
    for c, _, _ in Q:
        counts[c] = counts.get(c, 0) + 1
    print(len(Q), counts)


if __name__ == "__main__":
    main()
