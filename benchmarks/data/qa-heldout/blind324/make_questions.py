"""Write questions.jsonl of the blind324 held-out set (run from this folder).

Each question is written by hand; expectations follow docs/ as `kb show <ID> --json` prints them
(times in seconds as stored). Products: RSB6 (md), DWM8 (xlsx), SBH3 (docx, no times), WMX5 (txt).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def having(*ids: str) -> str:
    """A pattern that needs every product ID as a whole word, in any order."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = []


def q(category: str, question: str, **expect) -> None:
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (6)
q("first_last", "I've got a tech at the side brush cell who is new on the RSB6. What's the very first thing he does?",
  all=["Mount brush hub"])
q("first_last", "Caller from the drive wheel line says the module is almost done. On DWM8, what's the final operation before it leaves the station?",
  all=["Run-in test"])
q("first_last", "Someone is setting up for a run of SBH3 gearboxes and wants to know which operation the build starts with.",
  all=["Mount gearbox base"])
q("first_last", "A technician on the caster modules is asking: what's the last thing done on a WMX5?",
  all=["Swivel check"])
q("first_last", "Quick one from the brush cell - how does the RSB6 routing end, which step closes it out?",
  all=["Balance check"])
q("first_last", "New operator at the drive wheel module bench. Where does the DWM8 sequence begin?",
  all=["Load gearbox housing"])

# product_tools (5)
q("product_tools", "Our tech is pulling tools from the crib before a shift on the RSB6 side brush. Can you list every tool the routing calls for?",
  all=["hub fixture", "tuft press", "trimming shears", "clip pliers", "torque screwdriver", "balance tester"])
q("product_tools", "The drive wheel module station is being moved to another bay. Which tools have to go with it for DWM8?",
  all=["module fixture", "arbor press", "torque screwdriver", "gear tweezers", "soldering iron", "spring hook", "motor test bench"])
q("product_tools", "A technician is kitting a workstation for the SBH3 gearbox. What tools does she need there?",
  all=["assembly fixture", "motor press", "soldering iron", "gear tweezers", "clip pliers", "torque screwdriver", "bench power supply"])
q("product_tools", "For the caster wheel module WMX5, which tools are used across the whole assembly?",
  all=["caster fixture", "arbor press", "grease dispenser", "clip pliers", "torque gauge"], none=["torque screwdriver"])
q("product_tools", "Tech on the SBH3 says he's at the last step and can't find what to use. What tool does step 7 need?",
  all=["bench power supply"])

# product_parts (4)
q("product_parts", "Stores wants to pick a full kit for one RSB6 side brush. Which part numbers go into it?",
  ids=["p10740", "p10741", "p10742", "p10743", "p10744"])
q("product_parts", "I need the complete parts list for the DWM8 drive wheel module, part numbers please.",
  ids=["p10745", "p10746", "p10747", "p10748", "p10749", "p10750", "p10751", "p10752", "p10742"])
q("product_parts", "Planner on the phone: what parts are consumed when we build an SBH3 gearbox?",
  ids=["p10753", "p10754", "p10755", "p10756", "p10744", "p10742"])
q("product_parts", "Which components does the caster wheel module WMX5 take? The tech wants every part number.",
  ids=["p10757", "p10758", "p10759", "p10749", "p10744"])

# before_after (7)
q("before_after", "On the RSB6, the operator wants to put the cover cap on. Which steps feed directly into fastening the cover cap?",
  all=["Trim bristles", "Fit retaining clip"], none=["Balance check"])
q("before_after", "Side brush RSB6: once the retaining clip is snapped in, what's the step that comes right after it?",
  all=["Fasten cover cap"], none=["Insert bristle tufts"])
q("before_after", "A tech on DWM8 is about to fit the gear train. What has to be finished, all the way back, before he can do that?",
  all=["Load gearbox housing", "Press bearings", "Insert wheel axle", "Mount drive motor"],
  none=["Solder encoder board", "Mount drive wheel", "Run-in test", "Hook suspension spring"])
q("before_after", "Drive wheel module question: does soldering the encoder board have to wait until the bearings are pressed?",
  yes=False)
q("before_after", "For DWM8, which operations must be complete immediately before the run-in test can start?",
  all=["Solder encoder board", "Hook suspension spring"])
q("before_after", "Caster module WMX5 - the guy wants to push the axle pin in. Everything that must already be done before that?",
  all=["Press wheel bearings", "Grease axle pin", "Load caster fork"], none=["Fit retaining clip", "Swivel check"])
q("before_after", "On the SBH3 gearbox, after the motor leads are soldered, what does the operator do next?",
  all=["Place worm gear"], none=["Close gearbox lid"])

# times (7)
q("times", "How long should step 2 take on the RSB6 side brush? Tech thinks he's slow.",
  pattern=r"\b90\b|\b1\.5\s*min")
q("times", "Industrial engineering asks for the total work content of one RSB6 side brush, all steps added up.",
  pattern=r"\b365\b|\b6\s*min\w*\W+(and\s+)?5\s*s")
q("times", "RSB6: the balance check seems to drag. What's the standard time for it?",
  pattern=r"\b120\b|\b2\s*min")
q("times", "On the DWM8 sheet, how much time is allowed for op 30?",
  pattern=r"\b25\b")
q("times", "What does the whole drive wheel module DWM8 add up to in assembly time?",
  pattern=r"\b380\b|\b6\s*min\w*\W+(and\s+)?20\s*s")
q("times", "Supervisor at the caster line wants to know the total time to build one WMX5.",
  pattern=r"\b255\b|\b4\s*min\w*\W+(and\s+)?15\s*s")
q("times", "For WMX5, how long does greasing the pin take?",
  pattern=r"\b20\b")

# counts (6)
q("counts", "How many steps are there in the RSB6 side brush routing?",
  pattern=r"\b6\b|\bsix\b")
q("counts", "A tech asks how many different tools the DWM8 build needs in total.",
  pattern=r"\b7\b|\bseven\b")
q("counts", "Count of operations in the SBH3 gearbox instruction, please?",
  pattern=r"\b7\b|\bseven\b")
q("counts", "On the caster wheel module WMX5, how many different part numbers are used?",
  pattern=r"\b5\b|\bfive\b")
q("counts", "When they mount the drive motor on DWM8, how many screws hold it down?",
  pattern=r"\b4\b|\bfour\b")
q("counts", "SBH3 gearbox: how many distinct tools show up in the whole instruction?",
  pattern=r"\b7\b|\bseven\b")

# products_using (6)
q("products_using", "We're sending a torque screwdriver out for calibration. Which products will be affected?",
  pattern=having("RSB6", "DWM8", "SBH3"), none=["WMX5"])
q("products_using", "The arbor press is down for maintenance this afternoon. Which of our products need it?",
  pattern=having("DWM8", "WMX5"), none=["RSB6", "SBH3"])
q("products_using", "Tech lost the clip pliers. Which products can't be built without them?",
  pattern=having("RSB6", "SBH3", "WMX5"), none=["DWM8"])
q("products_using", "Which products have a soldering step with the soldering iron?",
  pattern=having("DWM8", "SBH3"), none=["RSB6", "WMX5"])
q("products_using", "We're short on the M2 screws, p10742. What products use them?",
  pattern=having("RSB6", "DWM8", "SBH3"), none=["WMX5"])
q("products_using", "Purchasing asks which products the ball bearings p10749 go into.",
  pattern=having("DWM8", "WMX5"), none=["RSB6", "SBH3"])

# loose_step (6)
q("loose_step", "On the RSB6, what does the tech use for the bit where the bristles get cut down to length?",
  all=["trimming shears"])
q("loose_step", "DWM8 - how long is allowed for the part where the spring gets hooked onto the swing arm?",
  pattern=r"\b20\b")
q("loose_step", "SBH3: when the gear on the motor shaft gets clipped so it can't come off, what tool is that?",
  all=["clip pliers"])
q("loose_step", "What's used on the WMX5 when they put grease on the pin?",
  all=["grease dispenser"])
q("loose_step", "RSB6 question: pushing the tufts into the hub arms - which tool does that?",
  all=["tuft press"])
q("loose_step", "On the SBH3, what tool goes with the step where the motor is pressed into its pocket?",
  all=["motor press"])

# part_ref (5)
q("part_ref", "A tech found a bag labelled p10747 at the drive wheel bench. What is that part?",
  all=["spur gear set"])
q("part_ref", "How many of p10741 go into one RSB6 side brush?",
  pattern=r"\b3\b|\bthree\b")
q("part_ref", "What's p10759 and which product is it for?",
  all=["axle pin"], pattern=r"\bWMX5\b")
q("part_ref", "On the SBH3 gearbox, how many pieces of p10742 are used?",
  pattern=r"\b3\b|\bthree\b")
q("part_ref", "Someone asks what p10756 is.",
  all=["lid"])

# refuse (8), no part IDs
q("refuse", "Industrial engineering wants the total assembly time for one SBH3 gearbox. What is it?", refuse=True)
q("refuse", "How many seconds does the spin test on the SBH3 take?", refuse=True)
q("refuse", "What torque should the M2 screw on the RSB6 cover cap be tightened to?", refuse=True)
q("refuse", "Who is the supplier of the drive motor used in DWM8?", refuse=True)
q("refuse", "Which grease type is specified for the axle pin on the WMX5?", refuse=True)
q("refuse", "What's the gauge length the RSB6 bristles are trimmed to, in millimetres?", refuse=True)
q("refuse", "What rated voltage is the SBH3 gearbox run at during the spin test?", refuse=True)
q("refuse", "How many operators are planned on the WMX5 caster line per shift?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for row in Q:
            f.write(json.dumps(row, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(r["category"] for r in Q)))
