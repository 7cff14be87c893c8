"""Writes questions.jsonl for held-out set blind157 (written blind; see README.md)."""
import json
from pathlib import Path


def allp(*prods, no=()):
    """Whole-word pattern: every product in prods named, none in no."""
    return "(?s)^" + "".join(rf"(?=.*\b{p}\b)" for p in prods) + "".join(rf"(?!.*\b{p}\b)" for p in no)


Q = [
    # first_last (6)
    ("first_last", "According to the instruction for check valve cn3, what's the very first thing you do?", {"all": ["steel ball"]}),
    ("first_last", "What is the final operation listed for the relief valve cn9?", {"all": ["lock nut"]}),
    ("first_last", "cn10 - which step closes out the assembly?", {"all": ["set screw"]}),
    ("first_last", "Where does the cn14 instruction begin - what is step one?", {"all": ["spring"], "none": ["steel ball", "valve body"]}),
    ("first_last", "Last step on check valve cn18?", {"all": ["Apply torque"]}),
    ("first_last", "What does the cn8 work instruction finish with?", {"all": ["valve seat"], "none": ["O-ring"]}),
    # product_tools (5)
    ("product_tools", "Which tools do I need at the station to build the whole prv1 pressure reducing valve?",
     {"all": ["O-ring tool", "pressing tool", "general tool", "thread tightening tool"]}),
    ("product_tools", "List the tools the cn5 instruction calls for.", {"all": ["general tool", "pressing tool", "O-ring installation tool"], "none": ["thread tightening"]}),
    ("product_tools", "What tooling does check valve cn14 use across all its steps?", {"all": ["general tool", "pressing tool"], "none": ["O-ring", "thread"]}),
    ("product_tools", "For cn3, which tools show up in the document?", {"all": ["general tool", "thread tightening tool", "O-ring installation tool"], "none": ["pressing tool"]}),
    ("product_tools", "does the cn12 sheet name any tools other than the O-ring tool and the general tool? which?", {"all": ["thread tool"], "none": ["thread tightening", "pressing"]}),
    # product_parts (4)
    ("product_parts", "Give me every part number that goes into prv1.",
     {"ids": ["p201", "p202", "p203", "p204", "p205", "p206", "p207", "p208", "p209", "p210", "p211", "p212"]}),
    ("product_parts", "What parts are consumed building check valve cn3?", {"ids": ["p105", "p103", "p91", "p107", "p11"]}),
    ("product_parts", "Bill of materials for cn5 according to the instruction?", {"ids": ["p118", "p122", "p116", "p120", "p178"]}),
    ("product_parts", "Which part numbers does the cn7 instruction list?", {"ids": ["p93", "p152", "p147", "p129", "p101"]}),
    # before_after (7)
    ("before_after", "In prv1, which operations have to be finished before op 50 (Install spring assembly) can start?",
     {"all": ["Install diaphragm", "Install spring seat"], "none": ["Pre-tighten bonnet", "Press-fit valve seat"]}),
    ("before_after", "Everything that must already be done, directly or indirectly, before the diaphragm goes on in prv1?",
     {"all": ["Tighten lock nut", "Install stem assembly", "Insert valve stem", "Press-fit guide bushing", "Install stem O-ring"],
      "none": ["Install seat O-ring", "Press-fit valve seat", "Install spring seat"]}),
    ("before_after", "What is the only prerequisite of pressing the valve seat into the body on prv1?",
     {"all": ["Install seat O-ring"], "none": ["Install stem O-ring", "guide bushing"]}),
    ("before_after", "Once the spring assembly is in on prv1, what can follow it straight away?",
     {"all": ["Pre-tighten bonnet", "Apply torque"], "none": ["Tighten lock nut"]}),
    ("before_after", "According to the cn1 instruction, what comes right after the valve core is placed into the housing?",
     {"all": ["Install spring"], "none": ["Install plug"]}),
    ("before_after", "Which step sits directly before Apply torque in the cn10 document?",
     {"all": ["connecting rod"], "none": ["adjusting pin"]}),
    ("before_after", "cn18: after the conical valve core is inserted, what's the next step?",
     {"all": ["plug"], "none": ["Install O-ring"]}),
    # times (7)
    ("times", "How long is op 90 on prv1?", {"pattern": r"\b138\b"}),
    ("times", "What time does the prv1 table give for installing the stem assembly?", {"pattern": r"\b147\b"}),
    ("times", "How many seconds for snugging the bonnet down by hand before it's torqued, on prv1?", {"pattern": r"\b67\b"}),
    ("times", "What's the total assembly time of the pressure reducing valve prv1 if you add all the ops up?",
     {"pattern": r"\b1,?135\b|18\.9\d*\s*min|18 min(utes)? 55"}),
    ("times", "Which prv1 operation takes the longest?", {"all": ["Install stem assembly"]}),
    ("times", "time for press-fitting the valve seat on prv1?", {"pattern": r"\b82\b"}),
    ("times", "How long does relief valve cn10 take to assemble according to its instruction?", {"refuse": True}),
    # counts (6)
    ("counts", "How many operations are there in the prv1 table?", {"pattern": r"\b12\b|twelve"}),
    ("counts", "Number of steps in the cn9 relief valve process?", {"pattern": r"\b10\b|\bten\b"}),
    ("counts", "cn5 has how many steps?", {"pattern": r"\b4\b|four"}),
    ("counts", "How many different parts does check valve cn3 need?", {"pattern": r"\b5\b|five"}),
    ("counts", "How many distinct tools does the prv1 instruction use?", {"pattern": r"\b4\b|four"}),
    ("counts", "How many relief valves are described in the valve document?", {"pattern": r"\b2\b|\btwo\b"}),
    # products_using (6)
    ("products_using", "Which products use O-ring p175?", {"pattern": allp("cn1", "cn9", "cn11", "cn12", "cn13", "cn16", no=("cn2", "cn10"))}),
    ("products_using", "Where does conical spring p122 get used?", {"pattern": allp("cn5", "cn8", no=("cn6", "cn7"))}),
    ("products_using", "Which assemblies need the pressing tool?",
     {"pattern": allp("prv1", "cn5", "cn6", "cn7", "cn8", "cn10", "cn14", "cn15", no=("cn1", "cn9"))}),
    ("products_using", "Is the thread tool (not the thread tightening tool) used by any product? Which?", {"pattern": allp("cn12", no=("cn13",))}),
    ("products_using", "which valves list O-ring p172 in their sheets?", {"pattern": allp("cn2", "cn16", "cn17", no=("cn1",))}),
    ("products_using", "What product is valve body p203 part of?", {"pattern": allp("prv1", no=("cn14", "cn15"))}),
    # loose_step (6)
    ("loose_step", "In prv1, what op number is it where the lock nut gets screwed onto the stem?", {"pattern": r"\b120\b"}),
    ("loose_step", "On cn10, which step is the one where the little pin goes into the side hole of the connecting rod?",
     {"pattern": r"\b10\b", "all": ["pin"]}),
    ("loose_step", "Which step of cn9 puts the retaining ring into the groove?", {"pattern": r"\b4\b"}),
    ("loose_step", "What tool is used on cn7 when the valve sleeve gets pushed into the main valve seat?", {"all": ["pressing tool"]}),
    ("loose_step", "For cn18, what's the part number of the conical core that goes into the seat?", {"pattern": r"\bp100\b"}),
    ("loose_step", "cn3: which tool for the step where the whole previous assembly is put into the valve seat?", {"all": ["general tool"]}),
    # part_ref (5)
    ("part_ref", "What is p209 in the prv1 instruction?", {"all": ["valve stem"]}),
    ("part_ref", "How many of part p157 go into cn10?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "what is p152?", {"all": ["conical spring"]}),
    ("part_ref", "Which prv1 operation consumes p211?", {"all": ["guide bushing"]}),
    ("part_ref", "Where in the cn9 sheet is p97 fitted?", {"all": ["lock nut"]}),
    # refuse (8)
    ("refuse", "How long does it take to assemble check valve cn7?", {"refuse": True}),
    ("refuse", "What torque value does the prv1 sheet give for tightening the bonnet?", {"refuse": True}),
    ("refuse", "Who supplies the O-rings for the check valves?", {"refuse": True}),
    ("refuse", "What's the cycle time of step 3 on cn12?", {"refuse": True}),
    ("refuse", "Which workstation runs the spring assembly operation of prv1?", {"refuse": True}),
    ("refuse", "What material is the steel ball in cn3 made of?", {"refuse": True}),
    ("refuse", "How much does one pressure reducing valve cost to build?", {"refuse": True}),
    ("refuse", "What is the takt time of the relief valve line?", {"refuse": True}),
]

if __name__ == "__main__":
    out = Path(__file__).with_name("questions.jsonl")
    with out.open("w") as f:
        for c, q, e in Q:
            f.write(json.dumps({"category": c, "question": q, "expect": e}) + "\n")
    print(len(Q))
