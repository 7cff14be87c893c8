"""Write questions.jsonl of the blind613 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` reads them (times in seconds).
Products: BLP26 compound limb pocket, DAR6 drop-away arrow rest, CRS5 containment arrow rest (no
times), RLP7 recurve limb pocket (document order).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

# whole-word product patterns, ID or kind
P = {
    "BLP26": r"\b(BLP26|compound limb pocket)\b",
    "RLP7": r"\b(RLP7|recurve limb pocket)\b",
    "DAR6": r"\b(DAR6|drop-away arrow rest)\b",
    "CRS5": r"\b(CRS5|containment arrow rest)\b",
}
NOT = {"BLP26": ["BLP26", "compound"], "RLP7": ["RLP7", "recurve"],
       "DAR6": ["DAR6", "drop-away"], "CRS5": ["CRS5", "containment"]}


def using(*products):
    pat = "(?s)" + "".join(f"(?=.*{P[p]})" for p in products)
    none = [w for p in P if p not in products for w in NOT[p]]
    return {"pattern": pat, "none": none}


def both(*pats):
    return "(?s)" + "".join(f"(?=.*({p}))" for p in pats)


Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# first_last (6)
q("first_last", "what's the first thing we do on a BLP26?", all=["Clamp pocket housing"])
q("first_last", "DAR6 - which op is the last one?", all=["Drop test"])
q("first_last", "How does the CRS5 start, and what's the final step?", all=["Clamp rest frame", "Visual inspection"])
q("first_last", "what do we finish the recurve limb pocket with", all=["Check limb alignment"])
q("first_last", "Opening operation on the drop-away arrow rest?", all=["Load rest body"])
q("first_last", "last step on blp26 before it leaves the bench?", all=["Alignment check"],
  none=["Check limb alignment"])

# product_tools (5)
q("product_tools", "Which tools do I need for the whole BLP26 build?",
  all=["pocket fixture", "arbor press", "rubber mallet", "torque driver", "torque wrench",
       "laser marker", "alignment gauge"])
q("product_tools", "tool list for DAR6 please",
  all=["assembly nest", "arbor press", "spring hook", "hex driver", "pad roller", "torque driver",
       "crimping pliers", "drop test rig"], none=["torque wrench"])
q("product_tools", "what tools go into making a CRS5",
  all=["assembly nest", "ring press", "hex driver", "snap fixture", "torque driver", "inspection lamp"],
  none=["torque wrench", "arbor press"])
q("product_tools", "How many different tools does RLP7 take and which ones?",
  all=["pocket fixture", "arbor press", "rubber mallet", "torque wrench", "alignment gauge"],
  none=["torque driver", "laser marker"], pattern=r"\b(5|five)\b")
q("product_tools", "what tooling has to be at the station for the compound limb pocket?",
  all=["pocket fixture", "arbor press", "rubber mallet", "torque driver", "torque wrench",
       "laser marker", "alignment gauge"])

# product_parts (4)
q("product_parts", "All the parts that go into BLP26?",
  ids=["p15561", "p15562", "p15563", "p15564", "p15560", "p15565", "p15566"])
q("product_parts", "parts list for the DAR6 rest",
  ids=["p15570", "p15571", "p15572", "p15573", "p15574", "p15575", "p15576", "p15560"])
q("product_parts", "Which part numbers do I have to kit for one CRS5?",
  ids=["p15567", "p15568", "p15569", "p15577", "p15575", "p15560"])
q("product_parts", "what parts does the recurve limb pocket use",
  ids=["p15578", "p15562", "p15563", "p15579", "p15566"])

# before_after (7)
q("before_after", "on BLP26 which steps come directly before fitting the side plates?",
  all=["Press pivot bushing", "Seat limb pads"],
  none=["Install pivot bolt", "Laser mark serial", "Alignment check"])
q("before_after", "DAR6: everything that has to be done before the cord gets crimped?",
  all=["Load rest body", "Press launcher shaft", "Wind torsion spring", "Mount launcher arm",
       "Stick felt pad", "Fit mounting bracket"], none=["Drop test"])
q("before_after", "What comes after pressing the pivot bushing on RLP7?",
  all=["Fit limb pads"], none=["Clamp riser pocket"])
q("before_after", "Can I snap the retaining cap on the CRS5 before the bristle ring is in?", yes=False)
q("before_after", "once the launcher arm is mounted on the DAR6 what's the next op",
  all=["Stick felt pad"], none=["Wind torsion spring", "Fit mounting bracket", "Load rest body",
                                "Press launcher shaft"])
q("before_after", "does the laser marking on BLP26 have to wait for the pivot bolt?", yes=False)
q("before_after", "CRS5 - what all needs finishing before the bracket gets mounted?",
  all=["Clamp rest frame", "Insert bristle ring", "Fit windage screws", "Snap retaining cap"],
  none=["Visual inspection"])

# times (7)
q("times", "how long is step 4 on BLP26?", pattern=r"\b90\b|\b1\.5 ?min")
q("times", "Total build time for one BLP26?", pattern=r"\b410\b")
q("times", "DAR6, how long does crimping the activation cord take", pattern=r"\b50\b")
q("times", "what's the total time on the drop-away arrow rest", pattern=r"\b295\b")
q("times", "How much time for putting the limb bolt in on the RLP7?", pattern=r"\b60\b|\b1 ?min")
q("times", "total time for RLP7 and how long is its alignment check?",
  pattern=both(r"\b245\b", r"\b90\b|\b1\.5 ?min"))
q("times", "time for the alignment check on BLP26?", pattern=r"\b120\b|\b2 ?min")

# counts (6)
q("counts", "How many steps are there in DAR6?", pattern=r"\b(8|eight)\b")
q("counts", "how many different part numbers does CRS5 use", pattern=r"\b(6|six)\b")
q("counts", "Number of tools on the BLP26?", pattern=r"\b(7|seven)\b")
q("counts", "how many of the M4 button head screws go into a BLP26?", pattern=r"\b(4|four)\b")
q("counts", "RLP7 has how many steps", pattern=r"\b(5|five)\b")
q("counts", "How many limb pads per recurve limb pocket?", pattern=r"\b(2|two)\b")

# products_using (6)
q("products_using", "which products use the arbor press?", **using("BLP26", "RLP7", "DAR6"))
q("products_using", "Where do we need the torque driver - which builds?", **using("BLP26", "DAR6", "CRS5"))
q("products_using", "what products is the hex driver used on", **using("DAR6", "CRS5"))
q("products_using", "Which products take p15563?", **using("BLP26", "RLP7"))
q("products_using", "the mounting bracket goes into which products?", **using("DAR6", "CRS5"))
q("products_using", "which of our products need a torque wrench", **using("BLP26", "RLP7"))

# loose_step (6)
q("loose_step", "on DAR6, what tool for the bit where the spring goes over the shaft?",
  all=["spring hook"])
q("loose_step", "BLP26 - what do we use to put the serial number on?", all=["laser marker"])
q("loose_step", "CRS5, where the bristles get pushed into the frame, what part goes in there?",
  ids=["p15568"])
q("loose_step", "which tool when the bolt gets thread locker and is screwed into the bushing on RLP7?",
  all=["torque wrench"], none=["torque driver"])
q("loose_step", "how long does sticking on the felt take for the DAR6", pattern=r"\b20\b")
q("loose_step", "BLP26 the step where the bushing gets pressed in - what comes right after it?",
  all=["Fit side plates"], none=["Seat limb pads", "Clamp pocket housing"])

# part_ref (5)
q("part_ref", "what is p15572 for?", all=["torsion spring"])
q("part_ref", "how many p15560 in one DAR6", pattern=r"\b(2|two)\b")
q("part_ref", "p15579 - which product and which step is it used in?", all=["RLP7"],
  pattern=r"Install limb bolt|step 4")
q("part_ref", "What's p15564 and how many of them go on a BLP26?", all=["side plate"],
  pattern=r"\b(2|two)\b")
q("part_ref", "which step uses part p15577", all=["Snap retaining cap"])

# refuse (8): nothing in the documents answers these
q("refuse", "How long does it take to build one CRS5?", refuse=True)
q("refuse", "what torque do we set for the pivot bolt on BLP26?", refuse=True)
q("refuse", "Who supplies the bristle rings for the containment rest?", refuse=True)
q("refuse", "what draw weight are the BLP26 pockets rated for", refuse=True)
q("refuse", "how long is the windage screw step on CRS5?", refuse=True)
q("refuse", "First step on the peep sight PS9?", refuse=True)
q("refuse", "What colour is the felt pad on the DAR6?", refuse=True)
q("refuse", "which thread locker grade goes on the RLP7 limb bolt", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(r["category"] for r in Q)))
