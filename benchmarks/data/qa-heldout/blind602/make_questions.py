"""Write questions.jsonl of the blind602 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them: times in
seconds as stored, part lists as exact ID sets, products as whole-word patterns.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(yes, no=()):
    """A pattern that needs every product in `yes` as a whole word and none of `no`."""
    head = "".join(f"(?=.*\\b{p}\\b)" for p in yes)
    tail = "".join(f"(?!.*\\b{p}\\b)" for p in no)
    return {"pattern": f"(?s)^{head}{tail}"}


Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# first_last
q("first_last", "Name the first operation on the SOH27 hinge.", all=["Load hinge cup"])
q("first_last", "Which operation closes out the SOH27 routing?", all=["Cycle test"])
q("first_last", "What is the very first thing an operator does when building a DRL14?", all=["Load lock housing"])
q("first_last", "State the last step for the drawer runner lock DRL14.", all=["Function test"])
q("first_last", "what's the final operation on the blind-corner hinge BCH36", all=["Check closing action"])
q("first_last", "Which job starts off the runner locking clip?", all=["Load clip body"])

# product_tools
q("product_tools", "Name every tool needed to assemble SOH27.",
  all=["cup fixture", "damper press", "grease dispenser", "riveting press", "spring hook", "plate clip jig",
       "torque screwdriver", "cycle tester"], none=["axle press", "pin press"])
q("product_tools", "Which tools does the DRL14 routing call for?",
  all=["housing nest", "lever pliers", "spring hook", "pin press", "snap fixture", "grease dispenser",
       "torque screwdriver", "runner test rig"], none=["cup fixture", "riveting press"])
q("product_tools", "List the tools on the BCH36 instruction, please.",
  all=["cup fixture", "damper press", "riveting press", "axle press", "spring hook", "rubber mallet", "cycle tester"],
  none=["grease dispenser", "torque screwdriver"])
q("product_tools", "What tooling do I need at the bench to build an RLC9 clip?",
  all=["clip nest", "spring hook", "lever pliers", "pin press", "torque screwdriver", "go/no-go gauge"],
  none=["snap fixture", "runner test rig"])
q("product_tools", "Is a riveting press needed anywhere in the RLC9 process?", yes=False)

# product_parts
q("product_parts", "Which part numbers go into SOH27?",
  ids=["p15380", "p15381", "p15382", "p15383", "p15384", "p15385", "p15386", "p15387"])
q("product_parts", "List all the parts of DRL14 with their part numbers.",
  ids=["p15388", "p15389", "p15390", "p15391", "p15392", "p15382", "p15393", "p15387"])
q("product_parts", "Give me the complete parts list for the BCH36 corner hinge.",
  ids=["p15380", "p15381", "p15394", "p15384", "p15395", "p15396", "p15385", "p15397"])
q("product_parts", "What parts are needed to make one RLC9?",
  ids=["p15398", "p15390", "p15389", "p15391", "p15399"])

# before_after
q("before_after", "In SOH27, what has to be done directly before the closing spring is fitted?",
  all=["Press damper cylinder", "Rivet hinge arm"], none=["Clip on mounting plate", "Cycle test"])
q("before_after", "Which operations come immediately after Snap latch cover on DRL14?",
  all=["Grease latch nose", "Screw in adjustment wheel"], none=["Load lock housing", "Insert release lever"])
q("before_after", "Before the mounting plate can be clipped on an SOH27, which operations must all be finished?",
  all=["Load hinge cup", "Press damper cylinder", "Grease pivot bores", "Rivet hinge arm", "Fit closing spring"],
  none=["Drive adjustment screws", "Cycle test"])
q("before_after", "On RLC9, what needs to be done before the latch pin is pressed in?",
  all=["Insert locking spring", "Fit release lever"], none=["Set side adjustment cam", "Gauge check"])
q("before_after", "For BCH36, which operation comes straight after Rivet corner link?",
  all=["Attach hinge arm"], none=["Fit cover cap", "Check closing action"])
q("before_after", "On DRL14, does greasing the latch nose have to come before the adjustment wheel is screwed in?",
  yes=False)
q("before_after", "Must the corner link be riveted before the cover cap goes on in BCH36?", yes=True)
q("before_after", "Which SOH27 operations depend on the pivot bores being greased, directly or indirectly?",
  all=["Rivet hinge arm", "Fit closing spring", "Clip on mounting plate", "Drive adjustment screws", "Cycle test"],
  none=["Press damper cylinder"])

# times
q("times", "How long does step 4 of SOH27 take?", pattern=r"\b90\b|1\.5 ?min")
q("times", "State the time allowed for the cycle test on SOH27.", pattern=r"\b120\b|\b2 ?min")
q("times", "If you add up all the steps, what's the total assembly time of SOH27?",
  pattern=r"\b405\b|6\.75 ?min|6 min(utes)? (and )?45")
q("times", "How many seconds does pressing the latch pin take on the DRL14?", pattern=r"\b30\b")
q("times", "What is the total work content of DRL14?", pattern=r"\b200\b|3 min(utes)? (and )?20")
q("times", "How long is op 70 on the drawer runner lock?", pattern=r"\b35\b")
q("times", "On BCH36, how much time is given for hooking on the closing springs?", pattern=r"\b50\b")
q("times", "Total time to build one BCH36?", pattern=r"\b365\b|6 min(utes)? (and )?5 s")

# counts
q("counts", "How many steps are in the SOH27 routing?", pattern=r"\b8\b|\beight\b")
q("counts", "How many operations does BCH36 have?", pattern=r"\b7\b|\bseven\b")
q("counts", "Count the different tools used on DRL14.", pattern=r"\b8\b|\beight\b")
q("counts", "How many distinct part numbers does RLC9 use?", pattern=r"\b5\b|\bfive\b")
q("counts", "How many pivot pins go into a BCH36 hinge?", pattern=r"\b2\b|\btwo\b")
q("counts", "How many steps make up the runner locking clip process?", pattern=r"\b6\b|\bsix\b")

# products_using
q("products_using", "Which products use the spring hook?", **prods(["SOH27", "DRL14", "BCH36", "RLC9"]))
q("products_using", "Which products need the torque screwdriver?", **prods(["SOH27", "DRL14", "RLC9"], ["BCH36"]))
q("products_using", "Which products is part p15381 used in?", **prods(["SOH27", "BCH36"], ["DRL14", "RLC9"]))
q("products_using", "Name the products that use slide grease.", **prods(["SOH27", "DRL14"], ["BCH36", "RLC9"]))
q("products_using", "On which products is the pin press used?", **prods(["DRL14", "RLC9"], ["SOH27", "BCH36"]))
q("products_using", "Which products have the cycle tester in their process?", **prods(["SOH27", "BCH36"], ["DRL14", "RLC9"]))

# loose_step
q("loose_step", "In SOH27, what's the step called where the damper gets pushed into the cup?",
  all=["Press damper cylinder"])
q("loose_step", "Which tool is used on SOH27 for the bit where the mounting plate gets clicked onto the arm?",
  all=["plate clip jig"])
q("loose_step", "On the DRL14 lock, which operation is the one where the cover is clipped over the lever and spring?",
  all=["Snap latch cover"])
q("loose_step", "What do you use on BCH36 to knock the decorative cap on?", all=["rubber mallet"])
q("loose_step", "For RLC9, which step is it where the cam gets turned to its middle setting?",
  all=["Set side adjustment cam"])
q("loose_step", "On DRL14, which part numbers go in when the height wheel is fitted?", ids=["p15393", "p15387"])

# part_ref
q("part_ref", "What is p15396 for?", all=["arm axle"])
q("part_ref", "How many of p15384 does SOH27 need?", pattern=r"\b2\b|\btwo\b")
q("part_ref", "Which step of DRL14 uses part p15392?", all=["Snap latch cover"])
q("part_ref", "What is part number p15399?", all=["side adjustment cam"])
q("part_ref", "What tool is used to fit p15390 in RLC9?", all=["spring hook"])

# refuse
q("refuse", "How long does the gauge check on RLC9 take?", refuse=True)
q("refuse", "What torque should the adjustment screws on SOH27 be driven to?", refuse=True)
q("refuse", "What is the opening angle of the BCH36 hinge?", refuse=True)
q("refuse", "Who supplies the slide grease?", refuse=True)
q("refuse", "What's the total assembly time of the runner locking clip?", refuse=True)
q("refuse", "How many drawer runner locks can one operator build in a shift?", refuse=True)
q("refuse", "At which station on the line is the DRL14 function test done?", refuse=True)
q("refuse", "What material is the hinge cup made of?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(r["category"] for r in Q)))
