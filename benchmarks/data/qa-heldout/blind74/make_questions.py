"""Write questions.jsonl for held-out set blind74 (written blind; see README.md)."""
import json
from pathlib import Path


def allw(*ids, no=()):
    """Whole-word pattern: every id present, none of `no`."""
    pos = "".join(rf"(?=.*\b{i}\b)" for i in ids)
    neg = "".join(rf"(?!.*\b{i}\b)" for i in no)
    return "(?s)^" + pos + neg


Q = [
    # first_last 6
    ("first_last", "hi, quick one - what's the very first thing done on check valve 7?", {"all": ["Install O-ring"]}),
    ("first_last", "We build check valve 7 on line 3. What operation does it finish with?", {"all": ["Install valve sleeve"]}),
    ("first_last", "On the relief valve cn10, which operation comes last in the sequence?", {"all": ["Install set screw"]}),
    ("first_last", "what do u start with on cn3, wich op is first", {"all": ["Install steel ball"]}),
    ("first_last", "We're balancing the cn18 line. What is its final operation?", {"all": ["Apply torque"]}),
    ("first_last", "last step for check valve 14 pls", {"all": ["Install pin"]}),
    # product_tools 5
    ("product_tools", "Which tools do I need at the station to build cn7 completely?",
     {"all": ["O-ring installation tool", "general tool", "pressing tool"], "none": ["thread tightening"]}),
    ("product_tools", "For cn12, list every tool the process calls for.",
     {"all": ["O-ring tool", "general tool", "thread tool"], "none": ["thread tightening", "pressing"]}),
    ("product_tools", "Setting up a cell for the pressure reducing valve prv1 - what tooling does it use across all ops?",
     {"all": ["O-ring tool", "pressing tool", "general tool", "thread tightening tool"]}),
    ("product_tools", "what tools r used on valve 14?", {"all": ["general tool", "pressing tool"], "none": ["O-ring", "thread"]}),
    ("product_tools", "Tools for check valve cn5, the whole thing?",
     {"all": ["general tool", "pressing tool", "O-ring installation tool"], "none": ["thread"]}),
    # product_parts 4
    ("product_parts", "Can you give me the full parts list (part numbers) for cn7?", {"ids": ["p93", "p152", "p147", "p129", "p101"]}),
    ("product_parts", "I need to kit prv1. Which part numbers go into it?",
     {"ids": ["p201", "p202", "p203", "p204", "p205", "p206", "p207", "p208", "p209", "p210", "p211", "p212"]}),
    ("product_parts", "what parts does check valve 5 consist of", {"ids": ["p118", "p122", "p116", "p120", "p178"]}),
    ("product_parts", "Parts for cn3? all of them please", {"ids": ["p105", "p103", "p91", "p107", "p11"]}),
    # before_after 7
    ("before_after", "On prv1, which operations have to be finished directly before we can install the stem assembly?",
     {"all": ["Insert valve stem", "Press-fit guide bushing"], "none": ["Install seat O-ring", "Tighten lock nut"]}),
    ("before_after", "prv1: once the lock nut is tightened, what's the next op that depends on it?",
     {"all": ["Install diaphragm"], "none": ["Press-fit valve seat"]}),
    ("before_after", "Everything that must be done (directly or indirectly) before the diaphragm goes in on prv1?",
     {"all": ["Tighten lock nut", "Install stem assembly", "Insert valve stem", "Press-fit guide bushing", "Install stem O-ring"],
      "none": ["Install seat O-ring", "Press-fit valve seat", "Install spring seat"]}),
    ("before_after", "For the prv1 torque op (op 70) - what is its immediate predecessor?",
     {"all": ["Install spring assembly"], "none": ["Pre-tighten bonnet"]}),
    ("before_after", "what needs to be complete right before the spring assembly on prv1 can start",
     {"all": ["Install diaphragm", "Install spring seat"], "none": ["Press-fit valve seat", "Install seat O-ring"]}),
    ("before_after", "In check valve 7, after the valve core is put in, which step follows?",
     {"all": ["Install valve seat"], "none": ["Install valve sleeve"]}),
    ("before_after", "cn5 - what is done just before the O-ring is fitted?",
     {"all": ["Press-fit threaded plug"], "none": ["Install valve seat"]}),
    # times 7
    ("times", "How long does inserting the valve stem take on prv1?", {"pattern": r"\b138\b|2\.3 ?min"}),
    ("times", "prv1 - time for the lock nut tightening op?", {"pattern": r"\b58\b"}),
    ("times", "What's the total assembly time of prv1 if you add up all twelve ops?", {"pattern": r"\b1,?135\b|18\.9"}),
    ("times", "Hi, our planner asks how many seconds op 110 on the pressure reducing valve takes.", {"pattern": r"\b147\b"}),
    ("times", "Looking at prv1. How long is step 2 of it?", {"pattern": r"\b82\b"}),
    ("times", "For prv1, how much time is alotted to pre-tightning the bonnet?", {"pattern": r"\b67\b"}),
    ("times", "prv1: pressing the guide bushing into the body - duration?", {"pattern": r"\b102\b"}),
    # counts 6
    ("counts", "How many steps are there in the cn10 routing?", {"pattern": r"\b12\b|twelve"}),
    ("counts", "relief valve 9 - number of operations?", {"pattern": r"\b10\b|\bten\b"}),
    ("counts", "How many different tools does prv1 need in total?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "how many o-rings go into cn18? it seems to have a lot of them", {"pattern": r"\b3\b|three"}),
    ("counts", "On cn10 the set screws - how many of them per valve?", {"pattern": r"\b2\b|\btwo\b"}),
    ("counts", "In prv1, how many operations use the thread tightening tool?", {"pattern": r"\b3\b|three"}),
    # products_using 6
    ("products_using", "Which products need the pressing tool? Trying to see where the press is shared.",
     {"pattern": allw("cn5", "cn6", "cn7", "cn8", "cn10", "cn14", "cn15", "prv1", no=("cn1", "cn2", "cn3", "cn4", "cn9"))}),
    ("products_using", "is there any product that uses the plain 'thread tool'? which one?", {"pattern": allw("cn12", no=("cn1", "cn13"))}),
    ("products_using", "That O-ring p175 - which valves use it?", {"pattern": allw("cn1", "cn9", "cn11", "cn12", "cn13", "cn16", no=("cn2", "cn17"))}),
    ("products_using", "where is part p178 used", {"pattern": allw("cn5", "cn8", no=("cn6", "cn7"))}),
    ("products_using", "Spring p161 - which products take it? we are low on stock", {"pattern": allw("cn14", "cn15", no=("cn1", "cn16"))}),
    ("products_using", "p173 appears in which assemblies?", {"pattern": allw("cn9", "cn19", no=("cn1", "cn18"))}),
    # loose_step 6
    ("loose_step", "On prv1, the op where the guide bushing gets pushed into the body - which tool is that?", {"all": ["pressing tool"]}),
    ("loose_step", "cn10, the bit where the pin is put through the side hole of the connecting rod: what's that step called?", {"all": ["Install pin"]}),
    ("loose_step", "for valve 7, at which step does the sleeve get pressed into the main seat?", {"pattern": r"\b5\b|fifth"}),
    ("loose_step", "cn5: when they press the threaded plug in on the tooling, what tool do they use?", {"all": ["pressing tool"]}),
    ("loose_step", "relief valve cn9 - the step where the retaining ring goes into the seat groove, which tool?", {"all": ["O-ring installation tool"]}),
    ("loose_step", "prv1, the op where the lock nut gets screwed onto the stem - which part is fitted there?", {"ids": ["p212"]}),
    # part_ref 5
    ("part_ref", "what is p152?", {"all": ["conical spring"]}),
    ("part_ref", "how many p157 does cn10 need", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "p212 - what part is that?", {"all": ["lock nut"]}),
    ("part_ref", "What's part p164 and where does it go?", {"all": ["conical valve sleeve"]}),
    ("part_ref", "Which prv1 operation uses p211?", {"all": ["Press-fit guide bushing"]}),
    # refuse 8
    ("refuse", "How long does it take to put the valve core in on check valve 7?", {"refuse": True}),
    ("refuse", "What's the total cycle time of relief valve cn10?", {"refuse": True}),
    ("refuse", "cn1 apply torqe step - how many seconds does it take?", {"refuse": True}),
    ("refuse", "On prv1, what torque value in Nm is the bonnet tightened to?", {"refuse": True}),
    ("refuse", "Who supplies the diaphragm for prv1?", {"refuse": True}),
    ("refuse", "How many operators are staffed on the cn9 line?", {"refuse": True}),
    ("refuse", "what does one prv1 cost to build?", {"refuse": True}),
    ("refuse", "What material is the cn12 spring seat made from?", {"refuse": True}),
]

if __name__ == "__main__":
    out = Path(__file__).with_name("questions.jsonl")
    with out.open("w") as f:
        for c, q, e in Q:
            f.write(json.dumps({"category": c, "question": q, "expect": e}) + "\n")
    print(len(Q))
