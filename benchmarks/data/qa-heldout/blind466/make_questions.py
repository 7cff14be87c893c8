"""Write questions.jsonl of the blind466 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(*ids):
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# first_last
q("first_last", "I'm setting up the first station for the KNP4 kneading paddle. Which operation does its routing start with?",
  all=["Load paddle blade"])
q("first_last", "Before I book the test stand I'd like to know: what is the final operation on the PCP2 pan coupler?",
  all=["Spin and leak test"])
q("first_last", "On the folding paddle KPF8, what is the very first thing the operator does?",
  all=["Clamp paddle hub"])
q("first_last", "Which step closes out the build of the DCB9 drive coupler?",
  all=["Run-out check"])
q("first_last", "I need to know where the KNP4 paddle leaves the line. What is the last operation done on it?",
  all=["Fit check"])
q("first_last", "Where does the DCB9 drive coupler begin, which operation is done first?",
  all=["Load drive pulley"])

# product_tools
q("product_tools", "I'm putting together the tool list for the KNP4 cell. Which tools does the whole KNP4 routing use?",
  all=["paddle fixture", "arbor press", "pin punch", "lip clip tool", "D-bore reamer", "cap press", "shaft gauge"])
q("product_tools", "Could you give me every tool needed to assemble the bread pan coupler PCP2, from loading to the final test?",
  all=["pan nest", "arbor press", "seal driver", "shaft guide", "coupler jig", "pin punch", "circlip pliers", "leak test stand"])
q("product_tools", "We are moving the KPF8 folding paddle to another bench. What tools have to go with it?",
  all=["paddle fixture", "spring hook", "alignment pin", "arbor press", "lip clip tool", "fold counter"])
q("product_tools", "What equipment does an operator need at hand to build one DCB9 drive coupler?",
  all=["pulley fixture", "arbor press", "seal driver", "pin punch", "torque driver", "dial gauge"])
q("product_tools", "On the folding paddle KPF8, which tool is used when the hinge pin goes in?",
  all=["arbor press"])

# product_parts
q("product_parts", "For the kitting list I need all the part numbers that go into one KNP4 kneading paddle.",
  ids=["p13120", "p13121", "p13122", "p13123", "p13124"])
q("product_parts", "Which parts, with their part numbers, are used on the PCP2 pan coupler?",
  ids=["p13122", "p13125", "p13126", "p13127", "p13128", "p13129", "p13130", "p13131"])
q("product_parts", "What parts does the KPF8 folding paddle consist of? Please include the numbers.",
  ids=["p13123", "p13132", "p13133", "p13134", "p13135"])
q("product_parts", "I'm checking the bill of materials for DCB9. Which part numbers does its instruction call for?",
  ids=["p13122", "p13127", "p13136", "p13137", "p13138", "p13139"])

# before_after
q("before_after", "The cap press on KNP4 keeps waiting for work. Which operations directly have to be finished before the hub cap can be snapped on?",
  all=["Fit scraper lip", "Ream D-bore"], none=["Fit check"])
q("before_after", "On PCP2, once the drive shaft has been inserted, which operations follow immediately after it?",
  all=["Fit coupler", "Snap circlip"], none=["Load pan base", "Press bushing", "Insert shaft seal"])
q("before_after", "For PCP2, list everything that has to be done before the spring pin can be driven, all the way back to the start.",
  all=["Load pan base", "Press bushing", "Insert shaft seal", "Insert drive shaft", "Fit coupler"],
  none=["Snap circlip", "Spin and leak test"])
q("before_after", "On DCB9, what does step 4 have to wait for directly?",
  all=["Press ball bearing", "Insert shaft seal"], none=["Tighten set screws", "Run-out check"])
q("before_after", "If the scraper lip on KNP4 is late, which later operations are held up by it, directly or further down the line?",
  all=["Snap hub cap", "Fit check"], none=["Load paddle blade", "Press hub insert", "Drive spring pin", "Ream D-bore"])
q("before_after", "On the KPF8 folding paddle, what is done right after the folding blade has been placed?",
  all=["Press hinge pin"], none=["Clamp paddle hub", "Set hinge spring", "Fit scraper lip", "Fold test"])
q("before_after", "I want to balance the PCP2 line. Does snapping the circlip have to wait until the coupler has been fitted?",
  yes=False)

# times
q("times", "How long does one KNP4 kneading paddle take to assemble in total?",
  pattern=r"\b365\b|6 min(utes)?,? (and )?5 s")
q("times", "What is the total work content of the PCP2 pan coupler, adding up all its operations?",
  pattern=r"\b315\b|5 min(utes)?,? (and )?15 s")
q("times", "For the line balance I need the sum of all step times on the DCB9 drive coupler.",
  pattern=r"\b285\b|4 min(utes)?,? (and )?45 s")
q("times", "How much time is planned for step 7 on KNP4?",
  pattern=r"\b120\b|\b2 min")
q("times", "The leak test on PCP2 looks like the bottleneck. How long is op 80 allowed to take?",
  pattern=r"\b150\b|2\.5 min|2 min(utes)?,? (and )?30 s")
q("times", "How many seconds does it take to put the shaft seal in on DCB9?",
  pattern=r"\b30\b|0\.5 min")
q("times", "On KNP4, how long does the reaming of the bore take?",
  pattern=r"\b40\b")

# counts
q("counts", "How many steps does the KNP4 kneading paddle routing have?",
  pattern=r"\b7\b|\bseven\b")
q("counts", "How many operations are on the PCP2 routing sheet?",
  pattern=r"\b8\b|\beight\b")
q("counts", "How many different parts go into a KPF8 folding paddle?",
  pattern=r"\b5\b|\bfive\b")
q("counts", "I'm counting tool stations: how many different tools are used on DCB9?",
  pattern=r"\b6\b|\bsix\b")
q("counts", "How many distinct tools does the KNP4 paddle need altogether?",
  pattern=r"\b7\b|\bseven\b")
q("counts", "How many different part numbers are there on the DCB9 drive coupler?",
  pattern=r"\b6\b|\bsix\b")

# products_using
q("products_using", "We have only one arbor press in the shop. Which of our products need it?",
  pattern=products("KNP4", "PCP2", "KPF8", "DCB9"))
q("products_using", "The pin punch is worn out and I need to know who is affected. Which products use a pin punch?",
  pattern=products("KNP4", "PCP2", "DCB9"), none=["KPF8"])
q("products_using", "Which products use the spring pin p13122?",
  pattern=products("KNP4", "PCP2", "DCB9"), none=["KPF8"])
q("products_using", "If the seal driver goes for calibration, which products can't be built?",
  pattern=products("PCP2", "DCB9"), none=["KNP4", "KPF8"])
q("products_using", "There is a supply problem with the silicone scraper lip. Which products have it in their build?",
  pattern=products("KNP4", "KPF8"), none=["PCP2", "DCB9"])
q("products_using", "We want to rebuild the paddle fixture. Which products would have to stop while it is away?",
  pattern=products("KNP4", "KPF8"), none=["PCP2", "DCB9"])

# loose_step
q("loose_step", "On KNP4, which step is the one where the cover goes on over the ends of the pin?",
  all=["Snap hub cap"])
q("loose_step", "In the PCP2 routing, which operation is the one where the bronze bush gets pushed into the boss?",
  all=["Press bushing"])
q("loose_step", "What tool is used on DCB9 when the screws in the coupler collar are done up?",
  all=["torque driver"])
q("loose_step", "On the folding paddle KPF8, which step is it where the spring gets hooked over the post?",
  all=["Set hinge spring"])
q("loose_step", "How long does it take on PCP2 to put the retaining ring into the groove of the shaft?",
  pattern=r"\b15\b|0\.25 min")
q("loose_step", "On KNP4, which part number is clipped onto the edge of the blade?",
  ids=["p13123"])

# part_ref
q("part_ref", "I found a bag labelled p13129 at the PCP2 station. What is it, and how many go into one coupler?",
  all=["thrust washer"], pattern=r"\b2\b|\btwo\b")
q("part_ref", "How many of the set screws p13139 does one DCB9 take?",
  pattern=r"\b2\b|\btwo\b")
q("part_ref", "What is part p13135?",
  all=["hinge pin"])
q("part_ref", "In which step of the KNP4 routing is p13121 fitted?",
  all=["Press hub insert"])
q("part_ref", "What is p13138, and in which product is it used?",
  all=["drive coupler", "DCB9"])

# refuse
q("refuse", "I'd like to plan the KPF8 bench. How long does the fold test take?", refuse=True)
q("refuse", "What is the total assembly time of one KPF8 folding paddle?", refuse=True)
q("refuse", "What torque should the set screws on DCB9 be tightened to?", refuse=True)
q("refuse", "Which supplier delivers the hub inserts for KNP4?", refuse=True)
q("refuse", "What water temperature should be used for the leak test on PCP2?", refuse=True)
q("refuse", "How many KNP4 paddles are we expected to build per shift?", refuse=True)
q("refuse", "What is the largest run-out allowed on the DCB9 coupler face before it is rejected?", refuse=True)
q("refuse", "Which operations of the DH40 dough hook use the arbor press?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for item in Q:
            f.write(json.dumps(item, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(i["category"] for i in Q)))
