"""Write questions.jsonl of the blind694 held-out set (run from this folder).

    /work/wt/lead/.venv/bin/python make_questions.py

Every expectation follows docs/ as `kb show` prints it (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent
ALL = ["FIB3", "GHS5", "TIB8", "CIB6"]


def others(*used):
    return [p for p in ALL if p not in used]


Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (6)
q("first_last", "What's the very first thing done when building FIB3?", all=["Clamp bracket arm"])
q("first_last", "Which operation finishes off the gate handle spring?", all=["Label handle"])
q("first_last", "how does the TIB8 assembly start", all=["Mount tape bracket"])
q("first_last", "last op on cib6?", pattern=r"high.?voltage test")
q("first_last", "Where do we begin with GHS5?", all=["Load spring coil"])
q("first_last", "What is the final step for the tape insulator bracket?", all=["Pack bracket"])

# product_tools (5)
q("product_tools", "Which tools do I need to build the fence insulator bracket FIB3?",
  all=["bracket fixture", "arbor press", "clip pliers", "torque wrench", "label applicator", "hipot tester",
       "bag sealer"])
q("product_tools", "List every tool used on GHS5.",
  all=["spring jig", "hook bending pliers", "arbor press", "crimping tool", "torque wrench", "spring tester",
       "label applicator"])
q("product_tools", "what equipment has to be at the station for TIB8?",
  all=["bracket fixture", "socket wrench", "clip pliers", "nut runner", "hipot tester", "bag sealer"])
q("product_tools", "Tools for the corner insulator bracket?",
  all=["bracket fixture", "arbor press", "ring spreader", "torque wrench", "hipot tester"])
q("product_tools", "On the gate handle spring, which tool gets used in two different steps?",
  all=["hook bending pliers"], none=["crimping tool", "spring tester", "arbor press"])

# product_parts (4)
q("product_parts", "Give me the complete parts list for FIB3.",
  ids=["p16920", "p16921", "p16922", "p16923", "p16924", "p16925", "p16926", "p16927"])
q("product_parts", "Which parts go into a GHS5 gate spring?",
  ids=["p16930", "p16931", "p16932", "p16933", "p16934", "p16923", "p16924", "p16926"])
q("product_parts", "what components are in the tape insulator bracket", 
  ids=["p16935", "p16936", "p16937", "p16938", "p16939", "p16927"])
q("product_parts", "Parts needed for one CIB6?", ids=["p16928", "p16921", "p16929", "p16923", "p16924"])

# before_after (7)
q("before_after", "Which steps feed straight into the dielectric test on FIB3?",
  all=["Snap in wire clip", "Apply warning label"], none=["Bag bracket"])
q("before_after", "On GHS5, what comes right after the end hook is formed?",
  all=["Push on handle grip"], none=["Thread anchor eye", "Load spring coil"])
q("before_after", "Does bolting the post plate on CIB6 have to wait until the ring insulator is on?", yes=False)
q("before_after", "Everything that has to be done before the gate hook can be fastened on GHS5?",
  all=["Load spring coil", "Form end hook", "Thread anchor eye", "Push on handle grip", "Crimp ferrule"],
  none=["Stretch test", "Label handle"])
q("before_after", "What follows the insulation check in TIB8?", all=["Pack bracket"], none=["Drive wing screw"])
q("before_after", "On FIB3, what must be done just before the wire clip is snapped in?",
  all=["Press insulator bushing"], none=["Bolt mounting plate", "Apply warning label"])
q("before_after", "Once the bracket arm is clamped on FIB3, which operations can start next?",
  all=["Press insulator bushing", "Bolt mounting plate"], none=["Snap in wire clip", "Dielectric test"])

# times (7)
q("times", "How long does one FIB3 take to assemble in total?", pattern=r"\b345\b|5\s*min\w*\s*(and\s*)?45")
q("times", "Total assembly time for the gate handle spring?", pattern=r"\b262\b|4\s*min\w*\s*(and\s*)?22")
q("times", "what's the overall time for cib6", pattern=r"\b305\b|5\s*min\w*\s*(and\s*)?5\s*s")
q("times", "How long is step 4 of FIB3?", pattern=r"\b90\b|1\.5\s*min")
q("times", "How much time does the stretch test on GHS5 take?", pattern=r"\b60\s*s|\b1\s*min")
q("times", "Time for step 2 on the corner insulator bracket?", pattern=r"\b50\b")
q("times", "How many seconds does crimping the ferrule take on the gate spring?", pattern=r"\b22\b")

# counts (6)
q("counts", "How many steps are in the GHS5 process?", pattern=r"\b8\b|\beight\b")
q("counts", "how many operations does TIB8 have", pattern=r"\b6\b|\bsix\b")
q("counts", "How many different tools does CIB6 need?", pattern=r"\b5\b|\bfive\b")
q("counts", "How many different part numbers go into FIB3?", pattern=r"\b8\b|\beight\b")
q("counts", "How many hex bolts does one FIB3 bracket take?", pattern=r"\b2\b|\btwo\b")
q("counts", "Number of steps for the corner insulator bracket?", pattern=r"\b5\b|\bfive\b")

# products_using (6)
q("products_using", "Which products need the hipot tester?", all=["FIB3", "TIB8", "CIB6"], none=others("FIB3", "TIB8", "CIB6"))
q("products_using", "What gets built with the arbor press?", all=["FIB3", "GHS5", "CIB6"], none=others("FIB3", "GHS5", "CIB6"))
q("products_using", "which products is the bag sealer used for", all=["FIB3", "TIB8"], none=others("FIB3", "TIB8"))
q("products_using", "Where is the torque wrench used?", all=["FIB3", "GHS5", "CIB6"], none=others("FIB3", "GHS5", "CIB6"))
q("products_using", "Which products get a warning label stuck on?", all=["FIB3", "GHS5"], none=others("FIB3", "GHS5"))
q("products_using", "Do any products use the wood screws? Which ones?", all=["FIB3", "TIB8"], none=others("FIB3", "TIB8"))

# loose_step (6)
q("loose_step", "On FIB3, which step is it where the plastic bush gets pushed into the eye?",
  all=["Press insulator bushing"], none=["Snap in wire clip"])
q("loose_step", "What tool do we use on GHS5 when the brass sleeve is squeezed onto the wire?",
  all=["crimping tool"], none=["arbor press"])
q("loose_step", "In TIB8, which part goes on when the jaw is put over the head of the post?", ids=["p16937"])
q("loose_step", "On CIB6, what tool is needed for the bit where the ring gets clipped round the bushings?",
  all=["ring spreader"], none=["arbor press"])
q("loose_step", "For the gate spring, what's the step where it's pulled out to length and checked it comes back?",
  all=["Stretch test"])
q("loose_step", "Which FIB3 step puts the yellow sticker on?", all=["Apply warning label"])

# part_ref (5)
q("part_ref", "What is p16931?", all=["anchor eye"])
q("part_ref", "How many of p16939 go into one TIB8?", pattern=r"\b2\b|\btwo\b")
q("part_ref", "Which products use part p16923?", all=["FIB3", "GHS5", "CIB6"], none=["TIB8"])
q("part_ref", "what's p16929 used for", all=["ring insulator"])
q("part_ref", "How many p16921 does the corner bracket CIB6 need?", pattern=r"\b2\b|\btwo\b")

# refuse (8): nothing in the documents answers these
q("refuse", "How long does it take to assemble TIB8?", refuse=True)
q("refuse", "What torque do the nuts on CIB6 get tightened to?", refuse=True)
q("refuse", "Who supplies the tension spring for GHS5?", refuse=True)
q("refuse", "What does the tape clamp jaw cost?", refuse=True)
q("refuse", "How many gate handle springs do we make per shift?", refuse=True)
q("refuse", "What colour is the handle grip on GHS5?", refuse=True)
q("refuse", "What material is the wing screw in TIB8 made of?", refuse=True)
q("refuse", "How much does a finished FIB3 bracket weigh?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for row in Q:
            f.write(json.dumps(row, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(r["category"] for r in Q)))
