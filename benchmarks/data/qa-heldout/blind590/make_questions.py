"""Write questions.jsonl of the blind590 held-out set (run from this folder).

Every expectation follows the committed documents as `kb show <ID> --json` prints them
(times in seconds as stored; CSR3 steps named by their op codes).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(*ids):
    """A pattern that every product ID appears as a whole word (answers may span lines)."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (6)
q("first_last", "whats the first thing you do on the BLX4 latch?", all=["Place latch housing"])
q("first_last", "How does BPC5 start off?", all=["Clamp top shell"])
q("first_last", "last job on the battery pack catch BPC5?", all=["Release force test"])
q("first_last", "What do they finish the CSR3 seal ring with?", all=["Leak test"])
q("first_last", "bin door seal BDS2 - where do I begin?", all=["Place bin lid"])
q("first_last", "What's the very last step for BDS2?", all=["Seal check"])

# product_tools (5)
q("product_tools", "what tools do I need for BLX4?",
  all=["nest fixture", "button press", "spring hook", "arbor press", "torque driver", "latch cycle tester"])
q("product_tools", "Which tools get used building the pack catch BPC5?",
  all=["pack fixture", "seal press", "slider jig", "spring hook", "torque driver", "force gauge"],
  none=["arbor press"])
q("product_tools", "list all the equipment for CSR3 please",
  all=["cone nest", "seal press", "grease brush", "shroud jig", "torque driver", "leak tester"],
  none=["pin pusher"])
q("product_tools", "What do I need on the bench to put the BDS2 together?",
  all=["lid fixture", "seal press", "grease brush", "pin pusher", "snap fixture", "feeler gauge"],
  none=["torque driver"])
q("product_tools", "do I need a torque driver for the bin door seal?", yes=False)

# product_parts (4)
q("product_parts", "What parts go into BLX4?",
  ids=["p15180", "p15181", "p15182", "p15183", "p15184", "p15185"])
q("product_parts", "give me the parts list for the BPC5 catch",
  ids=["p15186", "p15187", "p15188", "p15189", "p15182", "p15185"])
q("product_parts", "which parts does CSR3 use?",
  ids=["p15190", "p15191", "p15192", "p15193", "p15194", "p15195", "p15185"])
q("product_parts", "what bits do I need to build a BDS2",
  ids=["p15196", "p15197", "p15192", "p15198", "p15199"])

# before_after (8)
q("before_after", "On BLX4, what has to be done right before the cover gets screwed on?",
  all=["Hook latch spring", "Press contact plate"], none=["Cycle test"])
q("before_after", "everything that has to happen before I can hook the spring in on BLX4?",
  all=["Place latch housing", "Insert slide button"],
  none=["Press contact plate", "Cycle test"])
q("before_after", "BLX4: can the contact plate go in before the slide button?", yes=True)
q("before_after", "For BPC5, what must be finished before the springs are hooked?",
  all=["Insert catch slider"], none=["Press pack gasket", "Release force test"])
q("before_after", "which step on BPC5 waits on the gasket being pressed in?",
  all=["Screw catch cover"], none=["Insert catch slider"])
q("before_after", "What needs doing before the shroud ring goes on, CSR3?",
  all=["Grease seal lip", "Insert mesh filter"], none=["Screw dust cap", "Leak test"])
q("before_after", "after op 20 on CSR3 whats next",
  all=["Grease seal lip"], none=["Insert mesh filter", "Load cyclone cone"])
q("before_after", "On BDS2, what do I do straight after greasing the seal?",
  all=["Insert hinge pins"], none=["Press door seal", "Place bin lid"])

# times (7)
q("times", "how long is step 4 on BLX4?", pattern=r"\b60\b|\b1(\.0)? ?min")
q("times", "What's the total assembly time for the BLX4 latch?", pattern=r"\b310\b|\b5 ?min\w* (and )?10\b")
q("times", "BPC5 step 5 - how much time?", pattern=r"\b120\b|\b2(\.0)? ?min")
q("times", "How long does a whole BPC5 take to build?", pattern=r"\b420\b|\b7(\.0)? ?min")
q("times", "how many seconds to grease the lip on CSR3?", pattern=r"\b20\b")
q("times", "total time for one CSR3?", pattern=r"\b265\b")
q("times", "How long does the leak check on CSR3 take?", pattern=r"\b90\b|\b1\.5 ?min")

# counts (6)
q("counts", "How many steps are there on CSR3?", pattern=r"\b7\b|\bseven\b")
q("counts", "number of operations for the bin door seal?", pattern=r"\b6\b|\bsix\b")
q("counts", "how many different tools does CSR3 need?", pattern=r"\b6\b|\bsix\b")
q("counts", "How many screws go into a BPC5?", pattern=r"\b3\b|\bthree\b")
q("counts", "how many different part numbers on BLX4", pattern=r"\b6\b|\bsix\b")
q("counts", "How many hinge pins does BDS2 take?", pattern=r"\b2\b|\btwo\b")

# products_using (6)
q("products_using", "Which products need the torque driver?",
  pattern=products("BLX4", "BPC5", "CSR3"), none=["BDS2"])
q("products_using", "where do we use the seal press?",
  pattern=products("BPC5", "CSR3", "BDS2"), none=["BLX4"])
q("products_using", "what jobs is the spring hook used on",
  pattern=products("BLX4", "BPC5"), none=["CSR3", "BDS2"])
q("products_using", "The grease brush - which products is it for?",
  pattern=products("CSR3", "BDS2"), none=["BLX4", "BPC5"])
q("products_using", "which products use the M2 screws p15185?",
  pattern=products("BLX4", "BPC5", "CSR3"), none=["BDS2"])
q("products_using", "Is the latch spring p15182 in more than one product? which ones?",
  pattern=products("BLX4", "BPC5"), none=["CSR3", "BDS2"])

# loose_step (6)
q("loose_step", "on BLX4 what do I use to get the spring in", all=["spring hook"])
q("loose_step", "BPC5, the rubber ring that goes in the shell groove - what tool pushes it in?", all=["seal press"])
q("loose_step", "what tool for putting the mesh filter in on CSR3?", all=["shroud jig"])
q("loose_step", "What op number is the leak check on the CSR3 sheet?", pattern=r"\b70\b")
q("loose_step", "the bit where the pins go through the hinge on BDS2 - which tool?", all=["pin pusher"])
q("loose_step", "what gets clipped onto the front of the lid on BDS2?", all=["bin catch"])

# part_ref (5)
q("part_ref", "what is p15183?", all=["contact plate"])
q("part_ref", "how many p15185 go into the CSR3?", pattern=r"\b4\b|\bfour\b")
q("part_ref", "What's p15192 for?", all=["seal grease"])
q("part_ref", "where does p15187 go", all=["catch slider"])
q("part_ref", "How many of p15198 do I need?", pattern=r"\b2\b|\btwo\b")

# refuse (8): the documents do not say
q("refuse", "How long does it take to build a BDS2?", refuse=True)
q("refuse", "What torque do the BLX4 cover screws get tightened to?", refuse=True)
q("refuse", "what pressure is the CSR3 leak test run at?", refuse=True)
q("refuse", "Who supplies the lip seal for the cyclone ring?", refuse=True)
q("refuse", "which brand of grease goes on the bin door seal?", refuse=True)
q("refuse", "What release force does a BPC5 need to pass?", refuse=True)
q("refuse", "how much does one BLX4 cost to make?", refuse=True)
q("refuse", "How many BPC5 catches do we build per shift?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    print(len(Q), "questions")
