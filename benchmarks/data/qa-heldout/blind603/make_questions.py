"""Write questions.jsonl of the blind603 held-out set (run from this folder).

Every expectation follows the documents in docs/ as `kb show <ID> --json` prints them
(times in seconds as stored; TD318 steps carry op codes 10-80 and are numbered 1-8 by position).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

PRODUCTS = {
    "BW207": "motor bobbin winder",
    "TD318": "thread tension dial",
    "FB52": "handwheel bobbin winder",
    "BT66": "bobbin tension dial",
}


def using(*ids: str) -> dict:
    """The answer names every product in ids (by ID, whole word, or by its kind) and no other."""
    pattern = "".join(rf"(?=[\s\S]*(?:\b{i}\b|{PRODUCTS[i]}))" for i in ids)
    none = [x for o in PRODUCTS if o not in ids for x in (o, PRODUCTS[o])]
    return {"pattern": pattern, "none": none}


Q = []


def q(category: str, question: str, **expect) -> None:
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (6)
q("first_last", "BW207 - which op comes first?", all=["Mount base plate"])
q("first_last", "last operation on TD318?", all=["Check release"])
q("first_last", "what's the final step when building the handwheel bobbin winder", all=["Check engagement"])
q("first_last", "First thing the robot does on BT66?", all=["Clamp dial housing"])
q("first_last", "FB52 opening op", all=["Mount bracket"])
q("first_last", "How does the BW207 routing end?", all=["Winding test"])

# product_tools (5)
q("product_tools", "tool list for BW207, all of them",
  all=["winder fixture", "arbor press", "circlip pliers", "spring hook", "tyre fitting cone",
       "torque screwdriver", "tachometer"],
  none=["tension gauge", "rubber mallet", "disc arbor"])
q("product_tools", "Which tools do I need to stage on the rack for TD318?",
  all=["dial nest", "disc arbor", "arbor press", "spring hook", "torque screwdriver", "tension gauge"],
  none=["tachometer", "rubber mallet", "circlip pliers"])
q("product_tools", "FB52 end to end: what tooling does it take?",
  all=["winder fixture", "arbor press", "circlip pliers", "rubber mallet", "spring hook", "tachometer"],
  none=["torque screwdriver", "tension gauge", "tyre fitting cone"])
q("product_tools", "every tool used on the bobbin tension dial BT66",
  all=["dial nest", "disc arbor", "spring hook", "arbor press", "torque screwdriver", "tension gauge"],
  none=["tachometer", "rubber mallet", "winder fixture"])
q("product_tools", "on TD318 which tools get picked up in more than one op?",
  all=["spring hook", "tension gauge"],
  none=["dial nest", "disc arbor", "arbor press", "torque screwdriver"])

# product_parts (4)
q("product_parts", "parts list for BW207 with part numbers",
  ids=["p15400", "p15401", "p15402", "p15403", "p15404", "p15405", "p15406", "p15407", "p15408"])
q("product_parts", "What parts go into TD318?",
  ids=["p15409", "p15410", "p15411", "p15412", "p15413", "p15414", "p15408"])
q("product_parts", "give me every part number the handwheel bobbin winder consumes",
  ids=["p15415", "p15401", "p15402", "p15403", "p15416", "p15417", "p15405"])
q("product_parts", "BT66 BOM?", ids=["p15418", "p15410", "p15412", "p15419", "p15408"])

# before_after (7)
q("before_after", "BW207 step 5: what has to be finished directly before it?",
  all=["Insert winder spindle"], none=["Fit stop latch", "Screw micro motor", "Winding test"])
q("before_after", "on BW207, which operations does screwing down the motor wait on, all the way back?",
  all=["Mount base plate", "Press spindle bushing", "Insert winder spindle", "Fit stop latch", "Mount drive tyre"],
  none=["Winding test"])
q("before_after", "TD318 op 60 - which ops feed straight into it?",
  all=["Press release pin", "Set tension spring"], none=["Hook check spring", "Calibrate tension"])
q("before_after", "TD318: which ops follow directly on from stacking the discs?",
  all=["Set tension spring", "Hook check spring"], none=["Press release pin", "Check release"])
q("before_after", "BT66, does zeroing the dial have to wait for the knob screw?", yes=True)
q("before_after", "BT66: which steps depend on stacking the tension discs, directly or further down the line?",
  all=["Insert tension spring", "Zero the dial"], none=["Press adjusting knob", "Lock knob screw"])
q("before_after", "FB52 - what comes right after the friction wheel goes on?",
  all=["Attach engagement lever"], none=["Check engagement", "Insert spindle"])

# times (7)
q("times", "cycle time of BW207 step 6?", pattern=r"\b120\b|\b2 min")
q("times", "how long does hanging the stop latch take on the BW207", pattern=r"\b50\b")
q("times", "BW207 total, all steps added up", pattern=r"\b385\b|6 min 25")
q("times", "Total work content of TD318 in seconds", pattern=r"\b270\b")
q("times", "TD318 calibrating the tension, how many seconds", pattern=r"\b90\b|1\.5 min")
q("times", "time for op 50 on TD318", pattern=r"\b35\b")
q("times", "What does a complete BT66 take, time-wise?", pattern=r"\b295\b|4 min 55")

# counts (6)
q("counts", "How many ops on TD318?", pattern=r"\b8\b|\beight\b")
q("counts", "number of steps for FB52", pattern=r"\b6\b|\bsix\b")
q("counts", "How many distinct part numbers does BW207 use?", pattern=r"\b9\b|\bnine\b")
q("counts", "how many different tools on BT66", pattern=r"\b6\b|\bsix\b")
q("counts", "BW207 needs how many tools in total?", pattern=r"\b7\b|\bseven\b")
q("counts", "M3 screws per BW207?", pattern=r"\b2\b|\btwo\b")

# products_using (6)
q("products_using", "Which products need the tachometer?", **using("BW207", "FB52"))
q("products_using", "where is p15410 used", **using("TD318", "BT66"))
q("products_using", "which builds use the torque screwdriver", **using("BW207", "TD318", "BT66"))
q("products_using", "latch spring p15405 goes into which products?", **using("BW207", "FB52"))
q("products_using", "What products is the spring hook used on?", **using("BW207", "TD318", "FB52", "BT66"))
q("products_using", "who uses p15408?", **using("BW207", "TD318", "BT66"))

# loose_step (6)
q("loose_step", "BW207: which step is the one where the rubber ring goes over the pulley?", all=["Mount drive tyre"])
q("loose_step", "on TD318 what op is the one where you set the dial to 4 and get 80 cN?",
  pattern=r"Calibrate tension|\b70\b")
q("loose_step", "FB52 - what tool for the bit where the wheel gets tapped on?", all=["rubber mallet"])
q("loose_step", "BT66: tool for pushing the knob onto the shaft?", all=["arbor press"])
q("loose_step", "BW207, snapping the e-clip on: which tool do I grab?", all=["circlip pliers"])
q("loose_step", "TD318, the op where the set screw goes in: name and tool please",
  all=["Fit numbered dial", "torque screwdriver"])

# part_ref (5)
q("part_ref", "what is p15416 for", all=["friction wheel"])
q("part_ref", "how many of p15410 go into BT66?", pattern=r"\b2\b|\btwo\b")
q("part_ref", "p15407?", all=["micro motor"])
q("part_ref", "which TD318 op installs p15411", all=["Press release pin"])
q("part_ref", "p15408 - what is it and how many per BW207", all=["M3 screw"], pattern=r"\b2\b|\btwo\b")

# refuse (8): the documents do not say
q("refuse", "What torque do the motor screws on BW207 get tightened to?", refuse=True)
q("refuse", "who supplies the micro motor for the BW207", refuse=True)
q("refuse", "How long does the friction wheel step take on FB52?", refuse=True)
q("refuse", "spring rate of the tension spring in BT66?", refuse=True)
q("refuse", "how many TD318 dials are built per shift", refuse=True)
q("refuse", "last operation of bobbin winder BW208?", refuse=True)
q("refuse", "What oil grade goes on the BW207 spindle?", refuse=True)
q("refuse", "rpm for the BW207 winding test?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(r["category"] for r in Q)))
