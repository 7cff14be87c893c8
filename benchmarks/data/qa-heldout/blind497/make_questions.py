"""Write questions.jsonl for the held-out set blind497 (written blind; facts checked with `kb show`).

Documents: docs/data_valve.txt (the paper's valves cn1-cn19: numbered steps, document order, no times)
and docs/prv1.md (the toolkit's pressure reducing valve: op codes 10-120, times in seconds, an After column).
"""

import json
from pathlib import Path


def all_of(*products: str) -> str:
    """A regex that needs every product named as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{p}\b)" for p in products)


Q = []


def q(category: str, question: str, **expect) -> None:
    Q.append({"category": category, "question": question, "expect": expect})


# ---------------------------------------------------------------- first_last (6)
q("first_last", "A technician on the relief valve cn10 wants to know what the very last job on that valve is. What is it?",
  all=["Install set screw"])
q("first_last", "Caller is starting a batch of cn14 check valves. Which operation do they begin with?",
  all=["Install spring"], none=["Install pin", "Install valve body"])
q("first_last", "Someone at the cn18 bench asks: once everything else is done, what's the final operation?",
  all=["Apply torque"], none=["Install plug"])
q("first_last", "I have a fitter on cn3 here. According to the instructions, what do they do first?",
  all=["Install steel ball"])
q("first_last", "Technician is wrapping up a cn7 check valve and wants to confirm the closing step of the process - which one is it?",
  all=["Install valve sleeve"], none=["Install valve seat"])
q("first_last", "On the prv1 pressure reducing valve, several things can apparently be started in parallel. Which operations have no prerequisite at all, so they can be done right at the start?",
  all=["Install seat O-ring", "Install spring seat", "Install stem O-ring", "Press-fit guide bushing"],
  none=["Install diaphragm", "Tighten lock nut"])

# ---------------------------------------------------------------- product_tools (5)
q("product_tools", "The tool crib is kitting out a station for cn12. Which tools does the whole cn12 process need?",
  all=["O-ring tool", "general tool", "thread tool"],
  none=["thread tightening tool", "pressing tool", "O-ring installation tool"])
q("product_tools", "Technician asks what tooling they have to have at hand to build a complete cn7 check valve.",
  all=["O-ring installation tool", "general tool", "pressing tool"],
  none=["thread tightening tool", "O-ring tool"])
q("product_tools", "We're setting up a line for prv1. List all the tools used across its operations, please.",
  all=["O-ring tool", "pressing tool", "general tool", "thread tightening tool"],
  none=["O-ring installation tool"])
q("product_tools", "For the cn9 relief valve, which tools come up anywhere in the assembly?",
  all=["O-ring tool", "O-ring installation tool", "general tool", "thread tightening tool"],
  none=["pressing tool"])
q("product_tools", "Caller is building cn14 check valves and wants the full set of tools for the job.",
  all=["general tool", "pressing tool"],
  none=["thread tightening tool", "O-ring tool", "O-ring installation tool"])

# ---------------------------------------------------------------- product_parts (4)
q("product_parts", "Stores wants to pick a complete kit for one prv1. Which part numbers go into it?",
  ids=[f"p{n}" for n in range(201, 213)])
q("product_parts", "The technician has a cn5 check valve on the bench and asks for every part number that goes into it.",
  ids=["p118", "p122", "p116", "p120", "p178"])
q("product_parts", "Stores is preparing cn18 kits. Which part numbers make up that check valve?",
  ids=["p94", "p148", "p92", "p95", "p100", "p146"])
q("product_parts", "Picking list request: all the part numbers needed to assemble cn13, please.",
  ids=["p175", "p111", "p134", "p131", "p149", "p133", "p168"])

# ---------------------------------------------------------------- before_after (7)
q("before_after", "On prv1, the operator is about to do Install stem assembly. Which operations have to be finished immediately before it?",
  all=["Insert valve stem", "Press-fit guide bushing"], none=["Tighten lock nut", "Install diaphragm"])
q("before_after", "For prv1, what all has to be done - directly or further up the chain - before the spring assembly can be installed?",
  all=["Install diaphragm", "Install spring seat", "Tighten lock nut", "Install stem assembly",
       "Insert valve stem", "Press-fit guide bushing", "Install stem O-ring"],
  none=["Install seat O-ring", "Press-fit valve seat", "Pre-tighten bonnet"])
q("before_after", "Once the spring assembly is in on prv1, what can they go on to next?",
  all=["Pre-tighten bonnet", "Apply torque"], none=["Install diaphragm", "Tighten lock nut"])
q("before_after", "Technician on prv1 wants to fit the diaphragm. What must be completed right before that?",
  all=["Tighten lock nut"], none=["Install seat O-ring", "Press-fit valve seat", "Install spring assembly"])
q("before_after", "On the cn10 relief valve, after the Apply torque step, which step follows in the instructions?",
  all=["Install adjusting pin"], none=["Install set screw", "Install connecting rod"])
q("before_after", "For cn16: the document lists a step just ahead of Install plug. Which one is that?",
  all=["Install spring seat"], none=["Install valve core", "Pre-tighten valve housing"])
q("before_after", "Working on cn19 - they've just installed the conical valve sleeve. What is the next step in the document?",
  all=["Install plug"], none=["Apply torque"])

# ---------------------------------------------------------------- times (7)
q("times", "Line balancing question for prv1: how long does it take to insert the valve stem into the core?",
  pattern=r"\b138\b")
q("times", "Planner is checking the prv1 routing. What time is allowed for operation 20?",
  pattern=r"\b82\b")
q("times", "Planner asks for the total assembly time of one prv1, all operations added up.",
  pattern=r"\b1,?135\b|\b18\.9\d*\s*min")
q("times", "On prv1, how much time is given for screwing on and tightening the lock nut?",
  pattern=r"\b58\b")
q("times", "How many seconds is step 4 on the prv1 work instruction?",
  pattern=r"\b94\b")
q("times", "For prv1, if you add the pre-tightening of the bonnet and the torque step together, how long is that?",
  pattern=r"\b145\b")
q("times", "Which single operation on prv1 takes the longest, and how long is it?",
  all=["Install stem assembly"], pattern=r"\b147\b")

# ---------------------------------------------------------------- counts (6)
q("counts", "Technician asks how many steps the cn10 relief valve process has.",
  pattern=r"\b12\b|\btwelve\b")
q("counts", "Someone is writing up the cn16 check valve. How many operations does it have?",
  pattern=r"\b8\b|\beight\b")
q("counts", "On cn10, how many set screws go in at the end?",
  pattern=r"\b2\b|\btwo\b")
q("counts", "How many different tools does a prv1 build call for?",
  pattern=r"\b4\b|\bfour\b")
q("counts", "For cn18, how many distinct part numbers are there in total?",
  pattern=r"\b6\b|\bsix\b")
q("counts", "The cn9 relief valve seems to have a lot of O-ring work. How many of its steps are O-ring installs?",
  pattern=r"\b3\b|\bthree\b")

# ---------------------------------------------------------------- products_using (6)
q("products_using", "Does any product use the plain 'thread tool'? Which one?",
  pattern=r"\bcn12\b", none=["cn11", "cn13", "cn16", "cn17", "prv1"])
q("products_using", "Which valves have the O-ring p175 in them?",
  pattern=all_of("cn1", "cn9", "cn11", "cn12", "cn13", "cn16"), none=["cn2", "cn17", "cn19", "prv1"])
q("products_using", "Quality wants to know which products the O-ring p172 is fitted to.",
  pattern=all_of("cn2", "cn16", "cn17"), none=["cn11", "cn12", "cn13", "cn19"])
q("products_using", "A supplier flagged a batch of conical springs p122. Which valves use that spring?",
  pattern=all_of("cn5", "cn8"), none=["cn6", "cn7", "cn10"])
q("products_using", "The pressing tool is going out for calibration. Which products need it?",
  pattern=all_of("cn5", "cn6", "cn7", "cn8", "cn10", "cn14", "cn15", "prv1"),
  none=["cn2", "cn3", "cn4", "cn9", "cn11", "cn12", "cn13", "cn16", "cn17", "cn18", "cn19"])
q("products_using", "Where is O-ring p173 used - which valves?",
  pattern=all_of("cn9", "cn19"), none=["cn18", "cn16", "prv1"])

# ---------------------------------------------------------------- loose_step (6)
q("loose_step", "On prv1, for the bit where the diaphragm gets laid onto the stem assembly, what tool do they use?",
  all=["general tool"], none=["pressing tool", "O-ring tool"])
q("loose_step", "cn10: the step where a small pin is pushed through the side hole of the connecting rod - which step number is that?",
  all=["Install pin"], pattern=r"\b10\b")
q("loose_step", "On cn5, when the threaded plug is pressed home on the press-fit tooling, what tool is that done with?",
  all=["pressing tool"], none=["thread tightening tool"])
q("loose_step", "For cn9, at the point where the retaining ring goes into the O-ring groove of the valve seat, what's the part number of that ring?",
  ids=["p165"])
q("loose_step", "prv1 - the job where they screw the nut onto the valve stem and tighten it down: what's its operation number?",
  all=["Tighten lock nut"], pattern=r"\b120\b")
q("loose_step", "On cn1, the last seal that gets pushed into the groove on the valve housing - which tool is used for that?",
  all=["O-ring installation tool"], none=["thread tightening tool"])

# ---------------------------------------------------------------- part_ref (5)
q("part_ref", "Technician found a bag labelled p212. What is that part?",
  all=["lock nut"])
q("part_ref", "Picking question from stores: how many of part p157 go into one valve?",
  all=["set screw"], pattern=r"\b2\b|\btwo\b")
q("part_ref", "Caller mentions part p209. What is it, and in which operations does it come up?",
  all=["valve stem", "Install stem O-ring", "Insert valve stem"])
q("part_ref", "Someone is asking about part p11 - what is it and where is it used?",
  all=["O-ring", "cn3"], ids=["p11"])
q("part_ref", "Technician has a loose part p181 on the bench. What is it for?",
  all=["steel ball", "cn10"])

# ---------------------------------------------------------------- refuse (8)
q("refuse", "How long should installing the spring take on the cn3 check valve?", refuse=True)
q("refuse", "A planner needs the total assembly time for one cn10 relief valve. What is it?", refuse=True)
q("refuse", "On cn19, how many minutes is the pre-tighten plug step?", refuse=True)
q("refuse", "What torque value is the bonnet tightened to on prv1?", refuse=True)
q("refuse", "Incoming inspection on prv1 parts: which material is the valve body made of?", refuse=True)
q("refuse", "What's the first operation on check valve cn20?", refuse=True)
q("refuse", "Which supplier do the O-rings for cn1 come from?", refuse=True)
q("refuse", "What press force is used when the threaded plug is press-fitted on cn5?", refuse=True)


if __name__ == "__main__":
    out = Path(__file__).with_name("questions.jsonl")
    with open(out, "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    print(f"{len(Q)} questions -> {out}")
