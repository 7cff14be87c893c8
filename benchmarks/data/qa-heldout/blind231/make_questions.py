"""Write questions.jsonl of the blind231 held-out set (run from this folder)."""
import json
from pathlib import Path


def prods(*ids):
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# first_last 6
q("first_last", "first op on HRS5?", all=["Clamp headrest frame"])
q("first_last", "What's the last thing done to the FTC8 foot switch before it leaves the line?", all=["Function test"])
q("first_last", "SBV3 - which step kicks it off", all=["Place valve body"])
q("first_last", "final op OLA6", all=["Light check"])
q("first_last", "what do we open FTC8 with", all=["Place pedal base"])
q("first_last", "Which operation closes out the headrest tilt module?", all=["Tilt check"])
# product_tools 5
q("product_tools", "tools req'd for HRS5", all=["assembly fixture", "bushing press", "hex key", "glue gun",
  "upholstery stapler", "torque driver", "force gauge"])
q("product_tools", "list every tool used on FTC8 pls", all=["pedal nest", "torque driver", "soldering iron",
  "spring hook", "assembly fixture", "hand roller", "pedal tester"])
q("product_tools", "SBV3 tooling?", all=["valve fixture", "seal pick", "bushing press", "torque driver", "leak tester"])
q("product_tools", "What tools does the operating light arm need?", all=["assembly fixture", "bushing press",
  "fish tape", "torque driver", "lux meter"])
q("product_tools", "tool kit for the cuspidor valve, all ops", all=["valve fixture", "seal pick", "bushing press",
  "torque driver", "leak tester"])
# product_parts 4
q("product_parts", "HRS5 parts list w/ qty", ids=["p1380", "p1381", "p1382", "p1383", "p1384", "p1385", "p1386"])
q("product_parts", "Which parts go into the chair foot switch FTC8?", ids=["p1387", "p1388", "p1383", "p1389",
  "p1390", "p1391", "p1392"])
q("product_parts", "bom SBV3", ids=["p1393", "p1394", "p1395", "p1396", "p1383"])
q("product_parts", "all parts consumed building OLA6?", ids=["p1397", "p1381", "p1399", "p1398"])
# before_after 7
q("before_after", "HRS5 mount cushion - which ops feed straight into it?",
  all=["Fit locking lever", "Stretch upholstery cover"], none=["Tilt check"])
q("before_after", "FTC8: what comes right after op 50?", all=["Apply rubber mat"], none=["Hook return springs"])
q("before_after", "On FTC8, does hooking the return springs have to wait for the cable soldering?", yes=False)
q("before_after", "OLA6 - everything that has to be finished before the lamp head goes on",
  all=["Clamp arm tube", "Press pivot bushings", "Pull cable harness"], none=["Light check"])
q("before_after", "Can the cable harness on OLA6 be pulled before the pivot bushings are pressed?", yes=True)
q("before_after", "FTC8 all ops upstream of Install foot plate",
  all=["Place pedal base", "Mount potentiometer", "Solder cable leads", "Hook return springs"],
  none=["Apply rubber mat", "Function test"])
q("before_after", "SBV3: step done just before the leak test?", all=["Fit solenoid coil"], none=["Insert diaphragm"])
# times 7
q("times", "HRS5 step 4 time?", pattern=r"\b120\b|\b2 ?min")
q("times", "total cycle time HRS5", pattern=r"\b455\b")
q("times", "how long does soldering the cable on the foot switch take", pattern=r"\b75\b")
q("times", "FTC8 total time, all ops summed", pattern=r"\b270\b|\b4\.5 ?min")
q("times", "OLA6 - time to pull the harness through the tube", pattern=r"\b120\b|\b2 ?min")
q("times", "What is the total build time of the OLA6 light arm?", pattern=r"\b360\b|\b6 ?min")
q("times", "time for the upholstery cover on HRS5?", pattern=r"\b90\b|\b1\.5 ?min")
# counts 6
q("counts", "how many steps SBV3", pattern=r"\b5\b")
q("counts", "no. of ops on FTC8", pattern=r"\b7\b")
q("counts", "How many distinct part numbers does HRS5 use?", pattern=r"\b7\b")
q("counts", "How many different tools are used on the OLA6 arm?", pattern=r"\b5\b")
q("counts", "how many O-rings go into one SBV3", pattern=r"\b2\b")
q("counts", "count of tools FTC8 req's", pattern=r"\b7\b")
# products_using 6
q("products_using", "which products use the torque driver", pattern=prods("HRS5", "FTC8", "SBV3", "OLA6"))
q("products_using", "bushing press - used on what?", pattern=prods("HRS5", "SBV3", "OLA6"), none=["FTC8"])
q("products_using", "which products use p1383", pattern=prods("HRS5", "FTC8", "SBV3"), none=["OLA6"])
q("products_using", "Which assemblies call for the pivot bushings?", pattern=prods("HRS5", "OLA6"),
  none=["FTC8", "SBV3"])
q("products_using", "assembly fixture used on which products", pattern=prods("HRS5", "FTC8", "OLA6"), none=["SBV3"])
q("products_using", "who uses the soldering iron", pattern=prods("FTC8"), none=["HRS5", "SBV3", "OLA6"])
# loose_step 6
q("loose_step", "HRS5 - what tool for the bit where the cover gets stapled over the foam?", all=["upholstery stapler"])
q("loose_step", "FTC8, the op where the anti-slip mat gets rolled down - how long?", pattern=r"\b15\b")
q("loose_step", "SBV3 the step where the seal rings get pushed into their grooves, which tool", all=["bushing press"])
q("loose_step", "OLA6: which step is the one where the lamp gets screwed onto the arm?", all=["Mount lamp head"])
q("loose_step", "On the headrest, what part goes in at the gluing step?", ids=["p1384"])
q("loose_step", "FTC8 - the springs between base and pedal, which op is that", all=["Hook return springs"])
# part_ref 5
q("part_ref", "what is p1394", all=["diaphragm"])
q("part_ref", "qty of p1383 on HRS5", pattern=r"\b4\b")
q("part_ref", "p1390 - what is it and how many on FTC8?", all=["return spring"], pattern=r"\b2\b")
q("part_ref", "Which step is p1398 fitted in?", all=["Mount lamp head"])
q("part_ref", "how many p1381 per OLA6", pattern=r"\b2\b")
# refuse 8
for t in ["torque spec for the cushion screws on HRS5?",
          "Who is the supplier of the foot plate on the FTC8?",
          "max allowable leak rate for the SBV3 leak test, ml/min?",
          "how long does the leak test on SBV3 take",
          "glue cure time on the HRS5 foam pad before the cover goes on?",
          "OLA6 light check - what lux value is the pass limit?",
          "unit cost of the headrest tilt module",
          "What solder alloy is used for the cable leads on FTC8?"]:
    q("refuse", t, refuse=True)

Path(__file__).resolve().parent.joinpath("questions.jsonl").write_text(
    "".join(json.dumps(x) + "\n" for x in Q), encoding="utf-8")
print(len(Q))
