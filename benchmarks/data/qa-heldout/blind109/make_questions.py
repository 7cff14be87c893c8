"""Write questions.jsonl for the held-out set blind109 (written blind, expectations from kb show)."""
import json
from pathlib import Path


def prods(yes, no=()):
    """Whole-word pattern: every product in `yes` named, none of `no`."""
    head = "(?s)" + "".join(rf"(?!.*\b{p}\b)" for p in no)
    return head + "".join(rf"(?=.*\b{p}\b)" for p in yes)


ALL_CN = [f"cn{i}" for i in range(1, 20)]
Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# first_last (check valves: document order)
q("first_last", "Which working step comes at first by the check valve cn5?", all=["Install valve core"])
q("first_last", "With which working step is cn18 finished at the end?", all=["Apply torque"])
q("first_last", "What is the last operation of the relief valve cn9?", all=["Install lock nut"])
q("first_last", "By cn14, which operation stands at the beginning?", all=["Install spring"], none=["Install steel ball"])
q("first_last", "the cn7 valve, what do we make as the very last working step there", all=["Install valve sleeve"])
q("first_last", "Is it so that cn8 ends with the valve seat? Which step is the last one at cn8?", all=["Install valve seat"])

# product_tools
q("product_tools", "Which tools need I for the complete prv1, all of them?",
  all=["O-ring tool", "pressing tool", "general tool", "thread tightening tool"])
q("product_tools", "What tools are used over all steps of cn12?",
  all=["O-ring tool", "general tool", "thread tool"], none=["pressing tool", "installation tool"])
q("product_tools", "give me the tool list for the check valve cn5 please",
  all=["general tool", "pressing tool", "O-ring installation tool"], none=["thread tightening"])
q("product_tools", "For cn14, with which tools is it assembled?",
  all=["general tool", "pressing tool"], none=["O-ring", "thread"])
q("product_tools", "Which tools come to use in the assembly of cn1?",
  all=["O-ring tool", "general tool", "thread tightening tool", "O-ring installation tool"], none=["pressing tool"])

# product_parts
q("product_parts", "Which parts go into the pressure reducing valve prv1, the whole list with part numbers?",
  ids=[f"p{n}" for n in range(201, 213)])
q("product_parts", "What parts needs cn3 over all steps?", ids=["p105", "p103", "p91", "p107", "p11"])
q("product_parts", "List me all part numbers of check valve cn8.", ids=["p178", "p127", "p122", "p128", "p130"])
q("product_parts", "which components are built into cn19", ids=["p174", "p126", "p180", "p163", "p173", "p164"])

# before_after (prv1 has a real precedence; cn by document order)
q("before_after", "What must be done directly before the lock nut gets tightened at prv1?",
  all=["Install stem assembly"], none=["Insert valve stem", "Press-fit guide bushing", "Install stem O-ring"])
q("before_after", "At prv1, which working steps all must be finished before the spring assembly can be installed, also the indirect ones?",
  all=["Install diaphragm", "Install spring seat", "Tighten lock nut", "Install stem assembly", "Insert valve stem",
       "Press-fit guide bushing", "Install stem O-ring"],
  none=["Install seat O-ring", "Press-fit valve seat", "Pre-tighten bonnet", "Apply torque"])
q("before_after", "What comes directly after the installing of the spring assembly on prv1?",
  all=["Pre-tighten bonnet", "Apply torque"], none=["Install diaphragm", "Tighten lock nut"])
q("before_after", "Is it so that at prv1 the press-fit of the valve seat must wait until the seat O-ring is in?", yes=True)
q("before_after", "Which working step follows directly on the diaphragm at prv1?",
  all=["Install spring assembly"], none=["Pre-tighten bonnet"])
q("before_after", "Before the diaphragm at prv1 can be placed, what must be done directly before it?",
  all=["Tighten lock nut"], none=["Install spring assembly"])
q("before_after", "At cn1, which working step comes directly after the pre-tightening of the valve housing?",
  all=["Apply torque"], none=["Install plug"])

# times (only prv1 states times; seconds as stored)
q("times", "How much time needs the step 9 at prv1?", pattern=r"\b138\b")
q("times", "How long takes the press-fit of the guide bushing on prv1?", pattern=r"\b102\b")
q("times", "Which time is given at prv1 for the applying of the torque?", pattern=r"\b78\b")
q("times", "How much time needs the whole prv1 together, all twelve operations summed?",
  pattern=r"\b1135\b|18\s*min\w*\s*(and\s*)?55|18[.,]9\d*\s*min")
q("times", "How many seconds is the operation 110 at prv1?", pattern=r"\b147\b")
q("times", "how long is the pre-tightening of the bonnet for prv1", pattern=r"\b67\b")
q("times", "At prv1 the two press-fit operations, how long do they take together?", pattern=r"\b184\b|3\s*min\w*\s*(and\s*)?4\b")

# counts
q("counts", "How many working steps has the relief valve cn10?", pattern=r"\b12\b|twelve")
q("counts", "How many operations are in cn9?", pattern=r"\b10\b|\bten\b")
q("counts", "How many different tools are needed for prv1?", pattern=r"\b4\b|\bfour\b")
q("counts", "How many set screws are screwed into cn10?", pattern=r"\b2\b|\btwo\b")
q("counts", "How many O-rings are put in at cn18 in total?", pattern=r"\b3\b|\bthree\b")
q("counts", "At prv1, in how many steps is the thread tightening tool used?", pattern=r"\b3\b|\bthree\b")

# products_using
q("products_using", "Which products need the part p175?",
  pattern=prods(["cn1", "cn9", "cn11", "cn12", "cn13", "cn16"],
                [p for p in ALL_CN + ["prv1"] if p not in {"cn1", "cn9", "cn11", "cn12", "cn13", "cn16"}]))
q("products_using", "In which valves is p178 used?",
  pattern=prods(["cn5", "cn8"], [p for p in ALL_CN + ["prv1"] if p not in {"cn5", "cn8"}]))
q("products_using", "the plug p111, in which products is it built in?",
  pattern=prods(["cn1", "cn11", "cn12", "cn13", "cn16"],
                [p for p in ALL_CN + ["prv1"] if p not in {"cn1", "cn11", "cn12", "cn13", "cn16"}]))
q("products_using", "Which products work with the pressing tool?",
  pattern=prods(["prv1", "cn5", "cn6", "cn7", "cn8", "cn10", "cn14", "cn15"],
                [p for p in ALL_CN if p not in {"cn5", "cn6", "cn7", "cn8", "cn10", "cn14", "cn15"}]))
q("products_using", "Where is the valve body p203 needed, which product?", pattern=prods(["prv1"], ALL_CN))
q("products_using", "Which products use the O-ring p173?",
  pattern=prods(["cn9", "cn19"], [p for p in ALL_CN + ["prv1"] if p not in {"cn9", "cn19"}]))

# loose_step
q("loose_step", "At prv1, which working step is it where the bonnet is tightened to the specified torque?",
  all=["Apply torque"], none=["Tighten lock nut"])
q("loose_step", "cn10: the bit where the small steel ball is pressed into the side hole of the spring seat, which tool needs it?",
  all=["pressing tool"])
q("loose_step", "Which tool is used at cn9 for putting the retaining ring into the groove?",
  all=["O-ring installation tool"])
q("loose_step", "At prv1 the pre-assembly where the O-ring comes onto the valve stem, how much time needs it?",
  pattern=r"\b102\b")
q("loose_step", "At cn10, the working step where the pin gets inserted into the side hole of the connecting rod, which step number is that?",
  pattern=r"\b10\b")
q("loose_step", "Which parts are needed at cn18 in the step where the conical valve core is put into the valve seat?",
  ids=["p100", "p148"])

# part_ref
q("part_ref", "what is p209 for at prv1?", all=["valve stem"])
q("part_ref", "How many of part p157 are needed?", pattern=r"\b2\b|\btwo\b")
q("part_ref", "Part p165, what is it and in which product is it used?", all=["retaining ring"], pattern=r"\bcn9\b")
q("part_ref", "In which working steps of cn7 is p147 used?", all=["Install spring", "Install valve sleeve"])
q("part_ref", "What kind of part is p11?", all=["O-ring"], pattern=r"\bcn3\b")

# refuse (no times for the valves; values the documents do not give)
q("refuse", "How much time needs the Install plug at cn1?", refuse=True)
q("refuse", "How long takes the whole assembly of the relief valve cn10 in seconds?", refuse=True)
q("refuse", "With which torque in Nm is the bonnet of prv1 tightened?", refuse=True)
q("refuse", "Which supplier delivers the diaphragm for prv1?", refuse=True)
q("refuse", "How many seconds needs the last O-ring step at cn17?", refuse=True)
q("refuse", "Which takt time is specified for the line of prv1?", refuse=True)
q("refuse", "What is the first working step of the check valve cn25?", refuse=True)
q("refuse", "how long is the pre-tightening of the valve housing at cn13", refuse=True)

out = Path(__file__).with_name("questions.jsonl")
out.write_text("".join(json.dumps(r) + "\n" for r in Q))
print(len(Q), "questions ->", out)
