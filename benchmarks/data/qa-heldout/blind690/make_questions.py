"""Write questions.jsonl of the blind690 held-out set (run from this folder).

Expectations follow docs/ as `kb show <ID> --json` reads them (times in seconds as stored).
"""

import json
import re
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(yes, no=()):
    """A pattern needing every product in `yes` (by ID or kind, whole words), and `none` for `no`."""
    kinds = {"LLK6": "lever leg lock", "LAL2": "leg angle lock", "BCK4": "ball head clamp knob",
             "FKN8": "friction control knob"}
    pat = "".join(rf"(?=[\s\S]*\b(?:{p}|{kinds[p]})\b)" for p in yes)
    e = {"pattern": pat}
    if no:
        e["none"] = list(no)
    return e


Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# first_last (6)
q("first_last", "What's the very first thing done when building the LLK6 lever lock?", all=["Fix lock body"])
q("first_last", "Which operation closes out the LAL2 routing?", all=["Check angle stops"])
q("first_last", "On BCK4, which step does the operator start with?", all=["Mount clamp screw"])
q("first_last", "Last op on the friction control knob FKN8?", all=["Final inspection"])
q("first_last", "What do we begin with on the leg angle lock?", all=["Fix hinge block"])
q("first_last", "How does the BCK4 knob assembly end, i.e. what is its final operation?", all=["Thread check"])

# product_tools (5)
q("product_tools", "List every tool needed to assemble LLK6.",
  all=["leg lock fixture", "band spreader", "shim tweezers", "grease dispenser", "arbor press",
       "torque driver", "soft-jaw pliers", "pull-out tester"])
q("product_tools", "What tooling do I have to put at the station for LAL2?",
  all=["hinge fixture", "spring tweezers", "slider pusher", "soft-jaw pliers", "torque driver", "angle gauge"])
q("product_tools", "Which tools does the ball head clamp knob BCK4 call for?",
  all=["bench vise", "washer pick", "staking punch", "deburring tool", "arbor press", "laser marker", "test socket"])
q("product_tools", "FKN8 tools, all of them please",
  all=["knob fixture", "grease dispenser", "washer pick", "torque driver", "torque gauge", "pad printer"])
q("product_tools", "Is a torque driver needed anywhere in the BCK4 build?", yes=False)

# product_parts (4)
q("product_parts", "Give me the full parts list for LLK6 with part numbers.",
  ids=["p16840", "p16841", "p16842", "p16843", "p16844", "p16845", "p16846", "p16847"])
q("product_parts", "Which part numbers go into the leg angle lock LAL2?",
  ids=["p16843", "p16848", "p16849", "p16850", "p16851", "p16852", "p16853"])
q("product_parts", "what parts does BCK4 consume", ids=["p16854", "p16855", "p16856", "p16857"])
q("product_parts", "Bill of materials for the FKN8 knob?", ids=["p16843", "p16846", "p16855", "p16858", "p16859"])

# before_after (7)
q("before_after", "On LLK6, give me everything that has to be done before the pivot pin can be pressed in.",
  all=["Fix lock body", "Fit clamp band", "Insert friction shims", "Grease pivot pin"],
  none=["Set clamping force", "Fit lever pad", "Function test"])
q("before_after", "Once the pivot pin is pressed on the LLK6, what are the next operations?",
  all=["Set clamping force", "Fit lever pad"], none=["Fit clamp band", "Grease pivot pin"])
q("before_after", "In LAL2, which operations depend on the hinge bolt being tightened, directly or further down the line?",
  all=["Screw slider guide", "Check angle stops"],
  none=["Insert spring", "Insert angle stop slider", "Fit release button"])
q("before_after", "What does the LAL2 slider guide step wait for directly?",
  all=["Fit release button", "Tighten hinge bolt"], none=["Check angle stops"])
q("before_after", "For FKN8, list every operation that comes after Screw in spindle.",
  all=["Lock spindle stop", "Set friction", "Print friction scale", "Final inspection"],
  none=["Fix knob housing", "Grease spindle", "Fit thrust washer"])
q("before_after", "On the BCK4 knob, what gets done right before the knob body is pressed on?",
  all=["Deburr knob bore"], none=["Laser mark arrow", "Thread check"])
q("before_after", "Which steps feed straight into the final inspection of FKN8?",
  all=["Set friction", "Print friction scale"])

# times (7), seconds as stored
q("times", "How long does step 6 of LLK6 take?", pattern=r"\b90\b|\b1\.5 min")
q("times", "Total assembly time for the LLK6 lever leg lock?", pattern=r"\b415\b")
q("times", "How many seconds are allowed for snapping the release button on, LAL2?", pattern=r"\b20\b")
q("times", "What's the summed work content of the whole leg angle lock LAL2?", pattern=r"\b295\b")
q("times", "How long is the set friction operation on FKN8?", pattern=r"\b120\b|\b2 min")
q("times", "Add up all the step times on the friction control knob, what do you get?", pattern=r"\b510\b|\b8\.5 min")
q("times", "How much time is planned for greasing the pivot pin on LLK6?", pattern=r"\b15\b")

# counts (6)
q("counts", "How many steps are in the LLK6 routing?", pattern=r"\b8\b|\beight\b")
q("counts", "How many different tools does LAL2 need?", pattern=r"\b6\b|\bsix\b")
q("counts", "Number of operations on BCK4?", pattern=r"\b7\b|\bseven\b")
q("counts", "How many distinct part numbers does FKN8 use?", pattern=r"\b5\b|\bfive\b")
q("counts", "How many friction shims go into one LLK6?", pattern=r"\b2\b|\btwo\b")
q("counts", "In how many FKN8 steps is the torque driver used?", pattern=r"\b2\b|\btwo\b")

# products_using (6)
q("products_using", "Which products use the torque driver?", **prods(["LLK6", "LAL2", "FKN8"], ["BCK4"]))
q("products_using", "Which products consume the PTFE grease p16846?", **prods(["LLK6", "FKN8"], ["LAL2", "BCK4"]))
q("products_using", "What assemblies is the arbor press used on?", **prods(["LLK6", "BCK4"], ["LAL2", "FKN8"]))
q("products_using", "Which products need part p16843?", **prods(["LLK6", "LAL2", "FKN8"], ["BCK4"]))
q("products_using", "The washer pick, which products is it used for?", **prods(["BCK4", "FKN8"], ["LLK6", "LAL2"]))
q("products_using", "Thrust washer p16855 gets fitted in which products?", **prods(["BCK4", "FKN8"], ["LLK6", "LAL2"]))

# loose_step (6)
q("loose_step", "On LLK6, which step is the one where the little rubber pad goes onto the lever?",
  pattern=r"Fit lever pad|step 7")
q("loose_step", "LAL2: what tool do I use for the part where the spring gets dropped into the bore?",
  all=["spring tweezers"])
q("loose_step", "At which step of BCK4 does the arrow get put on the knob face?", pattern=r"Laser mark arrow|step 6")
q("loose_step", "FKN8, the bit where the scale is printed round the rim: how long does it take?",
  pattern=r"\b60\b|\b1 min")
q("loose_step", "For the lever lock, which part goes in when the band is wrapped round the collar?", ids=["p16844"])
q("loose_step", "In LAL2, where do I check that the leg locks at every angle?", pattern=r"Check angle stops|step 7")

# part_ref (5)
q("part_ref", "What is p16845 used for?", all=["friction shim"])
q("part_ref", "How many of p16855 does one BCK4 take?", pattern=r"\b2\b|\btwo\b")
q("part_ref", "Which step of LAL2 installs p16852?", pattern=r"Tighten hinge bolt|step 5")
q("part_ref", "what's p16859", all=["friction spindle"])
q("part_ref", "p16857: what is it and which product is it in?", all=["knob body", "BCK4"])

# refuse (8): the documents do not answer these
q("refuse", "How long does it take to assemble one BCK4?", refuse=True)
q("refuse", "What torque should the LAL2 hinge bolt be tightened to?", refuse=True)
q("refuse", "What's the minimum pull-out force the LLK6 has to pass in the function test?", refuse=True)
q("refuse", "Who supplies the M3 socket screws?", refuse=True)
q("refuse", "What colour is the anodised knob body on BCK4?", refuse=True)
q("refuse", "How long is the laser marking step on the ball head clamp knob?", refuse=True)
q("refuse", "Which grade of PTFE grease does FKN8 specify?", refuse=True)
q("refuse", "What's the first operation on the ZK11 tripod spider?", refuse=True)

if __name__ == "__main__":
    for r in Q:
        if "pattern" in r["expect"]:
            re.compile(r["expect"]["pattern"])
        if r["expect"].get("refuse"):
            assert not re.search(r"\bp\d+\b", r["question"], re.I), r
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for r in Q:
            fh.write(json.dumps(r, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(r["category"] for r in Q)))
