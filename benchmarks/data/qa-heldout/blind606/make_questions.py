"""Write questions.jsonl of the blind606 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` reads them (times in seconds).
Products: RSP4 ram seal pack (Markdown), PRP7 pressure relief plug (xlsx, op codes 10-80),
RSH5 ram rod seal housing (docx, no times), FRP9 fusible relief plug (prose, document order).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def has_all(*products: str) -> str:
    """A pattern that matches when every product ID appears as a whole word."""
    return "(?s)^" + "".join(rf"(?=.*\b{p}\b)" for p in products)


Q = []


def q(category: str, question: str, **expect) -> None:
    Q.append({"category": category, "question": question, "expect": expect})


# ---------------------------------------------------------------- first_last (6)
q("first_last", "Starting a fresh RSP4 seal pack on the bench, what's the very first thing I do?",
  all=["Clamp seal carrier"])
q("first_last", "Once everything else on the PRP7 relief plug is finished, which operation closes it out?",
  all=["Press on tamper cap"])
q("first_last", "I'm rebuilding an RSH5 housing from bare parts. Which operation opens the job?",
  all=["Clamp seal housing"])
q("first_last", "ram rod seal housing - what's the final op before it goes back to the press?",
  all=["Final inspection"])
q("first_last", "last thing done on the FRP9 fusible plug?",
  all=["Pressure test"])
q("first_last", "New operator on the relief plug line asks where PRP7 starts. What do I tell him the first operation is?",
  all=["Load plug body"])

# ---------------------------------------------------------------- product_tools (5)
q("product_tools", "Packing the tool trolley for a full RSP4 seal pack build. Which tools does the routing call for?",
  all=["seal fixture", "O-ring pick", "seal press", "wiper installer", "grease brush", "snap ring pliers",
       "pressure test rig"])
q("product_tools", "List every tool I need at the station to put a PRP7 together, please.",
  all=["plug fixture", "ball tweezers", "spring tongs", "O-ring pick", "torque wrench", "pressure test rig",
       "seal press"])
q("product_tools", "I'm going out to a customer site to re-seal an RSH5 housing. What tooling has to come with me?",
  all=["seal fixture", "seal press", "seal insertion cone", "O-ring pick", "wiper installer", "torque wrench",
       "inspection lamp"])
q("product_tools", "What tools are used across the whole fusible relief plug instruction?",
  all=["bench vise", "bore brush", "seal press", "washer tweezers", "crimping tool", "pressure test rig"])
q("product_tools", "Do I need a torque wrench anywhere in the FRP9 procedure?", yes=False)

# ---------------------------------------------------------------- product_parts (4)
q("product_parts", "Kitting a repair for an RSP4 - give me all the part numbers that go into it.",
  ids=["p15440", "p15441", "p15442", "p15443", "p15444", "p15445"])
q("product_parts", "Which parts make up a PRP7 pressure relief plug?",
  ids=["p15446", "p15447", "p15448", "p15449", "p15450", "p15451", "p15452"])
q("product_parts", "Bill of materials for the RSH5 seal housing, by part number?",
  ids=["p15453", "p15454", "p15442", "p15449", "p15443", "p15455", "p15456"])
q("product_parts", "what parts does the fusible plug FRP9 use?",
  ids=["p15457", "p15458", "p15459"])

# ---------------------------------------------------------------- before_after (8)
q("before_after", "On RSP4, greasing the seal lips waits directly on which operations?",
  all=["Press in U-cup seal", "Install wiper ring"], none=["Fit retaining ring", "Leak test"])
q("before_after", "Can I snap the wiper ring into the RSP4 carrier before the U-cup seal has been pressed in?",
  yes=True)
q("before_after", "After the RSP4 wiper ring is in, what's still left to do downstream of it?",
  all=["Grease seal lips", "Fit retaining ring", "Leak test"],
  none=["Clamp seal carrier", "Fit back-up rings", "Press in U-cup seal"])
q("before_after", "PRP7: cracking pressure is set. What's the very next operation?",
  all=["Tighten lock nut"], none=["Press on tamper cap", "Fit O-ring"])
q("before_after", "Before op 60 on PRP7 can begin, which operations have to be done, counting everything upstream and not just the ones right before it?",
  all=["Load plug body", "Insert valve ball", "Insert relief spring", "Fit O-ring", "Screw in adjusting screw"],
  none=["Tighten lock nut", "Press on tamper cap"])
q("before_after", "With the RSH5 housing clamped, which operations can start straight away?",
  all=["Press guide bushing", "Install static O-rings"], none=["Bolt on flange", "Final inspection"])
q("before_after", "The flange bolting on RSH5 is held up waiting for which two steps?",
  all=["Install static O-rings", "Install wiper ring"], none=["Final inspection"])
q("before_after", "On the FRP9, what's done just before the shell mouth is crimped?",
  all=["Fit sealing washers"], none=["Pressure test"])

# ---------------------------------------------------------------- times (7)
q("times", "How long is the U-cup seal press-in on the RSP4 meant to take?",
  pattern=r"\b90\b|\b1[.,]5\s*min")
q("times", "What's the total assembly time for one RSP4 seal pack, all steps added up?",
  pattern=r"\b390\b|\b6[.,]5\s*min")
q("times", "How many seconds are booked for op 50 on PRP7?",
  pattern=r"\b40\b")
q("times", "If I add up every operation on the PRP7, what cycle time do I get?",
  pattern=r"\b250\b")
q("times", "FRP9 - how long does the pressure test take per the instruction?",
  pattern=r"\b150\b|\b2[.,]5\s*min")
q("times", "Total work content for a fusible relief plug FRP9?",
  pattern=r"\b320\b|5\s*min(ute)?s?\s*(and\s*)?20")
q("times", "On the fusible plug, how much time is given for rolling the shell mouth over the core?",
  pattern=r"\b60\b|\b1\s*min")

# ---------------------------------------------------------------- counts (6)
q("counts", "How many operations are there in the RSH5 assembly instruction?",
  pattern=r"\b7\b|\bseven\b")
q("counts", "How many steps does the PRP7 routing sheet have?",
  pattern=r"\b8\b|\beight\b")
q("counts", "How many different tools does the FRP9 job need?",
  pattern=r"\b6\b|\bsix\b")
q("counts", "How many distinct part numbers go into an RSH5?",
  pattern=r"\b7\b|\bseven\b")
q("counts", "How many cap screws hold the flange on the RSH5?",
  pattern=r"\b4\b|\bfour\b")
q("counts", "Count of different tools on the RSP4 seal pack routing?",
  pattern=r"\b7\b|\bseven\b")

# ---------------------------------------------------------------- products_using (6)
q("products_using", "Our pressure test rig is going out for calibration next week. Which products can't be finished without it?",
  pattern=has_all("RSP4", "PRP7", "FRP9"), none=["RSH5"])
q("products_using", "Which products use the O-ring pick?",
  pattern=has_all("RSP4", "PRP7", "RSH5"), none=["FRP9"])
q("products_using", "We only have one torque wrench on this shift. What products need it?",
  pattern=has_all("PRP7", "RSH5"), none=["RSP4", "FRP9"])
q("products_using", "The U-cup seal is on backorder. Which of our products are affected?",
  pattern=has_all("RSP4", "RSH5"), none=["PRP7", "FRP9"])
q("products_using", "Which products is part p15449 fitted to?",
  pattern=has_all("PRP7", "RSH5"), none=["RSP4", "FRP9"])
q("products_using", "If the seal press goes down, which products stop?",
  pattern=has_all("RSP4", "PRP7", "RSH5", "FRP9"))

# ---------------------------------------------------------------- loose_step (6)
q("loose_step", "On RSP4, which step is the one where the lip seal gets shoved into the carrier bore?",
  all=["Press in U-cup seal"])
q("loose_step", "PRP7 - what's the operation called where you dial in the opening pressure on the rig?",
  all=["Set cracking pressure"])
q("loose_step", "Which PRP7 operation is where the little steel ball drops onto the seat?",
  all=["Insert valve ball"])
q("loose_step", "On the RSH5, which step is the one with the four screws going in?",
  all=["Bolt on flange"])
q("loose_step", "RSH5: what's the step where you fold the seal and let it pop open in its groove?",
  all=["Fit rod seal"])
q("loose_step", "Which FRP9 step is the solvent wash of the bore?",
  all=["Degrease bore"])

# ---------------------------------------------------------------- part_ref (5)
q("part_ref", "What is p15448 on the PRP7?",
  all=["relief spring"])
q("part_ref", "How many of p15441 go into one RSP4?",
  pattern=r"\b2\b|\btwo\b")
q("part_ref", "what's p15456 and how many of them per housing?",
  all=["cap screw"], pattern=r"\b4\b|\bfour\b")
q("part_ref", "At which step of the FRP9 is p15459 put on?",
  all=["Fit sealing washers"])
q("part_ref", "What's part p15444 used for on the seal pack?",
  all=["grease"])

# ---------------------------------------------------------------- refuse (8)
q("refuse", "What's the total assembly time for the RSH5 seal housing?", refuse=True)
q("refuse", "To what torque do the cap screws on the RSH5 flange get tightened?", refuse=True)
q("refuse", "Who supplies the copper sealing washers for the fusible plug?", refuse=True)
q("refuse", "At what temperature does the fusible core in the FRP9 melt?", refuse=True)
q("refuse", "How long should fitting the static O-rings on the RSH5 take?", refuse=True)
q("refuse", "Which grade of hydraulic grease is specified for the RSP4 seal lips?", refuse=True)
q("refuse", "How many RSP4 seal packs does the cell build per shift?", refuse=True)
q("refuse", "What's the first operation on the HRV6 hydraulic relief valve?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(r["category"] for r in Q)))
