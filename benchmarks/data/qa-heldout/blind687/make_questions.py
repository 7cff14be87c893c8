"""Write questions.jsonl of the blind687 held-out set (run from this folder).

Expectations follow docs/ as `kb show` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (6)
q("first_last", "For the ball coupler latch BCL57, which operation opens the routing?", all=["Mount coupler housing"])
q("first_last", "Please state the final operation performed on BCL57.", all=["Latch function test"])
q("first_last", "With which operation does the assembly of safety chain hook SCH62 begin?", all=["Load hook body"])
q("first_last", "What is the concluding operation in the SCH62 routing sheet?", all=["Stamp rating"])
q("first_last", "Which operation completes the assembly of the lever coupler latch LCL38?", all=["Lever function check"])
q("first_last", "Is it correct that the clevis slip hook CSH74 starts by clamping the hook blank?", yes=True)

# product_tools (5)
q("product_tools", "Provide the complete list of tools required to assemble BCL57.",
  all=["coupler fixture", "pawl pliers", "arbor press", "spring hook tool", "torque wrench", "clip pliers", "latch test gauge"])
q("product_tools", "Which tools does the SCH62 safety chain hook routing call for, across all of its steps?",
  all=["hook fixture", "deburring tool", "pawl pliers", "arbor press", "spring hook tool", "torque wrench",
       "proof load tester", "marking stamp"])
q("product_tools", "For audit purposes, enumerate every tool used on the LCL38 lever coupler latch.",
  all=["coupler fixture", "pawl pliers", "arbor press", "spring hook tool", "clip pliers", "grease gun", "latch test gauge"])
q("product_tools", "What tooling must be available at the station to build the clevis slip hook CSH74?",
  all=["hook fixture", "arbor press", "latch pliers", "clip pliers", "proof load tester", "marking stamp"])
q("product_tools", "Does the CSH74 assembly require pawl pliers at any step?", yes=False)

# product_parts (4)
q("product_parts", "List all part numbers that go into the ball coupler latch BCL57.",
  ids=["p16800", "p16801", "p16802", "p16803", "p16804", "p16805", "p16806"])
q("product_parts", "Which components, by part number, are consumed in the SCH62 routing?",
  ids=["p16807", "p16808", "p16809", "p16810", "p16811", "p16805", "p16812"])
q("product_parts", "Give me the bill of materials for LCL38 with the part IDs.",
  ids=["p16813", "p16814", "p16802", "p16815", "p16806", "p16816"])
q("product_parts", "What parts are required to build one clevis slip hook CSH74?",
  ids=["p16817", "p16818", "p16819", "p16810", "p16806", "p16812"])

# before_after (7)
q("before_after", "On BCL57, which operations must be finished immediately before the latch handle is bolted on?",
  all=["Press pivot pin", "Hook return spring"], none=["Fit safety pin clip", "Latch function test"])
q("before_after", "Is it correct that on BCL57 the return spring has to be hooked before the pivot pin is pressed?", yes=False)
q("before_after", "For BCL57, name every operation that has to be completed, directly or indirectly, before the safety pin clip is fitted.",
  all=["Mount coupler housing", "Insert latch pawl", "Press pivot pin", "Hook return spring", "Bolt latch handle"],
  none=["Latch function test"])
q("before_after", "Once the throat of the SCH62 hook has been deburred, which operations may follow directly?",
  all=["Insert gate latch", "Fit gate spring"], none=["Proof load test", "Stamp rating"])
q("before_after", "What operation directly precedes the proof load test of SCH62?",
  all=["Attach connecting link"], none=["Stamp rating"])
q("before_after", "In the LCL38 sequence, which operation comes next after the lever springs have been fitted?",
  all=["Fit safety pin clip"], none=["Lever function check"])
q("before_after", "Before the clevis pin is secured on CSH74, which steps are its direct prerequisites?",
  all=["Insert clevis pin", "Fit slip latch"], none=["Proof load test", "Stamp rating"])

# times (7)
q("times", "What time does the routing give for step 4 of BCL57?", pattern=r"\b60\b|\b1 min")
q("times", "State the total assembly time for one BCL57 latch.", pattern=r"\b415\b")
q("times", "How much time is allotted for bolting the handle onto the BCL57 latch?", pattern=r"\b90\b|1\.5 min")
q("times", "What duration does the SCH62 routing give for the proof load test?", pattern=r"\b90\b|1\.5 min")
q("times", "Please confirm the total work content, in time, of the SCH62 safety chain hook.", pattern=r"\b300\b|\b5 min")
q("times", "How long does step 3 of LCL38 take?", pattern=r"\b60\b|\b1 min")
q("times", "What is the sum of all step times for the lever coupler latch LCL38?", pattern=r"\b345\b")

# counts (6)
q("counts", "How many steps does the BCL57 routing contain?", pattern=r"\b7\b|\bseven\b")
q("counts", "How many different tools are used in building SCH62?", pattern=r"\b8\b|\beight\b")
q("counts", "How many distinct part numbers appear in the LCL38 assembly?", pattern=r"\b6\b|\bsix\b")
q("counts", "What is the number of operations in the CSH74 instruction?", pattern=r"\b6\b|\bsix\b")
q("counts", "Count the tools that the CSH74 clevis slip hook requires.", pattern=r"\b6\b|\bsix\b")
q("counts", "Is it correct that the SCH62 routing has eight steps?", yes=True)

# products_using (6)
q("products_using", "Which products call for the pawl pliers?",
  all=["BCL57", "SCH62", "LCL38"], none=["CSH74"])
q("products_using", "On which products is a torque wrench used?",
  all=["BCL57", "SCH62"], none=["LCL38", "CSH74"])
q("products_using", "Which assemblies consume the safety pin clip p16806?",
  all=["BCL57", "LCL38", "CSH74"], none=["SCH62"])
q("products_using", "In which products does part p16810 appear?",
  all=["SCH62", "CSH74"], none=["BCL57", "LCL38"])
q("products_using", "Identify every product whose routing includes a proof load test on the proof load tester.",
  all=["SCH62", "CSH74"], none=["BCL57", "LCL38"])
q("products_using", "Which products are checked with the latch test gauge?",
  all=["BCL57", "LCL38"], none=["SCH62", "CSH74"])

# loose_step (6)
q("loose_step", "On BCL57, what tool is used for the bit where the spring gets stretched between the housing lug and the handle seat?",
  all=["spring hook tool"])
q("loose_step", "For SCH62, which tool takes the sharp edges off the hook throat?", all=["deburring tool"])
q("loose_step", "Which step number on SCH62 is the one where the link is bolted onto the hook eye?", pattern=r"\b6\b|\bsix")
q("loose_step", "How long is the lubrication of the pivot and ball socket on LCL38?", pattern=r"\b25\b")
q("loose_step", "On LCL38, what instrument is used where the lever is cycled on the test ball to see that it locks?",
  all=["latch test gauge"])
q("loose_step", "On CSH74, which spring is fitted together with the slip latch in the hook nose?", all=["gate torsion spring"])

# part_ref (5)
q("part_ref", "What is part p16805 used for?", all=["flange bolt"])
q("part_ref", "How many of part p16815 are needed for one LCL38?", pattern=r"\b2\b|\btwo\b")
q("part_ref", "At which operation of SCH62 is p16809 installed?", all=["Press gate rivet"])
q("part_ref", "What is p16816?", all=["latch grease"])
q("part_ref", "What quantity of p16805 goes into a single BCL57 latch?", pattern=r"\b2\b|\btwo\b")

# refuse (8)
q("refuse", "What tightening torque is specified for the flange bolts on BCL57?", refuse=True)
q("refuse", "How long does inserting the clevis pin take on CSH74?", refuse=True)
q("refuse", "What is the total assembly time of the clevis slip hook CSH74?", refuse=True)
q("refuse", "What rated working load is stamped on the SCH62 hook?", refuse=True)
q("refuse", "Which supplier delivers the latch pawl used on BCL57?", refuse=True)
q("refuse", "Which grease grade is specified for the lubrication step of LCL38?", refuse=True)
q("refuse", "What operator qualification is required to run the proof load test on SCH62?", refuse=True)
q("refuse", "What press force is set on the arbor press when the pivot pin of BCL57 is pressed in?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(r["category"] for r in Q)))
