"""Write questions.jsonl for the blind50 held-out set (written blind; see README.md)."""
import json
from pathlib import Path


def prods(yes, no=()):
    """A pattern that needs every product in `yes` and none in `no`, whole words, anywhere."""
    return "(?s)" + "".join(rf"(?=.*\b{p}\b)" for p in yes) + "".join(rf"(?!.*\b{p}\b)" for p in no) + ".*"


def num(n, word=None):
    return rf"\b({n}|{word})\b" if word else rf"\b{n}\b"


REFUSE = {"refuse": True}

Q = [
    # first_last (6)
    ("first_last", "whats the very first thing done on cn3?", {"all": ["Install steel ball"]}),
    ("first_last", "cn18 - which op closes out the process", {"all": ["Apply torque"]}),
    ("first_last", "starting a cm4 build, wich step do i begin with", {"all": ["Laser marking"]}),
    ("first_last", "last operation for connector cm13?", {"all": ["Withstand voltage test"]}),
    ("first_last", "on cm16 what kicks the whole thing off", {"all": ["Break off"]}),
    ("first_last", "what do we end cn7 with", {"all": ["Install valve sleeve"]}),
    # product_tools (5)
    ("product_tools", "need to kit out the bench for cn1, what tools does it need?",
     {"all": ["O-ring tool", "general tool", "thread tightening tool", "O-ring installation tool"],
      "none": ["pressing tool"]}),
    ("product_tools", "tools list for check valve cn5 pls",
     {"all": ["general tool", "pressing tool", "O-ring installation tool"], "none": ["thread tightening tool"]}),
    ("product_tools", "wich tools are used across all of cn12",
     {"all": ["O-ring tool", "general tool", "thread tool"], "none": ["pressing tool", "O-ring installation tool"]}),
    ("product_tools", "cn18 tooling? everything we use on it",
     {"all": ["O-ring tool", "general tool", "thread tightening tool"],
      "none": ["pressing tool", "O-ring installation tool"]}),
    ("product_tools", "what equipment does cm13 call for",
     {"all": ["electric screwdriver", "withstand voltage fixture"]}),
    # product_parts (4)
    ("product_parts", "give me the full parts list for cn1",
     {"ids": ["p175", "p111", "p113", "p109", "p115", "p167"]}),
    ("product_parts", "which part numbers go into cn3", {"ids": ["p105", "p103", "p91", "p107", "p11"]}),
    ("product_parts", "pulling material for cn7 today - what parts do i need?",
     {"ids": ["p93", "p152", "p147", "p129", "p101"]}),
    ("product_parts", "all components of check valve cn19?",
     {"ids": ["p174", "p126", "p180", "p163", "p173", "p164"]}),
    # before_after (7), document order (the KB stores a chain)
    ("before_after", "on cn1, once torque is applied whats next", {"all": ["Install O-ring"],
                                                                     "none": ["Pre-tighten", "Install plug"]}),
    ("before_after", "cn5: what has to be finished before the threaded plug gets press fitted?",
     {"all": ["Install valve core", "Install valve seat"], "none": ["Install O-ring"]}),
    ("before_after", "working on cm15 - what comes right before putting in the TPA insulator",
     {"all": ["CCD inspection"], "none": ["High-pressure air blow"]}),
    ("before_after", "cm7 after the snap fit, what step follows", {"all": ["Post-snap claw check"],
                                                                    "none": ["Laser marking", "Pre-snap"]}),
    ("before_after", "for cn10 list everything that has to be done before the torque step",
     {"all": ["Install O-ring", "Install steel ball", "Install spring seat", "Install conical spring",
              "Install connecting rod"],
      "none": ["Install adjusting pin", "Component assembly", "Install set screw"]}),
    ("before_after", "cm14 wich step comes after the parts get dipped in electronic oil",
     {"all": ["Install socket part"], "none": ["Laser marking"]}),
    ("before_after", "cn12 - all the steps that come before pre-tightening the main valve sleeve?",
     {"all": ["Install O-ring", "Install spring", "Install steel ball", "Install plug"],
      "none": ["Apply torque"]}),
    # times (7) - the documents state no times: refusals
    ("times", "how long does step 3 on cn5 take", REFUSE),
    ("times", "whats the total cycle time for cm7?", REFUSE),
    ("times", "cn9 takt - how many seconds for the whole valve", REFUSE),
    ("times", "how much time is the laser marking on cm4", REFUSE),
    ("times", "applying torque on cn1, how long is tht supposed to take", REFUSE),
    ("times", "time for the snap-fit on cm10?", REFUSE),
    ("times", "add up all the step times for cn18 for me", REFUSE),
    # counts (6)
    ("counts", "how many steps in relief valve cn9", {"pattern": num(10, "ten")}),
    ("counts", "cm16 has a long routing, how many operations exactly?", {"pattern": num(28)}),
    ("counts", "how many positioning springs go into one cm12", {"pattern": num(14, "fourteen")}),
    ("counts", "number of different tools needed for cn5?", {"pattern": num(3, "three")}),
    ("counts", "how many parts make up cn3", {"pattern": num(5, "five")}),
    ("counts", "whats the step count on cm18", {"pattern": num(22)}),
    # products_using (6)
    ("products_using", "which valves need the pressing tool",
     {"pattern": prods(["cn5", "cn6", "cn7", "cn8", "cn10", "cn14", "cn15"],
                       ["cn1", "cn9", "cn12", "cn18", "cn19"])}),
    ("products_using", "where is O-ring p175 used", {"pattern": prods(["cn1", "cn9", "cn11", "cn12", "cn13", "cn16"],
                                                                    ["cn2", "cn17", "cn19"])}),
    ("products_using", "wich products take the conical spring p122?", {"pattern": prods(["cn5", "cn8"],
                                                                                      ["cn6", "cn7"])}),
    ("products_using", "p84 screws - what connectors use them", {"pattern": prods(["cm13", "cm14"], ["cm1"])}),
    ("products_using", "which products get assembled with the electric screwdriver",
     {"pattern": prods(["cm1", "cm13", "cm14"], ["cm12"])}),
    ("products_using", "foolproof positioning post p68, used on which builds?",
     {"pattern": prods(["cm7", "cm10", "cm11"], ["cm6", "cm12"])}),
    # loose_step (6)
    ("loose_step", "on cm1 the bit where the screws get driven in, which step is that",
     {"all": ["Install screws"], "pattern": num(8)}),
    ("loose_step", "cn9 - what step number is putting the lock nut on", {"pattern": num(10)}),
    ("loose_step", "cm14, the oil dunking step - wich number is it", {"all": ["oil"], "pattern": num(2)}),
    ("loose_step", "cm15 the camera check on the claws, what's it called", {"all": ["CCD inspection"]}),
    ("loose_step", "what tool do i use for the o-ring bit on cn5", {"all": ["O-ring installation tool"]}),
    ("loose_step", "cm16 when the insulation plate gets knocked flush, what do they hit it with",
     {"all": ["rubber hammer"]}),
    # part_ref (5)
    ("part_ref", "what is p17 for", {"all": ["screw"], "pattern": r"\bcm1\b"}),
    ("part_ref", "how many of p157 go on cn10", {"pattern": num(2, "two")}),
    ("part_ref", "whats p181", {"all": ["steel ball"]}),
    ("part_ref", "p152 - what is it and which product", {"all": ["conical spring"], "pattern": r"\bcn7\b"}),
    ("part_ref", "qty of p28 in cm15?", {"pattern": num(3, "three")}),
    # refuse (8)
    ("refuse", "what torque value do we set for the torque step on cn1", REFUSE),
    ("refuse", "who supplies the o-rings for cn2", REFUSE),
    ("refuse", "what does a cm3 cost to build", REFUSE),
    ("refuse", "first step of cn25?", REFUSE),
    ("refuse", "whats the material of the valve housing on cn17", REFUSE),
    ("refuse", "how many cm8 do we ship per shift", REFUSE),
    ("refuse", "scrap rate on the template inspection for cm9?", REFUSE),
    ("refuse", "which station does cm20 run on", REFUSE),
]

out = Path(__file__).with_name("questions.jsonl")
with open(out, "w", encoding="utf-8") as fh:
    for cat, q, e in Q:
        fh.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
print(len(Q), "questions ->", out)
