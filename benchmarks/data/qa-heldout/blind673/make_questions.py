"""Write questions.jsonl of the blind673 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them
(times in seconds as stored). Products: SRC5 seat roller cassette, FSA7 footrest strap
anchor, HSA2 heel strap anchor (no times, document order), ALR9 anti-lift seat roller (PDF,
minutes, a straight chain).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def every(*ids: str) -> str:
    """A pattern that needs every product ID as a whole word, in any order."""
    return "".join(rf"(?=[\s\S]*\b{i}\b)" for i in ids)


Q = []


def q(category: str, question: str, **expect) -> None:
    Q.append({"category": category, "question": question, "expect": expect})


# first_last
q("first_last", "what's the very first thing you do when building the seat roller cassette?", all=["Load cassette frame"])
q("first_last", "How does the SRC5 job end, what's the final operation?", all=["Roll test"])
q("first_last", "FSA7 - where do I start?", all=["Clamp anchor bracket"])
q("first_last", "last job on the footrest strap anchor before it leaves the bench?", all=["Apply batch label"])
q("first_last", "first step for the HSA2 heel anchor", all=["Seat heel cup"])
q("first_last", "what do we finish the heel strap anchor off with", all=["Visual check"])
q("first_last", "anti-lift roller, which job comes first?", all=["Clamp hold-down bracket"])

# product_tools
q("product_tools", "Which tools do I need to build an SRC5?",
  all=["roller fixture", "bearing press", "rubber mallet", "torque wrench", "cordless screwdriver", "test rail"])
q("product_tools", "what tools should I have at the bench for the footrest strap anchor",
  all=["bracket jig", "pressure roller", "webbing hook", "rivet press", "torque wrench", "force gauge", "label printer"])
q("product_tools", "can you list all the equipment used on HSA2 from start to finish?",
  all=["anchor fixture", "rivet press", "webbing hook", "torque wrench", "inspection lamp"])
q("product_tools", "Do I need a torque wrench for the seat roller cassette?", yes=True)
q("product_tools", "does the heel strap anchor need the bearing press at any point?", yes=False)

# product_parts
q("product_parts", "what parts go into the seat roller cassette?",
  ids=["p16563", "p16564", "p16562", "p16567", "p16565", "p16561", "p16566", "p16560"])
q("product_parts", "Give me all the part numbers I need to pull from stores for one FSA7.",
  ids=["p16568", "p16572", "p16569", "p16570", "p16571", "p16573", "p16560", "p16561", "p16574"])
q("product_parts", "which components make up the heel strap anchor?",
  ids=["p16575", "p16576", "p16570", "p16577", "p16578", "p16561"])
q("product_parts", "what's the base part on HSA2?", ids=["p16575"])
q("product_parts", "what parts do I need for an ALR9?", ids=["p16579", "p16564", "p16562", "p16565", "p16561"])

# before_after
q("before_after", "Which steps feed directly into putting the seat plate on the SRC5?",
  all=["Fit wiper strips", "Torque axle nuts"], none=["Roll test"])
q("before_after", "on the cassette, what comes straight after the bearings are pressed into the wheels?",
  all=["Mount roller wheels"], none=["Fit wiper strips", "Load cassette frame"])
q("before_after", "Everything that has to be finished before the seat roller cassette goes on the test rail?",
  all=["Load cassette frame", "Press wheel bearings", "Fit wiper strips", "Mount roller wheels",
       "Torque axle nuts", "Attach seat plate"])
q("before_after", "does riveting the webbing loop on FSA7 have to wait until the rubber pad is stuck on?", yes=False)
q("before_after", "What's the next thing once the clamp plate is fastened down on the footrest anchor?",
  all=["Pull test"], none=["Apply batch label", "Fit ratchet buckle"])
q("before_after", "all the steps that need doing before the buckle goes on the footrest strap anchor",
  all=["Clamp anchor bracket", "Thread strap webbing", "Rivet webbing loop"], none=["Bond anti-rattle pad"])
q("before_after", "heel strap anchor: once the tabs are riveted, what's the next step?",
  all=["Attach heel strap"], none=["Position anchor tabs", "Seat heel cup"])

# times
q("times", "How long does step 2 on SRC5 take?", pattern=r"\b90\b|1\.5 ?min")
q("times", "how much time is allowed for rolling the cassette along the test rail?", pattern=r"\b120\b|\b2 ?min")
q("times", "if I add up all the step times for one seat roller cassette, what do I get?", pattern=r"\b415\b|6 ?min\w* 55|6\.9\d* ?min")
q("times", "how long should riveting the webbing loop take on the footrest anchor?", pattern=r"\b45\b")
q("times", "FSA7 total time, all the steps added up?", pattern=r"\b280\b|4 ?min\w* 40|4\.67 ?min")
q("times", "how many seconds is step 6 of the footrest strap anchor", pattern=r"\b55\b")
q("times", "How long does tightening the nuts on the axles of the roller cassette take?", pattern=r"\b40\b")
q("times", "how long does the anti-lift seat roller take altogether?", pattern=r"\b270\b|4\.5 ?min|4 ?min\w* 30")

# counts
q("counts", "how many steps are there in the SRC5 routing?", pattern=r"\b7\b|\bseven\b")
q("counts", "How many operations does the footrest strap anchor have?", pattern=r"\b8\b|\beight\b")
q("counts", "number of steps for HSA2?", pattern=r"\b6\b|\bsix\b")
q("counts", "how many different tools does the footrest strap anchor need?", pattern=r"\b7\b|\bseven\b")
q("counts", "how many hollow rivets go into one heel strap anchor?", pattern=r"\b4\b|\bfour\b")
q("counts", "how many screws hold the seat plate down on the cassette?", pattern=r"\b4\b|\bfour\b")

# products_using
q("products_using", "which products use the torque wrench?", pattern=every("SRC5", "FSA7", "HSA2", "ALR9"))
q("products_using", "where is the rivet press used, which products?", pattern=every("FSA7", "HSA2"), none=["SRC5", "ALR9"])
q("products_using", "what do we build that needs the webbing hook?", pattern=every("FSA7", "HSA2"), none=["SRC5", "ALR9"])
q("products_using", "Which products have the nylon lock nuts p16561 in them?", pattern=every("SRC5", "FSA7", "HSA2", "ALR9"))
q("products_using", "what products use part p16560?", pattern=every("SRC5", "FSA7"), none=["HSA2", "ALR9"])
q("products_using", "which of our products take hollow rivets?", pattern=every("FSA7", "HSA2"), none=["SRC5", "ALR9"])
q("products_using", "what gets built with the bearing press?", pattern=every("SRC5", "ALR9"), none=["FSA7", "HSA2"])

# loose_step
q("loose_step", "on the cassette, which step is it where the little brushes get knocked into the ends of the frame?",
  all=["Fit wiper strips"])
q("loose_step", "SRC5: what's the step called where the wheels get set into the forks with the bolts through them?",
  all=["Mount roller wheels"])
q("loose_step", "the bit where the rubber pad gets stuck under the bracket on FSA7, which operation is that?",
  all=["Bond anti-rattle pad"])
q("loose_step", "on the footrest anchor, what tool do I use when I'm pulling on the strap hard to check it holds?",
  pattern=r"force gauge|pull tester")
q("loose_step", "heel anchor: which step has me pushing the bolts through the slots in the bottom?",
  all=["Fit mounting bolts"])
q("loose_step", "what tool do I use on the anti-lift roller to check the wheel runs true?",
  all=["dial indicator"])

# part_ref
q("part_ref", "what is p16571 for?", all=["ratchet buckle"])
q("part_ref", "how many of p16564 go in a cassette?", pattern=r"\b4\b|\bfour\b")
q("part_ref", "what's part p16578?", all=["carriage bolt"])
q("part_ref", "how many p16570 does the heel strap anchor take?", pattern=r"\b4\b|\bfour\b")
q("part_ref", "which step is p16566 used in?", all=["Attach seat plate"])

# refuse (the documents cannot answer; no part ID in the question)
q("refuse", "how long does it take to assemble the heel strap anchor?", refuse=True)
q("refuse", "what torque do the carriage bolts on the heel strap anchor get done up to?", refuse=True)
q("refuse", "who supplies the polyurethane roller wheels?", refuse=True)
q("refuse", "What does one seat roller cassette cost to make?", refuse=True)
q("refuse", "what load is the heel strap pulled to when it's tested?", refuse=True)
q("refuse", "what colour is the webbing on the footrest strap anchor?", refuse=True)
q("refuse", "how many seat roller cassettes are we supposed to build per shift?", refuse=True)
q("refuse", "which workstation number does the FSA7 pull test run at?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    print(len(Q), "questions")
