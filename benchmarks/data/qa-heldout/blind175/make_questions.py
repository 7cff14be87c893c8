"""Write questions.jsonl for held-out set blind175 (written blind; facts from docs/ and `kb show`)."""
import json
from pathlib import Path

ALL = ["prv1"] + [f"cn{i}" for i in range(1, 20)]


def prods(yes):
    """Whole-word pattern: every product in yes named, no other product of the set named."""
    no = [p for p in ALL if p not in yes]
    return "^" + "".join(rf"(?=[\s\S]*\b{p}\b)" for p in yes) + "".join(rf"(?![\s\S]*\b{p}\b)" for p in no)


PRV1_PARTS = [f"p{n}" for n in range(201, 213)]

Q = [
    # first_last
    ("first_last", "what's the very first thing you do on check valve cn3?", {"all": ["Install steel ball"]}),
    ("first_last", "cn10 relief valve - which operation finishes it off", {"all": ["Install set screw"]}),
    ("first_last", "Last step on cn7 please", {"all": ["Install valve sleeve"]}),
    ("first_last", "how does cn14 start, what's op one", {"all": ["Install spring"]}),
    ("first_last", "on the cn9 relief valve what is the final operation", {"all": ["Install lock nut"]}),
    ("first_last", "Which operation opens the prv1 work instruction?", {"all": ["Install seat O-ring"]}),
    # product_tools
    ("product_tools", "What tools do I need to build the prv1 pressure reducing valve?",
     {"all": ["O-ring tool", "pressing tool", "general tool", "thread tightening tool"], "none": ["installation tool"]}),
    ("product_tools", "list every tool used on cn1",
     {"all": ["O-ring tool", "O-ring installation tool", "general tool", "thread tightening tool"], "none": ["pressing tool"]}),
    ("product_tools", "tooling for check valve cn12?",
     {"all": ["O-ring tool", "general tool", "thread tool"], "none": ["thread tightening", "installation tool", "pressing tool"]}),
    ("product_tools", "which tools does the cn7 valve get built with",
     {"all": ["O-ring installation tool", "general tool", "pressing tool"], "none": ["thread", "O-ring tool"]}),
    ("product_tools", "Tools for cn14, all of them", {"all": ["general tool", "pressing tool"], "none": ["O-ring", "thread"]}),
    # product_parts
    ("product_parts", "give me the full parts list for prv1", {"ids": PRV1_PARTS}),
    ("product_parts", "what parts go into cn13", {"ids": ["p175", "p111", "p134", "p131", "p149", "p133", "p168"]}),
    ("product_parts", "Which components does check valve cn5 use?", {"ids": ["p118", "p122", "p116", "p120", "p178"]}),
    ("product_parts", "bill of materials for cn19?", {"ids": ["p174", "p126", "p180", "p163", "p173", "p164"]}),
    # before_after
    ("before_after", "on prv1, what has to be done before the stem assembly can be installed?",
     {"all": ["Insert valve stem", "Press-fit guide bushing"],
      "none": ["Install diaphragm", "Pre-tighten bonnet", "Install spring seat", "Tighten lock nut"]}),
    ("before_after", "what comes after installing the spring assy on prv1",
     {"all": ["Pre-tighten bonnet", "Apply torque"], "none": ["Tighten lock nut", "Install diaphragm", "Install seat O-ring"]}),
    ("before_after", "everything that needs finishing before the diafragm goes on prv1, all the way back",
     {"all": ["Tighten lock nut", "Install stem assembly", "Insert valve stem", "Press-fit guide bushing", "Install stem O-ring"],
      "none": ["Install spring seat", "Press-fit valve seat", "Install seat O-ring", "Pre-tighten bonnet", "Apply torque"]}),
    ("before_after", "does pre-tightening the bonet on prv1 have to wait for the spring seat to be fitted?", {"yes": True}),
    ("before_after", "prv1: do I need the seat oring done before I press in the guide bushing?", {"yes": False}),
    ("before_after", "cn10 - which step comes immediately after the connecting rod goes in?",
     {"all": ["Apply torque"], "none": ["Install set screw", "Install steel ball"]}),
    ("before_after", "what's done right before the lok nut on cn9",
     {"all": ["adjusting screw seat"], "none": ["Component assembly", "Install spring", "Install retaining ring"]}),
    # times
    ("times", "how long does inserting the valve stem take on prv1?", {"pattern": r"\b138\b"}),
    ("times", "time for step 11 of prv1", {"pattern": r"\b147\b"}),
    ("times", "what's the total assembly time for the prv1 valve", {"pattern": r"\b1,?135\b|18\.9\d* ?min|18 min(utes)? 55"}),
    ("times", "how many seconds is the bonet pre-tightening on prv1", {"pattern": r"\b67\b"}),
    ("times", "prv1 - how long to put the spring seat on the pressure spring", {"pattern": r"\b94\b"}),
    ("times", "Duration of op 20 on prv1?", {"pattern": r"\b82\b"}),
    ("times", "which operation on prv1 takes the longest", {"all": ["Install stem assembly"]}),
    # counts
    ("counts", "how many operations does prv1 have", {"pattern": r"\b12\b|twelve"}),
    ("counts", "number of steps for relief valve cn9?", {"pattern": r"\b10\b|\bten\b"}),
    ("counts", "how many steps is cn15", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "How many different tools are used on prv1?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "how many o rings go into cn18", {"pattern": r"\b3\b|\bthree\b"}),
    ("counts", "count of tools needed for cn14", {"pattern": r"\b2\b|\btwo\b"}),
    # products_using
    ("products_using", "which products use the presing tool?", {"pattern": prods(["prv1", "cn5", "cn6", "cn7", "cn8", "cn10", "cn14", "cn15"])}),
    ("products_using", "what valves take oring p175", {"pattern": prods(["cn1", "cn9", "cn11", "cn12", "cn13", "cn16"])}),
    ("products_using", "where is the conicle spring p122 used", {"pattern": prods(["cn5", "cn8"])}),
    ("products_using", "which check valves have steel ball S-dia-2-GQ0200001 in them", {"pattern": prods(["cn14", "cn15"])}),
    ("products_using", "Which products is O-ring p172 fitted to?", {"pattern": prods(["cn2", "cn16", "cn17"])}),
    ("products_using", "what products have a lok nut", {"pattern": prods(["prv1", "cn9"])}),
    # loose_step
    ("loose_step", "on prv1, which op is the one where the guide bush gets pressed into the body?",
     {"pattern": r"Press-fit guide bushing|\bop ?100\b"}),
    ("loose_step", "how long does the bit where the lock nut gets screwed down take on prv1", {"pattern": r"\b58\b"}),
    ("loose_step", "what parts do you need when the oring goes onto the stem of prv1?", {"ids": ["p208", "p209"]}),
    ("loose_step", "cn10: what tool do I use to press the steel ball into the spring seat side hole?", {"all": ["pressing tool"]}),
    ("loose_step", "which step number is it where the retaining ring goes in on cn9", {"pattern": r"\b4\b|\bfourth\b"}),
    ("loose_step", "what parts for putting the diafragm on the stem assembly (prv1)?", {"ids": ["p204"]}),
    # part_ref
    ("part_ref", "what is p204", {"all": ["diaphragm"]}),
    ("part_ref", "how many of part p157 does cn10 need?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "which step is p130 used in", {"all": ["threaded plug"], "pattern": r"\bcn8\b"}),
    ("part_ref", "what's part p11 for?", {"all": ["O-ring"], "pattern": r"\bcn3\b"}),
    ("part_ref", "where does p211 go", {"all": ["guide bushing"], "pattern": r"\bprv1\b"}),
    # refuse
    ("refuse", "how long does it take to assemble check valve cn4?", {"refuse": True}),
    ("refuse", "what's the cycle time of step 3 on cn10", {"refuse": True}),
    ("refuse", "what torque value in N-m do we tighten the bonet to on prv1?", {"refuse": True}),
    ("refuse", "who is the supplier of the diafragm for prv1", {"refuse": True}),
    ("refuse", "first step of cn20?", {"refuse": True}),
    ("refuse", "what material is the conical spring in cn5 made of", {"refuse": True}),
    ("refuse", "how many operators are needed to run the prv1 line", {"refuse": True}),
    ("refuse", "which grease do we put on the o ring for cn1", {"refuse": True}),
]

out = Path(__file__).with_name("questions.jsonl")
with out.open("w") as f:
    for cat, q, e in Q:
        f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
print(len(Q), "questions")
