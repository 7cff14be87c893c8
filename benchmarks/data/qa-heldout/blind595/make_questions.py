"""Write questions.jsonl of the blind595 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
Products: DLV4 (grinder dosing lever), HGT7 (hopper gate), HSS3 (hopper shut-off slide, no times,
document order), DFL9 (doser flap).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def every(*ids: str) -> str:
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = []


def q(category: str, question: str, **expect) -> None:
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (6)
q("first_last", "what do we start with on the dlv4", all=["Clamp lever housing"])
q("first_last", "grinder dosing lever, whats the closing operation", all=["Click test"])
q("first_last", "last thing done on a hgt7 gate?", all=["Gate function check"])
q("first_last", "hss3 first op pls", all=["Clamp slide housing"])
q("first_last", "which step kicks off the doser flap dfl9", all=["Clamp doser chamber"])
q("first_last", "dfl9 - what do we finish with", all=["Sweep test"])

# product_tools (5)
q("product_tools", "what tools do i need at the station for dlv4",
  all=["lever fixture", "arbor press", "shaft guide", "spring hook", "torque driver", "click counter"])
q("product_tools", "tool list for the hopper gate hgt7",
  all=["gate nest", "rail guide", "grease brush", "arbor press", "torque driver", "gasket roller"])
q("product_tools", "which tooling does the shut off slide hss3 take",
  all=["slide fixture", "rail guide", "grease brush", "tweezers", "pin punch", "torque driver", "inspection lamp"])
q("product_tools", "all the tools for dfl9?",
  all=["lever fixture", "arbor press", "spring hook", "flap pliers", "torque driver", "hex key", "dose scale"])
q("product_tools", "on hgt7 what tool do i grab for putting the detent ball in", all=["arbor press"])

# product_parts (4)
q("product_parts", "parts list for dlv4",
  ids=["p15260", "p15261", "p15262", "p15263", "p15264", "p15265", "p15266"])
q("product_parts", "what parts go into the hgt7 hopper gate",
  ids=["p15270", "p15271", "p15272", "p15273", "p15274", "p15275", "p15276", "p15277", "p15265"])
q("product_parts", "which part numbers do i need to kit for hss3",
  ids=["p15278", "p15271", "p15272", "p15275", "p15274", "p15279", "p15273"])
q("product_parts", "bom for the doser flap dfl9 please",
  ids=["p15268", "p15261", "p15263", "p15269", "p15267", "p15265"])

# before_after (8)
q("before_after", "dlv4: what has to be done right before mounting the dosing lever",
  all=["Insert lever shaft", "Fit return spring"], none=["Press ratchet pawl", "Click test"])
q("before_after", "after the pivot bushing is pressed on dlv4 whats next",
  all=["Insert lever shaft"], none=["Fit return spring", "Click test"])
q("before_after", "can i do op 60 on hgt7 before the gate knob is on", yes=False)
q("before_after", "does grease rails have to be done before press detent ball on the hgt7", yes=False)
q("before_after", "everything that must be finished before the collar gasket goes in, hgt7",
  all=["Load gate frame", "Insert slide plate", "Grease rails", "Press detent ball", "Fit gate knob",
       "Mount hopper collar"],
  none=["Gate function check"])
q("before_after", "dfl9 what comes straight after inserting the sweep flap",
  all=["Screw flap cover", "Adjust dose stop"], none=["Clamp doser chamber"])
q("before_after", "what needs to be done before the sweep test can start on dfl9",
  all=["Screw flap cover", "Adjust dose stop"])
q("before_after", "hss3 which step follows greasing the guide", all=["Fit detent"], none=["Insert slide plate"])

# times (7)
q("times", "total time for one dlv4", pattern=r"\b315\b|5\s*min\w*\s*(and\s*)?15|5:15|5\.25\s*min")
q("times", "how long is the click test on dlv4", pattern=r"\b90\b|1\.5\s*min|1\s*min\w*\s*(and\s*)?30")
q("times", "dlv4 how long for pressing the pawl on", pattern=r"\b45\b")
q("times", "hgt7 op 60 time?", pattern=r"\b50\b")
q("times", "whats the sum of all step times for the hopper gate", pattern=r"\b245\b|4\s*min\w*\s*(and\s*)?5\b|4:05")
q("times", "how many seconds does a dfl9 take all in", pattern=r"\b510\b|8\.5\s*min|8:30|8\s*min\w*\s*(and\s*)?30")
q("times", "how long does adjusting the dose stop take on the flap", pattern=r"\b120\b|\b2\s*min")

# counts (6)
q("counts", "how many steps in the dlv4 routing", pattern=r"\b7\b|\bseven\b")
q("counts", "number of operations for hgt7", pattern=r"\b8\b|\beight\b")
q("counts", "how many diferent parts on the hss3", pattern=r"\b7\b|\bseven\b")
q("counts", "how many tools does dfl9 use", pattern=r"\b7\b|\bseven\b")
q("counts", "how many different tools on hgt7", pattern=r"\b6\b|\bsix\b")
q("counts", "how many different part numbers go into dfl9", pattern=r"\b6\b|\bsix\b")

# products_using (6)
q("products_using", "which products use the arbor press", pattern=every("dlv4", "hgt7", "dfl9"), none=["hss3"])
q("products_using", "rail guide, which products is it on", pattern=every("hgt7", "hss3"), none=["dlv4", "dfl9"])
q("products_using", "where do the m4 screws get used", pattern=every("dlv4", "hgt7", "dfl9"), none=["hss3"])
q("products_using", "which products take the return spring", pattern=every("dlv4", "dfl9"), none=["hgt7", "hss3"])
q("products_using", "torque driver - which products need it", pattern=every("dlv4", "hgt7", "hss3", "dfl9"))
q("products_using", "what products is p15273 used in", pattern=every("hgt7", "hss3"), none=["dlv4", "dfl9"])

# loose_step (6)
q("loose_step", "on dlv4 the bit where the bronze bushing gets pressed in, which step is that",
  all=["Press pivot bushing"])
q("loose_step", "dlv4 when does the arm get screwed onto the shaft", all=["Mount dosing lever"])
q("loose_step", "hgt7 whats the step where the seal gets rolled into the collar", all=["Fit collar gasket"])
q("loose_step", "hss3 which step drops the little ball and spring in", all=["Fit detent"])
q("loose_step", "on the shut off slide where do we use the punch", all=["Drive stop pin"])
q("loose_step", "dfl9 which step sets it to 7 g", all=["Adjust dose stop"])

# part_ref (5)
q("part_ref", "what is p15264", pattern=r"lever arm")
q("part_ref", "how many p15265 go into one hgt7", pattern=r"\b4\b|\bfour\b")
q("part_ref", "p15279 whats that for", all=["stop pin"])
q("part_ref", "where does p15269 go in", all=["sweep flap"], pattern=r"\bdfl9\b")
q("part_ref", "how many of part p15261 does the dfl9 need", pattern=r"\b2\b|\btwo\b")

# refuse (8)
q("refuse", "how long does it take to build one hss3", refuse=True)
q("refuse", "what torque for the screws on the hopper collar", refuse=True)
q("refuse", "whats the cycle time target for the dlv4 line", refuse=True)
q("refuse", "who supplies the dosing lever arm", refuse=True)
q("refuse", "what colour is the gate knob", refuse=True)
q("refuse", "steps for the grind adjuster collar gac2", refuse=True)
q("refuse", "which station does the sweep test run on", refuse=True)
q("refuse", "how many hgt7 gates do we build per shift", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(r["category"] for r in Q)))
