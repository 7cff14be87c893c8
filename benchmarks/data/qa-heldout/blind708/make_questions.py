"""Write questions.jsonl of the blind708 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID>` prints them (times in seconds as stored).
Products: QCK5 (handpiece chuck collet, Markdown), TCB6 (turbine cap, xlsx), HCC7 (friction-grip chuck
collet, prose, no times, document order), TCP4 (screw-on turbine cap, PDF, minutes).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(yes, no=()):
    """A whole-word pattern requiring every product of `yes`; `no` must not be named."""
    pat = "(?s)" + "".join(rf"(?=.*\b{p}\b)" for p in yes)
    e = {"pattern": pat}
    if no:
        e["none"] = list(no)
    return e


Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# first_last (6)
q("first_last", "I've got an installer on the line who's about to start a QCK5 chuck collet. What's the very first thing he does?",
  all=["Clamp collet sleeve"])
q("first_last", "Customer is building QCK5 collets and wants to know which operation closes out the job.",
  all=["Grip force test"])
q("first_last", "Caller has the TCB6 turbine cap routing open but the printout is torn at the top. Which op do they start with?",
  all=["Place cap shell"])
q("first_last", "Quick one from a tech finishing TCB6 caps: what is the final operation before the cap is done?",
  all=["Leak test"])
q("first_last", "Someone assembling the friction-grip collet HCC7 asks what the last step in the process is.",
  all=["Check grip force"])
q("first_last", "An installer is setting up for the screw-on turbine cap TCP4. Which step comes first for him?",
  all=["Clamp cap body"])

# product_tools (5)
q("product_tools", "The installer is laying out the bench for the QCK5 collet and wants the complete list of tools he'll need.",
  all=["collet fixture", "micro tweezers", "arbor press", "plunger setter", "torque driver", "grip force gauge"])
q("product_tools", "A new station is being kitted for TCB6 turbine caps. Which tools does the whole routing call for?",
  all=["cap nest", "arbor press", "micro tweezers", "O-ring cone", "sealant dispenser", "snap fixture",
       "laser marker", "leak tester"])
q("product_tools", "Caller wants to know every tool used to put together an HCC7 friction-grip collet, start to finish.",
  all=["collet fixture", "sleeve press", "O-ring cone", "micro tweezers", "torque driver", "grip force gauge"])
q("product_tools", "For the TCP4 screw-on cap, what tooling does the installer have to have ready across all the steps?",
  all=["cap nest", "O-ring cone", "arbor press", "spring hook", "sealant dispenser", "leak tester"])
q("product_tools", "Tech on TCB6 is at op 60 and can't find the right tool. What is he supposed to use there?",
  all=["snap fixture"])

# product_parts (4)
q("product_parts", "Stores wants a parts list for one QCK5 chuck collet. Which part numbers go into it?",
  ids=["p17140", "p17141", "p17142", "p17143", "p17144", "p17145"])
q("product_parts", "An installer is picking parts for a TCB6 turbine cap. Can you give me all the part numbers it uses?",
  ids=["p17150", "p17151", "p17152", "p17153", "p17154", "p17155"])
q("product_parts", "Customer building HCC7 collets is asking what parts, by number, he needs on hand.",
  ids=["p17147", "p17148", "p17153", "p17149", "p17156"])
q("product_parts", "Which part numbers make up the TCP4 screw-on turbine cap? The installer wants to check his kit.",
  ids=["p17157", "p17153", "p17158", "p17159", "p17154"])

# before_after (7)
q("before_after", "On QCK5, the installer is ready to screw on the retaining nut. Which steps feed directly into that one?",
  all=["Fit spring washers", "Install release plunger"], none=["Grip force test"])
q("before_after", "He wants to press the thrust ring on a QCK5 right away. Is there anything that has to be done first?",
  all=["Clamp collet sleeve"], none=["Insert clamping jaws", "Fit spring washers", "Screw retaining nut"])
q("before_after", "TCB6 question: once the O-rings are fitted at op 40, what's the operation that follows straight after?",
  all=["Apply thread sealant"], none=["Leak test", "Press push button"])
q("before_after", "Before the retaining clip gets snapped in on a TCB6, what all needs to be finished? Include everything upstream, please.",
  all=["Place cap shell", "Press push button", "Insert return spring", "Fit O-rings", "Apply thread sealant"],
  none=["Laser mark", "Leak test"])
q("before_after", "The installer on TCP4 just pressed in the bearing seat. What does he do next on that branch?",
  all=["Insert wave spring"], none=["Fit thread O-ring", "Clamp cap body"])
q("before_after", "On the HCC7 collet, which step comes right before tightening the end screw?",
  all=["Install guide pins"], none=["Check grip force"])
q("before_after", "For the TCP4 cap, which steps all have to be complete before they can run the leak test?",
  all=["Clamp cap body", "Fit thread O-ring", "Press bearing seat", "Insert wave spring", "Apply thread sealant"])

# times (7)
q("times", "Line lead on QCK5 asks how long step 2 is supposed to take.",
  pattern=r"\b90\b|1[.,]5\s*min")
q("times", "What's the total assembly time for one QCK5 collet, all steps added up?",
  pattern=r"\b390\b|6[.,]5\s*min")
q("times", "Caller is timing op 50 on the TCB6 cap. What's the standard time for it?",
  pattern=r"\b25\b")
q("times", "How much time does a complete TCB6 turbine cap take if you add up every operation?",
  pattern=r"\b280\b")
q("times", "On TCP4, how long should pressing the bearing seat in take?",
  pattern=r"\b60\b|\b1\s*min")
q("times", "The installer wants the overall time for a TCP4 screw-on cap, summed over its steps.",
  pattern=r"\b285\b|4[.,]75\s*min")
q("times", "For QCK5, how long is allowed for the pull-out test on the finished collet?",
  pattern=r"\b120\b|\b2\s*min")

# counts (6)
q("counts", "How many steps are there in the QCK5 routing?", pattern=r"\b7\b|\bseven\b")
q("counts", "Customer asks: the TCB6 turbine cap, how many operations is that in total?", pattern=r"\b8\b|\beight\b")
q("counts", "Just a count, please: how many steps does the HCC7 friction-grip collet have?", pattern=r"\b6\b|\bsix\b")
q("counts", "For planning tool carts: how many different tools does the TCP4 cap need?", pattern=r"\b6\b|\bsix\b")
q("counts", "How many different tools show up across the whole TCB6 routing?", pattern=r"\b8\b|\beight\b")
q("counts", "Installer on HCC7 wants to know how many distinct part numbers go into the collet.", pattern=r"\b5\b|\bfive\b")

# products_using (6)
q("products_using", "We're short on micro tweezers. Which of our products need them?",
  **products(["QCK5", "TCB6", "HCC7"], ["TCP4"]))
q("products_using", "Maintenance wants to take the arbor press offline. Which products would that hold up?",
  **products(["QCK5", "TCB6", "TCP4"], ["HCC7"]))
q("products_using", "A customer is asking which assemblies use the torque driver at all.",
  **products(["QCK5", "HCC7"], ["TCB6", "TCP4"]))
q("products_using", "The leak tester is down for calibration. Which products can't be finished until it's back?",
  **products(["TCB6", "TCP4"], ["QCK5", "HCC7"]))
q("products_using", "Purchasing is checking the O-ring p17153. Which products is it built into?",
  **products(["TCB6", "HCC7", "TCP4"], ["QCK5"]))
q("products_using", "We're changing thread sealant suppliers. Which of the products use thread sealant?",
  **products(["TCB6", "TCP4"], ["QCK5", "HCC7"]))

# loose_step (6)
q("loose_step", "On QCK5 there's the bit where the plunger gets pushed through the ring until it clicks. What tool is that done with?",
  all=["plunger setter"])
q("loose_step", "The TCB6 tech is asking about the step where they put the lot number onto the cap face. Which tool does that?",
  all=["laser marker"])
q("loose_step", "For TCB6, how long is allowed for putting the sealant bead on the thread?",
  pattern=r"\b25\b")
q("loose_step", "HCC7 installer: when the sleeve gets pushed into the collet body, what is he meant to use?",
  all=["sleeve press"])
q("loose_step", "On TCP4, the step where the springy washer gets laid on the bearing seat: what tool goes with it?",
  all=["spring hook"])
q("loose_step", "QCK5 caller: at the point where the nut gets screwed down over the jaws, which part number is that nut?",
  ids=["p17145"])

# part_ref (5)
q("part_ref", "Installer found a bag labelled p17158 on the bench. What is that part and where does it go?",
  all=["bearing seat"])
q("part_ref", "How many of p17141 go into one QCK5 collet?", pattern=r"\b3\b|\bthree\b")
q("part_ref", "Stores is asking how many p17149 they should issue per HCC7 collet.", pattern=r"\b2\b|\btwo\b")
q("part_ref", "What is p17155, and in which step is it used?", all=["retaining clip"])
q("part_ref", "Per TCB6 turbine cap, how many of p17153 are fitted?", pattern=r"\b2\b|\btwo\b")

# refuse (8): the documents do not say
q("refuse", "Customer building HCC7 collets wants the total assembly time per collet. What is it?", refuse=True)
q("refuse", "On HCC7, how long should tightening the end screw take?", refuse=True)
q("refuse", "What torque should the retaining nut on a QCK5 be tightened to?", refuse=True)
q("refuse", "For the TCB6 leak test, what test pressure is the cap supposed to hold?", refuse=True)
q("refuse", "Who is the supplier of the O-rings used on the turbine caps?", refuse=True)
q("refuse", "What minimum pull-out force does a QCK5 collet have to reach in the grip test?", refuse=True)
q("refuse", "How long does the thread sealant on TCP4 need to cure before the cap can be shipped?", refuse=True)
q("refuse", "How many operators are assigned to the TCB6 line per shift?", refuse=True)


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(r["category"] for r in Q)))
