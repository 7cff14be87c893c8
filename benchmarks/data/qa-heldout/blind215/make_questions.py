"""Write questions.jsonl of the blind215 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (6)
q("first_last", "Hi, sorry if this is basic: what's the very first thing you do when building the damper actuator bracket DAB4?",
  all=["Clamp bracket blank"])
q("first_last", "Which operation closes out DAB4, the one done at the very end?", all=["Final inspection"])
q("first_last", "For the thermostat base plate TBQ3, where do I start?", all=["Load base plate"])
q("first_last", "What's the last job on TBQ3 before it leaves the station?", all=["Continuity test"])
q("first_last", "On the fan coil drain pan (FCD2 I think), which step comes first?", all=["Position drain pan"])
q("first_last", "And how does FCD2 finish, what is the final operation?", all=["Leak test"])

# product_tools (5)
q("product_tools", "Could you list all the tools I'll need for the damper actuator bracket DAB4?",
  all=["bracket fixture", "clinch press", "arbor press", "torque driver", "label printer", "go/no-go gauge"])
q("product_tools", "What equipment do I have to gather for assembling TBQ3, the whole set please?",
  all=["nest fixture", "arbor press", "insert tool", "harness comb", "gasket roller", "torque driver",
       "label printer", "continuity tester"])
q("product_tools", "Which tools are used on the fan coil drain pan from start to finish?",
  all=["pan fixture", "arbor press", "sealant gun", "pressure roller", "torque driver", "leak test rig"])
q("product_tools", "Does the drain pan FCD2 need a sealant gun at some point?", yes=True)
q("product_tools", "Is a clinch press needed anywhere on the thermostat base plate TBQ3?", yes=False)

# product_parts (4)
q("product_parts", "What part numbers go into DAB4? I need the full list for the kit.",
  ids=["p7780", "p7781", "p7782", "p7783", "p7784", "p7785", "p7790", "p7791"])
q("product_parts", "Can you tell me every part used on the thermostat base plate?",
  ids=["p7786", "p7787", "p7788", "p7789", "p7792", "p7793", "p7794", "p7791"])
q("product_parts", "Which parts do I need on hand to build one FCD2 drain pan?",
  ids=["p7795", "p7796", "p7797", "p7798", "p7799", "p7790"])
q("product_parts", "When mounting the actuator adapter on DAB4, what parts get fitted in that step?",
  ids=["p7784", "p7790"])

# before_after (7)
q("before_after", "Before I can mount the actuator adapter on DAB4, which steps must all be done (not only the one just before)?",
  all=["Clamp bracket blank", "Press clinch nuts", "Insert shaft bushing", "Fit anti-rotation pin"])
q("before_after", "On DAB4, what step follows directly after inserting the shaft bushing?",
  all=["Fit anti-rotation pin"], none=["Press clinch nuts", "Attach grounding strap"])
q("before_after", "Which step has to be finished right before the anti-rotation pin goes in on DAB4?",
  all=["Insert shaft bushing"], none=["Press clinch nuts"])
q("before_after", "For TBQ3, what needs to be done immediately before screwing on the PCB carrier?",
  all=["Route wiring harness", "Fit foam gasket"], none=["Apply ID label", "Continuity test"])
q("before_after", "On the thermostat base plate, does fitting the foam gasket have to wait until the terminal block is pressed?",
  yes=False)
q("before_after", "Once the base plate of TBQ3 is loaded, which operations can come straight after it?",
  all=["Press terminal block", "Set mounting inserts"], none=["Continuity test"])
q("before_after", "In the FCD2 drain pan job, what do I do right after running the sealant bead?",
  all=["Fit insulation pad"], none=["Press drain spigot", "Leak test"])

# times (7)
q("times", "Roughly how long does one DAB4 bracket take in total?", pattern=r"\b325\b")
q("times", "What's the total assembly time for the thermostat base plate TBQ3?", pattern=r"\b450\b|7\.5 min")
q("times", "How long is step 5 on the damper actuator bracket?", pattern=r"\b90\b|1\.5 min")
q("times", "On TBQ3, how much time is allowed for the bit where the wiring harness gets routed?",
  pattern=r"\b120\b|\b2 min")
q("times", "How many seconds for pressing in the clinch nuts on DAB4?", pattern=r"\b45\b")
q("times", "How long does sticking the foam gasket on take for TBQ3?", pattern=r"\b30\s*s|\b30 sec|0\.5 min|half a minute")
q("times", "What's the time for attaching the grounding strap on the DAB4 bracket?", pattern=r"\b40\b")

# counts (6)
q("counts", "How many steps are there in the DAB4 routing?", pattern=r"\b8\b|\beight\b")
q("counts", "How many operations does the fan coil drain pan have?", pattern=r"\b6\b|\bsix\b")
q("counts", "How many different tools does TBQ3 need?", pattern=r"\b8\b|\beight\b")
q("counts", "How many distinct tools are used for the damper actuator bracket?", pattern=r"\b6\b|\bsix\b")
q("counts", "How many different part numbers are in the FCD2 drain pan?", pattern=r"\b6\b|\bsix\b")
q("counts", "How many different parts go into the thermostat base plate?", pattern=r"\b8\b|\beight\b")

# products_using (6)
q("products_using", "Which products need the torque driver?", all=["DAB4", "TBQ3", "FCD2"])
q("products_using", "Which of our products use the arbor press?", all=["DAB4", "TBQ3", "FCD2"])
q("products_using", "Where is the label printer used, which products?", all=["DAB4", "TBQ3"], none=["FCD2"])
q("products_using", "Which products is part p7790 used in?", all=["DAB4", "FCD2"], none=["TBQ3"])
q("products_using", "The ID label p7791, which products take it?", all=["DAB4", "TBQ3"], none=["FCD2"])
q("products_using", "I saw a sealant gun on the rack, which product is that one for?",
  all=["FCD2"], none=["DAB4", "TBQ3"])

# loose_step (6)
q("loose_step", "On DAB4, which step is the one where the nylon sleeve goes into the middle hole?",
  all=["shaft bushing"])
q("loose_step", "For the thermostat plate, the part where the cables get laid out and plugged in, what tool do they use there?",
  all=["harness comb"])
q("loose_step", "When they fill the drain pan with water to look for drips, what equipment is that done with?",
  all=["leak test rig"])
q("loose_step", "How long is the earthing strap bit on the damper bracket?", pattern=r"\b40\b")
q("loose_step", "On TBQ3, the step where the little brass threaded bits are heat-set into the bosses, which tool is that?",
  all=["insert tool"])
q("loose_step", "On FCD2, what tool is used for the bit where the insulation gets stuck under the pan?",
  all=["pressure roller"])

# part_ref (5)
q("part_ref", "What is p7783 for?", all=["anti-rotation pin"])
q("part_ref", "How many of part p7781 go on one DAB4?", pattern=r"\b4\b|\bfour\b")
q("part_ref", "Sorry, what exactly is p7799?", all=["hanger bracket"])
q("part_ref", "How many p7794 screws does a TBQ3 take?", pattern=r"\b3\b|\bthree\b")
q("part_ref", "In which step is p7792 fitted?", all=["foam gasket"])

# refuse (8): the documents cannot answer these
q("refuse", "How long does the leak test on the fan coil drain pan take?", refuse=True)
q("refuse", "What's the total build time of one FCD2 drain pan?", refuse=True)
q("refuse", "What torque should the screws on the DAB4 adapter plate be tightened to?", refuse=True)
q("refuse", "What temperature should the insert tool be set to for the brass inserts on TBQ3?", refuse=True)
q("refuse", "Who supplies the wiring harness for the thermostat base plate?", refuse=True)
q("refuse", "How many DAB4 brackets are we supposed to build per shift?", refuse=True)
q("refuse", "How long does the silicone sealant on the drain pan need to cure before the leak test?", refuse=True)
q("refuse", "What's the first step on the condensing unit CU12?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for row in Q:
            f.write(json.dumps(row) + "\n")
    from collections import Counter
    print(len(Q), Counter(r["category"] for r in Q))
