"""Write questions.jsonl of the blind81 held-out set (run from this folder). Facts from docs/ and `kb show`."""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (6)
q("first_last", "I'm setting up the bench for the LHB2 lens hood tomorrow. Which operation do the operators start with?",
  all=["Clamp hood shell"])
q("first_last", "Quick one about the tripod head clamp THC4: what is the very last thing done before it leaves the station?",
  all=["Clamp test"])
q("first_last", "Hi, for FHD3 could you tell me the opening operation of the routing?", all=["Clamp adapter ring"])
q("first_last", "On the filter holder FHD3, which step closes the sequence?", all=["Slot test"])
q("first_last", "We are rebuilding the THC4 fixture. What gets done first on that clamp?", all=["Mount clamp body"])
q("first_last", "And the lens hood bayonet — how does its assembly end? Which operation is final?", all=["Fit check"])

# product_tools (5)
q("product_tools", "I need to order a tool kit for the lens hood LHB2 line. Could you list every tool its routing calls for?",
  all=["hood fixture", "arbor press", "spring hook", "liner roller", "torque driver", "test lens mount"])
q("product_tools", "Which tools does the THC4 tripod head clamp need across all of its steps?",
  all=["assembly fixture", "arbor press", "knob wrench", "pin punch", "torque driver", "force gauge"])
q("product_tools", "For the filter holder FHD3, what tooling has to be at the station? Please give me the full list.",
  all=["hood fixture", "arbor press", "spring hook", "collar wrench", "torque driver", "drag gauge"])
q("product_tools", "Our tool crib asks what tool is used when the release button goes on the LHB2. Which one is it?",
  all=["torque driver"])
q("product_tools", "On THC4, the step where the knob and spindle go in — which tool does the operator use for that?",
  all=["knob wrench"])

# product_parts (4)
q("product_parts", "Purchasing wants the complete parts list for LHB2, with part numbers please.",
  ids=["p7401", "p7402", "p7403", "p7404", "p7405", "p7440"])
q("product_parts", "Which parts go into the tripod head clamp THC4? I need all the part numbers.",
  ids=["p7411", "p7412", "p7413", "p7414", "p7415", "p7416", "p7417", "p7440"])
q("product_parts", "Could you give me every component of the FHD3 filter holder?",
  ids=["p7421", "p7422", "p7423", "p7424", "p7425", "p7440"])
q("product_parts", "For THC4, which parts are fitted in step 4?", ids=["p7414", "p7415"])

# before_after (7)
q("before_after", "On LHB2, what has to be finished immediately before the release button can be screwed on?",
  all=["Insert locking spring", "Apply flocking liner"], none=["Fit check"])
q("before_after", "After the bayonet ring is pressed in on the lens hood, what comes next?",
  all=["Insert locking spring"], none=["Fit check", "Screw release button"])
q("before_after", "THC4: which steps must be done directly before the safety pin is driven in?",
  all=["Fit sliding jaw", "Insert clamp spindle"], none=["Clamp test", "Screw bubble level"])
q("before_after", "I'd like to know everything that has to be completed, directly or indirectly, before the bubble level is screwed on the THC4.",
  all=["Mount clamp body", "Press guide pins", "Fit sliding jaw", "Insert clamp spindle", "Drive safety pin"],
  none=["Clamp test"])
q("before_after", "For the filter holder, what follows the rotation collar?", all=["Screw lock lever"],
  none=["Clamp adapter ring", "Press slot frame"])
q("before_after", "On FHD3, what is done right before the leaf springs go into the slots?", all=["Press slot frame"],
  none=["Fit rotation collar", "Slot test"])
q("before_after", "On the THC4 clamp, once the body is mounted, which steps can start straight after it?",
  all=["Press guide pins", "Insert clamp spindle"], none=["Clamp test", "Drive safety pin"])

# times (7)
q("times", "How long does step 4 of LHB2 take?", pattern=r"\b90\b|1\.5 min")
q("times", "What's the total assembly time for the lens hood bayonet LHB2?", pattern=r"\b345\b")
q("times", "Work study question: how much time is allotted for the final check on LHB2, where the hood is twisted onto a test mount?",
  pattern=r"\b120\b|\b2 min")
q("times", "For THC4, what is the time of the step where the spindle goes through the body?", pattern=r"\b50\b")
q("times", "Summed over all its steps, how long does one THC4 take to assemble?", pattern=r"\b260\b")
q("times", "On the tripod head clamp, how many seconds does driving in the safety pin take?", pattern=r"\b20\b")
q("times", "Could you tell me the cycle time of step 2 on THC4?", pattern=r"\b35\b")

# counts (6)
q("counts", "How many steps are there in the LHB2 routing?", pattern=r"\b6\b|\bsix\b")
q("counts", "Number of operations on the tripod head clamp THC4?", pattern=r"\b7\b|\bseven\b")
q("counts", "How many leaf springs does one filter holder FHD3 take?", pattern=r"\b3\b|\bthree\b")
q("counts", "How many different tools does the FHD3 assembly use?", pattern=r"\b6\b|\bsix\b")
q("counts", "How many guide pins are pressed into each THC4 clamp body?", pattern=r"\b2\b|\btwo\b")
q("counts", "How many distinct part numbers are on the THC4 bill of materials?", pattern=r"\b8\b|\beight\b")

# products_using (6)
q("products_using", "We only have one torque driver left in stores. Which products need it?",
  pattern=r"(?=.*\bLHB2\b)(?=.*\bTHC4\b)(?=.*\bFHD3\b)")
q("products_using", "Which products call for the spring hook?", pattern=r"(?=.*\bLHB2\b)(?=.*\bFHD3\b)",
  none=["THC4"])
q("products_using", "The hood fixture is going out for calibration. Which products will be affected?",
  pattern=r"(?=.*\bLHB2\b)(?=.*\bFHD3\b)", none=["THC4"])
q("products_using", "Which products use the M2 screws p7440?", pattern=r"(?=.*\bLHB2\b)(?=.*\bTHC4\b)(?=.*\bFHD3\b)")
q("products_using", "Where is the arbor press used? Please list the products.",
  pattern=r"(?=.*\bLHB2\b)(?=.*\bTHC4\b)(?=.*\bFHD3\b)")
q("products_using", "Which product uses the assembly fixture?", pattern=r"\bTHC4\b", none=["LHB2", "FHD3"])

# loose_step (6)
q("loose_step", "On the lens hood, in the bit where the black felt lining gets rolled inside, which part is used?",
  ids=["p7404"])
q("loose_step", "THC4: at the point where the jaw slides onto the pins, what tool do they use?", all=["assembly fixture"])
q("loose_step", "For FHD3, which step is the one where the collar gets threaded onto the ring? Just the step name please.",
  all=["Fit rotation collar"])
q("loose_step", "On LHB2, which step comes right after the spring is hooked in behind the lugs?",
  all=["Screw release button"])
q("loose_step", "Tripod clamp: the step where they measure the holding force on a test plate — what's it called and which tool?",
  all=["Clamp test", "force gauge"])
q("loose_step", "On the filter holder, when the lock lever gets fitted and screwed down, what parts go in?",
  ids=["p7425", "p7440"])

# part_ref (5)
q("part_ref", "What is p7423 used for?", all=["leaf spring"])
q("part_ref", "How many of part p7440 go into one THC4?", pattern=r"\b2\b|\btwo\b")
q("part_ref", "In which step of LHB2 is p7402 fitted?", all=["Press bayonet ring"])
q("part_ref", "What is part p7416, and which product is it for?", all=["safety pin", "THC4"])
q("part_ref", "Is p7401 the base part of the lens hood?", yes=True)

# refuse (8)
q("refuse", "What torque should the torque driver be set to for the lens hood release button screws?", refuse=True)
q("refuse", "How long does each step of the filter holder FHD3 take?", refuse=True)
q("refuse", "Who is the supplier of the flocking liner on the LHB2?", refuse=True)
q("refuse", "What holding force must the THC4 reach in the clamp test to pass?", refuse=True)
q("refuse", "What is the total assembly time of the filter holder FHD3?", refuse=True)
q("refuse", "What does the tripod head clamp THC4 weigh once it is assembled?", refuse=True)
q("refuse", "What colour anodising does the THC4 clamp body get?", refuse=True)
q("refuse", "What drag is acceptable in the FHD3 slot test?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    from collections import Counter

    print(len(Q), Counter(r["category"] for r in Q))
