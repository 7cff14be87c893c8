"""Write questions.jsonl of the blind318 held-out set (run from this folder).

Every question is written by hand; expectations follow the documents in docs/ as `kb show`
prints them (times in seconds as stored). Product IDs are matched as whole words.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*ids: str) -> str:
    """A pattern that needs every product ID somewhere in the answer, each as a whole word."""
    return "".join(rf"(?=[\s\S]*\b{i}\b)" for i in ids)


Q = [
    # ---- first_last
    ("first_last", "I've got an installer on the line who's about to build an LCV7 splitter control valve. "
     "What's the very first thing he should do?", {"all": ["Clamp valve body"]}),
    ("first_last", "Customer is rebuilding an ACV8 auto-cycle detent valve on his bench and wants to know "
     "which operation the routing ends with.", {"all": ["Pressure test"]}),
    ("first_last", "Caller is welding up a WMT6 wedge mount. Which step finishes the job?",
     {"all": ["Inspect welds"]}),
    ("first_last", "Someone's starting on the four-way wedge mount XWM4 this morning. Where does he begin?",
     {"all": ["Set wedge head"]}),
    ("first_last", "Installer has the XWM4 almost done. What's the last operation on that one?",
     {"all": ["Final inspection"]}),
    ("first_last", "A shop is putting together its first ACV8. What do they kick off with?",
     {"all": ["Load valve housing"]}),
    # ---- product_tools
    ("product_tools", "The installer wants to lay out his tools before he starts the LCV7 control valve. "
     "Can you give me every tool the routing calls for?",
     {"all": ["valve fixture", "spool guide", "seal press", "torque wrench", "pin punch", "pressure test bench"]}),
    ("product_tools", "Customer is building the auto-cycle detent valve ACV8 at home. What tools is he going to need "
     "for the whole thing?",
     {"all": ["valve fixture", "spool guide", "O-ring pick", "spring compressor", "torque wrench", "hex key",
              "pressure test bench"]}),
    ("product_tools", "Fab shop asking about the WMT6 wedge mount: which tools does the full assembly use, start to finish?",
     {"all": ["welding jig", "MIG welder", "drill press", "hex key", "spray gun", "weld gauge"]}),
    ("product_tools", "For the XWM4 four-way wedge, the guy wants a complete tool list so nothing is missing on site.",
     {"all": ["mounting table", "MIG welder", "hex key", "torque wrench", "angle grinder", "weld gauge"]}),
    ("product_tools", "A technician already has the kit for the ACV8. Which tools would he still have to get "
     "to build the LCV7, that the ACV8 doesn't use?",
     {"all": ["seal press", "pin punch"], "none": ["O-ring pick", "spring compressor", "hex key"]}),
    # ---- product_parts
    ("product_parts", "Parts desk needs the full list of part numbers for one LCV7 control valve.",
     {"ids": ["p10640", "p10641", "p10642", "p10643", "p10644", "p10645", "p10646", "p10647"]}),
    ("product_parts", "The customer wants to order everything for an ACV8 detent valve. Which part numbers go into it?",
     {"ids": ["p10645", "p10647", "p10648", "p10649", "p10650", "p10651", "p10654"]}),
    ("product_parts", "Installer is kitting a WMT6 wedge mount. What parts, by number, does it take?",
     {"ids": ["p10652", "p10655", "p10656", "p10657", "p10658"]}),
    ("product_parts", "Can you pull up all the part numbers that make up the XWM4 four-way wedge mount?",
     {"ids": ["p10652", "p10653", "p10656", "p10657", "p10659"]}),
    # ---- before_after
    ("before_after", "On the LCV7 the installer is ready to bolt the end cap on. Which steps have to be done "
     "immediately before that one?",
     {"all": ["Press spool seals", "Fit relief cartridge"], "none": ["Attach control handle", "Pressure test"]}),
    ("before_after", "Caller wants to fit the relief cartridge on his LCV7 early. What is the only thing that must "
     "already be done before that step?",
     {"all": ["Clamp valve body"], "none": ["Attach control handle", "Pressure test"]}),
    ("before_after", "ACV8 again: the detent cap is on and tightened. What comes straight after that?",
     {"all": ["Set kick-out pressure"], "none": ["Insert detent spool", "Fit O-rings"]}),
    ("before_after", "Before anybody sets the kick-out pressure on an ACV8, what all has to be finished? "
     "He wants the whole chain, not just the step before.",
     {"all": ["Load valve housing", "Insert detent spool", "Fit O-rings", "Install detent spring", "Fit detent cap"],
      "none": ["Pressure test"]}),
    ("before_after", "Welder on the WMT6 is about to put the wear strips on. Which steps feed directly into that?",
     {"all": ["Weld gusset", "Drill mounting holes"], "none": ["Mount guide shoes", "Prime the mount"]}),
    ("before_after", "He's just drilled the mounting holes on a WMT6. What's still left to do after that, "
     "all the way to the end?",
     {"all": ["Fit wear strips", "Mount guide shoes", "Prime the mount", "Inspect welds"],
      "none": ["Clamp wedge plate"]}),
    ("before_after", "On the XWM4, once the gussets are welded on, what's the next operation?",
     {"all": ["Bolt on wear strips"], "none": ["Mount lift bracket", "Grind weld seams"]}),
    # ---- times
    ("times", "How long should step 5 on the LCV7 take? The installer wants to know if he's slow.",
     {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "Planner asks what the total assembly time is for one LCV7 control valve, all steps added up.",
     {"pattern": r"\b475\b|\b7\s*min(ute)?s?,?\s*(and\s*)?55"}),
    ("times", "On the ACV8, how much time is allowed for dialling in the kick-out pressure?",
     {"pattern": r"\b70(\.0)?\s*(s\b|sec)|\b1\s*min(ute)?,?\s*(and\s*)?10\s*s"}),
    ("times", "What does a complete ACV8 add up to in assembly time?",
     {"pattern": r"\b375\b|\b6\s*min(ute)?s?,?\s*(and\s*)?15|\b6\.25\s*min"}),
    ("times", "On the XWM4, how long is the welding of the two side gussets supposed to take?",
     {"pattern": r"\b240\b|\b4\s*min"}),
    ("times", "Customer wants the total build time for one XWM4 four-way wedge mount.",
     {"pattern": r"\b715\b|\b11\s*min(ute)?s?,?\s*(and\s*)?55"}),
    ("times", "The leak test at the end of the LCV7 job, how long does that run?",
     {"pattern": r"\b180\b|\b3\s*min"}),
    # ---- counts
    ("counts", "How many steps are there in the LCV7 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Installer's asking how many operations the XWM4 has in total.", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "For the ACV8, how many different part numbers are on the list?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different tools does a WMT6 wedge mount need?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "The XWM4 uses M12 hex bolts in more than one place. How many of them does one mount take altogether?",
     {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "Customer lost the cap screws for the end cap on his LCV7. How many does he need?",
     {"pattern": r"\b4\b|\bfour\b"}),
    # ---- products_using
    ("products_using", "Our torque wrench is out for calibration. Which products can't be built without it?",
     {"pattern": both("LCV7", "ACV8", "XWM4"), "none": ["WMT6"]}),
    ("products_using", "Which of the products need a hex key somewhere in the build?",
     {"pattern": both("ACV8", "WMT6", "XWM4"), "none": ["LCV7"]}),
    ("products_using", "The MIG welder is down. Which assemblies does that hold up?",
     {"pattern": both("WMT6", "XWM4"), "none": ["LCV7", "ACV8"]}),
    ("products_using", "We're low on the O-ring p10647. Which products use it?",
     {"pattern": both("LCV7", "ACV8"), "none": ["WMT6", "XWM4"]}),
    ("products_using", "Which products take the M12 hex bolts, part p10652?",
     {"pattern": both("WMT6", "XWM4"), "none": ["LCV7", "ACV8"]}),
    ("products_using", "If the pressure test bench goes offline, which products are affected?",
     {"pattern": both("LCV7", "ACV8"), "none": ["WMT6", "XWM4"]}),
    # ---- loose_step
    ("loose_step", "On the LCV7, the bit where the handle gets pinned onto the spool: what tool does he use for that?",
     {"all": ["pin punch"]}),
    ("loose_step", "ACV8 question: when the spring and the little balls go in, what tool is that done with?",
     {"all": ["spring compressor"]}),
    ("loose_step", "When they paint the WMT6 mount, what do they spray it with, tool-wise?",
     {"all": ["spray gun"]}),
    ("loose_step", "On the XWM4, grinding the welds down flush: how long is that step?",
     {"pattern": r"\b180\b|\b3\s*min"}),
    ("loose_step", "For the ACV8, the step where the rubber rings get rolled onto the spool: which tool is used?",
     {"all": ["O-ring pick"]}),
    ("loose_step", "On the LCV7, where the pressure relief goes into its port, which part numbers are used in that step?",
     {"ids": ["p10643", "p10647"]}),
    # ---- part_ref
    ("part_ref", "Customer found a bag marked p10658 in the crate. What is that part?", {"all": ["guide shoe"]}),
    ("part_ref", "How many of p10642 go into one LCV7?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "What is part p10653?", {"all": ["lift bracket"]}),
    ("part_ref", "On the ACV8, what is p10651 and how many of them are used?",
     {"all": ["detent ball"], "pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "Which step on the ACV8 is p10654 fitted in?", {"all": ["Fit detent cap"]}),
    # ---- refuse
    ("refuse", "The WMT6 wedge mount: how long does the whole assembly take?", {"refuse": True}),
    ("refuse", "What torque should the end cap screws on the LCV7 be tightened to?", {"refuse": True}),
    ("refuse", "What wire diameter and shielding gas should the welder use on the XWM4 gussets?", {"refuse": True}),
    ("refuse", "Customer wants a price for a complete ACV8 valve. What does it cost?", {"refuse": True}),
    ("refuse", "What colour is the primer they put on the WMT6?", {"refuse": True}),
    ("refuse", "Which size hex key fits the kick-out adjusting screw on the ACV8?", {"refuse": True}),
    ("refuse", "How much does the four-way wedge head of the XWM4 weigh?", {"refuse": True}),
    ("refuse", "Who is the supplier of the relief cartridge in the LCV7?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for category, question, expect in Q:
            fh.write(json.dumps({"category": category, "question": question, "expect": expect}) + "\n")
