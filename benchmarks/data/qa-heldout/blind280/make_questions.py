"""Write questions.jsonl of the blind280 held-out set (run from this folder)."""

import json
from pathlib import Path

Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# first_last (6)
q("first_last", "What's the very first operation when building the RLK7 door lock?", all=["Mount lock housing"])
q("first_last", "On DRV4, which op closes out the routing?", all=["Run test"])
q("first_last", "Which job starts the ELC9 emergency release unit off?", all=["Mount release housing"])
q("first_last", "Last thing done on the PLB6 actuator before it leaves the station?", all=["Electrical test"])
q("first_last", "RLK7 - what is the final operation?", all=["Function test"])
q("first_last", "For DRV4, what do we begin with?", all=["Load drive frame"])

# product_tools (5)
q("product_tools", "Give me every tool needed to assemble RLK7.",
  all=["holding fixture", "bolt guide mandrel", "spring hook", "grease gun", "switch gauge", "torque wrench", "lock test rig"])
q("product_tools", "What tooling does the DRV4 line have to have on hand?",
  all=["frame nest", "torque wrench", "coupling press", "nut runner", "pin punch", "switch gauge", "crimp tool", "drive test bench"])
q("product_tools", "List the tools used across all the ELC9 steps.",
  all=["holding fixture", "pulley mandrel", "grease gun", "cable crimper", "torque wrench", "force gauge"])
q("product_tools", "Which tools does PLB6 call for?",
  all=["holding fixture", "arbor press", "switch gauge", "soldering iron", "torque wrench", "actuator test rig"])
q("product_tools", "I'm setting up a cell for PLB6 - what tools go on the shadow board?",
  all=["arbor press", "soldering iron", "actuator test rig"])

# product_parts (4)
q("product_parts", "What parts go into RLK7?", ids=["p10020", "p10021", "p10022", "p10023", "p10024", "p10025", "p10026"])
q("product_parts", "Full parts list for the DRV4 door drive, please.",
  ids=["p10025", "p10027", "p10028", "p10029", "p10030", "p10031", "p10032", "p10033"])
q("product_parts", "Which part numbers does ELC9 consume?", ids=["p10023", "p10025", "p10034", "p10035", "p10036", "p10037"])
q("product_parts", "Bill of materials for PLB6?", ids=["p10024", "p10025", "p10038", "p10039"])

# before_after (7)
q("before_after", "On RLK7, what has to be finished before the housing cover can go on?",
  all=["Grease bolt guide", "Mount lock switch"], none=["Function test"])
q("before_after", "Does mounting the lock switch on RLK7 have to wait for the bolt spring to be fitted?", yes=False)
q("before_after", "In DRV4, which ops must be complete before op 50 (pinning the spindle)?",
  all=["Press coupling", "Insert spindle"], none=["Mount end switches", "Connect harness", "Run test"])
q("before_after", "What directly follows the motor mounting on DRV4?", all=["Press coupling"],
  none=["Insert spindle", "Pin spindle"])
q("before_after", "For PLB6, what does soldering the leads wait on?", all=["Press solenoid", "Fit position switch"],
  none=["Close body", "Electrical test"])
q("before_after", "On ELC9, which step comes straight after the pulley is lubricated?", all=["Fit release cable"],
  none=["Attach release handle", "Pull test"])
q("before_after", "Can the PLB6 body be closed before the solenoid has been pressed in?", yes=False)

# times (7)
q("times", "How long does step 4 on RLK7 take?", pattern=r"\b60\b|\b1 min")
q("times", "What's the total build time for RLK7, all steps added up?", pattern=r"\b370\b")
q("times", "How many seconds is the DRV4 run test allowed?", pattern=r"\b95\b")
q("times", "Total cycle time of the DRV4 routing?", pattern=r"\b375\b")
q("times", "Time for the soldering on PLB6?", pattern=r"\b120\b|\b2 min")
q("times", "Summed over every step, how long does a PLB6 take?", pattern=r"\b510\b|\b8\.5 min")
q("times", "How much time is given for pressing the coupling on DRV4?", pattern=r"\b35\b")

# counts (6)
q("counts", "How many steps are in the RLK7 routing?", pattern=r"\b7\b|\bseven\b")
q("counts", "Number of operations on DRV4?", pattern=r"\b8\b|\beight\b")
q("counts", "How many distinct tools does ELC9 need?", pattern=r"\b6\b|\bsix\b")
q("counts", "How many M5 screws p10025 go into one RLK7?", pattern=r"\b4\b|\bfour\b")
q("counts", "How many different part numbers are on the PLB6 parts list?", pattern=r"\b4\b|\bfour\b")
q("counts", "How many steps does the ELC9 instruction have?", pattern=r"\b6\b|\bsix\b")

# products_using (6)
q("products_using", "Which products use the grease gun?", pattern=r"(?s)(?=.*\bRLK7\b)(?=.*\bELC9\b)",
  none=["DRV4", "PLB6"])
q("products_using", "Where is the switch gauge used?", pattern=r"(?s)(?=.*\bRLK7\b)(?=.*\bDRV4\b)(?=.*\bPLB6\b)",
  none=["ELC9"])
q("products_using", "Which products need the holding fixture?", pattern=r"(?s)(?=.*\bRLK7\b)(?=.*\bELC9\b)(?=.*\bPLB6\b)",
  none=["DRV4"])
q("products_using", "Which products is the torque wrench used on?",
  pattern=r"(?s)(?=.*\bRLK7\b)(?=.*\bDRV4\b)(?=.*\bELC9\b)(?=.*\bPLB6\b)")
q("products_using", "Which products contain part p10023?", pattern=r"(?s)(?=.*\bRLK7\b)(?=.*\bELC9\b)", none=["DRV4", "PLB6"])
q("products_using", "What products is the lock position switch p10024 fitted to?",
  pattern=r"(?s)(?=.*\bRLK7\b)(?=.*\bPLB6\b)", none=["DRV4", "ELC9"])

# loose_step (6)
q("loose_step", "On RLK7, which step is the one where the spring gets hooked in behind the bolt?", pattern=r"Fit bolt spring|\bstep 3\b")
q("loose_step", "In DRV4, what tool is used when the wiring loom gets plugged in?", all=["crimp tool"])
q("loose_step", "For ELC9, what tool do they use for pulling on the handle to check the release?", all=["force gauge"])
q("loose_step", "On PLB6, how long is the bit where the solenoid is pressed into the bore?", pattern=r"\b90\b|\b1\.5 min")
q("loose_step", "DRV4: which step clips the limit switches onto the rail?", pattern=r"Mount end switches|\bop 60\b")
q("loose_step", "What tool is used on RLK7 where the grease goes along the bolt guide?", all=["grease gun"])

# part_ref (5)
q("part_ref", "What is p10031?", all=["locking pin"])
q("part_ref", "What's part p10036 used for?", all=["release cable"])
q("part_ref", "How many of p10032 does a DRV4 need?", pattern=r"\b2\b|\btwo\b")
q("part_ref", "Which step on PLB6 fits p10039?", pattern=r"Press solenoid|\bstep 2\b")
q("part_ref", "What is p10026 and which product is it in?", all=["housing cover"], pattern=r"\bRLK7\b")

# refuse (8)
q("refuse", "What torque should the RLK7 cover screws be tightened to?", refuse=True)
q("refuse", "How long does the ELC9 pull test take?", refuse=True)
q("refuse", "What is the rated voltage of the DC motor in DRV4?", refuse=True)
q("refuse", "What force must the ELC9 handle release at during the pull test?", refuse=True)
q("refuse", "Who is the supplier of the locking solenoid in PLB6?", refuse=True)
q("refuse", "What grade of grease is specified for the RLK7 bolt guide?", refuse=True)
q("refuse", "What is the total assembly time for ELC9?", refuse=True)
q("refuse", "How many DRV4 units are built per shift?", refuse=True)

if __name__ == "__main__":
    out = Path(__file__).resolve().parent / "questions.jsonl"
    out.write_text("".join(json.dumps(x) + "\n" for x in Q), encoding="utf-8")
    from collections import Counter
    print(len(Q), Counter(x["category"] for x in Q))
