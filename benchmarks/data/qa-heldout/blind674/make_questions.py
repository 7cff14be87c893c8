"""Write questions.jsonl of the blind674 held-out set (run from this folder).

Every expectation follows the documents in docs/ as `kb show <ID> --json` prints them
(times in seconds as stored). Written blind: the QA engine was never run on these questions.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*ids):
    """A whole-word pattern that needs every product ID somewhere in the answer."""
    return "(?s)^" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


PRL5_TOOLS = ["V-block fixture", "primer dauber", "sleeve expander", "cylindrical grinder", "arbor press",
              "E-clip pliers", "dial indicator"]
GCB2_TOOLS = ["carrier fixture", "arbor press", "rod alignment gauge", "torque screwdriver", "feeler gauge",
              "spring hook", "cycle tester"]
RCB9_TOOLS = ["carrier fixture", "arbor press", "soft-face mallet", "torque screwdriver", "hex key", "ESD tweezers",
              "feeler gauge", "label test rig"]
TPR6_TOOLS = ["V-block fixture", "primer dauber", "sleeve expander", "arbor press", "E-clip pliers", "micrometer"]

Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (6)
q("first_last", "I've got an installer on the phone who is about to start a PRL5 platen roller. "
  "What's the very first thing he should do?", all=["Load roller shaft"])
q("first_last", "Customer is finishing a batch of PRL5 rollers and asks which operation closes out the routing.",
  all=["Check runout"])
q("first_last", "Installer building the GCB2 guillotine blade carrier wants to know what the last job on it is.",
  all=["Cycle test"])
q("first_last", "New tech on the rotary cutter carrier RCB9 - where does the assembly start?",
  all=["Mount carrier housing"])
q("first_last", "Same caller, RCB9 again: which step is the final one before the carrier ships?",
  all=["Run cut test"])
q("first_last", "For the linerless roller TPR6, what operation do they end with?", all=["Measure diameter"])

# product_tools (5)
q("product_tools", "The line for PRL5 is being set up from scratch. Could you list every tool the installer "
  "needs for the whole roller?", all=PRL5_TOOLS)
q("product_tools", "Installer is kitting a workbench for the GCB2 blade carrier. Which tools does that build use, "
  "start to finish?", all=GCB2_TOOLS)
q("product_tools", "They're moving RCB9 assembly to another cell - what tooling has to go with it?", all=RCB9_TOOLS)
q("product_tools", "Quick one from the field: what tools are used on the TPR6 roller?", all=TPR6_TOOLS)
q("product_tools", "The customer builds both platen rollers, PRL5 and TPR6, at one station. Which tools does "
  "that station need to cover the two of them?", all=sorted(set(PRL5_TOOLS) | set(TPR6_TOOLS)))

# product_parts (4)
q("product_parts", "Purchasing wants the full part list for one PRL5 platen roller, with part numbers please.",
  ids=["p16580", "p16581", "p16582", "p16583", "p16584", "p16585"])
q("product_parts", "Installer needs to pick parts for a GCB2 carrier. What part numbers go into it?",
  ids=["p16586", "p16587", "p16588", "p16589", "p16590", "p16591", "p16592"])
q("product_parts", "Which parts make up the RCB9 rotary cutter blade carrier?",
  ids=["p16593", "p16594", "p16595", "p16596", "p16590", "p16597"])
q("product_parts", "Customer is checking stock before building TPR6 rollers. What parts does the build consume?",
  ids=["p16598", "p16585", "p16599", "p16582", "p16584"])

# before_after (7)
q("before_after", "On the PRL5 roller, the installer is ready to grind the sleeve down to size. Which operations "
  "all have to be finished before that grinding can start?",
  all=["Load roller shaft", "Prime shaft core", "Slide on sleeve"], none=["Press bearings", "Fit drive gear",
                                                                          "Check runout"])
q("before_after", "PRL5 again: once the bearings are pressed on, what's the very next operation?",
  all=["Fit drive gear"], none=["Prime shaft core", "Slide on sleeve", "Grind sleeve"])
q("before_after", "Caller on GCB2 says the return spring is next on his list. Which steps feed directly into "
  "fitting that spring?", all=["Insert guide rods", "Set blade gap"], none=["Attach cam follower", "Cycle test"])
q("before_after", "The GCB2 installer wants to mount the cutter blade first. Does that operation have to wait "
  "until the guide bushings are pressed in?", yes=False)
q("before_after", "On the RCB9, the drive motor has just been fastened. What does the installer do right after?",
  all=["Connect motor lead"], none=["Press spindle bearing", "Insert blade spindle", "Fit rotary blade"])
q("before_after", "RCB9 question: before anyone adjusts the blade mesh against the anvil, what has to be done "
  "already? Everything, not just the step before.",
  all=["Mount carrier housing", "Press spindle bearing", "Insert blade spindle", "Fit rotary blade",
       "Install drive motor", "Connect motor lead"], none=["Run cut test"])
q("before_after", "TPR6 roller: the non-stick sleeve is on. Which operation follows it?",
  all=["Press bearings"], none=["Load shaft", "Measure diameter"])

# times (7)
q("times", "How long should step 4 on the PRL5 take? The installer thinks his grinder is slow.",
  pattern=r"\b150\b|2\.5 min")
q("times", "Planner wants the total assembly time for one PRL5 platen roller, all steps added up.",
  pattern=r"\b570\b|9\.5 min")
q("times", "On GCB2, how much time is allowed for setting the gap between the blade and the counter blade?",
  pattern=r"\b95\b")
q("times", "What's the overall time to build one GCB2 blade carrier?", pattern=r"\b470\b")
q("times", "Installer asks about GCB2 step 7 - what's the standard time for it?", pattern=r"\b35\b")
q("times", "TPR6: how long is the operation where the non-stick sleeve is pulled over the core?",
  pattern=r"\b120\b|\b2 min")
q("times", "Customer wants to know the total build time of a TPR6 linerless roller.", pattern=r"\b390\b|6\.5 min")

# counts (6)
q("counts", "How many steps are there in the PRL5 routing?", pattern=r"\b7\b|\bseven\b")
q("counts", "Installer wants to know how many operations the RCB9 carrier has in total.", pattern=r"\b8\b|\beight\b")
q("counts", "TPR6 roller - how many steps is that job?", pattern=r"\b6\b|\bsix\b")
q("counts", "For GCB2, how many different tools does the installer have to have on hand?", pattern=r"\b7\b|\bseven\b")
q("counts", "How many distinct tools show up in the RCB9 instruction?", pattern=r"\b8\b|\beight\b")
q("counts", "Counting part numbers, not pieces: how many different parts go into a TPR6?", pattern=r"\b5\b|\bfive\b")

# products_using (6)
q("products_using", "Our torque screwdriver is out for calibration. Which products does that hold up?",
  pattern=both("GCB2", "RCB9"), none=["PRL5", "TPR6"])
q("products_using", "Customer is short on flanged ball bearings p16582. Which of our products use that bearing?",
  pattern=both("PRL5", "TPR6"), none=["GCB2", "RCB9"])
q("products_using", "If the arbor press goes down, which products can't be built?",
  pattern=both("PRL5", "GCB2", "RCB9", "TPR6"))
q("products_using", "Which assemblies take the M3 pan head screws p16590?",
  pattern=both("GCB2", "RCB9"), none=["PRL5", "TPR6"])
q("products_using", "The feeler gauge is missing from the cell. Which products need one?",
  pattern=both("GCB2", "RCB9"), none=["PRL5", "TPR6"])
q("products_using", "A supplier recalled a lot of silicone primer. Which products use the primer?",
  pattern=both("PRL5", "TPR6"), none=["GCB2", "RCB9"])

# loose_step (6)
q("loose_step", "On the PRL5, the bit where they wipe primer over the knurled core - what do they apply it with?",
  all=["primer dauber"])
q("loose_step", "GCB2: when the installer hooks the spring in between the carrier plate and the frame, which "
  "part number is that spring?", ids=["p16591"])
q("loose_step", "RCB9, the step where the motor cable gets plugged into the sensor board. What tool does he use?",
  all=["ESD tweezers"])
q("loose_step", "TPR6: the step where the clips get snapped in next to the bearings, how long is that supposed to take?",
  pattern=r"\b30\b|0\.5 min|half a minute")
q("loose_step", "On GCB2, the test where the carrier is run through fifty cuts - what equipment is that done on?",
  all=["cycle tester"])
q("loose_step", "RCB9: when the blade spindle gets knocked through the bearing until the collar sits, what does the "
  "installer hit it with?", all=["soft-face mallet"])

# part_ref (5)
q("part_ref", "Warehouse found a bin labelled p16583. What is that part and what is it used for?",
  all=["drive gear"])
q("part_ref", "How many of p16590 does one GCB2 need?", pattern=r"\b3\b|\bthree\b")
q("part_ref", "Building TPR6: how many pieces of p16584 go into one roller?", pattern=r"\b2\b|\btwo\b")
q("part_ref", "Installer is holding p16595 and isn't sure what it is. Can you tell him?", all=["blade spindle"])
q("part_ref", "Which operation on the RCB9 uses p16597?", all=["Install drive motor"])

# refuse (8)
q("refuse", "Planner needs the total assembly time of one RCB9 rotary cutter carrier. How long is it?", refuse=True)
q("refuse", "Installer asks what torque the M3 screws on the GCB2 cutter blade should be tightened to.", refuse=True)
q("refuse", "What Shore hardness is the silicone sleeve on the PRL5 roller?", refuse=True)
q("refuse", "Who supplies the drive motor in the RCB9?", refuse=True)
q("refuse", "Which grinding wheel grit do they use when the PRL5 sleeve is ground?", refuse=True)
q("refuse", "Customer wants the assembly steps for the thermal print head TPH3. What are they?", refuse=True)
q("refuse", "On GCB2, what gap value should the feeler gauge read between the blade and the counter blade?",
  refuse=True)
q("refuse", "What happens at step 9 of the TPR6 roller?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(r["category"] for r in Q)))
