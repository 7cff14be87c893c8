"""Write questions.jsonl of the blind692 held-out set (run from this folder).

Expectations follow docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
Products are matched by a whole-word ID or their kind; two-product answers need both.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

P = {
    "SDL4": r"(\bSDL4\b|tremolo saddle)",
    "RSD2": r"(\bRSD2\b|locking roller saddle)",
    "JPL7": r"(\bJPL7\b|output jack plate)",
    "JPX9": r"(\bJPX9\b|football jack plate)",
}


def both(a: str, b: str) -> str:
    return rf"^(?=[\s\S]*{P[a]})(?=[\s\S]*{P[b]})"


SADDLES_NOT = ["JPL7", "JPX9", "jack plate"]
JACKS_NOT = ["SDL4", "RSD2", "saddle set", "roller saddle"]

Q = []


def q(category: str, question: str, **expect) -> None:
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (6)
q("first_last", "What's the very first thing done on the SDL4 saddle set?", all=["Deburr saddle blanks"])
q("first_last", "SDL4 - which operation closes out the routing?", all=["Check saddle radius"])
q("first_last", "Where does assembly of the JPL7 jack plate start?", all=["Clean plate"])
q("first_last", "last op on jpl7?", all=["Add plate screws"])
q("first_last", "Which operation opens the RSD2 roller saddle instruction?", all=["Clamp saddle body"])
q("first_last", "What is the final operation before a JPX9 football plate is done?", all=["Bag plate"])

# product_tools (5)
q("product_tools", "List every tool the tremolo saddle set SDL4 needs.",
  all=["deburring wheel", "slotting file", "M3 tap", "hex driver", "hex key", "radius gauge"])
q("product_tools", "For costing the JPL7 station: which tools have to be on the bench?",
  all=["cleaning station", "jack wrench", "soldering iron", "multimeter", "Phillips"])
q("product_tools", "what tooling goes into building one RSD2",
  all=["saddle fixture", "arbor press", "roller tweezers", "hex driver", "hex key", "dial indicator"])
q("product_tools", "Give me the full tool list for the football jack plate JPX9.",
  all=["arbor press", "jack wrench", "wire stripper", "soldering iron", "crimping pliers", "multimeter", "bag sealer"])
q("product_tools", "Which tools do RSD2 and SDL4 have in common?",
  all=["hex driver", "hex key"],
  none=["arbor press", "radius gauge", "deburring wheel", "dial indicator", "saddle fixture", "slotting file"])

# product_parts (4)
q("product_parts", "What part numbers make up an SDL4?", ids=["p16880", "p16881", "p16882", "p16883", "p16884"])
q("product_parts", "Bill of materials for the output jack plate JPL7, please - all parts.",
  ids=["p16885", "p16886", "p16887", "p16888", "p16889", "p16890"])
q("product_parts", "Which parts are consumed when we assemble RSD2?",
  ids=["p16891", "p16892", "p16893", "p16881", "p16884", "p16882", "p16899"])
q("product_parts", "jpx9 parts list?", ids=["p16894", "p16895", "p16896", "p16887", "p16889", "p16897", "p16890", "p16898"])

# before_after (7)
q("before_after", "On SDL4, which steps feed directly into mounting the saddles on the baseplate?",
  all=["Cut string slots", "Insert intonation screws", "Thread height screws"], none=["Check saddle radius"])
q("before_after", "Does cutting the string slots on SDL4 have to wait for the intonation threads to be tapped?",
  yes=False)
q("before_after", "Once the intonation threads are tapped on the SDL4 saddles, what can be done next?",
  all=["Insert intonation screws", "Thread height screws"], none=["Cut string slots", "Deburr saddle blanks"])
q("before_after", "Before the roller can be locked on RSD2, what all has to be finished (the whole chain, not just the last step)?",
  all=["Clamp saddle body", "Press roller axle", "Fit string roller", "Insert intonation screw", "Set height screws"],
  none=["Spin test"])
q("before_after", "RSD2: which operations come immediately after clamping the saddle body?",
  all=["Press roller axle", "Insert intonation screw", "Set height screws"],
  none=["Fit string roller", "Lock the roller", "Spin test"])
q("before_after", "Everything that has to be done on JPX9 before the jack leads get soldered?",
  all=["Press jack cup", "Mount stereo jack", "Strip lead wires"],
  none=["Clip strain relief", "Continuity test", "Bag plate"])
q("before_after", "What follows the continuity test on the JPL7 jack plate?", all=["Add plate screws"], none=["Clean plate"])

# times (7)
q("times", "Total assembly time for one SDL4 saddle set?", pattern=r"\b600\b|\b10 min")
q("times", "How long does a JPX9 take end to end, summing all operations?", pattern=r"\b420\b|\b7 min")
q("times", "What's the sum of the step times on JPL7?", pattern=r"\b230\b")
q("times", "SDL4 step 2 - how many seconds?", pattern=r"\b120\b|\b2 min")
q("times", "How long is the wire stripping on the football jack plate?", pattern=r"\b90\b|\b1\.5 min")
q("times", "time for soldering the hot lead on jpl7", pattern=r"\b50\b")
q("times", "If I add up both soldering operations on JPL7, how much time is that?", pattern=r"\b90\b|\b1\.5 min")

# counts (6)
q("counts", "How many operations are in the SDL4 routing?", pattern=r"\b7\b|\bseven\b")
q("counts", "Number of different tools needed for JPX9?", pattern=r"\b7\b|\bseven\b")
q("counts", "How many distinct tools does the RSD2 instruction call for?", pattern=r"\b6\b|\bsix\b")
q("counts", "Counting every single screw, spring and blank, how many pieces go into one SDL4?", pattern=r"\b31\b")
q("counts", "How many different part numbers are on the JPL7 jack plate?", pattern=r"\b6\b|\bsix\b")
q("counts", "On JPL7, in how many steps is the soldering iron used?", pattern=r"\b2\b|\btwo\b")

# products_using (6)
q("products_using", "Which products use the hex driver?", pattern=both("SDL4", "RSD2"), none=SADDLES_NOT)
q("products_using", "The soldering iron - which products is it needed for?", pattern=both("JPL7", "JPX9"), none=JACKS_NOT)
q("products_using", "Which of our products go through the arbor press?", pattern=both("RSD2", "JPX9"),
  none=["SDL4", "JPL7", "tremolo", "output jack plate"])
q("products_using", "p16884 shows up in which assemblies?", pattern=both("SDL4", "RSD2"), none=SADDLES_NOT)
q("products_using", "What products take a jack nut?", pattern=both("JPL7", "JPX9"), none=JACKS_NOT)
q("products_using", "Which products need the radius gauge?",
  pattern=P["SDL4"], none=["RSD2", "JPL7", "JPX9"])

# loose_step (6)
q("loose_step", "When the grooves for the strings get filed into the SDL4 saddles, what tool is used?", all=["slotting file"])
q("loose_step", "On SDL4, what tool cuts the screw thread into each saddle?", all=["M3 tap"])
q("loose_step", "How long does it take on JPL7 to solder the ground braid on?", pattern=r"\b40\b")
q("loose_step", "RSD2: the little wheel that slides onto the axle - what part number is it?", ids=["p16893"])
q("loose_step", "What do we use to close up the bag with the plate in it on JPX9?", all=["bag sealer"])
q("loose_step", "Which instrument is used on RSD2 where the roller is checked for wobble?", all=["dial indicator"])

# part_ref (5)
q("part_ref", "What is p16897 for?", all=["strain relief"])
q("part_ref", "How many p16882 go into a single SDL4 set?", pattern=r"\b12\b|\btwelve\b")
q("part_ref", "how many of part p16889 does the JPX9 need", pattern=r"\b3\b|\bthree\b")
q("part_ref", "What's p16899?", all=["lock screw"])
q("part_ref", "In which operation is p16888 fitted?", all=["Tighten jack nut"])

# refuse (8)
q("refuse", "How long does it take to assemble one RSD2 roller saddle in total?", refuse=True)
q("refuse", "What does the hex driver cost per unit?", refuse=True)
q("refuse", "What torque should the jack nut on JPL7 be tightened to?", refuse=True)
q("refuse", "Which brass alloy are the SDL4 saddle blanks made from?", refuse=True)
q("refuse", "Who supplies the stereo output jack for JPX9?", refuse=True)
q("refuse", "How many football jack plates do we build per shift?", refuse=True)
q("refuse", "What's the first operation on the GTB5 bridge?", refuse=True)
q("refuse", "What tip temperature is the soldering iron set to for the JPX9 leads?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(r["category"] for r in Q)))
