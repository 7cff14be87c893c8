"""Write questions.jsonl of the blind342 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
Products: DRG7 (Markdown), RGX2 (xlsx, op codes 10-80), HGS2 (docx, no times, document order),
HRX9 (numbered plain text).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def allp(*ids):
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


def q(category, question, **expect):
    return {"category": category, "question": question, "expect": expect}


DRG7_TOOLS = ["gear nest", "grease dispenser", "cam press", "wedge tweezers", "crimping press", "torque test stand"]
RGX2_TOOLS = ["housing fixture", "grease dispenser", "pinion press", "spring hook", "gear alignment pin",
              "torque driver", "torque test stand", "label printer"]
HGS2_TOOLS = ["holding fixture", "arbor press", "slider gauge", "spring hook", "button anvil", "test post gauge"]
HRX9_TOOLS = ["frame fixture", "arbor press", "grease dispenser", "torque driver", "force gauge"]

QUESTIONS = [
    # first_last (6)
    q("first_last", "I've got an installer on the phone who is about to start a DRG7 disc recliner gear. "
      "What's the very first thing they should do?", all=["Load fixed gear plate"]),
    q("first_last", "Caller is finishing up a DRG7 recliner gear. Which operation is the last one before it's done?",
      all=["Backlash and torque test"]),
    q("first_last", "The guy at the headrest socket bench (HGS2) has all the parts laid out. Which step does he begin with?",
      all=["Mount socket body"]),
    q("first_last", "For the headrest guide socket HGS2, what's the operation that closes out the job?",
      all=["Notch engagement check"]),
    q("first_last", "Someone is working down the RGX2 recliner cartridge routing sheet and wants to know what the final op is.",
      all=["traceability label"]),
    q("first_last", "New starter on the headrest guide frame HRX9 asks where the job starts. What's step one?",
      all=["Load guide frame"]),

    # product_tools (5)
    q("product_tools", "An installer is setting up a cell for the disc recliner gear DRG7 and needs the full tool list. "
      "What tools does the whole job use?", all=DRG7_TOOLS),
    q("product_tools", "We're kitting out a station for the RGX2 recliner gear cartridge. Can you list every tool it needs, start to finish?",
      all=RGX2_TOOLS),
    q("product_tools", "Customer wants to build the headrest guide socket HGS2 at their site. Which tools will they have to have on hand?",
      all=HGS2_TOOLS),
    q("product_tools", "For the HRX9 headrest guide frame, what equipment/tools are used across all the steps?",
      all=HRX9_TOOLS),
    q("product_tools", "Installer on the HGS2 headrest socket is asking whether they'll need a torque driver at any point. Do they?",
      yes=False),

    # product_parts (4)
    q("product_parts", "Stores wants to pick a complete kit for one DRG7 recliner gear. Which part numbers go into it?",
      ids=["p11040", "p11041", "p11042", "p11043", "p11044", "p11045"]),
    q("product_parts", "What parts does the RGX2 cartridge take? I need all the part numbers for the order.",
      ids=["p11041", "p11046", "p11047", "p11048", "p11049", "p11050", "p11051", "p11052"]),
    q("product_parts", "Caller is building a headrest guide socket HGS2 and wants to check nothing's missing from the bin. "
      "What are all the parts for it?", ids=["p11053", "p11054", "p11055", "p11056", "p11057"]),
    q("product_parts", "List the parts for one HRX9 headrest guide frame please, with part numbers.",
      ids=["p11041", "p11051", "p11054", "p11058", "p11059"]),

    # before_after (7)
    q("before_after", "On the DRG7 recliner gear, the installer is ready to lay the toothed wheel plate on. "
      "Which steps have to be finished immediately before that one?",
      all=["Grease internal teeth", "Fit wedge segments"], none=["Crimp retaining ring", "Backlash"]),
    q("before_after", "Installer wants to crimp the retaining ring on a DRG7. What has to be done before that, "
      "everything back to the start, not just the step right before?",
      all=["Load fixed gear plate", "Grease internal teeth", "Press eccentric cam", "Fit wedge segments",
           "Mount toothed wheel plate"], none=["Backlash"]),
    q("before_after", "DRG7 question: does greasing the internal teeth have to wait until the eccentric cam has been pressed on?",
      yes=False),
    q("before_after", "They've just hooked the return spring into an RGX2 housing. Which op comes directly after that?",
      all=["Mount sector gear"], none=["Release torque test", "traceability label"]),
    q("before_after", "On RGX2, once the drive pinion is pressed in, which operations still follow it, all the way to the end?",
      all=["Mount sector gear", "Screw cover plate", "Release torque test", "traceability label"],
      none=["Fit return spring"]),
    q("before_after", "HRX9 headrest frame: what needs to be done just before the bushings get greased?",
      all=["Press left bushing", "Press right bushing"], none=["Screw trim cover", "Sliding force test"]),
    q("before_after", "On the headrest guide socket HGS2, the locking slider is in. What's the next step?",
      all=["Fit slider spring"], none=["Notch engagement check"]),

    # times (7)
    q("times", "How long should crimping the retaining ring take on the DRG7 recliner gear?",
      pattern=r"\b60\b|\b1(\.0)? ?min"),
    q("times", "Planner is asking for the total assembly time of one DRG7 disc recliner gear, all steps added up.",
      pattern=r"\b320\b|5 ?min(ute)?s?,? (and )?20"),
    q("times", "What's the time allowed for op 60 on the RGX2 routing sheet?", pattern=r"\b45\b"),
    q("times", "Adding up every op on the RGX2 cartridge, how long does one take to build?", pattern=r"\b235\b"),
    q("times", "Installer on HRX9 says the sliding force test feels slow. How long is it supposed to take?",
      pattern=r"\b90\b|1\.5 ?min"),
    q("times", "What's the total build time for one HRX9 headrest guide frame?", pattern=r"\b245\b"),
    q("times", "DRG7, step 4: how many seconds is that step given?", pattern=r"\b35\b"),

    # counts (6)
    q("counts", "How many steps are there in the DRG7 recliner gear routing?", pattern=r"\b7\b|\bseven\b"),
    q("counts", "Customer asks how many different tools the RGX2 cartridge needs in total.", pattern=r"\b8\b|\beight\b"),
    q("counts", "How many different parts make up the HGS2 headrest guide socket?", pattern=r"\b5\b|\bfive\b"),
    q("counts", "How many operations does the HRX9 headrest guide frame go through?", pattern=r"\b6\b|\bsix\b"),
    q("counts", "When they close up an RGX2, how many M5 screws go into the cover plate?", pattern=r"\b3\b|\bthree\b"),
    q("counts", "Counting each tool once, how many tools does a DRG7 build use?", pattern=r"\b6\b|\bsix\b"),

    # products_using (6)
    q("products_using", "Maintenance is taking the grease dispenser offline. Which products will that hold up?",
      pattern=allp("DRG7", "RGX2", "HRX9"), none=["HGS2"]),
    q("products_using", "Which of our products get tested on the torque test stand?",
      pattern=allp("DRG7", "RGX2"), none=["HGS2", "HRX9"]),
    q("products_using", "An installer borrowed the spring hook. Which products is that tool used on?",
      pattern=allp("RGX2", "HGS2"), none=["DRG7", "HRX9"]),
    q("products_using", "The arbor press is down for repair. Which builds need it?",
      pattern=allp("HGS2", "HRX9"), none=["DRG7", "RGX2"]),
    q("products_using", "Which products call for a torque driver?",
      pattern=allp("RGX2", "HRX9"), none=["DRG7", "HGS2"]),
    q("products_using", "We're low on gear grease p11041. Which products use it?",
      pattern=allp("DRG7", "RGX2", "HRX9"), none=["HGS2"]),

    # loose_step (6)
    q("loose_step", "On the DRG7, for the bit where the two little wedges get tucked in next to the cam, what tool do they use?",
      all=["wedge tweezers"]),
    q("loose_step", "RGX2: how long is the bit where they squirt grease into the hole for the pinion?", pattern=r"\b12\b"),
    q("loose_step", "On the HGS2 socket, the step where the button gets clicked onto the end of the slider: what tool is that?",
      all=["button anvil"]),
    q("loose_step", "On HRX9, when the cover goes on and the screws get run in, how long should that take?",
      pattern=r"\b60\b|\b1(\.0)? ?min"),
    q("loose_step", "For the RGX2, the step where they print the sticker and put it on the cover: what tool is that?",
      all=["label printer"]),
    q("loose_step", "DRG7: the step where the ring around both plates gets squeezed shut, which part does it use?",
      ids=["p11045"]),

    # part_ref (5)
    q("part_ref", "Installer found a part labelled p11044 on the bench. What is it?", all=["toothed wheel plate"]),
    q("part_ref", "How many of p11051 go into a single RGX2?", pattern=r"\b3\b|\bthree\b"),
    q("part_ref", "What is p11055 and what's it used for?", all=["locking slider"]),
    q("part_ref", "Quantity check: how many p11043 does one DRG7 need?", pattern=r"\b2\b|\btwo\b"),
    q("part_ref", "Which product is part p11059 for?", pattern=r"\bHRX9\b"),

    # refuse (8)
    q("refuse", "What torque should the three cover plate screws on the RGX2 be tightened to?", refuse=True),
    q("refuse", "The installer wants to know which supplier or brand of gear grease is approved for the DRG7.", refuse=True),
    q("refuse", "How long does it take to assemble one HGS2 headrest guide socket in total?", refuse=True),
    q("refuse", "What's the maximum backlash allowed in the DRG7 backlash and torque test?", refuse=True),
    q("refuse", "On the HRX9 sliding force test, what force reading counts as a pass?", refuse=True),
    q("refuse", "How many RGX2 cartridges is the line expected to build per shift?", refuse=True),
    q("refuse", "What colour is the push button on the HGS2 headrest socket?", refuse=True),
    q("refuse", "Which tools are used to assemble the lumbar support LMS1?", refuse=True),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for item in QUESTIONS:
            f.write(json.dumps(item, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(QUESTIONS), dict(Counter(x["category"] for x in QUESTIONS)))
