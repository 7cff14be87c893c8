"""Write questions.jsonl of the blind527 held-out set (run from this folder).

Expectations follow the committed documents and `kb show <ID> --json` (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def allp(*ids):
    """Whole-word pattern requiring every product ID, anywhere in the answer."""
    return "(?s)^" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# first_last (6)
q("first_last", "Which operation opens the assembly routing of the sprung stage clip KSC6?", all=["Fix clip base"])
q("first_last", "Please state the final operation recorded on the routing sheet for the coarse focus knob CFK7.",
  all=["Torque check"])
q("first_last", "Is it correct that the RFK3 work instruction begins by seating the ratchet wheel?", yes=True)
q("first_last", "For the specimen clip SPC5, what operation concludes the process?", all=["Spring-back check"])
q("first_last", "Confirm for the audit record: what is the last step in the RFK3 instruction?",
  all=["Click count check"])
q("first_last", "Is it correct that the SPC5 process starts with pressing the pivot pin?", yes=False)

# product_tools (5)
q("product_tools", "List all tools required to assemble KSC6.",
  all=["clip nest", "arbor press", "spring hook", "glue dispenser", "curing oven", "torque driver", "force gauge"])
q("product_tools", "Which tooling and equipment does the CFK7 routing call for, across all operations?",
  all=["hub fixture", "grease dispenser", "spring tweezers", "arbor press", "washer guide", "hex key",
       "snap fixture", "torque tester"])
q("product_tools", "I need the complete tool list for the ratchet focus knob RFK3.",
  all=["assembly fixture", "grease dispenser", "pawl tweezers", "spring hook", "hex key", "click counter"])
q("product_tools", "What tools are used over the whole SPC5 assembly?",
  all=["bench vice", "arbor press", "bending jig", "flat-nose pliers", "torque driver", "force gauge"])
q("product_tools", "Is a torque driver among the tools listed for RFK3?", yes=False)

# product_parts (4)
q("product_parts", "Give every part number consumed in the assembly of KSC6.",
  ids=["p14120", "p14121", "p14122", "p14123", "p14124", "p14126"])
q("product_parts", "Which parts, by part number, make up the coarse focus knob CFK7?",
  ids=["p14128", "p14133", "p14132", "p14129", "p14130", "p14125", "p14131"])
q("product_parts", "Provide the bill of parts for RFK3 with part numbers.",
  ids=["p14134", "p14133", "p14135", "p14136", "p14137", "p14125"])
q("product_parts", "What components are fitted to the specimen clip SPC5? Part numbers please.",
  ids=["p14138", "p14121", "p14139", "p14127", "p14126"])

# before_after (7)
q("before_after", "On KSC6, which operations must be completed immediately before the clip arm is mounted?",
  all=["Hang leaf spring", "Cure tip adhesive"], none=["Clamping force test"])
q("before_after", "Does the clamping force test on KSC6 depend, directly or through other steps, on bonding the rubber tip?",
  yes=True)
q("before_after", "Which operation directly follows op 60 on the CFK7 sheet?", all=["Snap end cap"],
  none=["Press grip ring", "Grease hub bore"])
q("before_after", "Is it correct that pressing the grip ring on CFK7 has to wait until the tension spring has been inserted?",
  yes=False)
q("before_after", "What must be finished on CFK7 before the set screw may be tightened?",
  all=["Press grip ring", "Stack friction washers"], none=["Snap end cap", "Torque check"])
q("before_after", "Once the pawl has been fitted on RFK3, what is the next operation?", all=["Hook pawl spring"],
  none=["Grease ratchet teeth", "Seat ratchet wheel"])
q("before_after", "What has to be done on SPC5 before the spring wire can be threaded over the pivot pin?",
  all=["Press pivot pin", "Bend spring wire"], none=["Screw clip knob", "Spring-back check"])

# times (7)
q("times", "How long is allowed for curing the tip adhesive on KSC6?", pattern=r"\b180\b|\b3 min")
q("times", "What is the total work content of KSC6 summed over all of its steps?", pattern=r"\b470\b")
q("times", "State the standard time of operation 50 on CFK7.", pattern=r"\b35\b")
q("times", "What does the full CFK7 routing add up to in time?", pattern=r"\b230\b")
q("times", "How much time is budgeted for bending the spring wire on the specimen clip?", pattern=r"\b120\b|\b2 min")
q("times", "Give the total assembly time for SPC5.", pattern=r"\b325\b")
q("times", "Is it correct that step 4 of KSC6 is timed at 90 seconds?", yes=True)

# counts (6)
q("counts", "How many steps does the KSC6 routing contain?", pattern=r"\b7\b|\bseven\b")
q("counts", "How many distinct tools does the CFK7 routing require?", pattern=r"\b8\b|\beight\b")
q("counts", "Is it correct that the RFK3 instruction consists of six steps?", yes=True)
q("counts", "How many different part numbers appear in the SPC5 process?", pattern=r"\b5\b|\bfive\b")
q("counts", "What is the number of operations listed for the specimen clip SPC5?", pattern=r"\b6\b|\bsix\b")
q("counts", "How many distinct part numbers does the CFK7 sheet list?", pattern=r"\b7\b|\bseven\b")

# products_using (6)
q("products_using", "Which products require the arbor press?", pattern=allp("KSC6", "CFK7", "SPC5"), none=["RFK3"])
q("products_using", "In which assemblies is a spring hook used?", pattern=allp("KSC6", "RFK3"), none=["CFK7", "SPC5"])
q("products_using", "Identify every product whose process calls for the 1.5 mm hex key.", pattern=allp("CFK7", "RFK3"),
  none=["KSC6", "SPC5"])
q("products_using", "Which products consume the M2 screws p14126?", pattern=allp("KSC6", "SPC5"), none=["CFK7", "RFK3"])
q("products_using", "Where is focus grease applied? Name the products.", pattern=allp("CFK7", "RFK3"),
  none=["KSC6", "SPC5"])
q("products_using", "List the products that are checked with a force gauge.", pattern=allp("KSC6", "SPC5"),
  none=["CFK7", "RFK3"])

# loose_step (6)
q("loose_step", "On KSC6, which step is the one where the rubber pad gets glued onto the arm?",
  pattern=r"Bond rubber tip|\bstep 4\b")
q("loose_step", "For CFK7, what tool is used where the cap is clicked into the front of the hub?", all=["snap fixture"])
q("loose_step", "In RFK3, which tool is used for the bit where the little spring is hooked between the pawl and its post?",
  all=["spring hook"])
q("loose_step", "In SPC5, which parts go in when the knob is screwed on?", ids=["p14127", "p14126"])
q("loose_step", "On CFK7, how long does pushing the knurled ring onto the hub take?", pattern=r"\b30(\.0)? ?(s\b|sec)|\b0\.5 min|half a minute")
q("loose_step", "KSC6: what comes right after the glued tip has been through the oven?", all=["Mount clip arm"])

# part_ref (5)
q("part_ref", "What is part p14139 used for?", all=["spring wire"])
q("part_ref", "How many of part p14126 go into SPC5?", pattern=r"\b2\b|\btwo\b")
q("part_ref", "Which CFK7 operation consumes p14130, and in what quantity?", all=["Stack friction washers"],
  pattern=r"\b2\b|\btwo\b")
q("part_ref", "What is p14125, and how many of them does RFK3 use?", all=["set screw"], pattern=r"\b2\b|\btwo\b")
q("part_ref", "Is it correct that p14120 is the base part of KSC6?", yes=True)

# refuse (8): the documents do not answer these
q("refuse", "What is the total assembly time of the ratchet focus knob RFK3?", refuse=True)
q("refuse", "How long does the click count check on RFK3 take?", refuse=True)
q("refuse", "What tightening torque is specified for the screws on SPC5?", refuse=True)
q("refuse", "Which supplier provides the leaf spring for KSC6?", refuse=True)
q("refuse", "At what temperature is the curing oven set for the KSC6 tip adhesive?", refuse=True)
q("refuse", "How many ratchet clicks per turn must RFK3 produce to pass the check?", refuse=True)
q("refuse", "What running torque limit does the CFK7 torque check accept?", refuse=True)
q("refuse", "Who approved revision B of the KSC6 routing?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), Counter(r["category"] for r in Q))
