"""Write questions.jsonl of the blind382 held-out set (run from this folder).

    python make_questions.py

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*ids):
    """A pattern that holds when every product ID appears as a whole word."""
    return "".join(rf"(?=[\s\S]*\b{i}\b)" for i in ids)


Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# ---- first_last (6)
q("first_last", "What's the very first job on a BKR4 bunk roller?", all=["Deburr"])
q("first_last", "Starting a new WST2 winch stand, which step do I kick off with?", all=["Position stand tube"])
q("first_last", "what's the last thing the wobble roller WBR5 goes through before it's done", all=["Rock test"])
q("first_last", "Which step closes out the winch stand build?", all=["Function check"])
q("first_last", "New guy on the pedestal cell asks where to begin on a WPD6. What do I tell him?", all=["Clamp base plate"])
q("first_last", "Final operation on the winch pedestal?", all=["Load test"])

# ---- product_tools (5)
q("product_tools", "I'm kitting the BKR4 bench for tomorrow. Which tools have to be there?",
  all=["deburring tool", "bearing press", "grease gun", "alignment mandrel", "assembly fixture", "torque wrench", "feeler gauge"])
q("product_tools", "List all the tools used on the wobble roller, start to finish.",
  all=["pivot fixture", "bearing press", "rubber mallet", "axle jig", "grease gun", "torque wrench", "test stand"])
q("product_tools", "what tools does the WST2 stand need",
  all=["stand jig", "torque wrench", "socket wrench", "rubber mallet"])
q("product_tools", "We're setting up a second winch pedestal cell - what tooling do I have to order for it?",
  all=["assembly fixture", "torque wrench", "rubber mallet", "socket wrench", "strap guide", "load tester"])
q("product_tools", "One operator builds both the bunk roller BKR4 and the winch stand WST2. Which tools does she need at her station altogether?",
  all=["deburring tool", "bearing press", "grease gun", "alignment mandrel", "assembly fixture", "torque wrench",
       "feeler gauge", "stand jig", "socket wrench", "rubber mallet"])

# ---- product_parts (4)
q("product_parts", "Give me the full parts list for the BKR4 bunk roller.",
  ids=["p11720", "p11721", "p11722", "p11723", "p11724", "p11725"])
q("product_parts", "Which part numbers do I need to pick for one wobble roller?",
  ids=["p11720", "p11726", "p11727", "p11728", "p11729", "p11731", "p11732"])
q("product_parts", "what parts go into a WST2",
  ids=["p11730", "p11733", "p11734", "p11735", "p11736", "p11737"])
q("product_parts", "Stores wants the bill of materials for the winch pedestal. What parts are in it?",
  ids=["p11725", "p11730", "p11736", "p11738", "p11739"])

# ---- before_after (7)
q("before_after", "On BKR4, which steps feed straight into sliding the roller onto the shaft?",
  all=["Press shaft bushings", "Grease shaft"], none=["Seat shaft", "Tighten lock nuts", "Spin check"])
q("before_after", "Shaft's greased on the bunk roller. What comes next?",
  all=["Slide roller"], none=["Tighten lock nuts", "Spin check"])
q("before_after", "Can op 60 on the wobble roller be started while the pivot bolt isn't in yet?", yes=False)
q("before_after", "Everything that has to be finished before the end caps go on a WBR5?",
  all=["Set wobble arm", "Press pivot bushing", "Insert pivot bolt", "Mount rollers on axle", "Grease axle", "Fit axle to arm"],
  none=["Rock test"])
q("before_after", "Does greasing the axle on WBR5 have to wait for the pivot bushing to be pressed?", yes=False)
q("before_after", "winch stand: what's done right before the winch gets bolted on?",
  all=["Install bow roller"], none=["Function check"])
q("before_after", "On the pedestal, what has to be completed, all the way back, before we can clamp it to the tongue?",
  all=["Clamp base plate", "Bolt post to base plate", "Fit U-bolts", "Mount winch", "Wind strap"], none=["Load test"])

# ---- times (7)
q("times", "How long is the step where the shaft gets seated in the bracket on BKR4?", pattern=r"\b90\b|1\.5 ?min|one and a half min")
q("times", "If one person builds a bunk roller alone, what do all the step times add up to?", pattern=r"\b425\b|\b7 ?min\w*,? (and )?5 ?s|\b7:05\b")
q("times", "What's the time on op 40 of the wobble roller?", pattern=r"\b60\b|\b1 ?min|one minute")
q("times", "how many seconds does greasing the wobble roller axle take", pattern=r"\b15\b")
q("times", "Add up all the WBR5 step times for me - what's the total?", pattern=r"\b270\b|4\.5 ?min|\b4 ?min\w*,? (and )?30 ?s")
q("times", "Bolting the winch down on the WST2 stand seems slow. What's the standard time for that step?",
  pattern=r"\b120\b|\b2 ?min|two minutes")
q("times", "What's the work content of a whole winch stand?", pattern=r"\b415\b|\b6 ?min\w*,? (and )?55 ?s|\b6:55\b")

# ---- counts (6)
q("counts", "How many steps are on the BKR4 routing?", pattern=r"\b(7|seven)\b")
q("counts", "How many operations does the wobble roller have?", pattern=r"\b(8|eight)\b")
q("counts", "How many steps in the WPD6 instruction?", pattern=r"\b(7|seven)\b")
q("counts", "How many different tools does the winch stand use?", pattern=r"\b(4|four)\b")
q("counts", "How many distinct tools are needed for the winch pedestal?", pattern=r"\b(6|six)\b")
q("counts", "How many different part numbers go into a WBR5?", pattern=r"\b(7|seven)\b")

# ---- products_using (6)
q("products_using", "Our torque wrench is going out for calibration. Which products does that hit?",
  pattern=both("BKR4", "WBR5", "WST2", "WPD6"))
q("products_using", "Which products use the grease gun?", pattern=both("BKR4", "WBR5"), none=["WST2", "WPD6"])
q("products_using", "The rubber mallet's handle broke. Which builds need one?",
  pattern=both("WBR5", "WST2", "WPD6"), none=["BKR4"])
q("products_using", "which products is the socket wrench used on", pattern=both("WST2", "WPD6"), none=["BKR4", "WBR5"])
q("products_using", "We're short of the M10 lock nuts p11720. Which products are affected?",
  pattern=both("BKR4", "WBR5"), none=["WST2", "WPD6"])
q("products_using", "Where are the U-bolts p11730 used?", pattern=both("WST2", "WPD6"), none=["BKR4", "WBR5"])

# ---- loose_step (6)
q("loose_step", "On the bunk roller, which step is the one where the nylon bits get pushed into the roller?",
  all=["Press shaft bushings"])
q("loose_step", "What do they use to knock the pivot bolt through on the wobble roller?", all=["rubber mallet"])
q("loose_step", "The step on WST2 where the little roller goes on the bow stop - what's it called and how long is it?",
  all=["Install bow roller"], pattern=r"\b25\b")
q("loose_step", "When the strap gets wound onto the drum on the pedestal, which tool is that?", all=["strap guide"])
q("loose_step", "Which BKR4 step checks the end play, and with what?", all=["Spin check", "feeler gauge"])
q("loose_step", "The step where the axle gets bolted into the arm ends on WBR5 - which parts go in there?",
  ids=["p11720"], all=["lock nut"])

# ---- part_ref (5)
q("part_ref", "What is p11724 for?", all=["bunk bracket"])
q("part_ref", "How many p11730 does one WPD6 take?", pattern=r"\b(4|four)\b")
q("part_ref", "what's p11739 and where does it go", all=["pedestal post"])
q("part_ref", "How many of p11725 go on a BKR4?", pattern=r"\b(2|two)\b")
q("part_ref", "Got a bin labelled p11737 with no description. What is it?", all=["bow roller"])

# ---- refuse (8)
q("refuse", "What torque do the lock nuts on the bunk roller get tightened to?", refuse=True)
q("refuse", "How long does the load test on the winch pedestal take?", refuse=True)
q("refuse", "Who supplies the rubber rollers for the wobble roller?", refuse=True)
q("refuse", "What boat weight is the WST2 winch stand rated for?", refuse=True)
q("refuse", "How many steps does the TJR3 tongue jack roller have?", refuse=True)
q("refuse", "What's the allowed end play on the bunk roller spin check?", refuse=True)
q("refuse", "How long is the strap that gets wound onto the pedestal winch?", refuse=True)
q("refuse", "What's the scrap rate at the wobble roller rock test?", refuse=True)


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(r["category"] for r in Q)))
