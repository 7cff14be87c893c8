"""Writes questions.jsonl for blind85 (paper documents data_connector.txt / data_valve.txt; document order, no times)."""
import json
from pathlib import Path


def has(*prods):
    return "".join(rf"(?=[\s\S]*\b{p}\b)" for p in prods)


def hasnot(*prods):
    return "".join(rf"(?![\s\S]*\b{p}\b)" for p in prods)


R = {"refuse": True}
Q = [
    ("first_last", "what's the very first thing done on connector cm1?", {"all": ["Install socket part"]}),
    ("first_last", "cm13 - which op closes out the process?", {"all": ["Withstand voltage test"]}),
    ("first_last", "Last step of check valve cn7 please", {"all": ["Install valve sleeve"]}),
    ("first_last", "how do we start on cn5", {"all": ["Install valve core"]}),
    ("first_last", "First operation for the cm7 connector?", {"all": ["Laser marking"]}),
    ("first_last", "what do we finsh cn8 with?", {"all": ["Install valve seat"]}),
    ("product_tools", "Which tools do I need for cm13?", {"all": ["electric screwdriver", "withstand voltage fixture"]}),
    ("product_tools", "list every tool used building cn5", {"all": ["general tool", "pressing tool", "O-ring installation tool"]}),
    ("product_tools", "what tooling goes into valve cn3, all of it", {"all": ["general tool", "thread tightening tool", "O-ring installation tool"]}),
    ("product_tools", "tools for cn1?", {"all": ["O-ring tool", "general tool", "thread tightening tool", "O-ring installation tool"]}),
    ("product_tools", "What do I have to have at the bench to assemble cn12, tool-wise?", {"all": ["O-ring tool", "general tool", "thread tool"]}),
    ("product_parts", "Give me all the parts in check valve cn1", {"ids": ["p109", "p111", "p113", "p115", "p167", "p175"]}),
    ("product_parts", "what parts does cn5 consist of", {"ids": ["p116", "p118", "p120", "p122", "p178"]}),
    ("product_parts", "full parts list for cn7?", {"ids": ["p101", "p129", "p147", "p152", "p93"]}),
    ("product_parts", "which part numbers go into connector cm13", {"ids": ["p12", "p2", "p56", "p84"]}),
    ("before_after", "On cn1, what comes straight after the spring goes in?", {"all": ["Install plug"], "none": ["Pre-tighten"]}),
    ("before_after", "cm15: what's the step just before the CCD inspection", {"all": ["Install positioning claw"], "none": ["TPA"]}),
    ("before_after", "what's next after press-fitting the threaded plug on cn5?", {"all": ["Install O-ring"]}),
    ("before_after", "in cm7 which check happens right before the snap-fit", {"all": ["Pre-snap claw check"], "none": ["Post-snap"]}),
    ("before_after", "For cn7, what is done immediately before the valve core is installed?", {"all": ["Install spring"], "none": ["Install valve seat"]}),
    ("before_after", "cm13 after snap fit whats the next op", {"all": ["Install fastener"], "none": ["Withstand"]}),
    ("before_after", "cn8 - which step follows installing the conical spring?", {"all": ["Install valve core"], "none": ["threaded plug"]}),
    ("times", "How long does step 3 of cn1 take?", R),
    ("times", "total assembly time for cm1 in seconds?", R),
    ("times", "how many seconds is the laser marking on cm7", R),
    ("times", "What's the overall time for the cm15 connector, in minutes?", R),
    ("times", "how long is the press-fit of the threaded plug on cn5", R),
    ("times", "cn7 start to finish - how much time?", R),
    ("times", "duration of the air blow at the end of cm13?", R),
    ("counts", "How many steps does cm1 have?", {"pattern": r"\b9\b"}),
    ("counts", "number of operations in relief valve cn9", {"pattern": r"\b10\b"}),
    ("counts", "how many steps in cn1", {"pattern": r"\b7\b"}),
    ("counts", "How many positioning springs go into cm7?", {"pattern": r"\b6\b"}),
    ("counts", "how many threaded pins does cm13 take", {"pattern": r"\b12\b"}),
    ("counts", "cm15 has how many steps?", {"pattern": r"\b5\b"}),
    ("products_using", "Which products use the electric screwdriver?", {"pattern": has("cm1", "cm13", "cm14") + hasnot("cm4")}),
    ("products_using", "where is the withstand voltage fixture used", {"pattern": has("cm13", "cm14")}),
    ("products_using", "which connectors need the automation equipment?", {"pattern": has("cm2", "cm3")}),
    ("products_using", "what products is the hand press used on", {"pattern": has("cm9", "cm16", "cm18", "cm19")}),
    ("products_using", "Which valves call for the pressing tool?", {"pattern": has("cn5", "cn6", "cn7", "cn8", "cn10", "cn14", "cn15") + hasnot("cn1", "cn3")}),
    ("products_using", "which products use p84", {"pattern": has("cm13", "cm14")}),
    ("loose_step", "cm15, the bit where the TPA insulator goes in - which step number is that?", {"pattern": r"\b4\b", "all": ["TPA"]}),
    ("loose_step", "on cn5 which step presses the threaded plug home?", {"all": ["Press-fit threaded plug"], "pattern": r"\b3\b"}),
    ("loose_step", "In cm1 where do the screws get tightened?", {"all": ["Install screws"], "pattern": r"\b8\b"}),
    ("loose_step", "cn7 the step where the main valve seat gets put on and pre-pressed", {"all": ["Install valve seat"], "pattern": r"\b4\b"}),
    ("loose_step", "cm7 - which step checks the spring direction after snapping?", {"all": ["Post-snap claw check"], "pattern": r"\b5\b"}),
    ("loose_step", "which step on cn1 is the torqueing one", {"all": ["Apply torque"], "pattern": r"\b6\b"}),
    ("part_ref", "what is p17 for?", {"all": ["screw"], "pattern": r"\bcm1\b"}),
    ("part_ref", "what's part p85", {"all": ["CCD"]}),
    ("part_ref", "how many of p28 go into cm15?", {"pattern": r"\b3\b"}),
    ("part_ref", "p152 - what is it and where does it go", {"all": ["conical spring"], "pattern": r"\bcn7\b"}),
    ("part_ref", "What's p167?", {"all": ["O-ring"], "pattern": r"\bcn1\b"}),
    ("refuse", "What torque value do we apply on cn1?", R),
    ("refuse", "who supplies the O-rings for the relief valve?", R),
    ("refuse", "what colour should the laser marking be on cm2", R),
    ("refuse", "What's the takt time of the connector line?", R),
    ("refuse", "which workstation does cm15 run on?", R),
    ("refuse", "how much does the CCD inspection device cost", R),
    ("refuse", "How many cn5 valves do we build per shift?", R),
    ("refuse", "what soldering temperature is used on cm3?", R),
]
out = Path(__file__).with_name("questions.jsonl")
out.write_text("".join(json.dumps({"category": c, "question": q, "expect": e}) + "\n" for c, q, e in Q))
print(len(Q))
