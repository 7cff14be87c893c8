"""Write questions.jsonl of the blind153 held-out set (run from this folder). Facts from docs/ as `kb show` reads them."""

import json
from pathlib import Path

Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# first_last
q("first_last", "What's the very first thing done on the honey gate valve HGV4?", all=["Clamp valve body"])
q("first_last", "I think the smoker bellows SMB3 starts with stapling the leather, is that right?", all=["Mount front board"])
q("first_last", "Which operation finishes off the frame feeder FFD6?", all=["Fill test"])
q("first_last", "last job on hgv4?", all=["Leak test"])
q("first_last", "So SMB3 ends with the puff test, yeah?", all=["Puff test"])
q("first_last", "Where do I begin when building a frame feeder FFD6?", all=["Load feeder box"])

# product_tools
q("product_tools", "Which tools do I need at the bench for the whole HGV4 gate valve?",
  all=["bench vise", "seal press", "blade guide", "torque driver", "spanner", "leak test rig"])
q("product_tools", "List every tool used on the smoker bellows SMB3.",
  all=["bellows jig", "staple gun", "seal press", "spring pliers", "torque driver", "airflow gauge"])
q("product_tools", "What tooling does FFD6 call for, start to finish?",
  all=["assembly nest", "rubber mallet", "staple gun", "cordless screwdriver", "measuring jug"])
q("product_tools", "I reckon the frame feeder only needs a staple gun and a screwdriver - what else is needed?",
  all=["assembly nest", "rubber mallet", "measuring jug"])
q("product_tools", "Does the gate valve HGV4 need a spanner anywhere?", yes=True)

# product_parts
q("product_parts", "Give me all the parts that go into the honey gate valve HGV4.",
  ids=["p9000", "p9001", "p9002", "p9003", "p9004", "p9005", "p9006", "p9007"])
q("product_parts", "What parts make up the SMB3 smoker bellows?",
  ids=["p9010", "p9011", "p9012", "p9013", "p9014", "p9015", "p9016", "p9004"])
q("product_parts", "Bill of materials for the frame feeder FFD6 please.",
  ids=["p9020", "p9021", "p9022", "p9023", "p9012", "p9024", "p9004"])
q("product_parts", "Which part is the base part of the smoker bellows?", ids=["p9010"])

# before_after
q("before_after", "On HGV4, what has to be done right before the tank flange goes on?",
  all=["Fit lever handle", "Screw outlet nut"], none=["Leak test"])
q("before_after", "Before I can fit the lever handle on the HGV4, which steps have to be done?",
  all=["Clamp valve body", "Press gate seal", "Slide gate blade"], none=["Screw outlet nut", "Mount tank flange"])
q("before_after", "Does the outlet nut on HGV4 need the gate blade to be in first?", yes=False)
q("before_after", "So the gate seal gets pressed in before the gate blade slides in on HGV4, right?", yes=True)
q("before_after", "On the smoker bellows, which steps must be finished before the back board can be attached?",
  all=["Staple bellows leather", "Fit flap valve"], none=["Insert bellows spring", "Puff test"])
q("before_after", "What comes straight after the bellows spring is put in on SMB3?",
  all=["Screw bellows to canister"], none=["Puff test"])
q("before_after", "In FFD6, which step follows fitting the top bar?", all=["Staple bee mesh"], none=["Fill test"])
q("before_after", "So on the frame feeder the float ladder is in before the fill test, yes?", yes=True)


# times
q("times", "How long does the leak test on HGV4 take?", pattern=r"\b120\b|\b2 min")
q("times", "I reckon step 2 on the gate valve is about a minute?", pattern=r"\b45\b")
q("times", "Total assembly time for the frame feeder FFD6?", pattern=r"\b350\b")
q("times", "How much time for the whole HGV4 honey gate?", pattern=r"\b365\b")
q("times", "How long is it to screw on the hanging lugs of the frame feeder?", pattern=r"\b90\b|1\.5 min")
q("times", "What's the time for op 1 on FFD6?", pattern=r"\b15\b")
q("times", "How many seconds is the part where the tank flange is mounted on the honey gate?", pattern=r"\b50\b")

# counts
q("counts", "How many steps are there in the HGV4 routing?", pattern=r"\b7\b|\bseven\b")
q("counts", "Number of operations for the frame feeder?", pattern=r"\b6\b|\bsix\b")
q("counts", "How many different parts does the smoker bellows SMB3 have?", pattern=r"\b8\b|\beight\b")
q("counts", "How many distinct tools are used on FFD6?", pattern=r"\b5\b|\bfive\b")
q("counts", "How many staples go in when the bellows leather is stapled on SMB3?", pattern=r"\b12\b|\btwelve\b")
q("counts", "How many M5 screws does the frame feeder take?", pattern=r"\b4\b|\bfour\b")

# products_using
q("products_using", "Which products use the torque driver?", all=["HGV4", "SMB3"], none=["FFD6"])
q("products_using", "Where else is the staple gun used besides the smoker bellows?", all=["FFD6"], none=["HGV4"])
q("products_using", "Which assemblies need the seal press?", all=["HGV4", "SMB3"], none=["FFD6"])
q("products_using", "What products have M5 screws p9004 in them?", all=["HGV4", "SMB3", "FFD6"])
q("products_using", "Which products is part p9012 used in?", all=["SMB3", "FFD6"], none=["HGV4"])
q("products_using", "Is the rubber mallet used on anything other than the frame feeder?", yes=False)

# loose_step
q("loose_step", "Which tool is used for the bit on HGV4 where the nitrile seal gets pushed into its groove?",
  all=["seal press"])
q("loose_step", "Which step number on SMB3 is the one where the spring goes between the boards?", pattern=r"\b5\b")
q("loose_step", "On the frame feeder, what tool is used for the bit where the mesh goes over the slot?",
  all=["staple gun"])
q("loose_step", "What's the step on the bellows where it gets fixed onto the canister?",
  all=["Screw bellows to canister"])
q("loose_step", "For the honey gate, when you put the O-ring on the spout, which tool is that?", all=["spanner"])
q("loose_step", "On FFD6, the step where the float ladder drops into the syrup chamber - how long?",
  pattern=r"\b25\b")

# part_ref
q("part_ref", "What is p9013 for?", all=["flap valve"])
q("part_ref", "How many of part p9024 go into FFD6?", pattern=r"\b2\b|\btwo\b")
q("part_ref", "What's p9006 - which step on the gate valve uses it?", all=["Screw outlet nut"])
q("part_ref", "I think p9002 is the lever handle, right?", all=["gate blade"])
q("part_ref", "Which step fits p9015?", all=["Insert bellows spring"])

# refuse (no part IDs)
q("refuse", "How long does the puff test on the smoker bellows take?", refuse=True)
q("refuse", "What torque do the M5 screws on the gate valve get tightened to?", refuse=True)
q("refuse", "What's the total time to assemble the SMB3 smoker bellows?", refuse=True)
q("refuse", "Which supplier do we buy the nitrile gate seals from?", refuse=True)
q("refuse", "What is the cycle time of the uncapping knife UK2?", refuse=True)
q("refuse", "How many frame feeders does the line build per shift?", refuse=True)
q("refuse", "What grade of stainless steel is the gate valve body made of?", refuse=True)
q("refuse", "Which operator is qualified to run the leak test rig?", refuse=True)

Path(__file__).resolve().parent.joinpath("questions.jsonl").write_text(
    "".join(json.dumps(x) + "\n" for x in Q), encoding="utf-8")
if __name__ == "__main__":
    from collections import Counter
    print(len(Q), Counter(x["category"] for x in Q))
