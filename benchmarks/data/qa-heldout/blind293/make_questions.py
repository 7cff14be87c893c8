"""Write questions.jsonl of the blind293 held-out set (run from this folder)."""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(yes, no):
    pat = "(?s)" + "".join(rf"(?=.*\b{p}\b)" for p in yes)
    return {"pattern": pat, "none": list(no)}


Q = [
    # first_last
    ("first_last", "Name the first operation on the TKN4 torch neck.", {"all": ["Clamp neck tube"]}),
    ("first_last", "What's the very last thing done when building a GNZ7?", {"all": ["Thread check"]}),
    ("first_last", "Which step closes out the SWN5 swan neck assembly?", {"all": ["Flow test"]}),
    ("first_last", "State the opening operation for the plasma nozzle cap PNC2.", {"all": ["Load retaining cap"]}),
    ("first_last", "How does the TKN4 routing end - what's the final operation?", {"all": ["Leak test"]}),
    ("first_last", "where do you begin on gnz7", {"all": ["Load nozzle shell"]}),
    # product_tools
    ("product_tools", "Name every tool needed for TKN4.",
     {"all": ["neck fixture", "brazing torch", "shield press", "O-ring cone", "torque wrench", "heat gun", "leak tester"]}),
    ("product_tools", "Which tools does the GNZ7 gas nozzle line use?",
     {"all": ["nozzle nest", "arbor press", "shield press", "O-ring cone", "thread gauge"]}),
    ("product_tools", "List the tools for the water-cooled swan neck SWN5.",
     {"all": ["neck fixture", "tube pliers", "liner pusher", "brazing torch", "O-ring cone", "torque wrench", "flow meter"]}),
    ("product_tools", "What equipment must the PNC2 station have to build the cap?",
     {"all": ["cap nest", "arbor press", "swirl ring pusher", "nozzle press", "torque wrench", "flow meter"]}),
    ("product_tools", "Does SWN5 need a heat gun anywhere?", {"yes": False}),
    # product_parts
    ("product_parts", "Name all the parts that go into TKN4.",
     {"ids": ["p10240", "p10241", "p10242", "p10243", "p10244", "p10245", "p10246"]}),
    ("product_parts", "Which parts does one GNZ7 nozzle consume?",
     {"ids": ["p10247", "p10248", "p10249", "p10250", "p10244"]}),
    ("product_parts", "Give me the parts list for the SWN5 swan neck.",
     {"ids": ["p10251", "p10252", "p10253", "p10254", "p10242", "p10244", "p10255"]}),
    ("product_parts", "What parts make up the PNC2?",
     {"ids": ["p10256", "p10257", "p10258", "p10259", "p10248"]}),
    # before_after
    ("before_after", "On TKN4, what has to be done directly before the handle adapter is mounted?",
     {"all": ["Fit heat shield", "Fit rear O-rings"], "none": ["Leak test", "Shrink insulating sleeve"]}),
    ("before_after", "In GNZ7, which operation comes straight after Fit sealing O-ring?",
     {"all": ["Thread check"], "none": ["Press inner sleeve", "Load nozzle shell"]}),
    ("before_after", "For SWN5, state everything that must be finished before the end fitting can be brazed.",
     {"all": ["Insert water tubes", "Fit liner guide", "Clamp swan neck body"],
      "none": ["Fit rear O-rings", "Mount gas diffuser", "Flow test"]}),
    ("before_after", "PNC2: what comes right after the swirl ring goes in?",
     {"all": ["Seat cutting nozzle"], "none": ["Fit shield", "Gas flow check", "Load retaining cap"]}),
    ("before_after", "Which TKN4 operations depend on Braze collet body, either directly or further down the line?",
     {"all": ["Fit heat shield", "Mount handle adapter", "Shrink insulating sleeve", "Leak test"],
      "none": ["Clamp neck tube"]}),
    ("before_after", "GNZ7 - what must be done immediately before pressing the inner sleeve?",
     {"all": ["Press insulator", "Fit spatter guard"], "none": ["Thread check", "Fit sealing O-ring"]}),
    ("before_after", "On SWN5, which step follows Mount gas diffuser?",
     {"all": ["Flow test"], "none": ["Clamp swan neck body", "Insert water tubes"]}),
    # times
    ("times", "How long does brazing the collet body take on TKN4?", {"pattern": r"\b90\b|\b1\.5 min"}),
    ("times", "State the total assembly time for TKN4.", {"pattern": r"\b405\b|6\.75 min|6 min 45"}),
    ("times", "What's the time allowed for step 4 on PNC2?", {"pattern": r"\b60\b|\b1 min"}),
    ("times", "Total time to build one GNZ7 nozzle?", {"pattern": r"\b135\b|2\.25 min|2 min 15"}),
    ("times", "How many seconds does the GNZ7 thread check take?", {"pattern": r"\b35\b"}),
    ("times", "how long to roll the o-rings on at the back of the TKN4 tube", {"pattern": r"\b30\b"}),
    ("times", "What's the overall time for the PNC2 cap, all steps together?", {"pattern": r"\b260\b|4 min 20|4\.33"}),
    # counts
    ("counts", "How many steps are in the SWN5 instruction?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different parts go into GNZ7?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "Count the tools used on PNC2.", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many O-rings does one SWN5 take?", {"pattern": r"\b3\b|\bthree\b"}),
    ("counts", "How many operations does the GNZ7 routing have?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many separate tools does TKN4 call for?", {"pattern": r"\b7\b|\bseven\b"}),
    # products_using
    ("products_using", "Which products use the brazing torch?", prods(["TKN4", "SWN5"], ["GNZ7", "PNC2"])),
    ("products_using", "Name the products that need a torque wrench.", prods(["TKN4", "SWN5", "PNC2"], ["GNZ7"])),
    ("products_using", "Which products is part p10244 used in?", prods(["TKN4", "GNZ7", "SWN5"], ["PNC2"])),
    ("products_using", "Where is the arbor press used - which products?", prods(["GNZ7", "PNC2"], ["TKN4", "SWN5"])),
    ("products_using", "Which of our products get checked with the flow meter?", prods(["SWN5", "PNC2"], ["TKN4", "GNZ7"])),
    ("products_using", "Which products have an insulator ring in them?", prods(["GNZ7", "PNC2"], ["TKN4", "SWN5"])),
    # loose_step
    ("loose_step", "On TKN4, which step is the one where the sleeve gets shrunk over the neck?",
     {"pattern": r"Shrink insulating sleeve|step 6\b"}),
    ("loose_step", "In GNZ7, what's the op where the ceramic ring is pushed into the shell?",
     {"pattern": r"Press insulator|op 20\b"}),
    ("loose_step", "Which SWN5 step is the one with the cooling tubes being pushed in?",
     {"pattern": r"Insert water tubes|step 2\b"}),
    ("loose_step", "On PNC2, which operation puts the copper nozzle in place?",
     {"pattern": r"Seat cutting nozzle|step 4\b"}),
    ("loose_step", "Which tool is used for the bit on GNZ7 where the spatter guard goes onto the mouth?",
     {"all": ["shield press"]}),
    ("loose_step", "In SWN5, which step gives the wire channel its guide?",
     {"pattern": r"Fit liner guide|step 3\b"}),
    # part_ref
    ("part_ref", "What is p10253 used for?", {"all": ["liner guide"]}),
    ("part_ref", "How many of p10252 go into one SWN5?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "What is part p10258?", {"all": ["cutting nozzle"]}),
    ("part_ref", "In which GNZ7 operation is p10249 fitted?", {"pattern": r"Fit spatter guard|op 30\b"}),
    ("part_ref", "How many p10244 does a TKN4 need?", {"pattern": r"\b2\b|\btwo\b"}),
    # refuse
    ("refuse", "What torque should the TKN4 handle adapter be tightened to?", {"refuse": True}),
    ("refuse", "What brazing temperature is specified for the SWN5 end fitting?", {"refuse": True}),
    ("refuse", "Who supplies the ceramic insulator ring?", {"refuse": True}),
    ("refuse", "What is the maximum allowed pressure drop in the TKN4 leak test?", {"refuse": True}),
    ("refuse", "How long does the SWN5 flow test take?", {"refuse": True}),
    ("refuse", "What coolant flow rate does an SWN5 have to reach to pass?", {"refuse": True}),
    ("refuse", "What cutting current is the PNC2 cap rated for?", {"refuse": True}),
    ("refuse", "How much does one GNZ7 nozzle cost to make?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
