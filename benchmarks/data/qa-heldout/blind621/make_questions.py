"""Write questions.jsonl of the blind621 held-out set (run from this folder).

Expectations follow the committed documents in docs/ as `kb show <ID> --json` prints them
(times in seconds as stored; part lists as exact ID sets; products as their IDs).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

TFL4_PARTS = ["p15702", "p15700", "p15703", "p15704", "p15705", "p15707", "p15706", "p15708", "p15701"]
KPR7_PARTS = ["p15710", "p15711", "p15700", "p15712", "p15713", "p15716", "p15701", "p15714", "p15715"]
SFL3_PARTS = ["p15717", "p15718", "p15719", "p15700", "p15704", "p15705", "p15708"]
SCP6_PARTS = ["p15709", "p15711", "p15700", "p15712", "p15713"]

Q = [
    # first_last
    ("first_last", "I'm setting up the TFL4 faucet line tomorrow. What's the very first thing done to the part?",
     {"all": ["Clamp faucet body"]}),
    ("first_last", "Looking at the KPR7 routing sheet, which operation does the sheet open with?",
     {"all": ["Load coupler body"]}),
    ("first_last", "stout faucet SFL3 - what do the operators start with?",
     {"all": ["Clamp stout body"]}),
    ("first_last", "What's the final job on an SFL3 before it leaves the bench?",
     {"all": ["Pour test"]}),
    ("first_last", "For the sankey coupler SCP6, where does assembly begin?",
     {"all": ["Clamp sankey body"]}),
    ("first_last", "Customer returned a leaking TFL4. Which operation is the last one it went through in assembly?",
     {"all": ["Leak test"]}),
    # product_tools
    ("product_tools", "I'm packing a tool trolley for the TFL4 faucet station. Which tools do I need for the whole build?",
     {"all": ["faucet vise", "O-ring pick", "shaft press", "lever pin punch", "hand press", "torque wrench", "leak test bench"]}),
    ("product_tools", "List every tool used to build a KPR7 keg coupler probe.",
     {"all": ["coupler nest", "probe press", "O-ring pick", "ball setter", "torque wrench", "pin press", "leak test bench"]}),
    ("product_tools", "What equipment does the stout faucet lever SFL3 need, start to finish?",
     {"all": ["faucet vise", "disc tweezers", "hand press", "lever pin punch", "coupling nut spanner", "nitro test rig"]}),
    ("product_tools", "Tools for the SCP6 sankey coupler probe, all of them please",
     {"all": ["coupler nest", "probe press", "ball setter", "collar wrench", "leak test bench"]}),
    ("product_tools", "Our torque wrench is out for calibration. Is it needed anywhere on the SFL3 stout faucet?",
     {"yes": False}),
    # product_parts
    ("product_parts", "Which part numbers do I have to kit for one TFL4 beer faucet?",
     {"ids": TFL4_PARTS}),
    ("product_parts", "Give me the complete parts list of the keg coupler probe KPR7.",
     {"ids": KPR7_PARTS}),
    ("product_parts", "What goes into an SFL3? I need all the part numbers for the stores order.",
     {"ids": SFL3_PARTS}),
    ("product_parts", "Parts for the SCP6 coupler, every one of them",
     {"ids": SCP6_PARTS}),
    # before_after
    ("before_after", "On TFL4, the bonnet gets screwed on at some point. Which operations have to be done immediately before it can go on?",
     {"all": ["Pin handle lever", "Press spout nozzle"], "none": ["Fit coupling nut", "Leak test"]}),
    ("before_after", "Does pressing the spout nozzle on the TFL4 have to wait until the valve shaft is inserted?",
     {"yes": False}),
    ("before_after", "KPR7: mounting the coupler handle is held up by which operations directly?",
     {"all": ["Fit probe O-rings", "Screw beer outlet"], "none": ["Fit relief valve", "Leak test"]}),
    ("before_after", "Before the relief valve can be fitted on a KPR7, what all has to be finished, including the earlier stuff?",
     {"all": ["Load coupler body", "Insert probe stem", "Fit probe O-rings", "Set check valve", "Screw beer outlet",
              "Mount coupler handle"], "none": ["Leak test"]}),
    ("before_after", "On the KPR7 line, does setting the check valve depend on the probe stem already being in?",
     {"yes": False}),
    ("before_after", "Once the check valve is set on an SCP6, which operations are still waiting on it?",
     {"all": ["Lock probe collar", "Leak test"], "none": ["Press probe stem", "Clamp sankey body"]}),
    ("before_after", "SFL3 stout faucet: what's done right before the coupling nut goes on?",
     {"all": ["Pin handle lever"], "none": ["Pour test", "Clamp stout body"]}),
    # times
    ("times", "How long is step 4 on the TFL4 faucet?",
     {"pattern": r"\b60\b|\b1\s*min"}),
    ("times", "What's the total assembly time for one TFL4, all steps added up?",
     {"pattern": r"\b375\b|\b6\.25\s*min|\b6\s*min\w*\s*(and\s*)?15\s*s"}),
    ("times", "On KPR7, how much time is booked for screwing in the beer outlet?",
     {"pattern": r"\b35\b"}),
    ("times", "Total work content of the KPR7 keg coupler probe?",
     {"pattern": r"\b300\b|\b5\s*min"}),
    ("times", "SCP6 - how long does locking the probe collar take?",
     {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "If one person builds a whole SCP6, how long does it take in total?",
     {"pattern": r"\b330\b|\b5\.5\s*min"}),
    ("times", "The leak test on the TFL4 faucet seems slow to me. How long is it supposed to take?",
     {"pattern": r"\b120\b|\b2\s*min"}),
    # counts
    ("counts", "How many steps are there in the TFL4 routing?",
     {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "Number of operations to build a stout faucet SFL3?",
     {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different tools does the KPR7 build use?",
     {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many O-rings go into one KPR7 coupler probe?",
     {"pattern": r"\b3\b|\bthree\b"}),
    ("counts", "How many distinct part numbers are on the SFL3 bill of materials?",
     {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Counting every single piece, O-rings included, how many pieces go into one SCP6?",
     {"pattern": r"\b6\b|\bsix\b"}),
    # products_using
    ("products_using", "Which products need the torque wrench?",
     {"all": ["TFL4", "KPR7"], "none": ["SFL3", "SCP6"]}),
    ("products_using", "The leak test bench is going down for maintenance on Friday. Which products does that hit?",
     {"all": ["TFL4", "KPR7", "SCP6"], "none": ["SFL3"]}),
    ("products_using", "Where is part p15711 used?",
     {"all": ["KPR7", "SCP6"], "none": ["TFL4", "SFL3"]}),
    ("products_using", "We're short on handle levers p15704. Which products are affected?",
     {"all": ["TFL4", "SFL3"], "none": ["KPR7", "SCP6"]}),
    ("products_using", "Which products use a ball setter?",
     {"all": ["KPR7", "SCP6"], "none": ["TFL4", "SFL3"]}),
    ("products_using", "The EPDM O-ring p15700 supplier has a delay. Which of our products use that O-ring?",
     {"all": ["TFL4", "KPR7", "SFL3", "SCP6"]}),
    # loose_step
    ("loose_step", "On TFL4, what tool do we use for the bit where the O-rings get rolled onto the shaft?",
     {"all": ["O-ring pick"]}),
    ("loose_step", "KPR7: the step where the ball and spring get dropped into the gas port, how long is that?",
     {"pattern": r"\b25\b"}),
    ("loose_step", "For the SFL3, which tool is used when the little disc with the holes goes into the outlet?",
     {"all": ["disc tweezers"]}),
    ("loose_step", "On the SCP6, what do you need for turning the collar down and locking it?",
     {"all": ["collar wrench"]}),
    ("loose_step", "TFL4: which parts go on when the washer and nut are fitted at the back of the body?",
     {"ids": ["p15708", "p15701"]}),
    ("loose_step", "What do they call the KPR7 step where the pressure relief thing gets screwed into the top?",
     {"all": ["Fit relief valve"]}),
    # part_ref
    ("part_ref", "What is p15718 for?",
     {"all": ["restrictor disc"]}),
    ("part_ref", "How many of p15700 does one TFL4 take?",
     {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "At which KPR7 operation is p15716 fitted?",
     {"all": ["Screw beer outlet"]}),
    ("part_ref", "p15709 - what's that part and where does it go?",
     {"all": ["sankey coupler body"]}),
    ("part_ref", "In which SFL3 operation does p15705 go in?",
     {"all": ["Pin handle lever"]}),
    # refuse
    ("refuse", "How long does the pour test on the SFL3 take?",
     {"refuse": True}),
    ("refuse", "What torque should the bonnet on the TFL4 be tightened to?",
     {"refuse": True}),
    ("refuse", "What does the coupler handle on KPR7 cost per piece?",
     {"refuse": True}),
    ("refuse", "Who supplies our EPDM O-rings?",
     {"refuse": True}),
    ("refuse", "At what pressure is the SFL3 pour test run?",
     {"refuse": True}),
    ("refuse", "Which shift builds the SCP6 couplers?",
     {"refuse": True}),
    ("refuse", "What material is the probe collar on the SCP6 made of?",
     {"refuse": True}),
    ("refuse", "Which grease do we put on the valve shaft O-rings of the TFL4?",
     {"refuse": True}),
]


def main() -> None:
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, question, expect in Q:
            f.write(json.dumps({"category": cat, "question": question, "expect": expect}, ensure_ascii=False) + "\n")


if __name__ == "__main__":
    main()
