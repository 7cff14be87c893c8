"""Write questions.jsonl of the blind228 held-out set (run from this folder).

Expectations follow docs/ as `kb show` reads them: times in seconds as stored, part lists as exact
ID sets, products by whole-word patterns.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*ids):
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# first_last
q("first_last", "what's the very first thing I do when building the SSV2 servo saver?", all=["Load horn hub"])
q("first_last", "Last job on the servo saver before it's done?", all=["Slip test"])
q("first_last", "how does the slot car chassis build kick off", all=["Load chassis pan"])
q("first_last", "What do you finish the SCG5 chassis off with?", all=["Run test"])
q("first_last", "kite spar connector - where do I start?", all=["Load connector body"])
q("first_last", "What's the final step on KSC3?", all=["Pull test"])

# product_tools
q("product_tools", "What tools do I need on the bench for the RC servo saver?",
  all=["holding fixture", "spring pliers", "arbor press", "arm alignment gauge", "nut driver",
       "ball link pliers", "torque gauge"])
q("product_tools", "Which tools does the slot car chassis call for? I want to get everything out before I start",
  all=["chassis jig", "arbor press", "pinion press", "axle jig", "hex key", "nut driver", "hobby knife",
       "rolling road"])
q("product_tools", "list every tool used on the kite spar connector pls",
  all=["holding fixture", "arbor press", "threading needle", "hobby screwdriver", "hobby knife", "spring scale"])
q("product_tools", "Do I need a hobby knife for the kite connector?", yes=True)
q("product_tools", "does the SCG5 chassis need a torque gauge at any point?", yes=False)

# product_parts
q("product_parts", "What parts are in the servo saver kit?",
  ids=["p8380", "p8381", "p8382", "p8383", "p8384", "p8385", "p8390"])
q("product_parts", "I'm ordering spares - give me all the part numbers for the slot car chassis",
  ids=["p8387", "p8388", "p8389", "p8390", "p8392", "p8393", "p8394", "p8395", "p8396", "p8397"])
q("product_parts", "which bits go into the KSC3 spar connector?", ids=["p8398", "p8399", "p8391", "p8386", "p8390"])
q("product_parts", "Which parts does the SSV2 need two of?", ids=["p8383", "p8385"])

# before_after
q("before_after", "On the servo saver, what has to be finished right before I do the retaining nut?",
  all=["Press spring cup", "Mount saver arms"], none=["Attach ball links", "Slip test"])
q("before_after", "everything I need to have done before I can put the ball links on the servo saver?",
  all=["Load horn hub", "Insert torsion spring", "Press spring cup", "Mount saver arms", "Screw retaining nut"],
  none=["Slip test"])
q("before_after", "On SSV2, can I put the saver arms on before the torsion spring goes in?", yes=True)
q("before_after", "slot car: which steps directly come before fastening the motor clip?",
  all=["Fit pinion gear", "Mount crown gear"], none=["Fit guide blade", "Run test"])
q("before_after", "What comes straight after installing the rear axle on the SCG5?",
  all=["Mount crown gear"], none=["Fit pinion gear"])
q("before_after", "Once the motor is pressed into the slot car chassis, which later steps depend on it?",
  all=["Fit pinion gear", "Fasten motor clip", "Fit guide blade", "Run test"],
  none=["Install rear axle", "Mount crown gear"])
q("before_after", "on the kite connector what do I do straight after threading the bungee?",
  all=["Screw end cap"], none=["Pull test"])

# times
q("times", "How long does the whole servo saver take to put together?", pattern=r"\b405\b|6\.75 min")
q("times", "total build time for the slot car chassis?", pattern=r"\b300\b|\b5 min")
q("times", "how long is the slip test on the SSV2?", pattern=r"\b120\b|\b2 min")
q("times", "Time for step 6 of the servo saver?", pattern=r"\b90\b|1\.5 min")
q("times", "How long should the bit where the guide blade clips in take on the slot car?", pattern=r"\b50\b")
q("times", "SCG5 op 30, how many seconds?", pattern=r"\b25\b")
q("times", "how much time do I allow for getting the saver arms on?", pattern=r"\b60\b|\b1 min")

# counts
q("counts", "How many steps is the servo saver build?", pattern=r"\b7\b|\bseven\b")
q("counts", "how many operations are there for the slot car chassis", pattern=r"\b8\b|\beight\b")
q("counts", "Number of steps for the kite spar connector?", pattern=r"\b6\b|\bsix\b")
q("counts", "How many different tools will I need for the SCG5?", pattern=r"\b8\b|\beight\b")
q("counts", "how many different part numbers go into the KSC3?", pattern=r"\b5\b|\bfive\b")
q("counts", "How many pickup braids does the slot car need?", pattern=r"\b2\b|\btwo\b")

# products_using
q("products_using", "Which of the kits need an arbor press?", pattern=prods("SSV2", "SCG5", "KSC3"))
q("products_using", "what builds use the holding fixture?", pattern=prods("SSV2", "KSC3"), none=["SCG5"])
q("products_using", "Is the nut driver used on more than one kit? Which ones?",
  pattern=prods("SSV2", "SCG5"), none=["KSC3"])
q("products_using", "which products do I need a hobby knife for", pattern=prods("SCG5", "KSC3"), none=["SSV2"])
q("products_using", "Which kits use the M2 screw?", pattern=prods("SSV2", "SCG5", "KSC3"))
q("products_using", "what kit needs a rolling road?", pattern=prods("SCG5"), none=["SSV2", "KSC3"])

# loose_step
q("loose_step", "what tool is it for the bit where the spring cup gets pushed down on the servo saver?",
  all=["arbor press"])
q("loose_step", "On the slot car, which part goes on when you put the gear on the motor shaft?", ids=["p8389"])
q("loose_step", "kite connector: what do I cut the extra plastic off the edges with?", all=["hobby knife"])
q("loose_step", "which step is the one where the crown gear goes on the slot car?", pattern=r"\b5\b|\b50\b")
q("loose_step", "What do I push the carbon tubes into the kite connector sockets with?", all=["arbor press"])
q("loose_step", "what do I use for snapping the links onto the servo saver arms?", all=["ball link pliers"])

# part_ref
q("part_ref", "what is p8393 for?", all=["bushing"])
q("part_ref", "How many of p8383 does the servo saver take?", pattern=r"\b2\b|\btwo\b")
q("part_ref", "whats p8391", all=["bungee"])
q("part_ref", "Which step uses part p8395?", all=["Fasten motor clip"])
q("part_ref", "how many p8390 screws go into the slot car chassis?", pattern=r"\b2\b|\btwo\b")

# refuse
q("refuse", "How long does the kite spar connector take to build?", refuse=True)
q("refuse", "How many seconds is the pull test on the kite connector?", refuse=True)
q("refuse", "what grease should I put on the servo saver spring?", refuse=True)
q("refuse", "What torque do the M2 screws on the slot car get tightened to?", refuse=True)
q("refuse", "How much does the slot car chassis kit cost?", refuse=True)
q("refuse", "What colour does the servo saver come in?", refuse=True)
q("refuse", "What's the assembly order for the RC helicopter rotor head?", refuse=True)
q("refuse", "what motor speed should the slot car reach on the rolling road?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for row in Q:
            f.write(json.dumps(row) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(r["category"] for r in Q)))
