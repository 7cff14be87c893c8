"""Write questions.jsonl of the blind375 held-out set (run from this folder).

    python make_questions.py

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*ids):
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (6)
q("first_last", "What's the first thing you do when building a CTA4 armature?", all=["Clamp armature bar"])
q("first_last", "Which operation finishes off the CTA4?", all=["Check spring gap"])
q("first_last", "Where does the RMA2 rotary armature start — what's step one?", all=["Seat shaft adapter"])
q("first_last", "What is the last job on the stainless grip tube SGT7?", all=["Inspect bore"])
q("first_last", "cgt3 first operation?", all=["Seat grip shell"])
q("first_last", "How does the CGT3 assembly end, which step comes last?", all=["Cartridge fit test"])

# product_tools (5)
q("product_tools", "Which tools will I need to build a CTA4?",
  all=["armature fixture", "torque screwdriver", "soldering iron", "arbor press", "grommet pliers", "feeler gauge"])
q("product_tools", "List all the tooling used on RMA2 please.",
  all=["cam fixture", "arbor press", "slider tweezers", "pin pusher", "grommet pliers", "dial indicator"])
q("product_tools", "What tools does the SGT7 grip tube go through?",
  all=["soft-jaw vise", "strap wrench", "arbor press", "torque screwdriver", "ultrasonic cleaner", "bore scope"])
q("product_tools", "I'm setting up the station for CGT3 - what tools should be there?",
  all=["assembly fixture", "adapter press", "strap wrench", "torque screwdriver", "cover spreader", "test cartridge"])
q("product_tools", "What equipment is used across the whole rotary tattoo machine armature build?",
  all=["cam fixture", "arbor press", "slider tweezers", "pin pusher", "grommet pliers", "dial indicator"])

# product_parts (4)
q("product_parts", "Give me the full parts list for CTA4.",
  ids=["p11600", "p11601", "p11602", "p11603", "p11604", "p11605", "p11606", "p11607"])
q("product_parts", "Which parts go into an RMA2?",
  ids=["p11606", "p11608", "p11609", "p11610", "p11612", "p11614"])
q("product_parts", "What components make up the SGT7 grip tube?",
  ids=["p11611", "p11615", "p11616", "p11617"])
q("product_parts", "Part numbers I need to pick for one CGT3?",
  ids=["p11611", "p11613", "p11616", "p11618", "p11619"])

# before_after (7)
q("before_after", "On CTA4, what has to be done before the contact point can be soldered?",
  all=["Mount front spring", "Clamp armature bar"],
  none=["Mount rear spring", "Press needle nipple", "Fit grommet", "Check spring gap"])
q("before_after", "Which steps feed directly into the spring gap check on the CTA4?",
  all=["Solder contact point", "Mount rear spring", "Fit grommet"])
q("before_after", "For RMA2, what all needs to be finished before the slider gets coupled to the cam?",
  all=["Press cam bearing", "Insert needle slider", "Press eccentric cam", "Seat shaft adapter"],
  none=["Fit grommet", "Stroke check"])
q("before_after", "Once the needle slider is in on the RMA2, what's the next operation?",
  all=["Couple slider to cam"], none=["Press eccentric cam", "Press cam bearing", "Seat shaft adapter"])
q("before_after", "After the tip is pressed into the SGT7, which step follows?",
  all=["Lock tip"], none=["Clamp tube body", "Thread back stem"])
q("before_after", "On CGT3, which operations must be complete before the set screws are locked?",
  all=["Press cartridge adapter", "Fit back stem", "Seat grip shell"],
  none=["Pull on grip cover", "Cartridge fit test"])
q("before_after", "Does the cartridge adapter on CGT3 have to be pressed in before the back stem is screwed on?",
  yes=False)

# times (7)
q("times", "How long does soldering the contact point take on CTA4?", pattern=r"\b90\b|1\.5 ?min")
q("times", "What is the total assembly time of a CTA4 armature?", pattern=r"\b300\b|\b5 ?min")
q("times", "how long is op 30 on RMA2", pattern=r"\b40\b")
q("times", "Add up all the RMA2 steps - how much time is that?", pattern=r"\b205\b")
q("times", "How much time goes into cleaning the SGT7 grip tube?", pattern=r"\b120\b|\b2 ?min")
q("times", "What's the overall build time for one SGT7?", pattern=r"\b315\b|5\.25 ?min|5 ?min(utes)? (and )?15")
q("times", "Step 6 of CTA4 - how many seconds?", pattern=r"\b15\b")

# counts (6)
q("counts", "How many steps does the CTA4 routing have?", pattern=r"\b7\b|\bseven\b")
q("counts", "How many operations are there in the CGT3 instruction?", pattern=r"\b6\b|\bsix\b")
q("counts", "How many different part numbers does SGT7 use?", pattern=r"\b4\b|\bfour\b")
q("counts", "Number of distinct tools needed for RMA2?", pattern=r"\b6\b|\bsix\b")
q("counts", "In the RMA2 build, how many steps are done on the arbor press?", pattern=r"\b2\b|\btwo\b")
q("counts", "How many different part numbers are on the CTA4 routing?", pattern=r"\b8\b|\beight\b")

# products_using (6)
q("products_using", "Which products need the arbor press?",
  pattern=prods("CTA4", "RMA2", "SGT7"), none=["CGT3"])
q("products_using", "What products is the torque screwdriver used on?",
  pattern=prods("CTA4", "SGT7", "CGT3"), none=["RMA2"])
q("products_using", "Which products call for the grommet pliers?",
  pattern=prods("CTA4", "RMA2"), none=["SGT7", "CGT3"])
q("products_using", "Where is the strap wrench used - which products?",
  pattern=prods("SGT7", "CGT3"), none=["CTA4", "RMA2"])
q("products_using", "Which products is p11606 fitted to?",
  pattern=prods("CTA4", "RMA2"), none=["SGT7", "CGT3"])
q("products_using", "Which assemblies take the M3 set screws?",
  pattern=prods("SGT7", "CGT3"), none=["CTA4", "RMA2"])

# loose_step (6)
q("loose_step", "On the coil armature, which step is the one where the little silver contact gets attached?",
  all=["Solder contact point"])
q("loose_step", "In RMA2, what is the step called where the drive pin links the slider and the cam, and what tool does it use?",
  all=["Couple slider to cam", "pin pusher"])
q("loose_step", "What tool do we use when the SGT7 gets washed?", all=["ultrasonic cleaner"])
q("loose_step", "Which CGT3 step puts the silicone sleeve over the shell?", all=["Pull on grip cover"])
q("loose_step", "On SGT7, how long is the bit where the set screws lock the tip?", pattern=r"\b30\b")
q("loose_step", "On CTA4, what do you use to get the rubber ring over the needle nipple?", all=["grommet pliers"])

# part_ref (5)
q("part_ref", "What is p11603?", all=["contact point"])
q("part_ref", "How many of part p11602 go into one CTA4?", pattern=r"\b2\b|\btwo\b")
q("part_ref", "Which step uses p11614?", all=["Couple slider to cam"])
q("part_ref", "what's p11619 and which product is it for", all=["cartridge adapter"], pattern=r"\bCGT3\b")
q("part_ref", "How many p11611 screws does an SGT7 get?", pattern=r"\b2\b|\btwo\b")

# refuse (8): the documents do not answer these
q("refuse", "How long does the cartridge fit test on CGT3 take?", refuse=True)
q("refuse", "What torque should the screwdriver be set to for the CTA4 spring screws?", refuse=True)
q("refuse", "Who supplies the eccentric cams for RMA2?", refuse=True)
q("refuse", "What is the first step on the shader armature SHA9?", refuse=True)
q("refuse", "How many SGT7 grip tubes are we supposed to build per shift?", refuse=True)
q("refuse", "What temperature is the soldering iron set to for CTA4?", refuse=True)
q("refuse", "Which cleaning fluid goes in the ultrasonic cleaner for the SGT7?", refuse=True)
q("refuse", "What is the needle stroke of the RMA2 in millimetres?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(r["category"] for r in Q)))
