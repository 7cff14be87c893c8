"""Write questions.jsonl for the held-out set blind443 (written blind; see README.md).

Documents: docs/prv1.md (pressure reducing valve, 12 ops, times in seconds, After column) and
docs/data_connector.txt (connectors cm1-cm19, plain prose, document order, no times).
Run: python make_questions.py
"""
import json
from pathlib import Path


def both(*products):
    """A whole-word pattern: every product named (cm1 must not be matched by cm13)."""
    return "(?s)^" + "".join(rf"(?=.*\b{p}\b)" for p in products)


def only(named, absent):
    """Every product in named, none in absent, whole words."""
    return both(*named) + "".join(rf"(?!.*\b{p}\b)" for p in absent)


Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# ---------------------------------------------------------------- first_last (6)
q("first_last", "What's the very first thing done when building connector cm1?", all=["Install socket part"])
q("first_last", "cm16 - which operation starts the process?", all=["Break off"])
q("first_last", "Where does the cm19 assembly begin?", all=["Carrier tape break-off"])
q("first_last", "What is the last operation on cm13?", all=["Withstand voltage test"])
q("first_last", "For cm14, what do we finish with?", all=["Withstand voltage test"])
q("first_last", "Final step on the cm7 connector?", all=["High-pressure air blow"])

# ---------------------------------------------------------------- product_tools (5)
q("product_tools", "Give me the full tool list for the prv1 valve.",
  all=["O-ring tool", "pressing tool", "general tool", "thread tightening tool"])
q("product_tools", "Which tools and gauges does cm17 need?",
  all=["go/no-go gauge", "test fixture", "DP series"])
q("product_tools", "What equipment do the operators need at hand to build cm16?",
  all=["hand press", "press-fit fixture", "rubber hammer", "soldering iron", "continuity tester"])
q("product_tools", "tools for cm13?", all=["electric screwdriver", "withstand voltage fixture"])
q("product_tools", "If I set up one bench for both cm13 and cm14, which tools do the two have in common?",
  all=["electric screwdriver", "withstand voltage fixture"])

# ---------------------------------------------------------------- product_parts (4)
q("product_parts", "List every part number that goes into prv1.",
  ids=["p201", "p202", "p203", "p204", "p205", "p206", "p207", "p208", "p209", "p210", "p211", "p212"])
q("product_parts", "What parts does cm13 consist of?", ids=["p12", "p56", "p2", "p84"])
q("product_parts", "Bill of materials for connector cm4, please - part numbers only is fine.",
  ids=["p37", "p34", "p16", "p4", "p45"])
q("product_parts", "Which part numbers are used on cm1?",
  ids=["p44", "p76", "p23", "p54", "p55", "p2", "p30", "p53", "p46", "p65", "p17"])

# ---------------------------------------------------------------- before_after (7)
q("before_after", "On prv1, which ops have to be finished right before we can install the stem assembly?",
  all=["Insert valve stem", "Press-fit guide bushing"], none=["Install diaphragm", "Install spring seat"])
q("before_after", "prv1: once the spring assembly is on, what can be done next?",
  all=["Pre-tighten bonnet", "Apply torque"], none=["Install diaphragm", "Tighten lock nut"])
q("before_after", "Everything that must already be done, directly or indirectly, before the diaphragm goes in on prv1?",
  all=["Tighten lock nut", "Install stem assembly", "Insert valve stem", "Press-fit guide bushing", "Install stem O-ring"],
  none=["Install seat O-ring", "Press-fit valve seat", "Install spring seat"])
q("before_after", "Does op 40 on prv1 have to wait for any other operation?", yes=False)
q("before_after", "In the cm17 sequence, what comes straight after the terminal inspection?",
  all=["Continuity withstand voltage test"], none=["CCD inspection"])
q("before_after", "cm15: what's done just before the plug TPA insulator is installed?",
  all=["CCD inspection"], none=["Laser marking"])
q("before_after", "After twisting the wire on cm19, which step follows?",
  all=["Install pin insulator"], none=["Continuity test", "Withstand voltage test"])

# ---------------------------------------------------------------- times (7)
q("times", "How long does inserting the valve stem take on prv1?", pattern=r"\b138\b")
q("times", "Time for applying the torque on the prv1 bonnet?", pattern=r"\b78\b")
q("times", "What's the total assembly time for one prv1, all operations added up?",
  pattern=r"\b1,?135\b|\b18[.,]9\d*\s*min|\b18\s*min\w*\s*(and\s*)?55\s*s")
q("times", "prv1 op 110 - how many seconds?", pattern=r"\b147\b")
q("times", "On prv1, how much time do the two O-ring fitting operations take together?", pattern=r"\b226\b")
q("times", "how long to screw on and tighten the lock nut (prv1)?", pattern=r"\b58\b")
q("times", "On the prv1 valve, what do the two press-fit ops (valve seat and guide bushing) take together?",
  pattern=r"\b184\b")

# ---------------------------------------------------------------- counts (6)
q("counts", "How many operations are in the prv1 work instruction?", pattern=r"\b12\b|\btwelve\b")
q("counts", "Number of steps for cm16?", pattern=r"\b28\b")
q("counts", "How many positioning springs go into one cm12?", pattern=r"\b14\b|\bfourteen\b")
q("counts", "Counting both spring steps, how many positioning springs does a cm6 take in total?",
  pattern=r"\b(4|four)\s+(positioning\s+)?springs\b|\b(total|altogether|in all|overall)\b[^.]*\b(4|four)\b|^\W*(4|four)\b")
q("counts", "How many different tools does the prv1 line need?", pattern=r"\b4\b|\bfour\b")
q("counts", "How many connector products do we have documented?", pattern=r"\b19\b|\bnineteen\b")

# ---------------------------------------------------------------- products_using (6)
q("products_using", "Which products need an electric screwdriver?",
  pattern=only(["cm1", "cm13", "cm14"], ["prv1", "cm2", "cm7", "cm18"]))
q("products_using", "Where is the foolproof base p67 used?", pattern=both("cm7", "cm10", "cm11"))
q("products_using", "Which connectors use the M2x16 pan head screws p84?",
  pattern=only(["cm13", "cm14"], ["cm1", "cm12"]))
q("products_using", "Which products get pressed on a hand press somewhere in their process?",
  pattern=only(["cm9", "cm16", "cm18", "cm19"], ["cm2", "cm3"]))
q("products_using", "inspection plate p60 - which connectors is it used on?",
  pattern=only(["cm2", "cm3"], ["cm8", "cm9", "cm5"]))
q("products_using", "What products are the p25 positioning springs fitted to?",
  pattern=only(["cm10", "cm11"], ["cm7", "cm12", "cm6"]))

# ---------------------------------------------------------------- loose_step (6)
q("loose_step", "Which op number on prv1 is the one where the guide bushing is pressed into the body?",
  pattern=r"\b100\b|\bstep\s*10\b")
q("loose_step", "On cm14, at which step does the part get dunked in oil?",
  all=["electronic oil"], pattern=r"\b(step\s*)?2\b|\bsecond\b")
q("loose_step", "cm19 - which step is the one where the equipment is preheated to around 290 degrees?",
  all=["Heat shrink"], pattern=r"\b18\b")
q("loose_step", "In cm16, which step is where the stripped wires are tinned?",
  all=["Soldering"], pattern=r"\b18\b")
q("loose_step", "What do they use on cm18 to check the gap between the resistor cylinder and the small board?",
  pattern=r"(?s)^(?=.*0\.5\s*mm)(?=.*1\.6\s*mm)(?=.*feeler)")
q("loose_step", "At which step does cm2 get its laser marking?", pattern=r"\b4\b|\bfourth\b")

# ---------------------------------------------------------------- part_ref (5)
q("part_ref", "what is p17 for?", all=["screw"], pattern=r"\bcm1\b")
q("part_ref", "How many p12 go into a cm13?", pattern=r"\b12\b|\btwelve\b")
q("part_ref", "What's p83?", all=["electronic oil"])
q("part_ref", "p211 - what is it and in which operation is it fitted?", all=["guide bushing"])
q("part_ref", "how many of part p28 does cm15 use?", pattern=r"\b3\b|\bthree\b")

# ---------------------------------------------------------------- refuse (8)
q("refuse", "How long does the laser marking on cm4 take?", refuse=True)
q("refuse", "What's the total assembly time of a cm1 connector?", refuse=True)
q("refuse", "What torque value is the bonnet tightened to on prv1?", refuse=True)
q("refuse", "Who supplies the rectangular insulators?", refuse=True)
q("refuse", "What's the cycle time per unit on cm7?", refuse=True)
q("refuse", "Which test voltage is used in the cm16 withstand voltage test?", refuse=True)
q("refuse", "What is the first step for connector cm20?", refuse=True)
q("refuse", "How much does a bonnet cost?", refuse=True)

if __name__ == "__main__":
    out = Path(__file__).with_name("questions.jsonl")
    with open(out, "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    print(f"{len(Q)} questions -> {out}")
