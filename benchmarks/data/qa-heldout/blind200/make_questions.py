"""Write questions.jsonl for held-out set blind200 (docs: kb/prv1.md, paper data_valve.txt, unchanged)."""
import json
from pathlib import Path


def prods(yes, no=()):
    """Whole-word pattern: every product in yes named, none of no."""
    look = "".join(rf"(?=[\s\S]*\b{p}\b)" for p in yes)
    neg = "".join(rf"(?![\s\S]*\b{p}\b)" for p in no)
    return "^" + neg + look


Q = [
    # first_last (cn valves: document order; prv1 has several start/end ops, so not asked)
    ("first_last", "What's the opening operation when building cn5?", {"all": ["valve core"]}),
    ("first_last", "Which step closes out the cn18 check valve?", {"all": ["apply torque"]}),
    ("first_last", "how does cn14 finish - what's the final op?", {"all": ["pin"]}),
    ("first_last", "First thing we do on cn3?", {"all": ["steel ball"]}),
    ("first_last", "Last operation in the cn10 relief valve routing?", {"all": ["set screw"]}),
    ("first_last", "cn7: what do we start with?", {"all": ["O-ring"]}),
    # product_tools
    ("product_tools", "List all the tools I need to build prv1.",
     {"all": ["O-ring tool", "pressing tool", "general tool", "thread tightening tool"]}),
    ("product_tools", "Which tools does the cn5 valve call for?",
     {"all": ["general tool", "pressing tool", "O-ring installation tool"], "none": ["thread tightening"]}),
    ("product_tools", "what tooling is used across cn12?",
     {"all": ["O-ring tool", "general tool", "thread tool"], "none": ["pressing"]}),
    ("product_tools", "Tools required for the cn18 assembly?",
     {"all": ["O-ring tool", "general tool", "thread tightening tool"], "none": ["pressing"]}),
    ("product_tools", "Which tools get used on cn8 from start to finish?",
     {"all": ["O-ring installation tool", "general tool", "pressing tool"], "none": ["thread tightening"]}),
    # product_parts
    ("product_parts", "Give me the full parts list for prv1.",
     {"ids": [f"p{n}" for n in range(201, 213)]}),
    ("product_parts", "Which part numbers go into cn3?", {"ids": ["p105", "p103", "p91", "p107", "p11"]}),
    ("product_parts", "what parts does cn8 consume?", {"ids": ["p178", "p127", "p122", "p128", "p130"]}),
    ("product_parts", "Parts for the cn19 check valve, please.",
     {"ids": ["p174", "p126", "p180", "p163", "p173", "p164"]}),
    # before_after
    ("before_after", "On prv1, what has to be done immediately before op 110?",
     {"all": ["Insert valve stem", "Press-fit guide bushing"], "none": ["Tighten lock nut"]}),
    ("before_after", "Once the lock nut on prv1 is tightened, which operation comes next?",
     {"all": ["diaphragm"], "none": ["Pre-tighten", "Install stem assembly"]}),
    ("before_after", "Everything that must be finished before op 50 (spring assembly) can start on prv1?",
     {"all": ["Install diaphragm", "Install spring seat", "Tighten lock nut", "Install stem assembly",
              "Insert valve stem", "Press-fit guide bushing", "Install stem O-ring"],
      "none": ["Press-fit valve seat", "Install seat O-ring", "Pre-tighten bonnet"]}),
    ("before_after", "prv1: which ops can follow directly after op 50?",
     {"all": ["Pre-tighten bonnet", "Apply torque"], "none": ["Tighten lock nut"]}),
    ("before_after", "Does the valve seat press-fit on prv1 depend on op 10?", {"yes": True}),
    ("before_after", "On prv1, does pressing in the guide bushing have to wait for the seat O-ring?", {"yes": False}),
    ("before_after", "In cn1, what's the step right after the spring goes in?",
     {"all": ["Install plug"], "none": ["Pre-tighten"]}),
    # times (prv1 only; the valves state no times)
    ("times", "How long is op 90 on prv1?", {"pattern": r"\b138\b"}),
    ("times", "cycle time for press-fitting the valve seat in prv1?", {"pattern": r"\b82\b"}),
    ("times", "How many seconds does the final torquing of the bonnet take on prv1?", {"pattern": r"\b78\b"}),
    ("times", "What's the total assembly time for prv1?", {"pattern": r"\b1,?135\b|\b18\.9\d*\s*min"}),
    ("times", "Time for the lock nut step on the pressure reducing valve?", {"pattern": r"\b58\b"}),
    ("times", "how long does fitting the O-ring onto the valve stem take (prv1)?", {"pattern": r"\b102\b"}),
    ("times", "What's the time for op 40 on prv1?", {"pattern": r"\b94\b"}),
    # counts
    ("counts", "How many operations are in the prv1 routing?", {"pattern": r"\b12\b|\btwelve\b"}),
    ("counts", "How many steps does cn10 have?", {"pattern": r"\b12\b|\btwelve\b"}),
    ("counts", "number of steps in cn6?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "How many different tools are used on prv1?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "How many parts go into cn3?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many set screws does cn10 take?", {"pattern": r"\b2\b|\btwo\b"}),
    # products_using
    ("products_using", "Which products use the pressing tool?",
     {"pattern": prods(["prv1", "cn5", "cn6", "cn7", "cn8", "cn10", "cn14", "cn15"],
                       ["cn1", "cn2", "cn3", "cn4", "cn9", "cn11", "cn12", "cn13", "cn16", "cn17", "cn18", "cn19"])}),
    ("products_using", "Which valves use O-ring p175?",
     {"pattern": prods(["cn1", "cn9", "cn11", "cn12", "cn13", "cn16"], ["cn2", "cn17", "cn19"])}),
    ("products_using", "where is p178 used?", {"pattern": prods(["cn5", "cn8"], ["cn6", "cn7"])}),
    ("products_using", "Which products need spring p161?", {"pattern": prods(["cn14", "cn15"], ["cn13", "cn16"])}),
    ("products_using", "What products have plug p111 in them?",
     {"pattern": prods(["cn1", "cn11", "cn12", "cn13", "cn16"], ["cn2", "cn17"])}),
    ("products_using", "Which assemblies take O-ring p172?",
     {"pattern": prods(["cn2", "cn16", "cn17"], ["cn1", "cn11"])}),
    # loose_step
    ("loose_step", "On prv1, which op is the one where the bushing gets pressed into the body?", {"pattern": r"\b100\b"}),
    ("loose_step", "prv1 - the step where the diaphragm goes on, what op number is it?", {"pattern": r"\b30\b"}),
    ("loose_step", "Which prv1 operation screws the nut down on the stem?", {"pattern": r"\b120\b"}),
    ("loose_step", "At which step in cn10 does the pin go into the connecting rod?", {"pattern": r"\b10\b"}),
    ("loose_step", "In cn9, which step is where the retaining ring gets put in?", {"pattern": r"\b4\b"}),
    ("loose_step", "Which step on cn5 presses the threaded plug into place?", {"pattern": r"\b3\b"}),
    # part_ref
    ("part_ref", "What is p212?", {"all": ["lock nut"]}),
    ("part_ref", "what's part p164?", {"all": ["conical valve sleeve"]}),
    ("part_ref", "How many of p157 does cn10 need?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "What is p181 for?", {"all": ["steel ball"]}),
    ("part_ref", "Tell me what p203 is.", {"all": ["valve body"]}),
    # refuse (no part ID in the question)
    ("refuse", "How long does cn4 take to assemble?", {"refuse": True}),
    ("refuse", "What is the cycle time of step 3 on cn10?", {"refuse": True}),
    ("refuse", "What torque value is specified for the bonnet on prv1?", {"refuse": True}),
    ("refuse", "Who supplies the diaphragm for prv1?", {"refuse": True}),
    ("refuse", "What's the takt time of the prv1 line?", {"refuse": True}),
    ("refuse", "How many operators are needed to build cn7?", {"refuse": True}),
    ("refuse", "What's the first operation on cn25?", {"refuse": True}),
    ("refuse", "What does one pressure reducing valve cost to make?", {"refuse": True}),
]

out = Path(__file__).with_name("questions.jsonl")
out.write_text("".join(json.dumps({"category": c, "question": q, "expect": e}) + "\n" for c, q, e in Q))
print(len(Q), "questions ->", out)
