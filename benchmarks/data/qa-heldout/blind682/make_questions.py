"""Write questions.jsonl of the blind682 held-out set (run from this folder).

Every expectation follows the documents in docs/ as `kb show <ID> --json` prints them
(times in seconds as stored; AVW6's steps carry op codes 10-70, its positions 1-7).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*ids: str) -> str:
    """A whole-word pattern that needs every product ID, anywhere in a multi-line answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# ---- first_last (6)
q("first_last", "What's the opening operation on the RFM7 mirror mount?", all=["Clamp mount body"])
q("first_last", "PMK2 - which job closes out the instruction?", all=["Torque audit"])
q("first_last", "Where does an AVW6 start, first op?", all=["Insert damper core"])
q("first_last", "what's the last thing done on the AVW6 end weight", all=["Balance check"])
q("first_last", "XBW3 bar-end weight: what do the operators do first?", all=["Load weight shell"])
q("first_last", "Final step for the expanding bar-end weight?", all=["Laser mark lot code"])

# ---- product_tools (5)
q("product_tools", "List every tool I need at the bench to build RFM7.",
  all=["mount fixture", "spring tweezers", "hand reamer", "grease brush", "torque driver", "fold test gauge"])
q("product_tools", "Which tools does the PMK2 perch mirror mount call for?",
  all=["perch fixture", "insert driver", "liner roller", "torque driver", "torque wrench"])
q("product_tools", "Tooling for AVW6, the whole lot please",
  all=["damper press", "arbor press", "adhesive dispenser", "cap fixture", "torque driver", "laser marker",
       "balance arbor"],
  none=["vee block", "sleeve mandrel"])
q("product_tools", "give me the tool list for XBW3",
  all=["vee block", "grease brush", "sleeve mandrel", "adhesive dispenser", "torque driver", "arbor press",
       "laser marker"],
  none=["balance arbor", "damper press", "cap fixture"])
q("product_tools", "What tools does the ratchet fold mirror mount use, all of them?",
  all=["mount fixture", "spring tweezers", "hand reamer", "grease brush", "torque driver", "fold test gauge"])

# ---- product_parts (4)
q("product_parts", "Which parts go into an RFM7?",
  ids=["p16720", "p16721", "p16722", "p16723", "p16725", "p16726"])
q("product_parts", "Full parts list for the PMK2 please",
  ids=["p16720", "p16727", "p16728", "p16729", "p16730", "p16731", "p16732"])
q("product_parts", "What parts do I have to kit for the anti-vibration end weight?",
  ids=["p16732", "p16733", "p16734", "p16735", "p16736", "p16737"])
q("product_parts", "parts for one XBW3?",
  ids=["p16724", "p16725", "p16732", "p16736", "p16737", "p16738", "p16739"])

# ---- before_after (7)
q("before_after", "On RFM7, which steps come immediately before the pivot screw is tightened?",
  all=["Fit detent plate", "Grease pivot"], none=["Insert ratchet spring", "Ream pivot bore", "Fold check"])
q("before_after", "RFM7: once the pivot bore is reamed, what's next?",
  all=["Grease pivot"], none=["Insert ratchet spring", "Fit detent plate", "Fold check"])
q("before_after", "PMK2 - everything that has to be done, all the way back, before Screw mirror adapter can start?",
  all=["Load perch clamp", "Drive thread insert", "Lay rubber liner", "Close clamp cap"], none=["Torque audit"])
q("before_after", "Does Drive thread insert on the PMK2 have to wait for Lay rubber liner?", yes=False)
q("before_after", "AVW6 op 50, what is it waiting on directly?",
  all=["Dose thread locker", "Fit end cap"], none=["Laser mark", "Balance check", "Insert damper core"])
q("before_after", "What's still left to do on AVW6 after the centre bolt is screwed in?",
  all=["Laser mark", "Balance check"], none=["Fit end cap", "Dose thread locker", "Press inner weight"])
q("before_after", "XBW3: what comes right after the expander sleeve goes on?",
  all=["Apply thread locker"], none=["Grease cone nut", "Snap end cap"])

# ---- times (7)
q("times", "How long does the greasing take on RFM7?", pattern=r"\b20\b")
q("times", "Total time to put one RFM7 together?", pattern=r"\b310\b|\b5\s*min(utes?)?\s*(and\s*)?10\b")
q("times", "time for op 20 on the AVW6?", pattern=r"\b60\b|\b1\s*min")
q("times", "What's the whole work content of an AVW6 in seconds?", pattern=r"\b330\b")
q("times", "XBW3, how long is the laser marking?", pattern=r"\b30\b|\b0\.5\s*min|half a minute")
q("times", "Step 5 on the XBW3 takes how many seconds?", pattern=r"\b60\b")
q("times", "How long does a complete XBW3 take?", pattern=r"\b195\b|\b3\s*min(utes?)?\s*(and\s*)?15\b")

# ---- counts (6)
q("counts", "How many steps in the RFM7 routing?", pattern=r"\b7\b|\bseven\b")
q("counts", "How many operations has the PMK2 got?", pattern=r"\b6\b|\bsix\b")
q("counts", "How many different tools does AVW6 need?", pattern=r"\b7\b|\bseven\b")
q("counts", "number of distinct part numbers on XBW3?", pattern=r"\b7\b|\bseven\b")
q("counts", "RFM7 - how many tools is that in total?", pattern=r"\b6\b|\bsix\b")
q("counts", "On PMK2, how many of the steps use the torque wrench?", pattern=r"\b2\b|\btwo\b")

# ---- products_using (6)
q("products_using", "Which products use the grease brush?", pattern=prods("RFM7", "XBW3"), none=["PMK2", "AVW6"])
q("products_using", "the arbor press - which of our builds need it?", pattern=prods("AVW6", "XBW3"),
  none=["RFM7", "PMK2"])
q("products_using", "Which products need a torque driver?", pattern=prods("RFM7", "PMK2", "AVW6", "XBW3"))
q("products_using", "What products take p16732?", pattern=prods("PMK2", "AVW6", "XBW3"), none=["RFM7"])
q("products_using", "p16720 is used on which products?", pattern=prods("RFM7", "PMK2"), none=["AVW6", "XBW3"])
q("products_using", "Where does the end cap p16737 get fitted - which products?", pattern=prods("AVW6", "XBW3"),
  none=["RFM7", "PMK2"])

# ---- loose_step (6)
q("loose_step", "RFM7: for the bit where the stalk eye is sized and the chips blown out, what tool?",
  all=["hand reamer"])
q("loose_step", "When the rubber goes into the clamp bore on PMK2, which part number is that?", ids=["p16729"])
q("loose_step", "AVW6 - what do we shove the rubber core into the body with?", all=["damper press"])
q("loose_step", "Which step on XBW3 is the one where the cap clicks into the shell face?", all=["Snap end cap"])
q("loose_step", "PMK2, what tool for the click-wrench check at the end?", all=["torque wrench"])
q("loose_step", "On RFM7, what part goes in when the toothed plate is laid over the spring?", ids=["p16723"])

# ---- part_ref (5)
q("part_ref", "What is p16739?", all=["expander sleeve"])
q("part_ref", "How many p16720 go into one PMK2?", pattern=r"\b2\b|\btwo\b")
q("part_ref", "Which step uses p16735?", all=["Press inner weight"])
q("part_ref", "p16724 - what is that part?", all=["cone nut"])
q("part_ref", "In which XBW3 step does p16725 get used?", all=["Grease cone nut"])

# ---- refuse (8)
q("refuse", "How long does closing the clamp cap take on the PMK2?", refuse=True)
q("refuse", "What's the total assembly time of a PMK2?", refuse=True)
q("refuse", "What torque is the RFM7 pivot screw tightened to?", refuse=True)
q("refuse", "How heavy is the AVW6 weight body?", refuse=True)
q("refuse", "Who supplies the rubber expander sleeve for XBW3?", refuse=True)
q("refuse", "What is step 9 of RFM7?", refuse=True)
q("refuse", "First operation on the bar-end slider BES4?", refuse=True)
q("refuse", "How long does op 80 on AVW6 take?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(r["category"] for r in Q)))
