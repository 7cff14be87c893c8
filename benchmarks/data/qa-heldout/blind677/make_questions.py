"""Write questions.jsonl for the held-out set blind677 (written blind, from docs/prv1.md and `kb show prv1`)."""
import json
from pathlib import Path

Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


ALL_PARTS = [f"p{n}" for n in range(201, 213)]

# first_last (document order for first/last; precedence for start/end points)
q("first_last", "I've got a fitter on the phone who just picked up the prv1 work instruction for the first time. "
  "Which operation is he supposed to open with?", all=["seat O-ring"])
q("first_last", "Caller is looking at the pressure reducing valve sheet and says the table is cut off on his printout. "
  "He wants to know what the operation in the very last row of the table is.", all=["lock nut"])
q("first_last", "Technician on PRV1 says he has four people free at shift start. Which of the operations "
  "have no predecessor at all, so they could be started right away without waiting on anything?",
  all=["seat O-ring", "spring seat", "stem O-ring", "guide bushing"],
  none=["Install diaphragm", "Apply torque", "Tighten lock nut"])
q("first_last", "Quick one from the line lead on prv1: which operations are end points, i.e. no other operation "
  "in the routing has to wait for them?",
  all=["Press-fit valve seat", "Pre-tighten bonnet", "Apply torque"],
  none=["Install diaphragm", "Install spring seat", "Insert valve stem"])
q("first_last", "hi, a new starter on the pressure reducing valve is asking what op 10 on the sheet is - "
  "the first thing in the instruction. what's he doing there?", all=["O-ring"], pattern=r"seat")
q("first_last", "Our tech is auditing the prv1 paperwork from the bottom up. He says to ask you: "
  "what's the last operation the document lists, and what op number does it have?",
  all=["lock nut"], pattern=r"\b120\b")

# product_tools
q("product_tools", "A technician is prepping a bench for the pressure reducing valve prv1 and wants the complete "
  "list of tools he'll need across the whole job.",
  all=["O-ring tool", "pressing tool", "general tool", "thread tightening tool"])
q("product_tools", "Customer's maintenance guy asks: to build one prv1 from start to finish, what tooling do we have "
  "to have on hand?", all=["O-ring tool", "pressing tool", "general tool", "thread tightening tool"])
q("product_tools", "He's asking which tools the PRV1 routing calls for, all of them please, he's filling in "
  "a tool crib request.", all=["O-ring tool", "pressing tool", "general tool", "thread tightening tool"])
q("product_tools", "Tech on the valve line wants to know if a pressing tool is needed anywhere on the pressure "
  "reducing valve, or can he send it back to stores?", yes=True)
q("product_tools", "Someone on prv1 says they borrowed the O-ring tool for another cell. Does the prv1 assembly "
  "actually use an O-ring tool at all?", yes=True)

# product_parts
q("product_parts", "Stores is kitting for prv1 and the technician wants every part number that goes into the "
  "pressure reducing valve.", ids=ALL_PARTS)
q("product_parts", "Fitter asks for the full bill of material of PRV1 as it appears in the work instruction - "
  "just the part numbers is fine.", ids=ALL_PARTS)
q("product_parts", "He's only interested in the seals: which O-ring part numbers does prv1 use?",
  ids=["p201", "p208"])
q("product_parts", "Planner on the phone wants to know which parts of prv1 show up in more than one operation "
  "of the instruction.", ids=["p202", "p203", "p209"])

# before_after
q("before_after", "Tech on prv1 is about to lay the diaphragm in (op 30). He asks which operation the sheet says "
  "has to be done immediately before that.", all=["lock nut"],
  none=["Install spring seat", "Press-fit valve seat", "Install seat O-ring"])
q("before_after", "Once the spring assembly has been put on and covered with the bonnet, what can the operator "
  "go on to next? He means the operations directly after it.",
  all=["Pre-tighten bonnet", "Apply torque"], none=["Press-fit valve seat", "Install seat O-ring"])
q("before_after", "On the pressure reducing valve, he wants to install the stem assembly through the guide "
  "bushing. Everything that has to be finished before that, including the steps further back in the chain?",
  all=["Insert valve stem", "Press-fit guide bushing", "stem O-ring"],
  none=["Install diaphragm", "Install spring seat", "seat O-ring", "Apply torque"])
q("before_after", "Line lead asks for the complete chain of prerequisites for op 50, install spring assembly, on "
  "prv1 - not only the direct ones but all of them.",
  all=["Install diaphragm", "spring seat", "lock nut", "Install stem assembly", "Insert valve stem",
       "guide bushing", "stem O-ring"],
  none=["seat O-ring", "Press-fit valve seat", "Pre-tighten", "Apply torque"])
q("before_after", "Technician wants to be sure: on prv1, does the O-ring on the valve stem have to be fitted "
  "before the lock nut gets tightened, going by the precedence in the sheet?", yes=True)
q("before_after", "He's asking whether, according to the prv1 instruction, the valve seat must be press-fitted "
  "into the body before the diaphragm can be installed.", yes=False)
q("before_after", "The operator has just fitted the O-ring into the seat groove on the pressure reducing valve. "
  "Which operation follows on directly from that one?", all=["Press-fit valve seat"],
  none=["Install diaphragm", "Insert valve stem"])

# times (seconds as stored; minutes allowed where natural)
q("times", "Caller says the guy sliding the valve stem into the valve core on prv1 feels rushed. How much time "
  "is that operation given?", pattern=r"\b138\b|\b2\.3 min|\b2 min\w* (and )?18 s")
q("times", "Planner wants the total assembly time of one pressure reducing valve, all operations added up.",
  pattern=r"\b1,?135\b|\b18\.9\d* min|\b18 min\w*,? (and )?55 s")
q("times", "What is the time allowance for the third step on prv1?", pattern=r"\b71\b")
q("times", "The tech doing the final torque on the bonnet of prv1 wants to know how many seconds the sheet "
  "allows for that.", pattern=r"\b78\b")
q("times", "Industrial engineer asks which operation on the pressure reducing valve takes the longest, and how long it is.",
  all=["stem assembly"], pattern=r"\b147\b")
q("times", "How long should it take to get the O-ring into the groove of the seat on prv1? The new guy is slow and "
  "his supervisor wants the standard.", pattern=r"\b124\b")
q("times", "He's asking for the time of op 40 on PRV1, the one with the spring seat.", pattern=r"\b94\b")

# counts
q("counts", "Roughly how big a job is prv1? He wants to know how many operations the instruction has.",
  pattern=r"\b(12|twelve)\b")
q("counts", "Stores asks how many different part numbers the pressure reducing valve needs in total.",
  pattern=r"\b(12|twelve)\b")
q("counts", "How many distinct tools are needed to assemble a prv1?", pattern=r"\b(4|four)\b")
q("counts", "Technician is counting steps: on prv1, how many operations are done with the general tool?",
  pattern=r"\b(5|five)\b")
q("counts", "On the pressure reducing valve, how many of the operations use the thread tightening tool? "
  "He's trying to decide whether to buy a second one.", pattern=r"\b(3|three)\b")
q("counts", "Quick count for the kitting team: how many O-rings go into one prv1 altogether?",
  pattern=r"\b(2|two)\b")

# products_using (one product in the set)
q("products_using", "The tool room wants to know which of our products need the O-ring tool.", pattern=r"\bprv1\b")
q("products_using", "We're thinking of retiring the pressing tool. Which products would that affect?",
  pattern=r"\bprv1\b")
q("products_using", "Which products in the knowledge base are assembled with the thread tightening tool?",
  pattern=r"\bprv1\b")
q("products_using", "Purchasing asks which products use the valve stem p209.", pattern=r"\bprv1\b")
q("products_using", "A supplier is changing the lock nut design. The customer wants to know which of our "
  "products contain a lock nut.", pattern=r"\bprv1\b")
q("products_using", "Which products is the diaphragm used in? The caller has a batch on quality hold.",
  pattern=r"\bprv1\b")

# loose_step
q("loose_step", "Technician on prv1 asks: for the bit where the bushing gets pushed into the body, which tool "
  "does he need?", all=["pressing tool"], none=["O-ring tool", "thread tightening tool"])
q("loose_step", "When they screw the nut down on the end of the stem on the pressure reducing valve, what's the "
  "part number of that nut?", ids=["p212"])
q("loose_step", "He's on the step where the spring seat gets sat on the spring - which op number is that on prv1?",
  pattern=r"\b40\b")
q("loose_step", "For the job where the spring pack goes onto the diaphragm and the bonnet covers it, what "
  "parts are used in that step on prv1?", ids=["p207"])
q("loose_step", "The operator is feeding the stem assembly through the bushing into the body. Which "
  "operation number is that in the prv1 instruction?", pattern=r"\b110\b")
q("loose_step", "On the valve, the step where the stem gets its O-ring - what part number is the O-ring there?",
  all=["p208"], none=["p201"])

# part_ref
q("part_ref", "Caller found a bag marked p211 at the prv1 station and wants to know what that part is for.",
  all=["guide bushing"])
q("part_ref", "How many of part p212 go into one pressure reducing valve?", pattern=r"\b(1|one)\b")
q("part_ref", "Which operations on prv1 use part p203? He needs all of them.",
  all=["Press-fit valve seat", "Press-fit guide bushing", "Install stem assembly"],
  none=["Install diaphragm", "Insert valve stem"])
q("part_ref", "What is p206? The label's torn and the tech can't read the description.", all=["pressure spring"])
q("part_ref", "He's holding part p209 - what is it and which steps of prv1 is it used in?",
  all=["valve stem", "stem O-ring", "Insert valve stem"])

# refuse: the documents cannot answer these (no part ID in the question)
q("refuse", "The tech doing the torque step on the pressure reducing valve needs the actual torque value in Nm. "
  "What is it?", refuse=True)
q("refuse", "Who is the supplier of the O-rings for prv1? Purchasing want to reorder.", refuse=True)
q("refuse", "What press force should the pressing tool be set to when the valve seat goes into the body?",
  refuse=True)
q("refuse", "How long does the leak test on the pressure reducing valve take?", refuse=True)
q("refuse", "What does one prv1 cost to build, materials plus labour?", refuse=True)
q("refuse", "Which grease or lubricant should go on the O-rings before fitting them on prv1?", refuse=True)
q("refuse", "The caller wants the list of tools for the safety relief valve srv4.", refuse=True)
q("refuse", "What is the weight of the bonnet on the pressure reducing valve, in grams?", refuse=True)

out = Path(__file__).with_name("questions.jsonl")
out.write_text("".join(json.dumps(x) + "\n" for x in Q))
print(len(Q), "questions")
