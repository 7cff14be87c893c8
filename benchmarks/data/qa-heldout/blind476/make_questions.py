"""Write questions.jsonl of the blind476 held-out set (run from this folder).

    python make_questions.py

Expectations follow the documents in docs/ as `kb show <ID> --json` reads them (times in seconds).
Product answers are checked with whole-word look-aheads so that every product named must appear
and the others must not.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent
PRODUCTS = ("HWT4", "HRS3", "HFV2", "FVC8")


def products(*want: str) -> dict:
    """Pattern: every product in `want` named as a whole word, no other product of the set."""
    pos = "".join(rf"(?=.*\b{p}\b)" for p in want)
    neg = "".join(rf"(?!.*\b{p}\b)" for p in PRODUCTS if p not in want)
    return {"pattern": rf"(?s)^{pos}{neg}"}


Q = []


def q(category: str, question: str, **expect) -> None:
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (6)
q("first_last", "Technician on the HWT4 water tank line is new to the routing. Where does it start, what's the very first thing he does?",
  all=["Mount tank shell"])
q("first_last", "Someone's finishing up an HRS3 reservoir and wants to know what the final operation is before it leaves the station.",
  all=["Leak test"], none=["Snap carry handle"])
q("first_last", "Caller is setting up for the HFV2 float valve. Which job comes first on that one?",
  all=["Mount valve body"])
q("first_last", "For the HFV2 float valve, what's the last thing done to it?",
  all=["Function test"])
q("first_last", "On FVC8 cartridges, what's step one?",
  all=["Load housing"])
q("first_last", "Tech asks how the float valve cartridge FVC8 routing ends. What operation wraps it up?",
  all=["Flow test"])

# product_tools (5)
q("product_tools", "We're kitting a new bench for the HWT4 humidifier tank. Which tools does the whole routing need?",
  all=["tank fixture", "ultrasonic welder", "valve press", "O-ring cone", "torque driver", "cap wrench", "leak test rig"])
q("product_tools", "Line lead wants the full tool list for the HRS3 reservoir, every op included.",
  all=["tank fixture", "chimney guide", "ultrasonic welder", "snap fixture", "torque driver", "cap wrench",
       "handle press", "leak test rig"])
q("product_tools", "What equipment has to be at the station to build an HFV2 float valve start to finish?",
  all=["valve fixture", "assembly tweezers", "washer press", "pin pusher", "O-ring cone", "float test rig"])
q("product_tools", "Planner is asking which tools the FVC8 cartridge assembly uses. Can you list them?",
  all=["cartridge nest", "assembly tweezers", "washer press", "O-ring cone", "torque driver", "flow test bench"],
  none=["leak test rig", "float test rig"])
q("product_tools", "A tech wants to borrow the washer press from the HWT4 tank cell. Does the HWT4 routing use a washer press at all?",
  yes=False)

# product_parts (4)
q("product_parts", "Stores needs a pick list for one HWT4 water tank. Which part numbers go into it?",
  ids=["p13280", "p13281", "p13282", "p13283", "p13284", "p13285", "p13286", "p13287"])
q("product_parts", "Could you give me every part number used on the HRS3 reservoir?",
  ids=["p13288", "p13289", "p13290", "p13291", "p13286", "p13285", "p13283"])
q("product_parts", "Materials planner asks: what parts make up an HFV2 float valve? Part numbers please.",
  ids=["p13293", "p13294", "p13295", "p13296", "p13297", "p13298", "p13287"])
q("product_parts", "For a single FVC8 float valve cartridge, which parts do I need to have on hand?",
  ids=["p13299", "p13294", "p13295", "p13287", "p13292", "p13284"])

# before_after (7)
q("before_after", "On the HWT4 tank, the operator wants to screw the carry handle on. Which operations feed directly into that step?",
  all=["Weld baffle plate", "Fit outlet O-ring"], none=["Fit filler cap", "Leak test"])
q("before_after", "HWT4 again: before the outlet O-ring can be rolled on, what has to be done first?",
  all=["Press shut-off valve"], none=["Weld baffle plate", "Screw carry handle"])
q("before_after", "The HRS3 filler cap goes on at op 60. What all has to be finished before that, counting everything upstream?",
  all=["Load reservoir body", "Insert mist chimney", "Weld chimney flange", "Clip mineral filter", "Screw spring valve"],
  none=["Snap carry handle", "Leak test"])
q("before_after", "Once the HRS3 body is loaded in op 10, which operations can start straight after it?",
  all=["Insert mist chimney", "Clip mineral filter"], none=["Weld chimney flange", "Screw spring valve"])
q("before_after", "Assembler on the HFV2 asks what needs doing before he can fit the float arm.",
  all=["Insert valve stem", "Press seat washer"], none=["Fit inlet O-rings", "Clip float"])
q("before_after", "On the HFV2 valve, is it OK to put the inlet O-rings on before the valve stem has gone in?",
  yes=True)
q("before_after", "FVC8 cartridge: the seat washer has just been pressed on. What's the next operation?",
  all=["Fit O-rings"], none=["Insert valve stem", "Screw end cap"])

# times (7)
q("times", "How long is the baffle plate weld supposed to take on the HWT4 tank?",
  pattern=r"\b90\b|\b1\.5\s*min")
q("times", "Supervisor wants the total assembly time for one HWT4 water tank.",
  pattern=r"\b380\b|\b6\s*min(ute)?s?\s*(and\s*)?20")
q("times", "What's the standard time for op 30 on the HRS3 reservoir?",
  pattern=r"\b120\b|\b2\s*min")
q("times", "Adding up all the ops, how long does an HRS3 take to build?",
  pattern=r"\b375\b|\b6\.25\s*min|\b6\s*min(ute)?s?\s*(and\s*)?15")
q("times", "For the FVC8, how much time is allowed for step 5?",
  pattern=r"\b55\b")
q("times", "Cycle time question: what does one FVC8 cartridge take in total?",
  pattern=r"\b255\b|\b4\s*min(ute)?s?\s*(and\s*)?15")
q("times", "On the HWT4, how long should it take to roll the O-ring onto the outlet?",
  pattern=r"\b25\b")

# counts (6)
q("counts", "Engineer is rebalancing the HWT4 tank line. How many steps are there in its routing?",
  pattern=r"\b7\b|\bseven\b")
q("counts", "Quick one: number of operations on the HRS3 reservoir?",
  pattern=r"\b8\b|\beight\b")
q("counts", "The FVC8 write-up is just a list of lines. How many steps does it come to?",
  pattern=r"\b6\b|\bsix\b")
q("counts", "We're costing tooling for the HFV2 float valve. How many different tools does it need?",
  pattern=r"\b6\b|\bsix\b")
q("counts", "How many distinct part numbers does the FVC8 cartridge use?",
  pattern=r"\b6\b|\bsix\b")
q("counts", "Count of parts on the HRS3 reservoir, please?",
  pattern=r"\b7\b|\bseven\b")

# products_using (6)
q("products_using", "Our torque driver is going out for calibration. Which products need it?",
  **products("HWT4", "HRS3", "FVC8"))
q("products_using", "Which of the products are built using the O-ring cone?",
  **products("HWT4", "HFV2", "FVC8"))
q("products_using", "Purchasing wants to know where part p13284 is used. Which products?",
  **products("HWT4", "FVC8"))
q("products_using", "If the washer press goes down, which products are affected?",
  **products("HFV2", "FVC8"))
q("products_using", "The cap gasket p13286 is on back order. What products does that hold up?",
  **products("HWT4", "HRS3"))
q("products_using", "Leak test rig is booked for maintenance on Friday. Which products go through it?",
  **products("HWT4", "HRS3"))

# loose_step (6)
q("loose_step", "On the HWT4, which step is the one where they weld the anti-slosh plate in?",
  pattern=r"Weld baffle plate|\bstep\s*2\b")
q("loose_step", "HRS3: the bit where the mineral filter cartridge gets clipped into its pocket, what tool does that use?",
  all=["snap fixture"])
q("loose_step", "FVC8 tech asks what equipment is used where they run water through the finished cartridge.",
  all=["flow test bench"])
q("loose_step", "On the HWT4, where the gasket goes into the cap and the cap gets screwed on, what tool do they use?",
  all=["cap wrench"])
q("loose_step", "HRS3: what's the op number for putting the handle on?",
  pattern=r"\b70\b|\bstep\s*7\b")
q("loose_step", "HFV2: the step where the pin gets pushed through the lugs, which parts go in there?",
  ids=["p13296", "p13297"])

# part_ref (5)
q("part_ref", "Tech found a bag labelled p13282 at the HWT4 station. What is that part and what's it for?",
  all=["shut-off valve"])
q("part_ref", "Kitting the FVC8 cartridge end caps, how many of p13284 go into one cartridge?",
  pattern=r"\b3\b|\bthree\b")
q("part_ref", "On the HFV2, how many pieces of p13287 are used?",
  pattern=r"\b2\b|\btwo\b")
q("part_ref", "There's a box marked p13290 sitting by the humidifier lines with no description. What is part p13290?",
  pattern=r"mineral")
q("part_ref", "Operator on the HRS3 reservoir has a tray of p13291. Which operation does it go in at?",
  pattern=r"Screw spring valve|\bop\s*50\b")

# refuse (8)
q("refuse", "Planner wants a takt estimate: how long does it take to assemble one HFV2 float valve?", refuse=True)
q("refuse", "What torque should the driver be set to for the carry handle screws on the HWT4?", refuse=True)
q("refuse", "Who supplies the mist chimney for the HRS3 reservoir?", refuse=True)
q("refuse", "How many HWT4 tanks is the line expected to turn out per shift?", refuse=True)
q("refuse", "Welding setter asks: what amplitude is the ultrasonic welder set to for the HRS3 chimney flange?", refuse=True)
q("refuse", "For the HWT4 leak test, what temperature should the water be?", refuse=True)
q("refuse", "What does the float arm on the HFV2 cost per piece?", refuse=True)
q("refuse", "What water pressure is used on the FVC8 flow test?", refuse=True)


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for item in Q:
            f.write(json.dumps(item, ensure_ascii=False) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(i["category"] for i in Q)))
