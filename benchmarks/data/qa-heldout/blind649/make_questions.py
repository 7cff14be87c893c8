"""Write questions.jsonl of the blind649 held-out set (run from this folder).

Expectations follow docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def every(*ids):
    """Whole-word pattern: every product ID named, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


HXR6_TOOLS = ["ratchet fixture", "gear tweezers", "spring hook", "threading hook", "torque driver", "arbor press",
              "clip pliers", "torque gauge"]
VPK3_TOOLS = ["pivot nest", "washer tweezers", "spring hook", "arbor press", "torque driver", "force gauge"]
NSR3_TOOLS = ["assembly fixture", "gear tweezers", "spring hook", "threading hook", "torque driver", "torque gauge"]
FSP8_TOOLS = ["pivot nest", "spring hook", "washer tweezers", "arbor press", "torque driver", "force gauge"]

Q = [
    # first_last
    ("first_last", "I've got a technician on the line who's building the HXR6 harness ratchet. He wants to know which "
     "operation he's supposed to start with.", {"all": ["Load headband"]}),
    ("first_last", "Caller from the visor line is about to begin a VPK3. What's the very first thing on that routing?",
     {"all": ["Load pivot bracket"]}),
    ("first_last", "Tech on the NSR3 nape ratchets asks: what's the last operation before the unit leaves his bench?",
     {"all": ["Click test"]}),
    ("first_last", "The fitter is finishing off a batch of FSP8 face shield pivots and would like to know which step "
     "closes out the process.", {"all": ["Swing test"]}),
    ("first_last", "Someone at the HXR6 cell says their copy of the instruction is cut off at the bottom. How does "
     "the job end, what's the final operation?", {"all": ["Ratchet function test"]}),
    ("first_last", "For the nape strap ratchet NSR3, the technician says the top of his sheet is torn off. Which "
     "operation comes first?", {"all": ["Place ratchet base"]}),
    # product_tools
    ("product_tools", "A tech is setting up a fresh station for the HXR6 and wants the full list of tools he needs on "
     "the bench for the whole job.", {"all": HXR6_TOOLS}),
    ("product_tools", "She's kitting out a shadow board for the VPK3 visor pivot. Which tools does the routing call for, "
     "all steps included?", {"all": VPK3_TOOLS}),
    ("product_tools", "Caller wants to know what tooling the NSR3 assembly uses across all of its steps.",
     {"all": NSR3_TOOLS}),
    ("product_tools", "The technician asked me which tools he'll need to build one face shield pivot from start to "
     "finish.", {"all": FSP8_TOOLS}),
    ("product_tools", "He says they're moving the helmet harness ratchet job to another workstation and wants to know "
     "every tool that has to go with it.",
     {"all": HXR6_TOOLS, "none": ["force gauge", "pivot nest", "washer tweezers", "assembly fixture"]}),
    # product_parts
    ("product_parts", "Stores is asking for the part numbers they need to pick for one HXR6 harness ratchet. Can you "
     "list all of them?", {"ids": [f"p{n}" for n in range(16160, 16169)]}),
    ("product_parts", "Technician wants every part that goes into the VPK3 visor pivot, with the part numbers please.",
     {"ids": ["p16170", "p16171", "p16172", "p16173", "p16174", "p16175", "p16166"]}),
    ("product_parts", "For a kit list: which parts does the NSR3 nape strap ratchet consume?",
     {"ids": ["p16176", "p16161", "p16162", "p16163", "p16177", "p16178", "p16166"]}),
    ("product_parts", "The caller is doing a bill of materials for the FSP8 and asked what parts it's made of.",
     {"ids": ["p16179", "p16172", "p16171", "p16173", "p16169"]}),
    # before_after
    ("before_after", "On the HXR6, the operator is ready to close the housing. He wants to know which operations have "
     "to be finished immediately before that.",
     {"all": ["Fit pawl and spring", "Thread strap ends"],
      "none": ["Clip sweatband", "Press adjustment knob", "Ratchet function test"]}),
    ("before_after", "Before the adjustment knob can be pressed on an HXR6, what all has to be done already? He means "
     "everything upstream, not just the last step.",
     {"all": ["Load headband", "Insert ratchet gear", "Fit pawl and spring", "Thread strap ends", "Close housing"],
      "none": ["Clip sweatband", "Ratchet function test"]}),
    ("before_after", "Once the sweatband is clipped on at the HXR6 station, what's the next operation?",
     {"all": ["Ratchet function test"], "none": ["Close housing", "Press adjustment knob"]}),
    ("before_after", "The VPK3 operator asks what needs to be completed before op 50, mounting the visor arm.",
     {"all": ["Insert detent spring", "Press pivot pin"], "none": ["Tighten pivot cap", "Swing test"]}),
    ("before_after", "Technician on the NSR3 wants to thread the nape strap. What must already be done by then?",
     {"all": ["Place ratchet base", "Insert ratchet gear", "Fit pawl"], "none": ["Close cover", "Click test"]}),
    ("before_after", "On the FSP8, what comes right after the friction washers go on?",
     {"all": ["Press pivot pin"], "none": ["Insert detent spring", "Place pivot hub"]}),
    ("before_after", "She says that on the NSR3 the ratchet gear went in late. Which later operations depend on that "
     "gear step, directly or further down the line?",
     {"all": ["Thread nape strap", "Close cover", "Click test"], "none": ["Fit pawl", "Place ratchet base"]}),
    # times
    ("times", "How long is step 4 supposed to take on the HXR6?", {"pattern": r"\b60\b|\b1 ?min"}),
    ("times", "Planner on the phone wants the total assembly time for one HXR6 harness ratchet, all steps added up.",
     {"pattern": r"\b345\b|5\.75 ?min|5 min(utes)? (and )?45"}),
    ("times", "The HXR6 tech asks how much time is allowed for the final ratchet function check.",
     {"pattern": r"\b90\b|1\.5 ?min"}),
    ("times", "What's the total work content of the VPK3 visor pivot, start to finish?",
     {"pattern": r"\b225\b|3\.75 ?min|3 min(utes)? (and )?45"}),
    ("times", "On the VPK3, he'd like to know the time for the bit where the detent spring gets hooked into the notch.",
     {"pattern": r"\b35\b"}),
    ("times", "Caller asks how many seconds the FSP8 pin pressing takes.", {"pattern": r"\b45\b"}),
    ("times", "Line supervisor wants to know the overall time to build one FSP8 face shield pivot.",
     {"pattern": r"\b190\b|3 min(utes)? (and )?10"}),
    # counts
    ("counts", "How many steps are there in the HXR6 work instruction?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "The tech wants to know how many different tools the VPK3 routing uses.",
     {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "Quick one from the NSR3 line: how many operations does that assembly have?",
     {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "She asked how many distinct part numbers go into an FSP8.", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "For the VPK3, how many different part numbers are on the routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "He's counting tools for the HXR6 cell. How many different ones does the process need?",
     {"pattern": r"\b8\b|\beight\b"}),
    # products_using
    ("products_using", "We're sending the arbor press out for calibration. The tech wants to know which products use "
     "it.", {"pattern": every("HXR6", "VPK3", "FSP8"), "none": ["NSR3"]}),
    ("products_using", "Which assemblies need the gear tweezers?",
     {"pattern": every("HXR6", "NSR3"), "none": ["VPK3", "FSP8"]}),
    ("products_using", "The force gauge is broken. Caller asks which products' processes are affected.",
     {"pattern": every("VPK3", "FSP8"), "none": ["HXR6", "NSR3"]}),
    ("products_using", "Purchasing says p16166 is on back order and wants to know which products use it.",
     {"pattern": every("HXR6", "VPK3", "NSR3"), "none": ["FSP8"]}),
    ("products_using", "He's asking which of our products take friction washers.",
     {"pattern": every("VPK3", "FSP8"), "none": ["HXR6", "NSR3"]}),
    ("products_using", "The torque driver at bench 2 failed. Which products are built with a torque driver?",
     {"pattern": every("HXR6", "VPK3", "NSR3", "FSP8")}),
    # loose_step
    ("loose_step", "On the HXR6, what's the step called where the knob gets pushed onto the gear shaft?",
     {"all": ["Press adjustment knob"]}),
    ("loose_step", "VPK3 operator asks what tool holds things during the step where the arm gets laid over the pin.",
     {"all": ["pivot nest"]}),
    ("loose_step", "For the NSR3, the step where the strap is fed through the slots: which part goes in there?",
     {"ids": ["p16177"]}),
    ("loose_step", "On the FSP8, how long should the bit where the nut is run onto the pin and tightened take?",
     {"pattern": r"\b30\b"}),
    ("loose_step", "He says on the HXR6 there's a step where the strap ends go through the guides on the housing. "
     "What tool does he use for that?", {"all": ["threading hook"]}),
    ("loose_step", "NSR3 again: when the cover gets snapped on, which parts are used in that step?",
     {"ids": ["p16178", "p16166"]}),
    # part_ref
    ("part_ref", "Technician found a bag labelled p16167 at the HXR6 station. What is that part for?",
     {"all": ["knob"]}),
    ("part_ref", "How many of p16171 go into one FSP8?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "She wants to know how many p16166 are used on an HXR6.", {"pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "What exactly is p16176 and in which step of the NSR3 is it used?", {"all": ["ratchet base"]}),
    ("part_ref", "Caller asks about p16164: what is it, and how many are needed?",
     {"all": ["sliding strap"], "pattern": r"\b2\b|\btwo\b"}),
    # refuse
    ("refuse", "How long does the click test take on the NSR3?", {"refuse": True}),
    ("refuse", "Planner needs the total cycle time for one NSR3 nape strap ratchet.", {"refuse": True}),
    ("refuse", "What torque should the screws on the HXR6 housing cover be tightened to?", {"refuse": True}),
    ("refuse", "Which supplier do we buy the HXR6 sweatbands from?", {"refuse": True}),
    ("refuse", "He's asking what detent force the VPK3 swing test has to reach to pass.", {"refuse": True}),
    ("refuse", "A customer is asking about the HXR9 harness ratchet. What is its first operation?", {"refuse": True}),
    ("refuse", "What material is the FSP8 pivot pin made of?", {"refuse": True}),
    ("refuse", "On the NSR3, how many clicks per turn of the dial should the technician count?", {"refuse": True}),
]


def main() -> None:
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for category, question, expect in Q:
            fh.write(json.dumps({"category": category, "question": question, "expect": expect}) + "\n")


if __name__ == "__main__":
    main()
