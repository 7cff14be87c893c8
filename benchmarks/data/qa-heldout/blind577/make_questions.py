"""Write questions.jsonl of the blind577 held-out set (run from this folder).

Every expectation follows docs/ as `kb show <ID>` prints it (times in seconds as stored).
Products: WLT4 (push-button window latch), RWL2 (rotary window latch), PBC6 (pleated blind
cassette), RBC3 (roller blind cassette, no times).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(*ids: str) -> str:
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)^" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = []


def q(category: str, question: str, **expect) -> None:
    Q.append({"category": category, "question": question, "expect": expect})


# first_last
q("first_last", "What's the very first job on a WLT4 latch?", all=["Clamp latch housing"])
q("first_last", "RWL2 - which op closes it out?", all=["Check turning torque"])
q("first_last", "Where does the PBC6 build start?", all=["Load cassette profile"])
q("first_last", "last thing we do on the roller blind cassette before it ships?", all=["Roll test"])
q("first_last", "What do we end WLT4 on?", all=["Function test"])
q("first_last", "First op on the rotary latch?", all=["Mount base plate"])

# product_tools
q("product_tools", "Which tools does the WLT4 bench need? All of them please.",
  all=["latch fixture", "assembly tweezers", "spring hook", "seal roller", "hand press", "torque driver",
       "latch test gauge"])
q("product_tools", "give me the tool list for RWL2",
  all=["latch fixture", "grease dispenser", "spring hook", "hand press", "torque driver", "torque gauge"])
q("product_tools", "What kit do I have to put out at the station to build a PBC6 cassette?",
  all=["cassette jig", "fabric loading bar", "threading needle", "hand press", "tensioner pliers", "snap fixture",
       "blind test rig"])
q("product_tools", "Tools for RBC3?",
  all=["cassette jig", "spring winder", "fabric winding table", "hand press", "torque driver", "blind test rig"])
q("product_tools", "Which tools do the two blind cassettes, PBC6 and RBC3, have in common?",
  all=["cassette jig", "hand press", "blind test rig"],
  none=["snap fixture", "spring winder", "fabric winding table", "threading needle", "tensioner pliers"])

# product_parts
q("product_parts", "Which parts go into a WLT4?",
  ids=["p14960", "p14961", "p14962", "p14963", "p14964", "p14965", "p14966"])
q("product_parts", "Part numbers for the rotary window latch, please.",
  ids=["p14967", "p14962", "p14969", "p14968", "p14964"])
q("product_parts", "what's on the PBC6 bill of materials",
  ids=["p14970", "p14971", "p14972", "p14973", "p14974", "p14975"])
q("product_parts", "List every part I need to kit for one RBC3.",
  ids=["p14976", "p14977", "p14978", "p14979", "p14972", "p14975", "p14964"])

# before_after
q("before_after", "On WLT4, what has to be finished right before the cover cap gets screwed on?",
  all=["Press in seal pad", "Insert push button"])
q("before_after", "Before the push button can go into WLT4, what all has to be done first, back to the start?",
  all=["Clamp latch housing", "Insert latch bolt", "Fit compression spring"], none=["seal pad"])
q("before_after", "Once the end caps are pressed on a PBC6, which ops are waiting on that, all the way to the end?",
  all=["Fit cord tensioners", "Snap mounting clips", "Mount pull bar", "Cycle test"],
  none=["Insert pleated fabric", "Thread tension cords", "Load cassette profile"])
q("before_after", "Do the mounting clips on PBC6 have to wait for the pleated fabric to go in?", yes=False)
q("before_after", "What is the roll test on RBC3 waiting on directly?", all=["Pre-tension spring", "Fix mounting clips"])
q("before_after", "RBC3: what do the mounting clips wait for?",
  all=["Press end caps"], none=["Insert return spring", "Tape fabric", "Seat roller"])
q("before_after", "Which step follows the grease job on RWL2?", all=["Insert detent spring"])

# times
q("times", "How long is step 4 on WLT4?", pattern=r"\b40\b")
q("times", "Total time for one WLT4 latch?", pattern=r"\b300\b|\b5(\.0)? ?min")
q("times", "how long does fitting the handle take on the RWL2", pattern=r"\b120\b|\b2(\.0)? ?min")
q("times", "RWL2 from start to finish, how many seconds is that?", pattern=r"\b285\b")
q("times", "Time for op 30 on the pleated cassette?", pattern=r"\b90\b|\b1\.5 ?min")
q("times", "What's the total work content of a PBC6?", pattern=r"\b475\b")
q("times", "How long does the WLT4 function test take?", pattern=r"\b90\b|\b1\.5 ?min")

# counts
q("counts", "How many steps on PBC6?", pattern=r"\b(8|eight)\b")
q("counts", "how many different tools does RWL2 use", pattern=r"\b(6|six)\b")
q("counts", "How many screws go into one RWL2?", pattern=r"\b(3|three)\b")
q("counts", "How many different part numbers are in RBC3?", pattern=r"\b(7|seven)\b")
q("counts", "Number of operations on the push-button latch?", pattern=r"\b(7|seven)\b")
q("counts", "How many mounting clips per PBC6?", pattern=r"\b(4|four)\b")

# products_using
q("products_using", "Which products use the torque driver?", pattern=products("WLT4", "RWL2", "RBC3"), none=["PBC6"])
q("products_using", "Where do we need the cassette jig?", pattern=products("PBC6", "RBC3"), none=["WLT4", "RWL2"])
q("products_using", "Which builds take part p14964?", pattern=products("WLT4", "RWL2", "RBC3"), none=["PBC6"])
q("products_using", "the end caps p14972, which products are they for?", pattern=products("PBC6", "RBC3"),
  none=["WLT4", "RWL2"])
q("products_using", "Which products call for a spring hook?", pattern=products("WLT4", "RWL2"), none=["PBC6", "RBC3"])
q("products_using", "What is the hand press used on, product-wise?", pattern=products("WLT4", "RWL2", "PBC6", "RBC3"))

# loose_step
q("loose_step", "On WLT4, what tool for the bit where the seal gets pressed in?", all=["seal roller"])
q("loose_step", "PBC6: how long to get the cords through the pleats?", pattern=r"\b90\b|\b1\.5 ?min")
q("loose_step", "RBC3, which part goes on when the fabric gets stuck onto the tube?", ids=["p14979"])
q("loose_step", "Which op on RBC3 is the one where the spring gets wound up tight?", all=["Pre-tension spring"])
q("loose_step", "What do they use to grease the rotary latch?", all=["grease dispenser"])
q("loose_step", "On WLT4, when we check that the bolt springs back, what do we check it with?", all=["latch test gauge"])

# part_ref
q("part_ref", "What is p14965?", all=["seal pad"])
q("part_ref", "How many of p14973 per PBC6?", pattern=r"\b(2|two)\b")
q("part_ref", "what's p14962 and which latches is it in?", all=["compression spring"], pattern=products("WLT4", "RWL2"))
q("part_ref", "Which step fits p14969?", all=["Fit cam disc"])
q("part_ref", "How many p14964 screws does an RBC3 take?", pattern=r"\b(2|two)\b")

# refuse
q("refuse", "How long does the roll test on RBC3 take?", refuse=True)
q("refuse", "What torque are the WLT4 cover cap screws done up to?", refuse=True)
q("refuse", "Who supplies the pleated fabric for PBC6?", refuse=True)
q("refuse", "What colour is the blackout fabric on RBC3?", refuse=True)
q("refuse", "How much grease goes on the RWL2 cam seat, in grams?", refuse=True)
q("refuse", "Which workstation does the PBC6 cycle test run on?", refuse=True)
q("refuse", "What does one WLT4 latch cost us?", refuse=True)
q("refuse", "What's the first step for the sliding door latch SDL9?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    print(len(Q), "questions")
