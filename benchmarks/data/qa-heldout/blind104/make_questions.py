"""Write questions.jsonl for held-out set blind104 (written blind; expectations from the documents and `kb show`)."""
import json
from pathlib import Path


def both(*products):
    """Whole-word pattern: every named product appears somewhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{p}\b)" for p in products)


Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# first_last (6) - connectors are in document order
q("first_last", "what do you start with on the cm16 connector?", all=["Break off"])
q("first_last", "cm19 first op", all=["Carrier tape break-off"])
q("first_last", "Which operation closes out the process for connector cm13?", all=["Withstand voltage test"])
q("first_last", "whats the very last thing done to a cm7", all=["air blow"])
q("first_last", "When building connector cm2, which operation comes first?", all=["Install contact"])
q("first_last", "first step cm4?", all=["Laser marking"])

# product_tools (5)
q("product_tools", "Which tools do I need for the whole prv1 valve?",
  all=["O-ring tool", "pressing tool", "general tool", "thread tightening tool"])
q("product_tools", "list every tool and gauge used across the cm17 process",
  all=["go/no-go gauge", "test fixture", "DP series"])
q("product_tools", "tools for cm16?",
  all=["hand press", "press-fit fixture", "rubber hammer", "soldering iron", "continuity tester"])
q("product_tools", "What equipment has to be at the station to build a cm13 start to finish?",
  all=["electric screwdriver", "withstand voltage fixture"])
q("product_tools", "i'm setting up for cm14, what tools will i be using?",
  all=["electric screwdriver", "withstand voltage fixture", "wrench"])

# product_parts (4) - exact sets of part IDs
q("product_parts", "Give me the full parts list for prv1 with part numbers.",
  ids=[f"p{n}" for n in range(201, 213)])
q("product_parts", "which part numbers go into cm13", ids=["p12", "p56", "p2", "p84"])
q("product_parts", "What parts make up connector cm2? Just the components, leave the inspection tooling out.",
  ids=["p10", "p11", "p52", "p44"])
q("product_parts", "cm8 parts only (no tooling, no press) - part numbers please", ids=["p40", "p41", "p15"])

# before_after (7)
q("before_after", "On prv1, which operations feed directly into op 110, the stem assembly install?",
  all=["Insert valve stem", "Press-fit guide bushing"],
  none=["Install seat O-ring", "Install diaphragm", "Install spring seat"])
q("before_after", "Everything that has to be done before the diaphragm can go in on the prv1 valve?",
  all=["Tighten lock nut", "Install stem assembly", "Insert valve stem", "Press-fit guide bushing", "Install stem O-ring"],
  none=["Install seat O-ring", "Press-fit valve seat", "Install spring seat", "Pre-tighten bonnet", "Apply torque"])
q("before_after", "prv1: once the spring assembly is on, what can be done next?",
  all=["Pre-tighten bonnet", "Apply torque"],
  none=["Tighten lock nut", "Install diaphragm", "Install spring seat"])
q("before_after", "Does the stem O-ring (op 80) have to be fitted before the diaphragm goes in (op 30) on prv1?", yes=True)
q("before_after", "prv1 - is pressing the valve seat in a prerequisite for applying torque to the bonnet?", yes=False)
q("before_after", "cm15: what step comes right before the plug TPA insulator is installed?",
  all=["CCD inspection"], none=["Laser marking", "air blow"])
q("before_after", "on cm10, after the pre-snap claw check what do i do next",
  all=["Snap-fit"], none=["Laser marking", "air blow"])

# times (7) - prv1 only, seconds as stored
q("times", "How long does op 90 take on prv1?", pattern=r"\b138\b")
q("times", "prv1 apply torque time?", pattern=r"\b78\b")
q("times", "how much time is allowed for getting the o-ring into the groove on the valve seat (prv1)",
  pattern=r"\b124\b|\b2\s*min\w*\s*(?:and\s*)?4\s*s")
q("times", "What is the total assembly time for the prv1 pressure reducing valve, all twelve operations added up?",
  pattern=r"\b1,?135\b|\b18\s*min\w*\s*(?:and\s*)?55\s*s")
q("times", "Which prv1 operation takes the longest, and how long is it?",
  all=["Install stem assembly"], pattern=r"\b147\b")
q("times", "time for op 40 on prv1", pattern=r"\b94\b")
q("times", "how many seconds is the bonnet pre-tightening on the reducing valve?", pattern=r"\b67\b")

# counts (6)
q("counts", "How many steps are in the cm16 routing?", pattern=r"\b28\b")
q("counts", "number of operations on cm18", pattern=r"\b22\b")
q("counts", "how many ops does the prv1 valve have in total", pattern=r"\b12\b|\btwelve\b")
q("counts", "How many positioning springs get fitted on a cm12?", pattern=r"\b14\b|\bfourteen\b")
q("counts", "How many different tools does the prv1 work instruction call for?", pattern=r"\b4\b|\bfour\b")
q("counts", "prv1 - how many operations use the thread tightening tool?", pattern=r"\b3\b|\bthree\b")

# products_using (6)
q("products_using", "Which connectors use an electric screwdriver?", pattern=both("cm1", "cm13", "cm14"))
q("products_using", "which products need the foolproof positioning post p68", pattern=both("cm7", "cm10", "cm11"))
q("products_using", "where are the M2x16 pan head screws p84 used", pattern=both("cm13", "cm14"))
q("products_using", "Which connector processes have a hand press in them?", pattern=both("cm9", "cm16", "cm18", "cm19"))
q("products_using", "inspection plate p63 - which connectors?", pattern=both("cm8", "cm9"))
q("products_using", "What products call for claw check tooling at any step?",
  pattern=both("cm6", "cm7", "cm10", "cm11", "cm12"))

# loose_step (6) - step found by loose wording of its operation
q("loose_step", "how long's the step where the seal goes onto the stem on prv1?", pattern=r"\b102\b")
q("loose_step", "prv1: when the valve seat gets pushed into the body till it bottoms out, what tool is that and how long does it take?",
  all=["pressing tool"], pattern=r"\b82\b")
q("loose_step", "On cm15, when the claws are checked under the camera, what device is used?", all=["CCD inspection device"])
q("loose_step", "cm19 - the bit where the heat shrink machine warms up, what temperature?", pattern=r"\b290\b")
q("loose_step", "what temp do we tin the wires at on cm16", pattern=r"\b420\b")
q("loose_step", "For the cm2 marking step, what character height is specified?", pattern=r"1\.8")

# part_ref (5)
q("part_ref", "what is p17 for and on which connector", all=["screw"], pattern=r"\bcm1\b")
q("part_ref", "How many of part p26 go in?", pattern=r"\b14\b|\bfourteen\b")
q("part_ref", "p83?", all=["electronic oil"])
q("part_ref", "What is p72 and how many of them are fitted?", all=["guide pin"], pattern=r"\b2\b|\btwo\b")
q("part_ref", "Which prv1 operations handle p209?", all=["Install stem O-ring", "Insert valve stem"])

# refuse (8) - not in the documents; no part ID in these
q("refuse", "How long does laser marking take on cm4?", refuse=True)
q("refuse", "what's the total cycle time for a cm16", refuse=True)
q("refuse", "How many seconds should the guide pin install on cm14 take?", refuse=True)
q("refuse", "What torque in Nm is the prv1 bonnet tightened to?", refuse=True)
q("refuse", "air pressure for the blow-off on cm7?", refuse=True)
q("refuse", "What's the first operation for connector cm20?", refuse=True)
q("refuse", "what torque spec do the M2x16 screws on cm13 get", refuse=True)
q("refuse", "How many operators are needed on the prv1 line?", refuse=True)

out = Path(__file__).with_name("questions.jsonl")
with open(out, "w", encoding="utf-8") as fh:
    for row in Q:
        fh.write(json.dumps(row, ensure_ascii=False) + "\n")
print(len(Q), "questions ->", out)
