"""Write questions.jsonl of the blind363 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def allof(*ids: str) -> str:
    """A pattern that needs every product ID as a whole word, in any order."""
    return "(?s)^" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = []


def q(category: str, question: str, **expect) -> None:
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (6)
q("first_last", "What's the very first thing done when building the multi-cyclone pack MCP7?", all=["Load cone carrier"])
q("first_last", "Which operation closes out MCP7?", all=["Airflow test"])
q("first_last", "How does the CDB2 dust bin routing start?", all=["Load bin body"])
q("first_last", "what is the last op on the CDB2 sheet", all=["Flap function check"])
q("first_last", "I'm starting an anti-tangle brush roll ATB5 - what do I do first?", all=["Load brush roll core"])
q("first_last", "What's the final step when we assemble a soft brush roll SBR9?", all=["Balance check"])

# product_tools (5)
q("product_tools", "What tooling do I need at the station to build a complete MCP7 pack?",
  all=["holding fixture", "cone press", "gasket roller", "snap fixture", "alignment pins",
       "pneumatic screwdriver", "O-ring cone", "airflow test rig"],
  none=["arbor press", "balancing stand"])
q("product_tools", "List all the tools used on the cyclone dust bin CDB2.",
  all=["bin nest", "flap jig", "arbor press", "snap fixture", "pneumatic screwdriver", "O-ring cone",
       "latch force gauge"],
  none=["holding fixture", "roll fixture"])
q("product_tools", "Which tools does the ATB5 brush roll need from start to finish?",
  all=["roll fixture", "strip inserter", "arbor press", "pneumatic screwdriver", "balancing stand"],
  none=["sleeve expander", "rotary trimmer"])
q("product_tools", "what equipment is used to put together SBR9?",
  all=["roll fixture", "sleeve expander", "arbor press", "rotary trimmer", "balancing stand"],
  none=["strip inserter", "pneumatic screwdriver"])
q("product_tools", "On the dust bin CDB2, what do we use to get the hinge pin in?", all=["arbor press"],
  none=["flap jig", "snap fixture"])

# product_parts (4)
q("product_parts", "Give me the full parts list for MCP7.",
  ids=["p11400", "p11401", "p11402", "p11403", "p11404", "p11405", "p11406", "p11407"])
q("product_parts", "Which part numbers go into a CDB2 cyclone dust bin?",
  ids=["p11404", "p11407", "p11408", "p11409", "p11410", "p11411", "p11412"])
q("product_parts", "What parts are consumed building one anti-tangle brush roll ATB5?",
  ids=["p11404", "p11413", "p11414", "p11415", "p11416", "p11417"])
q("product_parts", "parts needed for the soft brush roll SBR9?",
  ids=["p11414", "p11417", "p11418", "p11419"])

# before_after (7)
q("before_after", "On MCP7, what has to be finished right before the top cap gets screwed down?",
  all=["shroud mesh", "vortex finder plate"], none=["Airflow test", "outlet O-ring"])
q("before_after", "After the cone seal gasket has been laid on MCP7, what's the next step?",
  all=["Place vortex finder plate"], none=["Fit shroud mesh", "Insert cyclone cones", "Load cone carrier"])
q("before_after", "Does the shroud mesh on MCP7 have to go on before the cone seal gasket is laid?", yes=False)
q("before_after", "Which operations need to be done before the latch housing gets screwed on CDB2?",
  all=["Press hinge pin", "Fit release latch"], none=["Fit rim O-ring", "Flap function check"])
q("before_after", "Once the rim O-ring is in on a CDB2 bin, what is still left to do?",
  all=["Flap function check"],
  none=["Screw latch housing", "Press hinge pin", "Hang bin flap", "Fit release latch", "Load bin body"])
q("before_after", "Everything that must be complete before the detangling comb can be mounted on ATB5?",
  all=["Load brush roll core", "Insert bristle strips", "Press bearings", "Fit idler end cap"],
  none=["Balance check"])
q("before_after", "On SBR9, which step comes right after the felt sleeve is glued on?",
  all=["Press bearings"], none=["Load roller tube"])

# times (7)
q("times", "How long does pushing the cones into the carrier take on MCP7?", pattern=r"\b90\b|\b1\.5\s*min")
q("times", "What's the total assembly time for one MCP7 multi-cyclone pack?", pattern=r"\b435\b|\b7\.25\s*min")
q("times", "How much time is allowed for op 40 on the CDB2 routing?", pattern=r"\b30\b")
q("times", "What does a whole CDB2 dust bin add up to in assembly time?", pattern=r"\b185\b")
q("times", "how long to trim the felt off the ends of SBR9", pattern=r"\b60\b|\b1\s*min")
q("times", "Sum of all step times for the soft brush roll SBR9?",
  pattern=r"\b280\b|\b4\s*min(ute)?s?,?\s*(and\s*)?40\s*s")
q("times", "What's the time for step 5 of MCP7?", pattern=r"\b35\b")

# counts (6)
q("counts", "How many steps are in the MCP7 routing?", pattern=r"\b(8|eight)\b")
q("counts", "How many operations does it take to build the CDB2 bin?", pattern=r"\b(7|seven)\b")
q("counts", "How many different part numbers go into ATB5?", pattern=r"\b(6|six)\b")
q("counts", "How many different tools does the SBR9 brush roll need?", pattern=r"\b(5|five)\b")
q("counts", "How many cyclone cones are fitted in one MCP7?", pattern=r"\b(8|eight)\b")
q("counts", "How many screws hold the latch housing on CDB2?", pattern=r"\b(3|three)\b")

# products_using (6)
q("products_using", "Which products are built with the pneumatic screwdriver?",
  pattern=allof("MCP7", "CDB2", "ATB5"), none=["SBR9"])
q("products_using", "Where in our products is the arbor press used?",
  pattern=allof("CDB2", "ATB5", "SBR9"), none=["MCP7"])
q("products_using", "what products need the roll fixture?", pattern=allof("ATB5", "SBR9"), none=["MCP7", "CDB2"])
q("products_using", "Which assemblies use the snap fixture?", pattern=allof("MCP7", "CDB2"), none=["ATB5", "SBR9"])
q("products_using", "Which products take the M4 self-tapping screws?",
  pattern=allof("MCP7", "CDB2", "ATB5"), none=["SBR9"])
q("products_using", "In which products does part p11414 show up?", pattern=allof("ATB5", "SBR9"), none=["MCP7", "CDB2"])

# loose_step (6)
q("loose_step", "On MCP7, which step is the one where the mesh gets wrapped round the outside of the carrier?",
  all=["Fit shroud mesh"])
q("loose_step", "For CDB2, what's the step where the latch and its little spring go in?", all=["Fit release latch"])
q("loose_step", "Which ATB5 operation puts the bristles onto the core?", all=["Insert bristle strips"])
q("loose_step", "At which step on SBR9 is the excess felt cut away?", all=["Trim sleeve edges"])
q("loose_step", "Which MCP7 op is the one where the gasket is rolled flat over the cone tips?",
  all=["Lay cone seal gasket"])
q("loose_step", "On the CDB2 bin, which step drives the pin through the flap hinge?", all=["Press hinge pin"])

# part_ref (5)
q("part_ref", "What is p11405 for?", all=["vortex finder plate"])
q("part_ref", "How many of p11401 go into one MCP7?", pattern=r"\b(8|eight)\b")
q("part_ref", "what's part p11410?", all=["hinge pin"])
q("part_ref", "Which step on the CDB2 dust bin uses p11407?", all=["Fit rim O-ring"])
q("part_ref", "How many p11414 does an SBR9 roll need?", pattern=r"\b(2|two)\b")

# refuse (8): the documents do not answer these (no part ID in the question)
q("refuse", "How long does it take to assemble one ATB5 anti-tangle brush roll?", refuse=True)
q("refuse", "What's the cycle time for inserting the bristle strips on ATB5?", refuse=True)
q("refuse", "What torque are the top cap screws on MCP7 tightened to?", refuse=True)
q("refuse", "What pressure drop counts as a pass in the MCP7 airflow test?", refuse=True)
q("refuse", "What is the maximum runout allowed at the SBR9 balance check?", refuse=True)
q("refuse", "What's the last operation on the pet hair turbine PHT6?", refuse=True)
q("refuse", "Who supplies the felt sleeve for the soft brush roll?", refuse=True)
q("refuse", "What's the shelf life of the contact adhesive used on SBR9?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(r["category"] for r in Q)))
