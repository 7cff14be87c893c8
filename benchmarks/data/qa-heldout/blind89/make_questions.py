"""Write questions.jsonl for held-out set blind89 (written blind; docs are the paper's connector and valve texts)."""
import json
from pathlib import Path


def prods(*names):
    """Whole-word pattern: every product named (cm1 must not be satisfied by cm13)."""
    return "(?s)" + "".join(rf"(?=.*\b{n}\b)" for n in names)


REFUSE = {"refuse": True}

Q = [
    # first_last
    ("first_last", "A customer on the cm4 connector line wants to know what the very first thing is that gets done to it.", {"all": ["laser marking"]}),
    ("first_last", "They're asking what the operator starts with when building connector cm16 - can you check?", {"all": ["break"]}),
    ("first_last", "Can you tell me what the final operation on cm13 is? The customer thinks it's the air blow but isn't sure.", {"all": ["withstand voltage"]}),
    ("first_last", "customer asks: relief valve cn9, what's the last thing done before it's finished", {"all": ["lock nut"]}),
    ("first_last", "The client would like to know which operation opens the assembly of check valve cn3.", {"all": ["steel ball"]}),
    ("first_last", "Quick one from a caller: how does the cn14 build end, what's the closing step?", {"all": ["pin"], "none": ["o-ring"]}),
    # product_tools
    ("product_tools", "The customer wants a list of every tool their people need to put together check valve cn1.", {"all": ["O-ring tool", "general tool", "thread tightening tool", "O-ring installation tool"]}),
    ("product_tools", "They're asking which tools are needed across the whole cn5 check valve assembly.", {"all": ["general tool", "pressing tool", "O-ring installation tool"], "none": ["thread tightening"]}),
    ("product_tools", "can you tell me what equipment gets used on connector cm17 from start to finish?", {"all": ["go/no-go gauge", "test fixture", "DP series"]}),
    ("product_tools", "Customer is kitting out a bench for cn12 - what tools does that valve call for?", {"all": ["O-ring tool", "general tool", "thread tool"], "none": ["thread tightening"]}),
    ("product_tools", "A buyer wants to know all the tools involved in building the cm16 connector.", {"all": ["hand press", "press-fit fixture", "rubber hammer", "soldering iron", "continuity tester"]}),
    # product_parts
    ("product_parts", "The customer needs the full bill of parts for check valve cn1, part numbers please.", {"ids": ["p175", "p111", "p113", "p109", "p115", "p167"]}),
    ("product_parts", "They'd like to know which part numbers go into relief valve cn10 altogether.", {"ids": ["p176", "p138", "p166", "p145", "p181", "p140", "p142", "p139", "p141", "p143", "p144", "p162", "p157"]}),
    ("product_parts", "Can you list the parts that make up connector cm13?", {"ids": ["p12", "p56", "p2", "p84"]}),
    ("product_parts", "customer asking what components are consumed when assembling cn7", {"ids": ["p93", "p152", "p147", "p129", "p101"]}),
    # before_after (document order only; the KB stores a chain per product)
    ("before_after", "On relief valve cn9, the customer wants to know what happens straight after the retaining ring goes in.", {"all": ["spring"], "none": ["lock nut"]}),
    ("before_after", "For cm14 they're asking which step comes immediately before the guide pins are fitted.", {"all": ["fastener"], "none": ["withstand"]}),
    ("before_after", "Can you tell me everything that has to be done on cn5 before the O-ring is put on?", {"all": ["valve core", "valve seat", "threaded plug"]}),
    ("before_after", "A caller wants to know what follows the template inspection on connector cm3.", {"all": ["air blow"], "none": ["press-fit"]}),
    ("before_after", "For cn18, what's still left to do once the conical valve core has been inserted?", {"all": ["plug", "torque"], "none": ["install o-ring"]}),
    ("before_after", "The customer wants to confirm: on cm7, is the pre-snap claw check done before the snap-fit?", {"yes": True}),
    ("before_after", "They're asking whether the spring goes into cn2 ahead of the valve core.", {"yes": False}),
    # times (the documents state no times: refusals)
    ("times", "How long does the press-fit on connector cm2 take? The customer is planning staffing.", REFUSE),
    ("times", "customer wants the total build time for relief valve cn10, in minutes if possible", REFUSE),
    ("times", "Can you tell me how many seconds step 4 of check valve cn1 takes?", REFUSE),
    ("times", "They're asking what the cycle time of the laser marking on cm4 is.", REFUSE),
    ("times", "A planner asks how long it takes overall to assemble one cm16.", REFUSE),
    ("times", "How much time goes into fitting the O-ring on cn5?", REFUSE),
    ("times", "The customer would like to know the duration of the lock nut step on cn9.", REFUSE),
    # counts
    ("counts", "How many steps are there in the cm16 connector process? The customer counted and got confused.", {"pattern": r"\b28\b"}),
    ("counts", "They want to know how many operations relief valve cn10 has in total.", {"pattern": r"\b12\b"}),
    ("counts", "Can you tell me how many positioning springs go into a cm12?", {"pattern": r"\b14\b"}),
    ("counts", "customer asks how many threaded open socket parts are fitted on cm14", {"pattern": r"\b12\b"}),
    ("counts", "How many different tools does the cn5 check valve need?", {"pattern": r"\b(3|three)\b"}),
    ("counts", "The client is asking for the number of process steps on connector cm19.", {"pattern": r"\b23\b"}),
    # products_using
    ("products_using", "The customer wants to know which connectors need the foolproof positioning post p68.", {"pattern": prods("cm7", "cm10", "cm11")}),
    ("products_using", "They're asking which products need an electric screwdriver.", {"pattern": prods("cm1", "cm13", "cm14")}),
    ("products_using", "Can you tell me every valve that takes O-ring p175?", {"pattern": prods("cn1", "cn9", "cn11", "cn12", "cn13", "cn16")}),
    ("products_using", "Which products is the pressing tool used on? Customer wants to know before they move it.", {"pattern": prods("cn5", "cn6", "cn7", "cn8", "cn10", "cn14", "cn15")}),
    ("products_using", "A caller asks where the pan head screws p84 get used.", {"pattern": prods("cm13", "cm14")}),
    ("products_using", "Which connectors are press-fitted with automation equipment?", {"pattern": prods("cm2", "cm3")}),
    # loose_step
    ("loose_step", "On cm14 there's a bit where the part gets dunked in oil - which step number is that?", {"pattern": r"\b2\b"}),
    ("loose_step", "For cm1, when they drive the M4 screws in, what do they use to do it?", {"all": ["electric screwdriver"]}),
    ("loose_step", "The customer asks how much torque goes on when the valve core gets torqued up on cn10.", {"pattern": r"3\s*(-|–|to)\s*5"}),
    ("loose_step", "On cm19, what temperature does the kit have to be at for the heat shrinking?", {"pattern": r"\b290\b"}),
    ("loose_step", "When the wires are being tinned on cm16, how hot should it be?", {"pattern": r"\b420\b"}),
    ("loose_step", "The step on cn7 where the sleeve gets pushed into the main seat - what tool is that done with?", {"all": ["pressing tool"]}),
    # part_ref
    ("part_ref", "Customer found a p17 in a bag - what is it?", {"all": ["screw"], "pattern": r"\bM4\b"}),
    ("part_ref", "They're asking what p85 is used for.", {"all": ["CCD"]}),
    ("part_ref", "How many p27 springs go into one cm6 in total?", {"pattern": r"\b(4|four)\b"}),
    ("part_ref", "can you tell me what part p83 actually is?", {"all": ["oil"]}),
    ("part_ref", "What is p157 and how many of them does a valve need?", {"all": ["set screw"], "pattern": r"\b(2|two)\b"}),
    # refuse (no part ID in the question)
    ("refuse", "What torque value should be applied in the apply-torque step on cn1?", REFUSE),
    ("refuse", "The customer wants to know who supplies the O-rings for cn2.", REFUSE),
    ("refuse", "Can you tell me the unit cost of connector cm5?", REFUSE),
    ("refuse", "What colour should the laser marking on cm4 be?", REFUSE),
    ("refuse", "They're asking what test voltage the withstand voltage test on cm13 uses.", REFUSE),
    ("refuse", "A customer wants the assembly steps for connector cm20.", REFUSE),
    ("refuse", "What's the cracking pressure that relief valve cn9 is set to?", REFUSE),
    ("refuse", "Which operator shift is responsible for building cm8?", REFUSE),
]

out = Path(__file__).with_name("questions.jsonl")
with out.open("w") as f:
    for cat, q, e in Q:
        f.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
print(len(Q), "questions ->", out)
