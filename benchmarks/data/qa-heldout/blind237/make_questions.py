"""Write questions.jsonl of the blind237 held-out set (run from this folder)."""
import json
from pathlib import Path

C, A, B = r"\bCPW4\b", r"\bAWL9\b", r"\bBLK3\b"
Q = []
def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})

# first_last 6
q("first_last", "Rebuilding the capstan winch CPW4 from bare parts, what's the very first job I do?", all=["Mount base frame"])
q("first_last", "what is the last thing done on the cpw4 capstan before it is signed off", all=["Load test"])
q("first_last", "We're putting a new anchor windlass AWL9 together in the workshop below deck. Which operation do I start with?", all=["Position bedplate"])
q("first_last", "AWL9 windlass - final operation?", all=["No-load run"])
q("first_last", "Which step opens the BLK3 cheek block assembly?", all=["Clamp side plate"])
q("first_last", "How does the BLK3 block instruction finish, what's the closing step?", all=["Check rotation"])

# product_tools 5
q("product_tools", "Bosun wants me to put a tool bag together for the whole CPW4 capstan job. What tools do I need?",
  all=["assembly stand", "bearing press", "torque wrench", "shaft lifting eye", "soft mallet", "seal press", "load test rig"])
q("product_tools", "list every tool used to assemble the AWL9 anchor windlass",
  all=["assembly stand", "soft mallet", "pin punch", "torque wrench", "alignment gauge", "seal press", "load test rig"])
q("product_tools", "Which tools does the cheek block BLK3 call for?",
  all=["bench vice", "soft mallet", "pin punch", "torque wrench", "grease gun", "feeler gauge"])
q("product_tools", "What tool is used on the AWL9 to couple the dog clutch?", all=["alignment gauge"])
q("product_tools", "For the grease step on the BLK3 block, what do I grab from the tool locker?", all=["grease gun"])

# product_parts 4
q("product_parts", "I need to order every part for one CPW4 capstan winch from stores. Which part numbers are on it?",
  ids=["p1820", "p1821", "p1822", "p1823", "p1824", "p1825", "p1826", "p1827"])
q("product_parts", "what parts go into the AWL9 windlass", ids=["p1828", "p1829", "p1830", "p1831", "p1832", "p1823", "p1833", "p1827"])
q("product_parts", "Give me the parts list of the BLK3 cheek block, please.", ids=["p1834", "p1835", "p1836", "p1837", "p1838", "p1839", "p1823"])
q("product_parts", "The chief wants a spares list for the windlass. Every part number that goes into one AWL9, please.", ids=["p1828", "p1829", "p1830", "p1831", "p1832", "p1823", "p1833", "p1827"])

# before_after 7
q("before_after", "On the CPW4, what has to be finished directly before the capstan drum can be mounted?",
  all=["Fit gearbox", "Install drum shaft"], none=["Fit shaft seal", "Load test"])
q("before_after", "What comes straight after the main bearing is pressed in on the CPW4?", all=["Install drum shaft"],
  none=["Fit gearbox", "Load test"])
q("before_after", "Everything that must be done before the shaft seal goes in on the capstan winch CPW4, all the way back to the start?",
  all=["Mount base frame", "Press main bearing", "Fit gearbox", "Install drum shaft", "Mount capstan drum"], none=["Load test"])
q("before_after", "On AWL9, which operations must be complete before the dog clutch is coupled?",
  all=["Fit gypsy wheel", "Mount hydraulic motor"], none=["Install band brake", "Adjust brake", "No-load run"])
q("before_after", "I'm about to adjust the brake on the AWL9 windlass. Which ops feed directly into that one?",
  all=["Install band brake", "Fit shaft seal"], none=["No-load run", "Position bedplate"])
q("before_after", "Once the bedplate of the AWL9 is positioned, what can be done next?",
  all=["Fit gypsy wheel", "Install band brake", "Mount hydraulic motor"], none=["Couple dog clutch", "No-load run"])
q("before_after", "In the BLK3 cheek block, what follows driving the axle pin?", all=["Close cheek plate"],
  none=["Grease sheave", "Check rotation"])

# times 7
q("times", "How long is step 3 of the CPW4 supposed to take?", pattern=r"\b180\b|\b3 min")
q("times", "Total assembly time for one CPW4 capstan winch?", pattern=r"\b785\b")
q("times", "The load test on the capstan, how long does that run for?", pattern=r"\b300\b|\b5 min")
q("times", "What's the time allowed for mounting the hydraulic motor on the AWL9?", pattern=r"\b150\b")
q("times", "I've got a windlass AWL9 coming in - how much time does the whole build take end to end?", pattern=r"\b835\b")
q("times", "how many seconds for op 30 on AWL9", pattern=r"\b110\b")
q("times", "On the CPW4, how long does pressing the lip seal over the top of the shaft take?", pattern=r"\b30\b")

# counts 6
q("counts", "How many steps are there in the CPW4 routing?", pattern=r"\b7\b|\bseven\b")
q("counts", "How many operations does the AWL9 windlass have?", pattern=r"\b8\b|\beight\b")
q("counts", "how many different parts are in the BLK3 block", pattern=r"\b7\b|\bseven\b")
q("counts", "How many M12 hex bolts do I need for one AWL9?", pattern=r"\b4\b|\bfour\b")
q("counts", "Count the distinct tools needed for the cheek block BLK3.", pattern=r"\b6\b|\bsix\b")
q("counts", "How many distinct part numbers does one CPW4 capstan need?", pattern=r"\b8\b|\beight\b")

# products_using 6
q("products_using", "The torque wrench has gone off for calibration. Which of our products can't be assembled until it's back?",
  pattern=r"(?s)(?=.*\bCPW4\b)(?=.*\bAWL9\b)(?=.*\bBLK3\b)")
q("products_using", "Which products use the seal press?", pattern=r"(?s)(?=.*\bCPW4\b)(?=.*\bAWL9\b)", none=["BLK3"])
q("products_using", "We are low on M12 hex bolts p1823 - which assemblies take them?",
  pattern=r"(?s)(?=.*\bCPW4\b)(?=.*\bAWL9\b)(?=.*\bBLK3\b)")
q("products_using", "what uses the lip seal p1827", pattern=r"(?s)(?=.*\bCPW4\b)(?=.*\bAWL9\b)", none=["BLK3"])
q("products_using", "The load test rig is booked all week. Which products need it?", pattern=r"(?s)(?=.*\bCPW4\b)(?=.*\bAWL9\b)", none=["BLK3"])
q("products_using", "Which of the products is a pin punch needed for?", pattern=r"(?s)(?=.*\bAWL9\b)(?=.*\bBLK3\b)", none=["CPW4"])

# loose_step 6
q("loose_step", "On the CPW4, which step is the one where the gearbox gets bolted down onto the frame?", all=["Fit gearbox"])
q("loose_step", "In the AWL9 build, which op is where the chain wheel goes onto the shaft?", all=["Fit gypsy wheel"])
q("loose_step", "On the cheek block BLK3, what step number is the one where you pump grease in?", pattern=r"\b6\b|\bsix")
q("loose_step", "windlass AWL9: which step tensions the brake band with the nut?", all=["Adjust brake"])
q("loose_step", "Which CPW4 step has you tapping the key home on the drum?", all=["Mount capstan drum"])
q("loose_step", "In the BLK3 block, which step is the one where the second plate, the cheek plate, is laid over the sheave?", all=["Close cheek plate"])

# part_ref 5
q("part_ref", "What is part p1826 and where is it used?", all=["drive key"], pattern=r"\bCPW4\b")
q("part_ref", "How many of p1831 go into one AWL9?", pattern=r"\b2\b|\btwo\b")
q("part_ref", "what's p1836", all=["bushing"])
q("part_ref", "In which step is p1832 fitted on the windlass?", all=["Mount hydraulic motor"])
q("part_ref", "How many p1823 bolts go into one BLK3 cheek block?", pattern=r"\b2\b|\btwo\b")

# refuse 8
q("refuse", "What torque should the M12 bolts on the capstan gearbox be tightened to?", refuse=True)
q("refuse", "Which grease grade is specified for the cheek block sheave?", refuse=True)
q("refuse", "How long does greasing the sheave take on the BLK3?", refuse=True)
q("refuse", "What is the rated pull of the AWL9 windlass in tonnes?", refuse=True)
q("refuse", "Which supplier do we buy the hydraulic motor for the windlass from?", refuse=True)
q("refuse", "What's the maximum side play allowed when checking rotation on the cheek block?", refuse=True)
q("refuse", "How often should the capstan winch CPW4 be serviced at sea?", refuse=True)
q("refuse", "What hydraulic pressure does the AWL9 no-load run use?", refuse=True)

with open(Path(__file__).resolve().parent / "questions.jsonl", "w") as f:
    for x in Q:
        f.write(json.dumps(x) + "\n")
print(len(Q))
