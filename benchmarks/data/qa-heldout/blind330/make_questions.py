"""Write questions.jsonl of the blind330 held-out set (run from this folder).

Expectations follow the committed documents as `kb show <ID> --json` stores them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

PRH5_TOOLS = ["bearing press", "alignment mandrel", "flange fixture", "torque driver", "circlip pliers",
              "rubber mallet", "spin test rig"]
ATA8_TOOLS = ["arm fixture", "hand reamer", "clip pliers", "torque wrench", "rubber mallet", "load test stand"]
TAT4_TOOLS = ["soft-jaw vise", "clip pliers", "alignment mandrel", "torque wrench", "rubber mallet", "height gauge"]
PAH6_TOOLS = ["hub fixture", "bearing press", "torque driver", "cable hook", "circlip pliers", "rubber mallet",
              "calibration rig"]

Q = [
    # first_last
    ("first_last", "I have an installer who is rebuilding a PRH5 push-rim hub starting from a bare shell. "
     "What is the very first thing they should do?", {"all": ["Press first bearing"]}),
    ("first_last", "Caller is finishing an ATA8 anti-tip arm and wants to know what the last operation on the "
     "routing is before the arm counts as done.", {"all": ["Load test"]}),
    ("first_last", "Someone on the phone is about to put together a TAT4 telescopic arm. Where do they begin?",
     {"all": ["Clamp outer sleeve"]}),
    ("first_last", "Quick one from a technician on the PAH6 power-assist hub: what's the final step?",
     {"all": ["Calibrate sensor"]}),
    ("first_last", "The installer has everything fitted on a PRH5 hub. Which operation wraps the job up?",
     {"all": ["Spin test"]}),
    ("first_last", "Technician has a TAT4 nearly together. What operation closes out the assembly?", {"all": ["Check adjustment"]}),

    # product_tools
    ("product_tools", "A workshop is setting up a bench for PRH5 hubs. Which tools will they need for the whole "
     "build?", {"all": PRH5_TOOLS}),
    ("product_tools", "Customer is kitting out a station to assemble ATA8 anti-tip arms and asks for the full "
     "list of tools.", {"all": ATA8_TOOLS}),
    ("product_tools", "A dealer wants to assemble TAT4 arms in-house. What tooling do they need to build one from start to finish?",
     {"all": TAT4_TOOLS}),
    ("product_tools", "An installer wants to bring the right kit for PAH6 power-assist hubs. What tools are used "
     "across all its steps?", {"all": PAH6_TOOLS}),
    ("product_tools", "The caller only has a basic toolbox and is building a TAT4. Do they need circlip pliers "
     "for it?", {"yes": False}),

    # product_parts
    ("product_parts", "An installer is ordering a full set of parts for one PRH5 hub. Which part numbers go into "
     "it?", {"ids": ["p10840", "p10841", "p10842", "p10843", "p10844", "p10845", "p10846", "p10847"]}),
    ("product_parts", "Stores wants to know every part number that the ATA8 anti-tip arm consumes.",
     {"ids": ["p10848", "p10849", "p10850", "p10851", "p10853", "p10854", "p10857"]}),
    ("product_parts", "Could you list the parts, with their numbers, that make up a TAT4?",
     {"ids": ["p10850", "p10851", "p10854", "p10855", "p10856", "p10857", "p10858"]}),
    ("product_parts", "Someone is checking a PAH6 kit before starting. What parts should be in the box?",
     {"ids": ["p10841", "p10845", "p10846", "p10847", "p10852", "p10859"]}),

    # before_after
    ("before_after", "On a PRH5, the installer is ready to put the retaining circlip in. Which operations have to "
     "be finished immediately before that?", {"all": ["Fit axle sleeve", "Screw down flange"],
                                              "none": ["Spin test", "Press on dust cap"]}),
    ("before_after", "Installer asks about PRH5: does the bearing spacer tube have to be in before they can put "
     "the push-rim flange on?", {"yes": False}),
    ("before_after", "They want to slide the axle sleeve into a PRH5 hub. What all has to be completed before "
     "that can happen?", {"all": ["Press first bearing", "Insert spacer tube", "Press second bearing"],
                          "none": ["Mount push-rim flange", "Screw down flange", "Spin test"]}),
    ("before_after", "On the ATA8 sheet, once op 10 is done, which operations can be started next?",
     {"all": ["Ream pin bore", "Fit mounting clamp"], "none": ["Load test", "Fit end cap"]}),
    ("before_after", "The installer wants to mount the anti-tip wheel on an ATA8. Which operations feed straight "
     "into that one?", {"all": ["Insert spring clip", "Tighten clamp bolts"], "none": ["Fit end cap", "Load test"]}),
    ("before_after", "Building a TAT4, the end cap is on now. What comes after it?",
     {"all": ["Check adjustment"], "none": ["Slide in inner tube"]}),
    ("before_after", "A PAH6 is almost finished and the dust cap is next. Which step is done just before it?",
     {"all": ["Fit retaining circlip"], "none": ["Calibrate sensor"]}),

    # times
    ("times", "A planner needs the standard time for step 6 of the PRH5 routing. How long is it?",
     {"pattern": r"\b120\b|\b2(\.0)? ?min"}),
    ("times", "How long does it take, in total, to assemble one PRH5 push-rim hub?",
     {"pattern": r"\b455\b|\b7:35\b|7 ?min(ute)?s?,? (and )?35"}),
    ("times", "Customer is quoting labour for ATA8 arms. What's the total assembly time for one?",
     {"pattern": r"\b285\b|\b4\.75\b|\b4:45\b|4 ?min(ute)?s?,? (and )?45"}),
    ("times", "On ATA8, how much time is allowed for bolting the wheel on at the bent end?",
     {"pattern": r"\b45\b"}),
    ("times", "The tech is on step 3 of the PAH6 instruction. How long should that take?",
     {"pattern": r"\b95\b"}),
    ("times", "What's the overall build time for a PAH6 power-assist hub, all steps added up?",
     {"pattern": r"\b385\b|\b6:25\b|6 ?min(ute)?s?,? (and )?25"}),
    ("times", "How long is the spinning check at the end of the PRH5 supposed to last?",
     {"pattern": r"\b90\b|\b1\.5 ?min"}),

    # counts
    ("counts", "A new hire is learning the PRH5 hub and asks how many steps the routing has.", {"pattern": r"\b(9|nine)\b"}),
    ("counts", "Looking at the ATA8 anti-tip arm routing sheet, the caller wants to know how many operations are on it.", {"pattern": r"\b(8|eight)\b"}),
    ("counts", "An installer wants to know how many different tools the TAT4 build needs.",
     {"pattern": r"\b(6|six)\b"}),
    ("counts", "Purchasing is setting up PAH6 in the system. How many distinct part numbers does it use?", {"pattern": r"\b(6|six)\b"}),
    ("counts", "Installer is packing a tool roll for PRH5 work. How many different tools appear in its routing?", {"pattern": r"\b(7|seven)\b"}),
    ("counts", "Someone has the TAT4 instruction open on a tablet. How many steps does it list?", {"pattern": r"\b(6|six)\b"}),

    # products_using
    ("products_using", "Our tool crib is down to one rubber mallet. Which products need it?",
     {"all": ["PRH5", "ATA8", "TAT4", "PAH6"]}),
    ("products_using", "The bearing press is going in for service. Which of our products will that hold up?",
     {"all": ["PRH5", "PAH6"], "none": ["ATA8", "TAT4"]}),
    ("products_using", "A caller has a batch of push-button spring clips, p10857. Which products take that part?",
     {"all": ["ATA8", "TAT4"], "none": ["PRH5", "PAH6"]}),
    ("products_using", "Our torque wrench is due for calibration next week. Which assemblies call for one?",
     {"all": ["ATA8", "TAT4"], "none": ["PRH5", "PAH6"]}),
    ("products_using", "Someone borrowed the alignment mandrel. Which products can't be built without it?",
     {"all": ["PRH5", "TAT4"], "none": ["ATA8", "PAH6"]}),
    ("products_using", "Sealed ball bearings are on back order. Which products are affected?",
     {"all": ["PRH5", "PAH6"], "none": ["ATA8", "TAT4"]}),

    # loose_step
    ("loose_step", "On the PRH5, for the bit where they lock the axle sleeve with the snap ring, what tool do "
     "they grab?", {"all": ["circlip pliers"]}),
    ("loose_step", "ATA8 again: when the little wheel gets bolted into the fork, which parts go in at that stage?",
     {"ids": ["p10849", "p10850", "p10851"]}),
    ("loose_step", "TAT4: for the part where the inner tube is pushed into the outer one until the button clicks, "
     "what tool is used?", {"all": ["alignment mandrel"]}),
    ("loose_step", "PAH6 question: the step where the cable is pulled through the axle bore, how long is that "
     "meant to take?", {"pattern": r"\b40\b"}),
    ("loose_step", "On the ATA8, where they open up the hole for the button to size, what do they use for it?",
     {"all": ["reamer"]}),
    ("loose_step", "For the PAH6, when the hub is loaded with the reference torque and the zero is stored, which "
     "tool does that need?", {"all": ["calibration rig"]}),

    # part_ref
    ("part_ref", "The installer found a loose part labelled p10844. What is it?", {"all": ["mounting flange"]}),
    ("part_ref", "Stores is counting screws for a PAH6 build. How many of p10845 go into one hub?", {"pattern": r"\b(4|four)\b"}),
    ("part_ref", "How many p10850 locknuts does one ATA8 arm need altogether?", {"pattern": r"\b(3|three)\b"}),
    ("part_ref", "A bag of spares came back marked p10858. What is that part and where does it go?", {"all": ["roller"]}),
    ("part_ref", "At which step of the PRH5 routing does p10843 get fitted?",
     {"pattern": r"Fit axle sleeve|step 4\b"}),

    # refuse
    ("refuse", "A customer wants to plan labour for TAT4 arms. What's the total assembly time for one?",
     {"refuse": True}),
    ("refuse", "The installer is screwing the flange down on a PRH5. What torque value should the countersunk "
     "screws get?", {"refuse": True}),
    ("refuse", "A customer needs a replacement anti-tip wheel for an ATA8. Who is the supplier of that wheel?", {"refuse": True}),
    ("refuse", "During the ATA8 load test, how heavy is the test weight supposed to be?", {"refuse": True}),
    ("refuse", "On the TAT4, how many seconds does the height check take?", {"refuse": True}),
    ("refuse", "Installer is pressing bearings into a PAH6 and asks which grease should go on them.", {"refuse": True}),
    ("refuse", "What's the part number of the sensor cable that gets routed in the PAH6?", {"refuse": True}),
    ("refuse", "What material and wall thickness is the ATA8 arm tube made of?", {"refuse": True}),
]


def main() -> None:
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, expect in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": expect}, ensure_ascii=False) + "\n")


if __name__ == "__main__":
    main()
