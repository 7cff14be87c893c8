"""Write questions.jsonl of the blind469 held-out set (run from this folder).

Every expectation follows the committed documents in docs/ and what `kb show <ID> --json` prints for them
(times in seconds as stored). Product patterns are whole-word and accept the ID or the distinctive kind word.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

KSB3 = r"\b(KSB3|cantilever)\b"
TWA5 = r"\b(TWA5|toggle)\b"
FSB6 = r"\b(FSB6|folding)\b"
SLA2 = r"\b(SLA2|sleeve anchor)\b"
NOT = {
    "KSB3": ["KSB3", "cantilever"],
    "TWA5": ["TWA5", "toggle"],
    "FSB6": ["FSB6", "folding"],
    "SLA2": ["SLA2", "sleeve anchor"],
}


def products(*pats: str) -> str:
    return "(?s)" + "".join(f"(?=.*{p})" for p in pats)


def others(*ids: str) -> list[str]:
    return [w for p, words in NOT.items() if p not in ids for w in words]


Q = []


def q(category: str, question: str, **expect) -> None:
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (6)
q("first_last", "what is first thing to do on KSB3?", all=["Clamp bracket arm"])
q("first_last", "toggle anchor TWA5, which step is finish it?", all=["Bag anchor"])
q("first_last", "FSB6 we start with what operation", all=["Clamp long leg"])
q("first_last", "what is the last job for folding bracket FSB6", all=["Fold test"])
q("first_last", "SLA2 beginning step please", all=["Load anchor bolt"])
q("first_last", "In SLA2 what we do at the very end?", all=["Visual inspection"])

# product_tools (5)
q("product_tools", "which tools I need for KSB3?",
  all=["bracket fixture", "rivet nut tool", "rubber mallet", "torque driver", "hand roller", "load test rig"],
  none=["grease gun", "spring hook", "pull tester"])
q("product_tools", "give me all tool of the toggle wall anchor TWA5",
  all=["assembly nest", "pin press", "crimping pliers", "torque driver", "pull tester", "bag sealer"],
  none=["rubber mallet", "nut runner"])
q("product_tools", "FSB6 tool list, every one",
  all=["bracket fixture", "rivet press", "spring hook", "rubber mallet", "torque driver", "grease gun",
       "hand roller", "load test rig"],
  none=["rivet nut tool", "pull tester"])
q("product_tools", "what tools is used for build the sleeve anchor SLA2",
  all=["holding jig", "sleeve press", "nut runner", "laser marker", "inspection camera"],
  none=["torque driver", "pin press"])
q("product_tools", "for making one KSB3 bracket, which equipments we must prepare at station?",
  all=["bracket fixture", "rivet nut tool", "rubber mallet", "torque driver", "hand roller", "load test rig"],
  none=["rivet press", "bag sealer"])

# product_parts (4)
q("product_parts", "what parts go in KSB3, all of them with number",
  ids=["p13160", "p13161", "p13162", "p13163", "p13165", "p13166"])
q("product_parts", "TWA5 parts list?", ids=["p13167", "p13168", "p13169", "p13170", "p13171", "p13172"])
q("product_parts", "which parts needed to assemble the FSB6 folding bracket",
  ids=["p13173", "p13174", "p13175", "p13176", "p13177", "p13163", "p13165"])
q("product_parts", "SLA2 is made from what parts?", ids=["p13178", "p13179", "p13172", "p13164"])

# before_after (7)
q("before_after", "KSB3, what step come right after Insert gusset plate?",
  all=["Screw gusset plate"], none=["Press rivet nuts", "Apply anti-slip pad"])
q("before_after", "everything that has to be done before mount wall plate on KSB3, also the earlier ones?",
  all=["Clamp bracket arm", "Press rivet nuts", "Insert gusset plate", "Screw gusset plate", "Apply anti-slip pad"],
  none=["Load test"])
q("before_after", "on TWA5 what must be ready direct before op 50 screw in machine bolt?",
  all=["Insert pivot pin", "Fit cap collar"], none=["Pull test", "Bag anchor"])
q("before_after", "twa5 after pull test, what next?", all=["Bag anchor"], none=["Load toggle channel", "Insert pivot pin"])
q("before_after", "Can I do the Grease hinge before Screw lever stop in FSB6?", yes=False)
q("before_after", "in FSB6 which steps depend on Rivet hinge, direct or later?",
  all=["Hook lock spring", "Insert release lever", "Screw lever stop", "Grease hinge", "Apply anti-slip pad",
       "Fold test"],
  none=["Clamp long leg"])
q("before_after", "SLA2: what is done just before the laser marking", all=["Run on hex nut"],
  none=["Fit washer", "Visual inspection"])

# times (7)
q("times", "how long take step 4 of KSB3?", pattern=r"\b120\b|\b2(\.0)?\s*min")
q("times", "KSB3 total time of all step?", pattern=r"\b420\b|\b7(\.0)?\s*min")
q("times", "time for pressing the rivet nuts on ksb3", pattern=r"\b90\b|\b1\.5\s*min")
q("times", "TWA5 op 30 how many second?", pattern=r"\b18\b")
q("times", "how much time the whole TWA5 anchor take", pattern=r"\b98\b")
q("times", "sleeve anchor SLA2, the nut screwing on bolt is how long", pattern=r"\b7(\.0)?\s*(s\b|sec)")
q("times", "SLA2 sum of time for all operation?", pattern=r"\b48\b")

# counts (6)
q("counts", "how many steps KSB3 have", pattern=r"\b(7|seven)\b")
q("counts", "number of operation in FSB6?", pattern=r"\b(8|eight)\b")
q("counts", "SLA2 how much steps total", pattern=r"\b(6|six)\b")
q("counts", "how many different part the TWA5 use?", pattern=r"\b(6|six)\b")
q("counts", "how many tools the folding shelf bracket FSB6 need", pattern=r"\b(8|eight)\b")
q("counts", "count of different tools for KSB3?", pattern=r"\b(6|six)\b")

# products_using (6)
q("products_using", "which products use the torque driver?", pattern=products(KSB3, TWA5, FSB6), none=others("KSB3", "TWA5", "FSB6"))
q("products_using", "p13163 is used in what product?", pattern=products(KSB3, FSB6), none=others("KSB3", "FSB6"))
q("products_using", "the washer p13172, which products need it", pattern=products(TWA5, SLA2), none=others("TWA5", "SLA2"))
q("products_using", "rubber mallet is needed for which product", pattern=products(KSB3, FSB6), none=others("KSB3", "FSB6"))
q("products_using", "who use the nut runner, what product?", pattern=products(SLA2), none=others("SLA2"))
q("products_using", "load test rig, in which products we need it?", pattern=products(KSB3, FSB6), none=others("KSB3", "FSB6"))

# loose_step (6)
q("loose_step", "in ksb3 the part where you hang weight on the arm, which step is that?", all=["Load test"])
q("loose_step", "KSB3 when the nuts get pressed into the holes, what tool for it?", all=["rivet nut tool"])
q("loose_step", "twa5 the step where bolt is pulled with 500 N, what tool we use", all=["pull tester"])
q("loose_step", "which tool for hooking the spring between the legs on FSB6?", all=["spring hook"])
q("loose_step", "SLA2 the step where the size get written on the sleeve, what is it called", all=["Laser marking"])
q("loose_step", "for TWA5, the bit where collar slide over the straps, which part?", ids=["p13170"])

# part_ref (5)
q("part_ref", "what is p13177 for?", all=["release lever"])
q("part_ref", "how many p13169 we need", pattern=r"\b(2|two)\b")
q("part_ref", "p13179 goes in which step?", all=["Fit expansion sleeve"])
q("part_ref", "p13161, how many pieces for one bracket?", pattern=r"\b(2|two)\b")
q("part_ref", "part p13166 what is it", all=["wall plate"])

# refuse (8): the documents hold no answer; no part ID in the question
q("refuse", "what torque value for the hex screws on KSB3?", refuse=True)
q("refuse", "how much cost one toggle wall anchor TWA5?", refuse=True)
q("refuse", "who is supplier of the expansion sleeve in SLA2", refuse=True)
q("refuse", "which type of grease we put on hinge in FSB6?", refuse=True)
q("refuse", "how long take the fold test on FSB6?", refuse=True)
q("refuse", "how many steps has the product WSB9?", refuse=True)
q("refuse", "what color is the anti-slip pad on KSB3", refuse=True)
q("refuse", "laser marker on SLA2 run with how many watt?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for row in Q:
            f.write(json.dumps(row, ensure_ascii=False) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(r["category"] for r in Q)))
