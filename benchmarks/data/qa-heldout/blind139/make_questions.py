"""Writes questions.jsonl for held-out set blind139 (written blind; expectations from the documents and kb show)."""
import json
from pathlib import Path


def allp(*prods, no=()):
    """Whole-word pattern: every product in prods named, none of no."""
    s = "(?s)" + "".join(rf"(?=.*\b{p}\b)" for p in prods) + "".join(rf"(?!.*\b{p}\b)" for p in no)
    return s + ".*"


Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# first_last (check valves: document order)
q("first_last", "Hi, new starter on the cn5 bench tomorrow. Which operation does she open with?",
  all=["Install valve core"], none=["Install O-ring"])
q("first_last", "Morning - what is the very last thing we do on a cn7 before it leaves the station?",
  all=["Install valve sleeve"], none=["Install O-ring"])
q("first_last", "Quick one from line 3: cn10, what's the final op in the instruction?",
  all=["set screw"], none=["Component assembly"])
q("first_last", "Hello engineering, for the cn3 check valve, what's step one?",
  all=["Install steel ball"], none=["Install O-ring"])
q("first_last", "Hi all, on cn14 which job closes out the assembly?",
  all=["Install pin"], none=["Install spring"])
q("first_last", "Supervisor here. How does the cn8 routing end - what's the finishing operation?",
  all=["Install valve seat"], none=["Install O-ring"])

# product_tools
q("product_tools", "Hi, I'm setting up a cell for prv1. Which tools do I need at the station for the whole job?",
  all=["O-ring tool", "pressing tool", "general tool", "thread tightening tool"])
q("product_tools", "Hello, what tooling does the cn12 instruction call for, start to finish?",
  all=["O-ring tool", "general tool", "thread tool"], none=["pressing tool", "thread tightening"])
q("product_tools", "Morning. Tool list for building cn7 please - everything the operator touches.",
  all=["O-ring installation tool", "general tool", "pressing tool"], none=["thread"])
q("product_tools", "We're moving cn5 to another bench. Which tools have to go with it?",
  all=["general tool", "pressing tool", "O-ring installation tool"], none=["thread"])
q("product_tools", "Hi, for cn18, which tools are used across all the steps?",
  all=["O-ring tool", "general tool", "thread tightening tool"], none=["pressing tool", "installation tool"])

# product_parts (exact part-ID sets)
q("product_parts", "Hi, kitting question: give me every part number that goes into one prv1.",
  ids=["p201", "p202", "p203", "p204", "p205", "p206", "p207", "p208", "p209", "p210", "p211", "p212"])
q("product_parts", "Hello, stores wants the full parts list for cn13 - which part numbers do I pull?",
  ids=["p175", "p111", "p134", "p131", "p149", "p133", "p168"])
q("product_parts", "Morning, what parts does the cn19 check valve use? Part numbers please.",
  ids=["p174", "p126", "p180", "p163", "p173", "p164"])
q("product_parts", "Hi, which components make up a cn8? Need the part numbers for the kanban cards.",
  ids=["p178", "p127", "p122", "p128", "p130"])

# before_after
q("before_after", "Hi, on prv1, what has to be finished immediately before the stem assembly goes into the body (op 110)?",
  all=["Insert valve stem", "Press-fit guide bushing"], none=["Tighten lock nut", "Install diaphragm"])
q("before_after", "Hello, before anyone fits the diaphragm on prv1, which operations all have to be done already? Whole chain please, not just the last one.",
  all=["Tighten lock nut", "Install stem assembly", "Insert valve stem", "Press-fit guide bushing", "Install stem O-ring"],
  none=["Install seat O-ring", "Press-fit valve seat", "Install spring seat"])
q("before_after", "Once the spring assembly is on (op 50) on prv1, what can the operator do next?",
  all=["Pre-tighten bonnet", "Apply torque"], none=["Tighten lock nut", "Install diaphragm"])
q("before_after", "Quick check for prv1: does the valve seat press-fit (op 20) have to be done before the diaphragm goes in?",
  yes=False)
q("before_after", "Hi, on prv1, which steps can only start after the lock nut has been tightened, directly or further down the line?",
  all=["Install diaphragm", "Install spring assembly", "Pre-tighten bonnet", "Apply torque"],
  none=["Press-fit valve seat", "Install spring seat", "Press-fit guide bushing"])
q("before_after", "cn9 question: after the component assembly step, what's the next thing in the instruction?",
  all=["Install adjusting screw"], none=["lock nut"])
q("before_after", "Hello, on cn16 what is the step right before we apply the torque?",
  all=["Pre-tighten valve housing"], none=["Install O-ring"])

# times (prv1 only; seconds as stored)
q("times", "Hi, how long is op 90 on prv1 supposed to take?", pattern=r"\b138\b|2 ?min(utes)? 18")
q("times", "Morning - how much time is allowed for pressing the guide bushing into the body on prv1?", pattern=r"\b102\b")
q("times", "Hello, what's the standard time for torquing the bonnet on the prv1?", pattern=r"\b78\b")
q("times", "What's the total assembly time for one prv1 if you add up all the operations?",
  pattern=r"\b1,?135\b|18 ?min(utes)?,? (and )?55|18\.9")
q("times", "Hi, how many seconds for tightening the lock nut on prv1?", pattern=r"\b58\b")
q("times", "Line lead asking: time for step 3 on prv1, the diaphragm?", pattern=r"\b71\b")
q("times", "Hello, how long should fitting the O-ring on the seat take for prv1 (the first O-ring job)?",
  pattern=r"\b124\b|2 ?min(utes)? 4\b")

# counts
q("counts", "Hi, how many operations are in the prv1 work instruction?", pattern=r"\b12\b|twelve")
q("counts", "Hello, how many steps does the cn9 relief valve have?", pattern=r"\b10\b|\bten\b")
q("counts", "Stores question: how many set screws go into one cn10?", pattern=r"\b2\b|\btwo\b")
q("counts", "How many different tools does a prv1 build need?", pattern=r"\b4\b|\bfour\b")
q("counts", "Hi, how many O-rings get fitted on a cn18?", pattern=r"\b3\b|\bthree\b")
q("counts", "On prv1, how many of the steps are done with the general tool?", pattern=r"\b5\b|\bfive\b")

# products_using
q("products_using", "Hello, we're short on the thread tool. Which product actually calls for it?",
  pattern=allp("cn12", no=("prv1", "cn1", "cn13")))
q("products_using", "Hi, which valves use O-ring p175? Need to know before we run out.",
  pattern=allp("cn1", "cn9", "cn11", "cn12", "cn13", "cn16", no=("cn2", "cn17", "cn19")))
q("products_using", "Which products is O-ring p178 used in?",
  pattern=allp("cn5", "cn8", no=("cn6", "cn7")))
q("products_using", "The press is going down for service Friday. Which products need the pressing tool?",
  pattern=allp("prv1", "cn5", "cn6", "cn7", "cn8", "cn10", "cn14", "cn15", no=("cn1", "cn2", "cn18", "cn19")))
q("products_using", "Morning, where is p172 fitted - which products?",
  pattern=allp("cn2", "cn16", "cn17", no=("cn1", "cn13")))
q("products_using", "Hi, spring p161 - which valves is that one in?",
  pattern=allp("cn14", "cn15", no=("cn13", "cn16")))

# loose_step
q("loose_step", "Hi, on prv1, the job where the seat gets pushed into the body till it bottoms out - what tool is that done with?",
  all=["pressing tool"], none=["O-ring tool"])
q("loose_step", "cn10: the bit where the little pin goes into the side hole of the connecting rod - what's the pin's part number?",
  pattern=r"\bp162\b")
q("loose_step", "On cn9, which step number is the one where the retaining ring goes into the groove on the valve seat?",
  all=["retaining ring"], pattern=r"\b4\b")
q("loose_step", "For cn5, the step where the threaded plug gets pressed home on the tooling - which tool do we use?",
  all=["pressing tool"], none=["O-ring installation tool"])
q("loose_step", "Hello, on prv1, what's the op number where the bonnet is done up to the spec torque?",
  pattern=r"\b70\b|\bstep 7\b")
q("loose_step", "cn18: where the conical core goes into the seat - what part number is the core?",
  pattern=r"\bp100\b")

# part_ref
q("part_ref", "Hi, what is p211 for?", all=["guide bushing"], pattern=r"\bprv1\b")
q("part_ref", "How many of part p157 does one cn10 take?", all=["set screw"], pattern=r"\b2\b|\btwo\b")
q("part_ref", "Someone left a bin labelled p164 at my station. What is it?", all=["conical valve sleeve"])
q("part_ref", "Where does p165 get fitted?", all=["retaining ring"], pattern=r"\bcn9\b")
q("part_ref", "Hello, which prv1 operations use p203?",
  all=["Press-fit valve seat", "Press-fit guide bushing", "Install stem assembly"])

# refuse (no part ID in the question)
q("refuse", "Hi, how long does the valve sleeve press take on cn7? Need it for the line balance.", refuse=True)
q("refuse", "What's the total build time for one cn1?", refuse=True)
q("refuse", "Hello, what torque value do we set for the Apply torque step on prv1? The sheet just says specified torque.", refuse=True)
q("refuse", "How many operators are planned on the cn13 line per shift?", refuse=True)
q("refuse", "Who supplies the diaphragm for prv1?", refuse=True)
q("refuse", "Which grease do we put on the O-rings for cn2?", refuse=True)
q("refuse", "Hi, how many seconds is pre-tightening the housing on cn16?", refuse=True)
q("refuse", "What's the first step on the cn25 check valve?", refuse=True)

out = Path(__file__).with_name("questions.jsonl")
out.write_text("".join(json.dumps(x) + "\n" for x in Q))
print(len(Q))
