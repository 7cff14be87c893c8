"""Write questions.jsonl of the blind43 held-out set (run from this folder).

    /work/wt/lead8/.venv/bin/python make_questions.py

Expectations follow the committed documents in docs/ as the knowledge base stores them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent
COUNT = r"\b{n}\b.*({w})"

Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# first_last 6
q("first_last", "Which operation closes out the PTG4 routing?", all=["Rotation check"])
q("first_last", "On HPA7, what do we start with?", all=["Mount hitch bracket"])
q("first_last", "Last op on the hitch pin assembly?", all=["Grease and inspect"])
q("first_last", "How does the seed metering unit build begin?", all=["Mount housing"])
q("first_last", "What is the final step when building SMU5?", all=["Calibration run"])
q("first_last", "What's the opening operation for the top link TLB3?", all=["Clamp link tube"])

# product_tools 5
q("product_tools", "Which tools do I need at the station for PTG4?",
  all=["assembly mandrel", "snap ring pliers", "rubber mallet", "torque wrench", "chain pliers",
       "label applicator", "rotation test stand"])
q("product_tools", "List the tooling for the hitch pin assembly HPA7.",
  all=["bracket fixture", "hydraulic press", "torque wrench", "alignment bar", "assembly pliers", "grease gun"])
q("product_tools", "Tools for TLB3?",
  all=["bench vice", "spindle wrench", "open-end wrench", "pin punch", "nipple driver"])
q("product_tools", "What tool is used on step 5 of the PTO shaft guard?", all=["torque wrench"])
q("product_tools", "Which tool does op 20 of HPA7 call for?", all=["hydraulic press"])

# product_parts 4
q("product_parts", "Which part numbers go into PTG4?",
  ids=["p4701", "p4702", "p4703", "p4704", "p4705", "p4706", "p4707", "p4708", "p4709"])
q("product_parts", "What components does SMU5 use?",
  ids=["p4740", "p4741", "p4742", "p4743", "p4744", "p4745", "p4746", "p4747", "p4748", "p4707"])
q("product_parts", "Which parts make up the top link TLB3?",
  ids=["p4760", "p4761", "p4762", "p4763", "p4764", "p4765", "p4766", "p4728"])
q("product_parts", "What parts are fitted in step 2 of the seed metering unit?", ids=["p4741", "p4742"])

# before_after 7
q("before_after", "What has to be finished directly before step 3 on PTG4?",
  all=["inner guard tube", "outer guard tube"], none=["Mount guard cones"])
q("before_after", "Which operations come immediately after Mount guard cones on the PTO shaft guard?",
  all=["Tighten cone screws", "restraint chains"], none=["Rotation check"])
q("before_after", "On HPA7, which ops directly precede op 60?",
  all=["Bolt pin holder", "Fit lynch pin"], none=["Mount hitch bracket", "Press bushings"])
q("before_after", "Which ops come straight after op 10 on the hitch pin assembly?",
  all=["Press bushings", "Bolt pin holder"], none=["Insert hitch pin"])
q("before_after", "Everything that has to happen before Fit lynch pin on HPA7, all the way back?",
  all=["Mount hitch bracket", "Press bushings", "Insert hitch pin"], none=["Bolt pin holder", "retaining cable"])
q("before_after", "On SMU5, what step comes right after fitting the seed disc?", all=["Install singulator"],
  none=["vacuum seal"])
q("before_after", "Which steps of PTG4 depend, directly or indirectly, on Apply warning label?",
  all=["Rotation check"], none=["Tighten cone screws", "Mount guard cones", "bearing rings"])

# times 7
q("times", "How long does step 4 on PTG4 take?", pattern=r"\b60\s*(s|sec)")
q("times", "Standard time for Tighten cone screws on the PTO shaft guard?", pattern=r"\b90\s*(s|sec)")
q("times", "What's the total assembly time for PTG4?", pattern=r"\b435\s*(s|sec)")
q("times", "How many seconds is op 20 on the hitch pin assembly?", pattern=r"\b50\s*(s|sec)")
q("times", "Total work content of HPA7?", pattern=r"\b240\s*(s|sec)")
q("times", "What time is allowed for step 6 of SMU5?", pattern=r"\b90\s*(s|sec)")
q("times", "How long does it take to assemble one SMU5 in total?", pattern=r"\b440\s*(s|sec)")

# counts 6
q("counts", "How many steps are there in the PTG4 routing?", pattern=COUNT.format(n=8, w="steps|operations|ops"))
q("counts", "How many operations does the hitch pin assembly have?",
  pattern=COUNT.format(n=7, w="steps|operations|ops"))
q("counts", "Number of different parts in SMU5?", pattern=COUNT.format(n=10, w="parts|part numbers|components"))
q("counts", "How many distinct tools does the PTO shaft guard need?", pattern=COUNT.format(n=7, w="tools|tooling"))
q("counts", "How many part numbers are on HPA7?", pattern=COUNT.format(n=9, w="parts|part numbers|components"))
q("counts", "How many tools are used for TLB3?", pattern=COUNT.format(n=5, w="tools|tooling"))

# products_using 6
q("products_using", "Which products use the torque wrench?", all=["PTG4", "HPA7"], none=["SMU5", "TLB3"])
q("products_using", "Which products need part p4728?", all=["HPA7", "TLB3"], none=["PTG4", "SMU5"])
q("products_using", "Which assemblies take the self-tapping screws p4707?", all=["PTG4", "SMU5"],
  none=["HPA7", "TLB3"])
q("products_using", "Who uses the open-end wrench?", all=["TLB3"], none=["PTG4", "HPA7", "SMU5"])
q("products_using", "Which products is the arbor press needed for?", all=["SMU5"], none=["PTG4", "HPA7", "TLB3"])
q("products_using", "Which of our products install p4705?", all=["PTG4"], none=["HPA7", "SMU5", "TLB3"])

# loose_step 6
q("loose_step", "Where does the lynch pin get put in on HPA7?", all=["Fit lynch pin"])
q("loose_step", "Which step on the PTO shaft guard handles the anti-rotation chains?", all=["Attach restraint chains"])
q("loose_step", "When is the sprocket fitted on the seed metering unit?", all=["Mount drive sprocket"])
q("loose_step", "At which step of TLB3 is the handle put on?", all=["Attach adjusting handle"])
q("loose_step", "Where do the ball joints go on in the top link build?", all=["Fit ball joints"])
q("loose_step", "In which step of SMU5 does the seal ring go into the cover?", all=["Fit vacuum seal"])

# part_ref 5
q("part_ref", "What is p4724 and at which step of HPA7 is it used?", all=["hitch pin"], pattern=r"(step 4|op 40|Insert hitch pin)")
q("part_ref", "What is part p4745?", all=["vacuum seal"])
q("part_ref", "How many p4707 go into the PTO shaft guard?", pattern=r"\b6\b")
q("part_ref", "In which TLB3 operation is p4766 fitted?", all=["Attach adjusting handle"])
q("part_ref", "Which step of the seed metering unit uses p4743?", pattern=r"(step 3|Fit seed disc)")

# refuse 8
q("refuse", "What torque are the cone screws on PTG4 tightened to?", refuse=True)
q("refuse", "What colour is the warning label on the shaft guard?", refuse=True)
q("refuse", "Who supplies the hardened bushings for HPA7?", refuse=True)
q("refuse", "What does the seed disc cost?", refuse=True)
q("refuse", "How long does it take to clamp the link tube on TLB3?", refuse=True)
q("refuse", "What is the first step of the disc harrow DHR2?", refuse=True)
q("refuse", "How long does step 12 of HPA7 take?", refuse=True)
q("refuse", "What vacuum level does the calibration stand for SMU5 run at?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for row in Q:
            f.write(json.dumps(row) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(r["category"] for r in Q)))
