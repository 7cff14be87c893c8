"""Write questions.jsonl for blind619 (docs/data_valve.txt, the paper's valve document)."""
import json
from pathlib import Path

ALL = [f"cn{i}" for i in range(1, 20)]


def products(*names):
    """Whole-word pattern: every named product, none of the others (so cn1 never matches cn13)."""
    pos = "".join(rf"(?=.*\b{n}\b)" for n in names)
    neg = "".join(rf"(?!.*\b{n}\b)" for n in ALL if n not in names)
    return "(?s)^" + pos + neg


R = {"refuse": True}
Q = [
    # first_last
    ("first_last", "Which operation concludes the assembly of relief valve cn9?", {"all": ["lock nut"]}),
    ("first_last", "Please state the final operation performed on cn10.", {"all": ["set screw"]}),
    ("first_last", "With which operation does the assembly of check valve cn5 begin?", {"all": ["valve core"]}),
    ("first_last", "Is it correct that the last operation on cn7 is the installation of the valve sleeve?", {"yes": True}),
    ("first_last", "What is the opening step of the cn14 procedure?", {"all": ["spring"], "none": ["pin"]}),
    ("first_last", "For the record: what operation closes out cn18?", {"all": ["apply torque"]}),
    # product_tools
    ("product_tools", "List every tool required across the full assembly of cn5.",
     {"all": ["general tool", "pressing tool", "O-ring installation tool"], "none": ["thread tightening"]}),
    ("product_tools", "Which tools does the cn9 relief valve procedure call for, in total?",
     {"all": ["O-ring tool", "O-ring installation tool", "general tool", "thread tightening tool"], "none": ["pressing tool"]}),
    ("product_tools", "Identify all tooling used when building check valve cn12.",
     {"all": ["O-ring tool", "general tool", "thread tool"], "none": ["pressing tool", "thread tightening"]}),
    ("product_tools", "What tools must be available at the station to assemble cn14 completely?",
     {"all": ["general tool", "pressing tool"], "none": ["O-ring", "thread"]}),
    ("product_tools", "Enumerate the tools referenced in the cn18 process.",
     {"all": ["O-ring tool", "general tool", "thread tightening tool"], "none": ["pressing tool", "installation tool"]}),
    # product_parts
    ("product_parts", "Provide the complete list of part numbers consumed in assembling cn7.",
     {"ids": ["p93", "p152", "p147", "p129", "p101"]}),
    ("product_parts", "Which numbered parts make up relief valve cn10? Please list all of them.",
     {"ids": ["p176", "p138", "p166", "p145", "p181", "p140", "p142", "p139", "p141", "p143", "p144", "p162", "p157"]}),
    ("product_parts", "For audit purposes, give me every part number appearing in the cn19 procedure.",
     {"ids": ["p174", "p126", "p180", "p163", "p173", "p164"]}),
    ("product_parts", "What is the bill of parts for check valve cn4?",
     {"ids": ["p104", "p102", "p90", "p106", "p177"]}),
    # before_after
    ("before_after", "In cn9, which operation immediately follows the fitting of the retaining ring?",
     {"all": ["spring"], "none": ["lock nut"]}),
    ("before_after", "On cn10, what is done directly before the pin is inserted into the connecting rod?",
     {"all": ["adjusting pin"], "none": ["set screw", "component assembly"]}),
    ("before_after", "Once the conical valve core has been installed on cn18, what is the next operation?",
     {"all": ["plug"], "none": ["apply torque"]}),
    ("before_after", "Which operations have to be completed on cn5 before the O-ring can be installed?",
     {"all": ["valve core", "valve seat", "threaded plug"]}),
    ("before_after", "Is it correct that on cn7 the valve core is installed before the valve seat?", {"yes": True}),
    ("before_after", "For cn14, which operation directly precedes pressing the pin into the valve body?",
     {"all": ["valve body"], "none": ["steel ball"]}),
    ("before_after", "After the conical valve sleeve goes into cn19, which operations remain to be carried out?",
     {"all": ["plug", "pre-tighten", "torque"], "none": ["O-ring"]}),
    # times (the document states no times: all refusals)
    ("times", "How long does the lock nut installation on cn9 take?", R),
    ("times", "What is the total cycle time for relief valve cn10?", R),
    ("times", "How many seconds are allotted to the torque application on cn18?", R),
    ("times", "Please give the duration of step 3 of cn5.", R),
    ("times", "What is the standard time for the O-ring fitting at the start of cn7?", R),
    ("times", "How many minutes does the complete assembly of cn1 require?", R),
    ("times", "State the processing time for the second operation of cn19.", R),
    # counts
    ("counts", "How many operations does the cn10 procedure comprise?", {"pattern": r"\b(12|twelve)\b"}),
    ("counts", "What is the number of steps in the assembly of relief valve cn9?", {"pattern": r"\b(10|ten)\b"}),
    ("counts", "How many O-rings are fitted during the cn18 assembly?", {"pattern": r"\b(3|three)\b"}),
    ("counts", "How many distinct tools are used in building cn5?", {"pattern": r"\b(3|three)\b"}),
    ("counts", "What quantity of set screws does cn10 require?", {"pattern": r"\b(2|two)\b"}),
    ("counts", "How many different parts go into check valve cn14?", {"pattern": r"\b(5|five)\b"}),
    # products_using
    ("products_using", "Which products require the pressing tool at any step?",
     {"pattern": products("cn5", "cn6", "cn7", "cn8", "cn10", "cn14", "cn15")}),
    ("products_using", "In which products is plug p111 used?",
     {"pattern": products("cn1", "cn11", "cn12", "cn13", "cn16")}),
    ("products_using", "Identify all valves whose procedure calls for O-ring p172.",
     {"pattern": products("cn2", "cn16", "cn17")}),
    ("products_using", "Which assemblies make use of O-ring p178?", {"pattern": products("cn5", "cn8")}),
    ("products_using", "In which products is O-ring p173 fitted?", {"pattern": products("cn9", "cn19")}),
    ("products_using", "Which check valves contain valve body p159?", {"pattern": products("cn14", "cn15")}),
    # loose_step
    ("loose_step", "On cn10, what tool is used for the bit where the small steel ball is pushed into the side hole of the spring seat?",
     {"all": ["pressing tool"]}),
    ("loose_step", "Which part number goes on in the cn9 step where the nut is put onto the adjusting screw to lock it?",
     {"ids": ["p97"]}),
    ("loose_step", "Which step number on cn5 is the one where the threaded plug gets pressed home?",
     {"pattern": r"\b(3|three|third)\b"}),
    ("loose_step", "What part is used on cn19 when the conical sleeve is dropped into the outer seat?",
     {"ids": ["p164"]}),
    ("loose_step", "On cn8, which part is used where the conical spring is seated in the valve seat's inner step?",
     {"ids": ["p122"]}),
    ("loose_step", "At which step of cn10 is the connecting rod screwed into the valve core?",
     {"pattern": r"\b(7|seven|seventh)\b"}),
    # part_ref
    ("part_ref", "What is part p181, and where is it used?", {"all": ["steel ball"], "pattern": r"\bcn10\b"}),
    ("part_ref", "How many pieces of p157 are called for?", {"pattern": r"\b(2|two)\b"}),
    ("part_ref", "Please identify part p164.", {"all": ["conical valve sleeve"]}),
    ("part_ref", "Is it correct that p146 is the plug screwed into the valve seat on cn18?", {"yes": True}),
    ("part_ref", "In which operation of cn7 is p101 installed?", {"all": ["valve seat"]}),
    # refuse
    ("refuse", "What torque value in N-m is specified for the final tightening of cn18?", R),
    ("refuse", "Who is the approved supplier for the O-rings on cn2?", R),
    ("refuse", "How many operators are assigned to the cn9 assembly line?", R),
    ("refuse", "What material is the valve housing of cn1 made of?", R),
    ("refuse", "What is the set cracking pressure of relief valve cn9?", R),
    ("refuse", "Which lubricant should be applied to the O-rings before fitting on cn13?", R),
    ("refuse", "What is the first operation of check valve cn20?", R),
    ("refuse", "At what pressure is cn16 leak-tested after assembly?", R),
]

out = Path(__file__).with_name("questions.jsonl")
with open(out, "w", encoding="utf-8") as fh:
    for cat, q, e in Q:
        fh.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
print(len(Q), "questions ->", out)
