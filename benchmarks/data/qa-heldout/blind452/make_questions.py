"""Write questions.jsonl of the blind452 held-out set (run from this folder).

Every expectation follows the documents in docs/ as `kb show <ID> --json` reads them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def every(*words: str) -> str:
    """A pattern matching an answer naming every word as a whole word, anywhere (lines included)."""
    return "".join(rf"(?=[\s\S]*\b{w}\b)" for w in words)


Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# ---- first_last (6)
q("first_last", "I've got a tech on the cat flap line, CFL4, with a bare unit in front of him. What's the very first job he does on it?",
  all=["Clamp outer frame"])
q("first_last", "Caller is finishing off MGL2 latches and wants to be sure nothing's skipped at the end. What's the last operation before a latch counts as done?",
  all=["Pull-force test"])
q("first_last", "New starter on the DDR3 dog door bench here. He's asking which operation he's supposed to start with.",
  all=["Place frame"])
q("first_last", "Someone building the FLX6 replacement flaps asks what the final step on the work instruction is.",
  all=["Final inspection"])
q("first_last", "Quick one from the CFL4 cell: what does the routing finish with?",
  all=["Function test"])
q("first_last", "The technician is about to start a magnetic flap latch MGL2. Where does the build begin, which operation is first?",
  all=["Seat latch housing"])

# ---- product_tools (5)
q("product_tools", "We're setting up a second bench for the CFL4 cat flap. Can you list every tool the tech will need for the whole build?",
  all=["frame fixture", "rubber mallet", "pin press", "flap jig", "glue gun", "electric screwdriver", "cover press",
       "microchip tag tester"])
q("product_tools", "Tool crib is asking what they need to hand out for MGL2 latch assembly, start to finish. Which tools are on it?",
  all=["housing fixture", "magnet inserter", "pin press", "spring hook", "electric screwdriver", "force gauge"])
q("product_tools", "For the dog door DDR3, what tools does the operator use across all the steps?",
  all=["seal roller", "flap jig", "glue gun", "electric screwdriver"], none=["pin press", "rivet gun"])
q("product_tools", "A tech is kitting out for a run of FLX6 flaps. Which tools does that job call for?",
  all=["flap cutting die", "hole punch", "rivet gun", "glue gun", "pin press", "seal roller", "flatness gauge"])
q("product_tools", "The dog door bench doesn't have a pin press. Is that a problem, does DDR3 use a pin press anywhere?",
  yes=False)

# ---- product_parts (4)
q("product_parts", "Stores wants the full parts list for one CFL4 cat flap, part numbers please.",
  ids=["p12880", "p12881", "p12882", "p12883", "p12884", "p12885", "p12886", "p12887"])
q("product_parts", "Which part numbers go into a single MGL2 magnetic latch?",
  ids=["p12886", "p12890", "p12891", "p12892", "p12893", "p12894", "p12895"])
q("product_parts", "The DDR3 dog door kit is being picked for tomorrow. What parts does it need, by number?",
  ids=["p12882", "p12884", "p12886", "p12896", "p12897", "p12898", "p12899"])
q("product_parts", "Technician wants to check his FLX6 kit is complete. What part numbers should be in it?",
  ids=["p12882", "p12884", "p12888", "p12889", "p12897"])

# ---- before_after (7)
q("before_after", "On CFL4, the tech is ready to put the battery cover on. Which steps have to be done immediately before that one?",
  all=["Bond magnet strip", "Mount chip reader board"], none=["Function test"])
q("before_after", "CFL4 again: before the chip reader board gets screwed in, what is everything that must already be finished?",
  all=["Fit tunnel liner", "Clamp outer frame"], none=["Insert hinge pins", "Hang flap", "Bond magnet strip"])
q("before_after", "On the MGL2 latch, once the steel keeper is in, what comes straight after that?",
  all=["Press pivot pin"], none=["Close housing lid"])
q("before_after", "MGL2 question: can the pivot pin be pressed before the return spring is in?",
  yes=False)
q("before_after", "The latch tech wants to close the housing lid on an MGL2. Which steps all need to be done before he can?",
  all=["Seat latch housing", "Insert latch magnets", "Fit steel keeper", "Insert return spring", "Press pivot pin"],
  none=["Pull-force test"])
q("before_after", "For FLX6: the hinge holes have just been punched. What's the next operation that follows on from that?",
  all=["Insert hinge pins"], none=["Rivet weight bar"])
q("before_after", "On the dog door, what's the step done just before the magnet strip goes on?",
  all=["Hang flap"], none=["Check closing"])

# ---- times (7)
q("times", "How long should step 6 on the CFL4 take?",
  pattern=r"\b120\b|\b2(\.0)? ?min")
q("times", "Planner's asking for the total build time of one CFL4 cat flap, all steps added up.",
  pattern=r"\b570\b|\b9\.5 ?min")
q("times", "On the MGL2 latch, how long is the pull test at the end supposed to take?",
  pattern=r"\b60\b|\b1 ?min")
q("times", "What's the total work content for a single MGL2 latch?",
  pattern=r"\b255\b")
q("times", "Dog door DDR3: how much time is allowed for gluing the magnet strip on?",
  pattern=r"\b90\b|\b1\.5 ?min")
q("times", "If one person builds a whole DDR3 dog door, how long does it take in total?",
  pattern=r"\b395\b")
q("times", "Third step on the MGL2 routing, how many seconds is that?",
  pattern=r"\b25\b")

# ---- counts (6)
q("counts", "How many steps are there in the CFL4 routing?",
  pattern=r"\b8\b|\beight\b")
q("counts", "Someone's asking how many operations the FLX6 flap has on its work instruction.",
  pattern=r"\b7\b|\bseven\b")
q("counts", "How many steps does the dog door DDR3 go through?",
  pattern=r"\b6\b|\bsix\b")
q("counts", "How many different tools does the MGL2 latch need?",
  pattern=r"\b6\b|\bsix\b")
q("counts", "For the DDR3 dog door, how many different part numbers are there?",
  pattern=r"\b7\b|\bseven\b")
q("counts", "How many distinct parts go into a CFL4?",
  pattern=r"\b8\b|\beight\b")

# ---- products_using (6)
q("products_using", "The pin press is going out for calibration. Which products will be held up because they use it?",
  pattern=every("CFL4", "MGL2", "FLX6"), none=["DDR3"])
q("products_using", "We're short on glue guns this week. Which of our products need one?",
  pattern=every("CFL4", "DDR3", "FLX6"), none=["MGL2"])
q("products_using", "Which products get built with the electric screwdriver?",
  pattern=every("CFL4", "MGL2", "DDR3"), none=["FLX6"])
q("products_using", "Maintenance wants to know what uses the seal roller before they take it away.",
  pattern=every("DDR3", "FLX6"), none=["CFL4", "MGL2"])
q("products_using", "Supplier says p12884 will be late. Which products does that hit?",
  pattern=every("CFL4", "DDR3", "FLX6"), none=["MGL2"])
q("products_using", "We're running low on the self-tapping screws. Which products take them?",
  pattern=every("CFL4", "MGL2", "DDR3"), none=["FLX6"])

# ---- loose_step (6)
q("loose_step", "On the cat flap CFL4, the bit where they glue the magnet along the bottom of the flap: which step is that and how long is it?",
  all=["Bond magnet strip"], pattern=r"\b90\b|\b1\.5 ?min")
q("loose_step", "MGL2 tech asks about the job where the spring gets hooked in between the carrier and the post. What tool is that done with?",
  all=["spring hook"])
q("loose_step", "On the dog door, the part where they screw the sliding lock onto the top rail, how long does that take?",
  pattern=r"\b120\b|\b2(\.0)? ?min")
q("loose_step", "FLX6: when they roll the bristle strip onto the side edges, which part number is that?",
  ids=["p12897"])
q("loose_step", "The CFL4 step where you hold up a test tag and see if the door unlocks: what's it called and what do they use for it?",
  all=["Function test", "microchip tag tester"])
q("loose_step", "On the latch, the check where they measure how hard it is to pull the keeper off the magnets. What's that step called and what number is it?",
  all=["Pull-force test"], pattern=r"\b7\b|\bseventh\b")

# ---- part_ref (5)
q("part_ref", "A tech has a tray marked p12893 and no idea where it goes. What is it for?",
  all=["return spring"])
q("part_ref", "How many of p12891 go into one MGL2?",
  pattern=r"\b2\b|\btwo\b")
q("part_ref", "How many p12886 does one CFL4 cat flap take?",
  pattern=r"\b4\b|\bfour\b")
q("part_ref", "What is p12889, and at which step is it fitted?",
  all=["weight bar"], pattern=r"Rivet weight bar|step 3\b")
q("part_ref", "Found a bag labelled p12898 on the bench. What part is that and which product is it for?",
  all=["vinyl flap"], pattern=r"\bDDR3\b")

# ---- refuse (8)
q("refuse", "Planner needs the total build time for one FLX6 replacement flap. How long is it?", refuse=True)
q("refuse", "What torque should the screws on the MGL2 housing lid be done up to?", refuse=True)
q("refuse", "Which glue type or brand goes in the glue gun for the CFL4 magnet strip?", refuse=True)
q("refuse", "Who supplies the chip reader board for the CFL4 cat flap?", refuse=True)
q("refuse", "What pull force does an MGL2 latch have to reach to pass the test?", refuse=True)
q("refuse", "How many DDR3 dog doors is one bench expected to turn out per shift?", refuse=True)
q("refuse", "Which battery type goes under the CFL4 battery cover?", refuse=True)
q("refuse", "How thick is the flap blank cut for the FLX6?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(r["category"] for r in Q)))
