"""Write questions.jsonl of the blind614 held-out set (run from this folder).

Every question was written by hand in a shift lead's dictated style; expectations follow the
documents in docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (6)
q("first_last", "um whats the very first thing you do on hpn4", all=["Clamp pin blank"])
q("first_last", "okay so scr6 what do we wrap up with like the final op", all=["Swing test"])
q("first_last", "where do i start on the slide rail closer arm", all=["Mount rail body"])
q("first_last", "last operation for slp5", all=["Stroke test"])
q("first_last", "so for the scissor closer arm uh what kicks it off", all=["Load main arm"])
q("first_last", "sra3 what is like the finishing step before it ships", all=["Function check"])

# product_tools (5)
q("product_tools", "what tools do i need to set up for hpn4",
  all=["collet fixture", "arbor press", "washer tongs", "torque wrench", "grease gun", "circlip pliers", "torque gauge"])
q("product_tools", "um give me all the tooling on the scissor closer arm line",
  all=["arm fixture", "arbor press", "pin punch", "circlip pliers", "torque wrench", "grease gun",
       "arm length gauge", "swing test rig"])
q("product_tools", "which tools get used building sra3",
  all=["assembly fixture", "rubber mallet", "arbor press", "torque wrench", "hex key", "swing test rig"])
q("product_tools", "so the spring loaded hinge pin what tools does that station need",
  all=["vee block", "spring tongs", "plunger press", "circlip pliers", "torque wrench", "grease gun", "stroke tester"])
q("product_tools", "like every tool for the heavy duty hinge pin can you list them",
  all=["collet fixture", "arbor press", "washer tongs", "torque wrench", "grease gun", "circlip pliers", "torque gauge"])

# product_parts (4)
q("product_parts", "what parts go into hpn4",
  ids=["p15580", "p15581", "p15582", "p15583", "p15584", "p15585"])
q("product_parts", "um i need the full parts list for scr6 all of them",
  ids=["p15586", "p15581", "p15587", "p15588", "p15585", "p15589", "p15590", "p15584"])
q("product_parts", "what do i have to kit for the slide rail closer arm parts wise",
  ids=["p15591", "p15592", "p15593", "p15594", "p15590", "p15595", "p15596"])
q("product_parts", "slp5 which part numbers does it use",
  ids=["p15597", "p15598", "p15599", "p15585", "p15583", "p15584"])

# before_after (7)
q("before_after", "on hpn4 what has to be done right before you lubricate the bushing",
  all=["Fit thrust washers", "Screw grease nipple"], none=["Snap retaining ring", "Breakaway torque test"])
q("before_after", "sra3 um everything that needs finishing before the hold open stop goes in",
  all=["Mount rail body", "Insert slider", "Press end caps", "Mount closer arm"],
  none=["Clip rail cover", "Function check"])
q("before_after", "what comes next after join forearm on scr6",
  all=["Fit retaining ring"], none=["Bolt shoe bracket", "Press pivot bushing", "Load main arm"])
q("before_after", "slp5 once the plunger is in whats the step right after that",
  all=["Lock plunger"], none=["Place pin body", "Insert compression springs"])
q("before_after", "for the scissor arm uh which ops have to be done before grease pivot can start",
  all=["Fit retaining ring", "Bolt shoe bracket"], none=["Set arm length", "Swing test"])
q("before_after", "hpn4 does screwing in the grease nipple have to wait for the bronze bushing press", yes=False)
q("before_after", "okay on hpn4 after the bushing gets greased what all is left to do",
  all=["Snap retaining ring", "Breakaway torque test"],
  none=["Clamp pin blank", "Press bronze bushing", "Fit thrust washers", "Screw grease nipple"])

# times (7)
q("times", "how long is step five on hpn4", pattern=r"\b90\b|\b1\.5 min")
q("times", "whats the total build time for hpn4 all steps added up", pattern=r"\b390\b|\b6\.5 min")
q("times", "um op fifty on scr6 how many seconds", pattern=r"\b45\b")
q("times", "total time for the scissor closer arm", pattern=r"\b290\b")
q("times", "how long does slp5 take start to finish", pattern=r"\b305\b")
q("times", "on slp5 the bit where you screw the grease nipple in how long is that", pattern=r"\b60\b|\b1 min")
q("times", "hpn4 the torque test at the end like how long does that run", pattern=r"\b120\b|\b2 min")

# counts (6)
q("counts", "how many steps in hpn4", pattern=r"\b(7|seven)\b")
q("counts", "um scr6 how many operations is that altogether", pattern=r"\b(8|eight)\b")
q("counts", "how many different tools does sra3 need", pattern=r"\b(6|six)\b")
q("counts", "number of steps on the spring loaded hinge pin", pattern=r"\b(7|seven)\b")
q("counts", "scr6 how many different part numbers are there", pattern=r"\b(8|eight)\b")
q("counts", "so how many distinct tools on the heavy duty pin hpn4", pattern=r"\b(7|seven)\b")

# products_using (6)
q("products_using", "which products use the arbor press",
  all=["HPN4", "SCR6", "SRA3"], none=["SLP5"])
q("products_using", "um what gets tested on the swing test rig like which products",
  all=["SCR6", "SRA3"], none=["HPN4", "SLP5"])
q("products_using", "where is part p15584 used",
  all=["HPN4", "SCR6", "SLP5"], none=["SRA3"])
q("products_using", "which of our products take the p15590 bolts",
  all=["SCR6", "SRA3"], none=["HPN4", "SLP5"])
q("products_using", "what products need a torque wrench",
  all=["HPN4", "SCR6", "SRA3", "SLP5"])
q("products_using", "p15583 which products is that in",
  all=["HPN4", "SLP5"], none=["SCR6", "SRA3"])

# loose_step (6)
q("loose_step", "on sra3 the part where they tap the slider into the rail what tool is that",
  all=["rubber mallet"])
q("loose_step", "hpn4 um the bit where the washers slide over the bushing which step number is that",
  pattern=r"\b(3|three)\b")
q("loose_step", "scr6 when they drive the pin through the forearm what parts go in there",
  ids=["p15587", "p15588"])
q("loose_step", "slp5 the step where the springs go down the bore how many springs",
  pattern=r"\b(2|two)\b")
q("loose_step", "on the scissor arm the step where you dial in the length with the gauge what comes right before it",
  all=["Grease pivot"], none=["Swing test"])
q("loose_step", "sra3 when the cover gets clipped on which part number is that",
  ids=["p15596"])

# part_ref (5)
q("part_ref", "what is p15593 for", all=["end cap"])
q("part_ref", "how many of part p15582 go in hpn4", pattern=r"\b(2|two)\b")
q("part_ref", "um p15599 what is that part", all=["plunger"])
q("part_ref", "which step is p15589 put on in", pattern=r"bolt shoe bracket|op 50|step 5\b")
q("part_ref", "whats p15586", all=["main arm"])

# refuse (8): nothing in the documents answers these
q("refuse", "how long does it take to put the sra3 together", refuse=True)
q("refuse", "whats the torque spec for the grease nipple on hpn4", refuse=True)
q("refuse", "um what does a scissor closer arm cost us per unit", refuse=True)
q("refuse", "who supplies the compression springs for slp5", refuse=True)
q("refuse", "whats the first step on the dca9 door closer arm", refuse=True)
q("refuse", "what press force do we set on the arbor press for the end caps", refuse=True)
q("refuse", "how many seconds is the function check on the slide rail arm", refuse=True)
q("refuse", "like how many slp5 pins do we get off the line per hour", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for row in Q:
            f.write(json.dumps(row) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(r["category"] for r in Q)))
