"""Write questions.jsonl of the blind499 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` reads them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

TCA6_TOOLS = ["coupling fixture", "O-ring cone", "tube press", "sleeve mandrel", "torque driver", "air test bench"]
FGB3_TOOLS = ["chuck nest", "chuck press", "spring tweezers", "circlip pliers", "balancing machine",
              "torque driver", "pull-out gauge"]
LBC5_TOOLS = ["chuck press", "micro tweezers", "circlip pliers", "grease dispenser", "latch gauge"]
MLX4_TOOLS = ["coupling fixture", "O-ring cone", "ESD tweezers", "soldering iron", "torque driver", "air test bench"]

TCA6_PARTS = ["p13660", "p13662", "p13663", "p13664", "p13665", "p13666"]
FGB3_PARTS = ["p13661", "p13667", "p13668", "p13669", "p13670", "p13671"]
LBC5_PARTS = ["p13661", "p13672", "p13673", "p13674", "p13675"]
MLX4_PARTS = ["p13660", "p13676", "p13677", "p13678", "p13679"]


def q(category, question, **expect):
    return {"category": category, "question": question, "expect": expect}


QUESTIONS = [
    # first_last 6
    q("first_last", "Which operation opens the routing of the turbine coupling adapter TCA6?", all=["Clamp adapter body"]),
    q("first_last", "What is the final operation on the FGB3 bur chuck?", all=["Check bur retention"]),
    q("first_last", "With which step does assembly of the latch bur chuck LBC5 begin?", all=["Mount chuck housing"]),
    q("first_last", "Which operation closes out the MLX4 process?", all=["Function test"]),
    q("first_last", "FGB3 - what is done first, at op 10?", all=["Load rotor shaft"]),
    q("first_last", "Please confirm: is the leak test the last step of the TCA6 routing?", yes=True),
    # product_tools 5
    q("product_tools", "List every tool needed to assemble TCA6.", all=TCA6_TOOLS),
    q("product_tools", "Which tools does the friction-grip bur chuck routing call for? I need the full list.", all=FGB3_TOOLS),
    q("product_tools", "What tooling has to be at the station to build an LBC5?", all=LBC5_TOOLS),
    q("product_tools", "Give me the complete set of tools used on the multiflex LED coupling MLX4.", all=MLX4_TOOLS),
    q("product_tools", "Does the LBC5 instruction require a torque driver anywhere?", yes=False),
    # product_parts 4
    q("product_parts", "Which part numbers go into the TCA6 adapter?", ids=TCA6_PARTS),
    q("product_parts", "List all parts of FGB3 by part number, please.", ids=FGB3_PARTS),
    q("product_parts", "What components does the latch bur chuck LBC5 consume? Part numbers only.", ids=LBC5_PARTS),
    q("product_parts", "I need the bill of materials for MLX4 - every part number in it.", ids=MLX4_PARTS),
    # before_after 7
    q("before_after", "In TCA6, which steps come directly before the swivel sleeve is mounted?",
      all=["Fit O-rings", "Press air tube"], none=["Tighten locking nut", "Leak test"]),
    q("before_after", "Which operations immediately precede the bur retention check on FGB3?",
      all=["Balance rotor", "Screw thrust cap"]),
    q("before_after", "Before the retaining ring can be set on LBC5, which operations must all be complete?",
      all=["Mount chuck housing", "Insert latch slide", "Fit latch spring", "Press drive sleeve"],
      none=["Grease latch", "Check latch function"]),
    q("before_after", "What follows immediately after the water tube is pressed in on TCA6?",
      all=["Press air tube"], none=["Fit O-rings"]),
    q("before_after", "Once the pressure spring has been fitted on FGB3, what is the next operation?",
      all=["Press release piston"], none=["Insert clamping sleeve"]),
    q("before_after", "MLX4: which step comes right after the LED lamp goes in?",
      all=["Solder lamp leads"], none=["Install O-rings"]),
    q("before_after", "Which FGB3 operations depend, directly or indirectly, on inserting the clamping sleeve?",
      all=["Press release piston", "Set retaining ring", "Balance rotor", "Screw thrust cap", "Check bur retention"],
      none=["Fit pressure spring", "Load rotor shaft"]),
    # times 7
    q("times", "How long does step 2 of TCA6 take?", pattern=r"\b90\b|\b1\.5\s*min"),
    q("times", "What is the total assembly time of FGB3?", pattern=r"\b260\b"),
    q("times", "What is the summed work content of the TCA6 routing, in seconds?", pattern=r"\b410\b"),
    q("times", "How much time is allowed for soldering the lamp leads on MLX4?", pattern=r"\b90\b|\b1\.5\s*min"),
    q("times", "What standard time is given for op 60 of the friction-grip bur chuck?", pattern=r"\b75\b"),
    q("times", "Is the TCA6 leak test rated at 2 minutes?", yes=True),
    q("times", "Adding up all steps, how long does one MLX4 coupling take to build?", pattern=r"\b420\b|\b7\s*min"),
    # counts 6
    q("counts", "How many steps make up the TCA6 routing?", pattern=r"\b7\b|\bseven\b"),
    q("counts", "Does the FGB3 routing sheet list eight operations?", yes=True),
    q("counts", "How many distinct tools are used for LBC5?", pattern=r"\b5\b|\bfive\b"),
    q("counts", "How many different part numbers does the MLX4 coupling use?", pattern=r"\b5\b|\bfive\b"),
    q("counts", "Count the different tools the FGB3 bur chuck requires.", pattern=r"\b7\b|\bseven\b"),
    q("counts", "How many distinct part numbers are listed for TCA6?", pattern=r"\b6\b|\bsix\b"),
    # products_using 6
    q("products_using", "Which products use the torque driver?", all=["TCA6", "FGB3", "MLX4"], none=["LBC5"]),
    q("products_using", "Where is part p13660 used? Name the products.", all=["TCA6", "MLX4"], none=["FGB3", "LBC5"]),
    q("products_using", "Which products need the chuck press?", all=["FGB3", "LBC5"], none=["TCA6", "MLX4"]),
    q("products_using", "Which assemblies call for the O-ring cone?", all=["TCA6", "MLX4"], none=["FGB3", "LBC5"]),
    q("products_using", "In which products does the retaining ring p13661 appear?", all=["FGB3", "LBC5"],
      none=["TCA6", "MLX4"]),
    q("products_using", "Which of our products go over the air test bench?", all=["TCA6", "MLX4"], none=["FGB3", "LBC5"]),
    # loose_step 6
    q("loose_step", "On TCA6, at which step does the sleeve get slid over the spigot?", all=["Mount swivel sleeve"]),
    q("loose_step", "FGB3: which operation is the one where the rotor is spun to take out the imbalance?",
      all=["Balance rotor"]),
    q("loose_step", "LBC5 - the bit where the lube goes on the latch: what step number is that?",
      all=["Grease latch"], pattern=r"\b6\b"),
    q("loose_step", "In MLX4, which step is where the light rod gets pushed into the front?", all=["Insert glass rod"]),
    q("loose_step", "For FGB3, which op measures how firmly the bur is held?", all=["Check bur retention"]),
    q("loose_step", "On the LBC5, which step is the one where the spring goes in behind the slide?",
      all=["Fit latch spring"]),
    # part_ref 5
    q("part_ref", "What is p13665 for?", all=["swivel sleeve"]),
    q("part_ref", "How many of part p13660 does the TCA6 adapter take?", pattern=r"\b4\b|\bfour\b"),
    q("part_ref", "Part p13670 - what is it?", all=["release piston"]),
    q("part_ref", "Which step of LBC5 uses p13675?", all=["Press drive sleeve"]),
    q("part_ref", "What is part number p13678?", all=["glass light rod"]),
    # refuse 8
    q("refuse", "What is the cycle time of the latch bur chuck LBC5?", refuse=True),
    q("refuse", "To what torque is the locking nut on TCA6 tightened?", refuse=True),
    q("refuse", "Which supplier makes the LED lamp for MLX4?", refuse=True),
    q("refuse", "What pull-out force must the test bur reach on FGB3?", refuse=True),
    q("refuse", "How many operators are assigned to the TCA6 line?", refuse=True),
    q("refuse", "At what speed in rpm is the FGB3 rotor balanced?", refuse=True),
    q("refuse", "Which tool does step 9 of MLX4 need?", refuse=True),
    q("refuse", "What is the assembly sequence of the contra-angle handpiece CAH9?", refuse=True),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in QUESTIONS:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(QUESTIONS), dict(Counter(r["category"] for r in QUESTIONS)))
