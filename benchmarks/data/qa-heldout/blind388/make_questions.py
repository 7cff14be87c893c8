"""Write questions.jsonl of the blind388 held-out set (run from this folder): 60 questions.

Expectations follow docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def every(*ids: str) -> str:
    """A pattern that needs each product ID as a whole word, anywhere in the answer."""
    return "(?s)^" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = []


def q(category: str, question: str, **expect) -> None:
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (6)
q("first_last", "I've just been put on the DXL3 doser lever bench. What's the very first thing I do?",
  all=["Clamp lever arm"])
q("first_last", "Starting a PFK6 portafilter fork from scratch, which op comes first?", all=["Clamp fork bracket"])
q("first_last", "On the PFK6 routing, what's the op that closes it out?", all=["Switch test"])
q("first_last", "Hands-free fork HFF4: where does the assembly begin?", all=["Mount base plate"])
q("first_last", "What's the last thing that gets done on an HFF4 before it's finished?", all=["Paddle function check"])
q("first_last", "RDL5 ratchet lever, which operation is at the very end of the sequence?", all=["Stroke test"])

# product_tools (5)
q("product_tools", "I'm setting up a bench for the DXL3 doser lever. Which tools do I need to have there?",
  all=["lever fixture", "arbor press", "spring hook", "torque driver", "strap wrench", "actuation test rig"])
q("product_tools", "List every tool the PFK6 fork routing calls for, please.",
  all=["fork fixture", "arbor press", "hex key", "torque driver", "ESD tweezers", "cable tie gun", "continuity tester"])
q("product_tools", "What tooling does building an HFF4 take, start to finish?",
  all=["fork fixture", "torque driver", "glue dispenser", "ESD tweezers", "snap fixture", "continuity tester"])
q("product_tools", "For the RDL5 ratchet doser lever, which tools get used across the whole job?",
  all=["lever fixture", "arbor press", "spring hook", "torque driver", "ball pusher", "actuation test rig"])
q("product_tools", "On the DXL3, is there a tool that's needed in more than one step? Which one?",
  all=["arbor press"], none=["strap wrench", "spring hook", "lever fixture", "actuation test rig"])

# product_parts (4)
q("product_parts", "Kitting for a DXL3 doser lever: which part numbers go in the kit?",
  ids=["p11820", "p11821", "p11822", "p11823", "p11824", "p11825", "p11826"])
q("product_parts", "I need the complete parts list for one PFK6 fork.",
  ids=["p11827", "p11828", "p11829", "p11830", "p11825", "p11831", "p11832", "p11833"])
q("product_parts", "What parts are in an HFF4 hands-free fork? Part numbers please.",
  ids=["p11834", "p11830", "p11825", "p11835", "p11836", "p11831", "p11837"])
q("product_parts", "Which components does the RDL5 ratchet lever use, all of them?",
  ids=["p11838", "p11821", "p11822", "p11824", "p11825", "p11839"])

# before_after (7)
q("before_after", "Before I can put the pawl on a DXL3, which steps have to be finished?",
  all=["Clamp lever arm", "Press pivot bushing", "Fit return spring", "Insert pivot pin"],
  none=["Fit lever knob", "Stroke test"])
q("before_after", "The knob on the DXL3 lever, what does that step wait on directly?",
  all=["Clamp lever arm"], none=["Press pivot bushing", "Fit return spring", "Insert pivot pin", "Attach pawl"])
q("before_after", "Once the pivot bushing is pressed on a DXL3, which step follows straight on from it?",
  all=["Insert pivot pin"], none=["Fit return spring", "Fit lever knob"])
q("before_after", "PFK6 op 50, the micro switch. Everything that has to be done before I get to it?",
  all=["Clamp fork bracket", "Press rubber bumpers", "Set height screw", "Mount fork arms"],
  none=["Route switch cable", "Switch test"])
q("before_after", "Can I press the rubber bumpers into a PFK6 before the height screw has been set?", yes=True)
q("before_after", "On the HFF4, does gluing the felt pads have to wait until the fork arms are screwed on?", yes=False)
q("before_after", "RDL5: the return springs are hooked in. What's the next operation?", all=["Screw on pawl"])

# times (7)
q("times", "How long is the stroke test on a DXL3 supposed to take?", pattern=r"\b90\b|1\.5 min|one and a half min")
q("times", "Adding up all the steps, what's the total build time for one DXL3 doser lever?",
  pattern=r"\b300\b|\b5 min|five min")
q("times", "PFK6 op 40, mounting the fork arms: how much time is allowed for it?", pattern=r"\b50\b")
q("times", "What does the whole PFK6 routing come to in time?", pattern=r"\b240\b|\b4 min|four min")
q("times", "On the RDL5, how long is the bit where the springs get hooked in?", pattern=r"\b60\b|\b1 min|one min")
q("times", "What's the total time for all RDL5 operations together?", pattern=r"\b315\b|5\.25 min|5 min 15")
q("times", "Step 2 of the RDL5, how many seconds?", pattern=r"\b35\b")

# counts (6)
q("counts", "How many steps are there in the DXL3 routing?", pattern=r"\b7\b|\bseven\b")
q("counts", "The HFF4 instruction, how many operations has it got?", pattern=r"\b6\b|\bsix\b")
q("counts", "How many different part numbers go into one RDL5?", pattern=r"\b6\b|\bsix\b")
q("counts", "How many distinct tools does the PFK6 line need altogether?", pattern=r"\b7\b|\bseven\b")
q("counts", "How many screws does one HFF4 take?", pattern=r"\b4\b|\bfour\b")
q("counts", "In the DXL3 routing, how many steps are done on the arbor press?", pattern=r"\b2\b|\btwo\b")

# products_using (6)
q("products_using", "Which of our products need the torque driver somewhere in the build?",
  pattern=every("DXL3", "PFK6", "HFF4", "RDL5"))
q("products_using", "The arbor press is going in for service. Which products does that hold up?",
  pattern=every("DXL3", "PFK6", "RDL5"), none=["HFF4"])
q("products_using", "Fork arms p11830 are short this week. Which products are affected?",
  pattern=every("PFK6", "HFF4"), none=["DXL3", "RDL5"])
q("products_using", "Which products use the return spring p11822?", pattern=every("DXL3", "RDL5"), none=["PFK6", "HFF4"])
q("products_using", "We only have one continuity tester. Which products need it?",
  pattern=every("PFK6", "HFF4"), none=["DXL3", "RDL5"])
q("products_using", "Where is the M3 screw p11825 used, which products?", pattern=every("DXL3", "PFK6", "HFF4", "RDL5"))

# loose_step (6)
q("loose_step", "On the DXL3, which step is the one where the bronze bush goes into the eye of the lever?",
  all=["Press pivot bushing"])
q("loose_step", "The PFK6 op where you tie the wire down along the bracket: what's it called and what tool does it use?",
  all=["Route switch cable", "cable tie gun"])
q("loose_step", "HFF4, the bit where the soft pads get stuck onto the plate. Which step is that?", all=["Glue felt pads"])
q("loose_step", "RDL5, the step where the little ball gets pushed into the hub: what tool do I grab?", all=["ball pusher"])
q("loose_step", "What tool do I use when the grip gets screwed onto the end of the DXL3 lever?", all=["strap wrench"])
q("loose_step", "On PFK6, the step where the fork height gets adjusted, how long does it take?", pattern=r"\b25\b")

# part_ref (5)
q("part_ref", "Found a bag of p11839 on the bench. What is it for?", all=["detent ball"], pattern=r"\bRDL5\b")
q("part_ref", "How many p11828 go into one PFK6?", pattern=r"\b2\b|\btwo\b")
q("part_ref", "Part p11836, what is it and which step fits it?", all=["activation paddle"])
q("part_ref", "How many of p11825 do I need per PFK6?", pattern=r"\b4\b|\bfour\b")
q("part_ref", "Which DXL3 step uses p11823?", all=["Insert pivot pin"])

# refuse (8): the documents do not say
q("refuse", "How long should gluing the felt pads take on an HFF4?", refuse=True)
q("refuse", "What torque do the pawl screws on the DXL3 get tightened to?", refuse=True)
q("refuse", "Which adhesive brand goes on the HFF4 felt pads?", refuse=True)
q("refuse", "What press force does the pivot bushing need on the RDL5?", refuse=True)
q("refuse", "Which tool is used for deburring on the PFK6?", refuse=True)
q("refuse", "Who supplies the micro switch for the PFK6 fork?", refuse=True)
q("refuse", "What's the spring rate of the DXL3 return spring?", refuse=True)
q("refuse", "What happens in step 8 of the RDL5?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    print(len(Q), "questions")
