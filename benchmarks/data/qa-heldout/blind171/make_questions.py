"""Write questions.jsonl of the blind171 held-out set (run from this folder).

Expectations follow docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def has(*ids):
    """Whole-word pattern: every product ID must appear (any order)."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


CYS4_TOOLS = ["holding fixture", "arbor press", "snap fixture", "seal press", "pin pliers",
              "pneumatic screwdriver", "O-ring cone", "leak tester"]
BRE3_TOOLS = ["cap nest", "arbor press", "grease dispenser", "snap fixture", "circlip pliers",
              "pneumatic screwdriver", "spin gauge"]
HSW6_TOOLS = ["bench vice", "O-ring cone", "grease dispenser", "arbor press", "circlip pliers",
              "latch pusher", "leak tester"]
MFC2_TOOLS = ["holding fixture", "filter pusher", "felt roller", "snap fixture", "pneumatic screwdriver",
              "flow meter"]

# first_last (6)
q("first_last", "CYS4, the first step is which?", all=["Place cyclone body"])
q("first_last", "what is last operation on the cyclone separator", all=["Leak test"])
q("first_last", "BRE3 starts with what op?", all=["Load end cap housing"])
q("first_last", "hose swivel HSW6 - what we do at the very end?", all=["Swivel check"])
q("first_last", "first thing to do when building MFC2", all=["Place cage frame"])
q("first_last", "brush roll end cap is finished with which operation", all=["Spin check"])

# product_tools (5)
q("product_tools", "which tools is needed for CYS4?", all=CYS4_TOOLS)
q("product_tools", "give me all tools for the brush roll end cap", all=BRE3_TOOLS)
q("product_tools", "HSW6, what tools I must have at the station", all=HSW6_TOOLS)
q("product_tools", "what tools goes into the MFC2 assembly?", all=MFC2_TOOLS)
q("product_tools", "is leak tester used on the hose swivel?", yes=True)

# product_parts (4)
q("product_parts", "which parts goes in CYS4", ids=["p8540", "p8541", "p8542", "p8543", "p8544", "p8545",
                                                    "p8546", "p8547", "p8548"])
q("product_parts", "parts list for brush roll end cap, with numbers please",
  ids=["p8550", "p8551", "p8552", "p8553", "p8554", "p8555", "p8556", "p8545"])
q("product_parts", "HSW6 - what parts is used?", ids=["p8560", "p8561", "p8562", "p8546", "p8563", "p8564", "p8565"])
q("product_parts", "MFC2 parts?", ids=["p8570", "p8571", "p8572", "p8573", "p8574", "p8545"])

# before_after (7)
q("before_after", "CYS4: what comes direct after of insert vortex finder?", all=["Fit mesh shroud"],
  none=["Press seal ring", "Mount dirt flap"])
q("before_after", "on the cyclone, which steps must be done just before Screw top cover can start",
  all=["Fit mesh shroud", "Mount dirt flap"], none=["Fit inlet O-ring", "Leak test"])
q("before_after", "BRE3 all steps that has to be done before fit stub shaft, also the indirect ones",
  all=["Load end cap housing", "Press hub bearing", "Grease bearing", "Insert thread guard"],
  none=["Screw retaining plate", "Spin check"])
q("before_after", "what follows right after load end cap housing on BRE3?",
  all=["Press hub bearing", "Insert thread guard"], none=["Grease bearing", "Fit stub shaft"])
q("before_after", "MFC2 fit outlet grille - which step it waits for", all=["Place cage frame"],
  none=["Insert foam filter", "Lay felt pad"])
q("before_after", "HSW6 what is the next step after grease cuff", all=["Insert cuff"],
  none=["Fit lock ring", "Mount wand latch"])
q("before_after", "motor filter cage, which steps comes after lay felt pad, all the way to the end?",
  all=["Screw cage lid", "Airflow test"], none=["Fit outlet grille", "Insert foam filter"])

# times (7)
q("times", "how long time takes step 6 on CYS4?", pattern=r"\b90\b|\b1\.5 min")
q("times", "CYS4 total time of all steps", pattern=r"\b420\b|\b7 min")
q("times", "leak test on the cyclone separator, how long it takes?", pattern=r"\b120\b|\b2 min")
q("times", "op 50 on BRE3 takes how much time", pattern=r"\b33\b")
q("times", "BRE3 whole cycle time, sum of the ops", pattern=r"\b150\b|\b2\.5 min")
q("times", "MFC2 the step where foam filter is pressed in, seconds?", pattern=r"\b25\b")
q("times", "how long takes MFC2 in total", pattern=r"\b240\b|\b4 min")

# counts (6)
q("counts", "how many steps has CYS4", pattern=r"\b8\b|\beight\b")
q("counts", "number of operations in the hose swivel", pattern=r"\b7\b|\bseven\b")
q("counts", "BRE3 how many different parts", pattern=r"\b8\b|\beight\b")
q("counts", "MFC2, how many tools in total?", pattern=r"\b6\b|\bsix\b")
q("counts", "how many screws goes in the top cover of the cyclone", pattern=r"\b4\b|\bfour\b")
q("counts", "how many O-rings is fitted on HSW6?", pattern=r"\b2\b|\btwo\b|\bboth\b")

# products_using (6)
q("products_using", "which products uses the arbor press?", pattern=has("CYS4", "BRE3", "HSW6"), none=["MFC2"])
q("products_using", "where do we use pneumatic screwdriver", pattern=has("CYS4", "BRE3", "MFC2"), none=["HSW6"])
q("products_using", "leak tester is used in which products", pattern=has("CYS4", "HSW6"), none=["BRE3", "MFC2"])
q("products_using", "which products needs part p8545?", pattern=has("CYS4", "BRE3", "MFC2"), none=["HSW6"])
q("products_using", "grease dispenser - in what products?", pattern=has("BRE3", "HSW6"), none=["CYS4", "MFC2"])
q("products_using", "holding fixture, which assemblies need it", pattern=has("CYS4", "MFC2"), none=["BRE3", "HSW6"])

# loose_step (6)
q("loose_step", "CYS4 the bit where the flap gets hung on the bottom, which tool?", all=["pin pliers"])
q("loose_step", "in BRE3 when the circlip goes on, what step is that", all=["Fit stub shaft"])
q("loose_step", "HSW6, the step where the latch button is slided in - what tool is used", all=["latch pusher"])
q("loose_step", "MFC2 when the felt is put on the foam, how long time?", pattern=r"\b20\b")
q("loose_step", "brush roll end cap, where shaft is spun by hand to check - tool?", all=["spin gauge"])
q("loose_step", "hose swivel: pressing the cuff into the sleeve is step number what?", pattern=r"\b4\b")

# part_ref (5)
q("part_ref", "what is p8543 for", all=["seal ring"])
q("part_ref", "how many of part p8545 goes in MFC2?", pattern=r"\b3\b|\bthree\b")
q("part_ref", "p8546 - what part is this?", all=["O-ring"])
q("part_ref", "part p8555 is fitted in which step", all=["Fit stub shaft"])
q("part_ref", "p8564 what is it", all=["latch button"])

# refuse (8)
q("refuse", "what torque for the top cover screws on CYS4?", refuse=True)
q("refuse", "who is supplier of the hub bearing in BRE3", refuse=True)
q("refuse", "how long time takes HSW6 in total?", refuse=True)
q("refuse", "how many seconds for the lock ring step on the hose swivel", refuse=True)
q("refuse", "what is the allowed pressure decay limit in the CYS4 leak test", refuse=True)
q("refuse", "which airflow value must MFC2 reach in the test?", refuse=True)
q("refuse", "what colour is the dirt flap on the cyclone separator", refuse=True)
q("refuse", "how many operators works on the BRE3 line", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for row in Q:
            f.write(json.dumps(row) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(r["category"] for r in Q)))
