"""Write questions.jsonl for held-out set blind311 (data_valve.txt, the paper's valve document), written blind."""
import json
from pathlib import Path

ALL = [f"cn{i}" for i in range(1, 20)]


def prods(*yes):
    """A pattern: every product in yes named as a whole word, no other cn product named."""
    pos = "".join(rf"(?=.*\b{p}\b)" for p in yes)
    neg = "".join(rf"(?!.*\b{p}\b)" for p in ALL if p not in yes)
    return "(?s)^" + pos + neg


def word(s):
    return rf"\b{s}\b"


Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# first_last 6
q("first_last", "what's the very first thing you do when building cn14?", pattern=r"install spring", none=["steel ball", "valve body"])
q("first_last", "Last operation on the relief valve cn10?", pattern=r"set screw", none=["Component assembly", "adjusting pin"])
q("first_last", "How does the cn19 routing end - which op is the final one?", all=["Apply torque"], none=["Pre-tighten plug"])
q("first_last", "For cn9, which operation opens the sequence?", all=["Install O-ring"], none=["lock nut"])
q("first_last", "cn7 - what do they finish with?", all=["valve sleeve"], none=["valve core"])
q("first_last", "Which step starts off cn3?", all=["steel ball"], none=["torque"])

# product_tools 5
q("product_tools", "What tooling do I need at the bench for the whole of cn1?", all=["O-ring tool", "general tool", "thread tightening tool", "O-ring installation tool"], none=["pressing"])
q("product_tools", "list the tools used across all steps of cn5", all=["general tool", "pressing tool", "O-ring installation tool"], none=["thread"])
q("product_tools", "Which tools show up in the cn12 process?", all=["O-ring tool", "general tool", "thread tool"], none=["pressing", "thread tightening", "installation tool"])
q("product_tools", "cn14: what tools does the operator use?", all=["general tool", "pressing tool"], none=["thread", "O-ring"])
q("product_tools", "Tools required to put together cn19, all of them please", all=["O-ring tool", "general tool", "thread tightening tool"], none=["pressing", "installation tool"])

# product_parts 4
q("product_parts", "Give me the full parts list for cn1 with part numbers.", ids=["p175", "p111", "p113", "p109", "p115", "p167"])
q("product_parts", "which parts go into cn5?", ids=["p118", "p122", "p116", "p120", "p178"])
q("product_parts", "What components make up check valve cn18?", ids=["p94", "p148", "p92", "p95", "p100", "p146"])
q("product_parts", "Bill of materials for cn19 please - every part ID", ids=["p174", "p126", "p180", "p163", "p173", "p164"])

# before_after 7 (document order; the KB stores a chain in step order)
q("before_after", "On cn5, what follows the press-fit of the threaded plug?", all=["O-ring"], none=["Install valve core", "Install valve seat"])
q("before_after", "cn8: everything that has to be done before the valve core goes in?", all=["O-ring", "conical spring"], none=["Install threaded plug", "Install valve seat"])
q("before_after", "What's the step immediately ahead of Install plug in cn18?", all=["conical valve core"], none=["Apply torque"])
q("before_after", "In cn9, once the component assembly step is done, what comes next?", all=["adjusting screw"], none=["lock nut", "retaining ring"])
q("before_after", "After applying torque on cn10, which operations are still left?", all=["adjusting pin", "Component assembly", "set screw"], none=["steel ball", "conical spring"])
q("before_after", "which steps come before fitting the spring seat on cn16?", all=["O-ring", "valve core"], none=["Apply torque", "Pre-tighten"])
q("before_after", "Is the plug installed before the torque is applied on cn17?", yes=True)

# times 7 (the document states no times: refusals)
q("times", "How long does step 3 on cn12 take?", refuse=True)
q("times", "What is the total assembly time for the relief valve cn9?", refuse=True)
q("times", "how many seconds for the torque step on cn1", refuse=True)
q("times", "Cycle time of cn10 in minutes?", refuse=True)
q("times", "How much time does pressing in the pin take on cn14?", refuse=True)
q("times", "If I add up cn5 and cn6, what's the combined work content in seconds?", refuse=True)
q("times", "Duration of the second O-ring step on cn19?", refuse=True)

# counts 6
q("counts", "How many steps does cn10 have?", pattern=word("12"))
q("counts", "number of operations in cn16?", pattern=word("8"))
q("counts", "How many different tools are used on cn5?", pattern=word("3"))
q("counts", "How many set screws go into cn10?", pattern=word("2"))
q("counts", "how many O-rings does cn18 take in total", pattern=word("3"))
q("counts", "Count the distinct parts in cn7 for me.", pattern=word("5"))

# products_using 6
q("products_using", "which of the valves take spring seat p133?", pattern=prods("cn13", "cn16"))
q("products_using", "Where is O-ring p175 used - which products?", pattern=prods("cn1", "cn9", "cn11", "cn12", "cn13", "cn16"))
q("products_using", "what products need the pressing tool at some point?", pattern=prods("cn5", "cn6", "cn7", "cn8", "cn10", "cn14", "cn15"))
q("products_using", "Which valves is plug p110 built into?", pattern=prods("cn2", "cn17"))
q("products_using", "p172 - which assemblies use it?", pattern=prods("cn2", "cn16", "cn17"))
q("products_using", "Which products use conical spring p122?", pattern=prods("cn5", "cn8"))

# loose_step 6
q("loose_step", "cn5, the bit where the threaded plug gets pressed home - what tool is that?", all=["pressing tool"])
q("loose_step", "On cn10 which step number is the one where the little pin goes into the side hole of the connecting rod?", pattern=word("10"))
q("loose_step", "for cn9, when the nut is put on at the end, what's the part number of that nut?", pattern=word("p97"))
q("loose_step", "cn10: the step where the ball gets pressed into the spring seat side hole, which parts does it take?", ids=["p181", "p140"])
q("loose_step", "What tool presses the sleeve into the main seat on cn7?", all=["pressing tool"])
q("loose_step", "on cn3, what is the operation called where the spring and plug assembly is put as a whole into the valve seat?", all=["Rotate valve seat"])

# part_ref 5
q("part_ref", "what is p165 for?", all=["retaining ring"])
q("part_ref", "How many of part p157 are needed?", pattern=word("2"))
q("part_ref", "What is p164?", all=["conical valve sleeve"])
q("part_ref", "Where does p97 go?", pattern=word("cn9"))
q("part_ref", "p100 - what is it and which valve is it in?", all=["conical valve core"], pattern=word("cn18"))

# refuse 8 (the document cannot answer; no part ID in the question)
q("refuse", "What torque value should be applied on cn1?", refuse=True)
q("refuse", "Who supplies the O-rings for these check valves?", refuse=True)
q("refuse", "What material is the valve housing of cn2 made of?", refuse=True)
q("refuse", "How many operators are needed to run cn13?", refuse=True)
q("refuse", "What is the cracking pressure of relief valve cn9?", refuse=True)
q("refuse", "Which workstation is cn4 assembled on?", refuse=True)
q("refuse", "What lubricant goes on the O-rings of cn11?", refuse=True)
q("refuse", "What's the first operation of cn20?", refuse=True)

out = Path(__file__).with_name("questions.jsonl")
out.write_text("".join(json.dumps(x) + "\n" for x in Q))
print(len(Q), "questions")
